#!/usr/bin/env python3
"""How long the viewer takes to draw one frame with N vehicles on screen (docs/performance.md).

The arterial's page (`run arterial --fcd` over 60 s, `view`), opened in headless Chromium with
#bench=N: the page spreads N vehicles over the lanes and draws 60 frames, each read back (so that
the drawing is finished), and prints the mean time per frame. Writes CSV: vehicles, ms_per_frame,
frames_per_s.

    /usr/bin/python3 bench/view/draw_vehicles.py --platoonsim build/platoonsim --vehicles 1000 10000 20000
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--force-device-scale-factor=1", "--window-size=1600,900", "--virtual-time-budget=60000", "--dump-dom"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--platoonsim", required=True)
    ap.add_argument("--vehicles", type=int, nargs="+", default=[10000])
    ap.add_argument("--frames", type=int, default=60)
    args = ap.parse_args()
    browser = shutil.which("chromium")
    if not browser:
        print("chromium not found (scripts/install_deps.sh installs it)", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory() as tmp:
        run = os.path.join(tmp, "run")
        subprocess.run([args.platoonsim, "run", "arterial", "--end", "60", "--fcd", "--out", run], check=True,
                       stdout=subprocess.DEVNULL)
        subprocess.run([args.platoonsim, "view", run], check=True, stdout=subprocess.DEVNULL)
        print("vehicles,ms_per_frame,frames_per_s")
        for n in args.vehicles:
            url = "file://" + os.path.join(run, "view.html") + f"#bench={n}&frames={args.frames}"
            dom = subprocess.run([browser, *FLAGS, f"--user-data-dir={os.path.join(tmp, 'profile')}", url],
                                 check=True, capture_output=True, text=True, timeout=300).stdout
            m = re.search(r'data-bench-ms="([0-9.]+)"', dom)
            if not m:
                print(f"the page gave no timing for {n} vehicles", file=sys.stderr)
                return 1
            ms = float(m.group(1))
            print(f"{n},{ms:.3f},{1000.0 / ms:.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
