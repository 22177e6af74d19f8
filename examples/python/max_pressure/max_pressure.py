"""Max-pressure signal control (Varaiya's rule) on a 3x3 netgenerate grid, through TraCI calls
that run on platoonsim.traci or, with --sumo, on SUMO (docs/python.md, "TraCI").

Every `--every` s each signal picks the green phase whose movements have the largest pressure,
the vehicles halted on their incoming lanes minus those on their outgoing lanes; if that is not
the phase it shows, it goes through its yellow to it. The same demand is run with the grid's
fixed-time programs for comparison.

    /usr/bin/python3 max_pressure.py [--sumo] [--every 10]

grid.net.xml: netgenerate --grid --grid.number 3 --grid.length 200 --grid.attach-length 150
  --default.lanenumber 1 --default.speed 13.89 --default-junction-type traffic_light --no-turnarounds true
grid.trips.xml: randomTrips.py -n grid.net.xml -e 1800 -p 1.6 --seed 7 --fringe-factor 20 --min-distance 300
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

HERE = os.path.dirname(os.path.abspath(__file__))
CFG = os.path.join(HERE, "grid.sumocfg")


def green_phases(traci, tls):
    """Per green phase index: the (incoming, outgoing) lane pairs it lets go."""
    logic = traci.trafficlight.getAllProgramLogics(tls)[0]
    links = traci.trafficlight.getControlledLinks(tls)
    greens = {}
    for k, phase in enumerate(logic.phases):
        if "y" in phase.state.lower() or not any(c in "Gg" for c in phase.state):
            continue
        greens[k] = [(l[0][0], l[0][1]) for i, l in enumerate(links) if l and phase.state[i] in "Gg"]
    return greens, len(logic.phases)


def pressure(traci, movements):
    halted = traci.lane.getLastStepHaltingNumber
    return sum(halted(a) - halted(b) for a, b in movements)


def run(traci, tripinfo, every=10.0, control=True):
    """Returns the number of phase switches the controller made."""
    traci.start(["sumo", "-c", CFG, "--tripinfo-output", tripinfo, "--no-step-log", "true"])
    signals = {t: green_phases(traci, t) for t in traci.trafficlight.getIDList()}
    target = {}
    switches = 0
    next_look = every
    while traci.simulation.getMinExpectedNumber() > 0:
        traci.simulationStep()
        if not control:
            continue
        now = traci.simulation.getTime()
        for tls, (greens, n) in signals.items():
            phase = traci.trafficlight.getPhase(tls)
            if tls in target and phase in greens:  # the yellow is over: show the chosen green
                if phase != target[tls]:
                    traci.trafficlight.setPhase(tls, target.pop(tls))
                else:
                    target.pop(tls)
                continue
            if now < next_look or phase not in greens or tls in target:
                continue
            best = max(greens, key=lambda k: pressure(traci, greens[k]))
            if best != phase and pressure(traci, greens[best]) > pressure(traci, greens[phase]):
                target[tls] = best
                traci.trafficlight.setPhase(tls, (phase + 1) % n)  # its yellow
                switches += 1
            else:
                traci.trafficlight.setPhaseDuration(tls, every)  # hold this green
        if now >= next_look:
            next_look += every
    traci.close()
    return switches


def mean_duration(path):
    d = [float(t.get("duration")) for t in ET.parse(path).getroot().iter("tripinfo")]
    return len(d), sum(d) / len(d)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sumo", action="store_true", help="run on SUMO's traci instead of platoonsim.traci")
    ap.add_argument("--every", type=float, default=10.0, help="s between two decisions (default 10)")
    ap.add_argument("--out", default=".", help="folder for the two tripinfo files (default: here)")
    a = ap.parse_args()
    if a.sumo:
        sys.path.append(os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
        import traci
    else:
        import platoonsim.traci as traci
    fixed, mp = os.path.join(a.out, "tripinfo_fixed.xml"), os.path.join(a.out, "tripinfo_max_pressure.xml")
    run(traci, fixed, control=False)
    switches = run(traci, mp, a.every)
    for name, path in (("fixed time", fixed), ("max pressure", mp)):
        n, mean = mean_duration(path)
        print(f"{name:12s}: {n} trips, mean duration {mean:.1f} s")
    print(f"max pressure switched {switches} times")


if __name__ == "__main__":
    main()
