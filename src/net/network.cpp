#include "net/network.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "core/diag.hpp"

namespace psim {

double SignalProgram::cycle() const {
  double c = 0.0;
  for (const auto& p : phases) c += p.duration;
  return c;
}

std::size_t SignalProgram::phase_index_at(double t, double* elapsed) const {
  const double c = cycle();
  double tc = std::fmod(t - offset, c);
  if (tc < 0.0) tc += c;
  std::size_t k = 0;
  while (k + 1 < phases.size() && tc >= phases[k].duration) tc -= phases[k++].duration;
  if (elapsed) *elapsed = tc;
  return k;
}

NodeId Network::add_node(std::string id, double x, double y) {
  Node n;
  n.id = std::move(id);
  n.x = x;
  n.y = y;
  nodes.push_back(std::move(n));
  return NodeId(static_cast<int>(nodes.size() - 1));
}

LinkId Network::add_link(std::string id, NodeId from, NodeId to, bool internal) {
  const LinkId lid(static_cast<int>(links.size()));
  links.push_back({std::move(id), from, to, internal, {}, 0});
  if (from.valid() && from.index() < nodes.size()) nodes[from.index()].outgoing.push_back(lid);
  if (to.valid() && to.index() < nodes.size()) nodes[to.index()].incoming.push_back(lid);
  return lid;
}

LaneId Network::add_lane(LinkId link, double length, double speed_limit) {
  const LaneId id(static_cast<int>(lanes.size()));
  Link& l = links[link.index()];
  Lane lane;
  lane.id = fmt::format("{}_{}", l.id, l.lanes.size());
  lane.link = link;
  lane.index = static_cast<int>(l.lanes.size());
  lane.length = length;
  lane.speed_limit = speed_limit;
  lanes.push_back(std::move(lane));
  l.lanes.push_back(id);
  return id;
}

ConnectionId Network::connect(LaneId from, LaneId to, char dir, std::optional<StopLine> stop, LaneId via) {
  const ConnectionId id(static_cast<int>(connections.size()));
  connections.push_back({from, to, via, dir, stop});
  lane(from).out.push_back(id);
  if (via.valid()) {
    lane(via).in.push_back(id);
    const ConnectionId inner(static_cast<int>(connections.size()));
    connections.push_back({via, to, LaneId(), dir, std::nullopt});
    lane(via).out.push_back(inner);
    lane(to).in.push_back(inner);
  } else {
    lane(to).in.push_back(id);
  }
  return id;
}

double Network::link_length(LinkId id) const {
  double len = 0.0;
  for (LaneId l : links[id.index()].lanes) len = std::max(len, lane(l).length);
  return len;
}

SignalId Network::add_signal(SignalProgram program) {
  signals.push_back(std::move(program));
  return SignalId(static_cast<int>(signals.size() - 1));
}

DetectorId Network::add_detector(std::string id, LaneId lane, double pos) {
  detectors.push_back({std::move(id), lane, pos});
  return DetectorId(static_cast<int>(detectors.size() - 1));
}

void Network::add_obstacle(LaneId lane, double pos, double length) { obstacles.push_back({lane, pos, length}); }

void validate(const Network& net) {
  DiagnosticSink sink;
  auto err = [&](std::string msg) { sink.error({"", 0, 0, std::move(msg), ""}); };
  const auto n_lanes = static_cast<int>(net.lanes.size());
  auto lane_ok = [&](LaneId id) { return id.valid() && id.value < n_lanes; };

  for (const auto& s : net.signals) {
    if (s.phases.empty()) err(fmt::format("signal '{}' has no phases", s.id));
    for (std::size_t i = 0; i < s.phases.size(); ++i) {
      const auto& p = s.phases[i];
      if (!(p.duration > 0.0) || !std::isfinite(p.duration))
        err(fmt::format("signal '{}' phase {} has duration {}; must be > 0", s.id, i, p.duration));
      if (p.state.size() != s.phases.front().state.size())
        err(fmt::format("signal '{}' phase {} has state '{}' of length {}; phase 0 has length {}", s.id, i,
                        p.state, p.state.size(), s.phases.front().state.size()));
      for (char c : p.state)
        if (std::string("GgyrOous").find(c) == std::string::npos)
          err(fmt::format("signal '{}' phase {} has unknown state character '{}'", s.id, i, c));
    }
  }
  auto check_stop = [&](const std::string& where, const StopLine& sl) {
    if (!sl.signal.valid() || sl.signal.index() >= net.signals.size()) {
      err(fmt::format("{} has a stop line on a signal that does not exist", where));
      return;
    }
    const auto& prog = net.signals[sl.signal.index()];
    if (!prog.phases.empty() &&
        (sl.link_index < 0 || static_cast<std::size_t>(sl.link_index) >= prog.phases.front().state.size()))
      err(fmt::format("{} uses link index {} of signal '{}', which has {} links", where, sl.link_index, prog.id,
                      prog.phases.front().state.size()));
  };
  for (const auto& l : net.lanes) {
    if (!(l.length > 0.0) || !std::isfinite(l.length))
      err(fmt::format("lane '{}' has length {}; must be > 0", l.id, l.length));
    if (!(l.speed_limit > 0.0) || !std::isfinite(l.speed_limit))
      err(fmt::format("lane '{}' has speed limit {}; must be > 0", l.id, l.speed_limit));
  }
  for (const auto& c : net.connections) {
    if (!lane_ok(c.from) || !lane_ok(c.to) || (c.via.valid() && !lane_ok(c.via))) {
      err("a connection names a lane that does not exist");
      continue;
    }
    const std::string where =
        fmt::format("connection '{}' -> '{}'", net.lane(c.from).id, net.lane(c.to).id);
    if (c.stop) check_stop(where, *c.stop);
  }
  for (const auto& o : net.obstacles) {
    if (!lane_ok(o.lane)) {
      err("an obstacle is on a lane that does not exist");
      continue;
    }
    const auto& l = net.lane(o.lane);
    if (!(o.pos >= 0.0 && o.pos <= l.length) || !(o.length >= 0.0))
      err(fmt::format("obstacle at {} m (length {}) is outside lane '{}' of length {}", o.pos, o.length, l.id,
                      l.length));
  }
  for (const auto& d : net.detectors) {
    if (!lane_ok(d.lane)) {
      err(fmt::format("detector '{}' is on a lane that does not exist", d.id));
      continue;
    }
    const auto& l = net.lane(d.lane);
    if (!(d.pos >= 0.0 && d.pos < l.length))
      err(fmt::format("detector '{}' at {} m is outside lane '{}' of length {}", d.id, d.pos, l.id, l.length));
  }
  sink.throw_if_any();
}

}  // namespace psim
