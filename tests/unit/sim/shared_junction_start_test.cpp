// Junction lanes that leave one lane side by side share the junction's first metres
// (SimConfig::shared_junction_start; sim/road.cpp, docs/engine.md "Junctions"): a vehicle whose
// tail is still there is in the way of one taking the other lane, as SUMO's distance to
// divergence has it (a left turner waiting inside the junction holds the through vehicles of its
// lane).
#include <gtest/gtest.h>

#include "model/vehicle_class.hpp"
#include "net/geometry.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

struct Fork {
  Network net;
  LaneId approach, straight, left, after_straight;
};

// An approach of 300 m northwards ending at (0, 0); a straight junction lane of 20 m on to the
// north and a left one bending away to the west (its centre line 3.2 m from the straight one's
// about 12 m along it), each into a lane of 3000 m. `stand_at` >= 0: an obstacle on the left
// junction lane with its tail there, for a vehicle to stand behind.
Fork make_fork(double stand_at) {
  Fork f;
  const LinkId a = f.net.add_link("a"), js = f.net.add_link("js", NodeId(), NodeId(), true),
               jl = f.net.add_link("jl", NodeId(), NodeId(), true), s = f.net.add_link("s"), l = f.net.add_link("l");
  f.approach = f.net.add_lane(a, 300.0, 13.89);
  f.net.lanes[f.approach.index()].shape = {{0.0, -300.0}, {0.0, 0.0}};
  f.straight = f.net.add_lane(js, 20.0, 13.89);
  f.net.lanes[f.straight.index()].shape = {{0.0, 0.0}, {0.0, 20.0}};
  const std::vector<Point> bend = {{0.0, 0.0}, {0.0, 4.0}, {-1.0, 8.0}, {-3.0, 11.0}, {-6.0, 13.0}, {-10.0, 14.0}};
  double length = 0.0;
  for (std::size_t k = 1; k < bend.size(); ++k)
    length += std::hypot(bend[k].x - bend[k - 1].x, bend[k].y - bend[k - 1].y);
  f.left = f.net.add_lane(jl, length, 13.89);
  f.net.lanes[f.left.index()].shape = bend;
  f.after_straight = f.net.add_lane(s, 3000.0, 13.89);
  f.net.connect(f.approach, f.after_straight, 's', std::nullopt, f.straight);
  f.net.connect(f.approach, f.net.add_lane(l, 3000.0, 13.89), 'l', std::nullopt, f.left);
  if (stand_at >= 0.0) f.net.add_obstacle(f.left, stand_at + 5.5, 0.5);
  return f;
}

struct Outcome {
  bool passed = false;  // the through vehicle reached the lane after its junction lane
  std::int64_t collisions = 0;
};

// A vehicle stands on the left junction lane with its tail `tail` m along it; a through vehicle
// comes at 10 m/s, 50 m before the junction.
Outcome run(double dt, bool shared, double tail) {
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  const ClassId ordinary = classes.find("ordinary");
  const Fork f = make_fork(tail);
  SimConfig cfg = SimConfig::with_dt(dt);
  cfg.on_collision = SimConfig::OnCollision::kCount;
  cfg.shared_junction_start = shared;
  Engine w(f.net, classes, cfg);
  const RouteId through = w.add_route({"through", {f.net.lane(f.approach).link, f.net.lane(f.after_straight).link}});
  w.add_vehicle(ordinary, f.left, tail + classes[ordinary].length, 0.0);
  const VehicleId i = w.add_vehicle(ordinary, f.approach, 250.0, 10.0, through);
  Outcome o;
  for (int step = 0; step < static_cast<int>(30.0 / dt + 0.5); ++step) {
    w.step();
    if (w.vehicles().lane[i.index()] == f.after_straight) o.passed = true;
  }
  o.collisions = w.counters().collisions;
  return o;
}

TEST(SharedJunctionStart, TheLanesShareTheirFirstMetresUntilALaneWidthApart) {
  const Fork f = make_fork(-1.0);
  // along the left lane, its centre line is 3.2 m from the straight one's (x = 0) at x = -3.2,
  // between its bends at (-3, 11) and (-6, 13)
  const double to_bend = 4.0 + std::hypot(1.0, 4.0) + std::hypot(2.0, 3.0);
  const double shared = shared_start(f.net.lane(f.left), f.net.lane(f.straight), kLaneWidth);
  EXPECT_GT(shared, to_bend);
  EXPECT_LT(shared, to_bend + std::hypot(3.0, 2.0) * 0.2 / 3.0 + 0.25 + 1e-9);
  EXPECT_DOUBLE_EQ(shared_start(f.net.lane(f.left), Lane{}, kLaneWidth), 0.0);  // no shape
}

// With its tail 2 m into the left junction lane, the standing vehicle holds the through vehicle;
// once its tail is past the shared part, it does not. Without the rule, only a tail reaching back
// over the approach's end would.
TEST(SharedJunctionStart, AVehicleStillInTheSharedPartHoldsTheOtherLane) {
  for (double dt : {1.0, 0.5, 0.1}) {
    const Outcome held = run(dt, true, 2.0), past = run(dt, true, 13.0), without = run(dt, false, 2.0);
    EXPECT_FALSE(held.passed) << dt;
    EXPECT_TRUE(past.passed) << dt;
    EXPECT_TRUE(without.passed) << dt;
    EXPECT_EQ(held.collisions + past.collisions + without.collisions, 0) << dt;
  }
}

}  // namespace
}  // namespace psim
