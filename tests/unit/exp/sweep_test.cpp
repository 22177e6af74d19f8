// Sweep files: expansion into runs, validation with file:line, and summary statistics.
#include <gtest/gtest.h>

#include "core/diag.hpp"
#include "exp/queue_discharge.hpp"
#include "exp/runner.hpp"
#include "exp/stats.hpp"
#include "exp/sweep.hpp"

namespace psim {
namespace {

Plan plan_of(const std::string& text) { return make_plan(parse_sweep_toml(text, "sweep.toml")); }

std::string error_of(const std::string& text) {
  try {
    plan_of(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kSmall = R"(
[experiment]
name = "small"
kind = "discharge"
[base]
equipped = "cacc"
[sweep]
downstream = ["free", "red"]
penetration = [0, 50, 100]
[replicates]
count = 4
once_when = { penetration = [0, 100] }
)";

TEST(Sweep, ExpandsAxesFirstSlowestWithReplicates) {
  const Plan p = plan_of(kSmall);
  ASSERT_EQ(p.cases.size(), 6u);
  EXPECT_EQ(p.axis_names, (std::vector<std::string>{"downstream", "penetration"}));
  EXPECT_EQ(p.cases[0].labels, (std::vector<std::string>{"free", "0"}));
  EXPECT_EQ(p.cases[1].labels, (std::vector<std::string>{"free", "50"}));
  EXPECT_EQ(p.cases[3].labels, (std::vector<std::string>{"red", "0"}));
  // 0 % and 100 %: once; 50 %: four replicates
  EXPECT_EQ(p.cases[0].runs, 1u);
  EXPECT_EQ(p.cases[1].runs, 4u);
  EXPECT_EQ(p.runs.size(), 2u * (1 + 4 + 1));
  for (std::size_t i = 0; i < p.runs.size(); ++i) EXPECT_EQ(p.runs[i].index, i);
  EXPECT_EQ(p.cases[1].first_run, 1u);
  EXPECT_EQ(str(p.cases[1].params, "equipped"), "cacc");
  EXPECT_EQ(num(p.cases[1].params, "duration"), 60.0);  // schema default filled in
  EXPECT_EQ(plan_of(kSmall).hash, p.hash);
}

// Run i draws its queue from the stream (sweep name, i).
TEST(Sweep, EachRunIsSeededByNameAndIndex) {
  const Plan p = plan_of(kSmall);
  const RunSpec& r = p.runs[2];  // free, 50 %, replicate 1
  RunContext ctx{"small", r.index, false, false};
  const RunOutput out = p.kind->run(p.params_of(r), ctx);
  DischargeConfig cfg;
  cfg.equipped = "cacc";
  cfg.penetration = 50;
  cfg.experiment = "small";
  cfg.seed = 2;
  std::vector<VehicleClassSpec> specs = default_class_specs();
  for (auto& s : specs) s.params["a_max"] = 1.5;
  EXPECT_EQ(out.metrics[0], run_discharge(cfg, build_class_table(specs, "paper-table")).count);
}

TEST(Sweep, BadFilesNameTheLine) {
  const std::string unknown_axis = error_of("[experiment]\nname = \"x\"\nkind = \"discharge\"\n[sweep]\npenetraton = [10]\n");
  EXPECT_NE(unknown_axis.find("sweep.toml:5"), std::string::npos) << unknown_axis;
  EXPECT_NE(unknown_axis.find("did you mean 'penetration'"), std::string::npos) << unknown_axis;
  const std::string empty = error_of("[experiment]\nname = \"x\"\nkind = \"discharge\"\n[sweep]\npenetration = []\n");
  EXPECT_NE(empty.find("sweep.toml:5"), std::string::npos) << empty;
  EXPECT_NE(empty.find("axis 'penetration' is empty"), std::string::npos) << empty;
  const std::string range = error_of("[experiment]\nname = \"x\"\nkind = \"discharge\"\n[sweep]\npenetration = [10,\n  140]\n");
  EXPECT_NE(range.find("sweep.toml:6"), std::string::npos) << range;
  EXPECT_NE(range.find("penetration = 140 is out of range"), std::string::npos) << range;
  const std::string typo = error_of("[experiment]\nnmae = \"x\"\nkind = \"discharge\"\n");
  EXPECT_NE(typo.find("sweep.toml:2"), std::string::npos) << typo;
  EXPECT_NE(typo.find("did you mean 'name'"), std::string::npos) << typo;
  const std::string base = error_of("[experiment]\nname = \"x\"\nkind = \"discharge\"\n[base]\ndownstream = \"blue\"\n");
  EXPECT_NE(base.find("sweep.toml:5"), std::string::npos) << base;
  const std::string kind = error_of("[experiment]\nname = \"x\"\nkind = \"dischrage\"\n");
  EXPECT_NE(kind.find("sweep.toml:3"), std::string::npos) << kind;
  EXPECT_NE(kind.find("did you mean 'discharge'"), std::string::npos) << kind;
  const std::string cls = error_of("[experiment]\nname = \"x\"\nkind = \"discharge\"\n[sweep]\nequipped = [\"acc\", \"truck\"]\n");
  EXPECT_NE(cls.find("sweep.toml:5"), std::string::npos) << cls;
  EXPECT_NE(cls.find("unknown vehicle class 'truck'"), std::string::npos) << cls;
  EXPECT_NE(error_of("[experiment\n").find("sweep.toml:1"), std::string::npos);
}

// Hand-computed on 1, 1, 2, 3, 4, 5, 6, 9 (type-7 quantiles: h = (n - 1) p).
TEST(Stats, SmallSampleByHand) {
  const Summary s = summarize({3, 1, 4, 1, 5, 9, 2, 6});
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.median, 3.5);  // (3 + 4) / 2
  EXPECT_DOUBLE_EQ(s.q1, 1.75);     // h = 1.75: 1 + 0.75 (2 - 1)
  EXPECT_DOUBLE_EQ(s.q3, 5.25);     // h = 5.25: 5 + 0.25 (6 - 5)
  EXPECT_DOUBLE_EQ(s.min, 1.0);
  EXPECT_DOUBLE_EQ(s.max, 9.0);
  EXPECT_DOUBLE_EQ(s.mean, 31.0 / 8.0);
  const Summary one = summarize({7});
  EXPECT_DOUBLE_EQ(one.median, 7.0);
  EXPECT_DOUBLE_EQ(one.q1, 7.0);
  EXPECT_TRUE(std::isnan(summarize({}).median));
}

TEST(Sweep, CaseSummariesUseTheRightRunsAndEquilibrium) {
  const Plan p = plan_of(kSmall);
  std::vector<double> metric(p.runs.size());
  for (std::size_t i = 0; i < metric.size(); ++i) metric[i] = static_cast<double>(i);
  const auto cases = summarize_cases(p, metric);
  EXPECT_DOUBLE_EQ(cases[1].stats.median, 2.5);  // runs 1..4
  EXPECT_EQ(cases[1].stats.n, 4u);
  EXPECT_NEAR(cases[1].equilibrium, 60.0 / 1.85, 1e-12);  // CACC 50 %, free: eq. 15
  EXPECT_NEAR(cases[5].equilibrium, 37.5, 1e-12);         // CACC 100 %, red: eq. 16 storage
}

}  // namespace
}  // namespace psim
