// Definitions of expressions.hpp; included only where a scalar type is instantiated.
#pragma once

#include <span>
#include <stdexcept>

#include "rows/expressions.hpp"
#include "rows/rows.hpp"

namespace sipline::sip::detail {

// The extra contacts' wrenches on the robot w = s w^ (and w' = s' w^ + s w^' with the torque
// rate) in their frames' axes, for the contacts in their phase: into `external` (no rate) or
// `external_dual` (value and rate). With a free base, the supports that carry or take over the
// load (Problem::supportRoles, `roles`) are left out: their wrenches are derived.
template <class S>
void contactWrenches(const Problem& problem, const ContactInputs<S>& contacts,
                     std::vector<ExternalWrench<S>>& external,
                     std::vector<ExternalWrench<Dual<S>>>& external_dual,
                     const Problem::SupportRoles& roles = {}) {
  const bool with_rate = problem.needsTorqueDerivative();
  for (const ExtraContact& c : problem.contacts()) {
    if (!contacts.active[static_cast<std::size_t>(c.index)]) continue;
    if (c.index == roles.carrier || c.index == roles.arriving) continue;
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

// x itself on S, or its value on Dual<S>.
template <class S, class D>
const S& valuePart(const D& x) {
  if constexpr (std::is_same_v<D, S>) {
    return x;
  } else {
    return x.value;
  }
}

// A free base (docs/method.md, section 7, "A free base"): W, the wrench the world must exert on
// the robot (the root wrench at the world origin, the free contacts' wrenches already acting),
// goes to the supports. Alone, the carrier c takes it: w_c = X_c^-1 W. With an arriving support
// b and its ramp sigma, and X_b w^_b its free wrench in the world,
//   w_b = sigma (W + (1 - sigma) X_b w^_b),   w_c = W - w_b = (1 - sigma) (W - sigma X_b w^_b),
// so w_b = 0 at touch-down (sigma = 0), w_c = 0 at lift-off (sigma = 1), their sum is W. The
// rows read the bracketed wrenches (w^ = the wrench over its factor, in the contact's axes: a
// cone or a CoP row holds for w iff for w^ where the factor is > 0, and stays provable where
// the factor vanishes); the factors take the envelopes' place. D is S, or Dual<S> with the
// rates. `place` gives a frame's placement (world), `wrench_hat` a contact's w^ as a Force<D>.
template <class D>
struct SupportWrenches {
  Force<D> carrier_hat, arriving_hat;      // what the rows read, in the frames' axes
  Force<D> carrier_world, arriving_world;  // on the robot, world axes, about the world origin
  D carrier_factor = D(1.0), arriving_factor = D(0.0);
};

// a + s b, componentwise.
template <class D>
Force<D> plusScaled(const Force<D>& a, const D& s, const Force<D>& b) {
  Force<D> r;
  for (int k = 0; k < 3; ++k) {
    r.linear[k] = a.linear[k] + s * b.linear[k];
    r.angular[k] = a.angular[k] + s * b.angular[k];
  }
  return r;
}

template <class D>
SupportWrenches<D> supportWrenches(const Force<D>& world, const Placement<D>& carrier,
                                   const Placement<D>* arriving, const Force<D>* arriving_free,
                                   const D* sigma) {
  SupportWrenches<D> r;
  if (arriving == nullptr) {
    r.carrier_hat = actInv(carrier, world);
    r.carrier_world = world;
    return r;
  }
  const Force<D> free_world = act(*arriving, *arriving_free);
  const D one_less = D(1.0) - *sigma;
  const Force<D> b_hat = plusScaled(world, one_less, free_world);
  const Force<D> c_hat = plusScaled(world, D(0.0) - *sigma, free_world);
  r.arriving_hat = actInv(*arriving, b_hat);
  r.carrier_hat = actInv(carrier, c_hat);
  for (int k = 0; k < 3; ++k) {
    r.arriving_world.linear[k] = *sigma * b_hat.linear[k];
    r.arriving_world.angular[k] = *sigma * b_hat.angular[k];
    r.carrier_world.linear[k] = one_less * c_hat.linear[k];
    r.carrier_world.angular[k] = one_less * c_hat.angular[k];
  }
  r.carrier_factor = one_less;
  r.arriving_factor = *sigma;
  return r;
}

// tau -= J^T w for a wrench w on the robot at a point of body `body` (world axes, about the world
// origin): its virtual work through each joint from the body to the root, z . (n - o x f) for a
// revolute joint and z . f for a prismatic one, with the joint's axis z and origin o the body
// frame's of the last forwardKinematics in `data`. Mimic joints: each tree joint's share
// (tree_tau, when given) and its coordinate's generalized force times the multiplier.
template <class D>
void subtractVirtualWork(const Model& model, const Data<D>& data, int body, const Force<D>& w,
                         VectorX<D>& tau, VectorX<D>* tree_tau) {
  for (int b = body; b > 0; b = model.body(b).parent) {
    const Joint& j = model.treeJoints()[static_cast<std::size_t>(b - 1)];
    const Placement<D>& pl = data.body_placements[static_cast<std::size_t>(b)];
    D g(0.0);
    if (j.type == JointType::revolute) {
      const Vector3<D>& o = pl.translation;
      const Vector3<D>& f = w.linear;
      const D m[3] = {w.angular[0] - (o[1] * f[2] - o[2] * f[1]),
                      w.angular[1] - (o[2] * f[0] - o[0] * f[2]),
                      w.angular[2] - (o[0] * f[1] - o[1] * f[0])};
      g = pl.rotation(0, 2) * m[0] + pl.rotation(1, 2) * m[1] + pl.rotation(2, 2) * m[2];
    } else {
      g = pl.rotation(0, 2) * w.linear[0] + pl.rotation(1, 2) * w.linear[1] +
          pl.rotation(2, 2) * w.linear[2];
    }
    if (tree_tau != nullptr) (*tree_tau)[b - 1] -= g;
    tau[j.coordinate] -= j.multiplier == 1.0 ? g : D(j.multiplier * g);
  }
}

// The supports' wrenches on D (S, or Dual<S> with the rates) from W (`world`) and the placements
// in `data` (of the last forwardKinematics): their bracketed wrenches and factors into `rows_in`
// (what the rows read), their virtual work off `t` (and `tt`). `input(row)` is a contact input
// on D; c carries, b (or nullptr) arrives.
template <class S, class Data, class D, class Input>
void applySupports(const Model& model, const ExtraContact& c, const ExtraContact* b,
                   const Data& data, const Force<D>& world, VectorX<D>& t, VectorX<D>* tt,
                   const Input& input, ContactInputs<S>& rows_in) {
  const auto place = [&](int frame) -> const Placement<D>& {
    return data.frame_placements[static_cast<std::size_t>(frame)];
  };
  Force<D> free;
  D sigma(0.0);
  if (b != nullptr) {
    for (int k = 0; k < 6; ++k) {
      D w = k < b->components ? input(b->row + k) : D(0.0);
      (k < 3 ? free.linear[k] : free.angular[k - 3]) = std::move(w);
    }
    sigma = input(b->ramp_row);
  }
  const SupportWrenches<D> sw =
      supportWrenches(world, place(c.frame), b ? &place(b->frame) : nullptr, b ? &free : nullptr,
                      b ? &sigma : nullptr);
  const auto store = [&](const ExtraContact& k, const Force<D>& hat, const D& factor) {
    for (int e = 0; e < k.components; ++e) {
      rows_in.value[k.row + e] = valuePart<S>(e < 3 ? hat.linear[e] : hat.angular[e - 3]);
    }
    rows_in.value[k.envelopeRow()] = valuePart<S>(factor);
  };
  store(c, sw.carrier_hat, sw.carrier_factor);
  subtractVirtualWork(model, data, model.frame(c.frame).body, sw.carrier_world, t, tt);
  if (b != nullptr) {
    store(*b, sw.arriving_hat, sw.arriving_factor);
    subtractVirtualWork(model, data, model.frame(b->frame).body, sw.arriving_world, t, tt);
  }
}

// freeBaseDynamics with torque rates: rneaDerivative's torques and W with their time derivatives
// as Dual<S>, the placements on Dual<S> too, the supports applied on them.
template <class S>
void freeBaseDynamicsWithRates(const Problem& problem, const VectorX<S>& q, const VectorX<S>& v,
                               const VectorX<S>& a, const VectorX<S>& jerk,
                               const ContactInputs<S>& contacts,
                               const std::vector<ExternalWrench<Dual<S>>>& external,
                               const ExtraContact& c, const ExtraContact* b, Workspace<S>& ws,
                               VectorX<S>& tau, VectorX<S>& tau_dot, VectorX<S>& tree_tau,
                               ContactInputs<S>& rows_in) {
  using D = Dual<S>;
  const Model& model = problem.model();
  const bool mimic = model.hasMimicJoints();
  auto d =
      rneaDerivative(model, ws.dual, q, v, a, jerk, std::span<const ExternalWrench<D>>(external));
  Force<D> world;
  VectorX<D> t(d.tau.size()), tt;
  for (int k = 0; k < 3; ++k) {
    world.linear[k] = D(d.root_wrench.linear[k], d.root_wrench_dot.linear[k]);
    world.angular[k] = D(d.root_wrench.angular[k], d.root_wrench_dot.angular[k]);
  }
  for (Eigen::Index j = 0; j < t.size(); ++j) t[j] = D(d.tau[j], d.tau_dot[j]);
  if (mimic) {
    tt.resize(d.tree_tau.size());
    for (Eigen::Index j = 0; j < tt.size(); ++j) tt[j] = D(d.tree_tau[j], d.tree_tau_dot[j]);
  }
  VectorX<D> qd(q.size());
  for (Eigen::Index j = 0; j < q.size(); ++j) qd[j] = D(q[j], v[j]);
  forwardKinematics(model, ws.dual, qd);
  updateFramePlacements(model, ws.dual);
  applySupports(
      model, c, b, ws.dual, world, t, mimic ? &tt : nullptr,
      [&](int row) { return D(contacts.value[row], contacts.rate[row]); }, rows_in);
  tau.resize(t.size());
  tau_dot.resize(t.size());
  for (Eigen::Index j = 0; j < t.size(); ++j) {
    tau[j] = std::move(t[j].value);
    tau_dot[j] = std::move(t[j].tangent);
  }
  if (mimic) {
    tree_tau.resize(tt.size());
    for (Eigen::Index j = 0; j < tt.size(); ++j) tree_tau[j] = std::move(tt[j].value);
  }
}

// The free-base dynamics: rnea with the free contacts (the torques tau0 and W), W to the supports
// (supportWrenches), and their virtual work taken off tau0 (subtractVirtualWork: the torques
// with them acting; an rnea with them would leave a root wrench of 0 up to rounding). `rows_in`
// gets the contact inputs the rows read: the supports' bracketed wrenches and their factors as
// envelopes.
template <class S>
void freeBaseDynamics(const Problem& problem, const VectorX<S>& q, const VectorX<S>& v,
                      const VectorX<S>& a, const VectorX<S>& jerk, const ContactInputs<S>& contacts,
                      Workspace<S>& ws, VectorX<S>& tau, VectorX<S>& tau_dot, VectorX<S>& tree_tau,
                      ContactInputs<S>& rows_in) {
  const Model& model = problem.model();
  const Problem::SupportRoles roles = problem.supportRoles(contacts.active);
  if (roles.carrier < 0) {
    throw std::logic_error("freeBaseDynamics: no support in contact (Problem::resolveSupports)");
  }
  const ExtraContact& c = problem.contacts()[static_cast<std::size_t>(roles.carrier)];
  const ExtraContact* b =
      roles.arriving < 0 ? nullptr : &problem.contacts()[static_cast<std::size_t>(roles.arriving)];
  std::vector<ExternalWrench<S>> external;
  std::vector<ExternalWrench<Dual<S>>> external_dual;
  contactWrenches(problem, contacts, external, external_dual, roles);
  rows_in = contacts;
  if (problem.needsTorqueDerivative()) {
    freeBaseDynamicsWithRates(problem, q, v, a, jerk, contacts, external_dual, c, b, ws, tau,
                              tau_dot, tree_tau, rows_in);
    return;
  }
  const bool mimic = model.hasMimicJoints();
  tau = rnea(model, ws.plain, q, v, a, std::span<const ExternalWrench<S>>(external));
  if (mimic) tree_tau = ws.plain.tree_tau;
  const Force<S> world = ws.plain.root_wrench;
  forwardKinematics(model, ws.plain, q);
  updateFramePlacements(model, ws.plain);
  applySupports(
      model, c, b, ws.plain, world, tau, mimic ? &tree_tau : nullptr,
      [&](int row) { return S(contacts.value[row]); }, rows_in);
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
  VectorX<S> tau, tau_dot, tree_tau;  // tree_tau: every tree joint's own torque (mimic joints)
  if (problem.freeBase()) {
    ContactInputs<S> rows_in;
    freeBaseDynamics(problem, q, v, a, jerk, contacts, ws, tau, tau_dot, tree_tau, rows_in);
    // The placements of its forward kinematics for the rows (with torque rates, the values of its
    // Dual placements).
    if (problem.needsTorqueDerivative()) {
      for (std::size_t k = 0; k < ws.plain.frame_placements.size(); ++k) {
        const Placement<Dual<S>>& d = ws.dual.frame_placements[k];
        Placement<S>& pl = ws.plain.frame_placements[k];
        for (int i = 0; i < 3; ++i) {
          for (int j = 0; j < 3; ++j) pl.rotation(i, j) = d.rotation(i, j).value;
          pl.translation[i] = d.translation[i].value;
        }
      }
    }
    const Vector3<S> none;
    const RowInputs<S> in{problem, v, tau, tau_dot, tree_tau, none, none, ws.plain.frame_placements,
                          rows_in};
    for (std::size_t r = 0; r < rows.size(); ++r) out->rows[r] = rowValue(rows[r], in);
    objectiveFactors(problem, in, out->objective);
    return;
  }
  std::vector<ExternalWrench<S>> external;
  std::vector<ExternalWrench<Dual<S>>> external_dual;
  contactWrenches(problem, contacts, external, external_dual);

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
