// Spatial algebra of the dynamics layer: rigid placements, motion and force vectors and rigid-body
// inertias as small structs on Eigen fixed-size matrices, and the mixed constant/variable
// products that the algorithms are built from.
//
// Scalar genericity. The templates here work for any Scalar that has + - * (and the compound
// assignments), products and quotients with double, and a constructor from double: double,
// ceres::Jet, sipline::Interval, sipline::TaylorModel<N> and sipline::Dual<...> of those. Nothing
// branches on a Scalar's value. Eigen expressions never mix double and Scalar: a constant (double)
// matrix applied to a Scalar vector is written out by hand (dynamics::detail::constMul and
// friends), so it costs double x Scalar products only. For Scalars other than plain floating point,
// zero coefficients are skipped and coefficients +-1 cost an addition: the constant rotations of
// URDF models are mostly 0 and +-1, and a TaylorModel product with a double costs about as much as
// an addition.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <type_traits>
#include <utility>

#include "sipline/dynamics/fwd.hpp"

namespace sipline {

template <class S>
using Vector3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Matrix3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;

// Spatial motion vector (a twist or its time derivative): angular velocity w [rad/s] and the
// linear velocity v [m/s] of a reference point, both expressed in the axes of one frame. Which
// frame and which point is stated by every function that returns one. For accelerations the
// linear part is the classical acceleration of the point (d/dt of its velocity), not the spatial
// acceleration of Featherstone's notation.
template <class Scalar>
struct Motion {
  Vector3<Scalar> angular;
  Vector3<Scalar> linear;
};

// Spatial force (wrench): force f [N] and moment n [N m] about a reference point, both expressed
// in the axes of one frame (stated by the function that returns it). Also used for momenta:
// linear momentum [kg m/s] and angular momentum [kg m^2/s].
template <class Scalar>
struct Force {
  Vector3<Scalar> linear;
  Vector3<Scalar> angular;
};

// Rigid placement (pose) of a frame B in a frame A:
//   p_A = R p_B + t,
// with R the rotation whose columns are B's axes in A, and t the origin of B in A [m].
template <class Scalar>
struct Placement {
  Matrix3<Scalar> rotation;
  Vector3<Scalar> translation;

  static Placement identity();
};

// Inertia of a rigid body (double only: models are double).
//   mass m [kg], centre of mass c [m] in the body frame, rotational inertia I_c [kg m^2] about
//   the centre of mass in the body-frame axes. About the frame origin:
//   I_o = I_c + m (|c|^2 1 - c c^T).
struct Inertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();

  // Rotational inertia about the frame origin, I_o above.
  Eigen::Matrix3d aboutOrigin() const;
  // The inertia of the union of two bodies given in the same frame (parallel-axis theorem).
  Inertia operator+(const Inertia& other) const;
  // This inertia, given in frame B, expressed in frame A, where `b_in_a` places B in A.
  Inertia expressedIn(const Placement<double>& b_in_a) const;
};

// ---- Placement algebra. Scalar placements compose with constant (double) ones without
// promoting the constant to Scalar. ----

// a * b: the placement of C in A from B in A (a) and C in B (b).
template <class S>
Placement<S> operator*(const Placement<S>& a, const Placement<S>& b);
template <class S>
requires(!std::is_same_v<S, double>) Placement<S>
operator*(const Placement<S>& a, const Placement<double>& b);
template <class S>
requires(!std::is_same_v<S, double>) Placement<S>
operator*(const Placement<double>& a, const Placement<S>& b);

// The placement of A in B from the placement of B in A: (R^T, -R^T t).
template <class S>
Placement<S> inverse(const Placement<S>& m);

// inverse(a) * b without forming the inverse: the placement of C in B from B in A and C in A.
template <class S>
Placement<S> relativePlacement(const Placement<S>& a, const Placement<S>& b);

// The point p given in B, expressed in A: R p + t.
template <class S>
Vector3<S> act(const Placement<S>& m, const Vector3<S>& p);

// A wrench given in frame B (about B's origin), expressed in frame A (about A's origin), where
// `m` places B in A: f_A = R f_B, n_A = R n_B + t x f_A. `m` may be double or Scalar.
template <class P, class S>
Force<S> act(const Placement<P>& m, const Force<S>& f);

// A wrench given in frame A (about A's origin), expressed in frame B (about B's origin), where
// `m` places B in A: f_B = R^T f_A, n_B = R^T (n_A - t x f_A). `m` may be double or Scalar.
template <class P, class S>
Force<S> actInv(const Placement<P>& m, const Force<S>& f);

// The constant placement converted to Scalar (for code that needs a Scalar placement).
template <class S>
Placement<S> castPlacement(const Placement<double>& m);

namespace dynamics::detail {

// Plain floating point: dense products, no tests on coefficients.
template <class S>
inline constexpr bool kPlainScalar = std::is_floating_point_v<S>;

// Scalars whose operations cost a few flops: plain floating point and Dual over it. The scalar
// helpers (lin2..4, addTerm, setLin3) compute c x for every constant c instead of testing c for
// 0 and +-1, which costs them more than it saves (the same results for finite values: 0 x,
// 1 x and -1 x are exact). Dense Eigen products stay kPlainScalar's.
template <class S>
inline constexpr bool kCheapScalar = kPlainScalar<S>;
template <class T>
inline constexpr bool kCheapScalar<Dual<T>> = kPlainScalar<T>;

// sum_k c_k x_k with constant coefficients c_k, for a non-plain Scalar: zero terms are skipped,
// +-1 terms cost an addition. Empty sums are Scalar(0).
template <class S>
class LinearCombination {
 public:
  void add(double c, const S& x) {
    if (c == 0.0) return;
    if (!sum_) {
      if (c == 1.0) {
        sum_.emplace(x);
      } else if (c == -1.0) {
        sum_.emplace(-x);
      } else {
        sum_.emplace(c * x);
      }
    } else if (c == 1.0) {
      *sum_ += x;
    } else if (c == -1.0) {
      *sum_ -= x;
    } else {
      *sum_ += c * x;
    }
  }
  S result() && { return sum_ ? std::move(*sum_) : S(0.0); }

 private:
  std::optional<S> sum_;
};

// c0 x0 + c1 x1
template <class S>
inline S lin2(double c0, const S& x0, double c1, const S& x1) {
  if constexpr (kPlainScalar<S>) {
    return c0 * x0 + c1 * x1;
  } else {
    LinearCombination<S> r;
    r.add(c0, x0);
    r.add(c1, x1);
    return std::move(r).result();
  }
}

// c0 x0 + c1 x1 + c2 x2
template <class S>
inline S lin3(double c0, const S& x0, double c1, const S& x1, double c2, const S& x2) {
  if constexpr (kPlainScalar<S>) {
    return c0 * x0 + c1 * x1 + c2 * x2;
  } else {
    LinearCombination<S> r;
    r.add(c0, x0);
    r.add(c1, x1);
    r.add(c2, x2);
    return std::move(r).result();
  }
}

// c0 x0 + c1 x1 + c2 x2 + c3 x3
template <class S>
inline S lin4(double c0, const S& x0, double c1, const S& x1, double c2, const S& x2, double c3,
              const S& x3) {
  if constexpr (kPlainScalar<S>) {
    return c0 * x0 + c1 * x1 + c2 * x2 + c3 * x3;
  } else {
    LinearCombination<S> r;
    r.add(c0, x0);
    r.add(c1, x1);
    r.add(c2, x2);
    r.add(c3, x3);
    return std::move(r).result();
  }
}

template <class S>
inline Vector3<S> zero3() {
  return Vector3<S>(S(0.0), S(0.0), S(0.0));
}

template <class S>
inline Vector3<S> constant3(const Eigen::Vector3d& c) {
  return Vector3<S>(S(c.x()), S(c.y()), S(c.z()));
}

// m x, with m constant.
template <class S>
inline Vector3<S> constMul(const Eigen::Matrix3d& m, const Vector3<S>& x) {
  return Vector3<S>(lin3(m(0, 0), x.x(), m(0, 1), x.y(), m(0, 2), x.z()),
                    lin3(m(1, 0), x.x(), m(1, 1), x.y(), m(1, 2), x.z()),
                    lin3(m(2, 0), x.x(), m(2, 1), x.y(), m(2, 2), x.z()));
}

// m^T x, with m constant.
template <class S>
inline Vector3<S> constMulT(const Eigen::Matrix3d& m, const Vector3<S>& x) {
  return Vector3<S>(lin3(m(0, 0), x.x(), m(1, 0), x.y(), m(2, 0), x.z()),
                    lin3(m(0, 1), x.x(), m(1, 1), x.y(), m(2, 1), x.z()),
                    lin3(m(0, 2), x.x(), m(1, 2), x.y(), m(2, 2), x.z()));
}

// a x b, with b constant.
template <class S>
inline Vector3<S> crossConst(const Vector3<S>& a, const Eigen::Vector3d& b) {
  return Vector3<S>(lin2(b.z(), a.y(), -b.y(), a.z()), lin2(b.x(), a.z(), -b.z(), a.x()),
                    lin2(b.y(), a.x(), -b.x(), a.y()));
}

// a x b, with a constant.
template <class S>
inline Vector3<S> constCross(const Eigen::Vector3d& a, const Vector3<S>& b) {
  return Vector3<S>(lin2(a.y(), b.z(), -a.z(), b.y()), lin2(a.z(), b.x(), -a.x(), b.z()),
                    lin2(a.x(), b.y(), -a.y(), b.x()));
}

// c x, with c constant.
template <class S>
inline Vector3<S> constScale(double c, const Vector3<S>& x) {
  return Vector3<S>(c * x.x(), c * x.y(), c * x.z());
}

// a x b (Scalar x Scalar: 6 products).
template <class S>
inline Vector3<S> cross(const Vector3<S>& a, const Vector3<S>& b) {
  return Vector3<S>(a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
                    a.x() * b.y() - a.y() * b.x());
}

// m x (Scalar x Scalar: 9 products).
template <class S>
inline Vector3<S> mul(const Matrix3<S>& m, const Vector3<S>& x) {
  return Vector3<S>(m(0, 0) * x.x() + m(0, 1) * x.y() + m(0, 2) * x.z(),
                    m(1, 0) * x.x() + m(1, 1) * x.y() + m(1, 2) * x.z(),
                    m(2, 0) * x.x() + m(2, 1) * x.y() + m(2, 2) * x.z());
}

// m^T x (Scalar x Scalar: 9 products).
template <class S>
inline Vector3<S> mulT(const Matrix3<S>& m, const Vector3<S>& x) {
  return Vector3<S>(m(0, 0) * x.x() + m(1, 0) * x.y() + m(2, 0) * x.z(),
                    m(0, 1) * x.x() + m(1, 1) * x.y() + m(2, 1) * x.z(),
                    m(0, 2) * x.x() + m(1, 2) * x.y() + m(2, 2) * x.z());
}

// m x for a constant or Scalar m.
template <class P, class S>
inline Vector3<S> anyMul(const Matrix3<P>& m, const Vector3<S>& x) {
  if constexpr (std::is_same_v<P, S>) {
    return mul(m, x);
  } else {
    static_assert(std::is_same_v<P, double>, "placements are double or Scalar");
    return constMul(m, x);
  }
}

template <class P, class S>
inline Vector3<S> anyMulT(const Matrix3<P>& m, const Vector3<S>& x) {
  if constexpr (std::is_same_v<P, S>) {
    return mulT(m, x);
  } else {
    static_assert(std::is_same_v<P, double>, "placements are double or Scalar");
    return constMulT(m, x);
  }
}

template <class P, class S>
inline Vector3<S> anyCross(const Vector3<P>& a, const Vector3<S>& b) {
  if constexpr (std::is_same_v<P, S>) {
    return cross(a, b);
  } else {
    static_assert(std::is_same_v<P, double>, "placements are double or Scalar");
    return constCross(a, b);
  }
}

// Scalar matrix times constant matrix: m c.
template <class S>
inline Matrix3<S> mulConst(const Matrix3<S>& m, const Eigen::Matrix3d& c) {
  Matrix3<S> r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r(i, j) = lin3(c(0, j), m(i, 0), c(1, j), m(i, 1), c(2, j), m(i, 2));
    }
  }
  return r;
}

// Constant matrix times Scalar matrix: c m.
template <class S>
inline Matrix3<S> constMulMatrix(const Eigen::Matrix3d& c, const Matrix3<S>& m) {
  Matrix3<S> r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r(i, j) = lin3(c(i, 0), m(0, j), c(i, 1), m(1, j), c(i, 2), m(2, j));
    }
  }
  return r;
}

}  // namespace dynamics::detail

// ---- definitions ----

template <class Scalar>
Placement<Scalar> Placement<Scalar>::identity() {
  Placement m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m.rotation(i, j) = Scalar(i == j ? 1.0 : 0.0);
    m.translation(i) = Scalar(0.0);
  }
  return m;
}

template <class S>
Placement<S> operator*(const Placement<S>& a, const Placement<S>& b) {
  Placement<S> r;
  for (int j = 0; j < 3; ++j) {
    const Vector3<S> col = b.rotation.col(j);
    r.rotation.col(j) = dynamics::detail::anyMul(a.rotation, col);
  }
  r.translation = dynamics::detail::anyMul(a.rotation, b.translation) + a.translation;
  return r;
}

template <class S>
requires(!std::is_same_v<S, double>) Placement<S>
operator*(const Placement<S>& a, const Placement<double>& b) {
  Placement<S> r;
  r.rotation = dynamics::detail::mulConst(a.rotation, b.rotation);
  Vector3<S> t;
  for (int i = 0; i < 3; ++i) {
    t(i) = dynamics::detail::lin3(b.translation.x(), a.rotation(i, 0), b.translation.y(),
                                  a.rotation(i, 1), b.translation.z(), a.rotation(i, 2));
  }
  r.translation = t + a.translation;
  return r;
}

template <class S>
requires(!std::is_same_v<S, double>) Placement<S>
operator*(const Placement<double>& a, const Placement<S>& b) {
  Placement<S> r;
  r.rotation = dynamics::detail::constMulMatrix(a.rotation, b.rotation);
  const Vector3<S> t = dynamics::detail::constMul(a.rotation, b.translation);
  r.translation =
      Vector3<S>(t.x() + a.translation.x(), t.y() + a.translation.y(), t.z() + a.translation.z());
  return r;
}

template <class S>
Placement<S> inverse(const Placement<S>& m) {
  Placement<S> r;
  r.rotation = m.rotation.transpose();
  const Vector3<S> t = dynamics::detail::mulT(m.rotation, m.translation);
  r.translation = Vector3<S>(-t.x(), -t.y(), -t.z());
  return r;
}

template <class S>
Placement<S> relativePlacement(const Placement<S>& a, const Placement<S>& b) {
  Placement<S> r;
  for (int j = 0; j < 3; ++j) {
    const Vector3<S> col = b.rotation.col(j);
    r.rotation.col(j) = dynamics::detail::mulT(a.rotation, col);
  }
  const Vector3<S> d = b.translation - a.translation;
  r.translation = dynamics::detail::mulT(a.rotation, d);
  return r;
}

template <class S>
Vector3<S> act(const Placement<S>& m, const Vector3<S>& p) {
  return dynamics::detail::mul(m.rotation, p) + m.translation;
}

template <class P, class S>
Force<S> act(const Placement<P>& m, const Force<S>& f) {
  Force<S> r;
  r.linear = dynamics::detail::anyMul(m.rotation, f.linear);
  r.angular = dynamics::detail::anyMul(m.rotation, f.angular) +
              dynamics::detail::anyCross(m.translation, r.linear);
  return r;
}

template <class P, class S>
Force<S> actInv(const Placement<P>& m, const Force<S>& f) {
  Force<S> r;
  r.linear = dynamics::detail::anyMulT(m.rotation, f.linear);
  const Vector3<S> n = f.angular - dynamics::detail::anyCross(m.translation, f.linear);
  r.angular = dynamics::detail::anyMulT(m.rotation, n);
  return r;
}

template <class S>
Placement<S> castPlacement(const Placement<double>& m) {
  Placement<S> r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.rotation(i, j) = S(m.rotation(i, j));
    r.translation(i) = S(m.translation(i));
  }
  return r;
}

}  // namespace sipline
