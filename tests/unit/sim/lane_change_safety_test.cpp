// A lane change must leave a speed model's new follower (Krauss) room for its first step
// (sim/lane_change.cpp, docs/engine.md "Lane changes"): the follower covers up to its speed
// times dt in the step, the changer braking at its b at least max(v - b dt, 0) dt. Krauss's safe
// speed keeps the two stopping points apart, not the positions after one step. On Bologna's
// pasubio an 11 m/s follower let a changer in 1.6 m ahead, the changer braked at once, and the
// follower ran into it.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/class_file.hpp"
#include "model/cf/model.hpp"
#include "model/vehicle_class.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

struct CutIn {
  bool changed = false;  // the changer left lane 1
  bool ahead = false;    // in front of the follower
  double gap = 0.0;      // m, from the follower's front to the changer's tail, before the step of the change
  double needed = 0.0;   // m, the follower's first step behind the changer braking at b then
  std::int64_t collisions = 0;
};

// A 300 m link of two lanes; only lane 0 goes on. On lane 0 the follower at 11 m/s; beside it
// on lane 1 the changer at 13 m/s, its tail 1.6 m ahead of the follower's front, which must
// reach lane 0. Krauss without dawdling, minimal gap 1 m (Bologna's smallest).
CutIn run_cut_in(double dt) {
  const std::vector<VehicleClassSpec> specs = parse_class_toml(
      "[class.ordinary]\nmodel = \"krauss\"\nsigma = 0.0\ng_min = 1.0\n", "krauss.toml", default_class_specs());
  const ClassTable classes = build_class_table(specs, "paper-table");
  const ClassId car = classes.find("ordinary");
  Network net;
  const LinkId road = net.add_link("road"), on = net.add_link("on");
  const LaneId lane0 = net.add_lane(road, 300.0, 15.0), lane1 = net.add_lane(road, 300.0, 15.0);
  net.connect(lane0, net.add_lane(on, 1000.0, 15.0), 's');
  SimConfig cfg = SimConfig::with_dt(dt);
  cfg.on_collision = SimConfig::OnCollision::kCount;
  cfg.lane_change.mandatory_distance = 400.0;
  cfg.lane_change.interval = dt;
  Engine w(net, classes, cfg);
  const RouteId route = w.add_route({"r", {road, on}});
  const double length = classes[car].length, b = kinematics(classes[car].model).b;
  const VehicleId follower = w.add_vehicle(car, lane0, 100.0, 11.0, route);
  const VehicleId changer = w.add_vehicle(car, lane1, 100.0 + 1.6 + length, 13.0, route);
  CutIn out;
  const int steps = static_cast<int>(20.0 / dt + 0.5);
  for (int s = 0; s < steps && !out.changed; ++s) {
    const VehicleTable& veh = w.vehicles();
    const std::size_t c = changer.index(), f = follower.index();
    const double gap = veh.x[c] - veh.length[c] - veh.x[f];
    const double needed = (veh.v[f] - std::max(veh.v[c] - b * dt, 0.0)) * dt;
    w.step();
    if (w.vehicles().lane[c] != lane1) out = {true, gap > 0.0, gap, needed, 0};
  }
  for (int s = 0; s < static_cast<int>(20.0 / dt + 0.5); ++s) w.step();
  out.collisions = w.counters().collisions;
  return out;
}

TEST(LaneChangeSafety, AKraussFollowerGetsRoomForItsFirstStepBehindAChanger) {
  for (double dt : {1.0, 0.5, 0.1}) {
    const CutIn c = run_cut_in(dt);
    ASSERT_TRUE(c.changed) << dt;
    // At 1 s it may not go at once: 1.6 m is less than the follower's first step (11 - (13 -
    // 4.5) = 2.5 m), and while both drive at 15 m/s the 3 m between them stay less than that
    // (4.5 m): it falls in behind the follower at its lane's end. At 0.5 and 0.1 s the follower
    // reacts sooner and it may go at once.
    if (c.ahead) {
      EXPECT_GE(c.gap, c.needed) << dt;
    }
    EXPECT_EQ(c.collisions, 0) << dt;
  }
}

}  // namespace
}  // namespace psim
