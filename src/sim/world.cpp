#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <limits>

#include "core/diag.hpp"

namespace psim {

std::string check_config(const LaneChangeConfig& lc) {
  if (!(lc.interval > 0.0) || !(lc.discretionary_interval >= 0.0) || !(lc.mobil.b_safe > 0.0) || !(lc.b_safe_mandatory > 0.0) || !(lc.cooldown >= 0.0) ||
      !(lc.mobil.politeness >= 0.0) || !(lc.mandatory_distance >= 0.0))
    return "lane_change: interval, b_safe and b_safe_mandatory must be > 0; politeness, cooldown, "
           "mandatory_distance and discretionary_interval >= 0";
  return "";
}

std::string check_config(const PlatoonConfig& pc) {
  if (!(pc.join_distance > 0.0) || !(pc.join_time_gap > 0.0) || pc.max_size < 1 || !(pc.split_distance > 0.0) ||
      !(pc.info_delay >= 0.0) || !(pc.leaving_time >= 0.0))
    return "platoons: join_distance, join_time_gap and split_distance must be > 0, max_size >= 1, info_delay and "
           "leaving_time >= 0";
  return "";
}

World::World(const Network& net, const ClassTable& classes, SimConfig cfg)
    : net_(net), classes_(classes), cfg_(cfg) {
  validate(net_);
  if (!(cfg_.dt > 0.0) || !std::isfinite(cfg_.dt)) throw InputError(fmt::format("dt = {} must be > 0", cfg_.dt));
  ctx_.dt = cfg_.dt;
  lane_order_.resize(net_.lanes.size());
  lane_obstacles_.resize(net_.lanes.size());
  lane_detectors_.resize(net_.lanes.size());
  yield_pos_.assign(net_.lanes.size(), 0.0);
  merging_lane_.assign(net_.lanes.size(), 0);
  for (std::size_t l = 0; l < net_.lanes.size(); ++l) {
    const Lane& lane = net_.lanes[l];
    if (net_.link(lane.link).internal && !lane.out.empty())
      merging_lane_[l] = net_.lane(net_.connection(lane.out.front()).to).in.size() > 1 ? 1 : 0;
  }
  yield_until_.assign(net_.lanes.size(), 0);
  for (std::size_t k = 0; k < net_.obstacles.size(); ++k) lane_obstacles_[net_.obstacles[k].lane.index()].push_back(k);
  for (auto& list : lane_obstacles_)
    std::sort(list.begin(), list.end(),
              [&](std::size_t p, std::size_t q) { return net_.obstacles[p].pos > net_.obstacles[q].pos; });
  for (std::size_t k = 0; k < net_.detectors.size(); ++k)
    lane_detectors_[net_.detectors[k].lane.index()].push_back(DetectorId(static_cast<int>(k)));
  last_crossing_t_.assign(net_.detectors.size(), std::numeric_limits<double>::quiet_NaN());
  signal_state_.resize(net_.signals.size());
  batches_.resize(classes_.size());
  for (const auto& c : classes_.all()) {
    speed_model_.push_back(kind(c.model) == ModelKind::kNextSpeed ? 1 : 0);
    class_v_max_.push_back(kinematics(c.model).v_max);
    class_g_min_.push_back(kinematics(c.model).g_min);
    class_b_.push_back(kinematics(c.model).b);
    class_a_max_.push_back(kinematics(c.model).a_max);
    max_a_max_ = std::max(max_a_max_, class_a_max_.back());
    // the model's emergency bound where it has one, else the comfortable deceleration
    class_b_max_.push_back(c.params.count("b_max") ? c.params.at("b_max") : kinematics(c.model).b);
  }
  if (!(cfg_.gridlock_time > 0.0)) throw InputError(fmt::format("gridlock time = {} must be > 0", cfg_.gridlock_time));
  const LaneChangeConfig& lc = cfg_.lane_change;
  if (const std::string e = check_config(lc); !e.empty()) throw InputError(e);
  lc_every_ = std::max<Step>(1, static_cast<Step>(std::llround(lc.interval / cfg_.dt)));
  if (lc.discretionary_interval > 0.0)
    lc_discretionary_every_ = std::max<Step>(
        1, static_cast<Step>(std::llround(lc.discretionary_interval / (static_cast<double>(lc_every_) * cfg_.dt))));
  const PlatoonConfig& pc = cfg_.platoons;
  if (const std::string e = check_config(pc); !e.empty()) throw InputError(e);
  info_steps_ = static_cast<Step>(std::llround(pc.info_delay / cfg_.dt));
  update_signals();
}

void World::insert_sorted(LaneId lane, VehicleId i) {
  auto& order = lane_order_[lane.index()];
  order.push_back(i);
  // bubble towards the front while the vehicle ahead in the list is behind it
  for (std::size_t k = order.size() - 1; k > 0 && veh_.x[order[k - 1].index()] < veh_.x[i.index()]; --k)
    std::swap(order[k - 1], order[k]);
}

RouteId World::add_route(Route route) {
  for (LinkId l : route.links)
    if (!l.valid() || l.index() >= net_.links.size() || net_.link(l).internal)
      throw InputError(fmt::format("route '{}' names a link that does not exist or is inside a junction", route.id));
  plans_.push_back(plan_route(net_, route));
  routes_.push_back(std::move(route));
  return RouteId(static_cast<int>(routes_.size() - 1));
}

VehicleId World::add_vehicle(ClassId cls, LaneId lane, double x, double v, RouteId route) {
  if (!cls.valid() || cls.index() >= classes_.size()) throw InputError("add_vehicle: unknown class id");
  if (!lane.valid() || lane.index() >= net_.lanes.size()) throw InputError("add_vehicle: unknown lane id");
  const Lane& l = net_.lane(lane);
  if (!(x >= 0.0 && x <= l.length) || !(v >= 0.0) || !std::isfinite(v))
    throw InputError(fmt::format("vehicle at x = {} m, v = {} m/s does not fit lane '{}' of length {} m", x, v,
                                 l.id, l.length));
  if (route.valid() && (route.index() >= routes_.size() || routes_[route.index()].links.front() != l.link))
    throw InputError(fmt::format("vehicle on lane '{}' is not on the first link of its route", l.id));
  const VehicleId id = veh_.push(cls, lane, x, v, classes_[cls].length, ctx_.step);
  stops_.emplace_back();
  veh_.route[id.index()] = route;
  plat_state_.push_back(PlatoonState::kStandalone);
  plat_since_.push_back(ctx_.step);
  plat_target_.push_back(VehicleId());
  info_a_.resize(info_a_.size() + static_cast<std::size_t>(info_steps_ + 1), 0.0);
  info_intent_.resize(info_intent_.size() + static_cast<std::size_t>(info_steps_ + 1), Intent::kCruise);
  if (classes_[cls].cooperative && cfg_.platoons.enabled) {
    plat_id_.push_back(static_cast<std::int32_t>(platoons_.size()));
    live_platoons_.push_back(static_cast<std::int32_t>(platoons_.size()));
    platoons_.push_back({{id}});
  } else {
    plat_id_.push_back(-1);
  }
  veh_.next_lane_change_check[id.index()] = ctx_.step + id.value % lc_every_;
  update_wall(id);
  insert_sorted(lane, id);
  return id;
}

void World::schedule(const Departure& d) {
  if (!d.cls.valid() || d.cls.index() >= classes_.size()) throw InputError("schedule: unknown class id");
  if (d.route.valid() ? d.route.index() >= routes_.size() : !d.lane.valid())
    throw InputError("schedule: a departure needs a known route or a lane");
  if (d.lane.valid() && (d.lane.index() >= net_.lanes.size() ||
                         (d.route.valid() && net_.lane(d.lane).link != routes_[d.route.index()].links.front())))
    throw InputError("schedule: the departure lane is not on the first link of the route");
  if (d.step < ctx_.step) throw InputError("schedule: the departure step has passed");
  auto it = std::upper_bound(pending_.begin() + static_cast<std::ptrdiff_t>(next_pending_), pending_.end(), d.step,
                             [](Step s, const Departure& e) { return s < e.step; });
  pending_.insert(it, d);
}

void World::run(Step n) {
  for (Step k = 0; k < n; ++k) step();
  find_leaders();
}

}  // namespace psim
