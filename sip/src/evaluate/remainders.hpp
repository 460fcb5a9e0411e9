// The optimiser's tightening (private to sip): every row's rigorous remainder on every interval.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "sipline/sip/problem.hpp"
#include "sipline/taylor.hpp"

namespace sipline::sip::detail {

// [interval][row]: the rigorous order-N model's remainder plus its Bernstein conversion error.
std::vector<std::vector<Interval>> rowRemainders(const Problem& problem, const Eigen::VectorXd& x,
                                                 int taylor_order, int threads);

}  // namespace sipline::sip::detail
