// Left turns that wait inside the junction for oncoming through traffic, beside SUMO 1.15
// (docs/engine.md, "Junctions"; docs/sumo.md, "Left turns against oncoming traffic"). The
// junction is tools/sumo/left_turn_capacity.py's (tests/data/sumo/left_turn_junction.net.xml,
// made by its netconvert call): 1000 left turns an hour asked of one lane, against 600 or 900
// oncoming through vehicles an hour, Krauss with dawdling 0.5 (Bologna's passenger cars).
// SUMO 1.15 turned left, in the hour, at 1 / 0.5 / 0.1 s steps (means of seeds 1-8, measured
// with that tool on 2026-12-24): 530 / 579 / 670 against 600 an hour, 327 / 349 / 392 against
// 900. Before SUMO's leave time and an approach as if to stop, platoonsim took 13 % fewer at 1 s
// against 900 an hour and 11-24 % more at 0.5 and 0.1 s; with them 7-8 % off at 0.1 and 0.5 s;
// with the follower's yield at the wait point too, up to 22 % fewer at 0.1 s (three of the six
// cases outside 8 %). With SUMO's cautious approach as a bound on the speed, foes counted once
// in sight and their arrival up to their own desired speed (docs/engine.md, "Junctions"): 1.4-
// 6.6 % more.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/sumo/scenario_reader.hpp"
#include "run/from_sumo.hpp"
#include "run/pipeline.hpp"
#include "sumo_config.hpp"

namespace psim {
namespace {

namespace fs = std::filesystem;

// Left turns that arrived in the hour, over seeds 1-3.
double left_turns(double oncoming, double step) {
  std::ostringstream demand;
  demand
      << "<routes>\n"
         "  <vType id=\"car\" accel=\"2.6\" decel=\"4.5\" sigma=\"0.5\" length=\"5\" minGap=\"1.5\" maxSpeed=\"70\"/>\n"
         "  <flow id=\"left\" type=\"car\" begin=\"0\" end=\"3600\" vehsPerHour=\"1000\" from=\"sc\" to=\"cw\" "
         "departSpeed=\"max\"/>\n"
         "  <flow id=\"through\" type=\"car\" begin=\"0\" end=\"3600\" vehsPerHour=\""
      << oncoming << "\" from=\"nc\" to=\"cs\" departSpeed=\"max\"/>\n</routes>\n";
  const fs::path cfg = test::sumo_scene("minor_link_" + std::to_string(oncoming) + "_" + std::to_string(step),
                                        "left_turn_junction.net.xml", demand.str(), step, 3600);
  double total = 0.0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SumoReadOptions opt;
    opt.seed = seed;
    const RunResult r = run_scenario(sumo_scenario(read_sumo_scenario(cfg.string(), opt)), {});
    EXPECT_EQ(r.collisions, 0) << oncoming << " an hour, " << step << " s, seed " << seed;
    for (const TripRecord& t : r.trips) total += t.origin == "sc" ? 1.0 : 0.0;
  }
  return total / 3.0;
}

TEST(MinorLink, LeftTurnsTakeTheGapsInOncomingTrafficThatSumoTakes) {
  struct Case {
    double oncoming, step, sumo;
  };
  for (const Case c : {Case{600, 1.0, 530}, Case{600, 0.5, 579}, Case{600, 0.1, 670}, Case{900, 1.0, 327},
                       Case{900, 0.5, 349}, Case{900, 0.1, 392}})
    EXPECT_NEAR(left_turns(c.oncoming, c.step), c.sumo, 0.08 * c.sumo) << c.oncoming << " an hour, " << c.step << " s";
}

}  // namespace
}  // namespace psim
