// Networks written without internal lanes (netconvert/netgenerate --no-internal-links; docs/sumo.md):
// a 3x3 grid written with and without them (tests/data/sumo/grid3*.net.xml; each file says
// how netgenerate made it) has the right of way its request rows say, and runs without
// collisions.
#include <gtest/gtest.h>

#include <filesystem>
#include <pugixml.hpp>
#include <set>
#include <vector>

#include "io/sumo/scenario_reader.hpp"
#include "run/from_sumo.hpp"
#include "run/pipeline.hpp"
#include "sumo_config.hpp"

namespace psim {
namespace {

namespace fs = std::filesystem;

// A configuration of `net` with the grid's flows.
fs::path config(const std::string& net, double step) {
  return test::sumo_config(net + std::to_string(step), net, "grid3.rou.xml", step);
}

// The response rows of junction B1 (the traffic light) as the file writes them.
std::vector<std::string> responses(const std::string& net) {
  pugi::xml_document doc;
  EXPECT_TRUE(doc.load_file((test::kSumoData / net).c_str()));
  std::vector<std::string> rows;
  for (pugi::xml_node r : doc.child("net").find_child_by_attribute("junction", "id", "B1").children("request"))
    rows.push_back(r.attribute("response").value());
  return rows;
}

// At the signal every movement carries its link index, which is also its request index:
// each one yields to exactly the movements whose bits are set in its response row (read
// right to left), whether the junction has internal lanes or not.
TEST(SumoNoInternalLanes, MovementsYieldAsTheRequestRowsSay) {
  for (const char* file : {"grid3.net.xml", "grid3_no_internal.net.xml"}) {
    const SumoScenario s = read_sumo_scenario(config(file, 1.0).string());
    const Network& net = s.net.net;
    const std::vector<std::string> rows = responses(file);
    ASSERT_EQ(rows.size(), 16u) << file;
    int checked = 0, yielding = 0;
    for (const Connection& c : net.connections) {
      if (!c.stop || net.link(net.lane(c.from).link).internal) continue;
      const std::string& row = rows[static_cast<std::size_t>(c.stop->link_index)];
      std::set<int> want, got;
      for (std::size_t q = 0; q < row.size(); ++q)
        if (row[row.size() - 1 - q] == '1') want.insert(static_cast<int>(q));
      for (ConnectionId f : c.foes) got.insert(net.connection(f).stop->link_index);
      EXPECT_EQ(got, want) << file << " link " << c.stop->link_index;
      ++checked;
      yielding += !want.empty();
    }
    EXPECT_EQ(checked, 16) << file;
    EXPECT_GT(yielding, 8) << file;
  }
  // without internal lanes every movement crosses its junction on a junction lane of 0.1 m
  const SumoScenario flat = read_sumo_scenario(config("grid3_no_internal.net.xml", 1.0).string());
  for (const Connection& c : flat.net.net.connections)
    if (!flat.net.net.link(flat.net.net.lane(c.from).link).internal) {
      ASSERT_TRUE(c.via.valid());
      EXPECT_DOUBLE_EQ(flat.net.net.lane(c.via).length, 0.1);
    }
}

TEST(SumoNoInternalLanes, RunsWithoutCollisionsAtEveryStepSize) {
  for (double step : {0.1, 0.5, 1.0}) {
    const RunResult r = run_scenario(sumo_scenario(read_sumo_scenario(config("grid3_no_internal.net.xml", step).string())), {});
    EXPECT_EQ(r.collisions, 0) << step;
    EXPECT_EQ(r.arrived, r.inserted) << step;
    EXPECT_GT(r.arrived, 300u) << step;
  }
}

}  // namespace
}  // namespace psim
