// The vectorized loops compute what the scalar kernels compute: every model, random
// situations (with and without leader, above and below v0, small gaps, standing vehicles),
// batch sizes that exercise the vector body and its remainder.
#include <gtest/gtest.h>

#include <cmath>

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
      accel_batch(m, 0.05, b, a.data());
      for (std::size_t k = 0; k < n; ++k) {
        const double want = accel(m, cases[k]);
        EXPECT_NEAR(a[k], want, 1e-9 * std::max(1.0, std::abs(want)))
            << spec.name << " n=" << n << " v=" << cases[k].v << " v_l=" << cases[k].v_l << " g=" << cases[k].g;
      }
    }
  }
}

}  // namespace
}  // namespace psim
