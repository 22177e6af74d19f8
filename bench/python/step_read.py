#!/usr/bin/env python3
"""Steps a scenario from Python and reads every vehicle's speed and position each step, the
cost that docs/performance.md compares with `platoonsim run` on the same scenario:

    PYTHONPATH=build/python /usr/bin/python3 bench/python/step_read.py SCENARIO [--no-read]

Prints the simulated time, the steps and the sum of the speeds read (so that the reads are not
optimized away)."""
import argparse
import time

import numpy as np

import platoonsim


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario")
    p.add_argument("--no-read", action="store_true", help="step only")
    a = p.parse_args()
    start = time.perf_counter()
    total = 0.0
    with platoonsim.Simulation(a.scenario) as sim:
        veh = sim.vehicles
        while not sim.done:
            sim.step()
            if not a.no_read:
                on = veh.active
                total += float(np.sum(veh.speed[on])) + 1e-9 * float(np.sum(veh.position[on]))
    print(f"{sim.time:.0f} s simulated, {sim.step_count} steps, {time.perf_counter() - start:.2f} s wall, "
          f"speed sum {total:.6g}, {sim.result.summary['arrived']} arrived")


if __name__ == "__main__":
    main()
