// The queue-discharge experiment (the paper's Section 3): the paper's Table 2 and the queue rules.
#include <gtest/gtest.h>

#include "core/diag.hpp"
#include "exp/queue_discharge.hpp"
#include "io/scenario_sources.hpp"
#include "exp/sweep.hpp"

namespace psim {
namespace {

ClassTable classes_with(double a_max, const std::string& preset) {
  std::vector<VehicleClassSpec> specs = default_class_specs();
  for (auto& s : specs) s.params["a_max"] = a_max;
  return build_class_table(specs, preset);
}

int count(double a_max, Downstream d, const std::string& preset) {
  DischargeConfig cfg;
  cfg.downstream = d;
  return run_discharge(cfg, classes_with(a_max, preset)).count;
}

// Paper Table 2, all six cells, with paper-table (delta1 = 8, delta2 = 4).
TEST(Discharge, Table2ExactWithPaperTablePreset) {
  EXPECT_EQ(count(0.8, Downstream::kFree, "paper-table"), 20);
  EXPECT_EQ(count(0.8, Downstream::kRed, "paper-table"), 19);
  EXPECT_EQ(count(1.5, Downstream::kFree, "paper-table"), 23);
  EXPECT_EQ(count(1.5, Downstream::kRed, "paper-table"), 21);
  EXPECT_EQ(count(2.5, Downstream::kFree, "paper-table"), 24);
  EXPECT_EQ(count(2.5, Downstream::kRed, "paper-table"), 22);
}

// the printed exponents give 18/18, 22/21, 24/22 (docs/models.md).
TEST(Discharge, PaperPrintedPresetCountsAsComputedInSpec) {
  EXPECT_EQ(count(0.8, Downstream::kFree, "paper-printed"), 18);
  EXPECT_EQ(count(0.8, Downstream::kRed, "paper-printed"), 18);
  EXPECT_EQ(count(1.5, Downstream::kFree, "paper-printed"), 22);
  EXPECT_EQ(count(1.5, Downstream::kRed, "paper-printed"), 21);
  EXPECT_EQ(count(2.5, Downstream::kFree, "paper-printed"), 24);
  EXPECT_EQ(count(2.5, Downstream::kRed, "paper-printed"), 22);
}

// The embedded scenarios/paper/table2.toml: every [[paper]] value is what its case gives
// under paper-table.
TEST(Discharge, EmbeddedTable2ScenarioMatchesItsPaperValues) {
  const SweepSpec* table2 = nullptr;
  const auto specs = load_paper_scenarios("");
  for (const auto& s : specs)
    if (s.name == "table2") table2 = &s;
  ASSERT_NE(table2, nullptr);
  const Plan plan = make_plan(*table2);
  ASSERT_EQ(plan.spec.paper.size(), 6u);
  int checked = 0;
  for (const auto& c : plan.cases) {
    if (str(c.params, "preset") != "paper-table") continue;
    for (const auto& entry : plan.spec.paper) {
      if (to_text(entry.at("a_max").value) != to_text(c.params.at("a_max")) ||
          to_text(entry.at("downstream").value) != to_text(c.params.at("downstream")))
        continue;
      const RunOutput out = plan.kind->run(c.params, RunContext{"table2", c.first_run, false, false});
      EXPECT_EQ(out.metrics[0], std::get<double>(entry.at("value").value));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 6);
}

// Every queued vehicle stands at the g_min of the model it uses behind its leader, so the
// first step leaves all of them at rest except the first.
TEST(Discharge, QueueStartsAtRestForMixedPatterns) {
  const ClassTable c = classes_with(1.5, "paper-table");
  DischargeConfig cfg;
  cfg.pattern = {"O", "C", "C", "A", "C", "O"};
  cfg.vehicles = 12;
  cfg.duration = 0.05;
  cfg.record = true;
  const DischargeResult r = run_discharge(cfg, c);
  int moving = 0;
  for (const auto& s : r.trajectories)
    if (s.t > 0 && s.vehicle > 0) moving += s.a != 0.0;
  EXPECT_EQ(moving, 0);
  EXPECT_EQ(c[r.queue[1]].name, "cacc");
  EXPECT_EQ(c[r.queue[6]].name, "ordinary");
}

TEST(Discharge, RandomQueuesFollowPenetrationAndSeed) {
  const ClassTable c = classes_with(1.5, "paper-table");
  DischargeConfig cfg;
  cfg.equipped = "cacc";
  cfg.vehicles = 20000;
  cfg.penetration = 25.0;
  const auto q = build_queue(cfg, c);
  int equipped = 0;
  for (ClassId k : q) equipped += c[k].name == "cacc";
  // binomial(20000, 0.25): mean 5000, sd 61
  EXPECT_NEAR(equipped, 5000, 4 * 61.3);
  EXPECT_EQ(build_queue(cfg, c), q);  // same seed, same queue
  cfg.seed = 2;
  EXPECT_NE(build_queue(cfg, c), q);
  cfg.penetration = 0.0;
  for (ClassId k : build_queue(cfg, c)) EXPECT_EQ(c[k].name, "ordinary");
  cfg.penetration = 100.0;
  for (ClassId k : build_queue(cfg, c)) EXPECT_EQ(c[k].name, "cacc");
}

// A CACC vehicle behind an ordinary one drives as ACC (docs/classes.md), so the interleaved
// queue O,C,O,C,... discharges exactly like O,A,O,A,...; a pure CACC queue beats pure ACC.
TEST(Discharge, InterleavedCaccGainsNothingOverAcc) {
  const ClassTable c = classes_with(1.5, "paper-table");
  for (Downstream d : {Downstream::kFree, Downstream::kRed}) {
    DischargeConfig oc, oa;
    oc.downstream = oa.downstream = d;
    oc.pattern = {"O", "C"};
    oa.pattern = {"O", "A"};
    const DischargeResult a = run_discharge(oc, c), b = run_discharge(oa, c);
    EXPECT_EQ(a.count, b.count);
    ASSERT_EQ(a.crossings.size(), b.crossings.size());
    for (std::size_t k = 0; k < a.crossings.size(); ++k) EXPECT_DOUBLE_EQ(a.crossings[k].t, b.crossings[k].t);
  }
  DischargeConfig all_c, all_a;
  all_c.pattern = {"C"};
  all_a.pattern = {"A"};
  EXPECT_GT(run_discharge(all_c, c).count, run_discharge(all_a, c).count);
  EXPECT_GT(run_discharge(all_a, c).count, count(1.5, Downstream::kFree, "paper-table"));
}

TEST(Discharge, RedLightFirstVehicleStopsAtTheDownstreamStopBar) {
  DischargeConfig cfg;
  cfg.downstream = Downstream::kRed;
  cfg.duration = 120.0;
  cfg.record = true;
  const DischargeResult r = run_discharge(cfg, classes_with(1.5, "paper-table"));
  double x_last = 0.0, v_last = 1.0;
  for (const auto& s : r.trajectories)
    if (s.vehicle == 0) x_last = s.x, v_last = s.v;
  EXPECT_LE(x_last, 300.0 + 1e-9);  // blocking vehicle tail at 304, ordinary g_min 4
  EXPECT_NEAR(x_last, 300.0, 0.05);
  EXPECT_LT(v_last, 0.05);
}

TEST(Discharge, BadConfigurationsAreInputErrors) {
  const ClassTable c = classes_with(1.5, "paper-table");
  DischargeConfig cfg;
  cfg.penetration = 140.0;
  EXPECT_THROW(run_discharge(cfg, c), InputError);
  cfg = {};
  cfg.dt = std::nan("");
  EXPECT_THROW(run_discharge(cfg, c), InputError);
  cfg = {};
  cfg.equipped = "truck";
  EXPECT_THROW(run_discharge(cfg, c), InputError);
  cfg = {};
  cfg.pattern = {"O", "X"};
  EXPECT_THROW(run_discharge(cfg, c), InputError);
}

}  // namespace
}  // namespace psim
