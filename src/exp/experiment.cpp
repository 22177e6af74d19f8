#include "exp/experiment.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/diag.hpp"

namespace psim {

const ParamDecl* ExperimentKind::find_param(const std::string& n) const {
  for (const auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

std::vector<std::string> ExperimentKind::param_names() const {
  std::vector<std::string> names;
  for (const auto& p : params) names.push_back(p.name);
  return names;
}

const std::vector<ExperimentKind>& experiment_kinds() {
  static const std::vector<ExperimentKind> table = {discharge_kind(), network_kind()};
  return table;
}

const ExperimentKind& find_kind(const std::string& name) {
  std::vector<std::string> names;
  for (const auto& k : experiment_kinds()) {
    if (k.name == name) return k;
    names.push_back(k.name);
  }
  throw InputError(unknown_name("experiment kind", name, names));
}

double num(const RunParams& p, const std::string& key) { return std::get<double>(p.at(key)); }
const std::string& str(const RunParams& p, const std::string& key) { return std::get<std::string>(p.at(key)); }

std::optional<std::string> check_param(const ParamDecl& d, const ParamValue& v) {
  if (d.type == ParamDecl::Type::kString) {
    const auto* s = std::get_if<std::string>(&v);
    if (!s) return fmt::format("'{}' must be a string", d.name);
    if (d.choices.empty() || std::find(d.choices.begin(), d.choices.end(), *s) != d.choices.end()) return std::nullopt;
    Diagnostic u = unknown_name(d.name + " value", *s, d.choices);
    return u.message + (u.hint.empty() ? "" : " (" + u.hint + ")");
  }
  const auto* x = std::get_if<double>(&v);
  if (!x) return fmt::format("'{}' must be a number", d.name);
  if (d.type == ParamDecl::Type::kInteger && *x != std::floor(*x)) return fmt::format("'{}' must be an integer", d.name);
  const bool ok = std::isfinite(*x) && (d.lo_open ? *x > d.lo : *x >= d.lo) && *x <= d.hi;
  if (ok) return std::nullopt;
  return fmt::format("{} = {} is out of range; must be in {}{:g}, {:g}]", d.name, *x, d.lo_open ? "(" : "[", d.lo, d.hi);
}

}  // namespace psim
