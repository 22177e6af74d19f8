// Actuated signals (docs/sumo.md, "Actuated signals"): SUMO's gap control on the tiny network's
// signal J1, made actuated by an additional file: green 5-40 s, yellow 3 s, red 30 s.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "../../cli/cli_util.hpp"
#include "io/sumo/scenario_reader.hpp"
#include "run/from_sumo.hpp"
#include "run/observer.hpp"
#include "run/pipeline.hpp"

namespace psim {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(PSIM_SOURCE_DIR) / "tests/data/sumo";

constexpr double kMinDur = 5.0, kMaxDur = 40.0, kMaxGap = 3.0;

// The tiny network with J1 actuated, a car type and `demand`, at step `dt`; a detector of our
// own ("own") lies where the signal's detector on a_1 does, so that its crossings are written.
fs::path scene(const std::string& name, const std::string& demand, double dt) {
  const fs::path dir = test::scratch(name);
  fs::create_directories(dir);
  fs::copy_file(kData / "tiny.net.xml", dir / "tiny.net.xml");
  // 200 m - min(2 s x 13.89 m/s, (5 s / 1.9 s + 0.5) x 7.5 m)
  const double det = 200.0 - std::min(2.0 * 13.89, (kMinDur / 1.9 + 0.5) * 7.5);
  std::ofstream(dir / "act.add.xml") << R"(<additional>
    <tlLogic id="J1" type="actuated" programID="a" offset="0">
        <phase duration="20" state="GG" minDur="5" maxDur="40"/>
        <phase duration="3" state="yy"/>
        <phase duration="30" state="rr"/>
    </tlLogic>
    <e1Detector id="own" lane="a_1" pos=")" << det << R"(" freq="60" file="x.xml"/>
</additional>
)";
  std::ofstream(dir / "tiny.rou.xml") << R"(<routes>
    <vType id="car" accel="2.6" decel="4.5" sigma="0" length="5" minGap="2.5" maxSpeed="30" speedDev="0"/>
)" << demand << "</routes>\n";
  std::ofstream(dir / "tiny.sumocfg") << "<configuration><input><net-file value=\"tiny.net.xml\"/><route-files "
                                         "value=\"tiny.rou.xml\"/><additional-files value=\"act.add.xml\"/></input>"
                                      << "<time><step-length value=\"" << dt << "\"/><end value=\"120\"/></time>"
                                      << "</configuration>\n";
  return dir / "tiny.sumocfg";
}

// The times at which J1's state changes (the first character), and the states: after each
// step, the state that step set at its start time.
struct SignalRecorder : Observer {
  std::vector<double> at;
  std::string states;
  void after_step(const Engine& e) override {
    const char c = e.signals().state[0][0];
    if (states.empty() || states.back() != c) {
      at.push_back(e.time() - e.context().dt);
      states.push_back(c);
    }
  }
};

struct Outcome {
  RunResult result;
  SignalRecorder signal;
};

Outcome run(const fs::path& cfg) {
  Outcome r;
  r.result = run_scenario(sumo_scenario(read_sumo_scenario(cfg.string())), {}, {&r.signal});
  return r;
}

// A configuration on tiny.net.xml whose additional file holds `program` (a tlLogic for J1),
// with the route file `routes`, at step length dt until `end` s.
fs::path with_program(const std::string& name, const std::string& program, const fs::path& routes, double dt,
                      double end) {
  const fs::path dir = test::scratch(name + std::to_string(dt));
  fs::create_directories(dir);
  std::ofstream(dir / "program.add.xml") << "<additional>\n" << program << "</additional>\n";
  std::ofstream(dir / "run.sumocfg") << "<configuration><input><net-file value=\"" << (kData / "tiny.net.xml").string()
                                     << "\"/><route-files value=\"" << routes.string()
                                     << "\"/><additional-files value=\"program.add.xml\"/></input><time><step-length "
                                     << "value=\"" << dt << "\"/><end value=\"" << end << "\"/></time></configuration>\n";
  return dir / "run.sumocfg";
}

// A fixed-time program switches on the steps SUMO 1.15 switches it on (offset 8.7 s; 10 s
// green, 3.5 s yellow, 1.5 + 35 s red). SUMO's SaveTLSStates output for this program on the
// tiny network, at each step length, gives the times below: the last step at or before each
// switch time. SUMO's vehicles move under the phase of that time in the step that its outputs
// record at that time, so our step that ends there shows it: the one starting dt before
// (platoonsim had shown each phase from the first step at or after its time, green at 9 s with
// 1 s steps, then from 8 s).
TEST(FixedTimeSignal, SwitchesOnTheStepsSumoSwitchesOn) {
  const std::vector<std::pair<double, std::vector<double>>> sumo = {
      {1.0, {8, 18, 22, 58, 68, 72, 108, 118}},
      {0.5, {8.5, 18.5, 22, 58.5, 68.5, 72, 108.5, 118.5}},
      {0.3, {8.7, 18.6, 22.2, 58.5, 68.7, 72, 108.6, 118.5}},
      {0.1, {8.7, 18.7, 22.2, 58.7, 68.7, 72.2, 108.7, 118.7}},
  };
  for (const auto& [dt, at] : sumo) {
    const fs::path cfg = with_program("fixed", R"(    <tlLogic id="J1" type="static" programID="s" offset="8.7">
        <phase duration="10" state="GG"/>
        <phase duration="3.5" state="yy"/>
        <phase duration="1.5" state="rr"/>
        <phase duration="35" state="rr"/>
    </tlLogic>
)", kData / "tiny.rou.xml", dt, 120.0);
    const Outcome r = run(cfg);
    ASSERT_EQ(r.signal.states, "rGyrGyrGy") << dt;
    for (std::size_t k = 0; k < at.size(); ++k)
      EXPECT_NEAR(r.signal.at[k + 1], at[k] - dt, 1e-9) << dt << " switch " << k;
  }
}

// The same rule seen in the vehicles: a car standing at a red line that turns green at 40.3 s
// first moves, in SUMO 1.15's FCD output on these files, at 40 s with 1 s and 0.5 s steps and at
// 40.3 s with 0.1 s steps; the car behind it one step later (41, 40.5 and 40.4 s).
struct StartRecorder : Observer {
  std::vector<double> started;  // per vehicle slot: the time of its first motion after standing, -1
  std::vector<char> stood;
  void after_step(const Engine& e) override {
    const auto& v = e.vehicles().v;
    started.resize(v.size(), -1.0);
    stood.resize(v.size(), 0);
    for (std::size_t n = 0; n < v.size(); ++n) {
      if (v[n] < 1e-3 && e.time() > 10.0) stood[n] = 1;  // (standing creeps by less than 1 mm/s)
      else if (v[n] > 1e-2 && stood[n] && started[n] < 0.0) started[n] = e.time();
    }
  }
};

TEST(FixedTimeSignal, AQueueStartsInTheStepSumoStartsIt) {
  for (const auto& [dt, first, second] : {std::tuple{1.0, 40.0, 41.0}, {0.5, 40.0, 40.5}, {0.1, 40.3, 40.4}}) {
    const fs::path routes = test::scratch("start_routes") / "two.rou.xml";
    fs::create_directories(routes.parent_path());
    std::ofstream(routes) << R"(<routes>
    <vType id="car" accel="2.6" decel="4.5" sigma="0" length="5" minGap="2.5" maxSpeed="30" speedDev="0"/>
    <vehicle id="first" type="car" depart="0" departLane="1"><route edges="a b"/></vehicle>
    <vehicle id="second" type="car" depart="2" departLane="1"><route edges="a b"/></vehicle>
</routes>
)";
    const fs::path cfg = with_program("start", R"(    <tlLogic id="J1" type="static" programID="s" offset="0">
        <phase duration="40.3" state="rr"/>
        <phase duration="30" state="GG"/>
        <phase duration="30" state="rr"/>
    </tlLogic>
)", routes, dt, 60.0);
    StartRecorder rec;
    run_scenario(sumo_scenario(read_sumo_scenario(cfg.string())), {}, {&rec});
    ASSERT_EQ(rec.started.size(), 2u) << dt;
    EXPECT_NEAR(rec.started[0], first, 1e-9) << dt;
    EXPECT_NEAR(rec.started[1], second, 1e-9) << dt;
  }
}

TEST(ActuatedSignal, DetectorsLieWhereSumoPutsThem) {
  const SumoScenario s = read_sumo_scenario(scene("place", "", 1.0).string());
  const Network& net = s.net.net;
  int own = 0;
  for (const Detector& d : net.detectors) {
    if (!d.signal.valid()) continue;
    ++own;
    EXPECT_NEAR(d.pos, 200.0 - (kMinDur / 1.9 + 0.5) * 7.5, 1e-9) << d.id;  // the queue bound is the nearer
    EXPECT_EQ(d.lane, d.serves);
  }
  EXPECT_EQ(own, 2);  // a_0 (buses) and a_1
}

TEST(ActuatedSignal, WithoutTrafficGreenLastsItsMinimum) {
  for (double dt : {1.0, 0.1}) {
    // one car late in the run keeps it going
    const Outcome r = run(scene("empty", R"(<vehicle id="late" type="car" depart="110"><route edges="a b"/></vehicle>)", dt));
    ASSERT_GE(r.signal.states.size(), 4u) << dt;
    EXPECT_EQ(r.signal.states.substr(0, 4), "GyrG") << dt;
    EXPECT_NEAR(r.signal.at[1], kMinDur, 1e-9) << dt;
    EXPECT_NEAR(r.signal.at[2], kMinDur + 3.0, 1e-9) << dt;
    EXPECT_NEAR(r.signal.at[3], kMinDur + 3.0 + 30.0, 1e-9) << dt;
  }
}

TEST(ActuatedSignal, SteadyTrafficHoldsGreenToItsMaximum) {
  // a car every 2 s (less than the 3 s max-gap) passes the detectors throughout the green
  for (double dt : {1.0, 0.1}) {
    const Outcome r = run(scene("steady", R"(<flow id="f" type="car" begin="0" end="100" period="2" departPos="150" departSpeed="max" from="a" to="b"/>)", dt));
    ASSERT_GE(r.signal.states.size(), 2u) << dt;
    EXPECT_EQ(r.signal.states[1], 'y') << dt;
    EXPECT_NEAR(r.signal.at[1], kMaxDur, 1e-9) << dt;
    EXPECT_EQ(r.result.collisions, 0) << dt;
  }
}

TEST(ActuatedSignal, GreenEndsAMaxGapAfterTheLastVehicle) {
  // cars every 2 s until 10 s: once the last has passed, the green ends at the first check
  // (whole seconds) at least max-gap after its tail cleared the detector
  for (double dt : {1.0, 0.1}) {
    const Outcome r = run(scene("gap", R"(<flow id="f" type="car" begin="0" end="10" period="2" departPos="150" departSpeed="max" from="a" to="b"/>)", dt));
    double clear = 0.0;
    for (const Crossing& c : r.result.crossings) clear = std::max(clear, c.t + 5.0 / c.speed);
    ASSERT_GT(clear, kMinDur) << dt;
    ASSERT_GE(r.signal.states.size(), 2u) << dt;
    EXPECT_EQ(r.signal.states[1], 'y') << dt;
    EXPECT_GE(r.signal.at[1], clear + kMaxGap - 1e-9) << dt;
    EXPECT_LE(r.signal.at[1], clear + kMaxGap + 1.0 + 1e-9) << dt;
    EXPECT_LT(r.signal.at[1], kMaxDur) << dt;
  }
}

TEST(ActuatedSignal, BadPhaseBoundsNameTheFileAndLine) {
  const fs::path cfg = scene("bad", "", 1.0);
  std::string add = test::slurp(cfg.parent_path() / "act.add.xml");
  add.replace(add.find("minDur=\"5\" maxDur=\"40\""), 22, "minDur=\"50\" maxDur=\"40\"");
  std::ofstream(cfg.parent_path() / "act.add.xml") << add;
  try {
    read_sumo_scenario(cfg.string());
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("act.add.xml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("minDur 50 and maxDur 40"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace psim
