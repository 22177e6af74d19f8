// The vectorized loops compute what the scalar kernels compute: every model, random
// situations (with and without leader, above and below v0, small gaps, standing vehicles),
// batch sizes that exercise the vector body and its remainder.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <utility>

#include "core/rng.hpp"
#include "model/cf/registry.hpp"
#include "sim/accel_batch.hpp"

namespace psim {
namespace {

TEST(AccelBatch, MatchesTheScalarKernelForEveryModel) {
  RandomStream rng("accel-batch-test", 0);
  for (const auto& spec : model_registry()) {
    ParamValues p = spec.defaults();
    if (p.count("delta1")) p["delta1"] = 8.0, p["delta2"] = 4.0;  // paper-table exponents
    const CarFollowingModel m = spec.make(p);
    for (std::size_t n : {1u, 7u, 8u, 9u, 61u, 1000u}) {
      SituationBatch b;
      std::vector<Situation> cases;
      for (std::size_t k = 0; k < n; ++k) {
        Situation s;
        s.v = rng.uniform() < 0.1 ? 0.0 : 25.0 * rng.uniform();  // some standing, some above v0
        s.v_l = 25.0 * rng.uniform();
        s.g = rng.uniform() < 0.2 ? std::numeric_limits<double>::infinity() : 0.5 + 60.0 * rng.uniform();
        s.a_l = -3.0 + 5.0 * rng.uniform();
        s.v_limit = 20.0;
        s.dt = 0.05;
        s.xi = rng.uniform();
        s.has_leader = std::isfinite(s.g);
        cases.push_back(s);
        b.push(VehicleId(static_cast<int>(k)), s);
      }
      std::vector<double> a(n, std::nan(""));
      accel_batch(m, 0.05, b, 0, b.size(), a.data());
      for (std::size_t k = 0; k < n; ++k) {
        const double want = accel(m, cases[k]);
        EXPECT_NEAR(a[k], want, 1e-9 * std::max(1.0, std::abs(want)))
            << spec.name << " n=" << n << " v=" << cases[k].v << " v_l=" << cases[k].v_l << " g=" << cases[k].g;
      }
    }
  }
}

// The leaders phase's parts are merged into one batch and its rows cut among the threads at
// multiples of 64 (sim/leaders.cpp, accelerate): every row must get the bits one call over the
// whole batch gives it, the rows of the vector loop's tail included.
TEST(AccelBatch, RangesCutAtMultiplesOf64GiveTheBitsOfOneCall) {
  RandomStream rng("accel-batch-ranges", 0);
  for (const auto& spec : model_registry()) {
    const CarFollowingModel m = spec.make(spec.defaults());
    const std::size_t n = 64 * 5 + 13;  // the last range ends in the scalar tail
    SituationBatch whole, part0, part1;
    for (std::size_t k = 0; k < n; ++k) {
      Situation s;
      s.v = 25.0 * rng.uniform();
      s.v_l = 25.0 * rng.uniform();
      s.g = 0.5 + 60.0 * rng.uniform();
      s.a_l = -3.0 + 5.0 * rng.uniform();
      s.v_limit = 20.0;
      s.dt = 0.1;
      s.xi = rng.uniform();
      s.has_leader = true;
      whole.push(VehicleId(static_cast<int>(k)), s);
      (k < 150 ? part0 : part1).push(VehicleId(static_cast<int>(k)), s);
    }
    // the parts merged as accelerate merges them: part 0 in place, part 1 placed after it
    part0.resize(n);
    part0.place(part1, 150);
    std::vector<double> one(n), cut(n);
    accel_batch(m, 0.1, whole, 0, n, one.data());
    for (auto [first, end] : {std::pair<std::size_t, std::size_t>{0, 128}, {128, 192}, {192, n}})
      accel_batch(m, 0.1, part0, first, end, cut.data());
    for (std::size_t k = 0; k < n; ++k)
      EXPECT_EQ(std::memcmp(&one[k], &cut[k], sizeof(double)), 0) << spec.name << " row " << k;
  }
}

// A batch grows at once to the rows asked for, leaving new rows unset (sim/accel_batch.hpp):
// the rows written before a growth keep their values, whether it grows by one push or for a
// tail's room, and each row read is the one written there.
TEST(AccelBatch, GrowingKeepsTheRowsWritten) {
  SituationBatch b;
  auto row = [](std::size_t k) {
    Situation s;
    s.v = 0.25 * static_cast<double>(k);
    s.v_l = 1.0 + s.v;
    s.g = 2.0 + s.v;
    s.a_l = -s.v;
    s.v_limit = 3.0 + s.v;
    s.xi = 4.0 + s.v;
    s.has_leader = true;
    return s;
  };
  std::size_t n = 0;
  for (; n < 100; ++n) b.push(VehicleId(static_cast<int>(n)), row(n));  // grows from 64 rows by a push
  SituationBatch::Tail tail;
  tail.open(b, 10000);  // one growth for all of the tail's rows
  for (; n < 10100; ++n) tail.push(VehicleId(static_cast<int>(n)), row(n));
  tail.close();
  for (; n < 20300; ++n) b.push(VehicleId(static_cast<int>(n)), row(n));  // and again by pushes
  ASSERT_EQ(b.size(), n);
  b.resize(n + 5000);  // rows kept below the old size
  for (std::size_t k = 0; k < n; ++k) {
    const Situation s = row(k);
    ASSERT_EQ(b.vehicle[k], VehicleId(static_cast<int>(k))) << "row " << k;
    ASSERT_EQ(b.v[k], s.v) << "row " << k;
    ASSERT_EQ(b.v_l[k], s.v_l) << "row " << k;
    ASSERT_EQ(b.g[k], s.g) << "row " << k;
    ASSERT_EQ(b.a_l[k], s.a_l) << "row " << k;
    ASSERT_EQ(b.v_limit[k], s.v_limit) << "row " << k;
    ASSERT_EQ(b.xi[k], s.xi) << "row " << k;
  }
}

}  // namespace
}  // namespace psim
