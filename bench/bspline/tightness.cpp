// Tightness table: overestimation width(enclosure) / width(true range) - 1 of the Horner-like
// TaylorModel::bound() against Bernstein bounds at depths 0, 2, 4, 8, on TaylorModel<10>
// (rigorous) enclosures of test functions. The true range comes from dense long-double sampling
// (20001 points) refined by golden-section search around every sampled local extremum.
// Prints a Markdown table.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <sipline/bspline.hpp>

namespace {

constexpr int kN = 10;
using Tm = sipline::TaylorModel<kN>;
using Fn = std::function<long double(long double)>;

// [min, max] of f over [a, b].
std::pair<long double, long double> trueRange(const Fn& f, long double a, long double b) {
  const int n = 20000;
  std::vector<long double> v(n + 1);
  const auto at = [&](int i) { return a + (b - a) * i / n; };
  for (int i = 0; i <= n; ++i) v[i] = f(at(i));
  long double lo = std::min(v[0], v[n]), hi = std::max(v[0], v[n]);
  for (int i = 1; i < n; ++i) {
    lo = std::min(lo, v[i]);
    hi = std::max(hi, v[i]);
    for (int sign : {1, -1}) {
      if (!(sign * v[i] >= sign * v[i - 1] && sign * v[i] >= sign * v[i + 1])) continue;
      long double l = at(i - 1), r = at(i + 1);
      for (int it = 0; it < 100; ++it) {
        const long double m1 = l + (r - l) * 0.381966L, m2 = r - (r - l) * 0.381966L;
        if (sign * f(m1) < sign * f(m2))
          l = m1;
        else
          r = m2;
      }
      const long double e = f(0.5L * (l + r));
      lo = std::min(lo, e);
      hi = std::max(hi, e);
    }
  }
  return {lo, hi};
}

struct Row {
  std::string name;
  std::vector<double> over;  // bound(), B0, B2, B4, B8
};

template <class Model>
std::vector<double> overestimation(const Model& tm,
                                   const std::pair<long double, long double>& range) {
  const double true_width = static_cast<double>(range.second - range.first);
  std::vector<double> r;
  r.push_back(sipline::width(tm.bound()) / true_width - 1.0);
  for (int depth : {0, 2, 4, 8}) {
    r.push_back(sipline::width(sipline::bernsteinBound(tm, depth)) / true_width - 1.0);
  }
  return r;
}

Row functionRow(const std::string& name, const std::function<Tm(const Tm&)>& model, const Fn& f,
                double a, double b) {
  const Tm t = Tm::identity(sipline::Interval(a, b));
  return {name, overestimation(model(t), trueRange(f, a, b))};
}

// Evaluates a model's polynomial part at t in long double (the span polynomials' true values up
// to the rounding of their coefficients, far below the overestimations measured).
long double polynomialAt(const Tm& tm, long double t) {
  const long double s = (t - tm.domain().center()) / tm.domain().halfWidth();
  long double v = 0.0L;
  for (int k = kN; k >= 0; --k) v = v * s + tm.coefficient(k);
  return v;
}

}  // namespace

int main() {
  using sipline::Interval;
  std::vector<Row> rows;
  {  // Makino's example at its own degree: Bernstein coefficients 1, 1, 1, 1, 0.8, 1.
    const auto x = sipline::TaylorModel<5>::identity(Interval(0.0, 1.0));
    rows.push_back(
        {"Makino 1 - x^4 + x^5 on [0, 1], TaylorModel<5>",
         overestimation(
             1.0 - pow(x, 4) + pow(x, 5),
             trueRange([](long double v) { return 1.0L - std::pow(v, 4) + std::pow(v, 5); }, 0.0L,
                       1.0L))});
  }
  rows.push_back(functionRow(
      "Makino 1 - x^4 + x^5 on [0, 1]", [](const Tm& x) { return 1.0 - pow(x, 4) + pow(x, 5); },
      [](long double x) { return 1.0L - std::pow(x, 4) + std::pow(x, 5); }, 0.0, 1.0));
  rows.push_back(functionRow(
      "0.1 x^3 - 0.5 x^2 + 1 on [0, 6]",
      [](const Tm& x) { return 0.1 * pow(x, 3) - 0.5 * x * x + 1.0; },
      [](long double x) { return 0.1L * x * x * x - 0.5L * x * x + 1.0L; }, 0.0, 6.0));
  for (double w : {1.0, 0.1, 0.01}) {
    rows.push_back(functionRow(
        "sin(3t) exp(t) on [0, " + std::to_string(w).substr(0, 4) + "]",
        [](const Tm& t) { return sin(3.0 * t) * exp(t); },
        [](long double t) { return std::sin(3.0L * t) * std::exp(t); }, 0.0, w));
  }
  // A torque-like mix: gravity and Coriolis-like products of sin/cos of a joint polynomial.
  const auto q_of = [](const auto& t) { return 0.3 + 0.8 * t - 0.5 * t * t + 0.2 * t * t * t; };
  rows.push_back(functionRow(
      "torque-like: 2.5 cos q + 0.4 sin q cos 2q + 0.3 sin 2t cos t, t in [0, 0.5]",
      [&](const Tm& t) {
        const Tm q = q_of(t);
        return 2.5 * cos(q) + 0.4 * sin(q) * cos(2.0 * q) + 0.3 * sin(2.0 * t) * cos(t);
      },
      [&](long double t) {
        const long double q = q_of(t);
        return 2.5L * std::cos(q) + 0.4L * std::sin(q) * std::cos(2.0L * q) +
               0.3L * std::sin(2.0L * t) * std::cos(t);
      },
      0.0, 0.5));

  // Random span polynomials: q and q'' of a random quintic spline (14 points, T = 2 s), every
  // span and joint; the row is the median over the 10 spans x 3 joints.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::MatrixXd p(3, 14);
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 14; ++i) p(j, i) = unit(rng);
  const sipline::BSpline s(5, p);
  for (int d : {0, 2}) {
    std::vector<std::vector<double>> all;
    for (int span = 0; span < s.numSpans(); ++span) {
      const auto m = sipline::spanModels<kN>(s, span, 2.0);
      for (int j = 0; j < 3; ++j) {
        const Tm& tm = d == 0 ? m.q[j] : m.a[j];
        all.push_back(
            overestimation(tm, trueRange([&](long double t) { return polynomialAt(tm, t); },
                                         tm.domain().lower(), tm.domain().upper())));
      }
    }
    std::vector<double> med;
    for (std::size_t c = 0; c < all[0].size(); ++c) {
      std::vector<double> col;
      for (const auto& r : all) col.push_back(r[c]);
      std::nth_element(col.begin(), col.begin() + col.size() / 2, col.end());
      med.push_back(col[col.size() / 2]);
    }
    rows.push_back({d == 0 ? "random span polynomials q (median of 30)"
                           : "random span polynomials q'' (median of 30)",
                    med});
  }

  std::printf(
      "| function (TaylorModel<%d> unless stated, rigorous) | bound() | Bernstein d=0 | d=2 | d=4 "
      "| d=8 |\n",
      kN);
  std::printf("|---|---|---|---|---|---|\n");
  for (const auto& r : rows) {
    std::printf("| %s |", r.name.c_str());
    for (double v : r.over) std::printf(" %.3g |", v);
    std::printf("\n");
  }
  return 0;
}
