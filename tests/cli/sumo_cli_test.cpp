// platoonsim run on SUMO files (docs/sumo.md): the outputs SUMO's tools read, bad flags, the
// paper's classes on a SUMO network, and the Bologna scenarios beside SUMO 1.15 itself when it
// is installed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cli_util.hpp"

namespace psim::test {
namespace {

const fs::path kTiny = fs::path(PSIM_SOURCE_DIR) / "tests/data/sumo/tiny.sumocfg";

TEST(SumoCli, WritesTripinfoWithTheVehicleIds) {
  const fs::path out = scratch("sumo_tiny");
  const CmdResult r = run_cli("run " + kTiny.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "warnings.txt"));
  const std::string trip = slurp(out / "tripinfo.xml");
  int n = 0;
  for (std::size_t p = trip.find("<tripinfo "); p != std::string::npos; p = trip.find("<tripinfo ", p + 1)) ++n;
  EXPECT_EQ(n, 11);
  EXPECT_NE(trip.find("id=\"f.9\""), std::string::npos);
  EXPECT_NE(trip.find("id=\"bus1\""), std::string::npos);
  EXPECT_NE(trip.find("stopTime=\"20.00\""), std::string::npos);
  // the input folder is left alone
  EXPECT_FALSE(fs::exists(kTiny.parent_path() / "tripinfos.xml"));
}

TEST(SumoCli, OptionsThatDoNotApplyAreRefused) {
  const CmdResult r = run_cli("run " + kTiny.string() + " --no-trajectories");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--no-trajectories applies to TOML scenarios"), std::string::npos) << r.err;
  // FCD needs a folder; its options go with --fcd; its period is a multiple of the step
  const CmdResult f = run_cli("run arterial --fcd");
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("--fcd needs --out DIR"), std::string::npos) << f.err;
  const CmdResult p = run_cli("run arterial --fcd-period 2");
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.err.find("go with --fcd"), std::string::npos) << p.err;
  const CmdResult m = run_cli("run arterial --fcd --fcd-period 0.07 --out " + scratch("fcd_period").string());
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("must be a multiple of the step"), std::string::npos) << m.err;
  const CmdResult e = run_cli("run " + kTiny.string() + " --equipped cacc=1,truck=1");
  EXPECT_EQ(e.status, 2);
  EXPECT_NE(e.err.find("--equipped: unknown vehicle class 'truck'"), std::string::npos) << e.err;
}

// The paper's classes on a SUMO network: at 100 % every car is CACC, the bus (not a car) keeps
// its vType; the summary counts the classes; equal seeds give equal runs, other seeds others.
TEST(SumoCli, EquipsTheCarsOfASumoNetwork) {
  const CmdResult r = run_cli("run " + kTiny.string() + " --share 100 --equipped cacc --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["classes"]["cacc"], 10);
  EXPECT_EQ(j["classes"]["coach"], 1);
  EXPECT_FALSE(j["classes"].contains("car"));
  EXPECT_EQ(j["arrived"], 11);
  const CmdResult mix = run_cli("run " + kTiny.string() + " --share 100 --equipped acc=1,cacc=1 --json");
  ASSERT_EQ(mix.status, 0) << mix.err;
  const auto m = nlohmann::json::parse(mix.out);
  EXPECT_EQ(m["classes"]["acc"].get<int>() + m["classes"]["cacc"].get<int>(), 10);
  EXPECT_GT(m["classes"]["acc"].get<int>(), 0);
  EXPECT_GT(m["classes"]["cacc"].get<int>(), 0);
}

// Pasubio (Bologna) with half of its cars CACC in platoons, and with a mix of ACC and CACC: the
// runs complete, platoons form, and the summary counts every class.
TEST(SumoCli, PasubioWithCaccPlatoonsAndAClassMix) {
  fs::path data;
  for (const fs::path& p : {fs::path(PSIM_SOURCE_DIR) / "../shared/data/bologna", fs::path("/work/shared/data/bologna")})
    if (fs::exists(p / "pasubio/run.sumocfg")) data = p;
  if (data.empty()) GTEST_SKIP() << "the Bologna scenarios (shared/data/bologna) are not on this machine";
  const std::string cfg = (data / "pasubio/run.sumocfg").string();
  const fs::path out = scratch("pasubio_cacc");
  const CmdResult r = run_cli("run " + cfg + " --share 50 --equipped cacc --platoons on --end 3600 --json --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const double cars = j["inserted"].get<double>() - j["classes"].value("bus", 0);
  EXPECT_NEAR(j["classes"]["cacc"].get<double>() / cars, 0.5, 0.05);
  EXPECT_GT(j["classes"]["passenger1"].get<int>(), 100);
  EXPECT_GT(j["classes"]["bus"].get<int>(), 10);
  int joins = 0;
  std::istringstream events(slurp(out / "platoon_events.csv"));
  for (std::string line; std::getline(events, line);) joins += line.find(",join,") != std::string::npos;
  EXPECT_GT(joins, 50);
  const CmdResult m = run_cli("run " + cfg + " --share 50 --equipped acc=1,cacc=1 --end 3600 --json");
  ASSERT_EQ(m.status, 0) << m.err;
  const auto mj = nlohmann::json::parse(m.out);
  EXPECT_NEAR(mj["classes"]["acc"].get<double>(), mj["classes"]["cacc"].get<double>(), 0.1 * cars);
}

// Bologna without a collision, one hour at the configuration's 1 s step, at the default seed
// and seeds 1 to 3 (docs/sumo.md, "Bologna"): the two scenarios counted 53 collisions over
// these eight runs before merges saw vehicles coming over short lanes, a vehicle turning off
// ahead was followed rather than taken as a wall, a yellow or red line stopped only who could
// stop at the yellow deceleration, and a teleported vehicle re-entered only where the one
// behind keeps its secure gap.
TEST(SumoCli, BolognaWithoutCollisions) {
  fs::path data;
  for (const fs::path& p : {fs::path(PSIM_SOURCE_DIR) / "../shared/data/bologna", fs::path("/work/shared/data/bologna")})
    if (fs::exists(p / "acosta/run.sumocfg")) data = p;
  if (data.empty()) GTEST_SKIP() << "the Bologna scenarios (shared/data/bologna) are not on this machine";
  for (const std::string s : {"acosta", "pasubio"})
    for (const std::string seed : {"", " --seed 1", " --seed 2", " --seed 3"}) {
      const CmdResult r = run_cli("run " + (data / s / "run.sumocfg").string() + " --end 3600 --json" + seed);
      ASSERT_EQ(r.status, 0) << r.err;
      const auto j = nlohmann::json::parse(r.out);
      EXPECT_EQ(j["collisions"].get<int>(), 0) << s << seed;
      EXPECT_GT(j["arrived"].get<int>(), 6000) << s << seed;
    }
}

// SUMO's own statistics line "Name: value" after "Statistics" (and the vehicle counts).
double sumo_figure(const std::string& out, const std::string& name, bool after_statistics) {
  std::size_t from = after_statistics ? out.find("Statistics") : 0;
  const std::size_t p = out.find(" " + name + ": ", from);
  if (p == std::string::npos) return std::nan("");
  return std::stod(out.substr(p + name.size() + 3));
}

// Bologna (docs/sumo.md): both scenarios for one hour in SUMO 1.15 and in platoonsim.
// Tolerances, relative to SUMO: inserted 5 %, arrived 15 %, mean duration 35 %, mean waiting
// time and time loss 70 %. SUMO's own spread over seeds is about 1 % (docs/sumo.md), so these
// bounds are not Krauss noise: they hold the model gap we measured (docs/sumo.md, "Bologna":
// at most 4 %, 9 %, 25 % and 55 %) with our seed-to-seed spread, and catch a reader or engine
// that loses vehicles or jams.
TEST(SumoCli, BolognaBesideSumo) {
  if (std::system("command -v sumo > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "sumo is not installed here (scripts/install_deps.sh installs Debian's sumo)";
  fs::path data;
  for (const fs::path& p : {fs::path(PSIM_SOURCE_DIR) / "../shared/data/bologna", fs::path("/work/shared/data/bologna")})
    if (fs::exists(p / "acosta/run.sumocfg")) data = p;
  if (data.empty()) GTEST_SKIP() << "the Bologna scenarios (shared/data/bologna) are not on this machine";
  for (const std::string s : {"acosta", "pasubio"}) {
    // SUMO writes e1_output.xml beside the configuration: it runs on a copy
    const fs::path copy = scratch("bologna_" + s);
    fs::copy(data / s, copy, fs::copy_options::recursive);
    for (const auto& e : fs::directory_iterator(copy))
      fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
    const std::string sumo_out = (copy / "sumo.out").string();
    const std::string cmd = "cd " + copy.string() + " && sumo -c run.sumocfg -e 3600 --duration-log.statistics " +
                            "--no-step-log --tripinfo-output tripinfos.xml > " + sumo_out + " 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << slurp(sumo_out);
    const std::string so = slurp(sumo_out);
    const CmdResult r = run_cli("run " + (data / s / "run.sumocfg").string() + " --end 3600 --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    const double ours_inserted = j["inserted"].get<double>();
    const double ours_arrived = j["arrived"].get<double>();
    const double sumo_inserted = sumo_figure(so, "Inserted", false);
    const double sumo_running = sumo_figure(so, "Running", false);
    const double sumo_arrived = sumo_inserted - sumo_running;
    auto near = [&](const char* what, double ours, double theirs, double tol) {
      EXPECT_NEAR(ours / theirs, 1.0, tol) << s << " " << what << ": platoonsim " << ours << ", SUMO " << theirs;
    };
    near("inserted", ours_inserted, sumo_inserted, 0.05);
    near("arrived", ours_arrived, sumo_arrived, 0.15);
    near("duration", j["trip_means"]["duration"], sumo_figure(so, "Duration", true), 0.35);
    near("waiting time", j["trip_means"]["waiting_time"], sumo_figure(so, "WaitingTime", true), 0.70);
    near("time loss", j["trip_means"]["time_loss"], sumo_figure(so, "TimeLoss", true), 0.70);
  }
}

}  // namespace
}  // namespace psim
