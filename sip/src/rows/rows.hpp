// The row families' dispatch (private to sip): the one switch over RowType. visitRowType maps a
// row type to the struct of its family file that implements it (value on any scalar, value and
// derivative at a node of the analytic Jacobian, the joints it reads); rowValue, rowNode and
// rowSupport are what the rest of sip calls.
#pragma once

#include <string>

#include "rows/clearance.hpp"
#include "rows/extra_contact.hpp"
#include "rows/frame_pose.hpp"
#include "rows/ground_wrench.hpp"
#include "rows/joint_power.hpp"
#include "rows/joint_torque.hpp"
#include "rows/row_inputs.hpp"

namespace sipline::sip::detail {

// fn.template operator()<Impl>() with Impl the struct of `type` (no default: a new RowType
// without its case does not compile cleanly, -Werror=switch).
template <class Fn>
decltype(auto) visitRowType(RowType type, Fn&& fn) {
  switch (type) {
    case RowType::torque:
      return fn.template operator()<TorqueRow>();
    case RowType::torque_change:
      return fn.template operator()<TorqueChangeRow>();
    case RowType::mimic_torque:
      return fn.template operator()<MimicTorqueRow>();
    case RowType::friction:
      return fn.template operator()<FrictionConeRow>();
    case RowType::normal_force:
      return fn.template operator()<NormalForceRow>();
    case RowType::zmp_x_min:
      return fn.template operator()<ZmpXMinRow>();
    case RowType::zmp_x_max:
      return fn.template operator()<ZmpXMaxRow>();
    case RowType::zmp_y_min:
      return fn.template operator()<ZmpYMinRow>();
    case RowType::zmp_y_max:
      return fn.template operator()<ZmpYMaxRow>();
    case RowType::hold_position:
      return fn.template operator()<PositionRow>();
    case RowType::hold_rotation:
      return fn.template operator()<RotationRow>();
    case RowType::frame_box:
      return fn.template operator()<FrameBoxRow>();
    case RowType::clearance:
      return fn.template operator()<ClearanceRow>();
    case RowType::contact_position:
      return fn.template operator()<ContactPositionRow>();
    case RowType::contact_rotation:
      return fn.template operator()<ContactRotationRow>();
    case RowType::contact_friction:
      return fn.template operator()<ContactFrictionConeRow>();
    case RowType::contact_normal_force:
      return fn.template operator()<ContactNormalForceRow>();
    case RowType::contact_cop:
      return fn.template operator()<ContactCopRow>();
    case RowType::friction_pyramid:
      return fn.template operator()<FrictionPyramidRow>();
    case RowType::contact_friction_pyramid:
      return fn.template operator()<ContactFrictionPyramidRow>();
    case RowType::joint_power:
      return fn.template operator()<JointPowerRow>();
    case RowType::torsion:
      return fn.template operator()<TorsionRow>();
    case RowType::contact_torsion:
      return fn.template operator()<ContactTorsionRow>();
  }
  badEnumerator("visitRowType");
}

// e(t) of `row` from one evaluation's quantities.
template <class S>
S rowValue(const Row& row, const RowInputs<S>& in) {
  return visitRowType(row.type,
                      [&]<class Impl>() -> S { return Impl::template value<S>(row, in); });
}

// e and its derivatives at a node of the analytic Jacobian.
inline void rowNode(const Row& row, const NodeValues& in, NodeRow& out) {
  visitRowType(row.type, [&]<class Impl>() { Impl::node(row, in, out); });
}

// Marks the joints `row` can depend on.
inline void rowSupport(const Row& row, SupportMarks& marks) {
  visitRowType(row.type, [&]<class Impl>() { Impl::support(row, marks); });
}

// The SI unit of a row's expression (rowTraits(type).unit; a joint row of a prismatic joint in
// N, a clearance row by its term: m for a plane or box, m^2 for the squared distances).
std::string rowUnit(const Problem& problem, const Row& row);

}  // namespace sipline::sip::detail
