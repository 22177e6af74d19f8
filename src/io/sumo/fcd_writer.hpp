// SUMO's floating car data (FCD) output (docs/outputs.md): every vehicle's position on the map, speed,
// lane and lane position at every recorded step, in the element and attribute names of
// sumo --fcd-output (<fcd-export><timestep time><vehicle id x y angle type speed pos lane/>),
// so that the scripts that read SUMO's FCD read it unchanged.
#pragma once
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "sim/engine.hpp"

namespace psim {

class FcdWriter {
 public:
  // A vehicle's id from its trip index (>= 0) and its slot.
  using NameOf = std::function<std::string(std::int32_t trip, std::size_t slot)>;
  // Records every `every` s (a multiple of the step).
  FcdWriter(std::ostream& os, NameOf name, double every);
  void record(const Engine& world);
  void finish();

 private:
  std::ostream& os_;
  NameOf name_;
  double every_;
  bool finished_ = false;
};

// x, y (m) and SUMO's angle (degrees clockwise from north) at lane-local position `pos`.
struct MapPose {
  double x = 0.0, y = 0.0, angle = 0.0;
};
MapPose pose_on(const Lane& lane, double pos);

}  // namespace psim
