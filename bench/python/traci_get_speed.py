#!/usr/bin/env python3
"""A TraCI loop that reads every vehicle's speed every step, on SUMO's socket TraCI or on
platoonsim.traci, the comparison docs/performance.md reports:

    PYTHONPATH=build/python SUMO_HOME=/usr/share/sumo /usr/bin/python3 bench/python/traci_get_speed.py \
        CONFIG.sumocfg --impl platoonsim|sumo [--end S]

The same script, the same calls (traci.start, simulation.getMinExpectedNumber, simulationStep,
vehicle.getIDList, vehicle.getSpeed) on both; time them side by side (alternating, whole
processes, e.g. with /usr/bin/time -v). Prints
the steps, the getSpeed calls, their speed sum (so that nothing is optimized away) and the wall
time of the loop and of the whole run."""
import argparse
import os
import sys
import time


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("config", help="a SUMO configuration (.sumocfg)")
    p.add_argument("--impl", choices=("platoonsim", "sumo"), required=True)
    p.add_argument("--end", type=float, default=None, help="end of the run, s (default: the configuration's)")
    a = p.parse_args()
    start = time.perf_counter()
    if a.impl == "sumo":
        sys.path.append(os.path.join(os.environ.get("SUMO_HOME", "/usr/share/sumo"), "tools"))
        import traci
    else:
        import platoonsim.traci as traci
    cmd = ["sumo", "-c", a.config, "--no-step-log", "true"]
    if a.end is not None:
        cmd += ["--end", str(a.end)]
    traci.start(cmd)
    loop = time.perf_counter()
    steps = calls = 0
    total = 0.0
    while traci.simulation.getMinExpectedNumber() > 0 and (a.end is None or traci.simulation.getTime() < a.end):
        traci.simulationStep()
        steps += 1
        for v in traci.vehicle.getIDList():
            total += traci.vehicle.getSpeed(v)
            calls += 1
    loop = time.perf_counter() - loop
    traci.close()
    print(f"{a.impl}: {steps} steps, {calls} getSpeed calls, speed sum {total:.6g}, loop {loop:.2f} s, "
          f"run {time.perf_counter() - start:.2f} s")


if __name__ == "__main__":
    main()
