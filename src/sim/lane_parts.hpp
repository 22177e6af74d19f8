// The phases that run on threads (leaders and integrate; docs/engine.md, "Threads") cut the
// lanes into parts: contiguous lane ranges with about equal numbers of vehicles. A part writes
// only the columns of the vehicles on its lanes and its own buffers (sim/data.hpp, PartBuffers),
// which are merged in lane order afterwards; so the results are the same for any number of parts.
#pragma once
#include <cstddef>
#include <vector>

#include "core/workers.hpp"
#include "sim/data.hpp"

namespace psim {

// Cuts the lanes into at most `threads` parts of at least `per_part` vehicles each (one part:
// fewer); part p is lanes [bounds[p], bounds[p + 1]). Returns the number of parts.
int split_lanes(const LaneState& lanes, int threads, int per_part, std::vector<std::size_t>& bounds);

// f(part, first lane, end lane) for every part: on the workers when there are several parts.
template <class F>
void for_lane_parts(Workers& workers, const std::vector<std::size_t>& bounds, int parts, F&& f) {
  if (parts == 1) {
    f(0, bounds[0], bounds[1]);
    return;
  }
  workers.run([&](int p) {
    if (p < parts) f(p, bounds[static_cast<std::size_t>(p)], bounds[static_cast<std::size_t>(p) + 1]);
  });
}

}  // namespace psim
