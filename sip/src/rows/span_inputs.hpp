// The joint trajectories on one evaluation interval, the input of every row expression (private).
//
// On a knot span the joint trajectories are exact polynomials; spanInputs gives q, q', q'', q'''
// on a time box inside evaluation interval i as Taylor models (SpanBasis: the span's basis
// polynomials, combined with the control points; every rounding in the remainder when M is
// rigorous). jointStateAt gives the same four vectors in double at one instant.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>

#include "rows/expressions.hpp"
#include "sipline/bspline.hpp"
#include "sipline/dynamics.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/taylor.hpp"

namespace sipline::sip::detail {

template <class S>
using JointInputs = std::array<VectorX<S>, 4>;  // q, q', q'', q'''

// Time box [ta, tb] of evaluation interval i at duration T.
inline Interval intervalTime(const Problem& p, int interval, double duration) {
  const auto [ua, ub] = p.intervalParameter(interval);
  return {ua * duration, ub * duration};
}

// q, q', q'', q''' on `time` (within evaluation interval `interval`) as Taylor models.
template <int N, RemainderMode M>
JointInputs<TaylorModel<N, M>> spanInputs(const Problem& p, const BSpline& spline, double duration,
                                          int interval, const Interval& time) {
  const SpanBasis<N, M> basis(spline, p.intervalSpan(interval), duration, time);
  const int n = p.numJoints();
  JointInputs<TaylorModel<N, M>> in;
  for (int d = 0; d <= 3; ++d) {
    in[d].resize(n);
    for (int j = 0; j < n; ++j) in[d][j] = basis.combine(d, spline.controlPoints(), j);
  }
  return in;
}

// q, q', q'', q''' at time t in double.
inline JointInputs<double> jointStateAt(const BSpline& spline, double duration, double t) {
  JointInputs<double> in;
  for (int d = 0; d <= 3; ++d) in[d] = spline.evaluateAtTime(t, duration, d);
  return in;
}

// The contact spline of X (Problem::contactSpline), or none without extra contacts.
inline std::optional<BSpline> contactSplineOf(const Problem& p, const Eigen::VectorXd& x) {
  if (p.contacts().empty()) return std::nullopt;
  return p.contactSpline(x);
}
inline const BSpline* get(const std::optional<BSpline>& s) { return s ? &*s : nullptr; }

// The contact spline's value and rate on `time` (within evaluation interval `interval`) as
// Taylor models, for the contacts in their phase on that interval.
template <int N, RemainderMode M>
ContactInputs<TaylorModel<N, M>> spanContactInputs(const Problem& p, const BSpline* contact_spline,
                                                   double duration, int interval,
                                                   const Interval& time) {
  ContactInputs<TaylorModel<N, M>> in;
  const auto& contacts = p.contacts();
  in.active.assign(contacts.size(), 0);
  if (contacts.empty()) return in;
  const SpanBasis<N, M> basis(*contact_spline, p.intervalSpan(interval), duration, time);
  in.value.resize(p.numContactRows());
  in.rate.resize(p.numContactRows());
  for (const ExtraContact& c : contacts) {
    if (!c.activeOn(interval)) continue;
    in.active[static_cast<std::size_t>(c.index)] = 1;
    for (int r = c.row; r <= c.lastRow(); ++r) {
      in.value[r] = basis.combine(0, contact_spline->controlPoints(), r);
      in.rate[r] = basis.combine(1, contact_spline->controlPoints(), r);
    }
  }
  return in;
}

// The extra contacts' wrenches w = s w^ in double (those in their phase), for rnea.
inline std::vector<ExternalWrench<double>> contactWrenches(const Problem& p,
                                                           const ContactInputs<double>& in) {
  std::vector<ExternalWrench<double>> out;
  for (const ExtraContact& c : p.contacts()) {
    if (!in.active[static_cast<std::size_t>(c.index)]) continue;
    ExternalWrench<double> e{c.frame, {}};
    e.wrench.linear.setZero();
    e.wrench.angular.setZero();
    const double s = in.value[c.envelopeRow()];
    for (int k = 0; k < c.components; ++k) {
      (k < 3 ? e.wrench.linear[k] : e.wrench.angular[k - 3]) = s * in.value[c.row + k];
    }
    out.push_back(e);
  }
  return out;
}

// The same at time t in double: the contacts in their phase on evaluation interval `interval`,
// or (interval < 0) at u = t / T.
inline ContactInputs<double> contactStateAt(const Problem& p, const BSpline* contact_spline,
                                            double duration, double t, int interval) {
  ContactInputs<double> in;
  const auto& contacts = p.contacts();
  in.active.assign(contacts.size(), 0);
  if (contacts.empty()) return in;
  if (contact_spline == nullptr) {
    throw std::logic_error(
        "contactStateAt: a problem with extra contacts needs its contact spline");
  }
  in.value = contact_spline->evaluateAtTime(t, duration, 0);
  in.rate = contact_spline->evaluateAtTime(t, duration, 1);
  for (const ExtraContact& c : contacts) {
    in.active[static_cast<std::size_t>(c.index)] =
        interval >= 0 ? c.activeOn(interval) : c.activeAt(t / duration);
  }
  return in;
}

}  // namespace sipline::sip::detail
