// The optimiser's residual block of the instant rows at one fraction of the duration.
#include <algorithm>
#include <cmath>

#include "rows/workspace.hpp"
#include "sipline/bspline.hpp"
#include "solve/block_common.hpp"
#include "solve/blocks.hpp"

namespace sipline::sip::detail {

namespace {

// Instant rows at one fraction alpha of the duration. Each row |e(alpha T) - target| <= tolerance
// (docs/problem-format.md) is a range: two scaled inequalities, (e - target - w) s <= 0 and
// (target - w - e) s <= 0, s = 1 / max(|target|, 0.1), so that a value off its target by less
// than w does not drive the penalty up. The half-width w = max(0, tolerance - 2 c / s) keeps
// twice the solver's accepted violation c (scaled, AlmOptions::constraint_tolerance) inside the
// certified tolerance. A row whose w is 0 stays the one scaled equality (e - target) s = 0.

class InstantResidual final : public LabelledBlock {
 public:
  InstantResidual(const Problem& p, double at, std::vector<int> rows, double constraint_tolerance)
      : p_(p),
        at_(at),
        rows_(std::move(rows)),
        cols_(columnsAt(p, at)),
        layout_(p, parameterBlocksOf(p, cols_)) {
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      const auto& ir = p.instantRows()[static_cast<std::size_t>(rows_[r])];
      const double scale = 1.0 / std::max(std::fabs(ir.target), 0.1);
      const double w = std::max(0.0, ir.tolerance - 2.0 * constraint_tolerance / scale);
      if (w > 0.0) {
        out_.push_back({r, Side::upper, scale, w});
        out_.push_back({r, Side::lower, scale, w});
      } else {
        out_.push_back({r, Side::both, scale, 0.0});
      }
    }
    const int m = p.numControlPoints();
    const BSpline unit(p.splineOrder(), p.knots(), Eigen::MatrixXd::Identity(m, m));
    b0_ = unit.evaluate(at, 0);
    b1_ = unit.evaluate(at, 1);
  }

  int numRows() const override { return static_cast<int>(out_.size()); }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int row) const override {
    return out_[static_cast<std::size_t>(row)].side == Side::both ? RowKind::equality
                                                                  : RowKind::inequality;
  }
  std::string label(int row) const override {
    const Out& o = out_[static_cast<std::size_t>(row)];
    const auto& r = p_.instantRows()[static_cast<std::size_t>(rows_[o.row])];
    return r.name + " at t = " + std::to_string(at_) + " T" +
           (o.side == Side::upper   ? " <= target + tolerance"
            : o.side == Side::lower ? " >= target - tolerance"
                                    : "");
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
    std::vector<T> value(rows_.size());
    for (std::size_t r = 0; r < rows_.size(); ++r) {
      const auto& ir = p_.instantRows()[static_cast<std::size_t>(rows_[r])];
      if (ir.type == InstantType::position) {
        value[r] = framePlacement(p_.model(), data, ir.frame).translation[ir.component];
      } else {
        value[r] = frameVelocity(p_.model(), data, ir.frame).linear[ir.component];
      }
    }
    out->assign(out_.size(), constant<T>(0.0));
    for (std::size_t k = 0; k < out_.size(); ++k) {
      // Scaled by the target's magnitude (not the tolerance): rows of size O(1) next to the
      // others.
      const Out& o = out_[k];
      const double target = p_.instantRows()[static_cast<std::size_t>(rows_[o.row])].target;
      const T& e = value[o.row];
      (*out)[k] =
          o.side == Side::lower ? ((target - o.w) - e) * o.scale : (e - (target + o.w)) * o.scale;
    }
  }

  // One optimiser row: a side of instant row rows_[row] (or both: the equality), its scale and
  // half-width.
  enum class Side { upper, lower, both };
  struct Out {
    std::size_t row;
    Side side;
    double scale, w;
  };

  const Problem& p_;
  double at_;
  std::vector<int> rows_;
  std::vector<Out> out_;
  std::vector<int> cols_;  // columns with a nonzero basis value or derivative at the instant
  LocalLayout layout_;
  Eigen::VectorXd b0_, b1_;
};

}  // namespace

std::vector<std::shared_ptr<ResidualBlock>> makeInstantResiduals(const Problem& problem,
                                                                 double constraint_tolerance) {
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
    out.push_back(std::make_shared<InstantResidual>(problem, a, rows, constraint_tolerance));
  }
  return out;
}

}  // namespace sipline::sip::detail
