// The compiled part of the Python package platoonsim (docs/python.md): one run of a scenario,
// stepped from Python, its state as numpy arrays over the engine's own columns, and its result.
// python/platoonsim/__init__.py wraps it with keyword arguments, docstrings and type hints.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <unordered_set>
#include <vector>

#include "core/diag.hpp"
#include "core/limits.hpp"
#include "io/output_dir.hpp"
#include "io/results/network_outputs.hpp"
#include "run/classes.hpp"
#include "run/load.hpp"
#include "run/fcd.hpp"
#include "run/observers.hpp"
#include "core/workers.hpp"
#include "net/routing.hpp"
#include "sim/phases.hpp"
#include "run/pipeline.hpp"

#include "readouts.hpp"

namespace py = pybind11;

namespace psim::python {

// The options of Simulation(...), as `platoonsim run` takes them (docs/usage.md).
struct Options {
  std::optional<std::string> classes;  // class file (TOML)
  std::optional<double> share;         // % equipped
  std::optional<std::string> equipped; // acc | cacc | acc=1,cacc=1
  std::optional<bool> platoons;
  std::optional<std::int64_t> seed;
  std::optional<double> end;          // s
  std::optional<double> step_length;  // s
  std::optional<std::string> out;     // output folder, written by close()
  bool fcd = false;                   // out/fcd.xml, fcd.npz, network.json
  bool keep_other_files = false;      // write into an out folder that holds files platoonsim did not write
  double fcd_period = 1.0;            // s
  std::optional<int> threads;         // of the step and of routing trips (default: the machine's)
};

void check_range(const char* name, double v, double lo, double hi, bool lo_open = false) {
  if (!std::isfinite(v) || v > hi || (lo_open ? v <= lo : v < lo))
    throw InputError(fmt::format("{} = {} is out of range; must be a finite number in {}{}, {}]", name, v,
                                 lo_open ? "(" : "[", lo, hi));
}

class Simulation {
 public:
  Simulation(const std::string& path, const Options& o) {
    // The scenario and its classes, as `platoonsim run` loads them.
    LoadOptions load;
    if (o.classes) load.classes.class_file = *o.classes;
    if (o.seed) {
      if (*o.seed < 0 || *o.seed > kMaxSeed)
        throw InputError(fmt::format("seed = {} is out of range; must be in [0, {}]", *o.seed, kMaxSeed));
      load.seed = static_cast<std::uint64_t>(*o.seed);
    }
    load.dt = o.step_length;
    load.classes.flag = "classes";
    if (o.threads && (*o.threads < 1 || *o.threads > 1024))
      throw InputError(fmt::format("threads = {} is out of range; must be in [1, 1024]", *o.threads));
    load.threads = o.threads ? *o.threads : default_threads();
    sumo_ = is_sumo_config(path);
    scenario_ = std::make_unique<Scenario>(load_scenario(path, load));

    // The run's equipment, platoon management and end.
    RunOptions run;
    if (o.share) {
      check_range("share", *o.share, 0.0, 100.0);
      run.equipment.share = *o.share;
    }
    if (o.equipped) {
      run.equipment.equipped = parse_class_shares(*o.equipped, scenario_->classes, "equipped");
      run.equipment.text = *o.equipped;
    }
    if (o.platoons) run.platoons = *o.platoons ? 1 : 0;
    run.threads = load.threads;
    if (o.end) {
      check_range("end", *o.end, 0.0, 1e9);
      run.end = *o.end;
    }
    if (o.fcd && !o.out) throw InputError("fcd needs out = DIR");
    check_range("fcd_period", o.fcd_period, 0.0, 86400.0, true);

    // The outputs, written (atomically) by close().
    std::vector<Observer*> extra;
    if (o.out) {
      ManifestOptions manifest;
      manifest.enabled = true;
      manifest.allow_other_files = o.keep_other_files;
      manifest.command = "platoonsim.Simulation(" + path + ")";
      manifest.option = "out";
      manifest.may_write = network_file_names();
      out_ = std::make_unique<OutputDir>(*o.out, manifest);
      if (o.fcd) {
        FcdOptions fcd;
        fcd.period = o.fcd_period;
        fcd_ = std::make_unique<FcdObserver>(
            &out_->open("fcd.xml"), &out_->open("fcd.npz"),
            [this](std::int32_t trip, std::size_t) { return session_->demand().name(trip); }, fcd);
        out_->write("network.json", network_geometry_json(scenario_->net));
        extra.push_back(fcd_.get());
      }
    }
    session_ = std::make_unique<RunSession>(*scenario_, run, extra);
  }

  // Steps n times or until the run is over; returns the steps done.
  std::int64_t step(std::int64_t n) {
    if (n < 0) throw InputError(fmt::format("step(n = {}): n must be >= 0", n));
    std::int64_t k = 0;
    for (; k < n && !live().done(); ++k) session_->step();
    return k;
  }

  // Steps until time t (s) or the end.
  void run_until(std::optional<double> t) {
    if (t) check_range("until", *t, 0.0, 1e9);
    const Step last = t ? live().engine().context().steps(*t) : live().last_step();
    while (!live().done() && live().engine().context().step < last) session_->step();
  }

  // Finishes the run: the final checks, the result, the output folder. Idempotent.
  const RunResult& close() {
    if (!result_) {
      result_ = live().finish();
      if (out_) {
        write_network_outputs(*out_, *result_, scenario_->reports);
        if (sumo_) out_->write("warnings.txt", scenario_->warnings.format());
        out_->commit();
      }
      // the engine stays until the Simulation goes: numpy views of its columns may outlive close()
      fcd_.reset();
      out_.reset();
    }
    return *result_;
  }

  bool closed() const { return result_.has_value(); }
  bool done() const { return closed() || session_->done(); }
  // where the run is (after close(): where it ended)
  double time() const { return session_->engine().time(); }
  std::int64_t step_count() const { return session_->engine().context().step; }
  double dt() const { return session_->engine().context().dt; }
  const Engine& engine() const { return live().engine(); }
  Engine& engine() { return live().engine(); }
  const Scenario& scenario() const { return *scenario_; }
  bool sumo() const { return sumo_; }
  std::string warnings() const { return scenario_->warnings.format(); }

  // A vehicle's id as its input names it (SUMO), or its trip index; "initial.K" for the K-th
  // vehicle placed at t = 0.
  std::string vehicle_id(std::size_t slot) const {
    const std::int32_t trip = engine().vehicles().trip[slot];
    if (trip < 0) return fmt::format("initial.{}", slot);
    return session_->demand().name(trip);
  }

  // A vehicle added now (SUMO's vehicle.add): id (new), route and class indexes, departure
  // time (s; < 0: now), and how its lane, position and speed are chosen (docs/python.md).
  void add_vehicle(const std::string& id, std::int32_t route, std::int32_t cls, double depart, int lane_mode,
                   int lane_index, int pos_mode, double pos, int speed_mode, double speed) {
    if (id.empty()) throw InputError("add: the vehicle id is empty");
    if (names_.empty())
      for (std::size_t k = 0; k < session_->demand().size(); ++k)
        names_.insert(session_->demand().name(static_cast<std::int32_t>(k)));
    if (names_.count(id)) throw InputError(fmt::format("add: vehicle '{}' exists already", id));
    Engine& e = engine();
    if (route < 0 || static_cast<std::size_t>(route) >= e.routes().size())
      throw InputError(fmt::format("add '{}': no route {}", id, route));
    if (cls < 0 || static_cast<std::size_t>(cls) >= e.classes().size())
      throw InputError(fmt::format("add '{}': no class {}", id, cls));
    const Route& r = e.routes()[static_cast<std::size_t>(route)];
    const Link& first = e.network().link(r.links.front());
    ScenarioVehicle v;
    v.id = id;
    v.origin = first.id;
    v.destination = e.network().link(r.links.back()).id;
    Departure& d = v.departure;
    if (depart >= 0.0) check_range("depart", depart, e.time(), 1e9);
    d.step = depart < 0.0 ? e.context().step : e.context().steps(depart);
    d.route = RouteId(route);
    if (lane_mode == 0) {  // a lane index of the first link
      if (lane_index < 0 || static_cast<std::size_t>(lane_index) >= first.lanes.size())
        throw InputError(fmt::format("add '{}': departLane {} does not exist on '{}' ({} lanes)", id, lane_index,
                                     first.id, first.lanes.size()));
      d.lane = first.lanes[static_cast<std::size_t>(lane_index)];
    } else {
      d.lane_choice = static_cast<DepartLane>(lane_mode - 1);
    }
    d.pos = static_cast<DepartPos>(pos_mode);
    d.x = pos;
    d.speed = static_cast<DepartSpeed>(speed_mode);
    if (d.speed == DepartSpeed::kGiven) check_range("departSpeed", speed, 0.0, 1000.0);
    d.v = speed;
    d.draw_key = 0x9e3779b97f4a7c15ULL ^ static_cast<std::uint64_t>(session_->demand().size());
    session_->add_vehicle(std::move(v), ClassId(cls));
    names_.insert(id);
  }

  // The scenario's point detectors: those that are not a signal's own.
  const std::vector<DetectorId>& point_detectors() const {
    if (!points_made_) {
      const auto& dets = scenario_->net.detectors;
      for (std::size_t k = 0; k < dets.size(); ++k)
        if (!dets[k].signal.valid()) points_.push_back(DetectorId(static_cast<std::int32_t>(k)));
      points_made_ = true;
    }
    return points_;
  }

  // The fastest-route search of the network, made at its first use.
  const Router& router() const {
    if (!router_) router_ = std::make_unique<Router>(scenario_->net);
    return *router_;
  }

  // A route added now (SUMO's route.add) from link indexes; returns its index.
  std::int32_t add_route(const std::string& id, const std::vector<std::int32_t>& links) {
    Route r;
    r.id = id;
    for (std::int32_t l : links) {
      if (l < 0 || static_cast<std::size_t>(l) >= engine().network().links.size())
        throw InputError(fmt::format("route '{}': no link {}", id, l));
      r.links.push_back(LinkId(l));
    }
    if (r.links.empty()) throw InputError(fmt::format("route '{}' has no edges", id));
    return engine().add_route(std::move(r)).value;
  }


 private:
  // the session while the run is open
  const RunSession& live() const {
    if (closed()) throw InputError("the simulation is closed");
    return *session_;
  }
  RunSession& live() {
    if (closed()) throw InputError("the simulation is closed");
    return *session_;
  }

  bool sumo_ = false;
  std::unique_ptr<Scenario> scenario_;
  std::unique_ptr<OutputDir> out_;
  std::unique_ptr<FcdObserver> fcd_;
  std::unique_ptr<RunSession> session_;
  std::optional<RunResult> result_;
  std::unordered_set<std::string> names_;
  mutable std::unique_ptr<Router> router_;
  mutable std::vector<DetectorId> points_;
  mutable bool points_made_ = false;  // every vehicle id of the demand (made at the first add)
};

// One column of the vehicle table as a read-only buffer (Python's buffer protocol) that keeps
// `owner`, the Simulation, alive: memoryview(ColumnBuffer) reads the engine's memory without a
// copy and without numpy; numpy.asarray of it is a numpy view of the same memory.
struct ColumnBuffer {
  py::object owner;
  const void* data;
  py::ssize_t size, itemsize;
  const char* format;  // struct-module code: d, i, q, B
};

template <class T, class Column>
py::memoryview column_view(const Column& col, py::handle owner) {
  static_assert(sizeof(typename Column::value_type) == sizeof(T));
  const char* format = std::is_same_v<T, double>         ? "d"
                       : std::is_same_v<T, std::int32_t> ? "i"
                       : std::is_same_v<T, std::int64_t> ? "q"
                                                         : "B";
  ColumnBuffer b{py::reinterpret_borrow<py::object>(owner), col.data(), static_cast<py::ssize_t>(col.size()),
                 static_cast<py::ssize_t>(sizeof(T)), format};
  return py::memoryview(py::cast(std::move(b)));
}

// The ids of a table's rows (lanes, links, signals, routes), in index order.
template <class Rows>
std::vector<std::string> ids_of(const Rows& rows) {
  std::vector<std::string> ids;
  ids.reserve(rows.size());
  for (const auto& r : rows) ids.push_back(r.id);
  return ids;
}

py::dict trip_dict(const TripRecord& t) {
  py::dict d;
  d["id"] = t.name.empty() ? std::to_string(t.trip) : t.name;
  d["trip"] = t.trip;
  d["class"] = t.cls;
  d["origin"] = t.origin;
  d["destination"] = t.destination;
  d["route"] = t.route;
  d["depart_planned"] = t.depart_planned;
  d["depart"] = t.depart;
  d["arrival"] = t.arrival;
  d["duration"] = t.travel_time;
  d["route_length"] = t.route_length;
  d["time_loss"] = t.time_loss;
  d["waiting"] = t.waiting;
  d["stops"] = t.stops;
  d["depart_lane"] = t.depart_lane;
  d["arrival_lane"] = t.arrival_lane;
  d["depart_speed"] = t.depart_speed;
  d["arrival_speed"] = t.arrival_speed;
  d["equipped"] = t.equipped;
  return d;
}

}  // namespace psim::python

PYBIND11_MODULE(_core, m) {
  using namespace psim;
  using psim::python::Options;
  using psim::python::Simulation;
  m.doc() = "The compiled core of platoonsim (docs/python.md); use the platoonsim package.";

  // Bad input and broken runs: the messages the command line prints, as exceptions.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<InvariantViolation> invariant(m, "InvariantViolation", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(input_error.ptr(), e.what());
    } catch (const InvariantViolation& e) {
      PyErr_SetString(invariant.ptr(), e.what());
    }
  });

  py::class_<python::ColumnBuffer>(m, "_ColumnBuffer", py::buffer_protocol())
      .def_buffer([](python::ColumnBuffer& c) {
        return py::buffer_info(const_cast<void*>(c.data), c.itemsize, c.format, 1, {c.size}, {c.itemsize},
                               /*readonly=*/true);
      });

  py::class_<Options>(m, "Options")
      .def(py::init<>())
      .def_readwrite("classes", &Options::classes)
      .def_readwrite("share", &Options::share)
      .def_readwrite("equipped", &Options::equipped)
      .def_readwrite("platoons", &Options::platoons)
      .def_readwrite("seed", &Options::seed)
      .def_readwrite("end", &Options::end)
      .def_readwrite("step_length", &Options::step_length)
      .def_readwrite("out", &Options::out)
      .def_readwrite("fcd", &Options::fcd)
      .def_readwrite("fcd_period", &Options::fcd_period)
      .def_readwrite("keep_other_files", &Options::keep_other_files)
      .def_readwrite("threads", &Options::threads);

  py::class_<Simulation>(m, "Simulation")
      .def(py::init<const std::string&, const Options&>())
      .def("step", &Simulation::step)
      .def("run_until", &Simulation::run_until)
      .def("close",
           [](Simulation& s) {
             return network_summary_json(s.close()).dump();
           })
      .def("_trips",
           [](Simulation& s) {
             py::list trips;
             for (const TripRecord& t : s.close().trips) trips.append(python::trip_dict(t));
             return trips;
           })
      .def_property_readonly("slot_count", [](const Simulation& s) { return s.engine().vehicles().size(); })
      .def_property_readonly("closed", &Simulation::closed)
      .def_property_readonly("done", &Simulation::done)
      .def_property_readonly("time", &Simulation::time)
      .def_property_readonly("step_count", &Simulation::step_count)
      .def_property_readonly("dt", &Simulation::dt)
      .def_property_readonly("warnings", &Simulation::warnings)
      .def_property_readonly("counts",
                             [](const Simulation& s) {
                               const Engine& e = s.engine();
                               py::dict d;
                               d["inserted"] = e.inserted();
                               d["arrived"] = e.arrived();
                               d["in_network"] = e.in_network();
                               d["waiting"] = e.waiting();
                               d["not_yet_due"] = e.not_yet_due();
                               d["collisions"] = e.collisions();
                               d["teleports"] = e.teleports();
                               d["removed"] = e.removed();
                               return d;
                             })
      // The vehicle table's columns, one slot per inserted vehicle (docs/python.md, "State").
      .def("_column",
           [](py::object self, const std::string& name) -> py::memoryview {
             const VehicleTable& v = self.cast<const Simulation&>().engine().vehicles();
             if (name == "position") return python::column_view<double>(v.x, self);
             if (name == "speed") return python::column_view<double>(v.v, self);
             if (name == "acceleration") return python::column_view<double>(v.a, self);
             if (name == "gap") return python::column_view<double>(v.gap, self);
             if (name == "length") return python::column_view<double>(v.length, self);
             if (name == "lane") return python::column_view<std::int32_t>(v.lane, self);
             if (name == "class") return python::column_view<std::int32_t>(v.cls, self);
             if (name == "leader") return python::column_view<std::int32_t>(v.leader, self);
             if (name == "trip") return python::column_view<std::int32_t>(v.trip, self);
             if (name == "active") return python::column_view<std::uint8_t>(v.active, self);
             if (name == "platoon") return python::column_view<std::int32_t>(v.plat_id, self);
             if (name == "role") return python::column_view<std::uint8_t>(v.plat_state, self);
             if (name == "route") return python::column_view<std::int32_t>(v.route, self);
             if (name == "route_pos") return python::column_view<std::int32_t>(v.route_pos, self);
             if (name == "distance") return python::column_view<double>(v.distance, self);
             if (name == "waiting") return python::column_view<double>(v.waiting, self);
             if (name == "time_loss") return python::column_view<double>(v.time_loss, self);
             if (name == "max_speed") return python::column_view<double>(v.max_speed, self);
             if (name == "speed_factor") return python::column_view<double>(v.speed_factor, self);
             if (name == "depart_step") return python::column_view<std::int64_t>(v.depart_step, self);
             if (name == "removed") return python::column_view<std::uint8_t>(v.removed, self);
             if (name == "standing") return python::column_view<std::int32_t>(v.standing, self);
             throw InputError(fmt::format("no vehicle column '{}'", name));
           })
      .def("vehicle_id", [](const Simulation& s, std::size_t slot) {
        if (slot >= s.engine().vehicles().x.size()) throw InputError(fmt::format("no vehicle slot {}", slot));
        return s.vehicle_id(slot);
      })
      .def("_add_vehicle", &Simulation::add_vehicle)
      .def("_add_route", &Simulation::add_route)
      .def("_active_slots",
           [](const Simulation& s) {
             // the slots of the vehicles on lanes now, lane by lane, front first
             const Engine& e = s.engine();
             std::vector<std::int32_t> out;
             out.reserve(e.in_network());
             for (std::size_t l = 0; l < e.network().lanes.size(); ++l)
               for (VehicleId i : e.lane_order(LaneId(static_cast<std::int32_t>(l)))) out.push_back(i.value);
             std::sort(out.begin(), out.end());
             return out;
           })
      .def_property_readonly("lane_ids",
                             [](const Simulation& s) { return python::ids_of(s.engine().network().lanes); })
      .def_property_readonly("class_names",
                             [](const Simulation& s) {
                               return s.engine().classes().names();
                             })
      // Signals: ids, and each one's phase index and state string now.
      .def_property_readonly("signal_ids",
                             [](const Simulation& s) { return python::ids_of(s.engine().network().signals); })
      .def("_set_signal_phase",
           [](Simulation& s, std::size_t k, int phase, double duration) {
             if (k >= s.engine().network().signals.size()) throw InputError(fmt::format("no signal {}", k));
             s.engine().set_signal_phase(SignalId(static_cast<std::int32_t>(k)), phase, duration);
           })
      // Point detectors (not a signal's own): ids, and the fronts that crossed each in the last step.
      .def_property_readonly("detector_ids",
                             [](const Simulation& s) {
                               std::vector<std::string> ids;
                               for (DetectorId d : s.point_detectors())
                                 ids.push_back(s.engine().network().detectors[d.index()].id);
                               return ids;
                             })
      .def("_detector_last_step",
           [](const Simulation& s, std::size_t k) {
             // k: an index into detector_ids
             if (k >= s.point_detectors().size()) throw InputError(fmt::format("no detector {}", k));
             const python::DetectorReading r = python::read_detector(s.engine(), s.point_detectors()[k]);
             return py::make_tuple(r.slots, r.mean_speed, r.occupancy, r.crossed);
           })
      // Lanes and links: a set of lanes' vehicles now (SUMO's lane and edge last-step values).
      .def("_lanes_last_step",
           [](const Simulation& s, const std::vector<std::int32_t>& lanes) {
             const Engine& e = s.engine();
             std::vector<LaneId> ids;
             for (std::int32_t l : lanes) {
               if (l < 0 || static_cast<std::size_t>(l) >= e.network().lanes.size())
                 throw InputError(fmt::format("no lane {}", l));
               ids.push_back(LaneId(l));
             }
             const python::OccupancyReading r = python::read_lanes(e, ids);
             return py::make_tuple(r.vehicles, r.mean_speed, r.halting, r.occupancy, r.slots);
           })
      .def_property_readonly("link_ids",
                             [](const Simulation& s) { return python::ids_of(s.engine().network().links); })
      .def_property_readonly("_lane_table",
                             [](const Simulation& s) {
                               // per lane: link, index on it, length, speed limit
                               py::list rows;
                               for (const Lane& l : s.engine().network().lanes)
                                 rows.append(py::make_tuple(l.link.value, l.index, l.length, l.speed_limit));
                               return rows;
                             })
      .def_property_readonly("_link_internal",
                             [](const Simulation& s) {
                               std::vector<bool> v;
                               for (const Link& l : s.engine().network().links) v.push_back(l.internal);
                               return v;
                             })
      .def_property_readonly("route_ids",
                             [](const Simulation& s) {
                               std::vector<std::string> ids;
                               for (std::size_t r = 0; r < s.engine().routes().size(); ++r)
                                 ids.push_back(s.engine().routes()[r].id);
                               return ids;
                             })
      .def("_route_links",
           [](const Simulation& s, std::size_t r) {
             const auto& routes = s.engine().routes();
             if (r >= routes.size()) throw InputError(fmt::format("no route {}", r));
             std::vector<std::int32_t> links;
             for (LinkId l : routes[r].links) links.push_back(l.value);
             return links;
           })
      .def("_arrivals_since",
           [](const Simulation& s, std::size_t k) {
             const auto& a = s.engine().arrivals();
             std::vector<std::int32_t> out;
             for (std::size_t j = std::min(k, a.size()); j < a.size(); ++j) out.push_back(a[j].value);
             return out;
           })
      .def_property_readonly("_arrived_count", [](const Simulation& s) { return s.engine().arrived(); })
      .def("_poses",
           [](const Simulation& s) {
             const Engine& e = s.engine();
             py::array_t<double> a({static_cast<py::ssize_t>(e.vehicles().size()), py::ssize_t{3}});
             python::vehicle_poses(e, a.mutable_data());
             return a;
           })
      .def("_signal_timing",
           [](const Simulation& s, std::size_t k) {
             // the signal's program (state, duration, min, max per phase) and its next switch, s
             const Engine& e = s.engine();
             if (k >= e.network().signals.size()) throw InputError(fmt::format("no signal {}", k));
             const SignalProgram& p = e.network().signals[k];
             const SignalState& st = e.signals();
             py::list phases;
             for (const SignalPhase& ph : p.phases) phases.append(py::make_tuple(ph.state, ph.duration, ph.min(), ph.max()));
             double next;
             if (p.actuated || st.switched[k]) {
               next = static_cast<double>(st.next_check[k]) * e.context().dt;
             } else {
               double elapsed = 0.0;
               // the phase shown now is the one of the step just done (at 0: of the first step)
               const double shown = fixed_time_shown(e.config(), std::max(0.0, e.time() - e.context().dt));
               const std::size_t ph = p.phase_index_at(shown, &elapsed);
               next = shown - elapsed + p.phases[ph].duration;
             }
             return py::make_tuple(phases, next, p.actuated.has_value());
           })
      .def("_signal_links",
           [](const Simulation& s, std::size_t k) {
             // the connections signal k controls: (link index, from lane, to lane, via lane or -1)
             const Network& net = s.engine().network();
             if (k >= net.signals.size()) throw InputError(fmt::format("no signal {}", k));
             py::list rows;
             for (const Connection& c : net.connections)
               if (c.stop && c.stop->signal.index() == k)
                 rows.append(py::make_tuple(c.stop->link_index, c.from.value, c.to.value,
                                            c.via.valid() ? c.via.value : -1));
             return rows;
           })
      .def_property_readonly("_class_table",
                             [](const Simulation& s) {
                               // per class: name, length, desired speed, a_max, b, b_max, g_min, tau
                               const Engine& e = s.engine();
                               py::list rows;
                               for (std::size_t c = 0; c < e.classes().size(); ++c) {
                                 const ClassProfile& p = e.model().profile[c];
                                 rows.append(py::make_tuple(e.classes().all()[c].name, e.classes().all()[c].length,
                                                            p.v_max, p.a_max, p.b, p.b_max, p.g_min, p.tau));
                               }
                               return rows;
                             })
      // Commands to vehicle `slot` (sim/commands.cpp, docs/python.md "Control").
      .def("_set_speed", [](Simulation& s, std::int32_t k, double v) { s.engine().set_speed(VehicleId(k), v); })
      .def("_slow_down",
           [](Simulation& s, std::int32_t k, double v, double d) { s.engine().slow_down(VehicleId(k), v, d); })
      .def("_set_max_speed",
           [](Simulation& s, std::int32_t k, double v) { s.engine().set_max_speed(VehicleId(k), v); })
      .def("_change_lane",
           [](Simulation& s, std::int32_t k, int lane, double d) { s.engine().change_lane(VehicleId(k), lane, d); })
      .def("_remove", [](Simulation& s, std::int32_t k) { s.engine().remove_vehicle(VehicleId(k)); })
      .def("_set_route",
           [](Simulation& s, std::int32_t k, std::int32_t r) { s.engine().set_route(VehicleId(k), RouteId(r)); })
      .def("_set_class",
           [](Simulation& s, std::int32_t k, std::int32_t c) { s.engine().set_class(VehicleId(k), ClassId(c)); })
      .def("_platoon_leave",
           [](Simulation& s, std::int32_t k, double hold) { s.engine().platoon_leave(VehicleId(k), hold); })
      .def("_platoon_join", [](Simulation& s, std::int32_t k) { s.engine().platoon_join(VehicleId(k)); })
      .def("_platoons",
           [](const Simulation& s, std::size_t min_size) {
             // the platoons of at least min_size (>= 1) members now: (id, member slots front first)
             const Engine& e = s.engine();
             py::list rows;
             for (std::size_t p = 0; p < e.platoons().size(); ++p) {
               const auto& m = e.platoons()[p].members;
               if (m.empty() || m.size() < min_size) continue;
               std::vector<std::int32_t> slots;
               for (VehicleId i : m) slots.push_back(i.value);
               rows.append(py::make_tuple(p, slots));
             }
             return rows;
           })
      .def("_shortest_links",
           [](const Simulation& s, std::int32_t from, std::int32_t to) {
             // the fastest link sequence from the start of `from` to the end of `to` (empty: none)
             const Network& net = s.engine().network();
             if (from < 0 || to < 0 || static_cast<std::size_t>(from) >= net.links.size() ||
                 static_cast<std::size_t>(to) >= net.links.size())
               throw InputError("no such link");
             std::vector<std::int32_t> out;
             for (LinkId l : s.router().shortest(LinkId(from), LinkId(to)).links) out.push_back(l.value);
             return out;
           })
      .def("_signal", [](const Simulation& s, std::size_t k) {
        const SignalState& st = s.engine().signals();
        if (k >= st.phase.size()) throw InputError(fmt::format("no signal {}", k));
        return py::make_tuple(st.phase[k], std::string(st.state[k]));
      });
}
