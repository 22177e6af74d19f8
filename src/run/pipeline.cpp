#include "run/pipeline.hpp"

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <memory>

#include "core/diag.hpp"
#include "core/limits.hpp"
#include "run/observers.hpp"

namespace psim {

std::vector<ClassChoice> vehicle_classes(const Scenario& s, const EquipmentRequest& request) {
  std::vector<ClassMix> mixes;
  for (const ClassMix& m : s.mixes) mixes.push_back(apply(m, request));
  std::vector<ClassChoice> out;
  out.reserve(s.vehicles.size());
  for (const ScenarioVehicle& v : s.vehicles) out.push_back(choose_class(mixes[static_cast<std::size_t>(v.mix)], v.u, v.w));
  return out;
}

void check_conservation(const Engine& e, std::size_t departures) {
  const std::size_t due = departures - e.not_yet_due();
  if (e.inserted() != e.arrived() + e.in_network() || due != e.inserted() + e.waiting())
    throw InvariantViolation(fmt::format("conservation broken: {} due, {} inserted, {} arrived, {} in the network, "
                                         "{} waiting",
                                         due, e.inserted(), e.arrived(), e.in_network(), e.waiting()));
}

RunResult run_scenario(const Scenario& s, const RunOptions& opt, const std::vector<Observer*>& extra) {
  // The engine, the routes, the initial vehicles and the demand with its classes.
  SimConfig cfg = s.config;
  if (opt.platoons >= 0) cfg.platoons.enabled = opt.platoons == 1;
  Engine engine(s.net, s.classes, cfg);
  for (std::size_t r = 0; r < s.routes.size(); ++r) engine.add_route(s.routes[r], s.plans[r]);
  for (const InitialVehicle& v : s.initial) engine.add_vehicle(v.cls, v.lane, v.x, v.v, v.route);
  const std::vector<ClassChoice> classes = vehicle_classes(s, opt.equipment);
  std::vector<char> equipped(classes.size(), 0);
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    Departure d = s.vehicles[k].departure;
    d.cls = classes[k].cls;
    equipped[k] = classes[k].equipped ? 1 : 0;
    engine.schedule(d);
  }

  // The observers: counts and trips always, the time-space record and platoon statistics
  // when there are any, then the caller's.
  std::vector<std::unique_ptr<Observer>> own;
  own.push_back(std::make_unique<CountObserver>());
  own.push_back(std::make_unique<TripObserver>(s, std::move(equipped)));
  if (opt.record_path && !s.path.lane_offset.empty()) own.push_back(std::make_unique<TimeSpaceObserver>(s.path));
  if (cfg.platoons.enabled) own.push_back(std::make_unique<PlatoonObserver>(engine));
  std::vector<Observer*> observers;
  for (auto& o : own) observers.push_back(o.get());
  observers.insert(observers.end(), extra.begin(), extra.end());

  // The loop: until every vehicle has arrived, or the end.
  if (opt.end >= 0.0)
    if (const std::string e = step_count_error(fmt::format("--end {} s", opt.end), opt.end, engine.context().dt);
        !e.empty())
      throw InputError(e);
  const Step last = opt.end >= 0.0 ? engine.context().steps(opt.end) : s.end;
  const auto start = std::chrono::steady_clock::now();
  for (Observer* o : observers) o->start(engine);
  while (engine.context().step < last) {
    for (Observer* o : observers) o->before_step(engine);
    engine.step();
    for (Observer* o : observers) o->after_step(engine);
    if (s.stop_when_done && engine.not_yet_due() == 0 && engine.waiting() == 0 && engine.in_network() == 0) break;
  }
  engine.check_final_state();
  RunResult res;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!s.vehicles.empty()) check_conservation(engine, s.vehicles.size());

  res.scenario = s.name;
  res.equipped_class = opt.equipment.text.empty() ? s.equipped_text : opt.equipment.text;
  res.share = s.mixes.empty() ? 0.0 : apply(s.mixes.front(), opt.equipment).share;
  res.demand = s.vehicles.size();
  for (Observer* o : observers) o->finish(engine, res);
  return res;
}

}  // namespace psim
