// What a network run writes (docs/outputs.md, "platoonsim run"): per-trip records, per-route
// and per-class travel-time statistics, report groups, detector crossings, link counts, the
// time-space record and a summary object.
#pragma once
#include <functional>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "io/output_dir.hpp"
#include "io/results/run_result.hpp"
#include "io/scenario_file.hpp"

namespace psim {

struct TravelStats {
  std::size_t trips = 0;
  double mtt = 0.0, std = 0.0;  // s: mean travel time and its sample standard deviation (NaN if < 2 trips)
};
TravelStats travel_stats(const std::vector<double>& tt);

// Trips of a report group (origin and destination links), by class: "ordinary", "equipped", "all".
struct GroupStats {
  TravelStats ordinary, equipped, all;
};
GroupStats group_stats(const RunResult& r, const std::string& from, const std::string& to);

// Means over the arrived trips, as SUMO's --duration-log.statistics prints them (m, m/s, s).
struct TripMeans {
  std::size_t trips = 0;
  double route_length = 0.0, speed = 0.0, duration = 0.0, waiting_time = 0.0, time_loss = 0.0, depart_delay = 0.0;
};
TripMeans trip_means(const RunResult& r);

nlohmann::json network_summary_json(const RunResult& r);

// Files by name and content.
using NamedFiles = std::vector<std::pair<std::string, std::string>>;
// A file of a run's folder: its name, and what writes its content (from a RunResult it refers
// to, which must outlive it).
struct OutputFile {
  std::string name;
  std::function<void(std::ostream&)> write;
};
using OutputFiles = std::vector<OutputFile>;
// Their contents, in memory.
NamedFiles contents(const OutputFiles& files);

// trips.csv, tripinfo.xml, route_stats.csv, class_stats.csv, reports.csv, detectors.csv,
// detector_counts.csv, collisions.csv, teleports.csv, link_counts.csv, trajectories.csv and
// signals.csv (when recorded), the platoon files (when platoons were on), summary.json.
OutputFiles network_output_files(const RunResult& r, const std::vector<ReportSpec>& reports);
// Those files into `out`, written by up to `threads` threads (the same bytes for any number).
void write_network_outputs(OutputDir& out, const RunResult& r, const std::vector<ReportSpec>& reports, int threads = 1);
// Every name a run's folder may hold: network_output_files' (all of them, whatever the run
// recorded), the FCD output's, warnings.txt, and the files `view` and `plot` add.
std::vector<std::string> network_file_names();
// trajectories.csv and signals.csv: the time-space record (none when nothing was recorded).
OutputFiles time_space_files(const RunResult& r);
void write_trips_csv(std::ostream& os, const RunResult& r);
std::string trips_csv(const RunResult& r);
// SUMO's tripinfo output (element <tripinfo>, SUMO's attribute names and units), so that
// SUMO's own analysis tools read it unchanged. Arrived trips, by trip id.
void write_tripinfo_xml(std::ostream& os, const RunResult& r);
std::string tripinfo_xml(const RunResult& r);
void write_platoon_sizes(std::ostream& os, const RunResult& r);
// Per junction (node id): vehicles through its stop lines and how many inside a platoon.
struct NodeCrossings {
  std::string node;
  std::int64_t vehicles = 0, in_platoon = 0;
};
std::vector<NodeCrossings> crossings_by_node(const RunResult& r);
// platoon_events.csv, platoon_sizes.csv, platoon_crossings.csv (runs with platoons on).
OutputFiles platoon_files(const RunResult& r);

}  // namespace psim
