// Experiment kinds: what one run of a sweep is. Each kind declares its parameters (name,
// type, default, valid range or choices), the metrics one run yields, a check of a complete
// parameter set, the run itself, and the equilibrium value of a case (eqs. 14-16) if it has
// one. Kinds are rows of one table, like the car-following models.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/sweep_file.hpp"

namespace psim {

using RunParams = std::map<std::string, ParamValue>;

struct ParamDecl {
  enum class Type { kNumber, kInteger, kString };
  std::string name;
  Type type;
  ParamValue def;
  double lo = 0.0, hi = 0.0;  // numbers: valid range [lo, hi] (lo excluded if lo_open)
  bool lo_open = false;
  std::vector<std::string> choices;  // strings: valid values (empty: checked by the kind)
  std::string help;
};

struct RunContext {
  std::string experiment;  // sweep name: key of the random stream
  std::uint64_t run = 0;   // run index: the other key
  bool save_detector = false;
  bool save_trajectories = false;
  int replicate = 0;       // the run's replicate within its case
  bool save_trips = false;
};

struct RunOutput {
  std::vector<double> metrics;                              // in the order of ExperimentKind::metrics
  std::vector<std::pair<std::string, std::string>> files;  // (file name, content) for runs/<index>.<name>
};

// (parameter name, message) for each problem of a complete parameter set.
using ParamProblems = std::vector<std::pair<std::string, std::string>>;

struct ExperimentKind {
  std::string name;
  std::string description;
  std::vector<ParamDecl> params;
  std::vector<std::string> metrics;  // the first is summarized per case
  ParamProblems (*check)(const RunParams&);
  RunOutput (*run)(const RunParams&, const RunContext&);
  double (*equilibrium)(const RunParams&);  // NaN: none for this case

  const ParamDecl* find_param(const std::string& name) const;
  std::vector<std::string> param_names() const;
};

const std::vector<ExperimentKind>& experiment_kinds();
const ExperimentKind& find_kind(const std::string& name);  // throws InputError

// Typed access to a complete parameter set.
double num(const RunParams& p, const std::string& key);
const std::string& str(const RunParams& p, const std::string& key);

// nullopt if v fits d, else the message ("penetration = 140 is out of range; ...").
std::optional<std::string> check_param(const ParamDecl& d, const ParamValue& v);

// The queue-discharge kind (discharge_kind.cpp) and the network-run kind (network_kind.cpp).
ExperimentKind discharge_kind();
ExperimentKind network_kind();

}  // namespace psim
