// The arterial for one hour of demand at dt = 0.05 s (target: >= 13 million vehicle-updates
// per second on one core, docs/performance.md). Each iteration
// is one whole run of the embedded scenario (scenarios/arterial/arterial.toml) without the
// time-space record, until every trip is done: network build, demand, routing and the
// simulation. items_per_second = vehicle-updates per second; the counters give the memory.
#include <benchmark/benchmark.h>

#include "io/scenario_sources.hpp"
#include "run/from_toml.hpp"
#include "run/pipeline.hpp"

namespace psim {
namespace {

void run_arterial(benchmark::State& state, const char* equipped, double share, int platoons = 0) {
  const ScenarioSpec spec = load_network_scenario("arterial");
  const ClassTable classes = build_class_table(default_class_specs(), spec.preset);
  RunOptions opt;
  opt.equipment = {share, {{classes.find(equipped), 1.0}}, equipped};
  opt.record_path = false;
  opt.platoons = platoons;
  std::int64_t updates = 0;
  std::size_t peak = 0, vehicles = 0;
  for (auto _ : state) {
    const RunResult r = run_scenario(toml_scenario(spec, classes), opt);
    updates += r.vehicle_updates;
    peak = r.peak_vehicles;
    vehicles = r.inserted;
  }
  state.SetItemsProcessed(updates);
  state.counters["peak_vehicles"] = static_cast<double>(peak);
  state.counters["vehicles"] = static_cast<double>(vehicles);
}

void BM_ArterialHour(benchmark::State& state) { run_arterial(state, "acc", 0.0); }
void BM_ArterialHourCacc50(benchmark::State& state) { run_arterial(state, "cacc", 50.0); }
// target: platoon management adds at most 20 % to the run time (docs/performance.md)
void BM_ArterialHourCacc50Platoons(benchmark::State& state) { run_arterial(state, "cacc", 50.0, 1); }

}  // namespace
}  // namespace psim

BENCHMARK(psim::BM_ArterialHour)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(psim::BM_ArterialHourCacc50)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(psim::BM_ArterialHourCacc50Platoons)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();
