// Lane changes near the start of a lane (sim/lane_change.cpp, docs/engine.md "Lane changes"):
// a vehicle may change lanes as soon as its front is on a lane, with its tail still on the lane
// behind (as SUMO's vehicles do), so a lane shorter than a vehicle does not trap it; and the
// would-be follower of a change is looked for on the lanes before the target lane, through a
// junction lane a few decimetres long to the lane before that one.
#include <gtest/gtest.h>

#include "model/vehicle_class.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

SimConfig config(double dt) {
  SimConfig cfg = SimConfig::with_dt(dt);
  cfg.on_collision = SimConfig::OnCollision::kCount;
  cfg.lane_change.interval = dt;
  cfg.gridlock_time = 1e9;
  return cfg;
}

// A single-lane approach of 300 m leads only onto lane 1 of a two-lane link 2 m long, of which
// only lane 0 goes on (SUMO's networks have such links where two junctions nearly touch,
// Bologna's 77cd). A vehicle 5 m long comes at 10 m/s: its tail is on the approach for as long
// as its front is on the short link, and it must change to lane 0 there.
TEST(LaneChangeAtLaneStart, AVehicleLeavesALaneShorterThanItself) {
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  const ClassId ordinary = classes.find("ordinary");
  ASSERT_GT(classes[ordinary].length, 2.0);
  for (double dt : {1.0, 0.5, 0.1, 0.05}) {
    Network net;
    const LinkId a = net.add_link("a"), b = net.add_link("b"), c = net.add_link("c");
    const LaneId approach = net.add_lane(a, 300.0, 13.89);
    const LaneId b0 = net.add_lane(b, 2.0, 13.89), b1 = net.add_lane(b, 2.0, 13.89);
    const LaneId after = net.add_lane(c, 1000.0, 13.89);
    net.connect(approach, b1, 's');
    net.connect(b0, after, 's');
    Engine w(net, classes, config(dt));
    const RouteId route = w.add_route({"r", {a, b, c}});
    const VehicleId i = w.add_vehicle(ordinary, approach, 250.0, 10.0, route);
    bool reached = false;
    for (int s = 0; s < static_cast<int>(60.0 / dt + 0.5) && !reached; ++s) {
      w.step();
      reached = w.vehicles().lane[i.index()] == after;
    }
    EXPECT_TRUE(reached) << dt;
    EXPECT_EQ(w.counters().collisions, 0) << dt;
  }
}

// An approach a of 300 m feeding lane 0 of a two-lane link b through a junction lane 0.33 m
// long (Bologna pasubio's 63[0] -> 63[1]), and a link c after b: only b's lane 0 goes on to it,
// or, with `both`, each lane of b to a lane of its own.
struct Scene {
  Network net;
  LinkId a, b, c;
  LaneId approach, b0, b1;
};

Scene short_junction(double b_length, bool both) {
  Scene s;
  s.a = s.net.add_link("a");
  const LinkId j = s.net.add_link("j", NodeId(), NodeId(), true);
  s.b = s.net.add_link("b");
  s.c = s.net.add_link("c");
  s.approach = s.net.add_lane(s.a, 300.0, 13.89);
  s.b0 = s.net.add_lane(s.b, b_length, 13.89);
  s.b1 = s.net.add_lane(s.b, b_length, 13.89);
  s.net.connect(s.approach, s.b0, 's', std::nullopt, s.net.add_lane(j, 0.33, 13.89));
  const LaneId c0 = s.net.add_lane(s.c, 1000.0, 13.89);
  s.net.connect(s.b0, c0, 's');
  if (both) s.net.connect(s.b1, s.net.add_lane(s.c, 1000.0, 13.89), 's');
  return s;
}

// On b, 200 m long, a vehicle stands on lane 1, its tail 1 m into the link, and must change to
// lane 0. A follower comes at 10 m/s on the approach, 1 m before its end: the changer's tail
// would be 2.33 m ahead of it, far less than it needs to stop (10^2 / 2 b_max). The change
// waits until it has passed, and nobody collides.
TEST(LaneChangeAtLaneStart, TheFollowerIsSeenBeyondAShortJunctionLane) {
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  const ClassId ordinary = classes.find("ordinary");
  const double length = classes[ordinary].length;
  for (double dt : {1.0, 0.5, 0.1, 0.05}) {
    const Scene s = short_junction(200.0, false);
    Engine w(s.net, classes, config(dt));
    const RouteId through = w.add_route({"through", {s.a, s.b, s.c}}), from_b = w.add_route({"from b", {s.b, s.c}});
    const VehicleId changer = w.add_vehicle(ordinary, s.b1, 1.0 + length, 0.0, from_b);
    const VehicleId follower = w.add_vehicle(ordinary, s.approach, 299.0, 10.0, through);
    bool changed = false, follower_ahead = false;
    for (int k = 0; k < static_cast<int>(30.0 / dt + 0.5) && !changed; ++k) {
      w.step();
      const VehicleTable& veh = w.vehicles();
      if (veh.lane[changer.index()] == s.b0) {
        changed = true;
        follower_ahead = veh.lane[follower.index()] == s.b0 && veh.x[follower.index()] > veh.x[changer.index()];
      }
    }
    EXPECT_TRUE(changed) << dt;
    EXPECT_TRUE(follower_ahead) << dt;
    EXPECT_EQ(w.counters().collisions, 0) << dt;
  }
}

// As above, but the vehicle on the approach turns off before the junction lane: it is nobody's
// follower on lane 0 of b, and the change is made at once.
TEST(LaneChangeAtLaneStart, AVehicleTurningOffBeforeTheTargetLaneIsNoFollower) {
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  const ClassId ordinary = classes.find("ordinary");
  const double length = classes[ordinary].length;
  for (double dt : {1.0, 0.5, 0.1, 0.05}) {
    Scene s = short_junction(200.0, false);
    const LinkId d = s.net.add_link("d");
    s.net.connect(s.approach, s.net.add_lane(d, 1000.0, 13.89), 'r');
    Engine w(s.net, classes, config(dt));
    const RouteId turning = w.add_route({"turning", {s.a, d}}), from_b = w.add_route({"from b", {s.b, s.c}});
    const VehicleId changer = w.add_vehicle(ordinary, s.b1, 1.0 + length, 0.0, from_b);
    w.add_vehicle(ordinary, s.approach, 299.0, 10.0, turning);
    w.step();
    EXPECT_EQ(w.vehicles().lane[changer.index()], s.b0) << dt;
    for (int k = 0; k < static_cast<int>(10.0 / dt + 0.5); ++k) w.step();
    EXPECT_EQ(w.counters().collisions, 0) << dt;
  }
}

// MOBIL's politeness counts what a change costs or gives the new follower. A follower on a lane
// before the target lane keeps what it has ahead on its way: here an obstacle it brakes for,
// 20 m ahead of it on its own lane. The changer, at the speed limit on a free lane 1 of b (300 m,
// both lanes going on), gains nothing by moving to the free lane 0, and the follower's braking
// is no gain it could give (counted as following the changer 55 m ahead instead, it was, and
// vehicles swapped lanes to and fro on the arterial).
TEST(LaneChangeAtLaneStart, AFollowerBeforeTheTargetLaneGainsNothingFromAChange) {
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  const ClassId ordinary = classes.find("ordinary");
  for (double dt : {1.0, 0.5, 0.1, 0.05}) {
    Scene s = short_junction(300.0, true);
    s.net.add_obstacle(s.approach, 291.0, 1.0);
    Engine w(s.net, classes, config(dt));
    const RouteId through = w.add_route({"through", {s.a, s.b, s.c}}), from_b = w.add_route({"from b", {s.b, s.c}});
    w.add_vehicle(ordinary, s.approach, 270.0, 10.0, through);
    const VehicleId changer = w.add_vehicle(ordinary, s.b1, 30.0, 13.89, from_b);
    for (int k = 0; k < static_cast<int>(3.0 / dt + 0.5); ++k) {
      w.step();
      EXPECT_EQ(w.vehicles().lane[changer.index()], s.b1) << dt << ", step " << k;
    }
    EXPECT_EQ(w.counters().collisions, 0) << dt;
  }
}

}  // namespace
}  // namespace psim
