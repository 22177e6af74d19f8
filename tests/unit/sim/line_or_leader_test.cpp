// A lane's front vehicle held by a red line takes as its leader, instead of the line, a vehicle
// that has crossed the line but whose tail still reaches back over it, when that leaves it less
// room: the leader's stopping distance counted as the follower's model counts it (Road::room;
// sim/road.cpp). A speed model's leader (Krauss: it moves v(t + dt) dt per step) from 3.3 m/s at
// 1 s steps and b = 4.5 m/s^2 stops within the step without moving; counted as v^2 / 2b
// (1.2 m), the line looked nearer, the follower drove up to it and into the leader's tail
// (Bologna's acosta, edge 59 into junction 39a, with discretionary changes every 3 s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "io/class_file.hpp"
#include "model/cf/model.hpp"
#include "model/vehicle_class.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

struct Outcome {
  std::int64_t collisions = 0;
  double least_gap = 1e9;  // m, the follower's front to the leader's tail, over the run
};

// A 100 m lane into a 20 m junction lane and on into a 500 m lane, through a line that is red
// throughout. The leader is on the junction lane with its tail 0.13 m back over the line,
// 0.13 m behind an obstacle, at a speed it sheds within one step (3.3 m/s at 1 s steps, at most
// 0.75 b dt): it stops at once. The follower is 4.53 m before the line at 3.2 m/s. Krauss
// without dawdling, SUMO's defaults (b 4.5 m/s^2, accel 2.6 m/s^2, tau 1 s, 5 m long), minimal
// gap 1 m (Bologna's smallest).
Outcome run(double dt) {
  const std::vector<VehicleClassSpec> specs = parse_class_toml(
      "[class.ordinary]\nmodel = \"krauss\"\nsigma = 0.0\ng_min = 1.0\nb = 4.5\na_max = 2.6\ntau = 1.0\nlength = 5.0\n",
      "krauss.toml", default_class_specs());
  const ClassTable classes = build_class_table(specs, "paper-table");
  const ClassId car = classes.find("ordinary");
  const double length = classes[car].length;
  Network net;
  const LinkId a = net.add_link("a"), j = net.add_link("j", NodeId(), NodeId(), true), b = net.add_link("b");
  const LaneId approach = net.add_lane(a, 100.0, 13.89), inside = net.add_lane(j, 20.0, 13.89);
  const LaneId after = net.add_lane(b, 500.0, 13.89);
  const SignalId red = net.add_signal({"tl", 0.0, {{1000.0, "r"}}});
  net.connect(approach, after, 's', StopLine{red, 0}, inside);
  const double leader_front = length - 0.13;
  net.add_obstacle(inside, leader_front + 0.13 + 0.5, 0.5);
  SimConfig cfg = SimConfig::with_dt(dt);
  cfg.on_collision = SimConfig::OnCollision::kCount;
  Engine w(net, classes, cfg);
  const double v_leader = std::min(3.3, 0.75 * kinematics(classes[car].model).b * dt);
  const VehicleId leader = w.add_vehicle(car, inside, leader_front, v_leader);
  const VehicleId follower = w.add_vehicle(car, approach, 100.0 - 4.53, 3.2);
  Outcome out;
  for (int s = 0; s < static_cast<int>(10.0 / dt + 0.5); ++s) {
    w.step();
    const VehicleTable& veh = w.vehicles();
    // the leader's tail on the approach's coordinates: its position on the junction lane past
    // the approach's end
    const double tail = 100.0 + veh.x[leader.index()] - veh.length[leader.index()];
    if (veh.lane[follower.index()] == approach) out.least_gap = std::min(out.least_gap, tail - veh.x[follower.index()]);
  }
  out.collisions = w.counters().collisions;
  return out;
}

TEST(LineOrLeader, AFollowerHeldByALineStopsBehindALeaderStillOverIt) {
  for (const double dt : {1.0, 0.5, 0.1, 0.05}) {
    const Outcome o = run(dt);
    EXPECT_EQ(o.collisions, 0) << "dt " << dt;
    EXPECT_GT(o.least_gap, 0.0) << "dt " << dt;
  }
}

}  // namespace
}  // namespace psim
