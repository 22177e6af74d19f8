// A SUMO configuration file (.sumocfg): the input files, relative to the file's folder, and
// the time window and step length. Output options are not followed: outputs go to the
// directory given to `platoonsim run`, never beside the input, which may be read-only.
#pragma once
#include <string>
#include <vector>

#include "core/diag.hpp"

namespace psim {

struct SumoConfig {
  std::string file;
  std::string net;                       // net-file
  std::vector<std::string> routes;       // route-files
  std::vector<std::string> additionals;  // additional-files
  double begin = 0.0, end = -1.0;        // s; end < 0: until every vehicle has arrived
  double step_length = 1.0;              // s
  std::uint64_t seed = 23423;            // SUMO's default seed
  double time_to_teleport = 300.0;       // s
  double yellow_min_decel = 3.0;         // m/s^2, tls.yellow.min-decel
};

// Throws InputError (file:line) for malformed XML, a missing net-file, bad numbers, and
// input files that do not exist.
SumoConfig read_sumo_config(const std::string& path, WarningLog& warnings);

}  // namespace psim
