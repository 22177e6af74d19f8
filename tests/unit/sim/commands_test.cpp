// Commands between steps (sim/commands.cpp, docs/python.md "Control"): the speed a command
// asks for is reached within the class's limits and held, a ramp is linear, the safe bound
// still holds behind a leader, a speed cap is driven by the model, a lane change is made and
// kept, and a removed vehicle leaves without a trip record, conservation intact.
#include <gtest/gtest.h>

#include <cmath>

#include "core/diag.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

const double kSteps[] = {0.05, 0.1, 0.5, 1.0};

// One link of `lanes` lanes, 2 km at 20 m/s, IDM with a_max 1.5 and b 2 (docs/classes.md).
struct Road {
  Network net;
  ClassTable classes;
  std::vector<LaneId> lanes;
  explicit Road(int n = 1) {
    VehicleClassSpec s{"test", "T", "idm", {{"a_max", 1.5}, {"b", 2.0}}, 5.0, false, ""};
    classes = build_class_table({s}, "");
    const LinkId link = net.add_link("L");
    for (int k = 0; k < n; ++k) lanes.push_back(net.add_lane(link, 2000.0, 20.0));
  }
};

// That road with an engine stepping at dt.
struct Scene {
  Road r;
  Engine e;
  explicit Scene(double dt, int lanes = 1) : r(lanes), e(r.net, r.classes, SimConfig::with_dt(dt)) {}
};

int steps_of(double seconds, double dt) { return static_cast<int>(std::lround(seconds / dt)); }

TEST(Commands, SetSpeedIsReachedWithinTheClassLimitsAndHeld) {
  for (double dt : kSteps) {
    Scene scene(dt);
    Engine& e = scene.e;
    const Road& r = scene.r;
    const VehicleId i = e.add_vehicle(ClassId(0), r.lanes[0], 10.0, 18.0);
    e.set_speed(i, 8.0);
    // 18 -> 8 m/s at the comfortable deceleration 2 m/s^2: 5 s, never faster
    double v = 18.0;
    for (int k = 0; k < steps_of(5.0, dt); ++k) {
      e.step();
      EXPECT_GE(e.vehicles().v[0], v - 2.0 * dt - 1e-9) << dt;
      v = e.vehicles().v[0];
    }
    EXPECT_NEAR(v, 8.0, 1e-9) << dt;
    e.run(steps_of(30.0, dt));
    EXPECT_NEAR(e.vehicles().v[0], 8.0, 1e-9) << dt;  // held, below the model's 20 m/s
    e.set_speed(i, -1.0);                              // released: the model drives again
    e.run(steps_of(60.0, dt));
    EXPECT_GT(e.vehicles().v[0], 18.0) << dt;
  }
}

TEST(Commands, SlowDownIsALinearRampThenTheModelAgain) {
  for (double dt : kSteps) {
    Scene scene(dt);
    Engine& e = scene.e;
    const Road& r = scene.r;
    const VehicleId i = e.add_vehicle(ClassId(0), r.lanes[0], 10.0, 12.0);
    e.set_speed(i, 12.0);
    e.run(steps_of(2.0, dt));
    e.slow_down(i, 4.0, 8.0);  // -1 m/s^2 for 8 s
    e.run(steps_of(4.0, dt));
    EXPECT_NEAR(e.vehicles().v[0], 8.0, 1e-9) << dt;
    e.run(steps_of(4.0, dt));
    EXPECT_NEAR(e.vehicles().v[0], 4.0, 1e-9) << dt;
    e.run(steps_of(5.0, dt));
    EXPECT_GT(e.vehicles().v[0], 4.5) << dt;  // the ramp is over: IDM accelerates
  }
}

TEST(Commands, ACommandedSpeedStillStopsBehindAStandingVehicle) {
  for (double dt : kSteps) {
    Scene scene(dt);
    Engine& e = scene.e;
    const Road& r = scene.r;
    e.add_vehicle(ClassId(0), r.lanes[0], 300.0, 0.0);
    const VehicleId i = e.add_vehicle(ClassId(0), r.lanes[0], 10.0, 15.0);
    e.set_speed(VehicleId(0), 0.0);  // the leader stays where it is
    e.set_speed(i, 20.0);
    e.run(steps_of(120.0, dt));  // no collision (the engine checks every step)
    EXPECT_EQ(e.collisions(), 0) << dt;
    EXPECT_LT(e.vehicles().v[1], 0.1) << dt;
    EXPECT_LE(e.vehicles().x[1], 295.0 - 4.0 + 1e-9) << dt;  // its minimal gap g_min = 4 m kept
    EXPECT_GT(e.vehicles().x[1], 280.0) << dt;
  }
}

TEST(Commands, MaxSpeedCapsTheDesiredSpeed) {
  for (double dt : kSteps) {
    Scene scene(dt);
    Engine& e = scene.e;
    const Road& r = scene.r;
    const VehicleId i = e.add_vehicle(ClassId(0), r.lanes[0], 10.0, 0.0);
    e.set_max_speed(i, 11.0);
    e.run(steps_of(90.0, dt));
    EXPECT_NEAR(e.vehicles().v[0], 11.0, 0.05) << dt;
    EXPECT_LE(e.vehicles().v[0], 11.0 + 1e-9) << dt;
    EXPECT_THROW(e.set_max_speed(i, 0.0), InputError);
  }
}

TEST(Commands, ChangeLaneMovesToTheLaneAndKeepsIt) {
  Road r(3);
  Engine e(r.net, r.classes, SimConfig::with_dt(0.1));
  const VehicleId i = e.add_vehicle(ClassId(0), r.lanes[0], 50.0, 10.0);
  e.change_lane(i, 2, 60.0);
  e.run(100);
  EXPECT_EQ(e.vehicles().lane[0], r.lanes[2]);
  EXPECT_EQ(e.lane_changes(), 2);
  e.run(300);
  EXPECT_EQ(e.vehicles().lane[0], r.lanes[2]);
  EXPECT_THROW(e.change_lane(i, -1, 10.0), InputError);
  EXPECT_THROW(e.change_lane(i, 1, -5.0), InputError);
  SimConfig off = SimConfig::with_dt(0.1);
  off.lane_change.enabled = false;
  Engine still(r.net, r.classes, off);
  const VehicleId j = still.add_vehicle(ClassId(0), r.lanes[0], 50.0, 10.0);
  EXPECT_THROW(still.change_lane(j, 2, 60.0), InputError);  // it would never happen: said, not ignored
}

TEST(Commands, ARemovedVehicleLeavesWithoutATripAndOthersGoOn) {
  Road r;
  Engine e(r.net, r.classes, SimConfig::with_dt(0.1));
  e.add_vehicle(ClassId(0), r.lanes[0], 100.0, 10.0);
  const VehicleId i = e.add_vehicle(ClassId(0), r.lanes[0], 60.0, 10.0);
  e.add_vehicle(ClassId(0), r.lanes[0], 20.0, 10.0);
  e.run(10);
  e.remove_vehicle(i);
  EXPECT_EQ(e.removed(), 1u);
  EXPECT_EQ(e.in_network(), 2u);
  EXPECT_EQ(e.lane_order(r.lanes[0]).size(), 2u);
  e.run(50);
  EXPECT_EQ(e.vehicles().leader[2], VehicleId(0));  // the one behind now follows the first
  EXPECT_THROW(e.remove_vehicle(i), InputError);
  EXPECT_THROW(e.set_speed(i, 3.0), InputError);
  EXPECT_THROW(e.set_speed(VehicleId(7), 3.0), InputError);
  EXPECT_THROW(e.set_speed(VehicleId(0), std::nan("")), InputError);
  EXPECT_THROW(e.slow_down(VehicleId(0), 3.0, 1e9), InputError);
  EXPECT_TRUE(e.arrivals().empty());
}

// A fork: link L, then M1 (lane 1) or M2 (lane 2). A vehicle routed L -> M1 is sent to M2.
TEST(Commands, SetRouteFromTheCurrentLink) {
  Road r;
  const LaneId m1 = r.net.add_lane(r.net.add_link("M1"), 500.0, 20.0);
  const LaneId m2 = r.net.add_lane(r.net.add_link("M2"), 500.0, 20.0);
  r.net.connect(r.lanes[0], m1);
  r.net.connect(r.lanes[0], m2);
  Engine e(r.net, r.classes, SimConfig::with_dt(0.5));
  const LinkId l = r.net.lane(r.lanes[0]).link, l1 = r.net.lane(m1).link, l2 = r.net.lane(m2).link;
  const RouteId to_m1 = e.add_route(Route{"to_m1", {l, l1}});
  const RouteId to_m2 = e.add_route(Route{"to_m2", {l, l2}});
  const RouteId from_m1 = e.add_route(Route{"m1", {l1}});
  const VehicleId i = e.add_vehicle(ClassId(0), r.lanes[0], 1900.0, 15.0, to_m1);
  EXPECT_THROW(e.set_route(i, from_m1), InputError);  // does not start where it is
  e.set_route(i, to_m2);
  e.run(20);
  EXPECT_EQ(e.vehicles().lane[0], m2);
  EXPECT_THROW(e.set_route(i, RouteId(9)), InputError);
}

TEST(Commands, SetClassChangesModelAndLengthWithRoomBehind) {
  Road r;
  VehicleClassSpec car{"car", "C", "idm", {{"a_max", 1.5}}, 5.0, false, ""};
  VehicleClassSpec truck{"truck", "T", "idm", {{"a_max", 0.5}}, 12.0, false, ""};
  r.classes = build_class_table({car, truck}, "");
  Engine e(r.net, r.classes, SimConfig::with_dt(0.1));
  const VehicleId i = e.add_vehicle(ClassId(0), r.lanes[0], 100.0, 0.0);
  e.add_vehicle(ClassId(0), r.lanes[0], 92.0, 0.0);  // 3 m behind: no room for 7 m more
  e.step();
  EXPECT_THROW(e.set_class(i, ClassId(1)), InputError);
  const VehicleId j = e.add_vehicle(ClassId(0), r.lanes[0], 500.0, 0.0);
  e.set_class(j, ClassId(1));
  e.run(100);  // 10 s from rest at the truck's 0.5 m/s^2 at most
  EXPECT_EQ(e.vehicles().length[j.index()], 12.0);
  EXPECT_LE(e.vehicles().v[j.index()], 5.0 + 1e-9);
  EXPECT_GT(e.vehicles().v[i.index()], 5.0);
}

}  // namespace
}  // namespace psim
