// The shared setup of the interval residual blocks (interval_setup.hpp).
#include "solve/interval_setup.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "sipline/bspline.hpp"

namespace sipline::sip::detail {

IntervalSetup::IntervalSetup(const Problem& p, int interval_index, int n)
    : interval(interval_index), degree(n) {
  const int k = p.splineOrder(), m = p.numControlPoints();
  const BSpline unit(k, p.knots(), Eigen::MatrixXd::Identity(m, m));
  first = unit.spanFirstControlPoint(p.intervalSpan(interval));
  const auto [ua, ub] = p.intervalParameter(interval);
  half_u = 0.5 * (ub - ua);
  const double mid_u = 0.5 * (ua + ub);
  Eigen::MatrixXd vandermonde(n + 1, n + 1);
  for (auto& b : basis) b.resize(n + 1, k);
  for (int node = 0; node <= n; ++node) {
    const double sk = std::cos((2.0 * node + 1.0) * M_PI / (2.0 * (n + 1)));
    for (int c = 0; c <= n; ++c) vandermonde(node, c) = std::pow(sk, c);
    for (int d = 0; d <= 3; ++d) {
      const Eigen::VectorXd all = unit.evaluate(mid_u + half_u * sk, d);
      for (int i = 0; i < k; ++i) basis[d](node, i) = all[first + i];
    }
  }
  const Eigen::MatrixXd inv_v = vandermonde.inverse();
  bern = bernsteinMatrix(n) * inv_v;
  // The objective: |r|^2 / 2 = w T h_u c^T G c with G_ab = int_{-1}^{1} s^(a+b) ds = L L^T.
  Eigen::MatrixXd gram(n + 1, n + 1);
  for (int a = 0; a <= n; ++a) {
    for (int b = 0; b <= n; ++b) gram(a, b) = (a + b) % 2 == 0 ? 2.0 / (a + b + 1) : 0.0;
  }
  const Eigen::MatrixXd lower = Eigen::LLT<Eigen::MatrixXd>(gram).matrixL();
  objective_map = lower.transpose() * inv_v;
  for (std::size_t r = 0; r < p.rows().size(); ++r) {
    const Row& row = p.rows()[r];
    if (!p.rowActive(static_cast<int>(r), interval)) continue;  // outside its contact's phase
    for (int i = 0; i <= n; ++i) {
      if (std::isfinite(row.hi)) entries.push_back({static_cast<int>(r), i, +1});
      if (std::isfinite(row.lo)) entries.push_back({static_cast<int>(r), i, -1});
    }
  }
  num_objective = p.numObjectiveFactors() * (n + 1);
}

std::string IntervalSetup::label(const Problem& p, int row) const {
  const std::string where = " on interval " + std::to_string(interval);
  if (row < static_cast<int>(entries.size())) {
    const IntervalEntry& e = entries[static_cast<std::size_t>(row)];
    return p.rows()[static_cast<std::size_t>(e.row)].name + (e.side > 0 ? " <= hi" : " >= lo") +
           " (Bernstein " + std::to_string(e.index) + ")" + where;
  }
  return "objective" + where;
}

TightenedLimits IntervalSetup::limits(const Problem& p, int row_index,
                                      const Tightening* tight) const {
  const Row& row = p.rows()[static_cast<std::size_t>(row_index)];
  TightenedLimits l{row.lo, row.hi, 0.0, 0.0};
  if (tight != nullptr && !tight->remainder.empty()) {
    const Interval& r =
        tight->remainder[static_cast<std::size_t>(interval)][static_cast<std::size_t>(row_index)];
    l.rl = r.lower();
    l.rh = r.upper();
  }
  const double sf = tight != nullptr ? tight->safety : 0.0;
  const double unit = 1.0 / row.scale;
  if (std::isfinite(row.lo)) l.lo = row.lo + sf * std::max(std::fabs(row.lo), unit);
  if (std::isfinite(row.hi)) l.hi = row.hi - sf * std::max(std::fabs(row.hi), unit);
  return l;
}

double IntervalSetup::objectiveFactor(const Problem& p, const Tightening* tight) const {
  const double scale = tight != nullptr ? tight->objective_scale : 1.0;
  return std::sqrt(2.0 * p.objective().weight * scale * half_u);
}

}  // namespace sipline::sip::detail
