// Actuated signals' detectors (net/actuation.hpp), as SUMO 1.15 places and assigns them.
#include "net/actuation.hpp"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

namespace psim {

namespace {

constexpr double kLengthWithGap = 7.5;  // m per queued vehicle (SUMO's default)

// Per signal, per link index: the connections that use it (one pass over the connections).
std::vector<std::vector<std::vector<ConnectionId>>> signal_links(const Network& net) {
  std::vector<std::vector<std::vector<ConnectionId>>> links(net.signals.size());
  for (std::size_t s = 0; s < net.signals.size(); ++s)
    if (!net.signals[s].phases.empty()) links[s].resize(net.signals[s].phases.front().state.size());
  for (std::size_t c = 0; c < net.connections.size(); ++c) {
    const auto& stop = net.connections[c].stop;
    if (!stop) continue;
    auto& of = links[stop->signal.index()];
    if (static_cast<std::size_t>(stop->link_index) < of.size())
      of[static_cast<std::size_t>(stop->link_index)].push_back(ConnectionId(static_cast<int>(c)));
  }
  return links;
}

bool is_green(char c) { return c == 'G' || c == 'g'; }

}  // namespace

void place_signal_detectors(Network& net) {
  const auto all_links = signal_links(net);
  for (std::size_t si = 0; si < net.signals.size(); ++si) {
    const SignalProgram& p = net.signals[si];
    if (!p.actuated || p.phases.empty()) continue;
    const SignalId s(static_cast<int>(si));
    const auto& links = all_links[si];
    // per lane, the least minDur of the actuated phases that give one of its links green
    std::vector<LaneId> lanes;
    std::vector<double> min_dur;
    for (std::size_t i = 0; i < links.size(); ++i)
      for (ConnectionId c : links[i]) {
        const LaneId from = net.connection(c).from;
        double least = std::numeric_limits<double>::infinity();
        for (const SignalPhase& ph : p.phases)
          if (ph.actuated() && is_green(ph.state[i])) least = std::min(least, ph.min());
        const auto at = std::find(lanes.begin(), lanes.end(), from);
        if (at == lanes.end()) {
          lanes.push_back(from);
          min_dur.push_back(least);
        } else {
          double& m = min_dur[static_cast<std::size_t>(at - lanes.begin())];
          m = std::min(m, least);
        }
      }
    for (std::size_t k = 0; k < lanes.size(); ++k) {
      if (min_dur[k] == std::numeric_limits<double>::infinity() || net.lane(lanes[k]).allow == 0) continue;
      const Lane& lane = net.lane(lanes[k]);
      const double before =
          std::min(p.actuated->detector_gap * lane.speed_limit, (min_dur[k] / p.actuated->passing_time + 0.5) * kLengthWithGap);
      LaneId at = lanes[k];
      double pos = lane.length - before;
      while (pos < 0.0 && net.lane(at).in.size() == 1 && !net.connection(net.lane(at).in.front()).stop) {
        at = net.connection(net.lane(at).in.front()).from;
        pos += net.lane(at).length;
      }
      const DetectorId d = net.add_detector(fmt::format("{}_D{}", p.id, lane.id), at,
                                            std::clamp(pos, 0.0, net.lane(at).length - 1e-6));
      net.detectors[d.index()].signal = s;
      net.detectors[d.index()].serves = lanes[k];
    }
  }
}

std::vector<std::vector<std::vector<DetectorId>>> phase_detectors(const Network& net) {
  const auto all_links = signal_links(net);
  std::vector<std::vector<DetectorId>> own(net.signals.size());  // per signal, its detectors
  for (std::size_t d = 0; d < net.detectors.size(); ++d)
    if (net.detectors[d].signal.valid()) own[net.detectors[d].signal.index()].push_back(DetectorId(static_cast<int>(d)));
  std::vector<std::vector<std::vector<DetectorId>>> out(net.signals.size());
  for (std::size_t si = 0; si < net.signals.size(); ++si) {
    const SignalProgram& p = net.signals[si];
    out[si].resize(p.phases.size());
    if (!p.actuated || p.phases.empty()) continue;
    const auto& links = all_links[si];
    const std::size_t n = links.size();
    // per link: never 'G' in any phase; a turnaround; from an edge of one lane
    std::vector<char> never_major(n, 1), turnaround(n, 1), one_lane(n, 0);
    for (const SignalPhase& ph : p.phases)
      for (std::size_t i = 0; i < n; ++i)
        if (ph.state[i] == 'G') never_major[i] = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (ConnectionId c : links[i]) {
        const Connection& cn = net.connection(c);
        if (cn.dir != 't') turnaround[i] = 0;
        if (net.link(net.lane(cn.from).link).lanes.size() == 1) one_lane[i] = 1;
      }
    for (DetectorId d : own[si]) {
      // the links that leave the lane the detector watches
      std::vector<std::size_t> from;
      for (std::size_t i = 0; i < n; ++i)
        if (std::any_of(links[i].begin(), links[i].end(),
                        [&](ConnectionId c) { return net.connection(c).from == net.detectors[d.index()].serves; }))
          from.push_back(i);
      for (std::size_t q = 0; q < p.phases.size(); ++q) {
        const SignalPhase& ph = p.phases[q];
        if (!ph.actuated() || from.empty()) continue;
        bool has_major = false;
        for (std::size_t i : from) has_major = has_major || ph.state[i] == 'G';
        bool usable = true;
        for (std::size_t i : from) {
          const char c = ph.state[i];
          usable = usable &&
                   (c == 'G' || (c == 'g' && (((never_major[i] || turnaround[i]) && has_major) || one_lane[i])));
        }
        if (usable) out[si][q].push_back(d);
      }
    }
  }
  return out;
}

}  // namespace psim
