// What the engine reads and never writes during a step (MuJoCo's model, docs/engine.md): the
// network, the vehicle classes, the configuration, the routes with their lane plans, and the
// tables derived from them once (per class: the kinematics of its model; per lane: its
// obstacles, detectors and whether it merges). Routes may be added between steps.
#pragma once
#include <cstdint>
#include <vector>

#include "core/ids.hpp"
#include "core/time.hpp"
#include "model/vehicle_class.hpp"
#include "net/network.hpp"
#include "net/route.hpp"
#include "sim/config.hpp"
#include "sim/flags.hpp"

namespace psim {

// Per vehicle class: what the engine needs of its model outside the kernel.
struct alignas(64) ClassProfile {  // one cache line: indexed by a shift
  double v_max = 0.0;   // m/s, desired speed (time loss)
  double a_max = 0.0;   // m/s^2
  double b = 0.0;       // m/s^2, comfortable deceleration (stop decisions)
  double b_max = 0.0;   // m/s^2, emergency deceleration (kinematic safety)
  double g_min = 0.0;   // m, minimal gap (stop lines, walls)
  double tau = 0.0;     // s
  Update update = Update::kBallistic;  // kSpeed: a native speed update (Krauss)
  double lc_help = 1.0;                // VehicleClass::lc_help
};

struct SimModel {
  const Network& net;
  const ClassTable& classes;
  SimConfig cfg;

  std::vector<ClassProfile> profile;  // per class
  double max_a_max = 0.0;             // m/s^2, the largest a_max of any class
  double sight = 0.0;                 // m, how far leaders are searched: the look-ahead, at least
                                      // the longest stopping distance of any class

  // Per lane.
  std::vector<double> lane_length;  // m, the lanes' lengths side by side (the lane ends phase
                                    // reads every lane's in every step; merges and the leaders too)
  std::vector<double> lane_speed_limit;  // m/s, and their speed limits (the integrate phase reads
                                         // them by vehicle)
  std::vector<std::uint8_t> junction_lane;  // 1: a lane inside a junction (its link is internal);
                                            // read by lane in every phase, where the network's
                                            // lane and link records would be two cache misses
  std::vector<double> lane_wait;            // m along a junction lane where its movement waits for foes
                                            // (Connection::wait of the connection into it; < 0: none)
  std::vector<LaneId> changing_lanes;  // the lanes of links (not junction lanes) with two or more
                                       // lanes, ascending: where lane changes are considered
  std::vector<std::vector<std::size_t>> obstacles;  // obstacle indices, pos descending
  std::vector<std::vector<DetectorId>> detectors;
  std::vector<LaneId> detector_lanes;  // the lanes with a detector, ascending
  std::vector<std::uint8_t> merging;     // 1: a junction lane into a lane with other feeders
  // Of a merging junction lane l: the other junction lanes into the same lane,
  // at [feeders_first[l], feeders_first[l + 1]) of `feeders` in the order of that lane's
  // incoming connections, with their lengths and wait points (Road::merge_leader reads these
  // rather than the network's connection and lane records: a few cache lines, not a dozen).
  struct MergeFeeder {
    LaneId lane;
    double length = 0.0;
    double wait = -1.0;  // m along it where its movement waits for foes (< 0: at the stop line)
  };
  std::vector<std::uint32_t> feeders_first;
  std::vector<MergeFeeder> feeders;
  // Of a junction lane l (SimConfig::shared_junction_start): the other junction lanes that leave
  // the same lane, at [siblings_first[l], siblings_first[l + 1]) of `siblings`, each with how far
  // along it the two share the junction (net/geometry.hpp, shared_start): a vehicle there whose
  // tail is within that is still in the way of one on l (Road::leader_beyond).
  struct Sibling {
    LaneId lane;
    double shared = 0.0;  // m along `lane`
  };
  std::vector<std::uint32_t> siblings_first;
  std::vector<Sibling> siblings;
  std::vector<double> to_merging;        // m from the lane's end to the nearest merging junction lane
                                         // on any way (inf: none within `sight`)
  std::vector<std::uint8_t> stop_signs;  // 1: a connection at its end is a stop sign or all-way stop
  std::vector<LaneId> stop_sign_lanes;   // the lanes with stop_signs set, ascending
  bool has_foes = false;                 // some connection yields to others (right of way)

  // Per signal, per phase: the detectors that extend it (actuated programs; net/actuation.hpp).
  std::vector<std::vector<std::vector<DetectorId>>> phase_detectors;

  RouteTable routes;  // with their plans (a scenario's shared, then those added)

  // Step counts derived from the configuration.
  Step lc_every = 1;                // steps between two lane-change considerations of one vehicle
  Step lc_discretionary_every = 1;  // considerations between two discretionary ones
  Step info_steps = 0;              // age of leader information, steps

  // Validates the network and the configuration (InputError) and derives the tables.
  SimModel(const Network& net, const ClassTable& classes, SimConfig cfg);

  const Lane& lane(LaneId l) const { return net.lane(l); }
  const ClassProfile& of(ClassId c) const { return profile[c.index()]; }
};

}  // namespace psim
