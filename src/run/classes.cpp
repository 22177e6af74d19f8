#include "run/classes.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/diag.hpp"
#include "core/strings.hpp"

namespace psim {

namespace {

// The class of `group` that w picks by the weights (a group of one needs no draw).
ClassId pick(const std::vector<ClassShare>& group, double w) {
  if (group.size() == 1) return group.front().cls;
  double total = 0.0;
  for (const ClassShare& c : group) total += c.weight;
  double x = w * total;
  for (const ClassShare& c : group) {
    if (x < c.weight) return c.cls;
    x -= c.weight;
  }
  return group.back().cls;
}

}  // namespace

ClassChoice choose_class(const ClassMix& mix, double u, double w) {
  if (!mix.equipped.empty() && u * 100.0 < mix.share) return {pick(mix.equipped, w), true};
  return {pick(mix.base, w), false};
}

ClassMix apply(const ClassMix& mix, const EquipmentRequest& request) {
  ClassMix m = mix;
  if (mix.fixed) return m;
  if (request.share >= 0.0 && !mix.own_share) m.share = request.share;
  if (!request.equipped.empty()) m.equipped = request.equipped;
  return m;
}

std::vector<ClassShare> parse_class_shares(const std::string& text, const ClassTable& classes,
                                           const std::string& where) {
  std::vector<ClassShare> out;
  const std::vector<std::string> parts = split_list(text, ',');
  if (parts.empty()) throw InputError(fmt::format("{}: no class given", where));
  for (const std::string& part : parts) {
    const auto eq = part.find('=');
    const std::string name = part.substr(0, eq);
    ClassShare s;
    try {
      s.cls = classes.find(name);
    } catch (const InputError& e) {
      Diagnostic d = e.diagnostics().front();
      d.message = where + ": " + d.message;
      throw InputError(d);
    }
    if (eq != std::string::npos) {
      const std::string w = part.substr(eq + 1);
      char* end = nullptr;
      s.weight = std::strtod(w.c_str(), &end);
      if (w.empty() || *end != '\0' || !std::isfinite(s.weight) || !(s.weight > 0.0))
        throw InputError(fmt::format("{}: '{}': the weight of class '{}' must be a number > 0", where, text, name));
    } else if (parts.size() > 1) {
      throw InputError(fmt::format("{}: '{}': give every class of a mix a weight, e.g. acc=1,cacc=1", where, text));
    }
    for (const ClassShare& o : out)
      if (o.cls == s.cls) throw InputError(fmt::format("{}: '{}': class '{}' appears twice", where, text, name));
    out.push_back(s);
  }
  return out;
}

}  // namespace psim
