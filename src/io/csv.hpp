// Minimal CSV writing: a header, then rows of strings and numbers. Doubles are written in
// the shortest form that reads back to the same value; NaN is an empty field. And the reading
// of what it wrote (parse_csv), for the report's own files.
#pragma once
#include <cmath>
#include <fmt/format.h>
#include <iterator>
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

  // One line, formatted into a buffer kept from row to row and written at once (files of a
  // city's trips have hundreds of thousands of rows).
  template <class... T>
  void row(const T&... values) {
    line_.clear();
    bool first = true;
    ((first ? void() : line_.push_back(','), append(line_, values), first = false), ...);
    line_ += '\n';
    out_.write(line_.data(), static_cast<std::streamsize>(line_.size()));
  }

  template <class T>
  static std::string field(const T& v) {
    std::string s;
    append(s, v);
    return s;
  }

 private:
  static void append(std::string& s, double v) {
    if (!std::isnan(v)) fmt::format_to(std::back_inserter(s), "{}", v);
  }
  static void append(std::string& s, std::string_view v) {
    if (v.find_first_of(",\"\n") == std::string_view::npos) {
      s += v;
      return;
    }
    s += '"';
    for (char c : v) {
      if (c == '"') s += '"';
      s += c;
    }
    s += '"';
  }
  static void append(std::string& s, const std::string& v) { append(s, std::string_view(v)); }
  static void append(std::string& s, const char* v) { append(s, std::string_view(v)); }
  template <class I, std::enable_if_t<std::is_integral_v<I>, int> = 0>
  static void append(std::string& s, I v) {
    fmt::format_to(std::back_inserter(s), "{}", v);
  }

  std::ostream& out_;
  std::string line_;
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
