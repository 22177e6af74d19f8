"""The change counting of tools/sumo/lane_change_reasons.py (docs/sumo.md), on observations
whose changes are known by hand."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools" / "sumo"))
import lane_change_reasons as lcr  # noqa: E402

COOP = ["left", "cooperative", "blocked by left follower"]
URGENT = ["right", "strategic", "urgent"]


def states(left, right):
    """The state towards each direction; a vehicle that did not change is never asked."""
    return lambda d: left if d == "L" else right


def never(d):
    raise AssertionError(f"state towards {d} asked without a change")


def test_lane_index_follows_the_last_underscore():
    assert lcr.split_lane("53[1][0]_1") == ("53[1][0]", 1)
    assert lcr.split_lane(":45_0_1") == (":45_0", 1)


def test_changes_on_an_edge_count_under_the_state_towards_their_direction():
    c = lcr.ChangeCounter()
    c.observe("a", "56a_0", never)
    c.observe("a", "56a_1", states(COOP, URGENT))  # to the left, cooperative (the blocking word dropped)
    c.observe("a", "56a_0", states(COOP, URGENT))  # back to the right: the right state counts
    c.observe("a", "56b_0", never)         # next edge, same index: no change
    c.observe("a", "56b_0", never)         # standing still on its lane: no change
    assert c.rows() == [("56a", "L", "left, cooperative", 1), ("56a", "R", "right, strategic, urgent", 1)]


def test_a_change_as_it_enters_is_against_the_lane_its_junction_lane_leads_into():
    c = lcr.ChangeCounter({":45_0_0": "56a_0", ":45_0_1": "56a_1"})
    c.observe("a", ":45_0_0", never)
    c.observe("a", "56a_1", states(COOP, []))   # came through :45_0_0, which leads into 56a_0
    c.observe("b", ":45_0_1", never)
    c.observe("b", "56a_1", never)   # entered where its junction lane leads: no change
    c.observe("c", "56a_0", never)
    c.observe("c", ":56m_1_0", never)  # onto a junction lane: no change
    assert c.rows() == [("56a", "L", "left, cooperative", 1)]


def test_rows_are_most_first():
    c = lcr.ChangeCounter()
    for v in ("a", "b", "c"):
        c.observe(v, "59_0", never)
        c.observe(v, "59_1", states(["left", "speedGain"] if v == "a" else COOP, []))
    assert [r[3] for r in c.rows()] == [2, 1]
