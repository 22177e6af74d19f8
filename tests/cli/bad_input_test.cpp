// Mistakes made at scale (docs/reliability.md): every value, flag and file kind that cannot be
// run is refused with exit status 2 and a message naming the place and the problem, never run
// into a crash, a hang, unbounded memory or an exit-0 result that was not computed.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_util.hpp"

namespace {

using namespace psim::test;

const std::string kJunction = std::string(PSIM_SOURCE_DIR) + "/tests/data/networks/junction.toml";
const std::string kTinyDir = std::string(PSIM_SOURCE_DIR) + "/tests/data/sumo/";

// The junction scenario with its first `from` replaced by `to`.
fs::path junction_with(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = slurp(kJunction);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const fs::path p = scratch("bad_toml") / (name + ".toml");
  write_text(p, text);
  return p;
}

// The tiny SUMO scenario in a scratch folder, with its flow's `vehsPerHour="360"` (or its
// configuration's step length) replaced.
fs::path tiny_with(const std::string& name, const std::string& flow, const std::string& step = "1") {
  const fs::path d = scratch("bad_sumo_" + name);
  write_text(d / "tiny.net.xml", slurp(kTinyDir + "tiny.net.xml"));
  std::string rou = slurp(kTinyDir + "tiny.rou.xml");
  const std::string rate = "end=\"100\" vehsPerHour=\"360\"";
  EXPECT_NE(rou.find(rate), std::string::npos);
  rou.replace(rou.find(rate), rate.size(), flow);
  write_text(d / "tiny.rou.xml", rou);
  std::string cfg = slurp(kTinyDir + "tiny.sumocfg");
  cfg.replace(cfg.find("<step-length value=\"1\"/>"), 25, "<step-length value=\"" + step + "\"/>");
  write_text(d / "tiny.sumocfg", cfg);
  return d / "tiny.sumocfg";
}

TEST(BadInput, StepLengthsAndStepCountsThatCannotRun) {
  // 1e-300 gave count 0 and "steps": -9223372036854775808 with exit 0; 1e-9 ran 6e10 steps
  expect_bad_input("discharge --dt 1e-300 --duration 1", "--dt 1e-300 is out of range; must be in [0.001, 1] s");
  expect_bad_input("discharge --dt 1e-9", "--dt 1e-09 is out of range");
  expect_bad_input("equilibrium --step 1e-9", "--step: 1e-9 is out of range; must be a finite number in [0.001, 1]");
  expect_bad_input("run arterial --end 1e9", "is 20000000000 steps; a run may take at most 100000000");
  // a network sweep's dt replaces the scenario's: the same checks
  const fs::path sweep = scratch("dt_sweep") / "s.toml";
  write_text(sweep, "[experiment]\nname = \"s\"\nkind = \"network\"\n[base]\nscenario = \"" + kJunction +
                        "\"\ndt = 1e-300\n[sweep]\nshare = [0]\n");
  expect_bad_input("sweep " + sweep.string() + " --quiet --out " + (sweep.parent_path() / "o").string(),
                   "dt = 1e-300 s must be in [0.001, 1]");
  expect_bad_input("run " + tiny_with("huge_step", "end=\"100\" vehsPerHour=\"360\"", "1e308").string(),
                   "tiny.sumocfg:2: error: step-length 1e+308 s must be in [0.001, 10]");
  // and a sweep's dt replaces a SUMO configuration's step length: 1e6 s at 1 s may run, at 0.001 s not
  fs::path cfg = tiny_with("long_end", "end=\"100\" vehsPerHour=\"360\"");
  std::string text = slurp(cfg.string());
  text.replace(text.find("</time>"), 7, "<end value=\"1e6\"/></time>");
  write_text(cfg, text);
  const fs::path sumo_sweep = scratch("dt_sweep") / "sumo.toml";
  write_text(sumo_sweep, "[experiment]\nname = \"s\"\nkind = \"network\"\n[base]\nscenario = \"" + cfg.string() +
                             "\"\ndt = 0.001\n[sweep]\nseed = [1]\n");
  expect_bad_input("sweep " + sumo_sweep.string() + " --quiet --out " + (sumo_sweep.parent_path() / "p").string(),
                   "begin 0 s to end 1000000 s at a step of 0.001 s is 1000000000 steps; a run may take at most");
}

TEST(BadInput, NotANumberAndWrappedIntegers) {
  expect_bad_input("run arterial --share nan", "--share: nan is out of range; must be a finite number in [0, 100]");
  expect_bad_input("run arterial --end nan", "--end: nan is out of range");
  expect_bad_input("run arterial --fcd-period nan", "--fcd-period: nan is out of range");
  expect_bad_input("discharge --amax inf", "--amax: inf is out of range");
  expect_bad_input("discharge --seed -1", "--seed: -1 is out of range; must be in [0, 9007199254740992]");
  expect_bad_input("discharge --seed 18446744073709551617", "--seed: 18446744073709551617 is out of range");
  expect_bad_input("sweep x.toml --out x --threads 0", "--threads: 0 is out of range");
  // 4294967298 passed as 2 lanes; a negative seed wrapped
  expect_bad_input("run " + junction_with("lanes", "lanes = 2", "lanes = 4294967298").string(),
                   "lanes.toml:35:9: error: 'lanes' = 4294967298 is too large for an integer here");
  expect_bad_input("run " + junction_with("seed", "end = 900", "end = 900\nseed = -5").string(),
                   "seed.toml:7:8: error: 'seed' = -5 is out of range");
}

TEST(BadInput, DemandThatWouldExhaustMemoryIsRefusedByRow) {
  expect_bad_input("run " + junction_with("flow", "flow = 600", "flow = 4294967296").string(),
                   "flow.toml:94: error: this demand row expands to about 7.16e+08 trips");
  expect_bad_input("run " + junction_with("end", "end = 900", "end = 3.4e38").string(),
                   "end.toml:3:1: error: end = 3.4e+38 s must be in (0, 1e7]");
  expect_bad_input("run " + junction_with("row_end", "end = 600", "end = 3.4e38").string(),
                   "row_end.toml:94: error: this demand row expands to about 5.67e+37 trips");
  expect_bad_input("run " + tiny_with("period", "period=\"1e-300\"").string(),
                   "tiny.rou.xml:5: error: flow 'f' expands to 8.64e+304 vehicles; one flow may give at most 1000000");
  expect_bad_input("run " + tiny_with("rate", "vehsPerHour=\"1e9\"").string(), "flow 'f' expands to 2.4e+10 vehicles");
  expect_bad_input("run " + tiny_with("number", "end=\"100\" number=\"1000000000\"").string(),
                   "flow 'f' expands to 1e+09 vehicles");
  expect_bad_input("run " + tiny_with("number_int", "end=\"100\" number=\"100000000000\"").string(),
                   "<flow> attribute number=\"100000000000\" is too large");
  expect_bad_input("run " + tiny_with("probability", "probability=\"0.5\" end=\"1e15\"").string(),
                   "flow 'f' spans 1e+15 s; a flow with a probability may span at most 100000000 s");
  // a flow's number bounds the work too: five vehicles, not 1e15 draws of a 1 s period
  const CmdResult five = run_cli("run " + tiny_with("number_period", "period=\"1\" number=\"5\" end=\"1e15\"").string() + " --json");
  ASSERT_EQ(five.status, 0) << five.err;
  EXPECT_EQ(nlohmann::json::parse(five.out)["demand"], 6);  // the flow's 5 and the bus
}

TEST(BadInput, FilesThatAreNotRegularFiles) {
  expect_bad_input("run /dev/null", "/dev/null: error: cannot read the scenario file: it is not a regular file");
  expect_bad_input("run /dev/zero", "/dev/zero: error: cannot read the scenario file: it is not a regular file");
  const fs::path dir = scratch("a_dir");
  fs::create_directories(dir);
  expect_bad_input("run " + dir.string(), "a_dir: error: cannot read the scenario file: it is a directory");
  expect_bad_input("discharge --classes " + dir.string(), "cannot read the class file: it is a directory");
  expect_bad_input("discharge --classes /dev/null", "cannot read the class file: it is not a regular file");
  expect_bad_input("sweep " + dir.string() + " --out " + (dir / "o").string(), "cannot read the sweep file: it is a directory");

  // a net-file that is a directory gave bad_alloc; an over-long name, an exception without a place
  const fs::path cfg = tiny_with("netdir", "end=\"100\" vehsPerHour=\"360\"");
  std::string text = slurp(cfg);
  text.replace(text.find("tiny.net.xml"), 12, dir.string());
  write_text(cfg, text);
  expect_bad_input("run " + cfg.string(), "tiny.sumocfg:4: error: net-file: file '" + dir.string() + "' is not a regular file");
  const std::string long_name = std::string(300, 'a') + ".sumocfg";
  expect_bad_input("run " + (dir / long_name).string(), "cannot read the XML file: File name too long");
}

TEST(BadInput, MessagesNameThePlaceOnce) {
  // a class file's unknown standalone class had no file:line
  const fs::path dir = scratch("messages");
  write_text(dir / "classes.toml", "[class.cacc]\nstandalone = \"acx\"\n");
  expect_bad_input("discharge --classes " + (dir / "classes.toml").string(),
                   "classes.toml:2:14: error: class 'cacc': unknown standalone class 'acx'");
  // an unreachable flow gave one error per vehicle of the flow
  const fs::path cfg = tiny_with("unreachable", "end=\"100\" vehsPerHour=\"360\"");
  std::string rou = slurp(cfg.parent_path() / "tiny.rou.xml");
  const std::string od = "from=\"a\" to=\"b\"";
  rou.replace(rou.find(od), od.size(), "from=\"b\" to=\"a\"");
  write_text(cfg.parent_path() / "tiny.rou.xml", rou);
  const CmdResult flow = run_cli("run " + cfg.string());
  EXPECT_EQ(flow.status, 2);
  EXPECT_NE(flow.err.find("tiny.rou.xml:5: error: trip 'f.0': edge 'a' cannot be reached from 'b' (and 9 more errors "
                          "at this line)"),
            std::string::npos)
      << flow.err;
  EXPECT_EQ(std::count(flow.err.begin(), flow.err.end(), '\n'), 1) << flow.err;
}

// --classes and --set change the platoonsim classes; on a SUMO run whose vehicles all follow
// their vTypes they change nothing, which is said (they were ignored silently).
TEST(BadInput, ClassFlagsThatChangeNothingInASumoRunAreNamed) {
  const std::string cfg = kTinyDir + "tiny.sumocfg";
  const CmdResult r = run_cli("run " + cfg + " --set cacc.tau=1");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: --set cacc.tau=1: no vehicle of this SUMO run is of class 'cacc'"), std::string::npos)
      << r.err;
  const CmdResult used = run_cli("run " + cfg + " --set cacc.tau=1 --share 50 --equipped cacc");
  EXPECT_EQ(used.status, 0) << used.err;
  EXPECT_EQ(used.err.find("--set cacc.tau=1"), std::string::npos) << used.err;
}

// Values inside the documented ranges run without a collision (a collision stops these runs
// with exit 1): a zero minimal gap behind a red light, and a zero look-ahead, which the engine
// widens to each class's stopping distance (docs/engine.md).
TEST(BadInput, DocumentedEdgeValuesRunWithoutCollisions) {
  for (const char* dt : {"0.05", "0.5", "1"}) {
    const CmdResult r = run_cli(std::string("discharge --set ordinary.g_min=0 --downstream red --duration 120 --dt ") + dt);
    EXPECT_EQ(r.status, 0) << dt << "\n" << r.err;
  }
  const CmdResult wide = run_cli("run " + junction_with("lookahead_1000", "end = 900", "end = 900\nlookahead = 1000").string() + " --json");
  const CmdResult none = run_cli("run " + junction_with("lookahead_0", "end = 900", "end = 900\nlookahead = 0").string() + " --json");
  ASSERT_EQ(none.status, 0) << none.err;
  ASSERT_EQ(wide.status, 0) << wide.err;
  const auto a = nlohmann::json::parse(none.out), b = nlohmann::json::parse(wide.out);
  EXPECT_EQ(a["collisions"], 0);
  EXPECT_EQ(a["arrived"], b["arrived"]);
  EXPECT_EQ(a["trip_means"], b["trip_means"]);
}

}  // namespace
