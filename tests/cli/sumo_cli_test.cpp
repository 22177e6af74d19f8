// platoonsim run on SUMO files (issue 6): the outputs SUMO's tools read, bad flags, and the
// Bologna scenarios beside SUMO 1.15 itself when it is installed.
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

TEST(SumoCli, OptionsOfTomlScenariosAreRefused) {
  const CmdResult r = run_cli("run " + kTiny.string() + " --share 50");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--share applies to TOML scenarios"), std::string::npos) << r.err;
  const CmdResult f = run_cli("run arterial --fcd");
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("--fcd applies to SUMO configurations"), std::string::npos) << f.err;
}

// SUMO's own statistics line "Name: value" after "Statistics" (and the vehicle counts).
double sumo_figure(const std::string& out, const std::string& name, bool after_statistics) {
  std::size_t from = after_statistics ? out.find("Statistics") : 0;
  const std::size_t p = out.find(" " + name + ": ", from);
  if (p == std::string::npos) return std::nan("");
  return std::stod(out.substr(p + name.size() + 3));
}

// Bologna (issue 6, item 4): both scenarios for one hour in SUMO 1.15 and in platoonsim.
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
