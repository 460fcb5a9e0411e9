// The MPFR elementary-function backend: each bound is MPFR's correctly rounded result with
// directed rounding (MPFR_RNDD for lower bounds, MPFR_RNDU for upper bounds) at 53 bits.
//
// Arguments are doubles, so mpfr_set_d into a 53-bit variable is exact. MPFR's exponent range is
// far wider than double's; mpfr_get_d then rounds once more in the same direction (to a
// subnormal, to 0, to DBL_MAX or to infinity), which keeps the bound on the same side.
#include <mpfr.h>

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>

#include "elementary_impl.hpp"

namespace sipline::taylor::detail {

namespace {

// Per-thread 53-bit scratch variables: no allocation per call.
struct Scratch {
  mpfr_t x, y, r;
  Scratch() {
    mpfr_init2(x, 53);
    mpfr_init2(y, 53);
    mpfr_init2(r, 53);
  }
  // At thread exit: also MPFR's caches of this thread (constants such as pi and log 2), which
  // would otherwise outlive the thread (LeakSanitizer reports them).
  ~Scratch() {
    mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
    mpfr_clear(x);
    mpfr_clear(y);
    mpfr_clear(r);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

mpfr_rnd_t direction(bool up) { return up ? MPFR_RNDU : MPFR_RNDD; }

// An MPFR variable of a given precision, cleared on scope exit.
struct Var {
  mpfr_t v;
  explicit Var(mpfr_prec_t prec) { mpfr_init2(v, prec); }
  ~Var() { mpfr_clear(v); }
  Var(const Var&) = delete;
  Var& operator=(const Var&) = delete;
};

// Binary exponent of |v| (0 for v = 0).
int magnitude(double v) { return v == 0.0 ? 0 : std::ilogb(v); }

}  // namespace

namespace {
// s.r = f(s.x) rounded in direction rnd; returns MPFR's ternary value (0: exact).
int evaluate(Scratch& s, Elementary f, mpfr_rnd_t rnd) {
  // clang-format off
  switch (f) {
    case Elementary::exp: return mpfr_exp(s.r, s.x, rnd);
    case Elementary::log: return mpfr_log(s.r, s.x, rnd);
    case Elementary::sqrt: return mpfr_sqrt(s.r, s.x, rnd);
    case Elementary::sin: return mpfr_sin(s.r, s.x, rnd);
    case Elementary::cos: return mpfr_cos(s.r, s.x, rnd);
    case Elementary::tan: return mpfr_tan(s.r, s.x, rnd);
    case Elementary::atan: return mpfr_atan(s.r, s.x, rnd);
    case Elementary::asin: return mpfr_asin(s.r, s.x, rnd);
    case Elementary::acos: return mpfr_acos(s.r, s.x, rnd);
    case Elementary::sinh: return mpfr_sinh(s.r, s.x, rnd);
    case Elementary::cosh: return mpfr_cosh(s.r, s.x, rnd);
    case Elementary::tanh: return mpfr_tanh(s.r, s.x, rnd);
  }
  // clang-format on
  return 0;  // unreachable
}
}  // namespace

double mpfrBound(Elementary f, double v, bool up) {
  Scratch& s = scratch();
  const mpfr_rnd_t rnd = direction(up);
  mpfr_set_d(s.x, v, MPFR_RNDN);  // exact
  evaluate(s, f, rnd);
  return mpfr_get_d(s.r, rnd);
}

namespace {
// sin and cos of one argument come in pairs (a Taylor model's sin and cos at its centre and at its
// range's ends: seriesSinCos): one mpfr_sin_cos gives both, each correctly rounded in the
// direction asked (the same numbers as mpfr_sin and mpfr_cos; its ternary value is s + 4 c, each
// 0 when exact), about 0.65 of the two calls' time. The other's bounds wait in a small per-thread
// memo keyed by the argument's bits (direct-mapped: the last arguments of one evaluation).
struct SinCosMemo {
  std::uint64_t bits = 0;
  bool valid = false;
  double sin_lo = 0.0, sin_hi = 0.0, cos_lo = 0.0, cos_hi = 0.0;
};
constexpr std::size_t kMemoSlots = 8;

const SinCosMemo& sinCosBounds(double v) {
  thread_local std::array<SinCosMemo, kMemoSlots> memo{};
  const auto bits = std::bit_cast<std::uint64_t>(v);
  SinCosMemo& m = memo[(bits ^ (bits >> 29) ^ (bits >> 47)) % kMemoSlots];
  if (m.valid && m.bits == bits) return m;
  Scratch& s = scratch();
  mpfr_set_d(s.x, v, MPFR_RNDN);  // exact
  // y = the largest 53-bit number <= sin v, r = the same for cos v; unless exact, the next ones
  // are above.
  const int ternary = mpfr_sin_cos(s.y, s.r, s.x, MPFR_RNDD);
  m.sin_lo = mpfr_get_d(s.y, MPFR_RNDD);
  if ((ternary & 3) != 0) mpfr_nextabove(s.y);
  m.sin_hi = mpfr_get_d(s.y, MPFR_RNDU);
  m.cos_lo = mpfr_get_d(s.r, MPFR_RNDD);
  if ((ternary >> 2) != 0) mpfr_nextabove(s.r);
  m.cos_hi = mpfr_get_d(s.r, MPFR_RNDU);
  m.bits = bits;
  m.valid = true;
  return m;
}
}  // namespace

void mpfrBounds(Elementary f, double v, double* lo, double* hi) {
  if ((f == Elementary::sin || f == Elementary::cos) && std::isfinite(v)) {
    const SinCosMemo& m = sinCosBounds(v);
    *lo = f == Elementary::sin ? m.sin_lo : m.cos_lo;
    *hi = f == Elementary::sin ? m.sin_hi : m.cos_hi;
    return;
  }
  Scratch& s = scratch();
  mpfr_set_d(s.x, v, MPFR_RNDN);
  // r = the largest 53-bit number <= f(v); unless exact, the next one is > f(v).
  const int ternary = evaluate(s, f, MPFR_RNDD);
  *lo = mpfr_get_d(s.r, MPFR_RNDD);
  if (ternary != 0) mpfr_nextabove(s.r);
  *hi = mpfr_get_d(s.r, MPFR_RNDU);
}

double mpfrAtan2(double y, double x, bool up) {
  Scratch& s = scratch();
  const mpfr_rnd_t rnd = direction(up);
  mpfr_set_d(s.y, y, MPFR_RNDN);
  mpfr_set_d(s.x, x, MPFR_RNDN);
  mpfr_atan2(s.r, s.y, s.x, rnd);
  return mpfr_get_d(s.r, rnd);
}

double mpfrPow(double x, double y, bool up) {
  Scratch& s = scratch();
  const mpfr_rnd_t rnd = direction(up);
  mpfr_set_d(s.x, x, MPFR_RNDN);
  mpfr_set_d(s.y, y, MPFR_RNDN);
  mpfr_pow(s.r, s.x, s.y, rnd);
  return mpfr_get_d(s.r, rnd);
}

bool mpfrQuarterTurns(double lo, double hi, bool residue[4]) {
  // 2 v / pi for |v| < 2^(e+1) has magnitude below 2^(e+1); with pi to e + 80 bits the quotient's
  // absolute error is below 2^-70, and its integer part fits the precision.
  const int e = std::max({0, magnitude(lo), magnitude(hi)});
  const auto prec = static_cast<mpfr_prec_t>(e + 80);
  Var pi_lo(prec), pi_hi(prec), t(prec), a(prec), b(prec);
  mpfr_const_pi(pi_lo.v, MPFR_RNDD);
  mpfr_const_pi(pi_hi.v, MPFR_RNDU);
  // a <= 2 lo / pi: divide by the larger pi when lo >= 0, by the smaller when lo < 0.
  mpfr_set_d(t.v, lo, MPFR_RNDN);
  mpfr_mul_2ui(t.v, t.v, 1, MPFR_RNDN);  // exact
  mpfr_div(a.v, t.v, lo >= 0.0 ? pi_hi.v : pi_lo.v, MPFR_RNDD);
  // b >= 2 hi / pi.
  mpfr_set_d(t.v, hi, MPFR_RNDN);
  mpfr_mul_2ui(t.v, t.v, 1, MPFR_RNDN);
  mpfr_div(b.v, t.v, hi >= 0.0 ? pi_lo.v : pi_hi.v, MPFR_RNDU);
  // The integers in [a, b]: ceil(a) .. floor(b), exact at this precision.
  mpfr_ceil(a.v, a.v);
  mpfr_floor(b.v, b.v);
  for (int r = 0; r < 4; ++r) residue[r] = false;
  if (mpfr_greater_p(a.v, b.v) != 0) return true;
  mpfr_sub(t.v, b.v, a.v, MPFR_RNDN);  // exact: both integers below 2^(e + 2)
  if (mpfr_cmp_ui(t.v, 3) >= 0) return false;
  const long count = mpfr_get_si(t.v, MPFR_RNDN) + 1;
  // ceil(a) mod 4 from a mod 4 (mpfr_fmod is exact).
  mpfr_fmod_ui(t.v, a.v, 4, MPFR_RNDN);
  long first = mpfr_get_si(t.v, MPFR_RNDN);
  if (first < 0) first += 4;
  for (long i = 0; i < count; ++i) residue[(first + i) % 4] = true;
  return true;
}

}  // namespace sipline::taylor::detail
