// Car-following kernels (docs/models.md): equilibrium, limits, branch continuity, and
// values worked out by hand from the equations.
#include <gtest/gtest.h>

#include <cmath>

#include "model/cf/model.hpp"
#include "core/diag.hpp"
#include "model/cf/registry.hpp"

namespace psim {
namespace {

Situation follow(double v, double v_l, double g, double a_l = 0.0) {
  Situation s;
  s.v = v;
  s.v_l = v_l;
  s.g = g;
  s.a_l = a_l;
  s.has_leader = true;
  return s;
}

Situation free_road(double v) {
  Situation s;
  s.v = v;
  return s;
}

IidmPaper paper(double tau, double g_min, double d1, double d2) {
  IidmPaper m;
  m.tau = tau;
  m.g_min = g_min;
  m.delta1 = d1;
  m.delta2 = d2;
  return m;
}

// a = 0 at the equilibrium gap g_min + v tau for each class (v = v_l = v_max), paper Table 3.
TEST(Kernels, ZeroAccelerationAtEquilibriumGapPerClass) {
  struct Row { double tau, g_min; };
  for (Row r : {Row{2.05, 4.0}, Row{1.1, 3.0}, Row{0.8, 3.0}}) {
    for (auto [d1, d2] : {std::pair{4.0, 8.0}, std::pair{8.0, 4.0}}) {
      const IidmPaper m = paper(r.tau, r.g_min, d1, d2);
      EXPECT_DOUBLE_EQ(m.accel(follow(20.0, 20.0, r.g_min + 20.0 * r.tau)), 0.0);
      // below v_max too: z = 1 gives a = 0 in eq. 3
      for (double v : {0.0, 5.0, 10.0, 15.0}) EXPECT_NEAR(m.accel(follow(v, v, r.g_min + v * r.tau)), 0.0, 1e-12);
      Cacc c{m, 1.0};
      EXPECT_DOUBLE_EQ(c.accel(follow(20.0, 20.0, r.g_min + 20.0 * r.tau)), 0.0);
    }
  }
  IidmBook book;
  EXPECT_NEAR(book.accel(follow(10.0, 10.0, 4.0 + 10.0 * 2.05)), 0.0, 1e-12);
}

TEST(Kernels, PaperIidmHandValues) {
  // v = v_l = 10, g = 20: g_d = 24.5, z = 1.225 > 1: a = 1.5 (1 - 1.225^4)
  EXPECT_NEAR(paper(2.05, 4, 4, 8).accel(follow(10, 10, 20)), -1.8778130859375013, 1e-12);
  // g = 40: z = 0.6125, a* = 1.5 (1 - 0.5^8): a = a* (1 - z^(4 * 1.5 / a*))
  EXPECT_NEAR(paper(2.05, 4, 4, 8).accel(follow(10, 10, 40)), 1.2854627843676947, 1e-12);
  EXPECT_NEAR(paper(2.05, 4, 8, 4).accel(follow(10, 10, 40)), 1.3848029352622728, 1e-12);
  // free road: a* = a_max (1 - (v / v_max)^delta2)
  EXPECT_NEAR(paper(2.05, 4, 4, 8).accel(free_road(10)), 1.5 * (1 - std::pow(0.5, 8)), 1e-12);
}

TEST(Kernels, IdmHandValue) {
  // v = 10, v_l = 8, g = 20: s* = 4 + 20.5 + 20 / (2 sqrt 3); a = 1.5 (1 - 0.5^4 - (s*/g)^2)
  EXPECT_NEAR(Idm{}.accel(follow(10, 8, 20)), -2.030568619635938, 1e-12);
  EXPECT_NEAR(Idm{}.accel(free_road(10)), 1.5 * (1 - 0.0625), 1e-12);
}

TEST(Kernels, BookIidmHandValues) {
  IidmBook m;
  EXPECT_NEAR(m.accel(follow(10, 10, 40)), 0.9120657872650271, 1e-12);    // v < v0, z < 1
  EXPECT_NEAR(m.accel(follow(10, 10, 20)), -0.7509375000000005, 1e-12);   // v < v0, z >= 1
  EXPECT_NEAR(m.accel(free_road(25)), -0.9759999999999998, 1e-12);        // v > v0, free
  EXPECT_NEAR(m.accel(follow(25, 25, 40)), -2.337777343749999, 1e-12);    // v > v0, z >= 1
}

// SUMO's Krauss (krauss.hpp): v_safe is defined by "reacting for tau at v_safe, then braking
// by b dt every step, the vehicle stops within the gap plus the leader's own braking
// distance"; the test sums that braking sequence step by step instead of using the closed form.
double sumo_stop_distance(double v, double b, double dt, double tau) {
  double d = v * tau;
  for (double u = v - b * dt; u > 0.0; u -= b * dt) d += u * dt;
  return d;
}

TEST(Kernels, KraussSafeSpeedStopsWithinTheGapAsSumo) {
  Krauss k;
  k.sigma = 0.0;
  k.a_max = 1e3;  // never limited by acceleration or the emergency bound: the result is v_safe itself
  k.v_max = 1e3;
  k.b_max = 1e3;
  for (double dt : {1.0, 0.5, 0.1})
    for (double v_l : {0.0, 3.0, 10.0})
      for (double g : {4.0, 12.0, 40.0}) {
        Situation f = follow(8.0, v_l, g);
        f.dt = dt;
        const double v_safe = 8.0 + k.accel(f) * dt;
        const double leader_brake = sumo_stop_distance(v_l, k.b, dt, 0.0);
        EXPECT_NEAR(sumo_stop_distance(v_safe, k.b, dt, k.tau), g - k.g_min + leader_brake, 1e-5)
            << "dt " << dt << " v_l " << v_l << " g " << g;
      }
}

TEST(Kernels, KraussFreeRoadAndDawdlingAsSumo) {
  Krauss k;
  k.sigma = 0.0;
  Situation s = free_road(10.0);
  s.dt = 0.1;
  EXPECT_NEAR(k.accel(s), 2.6, 1e-12);  // min(v + a dt, v0) = 10.26
  k.sigma = 0.5;
  s.xi = 0.5;  // above a_max (m/s): dawdle by sigma a_max dt xi
  EXPECT_NEAR(k.accel(s), (10.26 - 0.5 * 2.6 * 0.1 * 0.5 - 10.0) / 0.1, 1e-12);
  Situation start = free_road(0.0);
  start.dt = 0.5;
  start.xi = 0.5;  // v_des = 1.3 below a_max: dawdle by sigma v_des dt xi, so a start is never prevented
  EXPECT_NEAR(k.accel(start), (1.3 - 0.5 * 1.3 * 0.5 * 0.5) / 0.5, 1e-12);
  // dawdling does not brake harder than b: v' >= v - b dt
  Situation fast = free_road(10.0);
  fast.dt = 1.0;
  fast.v_limit = 5.6;
  fast.xi = 0.999;
  k.sigma = 1.0;
  EXPECT_NEAR(k.accel(fast), 5.5 - 10.0, 1e-12);  // 5.6 - 2.6 0.999 would be below 10 - 4.5
}

// Finite results in every limit (docs/models.md).
TEST(Kernels, FiniteInEveryLimit) {
  const double eps = 1e-12;
  std::vector<CarFollowingModel> models;
  for (const auto& spec : model_registry()) models.push_back(spec.make(spec.defaults()));
  std::vector<Situation> cases = {
      follow(20.0 - eps, 20.0, 200.0),  // a* -> 0 from below
      follow(20.0, 20.0, 200.0),        // a* = 0
      follow(20.0, 20.0, 30.0),
      follow(30.0, 10.0, 50.0),         // v > v_max
      free_road(30.0),
      follow(10.0, 0.0, 0.0),           // g = 0
      follow(10.0, 0.0, -1.0),          // g < 0
      follow(5.0, 0.0, 1e-300, 0.0),    // CAH: s -> 0, zero denominator
      follow(5.0, 0.0, 10.0, 0.0),      // CAH: v_l = 0, a_l = 0 (denominator 0)
      follow(0.0, 0.0, 3.0, 0.0),
      follow(5.0, 7.0, 10.0, 50.0),     // a_l above a_max
  };
  for (const auto& m : models)
    for (const auto& s : cases) {
      const double a = accel(m, s);
      EXPECT_TRUE(std::isfinite(a)) << "model " << m.index() << " v=" << s.v << " g=" << s.g;
      EXPECT_GE(a, -20.0);
    }
  // the limit a* -> 0 is continuous: the second branch tends to 0
  const IidmPaper p = paper(2.05, 4, 4, 8);
  EXPECT_NEAR(p.accel(follow(20.0 - 1e-9, 20.0, 200.0)), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(p.accel(follow(20.0, 20.0, 200.0)), 0.0);
  EXPECT_DOUBLE_EQ(p.accel(follow(10.0, 0.0, 0.0)), -p.b_max);
}

// The CAH's two branches meet on the switching boundary v_l (v - v_l) = -2 s a_l~.
TEST(Kernels, CahBranchesContinuous) {
  for (double v : {2.0, 8.0, 15.0})
    for (double v_l : {1.0, 5.0, 12.0})
      for (double a_l : {-3.0, -1.0, -0.2}) {
        const double dv = std::max(v - v_l, 0.0);
        if (dv == 0.0) continue;
        const double s_b = -v_l * dv / (2.0 * a_l);  // boundary gap
        const double below = cah_accel(v, v_l, s_b * (1 - 1e-9), a_l, 1.5);
        const double above = cah_accel(v, v_l, s_b * (1 + 1e-9), a_l, 1.5);
        EXPECT_NEAR(below, above, 1e-6) << v << " " << v_l << " " << a_l;
        EXPECT_NEAR(below, v * a_l / v_l, 1e-6);  // both equal v a_l / v_l there
      }
  // faster leader: continuous through a_l = 0
  EXPECT_NEAR(cah_accel(5.0, 8.0, 10.0, -1e-9, 1.5), cah_accel(5.0, 8.0, 10.0, 1e-9, 1.5), 1e-6);
  // zero denominator (v_l = 0, a_l = 0): the limit -v^2 / (2 s) of both branches
  EXPECT_NEAR(cah_accel(5.0, 0.0, 10.0, 0.0, 1.5), -25.0 / 20.0, 1e-12);
  EXPECT_NEAR(cah_accel(5.0, 0.0, 10.0, -1e-9, 1.5), -25.0 / 20.0, 1e-6);
  // a_l~ = min(a_l, a_max)
  EXPECT_DOUBLE_EQ(cah_accel(5.0, 5.0, 10.0, 3.0, 1.5), 1.5);
}

TEST(Kernels, CaccBlendMatchesEquation12) {
  const IidmPaper m = paper(0.8, 3, 8, 4);
  // a closing situation where the CAH is milder than the IIDM
  const Situation s = follow(12.0, 8.0, 9.0, 0.5);
  const double a_iidm = m.accel(s);
  const double a_cah = cah_accel(12.0, 8.0, 9.0, 0.5, 1.5);
  ASSERT_GT(a_cah, a_iidm);
  const double expected = a_cah + 2.0 * std::tanh((a_iidm - a_cah) / 2.0);
  EXPECT_NEAR((Cacc{m, 1.0}.accel(s)), expected, 1e-12);
  EXPECT_NEAR((Cacc{m, 0.0}.accel(s)), a_iidm, 1e-12);
  EXPECT_NEAR((Cacc{m, 0.5}.accel(s)), 0.5 * a_iidm + 0.5 * expected, 1e-12);
  // where the CAH is harsher, the IIDM value stands
  const Situation t = follow(10.0, 10.0, 40.0, -2.0);
  EXPECT_DOUBLE_EQ((Cacc{m, 1.0}.accel(t)), m.accel(t));
}

TEST(Registry, EveryModelBuildsFromItsDefaultsAndUnknownNamesAreErrors) {
  for (const auto& spec : model_registry()) {
    for (const auto& p : spec.params) EXPECT_FALSE(check_value(p, p.def)) << spec.name << "." << p.name;
    EXPECT_EQ(kind(spec.make(spec.defaults())), spec.kind);
  }
  try {
    find_model("iidm-papr");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'iidm-paper'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(find_preset("paper"), InputError);
  EXPECT_EQ(find_preset("paper-table").values.at("delta1"), 8.0);
  EXPECT_EQ(find_preset("paper-printed").values.at("delta1"), 4.0);
}

}  // namespace
}  // namespace psim
