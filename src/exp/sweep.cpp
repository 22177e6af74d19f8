#include "exp/sweep.hpp"

#include <fmt/format.h>
#include <set>

#include "core/diag.hpp"
#include "core/rng.hpp"

namespace psim {

namespace {

struct Source {
  int line = 0, col = 0;
};

bool value_in(const ParamValue& v, const std::vector<ParamValue>& list) {
  for (const auto& x : list)
    if (x == v) return true;
  return false;
}

}  // namespace

Plan make_plan(SweepSpec spec) {
  Plan plan;
  DiagnosticSink sink;
  std::set<std::pair<int, std::string>> seen;  // one report per (line, message)
  auto error = [&](int line, int col, std::string msg, std::string hint = "") {
    if (seen.insert({line, msg}).second) sink.error({spec.file, line, col, std::move(msg), std::move(hint)});
  };

  // The kind: its schema decides which keys exist.
  const ExperimentKind* kind = nullptr;
  try {
    kind = &find_kind(spec.kind);
  } catch (const InputError& e) {
    const auto& d = e.diagnostics().front();
    error(spec.kind_line, 0, d.message, d.hint);
    sink.throw_if_any();
  }
  auto check_key = [&](const std::string& key, int line, int col, const std::string& what) {
    if (kind->find_param(key)) return true;
    Diagnostic d = unknown_name(what, key, kind->param_names());
    error(line, col, d.message, d.hint);
    return false;
  };
  auto check_value = [&](const std::string& key, const Located& l) {
    if (const ParamDecl* d = kind->find_param(key))
      if (auto msg = check_param(*d, l.value)) error(l.line, l.col, *msg);
  };

  // Base parameters, then every axis value, by name and by value.
  for (const auto& [k, l] : spec.base)
    if (check_key(k, l.line, l.col, "parameter in [base]")) check_value(k, l);
  for (const auto& axis : spec.axes) {
    for (const auto& v : axis.values) {
      for (const auto& [k, l] : v.params) {
        const bool plain = v.params.size() == 1 && k == axis.name;
        if (check_key(k, l.line, l.col, plain ? std::string("axis") : "parameter in axis '" + axis.name + "'"))
          check_value(k, l);
      }
    }
    for (const auto& other : spec.axes)
      if (&other != &axis && other.name == axis.name) error(axis.line, 0, fmt::format("axis '{}' appears twice", axis.name));
  }
  for (const auto& [k, list] : spec.once_when) check_key(k, spec.once_when_line, 0, "parameter in once_when");
  for (const auto& p : spec.paper)
    for (const auto& [k, l] : p)
      if (k != "value") check_key(k, l.line, l.col, "parameter in [[paper]]");
  sink.throw_if_any();

  // Cases: the Cartesian product of the axes, first axis slowest.
  std::size_t n_cases = 1;
  for (const auto& a : spec.axes) n_cases *= a.values.size();
  plan.kind = kind;
  for (const auto& a : spec.axes) plan.axis_names.push_back(a.name);
  std::uint64_t h = hash_name(spec.kind) ^ mix64(hash_name(spec.name));
  for (std::size_t c = 0; c < n_cases; ++c) {
    CaseSpec cs;
    cs.index = c;
    for (const auto& d : kind->params) cs.params[d.name] = d.def;
    std::map<std::string, Source> where;
    for (const auto& [k, l] : spec.base) {
      cs.params[k] = l.value;
      where[k] = {l.line, l.col};
    }
    std::size_t rest = c;
    std::vector<std::size_t> pick(spec.axes.size());
    for (std::size_t a = spec.axes.size(); a-- > 0;) {
      pick[a] = rest % spec.axes[a].values.size();
      rest /= spec.axes[a].values.size();
    }
    for (std::size_t a = 0; a < spec.axes.size(); ++a) {
      const AxisValue& v = spec.axes[a].values[pick[a]];
      cs.labels.push_back(v.label);
      for (const auto& [k, l] : v.params) {
        cs.params[k] = l.value;
        where[k] = {l.line, l.col};
      }
    }
    // the kind's own check of the complete set, reported where the parameter was set
    for (const auto& [key, msg] : kind->check(cs.params)) {
      const Source s = where.count(key) ? where[key] : Source{spec.kind_line, 0};
      error(s.line, s.col, msg);
    }
    bool once = false;
    for (const auto& [k, list] : spec.once_when)
      if (value_in(cs.params[k], list)) once = true;
    cs.first_run = plan.runs.size();
    cs.runs = once ? 1 : static_cast<std::size_t>(spec.replicates);
    for (std::size_t r = 0; r < cs.runs; ++r) plan.runs.push_back({plan.runs.size(), c, static_cast<int>(r)});
    for (const auto& [k, v] : cs.params) h = mix64(h ^ hash_name(k) ^ mix64(hash_name(to_text(v))));
    h = mix64(h ^ cs.runs);
    plan.cases.push_back(std::move(cs));
  }
  sink.throw_if_any();
  h = mix64(h ^ (spec.save_detector ? 1 : 2) ^ (spec.save_trajectories ? 4 : 8));
  if (spec.save_trips) h = mix64(h ^ 16);
  plan.hash = h;
  plan.spec = std::move(spec);
  return plan;
}

}  // namespace psim
