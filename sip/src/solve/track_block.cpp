// The optimiser's objective.track residuals (problem.hpp, TrackTerm): linear in the control
// points, analytic Jacobians.
#include <algorithm>
#include <cmath>

#include "solve/block_common.hpp"
#include "solve/blocks.hpp"

namespace sipline::sip::detail {

namespace {

// Row a of U (G = U^T U, upper triangular and banded: U(a, c) = 0 outside a <= c < a + K) for
// every joint j: sqrt(2 w T_ref) sum_c U(a, c) (P(j, c) - R(j, c)), so that half the sum of
// squares over the blocks is w T_ref sum_j (P_j - R_j)^T G (P_j - R_j), the term less its floor.
class TrackResidual final : public LabelledBlock {
 public:
  TrackResidual(const Problem& p, int row, int last)
      : p_(p), row_(row), last_(last), layout_(p, blocksOf(p, row, last)) {
    const TrackTerm& t = *p.track();
    gain_ = std::sqrt(2.0 * t.weight * t.duration);
  }

  static std::vector<int> blocksOf(const Problem& p, int first, int last) {
    std::vector<int> cols;
    for (int c = first; c <= last; ++c) cols.push_back(c);
    return parameterBlocksOf(p, cols);
  }

  int numRows() const override { return p_.numJoints(); }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int) const override { return RowKind::objective; }
  std::string label(int row) const override {
    return "track[" + p_.model().joints()[static_cast<std::size_t>(row)].name + "] (Gram row " +
           std::to_string(row_) + ")";
  }

  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    const TrackTerm& t = *p_.track();
    const int n = p_.numJoints();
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
      for (int col = row_; col <= last_; ++col) {
        const double u = t.gram_factor(row_, col);
        if (u == 0.0) continue;
        const int b = p_.columnBlock(col);
        const double pj = b < 0 ? p_.fixedValue(col, j)
                                : params[static_cast<std::size_t>(layout_.position(b))][j];
        value += u * (pj - t.reference(j, col));
        if (jacobians == nullptr || b < 0) continue;
        double* jac = (*jacobians)[static_cast<std::size_t>(layout_.position(b))];
        if (jac != nullptr) jac[j * p_.blockSizes()[b] + j] += gain_ * u;
      }
      values[j] = gain_ * value;
    }
    return true;
  }

 private:
  const Problem& p_;
  int row_, last_;
  LocalLayout layout_;
  double gain_ = 0.0;
};

}  // namespace

std::vector<std::shared_ptr<ResidualBlock>> makeTrackResiduals(const Problem& problem) {
  std::vector<std::shared_ptr<ResidualBlock>> out;
  const TrackTerm* t = problem.track();
  if (t == nullptr) return out;
  const int m = problem.numControlPoints();
  for (int a = 0; a < m; ++a) {
    // The row's nonzero columns (its band), at least one of them free.
    int last = a;
    for (int c = a; c < m; ++c) {
      if (t->gram_factor(a, c) != 0.0) last = c;
    }
    bool free = false;
    for (int c = a; c <= last; ++c) free = free || problem.columnBlock(c) >= 0;
    if (free) out.push_back(std::make_shared<TrackResidual>(problem, a, last));
  }
  return out;
}

}  // namespace sipline::sip::detail
