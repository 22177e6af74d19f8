// Network scenarios on small hand-built networks (docs/scenarios.md): a signalized junction with a
// left-turn pocket, the yellow rule, MOBIL's rules, shortest routes on a grid, and bad
// scenario files that must name the place of the problem.
#include <gtest/gtest.h>

#include <cmath>
#include <fmt/format.h>
#include <pugixml.hpp>

#include "core/diag.hpp"
#include "io/results/network_outputs.hpp"
#include "run/from_toml.hpp"
#include "run/pipeline.hpp"
#include "io/scenario_file.hpp"
#include "model/lane_change/mobil.hpp"
#include "net/build.hpp"
#include "net/routing.hpp"

namespace psim {
namespace {

const std::string kJunction = std::string(PSIM_SOURCE_DIR) + "/tests/data/networks/junction.toml";

ClassTable default_classes() { return build_class_table(default_class_specs(), "paper-table"); }

RunResult run_network(const ScenarioSpec& spec, const ClassTable& classes, const RunOptions& opt = {}) {
  return run_scenario(toml_scenario(spec, classes), opt);
}

// Every trip of the junction (left turns from the pocket included) arrives, and the
// vehicles' counts add up; lane changes were needed to reach the pocket.
TEST(Network, JunctionScenarioConservesAndDelivers) {
  const ScenarioSpec spec = read_scenario_file(kJunction);
  const RunResult r = run_network(spec, default_classes());
  EXPECT_GT(r.demand, 200u);
  EXPECT_EQ(r.inserted, r.demand);
  EXPECT_EQ(r.arrived, r.inserted);
  EXPECT_EQ(r.in_network + r.waiting + r.not_yet_due, 0u);
  EXPECT_GT(r.lane_changes, 0);
  int left = 0;
  for (const TripRecord& t : r.trips)
    if (t.destination == "n_out" && t.origin == "w_in") ++left;
  EXPECT_GT(left, 5);
  // the detector on lane 0 of e_out counts some, not more, of the trips that end there
  int to_east = 0;
  for (const TripRecord& t : r.trips) to_east += t.destination == "e_out";
  ASSERT_EQ(r.detector_ids, std::vector<std::string>{"east_exit"});
  EXPECT_GT(r.crossings.size(), 0u);
  EXPECT_LE(r.crossings.size(), static_cast<std::size_t>(to_east));

  // tripinfo.xml: one <tripinfo> per arrived trip with SUMO's attributes, durations to 0.01 s
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(tripinfo_xml(r).c_str()));
  std::size_t n = 0;
  double sum_xml = 0.0, sum_csv = 0.0;
  for (pugi::xml_node e : doc.child("tripinfos").children("tripinfo")) {
    for (const char* a : {"id", "depart", "departLane", "departDelay", "arrival", "arrivalLane", "duration",
                          "routeLength", "waitingTime", "timeLoss", "vType"})
      EXPECT_TRUE(e.attribute(a)) << a;
    sum_xml += e.attribute("duration").as_double();
    ++n;
  }
  for (const TripRecord& t : r.trips) sum_csv += t.travel_time;
  EXPECT_EQ(n, r.arrived);
  EXPECT_NEAR(sum_xml, sum_csv, 0.005 * static_cast<double>(n));
  // free-flow bound: 1000 m at 15 m/s and the junction lane take at least 66 s
  const GroupStats g = group_stats(r, "w_in", "e_out");
  EXPECT_GT(g.all.mtt, (490.0 + 20.0 + 490.0 - 5.0) / 15.0);
}

// Two vehicles meet a signal that turns yellow at t = 0 (then red): the one that cannot stop
// at b before the line goes, the one that can stops with its front at the line.
TEST(Network, YellowRuleStopsOnlyWhoCanStopAtB) {
  const ClassTable classes = default_classes();
  const double b = kinematics(classes[ClassId(0)].model).b;
  for (const bool fast : {true, false}) {
    Network net;
    const LaneId in = net.add_lane(net.add_link("in"), 300.0, 20.0);
    const LaneId out = net.add_lane(net.add_link("out"), 300.0, 20.0);
    const SignalId s = net.add_signal({"tl", 0.0, {{3.0, "y"}, {60.0, "r"}}});
    net.connect(in, out, 's', StopLine{s, 0});
    net.add_detector("line", out, 0.0);
    Engine w(net, classes, SimConfig::with_dt(0.05));
    const double v = 15.0;
    const double dist = fast ? 0.5 * v * v / (2.0 * b) : 2.0 * v * v / (2.0 * b);
    w.add_vehicle(ClassId(0), in, 300.0 - dist, v);
    w.run(20 * 30);
    if (fast) {
      EXPECT_EQ(w.crossings().size(), 1u) << "dist " << dist;
    } else {
      EXPECT_TRUE(w.crossings().empty());
      EXPECT_NEAR(w.vehicles().x[0], 300.0, 0.5);
      EXPECT_LE(w.vehicles().x[0], 300.0);
    }
  }
}

// MOBIL (Treiber and Kesting, eq. 14.4 and 14.5) on hand-computed accelerations.
TEST(Mobil, IncentiveAndSafety) {
  MobilParams p;  // politeness 0.2, threshold 0.1, b_safe 4
  LaneChangeAccels a;
  a.self_now = -1.0;
  a.self_after = 0.5;  // own gain 1.5
  a.new_follower_now = 0.0;
  a.new_follower_after = -1.0;  // imposes 1.0 on the new follower
  a.old_follower_now = -0.5;
  a.old_follower_after = 0.0;  // frees the old one by 0.5
  EXPECT_NEAR(mobil_advantage(p, a), 1.5 + 0.2 * (-1.0 + 0.5) - 0.1, 1e-12);
  EXPECT_TRUE(mobil_safe(p, a));
  a.new_follower_after = -4.5;  // beyond b_safe
  EXPECT_FALSE(mobil_safe(p, a));
  p.politeness = 1.0;
  a.new_follower_after = -3.0;  // an altruist does not take a gain of 1.5 that costs others 2.5
  EXPECT_LT(mobil_advantage(p, a), 0.0);
  EXPECT_TRUE(mobil_safe(p, a));
}

// A 3 x 3 grid of 200 m blocks, two-way links: the shortest route from one corner to the
// opposite one has 4 links, and one-way streets change it.
NetworkSpec grid(bool one_way_middle) {
  NetworkSpec s;
  s.file = "grid";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.nodes.push_back({fmt::format("n{}{}", i, j), 200.0 * i, 200.0 * j, NodeKind::kPriority, {}, 0.0, 0});
  auto link = [&](int i, int j, int k, int l) {
    s.links.push_back({fmt::format("l{}{}_{}{}", i, j, k, l), fmt::format("n{}{}", i, j), fmt::format("n{}{}", k, l), 1,
                       10.0, -1.0, 0, 0.0, 0});
  };
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      if (i + 1 < 3) link(i, j, i + 1, j), link(i + 1, j, i, j);
      if (j + 1 < 3 && !(one_way_middle && i == 1)) link(i, j, i, j + 1), link(i, j + 1, i, j);
    }
  return s;
}

TEST(Routing, ShortestRouteOnAGrid) {
  const BuiltNetwork b = build_network(grid(false));
  const Router r(b.net);
  const Route rt = r.shortest(b.find("l00_10")->first, b.find("l21_22")->last);
  ASSERT_EQ(rt.links.size(), 4u);  // 00-10-20-21-22 or an equal-cost alternative
  double length = 0.0;
  for (LinkId l : rt.links) length += b.net.link_length(l);
  EXPECT_DOUBLE_EQ(length, 800.0);
  EXPECT_EQ(b.net.link(rt.links.front()).id, "l00_10");
  EXPECT_EQ(b.net.link(rt.links.back()).id, "l21_22");
  // every consecutive pair is joined by a connection, so the plan exists
  EXPECT_NO_THROW(plan_route(b.net, rt));
}

// A route over links of one lane each is planned position by position without an index: each
// position holds its lane's connection onto the next link of the route (none at the last), and
// the lane's run is what is left of the route from its start, junction lanes included.
TEST(Routing, APlanOverLinksOfOneLaneNeedsNoIndex) {
  const BuiltNetwork b = build_network(grid(false));
  const Router r(b.net);
  const Route rt = r.shortest(b.find("l00_10")->first, b.find("l21_22")->last);
  const RoutePlan plan = plan_route(b.net, rt);
  ASSERT_EQ(plan.size(), rt.links.size());
  EXPECT_EQ(plan.width, 1u);
  EXPECT_TRUE(plan.first.empty());
  EXPECT_EQ(plan.lanes.size(), rt.links.size());
  double left = 0.0;  // the route from position p's lane start
  for (std::size_t p = rt.links.size(); p-- > 0;) {
    const LaneId lane = b.net.link(rt.links[p]).lanes.front();
    ASSERT_EQ(plan.at(p).size(), 1u);
    const LanePlan& lp = plan.at(p)[0];
    if (p + 1 == rt.links.size()) {
      EXPECT_FALSE(lp.conn.valid());
    } else {
      ASSERT_TRUE(lp.conn.valid());
      const Connection& c = b.net.connection(lp.conn);
      EXPECT_EQ(c.from, lane);
      EXPECT_EQ(b.net.lane(c.to).link, rt.links[p + 1]);
      if (c.via.valid()) left += b.net.lane(c.via).length;
    }
    left += b.net.lane(lane).length;
    EXPECT_DOUBLE_EQ(lp.run, left) << "position " << p;
  }
  EXPECT_DOUBLE_EQ(plan.length, left);
}

TEST(Routing, UnreachableDestinationIsEmpty) {
  NetworkSpec s = grid(false);
  s.nodes.push_back({"island", 1000.0, 1000.0, NodeKind::kPriority, {}, 0.0, 0});
  s.nodes.push_back({"island2", 1200.0, 1000.0, NodeKind::kPriority, {}, 0.0, 0});
  s.links.push_back({"iso", "island", "island2", 1, 10.0, -1.0, 0, 0.0, 0});
  const BuiltNetwork b = build_network(s);
  EXPECT_TRUE(Router(b.net).shortest(b.find("l00_10")->first, b.find("iso")->last).links.empty());
}

Route route_of(std::vector<LinkId> links) {
  Route r;
  r.links = std::move(links);
  return r;
}

// Free-flow times as the router defines them (docs/scenarios.md): a lane at its speed limit, a
// link at its fastest lane.
double lane_time(const Network& net, LaneId l) { return net.lane(l).length / net.lane(l).speed_limit; }
double link_time(const Network& net, LinkId k) {
  double best = INFINITY;
  for (LaneId l : net.link(k).lanes) best = std::min(best, lane_time(net, l));
  return best;
}

// A route's free-flow cost: each link and each junction lane between two links at its time.
double route_cost(const Network& net, const Route& rt) {
  double cost = link_time(net, rt.links.front());
  for (std::size_t p = 1; p < rt.links.size(); ++p) {
    double via = INFINITY;
    for (const Connection& c : net.connections)
      if (net.lane(c.from).link == rt.links[p - 1] && net.lane(c.to).link == rt.links[p])
        via = std::min(via, c.via.valid() ? lane_time(net, c.via) : 0.0);
    cost += via + link_time(net, rt.links[p]);
  }
  return cost;
}

// A size x size grid of two-way links of one lane: junction (i, j) at xy(i, j), the two links
// between it and each neighbour (i + 1, j) and (i, j + 1) at speed(i, j) m/s.
template <class Xy, class Speed>
NetworkSpec two_way_grid(int size, Xy xy, Speed speed) {
  NetworkSpec s;
  s.file = "grid";
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j) {
      const auto [x, y] = xy(i, j);
      s.nodes.push_back({fmt::format("n{}{}", i, j), x, y, NodeKind::kPriority, {}, 0.0, 0});
    }
  for (int i = 0; i < size; ++i)
    for (int j = 0; j < size; ++j)
      for (auto [k, l] : {std::pair{i + 1, j}, std::pair{i, j + 1}})
        if (k < size && l < size) {
          s.links.push_back({fmt::format("l{}{}_{}{}", i, j, k, l), fmt::format("n{}{}", i, j),
                             fmt::format("n{}{}", k, l), 1, speed(i, j), -1.0, 0, 0.0, 0});
          s.links.push_back({fmt::format("l{}{}_{}{}", k, l, i, j), fmt::format("n{}{}", k, l),
                             fmt::format("n{}{}", i, j), 1, speed(i, j), -1.0, 0, 0.0, 0});
        }
  return s;
}

// Many trips routed at once (one search per origin, origins on threads) get the routes that
// routing each alone gives, for any thread count, and each is as cheap as the cheapest route
// found by relaxing every connection until nothing changes (Bellman and Ford).
TEST(Routing, ManyTripsAtOnceAreRoutedAsOneByOne) {
  // blocks of unequal lengths, so that most routes are unique
  NetworkSpec s = two_way_grid(
      4,
      [](int i, int j) {
        return std::pair{200.0 * i + 37.0 * ((i * j) % 3), 200.0 * j + 23.0 * (i % 2)};
      },
      [](int i, int j) { return 10.0 + i + j; });
  s.nodes.push_back({"island", 2000.0, 2000.0, NodeKind::kPriority, {}, 0.0, 0});
  s.nodes.push_back({"island2", 2200.0, 2000.0, NodeKind::kPriority, {}, 0.0, 0});
  s.links.push_back({"iso", "island", "island2", 1, 10.0, -1.0, 0, 0.0, 0});
  const BuiltNetwork b = build_network(s);
  const Network& net = b.net;
  std::vector<LinkId> links;
  for (std::size_t k = 0; k < net.links.size(); ++k)
    if (!net.links[k].internal) links.push_back(LinkId(static_cast<int>(k)));
  // every ordered pair, some twice, the island among them
  std::vector<std::pair<LinkId, LinkId>> trips;
  for (LinkId a : links)
    for (LinkId z : links) trips.emplace_back(a, z);
  trips.push_back(trips[5]);
  trips.push_back(trips[0]);
  const Router router(net);

  // the cheapest cost from each link's start to each link's end, by Bellman and Ford
  const std::size_t n = net.links.size();
  std::vector<std::vector<double>> hop(n, std::vector<double>(n, INFINITY));  // from the end of u to the end of v
  for (LinkId u : links)
    for (LinkId v : links)
      if (u != v) hop[u.index()][v.index()] = route_cost(net, route_of({u, v})) - route_cost(net, route_of({u}));
  std::vector<std::vector<double>> best(n, std::vector<double>(n, INFINITY));
  for (LinkId a : links) {
    auto& d = best[a.index()];
    d[a.index()] = route_cost(net, route_of({a}));
    for (bool changed = true; changed;) {
      changed = false;
      for (LinkId u : links)
        for (LinkId v : links)
          if (d[u.index()] + hop[u.index()][v.index()] < d[v.index()] - 1e-9) {
            d[v.index()] = d[u.index()] + hop[u.index()][v.index()];
            changed = true;
          }
    }
  }

  std::vector<Route> alone;
  for (const auto& [a, z] : trips) alone.push_back(router.shortest(a, z));
  int unreachable = 0;
  for (std::size_t k = 0; k < trips.size(); ++k) {
    const auto& [a, z] = trips[k];
    const double cheapest = best[a.index()][z.index()];
    if (!std::isfinite(cheapest)) {
      EXPECT_TRUE(alone[k].links.empty());
      ++unreachable;
      continue;
    }
    ASSERT_FALSE(alone[k].links.empty());
    EXPECT_EQ(alone[k].links.front(), a);
    EXPECT_EQ(alone[k].links.back(), z);
    EXPECT_NEAR(route_cost(net, alone[k]), cheapest, 1e-9) << net.link(a).id << " -> " << net.link(z).id;
  }
  EXPECT_EQ(unreachable, 2 * static_cast<int>(links.size()) - 2);  // to and from the island
  for (int threads : {1, 2, 7}) {
    const std::vector<Route> many = router.shortest(trips, threads);
    ASSERT_EQ(many.size(), trips.size());
    for (std::size_t k = 0; k < trips.size(); ++k)
      EXPECT_EQ(many[k].links, alone[k].links) << "trip " << k << ", " << threads << " threads";
  }
}

// Of routes of equal cost, the router takes at each link the predecessor of the lowest index
// among those on a cheapest route to it (routing.hpp). On a grid of equal blocks nearly every
// trip has many such routes; the reference below finds the costs by the same sums in another
// search (settling the cheapest link left, by a scan) and walks back by that rule.
TEST(Routing, EqualCostRoutesGoThroughTheLowerLinkIndex) {
  const BuiltNetwork b = build_network(two_way_grid(
      4,
      [](int i, int j) {
        return std::pair{200.0 * i, 200.0 * j};
      },
      [](int, int) { return 10.0; }));
  const Network& net = b.net;
  const std::size_t n = net.links.size();
  std::vector<double> own(n);
  for (std::size_t k = 0; k < n; ++k) own[k] = link_time(net, LinkId(static_cast<int>(k)));
  std::vector<std::vector<double>> arc(n, std::vector<double>(n, INFINITY));  // junction lane + next link
  for (const Connection& c : net.connections) {
    const std::size_t u = net.lane(c.from).link.index(), v = net.lane(c.to).link.index();
    if (net.links[u].internal || net.links[v].internal) continue;
    arc[u][v] = std::min(arc[u][v], (c.via.valid() ? lane_time(net, c.via) : 0.0) + own[v]);
  }
  std::vector<LinkId> links;
  for (std::size_t k = 0; k < n; ++k)
    if (!net.links[k].internal) links.push_back(LinkId(static_cast<int>(k)));
  std::vector<std::pair<LinkId, LinkId>> trips;
  for (LinkId a : links)
    for (LinkId z : links) trips.emplace_back(a, z);
  const Router router(net);
  const std::vector<Route> routes = router.shortest(trips, 2);
  int with_ties = 0;
  for (std::size_t t = 0; t < trips.size(); ++t) {
    const auto [a, z] = trips[t];
    std::vector<double> d(n, INFINITY);
    std::vector<char> done(n, 0);
    d[a.index()] = own[a.index()];
    for (;;) {
      std::size_t u = n;
      for (LinkId k : links)
        if (!done[k.index()] && std::isfinite(d[k.index()]) && (u == n || d[k.index()] < d[u])) u = k.index();
      if (u == n) break;
      done[u] = 1;
      for (LinkId v : links) d[v.index()] = std::min(d[v.index()], d[u] + arc[u][v.index()]);
    }
    ASSERT_TRUE(std::isfinite(d[z.index()]));
    std::vector<LinkId> expected{z};
    for (std::size_t v = z.index(); v != a.index();) {
      int tight = 0;
      std::size_t first = n;
      for (LinkId u : links)
        if (std::isfinite(d[u.index()]) && d[u.index()] + arc[u.index()][v] == d[v]) {
          ++tight;
          if (first == n) first = u.index();
        }
      ASSERT_GT(tight, 0);
      if (tight > 1) ++with_ties;
      v = first;
      expected.insert(expected.begin(), LinkId(static_cast<int>(v)));
    }
    EXPECT_EQ(routes[t].links, expected) << net.link(a).id << " -> " << net.link(z).id;
  }
  EXPECT_GT(with_ties, 100);  // the rule was put to the test
}

// Bad scenario files: an error names the file and the line of the problem.
void expect_error(const std::string& toml, int line, const std::string& part) {
  try {
    const ScenarioSpec s = parse_scenario_toml(toml, "bad.toml");
    run_network(s, default_classes());
    FAIL() << "no error for: " << part;
  } catch (const InputError& e) {
    const Diagnostic& d = e.diagnostics().front();
    EXPECT_EQ(d.file, "bad.toml");
    EXPECT_EQ(d.line, line) << d.message;
    EXPECT_NE(d.message.find(part), std::string::npos) << d.message;
  }
}

const char* kTwoNodes = R"(node = [
  { id = "a", x = 0, y = 0 },
  { id = "b", x = 500, y = 0, type = "traffic_light" },
  { id = "c", x = 1000, y = 0 },
]
)";

TEST(ScenarioFile, BadInputNamesThePlace) {
  const std::string base = kTwoNodes;
  const std::string sig = "\n[[signal]]\nnode = \"b\"\nphase = [ { duration = 30, state = \"G\" } ]\n";
  // a link to a node that does not exist (line 7)
  expect_error(base + "link = [\n  { id = \"ab\", from = \"a\", to = \"x\" },\n]\n" + sig, 7, "node 'x'");
  // a phase string of the wrong length (line 13: the phase)
  expect_error(base + "link = [\n  { id = \"ab\", from = \"a\", to = \"b\" },\n  { id = \"bc\", from = \"b\", to = \"c\" },\n]\n"
                      "\n[[signal]]\nnode = \"b\"\nphase = [ { duration = 30, state = \"GG\" } ]\n",
               13, "has 2 characters");
  // a negative length (line 7)
  expect_error(base + "link = [\n  { id = \"ab\", from = \"a\", to = \"b\", length = -5 },\n]\n" + sig, 7, "length -5");
  // an unreachable destination (line 11): nothing leads from c back to a
  expect_error(base + "link = [\n  { id = \"ab\", from = \"a\", to = \"b\" },\n  { id = \"bc\", from = \"b\", to = \"c\" },\n]\n"
                      "demand = [\n  { from = \"bc\", to = \"ab\", flow = 100 },\n]\n" + sig,
               11, "cannot be reached");
}

}  // namespace
}  // namespace psim

namespace psim {
namespace {

// One vehicle on a 200 m lane blocked by an obstacle (its front at 150 m, 5 m long), with a
// gridlock time of 20 s.
struct DeadEnd {
  ClassTable classes = default_classes();
  Network net;
  LaneId lane = net.add_lane(net.add_link("dead_end"), 200.0, 15.0);
  SimConfig cfg = SimConfig::with_dt(0.05);
  explicit DeadEnd(bool teleport) {
    net.add_obstacle(lane, 150.0, 5.0);
    cfg.gridlock_time = 20.0;
    cfg.teleport = teleport;
  }
};

// A vehicle standing behind a permanent obstacle for longer than gridlock_time stops the
// run, and the message says where.
TEST(Network, GridlockIsReportedWithItsPlace) {
  DeadEnd d(false);
  Engine w(d.net, d.classes, d.cfg);
  w.add_vehicle(ClassId(0), d.lane, 10.0, 10.0);
  try {
    w.run(20 * 120);
    FAIL() << "no gridlock reported";
  } catch (const Gridlock& g) {
    const std::string m = g.what();
    EXPECT_NE(m.find("lane 'dead_end_0'"), std::string::npos) << m;
    EXPECT_NE(m.find("stood for 20 s"), std::string::npos) << m;
  }
}

// With teleports on (SUMO's time-to-teleport), the same vehicle is teleported once it has stood
// for gridlock_time, and the event says where it stood, for how long and what held it: the
// obstacle, whose tail (150 - 5 = 145 m) is its front plus its gap. Having no route, it leaves
// at the end of its lane.
TEST(Network, ATeleportIsRecordedWithItsPlace) {
  DeadEnd d(true);
  Engine w(d.net, d.classes, d.cfg);
  w.add_vehicle(ClassId(0), d.lane, 10.0, 10.0);
  w.run(20 * 60);
  ASSERT_EQ(w.teleport_events().size(), 1u);
  const TeleportEvent& t = w.teleport_events().front();
  EXPECT_EQ(t.lane.value, d.lane.value);
  EXPECT_NEAR(t.waited, 20.0, 1e-9);
  EXPECT_FALSE(t.leader.valid());  // held by the obstacle, not a vehicle
  EXPECT_NEAR(t.pos + t.gap, 145.0, 1e-6);  // its front plus its gap: the obstacle's tail
  EXPECT_LT(t.gap, 5.0);
  EXPECT_GT(t.t, 20.0);
  EXPECT_EQ(w.arrived(), 1u);
}

// One left-turner enters the junction's west approach (2 lanes) on the rightmost lane: only the
// leftmost lane widens into the pocket, so it must change lanes once (mandatory), and it does,
// then turns from the pocket.
TEST(Network, LeftTurnerReachesThePocket) {
  ScenarioSpec spec = read_scenario_file(kJunction);
  spec.demand.clear();
  DemandSpec d;
  d.route = {"w_in", "n_out"};
  d.flow = 3600.0;
  d.begin = 0.0;
  d.end = 1.5;  // one or two vehicles
  spec.demand.push_back(d);
  const Scenario scn = toml_scenario(spec, default_classes());  // the engine keeps references
  Engine w(scn.net, scn.classes, scn.config);
  for (const Route& rt : scn.routes) w.add_route(rt);
  ASSERT_FALSE(scn.vehicles.empty());
  const LaneId rightmost = scn.net.link(scn.find_link("w_in")->first).lanes.front();
  Departure first = scn.vehicles[0].departure;
  first.cls = ClassId(0);
  first.lane = rightmost;
  w.schedule(first);
  bool in_pocket = false;
  const LaneId pocket = scn.net.link(scn.find_link("w_in")->last).lanes.back();
  for (int s = 0; s < 20 * 200 && w.arrived() == 0; ++s) {
    w.step();
    if (w.inserted() > 0 && w.vehicles().lane[0] == pocket) in_pocket = true;
  }
  EXPECT_TRUE(in_pocket);
  EXPECT_EQ(w.arrived(), 1u);
  EXPECT_EQ(w.lane_changes(), 1);
}

}  // namespace
}  // namespace psim

namespace psim {
namespace {

// A demand seed gives the same run every time, and another seed other draws.
TEST(Network, EqualSeedsEqualRunsOtherSeedsOtherDraws) {
  ScenarioSpec spec = read_scenario_file(kJunction);
  auto trips_of = [&](std::uint64_t seed) {
    spec.seed = seed;
    return trips_csv(run_network(spec, default_classes()));
  };
  const std::string a = trips_of(5), b = trips_of(5), c = trips_of(6);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

// A demand row's class distribution (ordinary 50 / acc 25 / cacc 25, and a truck class of its
// own length), and a run's mix of equipped classes: the shares come out, the run inserts the
// trucks as trucks, and equipment is nested across shares for every class (a vehicle equipped
// at 25 % has the same class at 50 %).
TEST(Network, ClassMixesAreDrawnPerVehicleAndNested) {
  ScenarioSpec spec = read_scenario_file(kJunction);
  for (DemandSpec& d : spec.demand) d.end = 3600, d.flow *= 3;
  spec.end = 7200;
  spec.demand.front().classes = {{"ordinary", 45}, {"truck", 5}, {"acc", 25}, {"cacc", 25}};
  std::vector<VehicleClassSpec> specs = default_class_specs();
  specs.push_back({"truck", "T", "iidm-paper", {{"tau", 2.5}, {"g_min", 5.0}, {"a_max", 0.8}}, 12.0, false, "", false});
  const ClassTable classes = build_class_table(specs, "paper-table");
  const Scenario s = toml_scenario(spec, classes);
  const std::vector<ClassChoice> row = vehicle_classes(s, {});
  std::map<std::string, int> n;
  int in_row = 0;
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    if (s.vehicles[k].mix == 0) continue;  // the other rows: the scenario's own mix
    ++in_row;
    ++n[classes[row[k].cls].name];
    EXPECT_EQ(row[k].equipped, classes[row[k].cls].equipped);
  }
  ASSERT_GT(in_row, 1000);
  EXPECT_NEAR(n["ordinary"] / double(in_row), 0.45, 0.04);
  EXPECT_NEAR(n["truck"] / double(in_row), 0.05, 0.02);
  EXPECT_NEAR(n["acc"] / double(in_row), 0.25, 0.04);
  EXPECT_NEAR(n["cacc"] / double(in_row), 0.25, 0.04);
  const RunResult r = run_scenario(s, {});
  for (const auto& [name, count] : r.class_counts)
    if (name == "truck") {
      EXPECT_GT(count, 0);
      EXPECT_LE(count, n["truck"]);
    }
  // the scenario's own rows at 25 % and 50 % of a mix of ACC and CACC
  const std::vector<ClassShare> mix = parse_class_shares("acc=1,cacc=1", classes, "test");
  const std::vector<ClassChoice> at25 = vehicle_classes(s, {25.0, mix, "acc=1,cacc=1"});
  const std::vector<ClassChoice> at50 = vehicle_classes(s, {50.0, mix, "acc=1,cacc=1"});
  int equipped25 = 0, equipped50 = 0, own = 0;
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    if (s.vehicles[k].mix != 0) continue;
    ++own;
    equipped25 += at25[k].equipped;
    equipped50 += at50[k].equipped;
    if (at25[k].equipped) {
      EXPECT_TRUE(at50[k].equipped) << k;
      EXPECT_EQ(at50[k].cls, at25[k].cls) << k;
    }
  }
  EXPECT_NEAR(equipped25 / double(own), 0.25, 0.04);
  EXPECT_NEAR(equipped50 / double(own), 0.50, 0.04);
}

}  // namespace
}  // namespace psim
