#include "exp/equilibrium_table.hpp"

#include <cmath>

#include "io/csv.hpp"
#include "model/equilibrium.hpp"

namespace psim {

EquilibriumTable equilibrium_table(const ClassTable& classes, double distance, int lanes, double step) {
  EquilibriumTable t{{}, {}, distance, lanes};
  for (const auto& c : classes.all()) {
    const Kinematics k = kinematics(c.model);
    const double h6 = k.tau + (k.g_min + c.length) / k.v_max;
    t.classes.push_back({c.name, k.tau, k.g_min, c.length, k.v_max, h6, equilibrium_headway(c.model, c.length),
                         3600.0 / h6});
  }
  const ClassId ordinary = classes.find("ordinary");
  const int n = static_cast<int>(std::llround(1.0 / step));
  for (std::size_t e = 0; e < classes.size(); ++e) {
    const ClassId eq(static_cast<int>(e));
    if (eq == ordinary) continue;
    const MixParams p = mix_params(classes, ordinary, eq);
    for (int k = 0; k <= n; ++k) {
      const double lambda = std::min(1.0, k * step);
      t.curves.push_back({classes[eq].name, lambda, mixed_headway(p, lambda), mixed_flow_free(p, lambda),
                          mixed_flow_red(p, lambda, distance, lanes)});
    }
  }
  return t;
}

nlohmann::json to_json(const EquilibriumTable& t) {
  nlohmann::json j;
  j["distance"] = t.distance;
  j["lanes"] = t.lanes;
  j["classes"] = nlohmann::json::array();
  for (const auto& c : t.classes)
    j["classes"].push_back({{"class", c.name},
                            {"tau", c.tau},
                            {"g_min", c.g_min},
                            {"length", c.length},
                            {"v_max", c.v_max},
                            {"headway", c.headway_eq6},
                            {"headway_kernel", c.headway_kernel},
                            {"flow_veh_h", c.flow_veh_h}});
  j["curves"] = nlohmann::json::array();
  for (const auto& p : t.curves)
    j["curves"].push_back({{"equipped", p.equipped},
                           {"lambda", p.lambda},
                           {"headway", p.headway},
                           {"free_veh_min", p.free_veh_min},
                           {"red_veh_min", p.red_veh_min}});
  return j;
}

void write_csv(std::ostream& classes_out, std::ostream& curves_out, const EquilibriumTable& t) {
  CsvWriter c(classes_out);
  c.header({"class", "tau", "g_min", "length", "v_max", "headway", "headway_kernel", "flow_veh_h"});
  for (const auto& e : t.classes)
    c.row(e.name, e.tau, e.g_min, e.length, e.v_max, e.headway_eq6, e.headway_kernel, e.flow_veh_h);
  CsvWriter w(curves_out);
  w.header({"equipped", "lambda", "headway", "free_veh_min", "red_veh_min", "distance", "lanes"});
  for (const auto& p : t.curves)
    w.row(p.equipped, p.lambda, p.headway, p.free_veh_min, p.red_veh_min, t.distance, t.lanes);
}

}  // namespace psim
