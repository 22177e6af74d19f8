// platoonsim discharge: one queue-discharge run (the paper's Section 3; docs/usage.md).
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <memory>

#include "command.hpp"
#include "core/diag.hpp"
#include "core/limits.hpp"
#include "core/strings.hpp"
#include "exp/discharge_outputs.hpp"
#include "exp/queue_discharge.hpp"

namespace psim::app {

namespace {

struct DischargeOptions {
  ClassOptions classes;
  DischargeConfig cfg;
  std::string downstream = "free";
  std::string pattern;
  std::string out;
  bool keep_other_files = false;
  bool json = false;
};

std::vector<std::string> split_pattern(const std::string& s) {
  std::vector<std::string> parts = split_list(s, ',');
  for (const auto& p : parts)
    if (p.empty()) throw InputError("--pattern '" + s + "': empty entry; expected e.g. O,A,C");
  return parts;
}

int run(const DischargeOptions& o) {
  const ClassTable classes = o.classes.build();
  DischargeConfig cfg = o.cfg;
  if (o.downstream == "free") cfg.downstream = Downstream::kFree;
  else if (o.downstream == "red") cfg.downstream = Downstream::kRed;
  else throw InputError(unknown_name("--downstream value", o.downstream, {"free", "red"}));
  if (!o.pattern.empty()) cfg.pattern = split_pattern(o.pattern);
  cfg.record = !o.out.empty();
  validate(cfg, classes);
  std::unique_ptr<OutputDir> out;
  if (!o.out.empty()) {
    ManifestOptions m = run_manifest("discharge", o.keep_other_files);
    m.may_write = {"detector.csv", "trajectories.csv", "summary.json"};
    out = std::make_unique<OutputDir>(o.out, m);
  }

  const auto t0 = std::chrono::steady_clock::now();
  const DischargeResult r = run_discharge(cfg, classes);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  nlohmann::json j = discharge_json(cfg, classes, o.classes.preset, r);
  j["wall_s"] = wall;
  if (out) {
    write_detector_csv(out->open("detector.csv"), classes, r);
    write_trajectories_csv(out->open("trajectories.csv"), classes, r);
    out->write("summary.json", j.dump(2) + "\n");
    out->commit();
  }
  if (o.json) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const auto& first = classes[r.queue.front()];
  std::cout << fmt::format("queue discharge: downstream {}{}, preset {}, dt {} s, {} vehicles\n",
                           to_string(cfg.downstream),
                           cfg.downstream == Downstream::kRed ? fmt::format(" (red light at {} m)", cfg.distance) : "",
                           o.classes.preset, cfg.dt, cfg.vehicles);
  std::cout << fmt::format("first vehicle: class {}, a_max {} m/s^2\n", first.name, kinematics(first.model).a_max);
  std::cout << "queue (front first): " << j["queue"].get<std::string>() << "\n\n";
  std::cout << fmt::format("{:>4} {:>8} {:>9} {:>9} {:>8} {:>8} {:>8}  {}\n", "#", "t (s)", "headway", "flow/h",
                           "gap (m)", "v (m/s)", "a", "class");
  int k = 0;
  for (const auto& c : r.crossings) {
    ++k;
    const bool first_one = std::isnan(c.headway);
    std::cout << fmt::format("{:>4} {:>8.2f} {:>9} {:>9} {:>8.2f} {:>8.2f} {:>8.3f}  {}\n", k, c.t,
                             first_one ? "-" : fmt::format("{:.2f}", c.headway),
                             first_one ? "-" : fmt::format("{:.0f}", 3600.0 / c.headway),
                             std::isinf(c.gap) ? 0.0 : c.gap, c.speed, c.accel, classes[c.cls].name);
  }
  std::cout << fmt::format("\nvehicles crossing the stop bar in (0, {}] s: {}\n", cfg.duration, r.count);
  if (out) std::cout << "wrote " << o.out << "/{detector.csv,trajectories.csv,summary.json}\n";
  return 0;
}

}  // namespace

Handler setup_discharge(CLI::App& sub) {
  auto o = std::make_shared<DischargeOptions>();
  o->classes.add_to(sub);
  sub.add_option("--downstream", o->downstream, "free | red (red light at --distance)");
  sub.add_option("--distance", o->cfg.distance, "m, stop bar to the downstream red light (300)");
  sub.add_option("--equipped", o->cfg.equipped, "class mixed in at --penetration: acc | cacc");
  sub.add_option("--penetration", o->cfg.penetration, "percent of equipped vehicles, 0-100, random order");
  sub.add_option("--pattern", o->pattern, "explicit queue order, repeated: e.g. O,C or O,A,C");
  // ranges checked, with their units, by validate(DischargeConfig)
  sub.add_option("--duration", o->cfg.duration, "s, counting window (60)");
  sub.add_option("--dt", o->cfg.dt, "s, time step (0.05)");
  sub.add_option("--vehicles", o->cfg.vehicles, "queue length (60)");
  sub.add_option("--seed", o->cfg.seed, "random queue order seed (1)")->check(whole_in(0, kMaxSeed));
  sub.add_option("--out", o->out, "directory for detector.csv, trajectories.csv, summary.json");
  add_keep_other_files(sub, o->keep_other_files);
  sub.add_flag("--json", o->json, "print one JSON object instead of the table");
  return [o] { return run(*o); };
}

}  // namespace psim::app
