// sipline::Dual<T>: a dual number over any Scalar, carrying one time derivative through the
// Scalar-generic algorithms (dtau/dt for maximum-variation constraints).
//
//   x = value + tangent e,  e^2 = 0,
// so f(x) = f(value) + f'(value) tangent e for every smooth f. Feeding rnea with
// q = (q, q'), v = (q', q''), a = (q'', q''') gives tau = (tau, dtau/dt): the tangent is the exact
// time derivative of the torque, computed in the same Scalar as the value (a rigorous Taylor
// model of dtau/dt when T is a rigorous TaylorModel), not the derivative of tau's polynomial.
//
// Operations follow Ceres' jet.h: a plain struct with free functions, each with its rule.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <type_traits>
#include <utility>

#include "sipline/dynamics/fwd.hpp"
#include "sipline/dynamics/spatial.hpp"

namespace sipline {

namespace dynamics::detail {
// sin and cos of x together: uses the Scalar's own `sincos(x, &s, &c)` when argument-dependent
// lookup finds one (TaylorModel and Dual provide it: about the cost of one of them), otherwise
// sin and cos. Nothing here branches on a value.
template <class S>
inline void sinCos(const S& x, S& s, S& c) {
  if constexpr (requires(const S& y, S* ps, S* pc) { sincos(y, ps, pc); }) {
    sincos(x, &s, &c);
  } else {
    using std::cos;
    using std::sin;
    s = sin(x);
    c = cos(x);
  }
}
}  // namespace dynamics::detail

template <class T>
struct Dual {
  T value;
  T tangent;

  // The constant c (tangent 0). Implicit, so generic code can write Scalar(0) and mix doubles.
  Dual(double c = 0.0) : value(c), tangent(0.0) {}  // NOLINT(google-explicit-constructor)
  Dual(T v, T t) : value(std::move(v)), tangent(std::move(t)) {}

  Dual& operator+=(const Dual& y) {
    value += y.value;
    tangent += y.tangent;
    return *this;
  }
  Dual& operator-=(const Dual& y) {
    value -= y.value;
    tangent -= y.tangent;
    return *this;
  }
  // (a + a' e)(b + b' e) = ab + (a b' + a' b) e
  Dual& operator*=(const Dual& y) {
    tangent = value * y.tangent + tangent * y.value;
    value *= y.value;
    return *this;
  }
  Dual& operator+=(double y) {
    value += y;
    return *this;
  }
  Dual& operator-=(double y) {
    value -= y;
    return *this;
  }
  Dual& operator*=(double y) {
    value *= y;
    tangent *= y;
    return *this;
  }
  Dual& operator/=(double y) {
    value /= y;
    tangent /= y;
    return *this;
  }
};

// -(a + a' e) = -a - a' e
template <class T>
Dual<T> operator-(const Dual<T>& x) {
  return Dual<T>(-x.value, -x.tangent);
}
template <class T>
const Dual<T>& operator+(const Dual<T>& x) {
  return x;
}
// (a + a' e) + (b + b' e) = (a + b) + (a' + b') e
template <class T>
Dual<T> operator+(const Dual<T>& x, const Dual<T>& y) {
  return Dual<T>(x.value + y.value, x.tangent + y.tangent);
}
// (a + a' e) - (b + b' e) = (a - b) + (a' - b') e
template <class T>
Dual<T> operator-(const Dual<T>& x, const Dual<T>& y) {
  return Dual<T>(x.value - y.value, x.tangent - y.tangent);
}
// (a + a' e)(b + b' e) = ab + (a b' + a' b) e
template <class T>
Dual<T> operator*(const Dual<T>& x, const Dual<T>& y) {
  return Dual<T>(x.value * y.value, x.value * y.tangent + x.tangent * y.value);
}
// c (a + a' e) = ca + c a' e, and the same on the right.
template <class T>
Dual<T> operator*(double c, const Dual<T>& x) {
  return Dual<T>(c * x.value, c * x.tangent);
}
template <class T>
Dual<T> operator*(const Dual<T>& x, double c) {
  return Dual<T>(x.value * c, x.tangent * c);
}
// (a + a' e) / c = a/c + (a'/c) e
template <class T>
Dual<T> operator/(const Dual<T>& x, double c) {
  return Dual<T>(x.value / c, x.tangent / c);
}
// (a + a' e) / (b + b' e) = a/b + (a' b - a b') / b^2 e  (needs T division; not used by the
// core algorithms, only by zmp()).
template <class T>
Dual<T> operator/(const Dual<T>& x, const Dual<T>& y) {
  const T r = x.value / y.value;
  return Dual<T>(r, (x.tangent - r * y.tangent) / y.value);
}
// c +- (a + a' e) and (a + a' e) +- c change the value only.
template <class T>
Dual<T> operator+(const Dual<T>& x, double c) {
  return Dual<T>(x.value + c, x.tangent);
}
template <class T>
Dual<T> operator+(double c, const Dual<T>& x) {
  return Dual<T>(c + x.value, x.tangent);
}
template <class T>
Dual<T> operator-(const Dual<T>& x, double c) {
  return Dual<T>(x.value - c, x.tangent);
}
template <class T>
Dual<T> operator-(double c, const Dual<T>& x) {
  return Dual<T>(c - x.value, -x.tangent);
}

// sin(a + a' e) = sin(a) + cos(a) a' e
template <class T>
Dual<T> sin(const Dual<T>& x) {
  T s(0.0), c(0.0);
  dynamics::detail::sinCos(x.value, s, c);
  return Dual<T>(std::move(s), c * x.tangent);
}
// cos(a + a' e) = cos(a) - sin(a) a' e
template <class T>
Dual<T> cos(const Dual<T>& x) {
  T s(0.0), c(0.0);
  dynamics::detail::sinCos(x.value, s, c);
  return Dual<T>(std::move(c), -(s * x.tangent));
}
// Both at once: one sin/cos pair of the value.
template <class T>
void sincos(const Dual<T>& x, Dual<T>* s, Dual<T>* c) {
  T sv(0.0), cv(0.0);
  dynamics::detail::sinCos(x.value, sv, cv);
  T st = cv * x.tangent;
  T ct = -(sv * x.tangent);
  *s = Dual<T>(std::move(sv), std::move(st));
  *c = Dual<T>(std::move(cv), std::move(ct));
}

// The value and tangent parts of a vector of duals.
template <class T>
VectorX<T> values(const VectorX<Dual<T>>& x);
template <class T>
VectorX<T> tangents(const VectorX<Dual<T>>& x);

template <class T>
VectorX<T> values(const VectorX<Dual<T>>& x) {
  VectorX<T> r(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) r(i) = x(i).value;
  return r;
}
template <class T>
VectorX<T> tangents(const VectorX<Dual<T>>& x) {
  VectorX<T> r(x.size());
  for (Eigen::Index i = 0; i < x.size(); ++i) r(i) = x(i).tangent;
  return r;
}

}  // namespace sipline

namespace Eigen {
// Dual<T> as an Eigen matrix scalar (storage and coefficient-wise arithmetic).
template <class T>
struct NumTraits<sipline::Dual<T>> {
  using Real = sipline::Dual<T>;
  using NonInteger = sipline::Dual<T>;
  using Nested = sipline::Dual<T>;
  using Literal = sipline::Dual<T>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2 * NumTraits<T>::ReadCost,
    AddCost = 2 * NumTraits<T>::AddCost,
    MulCost = 3 * NumTraits<T>::MulCost + NumTraits<T>::AddCost
  };
  static inline Real epsilon() { return Real(NumTraits<T>::epsilon(), T(0.0)); }
  static inline Real dummy_precision() { return Real(NumTraits<T>::dummy_precision(), T(0.0)); }
  static inline int digits10() { return NumTraits<T>::digits10(); }
};
}  // namespace Eigen
