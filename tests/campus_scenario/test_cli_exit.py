"""The console script leaves the heap out of the exit's garbage collection; calls from
Python (tests, notebooks) do not."""

from __future__ import annotations

import gc
import sys

from campus_scenario.cli import main


def test_only_the_script_freezes_the_heap(mini_net_path, monkeypatch, capsys):
    gc.unfreeze()
    try:
        assert main(["net", "info", str(mini_net_path)]) == 0
        assert gc.get_freeze_count() == 0
        monkeypatch.setattr(sys, "argv", ["campus-mod", "net", "info", str(mini_net_path)])
        assert main() == 0
        assert gc.get_freeze_count() > 0
    finally:
        gc.unfreeze()
    assert "links" in capsys.readouterr().out
