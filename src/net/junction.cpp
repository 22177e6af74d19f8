#include "net/junction.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <tuple>

namespace psim {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kLaneAngle = 0.02;                // rad per lane: where a lane meets the junction's rim
constexpr double kOpposite = 30.0 * kPi / 180.0;  // rad: approaches this close to opposite are opposite

double wrap(double a) {
  a = std::fmod(a, 2.0 * kPi);
  return a < 0.0 ? a + 2.0 * kPi : a;
}

// The direction from node `at` towards node `to`, radians.
double heading(const Network& net, NodeId at, NodeId to) {
  const Node& a = net.nodes[at.index()];
  const Node& b = net.nodes[to.index()];
  return std::atan2(b.y - a.y, b.x - a.x);
}

// A connection as a chord of the junction's rim: where its lane enters and where it leaves.
// With traffic on the right, the incoming lanes of a road at angle theta lie counter-clockwise
// of it (the rightmost lane farthest), the outgoing lanes clockwise of it.
struct Chord {
  double in, out;  // rad on the rim
  LaneId from, to;
  double approach;  // rad, the direction of the incoming road from the node
};

Chord chord_of(const Network& net, const Connection& c) {
  const Lane& fl = net.lane(c.from);
  const Lane& tl = net.lane(c.to);
  const Link& from = net.link(fl.link);
  const Link& to = net.link(tl.link);
  const double a_in = heading(net, from.to, from.from);
  const double a_out = heading(net, to.from, to.to);
  const double in = wrap(a_in + kLaneAngle * static_cast<double>(from.lanes.size() - static_cast<std::size_t>(fl.index)));
  const double out = wrap(a_out - kLaneAngle * static_cast<double>(to.lanes.size() - static_cast<std::size_t>(tl.index)));
  return {in, out, c.from, c.to, wrap(a_in)};
}

// Whether x lies strictly inside the counter-clockwise arc from a to b.
bool inside(double a, double b, double x) { return wrap(x - a) > 0.0 && wrap(x - a) < wrap(b - a); }

bool chords_conflict(const Chord& p, const Chord& q) {
  if (p.from == q.from) return false;  // one lane that splits: no conflict
  if (p.to == q.to) return true;       // two lanes into one: a merge
  return inside(p.in, p.out, q.in) != inside(p.in, p.out, q.out);
}

// The connections of node n: those from a non-internal lane ending at n, by link index order.
std::vector<ConnectionId> node_connections(const Network& net, NodeId n) {
  std::vector<ConnectionId> out;
  for (std::size_t k = 0; k < net.connections.size(); ++k) {
    const Connection& c = net.connections[k];
    const Link& from = net.link(net.lane(c.from).link);
    if (!from.internal && from.to == n) out.push_back(ConnectionId(static_cast<int>(k)));
  }
  return out;
}

// Whether c yields to its conflicting foe f among movements of the same rank: a left turn yields
// to the opposing traffic; otherwise the one that has the other on its right yields; from the
// same approach, the turning one yields to the straight one.
bool yields_by_rule(const Chord& c, const Chord& f, char c_dir, char f_dir, const Connection& cc, const Connection& fc) {
  const double d = wrap(f.approach - c.approach);  // counter-clockwise from c's road to f's
  if (d < 1e-6 || 2.0 * kPi - d < 1e-6) {
    if ((c_dir == 's') != (f_dir == 's')) return c_dir != 's';
    return cc.from.value > fc.from.value;  // a tie: the lane further left yields
  }
  if (std::abs(d - kPi) <= kOpposite) {
    const bool c_left = c_dir == 'l' || c_dir == 'L', f_left = f_dir == 'l' || f_dir == 'L';
    if (c_left != f_left) return c_left;
    return cc.from.value > fc.from.value;  // two left turns, or two others: by lane (never both)
  }
  return d < kPi;  // f comes from the right
}

}  // namespace

bool connections_conflict(const Network& net, ConnectionId a, ConnectionId b) {
  return chords_conflict(chord_of(net, net.connection(a)), chord_of(net, net.connection(b)));
}

void derive_right_of_way(Network& net, NodeId n, const std::vector<LinkId>& major, const std::vector<int>& priority) {
  const Node& node = net.nodes[n.index()];
  const std::vector<ConnectionId> conns = node_connections(net, n);
  std::vector<Chord> chords;
  for (ConnectionId c : conns) chords.push_back(chord_of(net, net.connection(c)));

  // The rank of each incoming link: major roads first (priority, then lanes, then speed).
  auto rank_of = [&](LinkId l) {
    const Link& link = net.link(l);
    return std::make_tuple(priority[l.index()], static_cast<int>(link.lanes.size()),
                           net.lane(link.lanes.front()).speed_limit);
  };
  std::vector<LinkId> incoming;
  for (ConnectionId c : conns) {
    const LinkId l = net.lane(net.connection(c).from).link;
    if (std::find(incoming.begin(), incoming.end(), l) == incoming.end()) incoming.push_back(l);
  }
  std::vector<LinkId> majors = major;
  if (majors.empty() && !incoming.empty()) {
    const auto best = rank_of(*std::max_element(incoming.begin(), incoming.end(),
                                                [&](LinkId a, LinkId b) { return rank_of(a) < rank_of(b); }));
    for (LinkId l : incoming)
      if (rank_of(l) == best) majors.push_back(l);
  }
  auto is_major = [&](ConnectionId c) {
    return std::find(majors.begin(), majors.end(), net.lane(net.connection(c).from).link) != majors.end();
  };

  for (std::size_t i = 0; i < conns.size(); ++i) {
    Connection& c = net.connections[conns[i].index()];
    c.foes.clear();
    c.foe_always.clear();
    // whether c yields to f (a conflicting movement), by the priority rules
    auto yields = [&](std::size_t j) {
      const Connection& f = net.connection(conns[j]);
      const bool cm = is_major(conns[i]), fm = is_major(conns[j]);
      if (node.kind == NodeKind::kPriority || node.kind == NodeKind::kTrafficLight)
        if (cm != fm) return !cm;
      return yields_by_rule(chords[i], chords[j], c.dir, f.dir, c, f);
    };
    for (std::size_t j = 0; j < conns.size(); ++j) {
      if (j == i || !chords_conflict(chords[i], chords[j])) continue;
      switch (node.kind) {
        case NodeKind::kUnregulated: break;
        case NodeKind::kAllwayStop:  // every conflicting movement: first stopped, first to go
          c.foes.push_back(conns[j]);
          c.foe_always.push_back(1);
          break;
        case NodeKind::kTrafficLight:  // the signal decides; between two permissive ones, the rules
          c.foes.push_back(conns[j]);
          c.foe_always.push_back(yields(j) ? 1 : 0);
          break;
        case NodeKind::kPriority:
        case NodeKind::kRightBeforeLeft:
          if (yields(j)) {
            c.foes.push_back(conns[j]);
            c.foe_always.push_back(1);
          }
          break;
      }
    }
    switch (node.kind) {
      case NodeKind::kPriority: c.state = c.foes.empty() ? 'M' : 'm'; break;
      case NodeKind::kRightBeforeLeft: c.state = c.foes.empty() ? 'M' : '='; break;
      case NodeKind::kAllwayStop: c.state = 'w'; break;
      case NodeKind::kUnregulated: c.state = 'O'; break;
      case NodeKind::kTrafficLight: c.state = 'M'; break;  // the signal's state applies
    }
    // left turns that yield to opposing traffic wait halfway inside the junction
    const bool left = c.dir == 'l' || c.dir == 'L';
    const bool waits_inside = left && c.via.valid() && !c.foes.empty() &&
                              (node.kind == NodeKind::kTrafficLight || (node.kind == NodeKind::kPriority && is_major(conns[i])));
    c.wait = waits_inside ? 0.5 * net.lane(c.via).length : -1.0;
  }
}

}  // namespace psim
