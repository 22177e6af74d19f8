// The phases on threads that visit lanes (approaches and leaders; docs/engine.md, "Threads") cut
// the lanes into parts: contiguous lane ranges with about equal numbers of vehicles (the
// integrate phase cuts the vehicle table into as many ranges of ids instead). A part writes
// only the columns of the vehicles on its lanes and its own buffers (sim/data.hpp, PartBuffers),
// which are merged in lane order afterwards; so the results are the same for any number of parts.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/workers.hpp"
#include "sim/data.hpp"

namespace psim {

// Cuts the lanes into at most `threads` parts of at least `per_part` vehicles each (one part:
// fewer); part p is lanes [bounds[p], bounds[p + 1]). `vehicles` bounds the number of vehicles
// on the lanes from above: below 2 per_part there is one part, found without a look at the lanes.
// Any cut gives the same results, so the engine cuts every few steps (Engine::cut_lanes; the
// vehicles move on slowly between, and the lane changes in between only move a few).
void split_lanes(const LaneState& lanes, int threads, int per_part, std::size_t vehicles, LaneParts& parts);

// Lists the lanes with vehicles (LaneState::occupied) anew.
void list_occupied(LaneState& lanes);

// The lanes with vehicles among lanes [first, end), in lane order.
inline std::span<const std::uint32_t> occupied_in(const LaneState& lanes, std::size_t first, std::size_t end) {
  const auto& o = lanes.occupied;
  const auto from = std::lower_bound(o.begin(), o.end(), first);
  const auto to = std::lower_bound(from, o.end(), end);
  return {o.data() + (from - o.begin()), static_cast<std::size_t>(to - from)};
}

// f(part, first lane, end lane) for every part: on the workers when there are several parts.
template <class F>
void for_lane_parts(Workers& workers, const LaneParts& parts, F&& f) {
  const auto& b = parts.bounds;
  if (parts.count == 1) {
    f(0, b[0], b[1]);
    return;
  }
  workers.run([&](int p) {
    if (p < parts.count) f(p, b[static_cast<std::size_t>(p)], b[static_cast<std::size_t>(p) + 1]);
  });
}

}  // namespace psim
