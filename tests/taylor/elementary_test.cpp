// Tests of elementary.hpp: the per-thread backend switch, and containment of Interval's elementary
// functions in both backends against 200-bit MPFR references, with the hard cases (huge sin/cos
// arguments, log near 1 and near 0, tiny and huge exp, atan2 in every quadrant and on the axes,
// pow). The MPFR backend is also checked to be correctly rounded (a point argument gives the two
// doubles around the true value, or the value itself).
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "mpfr_reference.hpp"

namespace sipline::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr ElementaryBackend kBackends[] = {ElementaryBackend::libm_4ulp, ElementaryBackend::mpfr};

Mp pow(const Mp& x, const Mp& y) { return Mp::apply(mpfr_pow, x, y); }

// Is [lo, hi] the correctly rounded pair around v: lo = v rounded down, hi = v rounded up?
bool correctlyRounded(const Interval& r, const Mp& v) {
  return r.lower() == v.toDouble(MPFR_RNDD) && r.upper() == v.toDouble(MPFR_RNDU);
}

TEST(ElementaryBackend, DefaultIsLibmAndGuardsNestAndRestore) {
  EXPECT_EQ(elementaryBackend(), ElementaryBackend::libm_4ulp);
  EXPECT_STREQ(elementaryBackendName(), "libm+4ulp");
  {
    ScopedElementaryBackend outer(ElementaryBackend::mpfr);
    EXPECT_EQ(elementaryBackend(), ElementaryBackend::mpfr);
    EXPECT_STREQ(elementaryBackendName(), "mpfr");
    {
      ScopedElementaryBackend inner(ElementaryBackend::libm_4ulp);
      EXPECT_EQ(elementaryBackend(), ElementaryBackend::libm_4ulp);
    }
    EXPECT_EQ(elementaryBackend(), ElementaryBackend::mpfr);
  }
  EXPECT_EQ(elementaryBackend(), ElementaryBackend::libm_4ulp);
  EXPECT_STREQ(elementaryBackendName(ElementaryBackend::mpfr), "mpfr");
  EXPECT_STREQ(elementaryBackendName(ElementaryBackend::libm_4ulp), "libm+4ulp");
}

TEST(ElementaryBackend, IsPerThread) {
  ScopedElementaryBackend guard(ElementaryBackend::mpfr);
  ElementaryBackend seen = ElementaryBackend::mpfr;
  Interval e;
  std::thread worker([&] {
    seen = elementaryBackend();
    ScopedElementaryBackend own(ElementaryBackend::mpfr);
    e = exp(Interval(1.0));  // MPFR from a second thread: its own scratch space
  });
  worker.join();
  EXPECT_EQ(seen, ElementaryBackend::libm_4ulp);  // a new thread starts with the default
  EXPECT_EQ(elementaryBackend(), ElementaryBackend::mpfr);
  EXPECT_TRUE(correctlyRounded(e, exp(Mp(1.0))));
}

// A unary function: the Interval version, its reference and the domain to sample.
struct Unary {
  std::string name;
  std::function<Interval(const Interval&)> f;
  std::function<Mp(const Mp&)> ref;
  double lo, hi;     // arguments are drawn from [lo, hi]
  bool log_uniform;  // draw |x| log-uniformly (lo > 0)
};

std::vector<Unary> unaryFunctions() {
  return {
      {"exp", [](const Interval& x) { return exp(x); }, [](const Mp& x) { return exp(x); }, -740,
       700, false},
      {"log", [](const Interval& x) { return log(x); }, [](const Mp& x) { return log(x); }, 1e-300,
       1e300, true},
      {"sqrt", [](const Interval& x) { return sqrt(x); }, [](const Mp& x) { return sqrt(x); },
       1e-300, 1e300, true},
      {"sin", [](const Interval& x) { return sin(x); }, [](const Mp& x) { return sin(x); }, -20, 20,
       false},
      {"cos", [](const Interval& x) { return cos(x); }, [](const Mp& x) { return cos(x); }, -20, 20,
       false},
      {"atan", [](const Interval& x) { return atan(x); }, [](const Mp& x) { return atan(x); }, -1e3,
       1e3, false},
      {"asin", [](const Interval& x) { return asin(x); }, [](const Mp& x) { return asin(x); }, -1,
       1, false},
      {"acos", [](const Interval& x) { return acos(x); }, [](const Mp& x) { return acos(x); }, -1,
       1, false},
      {"sinh", [](const Interval& x) { return sinh(x); }, [](const Mp& x) { return sinh(x); }, -700,
       700, false},
      {"cosh", [](const Interval& x) { return cosh(x); }, [](const Mp& x) { return cosh(x); }, -700,
       700, false},
      {"tanh", [](const Interval& x) { return tanh(x); }, [](const Mp& x) { return tanh(x); }, -30,
       30, false},
  };
}

// Random intervals of the function's domain, narrow and wide, each sampled at its ends and
// inside: every true value must lie in the enclosure. For MPFR, point arguments must give the
// correctly rounded pair.
TEST(ElementaryContainment, UnaryFunctionsInBothBackends) {
  Rng rng(20261215);
  for (const ElementaryBackend backend : kBackends) {
    ScopedElementaryBackend guard(backend);
    Containment check(std::string("elementary ") + elementaryBackendName());
    for (const Unary& u : unaryFunctions()) {
      int rounded = 0, points = 0;
      for (int trial = 0; trial < 300; ++trial) {
        const auto draw = [&] {
          return u.log_uniform ? logUniform(rng, u.lo, u.hi) : uniform(rng, u.lo, u.hi);
        };
        double a = draw(), b = trial % 3 == 0 ? a : draw();
        if (trial % 3 == 1) b = a + (b - a) * 1e-6;  // narrow
        if (b < a) std::swap(a, b);
        const Interval x(a, b);
        const Interval r = u.f(x);
        for (const double t : samplePoints(rng, a, b, 8)) {
          const Mp truth = u.ref(Mp(t));
          check.check(r, truth, [&] {
            return u.name + " of " + toString(x) + " at " + describe(t) + " (" +
                   elementaryBackendName() + ")";
          });
        }
        if (a == b && backend == ElementaryBackend::mpfr) {
          ++points;
          rounded += correctlyRounded(r, u.ref(Mp(a))) ? 1 : 0;
        }
      }
      EXPECT_EQ(rounded, points) << u.name << ": MPFR bounds of a point are not correctly rounded";
    }
    EXPECT_EQ(check.misses(), 0);
  }
}

// MPFR computes sin and cos of one argument together (mpfr_sin_cos) and keeps the other for the
// next call: interleaved sin and cos of many arguments (some sharing the memo's slots, each asked
// several times and in both orders), points and intervals, are still correctly rounded and
// contain the truth.
TEST(ElementaryContainment, MpfrSinAndCosInAnyOrderOfArguments) {
  ScopedElementaryBackend guard(ElementaryBackend::mpfr);
  Rng rng(20261225);
  Containment check("sin/cos order");
  std::vector<double> args;
  for (int i = 0; i < 64; ++i) args.push_back(uniform(rng, -7.0, 7.0));
  args.push_back(0.0);
  args.push_back(-0.0);
  args.push_back(1e-5);
  int points = 0, rounded = 0;
  for (int pass = 0; pass < 3; ++pass) {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const double a = args[(i * 37 + static_cast<std::size_t>(pass) * 11) % args.size()];
      const double b = args[(i * 13 + 5) % args.size()];
      const bool sin_first = (i + static_cast<std::size_t>(pass)) % 2 == 0;
      for (int k = 0; k < 2; ++k) {
        const bool is_sin = (k == 0) == sin_first;
        const Interval p = is_sin ? sin(Interval(a)) : cos(Interval(a));
        const Mp truth = is_sin ? sin(Mp(a)) : cos(Mp(a));
        ++points;
        rounded += correctlyRounded(p, truth) ? 1 : 0;
        if (!correctlyRounded(p, truth)) {
          ADD_FAILURE() << (is_sin ? "sin " : "cos ") << describe(a) << ": " << toString(p)
                        << " vs [" << describe(truth.toDouble(MPFR_RNDD)) << ", "
                        << describe(truth.toDouble(MPFR_RNDU)) << "]";
        }
        const Interval x(std::min(a, b), std::max(a, b));
        const Interval r = is_sin ? sin(x) : cos(x);
        for (const double t : samplePoints(rng, x.lower(), x.upper(), 4)) {
          check.check(r, is_sin ? sin(Mp(t)) : cos(Mp(t)),
                      [&] { return std::string(is_sin ? "sin" : "cos") + " of " + toString(x); });
        }
      }
    }
  }
  EXPECT_EQ(rounded, points);
  EXPECT_EQ(check.misses(), 0);
}

// Intervals of a few ulps around huge arguments: the endpoint values are exact reductions, and an
// extremum inside is found (MPFR) or the result is the sound [-1, 1] (libm beyond 2^40).
TEST(ElementaryContainment, SinCosOfHugeArguments) {
  const double huge[] = {1e6, 0x1p40 + 1, 1e22, 0x1p60, 1e100, 0x1p1000, 1e300, DBL_MAX};
  for (const ElementaryBackend backend : kBackends) {
    ScopedElementaryBackend guard(backend);
    Containment check(std::string("elementary ") + elementaryBackendName());
    for (const double v : huge) {
      for (const double sign : {1.0, -1.0}) {
        const double c = sign * v;
        for (int w : {0, 1, 7}) {
          const double lo = std::fmax(rounding::stepDown(c, w), -DBL_MAX);
          const double hi = std::fmin(rounding::stepUp(c, w), DBL_MAX);
          const Interval x(lo, hi), s = sin(x), co = cos(x);
          for (double t = lo;; t = std::nextafter(t, kInf)) {
            check.check(s, sin(Mp(t)), [&] { return "sin at " + describe(t); });
            check.check(co, cos(Mp(t)), [&] { return "cos at " + describe(t); });
            if (t >= hi) break;
          }
          if (backend == ElementaryBackend::mpfr && w == 0) {
            EXPECT_TRUE(correctlyRounded(s, sin(Mp(c)))) << describe(c);
            EXPECT_TRUE(correctlyRounded(co, cos(Mp(c)))) << describe(c);
          }
        }
      }
    }
    EXPECT_EQ(check.misses(), 0);
  }
}

// The double nearest to (m + offset) pi for a huge m, as the centre of a few-ulp interval that
// holds that extremum (or zero) of sin: MPFR must locate it at any magnitude.
double nearestMultipleOfPi(double m, double offset) {
  Mp v = (Mp(m) + offset) * mpPi();
  return v.toDouble(MPFR_RNDN);
}

TEST(ElementaryContainment, MpfrLocatesExtremaOfHugeArguments) {
  ScopedElementaryBackend guard(ElementaryBackend::mpfr);
  // Up to 2^50: a few ulps stay narrower than the distance pi/2 between extrema.
  for (const double m : {0x1p20, 0x1p40, 0x1p45, 0x1p50}) {
    // (m + 1/2) pi with m even is a maximum of sin (value 1), a zero of cos.
    const double c = nearestMultipleOfPi(m, 0.5);
    const Interval x(rounding::stepDown(c, 2), rounding::stepUp(c, 2));
    // The exact extremum lies inside x: the double c is within half an ulp of it.
    ASSERT_TRUE(inside(x, (Mp(m) + 0.5) * mpPi())) << m;
    EXPECT_EQ(sin(x).upper(), 1.0) << m;
    EXPECT_GT(sin(x).lower(), -1.0) << m;
    EXPECT_EQ(cos(x).lower() > -1.0 && cos(x).upper() < 1.0, true) << m;  // no cos extremum
    // m pi with m even: a maximum of cos.
    const double d = nearestMultipleOfPi(m, 0.0);
    const Interval z(rounding::stepDown(d, 2), rounding::stepUp(d, 2));
    EXPECT_EQ(cos(z).upper(), 1.0) << m;
    EXPECT_GT(sin(z).upper(), -1.0);
    EXPECT_LT(sin(z).upper(), 1.0);
    // (m + 3/2) pi: a minimum of sin.
    const double e = nearestMultipleOfPi(m, 1.5);
    const Interval y(rounding::stepDown(e, 2), rounding::stepUp(e, 2));
    EXPECT_EQ(sin(y).lower(), -1.0) << m;
    EXPECT_LT(sin(y).upper(), 1.0) << m;
  }
}

TEST(ElementaryContainment, TanAwayFromPolesAndPolesRejected) {
  for (const ElementaryBackend backend : kBackends) {
    ScopedElementaryBackend guard(backend);
    Containment check(std::string("elementary ") + elementaryBackendName());
    Rng rng(7);
    for (int i = 0; i < 200; ++i) {
      const double a = uniform(rng, -1.5, 1.5), b = std::fmin(1.5, a + logUniform(rng, 1e-9, 1));
      const Interval x(a, b), r = tan(x);
      for (const double t : samplePoints(rng, a, b, 6)) {
        check.check(r, tan(Mp(t)), [&] { return "tan at " + describe(t); });
      }
    }
    EXPECT_THROW(tan(Interval(1.5, 1.6)), std::domain_error);
    EXPECT_EQ(check.misses(), 0);
  }
  ScopedElementaryBackend guard(ElementaryBackend::mpfr);
  // A pole of a huge argument is found; the interval next to it is accepted.
  const double p = nearestMultipleOfPi(0x1p50, 0.5);
  EXPECT_THROW(tan(Interval(rounding::stepDown(p, 2), rounding::stepUp(p, 2))), std::domain_error);
  const double q = nearestMultipleOfPi(0x1p50, 0.25);
  const Interval near_quarter = tan(Interval(q));
  EXPECT_TRUE(correctlyRounded(near_quarter, tan(Mp(q))));
}

TEST(ElementaryContainment, LogNearOneAndNearZeroExpTinyAndHuge) {
  const std::vector<Interval> log_args = {
      {1.0, 1.0},
      {1.0 - 0x1p-53, 1.0 + 0x1p-52},
      {rounding::stepDown(1.0, 3), rounding::stepUp(1.0, 3)},
      {4.9406564584124654e-324, 4.9406564584124654e-324},  // smallest subnormal
      {4.9406564584124654e-324, DBL_MIN},
      {DBL_MIN, 1e-300},
      {DBL_MAX, DBL_MAX},
  };
  const std::vector<Interval> exp_args = {
      {-745.13321910194122, -745.13321910194122},  // result: the smallest subnormal
      {-746.0, -745.0},                            // underflows
      {-1e300, -1e300},                            // 0 < exp < smallest subnormal
      {-0x1p-1074, 0x1p-1074},
      {1e-300, 1e-300},
      {709.78, 709.782712893384},  // up to the largest finite exp
      {709.79, 710.0},             // overflows
  };
  for (const ElementaryBackend backend : kBackends) {
    ScopedElementaryBackend guard(backend);
    Containment check(std::string("elementary ") + elementaryBackendName());
    Rng rng(11);
    for (const Interval& x : log_args) {
      const Interval r = log(x);
      for (const double t : samplePoints(rng, x.lower(), x.upper(), 6)) {
        check.check(r, log(Mp(t)), [&] { return "log at " + describe(t); });
      }
      if (backend == ElementaryBackend::mpfr && x.lower() == x.upper()) {
        EXPECT_TRUE(correctlyRounded(r, log(Mp(x.lower())))) << x;
      }
    }
    for (const Interval& x : exp_args) {
      const Interval r = exp(x);
      EXPECT_GE(r.lower(), 0.0);
      for (const double t : samplePoints(rng, x.lower(), x.upper(), 6)) {
        check.check(r, exp(Mp(t)), [&] { return "exp at " + describe(t); });
      }
    }
    // exp(-1e300) is positive: the upper bound must not be 0.
    EXPECT_GT(exp(Interval(-1e300)).upper(), 0.0);
    EXPECT_EQ(exp(Interval(710.0)).upper(), kInf);
    EXPECT_THROW(log(Interval(0.0, 1.0)), std::domain_error);
    EXPECT_EQ(check.misses(), 0);
  }
  ScopedElementaryBackend guard(ElementaryBackend::mpfr);
  EXPECT_EQ(log(Interval(1.0)), Interval(0.0));  // exact results stay exact
  EXPECT_EQ(exp(Interval(0.0)), Interval(1.0));
  EXPECT_EQ(sqrt(Interval(4.0)), Interval(2.0));
}

// atan2 on boxes in every quadrant, on each half-axis, across the branch cut and around the
// origin: sampled corners, edges and interior points, and exact values on the axes.
TEST(ElementaryContainment, Atan2InEveryQuadrantAndOnTheAxes) {
  struct Box {
    double ylo, yhi, xlo, xhi;
  };
  const std::vector<Box> boxes = {
      {0.5, 2, 0.5, 2},
      {0.5, 2, -2, -0.5},
      {-2, -0.5, -2, -0.5},
      {-2, -0.5, 0.5, 2},
      {0, 0, 1, 3},
      {0, 0, -3, -1},
      {1, 3, 0, 0},
      {-3, -1, 0, 0},
      {-1, 1, 0.5, 2},
      {-1, 1, -2, -0.5},
      {0, 1, -2, -0.5},
      {-1, 0, -2, -0.5},
      {0.5, 2, -1, 1},
      {-2, -0.5, -1, 1},
      {-1, 1, -1, 1},
      {0, 1, 0, 1},
      {0, 1, -1, 0},
      {-1, 0, 0, 1},
      {1e-300, 1e-300, -1, -1},
      {-1e-300, -1e-300, -1, -1},
      {1, 1, 1e300, 1e300},
      {1e300, 1e300, 1, 1},
      {0.3, 0.3, 0.7, 0.7},
  };
  const double pi_hi = pi().upper();
  for (const ElementaryBackend backend : kBackends) {
    ScopedElementaryBackend guard(backend);
    Containment check(std::string("elementary ") + elementaryBackendName());
    Rng rng(3);
    for (const Box& b : boxes) {
      const Interval y(b.ylo, b.yhi), x(b.xlo, b.xhi), r = atan2(y, x);
      EXPECT_GE(r.lower(), -pi_hi);
      EXPECT_LE(r.upper(), pi_hi);
      const auto ys = samplePoints(rng, b.ylo, b.yhi, 6), xs = samplePoints(rng, b.xlo, b.xhi, 6);
      for (const double yt : ys) {
        for (const double xt : xs) {
          if (yt == 0.0 && xt == 0.0) continue;  // atan2(0, 0) is no angle
          // +0 for a zero y: the angle of (x < 0, 0) is pi.
          const Mp truth = atan2(Mp(yt + 0.0), Mp(xt));
          check.check(r, truth, [&] {
            return "atan2(" + describe(yt) + ", " + describe(xt) + ") in box y " + toString(y) +
                   " x " + toString(x);
          });
        }
      }
    }
    EXPECT_EQ(check.misses(), 0);
    // The axes: pi on the negative x axis, pi/2 on the positive y axis, tightly.
    EXPECT_TRUE(inside(atan2(Interval(0.0), Interval(-2.0, -1.0)), mpPi()));
    EXPECT_LT(width(atan2(Interval(1.0, 2.0), Interval(0.0))), 1e-14);
    // Crossing the cut: both -pi and pi are reachable.
    const Interval cut = atan2(Interval(-1.0, 1.0), Interval(-2.0, -1.0));
    EXPECT_TRUE(inside(cut, mpPi()));
    EXPECT_TRUE(inside(cut, -(mpPi() - Mp(1e-9))));
  }
  ScopedElementaryBackend guard(ElementaryBackend::mpfr);
  EXPECT_TRUE(correctlyRounded(atan2(Interval(0.3), Interval(0.7)), atan2(Mp(0.3), Mp(0.7))));
  EXPECT_EQ(atan2(Interval(0.0), Interval(1.0, 2.0)), Interval(0.0));  // exact on the x axis
}

TEST(ElementaryContainment, RealPower) {
  for (const ElementaryBackend backend : kBackends) {
    ScopedElementaryBackend guard(backend);
    Containment check(std::string("elementary ") + elementaryBackendName());
    Rng rng(5);
    for (int i = 0; i < 200; ++i) {
      const double xa = logUniform(rng, 1e-3, 1e3), xb = xa * (1 + logUniform(rng, 1e-9, 2));
      const double ya = uniform(rng, -5, 5), yb = ya + logUniform(rng, 1e-9, 4);
      const Interval x(xa, xb), y(ya, yb), r = pow(x, y);
      for (const double xt : samplePoints(rng, xa, xb, 4)) {
        for (const double yt : samplePoints(rng, ya, yb, 4)) {
          check.check(r, pow(Mp(xt), Mp(yt)),
                      [&] { return "pow(" + describe(xt) + ", " + describe(yt) + ")"; });
        }
      }
    }
    // 0^y = 0 for y > 0; x^y needs x > 0 otherwise.
    EXPECT_TRUE(inside(pow(Interval(0.0, 2.0), Interval(0.5, 1.5)), Mp(0.0)));
    EXPECT_THROW(pow(Interval(0.0, 2.0), Interval(-1.0, 1.0)), std::domain_error);
    EXPECT_THROW(pow(Interval(-1.0, 2.0), Interval(2.0)), std::domain_error);
    EXPECT_EQ(check.misses(), 0);
  }
  ScopedElementaryBackend guard(ElementaryBackend::mpfr);
  EXPECT_EQ(pow(Interval(2.0), Interval(10.0)), Interval(1024.0));
  EXPECT_TRUE(correctlyRounded(pow(Interval(3.0), Interval(0.5)), sqrt(Mp(3.0))));
}

// pow with a double exponent: 2.5 is the real power (not the int 2 it would convert to), an
// integral double is the integer power (negative bases allowed), a NaN exponent is an error.
TEST(ElementaryContainment, RealPowerWithADoubleExponent) {
  for (const ElementaryBackend backend : kBackends) {
    ScopedElementaryBackend guard(backend);
    Containment check(std::string("elementary ") + elementaryBackendName());
    Rng rng(17);
    for (int i = 0; i < 100; ++i) {
      const double xa = logUniform(rng, 1e-2, 1e2), xb = xa * (1 + logUniform(rng, 1e-9, 1));
      const double y = uniform(rng, -4, 4);
      const Interval r = pow(Interval(xa, xb), y);
      for (const double xt : samplePoints(rng, xa, xb, 6)) {
        check.check(r, pow(Mp(xt), Mp(y)),
                    [&] { return "pow(" + describe(xt) + ", " + describe(y) + ")"; });
      }
    }
    EXPECT_EQ(check.misses(), 0);
    // 4^2.5 = 32, far from 4^2 = 16.
    EXPECT_TRUE(inside(pow(Interval(4.0), 2.5), Mp(32.0)));
    EXPECT_FALSE(inside(pow(Interval(4.0), 2.5), Mp(16.0)));
    EXPECT_TRUE(inside(pow(Interval(-3.0, -2.0), 2.0), Mp(9.0)));  // integral: negative base
    EXPECT_TRUE(inside(pow(Interval(-3.0, -2.0), -1.0), Mp(-0.5)));
    EXPECT_THROW(pow(Interval(-1.0, 2.0), 0.5), std::domain_error);
    EXPECT_THROW(pow(Interval(1.0, 2.0), std::nan("")), std::domain_error);
    EXPECT_THROW(pow(Interval(1.0, 2.0), HUGE_VAL), std::domain_error);
  }
}

// Taylor models under the MPFR backend: the intrinsics' coefficients and Lagrange terms use it,
// and the enclosures still contain the true function.
TEST(ElementaryContainment, TaylorModelsUnderMpfr) {
  ScopedElementaryBackend guard(ElementaryBackend::mpfr);
  Containment check("elementary mpfr");
  Rng rng(13);
  for (int i = 0; i < 40; ++i) {
    const Interval dom = randomDomain(rng, Width::narrow);
    const auto t = TaylorModel<8>::identity(dom);
    const auto f = sin(t) * exp(0.3 * t) + log(2.0 + cos(t)) + sqrt(5.0 + t * t);
    for (const double tt : samplePoints(rng, dom.lower(), dom.upper(), 10)) {
      const Mp mt(tt);
      const Mp truth =
          sin(mt) * exp(Mp(0.3) * mt) + log(Mp(2.0) + cos(mt)) + sqrt(Mp(5.0) + mt * mt);
      check.check(f.evaluate(tt), truth, [&] { return "model at " + describe(tt); });
    }
  }
  EXPECT_EQ(check.misses(), 0);
}

}  // namespace
}  // namespace sipline::test
