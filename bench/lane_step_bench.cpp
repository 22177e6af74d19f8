// Lane-step throughput (target: >= 50 million vehicle-updates per second on one core, docs/performance.md).
//
// A long single lane closed into a ring (its successor is itself) holds n vehicles at random
// spacings (12 to 60 m) and random safe speeds, so that at any moment some accelerate, some
// brake and some cruise, as in real traffic. Each benchmark iteration starts again from that
// same state (set up outside the timing) and runs 100 steps of Engine::step() at dt = 0.05 s:
// leaders, accelerations, integration and lane ends. A uniform ring would converge to a
// degenerate equilibrium (z = 1 for every vehicle) whose cost is not that of real traffic.
// items_per_second = vehicle-updates per second.
#include <benchmark/benchmark.h>

#include <memory>

#include "core/rng.hpp"
#include "exp/queue_discharge.hpp"
#include "sim/engine.hpp"

namespace psim {
namespace {

constexpr int kStepsPerIteration = 100;

struct RingScenario {
  Network net;
  ClassTable classes;
  LaneId lane;
  std::vector<double> x, v;
  std::vector<ClassId> cls;
};

// share_cacc < 0: all ordinary; otherwise ACC/CACC with that CACC share.
std::unique_ptr<RingScenario> make_ring(int n, double share_cacc) {
  auto r = std::make_unique<RingScenario>();
  r->classes = build_class_table(default_class_specs(), "paper-table");
  RandomStream rng("lane-step-bench", static_cast<std::uint64_t>(n));
  double pos = 0.0;
  for (int k = 0; k < n; ++k) {
    const ClassId c(share_cacc < 0 ? 0 : (rng.uniform() < share_cacc ? 2 : 1));
    const Kinematics kin = kinematics(r->classes[c].model);
    const double spacing = 12.0 + 48.0 * rng.uniform();  // to the vehicle ahead (ring: the last one)
    const double gap = spacing - 5.0;
    pos -= spacing;
    // at most the speed whose equilibrium gap is this gap, so the start is safe
    const double v_safe = std::min(20.0, std::max(0.0, (gap - kin.g_min) / kin.tau));
    r->cls.push_back(c);
    r->v.push_back(v_safe * (0.5 + 0.5 * rng.uniform()));
    r->x.push_back(pos);
  }
  const double length = -pos;
  r->lane = r->net.add_lane(r->net.add_link("ring"), length, 20.0);
  r->net.connect(r->lane, r->lane);
  for (auto& x : r->x) x += length;
  return r;
}

void run_bench(benchmark::State& state, double share_cacc) {
  const int n = static_cast<int>(state.range(0));
  const auto ring = make_ring(n, share_cacc);
  for (auto _ : state) {
    state.PauseTiming();
    Engine w(ring->net, ring->classes, SimConfig::with_dt(0.05));
    for (int k = 0; k < n; ++k) w.add_vehicle(ring->cls[k], ring->lane, ring->x[k], ring->v[k]);
    state.ResumeTiming();
    for (int s = 0; s < kStepsPerIteration; ++s) w.step();
    benchmark::DoNotOptimize(w.vehicles().x.data());
  }
  state.SetItemsProcessed(state.iterations() * n * kStepsPerIteration);
}

void BM_RingIidm(benchmark::State& state) { run_bench(state, -1.0); }
void BM_RingMixedAccCacc(benchmark::State& state) { run_bench(state, 0.5); }

// A queue of n vehicles standing at g_min behind a stop line that turns green at t = 0 (the
// paper's experiment, long): each iteration is the first 200 s of the discharge, so the start
// wave runs through about 1000 vehicles and the front ones reach free flow.
void run_queue(benchmark::State& state, double share_cacc) {
  const int n = static_cast<int>(state.range(0));
  const ClassTable classes = build_class_table(default_class_specs(), "paper-table");
  RandomStream rng("lane-step-queue", static_cast<std::uint64_t>(n));
  std::vector<ClassId> cls;
  for (int k = 0; k < n; ++k) cls.push_back(ClassId(share_cacc < 0 ? 0 : (rng.uniform() < share_cacc ? 2 : 1)));
  Network net;
  const LaneId lane = net.add_lane(net.add_link("queue"), 10.0 * n + 10.0, 20.0);
  const LaneId exit = net.add_lane(net.add_link("downstream"), 5000.0, 20.0);
  net.connect(lane, exit);
  const std::vector<double> x0 = queue_positions(cls, classes);
  constexpr int kSteps = 4000;  // 200 s
  for (auto _ : state) {
    state.PauseTiming();
    Engine w(net, classes, SimConfig::with_dt(0.05));
    for (int k = 0; k < n; ++k) w.add_vehicle(cls[k], lane, 10.0 * n + 10.0 + x0[k], 0.0);
    state.ResumeTiming();
    for (int s = 0; s < kSteps; ++s) w.step();
    benchmark::DoNotOptimize(w.vehicles().x.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n) * kSteps);
}

void BM_QueueIidm(benchmark::State& state) { run_queue(state, -1.0); }
void BM_QueueMixedAccCacc(benchmark::State& state) { run_queue(state, 0.5); }

BENCHMARK(BM_RingIidm)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RingMixedAccCacc)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QueueIidm)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_QueueMixedAccCacc)->Arg(2000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace psim

BENCHMARK_MAIN();
