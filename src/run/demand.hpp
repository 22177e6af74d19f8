// The vehicles of one run by trip index (docs/engine.md, "One run pipeline"): the scenario's
// demand, then the vehicles added while the run goes (from Python or TraCI), each with its id
// and whether it is equipped. Trip records, collision records and the FCD output name vehicles
// through it.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "run/scenario.hpp"

namespace psim {

class RunDemand {
 public:
  RunDemand(const Scenario& s, std::vector<char> equipped) : s_(&s), equipped_(std::move(equipped)) {}

  std::size_t size() const { return s_->vehicles.size() + added_.size(); }
  const ScenarioVehicle& operator[](std::int32_t trip) const {
    const auto k = static_cast<std::size_t>(trip);
    return k < s_->vehicles.size() ? s_->vehicles[k] : added_[k - s_->vehicles.size()];
  }
  // Its id in the input, or its trip index when it has none (generated trips).
  std::string name(std::int32_t trip) const {
    const std::string& id = (*this)[trip].id;
    return id.empty() ? std::to_string(trip) : id;
  }
  bool equipped(std::int32_t trip) const { return equipped_[static_cast<std::size_t>(trip)] != 0; }
  // A vehicle added while the run goes; returns its trip index (set in v.departure.trip).
  std::int32_t add(ScenarioVehicle v, bool equipped) {
    const auto trip = static_cast<std::int32_t>(size());
    v.departure.trip = trip;
    added_.push_back(std::move(v));
    equipped_.push_back(equipped ? 1 : 0);
    return trip;
  }

 private:
  const Scenario* s_;
  std::vector<ScenarioVehicle> added_;
  std::vector<char> equipped_;  // per trip
};

}  // namespace psim
