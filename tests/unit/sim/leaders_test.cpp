// The leaders phase's loop for plain lanes (sim/leaders.cpp, follow_plain) against its
// general path: an obstacle behind every vehicle changes nothing ahead of them, but makes
// the lane take the general path for each vehicle. Both runs must agree to the bit, for a
// lane of one model (the loop's open batch), of mixed models, and of a run of one model
// followed by mixed ones (the loop switches from its open batch to the table look-up).
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "exp/queue_discharge.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

struct Trace {
  std::vector<double> x, v, gap;
  int moved_on = 0;  // vehicles past the queue's lane at the end
};

// A queue of mixed classes (ordinary, ACC, CACC) standing behind the end of a 600 m lane with
// two ways out, each vehicle taking one of them, released at t = 0: the start wave, CACC
// vehicles behind one another, free flow, right-turners ahead of vehicles that must stop at the straight
// way's red, and vehicles near the lane's end (where the loop hands them to the general path)
// all occur within 120 s. With `obstacle`, a standing obstacle at the lane's start, behind
// every vehicle.
enum class Mix { kMixed, kOneClass, kRunThenMixed };

Trace run_queue(double dt, bool obstacle, Mix mix) {
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  RandomStream rng("plain-lane-test", 1);
  std::vector<ClassId> cls;
  for (int k = 0; k < 60; ++k) {
    const ClassId random(static_cast<int>(rng.uniform() * 3.0));
    cls.push_back(mix == Mix::kOneClass ? ClassId(0) : mix == Mix::kRunThenMixed && k < 30 ? ClassId(1) : random);
  }
  Network net;
  const LinkId queue = net.add_link("queue"), straight = net.add_link("straight"), right = net.add_link("right");
  const LaneId lane = net.add_lane(queue, 600.0, 20.0);
  // the straight way has a signal (20 s green, 4 s yellow, 16 s red), the right turn none
  SignalProgram program{"s", 0.0, {{20.0, "G"}, {4.0, "y"}, {16.0, "r"}}};
  const SignalId signal = net.add_signal(program);
  net.connect(lane, net.add_lane(straight, 3000.0, 20.0), 's', StopLine{signal, 0});
  net.connect(lane, net.add_lane(right, 3000.0, 8.0), 'r');
  if (obstacle) net.add_obstacle(lane, 1.0, 1.0);
  const std::vector<double> x0 = queue_positions(cls, classes);
  Engine w(net, classes, SimConfig::with_dt(dt));
  // straight and right at random: the vehicle ahead often leaves by the other way
  const RouteId routes[] = {w.add_route({"s", {queue, straight}}), w.add_route({"r", {queue, right}})};
  for (std::size_t k = 0; k < cls.size(); ++k)
    w.add_vehicle(cls[k], lane, 590.0 + x0[k], 0.0, routes[rng.uniform() < 0.5 ? 0 : 1]);
  Trace t;
  const int steps = static_cast<int>(120.0 / dt + 0.5);
  for (int s = 0; s < steps; ++s) {
    w.step();
    const VehicleTable& veh = w.vehicles();
    t.x.insert(t.x.end(), veh.x.begin(), veh.x.end());
    t.v.insert(t.v.end(), veh.v.begin(), veh.v.end());
    t.gap.insert(t.gap.end(), veh.gap.begin(), veh.gap.end());
  }
  for (const LaneId l : w.vehicles().lane) t.moved_on += l != lane;
  return t;
}

TEST(PlainLane, GivesWhatTheGeneralPathGives) {
  for (const Mix mix : {Mix::kMixed, Mix::kOneClass, Mix::kRunThenMixed})
    for (double dt : {0.05, 0.5, 1.0}) {
      const int m = static_cast<int>(mix);
      const Trace plain = run_queue(dt, false, mix), general = run_queue(dt, true, mix);
      ASSERT_EQ(plain.x.size(), general.x.size()) << dt;
      for (std::size_t k = 0; k < plain.x.size(); ++k) {
        ASSERT_EQ(plain.x[k], general.x[k]) << "mix " << m << ", dt " << dt << ", record " << k;
        ASSERT_EQ(plain.v[k], general.v[k]) << "mix " << m << ", dt " << dt << ", record " << k;
        ASSERT_EQ(plain.gap[k], general.gap[k]) << "mix " << m << ", dt " << dt << ", record " << k;
      }
      // the queue has discharged: more than a third of it went on past the lane's end
      EXPECT_GT(plain.moved_on, 20) << "mix " << m << ", dt " << dt;
      EXPECT_EQ(plain.moved_on, general.moved_on) << "mix " << m << ", dt " << dt;
    }
}

}  // namespace
}  // namespace psim
