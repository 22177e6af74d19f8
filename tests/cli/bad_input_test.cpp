// Mistakes made at scale (docs/reliability.md): every value, flag and file kind that cannot be
// run is refused with exit status 2 and a message naming the place and the problem, never run
// into a crash, a hang, unbounded memory or an exit-0 result that was not computed.
#include <gtest/gtest.h>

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
  expect_bad_input("run " + tiny_with("huge_step", "end=\"100\" vehsPerHour=\"360\"", "1e308").string(),
                   "tiny.sumocfg:2: error: step-length 1e+308 s must be in [0.001, 10]");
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
                   "flow 'f' expands to 5e+14 vehicles");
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

}  // namespace
