// Collisions counted rather than stopped at (SUMO runs) are each recorded: when, who, where,
// how far they overlap and what moved them there (docs/scenarios.md, collisions.csv).
#include <gtest/gtest.h>

#include <string>

#include "io/class_file.hpp"
#include "net/network.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

TEST(CollisionLog, EachCollisionIsRecordedWithItsVehiclesAndCause) {
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  Network net;
  const LaneId lane = net.add_lane(net.add_link("road"), 1000.0, 15.0);
  SimConfig cfg = SimConfig::with_dt(0.5);
  cfg.on_collision = SimConfig::OnCollision::kCount;
  Engine w(net, classes, cfg);
  // vehicle 1 has its front 2 m past the tail of vehicle 0 (length 5, tail at 95 m)
  const VehicleId front = w.add_vehicle(ClassId(0), lane, 100.0, 5.0);
  const VehicleId back = w.add_vehicle(ClassId(0), lane, 97.0, 5.0);
  w.step();
  ASSERT_EQ(w.collisions(), 1);
  ASSERT_EQ(w.collision_events().size(), 1u);
  const CollisionEvent& c = w.collision_events().front();
  EXPECT_EQ(c.vehicle, back);
  EXPECT_EQ(c.leader, front);
  EXPECT_EQ(c.lane, lane);
  EXPECT_EQ(c.leader_lane, lane);
  EXPECT_NEAR(c.gap, -2.0, 1e-9);
  EXPECT_DOUBLE_EQ(c.v, 5.0);
  EXPECT_EQ(std::string(c.cause), "insertion");
  // it stays one collision while they overlap (counted once, as SUMO does)
  w.run(4);
  EXPECT_EQ(w.collision_events().size(), static_cast<std::size_t>(w.collisions()));
}

}  // namespace
}  // namespace psim
