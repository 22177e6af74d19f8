#include <fmt/format.h>

#include "command.hpp"
#include "core/diag.hpp"
#include "core/limits.hpp"

namespace psim::app {

void ScenarioOptions::add_to(CLI::App& sub, bool with_platoons) {
  classes.add_to(sub, false);
  preset = sub.get_option("--preset");
  sub.add_option("--share", share, "percent of equipped vehicles, 0-100 (default: the scenario's)")
      ->check(finite_in(0.0, 100.0));
  sub.add_option("--equipped", equipped,
                 "equipped class, or a mix of classes with weights: acc | cacc | acc=1,cacc=1 (default: the scenario's)");
  if (with_platoons)
    sub.add_option("--platoons", platoons, "platoon management: on | off (default: the scenario's [platoons])");
  seed_option = sub.add_option("--seed", seed, "demand seed (default: the scenario's; SUMO: the configuration's)")
                    ->check(whole_in(0, kMaxSeed));
}

Scenario ScenarioOptions::load(const std::string& path_or_name, int threads) const {
  LoadOptions opt;
  opt.threads = threads;
  opt.classes = classes.source();
  if (preset->count() == 0) opt.classes.preset = "";  // the scenario's
  if (seed_option->count() > 0) opt.seed = static_cast<std::uint64_t>(seed);
  return load_scenario(path_or_name, opt);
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
