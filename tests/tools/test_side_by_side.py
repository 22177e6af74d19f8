"""The per-edge agreement and the origin table of tools/sumo/side_by_side.py (docs/sumo.md), on
times and trips whose answer is known by hand."""
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools" / "sumo"))
import side_by_side  # noqa: E402


def test_identical_times_agree_exactly():
    times = {"a": 10.0, "b": 40.0}
    n, score, largest = side_by_side.edge_agreement(times, dict(times))
    assert n == 2 and score == 0.0
    assert sorted(e for e, _, _ in largest) == ["a", "b"]


def test_score_is_the_mean_absolute_log_ratio_over_timed_normal_edges():
    sumo = {"a": 10.0, "b": 40.0, ":j_0": 2.0, "short": 3.0, "only_sumo": 20.0}
    ours = {"a": 20.0, "b": 20.0, ":j_0": 9.0, "short": 30.0}
    n, score, largest = side_by_side.edge_agreement(sumo, ours)
    # internal edges, edges SUMO takes 5 s or less on and edges one simulator did not time are out
    assert n == 2
    assert math.isclose(score, math.log(2.0))  # a twice as slow, b twice as fast
    assert largest[0] == ("b", 40.0, 20.0) and largest[1] == ("a", 10.0, 20.0)


def test_a_faster_and_a_slower_edge_do_not_cancel():
    sumo = {"a": 100.0, "b": 100.0}
    ours = {"a": 50.0, "b": 200.0}
    _, score, _ = side_by_side.edge_agreement(sumo, ours)
    assert math.isclose(score, math.log(2.0))


def trip(origin, delay):
    return {"from": origin, "departDelay": delay}


def test_origins_are_ranked_by_the_difference_in_arrivals():
    sumo = [trip("a", 0.0)] * 10 + [trip("b", 2.0)] * 5 + [trip("c", 1.0)] * 3
    ours = [trip("a", 4.0)] * 7 + [trip("b", 2.0)] * 5 + [trip("c", 1.0)] * 4 + [trip("d", 6.0)] * 2
    rows = side_by_side.origin_differences(sumo, ours, worst=3)
    # a: 3 fewer; d: 2 more (SUMO none, so its departDelay there is NaN); c: 1 more; b: none
    assert [r[0] for r in rows] == ["a", "d", "c"]
    assert rows[0] == ("a", 10, 7, 0.0, 4.0)
    assert rows[1][1:3] == (0, 2) and math.isnan(rows[1][3]) and rows[1][4] == 6.0
    assert rows[2] == ("c", 3, 4, 1.0, 1.0)
