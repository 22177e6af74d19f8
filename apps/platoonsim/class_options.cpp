#include "command.hpp"
#include "core/diag.hpp"
#include "run/load.hpp"

namespace psim::app {

void ClassOptions::add_to(CLI::App& sub, bool with_amax) {
  sub.add_option("--classes", class_file, "TOML file of vehicle classes (docs/classes.md)");
  sub.add_option("--set", overrides, "override a class parameter, CLASS.PARAM=VALUE (repeatable)");
  sub.add_option("--preset", preset, "IIDM exponent preset: paper-table (default) or paper-printed");
  if (with_amax)
    sub.add_option_function<double>(
        "--amax", [this](double v) { a_max = v, a_max_given = true; },
        "maximal acceleration a_max of every class, m/s^2 (default 1.5)")
        ->check(finite_in(0.0, 10.0, true));
}

ClassSource ClassOptions::source() const {
  ClassSource src;
  src.class_file = class_file;
  src.overrides = overrides;
  src.preset = preset;
  if (a_max_given) src.a_max = a_max;
  return src;
}

ClassTable ClassOptions::build() const {
  find_preset(preset);  // unknown preset: error before anything else
  return build_class_table(class_specs(source()), preset);
}

}  // namespace psim::app
