// Numeric helpers shared by the kernels. The kernels are written without branches (every
// case is computed, then selected) so that the engine's per-model loops vectorize; the
// transcendental functions then come from glibc's vector math library (libmvec), declared
// below the way glibc's own <math.h> declares them under -ffast-math (gcc only: clang has no
// __simd__ attribute and calls the scalar functions).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>

#if defined(__GLIBC__) && defined(__x86_64__) && !defined(__FAST_MATH__) && !defined(__clang__)
extern "C" {
__attribute__((__simd__("notinbranch"))) double tanh(double) noexcept;
__attribute__((__simd__("notinbranch"))) double exp2(double) noexcept;
__attribute__((__simd__("notinbranch"))) double log2(double) noexcept;
}
#endif

namespace psim {

// x^e = 2^(e log2 x) for x >= 0 and e > 0 (base 2: the vector exp2/log2 are faster than
// exp/log), kept away from the inputs that send the vector functions to a slow per-element
// path (log2 0; exp2 beyond +-1000). Results below 2^-1000 are 0 and above 2^1000 are +inf.
// The guards are arithmetic (multiplying by 0 or 1), not max/min or ?: on
// the arguments, which the compiler would move past the calls.
inline double exp_log(double x, double e) {
  const double zero = x <= 0.0;                    // 1 where x = 0: take log2 1 instead
  const double y = e * std::log2(x + zero);
  const double under = y < -1000.0;                // 1 where the result is below 2^-1000
  const double over = y > 1000.0;                  // 1 where it is above 2^1000
  const double r = std::exp2(y * (1.0 - under - over));
  return zero + under > 0.0 ? 0.0 : over > 0.0 ? std::numeric_limits<double>::infinity() : r;
}

// x^e for 0 <= x <= 1 and a real exponent e > 0.
inline double pow_unit(double x, double e) { return exp_log(x, e); }

// x^e for x >= 0 given general = exp_log(x, e): the exact product for the exponents the models
// use (the paper's delta1, delta2 are 4 and 8), `general` otherwise; a selection, no branch.
inline double pow_exact_or(double x, double e, double general) {
  const double x2 = x * x;
  const double x4 = x2 * x2;
  const double x8 = x4 * x4;
  return e == 2.0 ? x2 : e == 4.0 ? x4 : e == 8.0 ? x8 : general;
}

// x^e for x >= 0.
inline double pow_nonneg(double x, double e) { return pow_exact_or(x, e, exp_log(x, e)); }

}  // namespace psim
