// Limits that protect the machine from a typo (docs/reliability.md, "Limits"). Each is far
// beyond any scenario platoonsim is built for; a value past one is refused with a message
// that names the place and the number, never run until memory or time runs out.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace psim {

inline constexpr double kMinDt = 0.001;                     // s, the smallest step length
inline constexpr std::int64_t kMaxSteps = 100'000'000;      // steps of one run
inline constexpr std::int64_t kMaxTripsPerRow = 1'000'000;  // trips one demand row or flow expands to
inline constexpr std::int64_t kMaxTrips = 10'000'000;       // trips of one scenario
inline constexpr std::int64_t kMaxSeed = 9'007'199'254'740'992;  // 2^53: every seed is exact as a JSON number

// What is wrong with a step length `dt` (s) named `name`, or "" when it is in [kMinDt, max_dt].
std::string step_length_error(std::string_view name, double dt, double max_dt);
// What is wrong with `seconds` of simulated time at step `dt` (s), or "" when they take at most
// kMaxSteps steps; `span` says what the seconds are ("end = 3600 s").
std::string step_count_error(std::string_view span, double seconds, double dt);

}  // namespace psim
