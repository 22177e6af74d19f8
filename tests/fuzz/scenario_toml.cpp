// Fuzz target: a scenario file (TOML), read, built into a scenario and run for 30 s when small.
#include "fuzz_target.hpp"
#include "io/scenario_file.hpp"
#include "model/cf/registry.hpp"
#include "run/from_toml.hpp"
#include "run/pipeline.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace psim;
  fuzz::expect_clean([&] {
    const ScenarioSpec spec = parse_scenario_toml(fuzz::text_of(data, size), "fuzz.toml");
    find_preset(spec.preset);
    const Scenario s = toml_scenario(spec, build_class_table(default_class_specs(), spec.preset));
    if (s.vehicles.size() > 2000 || s.net.lanes.size() > 2000) return;
    RunOptions opt;
    opt.end = 30.0;
    run_scenario(s, opt);
  });
  return 0;
}
