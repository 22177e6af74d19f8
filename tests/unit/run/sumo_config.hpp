// A SUMO configuration for a test: a scratch folder's run.sumocfg that names a network and a
// route file of tests/data/sumo where they are, at a step length.
#pragma once
#include <filesystem>
#include <fstream>
#include <string>

#include "../../cli/cli_util.hpp"

namespace psim::test {

inline const std::filesystem::path kSumoData = std::filesystem::path(PSIM_SOURCE_DIR) / "tests/data/sumo";

inline std::filesystem::path sumo_config(const std::string& name, const std::string& net, const std::string& routes,
                                         double step) {
  const std::filesystem::path dir = scratch(name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "run.sumocfg") << "<configuration><input><net-file value=\"" << (kSumoData / net).string()
                                     << "\"/><route-files value=\"" << (kSumoData / routes).string()
                                     << "\"/></input><time><step-length value=\"" << step
                                     << "\"/></time></configuration>\n";
  return dir / "run.sumocfg";
}

// A scratch folder's run.sumocfg that names a network of tests/data/sumo and the folder's own
// demand.rou.xml, written with `demand` (a whole route file), from 0 to `end` s at a step length.
inline std::filesystem::path sumo_scene(const std::string& name, const std::string& net, const std::string& demand,
                                        double step, double end) {
  const std::filesystem::path dir = scratch(name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "demand.rou.xml") << demand;
  std::ofstream(dir / "run.sumocfg") << "<configuration><input><net-file value=\"" << (kSumoData / net).string()
                                     << "\"/><route-files value=\"demand.rou.xml\"/></input><time><begin value=\"0\"/>"
                                     << "<end value=\"" << end << "\"/><step-length value=\"" << step
                                     << "\"/></time></configuration>\n";
  return dir / "run.sumocfg";
}

}  // namespace psim::test
