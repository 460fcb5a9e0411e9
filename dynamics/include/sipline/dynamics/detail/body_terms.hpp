// Quadratic velocity terms of a rigid body, formed from the products of its angular velocity
// components once and reused with constant coefficients (internal to the algorithms).
#pragma once

#include <Eigen/Core>

#include "sipline/dynamics/spatial.hpp"

namespace sipline::detail {

// Q(w) = w w^T - |w|^2 1, symmetric, so that w x (w x r) = Q(w) r. Costs 6 Scalar products.
template <class S>
struct OmegaSquare {
  S xx, yy, zz, xy, xz, yz;
};

template <class S>
inline OmegaSquare<S> omegaSquare(const Vector3<S>& w) {
  const S x2 = w.x() * w.x();
  const S y2 = w.y() * w.y();
  const S z2 = w.z() * w.z();
  return {-(y2 + z2), -(x2 + z2), -(x2 + y2), w.x() * w.y(), w.x() * w.z(), w.y() * w.z()};
}

// Q(w) for w = (0, 0, wz): one product.
template <class S>
inline OmegaSquare<S> omegaSquareAboutZ(const S& wz) {
  const S z2 = wz * wz;
  return {-z2, -z2, S(0.0), S(0.0), S(0.0), S(0.0)};
}

// Q r = w x (w x r) for a constant r.
template <class S>
inline Vector3<S> applyOmegaSquare(const OmegaSquare<S>& q, const Eigen::Vector3d& r) {
  return Vector3<S>(lin3(r.x(), q.xx, r.y(), q.xy, r.z(), q.xz),
                    lin3(r.x(), q.xy, r.y(), q.yy, r.z(), q.yz),
                    lin3(r.x(), q.xz, r.y(), q.yz, r.z(), q.zz));
}

// w x (I w) for a constant symmetric I = [a d e; d b f; e f c], linear in the entries of Q(w):
//   x: e wx wy - d wx wz + (c - b) wy wz + f (wy^2 - wz^2)
//   y: -f wx wy + (a - c) wx wz + d wy wz + e (wz^2 - wx^2)
//   z: (b - a) wx wy + f wx wz - e wy wz + d (wx^2 - wy^2)
// with wy^2 - wz^2 = Qyy - Qzz, wz^2 - wx^2 = Qzz - Qxx, wx^2 - wy^2 = Qxx - Qyy.
template <class S>
inline Vector3<S> gyroscopic(const OmegaSquare<S>& q, const Eigen::Matrix3d& inertia) {
  const double a = inertia(0, 0), b = inertia(1, 1), c = inertia(2, 2);
  const double d = inertia(0, 1), e = inertia(0, 2), f = inertia(1, 2);
  if (d == 0.0 && e == 0.0 && f == 0.0) {
    return Vector3<S>((c - b) * q.yz, (a - c) * q.xz, (b - a) * q.xy);
  }
  const S dyz = q.yy - q.zz;
  const S dzx = q.zz - q.xx;
  const S dxy = q.xx - q.yy;
  return Vector3<S>(lin4(e, q.xy, -d, q.xz, c - b, q.yz, f, dyz),
                    lin4(-f, q.xy, a - c, q.xz, d, q.yz, e, dzx),
                    lin4(b - a, q.xy, f, q.xz, -e, q.yz, d, dxy));
}

}  // namespace sipline::detail
