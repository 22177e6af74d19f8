// Small string helpers.
#pragma once
#include <sstream>
#include <string>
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
inline std::vector<std::string> split_words(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream in(s);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace psim
