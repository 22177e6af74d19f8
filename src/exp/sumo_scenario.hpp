// A SUMO scenario run as it is (issue 6): the configuration's network, additional files
// (tlLogic programs, induction loops; vTypes and vehicles) and route files, read into the
// engine's tables; vTypes become vehicle classes (Krauss and IDM), every vehicle one trip.
#pragma once
#include <ostream>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/diag.hpp"
#include "exp/network_scenario.hpp"
#include "io/sumo/config_reader.hpp"
#include "io/sumo/demand_reader.hpp"
#include "io/sumo/net_reader.hpp"
#include "model/vehicle_class.hpp"

namespace psim {

// A stopping place of an additional file (busStop, ...): where the vehicles that stop there stand.
struct SumoStoppingPlace {
  std::string lane;
  double end_pos = 0.0;  // m: vehicles stop with their front here
};

struct SumoScenario {
  SumoConfig config;
  SumoNetwork net;
  std::unordered_map<std::string, SumoStoppingPlace> stopping_places;
  SumoDemand demand;
  ClassTable classes;         // one class per vType, in the order of demand.types
  WarningLog warnings;        // what the files hold that is not simulated
};

// Reads a .sumocfg and every file it names. Throws InputError (file:line) for bad input.
SumoScenario load_sumo_scenario(const std::string& sumocfg);

struct SumoRunOptions {
  double end = -1.0;  // s; < 0: the configuration's end, or until every vehicle has arrived
  std::ostream* fcd = nullptr;  // SUMO's FCD output goes here when set
  double fcd_every = 1.0;       // s between two FCD records
};

NetworkRunResult run_sumo_scenario(const SumoScenario& s, const SumoRunOptions& opt);

}  // namespace psim
