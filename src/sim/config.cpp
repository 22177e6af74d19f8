#include "sim/config.hpp"

namespace psim {

std::string check_config(const LaneChangeConfig& lc) {
  if (!(lc.interval > 0.0) || !(lc.discretionary_interval >= 0.0) || !(lc.mobil.b_safe > 0.0) ||
      !(lc.b_safe_mandatory > 0.0) || !(lc.cooldown >= 0.0) || !(lc.mobil.politeness >= 0.0) ||
      !(lc.mandatory_distance >= 0.0))
    return "lane_change: interval, b_safe and b_safe_mandatory must be > 0; politeness, cooldown, "
           "mandatory_distance and discretionary_interval >= 0";
  return "";
}

std::string check_config(const PlatoonConfig& pc) {
  if (!(pc.join_distance > 0.0) || !(pc.join_time_gap > 0.0) || pc.max_size < 1 || !(pc.split_distance > 0.0) ||
      !(pc.info_delay >= 0.0) || !(pc.leaving_time >= 0.0))
    return "platoons: join_distance, join_time_gap and split_distance must be > 0, max_size >= 1, info_delay and "
           "leaving_time >= 0";
  return "";
}

}  // namespace psim
