// The joint-torque family (private to sip): torque, torque_change, mimic_torque.
//   torque         tau_j in [-limit, limit]                       (rnea)
//   torque_change  (d tau / dt)_j in [-max, max]                   (rneaDerivative, exact rate)
//   mimic_torque   the own torque of mimic joint m in [-limit, limit] (tree_tau, Model::treeJoints)
// Affine in the inertial parameters: certified at the corners of an uncertain box.
#pragma once

#include <string>

#include "rows/row_inputs.hpp"

namespace sipline::sip::detail {

// A joint row |e| <= limit, scaled by 1 / limit.
inline Row jointRow(RowType type, std::string name, int joint, double limit) {
  return Row{.type = type,
             .name = std::move(name),
             .lo = -limit,
             .hi = limit,
             .scale = 1.0 / limit,
             .joint = joint};
}

struct TorqueRow {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return in.tau[row.joint];
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    out.value = in.tau(row.joint);
    out.line = in.dtau.row(row.joint).data();
  }
  static void support(const Row& row, SupportMarks& marks) { marks.branch(row.joint); }
};

struct TorqueChangeRow {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return in.tau_dot[row.joint];
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    out.value = in.tau_dot(row.joint);
    out.line = in.dtau_dot.row(row.joint).data();
  }
  static void support(const Row& row, SupportMarks& marks) { marks.branch(row.joint); }
};

struct MimicTorqueRow {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return in.tree_tau[row.joint];
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    out.value = in.tree_tau(row.joint);
    out.line = in.dtree_tau.row(row.joint).data();
  }
  // Models with mimic joints: every row reads every joint (the caller marks them all).
  static void support(const Row&, SupportMarks& marks) { marks.all(); }
};

// The tightest joint-torque row kind a command shows by default (sipline evaluate without --row).
inline bool isJointTorque(const Row& row) { return row.type == RowType::torque; }

}  // namespace sipline::sip::detail
