// sipline::Series<N, T> — truncated power series of order N in the normalised time s in [-1, 1],
// with coefficients of any arithmetic type T (double, ceres::Jet<double, K>, ...).
//
// Series<N, double> is the polynomial part of TaylorModel<N, RemainderMode::none>: the same
// truncated arithmetic (products keep the terms of degree <= N; sin/cos compose their Taylor
// series around the constant coefficient). With T = ceres::Jet the same generic code yields the
// derivatives of every coefficient with respect to the parameters seeded in the Jets — how the
// optimiser gets its Jacobians (the remainder, which Series does not carry, is held constant).
// Like TaylorModel, the variable is s: a caller maps time t = center + halfWidth * s.
#pragma once

#include <array>
#include <cmath>
#include <type_traits>

namespace sipline {

template <int N, class T = double>
class Series {
  static_assert(N >= 0 && N <= 40, "Series order must be in [0, 40]");

 public:
  static constexpr int kOrder = N;
  using Coefficient = T;
  using Coefficients = std::array<T, N + 1>;

  // The constant 0.
  Series() { c_.fill(T(0.0)); }
  // The constant c (implicit, for generic code's Scalar(0), Scalar(1)).
  Series(double c) {  // NOLINT(google-explicit-constructor)
    c_.fill(T(0.0));
    c_[0] = T(c);
  }
  // The constant c of coefficient type T (for T other than double).
  template <class U = T, std::enable_if_t<!std::is_same_v<U, double>, int> = 0>
  explicit Series(const T& c) {
    c_.fill(T(0.0));
    c_[0] = c;
  }
  explicit Series(const Coefficients& c) : c_(c) {}

  // t = center + halfWidth * s.
  static Series time(double center, double half_width) {
    Series r(center);
    if constexpr (N >= 1) r.c_[1] = T(half_width);
    return r;
  }

  const Coefficients& coefficients() const { return c_; }
  Coefficients& coefficients() { return c_; }
  const T& operator[](int k) const { return c_[static_cast<std::size_t>(k)]; }
  T& operator[](int k) { return c_[static_cast<std::size_t>(k)]; }

  // Value at s (Horner).
  T evaluate(double s) const {
    T v = c_[N];
    for (int k = N - 1; k >= 0; --k) v = v * s + c_[k];
    return v;
  }
  // d/dt = (1 / halfWidth) d/ds; the top coefficient becomes 0.
  Series derivative(double half_width) const {
    Series r;
    for (int k = 1; k <= N; ++k) r.c_[k - 1] = c_[k] * (k / half_width);
    return r;
  }

  Series operator-() const {
    Series r;
    for (int k = 0; k <= N; ++k) r.c_[k] = -c_[k];
    return r;
  }
  const Series& operator+() const { return *this; }
  Series& operator+=(const Series& y) {
    for (int k = 0; k <= N; ++k) c_[k] += y.c_[k];
    return *this;
  }
  Series& operator-=(const Series& y) {
    for (int k = 0; k <= N; ++k) c_[k] -= y.c_[k];
    return *this;
  }
  Series& operator*=(const Series& y) { return *this = *this * y; }
  Series& operator+=(double y) {
    c_[0] += y;
    return *this;
  }
  Series& operator-=(double y) {
    c_[0] -= y;
    return *this;
  }
  Series& operator*=(double y) {
    for (auto& v : c_) v *= y;
    return *this;
  }
  Series& operator/=(double y) {
    for (auto& v : c_) v /= y;
    return *this;
  }

  // [x y]_{<= N}: the product truncated at degree N.
  friend Series operator*(const Series& x, const Series& y) {
    Series r;
    for (int i = 0; i <= N; ++i) {
      for (int j = 0; j <= N - i; ++j) r.c_[i + j] += x.c_[i] * y.c_[j];
    }
    return r;
  }
  friend Series operator+(Series x, const Series& y) { return x += y; }
  friend Series operator-(Series x, const Series& y) { return x -= y; }
  friend Series operator+(Series x, double y) { return x += y; }
  friend Series operator+(double x, Series y) { return y += x; }
  friend Series operator-(Series x, double y) { return x -= y; }
  friend Series operator-(double x, const Series& y) { return -y + x; }
  friend Series operator*(Series x, double y) { return x *= y; }
  friend Series operator*(double x, Series y) { return y *= x; }
  friend Series operator/(Series x, double y) { return x /= y; }

  // Mixed with the coefficient type (for T other than double).
  template <class U = T, std::enable_if_t<!std::is_same_v<U, double>, int> = 0>
  friend Series operator*(Series x, const T& y) {
    for (auto& v : x.c_) v *= y;
    return x;
  }
  template <class U = T, std::enable_if_t<!std::is_same_v<U, double>, int> = 0>
  friend Series operator*(const T& x, Series y) {
    for (auto& v : y.c_) v = x * v;
    return y;
  }
  template <class U = T, std::enable_if_t<!std::is_same_v<U, double>, int> = 0>
  friend Series operator+(Series x, const T& y) {
    x.c_[0] += y;
    return x;
  }
  template <class U = T, std::enable_if_t<!std::is_same_v<U, double>, int> = 0>
  friend Series operator+(const T& x, Series y) {
    y.c_[0] += x;
    return y;
  }
  template <class U = T, std::enable_if_t<!std::is_same_v<U, double>, int> = 0>
  friend Series operator-(Series x, const T& y) {
    x.c_[0] -= y;
    return x;
  }

  // sin(c0 + h) = sum_k sin^(k)(c0)/k! h^k, cos likewise, truncated at degree N; one set of
  // powers of h serves both.
  friend void sincos(const Series& x, Series* s, Series* c) {
    using std::cos;
    using std::sin;
    Series h = x;
    h.c_[0] = T(0.0);
    const T s0 = sin(x.c_[0]), c0 = cos(x.c_[0]);
    Series sr(0.0), cr(0.0);
    sr.c_[0] = s0;
    cr.c_[0] = c0;
    Series p = h;  // h^k
    double inv_fact = 1.0;
    for (int k = 1; k <= N; ++k) {
      inv_fact /= k;
      // sin^(k) = sin(. + k pi/2): s, c, -s, -c, ...
      const T& ds = (k % 4 == 0) ? s0 : (k % 4 == 1) ? c0 : (k % 4 == 2) ? s0 : c0;
      const double sign_s = (k % 4 == 2 || k % 4 == 3) ? -1.0 : 1.0;
      const T& dc = (k % 4 == 0) ? c0 : (k % 4 == 1) ? s0 : (k % 4 == 2) ? c0 : s0;
      const double sign_c = (k % 4 == 1 || k % 4 == 2) ? -1.0 : 1.0;
      for (int j = k; j <= N; ++j) {  // h^k starts at degree k
        sr.c_[j] += (sign_s * inv_fact) * ds * p.c_[j];
        cr.c_[j] += (sign_c * inv_fact) * dc * p.c_[j];
      }
      if (k < N) p = p * h;
    }
    if (s != nullptr) *s = sr;
    if (c != nullptr) *c = cr;
  }
  friend Series sin(const Series& x) {
    Series s;
    sincos(x, &s, nullptr);
    return s;
  }
  friend Series cos(const Series& x) {
    Series c;
    sincos(x, nullptr, &c);
    return c;
  }

 private:
  Coefficients c_;
};

}  // namespace sipline

#include <Eigen/Core>

namespace Eigen {
template <int N, class T>
struct NumTraits<sipline::Series<N, T>> : GenericNumTraits<double> {
  using Real = sipline::Series<N, T>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = N + 1,
    AddCost = N + 1,
    MulCost = (N + 1) * (N + 2) / 2
  };
  static Real epsilon() { return Real(1e-16); }
  static Real dummy_precision() { return Real(1e-12); }
  static Real highest() { return Real(1e300); }
  static Real lowest() { return Real(-1e300); }
  static int digits10() { return 15; }
};
template <int N, class T, typename BinaryOp>
struct ScalarBinaryOpTraits<sipline::Series<N, T>, double, BinaryOp> {
  using ReturnType = sipline::Series<N, T>;
};
template <int N, class T, typename BinaryOp>
struct ScalarBinaryOpTraits<double, sipline::Series<N, T>, BinaryOp> {
  using ReturnType = sipline::Series<N, T>;
};
}  // namespace Eigen
