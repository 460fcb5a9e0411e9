// The optimiser's residual block of the instant rows at one fraction of the duration.
#include <algorithm>
#include <cmath>

#include "rows/workspace.hpp"
#include "sipline/bspline.hpp"
#include "solve/block_common.hpp"
#include "solve/blocks.hpp"

namespace sipline::sip::detail {

namespace {

// Instant rows at one fraction alpha of the duration.
class InstantResidual final : public LabelledBlock {
 public:
  InstantResidual(const Problem& p, double at, std::vector<int> rows)
      : p_(p),
        at_(at),
        rows_(std::move(rows)),
        cols_(columnsAt(p, at)),
        layout_(p, parameterBlocksOf(p, cols_)) {
    const int m = p.numControlPoints();
    const BSpline unit(p.splineOrder(), p.knots(), Eigen::MatrixXd::Identity(m, m));
    b0_ = unit.evaluate(at, 0);
    b1_ = unit.evaluate(at, 1);
  }

  int numRows() const override { return static_cast<int>(rows_.size()); }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int) const override { return RowKind::equality; }
  std::string label(int row) const override {
    const auto& r =
        p_.instantRows()[static_cast<std::size_t>(rows_[static_cast<std::size_t>(row)])];
    return r.name + " at t = " + std::to_string(at_) + " T";
  }

  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    return evaluateInPasses(
        [&](auto* out, int start) {
          run<typename std::decay_t<decltype(*out)>::value_type>(params, start, out);
        },
        layout_, p_, numRows(), values, jacobians);
  }

  // The columns whose basis function or its derivative is nonzero at u = at.
  static std::vector<int> columnsAt(const Problem& p, double at) {
    const int m = p.numControlPoints();
    const BSpline unit(p.splineOrder(), p.knots(), Eigen::MatrixXd::Identity(m, m));
    const Eigen::VectorXd b0 = unit.evaluate(at, 0), b1 = unit.evaluate(at, 1);
    std::vector<int> cols;
    for (int c = 0; c < m; ++c) {
      if (b0[c] != 0.0 || b1[c] != 0.0) cols.push_back(c);
    }
    return cols;
  }

 private:
  template <class T>
  void run(const std::vector<const double*>& params, int start, std::vector<T>* out) const {
    const int n = p_.numJoints();
    const int tpos = static_cast<int>(layout_.blocks.size()) - 1;
    const T t_dur =
        variable<T>(params[static_cast<std::size_t>(tpos)][0], layout_.offset[tpos], start);
    const T inv_t = constant<T>(1.0) / t_dur;
    VectorX<T> q = VectorX<T>::Constant(n, constant<T>(0.0)), v = q;
    for (int c : cols_) {
      const int b = p_.columnBlock(c);
      const int bp = b < 0 ? -1 : layout_.position(b);
      for (int j = 0; j < n; ++j) {
        const T pj = b < 0 ? constant<T>(p_.fixedValue(c, j))
                           : variable<T>(params[static_cast<std::size_t>(bp)][j],
                                         layout_.offset[bp] + j, start);
        q[j] += b0_[c] * pj;
        v[j] += b1_[c] * pj;
      }
    }
    for (int j = 0; j < n; ++j) v[j] = v[j] * inv_t;
    Data<T>& data = threadWorkspace<T>(p_.model()).plain;
    forwardKinematics(p_.model(), data, q, v);
    out->assign(rows_.size(), constant<T>(0.0));
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      const auto& ir = p_.instantRows()[static_cast<std::size_t>(rows_[r])];
      T e;
      if (ir.type == InstantType::position) {
        e = framePlacement(p_.model(), data, ir.frame).translation[ir.component];
      } else {
        e = frameVelocity(p_.model(), data, ir.frame).linear[ir.component];
      }
      // Scaled by the target's magnitude (not the tolerance): an equality of size O(1) next to
      // the other rows; convergence (1e-4 scaled) is well inside the certified tolerance.
      (*out)[r] = (e - ir.target) * (1.0 / std::max(std::fabs(ir.target), 0.1));
    }
  }

  const Problem& p_;
  double at_;
  std::vector<int> rows_;
  std::vector<int> cols_;  // columns with a nonzero basis value or derivative at the instant
  LocalLayout layout_;
  Eigen::VectorXd b0_, b1_;
};

}  // namespace

std::vector<std::shared_ptr<ResidualBlock>> makeInstantResiduals(const Problem& problem) {
  std::vector<std::shared_ptr<ResidualBlock>> out;
  std::vector<double> alphas;
  for (const auto& r : problem.instantRows()) {
    if (std::find(alphas.begin(), alphas.end(), r.at) == alphas.end()) alphas.push_back(r.at);
  }
  for (double a : alphas) {
    std::vector<int> rows;
    for (std::size_t i = 0; i < problem.instantRows().size(); ++i) {
      if (problem.instantRows()[i].at == a) rows.push_back(static_cast<int>(i));
    }
    out.push_back(std::make_shared<InstantResidual>(problem, a, rows));
  }
  return out;
}

}  // namespace sipline::sip::detail
