#include "sim/lane_parts.hpp"

#include <algorithm>

namespace psim {

void split_lanes(const LaneState& lanes, int threads, int per_part, std::size_t vehicles, LaneParts& out) {
  const std::size_t n_lanes = lanes.order.size();
  const auto per = static_cast<std::size_t>(std::max(1, per_part));
  out.bounds.assign(1, 0);
  out.count = 1;
  if (threads > 1 && vehicles >= 2 * per) {
    std::size_t total = 0;
    for (const auto& o : lanes.order) total += o.size();
    const std::size_t parts = std::clamp<std::size_t>(total / per, 1, static_cast<std::size_t>(threads));
    // part p ends at the first lane where the vehicles so far reach (p + 1) / parts of all
    std::size_t seen = 0;
    for (std::size_t l = 0; l < n_lanes && out.bounds.size() < parts; ++l) {
      seen += lanes.order[l].size();
      if (seen * parts >= total * out.bounds.size()) out.bounds.push_back(l + 1);
    }
    while (out.bounds.size() < parts) out.bounds.push_back(n_lanes);
    out.count = static_cast<int>(parts);
  }
  out.bounds.push_back(n_lanes);
}

void list_occupied(LaneState& lanes) {
  // written for every lane, kept for those with vehicles: no branch on each lane
  const std::size_t n = lanes.order.size();
  lanes.occupied.resize(n + 1);
  std::uint32_t* out = lanes.occupied.data();
  std::size_t count = 0;
  for (std::size_t l = 0; l < n; ++l) {
    out[count] = static_cast<std::uint32_t>(l);
    count += !lanes.order[l].empty();
  }
  lanes.occupied.resize(count);
}

}  // namespace psim
