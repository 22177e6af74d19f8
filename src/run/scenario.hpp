// One run described whatever its input (docs/engine.md, "One run pipeline"): the network, the
// vehicle classes, the engine's configuration, the routes and every vehicle of the demand with
// its departure and its class draws, and what to record. A scenario file (run/from_toml.hpp)
// and a SUMO configuration (run/from_sumo.hpp) both become a Scenario; the pipeline
// (run/pipeline.hpp) runs any Scenario the same way.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/diag.hpp"
#include "core/time.hpp"
#include "io/scenario_file.hpp"
#include "model/vehicle_class.hpp"
#include "net/network.hpp"
#include "net/route.hpp"
#include "run/classes.hpp"
#include "sim/config.hpp"
#include "sim/data.hpp"

namespace psim {

// One vehicle of the demand, before the run decides its class (run/classes.hpp).
struct ScenarioVehicle {
  std::string id;        // its id in the input (SUMO); "" for generated trips (named by index)
  Departure departure;   // departure.trip is its index; departure.cls is decided at run time
  std::string origin, destination;  // link ids where it starts and ends (report groups)
  std::int32_t mix = 0;  // its class mix: an index into Scenario::mixes
  double u = 0.0;        // uniform in [0, 1): equipped when u < the mix's share
  double w = 0.0;        // uniform in [0, 1): which class of its group
};

// A vehicle placed at t = 0 (initial conditions: the queue of a discharge experiment).
struct InitialVehicle {
  ClassId cls;
  LaneId lane;
  double x = 0.0, v = 0.0;  // m, m/s
  RouteId route;
};

// The time-space record along a path of consecutive links: where each lane lies along it,
// and the stop lines on it whose signal state is sampled.
struct TimeSpacePath {
  struct StopLine {
    std::string node;
    double pos;  // m along the path
    ConnectionId conn;
  };
  std::vector<double> lane_offset;  // per lane, m along the path (NaN: not on it)
  std::vector<StopLine> stop_lines;
  Step begin = 0, end = -1, every = 1;
};

struct Scenario {
  std::string name;  // also the key of its random streams (with the seed)
  std::string file;
  std::uint64_t seed = 0;
  Network net;
  // A link id of the input to the first and last network links it became (a scenario
  // file's link with a turn pocket is two).
  struct LinkSpan {
    LinkId first, last;
  };
  std::unordered_map<std::string, LinkSpan> links;
  ClassTable classes;
  std::string preset;  // of the classes ("" for none)
  SimConfig config;
  std::vector<Route> routes;
  std::vector<RoutePlan> plans;  // per route (net/route.hpp)
  std::vector<ScenarioVehicle> vehicles;  // by trip index
  std::vector<InitialVehicle> initial;
  std::vector<ClassMix> mixes;  // mixes[0]: the scenario's own; demand rows may add theirs
  std::string equipped_text;    // the scenario's equipped class(es) as written
  // Steps to run: until every vehicle has arrived or `end` steps, or exactly `end` steps.
  Step end = std::numeric_limits<Step>::max();
  bool stop_when_done = true;
  std::vector<ReportSpec> reports;
  TimeSpacePath path;  // empty lane_offset: no record
  WarningLog warnings;

  const LinkSpan* find_link(const std::string& id) const {
    auto it = links.find(id);
    return it == links.end() ? nullptr : &it->second;
  }
};

}  // namespace psim
