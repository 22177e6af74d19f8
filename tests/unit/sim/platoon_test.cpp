// The platoon state machine (docs/platoons.md) on small hand-built situations: every transition.
#include <gtest/gtest.h>

#include <algorithm>

#include "io/scenario_file.hpp"
#include "net/build.hpp"
#include "net/routing.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

SimConfig platoon_config(int max_size = 8) {
  SimConfig c = SimConfig::with_dt(0.05);
  c.platoons.enabled = true;
  c.platoons.max_size = max_size;
  return c;
}

int count_events(const Engine& w, const std::string& event, const std::string& cause = "") {
  return static_cast<int>(std::count_if(w.platoon_events().begin(), w.platoon_events().end(), [&](const PlatoonEvent& e) {
    return e.event == event && (cause.empty() || e.cause == cause);
  }));
}

struct Road {
  ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  ClassId cacc = classes.find("cacc");
  Network net;
  LaneId lane;
  explicit Road(double speed_limit) { lane = net.add_lane(net.add_link("road"), 3000.0, speed_limit); }
};

// A CACC vehicle 35 m behind another (within 80 m and 4 s) closes in and joins it; the
// follower uses the CACC law, the leader its ACC parameters.
TEST(Platoon, JoinsTheCaccVehicleAhead) {
  Road r(20.0);
  Engine w(r.net, r.classes, platoon_config());
  const VehicleId a = w.add_vehicle(r.cacc, r.lane, 300.0, 10.0);
  const VehicleId b = w.add_vehicle(r.cacc, r.lane, 260.0, 12.0);
  w.run(20 * 20);
  EXPECT_EQ(w.platoon_state(b), PlatoonState::kFollower);
  EXPECT_EQ(w.platoon_state(a), PlatoonState::kStandalone);
  EXPECT_EQ(w.platoon_of(a), w.platoon_of(b));
  EXPECT_EQ(w.platoons()[static_cast<std::size_t>(w.platoon_of(a))].members, (std::vector<VehicleId>{a, b}));
  EXPECT_EQ(count_events(w, "join"), 1);
  EXPECT_TRUE(w.uses_cooperative_model(b));
  EXPECT_FALSE(w.uses_cooperative_model(a));
}

// A leave request (a command between steps): the follower leaves, heading the vehicles behind
// it, and joins no platoon while the hold lasts; platoon_join ends the hold and it joins again.
TEST(Platoon, LeaveRequestHoldsOffJoiningUntilJoinIsAsked) {
  Road r(20.0);
  Engine w(r.net, r.classes, platoon_config());
  const VehicleId a = w.add_vehicle(r.cacc, r.lane, 400.0, 10.0);
  const VehicleId b = w.add_vehicle(r.cacc, r.lane, 380.0, 10.0);
  const VehicleId c = w.add_vehicle(r.cacc, r.lane, 360.0, 10.0);
  w.run(20 * 30);
  ASSERT_EQ(w.platoons()[static_cast<std::size_t>(w.platoon_of(a))].members, (std::vector<VehicleId>{a, b, c}));
  w.platoon_leave(b, 30.0);
  EXPECT_EQ(w.platoons()[static_cast<std::size_t>(w.platoon_of(a))].members, (std::vector<VehicleId>{a}));
  EXPECT_EQ(w.platoon_state(b), PlatoonState::kLeaving);
  w.run(20 * 25);  // held: b stays out, c may join b's platoon of one
  EXPECT_NE(w.platoon_of(b), w.platoon_of(a));
  EXPECT_EQ(w.platoon_state(b), PlatoonState::kStandalone);
  EXPECT_EQ(w.platoon_of(c), w.platoon_of(b));
  w.platoon_join(b);
  w.set_max_speed(a, 12.0);  // a slower leader: b can close in (at the speed limit it could not)
  w.run(20 * 40);
  EXPECT_EQ(w.platoon_of(b), w.platoon_of(a));
  EXPECT_EQ(w.platoon_state(b), PlatoonState::kFollower);
  EXPECT_EQ(count_events(w, "split", "command"), 2);
  EXPECT_THROW(w.platoon_leave(VehicleId(9), 1.0), InputError);
}

// With max_size 2 the third vehicle of a column stays alone.
TEST(Platoon, JoinRefusedAtMaximumSize) {
  Road r(20.0);
  Engine w(r.net, r.classes, platoon_config(2));
  const VehicleId a = w.add_vehicle(r.cacc, r.lane, 400.0, 10.0);
  const VehicleId b = w.add_vehicle(r.cacc, r.lane, 380.0, 10.0);
  const VehicleId c = w.add_vehicle(r.cacc, r.lane, 360.0, 10.0);
  w.run(20 * 30);
  EXPECT_EQ(w.platoon_state(b), PlatoonState::kFollower);
  EXPECT_EQ(w.platoon_state(c), PlatoonState::kStandalone);
  EXPECT_NE(w.platoon_of(c), w.platoon_of(a));
  for (const Platoon& p : w.platoons()) EXPECT_LE(p.members.size(), 2u);
}

// The light turns yellow between the two members: the one held splits off ("signal"), gets
// its ACC parameters back while leaving, and is standalone after leaving_time.
TEST(Platoon, SplitAtASignalRestoresParameters) {
  // At the limit the two keep 8 m/s, the follower at the CACC spacing g_min + tau v + length
  // = 14.4 m. At 16.5 s the leader is 8 m before the line and cannot stop at 3 m/s^2
  // (10.7 m): it goes on, crossing at 17.5 s; the follower, then 14.4 m before the line, can
  // and is held from then on (only a lane's front vehicle meets a line).
  Road r(8.0);
  const LaneId after = r.net.add_lane(r.net.add_link("after"), 1000.0, 8.0);
  const SignalId s = r.net.add_signal({"tl", 0.0, {{16.5, "G"}, {3.0, "y"}, {100.0, "r"}}});
  r.net.connect(r.lane, after, 's', StopLine{s, 0});
  Engine w(r.net, r.classes, platoon_config());
  const VehicleId a = w.add_vehicle(r.cacc, r.lane, 2860.0, 8.0);
  const VehicleId b = w.add_vehicle(r.cacc, r.lane, 2843.0, 8.0);
  w.run(20 * 10);
  ASSERT_EQ(w.platoon_state(b), PlatoonState::kFollower);
  w.run(20 * 9);  // to 19 s
  EXPECT_EQ(w.vehicles().lane[a.index()], after);
  EXPECT_EQ(count_events(w, "split", "signal"), 1);
  EXPECT_EQ(w.platoon_state(b), PlatoonState::kLeaving);
  EXPECT_FALSE(w.uses_cooperative_model(b));
  EXPECT_NE(w.platoon_of(a), w.platoon_of(b));
  w.run(20 * 3);  // leaving_time 2 s
  EXPECT_EQ(w.platoon_state(b), PlatoonState::kStandalone);
  EXPECT_EQ(w.vehicles().lane[b.index()], r.lane);
  EXPECT_LE(w.vehicles().x[b.index()], 3000.0);
}

// Two-link networks for lane changes and turns, from the scenario format.
BuiltNetwork network(const std::string& toml) { return build_network(parse_scenario_toml(toml, "t.toml").network); }

const char* kLaneDrop = R"(node = [
  { id = "a", x = 0, y = 0 }, { id = "b", x = 1000, y = 0 }, { id = "c", x = 2000, y = 0 },
]
link = [
  { id = "ab", from = "a", to = "b", lanes = 2, speed = 15 },
  { id = "bc", from = "b", to = "c", lanes = 1, speed = 15 },
]
)";

// A platoon on the lane that ends: its leader changes lane (mandatory, 250 m before the end),
// the follower splits off. Politeness 0: the leader has no reason to change earlier.
TEST(Platoon, SplitOnALaneChange) {
  const BuiltNetwork b = network(kLaneDrop);
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  SimConfig cfg = platoon_config();
  cfg.lane_change.mobil.politeness = 0.0;
  Engine w(b.net, classes, cfg);
  Route rt = Router(b.net).shortest(b.find("ab")->first, b.find("bc")->last);
  const RouteId route = w.add_route(rt);
  const LaneId ends = b.net.link(b.find("ab")->first).lanes[1];
  const ClassId cacc = classes.find("cacc");
  w.add_vehicle(cacc, ends, 600.0, 12.0, route);
  w.add_vehicle(cacc, ends, 580.0, 12.0, route);
  w.run(20 * 5);
  ASSERT_EQ(count_events(w, "join"), 1);
  w.run(20 * 40);
  EXPECT_GE(count_events(w, "split", "lane_change"), 1);
  EXPECT_GE(w.lane_changes(), 2);
}

const char* kFork = R"(node = [
  { id = "a", x = 0, y = 0 }, { id = "b", x = 1000, y = 0, radius = 10 }, { id = "c", x = 2000, y = 0 },
  { id = "d", x = 1000, y = -800 },
]
link = [
  { id = "ab", from = "a", to = "b", lanes = 1, speed = 15 },
  { id = "bc", from = "b", to = "c", lanes = 1, speed = 15 },
  { id = "bd", from = "b", to = "d", lanes = 1, speed = 15 },
]
)";

// The leader turns right, the follower goes straight on: the follower splits off ("turn").
TEST(Platoon, SplitOnATurn) {
  const BuiltNetwork b = network(kFork);
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  Engine w(b.net, classes, platoon_config());
  const Router router(b.net);
  const RouteId right = w.add_route(router.shortest(b.find("ab")->first, b.find("bd")->last));
  const RouteId straight = w.add_route(router.shortest(b.find("ab")->first, b.find("bc")->last));
  const LaneId lane = b.net.link(b.find("ab")->first).lanes[0];
  const ClassId cacc = classes.find("cacc");
  w.add_vehicle(cacc, lane, 800.0, 12.0, right);
  w.add_vehicle(cacc, lane, 780.0, 12.0, straight);
  w.run(20 * 5);
  ASSERT_EQ(count_events(w, "join"), 1);
  w.run(20 * 20);
  EXPECT_EQ(count_events(w, "split", "turn"), 1);
}

}  // namespace
}  // namespace psim

namespace psim {
namespace {

// At green, with the leader's acceleration as feed-forward the whole platoon starts the step
// after its leader does; with the CACC law alone the start propagates one vehicle per step.
TEST(Platoon, StartsTogetherAtGreen) {
  auto first_move = [](bool platoons) {
    Road r(20.0);
    const LaneId after = r.net.add_lane(r.net.add_link("after"), 1000.0, 20.0);
    const SignalId s = r.net.add_signal({"tl", 0.0, {{5.0, "r"}, {100.0, "G"}}});
    r.net.connect(r.lane, after, 's', StopLine{s, 0});
    SimConfig cfg = platoon_config();
    cfg.platoons.enabled = platoons;
    Engine w(r.net, r.classes, cfg);
    // a column standing at the line, 3 m (the CACC g_min) apart
    for (int k = 0; k < 5; ++k) w.add_vehicle(r.cacc, r.lane, 3000.0 - 8.0 * k, 0.0);
    std::vector<Step> moved(5, -1);
    for (int step = 0; step < 20 * 8; ++step) {
      w.step();
      for (int k = 0; k < 5; ++k)
        if (moved[static_cast<std::size_t>(k)] < 0 && w.vehicles().v[static_cast<std::size_t>(k)] > 0.0)
          moved[static_cast<std::size_t>(k)] = w.context().step;
    }
    return moved;
  };
  const std::vector<Step> law = first_move(false);
  const std::vector<Step> platoon = first_move(true);
  for (int k = 0; k < 5; ++k) ASSERT_GE(law[static_cast<std::size_t>(k)], 0) << k;
  EXPECT_EQ(law[4] - law[0], 4);        // one step per vehicle
  EXPECT_LE(platoon[4] - platoon[0], 1);  // all within one step of the leader
}

}  // namespace
}  // namespace psim
