// The three evaluation methods (see evaluate.hpp). Holds the TaylorModel and Interval
// instantiations of the dynamics.
#include "sipline/sip/evaluate.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include "sipline/bspline.hpp"
#include "sipline/sip/expressions.hpp"

namespace sipline::sip {

void parallelFor(int count, int threads, const std::function<void(int)>& f) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, count);
  if (threads <= 1) {
    for (int i = 0; i < count; ++i) f(i);
    return;
  }
  std::atomic<int> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) {
    pool.emplace_back([&] {
      for (int i = next++; i < count; i = next++) {
        try {
          f(i);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!error) error = std::current_exception();
        }
      }
    });
  }
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

void jointState(const Problem& problem, const BSpline& spline, double duration, double t,
                VectorX<double>* q, VectorX<double>* v, VectorX<double>* a, VectorX<double>* jerk) {
  (void)problem;
  *q = spline.evaluateAtTime(t, duration, 0);
  *v = spline.evaluateAtTime(t, duration, 1);
  *a = spline.evaluateAtTime(t, duration, 2);
  *jerk = spline.evaluateAtTime(t, duration, 3);
}

namespace {

// Time box [ta, tb] of evaluation interval i.
Interval intervalTime(const Problem& p, int i, double duration) {
  const auto [ua, ub] = p.intervalParameter(i);
  return {ua * duration, ub * duration};
}

// The joint trajectories on a time box as Taylor models.
template <int N, RemainderMode M>
void taylorInputs(const Problem& p, const BSpline& spline, double duration, int interval,
                  const Interval& time, std::array<VectorX<TaylorModel<N, M>>, 4>* in) {
  const SpanBasis<N, M> basis(spline, p.intervalSpan(interval), duration, time);
  const int n = p.numJoints();
  for (int d = 0; d <= 3; ++d) {
    (*in)[d].resize(n);
    for (int j = 0; j < n; ++j) (*in)[d][j] = basis.combine(d, spline.controlPoints(), j);
  }
}

template <int N, RemainderMode M>
void taylorMethod(const Problem& p, const Eigen::VectorXd& x, const EvaluateOptions& o, Evaluation* ev) {
  const BSpline spline = p.spline(x);
  const double duration = p.duration(x);
  const int ni = p.numIntervals();
  std::vector<double> objective(static_cast<std::size_t>(ni), 0.0);
  parallelFor(ni, o.threads, [&](int i) {
    using TM = TaylorModel<N, M>;
    std::array<VectorX<TM>, 4> in;
    taylorInputs<N, M>(p, spline, duration, i, intervalTime(p, i, duration), &in);
    Expressions<TM> ex;
    computeExpressions(p, in[0], in[1], in[2], in[3], threadWorkspace<TM>(p.model()), &ex);
    auto& enc = ev->enclosures[static_cast<std::size_t>(i)];
    enc.resize(ex.rows.size());
    for (std::size_t r = 0; r < ex.rows.size(); ++r) enc[r] = bernsteinBound(ex.rows[r], o.bernstein_depth);
    double obj = 0.0;
    for (const auto& e : ex.objective) {
      // The polynomial part only (the documented objective, the same in every remainder mode).
      const TM sq = square(e);
      obj += integral(TM(sq.coefficients(), Interval(0.0), sq.domain())).mid();
    }
    objective[static_cast<std::size_t>(i)] = obj;
  });
  for (double v : objective) ev->objective += v * p.spec().objective.weight;
}

void gridMethod(const Problem& p, const Eigen::VectorXd& x, const EvaluateOptions& o, Evaluation* ev) {
  const BSpline spline = p.spline(x);
  const double duration = p.duration(x);
  const int m = std::max(2, o.grid_points);
  const int nr = static_cast<int>(p.rows().size());
  std::vector<std::vector<double>> values(static_cast<std::size_t>(m));
  std::vector<double> obj(static_cast<std::size_t>(m), 0.0);
  parallelFor(m, o.threads, [&](int k) {
    const double t = duration * k / (m - 1);
    VectorX<double> q, v, a, jerk;
    jointState(p, spline, duration, t, &q, &v, &a, &jerk);
    Expressions<double> ex;
    computeExpressions(p, q, v, a, jerk, threadWorkspace<double>(p.model()), &ex);
    values[static_cast<std::size_t>(k)] = ex.rows;
    for (double e : ex.objective) obj[static_cast<std::size_t>(k)] += e * e;
  });
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<std::pair<double, double>>> hull(
      static_cast<std::size_t>(p.numIntervals()), std::vector<std::pair<double, double>>(static_cast<std::size_t>(nr), {inf, -inf}));
  for (int k = 0; k < m; ++k) {
    const double u = static_cast<double>(k) / (m - 1);
    int i = 0;
    while (i + 1 < p.numIntervals() && p.intervalParameter(i).second <= u && u < 1.0) ++i;
    while (i + 1 < p.numIntervals() && p.intervalParameter(i).second < u) ++i;
    for (int r = 0; r < nr; ++r) {
      auto& h = hull[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)];
      const double val = values[static_cast<std::size_t>(k)][static_cast<std::size_t>(r)];
      h.first = std::min(h.first, val);
      h.second = std::max(h.second, val);
    }
  }
  for (int i = 0; i < p.numIntervals(); ++i) {
    auto& enc = ev->enclosures[static_cast<std::size_t>(i)];
    enc.resize(static_cast<std::size_t>(nr));
    for (int r = 0; r < nr; ++r) {
      const auto& h = hull[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)];
      enc[static_cast<std::size_t>(r)] = h.first <= h.second ? Interval(h.first, h.second) : Interval::whole();
    }
  }
  // Trapezoid rule for the objective (the grid method's own approximation).
  for (int k = 0; k < m; ++k) {
    const double w = (k == 0 || k == m - 1) ? 0.5 : 1.0;
    ev->objective += w * obj[static_cast<std::size_t>(k)] * duration / (m - 1) * p.spec().objective.weight;
  }
}

void intervalMethod(const Problem& p, const Eigen::VectorXd& x, const EvaluateOptions& o, Evaluation* ev) {
  const BSpline spline = p.spline(x);
  const double duration = p.duration(x);
  const int ni = p.numIntervals();
  const int boxes = 1 << std::max(0, o.interval_depth);
  parallelFor(ni, o.threads, [&](int i) {
    const Interval time = intervalTime(p, i, duration);
    auto& enc = ev->enclosures[static_cast<std::size_t>(i)];
    for (int b = 0; b < boxes; ++b) {
      const double ta = b == 0 ? time.lower() : time.lower() + (time.upper() - time.lower()) * b / boxes;
      const double tb = b == boxes - 1 ? time.upper() : time.lower() + (time.upper() - time.lower()) * (b + 1) / boxes;
      // Inputs: rigorous enclosures of q, q', q'', q''' over the box (Bernstein bounds of the
      // exact span polynomials); the dynamics then runs in plain Interval arithmetic.
      std::array<VectorX<TaylorModel<5>>, 4> tin;
      taylorInputs<5, RemainderMode::rigorous>(p, spline, duration, i, Interval(ta, tb), &tin);
      std::array<VectorX<Interval>, 4> in;
      for (int d = 0; d <= 3; ++d) {
        in[d].resize(p.numJoints());
        for (int j = 0; j < p.numJoints(); ++j) in[d][j] = bernsteinBound(tin[d][j]);
      }
      Expressions<Interval> ex;
      computeExpressions(p, in[0], in[1], in[2], in[3], threadWorkspace<Interval>(p.model()), &ex);
      if (b == 0) {
        enc = ex.rows;
      } else {
        for (std::size_t r = 0; r < ex.rows.size(); ++r) enc[r] = hull(enc[r], ex.rows[r]);
      }
    }
  });
}

}  // namespace

Evaluation evaluate(const Problem& problem, const Eigen::VectorXd& x, const EvaluateOptions& o) {
  Evaluation ev;
  ev.enclosures.resize(static_cast<std::size_t>(problem.numIntervals()));
  const auto start = std::chrono::steady_clock::now();
  switch (o.method) {
    case EvaluationMethod::taylor:
      if (o.order == 5) {
        if (o.remainder == Remainder::none) taylorMethod<5, RemainderMode::none>(problem, x, o, &ev);
        else taylorMethod<5, RemainderMode::rigorous>(problem, x, o, &ev);
      } else if (o.order == 10) {
        if (o.remainder == Remainder::none) taylorMethod<10, RemainderMode::none>(problem, x, o, &ev);
        else taylorMethod<10, RemainderMode::rigorous>(problem, x, o, &ev);
      } else {
        throw std::invalid_argument("evaluate: order must be 5 or 10, got " + std::to_string(o.order));
      }
      break;
    case EvaluationMethod::grid: gridMethod(problem, x, o, &ev); break;
    case EvaluationMethod::interval: intervalMethod(problem, x, o, &ev); break;
  }
  ev.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& rows = problem.rows();
  ev.worst_margin.assign(rows.size(), std::numeric_limits<double>::infinity());
  for (const auto& enc : ev.enclosures) {
    for (std::size_t r = 0; r < rows.size() && r < enc.size(); ++r) {
      if (o.method == EvaluationMethod::grid && enc[r] == Interval::whole()) continue;  // no sample here
      const double m = std::min(rows[r].hi - enc[r].upper(), enc[r].lower() - rows[r].lo);
      ev.worst_margin[r] = std::min(ev.worst_margin[r], m);
    }
  }
  // Instant rows in double.
  const BSpline spline = problem.spline(x);
  const double duration = problem.duration(x);
  Data<double> data(problem.model());
  for (const auto& ir : problem.instantRows()) {
    const double t = ir.at * duration;
    const Eigen::VectorXd q = spline.evaluateAtTime(t, duration, 0), v = spline.evaluateAtTime(t, duration, 1);
    forwardKinematics(problem.model(), data, q, v);
    const double e = ir.type == InstantType::position
                         ? framePlacement(problem.model(), data, ir.frame).translation[ir.component]
                         : frameVelocity(problem.model(), data, ir.frame).linear[ir.component];
    ev.instant_values.push_back(e);
    ev.instant_margin.push_back(ir.tolerance - std::fabs(e - ir.target));
  }
  return ev;
}

namespace {
template <int N>
std::vector<std::vector<Interval>> remaindersOrder(const Problem& p, const Eigen::VectorXd& x, int threads) {
  const BSpline spline = p.spline(x);
  const double duration = p.duration(x);
  std::vector<std::vector<Interval>> out(static_cast<std::size_t>(p.numIntervals()));
  parallelFor(p.numIntervals(), threads, [&](int i) {
    using TM = TaylorModel<N, RemainderMode::rigorous>;
    std::array<VectorX<TM>, 4> in;
    taylorInputs<N, RemainderMode::rigorous>(p, spline, duration, i, intervalTime(p, i, duration), &in);
    Expressions<TM> ex;
    computeExpressions(p, in[0], in[1], in[2], in[3], threadWorkspace<TM>(p.model()), &ex);
    auto& r = out[static_cast<std::size_t>(i)];
    for (const auto& e : ex.rows) {
      const auto bc = bernsteinCoefficients(e);
      r.push_back(e.remainder() + Interval(-bc.error, bc.error));
    }
  });
  return out;
}
}  // namespace

std::vector<std::vector<Interval>> rowRemainders(const Problem& problem, const Eigen::VectorXd& x,
                                                 int order, int threads) {
  if (order == 5) return remaindersOrder<5>(problem, x, threads);
  return remaindersOrder<10>(problem, x, threads);
}

namespace {
template <int N, RemainderMode M>
std::vector<RowModel> rowModelsOf(const Problem& p, const Eigen::VectorXd& x, int row, int samples) {
  const BSpline spline = p.spline(x);
  const double duration = p.duration(x);
  std::vector<RowModel> out;
  Workspace<double> ws(p.model());
  for (int i = 0; i < p.numIntervals(); ++i) {
    using TM = TaylorModel<N, M>;
    const Interval time = intervalTime(p, i, duration);
    std::array<VectorX<TM>, 4> in;
    taylorInputs<N, M>(p, spline, duration, i, time, &in);
    Expressions<TM> ex;
    computeExpressions(p, in[0], in[1], in[2], in[3], threadWorkspace<TM>(p.model()), &ex);
    const TM& e = ex.rows[static_cast<std::size_t>(row)];
    RowModel m;
    m.t0 = time.lower();
    m.t1 = time.upper();
    m.center = e.domain().center();
    m.half_width = e.domain().halfWidth();
    m.coefficients.assign(e.coefficients().begin(), e.coefficients().end());
    m.remainder = e.remainder();
    m.enclosure = bernsteinBound(e, 0);
    m.sampled_min = std::numeric_limits<double>::infinity();
    m.sampled_max = -m.sampled_min;
    for (int k = 0; k <= samples; ++k) {
      const double t = m.t0 + (m.t1 - m.t0) * k / samples;
      VectorX<double> q, v, a, jerk;
      jointState(p, spline, duration, t, &q, &v, &a, &jerk);
      Expressions<double> d;
      computeExpressions(p, q, v, a, jerk, ws, &d);
      m.sampled_min = std::min(m.sampled_min, d.rows[static_cast<std::size_t>(row)]);
      m.sampled_max = std::max(m.sampled_max, d.rows[static_cast<std::size_t>(row)]);
    }
    out.push_back(m);
  }
  return out;
}
}  // namespace

std::vector<RowModel> rowModels(const Problem& problem, const Eigen::VectorXd& x, int row, int order,
                                Remainder remainder, int samples_per_interval) {
  if (row < 0 || row >= static_cast<int>(problem.rows().size())) {
    throw std::invalid_argument("rowModels: row " + std::to_string(row) + " out of range");
  }
  const bool none = remainder == Remainder::none;
  if (order == 5) {
    return none ? rowModelsOf<5, RemainderMode::none>(problem, x, row, samples_per_interval)
                : rowModelsOf<5, RemainderMode::rigorous>(problem, x, row, samples_per_interval);
  }
  return none ? rowModelsOf<10, RemainderMode::none>(problem, x, row, samples_per_interval)
              : rowModelsOf<10, RemainderMode::rigorous>(problem, x, row, samples_per_interval);
}

double objectiveValue(const Problem& problem, const Eigen::VectorXd& x, int order) {
  EvaluateOptions o;
  o.order = order;
  o.remainder = Remainder::none;
  o.threads = 1;
  return evaluate(problem, x, o).objective;
}

}  // namespace sipline::sip
