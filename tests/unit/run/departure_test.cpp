// Departures from SUMO demand (docs/sumo.md, "Departures"): departLane, departPos and
// departSpeed on the tiny network (edge a: 200 m, a_0 for buses only, a_1 for all, 13.89 m/s;
// the Krauss car of sigma 0 accelerates at 2.6 m/s^2, is 5 m long with a 2.5 m minimal gap).
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../../cli/cli_util.hpp"
#include "run/from_sumo.hpp"
#include "run/pipeline.hpp"

namespace psim {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(PSIM_SOURCE_DIR) / "tests/data/sumo";

constexpr const char* kTypes = R"(
    <vType id="car" accel="2.6" decel="4.5" sigma="0" length="5" minGap="2.5" maxSpeed="30" speedDev="0"/>
    <vType id="coach" vClass="bus" accel="1.2" decel="4" sigma="0" length="12" minGap="3" speedDev="0"/>
)";

// The tiny network with `demand` (inside <routes>) as its only route file.
fs::path scene(const std::string& name, const std::string& demand) {
  const fs::path dir = test::scratch(name);
  fs::create_directories(dir);
  fs::copy_file(kData / "tiny.net.xml", dir / "tiny.net.xml");
  fs::copy_file(kData / "tiny.sumocfg", dir / "tiny.sumocfg");
  std::ofstream(dir / "tiny.rou.xml") << "<routes>" << kTypes << demand << "</routes>\n";
  return dir / "tiny.sumocfg";
}

RunResult run(const fs::path& cfg, double end = -1.0) {
  RunOptions opt;
  opt.end = end;
  return run_scenario(sumo_scenario(read_sumo_scenario(cfg.string())), opt);
}

std::string load_error(const fs::path& cfg) {
  try {
    sumo_scenario(read_sumo_scenario(cfg.string()));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const TripRecord& trip(const RunResult& r, const std::string& name) {
  const auto t = std::find_if(r.trips.begin(), r.trips.end(), [&](const TripRecord& x) { return x.name == name; });
  EXPECT_NE(t, r.trips.end()) << name;
  return *t;
}

TEST(Departure, AGivenPositionAndSpeedAreWhereAndHowTheVehicleEnters) {
  const RunResult r = run(scene("given", R"(
    <vehicle id="ahead" type="car" depart="0" departPos="120" departSpeed="10"><route edges="a b"/></vehicle>
    <vehicle id="fromEnd" type="car" depart="0" departPos="-20" departSpeed="3.5"><route edges="a b"/></vehicle>
  )"));
  EXPECT_DOUBLE_EQ(trip(r, "ahead").depart_pos, 120.0);
  EXPECT_DOUBLE_EQ(trip(r, "ahead").depart_speed, 10.0);
  EXPECT_DOUBLE_EQ(trip(r, "fromEnd").depart_pos, 180.0);  // 20 m before the end of the 200 m lane
  EXPECT_DOUBLE_EQ(trip(r, "fromEnd").depart_speed, 3.5);
  EXPECT_EQ(r.collisions, 0);
}

TEST(Departure, SpeedKeywordsAreTheLimitTheDesiredOrARandomSpeedBelowIt) {
  // alone on the lane, each vehicle enters at 13.89 m/s (the limit; its speed factor is 1)
  // except the random ones, which are uniform below it
  const std::string demand = R"(
    <vehicle id="max" type="car" depart="0" departSpeed="max"><route edges="a b"/></vehicle>
    <vehicle id="desired" type="car" depart="100" departSpeed="desired"><route edges="a b"/></vehicle>
    <vehicle id="speedLimit" type="car" depart="200" departSpeed="speedLimit"><route edges="a b"/></vehicle>
    <flow id="rnd" type="car" begin="1000" end="2000" period="20" departSpeed="random" from="a" to="b"/>
  )";
  const RunResult r = run(scene("speeds", demand));
  for (const char* s : {"max", "desired", "speedLimit"}) EXPECT_DOUBLE_EQ(trip(r, s).depart_speed, 13.89) << s;
  double lo = 1e9, hi = 0.0;
  int n = 0;
  for (const TripRecord& t : r.trips)
    if (t.name.rfind("rnd", 0) == 0) {
      lo = std::min(lo, t.depart_speed);
      hi = std::max(hi, t.depart_speed);
      EXPECT_LT(t.depart_speed, 13.89);
      ++n;
    }
  ASSERT_EQ(n, 50);
  // 50 uniform draws: below a quarter and above three quarters of the range (each fails with 0.75^50)
  EXPECT_LT(lo, 13.89 / 4);
  EXPECT_GT(hi, 13.89 * 3 / 4);
}

TEST(Departure, AGivenSpeedWaitsUntilItIsSafeWhereMaxAdapts) {
  // one car a second at 13.89 m/s: a second later the one before has its tail 13.89 m in,
  // 8.89 m ahead of a new car's front at 5 m. At "max" that is more than the 2.5 m minimal
  // gap, and braking at 4.5 m/s^2 behind a leader at the same speed allows the full speed:
  // the car enters at once. At "desired" it needs g_min + 13.89 m/s x 1 s = 16.39 m and
  // enters one step later (22.78 m).
  const RunResult mx = run(scene("max", R"(<flow id="f" type="car" begin="0" end="2" period="1" departSpeed="max" from="a" to="b"/>)"));
  const RunResult ds = run(scene("desired", R"(<flow id="f" type="car" begin="0" end="2" period="1" departSpeed="desired" from="a" to="b"/>)"));
  ASSERT_EQ(mx.trips.size(), 2u);
  ASSERT_EQ(ds.trips.size(), 2u);
  const TripRecord& m2 = trip(mx, "f.1");
  const TripRecord& d2 = trip(ds, "f.1");
  EXPECT_DOUBLE_EQ(m2.depart_speed, 13.89);
  EXPECT_DOUBLE_EQ(m2.depart - m2.depart_planned, 0.0);
  EXPECT_DOUBLE_EQ(d2.depart_speed, 13.89);
  EXPECT_DOUBLE_EQ(d2.depart - d2.depart_planned, 1.0);
  EXPECT_EQ(mx.collisions + ds.collisions, 0);
}

TEST(Departure, AGivenPlaceAheadOfAVehicleIsTakenWhereTheOneBehindKeepsItsSecureGap) {
  // a car at 13.89 m/s with its front at 100 m, and one given a place ahead of it at the same
  // speed: the one behind needs its minimal gap plus 13.89 m/s x 1 s + 13.89^2 / (2 x 4.5) -
  // 13.89^2 / (2 x 4.5) = 16.39 m should the new one brake at its decel, as SUMO counts it.
  // 20 m is enough and the car enters at once; 15 m is not, and it waits. (Counting on the new
  // one's emergency deceleration, 9 m/s^2, the one behind would need 27.11 m.)
  auto delay = [](const std::string& name, double gap) {
    const RunResult r = run(scene(name, fmt::format(R"(
      <vehicle id="behind" type="car" depart="0" departPos="100" departSpeed="13.89"><route edges="a b"/></vehicle>
      <vehicle id="ahead" type="car" depart="0" departPos="{}" departSpeed="13.89"><route edges="a b"/></vehicle>
    )",
                                                    100.0 + 5.0 + gap)));
    EXPECT_EQ(r.collisions, 0) << gap;
    EXPECT_EQ(r.arrived, 2u) << gap;
    return trip(r, "ahead").depart - trip(r, "ahead").depart_planned;
  };
  EXPECT_DOUBLE_EQ(delay("ahead20", 20.0), 0.0);
  EXPECT_GT(delay("ahead15", 15.0), 0.0);
}

TEST(Departure, RandomPositionsSpreadOverTheLane) {
  const RunResult r = run(scene("random", R"(<flow id="f" type="car" begin="0" end="500" period="10" departPos="random" from="a" to="b"/>)"));
  ASSERT_EQ(r.trips.size(), 50u);
  double lo = 1e9, hi = 0.0;
  for (const TripRecord& t : r.trips) {
    EXPECT_GE(t.depart_pos, 0.0);
    EXPECT_LE(t.depart_pos, 200.0);
    lo = std::min(lo, t.depart_pos);
    hi = std::max(hi, t.depart_pos);
  }
  EXPECT_LT(lo, 50.0);
  EXPECT_GT(hi, 150.0);
  EXPECT_EQ(r.collisions, 0);
}

TEST(Departure, FreeFindsTheGapAheadOfAVehicleAtTheLaneStart) {
  // from rest, the second car of the flow cannot enter with its tail at the lane start: the
  // first has moved 2.6 m in its first step (Krauss, 2.6 m/s^2). "free" puts it at once
  // ahead of the first one: beyond that car's front at 7.6 m by its minimal gap, its secure
  // gap at 2.6 m/s behind a car at rest (2.6 m/s x 1 s + 2.6^2 / (2 x 4.5)), the new car's
  // 5 m and 0.1 m
  const RunResult base = run(scene("base", R"(<flow id="f" type="car" begin="0" end="2" period="1" from="a" to="b"/>)"));
  const RunResult free = run(scene("free", R"(<flow id="f" type="car" begin="0" end="2" period="1" departPos="free" from="a" to="b"/>)"));
  EXPECT_GT(trip(base, "f.1").depart, trip(base, "f.1").depart_planned);
  const TripRecord& f2 = trip(free, "f.1");
  EXPECT_DOUBLE_EQ(f2.depart, f2.depart_planned);
  EXPECT_NEAR(f2.depart_pos, 7.6 + 2.5 + (2.6 + 2.6 * 2.6 / 9.0) + 5.0 + 0.1, 1e-9);
  EXPECT_EQ(free.collisions, 0);
  EXPECT_EQ(free.arrived, 2u);
}

TEST(Departure, LastEntersAtTheLaneEndThenBehindTheLastVehicle) {
  const RunResult r = run(scene("last", R"(
    <vehicle id="first" type="car" depart="0" departPos="last"><route edges="a b"/></vehicle>
    <vehicle id="second" type="car" depart="0" departPos="last"><route edges="a b"/></vehicle>
  )"));
  EXPECT_NEAR(trip(r, "first").depart_pos, 200.0, 0.1 + 1e-9);
  // behind the first, both standing: its tail minus the minimal gap and 0.1 m
  EXPECT_NEAR(trip(r, "second").depart_pos, trip(r, "first").depart_pos - 5.0 - 2.5 - 0.1, 1e-9);
  EXPECT_EQ(r.collisions, 0);
}

TEST(Departure, LaneChoicesKeepToTheLanesTheClassMayUse) {
  // a_0 is for buses: cars always enter on a_1; buses drawn at random use both lanes
  const RunResult r = run(scene("lanes", R"(
    <flow id="cr" type="car" begin="0" end="200" period="10" departLane="random" from="a" to="b"/>
    <flow id="cf" type="car" begin="5" end="205" period="10" departLane="free" from="a" to="b"/>
    <flow id="br" type="coach" begin="300" end="900" period="30" departLane="random" from="a" to="b"/>
  )"));
  int bus_lane[2] = {0, 0};
  for (const TripRecord& t : r.trips) {
    if (t.name[0] == 'c') EXPECT_EQ(t.depart_lane, "a_1") << t.name;
    else ++bus_lane[t.depart_lane == "a_0" ? 0 : 1];
  }
  EXPECT_GT(bus_lane[0], 0);
  EXPECT_GT(bus_lane[1], 0);
}

TEST(Departure, APositionBeyondTheEdgeEntersAtItsEndWithAWarning) {
  const fs::path cfg = scene("beyond", R"(<vehicle id="v" type="car" depart="0" departPos="250"><route edges="a b"/></vehicle>)");
  const Scenario s = sumo_scenario(read_sumo_scenario(cfg.string()));
  EXPECT_NE(s.warnings.format().find("departPos 250 is beyond edge 'a'"), std::string::npos) << s.warnings.format();
  EXPECT_DOUBLE_EQ(trip(run(cfg), "v").depart_pos, 200.0);
}

TEST(Departure, BadValuesNameTheFileAndLine) {
  const std::string rou = "tiny.rou.xml:";
  EXPECT_NE(load_error(scene("e1", R"(<vehicle id="v" type="car" depart="0" departLane="-1"><route edges="a b"/></vehicle>)"))
                .find("departLane=-1 is negative"),
            std::string::npos);
  EXPECT_NE(load_error(scene("e2", R"(<vehicle id="v" type="car" depart="0" departLane="middle"><route edges="a b"/></vehicle>)"))
                .find("departLane=\"middle\" is not a number"),
            std::string::npos);
  const std::string e3 =
      load_error(scene("e3", R"(<vehicle id="v" type="car" depart="0" departSpeed="-2"><route edges="a b"/></vehicle>)"));
  EXPECT_NE(e3.find("departSpeed=-2 is negative"), std::string::npos) << e3;
  EXPECT_NE(e3.find(rou), std::string::npos) << e3;
  EXPECT_NE(load_error(scene("e4", R"(<vehicle id="v" type="car" depart="0" departPos="middle"><route edges="a b"/></vehicle>)"))
                .find("departPos=\"middle\" is not a number"),
            std::string::npos);
}

}  // namespace
}  // namespace psim
