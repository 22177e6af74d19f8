// The part the SUMO demand, additional and configuration targets share: a scenario of the
// tiny network and the fuzzed file, built and run for 60 s when small.
#pragma once
#include "fuzz_target.hpp"
#include "io/sumo/scenario_reader.hpp"
#include "run/from_sumo.hpp"
#include "run/pipeline.hpp"

namespace psim::fuzz {

inline void run_sumo(const std::string& sumocfg) {
  expect_clean([&] {
    const Scenario s = sumo_scenario(read_sumo_scenario(sumocfg));
    if (s.vehicles.size() > 2000) return;
    RunOptions opt;
    opt.end = 60.0;
    run_scenario(s, opt);
  });
}

// A configuration of tiny.net.xml with `routes` and `additional` (either may be "").
inline std::string config_with(const std::string& routes, const std::string& additional) {
  const std::string path = (scratch() / "fuzz.sumocfg").string();
  std::ofstream(path, std::ios::trunc) << "<configuration><input><net-file value=\"tiny.net.xml\"/>"
                                       << (routes.empty() ? "" : "<route-files value=\"" + routes + "\"/>")
                                       << (additional.empty() ? "" : "<additional-files value=\"" + additional + "\"/>")
                                       << "</input></configuration>\n";
  return path;
}

}  // namespace psim::fuzz
