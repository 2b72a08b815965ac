"""Two network studies of the same seeds side by side: what one pipeline adds to the other.

Two studies of one world with the same seeds draw the same walkers and drive the same
shuttle route (the simulation's random stream does not depend on the perception), so the
difference of their estimates on a link-run is the perception's (and its correction's),
without the walkers' own noise. Per study and rule: the mean estimate / truth over the
shared link-runs, the pooled and the length-weighted ratio; and B against A with 95%
t-intervals over seeds: the mean over link-runs of (B - A) / truth, and the per-seed
length-weighted ratio of B over A (geometric mean).

    python -m campus_scenario.experiments.paired experiments/network-realistic \\
        experiments/network-realistic-fusion [--rule link] [--rule "link, uncorrected"]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from campus_scenario.experiments.base import _length_ratio, _pooled_ratio, md_table

KEY = ["seed", "link"]


def _rows(path: Path, rule: str) -> pd.DataFrame:
    df = pd.read_csv(path / "results.csv")
    g = df[(df["method"] == "moving_observer") & (df["speed_average"].fillna("") == rule)]
    if g.empty:
        raise ValueError(f"{path / 'results.csv'}: no moving_observer rows with speed_average "
                         f"{rule!r}")
    return g


def _t_interval(x: pd.Series) -> tuple[float, float]:
    """95% t-interval of the mean of per-seed values."""
    x = x.dropna()
    half = stats.t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / np.sqrt(len(x))
    return float(x.mean() - half), float(x.mean() + half)


def paired_table(a_dir: Path, b_dir: Path, rule_a: str, rules_b: list[str]) -> pd.DataFrame:
    """One row per study-rule: ratios over the shared (seed, link) runs, and B / A.

    Raises
    ------
    ValueError
        One line naming the file: a rule with no rows, or no (seed, link) runs in common.
    """
    a = _rows(a_dir, rule_a)
    out = []
    for rule in rules_b:
        b = _rows(b_dir, rule)
        shared = a[KEY].merge(b[KEY], on=KEY)
        if shared.empty:
            raise ValueError(f"{a_dir} and {b_dir}: no (seed, link) runs in common")
        aa = a.merge(shared, on=KEY)
        bb = b.merge(shared, on=KEY)
        per_a = aa.groupby("seed").apply(_length_ratio, include_groups=False)
        per_b = bb.groupby("seed").apply(_length_ratio, include_groups=False)
        rel = np.log(per_b / per_a).dropna()
        lo, hi = _t_interval(rel)
        diff = ((bb["rate_per_min"] - aa["rate_per_min"]) / aa["truth_per_min"]).groupby(
            bb["seed"]).mean()
        dlo, dhi = _t_interval(diff)
        for name, g in ((f"A: {a_dir.name} ({rule_a})", aa), (f"B: {b_dir.name} ({rule})", bb)):
            r = g["rate_per_min"] / g["truth_per_min"]
            out.append({"study": name, "seeds": g["seed"].nunique(), "link_runs": len(g),
                        "mean_ratio": r.mean(), "pooled_ratio": _pooled_ratio(g),
                        "length_ratio": _length_ratio(g), "b_minus_a_mean_ratio": "",
                        "b_over_a_length": ""})
        out[-1]["b_minus_a_mean_ratio"] = f"{diff.mean():+.3f} ({dlo:+.3f} to {dhi:+.3f})"
        out[-1]["b_over_a_length"] = (f"{np.exp(rel.mean()):.3f} ({np.exp(lo):.3f}-"
                                      f"{np.exp(hi):.3f})")
    return pd.DataFrame(out).drop_duplicates("study")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m campus_scenario.experiments.paired",
                                 description=__doc__.splitlines()[0])
    ap.add_argument("a", type=Path, help="network study directory A (the reference)")
    ap.add_argument("b", type=Path, help="network study directory B, same seeds")
    ap.add_argument("--rule-a", default="link", help="A's speed_average rule (default link)")
    ap.add_argument("--rule", action="append", default=None,
                    help="B's speed_average rules (default: link)")
    args = ap.parse_args(argv)
    for d in (args.a, args.b):
        if not (d / "results.csv").is_file():
            print(f"{d}: no results.csv (expected a network study's output directory)",
                  file=sys.stderr)
            return 2
    try:
        table = paired_table(args.a, args.b, args.rule_a, args.rule or ["link"])
    except ValueError as exc:
        print(exc, file=sys.stderr)
        return 2
    print(md_table(table))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
