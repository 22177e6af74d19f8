// The road network as index tables (CONVENTIONS "net"): links made of lanes, lane
// successors, stop lines controlled by fixed-time signal programs, standing obstacles
// and point detectors. Positions are lane-local: 0 at the lane start, `length` at its end
// (where the stop line, if any, is).
//
// The layout follows what SUMO networks hold, so that a later reader can fill it in:
// a link is an edge, a stop line names (signal, link index) and a signal program is a
// list of phases with one state character per link index ('G', 'g', 'y', 'r', 'O').
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/ids.hpp"

namespace psim {

struct SignalPhase {
  double duration;    // s
  std::string state;  // one character per link index, as in SUMO's tlLogic
};

struct SignalProgram {
  std::string id;
  double offset = 0.0;  // s, the program's time at t = 0 is -offset (SUMO's offset)
  std::vector<SignalPhase> phases;

  double cycle() const;
  // State character of link_index at time t (s).
  char state_at(double t, int link_index) const;
};

// A signal state stops vehicles unless it is a green ('G', 'g') or off ('O', 'o').
inline bool is_stop_state(char s) { return !(s == 'G' || s == 'g' || s == 'O' || s == 'o'); }

struct StopLine {
  SignalId signal;
  int link_index = 0;
};

struct Lane {
  std::string id;
  LinkId link;
  int index = 0;              // 0 = rightmost
  double length = 0.0;        // m
  double speed_limit = 0.0;   // m/s
  LaneId next;                // successor lane; invalid: vehicles leave the network at the end
  std::optional<StopLine> stop;  // stop line at the lane end
};

struct Link {
  std::string id;
  std::vector<LaneId> lanes;
};

// A standing obstacle: its front at `pos` on `lane`, its tail at pos - length
// (the paper's "blocking vehicle", a red light downstream; SPEC section 3).
struct Obstacle {
  LaneId lane;
  double pos = 0.0;     // m
  double length = 0.0;  // m
};

// A point detector: records every vehicle front that crosses `pos` on `lane`.
struct Detector {
  std::string id;
  LaneId lane;
  double pos = 0.0;  // m, in [0, length)
};

struct Network {
  std::vector<Link> links;
  std::vector<Lane> lanes;
  std::vector<SignalProgram> signals;
  std::vector<Obstacle> obstacles;
  std::vector<Detector> detectors;

  LinkId add_link(std::string id);
  LaneId add_lane(LinkId link, double length, double speed_limit);
  SignalId add_signal(SignalProgram program);
  DetectorId add_detector(std::string id, LaneId lane, double pos);
  void add_obstacle(LaneId lane, double pos, double length);

  const Lane& lane(LaneId id) const { return lanes[id.index()]; }
  Lane& lane(LaneId id) { return lanes[id.index()]; }
};

// Checks every reference and value; throws InputError with all problems found.
void validate(const Network& net);

}  // namespace psim
