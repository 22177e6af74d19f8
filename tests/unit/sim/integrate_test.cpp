// The integrator against closed-form ballistic predictions, stop-inside-the-step included,
// at several step sizes (the Jolt pattern), directly and through the engine.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/diag.hpp"
#include "sim/integrate.hpp"
#include "sim/engine.hpp"
#include "sim/accel_batch.hpp"

namespace psim {
namespace {

const double kSteps[] = {0.01, 0.05, 0.5};

TEST(Integrate, ConstantAccelerationIsExact) {
  for (double dt : kSteps) {
    double x = 0.0, v = 2.0;
    const double a = 1.5;
    const int n = static_cast<int>(std::lround(4.0 / dt));
    for (int k = 0; k < n; ++k) {
      const Motion m = ballistic_step(v, a, dt);
      x += m.dx;
      v = m.v1;
    }
    EXPECT_NEAR(x, 2.0 * 4.0 + 0.5 * a * 16.0, 1e-9) << dt;
    EXPECT_NEAR(v, 2.0 + a * 4.0, 1e-9) << dt;
  }
}

TEST(Integrate, StopInsideTheStep) {
  // v0 = 10 m/s, a = -3 m/s^2: stops after 10/3 s and 100/6 m, never goes backwards
  for (double dt : kSteps) {
    double x = 0.0, v = 10.0;
    for (int k = 0; k < static_cast<int>(std::lround(6.0 / dt)); ++k) {
      const Motion m = ballistic_step(v, -3.0, dt);
      EXPECT_GE(m.v1, 0.0);
      EXPECT_GE(m.dx, 0.0);
      x += m.dx;
      v = m.v1;
    }
    EXPECT_NEAR(x, 100.0 / 6.0, 1e-9) << dt;
    EXPECT_EQ(v, 0.0);
  }
  // the step in which it stops: dx = -v^2 / (2a)
  const Motion m = ballistic_step(1.0, -3.0, 0.5);
  EXPECT_EQ(m.v1, 0.0);
  EXPECT_NEAR(m.dx, 1.0 / 6.0, 1e-15);
}

TEST(Integrate, TimeToCoverInvertsTheMotion) {
  EXPECT_NEAR(time_to_cover(0.0, 2.0, 0.25, 1.0, false), 0.5, 1e-12);     // a t^2 / 2 = d
  EXPECT_NEAR(time_to_cover(4.0, 0.0, 1.0, 1.0, false), 0.25, 1e-12);     // v t = d
  EXPECT_NEAR(time_to_cover(4.0, -2.0, 3.0, 1.0, false), 1.0, 1e-12);     // 4t - t^2 = 3
  EXPECT_NEAR(time_to_cover(0.0, 10.0, 0.05, 0.1, true), 0.05, 1e-12);  // Euler: x moves at v(t+dt) = 1
  EXPECT_NEAR(time_to_cover(0.0, 10.0, 0.5, 0.1, true), 0.1, 1e-12);    // beyond the step: clamped to dt
}

// A single-class world: one lane, given model.
struct OneLane {
  Network net;
  ClassTable classes;
  LaneId lane;
  OneLane(const std::string& model, ParamValues params, double length, bool ring = false) {
    VehicleClassSpec s{"test", "T", model, std::move(params), 5.0, false, ""};
    classes = build_class_table({s}, "");
    lane = net.add_lane(net.add_link("L"), length, 20.0);
    if (ring) net.connect(lane, lane);
  }
};

// Through the engine: iidm-paper with delta2 = 50 gives a = a_max to 1e-15 below 10 m/s,
// so a vehicle from rest follows x = a t^2 / 2; a detector at p is crossed at sqrt(2p/a).
TEST(Engine, FreeStartMatchesClosedForm) {
  for (double dt : kSteps) {
    OneLane w("iidm-paper", {{"delta2", 50.0}, {"a_max", 1.5}}, 1000.0);
    w.net.add_detector("d", w.lane, 3.0);
    Engine world(w.net, w.classes, SimConfig::with_dt(dt));
    world.add_vehicle(ClassId(0), w.lane, 0.0, 0.0);
    const int n = static_cast<int>(std::lround(6.0 / dt));
    world.run(n);
    const double t = n * dt;
    EXPECT_NEAR(world.vehicles().x[0], 0.75 * t * t, 1e-9) << dt;
    EXPECT_NEAR(world.vehicles().v[0], 1.5 * t, 1e-9) << dt;
    ASSERT_EQ(world.crossings().size(), 1u);
    EXPECT_NEAR(world.crossings()[0].t, std::sqrt(2.0 * 3.0 / 1.5), 1e-9) << dt;
    EXPECT_NEAR(world.crossings()[0].speed, 1.5 * std::sqrt(4.0), 1e-9) << dt;
  }
}

// Braking at the emergency bound -b_max in front of an obstacle: the vehicle stops inside a
// step after exactly v^2 / (2 b_max) and stays there.
TEST(Engine, EmergencyStopInsideTheStep) {
  for (double dt : kSteps) {
    OneLane w("idm", {}, 100.0);
    w.net.add_obstacle(w.lane, 16.0, 5.0);  // tail at 11 m
    Engine world(w.net, w.classes, SimConfig::with_dt(dt));
    world.add_vehicle(ClassId(0), w.lane, 5.0, 10.0);  // gap 6 m at 10 m/s
    world.run(static_cast<int>(std::lround(3.0 / dt)));
    EXPECT_NEAR(world.vehicles().x[0], 5.0 + 100.0 / 18.0, 1e-9) << dt;
    EXPECT_EQ(world.vehicles().v[0], 0.0);
  }
}

TEST(Engine, CollisionStopsTheRunNamingVehicleAndStep) {
  OneLane w("idm", {}, 100.0);
  Engine world(w.net, w.classes, SimConfig::with_dt(0.05));
  world.add_vehicle(ClassId(0), w.lane, 50.0, 0.0);
  world.add_vehicle(ClassId(0), w.lane, 47.0, 0.0);  // overlaps: gap -2 m
  try {
    world.step();
    FAIL() << "no violation";
  } catch (const InvariantViolation& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("collision at step 0"), std::string::npos) << m;
    EXPECT_NE(m.find("vehicle 1"), std::string::npos) << m;
    EXPECT_NE(m.find("gap -2"), std::string::npos) << m;
  }
}

// A ring (lane successor is itself): leaders wrap around; vehicles keep their order, none
// collides, and with equal spacing all settle at the equilibrium speed of that spacing.
TEST(Engine, RingRoadLeadersWrapAround) {
  OneLane w("iidm-paper", {{"delta1", 8.0}, {"delta2", 4.0}}, 400.0, true);
  Engine world(w.net, w.classes, SimConfig::with_dt(0.05));
  for (int k = 0; k < 10; ++k) world.add_vehicle(ClassId(0), w.lane, 400.0 - 40.0 * k - 1.0, 0.0);
  world.run(20 * 60 * 5);  // 5 minutes
  ASSERT_EQ(world.lane_order(w.lane).size(), 10u);
  // spacing 40 m, gap 35 m = g_min + v tau  =>  v = 31 / 2.05 (below v_max)
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(world.vehicles().v[k], 31.0 / 2.05, 1e-3);
  EXPECT_EQ(world.vehicle_updates(), 10 * 20 * 60 * 5);
}

// A 200 m lane into a 500 m one through a stop line of signal "tl" (60 s red, then 60 s
// green), a detector just past the line, and one vehicle at the lane start at 10 m/s.
struct SignalScene {
  OneLane w{"iidm-paper", {{"delta1", 8.0}, {"delta2", 4.0}}, 200.0};
  LaneId after = w.net.add_lane(w.net.add_link("M"), 500.0, 20.0);
  SignalId s = w.net.add_signal({"tl", 0.0, {{60.0, "r"}, {60.0, "G"}}});
  SignalScene() {
    w.net.connect(w.lane, after, 's', StopLine{s, 0});
    w.net.add_detector("bar", after, 0.0);
  }
  Engine start() const {
    Engine world(w.net, w.classes, SimConfig::with_dt(0.05));
    world.add_vehicle(ClassId(0), w.lane, 0.0, 10.0);
    return world;
  }
};

// A command between steps (SUMO's setPhase): the signal shows that phase for the given duration,
// then runs its phases in order from there by their durations, no longer by its cycle.
TEST(Engine, SwitchedSignalShowsThePhaseThenRunsItsProgramFromThere) {
  const SignalScene scene;
  const SignalId s = scene.s;
  Engine world = scene.start();
  world.run(20 * 30);  // t = 30 s: red since 0, the vehicle waits at the line
  EXPECT_TRUE(world.crossings().empty());
  EXPECT_THROW(world.set_signal_phase(s, 2, 10.0), InputError);
  EXPECT_THROW(world.set_signal_phase(s, 1, 0.0), InputError);
  world.set_signal_phase(s, 1, 15.0);  // green from t = 30 s to 45 s
  EXPECT_EQ(world.signals().phase[0], 1);
  EXPECT_EQ(world.signals().at(s, 0), 'G');
  world.run(20 * 14);  // t = 44 s: green, the vehicle has crossed (it would wait to 60 s)
  EXPECT_EQ(world.signals().at(s, 0), 'G');
  ASSERT_EQ(world.crossings().size(), 1u);
  EXPECT_GT(world.crossings()[0].t, 30.0);
  EXPECT_LT(world.crossings()[0].t, 45.0);
  world.run(20 * 2);  // t = 46 s: phase 0 (red) for its 60 s, to 105 s, where the cycle had green
  EXPECT_EQ(world.signals().phase[0], 0);
  world.run(20 * 58);  // t = 104 s
  EXPECT_EQ(world.signals().at(s, 0), 'r');
  world.run(20 * 2);  // t = 106 s: phase 1 again
  EXPECT_EQ(world.signals().phase[0], 1);
  // the phase's own duration when none is given
  world.set_signal_phase(s, 0);
  world.run(20 * 59);
  EXPECT_EQ(world.signals().phase[0], 0);
  world.run(20 * 2);
  EXPECT_EQ(world.signals().phase[0], 1);
}

// A red stop line holds the vehicle with its front at the line; green releases it.
TEST(Engine, RedStopLineHoldsThenGreenReleases) {
  const SignalScene scene;
  Engine world = scene.start();
  world.run(20 * 59);
  EXPECT_TRUE(world.crossings().empty());
  EXPECT_LT(world.vehicles().v[0], 0.05);
  EXPECT_NEAR(world.vehicles().x[0], 200.0, 0.5);
  EXPECT_LE(world.vehicles().x[0], 200.0);
  world.run(20 * 20);
  ASSERT_EQ(world.crossings().size(), 1u);
  EXPECT_GT(world.crossings()[0].t, 60.0);
}

TEST(Engine, DelayedInsertionWhenTheEntryIsOccupied) {
  OneLane w("iidm-paper", {}, 500.0);
  Engine world(w.net, w.classes, SimConfig::with_dt(0.05));
  world.add_vehicle(ClassId(0), w.lane, 6.0, 0.0);  // standing near the entry
  Departure d;
  d.step = 0;
  d.cls = ClassId(0);
  d.lane = w.lane;
  d.pos = DepartPos::kGiven;  // the front at 0, at rest
  d.speed = DepartSpeed::kGiven;
  world.schedule(d);
  world.step();
  EXPECT_EQ(world.waiting(), 1u);
  EXPECT_EQ(world.delayed_insertions(), 1);
  EXPECT_EQ(world.vehicles().size(), 1u);
}

}  // namespace
}  // namespace psim

namespace psim {
namespace {

// The safety bound (docs/engine.md, "Safe by construction"): after a ballistic step at
// safe_accel, the vehicle can exactly stop behind where its leader stops braking at b_l.
TEST(SafeAccel, LeavesExactlyTheRoomToStopBehindTheLeader) {
  const double b = 9.0, b_l = 9.0;
  for (const double dt : {0.05, 0.5, 1.0})
    for (const double v : {5.0, 15.0, 30.0})
      for (const double v_l : {0.0, 4.0, 15.0})
        for (const double gap : {2.0, 10.0, 30.0}) {
          const double a = safe_accel(v, gap, v_l, b_l, b, dt);
          const Motion mo = ballistic_step(v, a, dt);
          const double v_l1 = std::max(0.0, v_l - b_l * dt);
          const double dx_l = v_l1 > 0.0 ? 0.5 * (v_l + v_l1) * dt : v_l * v_l / (2.0 * b_l);
          const double leader_stops = gap + dx_l + v_l1 * v_l1 / (2.0 * b_l);
          const double i_stops = mo.dx + mo.v1 * mo.v1 / (2.0 * b);
          EXPECT_NEAR(i_stops, leader_stops, 1e-9) << "dt " << dt << " v " << v << " v_l " << v_l << " gap " << gap;
        }
  // far behind, it does not bind: more than any kernel's acceleration
  EXPECT_GT(safe_accel(15.0, 200.0, 15.0, 9.0, 9.0, 0.05), 10.0);
}

}  // namespace
}  // namespace psim
