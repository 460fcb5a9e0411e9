// The peer baseline of issue 14: the kick as a roboticist would solve it without sipline — direct
// collocation on a grid of M instants with IPOPT — certified afterwards by sipline's certificate
// (the code `sipline certify` runs), beside sipline's own certified plan, in one run.
//
// The NLP is exactly what `sipline plan --method grid --grid-points M` hands its augmented
// Lagrangian (plan.cpp, addBlocks), one sipline row per IPOPT row:
//   min_X  f = 1/2 |r(X)|^2   r: the grid blocks' objective residuals, i.e. the trapezoid rule
//                             on the M instants of w int sum_j (dtau_j/dt)^2 dt, divided by
//                             objectiveReference (plan.hpp) as sipline's optimiser does;
//   s.t.   g(X) <= 0          every continuous row at t_k = k T / (M - 1), k = 0 .. M - 1, each
//                             finite side, scale (v - hi) and scale (lo - v) (scale: 1 / limit);
//                             velocity and acceleration limits on the derivative splines' control
//                             points, shrunk by the plan's safety fraction (as the grid plan);
//          h(X) = 0           the instant rows (the kick's impact velocity), / max(|target|, 0.1);
//          lo <= X <= hi      control points within the joint limits, T within its bounds.
// Same decision variables (the free B-spline control points and T), same dynamics and rows
// (sipline's templated expressions), same starting point (Problem::initialGuess). Derivatives:
// the blocks' own exact first derivatives (forward-mode ceres::Jet, the grid blocks' only
// Jacobian), objective gradient J_r^T r; the Hessian of the Lagrangian by IPOPT's limited-memory
// BFGS. IPOPT's options are printed by the run (ipoptOptions below: why each).
//
// Usage: peer_ipopt [run] [PROBLEM.yaml] [--grid-points M] [--threads N] [--out DIR]
//                   [--time-limit S] [--ipopt NAME=VALUE ...] [--no-sipline] [--no-alm-grid]
//          run: IPOPT, its certificate, sipline's ALM on the same grid and sipline's certified
//               plan (taylor, the file's options); writes DIR/ipopt, DIR/alm-grid, DIR/sipline
//               (solution.json, certificate.json, trajectory.csv, models.json: `sipline certify
//               DIR/ipopt/solution.json`, `sipline plot DIR/ipopt`), default DIR out/peer-ipopt.
//        peer_ipopt check [PROBLEM.yaml] [--grid-points M]
//               the NLP's objective gradient and constraint Jacobian against central
//               differences at the initial guess and at a perturbed point (exit 1 on a mismatch).
// PROBLEM defaults to examples/kick.yaml, M to 100, N to 2, S (CPU seconds, IPOPT's and the ALM's
// budget) to the problem's solver.time_limit.
#include <sys/resource.h>

#include <IpIpoptApplication.hpp>
#include <IpRegOptions.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <sipline/sip.hpp>

#include "../sip/block_timing.hpp"  // cpuSeconds
#include "sipline/sip/testing.hpp"  // the optimiser's residual blocks, parallelFor

using namespace sipline;
using namespace sipline::sip;
using sipline::sip::bench::cpuSeconds;
using sipline::sip::testing::Block;
using sipline::sip::testing::BlockRow;

namespace {

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// The rows of sipline's grid method as one NLP: objective residuals, inequality and equality
// constraints, each block's dense pattern (its rows x the columns of its parameter blocks).
struct CollocationNlp {
  const Problem& problem;
  std::vector<Block> blocks;
  double objective_scale = 1.0;  // 1 / objectiveReference: the objective's scale
  struct Map {
    std::vector<int> constraint;  // per row: its constraint index, -1 for an objective row
    std::vector<int> column;      // per local variable: its column of X
    std::size_t nnz_offset = 0;   // first nonzero of the block's constraint rows
  };
  std::vector<Map> maps;
  int num_constraints = 0;
  std::size_t nnz = 0;
  std::vector<char> equality;                   // per constraint
  std::vector<std::pair<int, int>> constraint;  // per constraint: (block, row)

  CollocationNlp(const Problem& p, int grid_points, double safety, double constraint_tolerance)
      : problem(p) {
    objective_scale = 1.0 / objectiveReference(p);  // no remainder on a grid
    blocks = testing::gridBlocks(p, grid_points, objective_scale);
    for (Block& b : testing::instantBlocks(p, constraint_tolerance)) blocks.push_back(b);
    for (Block& b : testing::derivativeLimitBlocks(p, safety)) blocks.push_back(b);
    for (std::size_t bi = 0; bi < blocks.size(); ++bi) {
      const Block& b = blocks[bi];
      Map m;
      for (int pb : b.blocks()) {
        for (int e = 0; e < p.blockSizes()[pb]; ++e) m.column.push_back(p.blockOffset(pb) + e);
      }
      m.nnz_offset = nnz;
      for (int r = 0; r < b.numRows(); ++r) {
        if (b.kind(r) == BlockRow::objective) {
          m.constraint.push_back(-1);
          continue;
        }
        m.constraint.push_back(num_constraints++);
        equality.push_back(b.kind(r) == BlockRow::equality ? 1 : 0);
        constraint.emplace_back(static_cast<int>(bi), r);
        nnz += m.column.size();
      }
      maps.push_back(std::move(m));
    }
  }
  int numVariables() const { return problem.numParameters(); }
  std::string label(int c) const {
    const auto [b, r] = constraint[static_cast<std::size_t>(c)];
    return blocks[static_cast<std::size_t>(b)].label(r);
  }
};

// One evaluation of every block at x: values, and with `jacobian` each block's rows x local
// columns (row-major, the layout of CollocationNlp::Map::column).
struct NlpValues {
  std::vector<std::vector<double>> values;    // [block][row]
  std::vector<std::vector<double>> jacobian;  // [block][row * locals + local]
  double seconds = 0.0;
};

bool evaluateNlp(const CollocationNlp& nlp, const double* x, bool jacobian, int threads,
                 NlpValues* out) {
  const Problem& p = nlp.problem;
  const int nb = static_cast<int>(nlp.blocks.size());
  out->values.resize(static_cast<std::size_t>(nb));
  out->jacobian.resize(static_cast<std::size_t>(nb));
  std::vector<char> ok(static_cast<std::size_t>(nb), 1);
  const double start = wallSeconds();
  testing::parallelFor(nb, threads, [&](int bi) {
    const Block& b = nlp.blocks[static_cast<std::size_t>(bi)];
    const auto& cols = nlp.maps[static_cast<std::size_t>(bi)].column;
    std::vector<const double*> params;
    std::vector<std::vector<double>> jac;
    for (int pb : b.blocks()) {
      params.push_back(x + p.blockOffset(pb));
      if (jacobian) jac.emplace_back(static_cast<std::size_t>(b.numRows() * p.blockSizes()[pb]));
    }
    std::vector<double*> jp;
    for (auto& j : jac) jp.push_back(j.data());
    auto& v = out->values[static_cast<std::size_t>(bi)];
    v.assign(static_cast<std::size_t>(b.numRows()), 0.0);
    ok[static_cast<std::size_t>(bi)] = b.evaluate(params, v.data(), jacobian ? &jp : nullptr);
    if (!jacobian) return;
    // Parameter blocks side by side: row r's locals in the order of Map::column.
    auto& J = out->jacobian[static_cast<std::size_t>(bi)];
    const std::size_t locals = cols.size();
    J.assign(static_cast<std::size_t>(b.numRows()) * locals, 0.0);
    std::size_t off = 0;
    for (std::size_t k = 0; k < b.blocks().size(); ++k) {
      const std::size_t bs = static_cast<std::size_t>(p.blockSizes()[b.blocks()[k]]);
      for (int r = 0; r < b.numRows(); ++r) {
        for (std::size_t e = 0; e < bs; ++e)
          J[static_cast<std::size_t>(r) * locals + off + e] =
              jac[k][static_cast<std::size_t>(r) * bs + e];
      }
      off += bs;
    }
  });
  out->seconds = wallSeconds() - start;
  return std::all_of(ok.begin(), ok.end(), [](char c) { return c != 0; });
}

// f, its gradient, g and the Jacobian's nonzeros (in the order of the pattern) from one
// evaluation.
double objectiveOf(const CollocationNlp& nlp, const NlpValues& v) {
  double f = 0.0;
  for (std::size_t bi = 0; bi < nlp.blocks.size(); ++bi) {
    const auto& con = nlp.maps[bi].constraint;
    for (std::size_t r = 0; r < con.size(); ++r) {
      if (con[r] < 0) f += 0.5 * v.values[bi][r] * v.values[bi][r];
    }
  }
  return f;
}
void gradientOf(const CollocationNlp& nlp, const NlpValues& v, double* grad) {
  std::fill(grad, grad + nlp.numVariables(), 0.0);
  for (std::size_t bi = 0; bi < nlp.blocks.size(); ++bi) {
    const auto& m = nlp.maps[bi];
    const std::size_t locals = m.column.size();
    for (std::size_t r = 0; r < m.constraint.size(); ++r) {
      if (m.constraint[r] >= 0) continue;
      const double rv = v.values[bi][r];
      for (std::size_t l = 0; l < locals; ++l)
        grad[m.column[l]] += rv * v.jacobian[bi][r * locals + l];
    }
  }
}
void constraintsOf(const CollocationNlp& nlp, const NlpValues& v, double* g) {
  for (std::size_t bi = 0; bi < nlp.blocks.size(); ++bi) {
    const auto& con = nlp.maps[bi].constraint;
    for (std::size_t r = 0; r < con.size(); ++r) {
      if (con[r] >= 0) g[con[r]] = v.values[bi][r];
    }
  }
}
void jacobianValuesOf(const CollocationNlp& nlp, const NlpValues& v, double* values) {
  for (std::size_t bi = 0; bi < nlp.blocks.size(); ++bi) {
    const auto& m = nlp.maps[bi];
    const std::size_t locals = m.column.size();
    std::size_t k = m.nnz_offset;
    for (std::size_t r = 0; r < m.constraint.size(); ++r) {
      if (m.constraint[r] < 0) continue;
      std::copy_n(v.jacobian[bi].begin() + static_cast<std::ptrdiff_t>(r * locals), locals,
                  values + k);
      k += locals;
    }
  }
}

const char* toString(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS:
      return "Solve_Succeeded";
    case Ipopt::MAXITER_EXCEEDED:
      return "Maximum_Iterations_Exceeded";
    case Ipopt::CPUTIME_EXCEEDED:
      return "Maximum_CpuTime_Exceeded";
    case Ipopt::STOP_AT_TINY_STEP:
      return "Search_Direction_Becomes_Too_Small";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return "Solved_To_Acceptable_Level";
    case Ipopt::LOCAL_INFEASIBILITY:
      return "Infeasible_Problem_Detected";
    case Ipopt::DIVERGING_ITERATES:
      return "Diverging_Iterates";
    case Ipopt::RESTORATION_FAILURE:
      return "Restoration_Failed";
    case Ipopt::ERROR_IN_STEP_COMPUTATION:
      return "Error_In_Step_Computation";
    case Ipopt::INVALID_NUMBER_DETECTED:
      return "Invalid_Number_Detected";
    default:
      return "other_failure";
  }
}

// IPOPT's view of the NLP: evaluations cached per point (one evaluation with Jacobians serves
// grad f and the Jacobian of g; trial points of the line search need values only).
class CollocationTnlp final : public Ipopt::TNLP {
 public:
  CollocationTnlp(const CollocationNlp& nlp, Eigen::VectorXd x0, int threads, double cpu_limit)
      : nlp_(nlp),
        x0_(std::move(x0)),
        threads_(threads),
        start_(wallSeconds()),
        cpu_start_(cpuSeconds()),
        cpu_limit_(cpu_limit) {}

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = nlp_.numVariables();
    m = nlp_.num_constraints;
    nnz_jac_g = static_cast<Ipopt::Index>(nlp_.nnz);
    nnz_h_lag = 0;  // limited-memory Hessian
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    const Eigen::VectorXd lo = nlp_.problem.lowerBounds(), hi = nlp_.problem.upperBounds();
    for (Ipopt::Index i = 0; i < n; ++i) {
      x_l[i] = std::isfinite(lo[i]) ? lo[i] : -kInf;
      x_u[i] = std::isfinite(hi[i]) ? hi[i] : kInf;
    }
    for (Ipopt::Index c = 0; c < m; ++c) {
      g_l[c] = nlp_.equality[static_cast<std::size_t>(c)] ? 0.0 : -kInf;
      g_u[c] = 0.0;
    }
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number*, Ipopt::Number*, Ipopt::Index, bool init_lambda,
                          Ipopt::Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    std::copy_n(x0_.data(), n, x);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    if (!at(x, false)) return false;
    f = objectiveOf(nlp_, values_);
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    if (!at(x, true)) return false;
    gradientOf(nlp_, values_, grad);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    if (!at(x, false)) return false;
    constraintsOf(nlp_, values_, g);
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override {
    if (values == nullptr) {  // the pattern, once
      for (std::size_t bi = 0; bi < nlp_.blocks.size(); ++bi) {
        const auto& m = nlp_.maps[bi];
        std::size_t k = m.nnz_offset;
        for (int c : m.constraint) {
          if (c < 0) continue;
          for (int col : m.column) {
            rows[k] = c;
            cols[k] = col;
            ++k;
          }
        }
      }
      return true;
    }
    if (!at(x, true)) return false;
    jacobianValuesOf(nlp_, values_, values);
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index iter, Ipopt::Number obj,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number,
                             Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                             Ipopt::Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    if (iter % 50 == 0) {
      std::fprintf(stderr, "  IPOPT iteration %4d: f %.6e, primal inf. %.2e, dual inf. %.2e\n",
                   static_cast<int>(iter), obj, inf_pr, inf_du);
    }
    history.push_back({static_cast<int>(iter), wallSeconds() - start_, obj, inf_pr, inf_du});
    // The CPU budget on user + system time of the process (IPOPT's max_cpu_time counts user time
    // only): false stops IPOPT (User_Requested_Stop).
    out_of_time = cpuSeconds() - cpu_start_ > cpu_limit_;
    return !out_of_time;
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number*, Ipopt::Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    f_ = obj;
    g_.assign(g, g + m);
  }

  // Counters: evaluations (values only, with Jacobians) and their wall time; per iteration:
  // wall time since construction, f, primal and dual infeasibility (IPOPT's measures).
  int value_evaluations = 0, jacobian_evaluations = 0;
  struct Iterate {
    int iteration;
    double seconds, f, primal, dual;
  };
  std::vector<Iterate> history;
  bool out_of_time = false;
  double evaluation_seconds = 0.0;
  Ipopt::SolverReturn status() const { return status_; }
  const Eigen::VectorXd& solution() const { return x_; }
  double objective() const { return f_; }
  const std::vector<double>& constraints() const { return g_; }

 private:
  static constexpr double kInf = 1e20;  // beyond nlp_{lower,upper}_bound_inf (1e19): no bound
  // Evaluates at x unless the cache holds x (with Jacobians when `jacobian`).
  bool at(const double* x, bool jacobian) {
    const int n = nlp_.numVariables();
    const bool same =
        cached_.size() == static_cast<std::size_t>(n) && std::equal(x, x + n, cached_.begin());
    if (same && valid_ && (have_jacobian_ || !jacobian)) return true;
    cached_.assign(x, x + n);
    valid_ = evaluateNlp(nlp_, x, jacobian, threads_, &values_);
    have_jacobian_ = jacobian;
    (jacobian ? jacobian_evaluations : value_evaluations)++;
    evaluation_seconds += values_.seconds;
    return valid_;
  }

  const CollocationNlp& nlp_;
  Eigen::VectorXd x0_;
  int threads_;
  double start_, cpu_start_, cpu_limit_;
  std::vector<double> cached_;
  bool valid_ = false, have_jacobian_ = false;
  NlpValues values_;
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  Eigen::VectorXd x_;
  double f_ = 0.0;
  std::vector<double> g_;
};

// IPOPT's options, as a roboticist sets them for a trajectory optimisation with exact first
// derivatives and no Hessian (docs/reproduction.md "The peer baseline").
struct IpoptSetting {
  std::string name, value, why;
};
// `overrides` (--ipopt NAME=VALUE) replace a default's value or add an option.
std::vector<IpoptSetting> ipoptOptions(
    double time_limit, const std::vector<std::pair<std::string, std::string>>& overrides) {
  char cpu[32];
  std::snprintf(cpu, sizeof cpu, "%g", time_limit);
  std::vector<IpoptSetting> out = {
      {"hessian_approximation", "limited-memory", "no second derivatives (L-BFGS, 6 pairs)"},
      {"tol", "1e-6", "IPOPT's 1e-8 is not reached with an L-BFGS Hessian"},
      {"constr_viol_tol", "1e-4",
       "IPOPT's default, on the scaled rows: 1e-4 of each limit "
       "(sipline's ALM stops at 1e-3)"},
      {"mu_strategy", "adaptive", "the usual choice for trajectory optimisation"},
      {"max_iter", "3000", ""},
      {"max_cpu_time", cpu,
       "the problem's solver.time_limit [s], sipline's budget too (checked on user + system "
       "time)"},
      {"linear_solver", "mumps", "Debian's IPOPT has no HSL solvers"},
  };
  for (const auto& [name, value] : overrides) {
    const auto it =
        std::find_if(out.begin(), out.end(), [&](const IpoptSetting& s) { return s.name == name; });
    if (it != out.end()) {
      it->value = value;
      it->why = "--ipopt";
    } else {
      out.push_back({name, value, "--ipopt"});
    }
  }
  return out;
}

// Sets one option with the type IPOPT registered for it (integer, number or string).
void setIpoptOption(Ipopt::IpoptApplication& app, const IpoptSetting& s) {
  const Ipopt::SmartPtr<const Ipopt::RegisteredOption> reg = app.RegOptions()->GetOption(s.name);
  bool ok = false;
  if (Ipopt::IsValid(reg)) {
    std::size_t used = 0;
    try {
      switch (reg->Type()) {
        case Ipopt::OT_Integer: {
          const int i = std::stoi(s.value, &used);
          ok = used == s.value.size() && app.Options()->SetIntegerValue(s.name, i);
          break;
        }
        case Ipopt::OT_Number: {
          const double d = std::stod(s.value, &used);
          ok = used == s.value.size() && app.Options()->SetNumericValue(s.name, d);
          break;
        }
        default:
          ok = app.Options()->SetStringValue(s.name, s.value);
      }
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (ok) return;
  throw std::invalid_argument("--ipopt " + s.name + "=" + s.value +
                              ": IPOPT refuses the option or its value");
}

struct IpoptRun {
  Ipopt::SolverReturn status = Ipopt::UNASSIGNED;
  Eigen::VectorXd x;
  int iterations = 0, value_evaluations = 0, jacobian_evaluations = 0;
  double wall = 0.0, cpu = 0.0, evaluation_seconds = 0.0, objective = 0.0;
  double max_violation = 0.0;  // max over constraints of the scaled violation
  std::vector<std::string> worst;
  std::vector<CollocationTnlp::Iterate> history;
};

// When IPOPT's iterates became usable: the first iteration feasible on the grid (primal
// infeasibility within constr_viol_tol) whose objective is within `fraction` of the final one
// (and stays feasible from there), or -1.
int settledAt(const std::vector<CollocationTnlp::Iterate>& h, double fraction) {
  if (h.empty()) return -1;
  const double final_f = h.back().f;
  int k = static_cast<int>(h.size());
  while (k > 0 && h[static_cast<std::size_t>(k - 1)].primal <= 1e-4 &&
         std::fabs(h[static_cast<std::size_t>(k - 1)].f - final_f) <= fraction * std::fabs(final_f))
    --k;
  return k < static_cast<int>(h.size()) ? k : -1;
}

IpoptRun solveWithIpopt(const CollocationNlp& nlp, int threads, double time_limit,
                        const std::vector<IpoptSetting>& settings, const std::string& log_file) {
  const double w0 = wallSeconds(), c0 = cpuSeconds();
  Ipopt::SmartPtr<CollocationTnlp> tnlp =
      new CollocationTnlp(nlp, nlp.problem.initialGuess(), threads, time_limit);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  for (const IpoptSetting& s : settings) setIpoptOption(*app, s);
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");  // no banner
  app->Options()->SetStringValue("print_timing_statistics", "yes");
  if (!log_file.empty()) {
    app->Options()->SetStringValue("output_file", log_file);
    app->Options()->SetIntegerValue("file_print_level", 5);
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded)
    throw std::runtime_error("IPOPT failed to initialise");
  app->OptimizeTNLP(Ipopt::GetRawPtr(tnlp));
  IpoptRun r;
  r.wall = wallSeconds() - w0;
  r.cpu = cpuSeconds() - c0;
  r.status = tnlp->out_of_time ? Ipopt::CPUTIME_EXCEEDED : tnlp->status();
  r.x = tnlp->solution().size() > 0 ? tnlp->solution() : nlp.problem.initialGuess();
  r.iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
  r.value_evaluations = tnlp->value_evaluations;
  r.jacobian_evaluations = tnlp->jacobian_evaluations;
  r.evaluation_seconds = tnlp->evaluation_seconds;
  r.objective = tnlp->objective();
  r.history = tnlp->history;
  std::vector<std::pair<double, int>> viol;
  const auto& g = tnlp->constraints();
  for (std::size_t c = 0; c < g.size(); ++c) {
    const double v = nlp.equality[c] ? std::fabs(g[c]) : std::max(0.0, g[c]);
    r.max_violation = std::max(r.max_violation, v);
    if (v > 0.0) viol.emplace_back(v, static_cast<int>(c));
  }
  std::sort(viol.rbegin(), viol.rend());
  for (std::size_t k = 0; k < viol.size() && k < 5; ++k) {
    r.worst.push_back(nlp.label(viol[k].second) + " (scaled violation " +
                      std::to_string(viol[k].first) + ")");
  }
  return r;
}

// What the certificate and dense samples say about a motion planned on a grid: per row with a
// violated entry, the entries violated, the worst sampled excess between the instants, and the
// row's worst margin at the M grid instants themselves.
struct RowFinding {
  std::string row;
  int violated = 0;
  double bound = 0.0;           // magnitude of the row's limit (tolerance)
  double witness_excess = 0.0;  // the certificate's witnesses: most beyond the bound
  double witness_time = 0.0;
  double dense_excess = 0.0;  // dense samples (40 per grid step): most beyond the bound
  double grid_margin = 0.0;   // the row's worst margin at the M instants (row units)
};

std::vector<RowFinding> findings(const Problem& p, const Eigen::VectorXd& x,
                                 const Certificate& cert, int grid_points, int threads) {
  std::map<std::string, RowFinding> by_row;
  for (const CertificateEntry& e : cert.entries) {
    if (e.status != Status::violated) continue;
    RowFinding& f = by_row[e.constraint];
    f.row = e.constraint;
    ++f.violated;
    const double lo = std::isfinite(e.lo) ? std::fabs(e.lo) : 0.0;
    const double hi = std::isfinite(e.hi) ? std::fabs(e.hi) : 0.0;
    f.bound = std::max(lo, hi);
    const double excess = std::max(e.witness_value - e.hi, e.lo - e.witness_value);
    if (excess > f.witness_excess) {
      f.witness_excess = excess;
      f.witness_time = e.witness_time;
    }
  }
  EvaluateOptions eo;
  eo.method = EvaluationMethod::grid;
  eo.threads = threads;
  eo.grid_points = grid_points;
  const Evaluation at_grid = evaluate(p, x, eo);
  eo.grid_points = 40 * (grid_points - 1) + 1;  // contains the M instants
  const Evaluation dense = evaluate(p, x, eo);
  std::vector<RowFinding> out;
  for (auto& [name, f] : by_row) {
    for (std::size_t r = 0; r < p.rows().size(); ++r) {
      if (p.rows()[r].name != name) continue;
      f.dense_excess = std::max(0.0, -dense.worst_margin[r]);
      f.grid_margin = at_grid.worst_margin[r];
    }
    out.push_back(f);
  }
  std::sort(out.begin(), out.end(), [](const RowFinding& a, const RowFinding& b) {
    return a.witness_excess / std::max(a.bound, 1e-300) >
           b.witness_excess / std::max(b.bound, 1e-300);
  });
  return out;
}

// The objective on the M instants by the trapezoid rule (the grid method's own measure).
double gridCost(const Problem& p, const Eigen::VectorXd& x, int grid_points, int threads) {
  EvaluateOptions eo;
  eo.method = EvaluationMethod::grid;
  eo.threads = threads;
  eo.grid_points = grid_points;
  return evaluate(p, x, eo).objective;
}

// The output files of `sipline plan` for a motion x, so that `sipline certify` / `sipline plot`
// read it.
void writeOutputs(const std::string& dir, const Problem& p, const PlanResult& r,
                  const PlanOptions& o) {
  std::filesystem::create_directories(dir);
  writeSolution(dir + "/solution.json", p, r, o);
  writeCertificate(dir + "/certificate.json", p, r.certificate);
  writeTrajectory(dir + "/trajectory.csv", p, r.x, 401);
  writeModels(dir + "/models.json", p, r.x, "");
}

struct Column {
  std::string name, status, iterations;
  double cost = 0.0, grid_cost = std::numeric_limits<double>::quiet_NaN(), duration = 0.0;
  double wall = 0.0, cpu = 0.0, solve_wall = 0.0, eval = 0.0, cert_seconds = 0.0;
  Certificate certificate;
  std::vector<RowFinding> found;
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

void printTable(const std::vector<Column>& cols, int grid_points) {
  const auto line = [&](const std::string& what, const auto& cell) {
    std::printf("| %s |", what.c_str());
    for (const Column& c : cols) std::printf(" %s |", cell(c).c_str());
    std::printf("\n");
  };
  std::printf("\n|  |");
  for (const Column& c : cols) std::printf(" %s |", c.name.c_str());
  std::printf("\n|---|");
  for (std::size_t k = 0; k < cols.size(); ++k) std::printf("---|");
  std::printf("\n");
  line("status", [](const Column& c) { return c.status; });
  line("iterations", [](const Column& c) { return c.iterations; });
  line("cost ∫Σ(dτ/dt)² dt over [0, T] (N² m² s⁻¹, order-10 models as sipline reports it)",
       [](const Column& c) { return fmt("%.4g", c.cost); });
  line("cost on the " + std::to_string(grid_points) + " instants (trapezoid)", [](const Column& c) {
    return std::isnan(c.grid_cost) ? std::string("–") : fmt("%.4g", c.grid_cost);
  });
  line("duration T [s]", [](const Column& c) { return fmt("%.3f", c.duration); });
  line("solve wall [s] (evaluations + Jacobians)", [](const Column& c) {
    return fmt("%.2f", c.solve_wall) + " (" + fmt("%.2f", c.eval) + ")";
  });
  line("certificate [s]", [](const Column& c) { return fmt("%.2f", c.cert_seconds); });
  line("total wall / CPU [s]",
       [](const Column& c) { return fmt("%.2f", c.wall) + " / " + fmt("%.2f", c.cpu); });
  line("certificate proven / violated / undecided", [](const Column& c) {
    return std::to_string(c.certificate.proven) + " / " + std::to_string(c.certificate.violated) +
           " / " + std::to_string(c.certificate.undecided);
  });
  line("rows violated between the instants", [](const Column& c) {
    std::string s;
    for (const RowFinding& f : c.found) s += (s.empty() ? "" : ", ") + f.row;
    return s.empty() ? std::string("–") : s;
  });
}

void printFindings(const std::string& name, const std::vector<RowFinding>& found, int grid_points) {
  if (found.empty()) {
    std::printf("\n%s: no certificate entry violated.\n", name.c_str());
    return;
  }
  std::printf(
      "\n%s: rows the certificate finds violated (they hold at the %d instants: worst margin "
      "there; between them: the certificate's witness and dense samples, 40 per grid step)\n\n",
      name.c_str(), grid_points);
  std::printf(
      "| row | intervals violated | limit | worst margin at the instants | witness: beyond the "
      "limit (at t) | dense samples: beyond the limit |\n|---|---|---|---|---|---|\n");
  for (const RowFinding& f : found) {
    const double rel = f.bound > 0 ? 100.0 * f.witness_excess / f.bound : 0.0;
    const double drel = f.bound > 0 ? 100.0 * f.dense_excess / f.bound : 0.0;
    std::printf("| %s | %d | %.4g | %.3g | %.3g (%.2g %%, t = %.3f s) | %.3g (%.2g %%) |\n",
                f.row.c_str(), f.violated, f.bound, f.grid_margin, f.witness_excess, rel,
                f.witness_time, f.dense_excess, drel);
  }
}

PlanStatus planStatusOf(Ipopt::SolverReturn s, bool certified) {
  switch (s) {
    case Ipopt::SUCCESS:
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return certified ? PlanStatus::converged_certified : PlanStatus::converged_not_certified;
    case Ipopt::MAXITER_EXCEEDED:
      return certified ? PlanStatus::certified_not_converged : PlanStatus::iteration_limit;
    case Ipopt::CPUTIME_EXCEEDED:
      return certified ? PlanStatus::certified_not_converged : PlanStatus::time_limit;
    case Ipopt::LOCAL_INFEASIBILITY:
      return PlanStatus::infeasible;
    default:  // restoration failure, tiny steps, ...: not converged
      return certified ? PlanStatus::certified_not_converged : PlanStatus::iteration_limit;
  }
}

// sipline's own plan of `problem` with `o` (timed; its files in `dir`).
Column siplinePlan(const std::string& name, const Problem& problem, const PlanOptions& o,
                   const std::string& dir, int grid_points) {
  Column c;
  c.name = name;
  PlanOptions oo = o;
  oo.alm.progress = AlmOptions::Progress::quiet;
  const double w0 = wallSeconds(), c0 = cpuSeconds();
  const PlanResult r = plan(problem, oo);
  c.wall = wallSeconds() - w0;
  c.cpu = cpuSeconds() - c0;
  c.status = toString(r.status);
  c.iterations = std::to_string(r.alm.outer_iterations) + " outer / " +
                 std::to_string(r.alm.total_inner_iterations) + " inner";
  c.cost = objectiveValue(problem, r.x, 10);
  c.grid_cost = gridCost(problem, r.x, grid_points, o.alm.threads);
  c.duration = problem.duration(r.x);
  c.solve_wall = r.alm.seconds;
  for (const AlmIteration& it : r.alm.history) c.eval += it.evaluation_seconds;
  c.cert_seconds = r.certificate.seconds;
  c.certificate = r.certificate;
  c.found = findings(problem, r.x, r.certificate, grid_points, o.alm.threads);
  writeOutputs(dir, problem, r, oo);
  return c;
}

struct Args {
  std::string mode = "run", problem = "examples/kick.yaml", out = "out/peer-ipopt";
  int grid_points = 100, threads = 2;
  double time_limit = -1.0;  // s of CPU; < 0: the problem's solver.time_limit
  std::vector<std::pair<std::string, std::string>> ipopt;  // --ipopt NAME=VALUE
  bool sipline = true, alm_grid = true;
};

Args parseArgs(int argc, char** argv) {
  Args a;
  int i = 1;
  if (i < argc && (std::strcmp(argv[i], "run") == 0 || std::strcmp(argv[i], "check") == 0))
    a.mode = argv[i++];
  bool have_problem = false;
  const auto integer = [&](const char* flag) {
    if (i + 1 >= argc) throw std::invalid_argument(std::string(flag) + ": expected a value");
    const std::string v = argv[++i];
    std::size_t used = 0;
    int n = 0;
    try {
      n = std::stoi(v, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != v.size()) {
      throw std::invalid_argument(std::string(flag) + ": expected an integer, got '" + v + "'");
    }
    return n;
  };
  for (; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--grid-points") {
      a.grid_points = checkRange(integer("--grid-points"), {2, 20000}, "--grid-points");
    } else if (s == "--threads") {
      a.threads = checkRange(integer("--threads"), ranges::kThreads, "--threads");
    } else if (s == "--time-limit") {
      a.time_limit = integer("--time-limit");
      if (a.time_limit <= 0) throw std::invalid_argument("--time-limit: expected seconds > 0");
    } else if (s == "--ipopt") {
      const std::string v = i + 1 < argc ? argv[++i] : "";
      const auto eq = v.find('=');
      if (eq == std::string::npos || eq == 0) {
        throw std::invalid_argument("--ipopt: expected NAME=VALUE, got '" + v + "'");
      }
      a.ipopt.emplace_back(v.substr(0, eq), v.substr(eq + 1));
    } else if (s == "--out") {
      if (i + 1 >= argc) throw std::invalid_argument("--out: expected a directory");
      a.out = argv[++i];
    } else if (s == "--no-sipline") {
      a.sipline = false;
    } else if (s == "--no-alm-grid") {
      a.alm_grid = false;
    } else if (!s.empty() && s[0] != '-' && !have_problem) {
      a.problem = s;
      have_problem = true;
    } else {
      throw std::invalid_argument("unknown argument '" + s + "'");
    }
  }
  return a;
}

// Central differences of f and g along every variable at x (step 1e-6 relative), against the
// Jacobians the NLP gives IPOPT. A mismatch beyond 1e-5 relative (to the column's largest entry)
// fails.
int checkDerivatives(const CollocationNlp& nlp, const Eigen::VectorXd& x, int threads,
                     const char* where) {
  const int n = nlp.numVariables(), m = nlp.num_constraints;
  NlpValues v;
  if (!evaluateNlp(nlp, x.data(), true, threads, &v)) {
    std::printf("%s: the NLP cannot be evaluated\n", where);
    return 1;
  }
  std::vector<double> grad(static_cast<std::size_t>(n)), jac(nlp.nnz);
  gradientOf(nlp, v, grad.data());
  jacobianValuesOf(nlp, v, jac.data());
  // Dense copy of the Jacobian, column-major per variable.
  std::vector<std::vector<double>> dense(static_cast<std::size_t>(n),
                                         std::vector<double>(static_cast<std::size_t>(m), 0.0));
  for (std::size_t bi = 0; bi < nlp.blocks.size(); ++bi) {
    const auto& map = nlp.maps[bi];
    std::size_t k = map.nnz_offset;
    for (int c : map.constraint) {
      if (c < 0) continue;
      for (int col : map.column)
        dense[static_cast<std::size_t>(col)][static_cast<std::size_t>(c)] = jac[k++];
    }
  }
  double worst_g = 0.0, worst_f = 0.0;
  int worst_col = -1;
  std::vector<double> gp(static_cast<std::size_t>(m)), gm(static_cast<std::size_t>(m));
  for (int j = 0; j < n; ++j) {
    const double h = 1e-6 * std::max(1.0, std::fabs(x[j]));
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    NlpValues vp, vm;
    if (!evaluateNlp(nlp, xp.data(), false, threads, &vp) ||
        !evaluateNlp(nlp, xm.data(), false, threads, &vm)) {
      std::printf("%s: the NLP cannot be evaluated beside variable %d\n", where, j);
      return 1;
    }
    constraintsOf(nlp, vp, gp.data());
    constraintsOf(nlp, vm, gm.data());
    const double fd_f = (objectiveOf(nlp, vp) - objectiveOf(nlp, vm)) / (2 * h);
    worst_f = std::max(worst_f, std::fabs(fd_f - grad[static_cast<std::size_t>(j)]) /
                                    std::max(1.0, std::fabs(grad[static_cast<std::size_t>(j)])));
    double colmax = 0.0, err = 0.0;
    for (int c = 0; c < m; ++c) {
      const double a = dense[static_cast<std::size_t>(j)][static_cast<std::size_t>(c)];
      const double fd =
          (gp[static_cast<std::size_t>(c)] - gm[static_cast<std::size_t>(c)]) / (2 * h);
      colmax = std::max(colmax, std::fabs(a));
      err = std::max(err, std::fabs(fd - a));
    }
    const double rel = err / std::max(colmax, 1.0);
    if (rel > worst_g) {
      worst_g = rel;
      worst_col = j;
    }
  }
  const bool ok = worst_f <= 1e-5 && worst_g <= 1e-5;
  std::printf(
      "%s: %d variables, %d constraints, %zu Jacobian nonzeros; gradient of f vs central "
      "differences: %.2e, Jacobian of g: %.2e (column %d), relative: %s\n",
      where, n, m, nlp.nnz, worst_f, worst_g, worst_col, ok ? "ok" : "MISMATCH");
  return ok ? 0 : 1;
}

// check: the NLP's derivatives against central differences at the initial guess and at a
// perturbed point (seed 14).
int checkMode(const CollocationNlp& nlp, const Problem& problem, int threads) {
  int rc = checkDerivatives(nlp, problem.initialGuess(), threads, "initial guess");
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Eigen::VectorXd x = problem.initialGuess();
  const Eigen::VectorXd lo = problem.lowerBounds(), hi = problem.upperBounds();
  for (int j = 0; j + 1 < x.size(); ++j) x[j] = std::clamp(x[j] + 0.05 * d(rng), lo[j], hi[j]);
  x[x.size() - 1] *= 0.9;
  rc |= checkDerivatives(nlp, x, threads, "perturbed point");
  return rc;
}

// How soon IPOPT's iterates were feasible on the grid and within 10 % and 1 % of the final cost,
// and every iterate's cost and infeasibilities in DIR/iterations.csv.
void reportIterations(const IpoptRun& ir, const CollocationNlp& nlp, const std::string& dir) {
  for (double fraction : {0.10, 0.01}) {
    const int k = settledAt(ir.history, fraction);
    if (k < 0) continue;
    const auto& it = ir.history[static_cast<std::size_t>(k)];
    std::printf(
        "  feasible on the grid and within %.0f %% of its final cost from iteration %d on "
        "(%.1f s, grid cost %.4g)\n",
        100 * fraction, it.iteration, it.seconds, it.f / nlp.objective_scale);
  }
  std::FILE* csv = std::fopen((dir + "/iterations.csv").c_str(), "w");
  if (csv != nullptr) {
    std::fprintf(csv, "iteration,seconds,grid_cost,primal_infeasibility,dual_infeasibility\n");
    for (const auto& it : ir.history) {
      std::fprintf(csv, "%d,%.3f,%.9g,%.3e,%.3e\n", it.iteration, it.seconds,
                   it.f / nlp.objective_scale, it.primal, it.dual);
    }
    std::fclose(csv);
  }
}

// The solution file of IPOPT's solution: the solver fields carry IPOPT's iterations as inner
// iterations of one outer iteration; the options those of a grid plan with Jet Jacobians.
void writeIpoptOutputs(const std::string& dir, const Problem& problem, const IpoptRun& ir,
                       const Certificate& cert, double cost, const PlanOptions& o,
                       int grid_points) {
  PlanResult pr;
  pr.x = ir.x;
  pr.certificate = cert;
  pr.objective = cost;
  pr.status = planStatusOf(ir.status, cert.allProven());
  pr.alm.outer_iterations = 1;
  pr.alm.total_inner_iterations = ir.iterations;
  pr.alm.max_violation = ir.max_violation;
  pr.alm.seconds = ir.wall;
  pr.seconds = ir.wall + cert.seconds;
  pr.worst = ir.worst;
  PlanOptions po = o;
  po.method = EvaluationMethod::grid;
  po.grid_points = grid_points;
  po.tighten_by_remainder = false;
  po.jacobian = JacobianMode::jet;
  writeOutputs(dir, problem, pr, po);
}

// IPOPT on the collocation NLP, its solution certified and written to OUT/ipopt: the table's
// column.
Column ipoptColumn(const CollocationNlp& nlp, const Problem& problem, const PlanOptions& o,
                   const std::vector<IpoptSetting>& settings, const Args& a) {
  std::filesystem::create_directories(a.out + "/ipopt");
  const double w0 = wallSeconds(), c0 = cpuSeconds();
  const IpoptRun ir =
      solveWithIpopt(nlp, a.threads, o.alm.time_limit, settings, a.out + "/ipopt/ipopt.log");
  CertifyOptions co = o.certification;
  const Certificate cert = certify(problem, ir.x, co);
  Column c;
  c.name = "IPOPT, direct collocation, " + std::to_string(a.grid_points) + " instants";
  c.status = std::string(toString(ir.status));
  c.iterations = std::to_string(ir.iterations) + " (" + std::to_string(ir.value_evaluations) +
                 " value, " + std::to_string(ir.jacobian_evaluations) + " Jacobian evaluations)";
  c.cost = objectiveValue(problem, ir.x, 10);
  c.grid_cost = gridCost(problem, ir.x, a.grid_points, a.threads);
  c.duration = problem.duration(ir.x);
  c.solve_wall = ir.wall;
  c.eval = ir.evaluation_seconds;
  c.cert_seconds = cert.seconds;
  c.wall = wallSeconds() - w0;
  c.cpu = cpuSeconds() - c0;
  c.certificate = cert;
  c.found = findings(problem, ir.x, cert, a.grid_points, a.threads);
  std::printf(
      "IPOPT: %s after %d iterations, max scaled violation %.2e, %.2f s (CPU %.2f s; "
      "evaluations and Jacobians %.2f s, the rest IPOPT's own: linear algebra, L-BFGS)\n",
      c.status.c_str(), ir.iterations, ir.max_violation, ir.wall, ir.cpu, ir.evaluation_seconds);
  reportIterations(ir, nlp, a.out + "/ipopt");
  writeIpoptOutputs(a.out + "/ipopt", problem, ir, cert, c.cost, o, a.grid_points);
  return c;
}

int run(const Args& a) {
  const ProblemSpec spec = loadProblem(a.problem);
  const Problem problem(spec);
  PlanOptions o = spec.plan;
  o.alm.threads = a.threads;
  o.certification.threads = a.threads;
  if (a.time_limit > 0) o.alm.time_limit = a.time_limit;
  const CollocationNlp nlp(problem, a.grid_points, o.safety, o.alm.constraint_tolerance);
  if (a.mode == "check") return checkMode(nlp, problem, a.threads);

  std::printf(
      "peer baseline: %s as direct collocation on %d instants with IPOPT %s, certified by "
      "sipline; beside sipline's certified plan (%d threads)\n",
      a.problem.c_str(), a.grid_points, IPOPT_VERSION, a.threads);
  std::printf("NLP: %d variables, %d constraints (%d equalities), %zu Jacobian nonzeros\n",
              nlp.numVariables(), nlp.num_constraints,
              static_cast<int>(std::count(nlp.equality.begin(), nlp.equality.end(), 1)), nlp.nnz);
  std::printf("IPOPT options:");
  const std::vector<IpoptSetting> settings = ipoptOptions(o.alm.time_limit, a.ipopt);
  for (const IpoptSetting& s : settings) std::printf(" %s %s;", s.name.c_str(), s.value.c_str());
  std::printf("\n");
  std::fflush(stdout);

  std::vector<Column> cols;
  cols.push_back(ipoptColumn(nlp, problem, o, settings, a));
  if (a.alm_grid) {
    PlanOptions g = o;
    g.method = EvaluationMethod::grid;
    g.grid_points = a.grid_points;
    cols.push_back(
        siplinePlan("sipline ALM, the same " + std::to_string(a.grid_points) + " instants", problem,
                    g, a.out + "/alm-grid", a.grid_points));
  }
  if (a.sipline) {
    cols.push_back(siplinePlan("sipline, certified plan (" + std::string(toString(o.method)) +
                                   " order " + std::to_string(o.taylor_order) + ")",
                               problem, o, a.out + "/sipline", a.grid_points));
  }
  printTable(cols, a.grid_points);
  for (const Column& c : cols) printFindings(c.name, c.found, a.grid_points);
  std::printf("\nwrote %s/ipopt", a.out.c_str());
  if (a.alm_grid) std::printf(", %s/alm-grid", a.out.c_str());
  if (a.sipline) std::printf(", %s/sipline", a.out.c_str());
  std::printf(" (solution.json, certificate.json, trajectory.csv, models.json)\n");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(parseArgs(argc, argv));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "peer_ipopt: %s\n", e.what());
    std::fprintf(
        stderr,
        "usage: peer_ipopt [run|check] [PROBLEM.yaml] [--grid-points M] [--threads N] "
        "[--out DIR] [--time-limit S] [--ipopt NAME=VALUE] [--no-sipline] [--no-alm-grid]\n");
    return 2;
  }
}
