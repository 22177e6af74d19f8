// platoonsim reproduce end to end: tables beside the paper, figures and the report.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"

namespace {

using namespace psim::test;

TEST(ReproduceCli, WritesTablesFiguresAndReport) {
  const fs::path out = scratch("reproduce");
  const CmdResult r = run_cli("reproduce --quiet --threads 2 --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;

  // Table 2 under paper-table equals the paper's values, cell by cell.
  std::istringstream t2(slurp(out / "table2.csv"));
  std::string line;
  std::getline(t2, line);
  EXPECT_EQ(line, "preset,a_max,downstream,count,paper,equilibrium");
  int table_rows = 0;
  while (std::getline(t2, line)) {
    const std::vector<std::string> f = split_csv_line(line);  // preset,a_max,downstream,count,paper,...
    if (f[0] != "paper-table") continue;
    EXPECT_EQ(f[3], f[4]) << line;
    ++table_rows;
  }
  EXPECT_EQ(table_rows, 6);

  // The mixed cases: 2 presets x 2 downstream x 2 classes x 7 shares, 100 runs where random.
  std::istringstream mq(slurp(out / "mixed_queues.csv"));
  std::getline(mq, line);
  EXPECT_EQ(line, "case,preset,downstream,equipped,penetration,runs,median,q1,q3,min,max,mean,equilibrium");
  int cases = 0, hundred = 0;
  while (std::getline(mq, line)) {
    ++cases;
    hundred += line.find(",100,") != std::string::npos;
  }
  EXPECT_EQ(cases, 56);
  EXPECT_GE(hundred, 40);

  // Table 4: 30 rows (0 % ordinary for ACC, CACC and CACC with platoons, then 3 classes x 3
  // shares x 3), every case conserving its trips (inserted = arrived: each run goes until all
  // are done).
  std::istringstream t4(slurp(out / "table4.csv"));
  std::getline(t4, line);
  EXPECT_EQ(line, "equipped,share,class,trips,mtt,std,paper_mtt,paper_std");
  int rows4 = 0;
  while (std::getline(t4, line)) {
    const std::vector<std::string> f = split_csv_line(line);
    EXPECT_GT(std::stoi(f[3]), 10) << line;
    EXPECT_GT(std::stod(f[4]), 6437.0 / 15.65) << line;  // no faster than free flow over 4 miles
    ++rows4;
  }
  EXPECT_EQ(rows4, 30);
  for (const char* c : {"none_0_r0", "acc_50_r0", "cacc_75_r0", "cacc-platoon_50_r0"}) {
    const auto j = nlohmann::json::parse(slurp(out / (std::string("arterial_summary_") + c + ".json")));
    EXPECT_EQ(j["inserted"], j["demand"]) << c;
    EXPECT_EQ(j["arrived"], j["inserted"]) << c;
  }

  // Platoon events of the arterial runs with platoons, by kind and cause.
  std::istringstream pe(slurp(out / "platoon_events.csv"));
  std::getline(pe, line);
  EXPECT_EQ(line, "share,replicate,t,event,cause,vehicle,platoon,size_ahead,size_behind");
  int joins = 0, splits = 0;
  while (std::getline(pe, line)) {
    const std::vector<std::string> f = split_csv_line(line);
    joins += f[3] == "join";
    splits += f[3] == "split" && !f[4].empty();
  }
  EXPECT_GT(joins, 100);
  EXPECT_GT(splits, 100);
  EXPECT_TRUE(fs::exists(out / "platoon_queues.csv"));

  for (const char* f : {"fig2_trajectories", "fig3_models", "fig4_amax", "fig5_penetration_free",
                        "fig6_penetration_red", "fig7_throughput", "fig8_arterial_travel_times", "fig9_timespace"}) {
    EXPECT_GT(fs::file_size(out / "figures" / (std::string(f) + ".png")), 10000u) << f;
    EXPECT_TRUE(fs::exists(out / "figures" / (std::string(f) + ".svg"))) << f;
  }
  const std::string report = slurp(out / "report.md");
  for (const char* s : {"## Table 2", "paper-printed", "6 of 6 match", "## The paper's claim", "fig7_throughput.png",
                        "## Interleaving check", "## Platoon management on the queue", "## Table 4", "## Timing"})
    EXPECT_NE(report.find(s), std::string::npos) << s;
  const auto timing = nlohmann::json::parse(slurp(out / "timing.json"));
  EXPECT_GT(timing["simulation_s"].get<double>(), 0.0);
  EXPECT_GT(timing["plotting_s"].get<double>(), 0.0);
}

}  // namespace
