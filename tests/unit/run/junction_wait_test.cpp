// A vehicle that will wait at its wait point inside a junction (SUMO's internal junction,
// here U-turns and left turns at priority junctions) yields there: the major vehicle that
// merges into the same lane does not wait for it, whether it is already on its junction lane
// or still on the lane before (docs/engine.md, "Junctions"). On a netgenerate spider with
// randomTrips demand (tests/data/sumo/spider.*; the files say how they were made) they waited
// for each other: mean waiting time 104 s at 1 s steps (the first case) and 23.8 s at 0.5 s
// (the second), against SUMO 1.15's 4.14 s and 2.78 s; platoonsim now 1.1 / 0.7 / 0.5 s at
// 1 / 0.5 / 0.1 s (SUMO 4.1 / 2.8 / 3.5 s), measured 2026-12-16.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/sumo/scenario_reader.hpp"
#include "run/from_sumo.hpp"
#include "run/pipeline.hpp"
#include "sumo_config.hpp"

namespace psim {
namespace {

namespace fs = std::filesystem;

TEST(JunctionWaitPoint, AWaitingUTurnDoesNotHoldTheMajorStream) {
  for (double step : {1.0, 0.5, 0.1}) {
    const fs::path cfg = test::sumo_config("spider" + std::to_string(step), "spider.net.xml", "spider.rou.xml", step);
    const RunResult r = run_scenario(sumo_scenario(read_sumo_scenario(cfg.string())), {});
    ASSERT_EQ(r.arrived, 267u) << step;
    EXPECT_EQ(r.collisions, 0) << step;
    double waiting = 0.0;
    for (const TripRecord& t : r.trips) waiting += t.waiting;
    // SUMO's 4.14 s with room for our own gap acceptance; standing for each other gave 104 s
    EXPECT_LT(waiting / static_cast<double>(r.trips.size()), 10.0) << step;
  }
}

// A U-turn waiting at its wait point inside a signalized junction goes on waiting when its
// signal turns yellow or red: the through vehicles too near their line to stop pass on yellow
// (tests/data/sumo/grid3tl*). It had taken its own yellow for a free way (and, standing on
// its wait point up to rounding or having crept 2 mm past it, for a point already passed) and
// drove into the through vehicle: 1 collision at 1 s steps here, 20 on a 40x40 grid with
// 10 000 vehicles in 300 s. SUMO 1.15: mean duration 101.1 / 85.0 / 84.5 s at 1 / 0.5 / 0.1 s
// (platoonsim 89.7 / 82.4 / 82.5 s, measured 2026-12-17).
TEST(JunctionWaitPoint, AUTurnKeepsWaitingThroughTheYellow) {
  const double sumo[] = {101.13, 84.97, 84.52};
  int k = 0;
  for (double step : {1.0, 0.5, 0.1}) {
    const fs::path cfg =
        test::sumo_config("grid3tl" + std::to_string(step), "grid3tl.net.xml", "grid3tl_uturn.rou.xml", step);
    const RunResult r = run_scenario(sumo_scenario(read_sumo_scenario(cfg.string())), {});
    ASSERT_EQ(r.arrived, 429u) << step;
    EXPECT_EQ(r.collisions, 0) << step;
    double duration = 0.0;
    for (const TripRecord& t : r.trips) duration += t.travel_time;
    EXPECT_NEAR(duration / static_cast<double>(r.trips.size()), sumo[k++], 0.15 * 101.13) << step;
  }
}

}  // namespace
}  // namespace psim
