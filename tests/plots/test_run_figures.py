"""tools/plot/run_figures.py (docs/plots.md): the time-space record along a chosen path, from
values that follow from the definitions, and `platoonsim plot` on a real run."""
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tools", "plot"))

import run_figures  # noqa: E402


def test_path_positions_are_link_offsets_plus_lane_positions():
    # a (300 m, then its 50 m pocket) -> junction lane (20 m) -> b (400 m); c is off the path
    network = {
        "lanes": [
            {"id": "a_0", "link": "a", "internal": False, "length": 300.0},
            {"id": "a.pocket_0", "link": "a.pocket", "internal": False, "length": 50.0},
            {"id": ":j_0", "link": ":j_0", "internal": True, "length": 20.0, "from": 1, "to": 3},
            {"id": "b_0", "link": "b", "internal": False, "length": 400.0},
            {"id": "c_0", "link": "c", "internal": False, "length": 100.0},
        ],
        "signals": ["j"],
        "stop_lines": [{"lane": 1, "to": 3, "signal": 0, "link_index": 1}],
    }
    fcd = {
        "t": np.array([1.0, 1.0, 1.0, 1.0, 2.0]),
        "vehicle": np.array([0, 1, 2, 3, 0]),
        "lane": np.array([0, 1, 2, 4, 3]),
        "pos": np.array([10.0, 5.0, 10.0, 7.0, 40.0]),
        "class": np.array([0, 0, 1, 0, 0]),
        "class_names": np.array(["ordinary", "cacc"]),
        "signal_t": np.array([0.0, 30.0]),
        "signal_id": np.array([0, 0]),
        "signal_state": np.array(["rG", "Gr"]),
    }
    traj, sig = run_figures.path_record(fcd, network, ["a", "b"])
    assert traj[0] == ([1.0, 2.0], [10.0, 300.0 + 50.0 + 20.0 + 40.0], "ordinary")
    assert traj[1][1] == [300.0 + 5.0]            # the pocket follows its link
    assert traj[2] == ([1.0], [350.0 + 10.0], "cacc")  # halfway through the junction lane
    assert 3 not in traj                           # link c is not on the path
    assert sig == {("j", 350.0): [(0.0, "G"), (30.0, "r")]}  # link index 1 of the states


def test_plot_command_adds_its_figures_to_the_run_folder(tmp_path):
    exe = os.environ.get("PSIM_BINARY", os.path.join(ROOT, "build", "platoonsim"))
    scenario = os.path.join(ROOT, "tests", "data", "networks", "junction.toml")
    run = tmp_path / "run"
    subprocess.run([exe, "run", scenario, "--end", "200", "--share", "50", "--platoons", "on", "--fcd",
                    "--out", str(run)], check=True, stdout=subprocess.DEVNULL)
    subprocess.run([exe, "plot", str(run), "--path", "w_in,e_out"], check=True, stdout=subprocess.DEVNULL)
    names = [f"plot_{n}.{e}" for n in ("timespace", "travel_times", "platoon_sizes") for e in ("png", "svg")]
    manifest = json.loads((run / "manifest.json").read_text())
    for n in names:
        assert (run / n).stat().st_size > 1000, n
        assert n in manifest["files"], n
    assert manifest["status"] == "complete" and manifest["command"].startswith("platoonsim run")
    # a new run into the folder removes the figures with the rest of the earlier set
    subprocess.run([exe, "run", scenario, "--end", "60", "--out", str(run)], check=True, stdout=subprocess.DEVNULL)
    assert not (run / "plot_timespace.png").exists()
    # --path without the FCD output is refused, naming the file
    r = subprocess.run([exe, "plot", str(run), "--path", "w_in,e_out"], capture_output=True, text=True)
    assert r.returncode == 2 and "fcd.npz" in r.stderr
