// Our scenarios as SUMO input (issue 6): plain XML that netconvert turns into a .net.xml
// (nodes, edges with their lengths, lane connections, signal programs with our link
// indices) and the demand as SUMO routes (one vType per class, one vehicle per trip), with
// a netconvert and a sumo configuration, so that SUMO runs the identical scenario.
#pragma once
#include <string>

#include "io/output_dir.hpp"
#include "io/scenario_file.hpp"
#include "model/vehicle_class.hpp"

namespace psim {

struct SumoExportOptions {
  double share = -1.0;         // %, < 0: the scenario's
  std::string equipped_class;  // "": the scenario's
};

// Writes DIR/{NAME.nod.xml, NAME.edg.xml, NAME.con.xml, NAME.tll.xml, NAME.rou.xml,
// NAME.netccfg, run.sumocfg}. The classes in use must have models SUMO has (krauss, idm);
// otherwise InputError names the class and its model.
void export_sumo(const ScenarioSpec& spec, const ClassTable& classes, const SumoExportOptions& opt, OutputDir& out);

}  // namespace psim
