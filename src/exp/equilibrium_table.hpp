// The equilibrium table (eqs. 6, 14-16): headway and flow per class, and f(lambda) for
// free road and red light for every equipped class.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "model/vehicle_class.hpp"

namespace psim {

struct ClassEquilibrium {
  std::string name;
  double tau, g_min, length, v_max;  // s, m, m, m/s
  double headway_eq6;                // s, tau + (g_min + l) / v_max
  double headway_kernel;             // s, (g_e + l) / v_max with g_e from the kernel
  double flow_veh_h;                 // 3600 / headway_eq6
};

struct CurvePoint {
  std::string equipped;
  double lambda;      // share of equipped vehicles, 0..1
  double headway;     // s, eq. 14
  double free_veh_min;  // eq. 15
  double red_veh_min;   // eq. 16
};

struct EquilibriumTable {
  std::vector<ClassEquilibrium> classes;
  std::vector<CurvePoint> curves;
  double distance;
  int lanes;
};

// Curves for every class other than "ordinary" (as the equipped class), lambda in steps.
EquilibriumTable equilibrium_table(const ClassTable& classes, double distance, int lanes, double step);
nlohmann::json to_json(const EquilibriumTable& t);
void write_csv(std::ostream& classes_out, std::ostream& curves_out, const EquilibriumTable& t);

}  // namespace psim
