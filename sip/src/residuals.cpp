// Residual blocks of the optimiser (see residuals.hpp). This file holds the heavy template
// instantiations: the dynamics on Series<N, ceres::Jet<double, kJetChunk>> and Dual of it.
#include "sipline/sip/residuals.hpp"

#include <ceres/jet.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <type_traits>

#include "sipline/bspline.hpp"
#include "sipline/sip/expressions.hpp"

namespace sipline::sip {

namespace {

using Jet = ceres::Jet<double, kJetChunk>;

// A residual block that can describe its rows.
class LabelledBlock : public ResidualBlock {
 public:
  std::string label(int row) const override = 0;
};

// The scalar type's constant and seeded variable.
template <class T>
T constant(double v) {
  return T(v);
}
template <class T>
T variable(double v, int local, int pass_start) {
  if constexpr (std::is_same_v<T, double>) {
    (void)local;
    (void)pass_start;
    return v;
  } else {
    T j(v);
    const int k = local - pass_start;
    if (k >= 0 && k < kJetChunk) j.v[k] = 1.0;
    return j;
  }
}
template <class T>
double valueOf(const T& x) {
  if constexpr (std::is_same_v<T, double>) {
    return x;
  } else {
    return x.a;
  }
}

// Local variables of a block set: entries of each used parameter block, in order.
struct LocalLayout {
  std::vector<int> blocks;       // parameter blocks (T last)
  std::vector<int> offset;       // local offset of each used block
  int size = 0;
  explicit LocalLayout(const Problem& p, std::vector<int> used) : blocks(std::move(used)) {
    for (int b : blocks) {
      offset.push_back(size);
      size += p.blockSizes()[b];
    }
  }
  int position(int block) const {
    const auto it = std::find(blocks.begin(), blocks.end(), block);
    return it == blocks.end() ? -1 : static_cast<int>(it - blocks.begin());
  }
};

// Writes the derivative parts of `values` (pass covering locals [start, start + kJetChunk)).
template <class T>
void scatterJacobian(const std::vector<T>& values, const LocalLayout& layout, const Problem& p,
                     int start, const std::vector<double*>& jacobians) {
  if constexpr (!std::is_same_v<T, double>) {
    const int rows = static_cast<int>(values.size());
    for (std::size_t bp = 0; bp < layout.blocks.size(); ++bp) {
      double* jac = jacobians[bp];
      if (jac == nullptr) continue;
      const int bs = p.blockSizes()[layout.blocks[bp]];
      for (int e = 0; e < bs; ++e) {
        const int k = layout.offset[bp] + e - start;
        if (k < 0 || k >= kJetChunk) continue;
        for (int r = 0; r < rows; ++r) jac[r * bs + e] = values[static_cast<std::size_t>(r)].v[k];
      }
    }
  }
}

// evaluate() of a block whose run<T>(params, start, &out) computes its rows in scalar type T:
// values only in double; with Jacobians, in passes of kJetChunk seeded locals (starting at
// `start`), values from the first pass. False when a value is not finite (Ceres rejects the step).
template <class Run>
bool evaluateInPasses(const Run& run, const LocalLayout& layout, const Problem& p, int rows, double* values,
                      const std::vector<double*>* jacobians) {
  if (jacobians == nullptr) {
    std::vector<double> v;
    run(&v, 0);
    std::copy(v.begin(), v.end(), values);
  } else {
    std::vector<Jet> v;
    for (int start = 0; start < layout.size; start += kJetChunk) {
      run(&v, start);
      if (start == 0) {
        for (std::size_t r = 0; r < v.size(); ++r) values[r] = v[r].a;
      }
      scatterJacobian(v, layout, p, start, *jacobians);
    }
  }
  return std::all_of(values, values + rows, [](double x) { return std::isfinite(x); });
}

// ---------------------------------------------------------------------------------------------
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
  IntervalResidual(const Problem& p, int interval, const ResidualOptions& options,
                   std::shared_ptr<const Tightening> tightening)
      : p_(p), interval_(interval), layout_(p, p.intervalBlocks(interval)),
        tightening_(std::move(tightening)), objective_scale_(options.objective_scale) {
    const int k = p.order(), m = p.numControlPoints();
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
        [&](auto* out, int start) { run<typename std::decay_t<decltype(*out)>::value_type>(params, start, out); },
        layout_, p_, numRows(), values, jacobians);
  }

 private:
  struct Entry {
    int row, index, side;
  };

  template <class T>
  void run(const std::vector<const double*>& params, int start, std::vector<T>* out) const {
    const int n = p_.numJoints(), k = p_.order();
    const int tpos = static_cast<int>(layout_.blocks.size()) - 1;
    const T t_dur = variable<T>(params[static_cast<std::size_t>(tpos)][0], layout_.offset[tpos], start);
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
                  : variable<T>(params[static_cast<std::size_t>(bp)][j], layout_.offset[bp] + j, start);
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
          const Interval& r = tight->remainder[static_cast<std::size_t>(interval_)][static_cast<std::size_t>(en.row)];
          rl = r.lower();
          rh = r.upper();
        }
        // Limits moved inward by the safety fraction of max(|limit|, 1 / scale).
        const double sf = tight != nullptr ? tight->safety : 0.0;
        const double unit = 1.0 / row.scale;
        lo = std::isfinite(row.lo) ? row.lo + sf * std::max(std::fabs(row.lo), unit) : row.lo;
        hi = std::isfinite(row.hi) ? row.hi - sf * std::max(std::fabs(row.hi), unit) : row.hi;
      }
      (*out)[e] = en.side > 0 ? row.scale * (b[en.index] + (rh - hi)) : row.scale * ((lo - rl) - b[en.index]);
    }
    // Objective: r = sqrt(2 w T hw) L^T c, c = V^-1 f.
    if (num_objective_ > 0) {
      using std::sqrt;
      const double scale = tight != nullptr ? tight->objective_scale : objective_scale_;
      const T fac = std::sqrt(2.0 * p_.spec().objective.weight * scale * half_u_) * sqrt(t_dur);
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
  double objective_scale_;
  int first_ = 0;
  double half_u_ = 0.5;
  // basis_[d][node][i]: d-th u-derivative of basis function first_ + i at the node.
  std::array<std::array<std::array<double, 12>, N + 1>, 4> basis_{};
  Eigen::MatrixXd bern_, objective_map_;
  std::vector<Entry> entries_;
  int num_objective_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Instant rows at one fraction alpha of the duration.
class InstantResidual final : public LabelledBlock {
 public:
  InstantResidual(const Problem& p, double at, std::vector<int> rows)
      : p_(p), at_(at), rows_(std::move(rows)), layout_(p, blocksAt(p, at)) {
    const int k = p.order(), m = p.numControlPoints();
    const BSpline unit(k, p.knots(), Eigen::MatrixXd::Identity(m, m));
    b0_ = unit.evaluate(at, 0);
    b1_ = unit.evaluate(at, 1);
    // Column span of the nonzero basis functions.
    cols_.clear();
    for (int c = 0; c < m; ++c) {
      if (b0_[c] != 0.0 || b1_[c] != 0.0) cols_.push_back(c);
    }
  }

  int numRows() const override { return static_cast<int>(rows_.size()); }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int) const override { return RowKind::equality; }
  std::string label(int row) const override {
    const auto& r = p_.instantRows()[static_cast<std::size_t>(rows_[static_cast<std::size_t>(row)])];
    return r.name + " at t = " + std::to_string(at_) + " T";
  }

  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    return evaluateInPasses(
        [&](auto* out, int start) { run<typename std::decay_t<decltype(*out)>::value_type>(params, start, out); },
        layout_, p_, numRows(), values, jacobians);
  }

  static std::vector<int> blocksAt(const Problem& p, double at) {
    const int k = p.order(), m = p.numControlPoints();
    const BSpline unit(k, p.knots(), Eigen::MatrixXd::Identity(m, m));
    const Eigen::VectorXd b0 = unit.evaluate(at, 0), b1 = unit.evaluate(at, 1);
    std::vector<int> used;
    for (int c = 0; c < m; ++c) {
      if ((b0[c] != 0.0 || b1[c] != 0.0) && p.columnBlock(c) >= 0) used.push_back(p.columnBlock(c));
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    used.push_back(p.durationBlock());
    return used;
  }

 private:
  template <class T>
  void run(const std::vector<const double*>& params, int start, std::vector<T>* out) const {
    const int n = p_.numJoints();
    const int tpos = static_cast<int>(layout_.blocks.size()) - 1;
    const T t_dur = variable<T>(params[static_cast<std::size_t>(tpos)][0], layout_.offset[tpos], start);
    const T inv_t = constant<T>(1.0) / t_dur;
    VectorX<T> q = VectorX<T>::Constant(n, constant<T>(0.0)), v = q;
    for (int c : cols_) {
      const int b = p_.columnBlock(c);
      const int bp = b < 0 ? -1 : layout_.position(b);
      for (int j = 0; j < n; ++j) {
        const T pj = b < 0 ? constant<T>(p_.fixedValue(c, j))
                           : variable<T>(params[static_cast<std::size_t>(bp)][j], layout_.offset[bp] + j, start);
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
  LocalLayout layout_;
  Eigen::VectorXd b0_, b1_;
  std::vector<int> cols_;
};

// ---------------------------------------------------------------------------------------------
// The grid method: all continuous rows at one instant u = t / T (and a trapezoid objective term).
class GridResidual final : public LabelledBlock {
 public:
  GridResidual(const Problem& p, double u, double weight, std::shared_ptr<const Tightening> state)
      : p_(p), u_(u), weight_(weight), state_(std::move(state)), b_(basisAt(p, u)), cols_(columnsOf(b_)),
        layout_(p, blocksOf(p, cols_)) {
    for (std::size_t r = 0; r < p.rows().size(); ++r) {
      if (std::isfinite(p.rows()[r].hi)) entries_.push_back({static_cast<int>(r), +1});
      if (std::isfinite(p.rows()[r].lo)) entries_.push_back({static_cast<int>(r), -1});
    }
  }
  int numRows() const override { return static_cast<int>(entries_.size() + p_.objectiveJoints().size()); }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int row) const override {
    return row < static_cast<int>(entries_.size()) ? RowKind::inequality : RowKind::objective;
  }
  std::string label(int row) const override {
    if (row >= static_cast<int>(entries_.size())) return "objective at u = " + std::to_string(u_);
    const auto& e = entries_[static_cast<std::size_t>(row)];
    return p_.rows()[static_cast<std::size_t>(e.row)].name + (e.side > 0 ? " <= hi" : " >= lo") + " at u = " + std::to_string(u_);
  }
  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    return evaluateInPasses(
        [&](auto* out, int start) { run<typename std::decay_t<decltype(*out)>::value_type>(params, start, out); },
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
    const T t_dur = variable<T>(params[static_cast<std::size_t>(tpos)][0], layout_.offset[tpos], start);
    const T inv_t = constant<T>(1.0) / t_dur;
    std::array<VectorX<T>, 4> in;
    for (auto& x : in) x = VectorX<T>::Constant(n, constant<T>(0.0));
    for (int c : cols_) {
      const int b = p_.columnBlock(c);
      const int bp = b < 0 ? -1 : layout_.position(b);
      for (int j = 0; j < n; ++j) {
        const T pj = b < 0 ? constant<T>(p_.fixedValue(c, j))
                           : variable<T>(params[static_cast<std::size_t>(bp)][j], layout_.offset[bp] + j, start);
        for (int d = 0; d <= 3; ++d) in[d][j] += b_[d][c] * pj;
      }
    }
    T s = inv_t;
    for (int d = 1; d <= 3; ++d, s = s * inv_t) {
      for (int j = 0; j < n; ++j) in[d][j] = in[d][j] * s;
    }
    Expressions<T> ex;
    computeExpressions(p_, in[0], in[1], in[2], in[3], threadWorkspace<T>(p_.model()), &ex);
    out->assign(static_cast<std::size_t>(numRows()), constant<T>(0.0));
    for (std::size_t e = 0; e < entries_.size(); ++e) {
      const Row& row = p_.rows()[static_cast<std::size_t>(entries_[e].row)];
      const T& v = ex.rows[static_cast<std::size_t>(entries_[e].row)];
      (*out)[e] = entries_[e].side > 0 ? row.scale * (v - row.hi) : row.scale * (row.lo - v);
    }
    using std::sqrt;
    const double scale = state_ != nullptr ? state_->objective_scale : 1.0;
    const T f = std::sqrt(2.0 * p_.spec().objective.weight * scale * weight_) * sqrt(t_dur);
    for (std::size_t k = 0; k < ex.objective.size(); ++k) (*out)[entries_.size() + k] = f * ex.objective[k];
  }

  // Values of every basis function's u-derivatives d = 0..3 at u.
  static std::array<Eigen::VectorXd, 4> basisAt(const Problem& p, double u) {
    const int m = p.numControlPoints();
    const BSpline unit(p.order(), p.knots(), Eigen::MatrixXd::Identity(m, m));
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
  // Parameter blocks of those columns (sorted, unique), then T.
  static std::vector<int> blocksOf(const Problem& p, const std::vector<int>& cols) {
    std::vector<int> used;
    for (int c : cols) {
      if (p.columnBlock(c) >= 0) used.push_back(p.columnBlock(c));
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    used.push_back(p.durationBlock());
    return used;
  }

  const Problem& p_;
  double u_, weight_;
  std::shared_ptr<const Tightening> state_;
  std::array<Eigen::VectorXd, 4> b_;
  std::vector<int> cols_;
  LocalLayout layout_;
  std::vector<Entry> entries_;
};

// ---------------------------------------------------------------------------------------------
// Velocity / acceleration limits on a window of control-point columns.
class DerivativeLimitResidual final : public LabelledBlock {
 public:
  // weights: value_j = sum_c w_c P(j, first + c) / T^power; rows (+value/limit - 1), (-value/limit - 1).
  DerivativeLimitResidual(const Problem& p, int first, std::vector<double> weights, int power,
                          Eigen::VectorXd limits, std::string what)
      : p_(p), first_(first), w_(std::move(weights)), power_(power), limits_(std::move(limits)),
        what_(std::move(what)), layout_(p, blocksOf(p, first, static_cast<int>(w_.size()))) {}

  static std::vector<int> blocksOf(const Problem& p, int first, int count) {
    std::vector<int> used;
    for (int c = first; c < first + count; ++c) {
      if (p.columnBlock(c) >= 0) used.push_back(p.columnBlock(c));
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    used.push_back(p.durationBlock());
    return used;
  }

  int numRows() const override { return 2 * p_.numJoints(); }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int) const override { return RowKind::inequality; }
  std::string label(int row) const override {
    return what_ + "[" + p_.model().joints()[static_cast<std::size_t>(row / 2)].name + "] control point " +
           std::to_string(first_) + (row % 2 == 0 ? " <= max" : " >= -max");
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
          std::fill((*jacobians)[bp], (*jacobians)[bp] + numRows() * p_.blockSizes()[layout_.blocks[bp]], 0.0);
        }
      }
    }
    for (int j = 0; j < n; ++j) {
      double value = 0.0;
      for (std::size_t c = 0; c < w_.size(); ++c) {
        const int col = first_ + static_cast<int>(c);
        const int b = p_.columnBlock(col);
        const double pj = b < 0 ? p_.fixedValue(col, j) : params[static_cast<std::size_t>(layout_.position(b))][j];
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

std::shared_ptr<ResidualBlock> makeIntervalResidual(const Problem& problem, int interval,
                                                    const ResidualOptions& options,
                                                    std::shared_ptr<const Tightening> tightening) {
  if (options.order == 5) return std::make_shared<IntervalResidual<5>>(problem, interval, options, std::move(tightening));
  if (options.order == 10) return std::make_shared<IntervalResidual<10>>(problem, interval, options, std::move(tightening));
  throw std::invalid_argument("makeIntervalResidual: order must be 5 or 10, got " + std::to_string(options.order));
}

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

std::vector<std::shared_ptr<ResidualBlock>> makeGridResiduals(const Problem& problem, int points,
                                                              std::shared_ptr<const Tightening> state) {
  std::vector<std::shared_ptr<ResidualBlock>> out;
  const int m = std::max(2, points);
  for (int k = 0; k < m; ++k) {
    const double u = static_cast<double>(k) / (m - 1);
    const double w = ((k == 0 || k == m - 1) ? 0.5 : 1.0) / (m - 1);  // trapezoid weight in u
    out.push_back(std::make_shared<GridResidual>(problem, u, w, state));
  }
  return out;
}

std::vector<std::shared_ptr<ResidualBlock>> makeDerivativeLimitResiduals(const Problem& problem, double safety) {
  std::vector<std::shared_ptr<ResidualBlock>> out;
  const int k = problem.order(), m = problem.numControlPoints();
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
      out.push_back(std::make_shared<DerivativeLimitResidual>(problem, i, std::vector<double>{-c(i), c(i)}, 1,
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

std::string describeRow(const ResidualBlock& block, int row) {
  return block.label(row);
}

}  // namespace sipline::sip
