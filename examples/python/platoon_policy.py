"""A platoon policy of one's own on the embedded 13-signal arterial (docs/platoons.md): platoons
of at most --cap vehicles. After each step, the member at place cap+1 of a longer platoon is told
to leave (it heads the vehicles behind it) and to hold off joining for --hold s. A join merges two
platoons whole, so one that exceeds the cap twice over is cut again at the next step. The run is compared
with the built-in rules (platoons of up to max_size) on the same demand.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/platoon_policy.py [--cap 4] [--share 60]
"""
import argparse

import platoonsim


def run(share, cap=None, hold=20.0, end=None):
    """Mean trip duration (s) by class, the largest platoon left after each step (and the
    policy's requests), and the leave requests made."""
    largest, requests = 0, 0
    with platoonsim.Simulation("arterial", share=share, equipped="cacc", platoons=True, end=end) as sim:
        while not sim.done:
            sim.step()
            if cap is not None:
                for members in sim.platoons(min_size=cap + 1).values():
                    sim.platoon_leave(members[cap], hold=hold)
                    requests += 1
            largest = max([largest, *sim.platoon_sizes(min_size=2).values()])
    by_class = {}
    for t in sim.result.trips:
        by_class.setdefault(t["class"], []).append(t["duration"])
    return {c: sum(d) / len(d) for c, d in by_class.items()}, largest, requests


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--cap", type=int, default=4, help="largest platoon the policy allows (default 4)")
    ap.add_argument("--share", type=float, default=60.0, help="percent CACC (default 60)")
    ap.add_argument("--hold", type=float, default=20.0, help="s a vehicle told to leave does not join (default 20)")
    ap.add_argument("--end", type=float, default=None, help="end of the run, s (default: the scenario's)")
    a = ap.parse_args()
    for name, cap in (("built-in rules", None), (f"cap {a.cap}", a.cap)):
        means, largest, requests = run(a.share, cap, a.hold, a.end)
        classes = ", ".join(f"{c} {m:.1f} s" for c, m in sorted(means.items()))
        print(f"{name:15s}: mean duration {classes}; largest platoon {largest}; {requests} leave requests")


if __name__ == "__main__":
    main()
