// Sweep files (TOML): an experiment is data (docs/sweeps.md). A base scenario plus
// axes whose Cartesian product, times the replicates, is the indexed run list (docs/sweeps.md).
//
//   [experiment]
//   name = "mixed_queues"      # also the key of every run's random stream
//   kind = "discharge"         # what each run is
//   description = "..."
//   [base]                     # parameters shared by every run
//   duration = 60
//   [sweep]                    # axes, first slowest; a value may be a table of parameters
//   downstream = ["free", "red"]
//   penetration = [10, 25, 50]
//   [replicates]
//   count = 100                # runs per case, each with its own random stream
//   once_when = { penetration = [0, 100] }   # deterministic cases: one run
//   [output]
//   detector = true            # per-run detector CSV in runs/
//   trajectories = false
//   trips = false              # network runs: per-run trips, summary and platoon files
//   [[paper]]                  # reference values printed beside ours
//   a_max = 0.8
//   value = 20
//
// This file only reads and checks the structure; the experiment kind checks names and values.
#pragma once
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace psim {

using ParamValue = std::variant<double, std::string>;
std::string to_text(const ParamValue& v);  // 20, 0.8, free

struct Located {
  ParamValue value;
  int line = 0;
  int col = 0;
};
using ParamSet = std::map<std::string, Located>;

struct AxisValue {
  ParamSet params;    // a plain value sets one parameter named like the axis
  std::string label;  // for tables: `label`, else the value's text
  int line = 0;
};

struct Axis {
  std::string name;
  std::vector<AxisValue> values;
  int line = 0;
};

struct SweepSpec {
  std::string file;  // for diagnostics
  std::string name, kind, description;
  int name_line = 0, kind_line = 0;
  ParamSet base;
  std::vector<Axis> axes;
  int replicates = 1;
  std::map<std::string, std::vector<ParamValue>> once_when;
  int once_when_line = 0;
  bool save_detector = false;
  bool save_trajectories = false;
  bool save_trips = false;
  std::vector<ParamSet> paper;  // each: case parameters and `value`
};

SweepSpec parse_sweep_toml(const std::string& text, const std::string& file);
SweepSpec read_sweep_file(const std::string& path);

}  // namespace psim
