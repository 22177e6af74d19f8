// What one run of a scenario yields (docs/outputs.md, "platoonsim run"): the records that the
// run pipeline's observers collect (run/observers.hpp) and the writers of io/results write.
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/time.hpp"
#include "sim/data.hpp"
#include "sim/platoons.hpp"

namespace psim {

// One arrived vehicle, with SUMO's tripinfo definitions.
// A collision as written to collisions.csv (docs/outputs.md): vehicles by their input ids.
struct CollisionRecord {
  double t;                        // s
  std::string vehicle, leader;     // leader "": an obstacle, a stop line or the lane end
  std::string lane, leader_lane;
  double gap, speed, leader_speed;  // m (negative), m/s
  std::string cause;                // insertion, lane_change, junction, following
};

// A teleport as written to teleports.csv (docs/outputs.md).
struct TeleportRecord {
  double t;                      // s
  std::string vehicle, leader;   // leader "": a stop line, an obstacle, the lane end or nothing
  std::string lane;
  double pos, gap, waited;       // m, m (inf: nothing ahead), s
};

struct TripRecord {
  std::int32_t trip;
  std::string name;  // the vehicle's id in the input (SUMO files); "" for generated trips
  std::string cls, origin, destination, route;
  double depart_planned, depart, arrival;  // s
  double travel_time;                      // s, arrival - depart
  double route_length;                     // m driven
  double time_loss, waiting;               // s
  int stops;
  std::string depart_lane, arrival_lane;   // lane ids
  double depart_pos, depart_speed, arrival_pos, arrival_speed;  // m, m/s
  bool equipped = false;      // of an equipped class (ACC, CACC: docs/classes.md)
  double speed_factor = 1.0;  // its desired speed / the speed limit (SUMO's speedFactor)
  double stop_time = 0.0;     // s stood at scheduled stops (SUMO's stopTime)
};

// A vehicle on the time-space path at one instant.
struct TrajectoryPoint {
  double t;
  std::int32_t trip;
  std::string cls;
  double pos;  // m along the path
  double v;    // m/s
};

// The state of the path's movement at one stop line on the path at one instant.
struct SignalSample {
  double t;
  std::string node;
  double pos;  // m along the path: the stop line
  char state;
};

struct RunResult {
  std::string scenario;
  // "complete", or why the run stopped before its end ("gridlock", "invariant"), with the
  // engine's message and the time it stopped; the records are then those up to that step.
  std::string status = "complete";
  std::string stop_message;
  std::string equipped_class;  // the equipped class or mix, as given
  double share = 0.0;          // % equipped
  std::vector<TripRecord> trips;  // arrived trips, by trip id
  std::size_t demand = 0;         // trips in the demand
  std::size_t inserted = 0, arrived = 0, in_network = 0, waiting = 0, not_yet_due = 0;
  std::size_t removed = 0;  // taken out by a command (Python, TraCI); in summary.json only when > 0
  std::int64_t delayed_insertions = 0, lane_changes = 0, wall_overshoots = 0, collisions = 0, teleports = 0,
               vehicle_updates = 0, steps = 0;
  double sim_time = 0.0, wall_s = 0.0;
  // With RunOptions::phase_times: the step loop's wall time per phase of the step (name, s),
  // in the step's order; empty otherwise.
  std::vector<std::pair<std::string, double>> phase_s;
  // Vehicles inserted per class (name, count), in the class table's order.
  std::vector<std::pair<std::string, std::int64_t>> class_counts;
  std::vector<std::string> detector_ids;
  std::vector<Crossing> crossings;
  std::vector<CollisionRecord> collision_records;  // every counted collision (collisions.csv)
  std::vector<TeleportRecord> teleport_records;    // every teleport (teleports.csv)
  std::vector<std::pair<std::string, std::int64_t>> link_counts;  // vehicles that entered each link
  std::vector<TrajectoryPoint> trajectories;
  std::vector<SignalSample> signals;
  std::size_t peak_vehicles = 0;  // most vehicles in the network at once
  bool platoons = false;          // platoon management was on
  std::vector<PlatoonEvent> platoon_events;
  std::vector<PlatoonCrossing> platoon_crossings;
  std::vector<std::string> node_ids;  // for platoon_crossings
  // Platoon sizes over time: every 1 s, how many platoons of each size (index = size).
  std::vector<std::pair<double, std::vector<std::int32_t>>> platoon_sizes;
};

}  // namespace psim
