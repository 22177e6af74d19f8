// Network scenario files (TOML, docs/scenarios.md): the network (nodes, links, connections,
// signals), the demand (OD flows or fixed routes over time), the equipment share, lane
// changing, detectors, report groups and the time-space record. This file reads and checks
// the structure and every value it can check alone; net/build.cpp checks the network and
// exp/network_scenario.cpp the rest, all with file:line.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "net/build.hpp"
#include "sim/config.hpp"

namespace psim {

struct DemandSpec {
  std::string from, to;            // origin and destination links (routed by shortest path)
  std::vector<std::string> route;  // or a fixed route
  double flow = 0.0;               // veh/h, Poisson arrivals
  double begin = 0.0, end = 3600.0;  // s
  double share = -1.0;             // % equipped for this row; < 0: the scenario's share
  // or the row's own class distribution: (class, weight) as given, e.g. ordinary 50, acc 25
  std::vector<std::pair<std::string, double>> classes;
  int line = 0;
};

struct DetectorSpec {
  std::string id, link;
  int lane = 0;
  double pos = 0.0;  // m from the link start
  int line = 0;
};

struct ReportSpec {
  std::string name, from, to;  // trips from link `from` to link `to`
  int line = 0;
};

struct TrajectorySpec {
  std::vector<std::string> path;  // consecutive links; empty: no record
  double begin = 0.0, end = 0.0, every = 1.0;  // s
  int line = 0;
};

struct ScenarioSpec {
  std::string file;
  std::string name;
  double dt = kDefaultDt;  // s
  double end = 7200.0;   // s, the run stops here at the latest (earlier once every trip is done)
  std::uint64_t seed = 1;
  std::string preset = "paper-table";
  // Equipment (run/classes.hpp): every vehicle draws u in [0, 1) from its own stream and is
  // equipped when 100 u < share: the same vehicles at the same times for every share, and
  // equipment nested. The equipped class may be a mix, "acc=1,cacc=1".
  std::string base_class = "ordinary", equipped_class = "acc";
  double share = 0.0;  // %
  SimConfig sim;       // dt, seed, lane changing, gridlock time (filled from the file)
  NetworkSpec network;
  std::vector<DemandSpec> demand;
  std::vector<DetectorSpec> detectors;
  std::vector<ReportSpec> reports;
  TrajectorySpec trajectories;
};

ScenarioSpec parse_scenario_toml(const std::string& text, const std::string& file);
ScenarioSpec read_scenario_file(const std::string& path);

}  // namespace psim
