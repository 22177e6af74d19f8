"""The Python package against the command line and against what the scenarios imply (docs/python.md)."""
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import platoonsim

SRC = Path(os.environ.get("PSIM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("PSIM_BINARY", "platoonsim")
JUNCTION = SRC / "tests/data/networks/junction.toml"
TINY = SRC / "tests/data/sumo/tiny.sumocfg"


def cli_summary(*args, out):
    subprocess.run([BINARY, "run", *map(str, args), "--out", str(out)], check=True, capture_output=True)
    return json.loads((out / "summary.json").read_text())


def test_stepping_from_python_gives_the_command_lines_run(tmp_path):
    # the same scenario and options, stepped one step at a time: the same trips, the same files
    with platoonsim.Simulation(JUNCTION, share=40, equipped="cacc", out=tmp_path / "py") as sim:
        while not sim.done:
            assert sim.step() == 1
    cli = cli_summary(JUNCTION, "--share", 40, "--equipped", "cacc", out=tmp_path / "cli")
    ours = sim.result.summary
    for key in ("arrived", "inserted", "steps", "collisions", "trip_means", "lane_changes"):
        assert ours[key] == cli[key], key
    assert (tmp_path / "py/trips.csv").read_text() == (tmp_path / "cli/trips.csv").read_text()
    assert len(sim.result.trips) == cli["arrived"]
    # where the run ended stays readable after it closed
    assert sim.step_count == cli["steps"] and sim.time == pytest.approx(cli["steps"] * sim.step_length)


def test_state_arrays_are_views_of_the_engine_and_agree_with_kinematics():
    sim = platoonsim.Simulation(JUNCTION, end=300)
    sim.run(until=120.0)
    assert sim.time == pytest.approx(120.0)
    v = sim.vehicles
    speed = v.speed
    assert speed.base is not None and not speed.flags.writeable  # a view, read-only
    active = v.active
    assert active.sum() == sim.counts["in_network"] > 0
    # one step later, a vehicle that stayed on its lane moved by the ballistic update
    # x' = x + v dt + a dt^2 / 2 (docs/engine.md), with a speed that stays >= 0
    x0, v0, a0, lane0 = (np.array(c) for c in (v.position, v.speed, v.acceleration, v.lane))
    ids0 = [sim.vehicles._sim.vehicle_id(k) for k in range(len(x0))]
    sim.step()
    dt = sim.step_length
    x1, lane1 = np.array(v.position), np.array(v.lane)
    n = len(x0)
    stay = active[:n] & v.active[:n] & (lane1[:n] == lane0) & (v0 + a0 * dt > 0)
    assert stay.sum() > 0
    expected = x0[stay] + v0[stay] * dt + 0.5 * a0[stay] * dt * dt
    assert np.allclose(x1[:n][stay], expected, atol=1e-9)
    # look-up by id gives the same numbers as the arrays
    k = int(np.flatnonzero(v.active)[0])
    one = sim.vehicle(ids0[k])
    assert one["speed"] == v.speed[k] and one["lane"] == sim.lane_ids[v.lane[k]]
    assert one["class"] in sim.class_names and one["role"] in platoonsim.ROLES
    sim.close()


def test_a_sumo_configuration_by_its_ids_and_signals(tmp_path):
    with platoonsim.Simulation(TINY, seed=3, out=tmp_path / "o", fcd=True) as sim:
        sim.run(until=60)
        ids = sim.vehicles.ids()
        assert ids and all(sim.vehicle(i)["active"] for i in ids)
        # the signal steps through its program: every state read is one of its phases' own
        assert sim.signal_ids == ["J1"]
        seen = set()
        while sim.time < 200 and not sim.done:
            st = sim.signal("J1")
            assert st["phase"] >= 0 and set(st["state"]) <= set("GgyYrRuOos")
            seen.add((st["phase"], st["state"]))
            sim.step()
        assert len({p for p, _ in seen}) >= 2 and len(seen) == len({p for p, _ in seen})
        sim.run()
    assert (tmp_path / "o/fcd.xml").exists() and (tmp_path / "o/tripinfo.xml").exists()
    assert sim.result.summary["arrived"] == len(sim.result.trips) > 0


def test_bad_input_raises_the_command_lines_located_message(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(JUNCTION.read_text().replace("lanes = 2", "lanes = 4294967298", 1))
    with pytest.raises(platoonsim.InputError, match=r"bad.toml:\d+:\d+: error: 'lanes' = 4294967298"):
        platoonsim.Simulation(bad)
    with pytest.raises(platoonsim.InputError, match="neither a scenario file nor an embedded scenario"):
        platoonsim.Simulation("no-such-scenario")
    with pytest.raises(platoonsim.InputError, match="share = nan is out of range"):
        platoonsim.Simulation(JUNCTION, share=float("nan"))
    with pytest.raises(platoonsim.InputError, match="dt = 1e-09 s must be in"):
        platoonsim.Simulation(JUNCTION, step_length=1e-9)
    sim = platoonsim.Simulation(JUNCTION, end=10)
    with pytest.raises(platoonsim.InputError, match="no vehicle 'nobody'"):
        sim.vehicle("nobody")
    sim.run()
    speed = sim.vehicles.speed
    assert len(speed) > 0
    sim.close()
    with pytest.raises(platoonsim.InputError, match="closed"):
        sim.step()
    assert np.isfinite(speed).all()  # a view taken before close() still reads the engine's memory


def test_threads_change_nothing_but_the_time():
    # the step's and the routing's threads (docs/engine.md, "Threads"); a count out of range is refused
    summaries = []
    for threads in (1, 2, 7):
        with platoonsim.Simulation(TINY, threads=threads) as sim:
            sim.run()
        summaries.append({k: v for k, v in sim.result.summary.items() if "wall" not in k and k != "updates_per_s"})
    assert summaries[0] == summaries[1] == summaries[2]
    assert summaries[0]["arrived"] > 0
    with pytest.raises(platoonsim.InputError, match=r"threads = 0 is out of range; must be in \[1, 1024\]"):
        platoonsim.Simulation(TINY, threads=0)


def test_help_describes_the_api():
    doc = platoonsim.Simulation.__doc__
    assert "step_length" in doc and "InputError" in doc
    assert "valid until the next step" in platoonsim.Vehicles.__doc__


def test_a_signal_switched_from_python_holds_its_phase_then_runs_on():
    # tiny.sumocfg: J1 shows GG for 30 s, then rr for 30 s; at t = 10 s switch to red for 40 s
    sim = platoonsim.Simulation(TINY, seed=3)
    sim.run(until=10)
    with pytest.raises(platoonsim.InputError, match="phase 5 does not exist"):
        sim.set_signal_phase("J1", 5)
    sim.set_signal_phase("J1", 1, duration=40)
    states = {}
    while sim.time < 120 and not sim.done:
        sim.step()
        states[round(sim.time)] = sim.signal("J1")["state"]
    assert all(states[t] == "rr" for t in range(11, 50))  # held red to t = 50 s
    assert all(states[t] == "GG" for t in range(51, 80) if t in states)  # then GG for its 30 s
    sim.close()


def test_detector_counts_step_by_step_add_up_to_the_runs_detector_file(tmp_path):
    sim = platoonsim.Simulation(JUNCTION, out=tmp_path / "o")
    assert sim.detector_ids == ["east_exit"]
    crossed, on, covered = 0, 0, 0.0
    while not sim.done:
        sim.step()
        d = sim.detector("east_exit")
        crossed += d["crossed"]
        on += d["vehicles"]
        covered += d["occupancy"] / 100.0 * sim.step_length
        assert d["vehicles"] == len(d["ids"]) and (d["mean_speed"] > 0.0 or d["vehicles"] == 0)
    sim.close()
    rows = (tmp_path / "o/detectors.csv").read_text().splitlines()[1:]
    assert crossed == len(rows) > 0
    # each 5 m vehicle is over the point for about 5 m / its speed: that many steps, that much time
    speeds = [float(r.split(",")[3]) for r in rows]
    assert covered == pytest.approx(sum(5.0 / v for v in speeds), rel=0.15)
    # counted in every step it was over the point for some time: about one step more than it covered
    assert on == pytest.approx(covered / sim.step_length + len(rows), rel=0.05)
    with pytest.raises(platoonsim.InputError, match="no detector 'x'"):
        platoonsim.Simulation(JUNCTION).detector("x")


def test_platoon_requests_from_python():
    # the arterial with every vehicle CACC and platoons on: a follower told to leave is in no
    # platoon with its former leader while the hold lasts
    with platoonsim.Simulation("arterial", share=100, equipped="cacc", platoons=True, end=400) as sim:
        sim.run(until=300)
        platoons = {p: m for p, m in sim.platoons().items() if len(m) >= 3}
        assert platoons, "no platoon of three on the arterial at 300 s"
        members = next(iter(platoons.values()))
        sim.platoon_leave(members[1], hold=60)
        after = sim.platoons()
        assert all(not (members[0] in m and members[1] in m) for m in after.values())
        assert any(m[0] == members[1] for m in after.values())  # it heads itself (and those behind)
        sim.step(20)
        assert sim.vehicle(members[1])["role"] in ("standalone", "leaving")
        sim.platoon_join(members[1])
        with pytest.raises(platoonsim.InputError, match="no vehicle"):
            sim.platoon_leave("nobody")
