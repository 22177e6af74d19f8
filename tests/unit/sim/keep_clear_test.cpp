// The keep-clear rule (SimConfig::keep_clear, keep_clear_sumo; sim/right_of_way.cpp,
// docs/engine.md "Junctions"): a vehicle that can stop does not enter a junction lane while the
// lane after it has no room for it. SUMO counts that room from the first standing vehicle on
// that lane, less the lengths and minimal gaps of the vehicles moving behind it; where none
// stands, the lane does not block.
#include <gtest/gtest.h>

#include "model/vehicle_class.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

struct Scene {
  Network net;
  LaneId approach, junction, after;
};

// An approach of 300 m, a junction lane of 10 m and a lane after it of `after_length` m, all
// at 13.89 m/s.
Scene make_scene(double after_length) {
  Scene s;
  const LinkId a = s.net.add_link("a"), j = s.net.add_link("j", NodeId(), NodeId(), true), b = s.net.add_link("b"),
               c = s.net.add_link("c");
  s.approach = s.net.add_lane(a, 300.0, 13.89);
  s.junction = s.net.add_lane(j, 10.0, 13.89);
  s.after = s.net.add_lane(b, after_length, 13.89);
  s.net.connect(s.approach, s.after, 's', std::nullopt, s.junction);
  s.net.connect(s.after, s.net.add_lane(c, 3000.0, 13.89), 's');
  return s;
}

SimConfig config(double dt, bool sumo_count) {
  SimConfig cfg = SimConfig::with_dt(dt);
  cfg.on_collision = SimConfig::OnCollision::kCount;
  cfg.keep_clear_sumo = sumo_count;
  return cfg;
}

// On the lane after, one vehicle stands 20 m into it (an obstacle 1 m ahead of it), and another
// comes up behind it at 3 m/s, its tail at the lane's start. Standing behind the first, the
// second will leave 6 m, less than the 9 m a third needs (length 5 m, minimal gap 4 m). That
// third stands at its line. SUMO's count (the standing vehicle's tail less the moving one's
// length and minimal gap) holds it there from the first step, for good; the rule that looks
// only at a slow rearmost vehicle lets it go while the second still rolls, into the junction.
TEST(KeepClear, AVehicleRollingUpToAStandingOneLeavesNoRoomWhenItWillStand) {
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  const ClassId ordinary = classes.find("ordinary");
  const double with_gap = classes[ordinary].length + kinematics(classes[ordinary].model).g_min;
  ASSERT_DOUBLE_EQ(with_gap, 9.0);  // (the positions below)
  for (double dt : {1.0, 0.5, 0.1})
    for (bool sumo_count : {true, false}) {
      Scene s = make_scene(100.0);
      s.net.add_obstacle(s.after, 22.0, 1.0);
      Engine w(s.net, classes, config(dt, sumo_count));
      w.add_vehicle(ordinary, s.after, 20.0, 0.0);
      w.add_vehicle(ordinary, s.after, 5.0, 3.0);
      const VehicleId i = w.add_vehicle(ordinary, s.approach, 299.99, 0.0);
      bool entered = false;
      for (int step = 0; step < static_cast<int>(40.0 / dt + 0.5); ++step) {
        w.step();
        if (w.vehicles().lane[i.index()] != s.approach) entered = true;
      }
      EXPECT_EQ(entered, !sumo_count) << dt;
      EXPECT_EQ(w.counters().collisions, 0) << dt;
    }
}

// One vehicle on the lane after, 8 m into it and pulling away at 0.5 m/s, nothing standing
// ahead and the way on open: SUMO's count finds no standing vehicle and lets the vehicle at the
// line go at once; the slow-rearmost rule holds it until that one is faster than 1 m/s.
TEST(KeepClear, ASlowVehiclePullingAwayWithNothingStandingAheadDoesNotBlock) {
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  const ClassId ordinary = classes.find("ordinary");
  for (double dt : {1.0, 0.5, 0.1}) {
    double entered_at[2] = {-1.0, -1.0};
    for (bool sumo_count : {true, false}) {
      const Scene s = make_scene(200.0);
      Engine w(s.net, classes, config(dt, sumo_count));
      w.add_vehicle(ordinary, s.after, 8.0, 0.5);
      const VehicleId i = w.add_vehicle(ordinary, s.approach, 299.9, 0.0);
      for (int step = 0; step < static_cast<int>(20.0 / dt + 0.5) && entered_at[sumo_count] < 0.0; ++step) {
        w.step();
        if (w.vehicles().lane[i.index()] != s.approach) entered_at[sumo_count] = (step + 1) * dt;
      }
      EXPECT_EQ(w.counters().collisions, 0) << dt;
    }
    ASSERT_GT(entered_at[1], 0.0) << dt;
    ASSERT_GT(entered_at[0], 0.0) << dt;
    EXPECT_LT(entered_at[1], entered_at[0]) << dt;
  }
}

}  // namespace
}  // namespace psim
