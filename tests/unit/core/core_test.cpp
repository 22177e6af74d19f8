// core: string lists, random streams, diagnostics.
#include <gtest/gtest.h>

#include <cmath>

#include "core/diag.hpp"
#include "core/rng.hpp"
#include "core/strings.hpp"

namespace psim {
namespace {

TEST(Strings, SplitList) {
  EXPECT_EQ(split_list("O, C,A", ','), (std::vector<std::string>{"O", "C", "A"}));
  EXPECT_TRUE(split_list("", ',').empty());
  EXPECT_TRUE(split_list("  ", ',').empty());
  EXPECT_EQ(split_list("O,,C", ','), (std::vector<std::string>{"O", "", "C"}));
}

// Streams are functions of (name, run): the same key gives the same numbers anywhere, other
// keys other numbers, and uniform() stays in [0, 1) with mean 1/2.
TEST(RandomStream, KeyedAndUniform) {
  RandomStream a("mixed_queues", 7), b("mixed_queues", 7), c("mixed_queues", 8), d("table2", 7);
  const double first = a.uniform();
  EXPECT_EQ(first, b.uniform());
  EXPECT_NE(first, c.uniform());
  EXPECT_NE(first, d.uniform());
  double sum = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double u = a.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / n, 0.5, 4.0 * std::sqrt(1.0 / 12.0 / n));
  // FNV-1a of "a" is a published value
  EXPECT_EQ(hash_name("a"), 0xaf63dc4c8601ec8cULL);
}

TEST(Diagnostics, NinjaStyleAndSuggestions) {
  EXPECT_EQ(format_diagnostic({"f.toml", 3, 7, "bad value", "did you mean 'tau'?"}),
            "f.toml:3:7: error: bad value (did you mean 'tau'?)");
  EXPECT_EQ(format_diagnostic({"", 0, 0, "--dt nan is out of range", ""}), "error: --dt nan is out of range");
  EXPECT_EQ(closest_name("penetraton", {"penetration", "pattern", "preset"}), "penetration");
  EXPECT_EQ(closest_name("zzzzzz", {"penetration", "pattern"}), "");
}

}  // namespace
}  // namespace psim
