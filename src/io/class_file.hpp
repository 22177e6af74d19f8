// Vehicle classes from TOML (classes are data) and from command-line overrides. Format
// (docs/classes.md):
//   [class.acc]            # an existing class is modified, a new one is added
//   model = "iidm-paper"   # registry name
//   letter = "A"           # code for queue patterns
//   length = 5.0           # m
//   cooperative = false    # true: uses its own model only behind another cooperative vehicle
//   standalone = "acc"     # class whose model it uses otherwise
//   equipped = true        # an equipped class (ACC, CACC) in class mixes and statistics
//   tau = 1.1              # any parameter of the model
// Every problem is reported as file:line with what is wrong.
#pragma once
#include <string>
#include <vector>

#include "model/vehicle_class.hpp"

namespace psim {

std::vector<VehicleClassSpec> read_class_file(const std::string& path, std::vector<VehicleClassSpec> base);
std::vector<VehicleClassSpec> parse_class_toml(const std::string& text, const std::string& source_name,
                                               std::vector<VehicleClassSpec> base);

// "CLASS.PARAM=VALUE" (e.g. "acc.tau=1.0"); `flag` names the option in errors.
void apply_class_override(std::vector<VehicleClassSpec>& specs, const std::string& assignment,
                          const std::string& flag);

// Set one model parameter on every class whose model has it (e.g. a_max for --amax).
void set_param_everywhere(std::vector<VehicleClassSpec>& specs, const std::string& param, double value);

}  // namespace psim
