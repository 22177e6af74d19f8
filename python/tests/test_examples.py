"""The examples of examples/python, run as a user runs them, with what they must show."""
import importlib.util
import math
import os
import subprocess
import sys
from pathlib import Path

SRC = Path(os.environ.get("PSIM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
EXAMPLES = SRC / "examples/python"
JUNCTION = SRC / "tests/data/networks/junction.toml"


def load(name):
    spec = importlib.util.spec_from_file_location(name, EXAMPLES / f"{name}.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_speed_and_gap_records_one_trip_and_plots_it(tmp_path):
    png = tmp_path / "sg.png"
    run = subprocess.run([sys.executable, str(EXAMPLES / "speed_and_gap.py"), str(JUNCTION), "--vehicle", "10",
                          "--png", str(png)], capture_output=True, text=True, env=os.environ)
    assert run.returncode == 0, run.stderr
    assert png.stat().st_size > 10_000 and png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    series = load("speed_and_gap").record(str(JUNCTION), "10")
    t, v, g = series["t"], series["speed"], series["gap"]
    dt = t[1] - t[0]
    # one record per step while it is in the network, speeds within the class's limits, and the
    # speed changes by at most b_max dt and a_max dt a step (the IIDM's bounds, docs/models.md)
    assert all(abs((b - a) - dt) < 1e-9 for a, b in zip(t, t[1:]))
    assert all(0.0 <= x <= 20.0 + 1e-9 for x in v)
    assert all(-9.0 * dt - 1e-9 <= b - a <= 1.5 * dt + 1e-9 for a, b in zip(v, v[1:]))
    assert all(x > 0.0 for x in g) and any(math.isinf(x) for x in g) and any(math.isfinite(x) for x in g)
    # the line it prints every 10 s of its trip
    assert f"wrote {png}" in run.stdout and run.stdout.count("speed") >= len(t) * dt // 10


def test_max_pressure_beats_the_fixed_time_programs_on_the_grid(tmp_path):
    # Varaiya's max-pressure rule serves the movements with the longest queues; on this grid at
    # this demand it must deliver every trip and cut the mean duration of the fixed-time plans
    run = subprocess.run([sys.executable, str(EXAMPLES / "max_pressure/max_pressure.py"), "--out", str(tmp_path)],
                         capture_output=True, text=True, env=os.environ)
    assert run.returncode == 0, run.stderr
    mod = importlib.util.module_from_spec(
        spec := importlib.util.spec_from_file_location("mp", EXAMPLES / "max_pressure/max_pressure.py"))
    spec.loader.exec_module(mod)
    n_fixed, fixed = mod.mean_duration(tmp_path / "tripinfo_fixed.xml")
    n_mp, mp = mod.mean_duration(tmp_path / "tripinfo_max_pressure.xml")
    assert n_fixed == n_mp == 1126
    assert mp < 0.9 * fixed, (mp, fixed)
    assert "max pressure switched" in run.stdout


def test_platoon_policy_caps_platoons_on_the_arterial():
    mod = load("platoon_policy")
    _, built_in, none = mod.run(60.0, None, end=900)
    means, largest, requests = mod.run(60.0, 4, end=900)
    assert none == 0 and built_in > 4  # the built-in rules make platoons longer than the cap here
    assert largest <= 4 and requests > 0
    assert set(means) == {"cacc", "ordinary"} and all(100.0 < m < 1000.0 for m in means.values())
