// The step on threads (docs/engine.md, "Threads"): the lanes are cut into parts of about equal
// vehicle counts, each part writes only its own vehicles and buffers, and the parts are merged
// in lane order; so a run gives the same numbers, bit for bit, for any number of threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>

#include "../run/sumo_config.hpp"
#include "io/sumo/net_reader.hpp"
#include "io/sumo/scenario_reader.hpp"
#include "run/from_sumo.hpp"
#include "run/load.hpp"
#include "run/pipeline.hpp"
#include "sim/engine.hpp"
#include "sim/lane_parts.hpp"

namespace psim {
namespace {

// Every vehicle's state after every step, folded into one FNV-1a digest of the bits; vehicles
// in the order of their keys and named by them (the same whether or not the slots are renumbered).
class StateDigest : public Observer {
 public:
  std::uint64_t digest = 1469598103934665603ULL;
  bool renumbered = false;  // a slot differed from its key after some step
  void after_step(const Engine& e) override {
    const VehicleTable& vt = e.vehicles();
    for (std::size_t key = 0; key < vt.size(); ++key) {
      const std::size_t n = vt.slot_of_key[key].index();
      renumbered = renumbered || n != key;
      if (!vt.active[n]) continue;
      fold(vt.x[n]);
      fold(vt.v[n]);
      fold(vt.a[n]);
      fold(vt.gap[n]);
      fold(static_cast<double>(vt.leader[n].valid() ? vt.key[vt.leader[n].index()] : -1));
      fold(static_cast<double>(vt.lane[n].value));
      fold(vt.time_loss[n]);
    }
    fold(static_cast<double>(e.collisions()));
    fold(static_cast<double>(e.teleports()));
    const auto& events = e.teleport_events();
    for (std::size_t k = teleported.size(); k < events.size(); ++k)
      teleported.push_back({events[k].step, vt.key[events[k].vehicle.index()]});
  }
  std::vector<std::pair<Step, std::int32_t>> teleported;  // (step, vehicle) of each teleport, in order

 private:
  void fold(double x) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &x, sizeof bits);
    for (int k = 0; k < 8; ++k) digest = (digest ^ ((bits >> (8 * k)) & 0xff)) * 1099511628211ULL;
  }
};

struct Outcome {
  std::uint64_t digest;
  RunResult result;
  std::vector<std::pair<Step, std::int32_t>> teleported;
  bool renumbered;
};

// renumber_every: s between two renumberings of the slots (0: none)
Outcome run_on(const Scenario& s, int threads, double end, double renumber_every = 0.0) {
  RunOptions opt;
  opt.threads = threads;
  opt.renumber_every = renumber_every;
  opt.renumber_from = 1;  // (a few hundred vehicles here)
  opt.part_vehicles = 1;  // as many parts as threads, even for a few vehicles
  opt.end = end;
  StateDigest d;
  RunResult r = run_scenario(s, opt, {&d});
  return {d.digest, std::move(r), d.teleported, d.renumbered};
}

void expect_same(const Outcome& a, const Outcome& b, const std::string& what) {
  EXPECT_EQ(a.digest, b.digest) << what;
  ASSERT_EQ(a.result.trips.size(), b.result.trips.size()) << what;
  for (std::size_t k = 0; k < a.result.trips.size(); ++k) {
    const TripRecord &x = a.result.trips[k], &y = b.result.trips[k];
    EXPECT_EQ(x.trip, y.trip) << what;
    EXPECT_EQ(x.arrival, y.arrival) << what << " trip " << x.trip;
    EXPECT_EQ(x.route_length, y.route_length) << what << " trip " << x.trip;
    EXPECT_EQ(x.time_loss, y.time_loss) << what << " trip " << x.trip;
    EXPECT_EQ(x.waiting, y.waiting) << what << " trip " << x.trip;
  }
  EXPECT_EQ(a.result.collisions, b.result.collisions) << what;
  EXPECT_EQ(a.result.lane_changes, b.result.lane_changes) << what;
  EXPECT_EQ(a.result.vehicle_updates, b.result.vehicle_updates) << what;
  EXPECT_EQ(a.teleported, b.teleported) << what;
}

TEST(Threads, TheArterialIsTheSameOnOneTwoAndSevenThreads) {
  const Scenario s = load_scenario("arterial", {});
  const Outcome one = run_on(s, 1, 900.0);
  ASSERT_GT(one.result.arrived, 100u);
  for (int threads : {2, 7}) expect_same(one, run_on(s, threads, 900.0), "arterial, threads " + std::to_string(threads));
}

TEST(Threads, ASumoNetworkWithJunctionsIsTheSameOnOneTwoAndSevenThreads) {
  // a netgenerate spider: priority junctions, internal lanes, merges, right of way
  for (double step : {1.0, 0.1}) {
    const auto cfg = test::sumo_config("threads_spider" + std::to_string(step), "spider.net.xml", "spider.rou.xml", step);
    const Scenario s = sumo_scenario(read_sumo_scenario(cfg.string()));
    const Outcome one = run_on(s, 1, -1.0);
    ASSERT_EQ(one.result.arrived, 267u);
    for (int threads : {2, 7})
      expect_same(one, run_on(s, threads, -1.0), "spider at " + std::to_string(step) + " s, threads " + std::to_string(threads));
  }
}

// The lanes are cut into parts every few steps, and at once when the threads change: a run
// that goes from seven threads to one and back between steps is the run of one thread (a cut
// of seven parts kept for one thread would leave six parts' lanes without leaders).
TEST(Threads, ARunWhoseThreadsChangeBetweenStepsIsTheRunOfOneThread) {
  const auto cfg = test::sumo_config("threads_change", "spider.net.xml", "spider.rou.xml", 1.0);
  const Scenario s = sumo_scenario(read_sumo_scenario(cfg.string()));
  const Outcome one = run_on(s, 1, -1.0);
  RunOptions opt;
  opt.threads = 7;
  opt.part_vehicles = 1;
  StateDigest d;
  RunSession run(s, opt, {&d});
  for (int k = 0; !run.done(); ++k) {
    if (k % 25 == 0) run.engine().set_threads(k % 50 == 0 ? 7 : 1, 1);
    run.step();
  }
  const RunResult r = run.finish();
  EXPECT_EQ(r.arrived, one.result.arrived);
  expect_same(one, {d.digest, r, d.teleported, d.renumbered}, "spider, 7 and 1 threads by turns");
}

// The lane ends phase on threads: each part moves its own lanes' passed vehicles, then puts
// those that came onto its lanes in place; the detector crossings found on the way are
// recorded after the moves. Detectors 0.2 m into every lane are crossed during those moves
// (the front comes onto the lane beyond them), and the crossings, with their headways at each
// detector, must come in the order and with the bits of one thread.
TEST(Threads, CrossingsFoundAtLaneEndsAreTheSameOnOneTwoAndSevenThreads) {
  Scenario s = load_scenario(std::string(PSIM_SOURCE_DIR) + "/tests/data/networks/junction.toml", {});
  const std::size_t lanes = s.net.lanes.size();
  for (std::size_t l = 0; l < lanes; ++l)
    if (!s.net.link(s.net.lanes[l].link).internal)
      s.net.add_detector("start" + std::to_string(l), LaneId(static_cast<int>(l)), 0.2);
  const Outcome one = run_on(s, 1, 900.0);
  ASSERT_GT(one.result.arrived, 100u);
  ASSERT_GT(one.result.crossings.size(), 300u);
  for (int threads : {2, 7}) {
    const Outcome many = run_on(s, threads, 900.0);
    const std::string what = "junction with lane-start detectors, threads " + std::to_string(threads);
    expect_same(one, many, what);
    ASSERT_EQ(one.result.crossings.size(), many.result.crossings.size()) << what;
    for (std::size_t k = 0; k < one.result.crossings.size(); ++k) {
      const Crossing &a = one.result.crossings[k], &b = many.result.crossings[k];
      EXPECT_EQ(a.detector, b.detector) << what << " crossing " << k;
      EXPECT_EQ(a.step, b.step) << what << " crossing " << k;
      EXPECT_EQ(std::memcmp(&a.t, &b.t, sizeof a.t), 0) << what << " crossing " << k;
      EXPECT_EQ(std::memcmp(&a.headway, &b.headway, sizeof a.headway), 0) << what << " crossing " << k;
      EXPECT_EQ(std::memcmp(&a.speed, &b.speed, sizeof a.speed), 0) << what << " crossing " << k;
    }
  }
}

// Insertion's dry tries (sim/insert.cpp): with threads, the first departure at each entry point
// is tried against the state at the phase's start, and a failure stands unless a vehicle put in
// before it changed what that try reads. A choice of lane can turn a failure into a success:
// a vehicle put onto the least occupied lane makes another lane the least occupied one. So
// entry points of both kinds (a given lane, and a link whose lane is chosen) share the lanes
// of a two-lane grid, with every way of choosing the lane, the place and the speed, and far more
// vehicles than the entries let in; the runs on two and seven threads must be those of one.
TEST(Threads, InsertionsWithEveryDepartureRuleAreTheSameOnOneTwoAndSevenThreads) {
  const auto dir = test::scratch("threads_insertions");
  std::filesystem::create_directories(dir);
  WarningLog warnings;
  const SumoNetwork net = read_sumo_net(XmlFile((test::kSumoData / "grid4_two_lanes.net.xml").string()), warnings);
  std::vector<std::string> edges;
  for (const auto& [id, link] : net.edges) edges.push_back(id);
  std::sort(edges.begin(), edges.end());
  ASSERT_GT(edges.size(), 40u);
  const char* lanes[] = {"free", "0", "best", "1", "random", "first"};
  const char* places[] = {"base", "free", "random_free", "last", "random"};
  const char* speeds[] = {"max", "0", "random", "desired"};
  {
    std::ofstream r(dir / "routes.rou.xml");
    r << "<routes>\n";
    std::uint64_t draw = 12345;
    auto next = [&](std::size_t n) {
      return static_cast<std::size_t>((draw = draw * 6364136223846793005ULL + 1442695040888963407ULL) >> 33) % n;
    };
    for (int k = 0; k < 3000; ++k) {
      const std::size_t from = next(edges.size());
      std::size_t to = next(edges.size());
      if (to == from) to = (to + 1) % edges.size();
      r << "  <trip id=\"v" << k << "\" depart=\"" << 0.02 * k << "\" from=\"" << edges[from] << "\" to=\"" << edges[to]
        << "\" departLane=\"" << lanes[k % 6] << "\" departPos=\"" << places[(k / 6) % 5] << "\" departSpeed=\""
        << speeds[(k / 30) % 4] << "\"/>\n";
    }
    r << "</routes>\n";
  }
  std::ofstream(dir / "run.sumocfg") << "<configuration><input><net-file value=\""
                                     << (test::kSumoData / "grid4_two_lanes.net.xml").string()
                                     << "\"/><route-files value=\"routes.rou.xml\"/></input></configuration>\n";
  const Scenario s = sumo_scenario(read_sumo_scenario((dir / "run.sumocfg").string()));
  const Outcome one = run_on(s, 1, 300.0);
  ASSERT_GT(one.result.delayed_insertions, 1000) << "few vehicles waited: the dry tries are hardly tested";
  for (int threads : {2, 7})
    expect_same(one, run_on(s, threads, 300.0),
                "a two-lane grid, every departure rule, threads " + std::to_string(threads));
}

TEST(Threads, TeleportsOfOneStepComeInLaneOrderOnAnyNumberOfThreads) {
  // The arterial with SUMO's teleports after 1.5 s standing: the vehicles that stood that long are
  // found in the integrate phase, whose parts on threads are ranges of vehicle ids; the queues
  // at its red lights give many in one step, and they must be teleported in lane order, as on
  // one thread.
  Scenario s = load_scenario("arterial", {});
  s.config.teleport = true;
  s.config.gridlock_time = 1.5;
  const Outcome one = run_on(s, 1, 600.0);
  std::map<Step, int> per_step;
  for (const auto& [step, vehicle] : one.teleported) ++per_step[step];
  int most = 0;
  for (const auto& [step, n] : per_step) most = std::max(most, n);
  ASSERT_GE(most, 3) << "few teleports in one step: their order is hardly tested";
  for (int threads : {2, 7}) expect_same(one, run_on(s, threads, 600.0), "arterial with teleports, threads " + std::to_string(threads));
}

// Vehicles in lane order (sim/renumber.cpp): slots renumbered at every step, or every 20 s,
// change nothing, on one thread or two: signals and lane changes (the arterial), junctions and
// Krauss's random draws (the spider: SUMO's default vType, sigma 0.5), teleports.
TEST(Renumbering, GivesTheSameRunToTheBit) {
  const Scenario arterial = load_scenario("arterial", {});
  const auto cfg = test::sumo_config("renumber_spider", "spider.net.xml", "spider.rou.xml", 1.0);
  const Scenario spider = sumo_scenario(read_sumo_scenario(cfg.string()));
  Scenario stuck = load_scenario("arterial", {});
  stuck.config.teleport = true;
  stuck.config.gridlock_time = 2.0;
  const std::pair<const Scenario*, std::string> cases[] = {
      {&arterial, "arterial"}, {&spider, "spider"}, {&stuck, "arterial with teleports"}};
  for (const auto& [s, name] : cases) {
    const Outcome plain = run_on(*s, 1, 600.0);
    ASSERT_GT(plain.result.arrived, 100u) << name;
    EXPECT_FALSE(plain.renumbered) << name;
    for (const double every : {1.0, 20.0})
      for (const int threads : {1, 2}) {
        const std::string what =
            name + ", renumbered every " + std::to_string(every) + " s, threads " + std::to_string(threads);
        const Outcome r = run_on(*s, threads, 600.0, every);
        EXPECT_TRUE(r.renumbered) << what;  // (the slots did move)
        expect_same(plain, r, what);
      }
  }
}

TEST(Renumbering, PutsTheSlotsInLaneOrderAndKeepsTheKeys) {
  // three lanes of one link; vehicles added in an order that is not the lanes'
  Network net;
  const LinkId link = net.add_link("road");
  const LaneId lanes[] = {net.add_lane(link, 500.0, 15.0), net.add_lane(link, 500.0, 15.0),
                          net.add_lane(link, 500.0, 15.0)};
  SimConfig cfg = SimConfig::with_dt(1.0);
  cfg.lane_change.enabled = false;
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  Engine e(net, classes, cfg);
  const double xs[] = {100.0, 300.0, 200.0};
  for (int k = 0; k < 9; ++k) e.add_vehicle(ClassId(0), lanes[k % 3], xs[(k / 3) % 3] + k, 10.0);
  std::vector<double> x_of_key;
  for (int k = 0; k < 9; ++k) x_of_key.push_back(e.vehicles().x[static_cast<std::size_t>(k)]);
  e.set_renumbering(1, 1);
  e.step();  // (no renumbering before the first step)
  e.step();
  const VehicleTable& vt = e.vehicles();
  // lane by lane, front first: slots 0, 1, 2, ...
  std::int32_t next = 0;
  for (const LaneId l : lanes)
    for (const VehicleId i : e.lane_order(l)) EXPECT_EQ(i.value, next++);
  EXPECT_EQ(next, 9);
  // each vehicle found by its key, which it kept: it moved 10 m a step (at the speed limit... or
  // less), never backwards, on the lane it started on
  for (std::size_t key = 0; key < 9; ++key) {
    const std::size_t n = vt.slot_of_key[key].index();
    EXPECT_EQ(static_cast<std::size_t>(vt.key[n]), key);
    EXPECT_EQ(vt.lane[n], lanes[key % 3]);
    EXPECT_GT(vt.x[n], x_of_key[key] + 10.0);
    EXPECT_LE(vt.x[n], x_of_key[key] + 2 * 15.0);
    // its leader is the vehicle ahead on its lane
    const auto& order = e.lane_order(vt.lane[n]);
    const auto at = std::find(order.begin(), order.end(), VehicleId(static_cast<std::int32_t>(n))) - order.begin();
    EXPECT_EQ(vt.leader[n], at == 0 ? VehicleId() : order[static_cast<std::size_t>(at - 1)]);
  }
}

TEST(Renumbering, PermutesEveryColumnOfTheVehicleTable) {
  // for_each_column must name every per-vehicle column: all of the table's members are vectors
  // of the same size but info_ring, and renumbering permutes all of them but slot_of_key and the
  // two leader information rings (permuted in blocks)
  VehicleTable t;
  std::size_t columns = 0;
  t.for_each_column([&](auto&) { ++columns; });
  EXPECT_EQ(sizeof(VehicleTable), (columns + 3) * sizeof(std::vector<double>) + sizeof(std::size_t));
}

TEST(Threads, LanesAreCutIntoPartsOfAboutEqualVehicleCounts) {
  LaneState lanes;
  lanes.order.resize(10);
  // 40 vehicles: 10 on lane 0, 10 on lane 3, 20 on lane 8
  for (int k = 0; k < 10; ++k) lanes.order[0].push_back(VehicleId(k));
  for (int k = 0; k < 10; ++k) lanes.order[3].push_back(VehicleId(10 + k));
  for (int k = 0; k < 20; ++k) lanes.order[8].push_back(VehicleId(20 + k));
  LaneParts p;
  // two parts: 20 vehicles each, lanes [0, 4) and [4, 10)
  split_lanes(lanes, 2, 1, 40, p);
  EXPECT_EQ(p.count, 2);
  EXPECT_EQ(p.bounds, (std::vector<std::size_t>{0, 4, 10}));
  // four parts: quarter marks at 10, 20, 30 vehicles
  split_lanes(lanes, 4, 1, 40, p);
  EXPECT_EQ(p.count, 4);
  EXPECT_EQ(p.bounds, (std::vector<std::size_t>{0, 1, 4, 9, 10}));
  // at least 15 vehicles a part: two parts, whatever the threads
  split_lanes(lanes, 7, 15, 40, p);
  EXPECT_EQ(p.count, 2);
  EXPECT_EQ(p.bounds.size(), 3u);
  EXPECT_EQ(p.bounds.front(), 0u);
  EXPECT_EQ(p.bounds.back(), 10u);
  // fewer vehicles than two parts need, or one thread: one part of all lanes
  for (const auto& [threads, per_part] : {std::pair{7, 100}, std::pair{1, 1}}) {
    split_lanes(lanes, threads, per_part, 40, p);
    EXPECT_EQ(p.count, 1);
    EXPECT_EQ(p.bounds, (std::vector<std::size_t>{0, 10}));
  }
}

}  // namespace
}  // namespace psim
