// platoonsim export-sumo SCENARIO --out DIR: a scenario file as SUMO plain XML and routes
// (docs/sumo.md, "Export"), for netconvert -c DIR/NAME.netccfg and sumo -c DIR/run.sumocfg.
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "core/diag.hpp"
#include "io/sumo/export.hpp"

namespace psim::app {

namespace {

struct ExportOptions {
  ScenarioOptions scenario_options;
  std::string scenario, out;
  bool keep_other_files = false;
};

int run(ExportOptions& o) {
  if (is_sumo_config(o.scenario))
    throw InputError(fmt::format("export-sumo writes a scenario file as SUMO input; '{}' is already a SUMO configuration",
                                 o.scenario));
  const Scenario s = o.scenario_options.load(o.scenario);
  const RunOptions ro = o.scenario_options.run_options(s);
  const std::vector<ClassChoice> classes = vehicle_classes(s, ro.equipment);
  SumoExport e{s.name, s.net, s.classes, {}, static_cast<double>(s.end) * s.config.dt, s.config.dt};
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    const Departure& d = s.vehicles[k].departure;
    e.vehicles.push_back({std::to_string(d.trip), classes[k].cls, static_cast<double>(d.step) * s.config.dt,
                          s.routes[d.route.index()].links});
  }
  ManifestOptions m = run_manifest("export-sumo " + o.scenario, o.keep_other_files);
  for (const char* ext : {".nod.xml", ".edg.xml", ".con.xml", ".tll.xml", ".rou.xml", ".netccfg"})
    m.may_write.push_back(s.name + ext);
  m.may_write.emplace_back("run.sumocfg");
  OutputDir out(o.out, m);
  const std::vector<std::string> notes = export_sumo(e, out);
  out.commit();
  for (const std::string& n : notes) std::cout << "note: " << n << "\n";
  std::cout << fmt::format("wrote {0}/{1}.{{nod,edg,con,tll,rou}}.xml, {0}/{1}.netccfg and {0}/run.sumocfg\n"
                           "next: netconvert -c {0}/{1}.netccfg && sumo -c {0}/run.sumocfg\n",
                           o.out, s.name);
  return 0;
}

}  // namespace

Handler setup_export_sumo(CLI::App& sub) {
  auto o = std::make_shared<ExportOptions>();
  sub.add_option("scenario", o->scenario, "scenario file (TOML), or an embedded scenario: arterial")->required();
  o->scenario_options.add_to(sub, false);
  sub.add_option("--out", o->out, "directory for the SUMO files")->required();
  add_keep_other_files(sub, o->keep_other_files);
  return [o] { return run(*o); };
}

}  // namespace psim::app
