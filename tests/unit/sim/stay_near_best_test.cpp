// Discretionary lane changes that keep near the lanes the route needs, as SUMO's LC2013 does
// (LaneChangeConfig::stay_near_best; sim/lane_change.cpp, docs/engine.md "Lane changes"), on a
// straight street of 13.89 m/s.
#include <gtest/gtest.h>

#include "model/vehicle_class.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

SimConfig sumo_like(double dt, bool near_best) {
  SimConfig cfg = SimConfig::with_dt(dt);
  cfg.on_collision = SimConfig::OnCollision::kCount;
  cfg.lane_change.mandatory_distance = 400.0;
  cfg.lane_change.interval = 1.0;
  cfg.lane_change.distance_per_lane = true;
  cfg.lane_change.followers_help = true;
  cfg.lane_change.stay_near_best = near_best;
  return cfg;
}

// On a 650 m three-lane street whose left lane leads only off the route, a vehicle in the
// middle lane at 13.89 m/s, 150 m along, behind a slower one (at most 10 m/s, 25 m ahead, and
// kept in its lane; the right lane is as slow) would gain speed on the free left lane, where 500 m are left: more
// than the 400 m a lane must go on to be kept, but a change could not be undone in time. That
// takes twice (the lanes to cross back, plus 2) its urgent distance to the left: 20 s at its
// look-ahead speed (13.89 m/s, decaying by a tenth of the difference a second towards 10 m/s)
// and twice its length and minimal gap, 592 m at first and still about 480 m after 5 s, when
// about 450 m are left. So it stays; without that rule it changes within a few seconds.
TEST(StayNearBest, NoChangeForSpeedThatCouldNotBeUndoneInTime) {
  for (double dt : {1.0, 0.5, 0.1})
    for (bool near_best : {true, false}) {
      const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
      const ClassId ordinary = classes.find("ordinary");
      Network net;
      const LinkId road = net.add_link("road"), on = net.add_link("on"), off = net.add_link("off");
      const LaneId l0 = net.add_lane(road, 650.0, 13.89), l1 = net.add_lane(road, 650.0, 13.89),
                   l2 = net.add_lane(road, 650.0, 13.89);
      const LaneId on0 = net.add_lane(on, 3000.0, 13.89), on1 = net.add_lane(on, 3000.0, 13.89);
      net.connect(l0, on0, 's');
      net.connect(l1, on1, 's');
      net.connect(l2, net.add_lane(off, 3000.0, 13.89), 'l');
      Engine w(net, classes, sumo_like(dt, near_best));
      const RouteId route = w.add_route({"r", {road, on}});
      // two slow vehicles that keep their lanes (a lane command, SUMO's changeLane)
      for (const auto& [lane, x] : {std::pair{l1, 180.0}, std::pair{l0, 175.0}}) {
        const VehicleId slow = w.add_vehicle(ordinary, lane, x, 10.0, route);
        w.set_max_speed(slow, 10.0);
        w.change_lane(slow, net.lane(lane).index, 60.0);
      }
      const VehicleId i = w.add_vehicle(ordinary, l1, 150.0, 13.89, route);
      bool left_lane = false;
      for (int s = 0; s < static_cast<int>(10.0 / dt + 0.5); ++s) {
        w.step();
        if (w.vehicles().lane[i.index()] == l2) left_lane = true;
      }
      EXPECT_EQ(left_lane, !near_best) << dt;
      EXPECT_EQ(w.counters().collisions, 0);
    }
}

}  // namespace
}  // namespace psim
