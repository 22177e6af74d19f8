#include "io/sweep_file.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "core/diag.hpp"
#include "io/input_file.hpp"
#include "io/toml_reader.hpp"

namespace psim {

std::string to_text(const ParamValue& v) {
  if (const auto* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  return std::get<std::string>(v);
}

namespace {

// The shared reader (io/toml_reader.hpp) and what only sweep files have.
struct Reader : TomlReader {
  using TomlReader::TomlReader;

  // A scalar parameter value: number or string.
  bool scalar(const toml::node& n, const std::string& key, Located& out) {
    out.line = static_cast<int>(n.source().begin.line);
    out.col = static_cast<int>(n.source().begin.column);
    if (auto d = n.value<double>()) {
      out.value = *d;
      return true;
    }
    if (auto s = n.value<std::string>()) {
      out.value = *s;
      return true;
    }
    error(n, fmt::format("'{}' must be a number or a string", key));
    return false;
  }

  void unknown_keys(const toml::table& t, const std::vector<std::string>& valid, const std::string& where) {
    keys(t, valid, "[" + where + "]");
  }

  std::string string_key(const toml::table& t, const std::string& key, int* line, bool required, const toml::node& parent) {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) error(parent, fmt::format("missing '{}'", key));
      return "";
    }
    if (line) *line = static_cast<int>(n->source().begin.line);
    if (auto s = n->value<std::string>()) return *s;
    error(*n, fmt::format("'{}' must be a string", key));
    return "";
  }
};

}  // namespace

SweepSpec parse_sweep_toml(const std::string& text, const std::string& file) {
  const toml::table root = parse_toml(text, file);
  Reader rd(file);
  SweepSpec spec;
  spec.file = file;
  rd.unknown_keys(root, {"experiment", "base", "sweep", "replicates", "output", "paper"}, "top level");

  // [experiment]
  if (const toml::table* e = root["experiment"].as_table()) {
    rd.unknown_keys(*e, {"name", "kind", "description"}, "experiment");
    spec.name = rd.string_key(*e, "name", &spec.name_line, true, *e);
    spec.kind = rd.string_key(*e, "kind", &spec.kind_line, true, *e);
    spec.description = rd.string_key(*e, "description", nullptr, false, *e);
    if (spec.name.empty() && e->get("name")) rd.error(*e->get("name"), "'name' must not be empty");
  } else {
    rd.error({file, 1, 0, "missing [experiment] table with 'name' and 'kind'", ""});
  }

  // [base]
  if (const toml::node* b = root.get("base")) {
    if (const toml::table* t = b->as_table()) {
      for (const auto& [k, v] : *t) {
        Located l;
        if (rd.scalar(v, std::string(k.str()), l)) spec.base[std::string(k.str())] = l;
      }
    } else {
      rd.error(*b, "'base' must be a table");
    }
  }

  // [sweep]: axes in file order
  if (const toml::node* s = root.get("sweep")) {
    if (const toml::table* t = s->as_table()) {
      for (const auto& [k, v] : *t) {
        Axis axis;
        axis.name = std::string(k.str());
        axis.line = static_cast<int>(v.source().begin.line);
        const toml::array* arr = v.as_array();
        if (!arr) {
          rd.error(v, fmt::format("axis '{}' must be an array of values", axis.name));
          continue;
        }
        if (arr->empty()) rd.error(v, fmt::format("axis '{}' is empty; give it at least one value", axis.name));
        for (const auto& item : *arr) {
          AxisValue av;
          av.line = static_cast<int>(item.source().begin.line);
          if (const toml::table* bundle = item.as_table()) {
            for (const auto& [bk, bv] : *bundle) {
              if (bk.str() == "label") {
                if (auto lab = bv.value<std::string>()) av.label = *lab;
                else rd.error(bv, "'label' must be a string");
                continue;
              }
              Located l;
              if (rd.scalar(bv, std::string(bk.str()), l)) av.params[std::string(bk.str())] = l;
            }
            if (av.label.empty()) rd.error(item, fmt::format("a table value of axis '{}' needs a 'label'", axis.name));
          } else {
            Located l;
            if (!rd.scalar(item, axis.name, l)) continue;
            av.label = to_text(l.value);
            av.params[axis.name] = l;
          }
          axis.values.push_back(std::move(av));
        }
        spec.axes.push_back(std::move(axis));
      }
      // TOML tables are unordered; the axes keep the order in which the file lists them
      std::stable_sort(spec.axes.begin(), spec.axes.end(), [](const Axis& a, const Axis& b) { return a.line < b.line; });
    } else {
      rd.error(*s, "'sweep' must be a table of axes");
    }
  }

  // [replicates]
  if (const toml::table* r = root["replicates"].as_table()) {
    rd.unknown_keys(*r, {"count", "once_when"}, "replicates");
    if (const toml::node* c = r->get("count")) {
      auto n = c->value<int64_t>();
      if (!n || *n < 1 || *n > 1000000) rd.error(*c, "'count' must be an integer in [1, 1000000]");
      else spec.replicates = static_cast<int>(*n);
    }
    if (const toml::node* o = r->get("once_when")) {
      spec.once_when_line = static_cast<int>(o->source().begin.line);
      if (const toml::table* ot = o->as_table()) {
        for (const auto& [k, v] : *ot) {
          const toml::array* arr = v.as_array();
          if (!arr) {
            rd.error(v, "'once_when' values must be arrays");
            continue;
          }
          for (const auto& item : *arr) {
            Located l;
            if (rd.scalar(item, std::string(k.str()), l)) spec.once_when[std::string(k.str())].push_back(l.value);
          }
        }
      } else {
        rd.error(*o, "'once_when' must be a table, e.g. { penetration = [0, 100] }");
      }
    }
  }

  // [output]
  if (const toml::table* o = root["output"].as_table()) {
    rd.unknown_keys(*o, {"detector", "trajectories", "trips"}, "output");
    for (auto [key, target] : {std::pair{"detector", &spec.save_detector}, std::pair{"trajectories", &spec.save_trajectories},
                               std::pair{"trips", &spec.save_trips}}) {
      if (const toml::node* n = o->get(key)) {
        if (auto b = n->value<bool>()) *target = *b;
        else rd.error(*n, fmt::format("'{}' must be true or false", key));
      }
    }
  }

  // [[paper]]
  if (const toml::node* p = root.get("paper")) {
    if (const toml::array* arr = p->as_array()) {
      for (const auto& item : *arr) {
        const toml::table* t = item.as_table();
        if (!t) {
          rd.error(item, "[[paper]] entries must be tables");
          continue;
        }
        ParamSet ps;
        for (const auto& [k, v] : *t) {
          Located l;
          if (rd.scalar(v, std::string(k.str()), l)) ps[std::string(k.str())] = l;
        }
        if (!ps.count("value")) rd.error(item, "a [[paper]] entry needs a 'value'");
        spec.paper.push_back(std::move(ps));
      }
    } else {
      rd.error(*p, "'paper' must be an array of tables ([[paper]])");
    }
  }
  rd.throw_if_any();
  return spec;
}

SweepSpec read_sweep_file(const std::string& path) {
  return parse_sweep_toml(read_input_file(path, "sweep file"), path);
}

}  // namespace psim
