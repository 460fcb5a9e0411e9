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
//                         [--seed standing|guess] [--refine] [--ipopt NAME=VALUE ...]
//   PROBLEM defaults to examples/kick.yaml, N to 20,50,100 (N intervals: N + 1 knots), DIR to
//   out/peer-collocation, I to 1000. The seed: standing (the start posture at every knot, v = a
//   = 0) or guess (the problem's own initial guess, its B-spline through the problem file's
//   initial_guess postures, sampled at the knots); --refine seeds each size after the first
//   from the previous size's solution (mesh refinement: its cubic Hermite, its quadratic
//   accelerations). --ipopt sets any IPOPT option (nlp_scaling_method=user-scaling: the torque
//   variables and inverse-dynamics ties in units of the torque limits). A problem with extra
//   contacts (examples/step.yaml): their wrenches are variables at the knots (0 outside their
//   windows, each window's rows at its knots), exported as w: columns (linear between the
//   knots); the objective's contact-wrench term on them (the root's wrench, not a variable here,
//   is left out of it). A knot where a window starts or ends inside (0, T) — lift-off,
//   touch-down — belongs to both phases: the rows hold there with and without that contact (a
//   multi-phase collocation's shared node), as the certificate checks the pieces on either side.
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
#include <string_view>
#include <vector>

#include <sipline/sip.hpp>
#include <sipline/sip/testing.hpp>  // the row expressions at an instant, the optimiser's Jet

using namespace sipline;
using namespace sipline::sip;
using sipline::sip::testing::ContactState;
using sipline::sip::testing::Jet;
using sipline::sip::testing::kJetChunk;
using sipline::sip::testing::rowValues;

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
  HermiteSimpson(const Problem& p, int intervals, std::string seed, bool midpoint)
      : p_(p), seed_(std::move(seed)), midpoint_(midpoint) {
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
      // The row's kind (the traits table's name, the certificate's "kind"): the joint torques
      // are variables of this transcription, their rates a difference of knots.
      const std::string_view kind = rowTraits(row.type).name;
      if (kind == "torque") {
        torque_row_[static_cast<std::size_t>(row.joint)] = static_cast<int>(r);
      } else if (kind == "torque_change") {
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
    side_offset_.assign(static_cast<std::size_t>(L_.knots()), -1);
    int m = m_defects_;
    for (int k = 0; k < L_.knots(); ++k) {
      knot_offset_[static_cast<std::size_t>(k)] = m;
      int c = n + static_cast<int>(path_rows_.size());
      for (const auto& [ir, kk] : instants_) c += kk == k ? 1 : 0;
      per_knot_[static_cast<std::size_t>(k)] = c;
      m += c;
    }
    // A knot where a contact's window starts or ends inside (0, 1) belongs to both phases: the
    // knot's block has the contacts of its closed windows (activeAt), and a second block the
    // other phase's (the contacts open on the piece after a lift-off or before a touch-down):
    // the torques within their limits and the other rows then, on the same q, v, a. A
    // multi-phase collocation's phase-boundary node, evaluated on both sides.
    for (int k = 0; k < L_.knots(); ++k) {
      if (sideActive(k) == knotActive(k)) continue;
      side_offset_[static_cast<std::size_t>(k)] = m;
      m += n + static_cast<int>(path_rows_.size());
    }
    change_offset_ = m;
    m += static_cast<int>(change_rows_.size()) * intervals;
    // --midpoint-dynamics: per interval the dynamics at the collocation point (Drake's
    // DirectCollocation): (tau_i + tau_i+1) / 2 = rnea(q_c, v_c, a_m,i) with the Hermite-Simpson
    // midpoint state q_c = (q_i + q_i+1)/2 + h/8 (v_i - v_i+1), v_c = (v_i + v_i+1)/2 + h/8 (a_i -
    // a_i+1), the torque a first-order hold and the wrenches linear ((w_i + w_i+1) / 2) on the
    // pieces inside their windows.
    mid_offset_ = m;
    if (midpoint_) m += n * intervals;
    m_ = m;
    objective_joints_ = p.objectiveJoints();
    weight_ = p.objective().weight / objectiveReference(p);
  }

  // Seeds get_starting_point from a coarser solution of the same problem (mesh refinement).
  void refineFrom(const Layout& layout, const Eigen::VectorXd& x) {
    coarse_layout_ = layout;
    coarse_x_ = x;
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
      if (side_offset_[static_cast<std::size_t>(k)] < 0) continue;
      c = side_offset_[static_cast<std::size_t>(k)];
      for (int j = 0; j < nj; ++j) {
        const Row& tr =
            p_.rows()[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])];
        g_l[c] = tr.lo <= -1e299 ? -kInf : tr.scale * tr.lo;
        g_u[c] = tr.hi >= 1e299 ? kInf : tr.scale * tr.hi;
        ++c;
      }
      const std::vector<char> side = sideActive(k);
      for (int r : path_rows_) {
        const Row& row = p_.rows()[static_cast<std::size_t>(r)];
        const bool on = rowOn(r, side);
        g_l[c] = !on || row.lo <= -1e299 ? -kInf : row.scale * row.lo;
        g_u[c] = !on || row.hi >= 1e299 ? kInf : row.scale * row.hi;
        ++c;
      }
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

  // With --ipopt nlp_scaling_method=user-scaling: the torque variables and their
  // inverse-dynamics ties in units of their limits (the torque row's scale 1 / limit), the
  // rest unscaled (the wrenches are in units of M g, the path rows carry their row scales).
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n,
                              Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index m,
                              Ipopt::Number* g_scaling) override {
    obj_scaling = 1.0;
    use_x_scaling = use_g_scaling = true;
    std::fill(x_scaling, x_scaling + n, 1.0);
    std::fill(g_scaling, g_scaling + m, 1.0);
    for (int k = 0; k < L_.knots(); ++k) {
      for (int j = 0; j < L_.n; ++j) {
        const double s =
            p_.rows()[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])].scale;
        x_scaling[L_.tau(k) + j] = s;
        g_scaling[knot_offset_[static_cast<std::size_t>(k)] + j] = s;
        if (midpoint_ && k < L_.intervals) g_scaling[mid_offset_ + L_.n * k + j] = s;
      }
    }
    return true;
  }

  // The constraint groups' largest violations at x (stderr): where an unconverged run is stuck.
  void printViolations(const Eigen::VectorXd& x) {
    std::vector<double> g(static_cast<std::size_t>(m_)), gl(g.size()), gu(g.size());
    std::vector<double> xl(static_cast<std::size_t>(L_.size())), xu(xl.size());
    get_bounds_info(L_.size(), xl.data(), xu.data(), m_, gl.data(), gu.data());
    eval_g(L_.size(), x.data(), true, m_, g.data());
    std::vector<std::pair<std::string, double>> worst;
    const auto note = [&](const std::string& what, double v) {
      for (auto& [name, w] : worst) {
        if (name == what) {
          w = std::max(w, v);
          return;
        }
      }
      worst.emplace_back(what, v);
    };
    for (int c = 0; c < m_; ++c) {
      const auto i = static_cast<std::size_t>(c);
      const double v = std::max({0.0, gl[i] - g[i], g[i] - gu[i]});
      std::string what = "torque-change";
      if (midpoint_ && c >= mid_offset_) {
        what = "midpoint dynamics";
      } else if (c < m_defects_) {
        what = "defects";
      } else if (c < change_offset_) {
        what = "knot rows";
        for (int k = 0; k < L_.knots(); ++k) {
          const int o = knot_offset_[static_cast<std::size_t>(k)];
          const int so = side_offset_[static_cast<std::size_t>(k)];
          int r = -1;
          bool side = false;
          if (c >= o && c < o + per_knot_[static_cast<std::size_t>(k)]) r = c - o;
          if (so >= 0 && c >= so && c < so + L_.n + static_cast<int>(path_rows_.size())) {
            r = c - so;
            side = true;
          }
          if (r < 0) continue;
          const int np = static_cast<int>(path_rows_.size());
          what = r < L_.n        ? (side ? "torque (other phase)" : "dynamics tau - rnea")
                 : r < L_.n + np ? p_.rows()[static_cast<std::size_t>(
                                                 path_rows_[static_cast<std::size_t>(r - L_.n)])]
                                           .name +
                                       (side ? " (other phase)" : "")
                                 : "instant";
        }
      }
      if (v > 0.0) note(what, v);
    }
    std::sort(worst.begin(), worst.end(),
              [](const auto& a, const auto& b) { return a.second > b.second; });
    for (std::size_t i = 0; i < std::min<std::size_t>(6, worst.size()); ++i)
      std::fprintf(stderr, "  violated at the knots: %s by %.3g\n", worst[i].first.c_str(),
                   worst[i].second);
  }

  bool get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number*,
                          Ipopt::Number*, Ipopt::Index, bool init_lambda, Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    std::fill(x, x + L_.size(), 0.0);
    const int nj = L_.n;
    std::vector<double> ex;
    // seed_ guess: the problem's own initial guess (its B-spline through the problem file's
    // initial_guess postures, as sipline's planner starts), sampled at the knots and midpoints:
    // q, v, a; standing: the start posture at every knot, v = a = 0. Either way the torques
    // hold the seed against gravity and the wrenches are the guess's (its static split s w^).
    const Eigen::VectorXd x0 = p_.initialGuess();
    const BSpline spline = p_.spline(x0);
    // With a coarser solution of the peer itself (--refine: mesh refinement, as collocation
    // codes refine), its own interpolants instead: q, v the cubic Hermite through its knots, a
    // the Hermite-Simpson quadratic through a_i, a_m,i, a_i+1, the wrenches linear.
    const bool guess = seed_ == "guess";
    const auto coarse = [&](double t, int d) -> Eigen::VectorXd {
      const Layout& C = coarse_layout_;
      const double H = T_ / C.intervals;
      const int i = std::clamp(static_cast<int>(std::floor(t / H)), 0, C.intervals - 1);
      const double s = std::clamp(t / H - i, 0.0, 1.0);
      const auto seg = [&](int base) { return coarse_x_.segment(base, nj); };
      if (d == 2) {  // Lagrange quadratic on s = 0, 1/2, 1
        return (2 * (s - 0.5) * (s - 1)) * seg(C.a(i)) + (-4 * s * (s - 1)) * seg(C.am(i)) +
               (2 * s * (s - 0.5)) * seg(C.a(i + 1));
      }
      const Eigen::VectorXd q0 = seg(C.q(i)), q1 = seg(C.q(i + 1));
      const Eigen::VectorXd v0 = seg(C.v(i)), v1 = seg(C.v(i + 1));
      if (d == 0) {
        const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
        const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
        return h00 * q0 + h10 * H * v0 + h01 * q1 + h11 * H * v1;
      }
      const double d00 = (6 * s * s - 6 * s) / H, d10 = 3 * s * s - 4 * s + 1;
      const double d01 = (-6 * s * s + 6 * s) / H, d11 = 3 * s * s - 2 * s;
      return d00 * q0 + d10 * v0 + d01 * q1 + d11 * v1;
    };
    const auto sample = [&](double t, int d) -> Eigen::VectorXd {
      if (coarse_x_.size() > 0) return coarse(t, d);
      if (!guess) return d == 0 ? p_.startPosture() : Eigen::VectorXd::Zero(nj);
      return spline.evaluateAtTime(std::clamp(t, 0.0, T_), T_, d);
    };
    for (int i = 0; i < L_.intervals; ++i) {
      const Eigen::VectorXd am = sample((i + 0.5) * h_, 2);
      for (int j = 0; j < nj; ++j) x[L_.am(i) + j] = am[j];
    }
    for (int k = 0; k < L_.knots(); ++k) {
      Eigen::VectorXd wk;
      if (L_.nw > 0) {
        const Eigen::VectorXd cs = p_.contactSpline(x0).evaluate(u(k));
        wk.resize(L_.nw);
        for (int w = 0; w < L_.nw; ++w) {
          const auto& [c, row] = wrench_rows_[static_cast<std::size_t>(w)];
          const ExtraContact& xc = p_.contacts()[static_cast<std::size_t>(c)];
          wk[w] = active(c, k) ? cs[xc.envelopeRow()] * cs[row] / p_.wrenchUnit() : 0.0;
          if (coarse_x_.size() > 0 && active(c, k)) {
            // Linear between the coarse knots (a window's ends are knots of both meshes).
            const Layout& C = coarse_layout_;
            const double f = u(k) * C.intervals;
            const int i = std::clamp(static_cast<int>(std::floor(f)), 0, C.intervals - 1);
            const double s = std::clamp(f - i, 0.0, 1.0);
            wk[w] = (1 - s) * coarse_x_[C.w(i) + w] + s * coarse_x_[C.w(i + 1) + w];
          }
          x[L_.w(k) + w] = wk[w];
        }
      }
      const double t = u(k) * T_;
      const VectorX<double> q = sample(t, 0), v = sample(t, 1), a = sample(t, 2);
      const VectorX<double> z = VectorX<double>::Zero(nj);
      ex = rowValues(p_, q, v, a, z, contactInputs<double>(k, x, knotActive(k)));
      for (int j = 0; j < nj; ++j) {
        x[L_.q(k) + j] = q[j];
        x[L_.v(k) + j] = v[j];
        x[L_.a(k) + j] = a[j];
        x[L_.tau(k) + j] = ex[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])];
      }
    }
    // Into the variables' bounds (the rest and posture ties at the ends, the limits).
    std::vector<double> lo(static_cast<std::size_t>(L_.size())), hi(lo.size()), gl(m_), gu(m_);
    get_bounds_info(L_.size(), lo.data(), hi.data(), m_, gl.data(), gu.data());
    for (int i = 0; i < L_.size(); ++i)
      x[i] = std::clamp(x[i], lo[static_cast<std::size_t>(i)], hi[static_cast<std::size_t>(i)]);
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
      std::vector<double> ex;
      ex = rowValues(p_, q, v, a, z, contactInputs<double>(k, x, knotActive(k)));
      int c = knot_offset_[static_cast<std::size_t>(k)];
      for (int j = 0; j < nj; ++j) {
        g[c++] = x[L_.tau(k) + j] -
                 ex[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])];
      }
      for (int r : path_rows_) {
        g[c++] = p_.rowActiveAt(r, u(k)) ? p_.rows()[static_cast<std::size_t>(r)].scale *
                                               ex[static_cast<std::size_t>(r)]
                                         : 0.0;
      }
      for (const auto& [ir, kk] : instants_) {
        if (kk == k) g[c++] = instantValue<double>(ir, q, v);
      }
      if (side_offset_[static_cast<std::size_t>(k)] < 0) continue;
      // The other phase at a phase-boundary knot: its torques and rows on the same q, v, a.
      const std::vector<char> side = sideActive(k);
      ex = rowValues(p_, q, v, a, z, contactInputs<double>(k, x, side));
      c = side_offset_[static_cast<std::size_t>(k)];
      for (int j = 0; j < nj; ++j) {
        const Row& tr =
            p_.rows()[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])];
        g[c++] = tr.scale * ex[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])];
      }
      for (int r : path_rows_) {
        g[c++] = rowOn(r, side) ? p_.rows()[static_cast<std::size_t>(r)].scale *
                                      ex[static_cast<std::size_t>(r)]
                                : 0.0;
      }
    }
    for (std::size_t r = 0; r < change_rows_.size(); ++r) {
      const Row& row = p_.rows()[static_cast<std::size_t>(change_rows_[r])];
      for (int i = 0; i < L_.intervals; ++i) {
        g[change_offset_ + static_cast<int>(r) * L_.intervals + i] =
            row.scale * (x[L_.tau(i + 1) + row.joint] - x[L_.tau(i) + row.joint]) / h_;
      }
    }
    if (midpoint_) {
      std::vector<double> ex;
      for (int i = 0; i < L_.intervals; ++i) {
        VectorX<double> q, v, a, z;
        midpointState<double>(i, x, &q, &v, &a, &z);
        ex = rowValues(p_, q, v, a, z, midpointInputs<double>(i, x));
        for (int j = 0; j < nj; ++j) {
          g[mid_offset_ + nj * i + j] =
              0.5 * (x[L_.tau(i) + j] + x[L_.tau(i + 1) + j]) -
              ex[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])];
        }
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
      // Rows of this knot x the 3 n inputs (q, v, a) and the wrenches, by Jet chunks.
      const Eigen::MatrixXd J = knotJacobian(k, x, knotActive(k), true);
      for (Eigen::Index r = 0; r < J.rows(); ++r) {
        for (int d = 0; d < nin; ++d) values[e++] = J(r, d);
        if (r < nj) values[e++] = 1.0;  // d (tau - rnea) / d tau
      }
    }
    for (int k = 0; k < L_.knots(); ++k) {
      if (side_offset_[static_cast<std::size_t>(k)] < 0) continue;
      const Eigen::MatrixXd J = knotJacobian(k, x, sideActive(k), false);
      for (Eigen::Index r = 0; r < J.rows(); ++r)
        for (int d = 0; d < nin; ++d) values[e++] = J(r, d);
    }
    for (std::size_t r = 0; r < change_rows_.size(); ++r) {
      const Row& row = p_.rows()[static_cast<std::size_t>(change_rows_[r])];
      for (int i = 0; i < L_.intervals; ++i) {
        values[e++] = row.scale / h_;
        values[e++] = -row.scale / h_;
      }
    }
    if (midpoint_) {
      // d/d(q_c, v_c, a_c, w_c) by Jets, then the chain rule onto the knots' variables (the
      // layout of pattern()): q_i, q_i+1, v_i, v_i+1, a_i, a_i+1, a_m,i, w_i, w_i+1, tau_i,
      // tau_i+1.
      const double h8 = h_ / 8;
      for (int i = 0; i < L_.intervals; ++i) {
        const Eigen::MatrixXd J = midpointJacobian(i, x);
        for (int r = 0; r < nj; ++r) {
          for (int j = 0; j < nj; ++j) values[e++] = -0.5 * J(r, j);  // q_i
          for (int j = 0; j < nj; ++j) values[e++] = -0.5 * J(r, j);  // q_i+1
          for (int j = 0; j < nj; ++j) values[e++] = -(h8 * J(r, j) + 0.5 * J(r, nj + j));
          for (int j = 0; j < nj; ++j) values[e++] = -(-h8 * J(r, j) + 0.5 * J(r, nj + j));
          for (int j = 0; j < nj; ++j) values[e++] = -h8 * J(r, nj + j);  // a_i
          for (int j = 0; j < nj; ++j) values[e++] = h8 * J(r, nj + j);   // a_i+1
          for (int j = 0; j < nj; ++j) values[e++] = -J(r, 2 * nj + j);   // a_m,i
          for (int w = 0; w < 2 * L_.nw; ++w) values[e++] = -0.5 * J(r, 3 * nj + w % L_.nw);
          values[e++] = 0.5;
          values[e++] = 0.5;
        }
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
  ContactState<S> contactInputs(int k, const Ipopt::Number* x, const std::vector<char>& on) const {
    ContactState<S> in;
    in.active = on;
    if (p_.contacts().empty()) return in;
    in.value = VectorX<S>::Constant(p_.numContactRows(), S(0.0));
    in.rate = VectorX<S>::Constant(p_.numContactRows(), S(0.0));
    for (const ExtraContact& c : p_.contacts()) in.value[c.envelopeRow()] = S(1.0);
    for (int w = 0; w < L_.nw; ++w)
      in.value[wrench_rows_[static_cast<std::size_t>(w)].second] =
          S(p_.wrenchUnit() * x[L_.w(k) + w]);
    return in;
  }

  // The Hermite-Simpson midpoint state of interval i (--midpoint-dynamics) and its contacts'
  // inputs: the wrenches (w_i + w_i+1) / 2 of the contacts whose window holds the interval.
  template <class S>
  void midpointState(int i, const Ipopt::Number* x, VectorX<S>* q, VectorX<S>* v, VectorX<S>* a,
                     VectorX<S>* z) const {
    const int nj = L_.n;
    q->resize(nj);
    v->resize(nj);
    a->resize(nj);
    *z = VectorX<S>::Constant(nj, S(0.0));
    for (int j = 0; j < nj; ++j) {
      (*q)[j] = S(0.5 * (x[L_.q(i) + j] + x[L_.q(i + 1) + j]) +
                  h_ / 8 * (x[L_.v(i) + j] - x[L_.v(i + 1) + j]));
      (*v)[j] = S(0.5 * (x[L_.v(i) + j] + x[L_.v(i + 1) + j]) +
                  h_ / 8 * (x[L_.a(i) + j] - x[L_.a(i + 1) + j]));
      (*a)[j] = S(x[L_.am(i) + j]);
    }
  }
  std::vector<char> pieceActive(int i) const {
    std::vector<char> on;
    for (const ExtraContact& c : p_.contacts())
      on.push_back(c.start <= u(i) && c.end >= u(i + 1) ? 1 : 0);
    return on;
  }
  template <class S>
  ContactState<S> midpointInputs(int i, const Ipopt::Number* x) const {
    ContactState<S> in = contactInputs<S>(i, x, pieceActive(i));
    for (int w = 0; w < L_.nw; ++w)
      in.value[wrench_rows_[static_cast<std::size_t>(w)].second] =
          S(p_.wrenchUnit() * 0.5 * (x[L_.w(i) + w] + x[L_.w(i + 1) + w]));
    return in;
  }
  // The Jet directions chunk .. chunk + kJetChunk - 1 of the inputs (q, v, a, then the wrench
  // variables: their contact rows, in units of the wrench unit).
  void seedDirections(int chunk, VectorX<Jet>* q, VectorX<Jet>* v, VectorX<Jet>* a,
                      ContactState<Jet>* in) const {
    const int nj = L_.n, nin = 3 * nj + L_.nw;
    for (int d = chunk; d < std::min(nin, chunk + kJetChunk); ++d) {
      if (d >= 3 * nj) {
        in->value[wrench_rows_[static_cast<std::size_t>(d - 3 * nj)].second].v[d - chunk] =
            p_.wrenchUnit();
        continue;
      }
      VectorX<Jet>& target = d < nj ? *q : (d < 2 * nj ? *v : *a);
      target[d % nj].v[d - chunk] = 1.0;
    }
  }
  // d rnea(q_c, v_c, a_c, w_c) / d(q_c, v_c, a_c, w_c): n x (3 n + nw), w_c in wrench units.
  Eigen::MatrixXd midpointJacobian(int i, const Ipopt::Number* x) {
    const int nj = L_.n, nin = 3 * nj + L_.nw;
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(nj, nin);
    for (int chunk = 0; chunk < nin; chunk += kJetChunk) {
      VectorX<Jet> q, v, a, z;
      midpointState<Jet>(i, x, &q, &v, &a, &z);
      ContactState<Jet> in = midpointInputs<Jet>(i, x);
      seedDirections(chunk, &q, &v, &a, &in);
      const std::vector<Jet> ex = rowValues(p_, q, v, a, z, in);
      for (int j = 0; j < nj; ++j) {
        const Jet& t = ex[static_cast<std::size_t>(torque_row_[static_cast<std::size_t>(j)])];
        for (int d = chunk; d < std::min(nin, chunk + kJetChunk); ++d) J(j, d) = t.v[d - chunk];
      }
    }
    return J;
  }

  // The rows of knot k's block (main: d(-rnea) / d(q, v, a, w) of the torque ties, the path and
  // instant rows; else the other phase's block: the scaled torques and path rows) with the
  // contacts `on` acting, by Jet chunks: rows x (3 n + nw).
  Eigen::MatrixXd knotJacobian(int k, const Ipopt::Number* x, const std::vector<char>& on,
                               bool main) {
    const int nj = L_.n, nin = 3 * nj + L_.nw;
    const int rows_k =
        main ? per_knot_[static_cast<std::size_t>(k)] : nj + static_cast<int>(path_rows_.size());
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(rows_k, nin);
    for (int chunk = 0; chunk < nin; chunk += kJetChunk) {
      VectorX<Jet> q(nj), v(nj), a(nj), z(nj);
      for (int j = 0; j < nj; ++j) {
        q[j] = Jet(x[L_.q(k) + j]);
        v[j] = Jet(x[L_.v(k) + j]);
        a[j] = Jet(x[L_.a(k) + j]);
        z[j] = Jet(0.0);
      }
      ContactState<Jet> in = contactInputs<Jet>(k, x, on);
      seedDirections(chunk, &q, &v, &a, &in);
      const std::vector<Jet> ex = rowValues(p_, q, v, a, z, in);
      int c = 0;
      const auto put = [&](const Jet& value, double scale) {
        for (int d = chunk; d < std::min(nin, chunk + kJetChunk); ++d)
          J(c, d) = scale * value.v[d - chunk];
        ++c;
      };
      for (int j = 0; j < nj; ++j) {
        const int tr = torque_row_[static_cast<std::size_t>(j)];
        put(ex[static_cast<std::size_t>(tr)],
            main ? -1.0 : p_.rows()[static_cast<std::size_t>(tr)].scale);
      }
      for (int r : path_rows_) {
        put(ex[static_cast<std::size_t>(r)],
            rowOn(r, on) ? p_.rows()[static_cast<std::size_t>(r)].scale : 0.0);
      }
      if (!main) continue;
      for (const auto& [ir, kk] : instants_) {
        if (kk == k) put(instantValue<Jet>(ir, q, v), 1.0);
      }
    }
    return J;
  }

  // The contacts acting at knot k: those whose closed window holds u(k) (the knot's block).
  std::vector<char> knotActive(int k) const {
    std::vector<char> on;
    for (const ExtraContact& c : p_.contacts()) on.push_back(active(c.index, k) ? 1 : 0);
    return on;
  }
  // The other phase at knot k: the contacts open on the piece after it (a lift-off at u(k))
  // or before it (a touch-down), whichever differs from knotActive; knotActive elsewhere.
  std::vector<char> sideActive(int k) const {
    const double uk = u(k);
    std::vector<char> before, after;
    for (const ExtraContact& c : p_.contacts()) {
      before.push_back(k > 0 && c.start < uk && c.end >= uk ? 1 : 0);
      after.push_back(k < L_.intervals && c.start <= uk && c.end > uk ? 1 : 0);
    }
    const std::vector<char> here = knotActive(k);
    if (k < L_.intervals && after != here) return after;
    if (k > 0 && before != here) return before;
    return here;
  }
  bool rowOn(int r, const std::vector<char>& on) const {
    const int c = p_.rows()[static_cast<std::size_t>(r)].contact;
    return c < 0 || on[static_cast<std::size_t>(c)] != 0;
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
    for (int k = 0; k < L_.knots(); ++k) {
      const int c0 = side_offset_[static_cast<std::size_t>(k)];
      if (c0 < 0) continue;
      for (int r = 0; r < nj + static_cast<int>(path_rows_.size()); ++r) {
        for (int d = 0; d < 3 * nj; ++d) pattern_.emplace_back(c0 + r, L_.q(k) + d);
        for (int w = 0; w < L_.nw; ++w) pattern_.emplace_back(c0 + r, L_.w(k) + w);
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
    if (midpoint_) {
      for (int i = 0; i < L_.intervals; ++i) {
        for (int r = 0; r < nj; ++r) {
          const int c = mid_offset_ + nj * i + r;
          for (int base :
               {L_.q(i), L_.q(i + 1), L_.v(i), L_.v(i + 1), L_.a(i), L_.a(i + 1), L_.am(i)})
            for (int j = 0; j < nj; ++j) pattern_.emplace_back(c, base + j);
          for (int k : {i, i + 1})
            for (int w = 0; w < L_.nw; ++w) pattern_.emplace_back(c, L_.w(k) + w);
          pattern_.emplace_back(c, L_.tau(i) + r);
          pattern_.emplace_back(c, L_.tau(i + 1) + r);
        }
      }
    }
    return pattern_;
  }

  const Problem& p_;
  std::string seed_;  // guess or standing (get_starting_point)
  bool midpoint_ = false;
  Layout L_;
  double T_ = 1.0, h_ = 1.0, weight_ = 1.0;
  std::vector<int> torque_row_, change_rows_, path_rows_, objective_joints_;
  std::vector<std::pair<int, int>> instants_;              // (instant row, knot)
  std::vector<std::pair<int, int>> wrench_rows_;           // per wrench variable: (contact, row)
  std::vector<double> wrench_gain2_;                       // its objective factor's gain^2 unit^2
  std::vector<int> per_knot_, knot_offset_, side_offset_;  // side: -1 none
  int m_defects_ = 0, change_offset_ = 0, mid_offset_ = 0, m_ = 0;
  std::vector<std::pair<int, int>> pattern_;
  Eigen::VectorXd x_;
  Layout coarse_layout_;
  Eigen::VectorXd coarse_x_;  // empty: no coarser solution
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

// The command line (see the top of the file).
struct PeerArguments {
  std::string problem_path = "examples/kick.yaml", out = "out/peer-collocation";
  std::vector<int> sizes = {20, 50, 100};
  int max_iter = 1000;
  std::string seed = "standing";
  bool refine = false;  // seed each size from the previous size's solution
  bool midpoint = false;
  std::vector<std::pair<std::string, std::string>> ipopt_options;
};

// The arguments; false (with a message) on a bad --seed or --ipopt.
bool parseArguments(int argc, char** argv, PeerArguments* args) {
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--intervals") && i + 1 < argc) {
      args->sizes.clear();
      std::stringstream s(argv[++i]);
      std::string item;
      while (std::getline(s, item, ',')) args->sizes.push_back(std::stoi(item));
    } else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) {
      args->out = argv[++i];
    } else if (!std::strcmp(argv[i], "--max-iter") && i + 1 < argc) {
      args->max_iter = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--refine")) {
      args->refine = true;
    } else if (!std::strcmp(argv[i], "--midpoint-dynamics")) {
      args->midpoint = true;
    } else if (!std::strcmp(argv[i], "--seed") && i + 1 < argc) {
      args->seed = argv[++i];
      if (args->seed != "guess" && args->seed != "standing") {
        std::fprintf(stderr, "peer_collocation: --seed %s: guess or standing\n",
                     args->seed.c_str());
        return false;
      }
    } else if (!std::strcmp(argv[i], "--ipopt") && i + 1 < argc) {
      const std::string kv = argv[++i];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) {
        std::fprintf(stderr, "peer_collocation: --ipopt %s: NAME=VALUE\n", kv.c_str());
        return false;
      }
      args->ipopt_options.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
    } else {
      args->problem_path = argv[i];
    }
  }
  return true;
}

// IPOPT's settings: limited-memory Hessian, adaptive mu, tolerances 1e-6, MUMPS, then each
// --ipopt NAME=VALUE as the option is registered (a number, an integer or a text).
Ipopt::SmartPtr<Ipopt::IpoptApplication> ipoptApplication(const PeerArguments& args) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  app->Options()->SetNumericValue("tol", 1e-6);
  app->Options()->SetNumericValue("constr_viol_tol", 1e-6);
  app->Options()->SetIntegerValue("max_iter", args.max_iter);
  app->Options()->SetStringValue("linear_solver", "mumps");
  for (const auto& [name, value] : args.ipopt_options) {
    // As the option is registered: a number, an integer or a text.
    const Ipopt::SmartPtr<const Ipopt::RegisteredOption> option =
        app->RegOptions()->GetOption(name);
    bool ok = false;
    if (Ipopt::IsValid(option) && option->Type() == Ipopt::OT_Number) {
      ok = app->Options()->SetNumericValue(name, std::strtod(value.c_str(), nullptr));
    } else if (Ipopt::IsValid(option) && option->Type() == Ipopt::OT_Integer) {
      ok = app->Options()->SetIntegerValue(name, std::atoi(value.c_str()));
    } else if (Ipopt::IsValid(option)) {
      ok = app->Options()->SetStringValue(name, value);
    }
    if (!ok) throw std::invalid_argument("--ipopt " + name + "=" + value + ": IPOPT refuses it");
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) throw std::runtime_error("IPOPT init");
  return app;
}

// The knot file of the peer's solution: t, q, qd, qdd (and the extra contacts' wrenches) at the
// knots, as `sipline certify --motion` reads it.
void writeKnotFile(const std::string& path, const Problem& problem, const HermiteSimpson& nlp) {
  const Layout& L = nlp.layout();
  const Eigen::VectorXd& x = nlp.solution();
  const auto names = problem.model().jointNames();
  std::ofstream f(path);
  f << std::setprecision(17) << "t";
  for (const char* pre : {"q:", "qd:", "qdd:"})
    for (const auto& nm : names) f << ',' << pre << nm;
  const auto rows = problem.contactRowNames();
  for (const auto& [c, row] : nlp.wrenchRows()) f << ",w:" << rows[static_cast<std::size_t>(row)];
  f << '\n';
  for (int k = 0; k < L.knots(); ++k) {
    f << (k == L.intervals ? nlp.duration() : nlp.duration() * k / L.intervals);
    for (int base : {L.q(k), L.v(k), L.a(k)})
      for (int j = 0; j < L.n; ++j) f << ',' << x[base + j];
    for (int w = 0; w < L.nw; ++w) f << ',' << problem.wrenchUnit() * x[L.w(k) + w];
    f << '\n';
  }
}

// The violated entries of a certificate: their number and the worst one's text (its scaled
// excess over the bounds), "-" when none.
std::pair<int, std::string> worstViolation(const Problem& problem, const Certificate& c) {
  int violated = 0;
  double worst = 0.0;
  std::string worst_text = "-";
  for (const auto& e : c.entries) {
    if (e.status != Status::violated) continue;
    ++violated;
    double scale = 1.0;
    for (const Row& r : problem.rows())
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
  return {violated, worst_text};
}

}  // namespace

int main(int argc, char** argv) {
  PeerArguments args;
  if (!parseArguments(argc, argv, &args)) return 4;
  Layout coarse_layout;
  Eigen::VectorXd coarse;
  try {
    const Problem problem = Problem::load(args.problem_path);
    std::filesystem::create_directories(args.out);
    const std::string stem = std::filesystem::path(args.problem_path).stem().string();
    std::printf(
        "| problem | knots | IPOPT | iterations | peer time [s] | rows x pieces violated | "
        "undecided | worst witness (scaled excess) |\n|---|---|---|---|---|---|---|---|\n");
    for (int intervals : args.sizes) {
      Ipopt::SmartPtr<HermiteSimpson> nlp =
          new HermiteSimpson(problem, intervals, args.seed, args.midpoint);
      if (args.refine && coarse.size() > 0) nlp->refineFrom(coarse_layout, coarse);
      Ipopt::SmartPtr<Ipopt::IpoptApplication> app = ipoptApplication(args);
      const double t0 = wallSeconds();
      app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
      const double seconds = wallSeconds() - t0;
      nlp->printViolations(nlp->solution());
      coarse_layout = nlp->layout();
      coarse = nlp->solution();
      const Layout& L = nlp->layout();
      const std::string knots = args.out + "/" + stem + "_" + std::to_string(L.knots()) + "knots";
      writeKnotFile(knots + ".csv", problem, *nlp);
      // certify --motion FILE --interpolation cubic-hermite.
      const MotionFit fit = fitMotion(problem, readMotion(knots + ".csv", "cubic-hermite"));
      CertifyOptions o = fit.problem.spec().certify;
      o.threads = 2;
      const Certificate c = certify(fit.problem, fit.x, o);
      {
        std::ofstream f(knots + ".certificate.json");
        f << motionCertificateText(fit, c);
      }
      const auto [violated, worst_text] = worstViolation(fit.problem, c);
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
