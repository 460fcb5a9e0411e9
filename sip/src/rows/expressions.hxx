// Definitions of expressions.hpp; included only where a scalar type is instantiated.
#pragma once

#include "rows/clearance.hpp"
#include "rows/expressions.hpp"

namespace sipline::sip::detail {

template <class S>
void computeExpressions(const Problem& problem, const VectorX<S>& q, const VectorX<S>& v,
                        const VectorX<S>& a, const VectorX<S>& jerk, Workspace<S>& ws,
                        Expressions<S>* out) {
  const Model& model = problem.model();
  const auto& rows = problem.rows();
  out->rows.assign(rows.size(), S(0.0));
  out->objective.assign(problem.objectiveJoints().size(), S(0.0));

  VectorX<S> tau, tau_dot, tree_tau;  // tree_tau: every tree joint's own torque (mimic joints)
  Force<S> wrench;
  if (problem.needsTorqueDerivative()) {
    auto d = rneaDerivative(model, ws.dual, q, v, a, jerk);
    tau = std::move(d.tau);
    tau_dot = std::move(d.tau_dot);
    wrench = std::move(d.root_wrench);
    if (model.hasMimicJoints()) tree_tau = std::move(d.tree_tau);
  } else {
    tau = rnea(model, ws.plain, q, v, a);
    wrench = ws.plain.root_wrench;
    if (model.hasMimicJoints()) tree_tau = ws.plain.tree_tau;
  }
  const bool frames = !problem.rowFrames().empty();
  if (frames) {
    forwardKinematics(model, ws.plain, q);
    updateFramePlacements(model, ws.plain);
  }

  // Ground wrench at the sole frame, in sole axes: F = R^T f, M = R^T (n - p x f).
  bool have_sole = false;
  Vector3<S> force, moment;
  const auto sole = [&] {
    if (have_sole) return;
    const Placement<double>& pl = problem.solePlacement();
    const Vector3<S>& f = wrench.linear;
    const Vector3<S>& n = wrench.angular;
    const Eigen::Vector3d& p = pl.translation;
    Vector3<S> ns;
    ns[0] = n[0] - (p[1] * f[2] - p[2] * f[1]);
    ns[1] = n[1] - (p[2] * f[0] - p[0] * f[2]);
    ns[2] = n[2] - (p[0] * f[1] - p[1] * f[0]);
    for (int i = 0; i < 3; ++i) {
      force[i] = pl.rotation(0, i) * f[0] + pl.rotation(1, i) * f[1] + pl.rotation(2, i) * f[2];
      moment[i] = pl.rotation(0, i) * ns[0] + pl.rotation(1, i) * ns[1] + pl.rotation(2, i) * ns[2];
    }
    have_sole = true;
  };

  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Row& row = rows[r];
    S& e = out->rows[r];
    switch (row.type) {
      case RowType::torque:
        e = tau[row.joint];
        break;
      case RowType::torque_change:
        e = tau_dot[row.joint];
        break;
      case RowType::mimic_torque:
        e = tree_tau[row.joint];
        break;
      case RowType::friction:
        sole();
        e = row.param * (force[2] * force[2]) - force[0] * force[0] - force[1] * force[1];
        break;
      case RowType::normal_force:
        sole();
        e = force[2];
        break;
      case RowType::zmp_x_min:
        sole();
        e = -moment[1] - row.param * force[2];
        break;
      case RowType::zmp_x_max:
        sole();
        e = row.param * force[2] + moment[1];
        break;
      case RowType::zmp_y_min:
        sole();
        e = moment[0] - row.param * force[2];
        break;
      case RowType::zmp_y_max:
        sole();
        e = row.param * force[2] - moment[0];
        break;
      case RowType::hold_position:
        e = ws.plain.frame_placements[static_cast<std::size_t>(row.frame)]
                .translation[row.component] -
            row.target;
        break;
      case RowType::hold_rotation:
        e = ws.plain.frame_placements[static_cast<std::size_t>(row.frame)].rotation(
                row.component / 3, row.component % 3) -
            row.target;
        break;
      case RowType::frame_box:
        e = ws.plain.frame_placements[static_cast<std::size_t>(row.frame)]
                .translation[row.component];
        break;
      case RowType::clearance:
        e = clearanceValue(problem.clearanceTerms()[static_cast<std::size_t>(row.clearance)],
                           ws.plain.frame_placements);
        break;
    }
  }
  const bool on_change = problem.objective().type == ObjectiveType::torque_change_squared;
  for (std::size_t k = 0; k < out->objective.size(); ++k) {
    const int j = problem.objectiveJoints()[k];
    out->objective[k] = on_change ? tau_dot[j] : tau[j];
  }
}

}  // namespace sipline::sip::detail
