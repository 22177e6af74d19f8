// One network scenario run (issue 4): the network built from the scenario file, the demand
// turned into trips (Poisson departures per demand row, routed by shortest path, equipment
// drawn per trip so that shares are nested), the engine run until every trip is done or
// the scenario's end, and what came out: trip records, detector crossings, link counts and
// the time-space record.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "io/scenario_file.hpp"
#include "model/vehicle_class.hpp"
#include "net/build.hpp"
#include "sim/engine.hpp"

namespace psim {

// One trip of the demand: the same list for every share (only `equipped` is compared to it).
struct Trip {
  std::int32_t id;
  Step depart;
  RouteId route;
  double u;         // uniform in [0, 1): equipped when u < share / 100
  double share;     // % equipped for its demand row
  std::string origin, destination;  // described link ids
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
  bool equipped;
  double speed_factor = 1.0;  // its desired speed / the speed limit (SUMO's speedFactor)
  double stop_time = 0.0;     // s stood at scheduled stops (SUMO's stopTime)
};

struct TrajectoryPoint {
  double t;
  std::int32_t trip;
  std::string cls;
  double pos;  // m along the trajectory path
  double v;    // m/s
};

struct SignalSample {
  double t;
  std::string node;
  double pos;  // m along the path: the stop line
  char state;  // of the path's movement
};

struct NetworkRunResult {
  std::string scenario;
  std::string equipped_class;
  double share = 0.0;
  std::vector<TripRecord> trips;  // arrived trips, by trip id
  std::size_t demand = 0;         // trips in the demand
  std::size_t inserted = 0, arrived = 0, in_network = 0, waiting = 0, not_yet_due = 0;
  std::int64_t delayed_insertions = 0, lane_changes = 0, wall_overshoots = 0, collisions = 0, teleports = 0, vehicle_updates = 0, steps = 0;
  double sim_time = 0.0, wall_s = 0.0;
  std::vector<std::string> detector_ids;
  std::vector<Crossing> crossings;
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

struct NetworkRunOptions {
  double share = -1.0;         // %, < 0: the scenario's
  std::string equipped_class;  // "": the scenario's
  bool record_trajectories = true;
  int platoons = -1;           // 1: platoon management on, 0: off, -1: the scenario's
};

// Builds, checks and runs; throws InputError for a bad scenario (file:line), Gridlock or
// InvariantViolation when the run breaks.
NetworkRunResult run_network(const ScenarioSpec& spec, const ClassTable& classes, const NetworkRunOptions& opt);

// The demand's trips on `net` with routes added to `world` (exposed for tests).
std::vector<Trip> make_trips(const ScenarioSpec& spec, const BuiltNetwork& built, Engine& world);

}  // namespace psim
