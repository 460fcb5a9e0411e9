// The optimiser's velocity / acceleration limit blocks on the derivative splines' control points
// (linear in the control points, analytic Jacobians), and the row labels of every block.
#include <algorithm>
#include <cmath>

#include "solve/block_common.hpp"
#include "solve/blocks.hpp"

namespace sipline::sip::detail {

namespace {

// Velocity / acceleration limits on a window of control-point columns.
class DerivativeLimitResidual final : public LabelledBlock {
 public:
  // weights: value_j = sum_c w_c P(j, first + c) / T^power; rows (+value/limit - 1), (-value/limit
  // - 1).
  DerivativeLimitResidual(const Problem& p, int first, std::vector<double> weights, int power,
                          Eigen::VectorXd limits, std::string what)
      : p_(p),
        first_(first),
        w_(std::move(weights)),
        power_(power),
        limits_(std::move(limits)),
        what_(std::move(what)),
        layout_(p, blocksOf(p, first, static_cast<int>(w_.size()))) {}

  static std::vector<int> blocksOf(const Problem& p, int first, int count) {
    std::vector<int> cols(static_cast<std::size_t>(count));
    for (int c = 0; c < count; ++c) cols[static_cast<std::size_t>(c)] = first + c;
    return parameterBlocksOf(p, cols);
  }

  int numRows() const override { return 2 * p_.numJoints(); }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int) const override { return RowKind::inequality; }
  std::string label(int row) const override {
    return what_ + "[" + p_.model().joints()[static_cast<std::size_t>(row / 2)].name +
           "] control point " + std::to_string(first_) + (row % 2 == 0 ? " <= max" : " >= -max");
  }

  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    const int n = p_.numJoints();
    const int tpos = static_cast<int>(layout_.blocks.size()) - 1;
    const double t = params[static_cast<std::size_t>(tpos)][0];
    const double tp = std::pow(t, power_);
    if (jacobians != nullptr) {
      for (std::size_t bp = 0; bp < layout_.blocks.size(); ++bp) {
        if ((*jacobians)[bp] != nullptr) {
          std::fill((*jacobians)[bp],
                    (*jacobians)[bp] + numRows() * p_.blockSizes()[layout_.blocks[bp]], 0.0);
        }
      }
    }
    for (int j = 0; j < n; ++j) {
      double value = 0.0;
      for (std::size_t c = 0; c < w_.size(); ++c) {
        const int col = first_ + static_cast<int>(c);
        const int b = p_.columnBlock(col);
        const double pj = b < 0 ? p_.fixedValue(col, j)
                                : params[static_cast<std::size_t>(layout_.position(b))][j];
        value += w_[c] * pj;
      }
      const double lim = limits_[j];
      const double g = value / (tp * lim);
      values[2 * j] = g - 1.0;
      values[2 * j + 1] = -g - 1.0;
      if (jacobians == nullptr) continue;
      for (std::size_t c = 0; c < w_.size(); ++c) {
        const int b = p_.columnBlock(first_ + static_cast<int>(c));
        if (b < 0) continue;
        const int bp = layout_.position(b);
        double* jac = (*jacobians)[static_cast<std::size_t>(bp)];
        if (jac == nullptr) continue;
        const int bs = p_.blockSizes()[b];
        jac[(2 * j) * bs + j] += w_[c] / (tp * lim);
        jac[(2 * j + 1) * bs + j] -= w_[c] / (tp * lim);
      }
      if (double* jt = (*jacobians)[static_cast<std::size_t>(tpos)]) {
        jt[2 * j] = -power_ * g / t;
        jt[2 * j + 1] = power_ * g / t;
      }
    }
    return true;
  }

 private:
  const Problem& p_;
  int first_;
  std::vector<double> w_;
  int power_;
  Eigen::VectorXd limits_;
  std::string what_;
  LocalLayout layout_;
};

}  // namespace

std::vector<std::shared_ptr<ResidualBlock>> makeDerivativeLimitResiduals(const Problem& problem,
                                                                         double safety) {
  std::vector<std::shared_ptr<ResidualBlock>> out;
  const int k = problem.splineOrder(), m = problem.numControlPoints();
  const Eigen::VectorXd& u = problem.knots();
  // Rows for every joint; a joint without a limit (inf) gives the constant, inactive row -1.
  const bool vel = problem.velocityLimits().array().isFinite().any();
  const bool acc = problem.accelerationLimits().array().isFinite().any();
  // Q_i = c_i (P_{i+1} - P_i), c_i = (K-1) / (u_{i+K} - u_{i+1}).
  const auto c = [&](int i) {
    const double gap = u[i + k] - u[i + 1];
    return gap > 0.0 ? (k - 1) / gap : 0.0;
  };
  const auto touchesFree = [&](int first, int count) {
    for (int col = first; col < first + count; ++col) {
      if (problem.columnBlock(col) >= 0) return true;
    }
    return false;
  };
  if (vel && k >= 2) {
    for (int i = 0; i + 1 < m; ++i) {
      if (!touchesFree(i, 2) || c(i) == 0.0) continue;
      out.push_back(std::make_shared<DerivativeLimitResidual>(
          problem, i, std::vector<double>{-c(i), c(i)}, 1,
          problem.velocityLimits() * (1.0 - safety), "velocity"));
    }
  }
  if (acc && k >= 3) {
    // A_i = d_i (Q_{i+1} - Q_i), d_i = (K-2) / (u_{i+K} - u_{i+2}) on the derivative's knots.
    for (int i = 0; i + 2 < m; ++i) {
      const double gap = u[i + k] - u[i + 2];
      if (!(gap > 0.0) || !touchesFree(i, 3)) continue;
      const double d = (k - 2) / gap;
      out.push_back(std::make_shared<DerivativeLimitResidual>(
          problem, i, std::vector<double>{d * c(i), -d * (c(i) + c(i + 1)), d * c(i + 1)}, 2,
          problem.accelerationLimits() * (1.0 - safety), "acceleration"));
    }
  }
  return out;
}

std::string describeRow(const ResidualBlock& block, int row) { return block.label(row); }

}  // namespace sipline::sip::detail
