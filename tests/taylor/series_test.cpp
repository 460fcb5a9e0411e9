// Tests of sipline::Series<N, T> (series.hpp): with T = double it is the polynomial part of
// TaylorModel<N, RemainderMode::none> (same coefficients, same derivative), its truncated
// arithmetic approximates the true function on [-1, 1] as the rigorous model says, and with a
// dual-number coefficient type the derivative parts are the derivatives of the coefficients with
// respect to a parameter (checked against central differences).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

#include "mpfr_reference.hpp"

namespace sipline::test {
namespace {

// A forward-mode dual number v + d eps (eps^2 = 0): the smallest coefficient type other than
// double that Series accepts.
struct Dual {
  double v = 0.0, d = 0.0;
  Dual() = default;
  explicit Dual(double value, double derivative = 0.0) : v(value), d(derivative) {}
  Dual& operator+=(const Dual& y) {
    v += y.v;
    d += y.d;
    return *this;
  }
  Dual& operator-=(const Dual& y) {
    v -= y.v;
    d -= y.d;
    return *this;
  }
  Dual& operator+=(double y) {
    v += y;
    return *this;
  }
  Dual& operator-=(double y) {
    v -= y;
    return *this;
  }
  Dual& operator*=(double y) {
    v *= y;
    d *= y;
    return *this;
  }
  Dual& operator/=(double y) {
    v /= y;
    d /= y;
    return *this;
  }
  Dual& operator*=(const Dual& y) { return *this = Dual(v * y.v, d * y.v + v * y.d); }
};
Dual operator*(const Dual& x, const Dual& y) { return Dual(x.v * y.v, x.d * y.v + x.v * y.d); }
Dual operator*(double x, Dual y) { return y *= x; }
Dual sin(const Dual& x) { return Dual(std::sin(x.v), std::cos(x.v) * x.d); }
Dual cos(const Dual& x) { return Dual(std::cos(x.v), -std::sin(x.v) * x.d); }

// The same formula for Series, TaylorModel and MPFR reals.
constexpr auto kFormula = [](const auto& x) {
  return sin(x) * cos(2.0 * x) - 0.5 * x * x + 3.0 * sin(x * 0.3 + 1.0) * x;
};

template <int N>
void checkSeriesMatchesTaylorModel() {
  using TMNone = TaylorModel<N, RemainderMode::none>;
  using TMRigorous = TaylorModel<N>;
  Rng rng(200 + N);
  for (int rep = 0; rep < 100; ++rep) {
    const Interval dom = randomDomain(rng, rep % 2 == 0 ? Width::narrow : Width::wide);
    const TMNone tm = kFormula(TMNone::identity(dom));
    const TMRigorous rig = kFormula(TMRigorous::identity(dom));
    const TimeDomain& d = tm.domain();
    const Series<N> series = kFormula(Series<N>::time(d.center(), d.halfWidth()));
    double scale = 1.0;
    for (double c : tm.coefficients()) scale += std::fabs(c);
    const std::string what = "order " + std::to_string(N) + " on " + toString(dom);
    for (int k = 0; k <= N; ++k) {
      EXPECT_NEAR(series[k], tm.coefficient(k), 1e-13 * scale) << what << " k = " << k;
    }
    const Series<N> ds = series.derivative(d.halfWidth());
    const TMNone dtm = derivative(tm);
    for (int k = 0; k <= N; ++k) {
      EXPECT_NEAR(ds[k], dtm.coefficient(k), 1e-13 * scale * N / d.halfWidth())
          << what << " k = " << k;
    }
    // The truncated series is within the rigorous remainder (plus rounding) of the function.
    for (double t : samplePoints(rng, dom.lower(), dom.upper(), 16)) {
      const double s = std::clamp((t - d.center()) / d.halfWidth(), -1.0, 1.0);
      const Mp truth = kFormula(Mp(d.center()) + Mp(d.halfWidth()) * Mp(s));
      const double err = std::fabs((truth - Mp(series.evaluate(s))).toDouble());
      // (Series is the polynomial of mode none, which differs from the rigorous one by the
      // absorbed Lagrange midpoints: up to about width(R).)
      EXPECT_LE(err, mag(rig.remainder()) + width(rig.remainder()) + 1e-12 * scale)
          << what << " at s = " << s;
    }
  }
}

TEST(Series, MatchesThePolynomialPartOfTaylorModels) {
  checkSeriesMatchesTaylorModel<5>();
  checkSeriesMatchesTaylorModel<10>();
}

// With dual coefficients the derivative parts are d(coefficient)/d(parameter): here the
// parameter p enters as x = p + r s and as a factor.
TEST(Series, DualCoefficientsCarryParameterDerivatives) {
  constexpr int kN = 8;
  const double r = 0.3;
  const auto build = [r](const auto& p) {
    using T = std::decay_t<decltype(p)>;
    Series<kN, T> x(p);
    x[1] = T(r);
    return sin(x) * cos(x * 0.5) * p + x * x;
  };
  for (double p0 : {-1.2, 0.0, 0.4, 2.5}) {
    const Series<kN, Dual> dual = build(Dual(p0, 1.0));
    const double h = 1e-6;
    const Series<kN, double> plus = build(p0 + h), minus = build(p0 - h), value = build(p0);
    for (int k = 0; k <= kN; ++k) {
      EXPECT_NEAR(dual[k].v, value[k], 1e-15 * (1.0 + std::fabs(value[k]))) << p0 << " k = " << k;
      EXPECT_NEAR(dual[k].d, (plus[k] - minus[k]) / (2.0 * h), 1e-7) << p0 << " k = " << k;
    }
  }
}

}  // namespace
}  // namespace sipline::test
