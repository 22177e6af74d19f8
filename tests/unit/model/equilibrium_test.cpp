// Equilibrium headways and flows (eqs. 6, 14-16) against values computed by hand.
#include <gtest/gtest.h>

#include "model/equilibrium.hpp"

namespace psim {
namespace {

ClassTable paper_classes() { return build_class_table(default_class_specs(), "paper-table"); }

TEST(Equilibrium, FlowsPerClass1440_2400_3000) {
  const ClassTable c = paper_classes();
  const double expected[] = {1440.0, 2400.0, 3000.0};  // paper Table 3
  for (std::size_t k = 0; k < 3; ++k) {
    const VehicleClass& vc = c.all()[k];
    const double h = equilibrium_headway(vc.model, vc.length);  // from the kernel
    EXPECT_NEAR(3600.0 / h, expected[k], 1e-6) << vc.name;
  }
  // eq. 6 with the defaults: theta_e = 2.05 + 9 / 20 = 2.5 s
  EXPECT_NEAR(equilibrium_gap(c.all()[0].model, 20.0), 4.0 + 20.0 * 2.05, 1e-9);
}

TEST(Equilibrium, MixedCurvesAgainstHandValues) {
  const ClassTable c = paper_classes();
  const ClassId o = c.find("ordinary"), acc = c.find("acc"), cacc = c.find("cacc");
  const MixParams pa = mix_params(c, o, acc), pc = mix_params(c, o, cacc);
  // lambda = 0: theta = 2.5 s, 24 veh/min; storage 300 / 9 = 33.3
  EXPECT_NEAR(mixed_flow_free(pa, 0.0), 24.0, 1e-12);
  EXPECT_NEAR(mixed_flow_red(pa, 0.0, 300, 1), 24.0, 1e-12);
  // ACC, lambda = 0.5: theta = 0.55 + 1.025 + 8.5 / 20 = 2.0 s -> 30 veh/min; storage 35.29
  EXPECT_NEAR(mixed_headway(pa, 0.5), 2.0, 1e-12);
  EXPECT_NEAR(mixed_flow_red(pa, 0.5, 300, 1), 30.0, 1e-12);
  // CACC, lambda = 0.5: theta = 0.4 + 1.025 + 0.425 = 1.85 s
  EXPECT_NEAR(mixed_flow_free(pc, 0.5), 60.0 / 1.85, 1e-12);
  // CACC, lambda = 0.75: theta = 1.525 s (39.34/min) but storage 300 / 8.25 = 36.36 binds
  EXPECT_NEAR(mixed_flow_free(pc, 0.75), 60.0 / 1.525, 1e-12);
  EXPECT_NEAR(mixed_flow_red(pc, 0.75, 300, 1), 300.0 / 8.25, 1e-12);
  // CACC, lambda = 1: theta = 1.2 s -> 50 veh/min; red: 300 / 8 = 37.5; two lanes: 50
  EXPECT_NEAR(mixed_flow_free(pc, 1.0), 50.0, 1e-12);
  EXPECT_NEAR(mixed_flow_red(pc, 1.0, 300, 1), 37.5, 1e-12);
  EXPECT_NEAR(mixed_flow_red(pc, 1.0, 300, 2), 50.0, 1e-12);
}

}  // namespace
}  // namespace psim
