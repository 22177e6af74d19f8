// A scenario by name, with its classes, as the command line and the network sweeps load it:
// a scenario file (TOML), an embedded scenario (arterial) or a SUMO configuration (.sumocfg).
// Classes: the defaults (docs/classes.md) < the preset < a class file < --set overrides.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "model/vehicle_class.hpp"
#include "run/scenario.hpp"

namespace psim {

struct ClassSource {
  std::string class_file;              // "": none
  std::optional<double> a_max;         // a_max of every class (--amax), before the overrides
  std::vector<std::string> overrides;  // CLASS.PARAM=VALUE
  std::string preset;                  // "": the scenario's (paper-table for SUMO files)
  std::string flag = "--set";          // names the overrides in errors
};

// The class specs of the defaults, the class file and the overrides (not yet validated).
std::vector<VehicleClassSpec> class_specs(const ClassSource& src);

struct LoadOptions {
  ClassSource classes;
  std::optional<std::uint64_t> seed;  // replaces the scenario's seed
  std::uint64_t seed_offset = 0;      // added to the seed (a sweep's replicate index)
  std::optional<double> dt;           // replaces the step length, s
  double demand_scale = 1.0;          // every demand row's flow times this (scenario files)
  int threads = 1;                    // threads that read a SUMO configuration's files and route its trips
};

bool is_sumo_config(const std::string& path);

// Throws InputError (file:line) for bad input.
Scenario load_scenario(const std::string& path_or_name, const LoadOptions& opt);

}  // namespace psim
