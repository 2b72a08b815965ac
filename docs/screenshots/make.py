"""Rebuild the screenshots of docs/screenshots: map.png, rates.png and the view of the
README's 600 s run and of a 1 h run (seed 1, the shipped campus).

    python docs/screenshots/make.py            # runs both, about 20 s, and needs chromium
"""

from __future__ import annotations

import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]


def main() -> None:
    from playwright.sync_api import sync_playwright

    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    with tempfile.TemporaryDirectory() as tmp, sync_playwright() as p:
        browser = p.chromium.launch(executable_path=exe,
                                    args=["--headless", "--no-sandbox", "--disable-gpu"])
        for tag, duration in (("600s", 600), ("1h", 3600)):
            out = Path(tmp) / tag
            cli = [sys.executable, "-m", "campus_scenario.cli"]
            subprocess.run([*cli, "run", "--duration", str(duration), "--seed", "1", "--quiet",
                            "--out", str(out)], check=True, cwd=ROOT)
            subprocess.run([*cli, "view", str(out)], check=True, cwd=ROOT,
                           stdout=subprocess.DEVNULL)
            for name in ("map.png", "rates.png"):
                shutil.copyfile(out / name, HERE / f"{tag}-{name}")
            page = browser.new_page(viewport={"width": 1200, "height": 900})
            page.goto((out / "view.html").as_uri())
            page.wait_for_function("window.campusView && window.campusView.ready")
            page.screenshot(path=str(HERE / f"{tag}-view.png"))
            page.close()
            print(f"{tag}: {HERE}/{tag}-{{map,rates,view}}.png")
        browser.close()


if __name__ == "__main__":
    main()
