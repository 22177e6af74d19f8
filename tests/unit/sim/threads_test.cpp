// The step on threads (docs/engine.md, "Threads"): the lanes are cut into parts of about equal
// vehicle counts, each part writes only its own vehicles and buffers, and the parts are merged
// in lane order; so a run gives the same numbers, bit for bit, for any number of threads.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>

#include "io/sumo/scenario_reader.hpp"
#include "run/from_sumo.hpp"
#include "run/load.hpp"
#include "run/pipeline.hpp"
#include "sim/lane_parts.hpp"
#include "../run/sumo_config.hpp"

namespace psim {
namespace {

// Every vehicle's state after every step, folded into one FNV-1a digest of the bits.
class StateDigest : public Observer {
 public:
  std::uint64_t digest = 1469598103934665603ULL;
  void after_step(const Engine& e) override {
    const VehicleTable& vt = e.vehicles();
    for (std::size_t n = 0; n < vt.size(); ++n) {
      if (!vt.active[n]) continue;
      fold(vt.x[n]);
      fold(vt.v[n]);
      fold(vt.a[n]);
      fold(vt.gap[n]);
      fold(static_cast<double>(vt.leader[n].value));
      fold(static_cast<double>(vt.lane[n].value));
      fold(vt.time_loss[n]);
    }
    fold(static_cast<double>(e.collisions()));
    fold(static_cast<double>(e.teleports()));
    const auto& events = e.teleport_events();
    for (std::size_t k = teleported.size(); k < events.size(); ++k) teleported.push_back({events[k].step, events[k].vehicle.value});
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
};

Outcome run_on(const Scenario& s, int threads, double end) {
  RunOptions opt;
  opt.threads = threads;
  opt.part_vehicles = 1;  // as many parts as threads, even for a few vehicles
  opt.end = end;
  StateDigest d;
  RunResult r = run_scenario(s, opt, {&d});
  return {d.digest, std::move(r), d.teleported};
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

TEST(Threads, TeleportsOfOneStepComeInLaneOrderOnAnyNumberOfThreads) {
  // The arterial with SUMO's teleports after 2 s standing: the vehicles that stood that long are
  // found in the integrate phase, whose parts on threads are ranges of vehicle ids; the queues
  // at its red lights give many in one step, and they must be teleported in lane order, as on
  // one thread.
  Scenario s = load_scenario("arterial", {});
  s.config.teleport = true;
  s.config.gridlock_time = 2.0;
  const Outcome one = run_on(s, 1, 600.0);
  std::map<Step, int> per_step;
  for (const auto& [step, vehicle] : one.teleported) ++per_step[step];
  int most = 0;
  for (const auto& [step, n] : per_step) most = std::max(most, n);
  ASSERT_GE(most, 3) << "few teleports in one step: their order is hardly tested";
  for (int threads : {2, 7}) expect_same(one, run_on(s, threads, 600.0), "arterial with teleports, threads " + std::to_string(threads));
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
