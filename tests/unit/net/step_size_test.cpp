// Network mechanics that do not depend on the step size (docs/engine.md, "Lines that hold a
// vehicle"): each scene runs at dt = 0.05, 0.1, 0.5 and 1 s with the paper's IIDM (the
// ordinary class), SUMO's IDM and Krauss, and must give the same answer at every step:
// a red line is never passed, a free platoon through a chain of green signals loses no time
// to them, a vehicle that reaches a green line at speed passes it at speed, and the delay at
// one signal is the same within 5 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <fmt/format.h>
#include <numeric>

#include "io/class_file.hpp"
#include "io/scenario_file.hpp"
#include "net/network.hpp"
#include "run/from_toml.hpp"
#include "run/pipeline.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

constexpr double kSteps[] = {0.05, 0.1, 0.5, 1.0};

// The ordinary class as the paper's IIDM (default), SUMO's IDM, or Krauss without dawdling.
ClassTable classes_with(const std::string& model) {
  std::vector<VehicleClassSpec> specs = default_class_specs();
  if (model == "idm") specs = parse_class_toml("[class.ordinary]\nmodel = \"idm\"\n", "idm.toml", specs);
  if (model == "krauss")
    specs = parse_class_toml("[class.ordinary]\nmodel = \"krauss\"\nsigma = 0.0\n", "krauss.toml", specs);
  return build_class_table(specs, "paper-table");
}

const char* kModels[] = {"iidm-paper", "idm", "krauss"};

// A vehicle approaching a long red at 15 m/s stops with its front at the line and stays
// behind it: the discrete approach (IDM's is asymptotic) must not creep over the line.
TEST(StepSize, ARedLineIsNeverPassed) {
  for (const char* model : kModels)
    for (const double dt : kSteps) {
      const ClassTable classes = classes_with(model);
      Network net;
      const LaneId in = net.add_lane(net.add_link("in"), 400.0, 15.0);
      const LaneId out = net.add_lane(net.add_link("out"), 300.0, 15.0);
      const SignalId s = net.add_signal({"tl", 0.0, {{120.0, "r"}, {60.0, "G"}}});
      net.connect(in, out, 's', StopLine{s, 0});
      net.add_detector("after", out, 0.5);
      Engine w(net, classes, SimConfig::with_dt(dt));
      w.add_vehicle(ClassId(0), in, 10.0, 15.0);
      const Step red = static_cast<Step>(std::llround(119.0 / dt));
      for (Step k = 0; k < red; ++k) {
        w.step();
        ASSERT_EQ(w.vehicles().lane[0], in) << model << " dt " << dt << " passed the red line at t = " << w.time();
        ASSERT_LE(w.vehicles().x[0], 400.0) << model << " dt " << dt;
      }
      EXPECT_NEAR(w.vehicles().x[0], 400.0, 0.5) << model << " dt " << dt << ": stops at the line";
      EXPECT_TRUE(w.crossings().empty()) << model << " dt " << dt;
      w.run(static_cast<Step>(std::llround(30.0 / dt)));  // green from t = 120 s: it goes
      ASSERT_EQ(w.crossings().size(), 1u) << model << " dt " << dt;
      EXPECT_GE(w.crossings()[0].t, 120.0) << model << " dt " << dt;
    }
}

// The light turns yellow, or red without a yellow, as a vehicle at 15 m/s is d m before the
// line: it stops if braking at max(min(3 m/s^2, b_max), b) stops it there (d_stop = 15^2 / 2
// that; with the paper's b = 2, 37.5 m), else it goes on at speed rather than stop inside the
// junction (SUMO's rule, with SUMO's --tls.yellow.min-decel 3). Before, 1.2 d_stop = 45 m at
// yellow went on (b alone asks 56 m) and 0.6 d_stop = 22.5 m at red stopped by emergency
// braking (9 m/s^2), which rear-ended whoever followed. (Krauss brakes in Euler steps, which
// at 1 s stop in less: 18 m from 15 m/s at its b = 4.5; the cases keep clear of that.)
TEST(StepSize, YellowAndRedStopWhoCanStopAtTheYellowDeceleration) {
  struct Case {
    const char* state;
    double of_stop;  // d / d_stop
    bool stops;
  };
  for (const Case c : {Case{"y", 1.2, true}, Case{"y", 0.6, false}, Case{"r", 1.6, true}, Case{"r", 0.6, false}})
    for (const char* model : kModels)
      for (const double dt : kSteps) {
        const ClassTable classes = classes_with(model);
        const double b = kinematics(classes.all()[0].model).b;
        const double b_max = std::visit([](const auto& k) { return k.b_max; }, classes.all()[0].model);
        const double decel = std::max(std::min(3.0, b_max), b);
        const double dist = c.of_stop * 15.0 * 15.0 / (2.0 * decel);
        Network net;
        const LaneId in = net.add_lane(net.add_link("in"), 400.0, 15.0);
        const LaneId out = net.add_lane(net.add_link("out"), 1000.0, 15.0);
        const SignalId s = net.add_signal({"tl", 0.0, {{30.0, c.state}, {100.0, "r"}}});
        net.connect(in, out, 's', StopLine{s, 0});
        Engine w(net, classes, SimConfig::with_dt(dt));
        w.add_vehicle(ClassId(0), in, 400.0 - dist, 15.0);
        w.run(static_cast<Step>(std::llround(60.0 / dt)));
        const std::string what = fmt::format("{} at {:.1f} m, dt {} {}", c.state, dist, dt, model);
        if (c.stops) {
          EXPECT_EQ(w.vehicles().lane[0], in) << what;
          EXPECT_NEAR(w.vehicles().x[0], 400.0, 0.5) << what;
        } else {
          EXPECT_EQ(w.vehicles().lane[0], out) << what;
          EXPECT_GT(w.vehicles().v[0], 14.0) << what << ": it went on at speed";
        }
      }
}

// A corridor of three signalized junctions (12 m radius) with two lanes per link; the
// signals give every link's through movement a green longer than the run, or there are no
// signals at all (`type` priority). A detector 1 m after each junction.
std::string corridor(double dt, bool signals) {
  std::string t = fmt::format(
      "node = [\n  {{ id = \"w\", x = 0, y = 0 }},\n"
      "  {{ id = \"i1\", x = 500, y = 0, type = \"{}\", radius = 12 }},\n"
      "  {{ id = \"i2\", x = 1000, y = 0, type = \"{}\", radius = 12 }},\n"
      "  {{ id = \"i3\", x = 1500, y = 0, type = \"{}\", radius = 12 }},\n"
      "  {{ id = \"e\", x = 2000, y = 0 }},\n]\n",
      signals ? "traffic_light" : "priority", signals ? "traffic_light" : "priority",
      signals ? "traffic_light" : "priority");
  t += "link = [\n";
  for (const char* l : {"a\", from = \"w\", to = \"i1", "b\", from = \"i1\", to = \"i2", "c\", from = \"i2\", to = \"i3",
                        "d\", from = \"i3\", to = \"e"})
    t += fmt::format("  {{ id = \"{}\", lanes = 2, speed = 15 }},\n", l);
  t += "]\n";
  t += "demand = [ { from = \"a\", to = \"d\", flow = 900, end = 300 } ]\n";
  t += "detector = [\n";
  for (const char* l : {"b", "c", "d"}) t += fmt::format("  {{ id = \"after_{0}\", link = \"{0}\", lane = 0, pos = 1 }},\n", l);
  t += "]\n";
  t += fmt::format("[scenario]\nname = \"corridor\"\ndt = {}\nend = 900\n", dt);
  if (signals)
    for (const auto& [node, link] : {std::pair{"i1", "a"}, {"i2", "b"}, {"i3", "c"}})
      t += fmt::format("[[signal]]\nnode = \"{}\"\n[[signal.phase]]\nduration = 2000\ngreen = [\"{}:s\"]\n", node, link);
  return t;
}

double mean_travel_time(const RunResult& r) {
  double s = 0.0;
  for (const TripRecord& t : r.trips) s += t.travel_time;
  return s / static_cast<double>(r.trips.size());
}

// Green all the way: the platoon takes as long as on the same roads without signals, and
// each vehicle passes each line at the speed it has without them (no braking for a green line).
TEST(StepSize, AFreePlatoonLosesNoTimeToGreenSignals) {
  for (const char* model : kModels)
    for (const double dt : kSteps) {
      const ClassTable classes = classes_with(model);
      const RunResult lit = run_scenario(toml_scenario(parse_scenario_toml(corridor(dt, true), "lit.toml"), classes), {});
      const RunResult dark =
          run_scenario(toml_scenario(parse_scenario_toml(corridor(dt, false), "dark.toml"), classes), {});
      ASSERT_EQ(lit.arrived, lit.demand) << model << " dt " << dt;
      ASSERT_EQ(dark.arrived, dark.demand);
      EXPECT_NEAR(mean_travel_time(lit), mean_travel_time(dark), 0.05) << model << " dt " << dt;
      // the first vehicle has free road: its time is the route's length at the speed limit
      const TripRecord& first = lit.trips.front();
      EXPECT_LE(first.travel_time, first.route_length / 15.0 + 2.0 * dt + 0.5) << model << " dt " << dt;
      // every vehicle passes every line at the speed it has on the same road without signals
      ASSERT_EQ(lit.crossings.size(), dark.crossings.size()) << model << " dt " << dt;
      double worst = 0.0;
      for (std::size_t k = 0; k < lit.crossings.size(); ++k)
        worst = std::max(worst, dark.crossings[k].speed - lit.crossings[k].speed);
      EXPECT_LT(worst, 0.05) << model << " dt " << dt << ": a vehicle braked for a green line";
      EXPECT_GT(lit.crossings.front().speed, 14.9) << model << " dt " << dt;
    }
}

// One signal (27 s green, 3 s yellow, 33 s red), 400 veh/h on one lane: vehicles queue at
// red and discharge at green. The mean travel time agrees within 5 % at every step size.
std::string one_signal(double dt) {
  return fmt::format(
      "node = [\n  {{ id = \"w\", x = 0, y = 0 }},\n"
      "  {{ id = \"c\", x = 500, y = 0, type = \"traffic_light\", radius = 10 }},\n"
      "  {{ id = \"e\", x = 1000, y = 0 }},\n]\n"
      "link = [\n  {{ id = \"a\", from = \"w\", to = \"c\", speed = 15 }},\n"
      "  {{ id = \"b\", from = \"c\", to = \"e\", speed = 15 }},\n]\n"
      "demand = [ {{ from = \"a\", to = \"b\", flow = 400, end = 1200 }} ]\n"
      "[scenario]\nname = \"one-signal\"\ndt = {}\nend = 1500\n"
      "[[signal]]\nnode = \"c\"\nyellow = 3\nall_red = 0\n"
      "[[signal.phase]]\nduration = 27\ngreen = [\"a:s\"]\n"
      "[[signal.phase]]\nduration = 30\ngreen = []\n",
      dt);
}

TEST(StepSize, DelayAtASignalDoesNotDependOnTheStep) {
  for (const char* model : kModels) {
    const ClassTable classes = classes_with(model);
    std::vector<double> mtt;
    for (const double dt : kSteps) {
      const RunResult r = run_scenario(toml_scenario(parse_scenario_toml(one_signal(dt), "one.toml"), classes), {});
      ASSERT_EQ(r.arrived, r.demand) << model << " dt " << dt;
      mtt.push_back(mean_travel_time(r));
    }
    const auto [lo, hi] = std::minmax_element(mtt.begin(), mtt.end());
    EXPECT_LE(*hi / *lo, 1.05) << model << ": mean travel times " << fmt::format("{}", fmt::join(mtt, " / "))
                               << " s at dt " << fmt::format("{}", fmt::join(kSteps, " / "));
  }
}

}  // namespace
}  // namespace psim
