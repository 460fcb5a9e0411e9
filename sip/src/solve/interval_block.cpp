// The optimiser's residual block of one evaluation interval (see blocks.hpp): every continuous
// row's Bernstein coefficients and the objective, from the row values at Chebyshev nodes.
#include <algorithm>
#include <array>
#include <cmath>

#include "rows/expressions.hpp"
#include "solve/analytic_blocks.hpp"
#include "solve/block_common.hpp"
#include "solve/blocks.hpp"
#include "solve/interval_setup.hpp"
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
  IntervalResidual(const Problem& p, int interval, std::shared_ptr<const Tightening> tightening)
      : p_(p),
        setup_(p, interval, N),
        layout_(p, p.intervalBlocks(interval)),
        tightening_(std::move(tightening)) {
    for (int c = setup_.first; c < setup_.first + p.splineOrder(); ++c) span_cols_.push_back(c);
    for (const ExtraContact& c : p.contacts()) active_.push_back(c.activeOn(interval) ? 1 : 0);
  }

  int numRows() const override { return setup_.numRows(); }
  const std::vector<int>& blocks() const override { return layout_.blocks; }
  RowKind kind(int row) const override { return setup_.kind(row); }
  std::string label(int row) const override { return setup_.label(p_, row); }

  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    return evaluateInPasses(
        [&](auto* out, int start) {
          run<typename std::decay_t<decltype(*out)>::value_type>(params, start, out);
        },
        layout_, p_, numRows(), values, jacobians);
  }

 private:
  template <class T>
  void run(const std::vector<const double*>& params, int start, std::vector<T>* out) const {
    const int tpos = static_cast<int>(layout_.blocks.size()) - 1;
    const T t_dur =
        variable<T>(params[static_cast<std::size_t>(tpos)][0], layout_.offset[tpos], start);
    const std::vector<T> f = nodeValues(spanControlPoints<T>(params, start), t_dur, params, start);
    out->assign(static_cast<std::size_t>(numRows()), constant<T>(0.0));
    bernsteinRows(f, out);
    objectiveResiduals(f, t_dur, out);
  }

  // Control points of the span's K columns, as scalars: [i * n + j] column i, joint j.
  template <class T>
  std::vector<T> spanControlPoints(const std::vector<const double*>& params, int start) const {
    const int n = p_.numJoints(), k = p_.splineOrder();
    std::vector<T> cp(static_cast<std::size_t>(k * n));
    for (int i = 0; i < k; ++i) {
      const int col = setup_.first + i;
      const int b = p_.columnBlock(col);
      const int bp = b < 0 ? -1 : layout_.position(b);
      for (int j = 0; j < n; ++j) {
        cp[static_cast<std::size_t>(i * n + j)] =
            b < 0 ? constant<T>(p_.fixedValue(col, j))
                  : variable<T>(params[static_cast<std::size_t>(bp)][j], layout_.offset[bp] + j,
                                start);
      }
    }
    return cp;
  }

  // Every row's and objective factor's values at the N + 1 nodes (row-major by row, the rows
  // then the factors), from the span's control points `cp` at duration t_dur.
  template <class T>
  std::vector<T> nodeValues(const std::vector<T>& cp, const T& t_dur,
                            const std::vector<const double*>& params, int start) const {
    const int n = p_.numJoints(), k = p_.splineOrder();
    const T inv_t = constant<T>(1.0) / t_dur;
    const T scale_d[4] = {constant<T>(1.0), inv_t, inv_t * inv_t, inv_t * inv_t * inv_t};
    const std::size_t nr = p_.rows().size(),
                      no = static_cast<std::size_t>(p_.numObjectiveFactors());
    std::vector<T> f((nr + no) * (N + 1), constant<T>(0.0));
    Workspace<T>& ws = threadWorkspace<T>(p_.model());
    Expressions<T> ex;
    std::array<VectorX<T>, 4> in;
    for (auto& x : in) x.resize(n);
    for (int node = 0; node <= N; ++node) {
      for (int d = 0; d <= 3; ++d) {
        for (int j = 0; j < n; ++j) {
          T acc = constant<T>(0.0);
          for (int i = 0; i < k; ++i) {
            const double w = setup_.basis[d](node, i);
            if (w != 0.0) acc += w * cp[static_cast<std::size_t>(i * n + j)];
          }
          in[d][j] = d == 0 ? acc : acc * scale_d[d];
        }
      }
      const auto basis = [&](int d, int col) { return setup_.basis[d](node, col - setup_.first); };
      const ContactInputs<T> cin =
          contactInputsAt(p_, active_, span_cols_, basis, inv_t, layout_, params, start);
      computeExpressions(p_, in[0], in[1], in[2], in[3], cin, ws, &ex);
      for (std::size_t r = 0; r < nr; ++r) f[r * (N + 1) + node] = ex.rows[r];
      for (std::size_t o = 0; o < no; ++o) f[(nr + o) * (N + 1) + node] = ex.objective[o];
    }
    return f;
  }

  // The rows' Bernstein inequalities from their node values f: out's first entries.
  template <class T>
  void bernsteinRows(const std::vector<T>& f, std::vector<T>* out) const {
    const Tightening* tight = tightening_.get();
    int current = -1;
    std::array<T, N + 1> b{};
    TightenedLimits lim{};
    for (std::size_t e = 0; e < setup_.entries.size(); ++e) {
      const IntervalEntry& en = setup_.entries[e];
      const Row& row = p_.rows()[static_cast<std::size_t>(en.row)];
      if (en.row != current) {
        current = en.row;
        const T* fr = &f[static_cast<std::size_t>(en.row) * (N + 1)];
        for (int i = 0; i <= N; ++i) {
          T acc = constant<T>(0.0);
          for (int s = 0; s <= N; ++s) acc += setup_.bern(i, s) * fr[s];
          b[i] = acc;
        }
        lim = setup_.limits(p_, en.row, tight);
      }
      (*out)[e] = en.side > 0 ? row.scale * (b[en.index] + (lim.rh - lim.hi))
                              : row.scale * ((lim.lo - lim.rl) - b[en.index]);
    }
  }

  // The objective's residuals after the rows' entries: r = sqrt(2 w T hw) L^T c, c = V^-1 f.
  template <class T>
  void objectiveResiduals(const std::vector<T>& f, const T& t_dur, std::vector<T>* out) const {
    if (setup_.num_objective <= 0) return;
    using std::sqrt;
    const std::size_t nr = p_.rows().size(),
                      no = static_cast<std::size_t>(p_.numObjectiveFactors());
    const T fac = setup_.objectiveFactor(p_, tightening_.get()) * sqrt(t_dur);
    std::size_t o = setup_.entries.size();
    for (std::size_t q = 0; q < no; ++q) {
      const T* fo = &f[(nr + q) * (N + 1)];
      for (int a = 0; a <= N; ++a) {
        T acc = constant<T>(0.0);
        for (int s = 0; s <= N; ++s) acc += setup_.objective_map(a, s) * fo[s];
        (*out)[o++] = fac * acc;
      }
    }
  }

  const Problem& p_;
  IntervalSetup setup_;
  LocalLayout layout_;
  std::shared_ptr<const Tightening> tightening_;
  std::vector<int> span_cols_;  // the span's K columns
  std::vector<char> active_;    // per extra contact: in its phase on this interval
};

}  // namespace

std::shared_ptr<ResidualBlock> makeIntervalResidual(const Problem& problem, int interval,
                                                    const ResidualOptions& options,
                                                    std::shared_ptr<const Tightening> tightening) {
  const bool analytic = options.jacobian == JacobianMode::analytic ||
                        (options.jacobian == JacobianMode::automatic &&
                         analyticJacobianSupport(problem, interval).empty());
  if (analytic)
    return makeAnalyticIntervalResidual(problem, interval, options, std::move(tightening));
  std::shared_ptr<ResidualBlock> block;
  withTaylorOrder(options.taylor_order, [&]<int N>() {
    block = std::make_shared<IntervalResidual<N>>(problem, interval, std::move(tightening));
  });
  return block;
}

}  // namespace sipline::sip::detail
