// The command-line program end to end: outputs, and bad input (exit status 2, one clear
// message naming the problem, nothing half-written).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"

namespace {

using namespace psim::test;

TEST(Cli, DischargeJsonReportsCountPresetAndParameters) {
  const CmdResult r = run_cli("discharge --json --amax 1.5");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["count"], 23);
  EXPECT_EQ(j["preset"], "paper-table");
  EXPECT_EQ(j["dt"], 0.05);
  EXPECT_EQ(j["duration"], 60.0);
  EXPECT_EQ(j["distance"], 300.0);
  EXPECT_EQ(j["classes"]["ordinary"]["params"]["delta1"], 8.0);
  EXPECT_EQ(j["classes"]["ordinary"]["params"]["a_max"], 1.5);
  const CmdResult p = run_cli("discharge --json --downstream red --preset paper-printed --amax 0.8");
  EXPECT_EQ(nlohmann::json::parse(p.out)["count"], 18);
}

TEST(Cli, DischargeWritesDetectorAndTrajectoryCsv) {
  const fs::path out = scratch("out");
  const CmdResult r = run_cli("discharge --downstream red --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream det(slurp(out / "detector.csv"));
  std::string line;
  std::getline(det, line);
  EXPECT_EQ(line, "t,vehicle,class,headway,flow,gap,speed,accel");
  int rows = 0;
  while (std::getline(det, line)) ++rows;
  EXPECT_EQ(rows, 21);
  std::istringstream traj(slurp(out / "trajectories.csv"));
  std::getline(traj, line);
  EXPECT_EQ(line, "t,vehicle,class,x,v,a");
  std::getline(traj, line);
  EXPECT_EQ(line, "0,0,ordinary,0,0,0");
  EXPECT_EQ(nlohmann::json::parse(slurp(out / "summary.json"))["count"], 21);
}

TEST(Cli, EquilibriumJson) {
  const CmdResult r = run_cli("equilibrium --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["classes"][0]["flow_veh_h"].get<double>(), 1440.0, 1e-9);
  EXPECT_NEAR(j["classes"][1]["flow_veh_h"].get<double>(), 2400.0, 1e-9);
  EXPECT_NEAR(j["classes"][2]["flow_veh_h"].get<double>(), 3000.0, 1e-9);
}

TEST(Cli, ModelsListsEveryModelAndPreset) {
  const CmdResult r = run_cli("models");
  ASSERT_EQ(r.status, 0);
  for (const char* name : {"iidm-paper", "iidm-book", "idm", "cacc", "krauss", "paper-table", "paper-printed", "sigma"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
}

TEST(Cli, BadFlagsAndValues) {
  expect_bad_input("discharge --frobnicate", "frobnicate");
  expect_bad_input("discharge --amax -1", "--amax");
  expect_bad_input("discharge --dt nan", "--dt");
  expect_bad_input("discharge --penetration 140", "--penetration 140 is out of range");
  expect_bad_input("discharge --preset paper", "unknown preset 'paper'");
  expect_bad_input("discharge --equipped truck", "unknown vehicle class 'truck'");
  expect_bad_input("discharge --downstream blue", "unknown --downstream value 'blue'");
  expect_bad_input("discharge --pattern O,,C", "--pattern");
  expect_bad_input("discharge --amax abc", "--amax");
  expect_bad_input("discharge --set acc.tua=1", "did you mean 'tau'");
  expect_bad_input("flyaway", "flyaway");
}

TEST(Cli, BadClassFilesNameFileAndLine) {
  const fs::path dir = scratch("toml");
  fs::create_directories(dir);
  std::ofstream(dir / "broken.toml") << "[class.acc]\ntau = = 1\n";
  std::ofstream(dir / "typed.toml") << "[class.acc]\ng_min = \"three\"\n";
  std::ofstream(dir / "model.toml") << "[class.acc]\nmodel = \"kraus\"\n";
  expect_bad_input("discharge --classes " + (dir / "broken.toml").string(), "broken.toml:2");
  expect_bad_input("discharge --classes " + (dir / "typed.toml").string(), "typed.toml:2:9: error: 'g_min' must be a number");
  expect_bad_input("discharge --classes " + (dir / "model.toml").string(), "did you mean 'krauss'");
  expect_bad_input("discharge --classes " + (dir / "missing.toml").string(), "cannot read the class file: No such file or directory");
}

TEST(Cli, NothingHalfWrittenOnBadInput) {
  const fs::path out = scratch("never");
  const CmdResult r = run_cli("discharge --penetration 140 --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace

namespace {

using namespace psim::test;

// run --seed: equal seeds give equal runs, another seed other demand draws; a bad seed is refused.
TEST(Cli, RunSeedDrawsTheDemand) {
  const std::string junction = std::string(PSIM_SOURCE_DIR) + "/tests/data/networks/junction.toml";
  auto trips = [&](const std::string& seed) {
    const fs::path out = scratch("seed" + seed + std::to_string(std::rand()));
    const CmdResult r = run_cli("run " + junction + " --seed " + seed + " --out " + out.string());
    EXPECT_EQ(r.status, 0) << r.err;
    return slurp(out / "trips.csv");
  };
  const std::string a = trips("3"), b = trips("3"), c = trips("4");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  expect_bad_input("run " + junction + " --seed -1", "--seed");
}

}  // namespace

namespace {

using namespace psim::test;

// run --phase-times: summary.json gets the step loop's time per phase, which sums to no more
// than the loop's wall time; the trips are those of a run without it.
TEST(Cli, RunPhaseTimesSplitTheStepLoopAndChangeNoResult) {
  const std::string junction = std::string(PSIM_SOURCE_DIR) + "/tests/data/networks/junction.toml";
  const fs::path timed = scratch("phase_timed"), plain = scratch("phase_plain");
  const CmdResult a = run_cli("run " + junction + " --phase-times --out " + timed.string());
  const CmdResult b = run_cli("run " + junction + " --out " + plain.string());
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(slurp(timed / "trips.csv"), slurp(plain / "trips.csv"));
  const nlohmann::json j = nlohmann::json::parse(slurp(timed / "summary.json"));
  EXPECT_FALSE(nlohmann::json::parse(slurp(plain / "summary.json")).contains("phase_s"));
  ASSERT_TRUE(j.contains("phase_s"));
  const std::vector<std::string> names = {"renumber",   "insert",    "signals", "approaches", "lane_change", "leaders",
                                          "accelerate", "integrate", "detect",  "lane_ends",  "stops"};
  EXPECT_EQ(j["phase_s"].size(), names.size());
  double sum = 0.0;
  for (const std::string& n : names) {
    ASSERT_TRUE(j["phase_s"].contains(n)) << n;
    const double s = j["phase_s"][n].get<double>();
    EXPECT_GE(s, 0.0) << n;
    sum += s;
  }
  EXPECT_GT(j["phase_s"]["leaders"].get<double>(), 0.0);
  EXPECT_GT(sum, 0.0);
  EXPECT_LE(sum, j["wall_s"].get<double>());
}

}  // namespace
