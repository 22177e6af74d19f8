// Right of way on networks built from scenario files (net/junction.hpp): which movements
// conflict, who yields at each junction type, permissive movements at signals, and the phases
// that must be refused.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "core/diag.hpp"
#include "io/results/network_outputs.hpp"
#include "io/scenario_file.hpp"
#include "net/build.hpp"
#include "net/junction.hpp"
#include "run/from_toml.hpp"
#include "run/pipeline.hpp"

namespace psim {
namespace {

ClassTable classes() { return build_class_table(default_class_specs(), "paper-table"); }

// A four-leg crossing at c: a two-lane main street west-east both ways (links w_in, e_out,
// e_in, w_out) and a one-lane side street north-south (n_in, s_out, s_in, n_out). `node` adds
// keys to the junction's node (", type = ..."), `extra` is more TOML (demand, then signals).
std::string crossing(const std::string& node, const std::string& extra) {
  return fmt::format(R"(node = [
  {{ id = "w", x = -400, y = 0 }}, {{ id = "e", x = 400, y = 0 }},
  {{ id = "n", x = 0, y = 300 }}, {{ id = "s", x = 0, y = -300 }},
  {{ id = "c", x = 0, y = 0, radius = 10{} }},
]
link = [
  {{ id = "w_in", from = "w", to = "c", lanes = 2, speed = 14 }}, {{ id = "e_out", from = "c", to = "e", lanes = 2, speed = 14 }},
  {{ id = "e_in", from = "e", to = "c", lanes = 2, speed = 14 }}, {{ id = "w_out", from = "c", to = "w", lanes = 2, speed = 14 }},
  {{ id = "n_in", from = "n", to = "c", speed = 11 }}, {{ id = "s_out", from = "c", to = "s", speed = 11 }},
  {{ id = "s_in", from = "s", to = "c", speed = 11 }}, {{ id = "n_out", from = "c", to = "n", speed = 11 }},
]
{}
[scenario]
name = "crossing"
end = 3000
)",
                     node, extra);
}

struct Built {
  BuiltNetwork b;
  // the connection of the movement `from` -> `to` (its first lane pair, or the one from `lane`)
  ConnectionId conn(const std::string& from, const std::string& to, int lane = -1) const {
    for (LaneId l : b.net.link(b.find(from)->last).lanes)
      for (ConnectionId c : b.net.lane(l).out)
        if (b.net.lane(b.net.connection(c).to).link == b.find(to)->first && (lane < 0 || b.net.lane(l).index == lane))
          return c;
    ADD_FAILURE() << from << " -> " << to;
    return ConnectionId();
  }
  const Connection& operator()(const std::string& from, const std::string& to) const {
    return b.net.connection(conn(from, to));
  }
  bool yields(const std::string& from, const std::string& to, const std::string& foe_from,
              const std::string& foe_to) const {
    const Connection& c = (*this)(from, to);
    const ConnectionId f = conn(foe_from, foe_to);
    return std::find(c.foes.begin(), c.foes.end(), f) != c.foes.end();
  }
};

Built build(const std::string& toml) { return {build_network(parse_scenario_toml(toml, "x.toml").network)}; }

// The geometry: crossing paths and merges conflict, parallel ones and one lane's split do not.
TEST(Junction, ConflictsFollowThePaths) {
  const Built j = build(crossing(", type = \"unregulated\"", ""));
  const Network& net = j.b.net;
  auto conflict = [&](const char* a, const char* b, const char* c, const char* d, int lane_d = -1) {
    return connections_conflict(net, j.conn(a, b), j.conn(c, d, lane_d));
  };
  EXPECT_TRUE(conflict("n_in", "s_out", "w_in", "e_out"));    // crossing throughs
  EXPECT_TRUE(conflict("w_in", "n_out", "e_in", "w_out"));    // a left turn across the opposing through
  EXPECT_TRUE(conflict("n_in", "e_out", "w_in", "e_out", 1)); // a left turn into the lane of a through: a merge
  EXPECT_FALSE(conflict("n_in", "e_out", "w_in", "e_out", 0));  // the through of the other lane
  EXPECT_FALSE(conflict("w_in", "e_out", "e_in", "w_out"));   // opposing throughs
  EXPECT_FALSE(conflict("w_in", "n_out", "e_in", "s_out"));   // opposing left turns pass each other
  EXPECT_FALSE(conflict("w_in", "s_out", "e_in", "w_out"));   // a right turn and the opposing through
  EXPECT_FALSE(conflict("n_in", "s_out", "n_in", "w_out"));   // one lane that splits
}

// Priority: the main street (two lanes, faster) is major; the side street yields to it, and
// the main street's left turns yield to the opposing main-street traffic and wait inside.
TEST(Junction, PriorityNodeRanksMajorRoads) {
  const Built j = build(crossing("", ""));
  EXPECT_EQ(j("w_in", "e_out").state, 'M');
  EXPECT_TRUE(j("w_in", "e_out").foes.empty());
  EXPECT_EQ(j("n_in", "s_out").state, 'm');
  EXPECT_TRUE(j.yields("n_in", "s_out", "w_in", "e_out"));
  EXPECT_TRUE(j.yields("n_in", "s_out", "e_in", "w_out"));
  EXPECT_FALSE(j.yields("w_in", "e_out", "n_in", "s_out"));
  EXPECT_EQ(j("w_in", "n_out").state, 'm');
  EXPECT_TRUE(j.yields("w_in", "n_out", "e_in", "w_out"));
  EXPECT_GT(j("w_in", "n_out").wait, 0.0);
  // with the side street named major, the ranks turn around
  const Built k = build(crossing(", major = [\"n_in\", \"s_in\"]", ""));
  EXPECT_TRUE(k.yields("w_in", "e_out", "n_in", "s_out"));
  EXPECT_EQ(k("n_in", "s_out").state, 'M');
}

// Right before left: of two crossing throughs the one with the other on its right yields.
TEST(Junction, RightBeforeLeft) {
  const Built j = build(crossing(", type = \"right_before_left\"", ""));
  // seen from the south approach (driving north), the west approach is on the left, the east on the right
  EXPECT_TRUE(j.yields("s_in", "n_out", "e_in", "w_out"));
  EXPECT_FALSE(j.yields("s_in", "n_out", "w_in", "e_out"));
  EXPECT_TRUE(j.yields("w_in", "e_out", "s_in", "n_out"));
  EXPECT_EQ(j("s_in", "n_out").state, '=');
}

std::string demand(int main_eb, int main_wb, int side) {
  return fmt::format(R"(demand = [
  {{ from = "w_in", to = "e_out", flow = {}, end = 1800 }},
  {{ from = "e_in", to = "w_out", flow = {}, end = 1800 }},
  {{ from = "n_in", to = "s_out", flow = {}, end = 1800 }},
  {{ from = "s_in", to = "n_out", flow = {}, end = 1800 }},
]
)",
                     main_eb, main_wb, side, side);
}

double mean_waiting(const RunResult& r, const std::string& origin) {
  double sum = 0.0;
  int n = 0;
  for (const TripRecord& t : r.trips)
    if (t.origin == origin) sum += t.waiting, ++n;
  return n ? sum / n : 0.0;
}

RunResult run(const std::string& toml) { return run_scenario(toml_scenario(parse_scenario_toml(toml, "x.toml"), classes()), {}); }

// An unsignalized crossing of a two-way main street with 900 + 700 veh/h: side-street vehicles
// wait for gaps. With a critical gap of about 6.8 s (the time to cross 25 m from standstill at
// a_max = 1.5 m/s^2, 5.8 s, plus the 1 s margin) in a Poisson stream of 0.44 veh/s, Adams' mean
// delay (e^(q t_c) - q t_c - 1) / q is about 37 s; at 30 veh/h per side street (below its
// capacity) the mean waiting is tens of seconds, and the main street does not wait. The run
// ends without a collision (a collision stops a scenario run) and every trip arrives.
TEST(Junction, SideStreetWaitsForGapsInTheMainStreet) {
  const RunResult r = run(crossing("", demand(900, 700, 30)));
  EXPECT_EQ(r.arrived, r.demand);
  EXPECT_EQ(r.collisions, 0);
  const double side = 0.5 * (mean_waiting(r, "n_in") + mean_waiting(r, "s_in"));
  EXPECT_GT(side, 3.0) << "side-street mean waiting";
  EXPECT_LT(side, 120.0);
  EXPECT_LT(mean_waiting(r, "w_in"), 0.5);
  EXPECT_LT(mean_waiting(r, "e_in"), 0.5);
  // with no main-street traffic nobody waits
  const RunResult empty = run(crossing("", demand(1, 1, 120)));
  EXPECT_LT(0.5 * (mean_waiting(empty, "n_in") + mean_waiting(empty, "s_in")), 0.5);
}

// A signal whose one phase gives the main street priority and lets its left turns go
// permissively: left turners wait for gaps in the opposing through traffic.
std::string permissive_signal(int opposing) {
  return fmt::format(R"(demand = [
  {{ from = "w_in", to = "n_out", flow = 150, end = 1800 }},
  {{ from = "e_in", to = "w_out", flow = {}, end = 1800 }},
]
[[signal]]
node = "c"
[[signal.phase]]
duration = 40
green = ["w_in:sr", "e_in:sr"]
permissive = ["w_in:l", "e_in:l"]
[[signal.phase]]
duration = 20
green = ["n_in:sr", "s_in:sr"]
permissive = ["n_in:l", "s_in:l"]
)",
                     opposing);
}

TEST(Junction, PermissiveLeftYieldsToOpposingThroughs) {
  const std::string node = ", type = \"traffic_light\"";
  const RunResult busy = run(crossing(node, permissive_signal(900)));
  const RunResult quiet = run(crossing(node, permissive_signal(1)));
  EXPECT_EQ(busy.arrived, busy.demand);
  EXPECT_EQ(busy.collisions, 0);
  // left turners lose time to the opposing stream they yield to
  const GroupStats b = group_stats(busy, "w_in", "n_out"), q = group_stats(quiet, "w_in", "n_out");
  EXPECT_GT(b.all.mtt, q.all.mtt + 2.0) << "busy " << b.all.mtt << " s, quiet " << q.all.mtt << " s";
  // the permissive left is 'g' in the phase, the through 'G'
  const Built j = build(crossing(node, permissive_signal(1)));
  const Connection& left = j("w_in", "n_out");
  ASSERT_TRUE(left.stop.has_value());
  EXPECT_EQ(j.b.net.signals[left.stop->signal.index()].phases.front().state[static_cast<std::size_t>(left.stop->link_index)], 'g');
}

// All-way stop: every vehicle stops at the line before it crosses.
TEST(Junction, AllwayStopMakesEveryoneStop) {
  const RunResult r = run(crossing(", type = \"allway_stop\"", demand(200, 200, 100)));
  EXPECT_EQ(r.arrived, r.demand);
  for (const TripRecord& t : r.trips) EXPECT_GE(t.stops, 1) << t.trip;
}

// Bad phases and movements name the place, the phase and both movements.
int line_of(const std::string& text, const std::string& needle) {
  const std::size_t p = text.find(needle);
  return p == std::string::npos ? -1 : static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(p), '\n')) + 1;
}

void expect_error(const std::string& toml, const std::string& part, const std::string& at) {
  try {
    run(toml);
    FAIL() << "no error for " << part;
  } catch (const InputError& e) {
    bool found = false;
    for (const Diagnostic& d : e.diagnostics()) {
      if (d.message.find(part) == std::string::npos) continue;
      found = true;
      EXPECT_EQ(d.file, "x.toml");
      EXPECT_EQ(d.line, line_of(toml, at)) << d.message;
    }
    EXPECT_TRUE(found) << part << " in: " << e.what();
  }
}

TEST(Junction, ConflictingPriorityAndUnknownDirectionsAreRefused) {
  const std::string tl = ", type = \"traffic_light\"";
  const std::string phases = "\n[[signal]]\nnode = \"c\"\n[[signal.phase]]\nduration = 30\ngreen = [\"w_in\", \"e_in\", \"n_in\"]\n"
                             "[[signal.phase]]\nduration = 30\ngreen = [\"s_in\"]\n";
  const std::string both = crossing(tl, phases);
  expect_error(both, "priority to both 'w_in:s' and 'n_in:s'", "[[signal.phase]]");
  const std::string typo = crossing(tl, "\n[[signal]]\nnode = \"c\"\n[[signal.phase]]\nduration = 30\ngreen = [\"w_in:sx\"]\n");
  expect_error(typo, "movement 'w_in:sx' has the direction 'sx'", "[[signal.phase]]");
  const std::string bad_type = crossing(", type = \"roundabout\"", "");
  expect_error(bad_type, "unknown node type 'roundabout'", "id = \"c\"");
}

}  // namespace
}  // namespace psim
