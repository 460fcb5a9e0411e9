// Tightness of multivariate Taylor models against the natural interval extension on classic
// two-variable test functions (after Makino and Berz's benchmarks): the overestimation
// width(enclosure) / width(true range) - 1 of each range enclosure over a box — the natural
// interval extension, TaylorModelN::bound() (cheap) and the tensor Bernstein bound at depths 0
// and 8 (bernstein_n.hpp). The true range is
// estimated from below by a 401 x 401 grid in long double, so each figure is an upper bound of
// the overestimation. Prints a Markdown table.
#include <sipline/bspline/bernstein_n.hpp>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace {

using sipline::BoxDomain;
using sipline::Interval;
using sipline::TaylorModelN;
using std::cos;  // long double; sipline's overloads by argument-dependent lookup
using std::exp;
using std::sin;
long double square(long double v) { return v * v; }

// One generic expression per function, for Interval, TaylorModelN and long double. Squares are
// square(), the dependency-free interval square, not d * d.
struct Rosenbrock {
  static constexpr const char* kName = "Rosenbrock 100 (y - x^2)^2 + (1 - x)^2";
  template <class T>
  static T f(const T& x, const T& y) {
    const T d = y - x * x;
    const T e = 1.0 - x;
    return 100.0 * square(d) + square(e);
  }
};

struct Shekel {
  static constexpr const char* kName = "Shekel-like -sum_i 1 / ((x - a_i)^2 + (y - b_i)^2 + c_i)";
  template <class T>
  static T f(const T& x, const T& y) {
    constexpr double a[3] = {0.25, 0.75, 0.5}, b[3] = {0.3, 0.6, 0.9}, c[3] = {0.6, 0.7, 0.8};
    T s = 0.0 * x;
    for (int i = 0; i < 3; ++i) {
      const T dx = x - a[i], dy = y - b[i];
      s = s - 1.0 / (square(dx) + square(dy) + c[i]);
    }
    return s;
  }
};

struct Trig {
  static constexpr const char* kName = "sin(x + y) cos(x y) + exp(x - y)";
  template <class T>
  static T f(const T& x, const T& y) {
    return sin(x + y) * cos(x * y) + exp(x - y);
  }
};

template <class F>
double trueWidth(double x0, double y0, double w) {
  long double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i <= 400; ++i) {
    for (int j = 0; j <= 400; ++j) {
      const long double x = x0 + w * i / 400.0L, y = y0 + w * j / 400.0L;
      const long double v = F::template f<long double>(x, y);
      lo = std::fmin(lo, v);
      hi = std::fmax(hi, v);
    }
  }
  return static_cast<double>(hi - lo);
}

// The width of bound(): c0 plus the coefficients' magnitudes (evaluate() on the whole box, the
// monomials' natural interval extension, gives the same: every power of s_i is within [-1, 1]).
struct Widths {
  double cheap, bernstein0, bernstein8;
};
template <int N, class F>
Widths tmWidths(const BoxDomain<2>& box) {
  using T = TaylorModelN<N, 2>;
  const T r = F::template f<T>(T::variable(0, box), T::variable(1, box));
  return {width(r.bound()), width(sipline::bernsteinBound(r, 0)),
          width(sipline::bernsteinBound(r, 8))};
}

template <class F>
void row(double x0, double y0, double w) {
  const Interval X(x0, x0 + w), Y(y0, y0 + w);
  const BoxDomain<2> box({X, Y});
  const double truth = trueWidth<F>(x0, y0, w);
  const double natural = width(F::template f<Interval>(X, Y));
  const Widths t5 = tmWidths<5, F>(box), t10 = tmWidths<10, F>(box);
  const auto o = [truth](double enclosure) { return enclosure / truth - 1.0; };
  std::printf(
      "| %s | [%g, %g] x [%g, %g] | %.3g | %.3g | %.3g / %.3g / %.3g | %.3g / %.3g / %.3g |\n",
      F::kName, x0, x0 + w, y0, y0 + w, truth, o(natural), o(t5.cheap), o(t5.bernstein0),
      o(t5.bernstein8), o(t10.cheap), o(t10.bernstein0), o(t10.bernstein8));
}

template <class F>
void rows() {
  row<F>(0.0, 0.0, 1.0);
  row<F>(0.45, 0.45, 0.1);
}

}  // namespace

int main() {
  std::printf(
      "| function | box | true width (grid) | natural interval | N=5: bound() / Bernstein d=0 / "
      "d=8 | N=10: bound() / Bernstein d=0 / d=8 |\n");
  std::printf("|---|---|---|---|---|---|\n");
  rows<Rosenbrock>();
  rows<Shekel>();
  rows<Trig>();
  return 0;
}
