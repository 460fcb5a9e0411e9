// The three evaluation methods (see evaluate.hpp). The Taylor-model work per interval is in
// taylor_kernels.hxx (instantiated per built order); this file dispatches to it and holds the
// grid and interval methods.
#include "sipline/sip/evaluate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "evaluate/remainders.hpp"
#include "evaluate/taylor_kernels.hpp"
#include "rows/expressions.hpp"
#include "rows/joint_torque.hpp"
#include "rows/span_inputs.hpp"
#include "sipline/bspline.hpp"
#include "taylor_dispatch.hpp"
#include "util/number_text.hpp"
#include "util/parallel.hpp"

namespace sipline::sip {

using detail::computeExpressions;
using detail::Expressions;
using detail::threadWorkspace;

namespace {

// [interval][row]: the enclosure is the whole line because the row could not be evaluated there
// (Evaluation::notes says why), not because the grid has no sample there.
using Failed = std::vector<std::vector<char>>;

// Interval `i` could not be evaluated (the dynamics met NaN: an overflowing motion): its rows'
// enclosures are the whole line, with a note naming the interval.
void intervalFailed(const Problem& p, int i, double duration, const std::exception& error,
                    std::vector<Interval>* enc, std::vector<char>* failed, std::string* note) {
  const auto [ua, ub] = p.intervalParameter(i);
  enc->assign(p.rows().size(), Interval::whole());
  failed->assign(p.rows().size(), 1);
  *note = "interval " + std::to_string(i) + " [" + detail::numberText(ua * duration) + ", " +
          detail::numberText(ub * duration) + "] s: cannot evaluate (" + error.what() +
          "): its rows are unbounded there";
}

void taylorMethod(const Problem& p, const Eigen::VectorXd& x, const EvaluateOptions& o,
                  Evaluation* ev, Failed* failed) {
  const BSpline spline = p.spline(x);
  const auto contact_spline = detail::contactSplineOf(p, x);
  const double duration = p.duration(x);
  const int ni = p.numIntervals();
  std::vector<double> objective(static_cast<std::size_t>(ni), 0.0);
  std::vector<std::string> notes(static_cast<std::size_t>(ni));
  detail::withTaylorModel(o.taylor_order, o.remainder, [&]<int N, RemainderMode M>() {
    detail::parallelFor(ni, o.threads, [&](int i) {
      const auto k = static_cast<std::size_t>(i);
      try {
        detail::taylorIntervalRows<N, M>(p, spline, detail::get(contact_spline), duration, i,
                                         o.bernstein_depth, &ev->enclosures[k], &objective[k]);
      } catch (const std::domain_error& error) {
        intervalFailed(p, i, duration, error, &ev->enclosures[k], &(*failed)[k], &notes[k]);
        objective[k] = std::numeric_limits<double>::quiet_NaN();
      }
    });
  });
  for (double v : objective) ev->objective += v * p.objective().weight;
  for (auto& n : notes) {
    if (!n.empty()) ev->notes.push_back(std::move(n));
  }
}

void gridMethod(const Problem& p, const Eigen::VectorXd& x, const EvaluateOptions& o,
                Evaluation* ev, Failed* failed) {
  const BSpline spline = p.spline(x);
  const auto contact_spline = detail::contactSplineOf(p, x);
  const double duration = p.duration(x);
  const int m = std::max(2, o.grid_points);
  const int nr = static_cast<int>(p.rows().size());
  std::vector<std::vector<double>> values(static_cast<std::size_t>(m));
  std::vector<double> obj(static_cast<std::size_t>(m), 0.0);
  detail::parallelFor(m, o.threads, [&](int k) {
    const double t = duration * k / (m - 1);
    const auto in = detail::jointStateAt(spline, duration, t);
    Expressions<double> ex;
    computeExpressions(p, in[0], in[1], in[2], in[3],
                       detail::contactStateAt(p, detail::get(contact_spline), duration, t, -1),
                       threadWorkspace<double>(p.model()), &ex);
    values[static_cast<std::size_t>(k)] = ex.rows;
    for (double e : ex.objective) obj[static_cast<std::size_t>(k)] += e * e;
  });
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<std::pair<double, double>>> hull(
      static_cast<std::size_t>(p.numIntervals()),
      std::vector<std::pair<double, double>>(static_cast<std::size_t>(nr), {inf, -inf}));
  for (int k = 0; k < m; ++k) {
    const double u = static_cast<double>(k) / (m - 1);
    int i = 0;
    while (i + 1 < p.numIntervals() && p.intervalParameter(i).second <= u && u < 1.0) ++i;
    while (i + 1 < p.numIntervals() && p.intervalParameter(i).second < u) ++i;
    for (int r = 0; r < nr; ++r) {
      if (!p.rowActiveAt(r, u) || !p.rowActive(r, i)) continue;
      auto& h = hull[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)];
      const double val = values[static_cast<std::size_t>(k)][static_cast<std::size_t>(r)];
      if (!std::isfinite(val)) {  // an overflowing motion: no bound from this interval's samples
        char& f = (*failed)[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)];
        if (f == 0) {
          ev->notes.push_back("row " + p.rows()[static_cast<std::size_t>(r)].name + ": " +
                              detail::numberText(val) +
                              " at t = " + detail::numberText(u * duration) + " s (interval " +
                              std::to_string(i) + "): unbounded on that interval");
        }
        f = 1;
        continue;
      }
      h.first = std::min(h.first, val);
      h.second = std::max(h.second, val);
    }
  }
  for (int i = 0; i < p.numIntervals(); ++i) {
    auto& enc = ev->enclosures[static_cast<std::size_t>(i)];
    enc.resize(static_cast<std::size_t>(nr));
    for (int r = 0; r < nr; ++r) {
      const auto& h = hull[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)];
      const bool bad = (*failed)[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)] != 0;
      enc[static_cast<std::size_t>(r)] =
          h.first <= h.second && !bad ? Interval(h.first, h.second) : Interval::whole();
    }
  }
  // Trapezoid rule for the objective (the grid method's own approximation).
  for (int k = 0; k < m; ++k) {
    const double w = (k == 0 || k == m - 1) ? 0.5 : 1.0;
    ev->objective +=
        w * obj[static_cast<std::size_t>(k)] * duration / (m - 1) * p.objective().weight;
  }
}

// The interval method on interval `i`: the hull over its `boxes` time boxes of each row.
void intervalBoxes(const Problem& p, const BSpline& spline, const BSpline* contact_spline,
                   double duration, int boxes, int i, std::vector<Interval>* out) {
  const Interval time = detail::intervalTime(p, i, duration);
  auto& enc = *out;
  for (int b = 0; b < boxes; ++b) {
    const double w = time.upper() - time.lower();
    const double ta = b == 0 ? time.lower() : time.lower() + w * b / boxes;
    const double tb = b == boxes - 1 ? time.upper() : time.lower() + w * (b + 1) / boxes;
    // Inputs: rigorous enclosures of q, q', q'', q''' over the box (Bernstein bounds of the
    // exact span polynomials); the dynamics then runs in plain Interval arithmetic.
    const auto tin =
        detail::spanInputs<5, RemainderMode::rigorous>(p, spline, duration, i, Interval(ta, tb));
    detail::JointInputs<Interval> in;
    for (int d = 0; d <= 3; ++d) {
      in[d].resize(p.numJoints());
      for (int j = 0; j < p.numJoints(); ++j) in[d][j] = bernsteinBound(tin[d][j]);
    }
    const auto tcin = detail::spanContactInputs<5, RemainderMode::rigorous>(
        p, contact_spline, duration, i, Interval(ta, tb));
    detail::ContactInputs<Interval> cin;
    cin.active = tcin.active;
    cin.value.resize(tcin.value.size());
    cin.rate.resize(tcin.rate.size());
    for (const ExtraContact& c : p.contacts()) {
      if (!c.activeOn(i)) continue;
      for (int r = c.row; r <= c.lastRow(); ++r) {
        cin.value[r] = bernsteinBound(tcin.value[r]);
        cin.rate[r] = bernsteinBound(tcin.rate[r]);
      }
    }
    Expressions<Interval> ex;
    computeExpressions(p, in[0], in[1], in[2], in[3], cin, threadWorkspace<Interval>(p.model()),
                       &ex);
    for (std::size_t r = 0; r < ex.rows.size(); ++r) {
      if (!p.rowActive(static_cast<int>(r), i)) ex.rows[r] = Interval::whole();
    }
    if (b == 0) {
      enc = ex.rows;
    } else {
      for (std::size_t r = 0; r < ex.rows.size(); ++r) enc[r] = hull(enc[r], ex.rows[r]);
    }
  }
}

void intervalMethod(const Problem& p, const Eigen::VectorXd& x, const EvaluateOptions& o,
                    Evaluation* ev, Failed* failed) {
  const BSpline spline = p.spline(x);
  const auto contact_spline = detail::contactSplineOf(p, x);
  const double duration = p.duration(x);
  const int ni = p.numIntervals();
  const int boxes = 1 << std::max(0, o.interval_depth);
  std::vector<std::string> notes(static_cast<std::size_t>(ni));
  detail::parallelFor(ni, o.threads, [&](int i) {
    try {
      intervalBoxes(p, spline, detail::get(contact_spline), duration, boxes, i,
                    &ev->enclosures[static_cast<std::size_t>(i)]);
    } catch (const std::domain_error& error) {
      const auto k = static_cast<std::size_t>(i);
      intervalFailed(p, i, duration, error, &ev->enclosures[k], &(*failed)[k], &notes[k]);
    }
  });
  for (auto& n : notes) {
    if (!n.empty()) ev->notes.push_back(std::move(n));
  }
}

void instantRows(const Problem& problem, const Eigen::VectorXd& x, Evaluation* ev) {
  const BSpline spline = problem.spline(x);
  const double duration = problem.duration(x);
  Data<double> data(problem.model());
  for (const auto& ir : problem.instantRows()) {
    const double t = ir.at * duration;
    const Eigen::VectorXd q = spline.evaluateAtTime(t, duration, 0);
    const Eigen::VectorXd v = spline.evaluateAtTime(t, duration, 1);
    forwardKinematics(problem.model(), data, q, v);
    const double e = ir.type == InstantType::position
                         ? framePlacement(problem.model(), data, ir.frame).translation[ir.component]
                         : frameVelocity(problem.model(), data, ir.frame).linear[ir.component];
    ev->instant_values.push_back(e);
    ev->instant_margin.push_back(ir.tolerance - std::fabs(e - ir.target));
  }
}

}  // namespace

Evaluation evaluate(const Problem& problem, const Eigen::VectorXd& x, const EvaluateOptions& o) {
  if (std::string error; !o.IsValid(&error)) throw std::invalid_argument(error);
  Evaluation ev;
  ev.enclosures.resize(static_cast<std::size_t>(problem.numIntervals()));
  Failed failed(static_cast<std::size_t>(problem.numIntervals()),
                std::vector<char>(problem.rows().size(), 0));
  const auto start = std::chrono::steady_clock::now();
  switch (o.method) {
    case EvaluationMethod::taylor:
      taylorMethod(problem, x, o, &ev, &failed);
      break;
    case EvaluationMethod::grid:
      gridMethod(problem, x, o, &ev, &failed);
      break;
    case EvaluationMethod::interval:
      intervalMethod(problem, x, o, &ev, &failed);
      break;
  }
  ev.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto& rows = problem.rows();
  ev.worst_margin.assign(rows.size(), std::numeric_limits<double>::infinity());
  for (int interval = 0; interval < problem.numIntervals(); ++interval) {
    const auto& enc = ev.enclosures[static_cast<std::size_t>(interval)];
    for (std::size_t r = 0; r < rows.size() && r < enc.size(); ++r) {
      if (!problem.rowActive(static_cast<int>(r), interval)) continue;  // outside its phase
      const bool unsampled = o.method == EvaluationMethod::grid && enc[r] == Interval::whole() &&
                             failed[static_cast<std::size_t>(interval)][r] == 0;
      if (unsampled) continue;
      const double m = std::min(rows[r].hi - enc[r].upper(), enc[r].lower() - rows[r].lo);
      ev.worst_margin[r] = std::min(ev.worst_margin[r], m);
    }
  }
  instantRows(problem, x, &ev);
  return ev;
}

namespace detail {

std::vector<std::vector<Interval>> rowRemainders(const Problem& problem, const Eigen::VectorXd& x,
                                                 int taylor_order, int threads) {
  const BSpline spline = problem.spline(x);
  const auto contact_spline = contactSplineOf(problem, x);
  const double duration = problem.duration(x);
  std::vector<std::vector<Interval>> out(static_cast<std::size_t>(problem.numIntervals()));
  withTaylorOrder(taylor_order, [&]<int N>() {
    parallelFor(problem.numIntervals(), threads, [&](int i) {
      auto& r = out[static_cast<std::size_t>(i)];
      try {
        rigorousRowRemainders<N>(problem, spline, get(contact_spline), duration, i, &r);
      } catch (const std::domain_error&) {
        // The motion overflows there (inf - inf in the rigorous models): no remainder to
        // tighten by on this interval. The optimiser's rows meet the NaN themselves; the
        // certificate leaves such rows undecided.
        r.assign(problem.rows().size(), Interval(0.0));
      }
    });
  });
  return out;
}

}  // namespace detail

std::vector<RowModel> rowModels(const Problem& problem, const Eigen::VectorXd& x, int row,
                                int taylor_order, RemainderMode remainder,
                                int samples_per_interval) {
  if (row < 0 || row >= static_cast<int>(problem.rows().size())) {
    throw std::invalid_argument("rowModels: row " + std::to_string(row) + " out of range [0, " +
                                std::to_string(problem.rows().size()) + ")");
  }
  const BSpline spline = problem.spline(x);
  const auto contact_spline = detail::contactSplineOf(problem, x);
  const double duration = problem.duration(x);
  std::vector<RowModel> out;
  detail::withTaylorModel(taylor_order, remainder, [&]<int N, RemainderMode M>() {
    for (int i = 0; i < problem.numIntervals(); ++i) {
      try {
        out.push_back(detail::taylorRowModel<N, M>(problem, spline, detail::get(contact_spline),
                                                   duration, i, row, samples_per_interval));
      } catch (const std::domain_error& error) {  // the dynamics met NaN: an overflowing motion
        const auto [ua, ub] = problem.intervalParameter(i);
        throw std::invalid_argument(
            "row " + problem.rows()[static_cast<std::size_t>(row)].name + ", interval " +
            std::to_string(i) + " [" + detail::numberText(ua * duration) + ", " +
            detail::numberText(ub * duration) + "] s: cannot evaluate its Taylor model (" +
            error.what() + "): the motion overflows there");
      }
    }
  });
  return out;
}

FigureModels figureModels(const Problem& problem, const Eigen::VectorXd& x,
                          const std::string& row_name) {
  const auto& rows = problem.rows();
  FigureModels f;
  if (!row_name.empty()) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (rows[r].name == row_name) f.row = static_cast<int>(r);
    }
    if (f.row < 0) throw std::invalid_argument("--row: no constraint row named '" + row_name + "'");
  } else if (!rows.empty()) {
    EvaluateOptions o;
    o.taylor_order = builtTaylorOrders().front();
    o.remainder = RemainderMode::none;
    const Evaluation ev = evaluate(problem, x, o);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (!detail::isJointTorque(rows[r])) continue;
      const double rel = ev.worst_margin[r] * rows[r].scale;
      if (rel < best) {
        best = rel;
        f.row = static_cast<int>(r);
      }
    }
    if (f.row < 0) f.row = 0;
  }
  if (f.row < 0) return f;  // no continuous rows
  for (int order : builtTaylorOrders()) {
    for (RemainderMode mode : {RemainderMode::none, RemainderMode::rigorous}) {
      f.sets.push_back({order, mode, rowModels(problem, x, f.row, order, mode)});
    }
  }
  return f;
}

double objectiveValue(const Problem& problem, const Eigen::VectorXd& x, int taylor_order) {
  EvaluateOptions o;
  o.taylor_order = taylor_order;
  o.remainder = RemainderMode::none;
  o.threads = 1;
  try {
    return evaluate(problem, x, o).objective;
  } catch (const std::domain_error&) {  // the motion overflows (inf - inf): not evaluable
    return std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace sipline::sip
