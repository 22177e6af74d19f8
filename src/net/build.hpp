// Networks from a plain description (docs/scenarios.md): nodes with coordinates and a
// junction type, links with lane counts and turn pockets, optional explicit connections, and
// signal programs given as phase state strings or as the movements each phase lets go. What
// is not given is generated the way netconvert would: turn directions from the geometry,
// lane-to-lane connections, junction lanes, link indices, yellow and all-red intervals, and
// the right of way of every junction (net/junction.hpp).
//
// Every spec keeps the line it came from, and every problem is reported as file:line.
#pragma once
#include <string>
#include <unordered_map>
#include <vector>

#include "net/network.hpp"

namespace psim {

struct NodeSpec {
  std::string id;
  double x = 0.0, y = 0.0;  // m
  NodeKind kind = NodeKind::kPriority;  // a traffic-light node needs a SignalSpec (net/junction.hpp)
  std::vector<std::string> major;       // priority nodes: the incoming links of the major roads ("": by priority)
  double radius = 10.0;     // m, half the junction's size: the through junction lane is 2 r long
  int line = 0;
};

struct LinkSpec {
  std::string id, from, to;
  int lanes = 1;
  double speed = 13.89;  // m/s
  double length = -1.0;  // m; < 0: the node distance less both junction radii
  int pocket_lanes = 0;  // left-turn pocket lanes added on the last `pocket_length` m
  double pocket_length = 0.0;
  int priority = 0;      // the road's rank at priority junctions (higher: major road)
  int line = 0;
};

struct ConnectionSpec {
  std::string from, to;  // link ids
  int from_lane = 0, to_lane = 0;
  char dir = 0;  // 0: from the geometry
  int line = 0;
};

struct PhaseSpec {
  double duration = 0.0;               // s (the green time when `green` is used)
  std::string state;                   // SUMO state string, or
  std::vector<std::string> green;      // "LINK:DIRS" movements that go with priority ('G'), e.g. "a_in:sr"
  std::vector<std::string> permissive; // and those that go but yield to conflicting traffic ('g')
  int line = 0;
};

struct SignalSpec {
  std::string node;
  double offset = 0.0;   // s, phase 0 begins at t = offset
  double yellow = 3.0;   // s, after each `green` phase for the movements that stop
  double all_red = 1.0;  // s, after the yellow
  std::vector<PhaseSpec> phases;
  int line = 0;
};

struct NetworkSpec {
  std::string file;  // for diagnostics
  std::vector<NodeSpec> nodes;
  std::vector<LinkSpec> links;
  std::vector<ConnectionSpec> connections;
  std::vector<SignalSpec> signals;
};

// The built network and how the description's names map onto it.
struct BuiltNetwork {
  Network net;
  // a described link is one network link, or two when it has a pocket ("ID" then "ID.pocket")
  struct Segments {
    LinkId first, last;
  };
  std::unordered_map<std::string, Segments> links;
  const Segments* find(const std::string& id) const {
    auto it = links.find(id);
    return it == links.end() ? nullptr : &it->second;
  }
};

// Throws InputError with every problem found, each with its file and line.
BuiltNetwork build_network(const NetworkSpec& spec);

// The turn direction from the incoming to the outgoing heading (radians): 's', 'l', 'r', 't'.
char turn_direction(double heading_in, double heading_out);

}  // namespace psim
