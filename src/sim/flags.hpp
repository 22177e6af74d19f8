// The engine's one-byte per-vehicle flags. They are enums, not chars: a store through a char
// may alias any object, which makes the compiler reload every column's address after it in
// the per-vehicle loops.
#pragma once
#include <cstdint>

namespace psim {

enum class Update : std::uint8_t { kBallistic, kSpeed };      // how the integrator moves a vehicle
enum class Contact : std::uint8_t { kClear, kOverlapping };  // whether it overlaps its leader

}  // namespace psim
