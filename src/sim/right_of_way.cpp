// Right of way at junctions (docs/engine.md, "Junctions"): minor movements, gap acceptance,
// wait points inside the junction, and the keep-clear rule. The foe relation and the
// priority of each connection come from the network (net/junction.hpp derives them for
// scenario files; SUMO networks carry them in their <request> tables).
#include <algorithm>
#include <cmath>

#include "sim/road.hpp"

namespace psim {

bool Road::minor_now(const Connection& c) const {
  if (c.foes.empty()) return false;
  if (c.stop) {
    const char s = signals.at(c.stop->signal, c.stop->link_index);
    return s == 'g' || s == 'o';
  }
  return c.state != 'M' && c.state != 'O';
}

bool Road::minor_at_wait_point(const Connection& c) const {
  if (c.foes.empty()) return false;
  if (c.stop) {
    const char s = signals.at(c.stop->signal, c.stop->link_index);
    return s != 'G' && s != 'O';
  }
  return minor_now(c);
}

bool Road::foes_in_sight(const Connection& c, VehicleId i, double dist) const {
  if (dist <= c.visibility) return true;
  // the last chance to stop: after this step's acceleration it could not stop at b_max before
  // the point any more
  const std::size_t n = i.index();
  const ClassProfile& p = m.profile[veh.cls[n].index()];
  const double v = veh.v[n] + p.a_max * ctx.dt;
  return dist - v * ctx.dt <= stop_distance(v, p.b_max, ctx.dt, veh.update[n]);
}

bool Road::must_stop_first(const Connection& c, VehicleId i) const {
  if (c.stop || (c.state != 's' && c.state != 'w')) return false;
  return veh.stopped_at[i.index()] != ConnectionId(static_cast<int>(&c - m.net.connections.data()));
}

bool Road::exit_blocked(const Connection& c, VehicleId i) const {
  constexpr double kMoving = 1.0;  // m/s, a rearmost vehicle this fast is taken to make room
  constexpr double kHalting = 0.1;  // m/s, SUMO's halting speed
  const auto& order = lanes.order[c.to.index()];
  if (order.empty()) return false;  // an empty lane has room
  const auto with_gap = [&](VehicleId j) {
    return veh.length[j.index()] + m.profile[veh.cls[j.index()].index()].g_min;
  };
  double room = 0.0;
  if (m.cfg.keep_clear_sumo) {
    // from the rearmost vehicle on: the first one standing (below SUMO's halting speed), less
    // the room the moving vehicles behind it will take when they stand; none standing: no block
    double movers = 0.0;
    bool standing = false;
    for (auto it = order.rbegin(); it != order.rend(); ++it) {
      if (veh.v[it->index()] < kHalting) {
        room = veh.x[it->index()] - veh.length[it->index()] - movers;
        standing = true;
        break;
      }
      movers += with_gap(*it);
    }
    if (!standing) return false;
  } else {
    const VehicleId rear = order.back();
    if (veh.v[rear.index()] > kMoving) return false;
    room = veh.x[rear.index()] - veh.length[rear.index()];
  }
  // the vehicles inside the junction on the way there need their room first
  for (const VehicleId j : lanes.order[c.via.index()]) room -= with_gap(j);
  return room < with_gap(i);
}

bool Road::wait_point_blocks(const Connection& c, VehicleId i, double dist) const {
  // a vehicle held at the point stands on it up to rounding (x + (hold - x) need not be hold)
  constexpr double kAtPoint = 1e-6;  // m
  if (c.wait < 0.0 || dist < -kAtPoint || c.foes.empty()) return false;
  dist = std::max(dist, 0.0);
  // past its line, a vehicle still yields at its wait point when its signal has turned yellow
  // or red (SUMO's internal junction has no signal): only a major green ('G', or 'O' when the
  // signal is off) lets it go unheeded
  if (!minor_at_wait_point(c)) return false;
  // SUMO's way (SimConfig::minor_visibility): its foes count once they are in sight, and it
  // can stop for them at b_max (its cautious approach kept it able to, Road::speed_ahead)
  if (m.cfg.minor_visibility && !foes_in_sight(c, i, dist)) return false;
  const ClassProfile& p = m.profile[veh.cls[i.index()].index()];
  const bool can_stop = brake_distance(i, m.cfg.minor_visibility ? p.b_max : p.b) <= dist;
  return (can_stop || still_held(i, dist)) && must_yield(c, i, dist, m.net.lane(c.via).length - c.wait);
}

// Gap acceptance (a simplification of SUMO's approach windows): i waits while a foe vehicle
// is inside the junction on a foe movement, or approaches a foe's line (not held by a red
// signal) and would get there before i has cleared the junction, plus a safety margin. The
// first vehicles of the foe's lane are looked at; a foe standing close behind its own leader
// is held there and does not count. As SUMO's impatience, a vehicle that has stood waiting
// for w s counts on foes to brake at min(1, w / 180 s) of their b: a foe that could stop
// before its line that way does not count either, and after 90 s a foe standing inside the
// junction no longer blocks. At an all-way stop ('w') a vehicle that has stopped yields to the
// vehicles inside the junction and to those standing at their lines for longer.
bool Road::must_yield(const Connection& c, VehicleId i, double dist, double rest) const {
  constexpr double kAtLine = 2.0;      // m, a vehicle this near its line stands at it
  constexpr double kAtPoint = 1e-6;    // m, a vehicle held at its wait point stands on it up to rounding
  constexpr double kMargin = 1.0;      // s, accepted gap beyond the time to clear
  constexpr double kHorizon = 150.0;   // m, foe vehicles farther from their line are ignored
  constexpr int kPerLane = 3;          // the first vehicles of each lane are looked at
  constexpr double kTimeToImpatience = 180.0;  // s, SUMO's --time-to-impatience
  const std::size_t n = i.index();
  const ClassProfile& me = m.profile[veh.cls[n].index()];
  const double impatience = std::min(1.0, static_cast<double>(veh.standing[n]) * ctx.dt / kTimeToImpatience);
  // time to cover d from speed v at acceleration a, up to the speed v_top
  auto time_to = [](double d, double v, double a, double v_top) {
    v_top = std::max(v_top, v);
    const double t_top = (v_top - v) / a, d_top = 0.5 * (v + v_top) * t_top;
    if (d <= d_top) return (std::sqrt(v * v + 2.0 * a * d) - v) / a;
    return t_top + (d - d_top) / std::max(v_top, 0.1);
  };
  const double v_in = c.via.valid() ? m.net.lane(c.via).speed_limit : m.net.lane(c.from).speed_limit;
  const double v_top = std::min(v_in * veh.speed_factor[n], me.v_max);
  // i's time to clear the junction: SUMO's leave time (SimConfig::minor_visibility), the time
  // to the point from its speed after one step of acceleration, then the way beyond and its own
  // length at the mean of its speeds entering and leaving; else all of it at full acceleration
  // from its speed now
  double t_clear = 0.0, v_leave = v_top;
  if (m.cfg.minor_visibility) {
    const double d = std::max(dist, 0.0);
    const double v_next = std::min(veh.v[n] + me.a_max * ctx.dt, std::max(v_top, veh.v[n]));
    const double v_arrive = std::min(std::sqrt(v_next * v_next + 2.0 * me.a_max * d), std::max(v_top, v_next));
    v_leave = std::min(std::max(v_top, v_arrive), std::sqrt(v_arrive * v_arrive + 2.0 * me.a_max * rest));
    t_clear = time_to(d, v_next, me.a_max, v_top) + (rest + veh.length[n]) / std::max(0.5 * (v_arrive + v_leave), 1e-3);
  } else {
    t_clear = time_to(dist + rest + veh.length[n], veh.v[n], me.a_max, v_top);
  }
  // vehicle j, d m before the foe's line on `lane` at route position `pos`: 0 if it does not
  // take foe movement f; else 1 if it would be there too soon, -1 if not (nor would the
  // vehicles behind it)
  auto threat = [&](VehicleId j, LaneId lane, std::int32_t pos, double d, ConnectionId f) {
    const std::size_t q = j.index();
    const RouteId r = veh.route[q];
    ConnectionId takes;
    if (r.valid() && !m.junction_lane[lane.index()]) {
      const RoutePlan& plan = m.routes.plan(r);
      if (static_cast<std::size_t>(pos) >= plan.size()) return 0;
      takes = plan.at(static_cast<std::size_t>(pos))[static_cast<std::size_t>(m.net.lane(lane).index)].conn;
    } else {
      bool leaves = false;
      takes = next_connection(j, lane, pos, &leaves);
    }
    if (takes != f) return 0;
    const ClassProfile& foe = m.profile[veh.cls[q].index()];
    const double vj = veh.v[q];
    if (vj < 0.5 && veh.gap_last[q] < 5.0) return -1;  // held behind its leader
    if (impatience > 0.0 && vj * vj < 2.0 * impatience * foe.b * d) return -1;
    if (!m.cfg.minor_visibility)
      return time_to(d, vj, foe.a_max, m.net.lane(lane).speed_limit) < t_clear + kMargin ? 1 : -1;
    // SUMO's arrival time: up to the foe's own desired speed; and into the same lane, i may
    // not go first where the foe, braking at its b from now, would reach the merge faster than
    // i could stop from its speed leaving (SUMO's unsafe merge speeds)
    const double v_own = std::min(m.net.lane(lane).speed_limit * veh.speed_factor[q], foe.v_max);
    if (time_to(d, vj, foe.a_max, v_own) < t_clear + kMargin) return 1;
    if (m.net.connection(f).to == c.to) {
      const double v_brake2 = std::max(0.0, vj * vj - 2.0 * foe.b * d);
      if (v_brake2 / foe.b > v_leave * v_leave / me.b) return 1;
    }
    return -1;
  };
  const bool allway = !c.stop && c.state == 'w';
  for (std::size_t q = 0; q < c.foes.size(); ++q) {
    const ConnectionId f = c.foes[q];
    const Connection& fc = m.net.connection(f);
    // a foe's yellow or red holds only the vehicles that can stop at its line (the yellow rule,
    // sim/road.cpp); those inside the junction and those too near to stop go on
    const bool held = fc.stop && is_stop_state(signals.at(fc.stop->signal, fc.stop->link_index));
    // a foe i yields to only while the foe has priority (a green 'G'): not while it is minor too
    if (!c.foe_always.empty() && !c.foe_always[q] && minor_now(fc)) continue;
    if (fc.via.valid() && !lanes.order[fc.via.index()].empty()) {
      // a foe inside the junction blocks, unless i has waited long and the foes there stand
      // (jammed: impatient drivers squeeze past them, and nobody could move otherwise); one
      // that stands at or before the wait point of its own movement has not reached the
      // conflict (it waits there for its own foes)
      bool all_stand = impatience >= 0.5, any = false;
      for (const VehicleId j : lanes.order[fc.via.index()]) {
        const std::size_t q2 = j.index();
        if (fc.wait >= 0.0 && veh.v[q2] < 0.1 && veh.x[q2] <= fc.wait + kAtPoint) continue;
        any = true;
        all_stand = all_stand && veh.v[q2] < 0.1;
      }
      if (any && !all_stand) return true;
    }
    const Lane& from = m.net.lane(fc.from);
    const auto& order = lanes.order[fc.from.index()];
    if (allway) {
      // all-way stop: first stopped, first to go; the foes still approaching must stop first
      if (!order.empty()) {
        const VehicleId j = order.front();
        const std::size_t q2 = j.index();
        const bool stopped_there = veh.stopped_at[q2] == f && from.length - veh.x[q2] < kAtLine;
        if (stopped_there &&
            (veh.standing[q2] > veh.standing[n] || (veh.standing[q2] == veh.standing[n] && veh.key[q2] < veh.key[n])))
          return true;
      }
      continue;
    }
    int verdict = 0;
    for (std::size_t k = 0; k < order.size() && k < kPerLane && verdict == 0; ++k) {
      const VehicleId j = order[k];
      const double d = from.length - veh.x[j.index()];
      if (d > kHorizon) break;
      verdict = threat(j, fc.from, veh.route_pos[j.index()], d, f);
      if (verdict > 0 && held && stop_line_blocks(fc, j, d)) verdict = -1;  // it stops, and those behind it
    }
    if (verdict > 0) return true;
  }
  return false;
}

}  // namespace psim
