"""Same seed, same bytes: compare this tree's outputs with those of an earlier commit.

Not a timing benchmark: the regression check for changes that must not change behaviour.
It checks out ``--ref`` into a temporary git worktree, runs the same commands there and in
this tree (each with its own code: ``python -m campus_scenario.cli`` from the tree's root),
and compares every CSV byte for byte and every ``summary.json`` after removing what may
legitimately differ (wall-clock timings, and the tree's own path inside file names).

    python benchmarks/same_bytes.py --ref 075402f            # all cases
    python benchmarks/same_bytes.py --ref 075402f --case run-oracle

Exit 0 when everything is identical, 1 with a list of differing files otherwise. The
reference outputs are cached per commit in ``--cache`` (a commit's outputs never change).
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import pandas as pd

ROOT = Path(__file__).resolve().parents[1]
CAMPUS_NET = "sumo_net/maps/campus/campus.net.xml"

#: name -> command-line arguments after ``campus-mod`` (``{out}`` is the case's folder,
#: ``{runs}`` the folder all cases of one tree write into)
CASES: dict[str, list[str]] = {
    "run-oracle": ["run", "--duration", "600", "--seed", "1", "--quiet", "--out", "{out}"],
    "run-fusion": ["run", "--duration", "600", "--seed", "3", "--perception", "fusion",
                   "--quiet", "--out", "{out}"],
    "estimate": ["estimate", "--net", CAMPUS_NET, "--tracks", "{runs}/run-oracle/tracks.csv",
                 "--poses", "{runs}/run-oracle/poses.csv", "--quiet", "--out", "{out}"],
    "experiment-network": ["experiment", "network", "--quick", "--workers", "2",
                           "--out", "{out}"],
}
#: columns of experiment tables that hold wall-clock time
TIMING_COLUMNS = ("wall_s", "sumo_step_s", "sumo_start_s")
#: summary.json keys that hold wall-clock time or machine facts
TIMING_KEYS = ("timing_s",)


def run_cases(tree: Path, dest: Path, cases: list[str]) -> None:
    """Run ``cases`` with the code of ``tree``, outputs under ``dest/<case>``."""
    dest.mkdir(parents=True, exist_ok=True)
    for name in cases:
        out = dest / name
        if out.exists():
            shutil.rmtree(out)
        args = [a.format(out=out, runs=dest) for a in CASES[name]]
        r = subprocess.run([sys.executable, "-m", "campus_scenario.cli", *args], cwd=tree,
                           capture_output=True, text=True, check=False)
        if r.returncode != 0:
            raise SystemExit(f"{tree}: campus-mod {' '.join(args)} failed "
                             f"(exit {r.returncode}): {r.stderr.strip()[-500:]}")


def _added_keys(ref: object, new: object, where: str = "") -> tuple[object, list[str]]:
    """``new`` without the dict keys that ``ref`` lacks, and those keys' paths."""
    if isinstance(ref, dict) and isinstance(new, dict):
        out, added = {}, []
        for k, v in new.items():
            if k not in ref:
                added.append(f"{where}/{k}")
                continue
            out[k], more = _added_keys(ref[k], v, f"{where}/{k}")
            added += more
        return out, added
    return new, []


def _normalised_json(path: Path, roots: tuple[Path, ...]) -> object:
    text = path.read_text()
    for root in roots:
        text = text.replace(str(root), "<ROOT>")
    obj = json.loads(text)

    def strip(o: object) -> object:
        if isinstance(o, dict):
            return {k: strip(v) for k, v in o.items() if k not in TIMING_KEYS}
        if isinstance(o, list):
            return [strip(v) for v in o]
        return o

    return strip(obj)


def _csv_equal(a: Path, b: Path) -> bool:
    if a.read_bytes() == b.read_bytes():
        return True
    try:
        da, db = pd.read_csv(a, dtype=str), pd.read_csv(b, dtype=str)
    except (pd.errors.EmptyDataError, pd.errors.ParserError):
        return False
    da = da.drop(columns=[c for c in TIMING_COLUMNS if c in da.columns])
    db = db.drop(columns=[c for c in TIMING_COLUMNS if c in db.columns])
    return list(da.columns) == list(db.columns) and da.equals(db)


def compare(ref: Path, new: Path, ref_roots: tuple[Path, ...],
            new_roots: tuple[Path, ...], allow_new_keys: bool = False,
            added: list[str] | None = None) -> list[str]:
    """Paths (relative to ``ref``/``new``) of CSV/JSON files that differ or exist on one
    side only; ``*_roots`` are the folders whose names are replaced before comparing JSON."""
    diffs = []
    files = {p.relative_to(ref) for p in ref.rglob("*") if p.suffix in (".csv", ".json")}
    files |= {p.relative_to(new) for p in new.rglob("*") if p.suffix in (".csv", ".json")}
    for rel in sorted(files):
        if rel.name == "batches.csv":  # the invocation log: wall times and dates only
            continue
        a, b = ref / rel, new / rel
        if not (a.is_file() and b.is_file()):
            diffs.append(f"{rel} (only in {'reference' if a.is_file() else 'this tree'})")
        elif rel.suffix == ".json":
            ja, jb = _normalised_json(a, ref_roots), _normalised_json(b, new_roots)
            if allow_new_keys:
                jb, more = _added_keys(ja, jb)
                if added is not None:
                    added += [f"{rel}:{k}" for k in more]
            if ja != jb:
                diffs.append(str(rel))
        elif not _csv_equal(a, b):
            diffs.append(str(rel))
    return diffs


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ref", required=True, help="git commit to compare with")
    ap.add_argument("--case", action="append", choices=sorted(CASES),
                    help="only these cases (repeatable; default all)")
    ap.add_argument("--allow-new-keys", action="store_true",
                    help="summary.json may have keys the reference lacks (new fields and "
                    "metrics); every value the reference has must still be equal")
    ap.add_argument("--cache", type=Path, default=Path(tempfile.gettempdir()) / "same-bytes",
                    help="where reference outputs are kept per commit")
    args = ap.parse_args(argv)
    cases = args.case or list(CASES)
    if "estimate" in cases and "run-oracle" not in cases:
        cases.insert(0, "run-oracle")
    sha = subprocess.run(["git", "rev-parse", args.ref], cwd=ROOT, capture_output=True,
                         text=True, check=True).stdout.strip()
    ref_out = args.cache / sha
    ref_tree = args.cache / f"tree-{sha}"
    missing = [c for c in cases if not (ref_out / c).is_dir()]
    if missing:
        if not ref_tree.is_dir():
            subprocess.run(["git", "worktree", "add", "--detach", str(ref_tree), sha],
                           cwd=ROOT, check=True, capture_output=True)
        print(f"reference {sha[:10]}: running {', '.join(missing)}", flush=True)
        run_cases(ref_tree, ref_out, missing)
    with tempfile.TemporaryDirectory(prefix="same-bytes-") as tmp:
        new_out = Path(tmp)
        print(f"this tree: running {', '.join(cases)}", flush=True)
        run_cases(ROOT, new_out, cases)
        diffs, n, added = [], 0, []
        for c in cases:
            diffs += [f"{c}/{d}" for d in compare(ref_out / c, new_out / c,
                                                   (ref_tree, ref_out), (ROOT, new_out),
                                                   args.allow_new_keys, added)]
            n += sum(1 for p in (new_out / c).rglob("*") if p.suffix in (".csv", ".json"))
    if diffs:
        print(f"DIFFERENT from {sha[:10]}: " + ", ".join(diffs))
        return 1
    print(f"identical to {sha[:10]}: {n} CSV/JSON files in {len(cases)} cases "
          f"({', '.join(cases)})")
    if added:
        print(f"  (summary.json keys added since then, values of all others equal: "
              f"{len(added)}, e.g. {', '.join(sorted(added)[:4])})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
