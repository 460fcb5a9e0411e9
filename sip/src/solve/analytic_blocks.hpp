// The interval residual block of blocks.hpp with its Jacobian assembled from the analytic
// dynamics derivatives (dynamics/rnea_derivatives.hpp) instead of Jets — docs/method.md,
// section 5, "Analytic Jacobians". Same rows, same values, same labels as the Jet block (both
// are built on interval_setup.hpp); makeIntervalResidual chooses between them by
// ResidualOptions::jacobian (plan: solver.jacobian, default auto). Tests compare it with the Jet
// block. Every row type is supported (clearance rows through rows/clearance.hpp's
// clearanceGradient; the extra contacts' wrenches in their phases as external wrenches of
// rneaDerivatives, the tree joints' own torques of a model with mimic joints included) except an
// extra contact in its phase whose frame's path from the root has two tree joints driven by one
// coordinate (a mimic joint after the joint it follows) or a mimic multiplier 0:
// std::invalid_argument naming the interval.
#pragma once

#include <memory>
#include <string>

#include "sipline/sip/problem.hpp"
#include "solve/blocks.hpp"

namespace sipline::sip::detail {

// Why interval `interval` cannot have analytic Jacobians ("" when it can): a row active there
// without one, an extra contact in its phase there whose frame's path from the root has two tree
// joints of one coordinate (or a mimic multiplier 0), or parameters
// besides the span's control points, its contacts' wrench points and T.
std::string analyticJacobianSupport(const Problem& problem, int interval);

// std::invalid_argument with analyticJacobianSupport's reason when it is not "".
std::shared_ptr<ResidualBlock> makeAnalyticIntervalResidual(
    const Problem& problem, int interval, const ResidualOptions& options,
    std::shared_ptr<const Tightening> tightening);

// The grid method's block at instant u with analytic Jacobians (the same node derivatives, the
// chain rule through the B-spline basis at u): `values` is the Jet block of the same instant
// (makeGridResiduals), whose rows, labels and plain double values it keeps.
// analyticGridSupport: why not ("" when it can), as for an interval (the mimic path of an extra
// contact in its phase at u); makeAnalyticGridResidual throws std::invalid_argument with it.
std::string analyticGridSupport(const Problem& problem, double u);
std::shared_ptr<ResidualBlock> makeAnalyticGridResidual(
    const Problem& problem, double u, double weight, std::shared_ptr<const Tightening> tightening,
    std::shared_ptr<const ResidualBlock> values);

}  // namespace sipline::sip::detail
