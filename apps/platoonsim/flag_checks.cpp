// Checks of numeric flags, run by CLI11 before a value is converted: a number is finite and in
// its stated range, an integer is whole and in range before it is narrowed (docs/reliability.md).
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>

#include "command.hpp"

namespace psim::app {

CLI::Validator finite_in(double lo, double hi, bool lo_open) {
  const std::string range = fmt::format("{}{:g}, {:g}]", lo_open ? "(" : "[", lo, hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) return "'" + text + "' is not a number";
        if (!std::isfinite(v) || (lo_open ? v <= lo : v < lo) || v > hi)
          return fmt::format("{} is out of range; must be a finite number in {}", text, range);
        return "";
      },
      "FLOAT in " + range);
}

CLI::Validator whole_in(std::int64_t lo, std::int64_t hi) {
  const std::string range = fmt::format("[{}, {}]", lo, hi);
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || end != text.c_str() + text.size()) return "'" + text + "' is not a whole number";
        if (errno == ERANGE || v < lo || v > hi) return fmt::format("{} is out of range; must be in {}", text, range);
        return "";
      },
      "INT in " + range);
}

}  // namespace psim::app
