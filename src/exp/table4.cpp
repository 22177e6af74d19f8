#include "exp/table4.hpp"

#include <atomic>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "io/results/network_outputs.hpp"
#include "io/scenario_sources.hpp"
#include "run/from_toml.hpp"
#include "run/pipeline.hpp"

namespace psim {

namespace {

// SPEC section 5 (paper Table 4): {share, class, ACC MTT, ACC STD, CACC MTT, CACC STD}.
struct PaperCell {
  double share;
  const char* cls;
  double acc_mtt, acc_std, cacc_mtt, cacc_std;
};
constexpr PaperCell kPaper[] = {
    {0, "ordinary", 653, 102, 653, 102}, {25, "ordinary", 640, 96, 638, 96}, {25, "equipped", 605, 82, 600, 76},
    {25, "all", 631, 94, 629, 94},       {50, "ordinary", 583, 66, 579, 60}, {50, "equipped", 583, 61, 570, 64},
    {50, "all", 583, 64, 575, 62},       {75, "ordinary", 595, 45, 583, 41}, {75, "equipped", 558, 58, 540, 52},
    {75, "all", 567, 57, 550, 48},
};

}  // namespace

Table4 run_table4(const std::string& scenario, int replicates, int threads) {
  const ScenarioSpec spec = load_network_scenario(scenario);
  const ClassTable classes = build_class_table(default_class_specs(), spec.preset);
  Table4 t;
  t.replicates = replicates;
  for (int r = 0; r < replicates; ++r) {
    t.cases.push_back({"none", 0.0, r, {}});
    for (const char* e : {"acc", "cacc", "cacc-platoon"})
      for (double s : {25.0, 50.0, 75.0}) t.cases.push_back({e, s, r, {}});
  }
  const std::string report_from = spec.reports.empty() ? "" : spec.reports.front().from;
  const std::string report_to = spec.reports.empty() ? "" : spec.reports.front().to;

  // Each case is one independent, deterministic run: the thread count changes nothing.
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex m;
  auto worker = [&] {
    for (std::size_t k; (k = next++) < t.cases.size();) {
      try {
        const bool platoons = t.cases[k].equipped == "cacc-platoon";
        const std::string equipped = t.cases[k].share == 0.0 ? "acc" : platoons ? "cacc" : t.cases[k].equipped;
        ScenarioSpec s = spec;
        s.seed = spec.seed + static_cast<std::uint64_t>(t.cases[k].replicate);
        const Scenario scn = toml_scenario(s, classes);
        RunOptions opt;
        opt.equipment = {t.cases[k].share, parse_class_shares(equipped, scn.classes, "equipped"), equipped};
        opt.platoons = platoons ? 1 : 0;
        opt.record_path = t.cases[k].equipped == "cacc" && t.cases[k].share == 50.0 && t.cases[k].replicate == 0;
        t.cases[k].result = run_scenario(scn, opt);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!error) error = std::current_exception();
      }
    }
  };
  const int n = std::max(1, std::min<int>(threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency()),
                                          static_cast<int>(t.cases.size())));
  std::vector<std::thread> pool;
  for (int k = 0; k < n; ++k) pool.emplace_back(worker);
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);

  // Rows: the trips of all replicates pooled; the 0 % case stands for both columns, as in
  // the paper.
  for (const Table4Case& first : t.cases) {
    if (first.replicate != 0) continue;
    RunResult pooled;
    for (const Table4Case& c : t.cases)
      if (c.equipped == first.equipped && c.share == first.share)
        pooled.trips.insert(pooled.trips.end(), c.result.trips.begin(), c.result.trips.end());
    const GroupStats g = group_stats(pooled, report_from, report_to);
    for (const char* e : {"acc", "cacc", "cacc-platoon"}) {
      if (first.share > 0.0 && first.equipped != e) continue;
      for (const auto& [name, s] : {std::pair{"ordinary", g.ordinary}, {"equipped", g.equipped}, {"all", g.all}}) {
        if (first.share == 0.0 && std::string(name) != "ordinary") continue;
        double pm = std::nan(""), ps = std::nan("");
        for (const PaperCell& p : kPaper)
          if (p.share == first.share && std::string(p.cls) == name) {
            pm = std::string(e) == "acc" ? p.acc_mtt : p.cacc_mtt;  // the paper's CACC had platoons
            ps = std::string(e) == "acc" ? p.acc_std : p.cacc_std;
          }
        t.rows.push_back({e, first.share, name, s.trips, s.mtt, s.std, pm, ps});
      }
    }
  }
  return t;
}

}  // namespace psim
