"""A signal switched by an induction loop, in the style of SUMO's TraCI tutorial, run unchanged
on SUMO's traci or on platoonsim.traci (docs/python.md, "TraCI").

The cross (cross.net.xml) has a main road west-east and a side road from the north. Signal C
keeps the main road green (phase 2) until a vehicle reaches the loop "north" 43 m before the
side road's stop line; then it switches to the main road's yellow (phase 3), and its program
runs on: side road green (0), yellow (1), and the main road green again, held.

    /usr/bin/python3 actuated_signal.py                 # on platoonsim
    /usr/bin/python3 actuated_signal.py --sumo          # on SUMO (SUMO_HOME=/usr/share/sumo)

The only difference between the two is which module is imported as ``traci``.

cross.net.xml: netconvert -n cross.nod.xml -e cross.edg.xml -o cross.net.xml --no-turnarounds true
  --tls.default-type static; cross.rou.xml: make_routes.py.
"""
import argparse
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run(traci, tripinfo: str, step_length: float = 1.0) -> int:
    """The control loop: SUMO's TraCI calls only. Returns the number of switches it made."""
    traci.start(["sumo", "-c", os.path.join(HERE, "cross.sumocfg"), "--tripinfo-output", tripinfo,
                 "--step-length", str(step_length), "--no-step-log", "true"])
    switches = 0
    traci.trafficlight.setPhase("C", 2)
    while traci.simulation.getMinExpectedNumber() > 0:
        traci.simulationStep()
        if traci.trafficlight.getPhase("C") == 2:
            if traci.inductionloop.getLastStepVehicleNumber("north") > 0:
                traci.trafficlight.setPhase("C", 3)  # a side-road vehicle: end the main road's green
                switches += 1
            else:
                traci.trafficlight.setPhase("C", 2)  # otherwise hold it
    traci.close()
    return switches


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sumo", action="store_true", help="run on SUMO's traci instead of platoonsim.traci")
    ap.add_argument("--tripinfo", default="tripinfo.xml", help="the tripinfo output (default: tripinfo.xml)")
    ap.add_argument("--step-length", type=float, default=1.0, help="s (default 1)")
    a = ap.parse_args()
    if a.sumo:
        sys.path.append(os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
        import traci
    else:
        import platoonsim.traci as traci
    switches = run(traci, a.tripinfo, a.step_length)
    print(f"{switches} switches to the side road; tripinfo in {a.tripinfo}")


if __name__ == "__main__":
    main()
