// Counter-based random streams keyed by (experiment, run): portable and
// independent of thread or process count (docs/engine.md, "Determinism").
// Output i of stream (key) is splitmix64's finalizer applied to key + i * golden,
// so any run can be recomputed anywhere without shared state.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace psim {

// SplitMix64 finalizer (Steele, Lea, Flood 2014): a bijective 64-bit mixer.
constexpr std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// FNV-1a 64-bit hash of a name (stable across platforms).
constexpr std::uint64_t hash_name(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

class RandomStream {
 public:
  // One stream per (experiment name, run index).
  RandomStream(std::string_view experiment, std::uint64_t run)
      : key_(mix64(hash_name(experiment) ^ mix64(run + 0x9e3779b97f4a7c15ULL))) {}
  explicit RandomStream(std::uint64_t key) : key_(mix64(key)) {}

  std::uint64_t next_u64() { return mix64(key_ + (counter_++) * 0x9e3779b97f4a7c15ULL); }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  bool bernoulli(double p) { return uniform() < p; }

 private:
  std::uint64_t key_;
  std::uint64_t counter_ = 0;
};

// Every random number of one run comes from here (the one derivation): the run is named by
// its experiment (a sweep's or a scenario's name) and its index (a sweep's run index, a
// scenario's seed), and each use draws from its own stream, keyed by a purpose and an entity
// (a demand row, a trip, a vehicle), so that adding draws for one purpose moves no other.
struct RunSeed {
  std::string experiment;
  std::uint64_t run = 0;

  // The run's own stream (the queue of a discharge run).
  RandomStream stream() const { return RandomStream(experiment, run); }
  // The stream of `purpose` for entity k, e.g. ("demand", row) or ("equipment", trip).
  RandomStream stream(std::string_view purpose, std::uint64_t k) const {
    return RandomStream(experiment + ":" + std::string(purpose), run * 1000003ULL + k);
  }
  // The key of the engine's per-step draws (step_draw).
  std::uint64_t engine_key() const { return mix64(hash_name(experiment) ^ run); }
};

// The draw in [0, 1) of a stochastic model for `vehicle` at `step` (Krauss dawdling): one
// independent value per (key, vehicle, step), whatever the order of evaluation.
inline double step_draw(std::uint64_t key, std::uint64_t vehicle, std::int64_t step) {
  return RandomStream(key ^ mix64(vehicle * 0x100000001b3ULL + static_cast<std::uint64_t>(step))).uniform();
}

}  // namespace psim
