// Actuated signals' detectors (SUMO's "actuated" tlLogic with its defaults; docs/sumo.md,
// "Actuated signals"): where each one lies, and which of them extend which phase.
#pragma once
#include <vector>

#include "net/network.hpp"

namespace psim {

// One detector for every lane that a link of an actuated phase of an actuated program leaves
// from, min(detector_gap x speed limit, (minDur / passing_time + 0.5) x 7.5 m) before its stop
// line (minDur: the least of the actuated phases that give that lane green), back on the lane
// before it while the lane is shorter and has one uncontrolled way in.
void place_signal_detectors(Network& net);

// Per signal, per phase: the detectors that extend it, those of lanes whose links all have
// green in it ('G'; a minor 'g' when the lane's edge has one lane, or when the link never
// has 'G' or turns around and another link of its lane has 'G'). Empty for phases that are
// not actuated and for fixed-time signals.
std::vector<std::vector<std::vector<DetectorId>>> phase_detectors(const Network& net);

}  // namespace psim
