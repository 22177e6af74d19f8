// platoonsim export-sumo SCENARIO --out DIR: a TOML scenario as SUMO plain XML and routes
// (issue 6; docs/sumo.md), for netconvert -c DIR/NAME.netccfg and sumo -c DIR/run.sumocfg.
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "exp/scenarios.hpp"
#include "exp/sumo_export.hpp"

namespace psim::app {

namespace {

struct ExportOptions {
  ClassOptions classes;
  std::string scenario, out;
  double share = -1.0;
  std::string equipped;
  const CLI::Option* preset = nullptr;
};

int run(ExportOptions& o) {
  const ScenarioSpec spec = load_network_scenario(o.scenario);
  if (o.preset->count() == 0) o.classes.preset = spec.preset;
  const ClassTable classes = o.classes.build();
  OutputDir out(o.out);
  SumoExportOptions opt;
  opt.share = o.share;
  opt.equipped_class = o.equipped;
  export_sumo(spec, classes, opt, out);
  out.commit();
  std::cout << fmt::format("wrote {0}/{1}.{{nod,edg,con,tll,rou}}.xml, {0}/{1}.netccfg and {0}/run.sumocfg\n"
                           "next: netconvert -c {0}/{1}.netccfg && sumo -c {0}/run.sumocfg\n",
                           o.out, spec.name);
  return 0;
}

}  // namespace

Handler setup_export_sumo(CLI::App& sub) {
  auto o = std::make_shared<ExportOptions>();
  sub.add_option("scenario", o->scenario, "scenario file (TOML), or an embedded scenario: arterial")->required();
  o->classes.add_to(sub, false);
  o->preset = sub.get_option("--preset");
  sub.add_option("--out", o->out, "directory for the SUMO files")->required();
  sub.add_option("--share", o->share, "percent of equipped vehicles, 0-100 (default: the scenario's)")
      ->check(CLI::Range(0.0, 100.0));
  sub.add_option("--equipped", o->equipped, "class of the equipped vehicles (default: the scenario's)");
  return [o] { return run(*o); };
}

}  // namespace psim::app
