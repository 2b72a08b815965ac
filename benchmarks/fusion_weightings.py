"""Every weighting of a fusion network study, with 95% intervals over seeds, and B against A.

    python benchmarks/fusion_weightings.py DIR_B [DIR_A] [--rule link] [--rule ...]

For each moving-observer rule of the network study in DIR_B (``experiment network --out
DIR_B``): per seed the per-link mean of estimate / truth, the length-weighted and the
exposure-weighted (pooled) ratio (``campus_scenario.experiments.base``), then their mean
over seeds with a 95% Student-t interval. With DIR_A (the same seeds, another pipeline): the
paired per-seed difference B - A of each weighting with its 95% interval.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from campus_scenario.experiments.base import _length_ratio, _pooled_ratio, md_table

WEIGHTINGS = {
    "per-link mean": lambda g: float((g["rate_per_min"] / g["truth_per_min"]).mean()),
    "length-weighted": _length_ratio,
    "exposure-weighted": _pooled_ratio,
}


def per_seed(path: Path, rule: str) -> pd.DataFrame:
    """One row per seed, one column per weighting."""
    df = pd.read_csv(path / "results.csv")
    g = df[(df["method"] == "moving_observer") & (df["speed_average"].fillna("") == rule)]
    g = g[g["rate_per_min"].notna()]
    return pd.DataFrame({w: g.groupby("seed").apply(f, include_groups=False)
                         for w, f in WEIGHTINGS.items()})


def _ci(x: pd.Series) -> str:
    x = x.dropna()
    h = stats.t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / np.sqrt(len(x))
    return f"{x.mean():.3f} ({x.mean() - h:.3f}-{x.mean() + h:.3f})"


def _dci(x: pd.Series) -> str:
    x = x.dropna()
    h = stats.t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / np.sqrt(len(x))
    return f"{x.mean():+.3f} ({x.mean() - h:+.3f} to {x.mean() + h:+.3f})"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("b", type=Path)
    ap.add_argument("a", type=Path, nargs="?")
    ap.add_argument("--rule", action="append", default=None)
    a = ap.parse_args(argv)
    rows = []
    for rule in a.rule or ["link", "link, uncorrected"]:
        b = per_seed(a.b, rule)
        row = {"rule": rule, "seeds": len(b), **{w: _ci(b[w]) for w in WEIGHTINGS}}
        if a.a is not None:
            ref = per_seed(a.a, rule)
            common = b.index.intersection(ref.index)
            for w in WEIGHTINGS:
                row[f"{w}: B - A"] = _dci(b.loc[common, w] - ref.loc[common, w])
        rows.append(row)
    print(md_table(pd.DataFrame(rows)))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
