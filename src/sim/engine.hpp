// The engine (docs/engine.md): an immutable model (sim/model.hpp) and the mutable data
// (sim/data.hpp), set up before a run and stepped by step(), the one list of phases
// (sim/step.cpp, sim/phases.hpp). Readers and experiments use this interface only.
#pragma once
#include <algorithm>
#include <memory>
#include <vector>

#include "core/diag.hpp"
#include "core/workers.hpp"
#include "sim/data.hpp"
#include "sim/model.hpp"
#include "sim/phase_clock.hpp"

namespace psim {

// The run stopped because a vehicle stood still for gridlock_time; says where.
class Gridlock : public InvariantViolation {
 public:
  using InvariantViolation::InvariantViolation;
};

class Engine {
 public:
  // Validates the network and the configuration (InputError).
  Engine(const Network& net, const ClassTable& classes, SimConfig cfg);

  // Place a vehicle now (initial conditions). Throws InputError if it does not fit.
  VehicleId add_vehicle(ClassId cls, LaneId lane, double x, double v, RouteId route = RouteId());
  // A route vehicles can follow; throws InputError if its links are not connected.
  RouteId add_route(Route route);
  // The same with its lane plan already made (plan_route of this network).
  RouteId add_route(Route route, RoutePlan plan);
  // Routes 0 .. routes.size() - 1 with their plans, not copied: they must outlive the engine
  // (a scenario's, shared by all its runs). Only before any other route is added.
  void share_routes(const std::vector<Route>& routes, const std::vector<RoutePlan>& plans);
  // Insert a vehicle at its departure step, or later if its entry point is occupied.
  void schedule(const Departure& d);
  // Room for n vehicles (the demand's size) in the queue of departures and the vehicle table:
  // neither then grows, and moves, as vehicles are scheduled and enter. Results do not depend on it.
  void reserve_vehicles(std::size_t n) {
    data_.queue.pending.reserve(data_.queue.pending.size() + n);
    data_.veh.reserve(n);
  }

  // Signal s shows `phase` from now for `duration` s (the phase's own duration when < 0), then
  // runs its phases in order from there (sim/phases.hpp, switch_signal). Throws InputError.
  void set_signal_phase(SignalId s, int phase, double duration = -1.0);

  // Commands to a vehicle in the network, between steps (sim/commands.cpp, docs/python.md):
  // SUMO's setSpeed (v < 0: the model drives again), slowDown, setMaxSpeed, changeLane and
  // remove. Throw InputError.
  void set_speed(VehicleId i, double v);
  void slow_down(VehicleId i, double v, double duration);
  void set_max_speed(VehicleId i, double v);
  void change_lane(VehicleId i, int lane_index, double duration);
  void remove_vehicle(VehicleId i);
  // A new route from the link it is on (SUMO's setRoute: the route's first link is the
  // vehicle's current one; not on a junction lane, not with stops ahead).
  void set_route(VehicleId i, RouteId r);
  // A new class (SUMO's setType): its model, length and platoon role from the next step; a
  // longer vehicle needs the room behind it.
  void set_class(VehicleId i, ClassId c);
  // Platoon requests (docs/platoons.md): i leaves its platoon now and starts no join for
  // `hold` s; platoon_join ends such a hold (it joins the platoon ahead when the join rules
  // allow, as any standalone CACC vehicle does).
  void platoon_leave(VehicleId i, double hold);
  void platoon_join(VehicleId i);

  // The threads of the step's parallel phases (docs/engine.md, "Threads"); 1 by default.
  // Results are the same for any number.
  // part_vehicles: the fewest vehicles a thread's part of the lanes gets (tests lower it).
  void set_threads(int threads, int part_vehicles = 2000);
  // Every `every` steps (0: never, the default) the vehicles' slots are renumbered in lane
  // order (docs/engine.md, "Vehicles in lane order"): results stay the same to the bit, but a
  // VehicleId held from before names another vehicle after; vehicles().slot_of_key maps a
  // vehicle's key (its slot when added) to its slot now. Not with platoon management (its
  // events and crossings name vehicles by slot).
  // from_vehicles: a renumbering waits for that many vehicles in the network (with fewer, the
  // columns the phases read fit in a core's cache anyway, and permuting them costs more than it
  // saves; tests lower it).
  static constexpr std::size_t kRenumberFrom = 8192;
  void set_renumbering(Step every, std::size_t from_vehicles = kRenumberFrom);

  void step();             // one step of the phase list (step.cpp)
  void run(Step n);        // n steps, then the invariant check on the final state
  void check_final_state();  // the leader table of the current state, with the no-collision check

  const SimModel& model() const { return model_; }
  const SimData& data() const { return data_; }
  const Network& network() const { return model_.net; }
  const ClassTable& classes() const { return model_.classes; }
  const SimConfig& config() const { return model_.cfg; }
  const VehicleTable& vehicles() const { return data_.veh; }
  const StepContext& context() const { return data_.ctx; }
  double time() const { return data_.ctx.t(); }
  const std::vector<Crossing>& crossings() const { return data_.detectors.crossings; }
  const std::vector<VehicleId>& lane_order(LaneId l) const { return data_.lanes.of(l); }
  const SignalState& signals() const { return data_.signals; }

  const RouteTable& routes() const { return model_.routes; }
  const RoutePlan& plan(RouteId r) const { return model_.routes.plan(r); }
  // Vehicles that left the network, in the order they left.
  const std::vector<VehicleId>& arrivals() const { return data_.arrivals; }

  const Counters& counters() const { return data_.counters; }
  std::int64_t vehicle_updates() const { return data_.counters.vehicle_updates; }
  std::int64_t delayed_insertions() const { return data_.counters.delayed_insertions; }
  std::int64_t lane_changes() const { return data_.counters.lane_changes; }
  std::int64_t wall_overshoots() const { return data_.counters.wall_overshoots; }
  std::int64_t collisions() const { return data_.counters.collisions; }
  const std::vector<CollisionEvent>& collision_events() const { return data_.counters.collision_events; }
  const std::vector<TeleportEvent>& teleport_events() const { return data_.counters.teleport_events; }
  std::int64_t teleports() const { return data_.counters.teleports; }
  // The wall time of each phase of the step, summed over the steps from now on (sim/phase_clock.hpp).
  void time_phases() { phase_clock_.enable(); }
  const PhaseClock& phase_clock() const { return phase_clock_; }
  // Departures that are due but wait for room at their entry, and those not yet due.
  std::size_t waiting() const { return data_.queue.still_waiting(); }
  std::size_t not_yet_due() const { return data_.queue.not_yet_due(); }
  std::size_t inserted() const { return data_.veh.size(); }
  std::size_t arrived() const { return data_.arrivals.size(); }
  std::size_t removed() const { return data_.removed.size(); }
  std::size_t in_network() const { return data_.veh.size() - data_.arrivals.size() - data_.removed.size(); }

  // Platoon management (platoons.cpp): per vehicle state, the platoons, events, crossings.
  PlatoonState platoon_state(VehicleId i) const { return data_.veh.plat_state[i.index()]; }
  std::int32_t platoon_of(VehicleId i) const { return data_.veh.plat_id[i.index()]; }
  const std::vector<Platoon>& platoons() const { return data_.platoons.platoons; }
  const std::vector<PlatoonEvent>& platoon_events() const { return data_.platoons.events; }
  const std::vector<PlatoonCrossing>& platoon_crossings() const { return data_.platoons.crossings; }
  // Whether vehicle i drives with its cooperative (CACC) model now.
  bool uses_cooperative_model(VehicleId i) const;

 private:
  // The lanes cut into parts for this step's phases on threads, with a buffer for each part.
  void cut_lanes();

  SimModel model_;
  SimData data_;
  std::unique_ptr<Workers> workers_;
  int part_vehicles_ = 2000;  // the fewest vehicles of a part (sim/lane_parts.hpp)
  // Insertion's dry tries on the threads (sim/insert.cpp) from this many first departures at
  // their entry points: 256, or fewer where parts may be smaller (tests).
  std::size_t dry_tries_from() const { return static_cast<std::size_t>(std::min(256, part_vehicles_)); }
  Step renumber_every_ = 0;   // steps between two renumberings, 0: none
  std::size_t renumber_from_ = kRenumberFrom;  // vehicles in the network for a renumbering
  PhaseClock phase_clock_;                     // off unless time_phases()
};

}  // namespace psim
