#include "io/sumo/export.hpp"

#include <cmath>
#include <fmt/format.h>
#include <pugixml.hpp>
#include <sstream>

#include "core/diag.hpp"


namespace psim {

namespace {

std::string num(double v) { return fmt::format("{:.6g}", v); }

std::string save(const pugi::xml_document& doc) {
  std::ostringstream os;
  doc.save(os, "    ", pugi::format_default, pugi::encoding_utf8);
  return os.str();
}

pugi::xml_node root_of(pugi::xml_document& doc, const char* name) {
  auto decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  return doc.append_child(name);
}

void set(pugi::xml_node n, const char* k, const std::string& v) { n.append_attribute(k) = v.c_str(); }

// A class as a SUMO vType with our parameter values and no speed deviation; the nearest SUMO
// model where SUMO has not ours (docs/sumo.md, "Export"): the paper's IIDM as SUMO's IDM (delta
// = delta2, the free-road exponent; SUMO's IDM has the exponent 2 on the gap term, the paper's
// delta1, and no IIDM branch below the desired gap), the CACC law as SUMO's CACC (tau the CACC
// time gap, tauCACCToACC the time gap of the class it drives as behind a non-CACC vehicle;
// SUMO's CACC law is Milanes and Shladover's, not the IIDM blended with the CAH). Returns what
// differs, for the user.
std::vector<std::string> add_vtype(pugi::xml_node routes, const ClassTable& classes, const VehicleClass& c) {
  std::vector<std::string> notes;
  pugi::xml_node t = routes.append_child("vType");
  set(t, "id", c.name);
  const auto& p = c.params;
  if (c.model_name == "krauss") {
    set(t, "carFollowModel", "Krauss");
    set(t, "sigma", num(p.at("sigma")));
  } else if (c.model_name == "idm" || c.model_name == "iidm-book") {
    set(t, "carFollowModel", "IDM");
    set(t, "delta", num(p.at("delta")));
    if (c.model_name == "iidm-book")
      notes.push_back(fmt::format("class '{}': the book's IIDM is written as SUMO's IDM (no IIDM branch)", c.name));
  } else if (c.model_name == "iidm-paper") {
    set(t, "carFollowModel", "IDM");
    set(t, "delta", num(p.at("delta2")));
    notes.push_back(fmt::format("class '{}': the paper's IIDM is written as SUMO's IDM (delta = delta2 = {}; SUMO's gap "
                                "term has exponent 2, not delta1 = {}, and no IIDM branch below the desired gap)",
                                c.name, num(p.at("delta2")), num(p.at("delta1"))));
  } else if (c.model_name == "cacc") {
    set(t, "carFollowModel", "CACC");
    const double tau_acc = c.standalone.valid() ? kinematics(classes[c.standalone].model).tau : p.at("tau");
    set(t, "tauCACCToACC", num(tau_acc));
    notes.push_back(fmt::format("class '{}': the CACC law is written as SUMO's CACC model (tau {} s behind a CACC "
                                "vehicle, tauCACCToACC {} s behind others; SUMO's CACC law and gains are its own, not the "
                                "IIDM blended with the CAH; platoon management is not exported)",
                                c.name, num(p.at("tau")), num(tau_acc)));
  } else {
    throw InputError(fmt::format("class '{}' uses model '{}', which has no SUMO counterpart; export classes of model "
                                 "krauss, idm, iidm-book, iidm-paper or cacc (--classes FILE)",
                                 c.name, c.model_name));
  }
  set(t, "accel", num(p.at("a_max")));
  set(t, "decel", num(p.at("b")));
  set(t, "emergencyDecel", num(p.at("b_max")));
  set(t, "tau", num(p.at("tau")));
  set(t, "minGap", num(p.at("g_min")));
  set(t, "maxSpeed", num(p.at("v_max")));
  set(t, "length", num(c.length));
  set(t, "speedFactor", "1");
  set(t, "speedDev", "0");
  // platoonsim reads the vType back as this class (SUMO ignores the parameter)
  pugi::xml_node param = t.append_child("param");
  set(param, "key", "platoonsim.class");
  set(param, "value", c.name);
  return notes;
}

// netconvert's node type of a junction kind.
const char* sumo_node_type(NodeKind k) {
  switch (k) {
    case NodeKind::kTrafficLight: return "traffic_light";
    case NodeKind::kRightBeforeLeft: return "right_before_left";
    case NodeKind::kAllwayStop: return "allway_stop";
    case NodeKind::kUnregulated: return "unregulated";
    case NodeKind::kPriority: break;
  }
  return "priority";
}

}  // namespace

std::vector<std::string> export_sumo(const SumoExport& e, OutputDir& out) {
  std::vector<std::string> notes;
  const Network& net = e.net;
  const ClassTable& classes = e.classes;
  const std::string& name = e.name;

  // Nodes and edges, with our lengths (netconvert keeps a given length).
  pugi::xml_document nodes, edges, cons, tll;
  pugi::xml_node nr = root_of(nodes, "nodes"), er = root_of(edges, "edges"), cr = root_of(cons, "connections"),
                 tr = root_of(tll, "tlLogics");
  for (const Node& nd : net.nodes) {
    pugi::xml_node n = nr.append_child("node");
    set(n, "id", nd.id);
    set(n, "x", num(nd.x));
    set(n, "y", num(nd.y));
    set(n, "type", sumo_node_type(nd.kind));
    if (nd.kind == NodeKind::kTrafficLight) set(n, "tl", net.signals[nd.signal.index()].id);
  }
  for (const Link& l : net.links) {
    if (l.internal) continue;
    pugi::xml_node e = er.append_child("edge");
    set(e, "id", l.id);
    set(e, "from", net.nodes[l.from.index()].id);
    set(e, "to", net.nodes[l.to.index()].id);
    set(e, "numLanes", std::to_string(l.lanes.size()));
    set(e, "priority", std::to_string(l.priority));
    set(e, "speed", num(net.lane(l.lanes.front()).speed_limit));
    set(e, "length", num(net.link_length(LinkId(static_cast<int>(&l - net.links.data())))));
  }
  // Signal programs first (netconvert reads a .tll.xml in order), then the lane connections;
  // the signalled ones carry our link index in the .tll.xml.
  for (const SignalProgram& p : net.signals) {
    pugi::xml_node t = tr.append_child("tlLogic");
    set(t, "id", p.id);
    set(t, "type", "static");
    set(t, "programID", "0");
    set(t, "offset", num(p.offset));
    for (const SignalPhase& ph : p.phases) {
      pugi::xml_node x = t.append_child("phase");
      set(x, "duration", num(ph.duration));
      set(x, "state", ph.state);
    }
  }

  for (const Connection& c : net.connections) {
    const Lane& from = net.lane(c.from);
    if (net.link(from.link).internal) continue;
    const Lane& to = net.lane(c.to);
    for (pugi::xml_node root : {cr, tr}) {
      if (root == tr && !c.stop) continue;
      pugi::xml_node x = root.append_child("connection");
      set(x, "from", net.link(from.link).id);
      set(x, "to", net.link(to.link).id);
      set(x, "fromLane", std::to_string(from.index));
      set(x, "toLane", std::to_string(to.index));
      if (root == tr) {
        set(x, "tl", net.signals[c.stop->signal.index()].id);
        set(x, "linkIndex", std::to_string(c.stop->link_index));
      }
    }
  }
  // The demand: one vType per class in use (in class order), one vehicle per trip.
  pugi::xml_document rou;
  pugi::xml_node rr = root_of(rou, "routes");
  std::vector<char> used(classes.size(), 0);
  for (const SumoExportVehicle& v : e.vehicles) used[v.cls.index()] = 1;
  for (std::size_t c = 0; c < classes.size(); ++c)
    if (used[c])
      for (std::string& n : add_vtype(rr, classes, classes[ClassId(static_cast<int>(c))])) notes.push_back(std::move(n));
  for (const SumoExportVehicle& v : e.vehicles) {
    pugi::xml_node x = rr.append_child("vehicle");
    set(x, "id", v.id);
    set(x, "type", classes[v.cls].name);
    set(x, "depart", fmt::format("{:.2f}", v.depart));
    set(x, "departLane", "best");
    set(x, "departSpeed", "max");
    std::string route;
    for (LinkId l : v.route) route += (route.empty() ? "" : " ") + net.link(l).id;
    set(x.append_child("route"), "edges", route);
  }

  // netconvert: keep our lengths, link indices and programs; no turn-speed limit, no
  // turnarounds, no junction joining (as our builder).
  pugi::xml_document ncfg;
  pugi::xml_node nc = ncfg.append_child("configuration");
  auto opt_of = [&](pugi::xml_node sec, const char* k, const std::string& v) { set(sec.append_child(k), "value", v); };
  pugi::xml_node in = nc.append_child("input");
  opt_of(in, "node-files", name + ".nod.xml");
  opt_of(in, "edge-files", name + ".edg.xml");
  opt_of(in, "connection-files", name + ".con.xml");
  opt_of(in, "tllogic-files", name + ".tll.xml");
  opt_of(nc.append_child("output"), "output-file", name + ".net.xml");
  pugi::xml_node proc = nc.append_child("processing");
  opt_of(proc, "no-turnarounds", "true");
  opt_of(proc, "offset.disable-normalization", "true");
  pugi::xml_node junc = nc.append_child("junctions");
  opt_of(junc, "junctions.limit-turn-speed", "-1");
  pugi::xml_document scfg;
  pugi::xml_node sc = scfg.append_child("configuration");
  pugi::xml_node sin = sc.append_child("input");
  opt_of(sin, "net-file", name + ".net.xml");
  opt_of(sin, "route-files", name + ".rou.xml");
  pugi::xml_node time = sc.append_child("time");
  opt_of(time, "end", num(e.end));
  opt_of(time, "step-length", num(e.dt));

  out.write(name + ".nod.xml", save(nodes));
  out.write(name + ".edg.xml", save(edges));
  out.write(name + ".con.xml", save(cons));
  out.write(name + ".tll.xml", save(tll));
  out.write(name + ".rou.xml", save(rou));
  out.write(name + ".netccfg", save(ncfg));
  out.write("run.sumocfg", save(scfg));
  return notes;
}

}  // namespace psim
