// The FCD output (docs/outputs.md, "FCD") of a scene whose trajectories are known in closed form:
// two vehicles at the speed limit on a straight one-lane road, 200 m apart. At v = v0 the IIDM's
// free-road term is 0 and the gap term is too (the gap is far above s* = g_min + v tau), so both
// keep x(t) = x0 + v t; on the map that is x = r + x(t) (the lane starts the node radius r east
// of node a), y = 0 (a one-way lane is centred on its nodes' line), heading east (90 degrees).
#include "run/fcd.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../../cli/cli_util.hpp"
#include "io/class_file.hpp"
#include "io/npz/npz.hpp"
#include "io/scenario_file.hpp"
#include "run/demand.hpp"
#include "run/from_toml.hpp"
#include "run/load.hpp"
#include "run/pipeline.hpp"
#include "sumo_config.hpp"

namespace psim {
namespace {

namespace fs = std::filesystem;

constexpr const char* kRoad = R"(
[scenario]
name = "road"
dt = 0.5
end = 20
[[node]]
id = "a"
x = 0
y = 0
radius = 10
[[node]]
id = "b"
x = 1000
y = 0
radius = 10
[[link]]
id = "ab"
from = "a"
to = "b"
speed = 15
)";

template <class T>
std::vector<T> column(const std::map<std::string, NpyArray>& npz, const std::string& name) {
  const NpyArray& a = npz.at(name);
  EXPECT_EQ(a.bytes.size(), a.size * sizeof(T)) << name;
  std::vector<T> v(a.size);
  std::memcpy(v.data(), a.bytes.data(), a.bytes.size());
  return v;
}

TEST(Fcd, TwoVehiclesAtTheSpeedLimitFollowTheirClosedForm) {
  Scenario s = toml_scenario(parse_scenario_toml(kRoad, "road.toml"),
                             build_class_table(default_class_specs(), "paper-table"));
  const LaneId lane = s.net.link(s.find_link("ab")->first).lanes.front();
  const ClassId ordinary = s.classes.find("ordinary");
  s.initial.push_back({ordinary, lane, 300.0, 15.0, RouteId()});
  s.initial.push_back({ordinary, lane, 100.0, 15.0, RouteId()});
  const double length = s.classes[ordinary].length;

  const fs::path file = test::scratch("fcd_closed_form") / "fcd.npz";
  fs::create_directories(file.parent_path());
  {
    std::ofstream os(file, std::ios::binary);
    FcdObserver fcd(nullptr, &os, [](std::int32_t trip, std::size_t) { return std::to_string(trip); }, {});
    run_scenario(s, {}, {&fcd});
  }
  const auto npz = read_npz(file);
  const auto t = column<double>(npz, "t");
  const auto vehicle = column<std::int32_t>(npz, "vehicle");
  const auto x = column<float>(npz, "x");
  const auto y = column<float>(npz, "y");
  const auto angle = column<float>(npz, "angle");
  const auto pos = column<float>(npz, "pos");
  const auto speed = column<float>(npz, "speed");
  const auto accel = column<float>(npz, "accel");
  const auto gap = column<float>(npz, "gap");
  const auto leader = column<std::int32_t>(npz, "leader");
  const auto platoon = column<std::int32_t>(npz, "platoon");
  const auto role = column<std::int8_t>(npz, "role");
  const auto cls = column<std::int16_t>(npz, "class");
  ASSERT_EQ(t.size(), 2u * 20u);  // both vehicles, every 1 s from 1 to 20 s
  EXPECT_EQ(npz.at("class_names").strings[static_cast<std::size_t>(cls[0])], "ordinary");
  EXPECT_EQ(npz.at("role_names").strings[0], "none");
  EXPECT_EQ(npz.at("lane_ids").strings[static_cast<std::size_t>(column<std::int32_t>(npz, "lane")[0])], "ab_0");
  for (std::size_t r = 0; r < t.size(); ++r) {
    const int k = vehicle[r];  // slot 0 starts at 300 m, slot 1 at 100 m
    const double x0 = k == 0 ? 300.0 : 100.0;
    EXPECT_NEAR(t[r], std::round(t[r]), 1e-9);
    EXPECT_NEAR(pos[r], x0 + 15.0 * t[r], 1e-3) << "t = " << t[r];
    EXPECT_NEAR(x[r], 10.0 + x0 + 15.0 * t[r], 1e-3);
    EXPECT_NEAR(y[r], 0.0, 1e-6);
    EXPECT_NEAR(angle[r], 90.0, 1e-4);
    EXPECT_NEAR(speed[r], 15.0, 1e-6);
    EXPECT_NEAR(accel[r], 0.0, 1e-6);
    EXPECT_EQ(platoon[r], -1);
    EXPECT_EQ(role[r], 0);
    if (k == 1) {
      EXPECT_EQ(leader[r], 0);
      EXPECT_NEAR(gap[r], 200.0 - length, 1e-3);
    } else {
      EXPECT_EQ(leader[r], -1);
    }
  }
  EXPECT_EQ(npz.at("signal_t").size, 0u);  // no signal
}

// Distance from (x, y) to the polyline of SUMO shape text "x,y x,y ...".
double off_shape(const std::string& shape, double x, double y) {
  std::vector<std::pair<double, double>> p;
  std::istringstream in(shape);
  for (std::string w; in >> w;)
    p.emplace_back(std::stod(w.substr(0, w.find(','))), std::stod(w.substr(w.find(',') + 1)));
  double best = 1e9;
  for (std::size_t k = 0; k + 1 < p.size(); ++k) {
    const double dx = p[k + 1].first - p[k].first, dy = p[k + 1].second - p[k].second;
    const double u = std::clamp(((x - p[k].first) * dx + (y - p[k].second) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    best = std::min(best, std::hypot(x - p[k].first - u * dx, y - p[k].second - u * dy));
  }
  return best;
}

// A left turn over an internal junction (tests/data/sumo/left_turn_junction.net.xml: :C_3_0,
// 4.07 m, then :C_6_0, 10.13 m, after the point where it waits) is one junction lane here;
// fcd.xml names its records as SUMO does: on :C_6_0 from its start beyond the internal
// junction, each position within its lane and the map point on that lane's shape.
TEST(Fcd, BeyondAnInternalJunctionTheRecordIsOnSumosSecondInternalLane) {
  const fs::path cfg = test::sumo_scene(
      "fcd_internal_junction", "left_turn_junction.net.xml",
      "<routes><vType id=\"car\" sigma=\"0\" speedDev=\"0\"/>"
      "<trip id=\"left\" type=\"car\" depart=\"0\" departPos=\"300\" from=\"sc\" to=\"cw\"/></routes>\n",
      0.1, 60);
  const Scenario s = load_scenario(cfg.string(), {});
  std::ostringstream xml;
  {
    FcdOptions every_step;
    every_step.period = 0.1;
    FcdObserver fcd(
        &xml, nullptr, [](std::int32_t, std::size_t) { return std::string("left"); }, every_step);
    run_scenario(s, {}, {&fcd});
  }
  const std::map<std::string, std::pair<double, std::string>> lanes = {
      {":C_3_0", {4.07, "401.60,392.80 401.05,396.65 400.96,396.80"}},
      {":C_6_0", {10.13, "400.96,396.80 399.40,399.40 396.65,401.05 392.80,401.60"}}};
  std::map<std::string, int> records;
  std::istringstream in(xml.str());
  for (std::string line; std::getline(in, line);) {
    auto attr = [&](const std::string& name) {
      const std::size_t at = line.find(" " + name + "=\"") + name.size() + 3;
      return line.substr(at, line.find('"', at) - at);
    };
    if (line.find("<vehicle ") == std::string::npos) continue;
    const auto lane = lanes.find(attr("lane"));
    if (lane == lanes.end()) continue;
    ++records[lane->first];
    const double pos = std::stod(attr("pos"));
    EXPECT_GE(pos, 0.0) << line;
    EXPECT_LE(pos, lane->second.first + 0.01) << line;
    EXPECT_LT(off_shape(lane->second.second, std::stod(attr("x")), std::stod(attr("y"))), 0.02) << line;
  }
  EXPECT_GE(records[":C_3_0"], 2);
  EXPECT_GE(records[":C_6_0"], 5);
}

// The arterial's first 900 s: about 250 000 records, several blocks of rows spilled and reused
// while the writer thread formats the XML. Both files hold every record, in the same order,
// with the same values (fcd.xml's to 2 decimals).
TEST(Fcd, ManyBlocksAgreeBetweenTheTwoFiles) {
  const Scenario s = load_scenario("arterial", {});
  RunOptions opt;
  opt.end = 900.0;
  std::ostringstream xml;
  const fs::path file = test::scratch("fcd_blocks") / "fcd.npz";
  fs::create_directories(file.parent_path());
  {
    std::ofstream npz(file, std::ios::binary);
    const RunDemand names(s, {});
    FcdObserver fcd(&xml, &npz, [&](std::int32_t trip, std::size_t) { return names.name(trip); }, {});
    run_scenario(s, opt, {&fcd});
  }
  const auto npz = read_npz(file);
  const auto t = column<double>(npz, "t");
  const auto speed = column<float>(npz, "speed");
  const auto vehicle = column<std::int32_t>(npz, "vehicle");
  ASSERT_GT(t.size(), 4 * FcdBlock::kRows);
  // every <vehicle> element, its time and its speed, against the columns row by row
  std::istringstream in(xml.str());
  std::size_t row = 0, bad = 0;
  double now = 0.0;
  for (std::string line; std::getline(in, line);) {
    if (line.find("<timestep time=\"") != std::string::npos) now = std::stod(line.substr(line.find('"') + 1));
    const std::size_t v = line.find(" speed=\"");
    if (v == std::string::npos) continue;
    const double xml_speed = std::stod(line.substr(v + 8));
    const std::string id = line.substr(line.find("id=\"") + 4, line.find('"', line.find("id=\"") + 4) - line.find("id=\"") - 4);
    if (row >= t.size() || std::abs(now - t[row]) > 0.006 || std::abs(xml_speed - speed[row]) > 0.006 ||
        id != npz.at("vehicle_ids").strings[static_cast<std::size_t>(vehicle[row])])
      ++bad;
    ++row;
  }
  EXPECT_EQ(row, t.size());
  EXPECT_EQ(bad, 0u);
  EXPECT_NE(xml.str().rfind("</fcd-export>"), std::string::npos);
}

// Columns written and read back: numbers, strings (UTF-8 through UTF-32), a streamed array.
TEST(Fcd, NpzArraysReadBackAsWritten) {
  const fs::path file = test::scratch("npz_round_trip") / "a.npz";
  fs::create_directories(file.parent_path());
  const std::vector<double> d = {1.5, -2.25, 1e300};
  const std::vector<std::int32_t> first = {1, 2}, second = {3};
  {
    std::ofstream os(file, std::ios::binary);
    NpzWriter w(os);
    w.add("d", d);
    w.add("s", std::vector<std::string>{"a", "", "Bologna·Pasubio"});
    // an array streamed in two pieces, as the FCD columns are from their temporary files
    w.add_stream("i", "<i4", 3, 12, npz_crc(npz_crc(0, first.data(), 8), second.data(), 4), [&](std::ostream& os) {
      os.write(reinterpret_cast<const char*>(first.data()), 8);
      os.write(reinterpret_cast<const char*>(second.data()), 4);
    });
    w.finish();
  }
  const auto npz = read_npz(file);
  EXPECT_EQ(column<double>(npz, "d"), d);
  EXPECT_EQ(npz.at("s").strings, (std::vector<std::string>{"a", "", "Bologna·Pasubio"}));
  EXPECT_EQ(column<std::int32_t>(npz, "i"), (std::vector<std::int32_t>{1, 2, 3}));
}

}  // namespace
}  // namespace psim
