#include "net/build.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <numbers>

#include "core/diag.hpp"
#include "net/geometry.hpp"
#include "net/junction.hpp"

namespace psim {

char turn_direction(double heading_in, double heading_out) {
  double d = heading_out - heading_in;
  while (d > std::numbers::pi) d -= 2.0 * std::numbers::pi;
  while (d <= -std::numbers::pi) d += 2.0 * std::numbers::pi;
  constexpr double kStraight = 30.0 * std::numbers::pi / 180.0;
  constexpr double kUTurn = 150.0 * std::numbers::pi / 180.0;
  if (std::abs(d) < kStraight) return 's';
  if (std::abs(d) > kUTurn) return 't';
  return d > 0.0 ? 'l' : 'r';
}

namespace {

// One movement at a node before it becomes a network connection.
struct Movement {
  LinkId from_link, to_link;
  int from_lane, to_lane;
  char dir;
  std::string from_name;  // the described link it leaves
};

// Length of the junction lane of a movement: through 2 r, right r, left 2.4 r, U-turn 3 r.
double junction_length(char dir, double radius) {
  switch (dir) {
    case 'r': return radius;
    case 'l': return 2.4 * radius;
    case 't': return 3.0 * radius;
    default: return 2.0 * radius;
  }
}

int dir_rank(char d) { return d == 'r' ? 0 : d == 's' ? 1 : d == 'l' ? 2 : 3; }

class Builder {
 public:
  explicit Builder(const NetworkSpec& spec) : spec_(spec) {}

  BuiltNetwork build() {
    nodes();
    links();
    sink_.throw_if_any();
    movements();
    signals();
    sink_.throw_if_any();
    connections();
    right_of_way();
    sink_.throw_if_any();
    lay_out_lane_shapes(out_.net, node_radius());
    try {
      validate(out_.net);
    } catch (const InputError& e) {
      std::vector<Diagnostic> diags = e.diagnostics();
      for (auto& d : diags)
        if (d.file.empty()) d.file = spec_.file;
      throw InputError(diags);
    }
    return std::move(out_);
  }

 private:
  void error(int line, std::string msg, std::string hint = "") {
    sink_.error({spec_.file, line, 0, std::move(msg), std::move(hint)});
  }

  void nodes() {
    for (const NodeSpec& n : spec_.nodes) {
      if (node_index_.count(n.id)) {
        error(n.line, fmt::format("node '{}' is defined twice", n.id));
        continue;
      }
      if (!(n.radius >= 0.0) || !std::isfinite(n.x) || !std::isfinite(n.y))
        error(n.line, fmt::format("node '{}' needs finite x, y and a radius >= 0", n.id));
      node_index_[n.id] = out_.net.add_node(n.id, n.x, n.y);
      out_.net.nodes.back().kind = n.kind;
    }
  }

  const NodeSpec* node(const std::string& id) const {
    for (const NodeSpec& n : spec_.nodes)
      if (n.id == id) return &n;
    return nullptr;
  }

  std::vector<std::string> node_names() const {
    std::vector<std::string> v;
    for (const NodeSpec& n : spec_.nodes) v.push_back(n.id);
    return v;
  }

  void links() {
    for (const LinkSpec& l : spec_.links) {
      const NodeSpec* a = node(l.from);
      const NodeSpec* b = node(l.to);
      bool ok = true;
      for (const auto& [end, name, n] : {std::tuple{"starts at", l.from, a}, std::tuple{"goes to", l.to, b}}) {
        if (n) continue;
        Diagnostic d = unknown_name("node", name, node_names());
        error(l.line, fmt::format("link '{}' {} node '{}', which does not exist", l.id, end, name), d.hint);
        ok = false;
      }
      if (out_.links.count(l.id)) {
        error(l.line, fmt::format("link '{}' is defined twice", l.id));
        ok = false;
      }
      if (l.lanes < 1 || l.lanes > 16) {
        error(l.line, fmt::format("link '{}' has {} lanes; must be 1 to 16", l.id, l.lanes));
        ok = false;
      }
      if (!(l.speed > 0.0) || !std::isfinite(l.speed)) {
        error(l.line, fmt::format("link '{}' has speed {}; must be > 0 (m/s)", l.id, l.speed));
        ok = false;
      }
      if (!ok) continue;
      if (a == b) {
        error(l.line, fmt::format("link '{}' starts and ends at node '{}'", l.id, l.from));
        continue;
      }
      const double dist = std::hypot(b->x - a->x, b->y - a->y);
      const double length = l.length >= 0.0 ? l.length : dist - a->radius - b->radius;
      if (!(length > 0.0) || !std::isfinite(length)) {
        error(l.line, l.length >= 0.0 || l.length != l.length
                          ? fmt::format("link '{}' has length {}; must be > 0", l.id, l.length)
                          : fmt::format("link '{}' is {:.1f} m between junction edges; its nodes are too close",
                                        l.id, length));
        continue;
      }
      if (l.pocket_lanes < 0 || l.pocket_lanes > 4 || (l.pocket_lanes > 0 && !(l.pocket_length > 0.0 &&
                                                                               l.pocket_length < length))) {
        error(l.line, fmt::format("link '{}' has a pocket of {} lanes and {} m; needs 0-4 lanes and a length "
                                  "between 0 and the link length {:.1f} m",
                                  l.id, l.pocket_lanes, l.pocket_length, length));
        continue;
      }
      const NodeId from = node_index_.at(l.from), to = node_index_.at(l.to);
      heading_[l.id] = std::atan2(b->y - a->y, b->x - a->x);
      BuiltNetwork::Segments seg;
      Network& net = out_.net;
      if (l.pocket_lanes == 0) {
        seg.first = seg.last = add_link(l.id, from, to, l.lanes, length, l.speed);
      } else {
        // the pocket starts at a node of its own, where the leftmost lane widens into it
        const double f = (a->radius + length - l.pocket_length) / dist;
        const NodeId mid = net.add_node(l.id + ".pocket", a->x + f * (b->x - a->x), a->y + f * (b->y - a->y));
        seg.first = add_link(l.id, from, mid, l.lanes, length - l.pocket_length, l.speed);
        seg.last = add_link(l.id + ".pocket", mid, to, l.lanes + l.pocket_lanes, l.pocket_length, l.speed);
        const auto& up = net.link(seg.first).lanes;
        const auto& down = net.link(seg.last).lanes;
        for (int q = 0; q < l.lanes; ++q) net.connect(up[static_cast<std::size_t>(q)], down[static_cast<std::size_t>(q)]);
        for (int q = l.lanes; q < l.lanes + l.pocket_lanes; ++q)
          net.connect(up.back(), down[static_cast<std::size_t>(q)]);
      }
      out_.links[l.id] = seg;
      pocket_[l.id] = l.pocket_lanes;
      net.links[seg.first.index()].priority = net.links[seg.last.index()].priority = l.priority;
    }
  }

  // Each node's radius (m): a described node's own, 0 for the nodes where pockets begin.
  std::vector<double> node_radius() const {
    std::vector<double> r(out_.net.nodes.size(), 0.0);
    for (const NodeSpec& n : spec_.nodes)
      if (const auto it = node_index_.find(n.id); it != node_index_.end()) r[it->second.index()] = n.radius;
    return r;
  }

  LinkId add_link(const std::string& id, NodeId from, NodeId to, int lanes, double length, double speed) {
    const LinkId link = out_.net.add_link(id, from, to);
    for (int q = 0; q < lanes; ++q) out_.net.add_lane(link, length, speed);
    return link;
  }

  // The movements of every described node: explicit connections where given, else generated.
  void movements() {
    std::unordered_map<std::string, std::vector<const ConnectionSpec*>> explicit_at;
    for (const ConnectionSpec& c : spec_.connections) {
      const auto* from = out_.find(c.from);
      const auto* to = out_.find(c.to);
      if (!from || !to) {
        error(c.line, fmt::format("connection from '{}' to '{}' names a link that does not exist", c.from, c.to));
        continue;
      }
      const LinkSpec& fs = link_spec(c.from);
      const LinkSpec& ts = link_spec(c.to);
      if (fs.to != ts.from) {
        error(c.line, fmt::format("connection from '{}' to '{}': the first ends at node '{}', the second starts at '{}'",
                                  c.from, c.to, fs.to, ts.from));
        continue;
      }
      const int from_lanes = static_cast<int>(out_.net.link(from->last).lanes.size());
      const int to_lanes = static_cast<int>(out_.net.link(to->first).lanes.size());
      if (c.from_lane < 0 || c.from_lane >= from_lanes || c.to_lane < 0 || c.to_lane >= to_lanes) {
        error(c.line, fmt::format("connection from '{}' lane {} to '{}' lane {}: the links have {} and {} lanes",
                                  c.from, c.from_lane, c.to, c.to_lane, from_lanes, to_lanes));
        continue;
      }
      explicit_at[fs.to].push_back(&c);
    }
    for (const NodeSpec& n : spec_.nodes) {
      auto& list = movements_[n.id];
      if (auto it = explicit_at.find(n.id); it != explicit_at.end()) {
        for (const ConnectionSpec* c : it->second) {
          const char dir = c->dir ? c->dir : turn_direction(heading_.at(c->from), heading_.at(c->to));
          list.push_back({out_.find(c->from)->last, out_.find(c->to)->first, c->from_lane, c->to_lane, dir, c->from});
        }
        continue;
      }
      for (const LinkSpec& in : spec_.links) {
        if (in.to != n.id || !out_.find(in.id)) continue;
        std::vector<Movement> mine;
        for (const LinkSpec& o : spec_.links) {
          if (o.from != n.id || !out_.find(o.id) || o.to == in.from) continue;  // no U-turns
          const char dir = turn_direction(heading_.at(in.id), heading_.at(o.id));
          if (dir == 't') continue;
          generate(in, o, dir, mine);
        }
        std::stable_sort(mine.begin(), mine.end(),
                         [](const Movement& p, const Movement& q) { return dir_rank(p.dir) < dir_rank(q.dir); });
        list.insert(list.end(), mine.begin(), mine.end());
      }
    }
  }

  const LinkSpec& link_spec(const std::string& id) const {
    for (const LinkSpec& l : spec_.links)
      if (l.id == id) return l;
    PSIM_ASSERT(false, "link spec not found");
  }

  // Lane mapping (docs/scenarios.md): through lanes one to one from the right; a right turn
  // from the rightmost lane to the rightmost lane; a left turn from the pocket lanes (or the
  // leftmost lane without a pocket) to the leftmost lanes.
  void generate(const LinkSpec& in, const LinkSpec& o, char dir, std::vector<Movement>& mine) const {
    const LinkId from = out_.find(in.id)->last, to = out_.find(o.id)->first;
    const int pocket = pocket_.at(in.id);
    const int base = in.lanes;
    const int total = base + pocket;
    const int m = o.lanes;
    auto add = [&](int a, int b) { mine.push_back({from, to, a, b, dir, in.id}); };
    if (dir == 's') {
      for (int q = 0; q < std::min(base, m); ++q) add(q, q);
    } else if (dir == 'r') {
      add(0, 0);
    } else if (pocket > 0) {
      for (int q = 0; q < pocket; ++q) add(base + q, std::max(0, m - pocket + q));
    } else {
      add(total - 1, m - 1);
    }
  }

  void signals() {
    std::unordered_map<std::string, int> count;
    for (const SignalSpec& s : spec_.signals) {
      const NodeSpec* n = node(s.node);
      if (!n) {
        Diagnostic d = unknown_name("node", s.node, node_names());
        error(s.line, fmt::format("signal at node '{}', which does not exist", s.node), d.hint);
        continue;
      }
      if (n->kind != NodeKind::kTrafficLight) {
        error(s.line, fmt::format("signal at node '{}', which is not a traffic-light node (type = \"traffic_light\")",
                                  s.node));
        continue;
      }
      if (++count[s.node] > 1) {
        error(s.line, fmt::format("node '{}' has a second signal program", s.node));
        continue;
      }
      program(s, movements_.at(s.node));
    }
    for (const NodeSpec& n : spec_.nodes)
      if (n.kind == NodeKind::kTrafficLight && !count.count(n.id))
        error(n.line, fmt::format("traffic-light node '{}' has no [[signal]] program", n.id));
  }

  void program(const SignalSpec& s, const std::vector<Movement>& moves) {
    SignalProgram prog;
    prog.id = s.node;
    prog.offset = s.offset;
    const std::size_t n = moves.size();
    if (s.phases.empty()) error(s.line, fmt::format("signal '{}' has no phases", s.node));
    if (!(s.yellow >= 0.0) || !(s.all_red >= 0.0))
      error(s.line, fmt::format("signal '{}': yellow and all_red must be >= 0 s", s.node));
    // the go-set of each phase
    std::vector<std::string> go;
    for (const PhaseSpec& p : s.phases) {
      if (!(p.duration > 0.0) || !std::isfinite(p.duration))
        error(p.line, fmt::format("signal '{}': a phase has duration {}; must be > 0 s", s.node, p.duration));
      if (!p.state.empty()) {
        if (p.state.size() != n)
          error(p.line, fmt::format("signal '{}': phase state '{}' has {} characters; node '{}' has {} link indices",
                                    s.node, p.state, p.state.size(), s.node, n));
        for (char c : p.state)
          if (std::string("GgyrOous").find(c) == std::string::npos)
            error(p.line, fmt::format("signal '{}': unknown state character '{}' (valid: G g y r O o u s)", s.node, c));
        go.push_back(p.state);
        continue;
      }
      std::string state(n, 'r');
      for (const auto& [movements, ch] : {std::pair{&p.green, 'G'}, std::pair{&p.permissive, 'g'}})
        for (const std::string& mv : *movements) {
          const auto colon = mv.find(':');
          const std::string link = mv.substr(0, colon);
          const std::string dirs = colon == std::string::npos ? "slr" : mv.substr(colon + 1);
          if (dirs.empty() || dirs.find_first_not_of("slrt") != std::string::npos) {
            error(p.line, fmt::format("signal '{}': movement '{}' has the direction '{}'; directions are letters of "
                                      "s (straight), l (left), r (right), t (U-turn)",
                                      s.node, mv, dirs));
            continue;
          }
          bool found_link = false, found = false;
          for (std::size_t k = 0; k < n; ++k) {
            if (moves[k].from_name != link) continue;
            found_link = true;
            if (dirs.find(moves[k].dir) == std::string::npos) continue;
            if (state[k] != 'r')
              error(p.line, fmt::format("signal '{}': movement '{}' is listed twice in one phase", s.node, mv));
            state[k] = ch;
            found = true;
          }
          if (!found_link)
            error(p.line, fmt::format("signal '{}': movement '{}' names link '{}', which does not enter node '{}'",
                                      s.node, mv, link, s.node));
          else if (!found)
            error(p.line, fmt::format("signal '{}': link '{}' has no '{}' movement at node '{}'", s.node, link, dirs,
                                      s.node));
        }
      go.push_back(state);
    }
    if (go.size() != s.phases.size() || !sink_.empty()) return;
    for (std::size_t k = 0; k < n; ++k) {
      bool ever = false;
      for (const std::string& g : go) ever = ever || !is_stop_state(g[k]);
      if (!ever)
        error(s.line, fmt::format("signal '{}': the '{}' movement from link '{}' (link index {}) is never green",
                                  s.node, moves[k].dir, moves[k].from_name, k));
    }
    // green phases, each followed by yellow and all-red for the movements that stop next
    for (std::size_t p = 0; p < s.phases.size(); ++p) {
      prog.phases.push_back({s.phases[p].duration, go[p]});
      if (!s.phases[p].state.empty()) continue;
      const std::string& next = go[(p + 1) % go.size()];
      std::string yellow = go[p], red = go[p];
      for (std::size_t k = 0; k < n; ++k) {
        if (is_stop_state(go[p][k])) continue;
        if (is_stop_state(next[k])) {
          yellow[k] = 'y';
          red[k] = 'r';
        }
      }
      if (s.yellow > 0.0) prog.phases.push_back({s.yellow, yellow});
      if (s.all_red > 0.0) prog.phases.push_back({s.all_red, red});
    }
    for (std::size_t p = 0; p < s.phases.size(); ++p) phases_[s.node].push_back({s.phases[p].line, go[p]});
    signal_of_[s.node] = out_.net.add_signal(std::move(prog));
    for (Node& nd : out_.net.nodes)
      if (nd.id == s.node) nd.signal = signal_of_[s.node];
  }

  void connections() {
    Network& net = out_.net;
    for (const NodeSpec& n : spec_.nodes) {
      const auto& moves = movements_.at(n.id);
      const auto sig = signal_of_.find(n.id);
      for (std::size_t k = 0; k < moves.size(); ++k) {
        const Movement& mv = moves[k];
        const LaneId from = net.link(mv.from_link).lanes[static_cast<std::size_t>(mv.from_lane)];
        const LaneId to = net.link(mv.to_link).lanes[static_cast<std::size_t>(mv.to_lane)];
        std::optional<StopLine> stop;
        if (sig != signal_of_.end()) stop = StopLine{sig->second, static_cast<int>(k)};
        LaneId via;
        if (n.radius > 0.0) {
          const LinkId inner = net.add_link(fmt::format(":{}_{}", n.id, k), NodeId(), NodeId(), true);
          const double speed = std::min(net.lane(from).speed_limit, net.lane(to).speed_limit);
          via = net.add_lane(inner, junction_length(mv.dir, n.radius), speed);
        }
        node_connections_[n.id].push_back(net.connect(from, to, mv.dir, stop, via));
      }
    }
  }

  // The right of way of every described node (net/junction.hpp), and at each signal: no phase
  // gives priority ('G') to two movements that conflict.
  void right_of_way() {
    Network& net = out_.net;
    std::vector<int> priority;
    for (const Link& l : net.links) priority.push_back(l.priority);
    for (const NodeSpec& n : spec_.nodes) {
      std::vector<LinkId> major;
      for (const std::string& id : n.major) {
        const auto* seg = out_.find(id);
        if (!seg || link_spec(id).to != n.id) {
          error(n.line, fmt::format("node '{}': major link '{}' does not enter node '{}'", n.id, id, n.id));
          continue;
        }
        major.push_back(seg->last);
      }
      derive_right_of_way(net, node_index_.at(n.id), major, priority);
      const auto it = phases_.find(n.id);
      if (it == phases_.end()) continue;
      const auto& conns = node_connections_[n.id];
      const auto& moves = movements_.at(n.id);
      auto name = [&](std::size_t k) { return fmt::format("{}:{}", moves[k].from_name, moves[k].dir); };
      for (const auto& [line, state] : it->second)
        for (std::size_t a = 0; a < conns.size(); ++a)
          for (std::size_t b = a + 1; b < conns.size(); ++b)
            if (state[a] == 'G' && state[b] == 'G' && connections_conflict(net, conns[a], conns[b]))
              error(line, fmt::format("signal '{}': this phase gives priority to both '{}' and '{}', whose paths cross "
                                      "or merge; make one of them permissive (permissive = [...]) or give them "
                                      "different phases",
                                      n.id, name(a), name(b)));
    }
  }

  const NetworkSpec& spec_;
  BuiltNetwork out_;
  DiagnosticSink sink_;
  std::unordered_map<std::string, NodeId> node_index_;
  std::unordered_map<std::string, double> heading_;  // per described link, radians
  std::unordered_map<std::string, int> pocket_;
  std::unordered_map<std::string, std::vector<Movement>> movements_;
  std::unordered_map<std::string, SignalId> signal_of_;
  std::unordered_map<std::string, std::vector<ConnectionId>> node_connections_;  // by link index
  struct UserPhase {
    int line;
    std::string state;
  };
  std::unordered_map<std::string, std::vector<UserPhase>> phases_;  // per signal node, as given
};

}  // namespace

BuiltNetwork build_network(const NetworkSpec& spec) { return Builder(spec).build(); }

}  // namespace psim
