"""Imported first by the benchmarks that run the project in-process: puts this tree's root
first on ``sys.path``, so a benchmark run from a worktree measures that worktree's code and
not an installed (editable) copy elsewhere."""

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path[:1]:
    sys.path.insert(0, str(ROOT))
