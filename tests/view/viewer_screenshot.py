#!/usr/bin/env python3
"""The viewer in a real browser (docs/viewer.md): headless Chromium loads view.html of a test run.

A run of the test junction with platoons and FCD, `platoonsim view`, then Chromium:
  1. the map transform from network.json alone, as the page documents its fit;
  2. screenshots at #t=T1 and #t=T2;
  3. every vehicle of the record at T1 is drawn at its position in its class colour (the pixel at
     the middle of its body, from fcd.npz and the transform);
  4. a stop line whose signal is red at T1 and green at T2 changes colour between the two;
  5. a selected vehicle's panel (--dump-dom) shows its id, class, speed, acceleration, gap and
     platoon from fcd.npz.
With --screenshot FILE it also writes a screenshot of the arterial (docs/viewer.png).
Exit 77 (skipped) when Chromium is not installed.
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

import numpy as np
from matplotlib import image as mpimg

CHROMIUM_FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                  "--disable-background-networking", "--disable-component-update", "--disable-sync",
                  "--hide-scrollbars", "--force-device-scale-factor=1", "--virtual-time-budget=5000"]
WIDTH, HEIGHT = 1000, 700
CLASS_COLORS = ["#4060a0", "#e07020", "#20a040", "#a030c0", "#c0a000", "#00a0c0", "#c03060", "#606060"]
STATE_COLORS = {"G": "#00b000", "g": "#80e080", "y": "#f0c000", "r": "#e00000"}


def rgb(hex_color):
    return np.array([int(hex_color[k:k + 2], 16) for k in (1, 3, 5)], dtype=float)


def chromium(browser, profile, url, *extra):
    cmd = [browser, *CHROMIUM_FLAGS, f"--user-data-dir={profile}", f"--window-size={WIDTH},{HEIGHT}", *extra, url]
    return subprocess.run(cmd, check=True, capture_output=True, text=True, timeout=120).stdout


def near(img, x, y, color, tol=40, r=1):
    """Whether a pixel within r of (x, y) has `color`."""
    xi, yi = int(round(x)), int(round(y))
    for dy in range(-r, r + 1):
        for dx in range(-r, r + 1):
            px, py = xi + dx, yi + dy
            if 0 <= px < img.shape[1] and 0 <= py < img.shape[0]:
                if np.abs(img[py, px, :3] * 255 - color).max() <= tol:
                    return True
    return False


def state_at(changes_t, changes_id, changes_state, signal, t):
    s = ""
    for k in range(len(changes_t)):
        if changes_t[k] <= t + 1e-9 and changes_id[k] == signal:
            s = changes_state[k]
    return s


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--platoonsim", required=True)
    ap.add_argument("--scenario", required=True)
    ap.add_argument("--screenshot", help="also write a screenshot of the arterial here")
    args = ap.parse_args()
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    if not browser:
        print("skipped: chromium not found (Debian's chromium; scripts/install_deps.sh installs it)")
        return 77
    with tempfile.TemporaryDirectory() as tmp:
        run = os.path.join(tmp, "run")
        subprocess.run([args.platoonsim, "run", args.scenario, "--end", "180", "--equipped", "cacc", "--share", "50",
                        "--platoons", "on", "--fcd", "--out", run], check=True, stdout=subprocess.DEVNULL)
        subprocess.run([args.platoonsim, "view", run], check=True, stdout=subprocess.DEVNULL)
        page = "file://" + os.path.join(run, "view.html")
        d = np.load(os.path.join(run, "fcd.npz"))
        net = json.load(open(os.path.join(run, "network.json")))

        # A stop line red at T1 and green at T2, T1 < T2 records of the run, alone at its lane's
        # end, with no vehicle over it at T2.
        times = np.unique(d["t"])
        lanes_of = [s["lane"] for s in net["stop_lines"]]
        found = None
        for s in net["stop_lines"]:
            if lanes_of.count(s["lane"]) > 1:
                continue
            for t1 in times[10::5]:
                for t2 in times[times > t1][:60:3]:
                    a = state_at(d["signal_t"], d["signal_id"], d["signal_state"], s["signal"], t1)[s["link_index"]]
                    b = state_at(d["signal_t"], d["signal_id"], d["signal_state"], s["signal"], t2)[s["link_index"]]
                    on_line = (d["lane"] == s["lane"]) & (d["t"] == t2) & \
                        (d["pos"] > net["lanes"][s["lane"]]["length"] - 8)
                    if a == "r" and b == "G" and not on_line.any():
                        found = (s, float(t1), float(t2))
                        break
                if found:
                    break
            if found:
                break
        assert found, "no stop line turns from red to green in the run"
        stop, t1, t2 = found

        # The page fits the lane shapes' bounding box into the window, 20 px margin, centred, north
        # up (docs/viewer.md): computed here from network.json alone.
        pts = np.array([p for lane in net["lanes"] for p in lane["shape"]])
        x0, y0 = pts.min(axis=0)
        x1, y1 = pts.max(axis=0)
        scale = min((WIDTH - 40) / max(x1 - x0, 1), (HEIGHT - 40) / max(y1 - y0, 1))
        view = {"scale": scale, "ox": WIDTH / 2 - scale * (x0 + x1) / 2, "oy": HEIGHT / 2 + scale * (y0 + y1) / 2}
        profile = os.path.join(tmp, "profile")
        to_screen = lambda x, y: (view["ox"] + view["scale"] * x, view["oy"] - view["scale"] * y)
        shots = {}
        for t in (t1, t2):
            png = os.path.join(tmp, f"shot_{t}.png")
            chromium(browser, profile, f"{page}#t={t}", f"--screenshot={png}")
            shots[t] = mpimg.imread(png)
            assert shots[t].shape[0] == HEIGHT and shots[t].shape[1] == WIDTH, shots[t].shape

        # Vehicles of the record at T1, each at the middle of its drawn body, in its class colour
        # (a platoon member's core is black, a leader's white). The control bar and the legend
        # cover the top and the bottom left.
        rows = np.nonzero(d["t"] == t1)[0]
        lengths = d["class_length"]
        checked = drawn = 0
        for r in rows:
            a = math.radians(float(d["angle"][r]))
            length = max(float(lengths[d["class"][r]]), 5 / view["scale"])
            mx, my = d["x"][r] - math.sin(a) * length / 2, d["y"][r] - math.cos(a) * length / 2
            sx, sy = to_screen(mx, my)
            if not (10 < sx < WIDTH - 10 and 60 < sy < HEIGHT - 50):
                continue
            checked += 1
            role = int(d["role"][r])
            color = CLASS_COLORS[d["class"][r] % len(CLASS_COLORS)] if role == 0 else \
                "#ffffff" if role == 1 else "#000000"
            drawn += near(shots[t1], sx, sy, rgb(color))
        assert checked >= 10, f"only {checked} vehicles on screen at t = {t1}"
        assert drawn >= 0.9 * checked, f"{drawn} of {checked} vehicles found in their colour at their positions"

        # The stop line: red at T1, green at T2.
        shape = net["lanes"][stop["lane"]]["shape"]
        sx, sy = to_screen(*shape[-1])
        red = near(shots[t1], sx, sy, rgb(STATE_COLORS["r"]), r=2)
        green = near(shots[t2], sx, sy, rgb(STATE_COLORS["G"]), r=2)
        assert red and green, f"stop line at ({sx:.0f}, {sy:.0f}): red at {t1}: {red}, green at {t2}: {green}"
        # A selected vehicle (a click selects the nearest one; #vehicle=K selects slot K): the
        # panel shows its id, class, speed, acceleration, gap and platoon of the record shown
        # (a platoon follower, when the run has one)
        followers = np.nonzero(d["role"] == 2)[0]
        r = int(followers[len(followers) // 2]) if followers.size else int(rows[0])
        t_sel = float(d["t"][r])
        dom = chromium(browser, profile, f"{page}#t={t_sel}&vehicle={int(d['vehicle'][r])}", "--dump-dom")
        m = re.search(r'<div id="info-text">([^<]*)</div>', dom)
        assert m, "no information panel in the page"
        text = m.group(1).replace("&amp;", "&")
        want = [str(d["vehicle_ids"][d["vehicle"][r]]), str(d["class_names"][d["class"][r]]),
                f"{d['speed'][r]:.2f} m/s", f"{d['accel'][r]:.2f} m/s²"]
        if not np.isnan(d["gap"][r]):
            want.append(f"gap {d['gap'][r]:.1f} m")
        if d["platoon"][r] >= 0:
            want.append(f"platoon {d['platoon'][r]} ({d['role_names'][d['role'][r]]})")
        missing = [w for w in want if w not in text]
        assert not missing, f"the panel says {text!r}; missing {missing}"
        print(f"ok: {drawn} of {checked} vehicles drawn at their positions at t = {t1}; the stop line of lane "
              f"{net['lanes'][stop['lane']]['id']} red at {t1}, green at {t2}; the panel of a selected vehicle: "
              f"{text}")

        if args.screenshot:
            art = os.path.join(tmp, "arterial")
            subprocess.run([args.platoonsim, "run", "arterial", "--equipped", "cacc", "--share", "50", "--platoons", "on",
                            "--end", "900",
                            "--fcd", "--fcd-begin", "600", "--out", art], check=True, stdout=subprocess.DEVNULL)
            subprocess.run([args.platoonsim, "view", art], check=True, stdout=subprocess.DEVNULL)
            chromium(browser, profile, "file://" + os.path.join(art, "view.html") + "#t=800&zoom=7",
                     f"--screenshot={os.path.abspath(args.screenshot)}")
            print(f"wrote {args.screenshot}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
