// The queue-discharge experiment as a sweep kind: parameters, check, run, equilibrium.
#include <cmath>
#include <fmt/format.h>
#include <sstream>

#include "core/diag.hpp"
#include "core/strings.hpp"
#include "exp/discharge_outputs.hpp"
#include "exp/experiment.hpp"
#include "exp/queue_discharge.hpp"
#include "io/class_file.hpp"
#include "model/equilibrium.hpp"

namespace psim {

namespace {

using T = ParamDecl::Type;

std::vector<std::string> preset_names() {
  std::vector<std::string> n;
  for (const auto& p : preset_registry()) n.push_back(p.name);
  return n;
}

std::vector<std::string> model_names() {
  std::vector<std::string> n;
  for (const auto& m : model_registry()) n.push_back(m.name);
  return n;
}

// Classes of a run: defaults, the ordinary class's model, the preset, a_max, `set` overrides.
ClassTable classes_of(const RunParams& p) {
  std::vector<VehicleClassSpec> specs = default_class_specs();
  for (auto& s : specs)
    if (s.name == "ordinary") s.model = str(p, "ordinary_model");
  set_param_everywhere(specs, "a_max", num(p, "a_max"));
  for (const auto& a : split_list(str(p, "set"), ',')) apply_class_override(specs, a, "set");
  return build_class_table(specs, str(p, "preset"));
}

DischargeConfig config_of(const RunParams& p) {
  DischargeConfig c;
  c.downstream = str(p, "downstream") == "red" ? Downstream::kRed : Downstream::kFree;
  c.distance = num(p, "distance");
  c.equipped = str(p, "equipped");
  c.penetration = num(p, "penetration");
  c.pattern = split_list(str(p, "pattern"), ',');
  c.duration = num(p, "duration");
  c.dt = num(p, "dt");
  c.vehicles = static_cast<int>(num(p, "vehicles"));
  c.platoons = str(p, "platoons") == "on";
  return c;
}

ParamProblems check(const RunParams& p) {
  ParamProblems problems;
  ClassTable classes;
  try {
    classes = classes_of(p);
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics()) problems.push_back({"set", d.message + (d.hint.empty() ? "" : " (" + d.hint + ")")});
    return problems;
  }
  try {
    validate(config_of(p), classes);
  } catch (const InputError& e) {
    for (const auto& d : e.diagnostics()) {
      // "--penetration 140 ..." names the parameter; map it back to its key
      std::string key = "pattern";
      for (const char* k : {"distance", "penetration", "duration", "dt", "vehicles", "equipped", "pattern"})
        if (d.message.rfind(std::string("--") + k, 0) == 0) key = k;
      problems.push_back({key, d.message});
    }
  }
  return problems;
}

RunOutput run(const RunParams& p, const RunContext& ctx) {
  const ClassTable classes = classes_of(p);
  DischargeConfig cfg = config_of(p);
  cfg.experiment = ctx.experiment;
  cfg.seed = ctx.run;
  cfg.record = ctx.save_trajectories;
  const DischargeResult r = run_discharge(cfg, classes);
  RunOutput out;
  out.metrics = {static_cast<double>(r.count)};
  if (ctx.save_detector) {
    std::ostringstream s;
    write_detector_csv(s, classes, r);
    out.files.emplace_back("detector.csv", s.str());
  }
  if (ctx.save_trajectories) {
    std::ostringstream s;
    write_trajectories_csv(s, classes, r);
    out.files.emplace_back("trajectories.csv", s.str());
  }
  return out;
}

// Eqs. 14-16 with lambda = penetration / 100 (or the equipped share of an explicit pattern
// with one equipped class); NaN when the case is not a two-class mix.
double equilibrium(const RunParams& p) {
  const ClassTable classes = classes_of(p);
  const ClassId ordinary = classes.find("ordinary");
  ClassId equipped = classes.find(str(p, "equipped"));
  double lambda = num(p, "penetration") / 100.0;
  const auto pattern = split_list(str(p, "pattern"), ',');
  if (!pattern.empty()) {
    int n_eq = 0;
    ClassId other;
    for (const auto& e : pattern) {
      const ClassId c = classes.find(e);
      if (c == ordinary) continue;
      if (other.valid() && other != c) return std::nan("");
      other = c;
      ++n_eq;
    }
    if (other.valid()) equipped = other;
    lambda = static_cast<double>(n_eq) / static_cast<double>(pattern.size());
  }
  const MixParams mp = mix_params(classes, ordinary, equipped);
  return str(p, "downstream") == "red" ? mixed_flow_red(mp, lambda, num(p, "distance"), 1)
                                       : mixed_flow_free(mp, lambda);
}

}  // namespace

ExperimentKind discharge_kind() {
  return {
      "discharge",
      "queue discharge at a signal that turns green at t = 0 (the paper's Section 3); metric: count",
      {
          {"preset", T::kString, std::string("paper-table"), 0, 0, false, preset_names(), "IIDM exponent preset"},
          {"a_max", T::kNumber, 1.5, 0.0, 10.0, true, {}, "maximal acceleration of every class, m/s^2"},
          {"downstream", T::kString, std::string("free"), 0, 0, false, {"free", "red"}, "free road or red light"},
          {"distance", T::kNumber, 300.0, 0.0, 1e5, true, {}, "stop bar to the downstream red light, m"},
          {"equipped", T::kString, std::string("acc"), 0, 0, false, {}, "class mixed in at `penetration`"},
          {"penetration", T::kNumber, 0.0, 0.0, 100.0, false, {}, "percent of equipped vehicles"},
          {"pattern", T::kString, std::string(""), 0, 0, false, {}, "explicit queue order, e.g. \"O,C\""},
          {"duration", T::kNumber, 60.0, 0.0, 86400.0, true, {}, "counting window, s"},
          {"dt", T::kNumber, 0.05, 0.0, 1.0, true, {}, "time step, s"},
          {"vehicles", T::kInteger, 60.0, 1.0, 1e6, false, {}, "queue length"},
          {"ordinary_model", T::kString, std::string("iidm-paper"), 0, 0, false, model_names(),
           "car-following model of the ordinary class"},
          {"set", T::kString, std::string(""), 0, 0, false, {}, "class overrides \"CLASS.PARAM=V, ...\""},
          {"platoons", T::kString, std::string("off"), 0, 0, false, {"off", "on"},
           "platoon management of the CACC vehicles (docs/platoons.md)"},
      },
      {"count"},
      check,
      run,
      equilibrium,
  };
}

}  // namespace psim
