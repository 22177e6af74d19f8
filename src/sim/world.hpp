// The mutable simulation state on an immutable network and class table
// (MuJoCo's model/data split): vehicles, per-lane order, signal states, detector records.
// One step is the phase list in step.cpp.
#pragma once
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/diag.hpp"
#include "core/ids.hpp"
#include "core/time.hpp"
#include "model/lane_change/mobil.hpp"
#include "model/vehicle_class.hpp"
#include "net/network.hpp"
#include "net/route.hpp"
#include "sim/accel_batch.hpp"
#include "sim/platoons.hpp"
#include "sim/vehicle_table.hpp"

namespace psim {

// Lane changing (sim/lane_change.cpp): MOBIL for discretionary changes, and mandatory
// changes towards the lanes that continue on the route.
struct LaneChangeConfig {
  bool enabled = true;
  MobilParams mobil;
  double interval = 0.5;             // s, each vehicle considers a change this often (staggered)
  double discretionary_interval = 0.0;  // s, and a discretionary one this often (0: at every consideration)
  double cooldown = 3.0;             // s, no discretionary change this soon after the last one
  double mandatory_distance = 250.0; // m, a lane that leaves the route within this is left
  double b_safe_mandatory = 8.0;     // m/s^2, MOBIL's b_safe for mandatory changes (drivers accept
                                     // shorter gaps when they must leave the lane)
  double force_after = 10.0;         // s standing at the lane end, after which any gap the new
                                     // follower can stop behind is taken
};

struct SimConfig {
  double dt = 0.05;          // s, step length
  double lookahead = 1000.0; // m, how far ahead leaders are searched across lanes
  std::uint64_t seed = 0;    // key of the random stream of stochastic models (Krauss dawdling)
  LaneChangeConfig lane_change;
  PlatoonConfig platoons;
  double gridlock_time = 300.0;  // s, a vehicle standing this long stops the run as gridlock
  // What a collision (a negative gap to the leader) does: stop the run as an invariant
  // violation (the paper's experiments), or, as SUMO's --collision.action warn, count it
  // and go on with the follower held behind the leader (SUMO files, issue 6).
  enum class OnCollision { kStop, kCount };
  OnCollision on_collision = OnCollision::kStop;
  // After gridlock_time standing: false stops the run (Gridlock); true teleports the vehicle
  // along its route as SUMO's --time-to-teleport does (sim/teleport.cpp).
  bool teleport = false;
  // A vehicle that can stop does not enter a junction lane while the lane after it has no
  // room for it (SUMO's junction blocking rule; SUMO files).
  bool keep_clear = false;

  static SimConfig with_dt(double dt) {
    SimConfig c;
    c.dt = dt;
    return c;
  }
};

// "" if the configuration is valid, else what is wrong (the scenario reader adds the place).
std::string check_config(const LaneChangeConfig& lc);
std::string check_config(const PlatoonConfig& pc);

// The run stopped because a vehicle stood still for gridlock_time; says where.
class Gridlock : public InvariantViolation {
 public:
  using InvariantViolation::InvariantViolation;
};

// One front-bumper crossing of a point detector (SPEC section 3).
struct Crossing {
  DetectorId detector;
  VehicleId vehicle;
  ClassId cls;
  Step step;       // the step during which the front crossed: (t, t + dt]
  double t;        // s, interpolated crossing time
  double headway;  // s, since the previous crossing at this detector (NaN for the first)
  double gap;      // m, gap to the leader at the start of the crossing step (inf: none)
  double speed;    // m/s, at the crossing
  double accel;    // m/s^2, applied during the crossing step
};

// A stop on a vehicle's route (SUMO's <stop>, a bus at its bus stop): on the link at route
// position `route_pos`, in whatever lane the vehicle is, its front stands at `pos` for
// `duration` steps, then it drives on.
struct VehicleStop {
  std::int32_t route_pos = 0;
  double pos = 0.0;   // m, lane-local
  Step duration = 0;
};

// A vehicle that waits to enter the network at its departure step.
struct Departure {
  Step step;
  ClassId cls;
  LaneId lane;                // invalid: the best lane of the route's first link
  double x = -1.0;            // m, front position; < 0: the vehicle's length (tail at the lane start)
  double v = -1.0;            // m/s; < 0: the fastest safe speed up to the speed limit
  RouteId route = RouteId();  // invalid: no route (follow first connections)
  std::int32_t trip = -1;     // demand index, kept in the trip record
  double speed_factor = 1.0;  // desired speed = this times the speed limit (SUMO's speedFactor)
  std::vector<VehicleStop> stops;  // in route order
};

class World {
 public:
  World(const Network& net, const ClassTable& classes, SimConfig cfg);

  // Place a vehicle now (initial conditions). Throws InputError if it overlaps.
  VehicleId add_vehicle(ClassId cls, LaneId lane, double x, double v, RouteId route = RouteId());
  // A route vehicles can follow; throws InputError if its links are not connected.
  RouteId add_route(Route route);
  // Insert a vehicle at its departure step, or later if its entry point is occupied.
  void schedule(const Departure& d);

  void step();            // one step of the phase list (step.cpp)
  void run(Step n);       // n steps, then the invariant check on the final state

  const Network& network() const { return net_; }
  const ClassTable& classes() const { return classes_; }
  const VehicleTable& vehicles() const { return veh_; }
  const StepContext& context() const { return ctx_; }
  double time() const { return ctx_.t(); }
  const std::vector<Crossing>& crossings() const { return crossings_; }
  const std::vector<VehicleId>& lane_order(LaneId l) const { return lane_order_[l.index()]; }

  const std::vector<Route>& routes() const { return routes_; }
  const RoutePlan& plan(RouteId r) const { return plans_[r.index()]; }
  // Vehicles that left the network, in the order they left.
  const std::vector<VehicleId>& arrivals() const { return arrivals_; }

  std::int64_t vehicle_updates() const { return vehicle_updates_; }
  std::int64_t delayed_insertions() const { return delayed_insertions_; }
  std::int64_t lane_changes() const { return lane_changes_; }
  // Vehicles held at the end of a lane they overran by up to 0.5 m (reported, not hidden).
  std::int64_t wall_overshoots() const { return wall_overshoots_; }
  // Collisions counted under OnCollision::kCount (a vehicle that comes to overlap its leader).
  std::int64_t collisions() const { return collisions_; }
  std::int64_t teleports() const { return teleports_; }
  // Departures that are due but wait for room at their entry, and those not yet due.
  std::size_t waiting() const { return waiting_.size(); }
  std::size_t not_yet_due() const { return pending_.size() - next_pending_; }
  std::size_t inserted() const { return veh_.size(); }
  std::size_t arrived() const { return arrivals_.size(); }
  std::size_t in_network() const { return veh_.size() - arrivals_.size(); }

  // Platoon management (platoons.cpp): per vehicle state, the platoons, events, crossings.
  PlatoonState platoon_state(VehicleId i) const { return plat_state_[i.index()]; }
  std::int32_t platoon_of(VehicleId i) const { return plat_id_[i.index()]; }
  const std::vector<Platoon>& platoons() const { return platoons_; }
  const std::vector<PlatoonEvent>& platoon_events() const { return plat_events_; }
  const std::vector<PlatoonCrossing>& platoon_crossings() const { return plat_crossings_; }
  // Whether vehicle i drives with its cooperative (CACC) model now.
  bool uses_cooperative_model(VehicleId i) const { return cooperative_mode(i.index()); }

  // The leader table for the current state; also checks "no collision".
  void find_leaders();

 private:
  // The nearest thing ahead of the k-th vehicle (front first) of lane l, from the state at t.
  struct Ahead {
    VehicleId leader;       // invalid: an obstacle, a holding stop line, or nothing
    double gap = kNoGap;    // m; kNoGap: free road within the look-ahead
  };
  static constexpr double kNoGap = std::numeric_limits<double>::infinity();
  Ahead nearest_ahead(std::size_t l, std::size_t k) const;
  // The nearest thing ahead of vehicle i if its front were at x on lane l, where
  // `first_ahead` is the number of vehicles of l ahead of x and `wall` is where l ends for
  // i's route (wall_on).
  Ahead ahead_at(LaneId l, double x, VehicleId i, std::size_t first_ahead, double wall) const;
  // A vehicle whose lane does not continue on its route must stop at the lane end (its
  // "wall", kept in veh_.wall) even while it follows a vehicle that goes on: the wall
  // replaces the leader when it is nearer than where that leader could stop.
  void apply_wall(Ahead& a, VehicleId i, double dist_to_wall) const {
    const std::size_t c = veh_.cls[i.index()].index();
    const double g = dist_to_wall + class_g_min_[c];
    if (!(g < a.gap)) return;
    if (a.leader.valid()) {
      const double v_l = veh_.v[a.leader.index()];
      if (g > a.gap + v_l * v_l / (2.0 * class_b_[c])) return;
    }
    a = {VehicleId(), g};
  }
  double wall_on(VehicleId i, LaneId l) const;  // lane-local x of l's end if i must leave l, else inf
  void update_wall(VehicleId i) { veh_.wall[i.index()] = wall_on(i, veh_.lane[i.index()]); }
  // Records the leader columns; a negative gap is a collision (InvariantViolation, or
  // counted and clamped to 0 under OnCollision::kCount).
  void store_leader(VehicleId i, Ahead& a) {
    constexpr double kTolerance = 1e-9;  // m, rounding allowance of the no-collision check
    veh_.leader[i.index()] = a.leader;
    veh_.gap[i.index()] = a.gap;
    if (a.gap < -kTolerance) {
      if (cfg_.on_collision == SimConfig::OnCollision::kStop) collision(i, a.leader, a.gap);
      if (!veh_.overlapping[i.index()]) ++collisions_;
      veh_.overlapping[i.index()] = 1;
      a.gap = veh_.gap[i.index()] = 0.0;  // the kernel sees a touching leader: it stops
    } else {
      veh_.overlapping[i.index()] = 0;
    }
  }

  // Phases (step.cpp).
  void insert_departures();
  void update_signals();
  void change_lanes();
  void manage_platoons();
  void leaders_and_accelerations();
  void integrate_and_move();
  // Detectors on `lane` crossed while the front moved over [from, to) in lane coordinates.
  void detect(VehicleId i, LaneId lane, double from, double to, double v0, double a);

  // Helpers (leaders.cpp).
  // The connection vehicle i takes at the end of `lane` when it is at route position pos;
  // invalid: none (`leaves` tells whether it leaves the network there or must change lanes).
  ConnectionId next_connection(VehicleId i, LaneId lane, std::int32_t pos, bool* leaves) const;
  bool stop_line_blocks(const Connection& c, VehicleId i, double dist_to_line) const;
  // How far i travels braking at its comfortable b from now (the Euler sum for speed models).
  double brake_distance(VehicleId i) const;
  // Right of way (leaders.cpp): whether c is a minor movement now; whether i, `dist` before
  // the point where it waits (the stop line, or c.wait inside the junction), must wait there
  // for a vehicle in or approaching one of c's foes, `rest` m of junction lane after that point.
  bool minor_now(const Connection& c) const;
  bool must_yield(const Connection& c, VehicleId i, double dist, double rest) const;
  // Whether the lane after c's junction lane lacks room for i (behind a slow rearmost vehicle).
  bool exit_blocked(const Connection& c, VehicleId i) const;
  // Whether i, `dist` before c's wait point inside the junction, stops there.
  bool wait_point_blocks(const Connection& c, VehicleId i, double dist) const;
  double obstacle_gap(std::size_t lane, double x) const;
  Ahead leader_beyond(LaneId lane, VehicleId i, double dist_to_end) const;
  // The gap of the stop ahead `a` shrinks to the tail of the rearmost vehicle past connection
  // c when that is nearer (a vehicle still crossing the end of a lane where i must stop).
  void tail_beyond(const Connection& c, VehicleId i, double offset, Ahead& a) const;
  // A vehicle on another junction lane into the same lane, nearer to the merge point than i
  // (which is `offset` from the start of junction lane `via`), becomes i's leader if nearer.
  void merge_leader(LaneId via, VehicleId i, double offset, double& best, VehicleId& who) const;
  // What the kernel of vehicle i sees behind `a` on a lane with speed limit v_limit, and
  // the class whose model it uses there (with the step's random draw of a stochastic model
  // when `draw`); accel_behind evaluates it without the draw (the lane-change decisions
  // compare the accelerations drivers intend, without dawdling).
  Situation situation_for(VehicleId i, const Ahead& a, double v_limit, ClassId* owner, bool draw = true) const;
  double accel_behind(VehicleId i, const Ahead& a, double v_limit) const;
  void insert_sorted(LaneId lane, VehicleId i);
  // Lane changing (lane_change.cpp).
  static constexpr int kMaxLanes = 20;  // per link: 16 lanes and 4 pocket lanes (net/build.cpp)
  struct LaneNeed {
    std::array<double, kMaxLanes> rem;  // per lane of the link: m it continues on the route from here
    int lanes = 0;
    double enough = 0.0;       // m a lane must continue to be kept
    int mandatory_target = -1; // lane index to move to now, -1: no mandatory change
  };
  LaneNeed lane_need(VehicleId i) const;
  // `k_hint`: i's place in its lane's order, if it has not moved since (checked)
  void consider_lane_change(VehicleId i, std::size_t k_hint);
  bool try_swap(VehicleId i, VehicleId j);
  // Courtesy (lane_change.cpp, step.cpp): a vehicle that has waited `force_after` at the end of
  // its lane asks the target lane to make room; vehicles there behind its tail that can stop
  // comfortably stop behind it until it has moved in (or the request lapses).
  void yield_to_merger(std::size_t l, VehicleId i, Ahead& a) const;
  void request_room(LaneId to, double tail);
  bool try_change(VehicleId i, std::size_t k, int target, bool mandatory);
  // Platoons (platoons.cpp).
  void platoon_step(VehicleId i, const Ahead& ahead);
  void split_platoon(VehicleId i, const char* cause);
  bool held_by_signal(VehicleId i) const;
  // A CACC vehicle uses its cooperative (CACC) model while joining or following.
  bool cooperative_mode(std::size_t n) const {
    return plat_state_[n] == PlatoonState::kJoining || plat_state_[n] == PlatoonState::kFollower;
  }
  void record_leader_info();
  void check_platoons() const;
  void platoon_crossing(VehicleId i, const Connection& c);
  // The platoon leader's acceleration and intent as follower i receives them (info_delay old).
  void leader_info(std::size_t n, double* a, Intent* intent) const;
  // Stops (stops.cpp): the stop ahead of vehicle i as an obstacle when it is nearer than `a`
  // (`offset`: the distance from i's front to the start of `lane`, which is at route
  // position `pos`), and the dwell at a stop reached this step.
  void stop_ahead(VehicleId i, LaneId lane, std::int32_t pos, double offset, Ahead& a) const;
  void update_stops();
  // Teleports (teleport.cpp).
  void start_teleports();
  void continue_teleports();
  // Insertion (insert.cpp).
  bool try_insert(const Departure& d);
  [[noreturn]] void collision(VehicleId i, VehicleId j, double gap) const;
  [[noreturn]] void gridlock(VehicleId i) const;

  const Network& net_;
  const ClassTable& classes_;
  SimConfig cfg_;
  StepContext ctx_;
  VehicleTable veh_;
  std::vector<std::vector<VehicleId>> lane_order_;      // per lane, front first (x descending)
  std::vector<std::vector<std::size_t>> lane_obstacles_;  // per lane, obstacle indices, pos descending
  std::vector<std::vector<DetectorId>> lane_detectors_;
  std::vector<std::uint8_t> merging_lane_;  // per lane: a junction lane into a lane with other feeders
  std::vector<double> yield_pos_;   // per lane: where vehicles stop to let a merger in
  std::vector<Step> yield_until_;   // per lane: the request holds while step < this
  std::vector<const char*> signal_state_;                // per signal, its phase state string at t
  std::vector<double> last_crossing_t_;                  // per detector
  std::vector<Crossing> crossings_;
  std::vector<Departure> pending_;                       // sorted by step; [next_pending_, end) not yet due
  std::size_t next_pending_ = 0;
  std::vector<Departure> waiting_;                       // due, waiting for room, in order
  std::vector<char> lane_blocked_, link_blocked_;        // insert.cpp's per-step flags (all 0 between steps)
  std::vector<Route> routes_;
  std::vector<RoutePlan> plans_;
  std::vector<VehicleId> arrivals_;
  std::vector<SituationBatch> batches_;                  // per class: the vehicles using its model
  std::vector<std::uint8_t> speed_model_;                // per class: 1 if its model is speed-based
  std::vector<double> class_v_max_;                      // per class: desired speed (time loss)
  std::vector<double> class_g_min_, class_b_;            // per class: g_min and b of its model
  std::vector<double> class_a_max_;                      // per class: a_max of its model
  double max_a_max_ = 0.0;                               // the largest of them
  std::vector<double> class_b_max_;                      // per class: emergency deceleration
  std::int64_t vehicle_updates_ = 0;
  std::int64_t delayed_insertions_ = 0;
  std::int64_t lane_changes_ = 0;
  std::int64_t wall_overshoots_ = 0;
  std::int64_t collisions_ = 0;
  std::int64_t teleports_ = 0;
  // Teleports under way (teleport.cpp): the vehicle, the route position it tries to enter,
  // and the step at which it gives up that link for the next one.
  struct Teleport {
    VehicleId vehicle;
    std::int32_t pos;
    Step next_link;
  };
  std::vector<Teleport> teleporting_;
  std::vector<VehicleId> teleport_due_;  // this step's, from integrate_and_move
  std::vector<std::vector<VehicleStop>> stops_;  // per vehicle with stops (VehicleTable::next_stop indexes it)
  std::vector<VehicleId> stopping_;               // vehicles with a stop left
  Step lc_every_ = 1;  // steps between two lane-change considerations of one vehicle
  Step lc_discretionary_every_ = 1;  // considerations between two discretionary ones
  // Platoon state (platoons.cpp); per vehicle unless said otherwise.
  std::vector<PlatoonState> plat_state_;
  std::vector<std::int32_t> plat_id_;       // -1: not cooperative
  std::vector<Step> plat_since_;            // step of the last state change
  std::vector<VehicleId> plat_target_;      // joining: the vehicle closed in on
  std::vector<double> info_a_;              // ring of (info_steps_ + 1) accelerations per vehicle
  std::vector<Intent> info_intent_;         // and intents
  Step info_steps_ = 0;
  std::vector<Platoon> platoons_;             // by id; emptied ones stay (ids are never reused)
  std::vector<std::int32_t> live_platoons_;   // ids of those with members (pruned each step)
  std::vector<PlatoonEvent> plat_events_;
  std::vector<PlatoonCrossing> plat_crossings_;
  // this step's, with each one's place in its lane's order when collected (kept to reuse its memory)
  std::vector<std::pair<VehicleId, std::size_t>> lc_candidates_;
  std::vector<VehicleId> moving_;         // this step's vehicles past a lane end (reused)
};

// Inline: the common case (a vehicle ahead on the same lane, no obstacle) is a subtraction.
inline World::Ahead World::nearest_ahead(std::size_t l, std::size_t k) const {
  const auto& order = lane_order_[l];
  const VehicleId i = order[k];
  const double x = veh_.x[i.index()];
  Ahead a;
  if (!lane_obstacles_[l].empty()) a.gap = obstacle_gap(l, x);
  if (k > 0) {
    const VehicleId j = order[k - 1];
    const double g = veh_.x[j.index()] - veh_.length[j.index()] - x;
    if (g <= a.gap) a = {j, g};
    if (veh_.wall[i.index()] != kNoGap) apply_wall(a, i, veh_.wall[i.index()] - x);
    // on a junction lane that merges into another: the vehicles merging from the others too
    if (merging_lane_[l]) merge_leader(LaneId(static_cast<int>(l)), i, -x, a.gap, a.leader);
  } else if (a.gap == kNoGap) {
    a = leader_beyond(LaneId(static_cast<int>(l)), i, net_.lanes[l].length - x);
  } else if (veh_.wall[i.index()] != kNoGap) {
    apply_wall(a, i, veh_.wall[i.index()] - x);
  }
  if (veh_.next_stop[i.index()] >= 0) stop_ahead(i, LaneId(static_cast<int>(l)), veh_.route_pos[i.index()], -x, a);
  return a;
}

inline World::Ahead World::ahead_at(LaneId l, double x, VehicleId i, std::size_t first_ahead, double wall) const {
  Ahead a;
  if (!lane_obstacles_[l.index()].empty()) a.gap = obstacle_gap(l.index(), x);
  if (first_ahead > 0) {
    const VehicleId j = lane_order_[l.index()][first_ahead - 1];
    const double g = veh_.x[j.index()] - veh_.length[j.index()] - x;
    if (g <= a.gap) a = {j, g};
    if (wall != kNoGap) apply_wall(a, i, wall - x);
  } else if (a.gap == kNoGap) {
    a = leader_beyond(l, i, net_.lane(l).length - x);
  } else if (wall != kNoGap) {
    apply_wall(a, i, wall - x);
  }
  if (veh_.next_stop[i.index()] >= 0) stop_ahead(i, l, veh_.route_pos[i.index()], -x, a);
  return a;
}

}  // namespace psim
