// The clearance term of a collision pair (ClearanceTerm, docs/method.md section 8), generic over
// the scalar (double, ceres::Jet, Interval, TaylorModel): a polynomial of the frames' positions
// and rotations, with no branch on a value (the switch is on the term's kind, a constant).
#pragma once

#include <cstddef>
#include <vector>

#include "sipline/dynamics.hpp"
#include "sipline/sip/collisions.hpp"

namespace sipline::sip::detail {

// R c + p for the pose of a frame and a point c fixed in it.
template <class S>
Vector3<S> pointInRoot(const Placement<S>& pose, const Eigen::Vector3d& c) {
  Vector3<S> x;
  for (int k = 0; k < 3; ++k) {
    x[k] = pose.translation[k] + c[0] * pose.rotation(k, 0) + c[1] * pose.rotation(k, 1) +
           c[2] * pose.rotation(k, 2);
  }
  return x;
}

// g(frame poses): >= 0 when the pair's spheres (or sphere and obstacle) are clear by the pair's
// minimum clearance. `poses` are the frame placements in the root frame (Data::frame_placements).
template <class S>
S clearanceValue(const ClearanceTerm& t, const std::vector<Placement<S>>& poses) {
  const Vector3<S> ca = pointInRoot(poses[static_cast<std::size_t>(t.frame_a)], t.centre_a);
  const double d2 = t.distance * t.distance;
  switch (t.kind) {
    case ClearanceKind::spheres: {
      const Vector3<S> cb = pointInRoot(poses[static_cast<std::size_t>(t.frame_b)], t.centre_b);
      const S x = ca[0] - cb[0], y = ca[1] - cb[1], z = ca[2] - cb[2];
      return x * x + y * y + z * z - d2;
    }
    case ClearanceKind::obstacle_sphere: {
      const S x = ca[0] - t.point[0], y = ca[1] - t.point[1], z = ca[2] - t.point[2];
      return x * x + y * y + z * z - d2;
    }
    case ClearanceKind::plane:
      return t.direction[0] * (ca[0] - t.point[0]) + t.direction[1] * (ca[1] - t.point[1]) +
             t.direction[2] * (ca[2] - t.point[2]) - t.distance;
    case ClearanceKind::line:
    default: {
      const S x = ca[0] - t.point[0], y = ca[1] - t.point[1], z = ca[2] - t.point[2];
      const S tau = t.direction[0] * x + t.direction[1] * y + t.direction[2] * z;
      return x * x + y * y + z * z - tau * tau - d2;
    }
  }
}

}  // namespace sipline::sip::detail
