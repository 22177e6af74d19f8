#include <fmt/format.h>

#include "command.hpp"
#include "core/diag.hpp"
#include "io/scenario_sources.hpp"
#include "run/from_toml.hpp"

namespace psim::app {

bool is_sumo_config(const std::string& path) {
  const std::string ext = ".sumocfg";
  return path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

void ScenarioOptions::add_to(CLI::App& sub, bool with_platoons) {
  classes.add_to(sub, false);
  preset = sub.get_option("--preset");
  sub.add_option("--share", share, "percent of equipped vehicles, 0-100 (default: the scenario's)")
      ->check(CLI::Range(0.0, 100.0));
  sub.add_option("--equipped", equipped,
                 "equipped class, or a mix of classes with weights: acc | cacc | acc=1,cacc=1 (default: the scenario's)");
  if (with_platoons)
    sub.add_option("--platoons", platoons, "platoon management: on | off (default: the scenario's [platoons])");
}

Scenario ScenarioOptions::load_toml(const std::string& path_or_name) {
  const ScenarioSpec spec = load_network_scenario(path_or_name);
  if (preset->count() == 0) classes.preset = spec.preset;
  return toml_scenario(spec, classes.build());
}

RunOptions ScenarioOptions::run_options(const Scenario& s) const {
  RunOptions opt;
  opt.equipment.share = share;
  if (!equipped.empty()) {
    opt.equipment.equipped = parse_class_shares(equipped, s.classes, "--equipped");
    opt.equipment.text = equipped;
  }
  if (platoons == "on") opt.platoons = 1;
  else if (platoons == "off") opt.platoons = 0;
  else if (!platoons.empty()) throw InputError(unknown_name("--platoons value", platoons, {"on", "off"}));
  return opt;
}

}  // namespace psim::app
