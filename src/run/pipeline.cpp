#include "run/pipeline.hpp"

#include <algorithm>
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
  if (e.inserted() != e.arrived() + e.removed() + e.in_network() || due != e.inserted() + e.waiting())
    throw InvariantViolation(fmt::format("conservation broken: {} due, {} inserted, {} arrived, {} removed, {} in the "
                                         "network, {} waiting",
                                         due, e.inserted(), e.arrived(), e.removed(), e.in_network(), e.waiting()));
}

namespace {

SimConfig run_config(const Scenario& s, const RunOptions& opt) {
  SimConfig cfg = s.config;
  if (opt.platoons >= 0) cfg.platoons.enabled = opt.platoons == 1;
  return cfg;
}

}  // namespace

RunSession::RunSession(const Scenario& s, const RunOptions& opt, const std::vector<Observer*>& extra)
    : s_(s), opt_(opt), engine_(s.net, s.classes, run_config(s, opt)), demand_(s, {}) {
  // The routes, the initial vehicles and the demand with its classes.
  engine_.set_threads(opt.threads, opt.part_vehicles);
  if (opt.renumber_every > 0.0) engine_.set_renumbering(std::max<Step>(1, engine_.context().steps(opt.renumber_every)), opt.renumber_from);
  if (opt.phase_times) engine_.time_phases();
  engine_.share_routes(s.routes, s.plans);
  engine_.reserve_vehicles(s.initial.size() + s.vehicles.size());
  for (const InitialVehicle& v : s.initial) engine_.add_vehicle(v.cls, v.lane, v.x, v.v, v.route);
  const std::vector<ClassChoice> classes = vehicle_classes(s, opt.equipment);
  std::vector<char> equipped(classes.size(), 0);
  for (std::size_t k = 0; k < s.vehicles.size(); ++k) {
    Departure d = s.vehicles[k].departure;
    d.cls = classes[k].cls;
    equipped[k] = classes[k].equipped ? 1 : 0;
    engine_.schedule(d);
  }
  demand_ = RunDemand(s, std::move(equipped));

  // The observers: counts and trips always, the time-space record and platoon statistics
  // when there are any, then the caller's.
  own_.push_back(std::make_unique<CountObserver>());
  own_.push_back(std::make_unique<TripObserver>(demand_));
  if (opt.record_path && !s.path.lane_offset.empty()) own_.push_back(std::make_unique<TimeSpaceObserver>(s.path));
  if (engine_.config().platoons.enabled) own_.push_back(std::make_unique<PlatoonObserver>(engine_));
  for (auto& o : own_) observers_.push_back(o.get());
  observers_.insert(observers_.end(), extra.begin(), extra.end());

  // The end: the run's, or the scenario's.
  if (opt.end >= 0.0)
    if (const std::string e = step_count_error(fmt::format("--end {} s", opt.end), opt.end, engine_.context().dt);
        !e.empty())
      throw InputError(e);
  last_ = opt.end >= 0.0 ? engine_.context().steps(opt.end) : s.end;
  start_ = std::chrono::steady_clock::now();
  for (Observer* o : observers_) o->start(engine_);
}

bool RunSession::done() const {
  if (engine_.context().step >= last_) return true;
  // the scenario is over once everything has arrived (after at least one step)
  return s_.stop_when_done && engine_.context().step > 0 && engine_.not_yet_due() == 0 && engine_.waiting() == 0 &&
         engine_.in_network() == 0;
}

void RunSession::step() {
  for (Observer* o : observers_) o->before_step(engine_);
  engine_.step();
  for (Observer* o : observers_) o->after_step(engine_);
}

RunResult RunSession::finish() {
  engine_.check_final_state();
  if (demand_.size() > 0) check_conservation(engine_, demand_.size());
  return collect();
}

RunResult RunSession::stopped(const std::string& status, const std::string& message) {
  RunResult res = collect();
  res.status = status;
  res.stop_message = message;
  return res;
}

RunResult RunSession::collect() {
  RunResult res;
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  res.scenario = s_.name;
  res.equipped_class = opt_.equipment.text.empty() ? s_.equipped_text : opt_.equipment.text;
  res.share = s_.mixes.empty() ? 0.0 : apply(s_.mixes.front(), opt_.equipment).share;
  res.demand = demand_.size();
  if (engine_.phase_clock().on())
    for (std::size_t p = 0; p < PhaseClock::kCount; ++p)
      res.phase_s.emplace_back(PhaseClock::kNames[p], engine_.phase_clock().seconds()[p]);
  for (Observer* o : observers_) o->finish(engine_, res);
  return res;
}

std::int32_t RunSession::add_vehicle(ScenarioVehicle v, ClassId cls) {
  if (!cls.valid() || cls.index() >= engine_.classes().size()) throw InputError("add_vehicle: unknown class");
  Departure& d = v.departure;
  d.cls = cls;
  d.trip = static_cast<std::int32_t>(demand_.size());
  engine_.schedule(d);  // checks the route, the lane and the step
  return demand_.add(std::move(v), engine_.classes()[cls].equipped);
}

RunResult run_scenario(const Scenario& s, const RunOptions& opt, const std::vector<Observer*>& extra) {
  RunSession run(s, opt, extra);
  if (!opt.keep_partial) {
    while (!run.done()) run.step();
    return run.finish();
  }
  try {
    while (!run.done()) run.step();
    return run.finish();
  } catch (const Gridlock& e) {
    return run.stopped("gridlock", e.what());
  } catch (const InvariantViolation& e) {
    return run.stopped("invariant", e.what());
  }
}

}  // namespace psim
