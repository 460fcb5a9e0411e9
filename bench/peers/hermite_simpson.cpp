// The peer in the form roboticists use (issue 32): direct collocation in the usual transcription
// — states (q, v) at the knots, Hermite–Simpson defects, accelerations at the knots and the
// interval midpoints as controls, the joint torques as variables tied by inverse dynamics, IPOPT —
// on a sipline problem, its constraints at the knots only. Its result is exported as a knot file
// (t, q:, qd:, qdd: at the knots: what Hermite–Simpson produces, a cubic Hermite in q) and
// certified between the knots by `sipline certify --motion FILE --interpolation cubic-hermite`'s
// code (fitMotion + certify): per knot count, the peer's time, the rows x pieces violated and the
// worst witness. One run, printed as the table of docs/reproduction.md.
//
// The NLP (N intervals of h = T / N, K = N + 1 knots, n joints, T fixed at the problem's
// duration.initial):
//   variables   per knot k: q_k, v_k, a_k, tau_k (n each); per interval i: the midpoint's a_m,i
//   defects     q_{i+1} - q_i - h/6 (v_i + 4 v_m + v_{i+1}) = 0, v_m = (v_i + v_{i+1})/2 +
//               h/8 (a_i - a_{i+1});  v_{i+1} - v_i - h/6 (a_i + 4 a_m,i + a_{i+1}) = 0 (linear)
//   dynamics    tau_k = rnea(q_k, v_k, a_k) (the problem's torque rows' expressions)
//   path        every other continuous row of the problem at each knot (friction, ZMP, normal
//               force, held poses, frame boxes, ...), scaled by its row scale; the torque
//               limits as bounds of tau_k; torque-change limits as (tau_{i+1} - tau_i) / h;
//               the instant rows at the knot nearest their instant
//   bounds      q in the joint limits, |v|, |a| within the velocity and acceleration limits
//               (at the knots and midpoints); the problem file's
//               boundary: its start and end postures, rest (v = a = 0) at the ends that have it
//   objective   w / ref sum_i sum_j (tau_{i+1,j} - tau_{i,j})^2 / h (the torque-change integral
//               by finite differences; ref: objectiveReference, as sipline's optimiser), and
//               the extra contacts' wrench term (trapezoid) when contact_wrench_weight is set
// Derivatives: the row expressions on sipline's optimiser Jet (forward mode, chunks of 32
// directions); the Hessian of the Lagrangian by IPOPT's L-BFGS.
//
// Usage: peer_collocation [PROBLEM.yaml] [--intervals N,...] [--out DIR] [--max-iter I]
//   PROBLEM defaults to examples/kick.yaml, N to 20,50,100, DIR to out/peer-collocation, I to
//   1000. A problem with extra contacts (examples/step.yaml): their wrenches are variables at the
//   knots (0 outside their windows, each window's rows at its knots), exported as w: columns
//   (linear between the knots); the objective's contact-wrench term on them (the root's wrench,
//   not a variable here, is left out of it).
#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <sipline/sip.hpp>

#include "rows/expressions.hpp"  // computeExpressions (sip/src, private)
#include "rows/jet.hpp"          // the optimiser's Jet
#include "rows/workspace.hpp"

using namespace sipline;
using namespace sipline::sip;
using namespace sipline::sip::detail;

namespace {

constexpr double kInf = 2e19;  // IPOPT's infinity

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

struct Layout {
  int n = 0, intervals = 0;
  int nw = 0;  // the extra contacts' wrench components (all contacts), per knot
  int knots() const { return intervals + 1; }
  int q(int k) const { return 4 * n * k; }
  int v(int k) const { return 4 * n * k + n; }
  int a(int k) const { return 4 * n * k + 2 * n; }
  int tau(int k) const { return 4 * n * k + 3 * n; }
  int am(int i) const { return 4 * n * knots() + n * i; }
  int w(int k) const { return 4 * n * knots() + n * intervals + nw * k; }
  int size() const { return 4 * n * knots() + n * intervals + nw * knots(); }
};

class HermiteSimpson final : public Ipopt::TNLP {
 public:
  HermiteSimpson(const Problem& p, int intervals) : p_(p), ws_(p.model()) {
    L_.n = p.numJoints();
    L_.intervals = intervals;
    // The extra contacts' wrenches at the knots (units of Problem::wrenchUnit(), 0 outside their
    // windows): per contact its components, the rows of contactControlPoints but the envelopes.
    for (const ExtraContact& c : p.contacts()) {
      for (int e = 0; e < c.components; ++e) wrench_rows_.push_back({c.index, c.row + e});
    }
    L_.nw = static_cast<int>(wrench_rows_.size());
    // The objective's contact-wrench term (objective.contact_wrench_weight) on the extra
    // contacts' wrenches: gain^2 (unit x)^2 per wrench variable, by the trapezoid rule.
    wrench_gain2_.assign(wrench_rows_.size(), 0.0);
    for (const Problem::WrenchFactor& f : p.objectiveWrenchFactors()) {
      if (f.contact < 0) continue;  // the root's wrench: not a variable of this transcription
      const ExtraContact& c = p.contacts()[static_cast<std::size_t>(f.contact)];
      for (std::size_t w = 0; w < wrench_rows_.size(); ++w) {
        if (wrench_rows_[w].second == c.row + f.component)
          wrench_gain2_[w] = f.gain * f.gain * p.wrenchUnit() * p.wrenchUnit();
      }
    }
    T_ = p.initialDuration();
    h_ = T_ / intervals;
    const int n = L_.n;
    torque_row_.assign(static_cast<std::size_t>(n), -1);
    for (std::size_t r = 0; r < p.rows().size(); ++r) {
      const Row& row = p.rows()[r];
      if (row.type == RowType::torque) {
        torque_row_[static_cast<std::size_t>(row.joint)] = static_cast<int>(r);
      } else if (row.type == RowType::torque_change) {
        change_rows_.push_back(static_cast<int>(r));
      } else {
        path_rows_.push_back(static_cast<int>(r));
      }
    }
    for (int j = 0; j < n; ++j) {
      if (torque_row_[static_cast<std::size_t>(j)] < 0)
        throw std::invalid_argument("peer_collocation: every joint needs a torque row");
    }
    for (std::size_t i = 0; i < p.instantRows().size(); ++i) {
      const int k = static_cast<int>(std::lround(p.instantRows()[i].at * intervals));
      instants_.push_back({static_cast<int>(i), k});
    }
    // Constraint layout: defects (2 n per interval), then per knot: dynamics (n), path rows,
    // its instant rows; then the torque-change rows per interval.
    m_defects_ = 2 * n * intervals;
    per_knot_.assign(static_cast<std::size_t>(L_.knots()), 0);
    knot_offset_.assign(static_cast<std::size_t>(L_.knots()), 0);
    int m = m_defects_;
    for (int k = 0; k < L_.knots(); ++k) {
      knot_offset_[static_cast<std::size_t>(k)] = m;
      int c = n + static_cast<int>(path_rows_.size());
      for (const auto& [ir, kk] : instants_) c += kk == k ? 1 : 0;
      per_knot_[static_cast<std::size_t>(k)] = c;
      m += c;
    }
    change_offset_ = m;
    m += static_cast<int>(change_rows_.size()) * intervals;
    m_ = m;
    objective_joints_ = p.objectiveJoints();
    weight_ = p.objective().weight / objectiveReference(p);
  }

  int numVariables() const { return L_.size(); }
  const Layout& layout() const { return L_; }
  double duration() const { return T_; }
  const Eigen::VectorXd& solution() const { return x_; }
  Ipopt::SolverReturn status() const { return status_; }
  int iterations = 0;

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = L_.size();
    m = m_;
    nnz_jac_g = static_cast<Ipopt::Index>(pattern().size());
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    std::fill(x_l, x_l + n, -kInf);
    std::fill(x_u, x_u + n, kInf);
    const int nj = L_.n;
    const Eigen::VectorXd& qlo = p_.positionLowerLimits();
    const Eigen::VectorXd& qhi = p_.positionUpperLimits();
    const Eigen::VectorXd& vlim = p_.velocityLimits();
    const Eigen::VectorXd& alim = p_.accelerationLimits();
    for (int i = 0; i < L_.intervals; ++i) {
      for (int j = 0; j < nj; ++j) {
        const double al = std::isfinite(alim[j]) ? alim[j] : kInf;
        x_l[L_.am(i) + j] = -al;
        x_u[L_.am(i) + j] = al;
      }
    }
    for (int k = 0; k < L_.knots(); ++k) {
      // The boundary conditions of the problem file: the start posture (when fixed) and the end
      // posture (the start's with end_at_start_posture, or boundary.end_posture), rest (v = a = 0)
      // at the ends that have it.
      const auto& b = p_.spec().boundary;
      const bool first = k == 0, last = k == L_.intervals;
      const bool fixed = (first && b.fix_start_posture) ||
                         (last && (b.end_at_start_posture || !b.end_posture.empty()));
      const bool rest = (first && b.rest_at_start) || (last && b.rest_at_end);
      const Eigen::VectorXd& posture = first ? p_.startPosture() : p_.endPosture();
      for (int j = 0; j < nj; ++j) {
        const Row& tr =
            p_.rows()[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])];
        x_l[L_.q(k) + j] = fixed ? posture[j] : qlo[j];
        x_u[L_.q(k) + j] = fixed ? posture[j] : qhi[j];
        const double vl = rest ? 0.0 : (std::isfinite(vlim[j]) ? vlim[j] : kInf);
        x_l[L_.v(k) + j] = -vl;
        x_u[L_.v(k) + j] = vl;
        const double al = rest ? 0.0 : (std::isfinite(alim[j]) ? alim[j] : kInf);
        x_l[L_.a(k) + j] = -al;
        x_u[L_.a(k) + j] = al;
        x_l[L_.tau(k) + j] = std::max(tr.lo, -kInf);
        x_u[L_.tau(k) + j] = std::min(tr.hi, kInf);
      }
    }
    for (int k = 0; k < L_.knots(); ++k) {
      for (int w = 0; w < L_.nw; ++w) {
        if (!active(wrench_rows_[static_cast<std::size_t>(w)].first, k))
          x_l[L_.w(k) + w] = x_u[L_.w(k) + w] = 0.0;
      }
    }
    std::fill(g_l, g_l + m, 0.0);
    std::fill(g_u, g_u + m, 0.0);
    for (int k = 0; k < L_.knots(); ++k) {
      int c = knot_offset_[static_cast<std::size_t>(k)] + nj;
      for (int r : path_rows_) {
        const Row& row = p_.rows()[static_cast<std::size_t>(r)];
        const bool on = p_.rowActiveAt(r, u(k));  // an extra contact's rows: in its window
        g_l[c] = !on || row.lo <= -1e299 ? -kInf : row.scale * row.lo;
        g_u[c] = !on || row.hi >= 1e299 ? kInf : row.scale * row.hi;
        ++c;
      }
      // instant rows: equalities (0)
    }
    for (std::size_t r = 0; r < change_rows_.size(); ++r) {
      const Row& row = p_.rows()[static_cast<std::size_t>(change_rows_[r])];
      for (int i = 0; i < L_.intervals; ++i) {
        const int c = change_offset_ + static_cast<int>(r) * L_.intervals + i;
        g_l[c] = row.lo <= -1e299 ? -kInf : row.scale * row.lo;
        g_u[c] = row.hi >= 1e299 ? kInf : row.scale * row.hi;
      }
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    std::fill(x, x + L_.size(), 0.0);
    // Standing still in the start posture, holding it against gravity.
    const int nj = L_.n;
    VectorX<double> q = p_.startPosture(), z = VectorX<double>::Zero(nj);
    Workspace<double> ws(p_.model());
    Expressions<double> ex;
    // The wrenches: the problem's initial guess's (its static split, s w^), per knot.
    const Eigen::VectorXd x0 = p_.initialGuess();
    for (int k = 0; k < L_.knots(); ++k) {
      Eigen::VectorXd wk;
      if (L_.nw > 0) {
        const Eigen::VectorXd cs = p_.contactSpline(x0).evaluate(u(k));
        wk.resize(L_.nw);
        for (int w = 0; w < L_.nw; ++w) {
          const auto& [c, row] = wrench_rows_[static_cast<std::size_t>(w)];
          const ExtraContact& xc = p_.contacts()[static_cast<std::size_t>(c)];
          wk[w] = active(c, k) ? cs[xc.envelopeRow()] * cs[row] / p_.wrenchUnit() : 0.0;
          x[L_.w(k) + w] = wk[w];
        }
      }
      computeExpressions(p_, q, z, z, z, contactInputs<double>(k, x), ws, &ex);
      for (int j = 0; j < nj; ++j) {
        x[L_.q(k) + j] = q[j];
        x[L_.tau(k) + j] =
            ex.rows[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])];
      }
    }
    return true;
  }

  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = 0.0;
    for (int i = 0; i < L_.intervals; ++i) {
      for (int j : objective_joints_) {
        const double d = x[L_.tau(i + 1) + j] - x[L_.tau(i) + j];
        f += d * d / h_;
      }
    }
    for (int k = 0; k < L_.knots(); ++k) {
      const double c = (k == 0 || k == L_.intervals ? 0.5 : 1.0) * h_;
      for (int w = 0; w < L_.nw; ++w) {
        const double x_w = x[L_.w(k) + w];
        f += c * wrench_gain2_[static_cast<std::size_t>(w)] * x_w * x_w;
      }
    }
    f *= weight_;
    return true;
  }
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    std::fill(g, g + n, 0.0);
    for (int i = 0; i < L_.intervals; ++i) {
      for (int j : objective_joints_) {
        const double d = 2.0 * weight_ * (x[L_.tau(i + 1) + j] - x[L_.tau(i) + j]) / h_;
        g[L_.tau(i + 1) + j] += d;
        g[L_.tau(i) + j] -= d;
      }
    }
    for (int k = 0; k < L_.knots(); ++k) {
      const double c = (k == 0 || k == L_.intervals ? 0.5 : 1.0) * h_;
      for (int w = 0; w < L_.nw; ++w) {
        g[L_.w(k) + w] +=
            2.0 * weight_ * c * wrench_gain2_[static_cast<std::size_t>(w)] * x[L_.w(k) + w];
      }
    }
    return true;
  }

  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    const int nj = L_.n;
    for (int i = 0; i < L_.intervals; ++i) {
      for (int j = 0; j < nj; ++j) {
        const double q0 = x[L_.q(i) + j], q1 = x[L_.q(i + 1) + j];
        const double v0 = x[L_.v(i) + j], v1 = x[L_.v(i + 1) + j];
        const double a0 = x[L_.a(i) + j], a1 = x[L_.a(i + 1) + j], am = x[L_.am(i) + j];
        g[2 * nj * i + j] = q1 - q0 - h_ / 2 * (v0 + v1) - h_ * h_ / 12 * (a0 - a1);
        g[2 * nj * i + nj + j] = v1 - v0 - h_ / 6 * (a0 + 4 * am + a1);
      }
    }
    for (int k = 0; k < L_.knots(); ++k) {
      VectorX<double> q(nj), v(nj), a(nj), z = VectorX<double>::Zero(nj);
      for (int j = 0; j < nj; ++j) {
        q[j] = x[L_.q(k) + j];
        v[j] = x[L_.v(k) + j];
        a[j] = x[L_.a(k) + j];
      }
      Workspace<double> ws(p_.model());
      Expressions<double> ex;
      computeExpressions(p_, q, v, a, z, contactInputs<double>(k, x), ws, &ex);
      int c = knot_offset_[static_cast<std::size_t>(k)];
      for (int j = 0; j < nj; ++j) {
        g[c++] = x[L_.tau(k) + j] -
                 ex.rows[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])];
      }
      for (int r : path_rows_) {
        g[c++] = p_.rowActiveAt(r, u(k)) ? p_.rows()[static_cast<std::size_t>(r)].scale *
                                               ex.rows[static_cast<std::size_t>(r)]
                                         : 0.0;
      }
      for (const auto& [ir, kk] : instants_) {
        if (kk == k) g[c++] = instantValue<double>(ir, q, v);
      }
    }
    for (std::size_t r = 0; r < change_rows_.size(); ++r) {
      const Row& row = p_.rows()[static_cast<std::size_t>(change_rows_[r])];
      for (int i = 0; i < L_.intervals; ++i) {
        g[change_offset_ + static_cast<int>(r) * L_.intervals + i] =
            row.scale * (x[L_.tau(i + 1) + row.joint] - x[L_.tau(i) + row.joint]) / h_;
      }
    }
    return true;
  }

  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    const auto& pat = pattern();
    if (values == nullptr) {
      for (std::size_t e = 0; e < pat.size(); ++e) {
        rows[e] = pat[e].first;
        cols[e] = pat[e].second;
      }
      return true;
    }
    const int nj = L_.n;
    std::size_t e = 0;
    for (int i = 0; i < L_.intervals; ++i) {
      for (int j = 0; j < nj; ++j) {
        // position defect: q1, q0, v0, v1, a0, a1
        for (double w : {1.0, -1.0, -h_ / 2, -h_ / 2, -h_ * h_ / 12, h_ * h_ / 12}) values[e++] = w;
      }
      for (int j = 0; j < nj; ++j) {
        // velocity defect: v1, v0, a0, am, a1
        for (double w : {1.0, -1.0, -h_ / 6, -4 * h_ / 6, -h_ / 6}) values[e++] = w;
      }
    }
    const int nin = 3 * nj + L_.nw;
    for (int k = 0; k < L_.knots(); ++k) {
      // Rows of this knot x the 3 n inputs (q, v, a), by Jet chunks.
      const int c0 = knot_offset_[static_cast<std::size_t>(k)];
      const int rows_k = per_knot_[static_cast<std::size_t>(k)];
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(rows_k, nin);
      for (int chunk = 0; chunk < nin; chunk += kJetChunk) {
        VectorX<Jet> q(nj), v(nj), a(nj), z(nj);
        for (int j = 0; j < nj; ++j) {
          q[j] = Jet(x[L_.q(k) + j]);
          v[j] = Jet(x[L_.v(k) + j]);
          a[j] = Jet(x[L_.a(k) + j]);
          z[j] = Jet(0.0);
        }
        ContactInputs<Jet> in = contactInputs<Jet>(k, x);
        for (int d = chunk; d < std::min(nin, chunk + kJetChunk); ++d) {
          if (d >= 3 * nj) {
            // A wrench variable: its contact row, in units of the wrench unit.
            in.value[wrench_rows_[static_cast<std::size_t>(d - 3 * nj)].second].v[d - chunk] =
                p_.wrenchUnit();
            continue;
          }
          VectorX<Jet>& target = d < nj ? q : (d < 2 * nj ? v : a);
          target[d % nj].v[d - chunk] = 1.0;
        }
        Expressions<Jet> ex;
        computeExpressions(p_, q, v, a, z, in, ws_, &ex);
        int c = 0;
        const auto put = [&](const Jet& value, double scale) {
          for (int d = chunk; d < std::min(nin, chunk + kJetChunk); ++d)
            J(c, d) = scale * value.v[d - chunk];
          ++c;
        };
        for (int j = 0; j < nj; ++j)
          put(ex.rows[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])], -1.0);
        for (int r : path_rows_) {
          put(ex.rows[static_cast<std::size_t>(r)],
              p_.rowActiveAt(r, u(k)) ? p_.rows()[static_cast<std::size_t>(r)].scale : 0.0);
        }
        for (const auto& [ir, kk] : instants_) {
          if (kk == k) put(instantValue<Jet>(ir, q, v), 1.0);
        }
      }
      (void)c0;
      for (int r = 0; r < rows_k; ++r) {
        for (int d = 0; d < nin; ++d) values[e++] = J(r, d);
        if (r < nj) values[e++] = 1.0;  // d (tau - rnea) / d tau
      }
    }
    for (std::size_t r = 0; r < change_rows_.size(); ++r) {
      const Row& row = p_.rows()[static_cast<std::size_t>(change_rows_[r])];
      for (int i = 0; i < L_.intervals; ++i) {
        values[e++] = row.scale / h_;
        values[e++] = -row.scale / h_;
      }
    }
    return true;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations = static_cast<int>(iter);
    if (iter % 50 == 0) {
      std::fprintf(stderr, "  IPOPT iteration %4d: f %.6e, primal inf. %.2e, dual inf. %.2e\n",
                   static_cast<int>(iter), obj, inf_pr, inf_du);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
  }

 public:
  // The wrench rows (contact, row of contactControlPoints) of the wrench variables.
  const std::vector<std::pair<int, int>>& wrenchRows() const { return wrench_rows_; }

 private:
  double u(int k) const { return k == L_.intervals ? 1.0 : static_cast<double>(k) / L_.intervals; }
  bool active(int contact, int k) const {
    return p_.contacts()[static_cast<std::size_t>(contact)].activeAt(u(k));
  }
  // The contacts' inputs at knot k: the wrench variables (times the unit), the envelope 1 on a
  // window (a collocation's wrench is its own at the knots), no rates (the torque-change rows
  // are differences of the torque variables).
  template <class S>
  ContactInputs<S> contactInputs(int k, const Ipopt::Number* x) const {
    ContactInputs<S> in;
    for (const ExtraContact& c : p_.contacts()) in.active.push_back(active(c.index, k) ? 1 : 0);
    if (p_.contacts().empty()) return in;
    in.value = VectorX<S>::Constant(p_.numContactRows(), S(0.0));
    in.rate = VectorX<S>::Constant(p_.numContactRows(), S(0.0));
    for (const ExtraContact& c : p_.contacts()) in.value[c.envelopeRow()] = S(1.0);
    for (int w = 0; w < L_.nw; ++w)
      in.value[wrench_rows_[static_cast<std::size_t>(w)].second] =
          S(p_.wrenchUnit() * x[L_.w(k) + w]);
    return in;
  }

  // An instant row's scaled residual (value - target) / max(|target|, 0.1) at (q, v).
  template <class S>
  S instantValue(int row, const VectorX<S>& q, const VectorX<S>& v) {
    const InstantRow& ir = p_.instantRows()[static_cast<std::size_t>(row)];
    Data<S> data(p_.model());
    forwardKinematics(p_.model(), data, q, v);
    const S e = ir.type == InstantType::position
                    ? framePlacement(p_.model(), data, ir.frame).translation[ir.component]
                    : frameVelocity(p_.model(), data, ir.frame).linear[ir.component];
    return (e - ir.target) * (1.0 / std::max(std::fabs(ir.target), 0.1));
  }

  const std::vector<std::pair<int, int>>& pattern() {
    if (!pattern_.empty()) return pattern_;
    const int nj = L_.n;
    for (int i = 0; i < L_.intervals; ++i) {
      for (int j = 0; j < nj; ++j) {
        const int c = 2 * nj * i + j;
        for (int col : {L_.q(i + 1) + j, L_.q(i) + j, L_.v(i) + j, L_.v(i + 1) + j, L_.a(i) + j,
                        L_.a(i + 1) + j})
          pattern_.emplace_back(c, col);
      }
      for (int j = 0; j < nj; ++j) {
        const int c = 2 * nj * i + nj + j;
        for (int col : {L_.v(i + 1) + j, L_.v(i) + j, L_.a(i) + j, L_.am(i) + j, L_.a(i + 1) + j})
          pattern_.emplace_back(c, col);
      }
    }
    for (int k = 0; k < L_.knots(); ++k) {
      const int c0 = knot_offset_[static_cast<std::size_t>(k)];
      for (int r = 0; r < per_knot_[static_cast<std::size_t>(k)]; ++r) {
        for (int d = 0; d < 3 * nj; ++d) pattern_.emplace_back(c0 + r, L_.q(k) + d);
        for (int w = 0; w < L_.nw; ++w) pattern_.emplace_back(c0 + r, L_.w(k) + w);
        if (r < nj) pattern_.emplace_back(c0 + r, L_.tau(k) + r);
      }
    }
    for (std::size_t r = 0; r < change_rows_.size(); ++r) {
      const int j = p_.rows()[static_cast<std::size_t>(change_rows_[r])].joint;
      for (int i = 0; i < L_.intervals; ++i) {
        const int c = change_offset_ + static_cast<int>(r) * L_.intervals + i;
        pattern_.emplace_back(c, L_.tau(i + 1) + j);
        pattern_.emplace_back(c, L_.tau(i) + j);
      }
    }
    return pattern_;
  }

  const Problem& p_;
  Workspace<Jet> ws_;
  Layout L_;
  double T_ = 1.0, h_ = 1.0, weight_ = 1.0;
  std::vector<int> torque_row_, change_rows_, path_rows_, objective_joints_;
  std::vector<std::pair<int, int>> instants_;     // (instant row, knot)
  std::vector<std::pair<int, int>> wrench_rows_;  // per wrench variable: (contact, row)
  std::vector<double> wrench_gain2_;              // its objective factor's gain^2 unit^2
  std::vector<int> per_knot_, knot_offset_;
  int m_defects_ = 0, change_offset_ = 0, m_ = 0;
  std::vector<std::pair<int, int>> pattern_;
  Eigen::VectorXd x_;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
};

const char* statusText(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS:
      return "solved";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return "acceptable";
    case Ipopt::MAXITER_EXCEEDED:
      return "max_iter";
    case Ipopt::CPUTIME_EXCEEDED:
      return "time_limit";
    case Ipopt::LOCAL_INFEASIBILITY:
      return "infeasible";
    default:
      return "failed";
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::string problem_path = "examples/kick.yaml", out = "out/peer-collocation";
  std::vector<int> sizes = {20, 50, 100};
  int max_iter = 1000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--intervals") && i + 1 < argc) {
      sizes.clear();
      std::stringstream s(argv[++i]);
      std::string item;
      while (std::getline(s, item, ',')) sizes.push_back(std::stoi(item));
    } else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      out = argv[++i];
    } else if (!std::strcmp(argv[i], "--max-iter") && i + 1 < argc) {
      max_iter = std::atoi(argv[++i]);
    } else {
      problem_path = argv[i];
    }
  }
  try {
    const Problem problem = Problem::load(problem_path);
    std::filesystem::create_directories(out);
    const std::string stem = std::filesystem::path(problem_path).stem().string();
    std::printf(
        "| problem | knots | IPOPT | iterations | peer time [s] | rows x pieces violated | "
        "undecided | worst witness (scaled excess) |\n|---|---|---|---|---|---|---|---|\n");
    for (int intervals : sizes) {
      Ipopt::SmartPtr<HermiteSimpson> nlp = new HermiteSimpson(problem, intervals);
      Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
      app->Options()->SetIntegerValue("print_level", 0);
      app->Options()->SetStringValue("sb", "yes");
      app->Options()->SetStringValue("hessian_approximation", "limited-memory");
      app->Options()->SetStringValue("mu_strategy", "adaptive");
      app->Options()->SetNumericValue("tol", 1e-6);
      app->Options()->SetNumericValue("constr_viol_tol", 1e-6);
      app->Options()->SetIntegerValue("max_iter", max_iter);
      app->Options()->SetStringValue("linear_solver", "mumps");
      if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("IPOPT init");
      const double t0 = wallSeconds();
      app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
      const double seconds = wallSeconds() - t0;
      // The knot file: t, q, qd, qdd at the knots.
      const Layout& L = nlp->layout();
      const Eigen::VectorXd& x = nlp->solution();
      const auto names = problem.model().jointNames();
      const std::string path = out + "/" + stem + "_" + std::to_string(L.knots()) + "knots.csv";
      {
        std::ofstream f(path);
        f << std::setprecision(17) << "t";
        for (const char* pre : {"q:", "qd:", "qdd:"})
          for (const auto& nm : names) f << ',' << pre << nm;
        const auto rows = problem.contactRowNames();
        for (const auto& [c, row] : nlp->wrenchRows())
          f << ",w:" << rows[static_cast<std::size_t>(row)];
        f << '\n';
        for (int k = 0; k < L.knots(); ++k) {
          f << (k == L.intervals ? nlp->duration() : nlp->duration() * k / L.intervals);
          for (int base : {L.q(k), L.v(k), L.a(k)})
            for (int j = 0; j < L.n; ++j) f << ',' << x[base + j];
          for (int w = 0; w < L.nw; ++w) f << ',' << problem.wrenchUnit() * x[L.w(k) + w];
          f << '\n';
        }
      }
      // certify --motion FILE --interpolation cubic-hermite.
      const MotionFit fit = fitMotion(problem, readMotion(path, "cubic-hermite"));
      OptionOverrides o;
      o.threads = 2;
      const Certificate c = certify(fit.problem, fit.x, certifyOptions(fit.problem.spec(), o));
      {
        std::ofstream f(out + "/" + stem + "_" + std::to_string(L.knots()) +
                        "knots.certificate.json");
        f << motionCertificateText(fit, c);
      }
      int violated = 0;
      double worst = 0.0;
      std::string worst_text = "-";
      for (const auto& e : c.entries) {
        if (e.status != Status::violated) continue;
        ++violated;
        double scale = 1.0;
        for (const Row& r : fit.problem.rows())
          if (r.name == e.constraint) scale = r.scale;
        const double excess = scale * std::max(e.witness_value - e.hi, e.lo - e.witness_value);
        if (excess > worst) {
          worst = excess;
          std::ostringstream s;
          s << std::setprecision(4) << e.constraint << " at t = " << e.witness_time
            << " s: " << e.witness_value << " outside [" << e.lo << ", " << e.hi << "] (" << excess
            << ")";
          worst_text = s.str();
        }
      }
      std::printf("| %s | %d | %s | %d | %.1f | %d of %zu | %d | %s |\n", stem.c_str(), L.knots(),
                  statusText(nlp->status()), nlp->iterations, seconds, violated, c.entries.size(),
                  c.undecided, worst_text.c_str());
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "peer_collocation: %s\n", e.what());
    return 4;
  }
  return 0;
}
