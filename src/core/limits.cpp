// The messages of the step limits (limits.hpp), one wording wherever a step length or a run's
// length is read.
#include "core/limits.hpp"

#include <fmt/format.h>

namespace psim {

std::string step_length_error(std::string_view name, double dt, double max_dt) {
  if (dt >= kMinDt && dt <= max_dt) return "";
  return fmt::format("{} {} s must be in [{}, {}]", name, dt, kMinDt, max_dt);
}

std::string step_count_error(std::string_view span, double seconds, double dt) {
  if (seconds / dt <= static_cast<double>(kMaxSteps)) return "";
  return fmt::format("{} at a step of {} s is {:.0f} steps; a run may take at most {}", span, dt, seconds / dt,
                     kMaxSteps);
}

}  // namespace psim
