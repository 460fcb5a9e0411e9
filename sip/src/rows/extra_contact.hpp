// The extra-contact family (private to sip): the rows of a contact besides the root's, on the
// intervals of its window only, on its free wrench spline w^ (docs/method.md, section 7; the
// wrench on the robot is s w^ with the envelope s, so the rows are provable at touch-down and
// lift-off where s w^ itself is 0). Outside the contact's phase a row reads 0 and is not
// evaluated (Problem::rowActive).
//   contact_position          p_f(t)_k - target_k in [-tol, tol]      (the held pose)
//   contact_rotation          R_f(t)_ab - target_ab in [-tol, tol]    (planar)
//   contact_friction          mu^2 w^_z^2 - w^_x^2 - w^_y^2 >= 0      (the exact cone)
//   contact_friction_pyramid  coef . (w^_x, w^_y, w^_z) >= 0          (a face of the pyramid)
//   contact_normal_force      w^_z >= f_min
//   contact_cop               coef . (w^_Mx, w^_My, w^_Fz) >= 0       (CoP left of an edge)
//   contact_torsion           c_k . w^ >= 0                           (face k of the sole's wrench
//                                                                     cone, ground_wrench.hpp)
// The wrench rows read the contact's own variables only (no joint, no inertial parameter).
#pragma once

#include <string>
#include <vector>

#include "rows/frame_pose.hpp"
#include "rows/ground_wrench.hpp"
#include "rows/row_inputs.hpp"

namespace sipline::sip::detail {

// The CoP rows of a planar contact with support polygon `polygon` (counter-clockwise, in the
// contact frame): edge e from vertex e to e + 1 of unit direction d, coef = (d_x, d_y, d_y a_x -
// d_x a_y - margin), so e = (d x (CoP - a) - margin) Fz: >= 0 when the CoP lies left of the edge
// by at least `margin` [m] (cop_margin: the polygon shrunk by it).
inline std::vector<Row> copRows(const std::vector<Eigen::Vector2d>& polygon,
                                const std::string& name, int contact, int frame, double mg,
                                double margin) {
  std::vector<Row> rows;
  const std::size_t nv = polygon.size();
  for (std::size_t e = 0; e < nv; ++e) {
    const Eigen::Vector2d a = polygon[e], b = polygon[(e + 1) % nv];
    const Eigen::Vector2d d = (b - a).normalized();
    rows.push_back(Row{.type = RowType::contact_cop,
                       .name = "contact_cop" + name + "." + std::to_string(e),
                       .lo = 0.0,
                       .hi = std::numeric_limits<double>::infinity(),
                       .scale = 1.0 / (0.1 * mg),
                       .frame = frame,
                       .component = static_cast<int>(e),
                       .contact = contact,
                       .coef = {d.x(), d.y(), d.y() * a.x() - d.x() * a.y() - margin}});
  }
  return rows;
}

// The free wrench w^ of the row's contact (its k-th component), where it is in its phase.
template <class S>
bool contactActive(const Row& row, const RowInputs<S>& in) {
  return in.contacts.active[static_cast<std::size_t>(row.contact)] != 0;
}
template <class S>
const S& contactWrench(const Row& row, const RowInputs<S>& in, int k) {
  const ExtraContact& c = in.problem.contacts()[static_cast<std::size_t>(row.contact)];
  return in.contacts.value[c.row + k];
}

// The held pose of the contact frame: a pose row (frame_pose.hpp) in the contact's phase.
template <class Pose>
struct ContactPoseRow {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    if (!contactActive(row, in)) return S(0.0);
    return Pose::value(row, in);
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    if (in.contact(row.contact) == nullptr) {  // not in its phase: no entries
      out.d.setZero();
      out.value = 0.0;
      return;
    }
    Pose::node(row, in, out);
  }
  static void support(const Row& row, SupportMarks& marks) { marks.frameAncestors(row.frame); }
};
using ContactPositionRow = ContactPoseRow<PositionRow>;
using ContactRotationRow = ContactPoseRow<RotationRow>;

// A row on the contact's wrench variables: e = f(w^), its derivative on the contact's columns.
struct ContactWrenchSupport {
  static void support(const Row&, SupportMarks&) {}  // the contact's wrench only
};

struct ContactFrictionConeRow : ContactWrenchSupport {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    if (!contactActive(row, in)) return S(0.0);
    const auto w = [&](int k) -> const S& { return contactWrench(row, in, k); };
    const double mu2 = row.mu * row.mu;
    return mu2 * (w(2) * w(2)) - w(0) * w(0) - w(1) * w(1);
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    out.d.setZero();
    out.value = 0.0;
    const NodeContact* nc = in.contact(row.contact);
    if (nc == nullptr) return;
    const Eigen::VectorXd& w = nc->w;
    const double mu2 = row.mu * row.mu;
    out.value = mu2 * (w(2) * w(2)) - w(0) * w(0) - w(1) * w(1);
    addWrenchDerivative(*nc, 0, -2.0 * w(0), out.d);
    addWrenchDerivative(*nc, 1, -2.0 * w(1), out.d);
    addWrenchDerivative(*nc, 2, 2.0 * mu2 * w(2), out.d);
  }
};

struct ContactNormalForceRow : ContactWrenchSupport {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    if (!contactActive(row, in)) return S(0.0);
    return contactWrench(row, in, 2);
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    out.d.setZero();
    out.value = 0.0;
    const NodeContact* nc = in.contact(row.contact);
    if (nc == nullptr) return;
    out.value = nc->w(2);
    addWrenchDerivative(*nc, 2, 1.0, out.d);
  }
};

// e = coef . (w^_a, w^_b, w^_Fz) with (a, b) = (Fx, Fy) (the pyramid) or (Mx, My) (the CoP).
template <int kFirst>
struct ContactLinearRow : ContactWrenchSupport {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    if (!contactActive(row, in)) return S(0.0);
    const auto w = [&](int k) -> const S& { return contactWrench(row, in, k); };
    return row.coef[0] * w(kFirst) + row.coef[1] * w(kFirst + 1) + row.coef[2] * w(2);
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    out.d.setZero();
    out.value = 0.0;
    const NodeContact* nc = in.contact(row.contact);
    if (nc == nullptr) return;
    const Eigen::VectorXd& w = nc->w;
    out.value = row.coef[0] * w(kFirst) + row.coef[1] * w(kFirst + 1) + row.coef[2] * w(2);
    addWrenchDerivative(*nc, kFirst, row.coef[0], out.d);
    addWrenchDerivative(*nc, kFirst + 1, row.coef[1], out.d);
    addWrenchDerivative(*nc, 2, row.coef[2], out.d);
  }
};
using ContactFrictionPyramidRow = ContactLinearRow<0>;
using ContactCopRow = ContactLinearRow<3>;

// A face of the sole's wrench cone on the whole w^ (torsionFaces): e = wrench_coef . w^.
struct ContactTorsionRow : ContactWrenchSupport {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    if (!contactActive(row, in)) return S(0.0);
    const auto& c = row.wrench_coef;
    const auto w = [&](int k) -> const S& { return contactWrench(row, in, k); };
    return c[0] * w(0) + c[1] * w(1) + c[2] * w(2) + c[3] * w(3) + c[4] * w(4) + c[5] * w(5);
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    out.d.setZero();
    out.value = 0.0;
    const NodeContact* nc = in.contact(row.contact);
    if (nc == nullptr) return;
    for (int k = 0; k < 6; ++k) {
      out.value += row.wrench_coef[static_cast<std::size_t>(k)] * nc->w(k);
      addWrenchDerivative(*nc, k, row.wrench_coef[static_cast<std::size_t>(k)], out.d);
    }
  }
};

}  // namespace sipline::sip::detail
