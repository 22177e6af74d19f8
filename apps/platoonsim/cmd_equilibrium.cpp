// platoonsim equilibrium: eqs. 6 and 14-16.
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "core/diag.hpp"
#include "exp/equilibrium_table.hpp"

namespace psim::app {

namespace {

struct EquilibriumOptions {
  ClassOptions classes;
  double distance = 300.0;
  int lanes = 1;
  double step = 0.1;
  bool json = false;
};

int run(const EquilibriumOptions& o) {
  const ClassTable classes = o.classes.build();
  const EquilibriumTable t = equilibrium_table(classes, o.distance, o.lanes, o.step);
  if (o.json) {
    std::cout << to_json(t).dump(2) << "\n";
    return 0;
  }
  std::cout << "Equilibrium per class (eq. 6): theta_e = tau + (g_min + l) / v_max\n";
  std::cout << fmt::format("{:<10} {:>6} {:>6} {:>6} {:>6} {:>10} {:>14} {:>10}\n", "class", "tau", "g_min", "l",
                           "v_max", "theta_e", "theta(kernel)", "veh/h");
  for (const auto& c : t.classes)
    std::cout << fmt::format("{:<10} {:>6.2f} {:>6.2f} {:>6.2f} {:>6.2f} {:>10.4f} {:>14.4f} {:>10.1f}\n", c.name,
                             c.tau, c.g_min, c.length, c.v_max, c.headway_eq6, c.headway_kernel, c.flow_veh_h);
  std::cout << fmt::format("\nf(lambda), veh/min (eq. 15 free road; eq. 16 red light at {} m, {} lane(s))\n",
                           o.distance, o.lanes);
  std::cout << fmt::format("{:<10} {:>7} {:>10} {:>10} {:>10}\n", "equipped", "lambda", "theta (s)", "free", "red");
  for (const auto& p : t.curves)
    std::cout << fmt::format("{:<10} {:>7.2f} {:>10.4f} {:>10.3f} {:>10.3f}\n", p.equipped, p.lambda, p.headway,
                             p.free_veh_min, p.red_veh_min);
  return 0;
}

}  // namespace

Handler setup_equilibrium(CLI::App& sub) {
  auto o = std::make_shared<EquilibriumOptions>();
  o->classes.add_to(sub, false);
  sub.add_option("--distance", o->distance, "m, link length Delta of eq. 16 (300)")->check(finite_in(0.0, 1e5, true));
  sub.add_option("--lanes", o->lanes, "lanes k of eq. 16 (1)")->check(whole_in(1, 10));
  sub.add_option("--step", o->step, "lambda step of the curves (0.1)")->check(finite_in(0.001, 1.0));
  sub.add_flag("--json", o->json, "print one JSON object");
  return [o] { return run(*o); };
}

}  // namespace psim::app
