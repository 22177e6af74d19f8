"""platoonsim.traci against SUMO's TraCI meanings (docs/python.md, "TraCI"): the actuated-signal
example against SUMO+TraCI on the same files, the getters against the vehicle columns and the
scenario, the commands, subscriptions, and what is not supported."""
import importlib.util
import os
import shutil
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import platoonsim.traci as traci
from platoonsim.traci import constants as tc

SRC = Path(os.environ.get("PSIM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CROSS = SRC / "examples/python/actuated_signal"
CFG = str(CROSS / "cross.sumocfg")
SUMO_TOOLS = Path(os.environ.get("SUMO_HOME", "/usr/share/sumo")) / "tools"


def example():
    spec = importlib.util.spec_from_file_location("actuated_signal", CROSS / "actuated_signal.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def trips(path):
    return {t.get("id"): float(t.get("duration")) for t in ET.parse(path).getroot().iter("tripinfo")}


def sumo_traci():
    if shutil.which("sumo") is None or not (SUMO_TOOLS / "traci").is_dir():
        return None
    sys.path.append(str(SUMO_TOOLS))
    import traci as sumo  # SUMO's own, over its socket
    return sumo


@pytest.fixture
def cross():
    traci.start(["sumo", "-c", CFG, "--no-step-log"])
    yield traci
    if traci.isLoaded():
        traci.close()


def test_actuated_signal_script_runs_unchanged_and_agrees_with_sumo(tmp_path):
    mod = example()
    ours = tmp_path / "platoonsim.xml"
    switches = mod.run(traci, str(ours))
    got = trips(ours)
    assert len(got) == 808  # every vehicle of cross.rou.xml arrived
    # the loop switched the signal for side-road vehicles: without it they would wait forever
    side = [d for k, d in got.items() if k.startswith("NS")]
    assert switches > 10 and len(side) == sum(1 for k in got if k.startswith("NS"))
    sumo = sumo_traci()
    if sumo is None:
        pytest.skip("SUMO and its traci are not installed: platoonsim ran, the comparison did not")
    ref = tmp_path / "sumo.xml"
    ref_switches = mod.run(sumo, str(ref))
    theirs = trips(ref)
    assert set(theirs) == set(got)
    mean = lambda d: sum(d.values()) / len(d)
    assert abs(mean(got) / mean(theirs) - 1.0) < 0.10, (mean(got), mean(theirs))
    assert abs(switches / ref_switches - 1.0) < 0.25, (switches, ref_switches)


def test_getters_agree_with_each_other_and_the_network(cross):
    cross.simulationStep(300.0)
    assert cross.simulation.getTime() == 300.0
    assert cross.simulation.getDeltaT() == 1.0
    ids = cross.vehicle.getIDList()
    assert ids and cross.vehicle.getIDCount() == len(ids)
    on_lanes = 0
    for lane in cross.lane.getIDList():
        here = cross.lane.getLastStepVehicleIDs(lane)
        assert cross.lane.getLastStepVehicleNumber(lane) == len(here)
        assert all(cross.vehicle.getLaneID(v) == lane for v in here)
        halting = sum(1 for v in here if cross.vehicle.getSpeed(v) < 0.1)
        assert cross.lane.getLastStepHaltingNumber(lane) == halting
        on_lanes += len(here)
    assert on_lanes == len(ids)
    assert cross.edge.getLastStepVehicleNumber("W2C") == cross.lane.getLastStepVehicleNumber("W2C_0")
    assert cross.lane.getLength("N2C_0") == pytest.approx(492.8)
    assert cross.lane.getMaxSpeed("N2C_0") == pytest.approx(13.89)
    for v in ids:
        road = cross.vehicle.getRoadID(v)
        assert road in cross.vehicle.getRoute(v) or road.startswith(":")
        assert 0.0 <= cross.vehicle.getLanePosition(v) <= 500.0
        assert cross.vehicle.getTypeID(v) == "car" and cross.vehicle.getLength(v) == 5.0
        x, y = cross.vehicle.getPosition(v)
        assert 0.0 <= x <= 1000.0 and 0.0 <= y <= 1000.0
        leader = cross.vehicle.getLeader(v)
        if leader is not None:
            assert leader[0] in ids and leader[1] > -2.5
    v = next(i for i in ids if i.startswith("WE"))
    assert cross.vehicle.getRouteID(v) == "WE"  # the route's name in cross.rou.xml
    assert cross.route.getEdges("WE") == cross.vehicle.getRoute(v) == ("W2C", "C2E")
    assert set(cross.route.getIDList()) == {"WE", "EW", "NS"}
    assert cross.vehicletype.getMinGap("car") == 2.5
    assert cross.trafficlight.getRedYellowGreenState("C") in ("GGgrrrGGgrrr", "yyyrrryyyrrr", "rrrGGgrrrGGg",
                                                               "rrryyyrrryyy")
    assert cross.trafficlight.getControlledLanes("C")[0] == "N2C_0"


def test_departed_and_arrived_lists_count_every_vehicle_once(cross):
    departed, arrived = set(), set()
    while cross.simulation.getMinExpectedNumber() > 0:
        cross.simulationStep()
        d, a = cross.simulation.getDepartedIDList(), cross.simulation.getArrivedIDList()
        assert not departed & set(d) and not arrived & set(a)
        departed |= set(d)
        arrived |= set(a)
    assert len(departed) == len(arrived) == 808
    with pytest.raises(traci.FatalTraCIError):
        cross.simulationStep()


def test_commands_set_speed_slow_down_and_remove(cross):
    cross.simulationStep(60.0)
    v = next(i for i in cross.vehicle.getIDList() if cross.vehicle.getLanePosition(i) < 200.0 and
             cross.vehicle.getRoadID(i) == "W2C")
    cross.vehicle.setSpeed(v, 3.0)
    for _ in range(10):
        cross.simulationStep()
    assert cross.vehicle.getSpeed(v) == pytest.approx(3.0)
    cross.vehicle.slowDown(v, 1.0, 4.0)
    cross.simulationStep(cross.simulation.getTime() + 2.0)
    assert cross.vehicle.getSpeed(v) == pytest.approx(2.0)
    with pytest.raises(traci.TraCIException, match="must be"):
        cross.vehicle.setSpeed(v, float("nan"))
    n = cross.simulation.getMinExpectedNumber()
    cross.vehicle.remove(v)
    assert v not in cross.vehicle.getIDList()
    assert cross.simulation.getMinExpectedNumber() == n - 1
    with pytest.raises(traci.TraCIException, match="not known"):
        cross.vehicle.getSpeed(v)


def test_subscriptions_return_the_getters_values(cross):
    cross.simulation.subscribe([tc.VAR_DEPARTED_VEHICLES_IDS])
    seen = 0
    for _ in range(120):
        cross.simulationStep()
        for v in cross.simulation.getSubscriptionResults()[tc.VAR_DEPARTED_VEHICLES_IDS]:
            cross.vehicle.subscribe(v, [tc.VAR_SPEED, tc.VAR_LANE_ID, tc.VAR_ROAD_ID])
        for v, r in cross.vehicle.getAllSubscriptionResults().items():
            assert r == {tc.VAR_SPEED: cross.vehicle.getSpeed(v), tc.VAR_LANE_ID: cross.vehicle.getLaneID(v),
                         tc.VAR_ROAD_ID: cross.vehicle.getRoadID(v)}
            seen += 1
    assert seen > 1000
    cross.inductionloop.subscribe("north", [tc.LAST_STEP_VEHICLE_NUMBER])
    assert set(cross.inductionloop.getSubscriptionResults("north")) == {tc.LAST_STEP_VEHICLE_NUMBER}
    with pytest.raises(traci.TraCIException, match="0x"):
        cross.vehicle.subscribe(next(iter(cross.vehicle.getIDList())), [0xfe])


def test_what_is_not_supported_raises_naming_it(cross, tmp_path):
    with pytest.raises(traci.TraCIException, match=r"vehicle\.setColor"):
        cross.vehicle.setColor("x", (255, 0, 0))
    with pytest.raises(traci.TraCIException, match=r"traci\.gui"):
        traci.gui.setZoom("View #0", 100)
    assert not hasattr(cross.vehicle, "setColor")
    with pytest.raises(traci.TraCIException, match="not known"):
        cross.trafficlight.getPhase("nope")
    with pytest.raises(traci.TraCIException, match="--random"):
        traci.start(["sumo", "-c", CFG, "--random"], label="second")
    with pytest.raises(traci.TraCIException, match="--begin"):
        traci.start(["sumo", "-c", CFG, "--begin", "100"], label="second")
    with pytest.raises(traci.TraCIException, match="needs -c"):
        traci.start(["sumo"], label="second")


def test_net_and_route_files_without_a_configuration(tmp_path):
    traci.start(["sumo-gui", "-n", str(CROSS / "cross.net.xml"), "-r", str(CROSS / "cross.rou.xml"),
                 "--end", "200", "--tripinfo-output", str(tmp_path / "t.xml")], label="files")
    try:
        while traci.simulation.getMinExpectedNumber() > 0 and traci.simulation.getTime() < 200.0:
            traci.simulationStep()
        assert traci.inductionloop.getIDCount() == 0  # no additional file: no loop
    finally:
        traci.close()
    assert len(trips(tmp_path / "t.xml")) > 20


def test_added_vehicles_enter_route_and_arrive_with_trip_records(tmp_path):
    out = tmp_path / "t.xml"
    traci.start(["sumo", "-c", CFG, "--tripinfo-output", str(out)], label="add")
    try:
        traci.route.add("SN", ["S2C", "C2N"])
        traci.vehicle.add("late", "SN", "car", depart=20, departSpeed="max")
        traci.vehicle.add("now", "SN", "car", departPos=100)
        with pytest.raises(traci.TraCIException, match="exists already"):
            traci.vehicle.add("now", "SN", "car")
        with pytest.raises(traci.TraCIException, match="Invalid type"):
            traci.vehicle.add("x", "SN", "DEFAULT_VEHTYPE")
        with pytest.raises(traci.TraCIException, match="arrivalPos"):
            traci.vehicle.add("y", "SN", "car", arrivalPos="50")
        traci.simulationStep()
        assert "now" in traci.simulation.getDepartedIDList()
        assert traci.vehicle.getLanePosition("now") >= 100.0 and traci.vehicle.getRouteID("now") == "SN"
        traci.simulationStep(21.0)
        assert "late" in traci.vehicle.getIDList()
        # a west-east vehicle turned north by a new target, one made a longer type
        v = next(i for i in traci.vehicle.getIDList() if i.startswith("WE") and traci.vehicle.getRoadID(i) == "W2C")
        traci.vehicle.changeTarget(v, "C2N")
        assert traci.vehicle.getRoute(v) == ("W2C", "C2N")
        with pytest.raises(traci.TraCIException, match="cannot be reached|not on"):
            traci.vehicle.setRoute(v, ["E2C", "C2W"])
        with pytest.raises(traci.TraCIException, match="Vehicle type 'bus'|no class 'bus'"):
            traci.vehicle.setType(v, "bus")
        while traci.simulation.getMinExpectedNumber() > 0:
            traci.simulationStep()
    finally:
        traci.close()
    got = {t.get("id"): t for t in ET.parse(out).getroot().iter("tripinfo")}
    assert len(got) == 810 and got["late"].get("arrivalLane") == "C2N_0" and float(got["late"].get("depart")) >= 20
    assert got[v].get("arrivalLane") == "C2N_0"
