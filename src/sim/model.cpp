#include "sim/model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/diag.hpp"
#include "net/actuation.hpp"
#include "net/geometry.hpp"

namespace psim {

SimModel::SimModel(const Network& network, const ClassTable& class_table, SimConfig config)
    : net(network), classes(class_table), cfg(config) {
  validate(net);
  if (!(cfg.dt > 0.0) || !std::isfinite(cfg.dt)) throw InputError(fmt::format("dt = {} must be > 0", cfg.dt));
  // Per class: the kinematics of its model, and its emergency bound where the model has one
  // (else the comfortable deceleration).
  for (const auto& c : classes.all()) {
    const Kinematics k = kinematics(c.model);
    ClassProfile p;
    p.v_max = k.v_max;
    p.a_max = k.a_max;
    p.b = k.b;
    p.g_min = k.g_min;
    p.tau = k.tau;
    p.b_max = c.params.count("b_max") ? c.params.at("b_max") : k.b;
    p.update = kind(c.model) == ModelKind::kNextSpeed ? Update::kSpeed : Update::kBallistic;
    p.lc_help = c.lc_help;
    max_a_max = std::max(max_a_max, p.a_max);
    profile.push_back(p);
  }
  // The look-ahead never cuts below what a vehicle at its top speed covers in a step and then
  // needs to stop at its comfortable deceleration (plus a step for the speed update's lag):
  // a shorter one would hide what it must stop for (docs/engine.md).
  if (!(cfg.lookahead >= 0.0)) throw InputError(fmt::format("lookahead = {} m must be >= 0", cfg.lookahead));
  sight = cfg.lookahead;
  for (const ClassProfile& p : profile)
    if (p.b > 0.0)
      sight = std::max(sight, (p.v_max + p.a_max * cfg.dt) * cfg.dt + p.v_max * p.v_max / (2.0 * p.b) + p.v_max * cfg.dt);
  if (!(cfg.gridlock_time > 0.0)) throw InputError(fmt::format("gridlock time = {} must be > 0", cfg.gridlock_time));
  const LaneChangeConfig& lc = cfg.lane_change;
  if (const std::string e = check_config(lc); !e.empty()) throw InputError(e);
  const StepContext ctx{cfg.dt, 0};
  lc_every = std::max<Step>(1, ctx.steps(lc.interval));
  if (lc.discretionary_interval > 0.0)
    lc_discretionary_every = std::max<Step>(
        1, static_cast<Step>(std::llround(lc.discretionary_interval / (static_cast<double>(lc_every) * cfg.dt))));
  const PlatoonConfig& pc = cfg.platoons;
  if (const std::string e = check_config(pc); !e.empty()) throw InputError(e);
  info_steps = ctx.steps(pc.info_delay);

  // Per lane: obstacles (pos descending), detectors, whether it is a junction lane that
  // merges into a lane with other feeders, and whether a stop sign or all-way stop ends it.
  obstacles.resize(net.lanes.size());
  detectors.resize(net.lanes.size());
  merging.assign(net.lanes.size(), 0);
  stop_signs.assign(net.lanes.size(), 0);
  for (std::size_t l = 0; l < net.lanes.size(); ++l) {
    const Lane& lane = net.lanes[l];
    lane_length.push_back(lane.length);
    lane_speed_limit.push_back(lane.speed_limit);
    junction_lane.push_back(net.link(lane.link).internal ? 1 : 0);
    lane_wait.push_back(net.link(lane.link).internal && !lane.in.empty() ? net.connection(lane.in.front()).wait : -1.0);
    if (!net.link(lane.link).internal && net.link(lane.link).lanes.size() >= 2)
      changing_lanes.push_back(LaneId(static_cast<int>(l)));
    if (net.link(lane.link).internal && !lane.out.empty())
      merging[l] = net.lane(net.connection(lane.out.front()).to).in.size() > 1 ? 1 : 0;
    for (const ConnectionId c : lane.out) {
      const Connection& cc = net.connection(c);
      if (!cc.stop && (cc.state == 's' || cc.state == 'w')) stop_signs[l] = 1;
      if (!cc.foes.empty()) has_foes = true;
    }
    if (stop_signs[l]) stop_sign_lanes.push_back(LaneId(static_cast<int>(l)));
  }
  feeders_first.assign(net.lanes.size() + 1, 0);
  for (std::size_t l = 0; l < net.lanes.size(); ++l) {
    feeders_first[l] = static_cast<std::uint32_t>(feeders.size());
    if (!merging[l]) continue;
    for (const ConnectionId c : net.lane(net.connection(net.lanes[l].out.front()).to).in) {
      const LaneId f = net.connection(c).from;
      if (f.index() == l) continue;
      const Lane& fl = net.lane(f);
      feeders.push_back({f, fl.length, fl.in.empty() ? -1.0 : net.connection(fl.in.front()).wait});
    }
  }
  feeders_first[net.lanes.size()] = static_cast<std::uint32_t>(feeders.size());
  // Per junction lane: the others that leave the same lane, and what of the junction each
  // shares with it (a lane width apart at most).
  siblings_first.assign(net.lanes.size() + 1, 0);
  for (std::size_t l = 0; l < net.lanes.size(); ++l) {
    siblings_first[l] = static_cast<std::uint32_t>(siblings.size());
    const Lane& lane = net.lanes[l];
    if (!cfg.shared_junction_start || !junction_lane[l] || lane.in.size() != 1) continue;
    for (const ConnectionId c : net.lane(net.connection(lane.in.front()).from).out) {
      const LaneId other = net.connection(c).via;
      if (!other.valid() || other.index() == l) continue;
      const double shared = shared_start(net.lane(other), lane, kLaneWidth);
      if (shared > 0.0) siblings.push_back({other, shared});
    }
  }
  siblings_first[net.lanes.size()] = static_cast<std::uint32_t>(siblings.size());
  // The distance from each lane's end to the start of the nearest merging junction lane, by
  // relaxation over the connections up to the look-ahead (the approaches phase skips a lane
  // whose front vehicle cannot get that far).
  to_merging.assign(net.lanes.size(), std::numeric_limits<double>::infinity());
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t l = 0; l < net.lanes.size(); ++l)
      for (const ConnectionId c : net.lanes[l].out) {
        const LaneId next = net.connection(c).next();
        const double d = merging[next.index()] ? 0.0 : net.lane(next).length + to_merging[next.index()];
        if (d < to_merging[l] && d <= sight) to_merging[l] = d, changed = true;
      }
  }
  for (std::size_t k = 0; k < net.obstacles.size(); ++k) obstacles[net.obstacles[k].lane.index()].push_back(k);
  for (auto& list : obstacles)
    std::sort(list.begin(), list.end(), [&](std::size_t p, std::size_t q) { return net.obstacles[p].pos > net.obstacles[q].pos; });
  for (std::size_t k = 0; k < net.detectors.size(); ++k)
    detectors[net.detectors[k].lane.index()].push_back(DetectorId(static_cast<int>(k)));
  for (std::size_t l = 0; l < detectors.size(); ++l)
    if (!detectors[l].empty()) detector_lanes.push_back(LaneId(static_cast<int>(l)));
  phase_detectors = psim::phase_detectors(net);
}

}  // namespace psim
