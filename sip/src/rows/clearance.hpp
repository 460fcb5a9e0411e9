// The clearance term of a collision pair (ClearanceTerm, docs/method.md section 8), generic over
// the scalar (double, ceres::Jet, Interval, TaylorModel): a polynomial of the frames' positions
// and rotations (the switch is on the term's kind, a constant), or for capsules and boxes the max
// of a few such polynomials (maxTerm, one definition per scalar).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "rows/row_inputs.hpp"
#include "sipline/bspline/bernstein.hpp"
#include "sipline/dynamics.hpp"
#include "sipline/sip/collisions.hpp"
#include "sipline/taylor.hpp"

namespace sipline::sip::detail {

// max(a, b) of two terms of a max row. Plain numbers (double, long double) and Jets: the larger
// by value (for a Jet, the derivative of the term selected at the current iterate: the
// piecewise-smooth selection of the optimiser's residual).
template <class S>
S maxTerm(const S& a, const S& b) {
  return a < b ? b : a;
}

// Intervals: [max(a_lo, b_lo), max(a_hi, b_hi)] encloses max(a, b) wherever a and b are enclosed.
inline Interval maxTerm(const Interval& a, const Interval& b) {
  return Interval(std::max(a.lower(), b.lower()), std::max(a.upper(), b.upper()));
}

// Taylor models: the term whose rigorous Bernstein enclosure has the larger lower bound, say
// a = P_a + R_a, keeps its polynomial; its remainder's upper end is raised to cover the other
// term: on the domain max(a, b) >= a >= P_a + lo(R_a), and max(a, b) - P_a = max(a - P_a,
// b - P_a) <= max(hi(R_a), sup(P_b - P_a + R_b)), the last a rigorous Bernstein bound of the
// model b - P_a. So P_a + [lo(R_a), max(hi(R_a), sup(b - P_a))] encloses max(a, b) with the lower
// bound of the better term: a max row is proven on a time box where one term is (bisection may
// select different terms on different halves). When b lies below a everywhere (sup(b) <= inf(a))
// the max is a itself.
template <int N, RemainderMode M>
TaylorModel<N, M> maxTerm(const TaylorModel<N, M>& a, const TaylorModel<N, M>& b) {
  const Interval ea = bernsteinBound(a), eb = bernsteinBound(b);
  const bool keep_a = !(ea.lower() < eb.lower());
  const TaylorModel<N, M>& s = keep_a ? a : b;
  const TaylorModel<N, M>& o = keep_a ? b : a;
  if ((keep_a ? eb : ea).upper() <= (keep_a ? ea : eb).lower()) return s;
  if (!s.domain().isSet()) return s;  // a constant term (no time dependence): never here
  const TaylorModel<N, M> rest = o - TaylorModel<N, M>(s.coefficients(), Interval(0.0), s.domain());
  const double hi = std::max(s.remainder().upper(), bernsteinBound(rest).upper());
  return TaylorModel<N, M>(s.coefficients(), Interval(s.remainder().lower(), hi), s.domain());
}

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
    case ClearanceKind::capsule: {
      // w and tau from the end a (tau in [0, 2h] along the segment).
      const S x = ca[0] - t.point[0], y = ca[1] - t.point[1], z = ca[2] - t.point[2];
      const S tau = t.direction[0] * x + t.direction[1] * y + t.direction[2] * z;
      const double cap = 2.0 * t.distance;
      const S radial = x * x + y * y + z * z - tau * tau - d2;
      return maxTerm(radial, maxTerm(cap * (tau - (2.0 * t.half_length + t.distance)),
                                     cap * (-tau - t.distance)));
    }
    case ClearanceKind::box: {
      const S x = ca[0] - t.point[0], y = ca[1] - t.point[1], z = ca[2] - t.point[2];
      S g;
      for (int k = 0; k < 3; ++k) {
        const S xi = t.rotation(0, k) * x + t.rotation(1, k) * y + t.rotation(2, k) * z;
        const double reach = t.half_extents[k] + t.distance;
        const S out = maxTerm(xi - reach, -xi - reach);
        g = k == 0 ? out : maxTerm(g, out);
      }
      return g;
    }
  }
  badEnumerator("clearanceValue");
}

// clearanceValue in double from the sphere centres c_a (and c_b, self pairs) in the root frame,
// with its gradient w.r.t. them (*grad_b is left 0 for an obstacle pair): for the analytic
// Jacobians (solve/analytic_interval_block.cpp), which chain it with the frames' point
// Jacobians. The same expressions as clearanceValue; a max row's gradient is that of the term
// maxTerm selects for doubles and Jets (the larger by value, the first on a tie), so it is the
// Jet path's derivative.
inline double clearanceGradient(const ClearanceTerm& t, const Eigen::Vector3d& ca,
                                const Eigen::Vector3d& cb, Eigen::Vector3d* grad_a,
                                Eigen::Vector3d* grad_b) {
  const double d2 = t.distance * t.distance;
  grad_b->setZero();
  // A term of a max row: its value and its gradient w.r.t. c_a.
  struct Term {
    double value;
    Eigen::Vector3d grad;
  };
  const auto larger = [](const Term& a, const Term& b) { return a.value < b.value ? b : a; };
  switch (t.kind) {
    case ClearanceKind::spheres: {
      const double x = ca[0] - cb[0], y = ca[1] - cb[1], z = ca[2] - cb[2];
      *grad_a = Eigen::Vector3d(2.0 * x, 2.0 * y, 2.0 * z);
      *grad_b = -*grad_a;
      return x * x + y * y + z * z - d2;
    }
    case ClearanceKind::obstacle_sphere: {
      const double x = ca[0] - t.point[0], y = ca[1] - t.point[1], z = ca[2] - t.point[2];
      *grad_a = Eigen::Vector3d(2.0 * x, 2.0 * y, 2.0 * z);
      return x * x + y * y + z * z - d2;
    }
    case ClearanceKind::plane:
      *grad_a = t.direction;
      return t.direction[0] * (ca[0] - t.point[0]) + t.direction[1] * (ca[1] - t.point[1]) +
             t.direction[2] * (ca[2] - t.point[2]) - t.distance;
    case ClearanceKind::capsule: {
      const double x = ca[0] - t.point[0], y = ca[1] - t.point[1], z = ca[2] - t.point[2];
      const double tau = t.direction[0] * x + t.direction[1] * y + t.direction[2] * z;
      const double cap = 2.0 * t.distance;
      const Term radial{x * x + y * y + z * z - tau * tau - d2,
                        2.0 * Eigen::Vector3d(x, y, z) - 2.0 * tau * t.direction};
      const Term end_b{cap * (tau - (2.0 * t.half_length + t.distance)), cap * t.direction};
      const Term end_a{cap * (-tau - t.distance), -cap * t.direction};
      const Term g = larger(radial, larger(end_b, end_a));
      *grad_a = g.grad;
      return g.value;
    }
    case ClearanceKind::box: {
      const double x = ca[0] - t.point[0], y = ca[1] - t.point[1], z = ca[2] - t.point[2];
      Term g{0.0, Eigen::Vector3d::Zero()};
      for (int k = 0; k < 3; ++k) {
        const double xi = t.rotation(0, k) * x + t.rotation(1, k) * y + t.rotation(2, k) * z;
        const double reach = t.half_extents[k] + t.distance;
        const Eigen::Vector3d axis = t.rotation.col(k);
        const Term out = larger(Term{xi - reach, axis}, Term{-xi - reach, -axis});
        g = k == 0 ? out : larger(g, out);
      }
      *grad_a = g.grad;
      return g.value;
    }
  }
  badEnumerator("clearanceGradient");
}

// The true gap in double between the robot sphere's surface and the other volume's (the other
// sphere's or the obstacle's), negative when they overlap (minus the penetration depth): not
// the bound g, the geometry itself (the distance to the capsule's segment, the signed distance
// to the box), for messages and witnesses. The pair is clear by its minimum clearance when
// gap >= clearance.
inline double clearanceGap(const ClearanceTerm& t, const std::vector<Placement<double>>& poses) {
  const Eigen::Vector3d ca = pointInRoot(poses[static_cast<std::size_t>(t.frame_a)], t.centre_a);
  switch (t.kind) {
    case ClearanceKind::spheres: {
      const Eigen::Vector3d cb =
          pointInRoot(poses[static_cast<std::size_t>(t.frame_b)], t.centre_b);
      return (ca - cb).norm() - t.radius_a - t.radius_b;
    }
    case ClearanceKind::obstacle_sphere:
      return (ca - t.point).norm() - t.radius_a - t.radius_b;
    case ClearanceKind::plane:
      return t.direction.dot(ca - t.point) - t.radius_a;
    case ClearanceKind::capsule: {
      const Eigen::Vector3d w = ca - t.point;
      const double tau = std::clamp(t.direction.dot(w), 0.0, 2.0 * t.half_length);
      return (w - tau * t.direction).norm() - t.radius_a - t.radius_b;
    }
    case ClearanceKind::box: {
      const Eigen::Vector3d q =
          (t.rotation.transpose() * (ca - t.point)).cwiseAbs() - t.half_extents;
      const double outside = q.cwiseMax(0.0).norm(), inside = std::min(q.maxCoeff(), 0.0);
      return outside + inside - t.radius_a;
    }
  }
  badEnumerator("clearanceGap");
}

// The clearance family's row: g of its collision pair's term (Problem::clearanceTerms()).
struct ClearanceRow {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return clearanceValue(in.problem.clearanceTerms()[static_cast<std::size_t>(row.clearance)],
                          in.placements);
  }
  // g(c_a, c_b) through the spheres' centres; a max row: the term selected here.
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    out.d.setZero();
    const ClearanceTerm& ct = in.problem.clearanceTerms()[static_cast<std::size_t>(row.clearance)];
    const Placement<double> ma = in.frames.pose(ct.frame_a);
    const Eigen::Vector3d ra = ma.rotation * ct.centre_a;
    Eigen::Vector3d rb = Eigen::Vector3d::Zero(), cb = Eigen::Vector3d::Zero(), ga, gb;
    if (ct.frame_b >= 0) {
      const Placement<double> mb = in.frames.pose(ct.frame_b);
      rb = mb.rotation * ct.centre_b;
      cb = mb.translation + rb;
    }
    out.value = clearanceGradient(ct, ma.translation + ra, cb, &ga, &gb);
    out.d.head(in.joints) = in.frames.pointGradient(ct.frame_a, ra, ga);
    if (ct.frame_b >= 0) out.d.head(in.joints) += in.frames.pointGradient(ct.frame_b, rb, gb);
  }
  static void support(const Row& row, SupportMarks& marks) {
    const ClearanceTerm& ct =
        marks.problem().clearanceTerms()[static_cast<std::size_t>(row.clearance)];
    marks.frameAncestors(ct.frame_a);
    if (ct.frame_b >= 0) marks.frameAncestors(ct.frame_b);
  }
};

}  // namespace sipline::sip::detail
