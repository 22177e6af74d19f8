// Our scenarios as SUMO input (docs/sumo.md, "Export"): plain XML that netconvert turns into
// a .net.xml (nodes, edges with their lengths, lane connections, signal programs with our
// link indices) and the demand as SUMO routes (one vType per class in use, one vehicle per
// trip), with a netconvert and a sumo configuration, so that SUMO runs the identical scenario.
#pragma once
#include <string>
#include <vector>

#include "io/output_dir.hpp"
#include "model/vehicle_class.hpp"
#include "net/network.hpp"

namespace psim {

struct SumoExportVehicle {
  std::string id;
  ClassId cls;
  double depart = 0.0;         // s
  std::vector<LinkId> route;   // non-internal links
};

struct SumoExport {
  std::string name;            // file stem
  const Network& net;
  const ClassTable& classes;
  std::vector<SumoExportVehicle> vehicles;  // in departure order
  double end = 0.0, dt = 1.0;  // s: the run's end and step length
};

// Writes DIR/{NAME.nod.xml, NAME.edg.xml, NAME.con.xml, NAME.tll.xml, NAME.rou.xml,
// NAME.netccfg, run.sumocfg}. Each class in use becomes the nearest SUMO vType (Krauss, IDM for
// IDM and IIDM, CACC for the CACC law); returns what differs from our model, one line a class.
std::vector<std::string> export_sumo(const SumoExport& e, OutputDir& out);

}  // namespace psim
