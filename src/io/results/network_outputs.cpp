#include "io/results/network_outputs.hpp"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <sstream>

#include "core/workers.hpp"
#include "io/csv.hpp"
#include "io/xml_file.hpp"

namespace psim {

TravelStats travel_stats(const std::vector<double>& tt) {
  TravelStats s;
  s.trips = tt.size();
  if (tt.empty()) {
    s.mtt = s.std = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double sum = 0.0;
  for (double x : tt) sum += x;
  s.mtt = sum / static_cast<double>(tt.size());
  double ss = 0.0;
  for (double x : tt) ss += (x - s.mtt) * (x - s.mtt);
  s.std = tt.size() > 1 ? std::sqrt(ss / static_cast<double>(tt.size() - 1)) : std::numeric_limits<double>::quiet_NaN();
  return s;
}

GroupStats group_stats(const RunResult& r, const std::string& from, const std::string& to) {
  std::vector<double> ord, eq, all;
  for (const TripRecord& t : r.trips) {
    if (t.origin != from || t.destination != to) continue;
    (t.equipped ? eq : ord).push_back(t.travel_time);
    all.push_back(t.travel_time);
  }
  return {travel_stats(ord), travel_stats(eq), travel_stats(all)};
}

TripMeans trip_means(const RunResult& r) {
  TripMeans m;
  m.trips = r.trips.size();
  if (m.trips == 0) return m;
  for (const TripRecord& t : r.trips) {
    m.route_length += t.route_length;
    m.speed += t.travel_time > 0.0 ? t.route_length / t.travel_time : 0.0;
    m.duration += t.travel_time;
    m.waiting_time += t.waiting;
    m.time_loss += t.time_loss;
    m.depart_delay += t.depart - t.depart_planned;
  }
  const double n = static_cast<double>(m.trips);
  for (double* v : {&m.route_length, &m.speed, &m.duration, &m.waiting_time, &m.time_loss, &m.depart_delay}) *v /= n;
  return m;
}

nlohmann::json network_summary_json(const RunResult& r) {
  const TripMeans m = trip_means(r);
  nlohmann::json j = {{"scenario", r.scenario},
          {"status", r.status},
          {"trip_means", {{"trips", m.trips},
                          {"route_length", m.route_length},
                          {"speed", m.speed},
                          {"duration", m.duration},
                          {"waiting_time", m.waiting_time},
                          {"time_loss", m.time_loss},
                          {"depart_delay", m.depart_delay}}},
          {"equipped", r.equipped_class},
          {"share", r.share},
          {"classes", [&] {
             nlohmann::json c = nlohmann::json::object();
             for (const auto& [name, n] : r.class_counts)
               if (n > 0) c[name] = n;
             return c;
           }()},
          {"demand", r.demand},
          {"inserted", r.inserted},
          {"arrived", r.arrived},
          {"in_network", r.in_network},
          {"waiting", r.waiting},
          {"not_yet_due", r.not_yet_due},
          {"delayed_insertions", r.delayed_insertions},
          {"lane_changes", r.lane_changes},
          {"wall_overshoots", r.wall_overshoots},
          {"collisions", r.collisions},
          {"teleports", r.teleports},
          {"peak_vehicles", r.peak_vehicles},
          {"steps", r.steps},
          {"sim_time", r.sim_time},
          {"vehicle_updates", r.vehicle_updates},
          {"wall_s", r.wall_s},
          {"updates_per_s", r.wall_s > 0.0 ? static_cast<double>(r.vehicle_updates) / r.wall_s : 0.0}};
  if (!r.phase_s.empty()) {
    nlohmann::json phases = nlohmann::json::object();
    for (const auto& [name, seconds] : r.phase_s) phases[name] = seconds;
    j["phase_s"] = phases;
  }
  if (r.removed > 0) j["removed"] = r.removed;
  if (!r.stop_message.empty()) j["stop_message"] = r.stop_message;
  return j;
}

void write_trips_csv(std::ostream& os, const RunResult& r) {
  CsvWriter w(os);
  w.header({"id", "class", "equipped", "origin", "destination", "route", "depart_planned", "depart", "arrival",
            "travel_time", "route_length", "time_loss", "waiting_time", "stops"});
  for (const TripRecord& t : r.trips)
    w.row(t.name.empty() ? std::to_string(t.trip) : t.name, t.cls, t.equipped ? 1 : 0, t.origin, t.destination, t.route, t.depart_planned, t.depart, t.arrival,
          t.travel_time, t.route_length, t.time_loss, t.waiting, t.stops);
}

std::string trips_csv(const RunResult& r) {
  std::ostringstream os;
  write_trips_csv(os, r);
  return os.str();
}

void write_tripinfo_xml(std::ostream& os, const RunResult& r) {
  // each element built in one buffer and written at once, numbers with std::to_chars to 2
  // decimals (as printf's %.2f, which SUMO uses): tens of thousands of trips stay cheap
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<tripinfos>\n";
  std::string out;
  auto attr = [&](const char* name, std::string_view v) {
    out += ' ';
    out += name;
    out += "=\"";
    out += v;
    out += '"';
  };
  auto num = [&](const char* name, double v) {
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 2);
    attr(name, std::string_view(buf, static_cast<std::size_t>(res.ptr - buf)));
  };
  for (const TripRecord& t : r.trips) {
    out.clear();
    const std::string id = xml_escape(t.name.empty() ? std::to_string(t.trip) : t.name);
    out += "    <tripinfo";
    attr("id", id);
    num("depart", t.depart);
    attr("departLane", xml_escape(t.depart_lane));
    num("departPos", t.depart_pos);
    num("departSpeed", t.depart_speed);
    num("departDelay", t.depart - t.depart_planned);
    num("arrival", t.arrival);
    attr("arrivalLane", xml_escape(t.arrival_lane));
    num("arrivalPos", t.arrival_pos);
    num("arrivalSpeed", t.arrival_speed);
    num("duration", t.travel_time);
    num("routeLength", t.route_length);
    num("waitingTime", t.waiting);
    attr("waitingCount", std::to_string(t.stops));
    num("stopTime", t.stop_time);
    num("timeLoss", t.time_loss);
    attr("rerouteNo", "0");
    attr("devices", "tripinfo_" + id);
    attr("vType", xml_escape(t.cls));
    num("speedFactor", t.speed_factor);
    attr("vaporized", "");
    out += "/>\n";
    os.write(out.data(), static_cast<std::streamsize>(out.size()));
  }
  os << "</tripinfos>\n";
}

std::string tripinfo_xml(const RunResult& r) {
  std::ostringstream os;
  write_tripinfo_xml(os, r);
  return os.str();
}

std::vector<NodeCrossings> crossings_by_node(const RunResult& r) {
  std::map<std::int32_t, NodeCrossings> by_node;  // by node index: the nodes in network order
  for (const PlatoonCrossing& c : r.platoon_crossings) {
    NodeCrossings& n = by_node[c.node];
    ++n.vehicles;
    n.in_platoon += c.in_platoon ? 1 : 0;
  }
  std::vector<NodeCrossings> out;
  for (auto& [node, n] : by_node) {
    n.node = r.node_ids[static_cast<std::size_t>(node)];
    out.push_back(n);
  }
  return out;
}

void write_platoon_sizes(std::ostream& os, const RunResult& r) {
  std::vector<std::string> cols{"t"};
  const std::size_t n = r.platoon_sizes.empty() ? 0 : r.platoon_sizes.front().second.size();
  for (std::size_t k = 1; k < n; ++k) cols.push_back(fmt::format("size_{}", k));
  os << CsvWriter::line(cols);
  for (const auto& [t, hist] : r.platoon_sizes) {
    std::vector<std::string> f{CsvWriter::field(t)};
    for (std::size_t k = 1; k < hist.size(); ++k) f.push_back(CsvWriter::field(hist[k]));
    os << CsvWriter::line(f);
  }
}

namespace {

// A CSV file named `name` whose rows `fill` gives a writer.
template <class Fill>
OutputFile csv_file(std::string name, Fill fill) {
  return {std::move(name), [fill](std::ostream& os) {
            CsvWriter w(os);
            fill(w);
          }};
}

}  // namespace

NamedFiles contents(const OutputFiles& files) {
  NamedFiles named;
  for (const OutputFile& f : files) {
    std::ostringstream os;
    f.write(os);
    named.emplace_back(f.name, os.str());
  }
  return named;
}

OutputFiles platoon_files(const RunResult& r) {
  OutputFiles files;
  files.push_back(csv_file("platoon_events.csv", [&r](CsvWriter& w) {
    w.header({"t", "event", "cause", "vehicle", "platoon", "size_ahead", "size_behind"});
    for (const PlatoonEvent& e : r.platoon_events)
      w.row(e.t, e.event, e.cause, e.vehicle.value, e.platoon, e.size_ahead, e.size_behind);
  }));
  files.push_back({"platoon_sizes.csv", [&r](std::ostream& os) { write_platoon_sizes(os, r); }});
  files.push_back(csv_file("platoon_crossings.csv", [&r](CsvWriter& w) {
    w.header({"node", "vehicles", "in_platoon", "share"});
    for (const NodeCrossings& c : crossings_by_node(r))
      w.row(c.node, c.vehicles, c.in_platoon,
            c.vehicles ? static_cast<double>(c.in_platoon) / static_cast<double>(c.vehicles) : 0.0);
  }));
  return files;
}

OutputFiles time_space_files(const RunResult& r) {
  OutputFiles files;
  if (r.trajectories.empty()) return files;
  files.push_back(csv_file("trajectories.csv", [&r](CsvWriter& w) {
    w.header({"t", "trip", "class", "pos", "v"});
    for (const TrajectoryPoint& p : r.trajectories) w.row(p.t, p.trip, p.cls, p.pos, p.v);
  }));
  files.push_back(csv_file("signals.csv", [&r](CsvWriter& w) {
    w.header({"t", "node", "pos", "state"});
    for (const SignalSample& g : r.signals) w.row(g.t, g.node, g.pos, std::string(1, g.state));
  }));
  return files;
}

OutputFiles network_output_files(const RunResult& r, const std::vector<ReportSpec>& reports) {
  OutputFiles files;
  files.push_back({"trips.csv", [&r](std::ostream& os) { write_trips_csv(os, r); }});
  files.push_back({"tripinfo.xml", [&r](std::ostream& os) { write_tripinfo_xml(os, r); }});
  // per route and per class
  for (const bool by_route : {true, false})
    files.push_back(csv_file(by_route ? "route_stats.csv" : "class_stats.csv", [&r, by_route](CsvWriter& w) {
      std::map<std::string, std::vector<double>> groups;
      for (const TripRecord& t : r.trips) groups[by_route ? t.route : t.cls].push_back(t.travel_time);
      w.header({by_route ? "route" : "class", "trips", "mtt", "std"});
      for (const auto& [k, v] : groups) {
        const TravelStats st = travel_stats(v);
        w.row(k, st.trips, st.mtt, st.std);
      }
    }));
  files.push_back(csv_file("reports.csv", [&r, &reports](CsvWriter& w) {
    w.header({"report", "from", "to", "class", "trips", "mtt", "std"});
    for (const ReportSpec& rep : reports) {
      const GroupStats g = group_stats(r, rep.from, rep.to);
      for (const auto& [name, st] : {std::pair{"ordinary", g.ordinary}, {"equipped", g.equipped}, {"all", g.all}})
        w.row(rep.name, rep.from, rep.to, name, st.trips, st.mtt, st.std);
    }
  }));
  files.push_back(csv_file("detectors.csv", [&r](CsvWriter& w) {
    w.header({"detector", "t", "vehicle", "speed"});
    for (const Crossing& c : r.crossings) w.row(r.detector_ids[c.detector.index()], c.t, c.vehicle.value, c.speed);
  }));
  files.push_back(csv_file("detector_counts.csv", [&r](CsvWriter& w) {
    std::vector<std::int64_t> count(r.detector_ids.size(), 0);
    for (const Crossing& c : r.crossings) ++count[c.detector.index()];
    w.header({"detector", "vehicles"});
    for (std::size_t k = 0; k < count.size(); ++k) w.row(r.detector_ids[k], count[k]);
  }));
  files.push_back(csv_file("collisions.csv", [&r](CsvWriter& w) {
    w.header({"t", "vehicle", "lane", "speed", "leader", "leader_lane", "leader_speed", "gap", "cause"});
    for (const CollisionRecord& c : r.collision_records)
      w.row(c.t, c.vehicle, c.lane, c.speed, c.leader, c.leader_lane, c.leader_speed, c.gap, c.cause);
  }));
  files.push_back(csv_file("teleports.csv", [&r](CsvWriter& w) {
    w.header({"t", "vehicle", "lane", "pos", "waited", "leader", "gap"});
    for (const TeleportRecord& t : r.teleport_records)
      w.row(t.t, t.vehicle, t.lane, t.pos, t.waited, t.leader,
            std::isfinite(t.gap) ? t.gap : std::numeric_limits<double>::quiet_NaN());
  }));
  files.push_back(csv_file("link_counts.csv", [&r](CsvWriter& w) {
    w.header({"link", "vehicles"});
    for (const auto& [k, v] : r.link_counts) w.row(k, v);
  }));
  for (auto& f : time_space_files(r)) files.push_back(std::move(f));
  if (r.platoons)
    for (auto& f : platoon_files(r)) files.push_back(std::move(f));
  files.push_back({"summary.json", [&r](std::ostream& os) { os << network_summary_json(r).dump(2) << '\n'; }});
  return files;
}

std::vector<std::string> network_file_names() {
  RunResult all;  // a result with every optional record: a time-space point, platoons on
  all.trajectories.push_back({0.0, 0, "", 0.0, 0.0});
  all.platoons = true;
  std::vector<std::string> names;
  for (const OutputFile& f : network_output_files(all, {})) names.push_back(f.name);
  for (const char* n : {"fcd.xml", "fcd.npz", "network.json", "warnings.txt", "view.html"}) names.emplace_back(n);
  for (const char* figure : {"plot_timespace", "plot_travel_times", "plot_platoon_sizes"})
    for (const char* ext : {".png", ".svg"}) names.push_back(std::string(figure) + ext);
  return names;
}

void write_network_outputs(OutputDir& out, const RunResult& r, const std::vector<ReportSpec>& reports, int threads) {
  // the files are opened in order, then each is written whole by whichever thread takes it
  // next (trips.csv and tripinfo.xml, mostly the largest, first); each has its own stream, so
  // the bytes do not depend on the threads
  const OutputFiles files = network_output_files(r, reports);
  std::vector<std::ostream*> streams;
  for (const OutputFile& f : files) streams.push_back(&out.open(f.name));
  std::atomic<std::size_t> next{0};
  auto write_some = [&](int) {
    for (std::size_t k; (k = next.fetch_add(1)) < files.size();) files[k].write(*streams[k]);
  };
  Workers team(std::clamp(threads, 1, static_cast<int>(files.size())));  // (one: no thread is started)
  team.run(write_some);
}

}  // namespace psim
