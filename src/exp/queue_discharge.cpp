#include "exp/queue_discharge.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/diag.hpp"
#include "core/limits.hpp"
#include "core/rng.hpp"
#include "net/network.hpp"
#include "run/pipeline.hpp"

namespace psim {

const char* to_string(Downstream d) { return d == Downstream::kFree ? "free" : "red"; }

void validate(const DischargeConfig& c, const ClassTable& classes) {
  DiagnosticSink sink;
  auto range = [&](const char* flag, double v, double lo, double hi, bool lo_open, const char* unit) {
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
    if (!ok)
      sink.error({"", 0, 0, fmt::format("{} {} is out of range; must be in {}{:g}, {:g}] {}", flag, v,
                                        lo_open ? "(" : "[", lo, hi, unit), ""});
  };
  range("--distance", c.distance, 0.0, 1e5, true, "m");
  range("--penetration", c.penetration, 0.0, 100.0, false, "%");
  range("--duration", c.duration, 0.0, 86400.0, true, "s");
  range("--dt", c.dt, kMinDt, 1.0, false, "s");
  if (c.vehicles < 1 || c.vehicles > 1000000)
    sink.error({"", 0, 0, fmt::format("--vehicles {} is out of range; must be in [1, 1000000]", c.vehicles), ""});
  if (std::isfinite(c.dt) && c.dt > 0 && std::isfinite(c.duration) &&
      std::abs(c.duration / c.dt - std::round(c.duration / c.dt)) > 1e-6)
    sink.error({"", 0, 0, fmt::format("--duration {} is not a whole number of steps of --dt {}", c.duration, c.dt), ""});
  auto check_class = [&](const std::string& flag, const std::string& name) {
    try {
      classes.find(name);
    } catch (const InputError& e) {
      Diagnostic d = e.diagnostics().front();
      d.message = flag + ": " + d.message;
      sink.error(d);
    }
  };
  check_class("--equipped", c.equipped);
  for (const auto& p : c.pattern) check_class("--pattern", p);
  check_class("discharge (blocking vehicle)", "ordinary");
  sink.throw_if_any();
}

std::vector<ClassId> build_queue(const DischargeConfig& cfg, const ClassTable& classes) {
  std::vector<ClassId> queue;
  queue.reserve(static_cast<std::size_t>(cfg.vehicles));
  if (!cfg.pattern.empty()) {
    for (int k = 0; k < cfg.vehicles; ++k)
      queue.push_back(classes.find(cfg.pattern[static_cast<std::size_t>(k) % cfg.pattern.size()]));
    return queue;
  }
  const ClassId ordinary = classes.find("ordinary");
  const ClassId equipped = classes.find(cfg.equipped);
  RandomStream rng = RunSeed{cfg.experiment, cfg.seed}.stream();
  const double p = cfg.penetration / 100.0;
  for (int k = 0; k < cfg.vehicles; ++k) queue.push_back(rng.uniform() < p ? equipped : ordinary);
  return queue;
}

std::vector<double> queue_positions(const std::vector<ClassId>& queue, const ClassTable& classes) {
  std::vector<double> x(queue.size(), 0.0);
  for (std::size_t k = 1; k < queue.size(); ++k) {
    const ClassId c = queue[k], lead = queue[k - 1];
    x[k] = x[k - 1] - classes[lead].length - kinematics(classes.model_for(c, lead)).g_min;
  }
  return x;
}

DischargeResult run_discharge(const DischargeConfig& cfg, const ClassTable& classes) {
  validate(cfg, classes);
  DischargeResult result;
  result.queue = build_queue(cfg, classes);

  // Queue placement: the first front at the stop bar.
  const std::vector<double> x0 = queue_positions(result.queue, classes);
  double v_max = 0.0;
  for (ClassId c : result.queue) v_max = std::max(v_max, kinematics(classes[c].model).v_max);
  const double queue_length = -x0.back() + classes[result.queue.back()].length;

  // The network: approach lane ending at the stop bar (green from t = 0), then the
  // downstream lane with the stop-bar detector at its start.
  Network net;
  const double approach_len = queue_length + 10.0;
  const LinkId approach = net.add_link("approach");
  const LinkId down = net.add_link("downstream");
  const LaneId a_lane = net.add_lane(approach, approach_len, v_max);
  const ClassId ordinary = classes.find("ordinary");
  const double x_b = cfg.distance + kinematics(classes[ordinary].model).g_min + classes[ordinary].length;
  const double down_len = cfg.downstream == Downstream::kRed ? x_b + 1.0 : v_max * cfg.duration * 1.5 + 200.0;
  const LaneId d_lane = net.add_lane(down, down_len, v_max);
  const SignalId upstream = net.add_signal({"stop_bar", 0.0, {{cfg.duration + 1.0, "G"}}});
  net.connect(a_lane, d_lane, 's', StopLine{upstream, 0});
  net.add_detector("stop_bar", d_lane, 0.0);
  if (cfg.downstream == Downstream::kRed) net.add_obstacle(d_lane, x_b, classes[ordinary].length);

  // The run: the queue placed at t = 0, exactly n steps (run/pipeline.hpp).
  Scenario sc;
  sc.name = cfg.experiment;
  sc.seed = cfg.seed;
  sc.net = std::move(net);
  sc.classes = classes;
  sc.config.dt = cfg.dt;
  sc.config.seed = RunSeed{cfg.experiment, cfg.seed}.engine_key();
  sc.config.gridlock_time = std::numeric_limits<double>::infinity();  // standing behind the red light is the experiment
  sc.config.platoons.enabled = cfg.platoons;
  for (std::size_t k = 0; k < result.queue.size(); ++k)
    sc.initial.push_back({result.queue[k], a_lane, approach_len + x0[k], 0.0, RouteId()});
  const Step n = static_cast<Step>(std::llround(cfg.duration / cfg.dt));
  sc.end = n;
  sc.stop_when_done = false;

  // Every vehicle's position (relative to the stop bar), speed and acceleration at t = 0 and
  // after every step.
  class Trajectories : public Observer {
   public:
    Trajectories(DischargeResult& r, LaneId approach, double approach_len) : r_(r), a_lane_(approach), len_(approach_len) {}
    void start(const Engine& e) override { sample(e); }
    void after_step(const Engine& e) override { sample(e); }

   private:
    void sample(const Engine& e) {
      const VehicleTable& vt = e.vehicles();
      for (std::size_t k = 0; k < vt.size(); ++k) {
        if (!vt.active[k]) continue;
        const double offset = vt.lane[k] == a_lane_ ? -len_ : 0.0;
        r_.trajectories.push_back({e.time(), static_cast<int>(k), vt.x[k] + offset, vt.v[k], vt.a[k]});
      }
    }
    DischargeResult& r_;
    LaneId a_lane_;
    double len_;
  } trajectories(result, a_lane, approach_len);
  std::vector<Observer*> extra;
  if (cfg.record) {
    result.trajectories.reserve(static_cast<std::size_t>(n + 1) * result.queue.size());
    extra.push_back(&trajectories);
  }
  const RunResult r = run_scenario(sc, {}, extra);
  result.crossings = r.crossings;
  result.count = static_cast<int>(result.crossings.size());
  result.steps = n;
  result.vehicle_updates = r.vehicle_updates;
  return result;
}

}  // namespace psim
