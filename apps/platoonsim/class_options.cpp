#include "command.hpp"
#include "core/diag.hpp"

namespace psim::app {

void ClassOptions::add_to(CLI::App& sub, bool with_amax) {
  sub.add_option("--classes", class_file, "TOML file of vehicle classes (docs/classes.md)");
  sub.add_option("--set", overrides, "override a class parameter, CLASS.PARAM=VALUE (repeatable)");
  sub.add_option("--preset", preset, "IIDM exponent preset: paper-table (default) or paper-printed");
  if (with_amax)
    sub.add_option_function<double>(
        "--amax", [this](double v) { a_max = v, a_max_given = true; },
        "maximal acceleration a_max of every class, m/s^2 (default 1.5)");
}

ClassTable ClassOptions::build() const {
  find_preset(preset);  // unknown preset: error before anything else
  std::vector<VehicleClassSpec> specs = default_class_specs();
  if (!class_file.empty()) specs = read_class_file(class_file, specs);
  if (a_max_given) {
    const ParamSpec* p = find_model("iidm-paper").find_param("a_max");
    if (auto err = check_value(*p, a_max)) throw InputError("--amax: " + *err);
    set_param_everywhere(specs, "a_max", a_max);
  }
  for (const auto& o : overrides) apply_class_override(specs, o, "--set");
  return build_class_table(specs, preset);
}

}  // namespace psim::app
