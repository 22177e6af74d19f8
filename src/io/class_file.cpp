#include "io/class_file.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "core/diag.hpp"
#include "io/input_file.hpp"
#include "io/toml_reader.hpp"

namespace psim {

namespace {

const std::vector<std::string> kClassKeys = {"model", "letter", "length", "cooperative", "standalone", "equipped"};

VehicleClassSpec& find_or_add(std::vector<VehicleClassSpec>& specs, const std::string& name) {
  for (auto& s : specs)
    if (s.name == name) return s;
  VehicleClassSpec s;
  s.name = name;
  specs.push_back(s);
  return specs.back();
}

}  // namespace

std::vector<VehicleClassSpec> parse_class_toml(const std::string& text, const std::string& file,
                                               std::vector<VehicleClassSpec> specs) {
  const toml::table root = parse_toml(text, file);
  DiagnosticSink sink;
  std::vector<std::pair<std::string, toml::source_region>> standalone_at;  // checked once every class is read
  for (const auto& [key, node] : root) {
    if (key.str() != "class") {
      sink.error(diagnostic_at(file, node.source(), fmt::format("unknown top-level key '{}'; expected [class.NAME] tables",
                                                     key.str())));
      continue;
    }
    const toml::table* classes = node.as_table();
    if (!classes) {
      sink.error(diagnostic_at(file, node.source(), "'class' must be a table of [class.NAME] tables"));
      continue;
    }
    for (const auto& [cname, cnode] : *classes) {
      const toml::table* t = cnode.as_table();
      if (!t) {
        sink.error(diagnostic_at(file, cnode.source(), fmt::format("class '{}' must be a table", cname.str())));
        continue;
      }
      VehicleClassSpec& spec = find_or_add(specs, std::string(cname.str()));
      // class-level keys first: the model decides which parameters are valid
      if (auto m = (*t)["model"]; m) {
        if (auto s = m.value<std::string>()) {
          try {
            find_model(*s);
            spec.model = *s;
          } catch (const InputError& e) {
            Diagnostic d = e.diagnostics().front();
            sink.error(diagnostic_at(file, m.node()->source(), d.message, d.hint));
          }
        } else {
          sink.error(diagnostic_at(file, m.node()->source(), "'model' must be a string"));
        }
      }
      if (spec.model.empty()) {
        sink.error(diagnostic_at(file, t->source(), fmt::format("class '{}' needs a 'model'", spec.name)));
        continue;
      }
      const ModelSpec* ms = nullptr;
      try {
        ms = &find_model(spec.model);
      } catch (const InputError&) {
        continue;  // already reported
      }
      for (const auto& [k, v] : *t) {
        const std::string key(k.str());
        const auto& where = v.source();
        if (key == "model") continue;
        if (key == "letter" || key == "standalone") {
          if (auto s = v.value<std::string>()) (key == "letter" ? spec.letter : spec.standalone) = *s;
          else sink.error(diagnostic_at(file, where, fmt::format("'{}' must be a string", key)));
          if (key == "standalone") standalone_at.emplace_back(spec.name, where);
        } else if (key == "cooperative" || key == "equipped") {
          if (auto b = v.value<bool>()) (key == "cooperative" ? spec.cooperative : spec.equipped) = *b;
          else sink.error(diagnostic_at(file, where, fmt::format("'{}' must be true or false", key)));
        } else if (key == "length") {
          auto x = v.value<double>();
          if (!x) sink.error(diagnostic_at(file, where, "'length' must be a number (m)"));
          else if (!(*x > 0.0 && *x <= 100.0)) sink.error(diagnostic_at(file, where, fmt::format("length = {} must be in (0, 100] m", *x)));
          else spec.length = *x;
        } else if (const ParamSpec* p = ms->find_param(key)) {
          auto x = v.value<double>();
          if (!x) {
            sink.error(diagnostic_at(file, where, fmt::format("'{}' must be a number ({})", key, p->unit)));
          } else if (auto err = check_value(*p, *x)) {
            sink.error(diagnostic_at(file, where, *err));
          } else {
            spec.params[key] = *x;
          }
        } else {
          std::vector<std::string> valid = kClassKeys;
          for (const auto& n : ms->param_names()) valid.push_back(n);
          Diagnostic d = unknown_name(fmt::format("key in class '{}' (model {})", spec.name, ms->name), key, valid);
          sink.error(diagnostic_at(file, where, d.message, d.hint));
        }
      }
    }
  }
  std::vector<std::string> names;
  for (const auto& c : specs) names.push_back(c.name);
  for (const auto& [name, where] : standalone_at) {
    const std::string& alone = find_or_add(specs, name).standalone;
    if (alone.empty() || std::find(names.begin(), names.end(), alone) != names.end()) continue;
    const Diagnostic d = unknown_name("standalone class", alone, names);
    sink.error(diagnostic_at(file, where, fmt::format("class '{}': {}", name, d.message), d.hint));
  }
  sink.throw_if_any();
  return specs;
}

std::vector<VehicleClassSpec> read_class_file(const std::string& path, std::vector<VehicleClassSpec> base) {
  return parse_class_toml(read_input_file(path, "class file"), path, std::move(base));
}

void apply_class_override(std::vector<VehicleClassSpec>& specs, const std::string& assignment,
                          const std::string& flag) {
  const auto dot = assignment.find('.');
  const auto eq = assignment.find('=');
  if (dot == std::string::npos || eq == std::string::npos || dot > eq)
    throw InputError(fmt::format("{} '{}': expected CLASS.PARAM=VALUE, e.g. acc.tau=1.0", flag, assignment));
  const std::string cname = assignment.substr(0, dot);
  const std::string key = assignment.substr(dot + 1, eq - dot - 1);
  const std::string text = assignment.substr(eq + 1);
  VehicleClassSpec* spec = nullptr;
  std::vector<std::string> names;
  for (auto& s : specs) {
    names.push_back(s.name);
    if (s.name == cname) spec = &s;
  }
  if (!spec) {
    Diagnostic d = unknown_name("vehicle class", cname, names);
    d.message = flag + " '" + assignment + "': " + d.message;
    throw InputError(d);
  }
  double value = 0.0;
  std::size_t used = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw InputError(fmt::format("{} '{}': '{}' is not a number", flag, assignment, text));
  if (key == "length") {
    if (!(value > 0.0 && value <= 100.0))
      throw InputError(fmt::format("{} '{}': length must be in (0, 100] m", flag, assignment));
    spec->length = value;
    return;
  }
  const ModelSpec& ms = find_model(spec->model);
  const ParamSpec* p = ms.find_param(key);
  if (!p) {
    std::vector<std::string> valid = ms.param_names();
    valid.push_back("length");
    Diagnostic d = unknown_name("parameter of class " + cname + " (model " + ms.name + ")", key, valid);
    d.message = flag + " '" + assignment + "': " + d.message;
    throw InputError(d);
  }
  if (auto err = check_value(*p, value)) throw InputError(flag + " '" + assignment + "': " + *err);
  spec->params[key] = value;
}

void set_param_everywhere(std::vector<VehicleClassSpec>& specs, const std::string& param, double value) {
  for (auto& s : specs)
    if (find_model(s.model).find_param(param)) s.params[param] = value;
}

}  // namespace psim
