// Small string helpers.
#pragma once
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
