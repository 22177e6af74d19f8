// Minimal CSV writing: a header, then rows of strings and numbers. Doubles are written in
// the shortest form that reads back to the same value; NaN is an empty field. And the reading
// of what it wrote (parse_csv), for the report's own files.
#pragma once
#include <cmath>
#include <fmt/format.h>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace psim {

class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& out) : out_(out) {}

  void header(const std::vector<std::string>& cols) { out_ << line(cols); }

  // Fields (already formatted by field()) joined into one line, newline included.
  static std::string line(const std::vector<std::string>& fields) {
    std::string s;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (k) s += ',';
      s += fields[k];
    }
    s += '\n';
    return s;
  }

  template <class... T>
  void row(const T&... values) {
    bool first = true;
    ((out_ << (first ? "" : ",") << field(values), first = false), ...);
    out_ << '\n';
  }

  static std::string field(double v) {
    if (std::isnan(v)) return "";
    return fmt::format("{}", v);
  }
  static std::string field(const std::string& s) { return quote(s); }
  static std::string field(std::string_view s) { return quote(std::string(s)); }
  static std::string field(const char* s) { return quote(s); }
  template <class I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
  static std::string field(I v) {
    return fmt::format("{}", v);
  }

 private:
  static std::string quote(const std::string& s) {
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  std::ostream& out_;
};

// The rows of CSV text as written above (quoted fields with "" for a quote), header included.
inline std::vector<std::vector<std::string>> parse_csv(std::string_view text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row(1);
  bool quoted = false;
  for (std::size_t k = 0; k < text.size(); ++k) {
    const char c = text[k];
    if (quoted) {
      if (c == '"' && k + 1 < text.size() && text[k + 1] == '"') row.back() += '"', ++k;
      else if (c == '"') quoted = false;
      else row.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.emplace_back();
    } else if (c == '\n') {
      rows.push_back(std::move(row));
      row.assign(1, "");
    } else if (c != '\r') {
      row.back() += c;
    }
  }
  if (row.size() > 1 || !row.front().empty()) rows.push_back(std::move(row));
  return rows;
}

}  // namespace psim
