// The grid method's residual blocks: every continuous row at one instant.
#include <algorithm>
#include <cmath>

#include "rows/expressions.hpp"
#include "sipline/bspline.hpp"
#include "solve/analytic_blocks.hpp"
#include "solve/block_common.hpp"
#include "solve/blocks.hpp"

namespace sipline::sip::detail {

namespace {

// The grid method: all continuous rows at one instant u = t / T (and a trapezoid objective term).
class GridResidual final : public LabelledBlock {
 public:
  GridResidual(const Problem& p, double u, double weight, std::shared_ptr<const Tightening> state)
      : p_(p),
        u_(u),
        weight_(weight),
        state_(std::move(state)),
        b_(basisAt(p, u)),
        cols_(columnsOf(b_)),
        layout_(p, parameterBlocksAt(p, cols_, u)) {
    for (const ExtraContact& c : p.contacts()) active_.push_back(c.activeAt(u) ? 1 : 0);
    for (std::size_t r = 0; r < p.rows().size(); ++r) {
      if (!p.rowActiveAt(static_cast<int>(r), u)) continue;  // outside its contact's phase
      if (std::isfinite(p.rows()[r].hi)) entries_.push_back({static_cast<int>(r), +1});
      if (std::isfinite(p.rows()[r].lo)) entries_.push_back({static_cast<int>(r), -1});
    }
  }
  int numRows() const override {
    return static_cast<int>(entries_.size()) + p_.numObjectiveFactors();
  }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int row) const override {
    return row < static_cast<int>(entries_.size()) ? RowKind::inequality : RowKind::objective;
  }
  std::string label(int row) const override {
    if (row >= static_cast<int>(entries_.size())) return "objective at u = " + std::to_string(u_);
    const auto& e = entries_[static_cast<std::size_t>(row)];
    return p_.rows()[static_cast<std::size_t>(e.row)].name + (e.side > 0 ? " <= hi" : " >= lo") +
           " at u = " + std::to_string(u_);
  }
  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    return evaluateInPasses(
        [&](auto* out, int start) {
          run<typename std::decay_t<decltype(*out)>::value_type>(params, start, out);
        },
        layout_, p_, numRows(), values, jacobians);
  }

 private:
  struct Entry {
    int row, side;
  };
  template <class T>
  void run(const std::vector<const double*>& params, int start, std::vector<T>* out) const {
    const int n = p_.numJoints();
    const int tpos = static_cast<int>(layout_.blocks.size()) - 1;
    const T t_dur =
        variable<T>(params[static_cast<std::size_t>(tpos)][0], layout_.offset[tpos], start);
    const T inv_t = constant<T>(1.0) / t_dur;
    std::array<VectorX<T>, 4> in;
    for (auto& x : in) x = VectorX<T>::Constant(n, constant<T>(0.0));
    for (int c : cols_) {
      const int b = p_.columnBlock(c);
      const int bp = b < 0 ? -1 : layout_.position(b);
      for (int j = 0; j < n; ++j) {
        const T pj = b < 0 ? constant<T>(p_.fixedValue(c, j))
                           : variable<T>(params[static_cast<std::size_t>(bp)][j],
                                         layout_.offset[bp] + j, start);
        for (int d = 0; d <= 3; ++d) in[d][j] += b_[d][c] * pj;
      }
    }
    T s = inv_t;
    for (int d = 1; d <= 3; ++d, s = s * inv_t) {
      for (int j = 0; j < n; ++j) in[d][j] = in[d][j] * s;
    }
    const auto basis = [&](int d, int col) { return b_[d][col]; };
    const ContactInputs<T> cin =
        contactInputsAt(p_, active_, cols_, basis, inv_t, layout_, params, start);
    Expressions<T> ex;
    computeExpressions(p_, in[0], in[1], in[2], in[3], cin, threadWorkspace<T>(p_.model()), &ex);
    out->assign(static_cast<std::size_t>(numRows()), constant<T>(0.0));
    for (std::size_t e = 0; e < entries_.size(); ++e) {
      const Row& row = p_.rows()[static_cast<std::size_t>(entries_[e].row)];
      const T& v = ex.rows[static_cast<std::size_t>(entries_[e].row)];
      (*out)[e] = entries_[e].side > 0 ? row.scale * (v - row.hi) : row.scale * (row.lo - v);
    }
    using std::sqrt;
    const double scale = state_ != nullptr ? state_->objective_scale : 1.0;
    const T f = std::sqrt(2.0 * p_.objective().weight * scale * weight_) * sqrt(t_dur);
    for (std::size_t k = 0; k < ex.objective.size(); ++k)
      (*out)[entries_.size() + k] = f * ex.objective[k];
  }

  // Values of every basis function's u-derivatives d = 0..3 at u.
  static std::array<Eigen::VectorXd, 4> basisAt(const Problem& p, double u) {
    const int m = p.numControlPoints();
    const BSpline unit(p.splineOrder(), p.knots(), Eigen::MatrixXd::Identity(m, m));
    std::array<Eigen::VectorXd, 4> b;
    for (int d = 0; d <= 3; ++d) b[d] = unit.evaluate(u, d);
    return b;
  }
  // Columns with a nonzero basis value or derivative at u.
  static std::vector<int> columnsOf(const std::array<Eigen::VectorXd, 4>& b) {
    std::vector<int> cols;
    for (int c = 0; c < b[0].size(); ++c) {
      bool used = false;
      for (int d = 0; d <= 3; ++d) used = used || b[d][c] != 0.0;
      if (used) cols.push_back(c);
    }
    return cols;
  }
  const Problem& p_;
  double u_, weight_;
  std::shared_ptr<const Tightening> state_;
  std::array<Eigen::VectorXd, 4> b_;
  std::vector<int> cols_;
  LocalLayout layout_;
  std::vector<char> active_;  // per extra contact: in its phase at u
  std::vector<Entry> entries_;
};

}  // namespace

std::vector<std::shared_ptr<ResidualBlock>> makeGridResiduals(
    const Problem& problem, int points, std::shared_ptr<const Tightening> state,
    JacobianMode jacobian) {
  std::vector<std::shared_ptr<ResidualBlock>> out;
  const int m = std::max(2, points);
  for (int k = 0; k < m; ++k) {
    const double u = static_cast<double>(k) / (m - 1);
    const double w = ((k == 0 || k == m - 1) ? 0.5 : 1.0) / (m - 1);  // trapezoid weight in u
    auto block = std::make_shared<GridResidual>(problem, u, w, state);
    if (jacobian == JacobianMode::analytic ||
        (jacobian == JacobianMode::automatic && analyticGridSupport(problem, u).empty())) {
      out.push_back(makeAnalyticGridResidual(problem, u, w, state, std::move(block)));
    } else {
      out.push_back(std::move(block));
    }
  }
  return out;
}

namespace {

// Blocks on the same parameter blocks as one: their rows one after the other (row-major
// Jacobians per parameter block stack along the rows, so each part writes its own rows).
class ConcatenatedBlock final : public LabelledBlock {
 public:
  ConcatenatedBlock(const Problem& p, std::vector<std::shared_ptr<ResidualBlock>> parts)
      : parts_(std::move(parts)), blocks_(parts_.front()->blocks()) {
    for (const int b : blocks_) sizes_.push_back(p.blockSizes()[b]);
    for (const auto& part : parts_) {
      first_.push_back(rows_);
      rows_ += part->numRows();
    }
  }
  int numRows() const override { return rows_; }
  const std::vector<int>& blocks() const override { return blocks_; }
  RowKind kind(int row) const override {
    const std::size_t i = part(row);
    return parts_[i]->kind(row - first_[i]);
  }
  std::string label(int row) const override {
    const std::size_t i = part(row);
    return parts_[i]->label(row - first_[i]);
  }
  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    std::vector<double*> jac;
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      if (jacobians != nullptr) {
        jac.assign(jacobians->size(), nullptr);
        for (std::size_t b = 0; b < jac.size(); ++b) {
          if ((*jacobians)[b] != nullptr) {
            jac[b] = (*jacobians)[b] + static_cast<std::ptrdiff_t>(first_[i]) * sizes_[b];
          }
        }
      }
      if (!parts_[i]->evaluate(params, values + first_[i], jacobians != nullptr ? &jac : nullptr))
        return false;
    }
    return true;
  }

 private:
  std::size_t part(int row) const {
    return static_cast<std::size_t>(std::upper_bound(first_.begin(), first_.end(), row) -
                                    first_.begin()) -
           1;
  }
  std::vector<std::shared_ptr<ResidualBlock>> parts_;
  std::vector<int> blocks_, sizes_, first_;
  int rows_ = 0;
};

}  // namespace

std::vector<std::shared_ptr<ResidualBlock>> concatenateRuns(
    const Problem& problem, std::vector<std::shared_ptr<ResidualBlock>> blocks) {
  std::vector<std::shared_ptr<ResidualBlock>> out;
  for (std::size_t i = 0; i < blocks.size();) {
    std::size_t e = i + 1;
    while (e < blocks.size() && blocks[e]->blocks() == blocks[i]->blocks()) ++e;
    if (e == i + 1) {
      out.push_back(std::move(blocks[i]));
    } else {
      out.push_back(std::make_shared<ConcatenatedBlock>(
          problem, std::vector<std::shared_ptr<ResidualBlock>>(
                       std::make_move_iterator(blocks.begin() + static_cast<std::ptrdiff_t>(i)),
                       std::make_move_iterator(blocks.begin() + static_cast<std::ptrdiff_t>(e)))));
    }
    i = e;
  }
  return out;
}

}  // namespace sipline::sip::detail
