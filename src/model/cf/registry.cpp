#include "model/cf/registry.hpp"

#include <cmath>
#include <fmt/format.h>

#include "core/diag.hpp"

namespace psim {

namespace {

// Parameter rows shared by several models (SPEC section 1 defaults, paper Table 1).
ParamSpec v_max_p(double def = 20.0) { return {"v_max", "m/s", def, 0.0, 100.0, true, "desired speed"}; }
ParamSpec a_max_p(double def = 1.5) { return {"a_max", "m/s^2", def, 0.0, 10.0, true, "maximal acceleration"}; }
ParamSpec b_p(double def = 2.0) { return {"b", "m/s^2", def, 0.0, 10.0, true, "desired deceleration"}; }
ParamSpec g_min_p(double def = 4.0) { return {"g_min", "m", def, 0.0, 50.0, false, "minimal gap"}; }
ParamSpec tau_p(double def = 2.05) { return {"tau", "s", def, 0.0, 10.0, false, "reaction time / desired time gap"}; }
ParamSpec b_max_p() { return {"b_max", "m/s^2", 9.0, 0.0, 20.0, true, "emergency deceleration (lower bound of a)"}; }

std::vector<ParamSpec> iidm_paper_params() {
  return {v_max_p(), a_max_p(), b_p(), g_min_p(), tau_p(),
          {"delta1", "1", 4.0, 0.0, 50.0, true, "exponent on g_d/g (paper: 4 printed)"},
          {"delta2", "1", 8.0, 0.0, 50.0, true, "exponent on v/v_max (paper: 8 printed)"},
          b_max_p()};
}

IidmPaper make_iidm_paper_struct(const ParamValues& p) {
  return IidmPaper{p.at("v_max"), p.at("a_max"), p.at("b"), p.at("g_min"), p.at("tau"),
                   p.at("delta1"), p.at("delta2"), p.at("b_max")};
}

std::vector<ModelSpec> build_registry() {
  std::vector<ModelSpec> t;
  // One row per model: name, description, kind, schema, factory.
  t.push_back({"iidm-paper", "the paper's IIDM, eqs. 3-5 (SPEC section 2)", ModelKind::kAcceleration,
               iidm_paper_params(),
               [](const ParamValues& p) -> CarFollowingModel { return make_iidm_paper_struct(p); }});
  t.push_back({"iidm-book", "IIDM of Treiber & Kesting's book, section 11.3.5", ModelKind::kAcceleration,
               {v_max_p(), a_max_p(), b_p(), g_min_p(), tau_p(),
                {"delta", "1", 4.0, 0.0, 50.0, true, "acceleration exponent"}, b_max_p()},
               [](const ParamValues& p) -> CarFollowingModel {
                 return IidmBook{p.at("v_max"), p.at("a_max"), p.at("b"), p.at("g_min"), p.at("tau"),
                                 p.at("delta"), p.at("b_max")};
               }});
  t.push_back({"idm", "Intelligent Driver Model (Treiber, Hennecke, Helbing 2000)", ModelKind::kAcceleration,
               {v_max_p(), a_max_p(), b_p(), g_min_p(), tau_p(),
                {"delta", "1", 4.0, 0.0, 50.0, true, "acceleration exponent"}, b_max_p()},
               [](const ParamValues& p) -> CarFollowingModel {
                 return Idm{p.at("v_max"), p.at("a_max"), p.at("b"), p.at("g_min"), p.at("tau"),
                            p.at("delta"), p.at("b_max")};
               }});
  {
    auto params = iidm_paper_params();
    params.push_back({"c", "1", 1.0, 0.0, 1.0, false, "coolness factor of the CAH blend"});
    t.push_back({"cacc", "CACC law: paper IIDM blended with the CAH, eq. 12 (coolness c)",
                 ModelKind::kAcceleration, params,
                 [](const ParamValues& p) -> CarFollowingModel {
                   return Cacc{make_iidm_paper_struct(p), p.at("c")};
                 }});
  }
  t.push_back({"krauss", "Krauss (SUMO's default), native speed update with dawdling sigma",
               ModelKind::kNextSpeed,
               {v_max_p(), a_max_p(2.6), b_p(4.5), g_min_p(2.5), tau_p(1.0),
                {"sigma", "1", 0.5, 0.0, 1.0, false, "dawdling (driver imperfection)"}, b_max_p()},
               [](const ParamValues& p) -> CarFollowingModel {
                 return Krauss{p.at("v_max"), p.at("a_max"), p.at("b"), p.at("g_min"), p.at("tau"),
                               p.at("sigma"), p.at("b_max")};
               }});
  return t;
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
  static const std::vector<ModelSpec> table = build_registry();
  return table;
}

const std::vector<Preset>& preset_registry() {
  // SPEC section 3: the printed exponents do not reproduce Table 2; the swapped ones do.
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
