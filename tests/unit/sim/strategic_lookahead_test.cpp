// Strategic lane changes from LC2013's look-ahead distance (LaneChangeConfig::strategic_lookahead;
// sim/lane_change.cpp, docs/engine.md "Lane changes"): a lane that leaves the route is kept
// while it goes on, less the queue on the lane the route needs, at least the urgent distance
// (the look-ahead speed times 10 s to the right, plus twice length and minimal gap).
#include <gtest/gtest.h>

#include "model/vehicle_class.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

struct Change {
  double x = -1.0;      // m along the road where the vehicle changed to lane 0 (-1: never)
  double urgent = 0.0;  // m, its urgent distance to the right at 13.89 m/s
  double jam = 0.0;     // m, the queue's lengths and minimal gaps
  std::int64_t collisions = 0;
};

// A 600 m road of two lanes at 13.89 m/s: lane 0 goes on along the route, lane 1 leads off it.
// The vehicle starts on lane 1 at its start at 13.89 m/s, alone on the road. With `queue`, 12
// vehicles stand on the lane after lane 0, behind an obstacle 100 m into it.
Change run(double dt, bool lookahead, bool queue) {
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  const ClassId ordinary = classes.find("ordinary");
  Network net;
  const LinkId road = net.add_link("road"), on = net.add_link("on"), off = net.add_link("off");
  const LaneId l0 = net.add_lane(road, 600.0, 13.89), l1 = net.add_lane(road, 600.0, 13.89);
  const LaneId on0 = net.add_lane(on, 3000.0, 13.89);
  net.connect(l0, on0, 's');
  net.connect(l1, net.add_lane(off, 3000.0, 13.89), 'r');
  if (queue) net.add_obstacle(on0, 100.0, 1.0);
  SimConfig cfg = SimConfig::with_dt(dt);
  cfg.on_collision = SimConfig::OnCollision::kCount;
  cfg.lane_change.mandatory_distance = 400.0;
  cfg.lane_change.interval = 1.0;
  cfg.lane_change.distance_per_lane = true;
  cfg.lane_change.strategic_lookahead = lookahead;
  Engine w(net, classes, cfg);
  const RouteId route = w.add_route({"r", {road, on}}), queue_route = w.add_route({"q", {on}});
  const double length = classes[ordinary].length, g_min = kinematics(classes[ordinary].model).g_min;
  Change c;
  c.urgent = 13.89 * 10.0 + 2.0 * (length + g_min);
  if (queue)
    for (int k = 0; k < 12; ++k) {
      w.add_vehicle(ordinary, on0, 99.0 - k * (length + g_min), 0.0, queue_route);
      c.jam += length + g_min;
    }
  const VehicleId i = w.add_vehicle(ordinary, l1, 10.0, 13.89, route);
  for (int s = 0; s < static_cast<int>(45.0 / dt + 0.5) && c.x < 0.0; ++s) {
    w.step();
    if (w.vehicles().lane[i.index()] == l0) c.x = w.vehicles().x_prev[i.index()];  // (changes come before moves)
  }
  c.collisions = w.counters().collisions;
  return c;
}

// Alone, it keeps lane 1 until 600 m less its urgent distance (157 m for the ordinary class's
// 5 m and 4 m), and changes at its first look after that (it looks once a second: within
// 13.89 m); under the 400 m rule alone it changes once 400 m are left, at 200 m.
TEST(StrategicLookahead, AFastVehicleKeepsItsLaneUntilTheUrgentDistance) {
  for (double dt : {1.0, 0.5, 0.1}) {
    const Change with = run(dt, true, false), without = run(dt, false, false);
    EXPECT_GE(with.x, 600.0 - with.urgent - 1e-6) << dt;
    EXPECT_LE(with.x, 600.0 - with.urgent + 13.89 + 1e-6) << dt;
    EXPECT_GE(without.x, 200.0 - 1e-6) << dt;
    EXPECT_LE(without.x, 200.0 + 13.89 + 1e-6) << dt;
    EXPECT_EQ(with.collisions, 0);
  }
}

// A queue on the lane the route needs makes the change come as much earlier: at 600 m less the
// urgent distance and the queue's 12 lengths and minimal gaps.
TEST(StrategicLookahead, AQueueOnTheLaneTheRouteNeedsMakesTheChangeEarlier) {
  for (double dt : {1.0, 0.5, 0.1}) {
    const Change c = run(dt, true, true);
    EXPECT_GE(c.x, 600.0 - c.urgent - c.jam - 1e-6) << dt;
    EXPECT_LE(c.x, 600.0 - c.urgent - c.jam + 13.89 + 1e-6) << dt;
    EXPECT_EQ(c.collisions, 0);
  }
}

}  // namespace
}  // namespace psim
