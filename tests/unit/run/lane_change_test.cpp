// Mandatory lane changes on SUMO networks (docs/engine.md, "Lane changes"): the lanes a route
// still has to cross count in the route plan, and a Krauss vehicle finds its gaps at any step
// length. The network: ab (2 lanes) -> bc (3 lanes; the new left lane alone leads to the left
// turn cn) -> cd; left-turners start in ab's right lane (tests/data/sumo/left_turn_lanes.*).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>
#include <vector>

#include "io/sumo/scenario_reader.hpp"
#include "run/from_sumo.hpp"
#include "run/pipeline.hpp"
#include "sumo_config.hpp"

namespace psim {
namespace {

// Where a lane's run ends, the route plan counts the lanes to cross to one that goes on: on
// bc two from its right lane, one from the middle, none from the left lane (the turn goes on
// to the route's end); on ab the same as the lane of bc each lane leads to.
TEST(MandatoryLaneChange, TheRoutePlanCountsTheLanesToCross) {
  const Scenario s = sumo_scenario(
      read_sumo_scenario(test::sumo_config("lc_plan", "left_turn_lanes.net.xml", "left_turn_lanes.rou.xml", 1.0).string()));
  int checked = 0;
  for (std::size_t r = 0; r < s.routes.size(); ++r) {
    const Route& route = s.routes[r];
    if (s.net.link(route.links.back()).id != "cn") continue;
    ASSERT_EQ(route.links.size(), 3u);
    const RoutePlan& plan = s.plans[r];
    const auto ab = plan.at(0), bc = plan.at(1);
    ASSERT_EQ(ab.size(), 2u);
    ASSERT_EQ(bc.size(), 3u);
    EXPECT_EQ(plan.width, 0u);  // links of 2, 3 and 1 lanes: the positions are indexed
    EXPECT_EQ(plan.first.size(), 4u);
    EXPECT_EQ(bc[0].cross, 2);
    EXPECT_EQ(bc[1].cross, 1);
    EXPECT_EQ(bc[2].cross, 0);
    EXPECT_EQ(ab[0].cross, 2);
    EXPECT_EQ(ab[1].cross, 1);
    ++checked;
  }
  EXPECT_EQ(checked, 1);
}

// 3000 through vehicles an hour and 600 left-turners for 10 minutes. SUMO 1.15 on these files
// (mean duration, s): through 87.0 / 86.5 / 86.6, left 87.0 / 87.0 / 86.7 at 1 / 0.5 / 0.1 s
// steps. platoonsim had taken 148.6 and 261.1 s at 0.1 s: a Krauss follower's speed change of
// one step, read as an acceleration, made every gap look unsafe at short steps, so the
// left-turners stayed in the right lane to its end and stood there.
TEST(MandatoryLaneChange, LeftTurnersCrossTwoLanesAtEveryStepLength) {
  const std::vector<std::tuple<double, double, double>> sumo = {{1.0, 87.0, 87.0}, {0.5, 86.5, 87.0}, {0.1, 86.6, 86.7}};
  for (const auto& [dt, through, left] : sumo) {
    const auto cfg = test::sumo_config("lc_run" + std::to_string(dt), "left_turn_lanes.net.xml",
                                       "left_turn_lanes.rou.xml", dt);
    const RunResult r = run_scenario(sumo_scenario(read_sumo_scenario(cfg.string())), {});
    EXPECT_EQ(r.arrived, 600u) << dt;
    EXPECT_EQ(r.collisions, 0) << dt;
    double sum[2] = {0.0, 0.0};
    int n[2] = {0, 0};
    for (const TripRecord& t : r.trips) {
      const int k = t.name.rfind("left", 0) == 0 ? 1 : 0;
      sum[k] += t.travel_time;
      ++n[k];
    }
    ASSERT_EQ(n[0], 500) << dt;
    ASSERT_EQ(n[1], 100) << dt;
    EXPECT_NEAR(sum[0] / n[0], through, 0.05 * through) << dt;
    EXPECT_NEAR(sum[1] / n[1], left, 0.05 * left) << dt;
  }
}

}  // namespace
}  // namespace psim
