// Small string helpers.
#pragma once
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace psim {

// "O, C,A" -> {"O", "C", "A"}: split at `sep`, spaces dropped; "" -> {}; empty entries kept
// (as "") so that callers can report them.
inline std::vector<std::string> split_list(const std::string& s, char sep) {
  std::vector<std::string> parts;
  if (s.find_first_not_of(' ') == std::string::npos) return parts;
  parts.emplace_back();
  for (char c : s) {
    if (c == sep) parts.emplace_back();
    else if (c != ' ') parts.back() += c;
  }
  return parts;
}

// The whitespace-separated words of s (SUMO's lists of ids), each passed to f as a view into s.
template <class F>
void for_each_word(std::string_view s, F&& f) {
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  for (std::size_t k = 0; k < s.size();) {
    while (k < s.size() && space(s[k])) ++k;
    const std::size_t b = k;
    while (k < s.size() && !space(s[k])) ++k;
    if (k > b) f(s.substr(b, k - b));
  }
}

// Whether s has a word (anything but whitespace).
inline bool has_words(std::string_view s) { return s.find_first_not_of(" \t\n\r") != std::string_view::npos; }

// A string hash that also takes views, for look-ups without a copy (std::unordered_map with
// std::equal_to<> finds by std::string_view).
struct StringHash {
  using is_transparent = void;
  std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
};

// "a  b\tc" -> {"a", "b", "c"}: the whitespace-separated words (SUMO's lists of ids).
inline std::vector<std::string> split_words(std::string_view s) {
  std::vector<std::string> out;
  auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  for (std::size_t k = 0; k < s.size();) {
    while (k < s.size() && space(s[k])) ++k;
    const std::size_t b = k;
    while (k < s.size() && !space(s[k])) ++k;
    if (k > b) out.emplace_back(s.substr(b, k - b));
  }
  return out;
}

}  // namespace psim
