#include "sim/lane_parts.hpp"

#include <algorithm>

namespace psim {

int split_lanes(const LaneState& lanes, int threads, int per_part, std::vector<std::size_t>& bounds) {
  const std::size_t n_lanes = lanes.order.size();
  std::size_t total = 0;
  for (const auto& o : lanes.order) total += o.size();
  const std::size_t parts = std::clamp<std::size_t>(total / static_cast<std::size_t>(std::max(1, per_part)), 1, static_cast<std::size_t>(std::max(1, threads)));
  bounds.assign(1, 0);
  // part p ends at the first lane where the vehicles so far reach (p + 1) / parts of all
  std::size_t seen = 0;
  for (std::size_t l = 0; l < n_lanes && bounds.size() < parts; ++l) {
    seen += lanes.order[l].size();
    if (seen * parts >= total * bounds.size()) bounds.push_back(l + 1);
  }
  while (bounds.size() <= parts) bounds.push_back(n_lanes);
  bounds.back() = n_lanes;
  return static_cast<int>(parts);
}

}  // namespace psim
