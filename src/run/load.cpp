#include "run/load.hpp"

#include <fmt/format.h>

#include "core/limits.hpp"
#include "io/class_file.hpp"
#include "io/scenario_sources.hpp"
#include "run/from_sumo.hpp"
#include "run/from_toml.hpp"

namespace psim {

std::vector<VehicleClassSpec> class_specs(const ClassSource& src) {
  std::vector<VehicleClassSpec> specs = default_class_specs();
  if (!src.class_file.empty()) specs = read_class_file(src.class_file, specs);
  if (src.a_max) {
    const ParamSpec* p = find_model("iidm-paper").find_param("a_max");
    if (auto err = check_value(*p, *src.a_max)) throw InputError("--amax: " + *err);
    set_param_everywhere(specs, "a_max", *src.a_max);
  }
  for (const auto& o : src.overrides) apply_class_override(specs, o, src.flag);
  return specs;
}

bool is_sumo_config(const std::string& path) {
  const std::string ext = ".sumocfg";
  return path.size() > ext.size() && path.compare(path.size() - ext.size(), ext.size(), ext) == 0;
}

Scenario load_scenario(const std::string& path_or_name, const LoadOptions& opt) {
  if (is_sumo_config(path_or_name)) {
    if (opt.demand_scale != 1.0)
      throw InputError(fmt::format("a demand scale ({}) applies to scenario files, not to a SUMO configuration",
                                   opt.demand_scale));
    SumoReadOptions read;
    read.seed = opt.seed;
    read.seed_offset = opt.seed_offset;
    read.step_length = opt.dt;
    read.threads = opt.threads;
    SumoClasses classes;
    classes.platoonsim = class_specs(opt.classes);
    if (!opt.classes.preset.empty()) classes.preset = opt.classes.preset;
    find_preset(classes.preset);
    return sumo_scenario(read_sumo_scenario(path_or_name, read), classes, opt.threads);
  }
  ScenarioSpec spec = load_network_scenario(path_or_name);
  if (opt.seed) spec.seed = *opt.seed;
  spec.seed += opt.seed_offset;
  if (opt.dt) {
    // the scenario file's own checks of dt and of the steps its end takes, for the new dt
    std::string e = step_length_error("dt =", *opt.dt, 1.0);
    if (e.empty()) e = step_count_error(fmt::format("end = {} s", spec.end), spec.end, *opt.dt);
    if (!e.empty()) throw InputError(e);
    spec.dt = spec.sim.dt = *opt.dt;
  }
  const std::string preset = opt.classes.preset.empty() ? spec.preset : opt.classes.preset;
  find_preset(preset);  // an unknown preset: an error before anything else
  TomlOptions t;
  t.demand_scale = opt.demand_scale;
  Scenario s = toml_scenario(spec, build_class_table(class_specs(opt.classes), preset), t);
  s.preset = preset;
  return s;
}

}  // namespace psim
