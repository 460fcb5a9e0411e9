// The joint-power family (private to sip): the mechanical power of a joint's actuator,
//   joint_power   tau_j q'_j in [-max, max]   [W]             (constraints.power_limits)
// a product of the joint's torque (rnea, affine in the inertial parameters) and its velocity
// (the motion itself): affine in the parameters too, so the box's corners prove it.
#pragma once

#include <string>
#include <vector>

#include "rows/row_inputs.hpp"

namespace sipline::sip::detail {

// The rows of constraints.power_limits: one per joint of `joints` (indices in Model::joints()),
// |tau_j q'_j| <= max, scaled by 1 / max.
inline std::vector<Row> jointPowerRows(const Model& model, const std::vector<int>& joints,
                                       double max) {
  std::vector<Row> rows;
  for (int j : joints) {
    rows.push_back(
        Row{.type = RowType::joint_power,
            .name = "joint_power[" + model.joints()[static_cast<std::size_t>(j)].name + "]",
            .lo = -max,
            .hi = max,
            .scale = 1.0 / max,
            .joint = j});
  }
  return rows;
}

struct JointPowerRow {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return in.tau[row.joint] * in.v[row.joint];
  }
  // d (tau_j v_j) = v_j d tau_j + tau_j d v_j, with d v_j / d x_1[j] = 1 (column n + j).
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    const int j = row.joint;
    const double v = in.x[1](j);
    out.value = in.tau(j) * v;
    out.d = v * in.dtau.row(j);
    out.d(in.joints + j) += in.tau(j);
  }
  static void support(const Row& row, SupportMarks& marks) { marks.branch(row.joint); }
};

}  // namespace sipline::sip::detail
