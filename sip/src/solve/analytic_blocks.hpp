// Prototype (issue 14, step 2): the interval residual block of blocks.hpp with its Jacobian
// assembled from the analytic dynamics derivatives (dynamics/rnea_derivatives.hpp) instead of
// Jets — the design of docs/method.md, section 5, "Analytic Jacobians". Same rows, same values as
// makeIntervalResidual; not used by plan() yet (tests compare it with the Jet block).
// Clearance rows are not supported yet: std::invalid_argument naming the first such row.
#pragma once

#include <memory>

#include "sipline/sip/problem.hpp"
#include "solve/blocks.hpp"

namespace sipline::sip::detail {

std::shared_ptr<ResidualBlock> makeAnalyticIntervalResidual(
    const Problem& problem, int interval, const ResidualOptions& options,
    std::shared_ptr<const Tightening> tightening);

}  // namespace sipline::sip::detail
