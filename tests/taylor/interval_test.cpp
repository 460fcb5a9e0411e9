// Tests of sipline::Interval (interval.hpp): containment of 200-bit MPFR values at random points
// of random intervals for every operation and elementary function, tightness of the bounds
// (ulps from the exact range), the extrema of sin/cos/cosh/abs/square, the accessors, and each
// error of the checking policy (std::domain_error naming the operation).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mpfr_reference.hpp"

namespace sipline::test {
namespace {

using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Bounds of elementary functions may sit kLibmUlps outside libm's result, which is itself within
// about one ulp of the exact value; allow that plus one.
constexpr double kFunctionUlps = rounding::kLibmUlps + 2;

// The message of the std::domain_error that f throws ("no exception" / "other exception" else).
std::string domainError(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::domain_error& e) {
    return e.what();
  } catch (...) {
    return "other exception";
  }
  return "no exception";
}

// A random interval within [lo, hi]: log-uniform magnitudes of either sign, sometimes a point,
// widths from one ulp to the whole range.
Interval randomIntervalIn(Rng& rng, double lo, double hi) {
  const double a = uniform(rng, lo, hi);
  if (rng() % 8 == 0) return Interval(a);
  const double w = (hi - lo) * logUniform(rng, 1e-15, 1.0);
  return {a, std::fmin(hi, a + w)};
}

// A random interval for arithmetic: magnitudes 1e-20..1e20, signs mixed, points included.
Interval randomInterval(Rng& rng) {
  const double a = randomSign(rng) * logUniform(rng, 1e-20, 1e20);
  switch (rng() % 6) {
    case 0:
      return Interval(a);
    case 1:
      return Interval(-std::fabs(a) * uniform(rng, 0.0, 1.0), std::fabs(a));  // contains 0
    default: {
      const double b = a + std::fabs(a) * logUniform(rng, 1e-16, 10.0) * uniform(rng, 0.0, 1.0);
      return {std::fmin(a, b), std::fmax(a, b)};
    }
  }
}

// Tightness: the lower bound is below the exact lower end by at most `ulps` doubles, likewise
// the upper bound above the exact upper end.
void expectTight(const Interval& r, const Mp& lo, const Mp& hi, double ulps,
                 const std::string& what) {
  EXPECT_LE(ulpsFrom(r.lower(), lo), ulps)
      << what << ": lower " << describe(r.lower()) << " vs exact " << toString(lo);
  EXPECT_LE(ulpsFrom(r.upper(), hi), ulps)
      << what << ": upper " << describe(r.upper()) << " vs exact " << toString(hi);
}

// ---------------------------------------------------------------- construction and accessors

TEST(Interval, ConstructionAndAccessors) {
  const Interval zero;
  EXPECT_EQ(zero.lower(), 0.0);
  EXPECT_EQ(zero.upper(), 0.0);
  const Interval p = 2.5;  // implicit from double
  EXPECT_EQ(lower(p), 2.5);
  EXPECT_EQ(upper(p), 2.5);
  const Interval x(-1.0, 3.0);
  EXPECT_EQ(lower(x), -1.0);
  EXPECT_EQ(upper(x), 3.0);
  EXPECT_EQ(mid(x), 1.0);
  EXPECT_GE(rad(x), 2.0);
  EXPECT_EQ(mag(x), 3.0);
  EXPECT_TRUE(contains(x, -1.0));
  EXPECT_TRUE(contains(x, 3.0));
  EXPECT_FALSE(contains(x, std::nextafter(3.0, 4.0)));
  EXPECT_TRUE(contains(x, Interval(0.0, 3.0)));
  EXPECT_FALSE(contains(x, Interval(0.0, 3.5)));
  EXPECT_TRUE(containsZero(x));
  EXPECT_FALSE(containsZero(Interval(1e-300, 1.0)));
  EXPECT_TRUE(x == Interval(-1.0, 3.0));
  EXPECT_TRUE(x != Interval(-1.0, 2.0));
  const Interval w = Interval::whole();
  EXPECT_EQ(w.lower(), -kInf);
  EXPECT_EQ(w.upper(), kInf);
  EXPECT_EQ(mid(w), 0.0);
  EXPECT_TRUE(contains(Interval(5.0, kInf), mid(Interval(5.0, kInf))));
  EXPECT_TRUE(contains(Interval(-kInf, -5.0), mid(Interval(-kInf, -5.0))));
  std::ostringstream s;
  s << Interval(0.5, 1.0);
  EXPECT_EQ(s.str(), "[0.5, 1]");
  EXPECT_EQ(toString(Interval(0.1)), "[0.10000000000000001, 0.10000000000000001]");
}

// width, mid and rad on random intervals: width >= exact width (and close), mid inside,
// [mid - rad, mid + rad] covers the interval (exact MPFR checks).
TEST(Interval, WidthMidRad) {
  Rng rng(11);
  for (int i = 0; i < 4000; ++i) {
    const Interval x = i % 2 == 0 ? randomInterval(rng) : randomIntervalIn(rng, -1e300, 1e300);
    const Mp exact = Mp(x.upper()) - Mp(x.lower());
    const std::string what = "x = " + toString(x);
    EXPECT_TRUE(Mp(width(x)) >= exact) << what;
    EXPECT_LE(ulpsFrom(width(x), exact), 2) << what;
    EXPECT_TRUE(contains(x, mid(x))) << what;
    EXPECT_TRUE(Mp(mid(x)) - Mp(rad(x)) <= Mp(x.lower())) << what;
    EXPECT_TRUE(Mp(mid(x)) + Mp(rad(x)) >= Mp(x.upper())) << what;
    // rad comes from differences with the midpoint: tight to a few ulps of the magnitude.
    const double ulp = std::nextafter(mag(x), kInf) - mag(x);
    EXPECT_TRUE(Mp(rad(x)) - exact / 2.0 <= Mp(2.0 * ulp)) << what << ": rad " << describe(rad(x));
  }
  EXPECT_EQ(width(Interval(1.0)), std::nextafter(0.0, 1.0));  // an upper bound of 0
}

TEST(Interval, HullAndIntersect) {
  Rng rng(12);
  for (int i = 0; i < 2000; ++i) {
    const Interval a = randomInterval(rng), b = randomInterval(rng);
    const Interval h = hull(a, b);
    EXPECT_TRUE(contains(h, a) && contains(h, b));
    EXPECT_EQ(h.lower(), std::fmin(a.lower(), b.lower()));
    EXPECT_EQ(h.upper(), std::fmax(a.upper(), b.upper()));
    if (a.upper() >= b.lower() && b.upper() >= a.lower()) {
      const Interval s = intersect(a, b);
      EXPECT_TRUE(contains(a, s) && contains(b, s));
      EXPECT_EQ(s.lower(), std::fmax(a.lower(), b.lower()));
      EXPECT_EQ(s.upper(), std::fmin(a.upper(), b.upper()));
    }
  }
  EXPECT_EQ(intersect(Interval(0.0, 1.0), Interval(1.0, 2.0)), Interval(1.0));
  EXPECT_EQ(hull(Interval(-kInf, 0.0), Interval(3.0)), Interval(-kInf, 3.0));
}

TEST(Interval, PiEnclosesPi) {
  const Mp p = mpPi();
  EXPECT_TRUE(inside(pi(), p));
  EXPECT_EQ(std::nextafter(pi().lower(), 4.0), pi().upper());  // one ulp wide
}

// ---------------------------------------------------------------- arithmetic

enum class Arith { add, sub, mul, div };

// Containment at random points (endpoints first) and tightness against the exact range, which
// the four endpoint combinations attain.
void checkArithmetic(Arith op, const char* name) {
  Rng rng(100 + static_cast<int>(op));
  Containment check("rigorous");
  int intervals = 0;
  while (check.checked() < 8000) {
    const Interval x = randomInterval(rng);
    Interval y = randomInterval(rng);
    if (op == Arith::div && containsZero(y)) continue;
    ++intervals;
    Interval r;
    std::function<Mp(const Mp&, const Mp&)> f;
    switch (op) {
      case Arith::add:
        r = x + y;
        f = [](const Mp& a, const Mp& b) { return a + b; };
        break;
      case Arith::sub:
        r = x - y;
        f = [](const Mp& a, const Mp& b) { return a - b; };
        break;
      case Arith::mul:
        r = x * y;
        f = [](const Mp& a, const Mp& b) { return a * b; };
        break;
      case Arith::div:
        r = x / y;
        f = [](const Mp& a, const Mp& b) { return a / b; };
        break;
    }
    Mp lo, hi;
    for (int k = 0; k < 4; ++k) {
      const Mp v = f(Mp(k < 2 ? x.lower() : x.upper()), Mp(k % 2 == 0 ? y.lower() : y.upper()));
      lo = k == 0 ? v : mpMin(lo, v);
      hi = k == 0 ? v : mpMax(hi, v);
    }
    const std::string what = std::string(name) + " of " + toString(x) + " and " + toString(y);
    expectTight(r, lo, hi, 2, what);
    for (int i = 0; i < 8; ++i) {
      const double a = pointOf(x, i, rng), b = pointOf(y, i / 2 + (i % 2) * 3, rng);
      check.check(r, f(Mp(a), Mp(b)),
                  [&] { return what + " at " + describe(a) + ", " + describe(b); });
    }
  }
  EXPECT_EQ(check.misses(), 0);
  EXPECT_GE(intervals, 1000);
}

TEST(Interval, AdditionContainsAndIsTight) { checkArithmetic(Arith::add, "addition"); }
TEST(Interval, SubtractionContainsAndIsTight) { checkArithmetic(Arith::sub, "subtraction"); }
TEST(Interval, MultiplicationContainsAndIsTight) { checkArithmetic(Arith::mul, "multiplication"); }
TEST(Interval, DivisionContainsAndIsTight) { checkArithmetic(Arith::div, "division"); }

// Every interval with bounds from a set of special values (signed zeros, subnormals, huge,
// infinite) times, plus and minus every other: the result is a valid enclosure of the products of
// the finite points, or a domain_error; and + - * agree bit for bit with Boost.Interval under
// sipline's rounding policy (interval.hpp's promise for the inline hot paths).
TEST(Interval, SpecialValueArithmeticEnclosesAndMatchesBoost) {
  const double big = std::numeric_limits<double>::max(), sub = 1e-310;
  const std::vector<double> values{-kInf, -big, -1e300, -2.0,  -sub, -0.0,
                                   0.0,   sub,  3.0,    1e300, big,  kInf};
  std::vector<Interval> xs;
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (std::size_t j = i; j < values.size(); ++j) {
      if (values[i] == -kInf && values[j] == -kInf) continue;
      if (values[i] == kInf && values[j] == kInf) continue;
      xs.emplace_back(values[i], values[j]);
    }
  }
  const auto boost_result = [](const Interval& x, const Interval& y, int op) {
    switch (op) {
      case 0:
        return Interval::fromBoost(x.boost() + y.boost(), "addition");
      case 1:
        return Interval::fromBoost(x.boost() - y.boost(), "subtraction");
      default:
        return Interval::fromBoost(x.boost() * y.boost(), "multiplication");
    }
  };
  const auto finite_points = [](const Interval& x) {
    std::vector<double> p;
    for (double v : {x.lower(), x.upper(), mid(x)}) {
      if (std::isfinite(v) && contains(x, v)) p.push_back(v);
    }
    return p;
  };
  int compared = 0;
  for (const Interval& x : xs) {
    for (const Interval& y : xs) {
      for (int op = 0; op < 3; ++op) {
        const std::string what = std::string(op == 0   ? "+"
                                             : op == 1 ? "-"
                                                       : "*") +
                                 " of " + toString(x) + " and " + toString(y);
        const std::string got_error = domainError([&] {
          op == 0 ? x + y : op == 1 ? x - y : x* y;
        });
        const std::string boost_error = domainError([&] { boost_result(x, y, op); });
        EXPECT_EQ(got_error == "no exception", boost_error == "no exception")
            << what << ": " << got_error << " / " << boost_error;
        if (got_error != "no exception") continue;
        const Interval r = op == 0 ? x + y : op == 1 ? x - y : x * y;
        if (boost_error == "no exception") {
          const Interval b = boost_result(x, y, op);
          EXPECT_TRUE(r == b) << what << ": " << r << " vs Boost " << b;
          ++compared;
        }
        for (double a : finite_points(x)) {
          for (double c : finite_points(y)) {
            const Mp v = op == 0 ? Mp(a) + Mp(c) : op == 1 ? Mp(a) - Mp(c) : Mp(a) * Mp(c);
            EXPECT_TRUE(inside(r, v))
                << what << " at " << describe(a) << ", " << describe(c) << ": " << r;
          }
        }
      }
    }
  }
  EXPECT_GT(compared, 10000);
}

// The inline + - * agree with Boost.Interval on random intervals too.
TEST(Interval, HotArithmeticMatchesBoostOnRandomIntervals) {
  Rng rng(13);
  for (int i = 0; i < 20000; ++i) {
    const Interval x = randomInterval(rng), y = randomInterval(rng);
    EXPECT_TRUE(x + y == Interval::fromBoost(x.boost() + y.boost(), "")) << x << " + " << y;
    EXPECT_TRUE(x - y == Interval::fromBoost(x.boost() - y.boost(), "")) << x << " - " << y;
    EXPECT_TRUE(x * y == Interval::fromBoost(x.boost() * y.boost(), "")) << x << " * " << y;
    EXPECT_TRUE(-x == Interval::fromBoost(-x.boost(), "")) << "-" << x;
  }
}

TEST(Interval, NegationAndCompoundAssignment) {
  const Interval x(-1.0, 2.0), y(0.5, 4.0);
  EXPECT_EQ(-x, Interval(-2.0, 1.0));
  Interval a = x;
  a += y;
  EXPECT_EQ(a, x + y);
  a = x;
  a -= y;
  EXPECT_EQ(a, x - y);
  a = x;
  a *= y;
  EXPECT_EQ(a, x * y);
  a = x;
  a /= y;
  EXPECT_EQ(a, x / y);
}

// The bounds round outward even where round-to-nearest is exact or ties: 0.1 + 0.2.
TEST(Interval, RoundsOutward) {
  const Interval s = Interval(0.1) + Interval(0.2);
  EXPECT_TRUE(inside(s, Mp(0.1) + Mp(0.2)));
  EXPECT_LT(s.lower(), 0.1 + 0.2);
  EXPECT_LT(s.lower(), s.upper());
  const Interval third = Interval(1.0) / Interval(3.0);
  EXPECT_TRUE(inside(third, Mp(1.0) / Mp(3.0)));
  EXPECT_LT(third.lower(), third.upper());
  EXPECT_GE(rounding::stepUp(third.lower(), 2), third.upper());  // at most 2 ulps wide
  // Overflow: the upper bound becomes +inf, the lower bound stays a valid finite bound.
  const Interval big = Interval(1e308) * Interval(10.0);
  EXPECT_EQ(big.upper(), kInf);
  EXPECT_TRUE(inside(big, Mp(1e308) * Mp(10.0)));
  // Underflow: the product of tiny numbers is enclosed, not flushed to a point 0.
  const Interval tiny = Interval(1e-200) * Interval(1e-200);
  EXPECT_TRUE(inside(tiny, Mp(1e-200) * Mp(1e-200)));
  EXPECT_GT(tiny.upper(), 0.0);
}

// Infinite bounds work where the result is defined.
TEST(Interval, InfiniteBounds) {
  EXPECT_EQ(Interval::whole() + Interval(1.0), Interval::whole());
  EXPECT_EQ(exp(Interval(-kInf, 0.0)).lower(), 0.0);
  EXPECT_TRUE(contains(exp(Interval(-kInf, 0.0)), 1.0));
  EXPECT_EQ(sin(Interval(0.0, kInf)), Interval(-1.0, 1.0));
  EXPECT_TRUE(contains(atan(Interval::whole()), Interval(-1.5707963267948966, 1.5707963267948966)));
  const Interval r = Interval(2.0, kInf) * Interval(3.0, 4.0);
  EXPECT_EQ(r.upper(), kInf);
  EXPECT_LE(r.lower(), 6.0);
}

// ---------------------------------------------------------------- elementary functions

struct Function {
  const char* name;
  std::function<Interval(const Interval&)> f;
  std::function<Mp(const Mp&)> exact;
  double lo, hi;  // random intervals are drawn inside [lo, hi]
  int monotone;   // +1 increasing, -1 decreasing, 0 not monotone (range checked separately)
};

std::vector<Function> functions() {
  return {
      {"exp", [](const Interval& x) { return exp(x); }, [](const Mp& x) { return exp(x); }, -700.0,
       700.0, 1},
      {"log", [](const Interval& x) { return log(x); }, [](const Mp& x) { return log(x); }, 1e-300,
       1e300, 1},
      {"sqrt", [](const Interval& x) { return sqrt(x); }, [](const Mp& x) { return sqrt(x); }, 0.0,
       1e300, 1},
      {"atan", [](const Interval& x) { return atan(x); }, [](const Mp& x) { return atan(x); },
       -1e20, 1e20, 1},
      {"asin", [](const Interval& x) { return asin(x); }, [](const Mp& x) { return asin(x); }, -1.0,
       1.0, 1},
      {"acos", [](const Interval& x) { return acos(x); }, [](const Mp& x) { return acos(x); }, -1.0,
       1.0, -1},
      {"sinh", [](const Interval& x) { return sinh(x); }, [](const Mp& x) { return sinh(x); },
       -700.0, 700.0, 1},
      {"tanh", [](const Interval& x) { return tanh(x); }, [](const Mp& x) { return tanh(x); },
       -30.0, 30.0, 1},
      {"inv+", [](const Interval& x) { return inv(x); }, [](const Mp& x) { return inv(x); }, 1e-300,
       1e300, -1},
      {"inv-", [](const Interval& x) { return inv(x); }, [](const Mp& x) { return inv(x); }, -1e300,
       -1e-300, -1},
      {"cosh", [](const Interval& x) { return cosh(x); }, [](const Mp& x) { return cosh(x); },
       -700.0, 700.0, 0},
      {"sin", [](const Interval& x) { return sin(x); }, [](const Mp& x) { return sin(x); }, -1e6,
       1e6, 0},
      {"cos", [](const Interval& x) { return cos(x); }, [](const Mp& x) { return cos(x); }, -1e6,
       1e6, 0},
      {"abs", [](const Interval& x) { return abs(x); }, [](const Mp& x) { return abs(x); }, -1e10,
       1e10, 0},
      {"square", [](const Interval& x) { return square(x); }, [](const Mp& x) { return square(x); },
       -1e10, 1e10, 0},
  };
}

// Intervals for a function on [lo, hi]: log-scaled where the range spans many magnitudes.
Interval intervalFor(Rng& rng, const Function& fn) {
  if (fn.lo > 0.0 && fn.hi / fn.lo > 1e6) {
    const double a = logUniform(rng, fn.lo, fn.hi);
    if (rng() % 8 == 0) return Interval(a);
    return {a, std::fmin(fn.hi, a * (1.0 + logUniform(rng, 1e-15, 10.0)))};
  }
  if (fn.hi < 0.0 && fn.lo / fn.hi > 1e6)
    return -intervalFor(rng, {fn.name, fn.f, fn.exact, -fn.hi, -fn.lo, 0});
  if (fn.lo == 0.0 && fn.hi > 1e6) {  // sqrt: small and large magnitudes, and 0 itself
    if (rng() % 16 == 0) return {0.0, logUniform(rng, 1e-300, 1e300)};
    return intervalFor(rng, {fn.name, fn.f, fn.exact, 1e-300, fn.hi, 0});
  }
  // Symmetric ranges: mostly moderate arguments, some large.
  const double scale = std::fmin(fn.hi, rng() % 4 == 0 ? fn.hi : 10.0);
  return randomIntervalIn(rng, std::fmax(fn.lo, -scale), std::fmin(fn.hi, scale));
}

// The exact range of a non-monotone function on [a, b] in MPFR: endpoint values and the interior
// extrema (sin: (k + 1/2) pi, cos: k pi, cosh/abs/square: 0).
void exactRange(const Function& fn, const Interval& x, Mp* lo, Mp* hi) {
  const Mp fa = fn.exact(Mp(x.lower())), fb = fn.exact(Mp(x.upper()));
  *lo = mpMin(fa, fb);
  *hi = mpMax(fa, fb);
  const std::string name = fn.name;
  if (name == "sin" || name == "cos") {
    const Mp p = mpPi();
    const Mp shift = name == "sin" ? p / 2.0 : Mp(0.0);
    // Extrema m pi + shift in [a, b]: m from ceil((a - shift)/pi) to floor((b - shift)/pi).
    Mp m0 = (Mp(x.lower()) - shift) / p, m1 = (Mp(x.upper()) - shift) / p;
    mpfr_ceil(m0.get(), m0.get());
    mpfr_floor(m1.get(), m1.get());
    for (Mp m = m0; m <= m1 && m <= m0 + 2.0; m += 1.0) {
      const bool even =
          mpfr_integer_p(m.get()) != 0 && std::fmod(std::fabs(m.toDouble()), 2.0) == 0.0;
      if (even)
        *hi = Mp(1.0);
      else
        *lo = Mp(-1.0);
    }
  } else if (containsZero(x)) {
    *lo = fn.exact(Mp(0.0));
  }
}

TEST(Interval, ElementaryFunctionsContainAndAreTight) {
  for (const Function& fn : functions()) {
    Rng rng(std::hash<std::string>{}(fn.name));
    Containment check("rigorous");
    for (int i = 0; i < 600; ++i) {
      const Interval x = intervalFor(rng, fn);
      const Interval r = fn.f(x);
      const std::string what = std::string(fn.name) + toString(x) + " = " + toString(r);
      for (int k = 0; k < 4; ++k) {
        const double a = pointOf(x, k, rng);
        check.check(r, fn.exact(Mp(a)), [&] { return what + " at " + describe(a); });
      }
      Mp lo, hi;
      if (fn.monotone == 0) {
        exactRange(fn, x, &lo, &hi);
      } else {
        lo = fn.exact(Mp(fn.monotone > 0 ? x.lower() : x.upper()));
        hi = fn.exact(Mp(fn.monotone > 0 ? x.upper() : x.lower()));
      }
      EXPECT_TRUE(inside(r, lo) && inside(r, hi))
          << what << ": exact range [" << toString(lo) << ", " << toString(hi) << "]";
      // Exact arithmetic (abs, square, inv) rounds once: 2 ulps; libm-based: kLibmUlps + 2.
      const std::string name = fn.name;
      const double ulps =
          name == "abs" || name == "square" || name == "sqrt" || name.rfind("inv", 0) == 0
              ? 2
              : kFunctionUlps;
      expectTight(r, lo, hi, ulps, what);
    }
    EXPECT_EQ(check.misses(), 0) << fn.name;
    EXPECT_GE(check.checked(), 2000) << fn.name;
  }
}

// tan on random intervals between two poles: containment and tightness.
TEST(Interval, TanContainsAndIsTight) {
  Rng rng(21);
  Containment check("rigorous");
  const Mp p = mpPi();
  for (int i = 0; i < 800; ++i) {
    const double k = std::round(rng() % 4 == 0 ? uniform(rng, -1e5, 1e5) : uniform(rng, -3.0, 3.0));
    const double centre = (Mp(k) * p).toDouble();
    const double half = 1.5 * logUniform(rng, 1e-12, 1.0);
    const double a = centre + uniform(rng, -half, half), b = centre + uniform(rng, -half, half);
    const Interval x(std::fmin(a, b), std::fmax(a, b));
    const Interval r = tan(x);
    const std::string what = "tan" + toString(x);
    for (int j = 0; j < 4; ++j) {
      const double t = pointOf(x, j, rng);
      check.check(r, tan(Mp(t)), [&] { return what + " at " + describe(t); });
    }
    expectTight(r, tan(Mp(x.lower())), tan(Mp(x.upper())), kFunctionUlps, what);
  }
  EXPECT_EQ(check.misses(), 0);
}

TEST(Interval, IntegerPowerContainsAndIsTight) {
  Rng rng(22);
  Containment check("rigorous");
  for (int n = -4; n <= 9; ++n) {
    for (int i = 0; i < 150; ++i) {
      Interval x = randomIntervalIn(rng, -20.0, 20.0);
      if (n < 0 && containsZero(x)) x = Interval(x.upper() + 0.5, x.upper() + 1.0);
      const Interval r = pow(x, n);
      const std::string what =
          "pow(" + toString(x) + ", " + std::to_string(n) + ") = " + toString(r);
      for (int j = 0; j < 4; ++j) {
        const double t = pointOf(x, j, rng);
        check.check(r, pow(Mp(t), n), [&] { return what + " at " + describe(t); });
      }
      Mp lo = mpMin(pow(Mp(x.lower()), n), pow(Mp(x.upper()), n));
      Mp hi = mpMax(pow(Mp(x.lower()), n), pow(Mp(x.upper()), n));
      if (n > 0 && n % 2 == 0 && containsZero(x)) lo = Mp(0.0);
      // Repeated outward-rounded products: a few ulps per factor.
      expectTight(r, lo, hi, n == 0 ? 0 : 2 * std::abs(n) + 2, what);
    }
  }
  EXPECT_EQ(pow(Interval(-2.0, 3.0), 0), Interval(1.0));
  EXPECT_EQ(pow(Interval(-2.0, 3.0), 2).lower(), 0.0);
  EXPECT_TRUE(contains(pow(Interval(-2.0, 3.0), 3), Interval(-8.0, 27.0)));
  EXPECT_TRUE(contains(pow(Interval(-3.0, -2.0), 3), Interval(-27.0, -8.0)));
  EXPECT_TRUE(contains(pow(Interval(-3.0, -2.0), -2), Interval(1.0 / 9.0 + 1e-16, 0.25)));
  EXPECT_EQ(check.misses(), 0);
  EXPECT_GE(check.checked(), 5000);
}

// Tightness spot checks named in the issue.
TEST(Interval, TightBoundsOfPointsAndNarrowIntervals) {
  for (double v : {-700.0, -1.0, -1e-10, 0.0, 1e-300, 0.5, 1.0, 3.7, 100.0, 700.0}) {
    const Interval e = exp(Interval(v));
    EXPECT_TRUE(inside(e, exp(Mp(v)))) << v;
    // A few ulps wide (libm's result widened by kLibmUlps on each side).
    EXPECT_LE(ulpsFrom(e.upper(), Mp(e.lower())), 2 * rounding::kLibmUlps + 1) << v;
  }
  const Interval s = sin(Interval(0.1, 0.2));
  const Mp s1 = sin(Mp(0.1)), s2 = sin(Mp(0.2));
  EXPECT_TRUE(inside(s, s1) && inside(s, s2));
  EXPECT_LT((s1 - Mp(s.lower())).toDouble(), 1e-15);
  EXPECT_LT((Mp(s.upper()) - s2).toDouble(), 1e-15);
  const Interval c = cos(Interval(0.1, 0.2));
  EXPECT_LT((cos(Mp(0.2)) - Mp(c.lower())).toDouble(), 1e-15);
  EXPECT_LT((Mp(c.upper()) - cos(Mp(0.1))).toDouble(), 1e-15);
  EXPECT_EQ(sqrt(Interval(4.0)).lower(), std::nextafter(2.0, 0.0));
  EXPECT_EQ(sqrt(Interval(0.0, 4.0)).lower(), 0.0);
  EXPECT_EQ(cosh(Interval(-1.0, 2.0)).lower(), 1.0);
  EXPECT_EQ(abs(Interval(-3.0, 2.0)), Interval(0.0, 3.0));
  EXPECT_EQ(square(Interval(-3.0, 2.0)).lower(), 0.0);
  EXPECT_GE(square(Interval(-3.0, 2.0)).upper(), 9.0);
  EXPECT_LE(square(Interval(-3.0, 2.0)).upper(), std::nextafter(9.0, 10.0));
}

// At the limits of the double range: overflow to +inf, underflow to 0 and subnormals, infinite
// arguments, the ends of asin/acos, arguments next to a tan pole, log and exp next to 0 and 1.
TEST(Interval, ElementaryFunctionsAtRangeLimits) {
  const double big = std::numeric_limits<double>::max(),
               tiny = std::numeric_limits<double>::denorm_min();
  struct Case {
    const char* name;
    Interval x;
    std::function<Interval(const Interval&)> f;
    std::function<Mp(const Mp&)> exact;
  };
  const auto ex = [](const Interval& x) { return exp(x); };
  const auto mex = [](const Mp& x) { return exp(x); };
  const auto lg = [](const Interval& x) { return log(x); };
  const auto mlg = [](const Mp& x) { return log(x); };
  const std::vector<Case> cases{
      {"exp", Interval(709.0, 710.0), ex, mex},
      {"exp", Interval(-745.0, -740.0), ex, mex},
      {"exp", Interval(-1e-300, 1e-300), ex, mex},
      {"exp", Interval(-1e-17, 1e-17), ex, mex},
      {"sinh", Interval(710.0, 711.0), [](const Interval& x) { return sinh(x); },
       [](const Mp& x) { return sinh(x); }},
      {"sinh", Interval(-1e-300, 1e-300), [](const Interval& x) { return sinh(x); },
       [](const Mp& x) { return sinh(x); }},
      {"cosh", Interval(-711.0, 710.0), [](const Interval& x) { return cosh(x); },
       [](const Mp& x) { return cosh(x); }},
      {"tanh", Interval(-1e300, 20.0), [](const Interval& x) { return tanh(x); },
       [](const Mp& x) { return tanh(x); }},
      {"log", Interval(tiny, 1e-300), lg, mlg},
      {"log", Interval(1e300, big), lg, mlg},
      {"log", Interval(std::nextafter(1.0, 0.0), std::nextafter(1.0, 2.0)), lg, mlg},
      {"sqrt", Interval(tiny, 1e-310), [](const Interval& x) { return sqrt(x); },
       [](const Mp& x) { return sqrt(x); }},
      {"sqrt", Interval(1e300, big), [](const Interval& x) { return sqrt(x); },
       [](const Mp& x) { return sqrt(x); }},
      {"atan", Interval(-big, big), [](const Interval& x) { return atan(x); },
       [](const Mp& x) { return atan(x); }},
      {"asin", Interval(-1.0, -0.999999), [](const Interval& x) { return asin(x); },
       [](const Mp& x) { return asin(x); }},
      {"acos", Interval(0.999999, 1.0), [](const Interval& x) { return acos(x); },
       [](const Mp& x) { return acos(x); }},
      {"acos", Interval(-1.0, -0.999999), [](const Interval& x) { return acos(x); },
       [](const Mp& x) { return acos(x); }},
      {"tan", Interval(1.5707963267, 1.57079632679489), [](const Interval& x) { return tan(x); },
       [](const Mp& x) { return tan(x); }},
      {"inv", Interval(tiny, 1e-310), [](const Interval& x) { return inv(x); },
       [](const Mp& x) { return inv(x); }},
      {"square", Interval(-1e200, 1e160), [](const Interval& x) { return square(x); },
       [](const Mp& x) { return square(x); }},
      {"pow", Interval(-1e-200, 1e-180), [](const Interval& x) { return pow(x, 3); },
       [](const Mp& x) { return pow(x, 3); }},
  };
  Rng rng(24);
  for (const Case& c : cases) {
    const Interval r = c.f(c.x);
    for (int i = 0; i < 64; ++i) {
      const double t = i < 8 ? (i % 2 == 0 ? rounding::stepUp(c.x.lower(), i / 2)
                                           : rounding::stepDown(c.x.upper(), i / 2))
                             : pointOf(c.x, i, rng);
      if (!contains(c.x, t)) continue;
      EXPECT_TRUE(inside(r, c.exact(Mp(t)))) << c.name << c.x << " = " << r << " at " << describe(t)
                                             << ": " << toString(c.exact(Mp(t)));
    }
  }
  EXPECT_EQ(exp(Interval(709.0, 710.0)).upper(), kInf);
  EXPECT_EQ(exp(Interval(-745.0, -740.0)).lower(), 0.0);
  EXPECT_LE(atan(Interval(-big, big)).upper(), std::nextafter(1.5707963267948968, 2.0));  // clamped
}

// ---------------------------------------------------------------- sin and cos extrema

// An interval a few ulps around the double nearest (k + offset) pi, so it surely contains it.
Interval aroundMultipleOfPi(double k, double offset) {
  const double d = ((Mp(k) + offset) * mpPi()).toDouble();
  return {rounding::stepDown(d, 3), rounding::stepUp(d, 3)};
}

TEST(Interval, SinCosAtStraddledExtrema) {
  for (double k : {0.0, 1.0, -1.0, 2.0, -3.0, 10.0, 1001.0, -123457.0, 1e6, 3e11 + 1.0}) {
    const bool even = std::fmod(std::fabs(k), 2.0) == 0.0;
    // cos has its extrema at k pi, sin at (k + 1/2) pi; the value there is (-1)^k.
    const Interval xc = aroundMultipleOfPi(k, 0.0), xs = aroundMultipleOfPi(k, 0.5);
    const Interval c = cos(xc), s = sin(xs);
    EXPECT_EQ(even ? c.upper() : c.lower(), even ? 1.0 : -1.0) << "cos" << xc;
    EXPECT_EQ(even ? s.upper() : s.lower(), even ? 1.0 : -1.0) << "sin" << xs;
    // The other bound is within 1e-15 of the exact one (an endpoint value).
    const auto other = [even](const Interval& r, const Mp& fa, const Mp& fb) {
      return std::fabs(even ? (mpMin(fa, fb) - Mp(r.lower())).toDouble()
                            : (Mp(r.upper()) - mpMax(fa, fb)).toDouble());
    };
    EXPECT_LT(other(c, cos(Mp(xc.lower())), cos(Mp(xc.upper()))), 1e-15) << "cos" << xc;
    EXPECT_LT(other(s, sin(Mp(xs.lower())), sin(Mp(xs.upper()))), 1e-15) << "sin" << xs;
    // Straddling the zero crossings: sin across k pi, cos across (k + 1/2) pi.
    const Interval zs = sin(xc), zc = cos(xs);
    EXPECT_TRUE(containsZero(zs) && containsZero(zc)) << k;
    EXPECT_LT(mag(zs), 1e-14 * std::fmax(1.0, std::fabs(k) * 4)) << k;
    for (int j = 0; j < 7; ++j) {
      const double tc = rounding::stepUp(xc.lower(), j), ts = rounding::stepUp(xs.lower(), j);
      EXPECT_TRUE(inside(c, cos(Mp(tc))) && inside(zs, sin(Mp(tc)))) << tc;
      EXPECT_TRUE(inside(s, sin(Mp(ts))) && inside(zc, cos(Mp(ts)))) << ts;
    }
  }
}

// Beside an extremum (not containing it) the bound stays below 1: the extremum search is tight.
TEST(Interval, SinCosBesideExtremaStayBelowOne) {
  for (double k : {0.0, 1.0, -2.0, 7.0, 1000.0, -54321.0, 1e6}) {
    for (double side : {-1.0, 1.0}) {
      const bool even = std::fmod(std::fabs(k), 2.0) == 0.0;
      const double centre = (Mp(k) * mpPi()).toDouble();
      const double a = centre + side * 1e-6, b = centre + side * 1e-3;
      const Interval x(std::fmin(a, b), std::fmax(a, b));
      const Interval c = cos(x);
      const Mp ca = cos(Mp(x.lower())), cb = cos(Mp(x.upper()));
      const Mp lo = mpMin(ca, cb), hi = mpMax(ca, cb);
      EXPECT_TRUE(inside(c, lo) && inside(c, hi)) << "cos" << x;
      if (even) {
        EXPECT_LT(c.upper(), 1.0) << "cos" << x;
        EXPECT_LT((Mp(c.upper()) - hi).toDouble(), 1e-15) << "cos" << x;
      } else {
        EXPECT_GT(c.lower(), -1.0) << "cos" << x;
        EXPECT_LT((lo - Mp(c.lower())).toDouble(), 1e-15) << "cos" << x;
      }
    }
  }
}

TEST(Interval, SinCosOfHugeAndWideArguments) {
  // A huge point: libm reduces the argument exactly; the enclosure is a few ulps wide.
  for (double v : {1e15, -1e15, 1e22, 0x1p60, 1e300}) {
    const Interval s = sin(Interval(v)), c = cos(Interval(v));
    EXPECT_TRUE(inside(s, sin(Mp(v)))) << v;
    EXPECT_TRUE(inside(c, cos(Mp(v)))) << v;
    EXPECT_LT(width(s), 1e-15) << v;
    EXPECT_LT(width(c), 1e-15) << v;
  }
  // Wide: more than a period.
  EXPECT_EQ(sin(Interval(-1e6, 1e6 + 3)), Interval(-1.0, 1.0));
  EXPECT_EQ(cos(Interval(-1e6, 1e6 + 3)), Interval(-1.0, 1.0));
  EXPECT_EQ(sin(Interval(0.0, 7.0)), Interval(-1.0, 1.0));
  // Huge and a few ulps wide: every double inside is enclosed.
  const Interval h(1e15, 1e15 + 1.0);
  const Interval sh = sin(h), ch = cos(h);
  for (double t = h.lower(); t <= h.upper(); t = std::nextafter(t, kInf)) {
    EXPECT_TRUE(inside(sh, sin(Mp(t)))) << describe(t);
    EXPECT_TRUE(inside(ch, cos(Mp(t)))) << describe(t);
  }
  EXPECT_TRUE(contains(Interval(-1.0, 1.0), sh));
}

// sin and cos on random intervals straddling k pi and k pi + pi/2 at many magnitudes.
TEST(Interval, SinCosRandomStraddles) {
  Rng rng(23);
  Containment check("rigorous");
  const Mp p = mpPi();
  for (int i = 0; i < 1500; ++i) {
    const double k = std::round(randomSign(rng) * logUniform(rng, 1.0, 1e9));
    const double offset = (i % 2) * 0.5;
    const double centre = ((Mp(k) + offset) * p).toDouble();
    const double reach = logUniform(rng, 1e-9, 1.0) * std::fmax(1.0, std::fabs(centre) * 1e-12);
    const Interval x(centre - reach * uniform(rng, 0.0, 1.0),
                     centre + reach * uniform(rng, 0.0, 1.0));
    const Interval s = sin(x), c = cos(x);
    for (int j = 0; j < 4; ++j) {
      const double t = pointOf(x, j, rng);
      check.check(s, sin(Mp(t)), [&] { return "sin" + toString(x) + " at " + describe(t); });
      check.check(c, cos(Mp(t)), [&] { return "cos" + toString(x) + " at " + describe(t); });
    }
  }
  EXPECT_EQ(check.misses(), 0);
}

// ---------------------------------------------------------------- errors (checking policy)

TEST(IntervalErrors, EmptyInterval) {
  EXPECT_THAT(domainError([] { Interval(2.0, 1.0); }), HasSubstr("empty interval"));
}

TEST(IntervalErrors, NaNValue) {
  EXPECT_THAT(domainError([] { Interval v(kNaN); }), HasSubstr("NaN"));
  EXPECT_THAT(domainError([] { Interval(kNaN, 1.0); }), HasSubstr("NaN bound"));
  EXPECT_THAT(domainError([] { Interval(0.0, kNaN); }), HasSubstr("NaN bound"));
}

TEST(IntervalErrors, NaNFromInfinities) {
  EXPECT_THAT(domainError([] { Interval(kInf) - Interval(kInf); }), HasSubstr("subtraction"));
  EXPECT_THAT(domainError([] { Interval(-kInf) + Interval(kInf); }), HasSubstr("addition"));
  // 0 * inf: either a valid enclosure of 0 or an error, never a NaN bound.
  try {
    const Interval r = Interval(0.0) * Interval(1.0, kInf);
    EXPECT_TRUE(containsZero(r)) << r;
  } catch (const std::domain_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("multiplication"));
  }
}

TEST(IntervalErrors, DivisionByIntervalContainingZero) {
  EXPECT_THAT(domainError([] { Interval(1.0) / Interval(-1.0, 1.0); }), HasSubstr("division by"));
  EXPECT_THAT(domainError([] { Interval(1.0) / Interval(0.0, 1.0); }), HasSubstr("contains 0"));
  EXPECT_THAT(domainError([] { Interval(1.0) / Interval(-2.0, 0.0); }), HasSubstr("division"));
  EXPECT_THAT(domainError([] { Interval(1.0) / Interval(0.0); }), HasSubstr("division"));
  EXPECT_THAT(domainError([] {
                Interval x(1.0);
                x /= Interval(-1.0, 1.0);
              }),
              HasSubstr("division"));
}

TEST(IntervalErrors, InvOfIntervalContainingZero) {
  EXPECT_THAT(domainError([] { inv(Interval(0.0, 1.0)); }), HasSubstr("contains 0"));
  EXPECT_THAT(domainError([] { pow(Interval(-1.0, 1.0), -2); }), HasSubstr("pow"));
}

TEST(IntervalErrors, LogOfNonPositive) {
  EXPECT_THAT(domainError([] { log(Interval(0.0, 1.0)); }), HasSubstr("log of"));
  EXPECT_THAT(domainError([] { log(Interval(-2.0, -1.0)); }), HasSubstr("not positive"));
  EXPECT_THAT(domainError([] { log(Interval(0.0)); }), HasSubstr("log"));
}

TEST(IntervalErrors, SqrtOfNegative) {
  EXPECT_THAT(domainError([] { sqrt(Interval(-1.0, 1.0)); }), HasSubstr("sqrt of"));
  EXPECT_THAT(domainError([] { sqrt(Interval(-1e-300)); }), HasSubstr("negative"));
  EXPECT_EQ(domainError([] { sqrt(Interval(0.0, 1.0)); }), "no exception");
}

TEST(IntervalErrors, TanAcrossPole) {
  const double half_pi = 1.5707963267948966;
  EXPECT_THAT(domainError([&] { tan(Interval(1.5, 1.6)); }), HasSubstr("tan of"));
  EXPECT_THAT(domainError([&] { tan(Interval(half_pi)); }), HasSubstr("pole"));
  EXPECT_THAT(domainError([&] { tan(Interval(-half_pi - 1e-9, -half_pi + 1e-9)); }),
              HasSubstr("pole"));
  EXPECT_THAT(domainError([&] { tan(Interval(0.0, 4.0)); }), HasSubstr("pole"));
  EXPECT_THAT(domainError([&] { tan(Interval(1e300)); }), HasSubstr("tan"));
  EXPECT_EQ(domainError([&] { tan(Interval(-1.5, 1.5)); }), "no exception");
}

TEST(IntervalErrors, AsinAcosOutsideUnit) {
  EXPECT_THAT(domainError([] { asin(Interval(0.5, 1.5)); }), HasSubstr("asin of"));
  EXPECT_THAT(domainError([] { asin(Interval(std::nextafter(-1.0, -2.0))); }),
              HasSubstr("[-1, 1]"));
  EXPECT_THAT(domainError([] { acos(Interval(-2.0, 0.0)); }), HasSubstr("acos of"));
  EXPECT_EQ(domainError([] { asin(Interval(-1.0, 1.0)); }), "no exception");
  EXPECT_TRUE(inside(acos(Interval(-1.0, 1.0)), mpPi()));
}

TEST(IntervalErrors, IntersectDisjoint) {
  EXPECT_THAT(domainError([] { intersect(Interval(0.0, 1.0), Interval(2.0, 3.0)); }),
              HasSubstr("intersect"));
}

}  // namespace
}  // namespace sipline::test
