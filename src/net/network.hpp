// The road network as index tables (docs/engine.md): nodes, links made of lanes,
// lane-to-lane connections through junctions, signal programs (fixed time or actuated), standing
// obstacles and point detectors. Positions are lane-local: 0 at the lane start, `length`
// at its end (where the stop line of a controlled connection is).
//
// The layout holds what SUMO networks hold, so that a reader of .net.xml can fill it in:
// a link is an edge (junction-internal edges have `internal` set), a connection is SUMO's
// <connection from fromLane to toLane via dir tl linkIndex>, and a signal program is a list
// of phases with one state character per link index ('G', 'g', 'y', 'r', 'O').
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/ids.hpp"

namespace psim {

struct SignalPhase {
  double duration;    // s
  std::string state;  // one character per link index, as in SUMO's tlLogic
  double min_dur = -1.0, max_dur = -1.0;  // s, of an actuated program (< 0: the duration)

  double min() const { return min_dur >= 0.0 ? min_dur : duration; }
  double max() const { return max_dur >= 0.0 ? max_dur : duration; }
  bool actuated() const { return min() < max(); }
  // SUMO's green phase: some green, no yellow.
  bool green() const {
    return state.find_first_of("gG") != std::string::npos && state.find_first_of("yY") == std::string::npos;
  }
};

// Gap control, SUMO's "actuated" tlLogic (docs/sumo.md, "Actuated signals"): a green phase
// lasts its minimum, then as long as a vehicle passes one of its detectors within max_gap
// seconds of the last, up to its maximum; other phases last their minimum.
struct Actuation {
  double max_gap = 3.0;       // s
  double detector_gap = 2.0;  // s of travel at the speed limit from the detector to the stop line
  double passing_time = 1.9;  // s a queued vehicle needs to pass (bounds the detector distance)
};

struct SignalProgram {
  std::string id;
  double offset = 0.0;  // s, phase 0 begins at t = offset (mod the cycle), as SUMO's offset
  std::vector<SignalPhase> phases;
  std::optional<Actuation> actuated = std::nullopt;  // none: fixed time

  double cycle() const;
  // The phase in force at time t (s) of the fixed-time schedule from the offset, and the
  // seconds since it began.
  std::size_t phase_index_at(double t, double* elapsed = nullptr) const;
  const SignalPhase& phase_at(double t) const { return phases[phase_index_at(t)]; }
  // State character of link_index at time t (s).
  char state_at(double t, int link_index) const { return phase_at(t).state[static_cast<std::size_t>(link_index)]; }
};

// A signal state stops vehicles unless it is a green ('G', 'g') or off ('O', 'o').
inline bool is_stop_state(char s) { return !(s == 'G' || s == 'g' || s == 'O' || s == 'o'); }

struct StopLine {
  SignalId signal;
  int link_index = 0;
};

// How a junction decides right of way (docs/scenarios.md, "Junctions"; SUMO's junction types).
enum class NodeKind { kPriority, kTrafficLight, kRightBeforeLeft, kAllwayStop, kUnregulated };

// Which vehicle classes may use a lane: one bit per SUMO vClass (io/sumo/vclass.hpp).
using VClassMask = std::uint64_t;
inline constexpr VClassMask kAllVClasses = ~VClassMask{0};

struct Point {
  double x = 0.0, y = 0.0;  // m
};

struct Node {
  std::string id;
  double x = 0.0, y = 0.0;  // m
  NodeKind kind = NodeKind::kPriority;
  SignalId signal;           // the program of a traffic-light node
  std::vector<LinkId> incoming, outgoing;
};

struct Lane {
  std::string id;
  LinkId link;
  int index = 0;             // 0 = rightmost
  double length = 0.0;       // m
  double speed_limit = 0.0;  // m/s
  std::vector<ConnectionId> out;  // connections leaving this lane's end (the first: default successor)
  std::vector<ConnectionId> in;   // connections whose next lane is this one
  VClassMask allow = kAllVClasses;  // classes allowed (SUMO's allow/disallow)
  std::vector<Point> shape;         // centre line (SUMO's shape), empty if not known (FCD output)
};

struct Link {
  std::string id;
  NodeId from, to;        // invalid for links built without nodes (single-lane experiments)
  bool internal = false;  // a lane inside a junction (SUMO's function="internal")
  std::vector<LaneId> lanes;
  int priority = 0;       // the road's rank at priority junctions (SUMO's edge priority)
};

// A movement from the end of `from` to the start of `to`, through the junction lane `via`
// if there is one. Vehicles on `from` that take it stop at its stop line when it holds.
struct Connection {
  LaneId from, to;
  LaneId via;      // invalid: `to` follows `from` directly
  char dir = 's';  // SUMO's dir: s(traight), l(eft), r(ight), t(urn), L, R (partial)
  std::optional<StopLine> stop;
  // Right of way (SUMO's junction logic): the static state ('M' major, 'm' minor, '=' right
  // before left, 's' stop sign, 'w' all-way stop, 'O'/'o' uncontrolled) and the connections this
  // one yields to when it is minor (the 'm', '=', 's', 'w' states, or a signal showing 'g' or
  // 'o'). foe_always[k] (when given; else 1) tells whether it yields to foes[k] also when that one
  // is minor itself (0: only while foes[k] has priority, as a green 'G' at a signal).
  char state = 'M';
  std::vector<ConnectionId> foes = {};
  std::vector<std::uint8_t> foe_always = {};
  // m along the junction lane where a minor vehicle waits for its foes (SUMO's internal
  // junction, where left turners wait inside the junction); < 0: it waits at the stop line.
  double wait = -1.0;
  // m before its line (and before its wait point) from which a vehicle sees its foes (SUMO's
  // foe visibility distance: the connection's `visibility`, 4.5 m by default); farther away a
  // vehicle on a minor movement keeps to a speed from which it can stop there
  // (SimConfig::minor_visibility).
  double visibility = 4.5;
  LaneId next() const { return via.valid() ? via : to; }
};

// A standing obstacle: its front at `pos` on `lane`, its tail at pos - length
// (the paper's "blocking vehicle", a red light downstream; docs/reproduce.md).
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
  SignalId signal = SignalId();  // valid: an actuated signal's own detector (its crossings are not written)
  LaneId serves = LaneId();      // of a signal's detector: the lane before the stop line it watches
};

// A junction lane that holds two of SUMO's internal lanes, the second after an internal
// junction (where a minor movement waits): the second's id, and where it begins on the lane.
// Outputs name positions beyond `from` as SUMO does, on the second lane (docs/outputs.md).
struct SecondStage {
  LaneId lane;
  double from = 0.0;  // m along the lane
  std::string id;
};

struct Network {
  std::vector<Node> nodes;
  std::vector<Link> links;
  std::vector<Lane> lanes;
  std::vector<Connection> connections;
  std::vector<SignalProgram> signals;
  std::vector<Obstacle> obstacles;
  std::vector<Detector> detectors;
  std::vector<SecondStage> second_stages;  // (SUMO networks)

  NodeId add_node(std::string id, double x, double y);
  LinkId add_link(std::string id, NodeId from = NodeId(), NodeId to = NodeId(), bool internal = false);
  LaneId add_lane(LinkId link, double length, double speed_limit);
  // Connects `from` to `to` (through `via` when given; the junction lane then gets its own
  // plain connection to `to`). Returns the connection from `from`.
  ConnectionId connect(LaneId from, LaneId to, char dir = 's', std::optional<StopLine> stop = std::nullopt,
                       LaneId via = LaneId());
  SignalId add_signal(SignalProgram program);
  DetectorId add_detector(std::string id, LaneId lane, double pos);
  void add_obstacle(LaneId lane, double pos, double length);

  const Lane& lane(LaneId id) const { return lanes[id.index()]; }
  Lane& lane(LaneId id) { return lanes[id.index()]; }
  const Link& link(LinkId id) const { return links[id.index()]; }
  const Connection& connection(ConnectionId id) const { return connections[id.index()]; }
  // The link's length (its lanes' longest), m.
  double link_length(LinkId id) const;
};

// Checks every reference and value; throws InputError with all problems found.
void validate(const Network& net);

}  // namespace psim
