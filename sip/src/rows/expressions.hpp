// The constraint expressions of one time interval, generic over the scalar type (private to sip).
//
// From the joint trajectories on an interval — q, q', q'', q''' as Scalars (double at an instant,
// ceres::Jet at an instant for the optimiser's Jacobians, Interval over a time box,
// TaylorModel<N, M> in normalised time) — compute every continuous row of the problem
// (Problem::rows(), in that order) and the objective's integrand factors (d tau_j / dt or tau_j
// of each objective joint). The extra contacts' wrenches (docs/method.md, section 7) enter the
// dynamics as external wrenches w_c = s_c w^_c on their frames (ContactInputs: the free spline w^_c
// and the envelope s_c, with their time derivatives for d tau / dt); the root's ground wrench is
// then what remains. One rnea (on Dual<Scalar> when torque derivatives are needed) and one
// forward-kinematics pass serve all rows; the ground wrench at the sole frame is F = R^T f,
// M = R^T (n - p x f) with (R, p) the sole placement on the root body. Each row's expression is
// its family's (rows/rows.hpp: rowValue).
// The definitions (expressions.hxx) are instantiated once per scalar type: double and Interval
// in instantiate_plain.cpp, the Jet in instantiate_jet.cpp, the Taylor models in the generated
// instantiate_order_N.cpp (sip/cmake/instantiate_order.cpp.in).
#pragma once

#include <vector>

#include "rows/row_inputs.hpp"
#include "rows/workspace.hpp"
#include "sipline/dynamics.hpp"
#include "sipline/sip/problem.hpp"

namespace sipline::sip::detail {

template <class S>
struct Expressions {
  std::vector<S> rows;       // one per Problem::rows()
  std::vector<S> objective;  // one per Problem::numObjectiveFactors()
};

// With a free base (Problem::freeBase): the torques (and rates) with the supports' derived
// wrenches acting, and in `rows_in` the contact inputs the rows read (expressions.hxx,
// supportWrenches): each support's wrench is rows_in's envelope times its wrench entries.
template <class S>
void freeBaseDynamics(const Problem& problem, const VectorX<S>& q, const VectorX<S>& v,
                      const VectorX<S>& a, const VectorX<S>& jerk, const ContactInputs<S>& contacts,
                      Workspace<S>& ws, VectorX<S>& tau, VectorX<S>& tau_dot, VectorX<S>& tree_tau,
                      ContactInputs<S>& rows_in);

template <class S>
void computeExpressions(const Problem& problem, const VectorX<S>& q, const VectorX<S>& v,
                        const VectorX<S>& a, const VectorX<S>& jerk,
                        const ContactInputs<S>& contacts, Workspace<S>& ws, Expressions<S>* out);

}  // namespace sipline::sip::detail
