#include "model/cf/registry.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/diag.hpp"

namespace psim {

namespace {

// One registry row from a kernel's own declarations: its name, description, kind, parameter
// rows with their defaults (the struct's initializers), and a factory that fills the struct.
template <class M>
ModelSpec spec_of() {
  ModelSpec spec{M::kName, M::kDescription, M::kKind, {}, nullptr};
  const M defaults{};
  for (const Param<M>& p : M::params())
    spec.params.push_back({p.name, p.unit, defaults.*p.field, p.lo, p.hi, p.lo_open, p.help});
  spec.make = [](const ParamValues& values) -> CarFollowingModel {
    M m;
    for (const Param<M>& p : M::params()) m.*p.field = values.at(p.name);
    return m;
  };
  return spec;
}

template <class... Models>
std::vector<ModelSpec> specs_of(ModelList<Models...>) {
  return {spec_of<Models>()...};
}

std::vector<std::string> names_of(const auto& table) {
  std::vector<std::string> names;
  for (const auto& row : table) names.push_back(row.name);
  return names;
}

}  // namespace

const ParamSpec* ModelSpec::find_param(const std::string& n) const {
  for (const auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

std::vector<std::string> ModelSpec::param_names() const { return names_of(params); }

ParamValues ModelSpec::defaults() const {
  ParamValues v;
  for (const auto& p : params) v[p.name] = p.def;
  return v;
}

const std::vector<ModelSpec>& model_registry() {
  static const std::vector<ModelSpec> table = specs_of(ModelTypes{});
  return table;
}

const std::vector<Preset>& preset_registry() {
  // The printed exponents do not reproduce the paper's Table 2; the swapped ones do (docs/models.md).
  static const std::vector<Preset> table = {
      {"paper-table", "delta1 = 8, delta2 = 4: reproduces the paper's Table 2 (default)",
       {{"delta1", 8.0}, {"delta2", 4.0}}},
      {"paper-printed", "delta1 = 4, delta2 = 8: the exponents as printed in the paper",
       {{"delta1", 4.0}, {"delta2", 8.0}}},
  };
  return table;
}

const ModelSpec& find_model(const std::string& name) {
  for (const auto& m : model_registry())
    if (m.name == name) return m;
  throw InputError(unknown_name("model", name, names_of(model_registry())));
}

const Preset& find_preset(const std::string& name) {
  for (const auto& p : preset_registry())
    if (p.name == name) return p;
  throw InputError(unknown_name("preset", name, names_of(preset_registry())));
}

std::string range_text(const ParamSpec& p) {
  return fmt::format("{}{:g}, {:g}]", p.lo_open ? "(" : "[", p.lo, p.hi);
}

std::optional<std::string> check_value(const ParamSpec& p, double value) {
  const bool ok = std::isfinite(value) && (p.lo_open ? value > p.lo : value >= p.lo) && value <= p.hi;
  if (ok) return std::nullopt;
  return fmt::format("{} = {:g} is out of range; must be in {} {}", p.name, value, range_text(p), p.unit);
}

}  // namespace psim
