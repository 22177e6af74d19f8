#include "exp/discharge_outputs.hpp"

#include <cmath>

#include "io/csv.hpp"

namespace psim {

nlohmann::json classes_json(const ClassTable& classes) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& c : classes.all()) {
    nlohmann::json params = nlohmann::json::object();
    for (const auto& [k, v] : c.params) params[k] = v;
    j[c.name] = {{"letter", c.letter},
                 {"model", c.model_name},
                 {"length", c.length},
                 {"cooperative", c.cooperative},
                 {"standalone", c.standalone.valid() ? classes[c.standalone].name : ""},
                 {"params", params}};
  }
  return j;
}

nlohmann::json discharge_json(const DischargeConfig& cfg, const ClassTable& classes, const std::string& preset,
                              const DischargeResult& r) {
  std::string queue;
  for (ClassId c : r.queue) queue += classes[c].letter;
  std::vector<std::string> pattern = cfg.pattern;
  return {{"experiment", "discharge"},
          {"count", r.count},
          {"preset", preset},
          {"downstream", to_string(cfg.downstream)},
          {"distance", cfg.distance},
          {"equipped", cfg.equipped},
          {"penetration", cfg.penetration},
          {"pattern", pattern},
          {"duration", cfg.duration},
          {"dt", cfg.dt},
          {"vehicles", cfg.vehicles},
          {"seed", cfg.seed},
          {"queue", queue},
          {"steps", r.steps},
          {"vehicle_updates", r.vehicle_updates},
          {"classes", classes_json(classes)}};
}

void write_detector_csv(std::ostream& out, const ClassTable& classes, const DischargeResult& r) {
  CsvWriter w(out);
  w.header({"t", "vehicle", "class", "headway", "flow", "gap", "speed", "accel"});
  for (const auto& c : r.crossings) {
    const double flow = std::isnan(c.headway) || c.headway <= 0.0 ? std::nan("") : 3600.0 / c.headway;
    w.row(c.t, c.vehicle.value, classes[c.cls].name, c.headway, flow, std::isinf(c.gap) ? std::nan("") : c.gap,
          c.speed, c.accel);
  }
}

void write_trajectories_csv(std::ostream& out, const ClassTable& classes, const DischargeResult& r) {
  CsvWriter w(out);
  w.header({"t", "vehicle", "class", "x", "v", "a"});
  for (const auto& s : r.trajectories)
    w.row(s.t, s.vehicle, classes[r.queue[static_cast<std::size_t>(s.vehicle)]].name, s.x, s.v, s.a);
}

}  // namespace psim
