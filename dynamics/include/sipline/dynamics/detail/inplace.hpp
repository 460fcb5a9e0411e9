// In-place building blocks of the algorithms (internal): out = ..., acc += ... with constant
// (double) coefficients, so that heavy Scalars (Taylor models, intervals, duals) are combined
// with compound assignments — no temporaries, no additions of structural zeros, no products by
// 0 or +-1. For plain floating point they are the dense expressions.
//
// Aliasing: `out` and `acc` must not alias an input of the same call unless stated.
#pragma once

#include <Eigen/Core>
#include <utility>

#include "sipline/dynamics/spatial.hpp"

namespace sipline::dynamics::detail {

// acc += c x
template <class S>
inline void addTerm(S& acc, double c, const S& x) {
  if constexpr (kCheapScalar<S>) {
    acc += c * x;
  } else {
    if (c == 0.0) return;
    if (c == 1.0) {
      acc += x;
    } else if (c == -1.0) {
      acc -= x;
    } else {
      acc += c * x;
    }
  }
}

// out = c x, for c != 0
template <class S>
inline void setTerm(S& out, double c, const S& x) {
  if (c == 1.0) {
    out = x;
  } else if (c == -1.0) {
    out = -x;
  } else {
    out = c * x;
  }
}

// out = c0 x0 + c1 x1 + c2 x2
template <class S>
inline void setLin3(S& out, double c0, const S& x0, double c1, const S& x1, double c2,
                    const S& x2) {
  if constexpr (kCheapScalar<S>) {
    out = c0 * x0 + c1 * x1 + c2 * x2;
  } else if (c0 != 0.0) {
    setTerm(out, c0, x0);
    addTerm(out, c1, x1);
    addTerm(out, c2, x2);
  } else if (c1 != 0.0) {
    setTerm(out, c1, x1);
    addTerm(out, c2, x2);
  } else if (c2 != 0.0) {
    setTerm(out, c2, x2);
  } else {
    out = S(0.0);
  }
}

// out = m x
template <class S>
inline void setConstMul(Vector3<S>& out, const Eigen::Matrix3d& m, const Vector3<S>& x) {
  for (int i = 0; i < 3; ++i) setLin3(out(i), m(i, 0), x.x(), m(i, 1), x.y(), m(i, 2), x.z());
}

// out = m^T x
template <class S>
inline void setConstMulT(Vector3<S>& out, const Eigen::Matrix3d& m, const Vector3<S>& x) {
  for (int i = 0; i < 3; ++i) setLin3(out(i), m(0, i), x.x(), m(1, i), x.y(), m(2, i), x.z());
}

// acc += m x
template <class S>
inline void addConstMul(Vector3<S>& acc, const Eigen::Matrix3d& m, const Vector3<S>& x) {
  for (int i = 0; i < 3; ++i) {
    for (int k = 0; k < 3; ++k) addTerm(acc(i), m(i, k), x(k));
  }
}

// m^T x for a constant m and x, written out: the constant vectors of the passes (a joint's
// translation and gravity in joint axes), per joint and call, inline.
inline Eigen::Vector3d constTransposeTimes(const Eigen::Matrix3d& m, const Eigen::Vector3d& x) {
  return Eigen::Vector3d(m(0, 0) * x.x() + m(1, 0) * x.y() + m(2, 0) * x.z(),
                         m(0, 1) * x.x() + m(1, 1) * x.y() + m(2, 1) * x.z(),
                         m(0, 2) * x.x() + m(1, 2) * x.y() + m(2, 2) * x.z());
}

// out = c x
template <class S>
inline void setScaled(Vector3<S>& out, double c, const Vector3<S>& x) {
  for (int i = 0; i < 3; ++i) out(i) = c * x(i);
}

// acc += a x b, with b constant.
template <class S>
inline void addCrossConst(Vector3<S>& acc, const Vector3<S>& a, const Eigen::Vector3d& b) {
  addTerm(acc.x(), b.z(), a.y());
  addTerm(acc.x(), -b.y(), a.z());
  addTerm(acc.y(), b.x(), a.z());
  addTerm(acc.y(), -b.z(), a.x());
  addTerm(acc.z(), b.y(), a.x());
  addTerm(acc.z(), -b.x(), a.y());
}

// acc += a x b, with a constant.
template <class S>
inline void addConstCross(Vector3<S>& acc, const Eigen::Vector3d& a, const Vector3<S>& b) {
  addTerm(acc.x(), a.y(), b.z());
  addTerm(acc.x(), -a.z(), b.y());
  addTerm(acc.y(), a.z(), b.x());
  addTerm(acc.y(), -a.x(), b.z());
  addTerm(acc.z(), a.x(), b.y());
  addTerm(acc.z(), -a.y(), b.x());
}

// x <- Rz(q)^T x = (c x + s y, -s x + c y, z), in place: 4 products.
template <class S>
inline void rotateZTransposed(Vector3<S>& x, const S& c, const S& s) {
  S nx = c * x.x();
  nx += s * x.y();
  x.y() *= c;
  x.y() -= s * x.x();
  x.x() = std::move(nx);
}

// x <- Rz(q) x = (c x - s y, s x + c y, z), in place: 4 products.
template <class S>
inline void rotateZ(Vector3<S>& x, const S& c, const S& s) {
  S nx = c * x.x();
  nx -= s * x.y();
  x.y() *= c;
  x.y() += s * x.x();
  x.x() = std::move(nx);
}

}  // namespace sipline::dynamics::detail
