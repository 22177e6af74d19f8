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

}  // namespace
}  // namespace psim
