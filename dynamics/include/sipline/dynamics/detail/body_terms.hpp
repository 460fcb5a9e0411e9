// Quadratic velocity terms of a rigid body, formed once from the products of its angular
// velocity components and reused with constant coefficients (internal to the algorithms).
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "sipline/dynamics/detail/inplace.hpp"
#include "sipline/dynamics/fwd.hpp"
#include "sipline/dynamics/spatial.hpp"

namespace sipline::dynamics::detail {

// The products of w = (x, y, z) that make Q(w) = w w^T - |w|^2 1, so that
// w x (w x r) = Q(w) r:
//   Q = [-sxx  xy   xz ]      sxx = y^2 + z^2, syy = x^2 + z^2, szz = x^2 + y^2.
//       [ xy  -syy  yz ]
//       [ xz   yz  -szz]
// Six Scalar products; the diagonal is stored with its sign flipped, so no negation is needed.
template <class S>
struct OmegaSquare {
  S sxx, syy, szz, xy, xz, yz;
};

template <class S>
inline void setOmegaSquare(OmegaSquare<S>& q, const Vector3<S>& w) {
  S x2 = w.x() * w.x();
  S y2 = w.y() * w.y();
  const S z2 = w.z() * w.z();
  q.sxx = y2;
  q.sxx += z2;
  q.syy = x2;
  q.syy += z2;
  q.szz = std::move(x2);
  q.szz += y2;
  q.xy = w.x() * w.y();
  q.xz = w.x() * w.z();
  q.yz = w.y() * w.z();
}

// Which entries of Q a body's algorithms read (a bit mask): the model fixes it, see
// omegaSquareUses. Entries not read are set to 0 without computing them.
enum OmegaSquareEntry : unsigned {
  kSxx = 1u,
  kSyy = 2u,
  kSzz = 4u,
  kXy = 8u,
  kXz = 16u,
  kYz = 32u,
  kAllEntries = 63u
};

// The entries of Q(w_b) that rnea and forwardKinematics read, for every body b (index b; all
// entries for the root): those multiplied by a non-zero coefficient in Q h (h = m c), in Q t for
// the joint offsets t of b's children, in w x (I w), and in the prismatic terms of b's own
// joint. One pass over the joints. (Defined in model.cpp.)
std::vector<unsigned> omegaSquareUses(const Model& model);

template <class S>
inline void setOmegaSquare(OmegaSquare<S>& q, const Vector3<S>& w, unsigned use) {
  if (use == kAllEntries) {
    setOmegaSquare(q, w);
    return;
  }
  S x2(0.0), y2(0.0), z2(0.0);
  if (use & (kSyy | kSzz)) x2 = w.x() * w.x();
  if (use & (kSxx | kSzz)) y2 = w.y() * w.y();
  if (use & (kSxx | kSyy)) z2 = w.z() * w.z();
  if (use & kSxx) {
    q.sxx = y2;
    q.sxx += z2;
  } else {
    q.sxx = S(0.0);
  }
  if (use & kSyy) {
    q.syy = x2;
    q.syy += z2;
  } else {
    q.syy = S(0.0);
  }
  if (use & kSzz) {
    q.szz = std::move(x2);
    q.szz += y2;
  } else {
    q.szz = S(0.0);
  }
  q.xy = (use & kXy) ? S(w.x() * w.y()) : S(0.0);
  q.xz = (use & kXz) ? S(w.x() * w.z()) : S(0.0);
  q.yz = (use & kYz) ? S(w.y() * w.z()) : S(0.0);
}

// Q(w) for w = (0, 0, wz): one product.
template <class S>
inline void setOmegaSquareAboutZ(OmegaSquare<S>& q, const S& wz) {
  q.sxx = wz * wz;
  q.syy = q.sxx;
  q.szz = S(0.0);
  q.xy = S(0.0);
  q.xz = S(0.0);
  q.yz = S(0.0);
}

template <class S>
inline OmegaSquare<S> omegaSquare(const Vector3<S>& w) {
  OmegaSquare<S> q{S(0.0), S(0.0), S(0.0), S(0.0), S(0.0), S(0.0)};
  setOmegaSquare(q, w);
  return q;
}

// acc += Q r = w x (w x r), for a constant r.
template <class S>
inline void addOmegaSquare(Vector3<S>& acc, const OmegaSquare<S>& q, const Eigen::Vector3d& r) {
  addTerm(acc.x(), -r.x(), q.sxx);
  addTerm(acc.x(), r.y(), q.xy);
  addTerm(acc.x(), r.z(), q.xz);
  addTerm(acc.y(), r.x(), q.xy);
  addTerm(acc.y(), -r.y(), q.syy);
  addTerm(acc.y(), r.z(), q.yz);
  addTerm(acc.z(), r.x(), q.xz);
  addTerm(acc.z(), r.y(), q.yz);
  addTerm(acc.z(), -r.z(), q.szz);
}

// Q r as a vector.
template <class S>
inline Vector3<S> applyOmegaSquare(const OmegaSquare<S>& q, const Eigen::Vector3d& r) {
  Vector3<S> out = zero3<S>();
  addOmegaSquare(out, q, r);
  return out;
}

// acc += w x (I w) for a constant symmetric I = [a d e; d b f; e f c], linear in Q's entries:
//   x: e xy - d xz + (c - b) yz + f (y^2 - z^2)
//   y: -f xy + (a - c) xz + d yz + e (z^2 - x^2)
//   z: (b - a) xy + f xz - e yz + d (x^2 - y^2)
// with y^2 - z^2 = szz - syy, z^2 - x^2 = sxx - szz, x^2 - y^2 = syy - sxx.
template <class S>
inline void addGyroscopic(Vector3<S>& acc, const OmegaSquare<S>& q,
                          const Eigen::Matrix3d& inertia) {
  const double a = inertia(0, 0), b = inertia(1, 1), c = inertia(2, 2);
  const double d = inertia(0, 1), e = inertia(0, 2), f = inertia(1, 2);
  addTerm(acc.x(), e, q.xy);
  addTerm(acc.x(), -d, q.xz);
  addTerm(acc.x(), c - b, q.yz);
  addTerm(acc.y(), -f, q.xy);
  addTerm(acc.y(), a - c, q.xz);
  addTerm(acc.y(), d, q.yz);
  addTerm(acc.z(), b - a, q.xy);
  addTerm(acc.z(), f, q.xz);
  addTerm(acc.z(), -e, q.yz);
  // The squares: f (szz - syy) to x, e (sxx - szz) to y, d (syy - sxx) to z.
  addTerm(acc.x(), f, q.szz);
  addTerm(acc.x(), -f, q.syy);
  addTerm(acc.y(), e, q.sxx);
  addTerm(acc.y(), -e, q.szz);
  addTerm(acc.z(), d, q.syy);
  addTerm(acc.z(), -d, q.sxx);
}

}  // namespace sipline::dynamics::detail
