// Reading TOML input files (scenario, sweep and class files) with every problem reported as
// file:line:col: parsing, typed access to values, unknown keys.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fmt/format.h>
#include <limits>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "core/diag.hpp"

namespace psim {

// The diagnostic for something at `region` of `file`.
inline Diagnostic diagnostic_at(const std::string& file, const toml::source_region& region, std::string message,
                                std::string hint = "") {
  return {file, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column), std::move(message),
          std::move(hint)};
}

// Parses `text`; a syntax error becomes an InputError at its place.
toml::table parse_toml(const std::string& text, const std::string& file);

// Typed access to TOML values that reports every problem as file:line.
class TomlReader {
 public:
  explicit TomlReader(std::string file) : file_(std::move(file)) {}

  int line(const toml::node& n) const { return static_cast<int>(n.source().begin.line); }
  void error(const toml::node& n, std::string msg, std::string hint = "") {
    sink_.error(diagnostic_at(file_, n.source(), std::move(msg), std::move(hint)));
  }
  void error(Diagnostic d) { sink_.error(std::move(d)); }
  const std::string& file() const { return file_; }
  void throw_if_any() const { sink_.throw_if_any(); }

  void keys(const toml::table& t, const std::vector<std::string>& valid, const std::string& where) {
    for (const auto& [k, v] : t) {
      if (std::find(valid.begin(), valid.end(), std::string(k.str())) != valid.end()) continue;
      Diagnostic d = unknown_name("key in " + where, std::string(k.str()), valid);
      error(v, d.message, d.hint);
    }
  }

  void number(const toml::table& t, const std::string& key, double& out) {
    const toml::node* n = t.get(key);
    if (!n) return;
    if (auto d = n->value<double>()) {
      if (!std::isfinite(*d)) error(*n, fmt::format("'{}' must be a finite number", key));
      out = *d;
    } else {
      error(*n, fmt::format("'{}' must be a number", key));
    }
  }
  void integer(const toml::table& t, const std::string& key, int& out) {
    const toml::node* n = t.get(key);
    if (!n) return;
    if (auto d = n->value<std::int64_t>(); d && n->is_integer()) {
      // checked before narrowing: 4294967298 must not pass as 2
      if (*d < std::numeric_limits<int>::min() || *d > std::numeric_limits<int>::max())
        error(*n, fmt::format("'{}' = {} is too large for an integer here", key, *d));
      else out = static_cast<int>(*d);
    } else {
      error(*n, fmt::format("'{}' must be an integer", key));
    }
  }
  // A whole number in [lo, hi].
  void integer_in(const toml::table& t, const std::string& key, std::int64_t& out, std::int64_t lo, std::int64_t hi) {
    const toml::node* n = t.get(key);
    if (!n) return;
    if (auto d = n->value<std::int64_t>(); d && n->is_integer()) {
      if (*d < lo || *d > hi) error(*n, fmt::format("'{}' = {} is out of range; must be in [{}, {}]", key, *d, lo, hi));
      else out = *d;
    } else {
      error(*n, fmt::format("'{}' must be an integer", key));
    }
  }
  void boolean(const toml::table& t, const std::string& key, bool& out) {
    const toml::node* n = t.get(key);
    if (!n) return;
    if (auto b = n->value<bool>()) out = *b;
    else error(*n, fmt::format("'{}' must be true or false", key));
  }
  void text(const toml::table& t, const std::string& key, std::string& out, bool required = false,
            const toml::node* parent = nullptr) {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) error(parent ? *parent : t, fmt::format("missing '{}'", key));
      return;
    }
    if (auto s = n->value<std::string>()) out = *s;
    else error(*n, fmt::format("'{}' must be a string", key));
  }
  void texts(const toml::table& t, const std::string& key, std::vector<std::string>& out) {
    const toml::node* n = t.get(key);
    if (!n) return;
    const toml::array* a = n->as_array();
    if (!a) {
      error(*n, fmt::format("'{}' must be an array of strings", key));
      return;
    }
    for (const auto& e : *a) {
      if (auto s = e.value<std::string>()) out.push_back(*s);
      else error(e, fmt::format("'{}' must hold strings", key));
    }
  }
  // The tables of [[key]]; a lone [key] table is an error (it must be an array of tables).
  std::vector<const toml::table*> tables(const toml::table& root, const std::string& key) {
    std::vector<const toml::table*> out;
    const toml::node* n = root.get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) {
      error(*n, fmt::format("'{}' must be written as [[{}]] tables", key, key));
      return out;
    }
    for (const auto& e : *a) {
      if (const toml::table* t = e.as_table()) out.push_back(t);
      else error(e, fmt::format("'{}' entries must be tables", key));
    }
    return out;
  }
  const toml::table* table(const toml::table& root, const std::string& key) {
    const toml::node* n = root.get(key);
    if (!n) return nullptr;
    if (const toml::table* t = n->as_table()) return t;
    error(*n, fmt::format("'{}' must be a table [{}]", key, key));
    return nullptr;
  }

 private:
  std::string file_;
  DiagnosticSink sink_;
};

}  // namespace psim
