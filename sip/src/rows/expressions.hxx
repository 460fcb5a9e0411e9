// Definitions of expressions.hpp; included only where a scalar type is instantiated.
#pragma once

#include <span>
#include <stdexcept>

#include "rows/expressions.hpp"
#include "rows/rows.hpp"

namespace sipline::sip::detail {

// The extra contacts' wrenches on the robot w = s w^ (and w' = s' w^ + s w^' with the torque
// rate) in their frames' axes, for the contacts in their phase: into `external` (no rate) or
// `external_dual` (value and rate).
template <class S>
void contactWrenches(const Problem& problem, const ContactInputs<S>& contacts,
                     std::vector<ExternalWrench<S>>& external,
                     std::vector<ExternalWrench<Dual<S>>>& external_dual) {
  const bool with_rate = problem.needsTorqueDerivative();
  for (const ExtraContact& c : problem.contacts()) {
    if (!contacts.active[static_cast<std::size_t>(c.index)]) continue;
    const S& s = contacts.value[c.envelopeRow()];
    const S& s_rate = contacts.rate[c.envelopeRow()];
    ExternalWrench<S> e{c.frame, {}};
    ExternalWrench<Dual<S>> ed{c.frame, {}};
    for (int k = 0; k < 6; ++k) {
      const bool has = k < c.components;
      S w = has ? S(s * contacts.value[c.row + k]) : S(0.0);
      if (with_rate) {
        S wr = has ? S(s_rate * contacts.value[c.row + k] + s * contacts.rate[c.row + k]) : S(0.0);
        (k < 3 ? ed.wrench.linear[k] : ed.wrench.angular[k - 3]) = Dual<S>(w, std::move(wr));
      } else {
        (k < 3 ? e.wrench.linear[k] : e.wrench.angular[k - 3]) = std::move(w);
      }
    }
    if (with_rate) {
      external_dual.push_back(std::move(ed));
    } else {
      external.push_back(std::move(e));
    }
  }
}

// The ground wrench f, n on the root at the sole frame, in sole axes: F = R^T f,
// M = R^T (n - p x f) with (R, p) the sole placement on the root body.
template <class S>
void soleWrench(const Placement<double>& pl, const Force<S>& wrench, Vector3<S>& force,
                Vector3<S>& moment) {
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
}

// The objective's factors: each objective joint's d tau / dt or tau, then the contact-wrench
// term's (the root's gain * (F, M) at the sole, each extra contact's gain * s w^ in its phase).
template <class S>
void objectiveFactors(const Problem& problem, const RowInputs<S>& in, std::vector<S>& out) {
  const bool on_change = problem.objective().type == ObjectiveType::torque_change_squared;
  const std::size_t nj = problem.objectiveJoints().size();
  for (std::size_t k = 0; k < nj; ++k) {
    const int j = problem.objectiveJoints()[k];
    out[k] = on_change ? in.tau_dot[j] : in.tau[j];
  }
  const auto& factors = problem.objectiveWrenchFactors();
  for (std::size_t k = 0; k < factors.size(); ++k) {
    const Problem::WrenchFactor& f = factors[k];
    S& o = out[nj + k];
    if (f.contact < 0) {
      o = f.gain * (f.component < 3 ? in.force[f.component] : in.moment[f.component - 3]);
    } else {
      const ExtraContact& c = problem.contacts()[static_cast<std::size_t>(f.contact)];
      if (!in.contacts.active[static_cast<std::size_t>(f.contact)]) continue;
      o = f.gain * (in.contacts.value[c.envelopeRow()] * in.contacts.value[c.row + f.component]);
    }
  }
}

template <class S>
void computeExpressions(const Problem& problem, const VectorX<S>& q, const VectorX<S>& v,
                        const VectorX<S>& a, const VectorX<S>& jerk,
                        const ContactInputs<S>& contacts, Workspace<S>& ws, Expressions<S>* out) {
  const Model& model = problem.model();
  const auto& rows = problem.rows();
  const auto& extra = problem.contacts();
  out->rows.assign(rows.size(), S(0.0));
  out->objective.assign(static_cast<std::size_t>(problem.numObjectiveFactors()), S(0.0));
  if (contacts.active.size() != extra.size() ||
      (!extra.empty() && (contacts.value.size() != problem.numContactRows() ||
                          contacts.rate.size() != problem.numContactRows()))) {
    throw std::logic_error("computeExpressions: the contact inputs do not match the problem's " +
                           std::to_string(extra.size()) + " extra contacts");
  }
  std::vector<ExternalWrench<S>> external;
  std::vector<ExternalWrench<Dual<S>>> external_dual;
  contactWrenches(problem, contacts, external, external_dual);

  VectorX<S> tau, tau_dot, tree_tau;  // tree_tau: every tree joint's own torque (mimic joints)
  Force<S> wrench;
  if (problem.needsTorqueDerivative()) {
    auto d = rneaDerivative(model, ws.dual, q, v, a, jerk,
                            std::span<const ExternalWrench<Dual<S>>>(external_dual));
    tau = std::move(d.tau);
    tau_dot = std::move(d.tau_dot);
    wrench = std::move(d.root_wrench);
    if (model.hasMimicJoints()) tree_tau = std::move(d.tree_tau);
  } else {
    tau = rnea(model, ws.plain, q, v, a, std::span<const ExternalWrench<S>>(external));
    wrench = ws.plain.root_wrench;
    if (model.hasMimicJoints()) tree_tau = ws.plain.tree_tau;
  }
  if (!problem.rowFrames().empty()) {
    forwardKinematics(model, ws.plain, q);
    updateFramePlacements(model, ws.plain);
  }
  // The sole wrench where a row or the objective reads it (a root contact).
  Vector3<S> force, moment;
  bool needs_sole = false;
  for (const Row& row : rows) needs_sole |= rowTraits(row.type).family == RowFamily::ground_wrench;
  for (const auto& f : problem.objectiveWrenchFactors()) needs_sole |= f.contact < 0;
  if (needs_sole) soleWrench(problem.solePlacement(), wrench, force, moment);

  const RowInputs<S> in{
      problem, v, tau, tau_dot, tree_tau, force, moment, ws.plain.frame_placements, contacts};
  for (std::size_t r = 0; r < rows.size(); ++r) out->rows[r] = rowValue(rows[r], in);
  objectiveFactors(problem, in, out->objective);
}

}  // namespace sipline::sip::detail
