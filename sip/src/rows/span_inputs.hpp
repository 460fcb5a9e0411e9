// The joint trajectories on one evaluation interval, the input of every row expression (private).
//
// On a knot span the joint trajectories are exact polynomials; spanInputs gives q, q', q'', q'''
// on a time box inside evaluation interval i as Taylor models (SpanBasis: the span's basis
// polynomials, combined with the control points; every rounding in the remainder when M is
// rigorous). jointStateAt gives the same four vectors in double at one instant.
#pragma once

#include <array>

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

}  // namespace sipline::sip::detail
