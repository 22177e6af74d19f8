// A vehicle waiting at its wait point inside a junction (SUMO's internal junction, here a
// U-turn at a priority junction) yields there: the major vehicle that merges into the same
// lane does not wait for it (docs/engine.md, "Junctions"). On a netgenerate spider with
// randomTrips demand (tests/data/sumo/spider.*; the files say how they were made) the two
// waited for each other: mean waiting time 104 s, against SUMO 1.15's 4.14 s (mean duration
// 49.50 s); platoonsim now 1.36 s (42.51 s), measured 2026-12-16. At 0.5 s steps another
// standstill inside junction B4 remains (23.8 s mean waiting, SUMO 2.78 s; docs/sumo.md,
// "Generated networks"), so this test holds 1 s and 0.1 s.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../../cli/cli_util.hpp"
#include "io/sumo/scenario_reader.hpp"
#include "run/from_sumo.hpp"
#include "run/pipeline.hpp"

namespace psim {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(PSIM_SOURCE_DIR) / "tests/data/sumo";

TEST(JunctionWaitPoint, AWaitingUTurnDoesNotHoldTheMajorStream) {
  for (double step : {1.0, 0.1}) {
    const fs::path dir = test::scratch("spider" + std::to_string(step));
    fs::create_directories(dir);
    std::ofstream(dir / "run.sumocfg") << "<configuration><input><net-file value=\"" << (kData / "spider.net.xml").string()
                                       << "\"/><route-files value=\"" << (kData / "spider.rou.xml").string()
                                       << "\"/></input><time><step-length value=\"" << step
                                       << "\"/></time></configuration>\n";
    const RunResult r = run_scenario(sumo_scenario(read_sumo_scenario((dir / "run.sumocfg").string())), {});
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
