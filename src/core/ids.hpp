// Strong integer ids for simulation objects: no raw pointers between objects.
#pragma once
#include <cstdint>
#include <functional>

namespace psim {

template <class Tag>
struct Id {
  std::int32_t value = -1;
  constexpr Id() = default;
  constexpr explicit Id(std::int32_t v) : value(v) {}
  constexpr bool valid() const { return value >= 0; }
  constexpr std::size_t index() const { return static_cast<std::size_t>(value); }
  friend constexpr bool operator==(Id a, Id b) { return a.value == b.value; }
  friend constexpr bool operator!=(Id a, Id b) { return a.value != b.value; }
  friend constexpr bool operator<(Id a, Id b) { return a.value < b.value; }
};

using VehicleId = Id<struct VehicleTag>;
using LaneId = Id<struct LaneTag>;
using LinkId = Id<struct LinkTag>;
using SignalId = Id<struct SignalTag>;
using ClassId = Id<struct ClassTag>;
using DetectorId = Id<struct DetectorTag>;
using ObstacleId = Id<struct ObstacleTag>;
using NodeId = Id<struct NodeTag>;
using ConnectionId = Id<struct ConnectionTag>;
using RouteId = Id<struct RouteTag>;

}  // namespace psim
