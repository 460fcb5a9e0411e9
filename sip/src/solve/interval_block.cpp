// The optimiser's residual block of one evaluation interval (see blocks.hpp): every continuous
// row's Bernstein coefficients and the objective, from the row values at Chebyshev nodes.
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "rows/expressions.hpp"
#include "sipline/bspline.hpp"
#include "solve/block_common.hpp"
#include "solve/blocks.hpp"
#include "taylor_dispatch.hpp"

namespace sipline::sip::detail {

namespace {

// Continuous rows and objective on one evaluation interval.
//
// The optimiser's polynomial of each row is its degree-N interpolant at the N+1 Chebyshev nodes
// s_k = cos((2k+1) pi / (2N+2)) of the interval (in the normalised time s of the Taylor models):
// the dynamics run on plain scalars (double or Jet) at the nodes, and the power coefficients
// c = V^-1 f, the Bernstein coefficients b = B V^-1 f and the objective residuals L^T V^-1 f are
// fixed linear maps of the node values f. This is the same templated code as the Taylor models
// (the interpolant and the truncated Taylor polynomial agree to the truncation order), at a
// fraction of the cost of Taylor arithmetic on Jets; the certificate is always the rigorous
// Taylor model's.
template <int N>
class IntervalResidual final : public LabelledBlock {
 public:
  IntervalResidual(const Problem& p, int interval, const ResidualOptions& /*options*/,
                   std::shared_ptr<const Tightening> tightening)
      : p_(p),
        interval_(interval),
        layout_(p, p.intervalBlocks(interval)),
        tightening_(std::move(tightening)) {
    const int k = p.splineOrder(), m = p.numControlPoints();
    const BSpline unit(k, p.knots(), Eigen::MatrixXd::Identity(m, m));
    const int span = p.intervalSpan(interval);
    first_ = unit.spanFirstControlPoint(span);
    const auto [ua, ub] = p.intervalParameter(interval);
    half_u_ = 0.5 * (ub - ua);
    const double mid_u = 0.5 * (ua + ub);
    Eigen::MatrixXd vandermonde(N + 1, N + 1);
    for (int node = 0; node <= N; ++node) {
      const double sk = std::cos((2.0 * node + 1.0) * M_PI / (2.0 * (N + 1)));
      for (int c = 0; c <= N; ++c) vandermonde(node, c) = std::pow(sk, c);
      const double u = mid_u + half_u_ * sk;
      for (int d = 0; d <= 3; ++d) {
        const Eigen::VectorXd all = unit.evaluate(u, d);
        for (int i = 0; i < k; ++i) basis_[d][node][i] = all[first_ + i];
      }
    }
    const Eigen::MatrixXd inv_v = vandermonde.inverse();
    bern_ = bernsteinMatrix(N) * inv_v;
    Eigen::MatrixXd gram(N + 1, N + 1);
    for (int a = 0; a <= N; ++a) {
      for (int b = 0; b <= N; ++b) gram(a, b) = (a + b) % 2 == 0 ? 2.0 / (a + b + 1) : 0.0;
    }
    const Eigen::MatrixXd lower = Eigen::LLT<Eigen::MatrixXd>(gram).matrixL();
    objective_map_ = lower.transpose() * inv_v;
    // Rows: per continuous row and Bernstein coefficient, hi side then lo side (finite ones).
    for (std::size_t r = 0; r < p.rows().size(); ++r) {
      const Row& row = p.rows()[r];
      for (int i = 0; i <= N; ++i) {
        if (std::isfinite(row.hi)) entries_.push_back({static_cast<int>(r), i, +1});
        if (std::isfinite(row.lo)) entries_.push_back({static_cast<int>(r), i, -1});
      }
    }
    num_objective_ = static_cast<int>(p.objectiveJoints().size()) * (N + 1);
  }

  int numRows() const override { return static_cast<int>(entries_.size()) + num_objective_; }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int row) const override {
    return row < static_cast<int>(entries_.size()) ? RowKind::inequality : RowKind::objective;
  }
  std::string label(int row) const override {
    const std::string where = " on interval " + std::to_string(interval_);
    if (row < static_cast<int>(entries_.size())) {
      const auto& e = entries_[static_cast<std::size_t>(row)];
      return p_.rows()[static_cast<std::size_t>(e.row)].name + (e.side > 0 ? " <= hi" : " >= lo") +
             " (Bernstein " + std::to_string(e.index) + ")" + where;
    }
    return "objective" + where;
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
    int row, index, side;
  };

  template <class T>
  void run(const std::vector<const double*>& params, int start, std::vector<T>* out) const {
    const int n = p_.numJoints(), k = p_.splineOrder();
    const int tpos = static_cast<int>(layout_.blocks.size()) - 1;
    const T t_dur =
        variable<T>(params[static_cast<std::size_t>(tpos)][0], layout_.offset[tpos], start);
    const T inv_t = constant<T>(1.0) / t_dur;
    const T scale_d[4] = {constant<T>(1.0), inv_t, inv_t * inv_t, inv_t * inv_t * inv_t};
    // Control points of the span's K columns, as scalars.
    std::vector<T> cp(static_cast<std::size_t>(k * n));
    for (int i = 0; i < k; ++i) {
      const int col = first_ + i;
      const int b = p_.columnBlock(col);
      const int bp = b < 0 ? -1 : layout_.position(b);
      for (int j = 0; j < n; ++j) {
        cp[static_cast<std::size_t>(i * n + j)] =
            b < 0 ? constant<T>(p_.fixedValue(col, j))
                  : variable<T>(params[static_cast<std::size_t>(bp)][j], layout_.offset[bp] + j,
                                start);
      }
    }
    const std::size_t nr = p_.rows().size(), no = p_.objectiveJoints().size();
    std::vector<T> f((nr + no) * (N + 1), constant<T>(0.0));  // node values, row-major by row
    Workspace<T>& ws = threadWorkspace<T>(p_.model());
    Expressions<T> ex;
    std::array<VectorX<T>, 4> in;
    for (auto& x : in) x.resize(n);
    for (int node = 0; node <= N; ++node) {
      for (int d = 0; d <= 3; ++d) {
        for (int j = 0; j < n; ++j) {
          T acc = constant<T>(0.0);
          for (int i = 0; i < k; ++i) {
            const double w = basis_[d][node][i];
            if (w != 0.0) acc += w * cp[static_cast<std::size_t>(i * n + j)];
          }
          in[d][j] = d == 0 ? acc : acc * scale_d[d];
        }
      }
      computeExpressions(p_, in[0], in[1], in[2], in[3], ws, &ex);
      for (std::size_t r = 0; r < nr; ++r) f[r * (N + 1) + node] = ex.rows[r];
      for (std::size_t o = 0; o < no; ++o) f[(nr + o) * (N + 1) + node] = ex.objective[o];
    }

    out->assign(static_cast<std::size_t>(numRows()), constant<T>(0.0));
    const Tightening* tight = tightening_.get();
    const bool have_rem = tight != nullptr && !tight->remainder.empty();
    int current = -1;
    std::array<T, N + 1> b{};
    double rl = 0.0, rh = 0.0, lo = 0.0, hi = 0.0;
    for (std::size_t e = 0; e < entries_.size(); ++e) {
      const Entry& en = entries_[e];
      const Row& row = p_.rows()[static_cast<std::size_t>(en.row)];
      if (en.row != current) {
        current = en.row;
        const T* fr = &f[static_cast<std::size_t>(en.row) * (N + 1)];
        for (int i = 0; i <= N; ++i) {
          T acc = constant<T>(0.0);
          for (int s = 0; s <= N; ++s) acc += bern_(i, s) * fr[s];
          b[i] = acc;
        }
        rl = rh = 0.0;
        if (have_rem) {
          const Interval& r = tight->remainder[static_cast<std::size_t>(interval_)]
                                              [static_cast<std::size_t>(en.row)];
          rl = r.lower();
          rh = r.upper();
        }
        // Limits moved inward by the safety fraction of max(|limit|, 1 / scale).
        const double sf = tight != nullptr ? tight->safety : 0.0;
        const double unit = 1.0 / row.scale;
        lo = std::isfinite(row.lo) ? row.lo + sf * std::max(std::fabs(row.lo), unit) : row.lo;
        hi = std::isfinite(row.hi) ? row.hi - sf * std::max(std::fabs(row.hi), unit) : row.hi;
      }
      (*out)[e] = en.side > 0 ? row.scale * (b[en.index] + (rh - hi))
                              : row.scale * ((lo - rl) - b[en.index]);
    }
    // Objective: r = sqrt(2 w T hw) L^T c, c = V^-1 f.
    if (num_objective_ > 0) {
      using std::sqrt;
      const double scale = tight != nullptr ? tight->objective_scale : 1.0;
      const T fac = std::sqrt(2.0 * p_.objective().weight * scale * half_u_) * sqrt(t_dur);
      std::size_t o = entries_.size();
      for (std::size_t q = 0; q < no; ++q) {
        const T* fo = &f[(nr + q) * (N + 1)];
        for (int a = 0; a <= N; ++a) {
          T acc = constant<T>(0.0);
          for (int s = 0; s <= N; ++s) acc += objective_map_(a, s) * fo[s];
          (*out)[o++] = fac * acc;
        }
      }
    }
  }

  const Problem& p_;
  int interval_;
  LocalLayout layout_;
  std::shared_ptr<const Tightening> tightening_;
  int first_ = 0;
  double half_u_ = 0.5;
  // basis_[d][node][i]: d-th u-derivative of basis function first_ + i at the node.
  std::array<std::array<std::array<double, 12>, N + 1>, 4> basis_{};
  Eigen::MatrixXd bern_, objective_map_;
  std::vector<Entry> entries_;
  int num_objective_ = 0;
};

}  // namespace

std::shared_ptr<ResidualBlock> makeIntervalResidual(const Problem& problem, int interval,
                                                    const ResidualOptions& options,
                                                    std::shared_ptr<const Tightening> tightening) {
  std::shared_ptr<ResidualBlock> block;
  withTaylorOrder(options.taylor_order, [&]<int N>() {
    block =
        std::make_shared<IntervalResidual<N>>(problem, interval, options, std::move(tightening));
  });
  return block;
}

}  // namespace sipline::sip::detail
