// The model table: name, description, kind, parameter schema and factory per model,
// and the named parameter presets (docs/models.md). The schema gives validation,
// defaults and the output of `platoonsim models`.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/cf/model.hpp"

namespace psim {

struct ParamSpec {
  std::string name;
  std::string unit;
  double def;      // default value
  double lo, hi;   // valid range
  bool lo_open;    // true: lo itself is not allowed
  std::string help;
};

using ParamValues = std::map<std::string, double>;

struct ModelSpec {
  std::string name;
  std::string description;
  ModelKind kind;
  std::vector<ParamSpec> params;
  CarFollowingModel (*make)(const ParamValues&);  // values complete and validated

  const ParamSpec* find_param(const std::string& name) const;
  std::vector<std::string> param_names() const;
  ParamValues defaults() const;
};

struct Preset {
  std::string name;
  std::string description;
  ParamValues values;  // applied to every class whose model has these parameters
};

const std::vector<ModelSpec>& model_registry();
const std::vector<Preset>& preset_registry();

// Look-ups; unknown names throw InputError listing the valid ones.
const ModelSpec& find_model(const std::string& name);
const Preset& find_preset(const std::string& name);

// nullopt if value is valid for p, else the reason ("must be in (0, 10]").
std::optional<std::string> check_value(const ParamSpec& p, double value);
std::string range_text(const ParamSpec& p);

}  // namespace psim
