// Tests of sipline::TaylorModel (taylor_model.hpp) at a few orders: construction and domains,
// the benchmark functions of the issue (Makino's 1 - x^4 + x^5, 0.1x^3 - 0.5x^2 + 1), inputs near
// singularities and huge arguments, derivative() and integral(), algebraic identities within the
// remainder, the three remainder modes, and every error of the contract. Containment of every
// operation at every order 1..12 is in containment_test.cpp.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mpfr_reference.hpp"

namespace sipline::test {
namespace {

using ::testing::HasSubstr;
using Rigorous5 = TaylorModel<5>;
using Rigorous10 = TaylorModel<10>;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

// Builds f (a generic callable, the same formula for Taylor models and MPFR reals) once as a
// TaylorModel<N, M> from identity(dom) and checks at n points of dom (endpoints included) that
// the MPFR value lies in evaluate() and in bound(). Returns the model.
template <int N, RemainderMode M = RemainderMode::rigorous, class F>
TaylorModel<N, M> expectEncloses(const Interval& dom, F f, int n, const std::string& name,
                                 Rng& rng) {
  using TM = TaylorModel<N, M>;
  const TM model = f(TM::identity(dom));
  Containment check(modeName(M));
  Containment residual_check(std::string(modeName(M)) + " (exact residual)");
  const Interval b = bound(model);
  for (double t : samplePoints(rng, dom.lower(), dom.upper(), n)) {
    const Mp truth = f(Mp(t));
    const auto what = [&] {
      std::ostringstream s;
      s << name << ", order " << N << " on " << dom << " at t = " << describe(t) << "; model "
        << model;
      return s.str();
    };
    check.check(evaluate(model, t), truth, what);
    checkModelResidual(residual_check, model, t, truth, what);
    EXPECT_TRUE(inside(b, truth)) << "bound " << b << ": " << what();
  }
  EXPECT_EQ(check.misses(), 0) << name;
  EXPECT_EQ(residual_check.misses(), 0) << name;
  return model;
}

// ---------------------------------------------------------------- construction and domains

TEST(TaylorModel, IdentityAndConstant) {
  const Interval dom(1.0, 3.0);
  const auto x = Rigorous5::identity(dom);
  EXPECT_EQ(x.coefficient(0), 2.0);
  EXPECT_EQ(x.coefficient(1), x.domain().halfWidth());
  EXPECT_GE(x.domain().halfWidth(), 1.0);
  for (int k = 2; k <= 5; ++k) EXPECT_EQ(x.coefficient(k), 0.0);
  EXPECT_EQ(x.remainder(), Interval(0.0));
  EXPECT_TRUE(x.domain().isSet());
  EXPECT_EQ(x.domain().interval(), dom);
  EXPECT_TRUE(contains(evaluate(x, 1.0), 1.0));
  EXPECT_TRUE(contains(evaluate(x, 3.0), 3.0));
  EXPECT_LT(width(evaluate(x, 2.7)), 1e-14);

  const auto c = Rigorous5::constant(4.5, dom);
  EXPECT_EQ(c.coefficient(0), 4.5);
  EXPECT_EQ(c.domain().interval(), dom);
  EXPECT_TRUE(contains(evaluate(c, 1.5), 4.5));

  const Rigorous5 plain(2.0);
  EXPECT_FALSE(plain.domain().isSet());
  // Any t for a model without domain; c0 + R rounds outward by an ulp.
  EXPECT_TRUE(contains(evaluate(plain, 123.0), 2.0));
  EXPECT_LT(width(evaluate(plain, 123.0)), 1e-15);
  EXPECT_EQ(Rigorous5().coefficient(0), 0.0);

  // From an interval: its midpoint, the rest in the remainder; mode none keeps the midpoint.
  const Rigorous5 iv(Interval(1.0, 2.0));
  EXPECT_EQ(iv.coefficient(0), 1.5);
  EXPECT_TRUE(contains(iv.bound(), Interval(1.0, 2.0)));
  const TaylorModel<5, RemainderMode::none> iv_none(Interval(1.0, 2.0));
  EXPECT_EQ(iv_none.coefficient(0), 1.5);
  EXPECT_EQ(iv_none.remainder(), Interval(0.0));

  // From coefficients: exactly those, the remainder kept except in mode none.
  const Rigorous5::Coefficients k{1.0, 2.0, 3.0, 0.0, 0.0, -1.0};
  const Rigorous5 m(k, Interval(-1e-3, 1e-3), TimeDomain(dom));
  EXPECT_EQ(m.coefficients(), k);
  EXPECT_EQ(m.remainder(), Interval(-1e-3, 1e-3));
  const TaylorModel<5, RemainderMode::none> m_none(k, Interval(-1e-3, 1e-3), TimeDomain(dom));
  EXPECT_EQ(m_none.remainder(), Interval(0.0));
  EXPECT_THROW(static_cast<void>(m.coefficient(6)), std::out_of_range);

  std::ostringstream s;
  s << x;
  EXPECT_THAT(s.str(), HasSubstr("TaylorModel<5>"));
  EXPECT_THAT(s.str(), HasSubstr("on [1, 3]"));
}

// The normalisation covers the domain exactly: [t0, t1] within [c - r, c + r] (MPFR check), for
// domains of any width and offset, and normalize() maps the endpoints into [-1, 1].
TEST(TaylorModel, TimeDomainCoversItsInterval) {
  Rng rng(31);
  for (int i = 0; i < 2000; ++i) {
    const double t0 = randomSign(rng) * logUniform(rng, 1e-10, 1e12);
    const double w = std::fabs(t0) * logUniform(rng, 1e-15, 10.0) + 1e-300;
    const double t1 = t0 + w;
    if (!(t1 > t0)) continue;
    const TimeDomain d(Interval(t0, t1));
    EXPECT_TRUE(Mp(d.center()) - Mp(d.halfWidth()) <= Mp(t0))
        << describe(t0) << " " << describe(t1);
    EXPECT_TRUE(Mp(d.center()) + Mp(d.halfWidth()) >= Mp(t1))
        << describe(t0) << " " << describe(t1);
    const Interval s0 = d.normalize(Interval(t0)), s1 = d.normalize(Interval(t1));
    EXPECT_TRUE(inside(s0, (Mp(t0) - d.center()) / d.halfWidth()));
    EXPECT_TRUE(inside(s1, (Mp(t1) - d.center()) / d.halfWidth()));
    EXPECT_GE(s0.upper(), -1.0);
    EXPECT_LE(s1.lower(), 1.0);
  }
  EXPECT_FALSE(TimeDomain().isSet());
  EXPECT_TRUE(TimeDomain(Interval(0.0, 1.0)) == TimeDomain(Interval(0.0, 1.0)));
  EXPECT_FALSE(TimeDomain(Interval(0.0, 1.0)) == TimeDomain(Interval(0.0, 2.0)));
}

// Constants without domain take on the domain of what they meet (generic code's Scalar(0)).
TEST(TaylorModel, ConstantsAdoptTheDomain) {
  const Interval dom(0.5, 0.75);
  const auto x = Rigorous10::identity(dom);
  const Rigorous10 two(2.0), zero;
  for (const Rigorous10& r :
       {two + x, x + two, two - x, x - two, two * x, x * two, x / two, two / x}) {
    EXPECT_TRUE(r.domain() == x.domain());
  }
  Rigorous10 acc(0.0);  // as in generic accumulation loops
  for (int k = 0; k < 3; ++k) acc += x * Rigorous10(static_cast<double>(k + 1));
  EXPECT_TRUE(acc.domain() == x.domain());
  EXPECT_TRUE(contains(evaluate(acc, 0.6), 6.0 * 0.6));
  EXPECT_TRUE(contains(evaluate(zero + x, 0.7), 0.7));
  // An interval constant with its remainder.
  const Rigorous10 band(Interval(1.0, 1.5));
  const auto p = band * x;
  EXPECT_TRUE(contains(evaluate(p, 0.6), Interval(0.6, 0.9)));
  // Intrinsics of constants without domain.
  Rng rng(32);
  for (double c : {0.3, 1.0, 2.5, 40.0}) {
    const Rigorous10 k(c);
    EXPECT_TRUE(inside(evaluate(sin(k), 0.0), sin(Mp(c)))) << c;
    EXPECT_TRUE(inside(evaluate(cos(k), 0.0), cos(Mp(c)))) << c;
    EXPECT_TRUE(inside(evaluate(exp(k), 0.0), exp(Mp(c)))) << c;
    EXPECT_TRUE(inside(evaluate(log(k), 0.0), log(Mp(c)))) << c;
    EXPECT_TRUE(inside(evaluate(sqrt(k), 0.0), sqrt(Mp(c)))) << c;
    EXPECT_TRUE(inside(evaluate(inv(k), 0.0), inv(Mp(c)))) << c;
    EXPECT_TRUE(inside(evaluate(pow(k, -3), 0.0), pow(Mp(c), -3))) << c;
    EXPECT_FALSE(sin(k).domain().isSet());
    EXPECT_LT(width(evaluate(exp(k), 0.0)), 1e-14 * std::exp(c));
  }
  // Two constants: still no domain.
  EXPECT_FALSE((two * Rigorous10(3.0) + 1.0).domain().isSet());
}

// ---------------------------------------------------------------- the functions

constexpr auto kMakino = [](const auto& x) { return 1.0 - pow(x, 4) + pow(x, 5); };
constexpr auto kCubic = [](const auto& x) { return 0.1 * pow(x, 3) - 0.5 * pow(x, 2) + 1.0; };

TEST(TaylorModel, MakinoPolynomialOnUnitInterval) {
  Rng rng(41);
  const Interval dom(0.0, 1.0);
  // True range: max 1 at t = 0 and t = 1, min at t = 4/5: 1 - 0.4096 + 0.32768 = 0.91808.
  const Mp lo = kMakino(Mp(4.0) / 5.0), hi(1.0);
  const auto m3 = expectEncloses<3>(dom, kMakino, 2000, "Makino", rng);  // truncates x^4, x^5
  const auto m5 = expectEncloses<5>(dom, kMakino, 2000, "Makino", rng);
  const auto m10 = expectEncloses<10>(dom, kMakino, 2000, "Makino", rng);
  for (const Interval& b : {bound(m3), bound(m5), bound(m10)}) {
    EXPECT_TRUE(inside(b, lo) && inside(b, hi)) << b;
  }
  // Order >= 5 represents the polynomial exactly: only rounding is left in the remainder.
  EXPECT_LT(mag(m5.remainder()), 1e-13);
  EXPECT_LT(mag(m10.remainder()), 1e-13);
  EXPECT_GT(mag(m3.remainder()), 1e-3);  // the truncated x^4, x^5 terms
  // The model is exact up to rounding at every point.
  EXPECT_LT(width(evaluate(m10, 0.8)), 1e-13);
  // Its integral: 1 - 1/5 + 1/6 = 29/30.
  EXPECT_TRUE(inside(integral(m10), Mp(29.0) / 30.0)) << integral(m10);
  EXPECT_LT(width(integral(m10)), 1e-13);
  EXPECT_TRUE(inside(integral(m3), Mp(29.0) / 30.0)) << integral(m3);
}

TEST(TaylorModel, CubicOnZeroToSix) {
  Rng rng(42);
  const Interval dom(0.0, 6.0);
  // True range: min at t = 10/3 (1 - 500/270 ... = -0.85185...), max 4.6 at t = 6.
  const Mp lo = kCubic(Mp(10.0) / 3.0), hi = kCubic(Mp(6.0));
  const auto m2 = expectEncloses<2>(dom, kCubic, 2000, "cubic", rng);
  const auto m3 = expectEncloses<3>(dom, kCubic, 2000, "cubic", rng);
  const auto m10 = expectEncloses<10>(dom, kCubic, 2000, "cubic", rng);
  for (const Interval& b : {bound(m2), bound(m3), bound(m10)}) {
    EXPECT_TRUE(inside(b, lo) && inside(b, hi)) << b;
  }
  EXPECT_LT(mag(m3.remainder()), 1e-13);
  EXPECT_TRUE(inside(integral(m10), Mp(0.1 * 1296.0 / 4.0) - Mp(0.5 * 216.0 / 3.0) + 6.0));
}

// ---------------------------------------------------------------- near singularities

TEST(TaylorModel, SqrtNearZero) {
  Rng rng(51);
  const auto f = [](const auto& x) { return sqrt(x); };
  for (const Interval& dom : {Interval(1e-6, 1e-3), Interval(1e-6, 2e-6), Interval(1e-12, 1e-9),
                              Interval(1e-9, 1.1e-9), Interval(0.5e-3, 1e-3)}) {
    expectEncloses<3>(dom, f, 1000, "sqrt(t)", rng);
    const auto m = expectEncloses<10>(dom, f, 1000, "sqrt(t)", rng);
    EXPECT_GT(bound(m).upper(), 0.0);
  }
  // sqrt(t - t0 + eps): the argument's range reaches down to 1e-9.
  const auto g = [](const auto& x) { return sqrt((x - 1.0) + 1e-9); };
  expectEncloses<5>(Interval(1.0, 1.001), g, 1000, "sqrt(t - 1 + 1e-9)", rng);
}

// The cheap bound of an intrinsic's argument (c0 + sum |c_k|) can reach past the function's
// domain where the argument's true range does not: then the Bernstein range decides (issue 30).
// sqrt(2 + sin t cos 2t) on [-1, 1] (the argument stays within [1.2, 2.6]) was refused at every
// order; now it is a model, and it encloses.
TEST(TaylorModel, IntrinsicsJudgeTheirArgumentByItsBernsteinRangeWhenTheCheapBoundFails) {
  Rng rng(150);
  const auto f = [](const auto& t) { return sqrt(2.0 + sin(t) * cos(2.0 * t)); };
  const auto g = [](const auto& t) { return log(2.0 + sin(t) * cos(2.0 * t)); };
  const auto k = [](const auto& t) { return inv(2.0 + sin(t) * cos(2.0 * t)); };
  const Interval dom(-1.0, 1.0);
  const auto cheapRefuses = [&](const auto& arg) {
    auto h = arg;
    h -= arg.coefficients()[0];
    return !((Interval(arg.coefficients()[0]) + h.bound()).lower() > 0.0);
  };
  EXPECT_TRUE(
      cheapRefuses(2.0 + sin(Rigorous5::identity(dom)) * cos(2.0 * Rigorous5::identity(dom))));
  EXPECT_TRUE(
      cheapRefuses(2.0 + sin(Rigorous10::identity(dom)) * cos(2.0 * Rigorous10::identity(dom))));
  for (const auto& [name, fn] :
       std::vector<std::pair<std::string, std::function<Rigorous5(const Rigorous5&)>>>{
           {"sqrt", f}, {"log", g}, {"inv", k}}) {
    EXPECT_NO_THROW(fn(Rigorous5::identity(dom))) << name;
  }
  expectEncloses<5>(dom, f, 400, "sqrt(2 + sin t cos 2t)", rng);
  expectEncloses<10>(dom, f, 400, "sqrt(2 + sin t cos 2t)", rng);
  expectEncloses<5>(dom, g, 400, "log(2 + sin t cos 2t)", rng);
  expectEncloses<10>(dom, k, 400, "inv(2 + sin t cos 2t)", rng);
  // The tight bound itself encloses and is within the cheap one.
  const auto m = f(Rigorous10::identity(dom));
  EXPECT_GE(m.tightBound().lower(), m.bound().lower());
  EXPECT_LE(m.tightBound().upper(), m.bound().upper());
  for (double t : samplePoints(rng, -1.0, 1.0, 200)) EXPECT_TRUE(inside(m.tightBound(), f(Mp(t))));
}

// exp(2 sin 2t) on [-1.5, 1.5]: the argument's cheap bound is 10x wider than its Bernstein
// range, and the Lagrange term grows like B(h)^(N+1): the remainder is now far below the old
// Lagrange term alone (which the old remainder contained), and the model still encloses.
TEST(TaylorModel, RemaindersShrinkWithTheTightArgumentRange) {
  Rng rng(153);
  const auto f = [](const auto& t) { return exp(2.0 * sin(2.0 * t)); };
  const Interval dom(-1.5, 1.5);
  const Rigorous10 arg = 2.0 * sin(2.0 * Rigorous10::identity(dom));
  Rigorous10 h = arg;
  h -= arg.coefficients()[0];
  EXPECT_GT(width(h.bound()), 5.0 * width(h.tightBound()));
  const Interval old = taylor::detail::lagrangeTerm<10>(
      arg.coefficients()[0], h.bound(),
      [](const Interval& z) { return exp(z) * inverseFactorial(11); });
  const Rigorous10 m = expectEncloses<10>(dom, f, 400, "exp(2 sin 2t)", rng);
  EXPECT_LT(1e3 * width(m.remainder()), width(old));
}

// tightPolynomialBound(): rigorous on random polynomials (dense MPFR samples of P inside it) and
// never wider than polynomialBound().
TEST(TaylorModel, TightPolynomialBoundEnclosesRandomPolynomials) {
  Rng rng(151);
  Containment check("rigorous (bound)");
  for (int trial = 0; trial < 300; ++trial) {
    Rigorous10::Coefficients c{};
    const double scale = logUniform(rng, 1e-3, 1e3);
    for (auto& v : c) v = uniform(rng, -scale, scale) * (rng() % 4 == 0 ? 0.0 : 1.0);
    const Rigorous10 m(c, Interval(0.0), TimeDomain(Interval(-1.0, 1.0)));
    const Interval tight = m.tightPolynomialBound(), cheap = m.polynomialBound();
    EXPECT_GE(tight.lower(), cheap.lower());
    EXPECT_LE(tight.upper(), cheap.upper());
    for (double s : samplePoints(rng, -1.0, 1.0, 60)) {
      check.check(tight, polynomialValue(m, s), [&] { return "at s = " + describe(s); });
    }
  }
  EXPECT_EQ(check.misses(), 0);
}

// tan, atan, asin, acos, sinh, cosh and atan2 on univariate models (the series of
// taylor_model.hxx shared with TaylorModelN): MPFR at many points, narrow and wide domains.
TEST(TaylorModel, TheOtherFunctionsOfIntervalEnclose) {
  Rng rng(152);
  for (int trial = 0; trial < 6; ++trial) {
    const Interval dom = randomDomain(rng, trial % 2 == 0 ? Width::narrow : Width::wide);
    const auto run = [&](auto f, const std::string& name) {
      expectEncloses<3>(dom, f, 64, name, rng);
      expectEncloses<7>(dom, f, 64, name, rng);
      expectEncloses<10>(dom, f, 64, name, rng);
    };
    run([](const auto& t) { return tan(0.6 * sin(t)); }, "tan(0.6 sin t)");
    run([](const auto& t) { return atan(0.5 * cos(t)); }, "atan(0.5 cos t)");
    run([](const auto& t) { return asin(0.4 * sin(t)); }, "asin(0.4 sin t)");
    run([](const auto& t) { return acos(0.4 * cos(t)); }, "acos(0.4 cos t)");
    run([](const auto& t) { return sinh(sin(t)); }, "sinh(sin t)");
    run([](const auto& t) { return cosh(0.8 * cos(t)); }, "cosh(0.8 cos t)");
    run([](const auto& t) { return atan2(sin(t), 2.0 + cos(t)); }, "atan2(sin t, 2 + cos t)");
    run([](const auto& t) { return atan2(2.0 + cos(t), sin(t)); }, "atan2(2 + cos t, sin t)");
    run([](const auto& t) { return atan2(-2.0 - cos(t), 0.5 * sin(t)); }, "atan2(-2 - cos t, .)");
  }
  // Domains: std::domain_error naming TaylorModel and the function.
  const auto x = Rigorous5::identity(Interval(0.5, 2.0));
  EXPECT_THAT(domainError([&] { (void)asin(x); }), HasSubstr("TaylorModel: asin"));
  EXPECT_THAT(domainError([&] { (void)acos(x - 3.0); }), HasSubstr("TaylorModel: acos"));
  EXPECT_THAT(domainError([&] { (void)tan(x); }), HasSubstr("TaylorModel: tan"));  // pi/2
  EXPECT_THAT(domainError([&] { (void)atan2(x - 1.0, x - 1.0); }), HasSubstr("TaylorModel: atan2"));
  EXPECT_THAT(domainError([&] { (void)atan2(x - 1.0, -x); }), HasSubstr("branch cut"));
}

TEST(TaylorModel, InvNearZero) {
  Rng rng(52);
  const auto f = [](const auto& x) { return inv(x); };
  const auto d = [](const auto& x) { return 1.0 / x; };
  for (const Interval& dom : {Interval(1e-3, 2e-3), Interval(-2e-3, -1e-3), Interval(1e-9, 1.1e-9),
                              Interval(1e-3, 1e-1), Interval(1e-6, 1e-3)}) {
    expectEncloses<3>(dom, f, 1000, "inv(t)", rng);
    const auto m = expectEncloses<10>(dom, f, 1000, "inv(t)", rng);
    expectEncloses<5>(dom, d, 1000, "1/t", rng);
    // Away from 0 relative to its width, the model's bound excludes 0 (on [1e-3, 1e-1] it does
    // not: the Lagrange term over xi down to 1e-3 dominates).
    const double ratio = dom.upper() / dom.lower();
    if (ratio >= 0.5 && ratio <= 2.0) {
      EXPECT_FALSE(containsZero(bound(m))) << dom;
    }
  }
  const auto m = expectEncloses<10>(Interval(1e-3, 2e-3), f, 1000, "inv(t)", rng);
  // Not vacuous: h / c0 = 1/3, so the Lagrange term is about 3^-11 / xi relative.
  EXPECT_LT(width(evaluate(m, 1.5e-3)), 1e-4 * 667.0);
  expectEncloses<10>(
      Interval(1e-3, 2e-3), [](const auto& x) { return log(x); }, 1000, "log(t)", rng);
  expectEncloses<10>(
      Interval(1e-6, 1e-3), [](const auto& x) { return log(x); }, 1000, "log(t)", rng);
}

// Arguments near the bottom of the double range: 1/c0^k overflows in the series coefficients.
// The result must be an enclosure or a domain_error, never a wrong bound.
TEST(TaylorModel, TinyArgumentsEncloseOrThrow) {
  Rng rng(55);
  int threw = 0;
  for (const Interval& dom :
       {Interval(1e-300, 1e-299), Interval(1e-300, 1.5e-300), Interval(1e-160, 2e-160)}) {
    for (int f = 0; f < 3; ++f) {
      try {
        if (f == 0)
          expectEncloses<10>(
              dom, [](const auto& x) { return sqrt(x); }, 1000, "sqrt(t)", rng);
        if (f == 1)
          expectEncloses<10>(
              dom, [](const auto& x) { return inv(x); }, 1000, "inv(t)", rng);
        if (f == 2)
          expectEncloses<10>(
              dom, [](const auto& x) { return log(x); }, 1000, "log(t)", rng);
      } catch (const std::domain_error&) {
        ++threw;
      }
    }
  }
  std::cout << "[ tiny     ] " << threw
            << " of 9 sqrt/inv/log models on tiny domains threw domain_error\n";
}

TEST(TaylorModel, HugeTrigonometricArguments) {
  Rng rng(53);
  const auto s8 = [](const auto& x) { return sin(x + 1e8); };
  const auto c8 = [](const auto& x) { return cos(x + 1e8); };
  const auto s15 = [](const auto& x) { return sin(x + 1e15); };
  for (const Interval& dom : {Interval(0.0, 0.1), Interval(-1.0, 1.0), Interval(0.0, 1e-3)}) {
    const auto m = expectEncloses<10>(dom, s8, 1000, "sin(t + 1e8)", rng);
    expectEncloses<10>(dom, c8, 1000, "cos(t + 1e8)", rng);
    expectEncloses<5>(dom, s15, 1000, "sin(t + 1e15)", rng);
    // The argument's rounding (1e8 u ~ 1e-8) bounds the width, not the size of the argument.
    if (dom.upper() - dom.lower() <= 0.1) {
      EXPECT_LT(width(evaluate(m, dom.mid())), 1e-7) << dom;
    }
  }
  expectEncloses<10>(
      Interval(1e8, 1e8 + 0.1), [](const auto& x) { return sin(x); }, 1000, "sin(t)", rng);
  expectEncloses<10>(
      Interval(-1e12, -1e12 + 1.0), [](const auto& x) { return cos(x); }, 1000, "cos(t)", rng);
  // A fast oscillation: sin(1000 t) on [0, 1] is enclosed (loosely) at order 10.
  expectEncloses<10>(
      Interval(0.0, 1.0), [](const auto& x) { return sin(1000.0 * x); }, 1000, "sin(1000 t)", rng);
}

// Domains far from 0: the centre carries the magnitude, the normalised variable the variation.
TEST(TaylorModel, DomainsWithLargeOffsets) {
  Rng rng(60);
  const auto f = [](const auto& x) { return sin(x) * exp(cos(x)) + sqrt(3.0 + sin(2.0 * x)); };
  for (const Interval& dom : {Interval(1e6, 1e6 + 0.05), Interval(-1e9, -1e9 + 1e-3),
                              Interval(123456.789, 123456.889), Interval(1e12, 1e12 + 0.5)}) {
    const auto m = expectEncloses<10>(dom, f, 1000, "sin(t) exp(cos t) + sqrt(3 + sin 2t)", rng);
    EXPECT_LT(width(evaluate(m, mid(dom))), 1e-9 * std::fmax(1.0, std::fabs(mid(dom))) + 1e-6)
        << dom;
  }
}

// Near overflow: either an enclosure that contains the value or a domain_error, never a wrong
// bound.
TEST(TaylorModel, ExpNearOverflow) {
  Rng rng(54);
  for (const Interval& dom :
       {Interval(700.0, 701.0), Interval(708.0, 709.7), Interval(-745.0, -700.0)}) {
    try {
      expectEncloses<10>(
          dom, [](const auto& x) { return exp(x); }, 1000, "exp(t)", rng);
    } catch (const std::domain_error& e) {
      EXPECT_THAT(e.what(), HasSubstr("NaN"));
    }
  }
}

// ---------------------------------------------------------------- models with real remainders

// A model given by random coefficients (magnitudes 1e-20..1 times `scale`) and a random remainder,
// standing for the functions P(s(t)) + rho with rho any value of the remainder.
template <int N>
TaylorModel<N> randomModel(Rng& rng, const TimeDomain& dom, double scale, bool positive) {
  typename TaylorModel<N>::Coefficients c{};
  double sum = 0.0;
  for (int k = 1; k <= N; ++k) {
    c[static_cast<std::size_t>(k)] = randomSign(rng) * scale * logUniform(rng, 1e-20, 1.0) / k;
    sum += std::fabs(c[static_cast<std::size_t>(k)]);
  }
  const double r = scale * logUniform(rng, 1e-18, 1e-2);
  const Interval rem = rng() % 3 == 0 ? Interval(-r, r) : Interval(-r * uniform(rng, 0.0, 1.0), r);
  sum += r;
  c[0] =
      positive ? (sum + scale * 0.05) * uniform(rng, 1.05, 3.0) : uniform(rng, -2.0, 2.0) * scale;
  return TaylorModel<N>(c, rem, dom);
}

// P(s(t)) + rho in MPFR.
template <int N>
Mp modelValue(const TaylorModel<N>& m, double t, const Mp& rho) {
  const Mp s = (Mp(t) - m.domain().center()) / m.domain().halfWidth();
  Mp v(0.0);
  for (int k = N; k >= 0; --k) v = v * s + Mp(m.coefficient(k));
  return v + rho;
}

// The extreme functions of a model: rho at the remainder's ends and its midpoint.
Mp rhoOf(const Interval& r, int which) {
  if (which == 0) return Mp(r.lower());
  if (which == 1) return Mp(r.upper());
  return (Mp(r.lower()) + Mp(r.upper())) / 2.0;
}

template <int N>
void checkModelsWithRemainders(Rng& rng) {
  using TM = TaylorModel<N>;
  Containment check("rigorous");
  Containment residual_check("rigorous (exact residual)");
  for (int rep = 0; rep < 80; ++rep) {
    const TimeDomain dom(randomDomain(rng, rep % 2 == 0 ? Width::narrow : Width::wide));
    const double scale = logUniform(rng, 1e-3, 10.0);
    const TM x = randomModel<N>(rng, dom, scale, false), y = randomModel<N>(rng, dom, scale, false);
    const TM p = randomModel<N>(rng, dom, 1.0, true);  // positive
    const double small = 1.0 / (1.0 + mag(bound(x)));  // keeps sin/exp arguments moderate
    const TM xs = x * small;
    // pow(p, -3) = inv(p^3) needs the cheap bound of p^3 positive: a smaller relative variation.
    const double shift = 3.0 * mag(bound(p));
    const std::array<TM, 12> results{x + y,   x - y,   x * y,     x / p,
                                     2.5 / p, sin(xs), cos(xs),   exp(xs),
                                     log(p),  sqrt(p), square(x), pow(p + shift, -3)};
    for (double t : samplePoints(rng, dom.lower(), dom.upper(), 12)) {
      for (int which = 0; which < 3; ++which) {
        const Mp vx = modelValue(x, t, rhoOf(x.remainder(), which));
        const Mp vy = modelValue(y, t, rhoOf(y.remainder(), 2 - which));
        const Mp vp = modelValue(p, t, rhoOf(p.remainder(), (which + 1) % 3));
        const Mp vxs = vx * small;
        const std::array<Mp, 12> truth{vx + vy,  vx - vy,  vx * vy,    vx / vp,
                                       2.5 / vp, sin(vxs), cos(vxs),   exp(vxs),
                                       log(vp),  sqrt(vp), square(vx), pow(vp + shift, -3)};
        for (std::size_t k = 0; k < results.size(); ++k) {
          const auto what = [&] {
            std::ostringstream o;
            o << "operation " << k << ", order " << N << " at t = " << describe(t)
              << ", rho choice " << which << "; x = " << x << "; y = " << y << "; p = " << p;
            return o.str();
          };
          check.check(evaluate(results[k], t), truth[k], what);
          checkModelResidual(residual_check, results[k], t, truth[k], what);
        }
      }
    }
  }
  EXPECT_EQ(check.misses(), 0);
  EXPECT_EQ(residual_check.misses(), 0);
  EXPECT_GE(check.checked(), 12 * 1000);
}

// Operations on models with sizeable remainders and coefficients of mixed magnitudes, checked for
// the extreme functions they stand for (remainder at its ends): the cross terms with remainders.
TEST(TaylorModel, ModelsWithRemaindersEncloseEveryFunctionTheyStandFor) {
  Rng rng(56);
  checkModelsWithRemainders<3>(rng);
  checkModelsWithRemainders<10>(rng);
}

// Exact models (remainder 0) whose results need no truncation: the remainder of the result must
// hold exactly the rounding of the coefficient arithmetic, which the residual check sees.
TEST(TaylorModel, RoundingOfExactOperationsIsInTheRemainder) {
  Rng rng(59);
  Containment residual_check("rigorous (exact residual)");
  for (int rep = 0; rep < 160; ++rep) {
    const TimeDomain dom(randomDomain(rng, rep % 2 == 0 ? Width::narrow : Width::wide));
    Rigorous10::Coefficients ca{}, cb{};
    for (int k = 0; k <= 5; ++k) {  // degree 5 each: the product has degree 10, nothing truncated
      ca[static_cast<std::size_t>(k)] = randomSign(rng) * logUniform(rng, 1e-3, 10.0);
      cb[static_cast<std::size_t>(k)] = randomSign(rng) * logUniform(rng, 1e-3, 10.0);
    }
    const Rigorous10 a(ca, Interval(0.0), dom), b(cb, Interval(0.0), dom);
    const double d = randomSign(rng) * logUniform(rng, 0.1, 10.0);
    const Interval point(uniform(rng, -3.0, 3.0));
    const std::array<Rigorous10, 9> results{
        a * b, a + b, a - b, a * d, a / d, a + d, a * point, square(a), derivative(a * b)};
    for (double t : samplePoints(rng, dom.lower(), dom.upper(), 16)) {
      const Mp va = modelValue(a, t, Mp(0.0)), vb = modelValue(b, t, Mp(0.0));
      const Mp pv(point.lower());
      // d/dt (a b) of the exact product polynomial, from its coefficients in MPFR.
      std::array<Mp, 11> prod;
      for (auto& v : prod) v = Mp(0.0);
      for (std::size_t i = 0; i <= 5; ++i) {
        for (std::size_t j = 0; j <= 5; ++j) prod[i + j] += Mp(ca[i]) * Mp(cb[j]);
      }
      const Mp s = (Mp(t) - dom.center()) / dom.halfWidth();
      Mp dprod(0.0);
      for (std::size_t k = 10; k >= 1; --k) dprod = dprod * s + prod[k] * static_cast<double>(k);
      dprod /= Mp(dom.halfWidth());
      const std::array<Mp, 9> truth{va * vb, va + vb, va - vb, va * d, va / d,
                                    va + d,  va * pv, va * va, dprod};
      for (std::size_t k = 0; k < results.size(); ++k) {
        checkModelResidual(residual_check, results[k], t, truth[k], [&] {
          std::ostringstream o;
          o << "operation " << k << " at t = " << describe(t) << "; a = " << a << "; b = " << b
            << "; d = " << d;
          return o.str();
        });
      }
    }
  }
  EXPECT_EQ(residual_check.misses(), 0);
}

// polynomialBound() and evaluate() of random coefficient vectors (tiny, huge, subnormal).
TEST(TaylorModel, PolynomialBoundOfRandomCoefficients) {
  Rng rng(57);
  Containment check("rigorous");
  const TimeDomain dom(Interval(-1.0, 1.0));
  for (int rep = 0; rep < 500; ++rep) {
    Rigorous10::Coefficients c{};
    const double scale = rep % 5 == 0 ? 1e-310 : logUniform(rng, 1e-200, 1e200);
    for (auto& v : c)
      v = rng() % 4 == 0 ? 0.0 : randomSign(rng) * scale * logUniform(rng, 1e-10, 1.0);
    const Rigorous10 m(c, Interval(0.0), dom);
    const Interval b = m.polynomialBound();
    for (double t : samplePoints(rng, -1.0, 1.0, 8)) {
      const Mp v = modelValue(m, t, Mp(0.0));
      check.check(b, v, [&] {
        std::ostringstream o;
        o << "polynomialBound of " << m;
        return o.str();
      });
      check.check(evaluate(m, t), v, [&] {
        std::ostringstream o;
        o << "evaluate at " << t << " of " << m;
        return o.str();
      });
    }
  }
  EXPECT_EQ(check.misses(), 0);
}

// Orders outside 1..12: 0 (constants only) and 20.
TEST(TaylorModel, OrdersZeroAndTwenty) {
  Rng rng(58);
  using TM0 = TaylorModel<0>;
  const TM0 a(0.7), b(Interval(1.5, 1.6));
  EXPECT_TRUE(inside(evaluate(sin(a) * exp(b), 0.0), sin(Mp(0.7)) * exp(Mp(1.5))));
  EXPECT_TRUE(inside(evaluate(sin(a) * exp(b), 0.0), sin(Mp(0.7)) * exp(Mp(1.6))));
  EXPECT_TRUE(inside(evaluate(log(b) / sqrt(b), 0.0), log(Mp(1.55)) / sqrt(Mp(1.55))));
  const auto f = [](const auto& x) {
    return sin(3.0 * x) * exp(x) + sqrt(2.0 + cos(x)) / (1.5 + sin(x));
  };
  for (int i = 0; i < 4; ++i) {
    const double t0 = uniform(rng, -3.0, 3.0);
    const Interval dom = i % 2 == 0 ? randomDomain(rng, Width::narrow) : Interval(t0, t0 + 1.0);
    expectEncloses<20>(dom, f, 1000, "sin(3t) exp(t) + sqrt(2 + cos t) / (1.5 + sin t)", rng);
  }
}

// ---------------------------------------------------------------- derivative and integral

TEST(TaylorModel, DerivativeOfThePolynomialPart) {
  Rng rng(61);
  const Interval dom(0.0, 1.0);
  const auto x = Rigorous10::identity(dom);
  const auto dx = derivative(x);
  EXPECT_EQ(dx.coefficient(0), 1.0);
  for (int k = 1; k <= 10; ++k) EXPECT_EQ(dx.coefficient(k), 0.0);
  EXPECT_TRUE(dx.domain() == x.domain());
  EXPECT_EQ(derivative(Rigorous10(3.0)).coefficient(0), 0.0);
  EXPECT_EQ(derivative(Rigorous10::constant(3.0, dom)).coefficient(0), 0.0);
  // Makino at order 5 is exact, so its derivative encloses 5t^4 - 4t^3.
  const auto m = kMakino(TaylorModel<5>::identity(dom));
  const auto dm = derivative(m);
  EXPECT_EQ(dm.coefficient(5), 0.0);  // the top coefficient
  Containment check("rigorous");
  for (double t : samplePoints(rng, 0.0, 1.0, 1000)) {
    const Mp exact = 5.0 * pow(Mp(t), 4) - 4.0 * pow(Mp(t), 3);
    check.check(evaluate(dm, t), exact, [&] { return "d/dt Makino at " + describe(t); });
  }
  // Not an enclosure of f' in general, but close for a smooth f at order 10 on a narrow domain.
  const Interval narrow(0.4, 0.5);
  const auto ds = derivative(sin(Rigorous10::identity(narrow)));
  for (double t : samplePoints(rng, 0.4, 0.5, 200)) {
    EXPECT_NEAR(mid(evaluate(ds, t)), std::cos(t), 1e-9) << t;
  }
}

TEST(TaylorModel, IntegralEnclosesClosedForms) {
  Rng rng(62);
  for (int i = 0; i < 300; ++i) {
    const Interval dom = randomDomain(rng, i % 2 == 0 ? Width::narrow : Width::wide);
    const Mp a(dom.lower()), b(dom.upper());
    const auto x = Rigorous10::identity(dom);
    const std::string what = toString(dom);
    EXPECT_TRUE(inside(integral(x), (b * b - a * a) / 2.0)) << what;
    EXPECT_TRUE(inside(integral(Rigorous10::constant(2.5, dom)), 2.5 * (b - a))) << what;
    EXPECT_TRUE(inside(integral(sin(x)), cos(a) - cos(b))) << what;
    EXPECT_TRUE(inside(integral(cos(x)), sin(b) - sin(a))) << what;
    EXPECT_TRUE(inside(integral(exp(x)), exp(b) - exp(a))) << what;
    EXPECT_TRUE(inside(integral(x * x * x), (pow(b, 4) - pow(a, 4)) / 4.0)) << what;
    EXPECT_TRUE(inside(integral(TaylorModel<3>::identity(dom) * 2.0), b * b - a * a)) << what;
    if (i % 2 == 0) {
      EXPECT_LT(width(integral(exp(x))), 1e-12 * std::exp(dom.upper())) << what;
    }
  }
}

// ---------------------------------------------------------------- identities within the remainder

struct IdentityBounds {
  double log_exp = 0, trig = 0, quotient = 0;
};

// max over random narrow domains (width 0.1, offsets in [-3, 3]) of mag(bound(identity residual)),
// after checking that each residual's bound contains 0.
template <int N>
IdentityBounds identityBounds(Rng& rng) {
  using TM = TaylorModel<N>;
  IdentityBounds r;
  for (int i = 0; i < 200; ++i) {
    const double t0 = uniform(rng, -3.0, 3.0);
    const TM x = TM::identity(Interval(t0, t0 + 0.1));
    const TM u = sin(x) + 2.0, v = exp(x * 0.5) + 1.0;
    const TM s = sin(x), c = cos(x);
    const Interval e1 = bound(log(exp(x)) - x);
    const Interval e2 = bound(s * s + c * c - 1.0);
    const Interval e3 = bound((u * v) / v - u);
    EXPECT_TRUE(containsZero(e1) && containsZero(e2) && containsZero(e3)) << t0;
    r.log_exp = std::fmax(r.log_exp, mag(e1));
    r.trig = std::fmax(r.trig, mag(e2));
    r.quotient = std::fmax(r.quotient, mag(e3));
  }
  std::cout << "[ identity ] order " << N << " width 0.1: |log(exp(x)) - x| <= " << r.log_exp
            << ", |sin^2 + cos^2 - 1| <= " << r.trig << ", |(u v)/v - u| <= " << r.quotient << "\n";
  return r;
}

TEST(TaylorModel, AlgebraicIdentitiesWithinTheRemainder) {
  Rng rng(71);
  // Thresholds about 10x above the measured maxima (see the printed values).
  const IdentityBounds b10 = identityBounds<10>(rng);
  // Measured: order 10: 3.5e-14, 6.7e-15, 3.0e-14; order 5: 2.5e-8, 6.9e-10, 1.4e-9.
  EXPECT_LT(b10.log_exp, 5e-13);
  EXPECT_LT(b10.trig, 1e-13);
  EXPECT_LT(b10.quotient, 5e-13);
  const IdentityBounds b5 = identityBounds<5>(rng);
  EXPECT_LT(b5.log_exp, 3e-7);
  EXPECT_LT(b5.trig, 1e-8);
  EXPECT_LT(b5.quotient, 2e-8);
}

// ---------------------------------------------------------------- remainder modes

// The same formula in the three modes.
struct ModeStats {
  double worst_gap = 0.0;  // largest miss of a truncation-mode enclosure, relative to 1 + sum |c_k|
  double worst_shift = 0.0;  // largest sum |c_k(none) - c_k(rigorous)| / width(rigorous remainder)
  long long truncation_misses = 0, none_misses = 0, points = 0;
};

template <int N, class F>
void compareModes(const Interval& dom, F f, const std::string& name, Rng& rng, ModeStats* stats) {
  const auto rig = f(TaylorModel<N, RemainderMode::rigorous>::identity(dom));
  const auto tru = f(TaylorModel<N, RemainderMode::truncation>::identity(dom));
  const auto non = f(TaylorModel<N, RemainderMode::none>::identity(dom));
  const std::string what = name + " order " + std::to_string(N) + " on " + toString(dom);
  // none: remainder exactly 0. Its polynomial is the rigorous one's except that a rigorous model
  // moves the midpoint of an asymmetric Lagrange term (even N + 1) into its constant coefficient
  // (operator+=(Interval)), so the two differ by up to about the rigorous remainder's width.
  EXPECT_EQ(non.remainder(), Interval(0.0)) << what;
  double scale = 0.0;
  for (double c : rig.coefficients()) scale += std::fabs(c);
  double shift = 0.0;
  for (int k = 0; k <= N; ++k) {
    shift += std::fabs(non.coefficient(k) - rig.coefficient(k));
    // truncation: the same polynomial as rigorous (both absorb the same midpoints).
    EXPECT_NEAR(tru.coefficient(k), rig.coefficient(k), 1e-13 * (1.0 + scale))
        << what << " k = " << k;
  }
  EXPECT_LE(shift, width(rig.remainder()) + 1e-13 * (1.0 + scale)) << what;
  stats->worst_shift = std::fmax(stats->worst_shift, shift / (width(rig.remainder()) + 1e-300));
  // truncation: within the rigorous remainder, up to the rounding terms it leaves out.
  const double slack = 1e-13 * (1.0 + scale);
  EXPECT_TRUE(contains(rig.remainder() + Interval(-slack, slack), tru.remainder()))
      << what << ": truncation " << tru.remainder() << ", rigorous " << rig.remainder();
  EXPECT_LE(width(tru.remainder()), width(rig.remainder()) * (1.0 + 1e-9) + slack) << what;
  // Sampled: truncation misses only by rounding; none's polynomial is within the rigorous width.
  Containment tru_check("truncation", false), non_check("none", false);
  for (double t : samplePoints(rng, dom.lower(), dom.upper(), 512)) {
    const Mp truth = f(Mp(t));
    const Interval et = evaluate(tru, t), er = evaluate(rig, t), en = evaluate(non, t);
    tru_check.check(et, truth, [] { return std::string(); });
    non_check.check(en, truth, [] { return std::string(); });
    const double gap_t =
        std::fmax((Mp(et.lower()) - truth).toDouble(), (truth - Mp(et.upper())).toDouble());
    stats->worst_gap = std::fmax(stats->worst_gap, gap_t / (1.0 + scale));
    EXPECT_LE(gap_t, slack) << what << " truncation at " << describe(t);
    EXPECT_TRUE(inside(er, truth)) << what << " rigorous at " << describe(t);
    const Mp dn = truth - Mp(mid(en));
    EXPECT_LE(std::fabs(dn.toDouble()), width(er) + slack) << what << " none at " << describe(t);
  }
  stats->truncation_misses += tru_check.misses();
  stats->none_misses += non_check.misses();
  stats->points += tru_check.checked();
}

TEST(TaylorModel, RemainderModes) {
  Rng rng(81);
  ModeStats stats;
  const auto f1 = [](const auto& x) { return sin(x) * exp(x * 0.5) + 1.0 / (2.0 + cos(x)); };
  const auto f2 = [](const auto& x) { return sqrt(1.5 + sin(3.0 * x)) - log(exp(x) + 1.0); };
  const auto f3 = [](const auto& x) { return pow(x, 7) - 3.0 * square(x) + x / (x * x + 1.0); };
  const auto f4 = [](const auto& x) {
    return pow(x, 7) / 100.0 - 3.0 * square(x) + exp(x * 0.5) * cos(x);
  };
  for (int i = 0; i < 12; ++i) {
    // Narrow, and medium (width 0.3..1: on width 4 the cheap bound of 2 + cos x or 1.5 + sin 3x
    // reaches 0 and inv/sqrt rightly throw).
    const double t0 = uniform(rng, -3.0, 3.0);
    const Interval dom =
        i % 2 == 0 ? randomDomain(rng, Width::narrow) : Interval(t0, t0 + uniform(rng, 0.3, 1.0));
    compareModes<10>(dom, f1, "sin(x) exp(x/2) + 1/(2 + cos x)", rng, &stats);
    compareModes<4>(dom, f1, "sin(x) exp(x/2) + 1/(2 + cos x)", rng, &stats);
    compareModes<5>(dom, f1, "sin(x) exp(x/2) + 1/(2 + cos x)", rng, &stats);
    if (i % 2 == 0) compareModes<10>(dom, f2, "sqrt(1.5 + sin 3x) - log(exp x + 1)", rng, &stats);
    compareModes<10>(dom, f3, "x^7 - 3x^2 + x/(x^2 + 1)", rng, &stats);
    compareModes<4>(randomDomain(rng, Width::wide), f4, "x^7/100 - 3x^2 + exp(x/2) cos x", rng,
                    &stats);
    compareModes<10>(randomDomain(rng, Width::wide), f4, "x^7/100 - 3x^2 + exp(x/2) cos x", rng,
                     &stats);
    compareModes<5>(randomDomain(rng, Width::wide), f4, "x^7/100 - 3x^2 + exp(x/2) cos x", rng,
                    &stats);
  }
  std::cout << "[ modes    ] " << stats.points << " points per mode: truncation misses "
            << stats.truncation_misses << " (worst by " << stats.worst_gap
            << " x (1 + sum |c_k|)), none misses " << stats.none_misses
            << "; none's polynomial within " << stats.worst_shift
            << " x width(rigorous remainder) of the rigorous one\n";
  EXPECT_GE(stats.points, 10000);
}

// Mode none: the remainder stays exactly 0 through every operation.
TEST(TaylorModel, ModeNoneKeepsRemainderZero) {
  using TM = TaylorModel<6, RemainderMode::none>;
  const auto x = TM::identity(Interval(0.6, 0.9));
  const Interval y(0.5, 0.75);
  const Interval zero(0.0);
  for (const TM& r : {x + x,    x - 1.0,   x * x,     x / (x + 1.0), 2.0 / x,
                      x * y,    y * x,     x + y,     x / y,         y / x,
                      sin(x),   cos(x),    exp(x),    log(x),        sqrt(x),
                      inv(x),   square(x), pow(x, 5), pow(x, -2),    derivative(sin(x)),
                      TM(y) * x}) {
    EXPECT_EQ(r.remainder(), zero) << r;
  }
}

// sincos gives the same models as sin and cos.
TEST(TaylorModel, SinCosTogether) {
  const auto x = Rigorous10::identity(Interval(-0.3, 0.2)) * 2.0 + 1.0;
  Rigorous10 s, c;
  sincos(x, &s, &c);
  EXPECT_EQ(s.coefficients(), sin(x).coefficients());
  EXPECT_EQ(c.coefficients(), cos(x).coefficients());
  EXPECT_EQ(s.remainder(), sin(x).remainder());
  EXPECT_EQ(c.remainder(), cos(x).remainder());
}

TEST(TaylorModel, NegativePowerNeedsOnlyTheBaseAwayFromZero) {
  // x = 1 + 0.9 s on s in [-1, 1] (x in [0.1, 1.9]): x^3's cheap enclosure reaches 0 (1 minus the
  // sum of |coefficients| of (1 + 0.9 s)^3 is negative), x's does not. x^-3 = (1/x)^3 exists and
  // encloses the true values (200-bit MPFR).
  const auto x = Rigorous10::identity(Interval(-1.0, 1.0)) * 0.9 + 1.0;
  EXPECT_TRUE(containsZero(pow(x, 3).bound()));
  const Rigorous10 y = pow(x, -3);
  for (int k = 0; k <= 200; ++k) {
    const double t = -1.0 + k / 100.0;
    const Mp exact = pow(1.0 + Mp(0.9) * Mp(t), -3);
    EXPECT_TRUE(inside(y.evaluate(t), exact)) << "t = " << t << ": " << toString(exact);
  }
  // The same through an int at its most negative: no overflow of -n (x = 1 exactly: 1^n = 1).
  const auto one = Rigorous5::identity(Interval(0.0, 1.0)) * 0.0 + 1.0;
  EXPECT_TRUE(contains(pow(one, std::numeric_limits<int>::min()).bound(), 1.0));
}

TEST(TaylorModel, InverseFactorialEnclosesOneOverKFactorial) {
  Mp f(1.0);
  for (int k = 0; k <= 64; ++k) {
    if (k > 0) f *= Mp(static_cast<double>(k));
    EXPECT_TRUE(inside(inverseFactorial(k), inv(f))) << k;
    EXPECT_LE(ulpsFrom(inverseFactorial(k).upper(), inv(f)), 2.0 * k + 2) << k;
  }
}

// ---------------------------------------------------------------- errors

TEST(TaylorModelErrors, NaNConstant) {
  EXPECT_THAT(domainError([] { Rigorous5 x(kNaN); }), HasSubstr("NaN operand in construction"));
  Rigorous5::Coefficients k{};
  k[3] = kNaN;
  EXPECT_THAT(domainError([&] { Rigorous5(k, Interval(0.0), TimeDomain(Interval(0.0, 1.0))); }),
              HasSubstr("construction from coefficients"));
}

TEST(TaylorModelErrors, NaNOperands) {
  const auto x = Rigorous5::identity(Interval(0.0, 1.0));
  EXPECT_THAT(domainError([&] { x + kNaN; }), HasSubstr("NaN operand in addition"));
  EXPECT_THAT(domainError([&] { x* kNaN; }), HasSubstr("NaN operand in multiplication"));
  EXPECT_THAT(domainError([&] { x / kNaN; }), HasSubstr("NaN operand in division"));
}

TEST(TaylorModelErrors, EvaluateAtNaN) {
  const auto x = Rigorous5::identity(Interval(0.0, 1.0));
  EXPECT_THAT(domainError([&] { evaluate(x, kNaN); }), HasSubstr("NaN operand in evaluate"));
  EXPECT_THAT(domainError([&] { evaluate(Rigorous5(1.0), kNaN); }), HasSubstr("evaluate"));
}

TEST(TaylorModelErrors, EvaluateOutsideTheDomain) {
  const auto x = Rigorous5::identity(Interval(0.0, 1.0));
  EXPECT_THAT(domainError([&] { evaluate(x, std::nextafter(1.0, 2.0)); }),
              HasSubstr("outside the domain"));
  EXPECT_THAT(domainError([&] { evaluate(x, -1e-300); }), HasSubstr("evaluate"));
  EXPECT_EQ(domainError([&] { evaluate(x, 1.0); }), "no exception");
}

TEST(TaylorModelErrors, InvOfModelReachingZero) {
  const auto x = Rigorous5::identity(Interval(-1.0, 1.0));
  EXPECT_THAT(domainError([&] { inv(x); }), HasSubstr("inv of a model"));
  EXPECT_THAT(domainError([&] { inv(Rigorous5::identity(Interval(0.0, 1.0))); }),
              HasSubstr("contains 0"));
  EXPECT_THAT(domainError([&] { 1.0 / x; }), HasSubstr("inv"));
  EXPECT_THAT(domainError([&] { x / x; }), HasSubstr("inv"));
  EXPECT_THAT(domainError([&] { pow(x, -2); }), HasSubstr("inv"));
  EXPECT_THAT(domainError([&] { inv(Rigorous5(0.0)); }), HasSubstr("inv"));
}

TEST(TaylorModelErrors, LogOfModelReachingZero) {
  EXPECT_THAT(domainError([] { log(Rigorous5::identity(Interval(0.0, 1.0))); }),
              HasSubstr("log of a model"));
  EXPECT_THAT(domainError([] { log(Rigorous5::identity(Interval(-2.0, -1.0))); }),
              HasSubstr("not positive"));
}

TEST(TaylorModelErrors, SqrtOfModelReachingZero) {
  EXPECT_THAT(domainError([] { sqrt(Rigorous5::identity(Interval(-1.0, 1.0))); }),
              HasSubstr("sqrt of a model"));
  EXPECT_THAT(domainError([] { sqrt(Rigorous5(-1.0)); }), HasSubstr("sqrt"));
}

TEST(TaylorModelErrors, DivisionByZeroDoubleOrInterval) {
  const auto x = Rigorous5::identity(Interval(0.0, 1.0));
  EXPECT_THAT(domainError([&] { x / 0.0; }), HasSubstr("division by the double 0"));
  EXPECT_THAT(domainError([&] { x / Interval(-1.0, 1.0); }), HasSubstr("division"));
}

TEST(TaylorModelErrors, MixingDomains) {
  const auto x = Rigorous5::identity(Interval(0.0, 1.0));
  const auto y = Rigorous5::identity(Interval(0.0, 2.0));
  EXPECT_THAT(domainError([&] { x + y; }), HasSubstr("different time domains"));
  EXPECT_THAT(domainError([&] { x - y; }), HasSubstr("different time domains"));
  EXPECT_THAT(domainError([&] { x* y; }), HasSubstr("different time domains"));
  EXPECT_THAT(domainError([&] { exp(x) / (y + 2.0); }), HasSubstr("different time domains"));
  EXPECT_THAT(domainError([&] {
                Rigorous5 z = x;
                z += y;
              }),
              HasSubstr("different time domains"));
}

TEST(TaylorModelErrors, IntegralWithoutDomain) {
  EXPECT_THAT(domainError([] { integral(Rigorous5(2.0)); }), HasSubstr("integral"));
}

TEST(TaylorModelErrors, BadTimeDomain) {
  EXPECT_THAT(domainError([] { TimeDomain(Interval(1.0, 1.0)); }), HasSubstr("TimeDomain"));
  EXPECT_THAT(domainError([] { Rigorous5::identity(Interval(1.0)); }), HasSubstr("lower < upper"));
  EXPECT_THAT(domainError([] { TimeDomain(Interval(0.0, kInf)); }), HasSubstr("finite"));
  EXPECT_THAT(domainError([] { Rigorous5::identity(Interval::whole()); }), HasSubstr("TimeDomain"));
  EXPECT_THAT(domainError([] { Rigorous5::constant(1.0, Interval(-kInf, 0.0)); }),
              HasSubstr("TimeDomain"));
  EXPECT_THAT(domainError([] { TimeDomain(Interval(2.0, 1.0)); }), HasSubstr("empty"));
}

TEST(TaylorModelErrors, InverseFactorialOutOfRange) {
  EXPECT_THAT(domainError([] { inverseFactorial(65); }), HasSubstr("inverseFactorial"));
  EXPECT_THAT(domainError([] { inverseFactorial(-1); }), HasSubstr("inverseFactorial"));
}

}  // namespace
}  // namespace sipline::test
