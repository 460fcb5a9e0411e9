// Rigorous certification of a solution (see certify.hpp).
#include "sipline/sip/certify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sipline/bspline.hpp"
#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/expressions.hpp"

namespace sipline::sip {

const char* toString(Status s) {
  switch (s) {
    case Status::proven: return "proven";
    case Status::violated: return "violated";
    default: return "undecided";
  }
}

namespace {

struct BoxResult {
  Interval enclosure;
  double margin;
  Status status;
  double witness_time = 0.0, witness_value = 0.0;
  int depth = 0;
};

template <int N>
class IntervalCertifier {
 public:
  using TM = TaylorModel<N, RemainderMode::rigorous>;
  IntervalCertifier(const Problem& p, const BSpline& spline, double duration, int interval, int max_depth)
      : p_(p), spline_(spline), duration_(duration), interval_(interval), max_depth_(max_depth) {}

  // Certifies `rows` on the time box [ta, tb]; fills results[row].
  void run(double ta, double tb, const std::vector<int>& rows, int depth, std::vector<BoxResult>* results) {
    const SpanBasis<N, RemainderMode::rigorous> basis(spline_, p_.intervalSpan(interval_), duration_, Interval(ta, tb));
    const int n = p_.numJoints();
    std::array<VectorX<TM>, 4> in;
    for (int d = 0; d <= 3; ++d) {
      in[d].resize(n);
      for (int j = 0; j < n; ++j) in[d][j] = basis.combine(d, spline_.controlPoints(), j);
    }
    Expressions<TM> ex;
    computeExpressions(p_, in[0], in[1], in[2], in[3], threadWorkspace<TM>(p_.model()), &ex);
    std::vector<int> pending;
    for (int r : rows) {
      const Row& row = p_.rows()[static_cast<std::size_t>(r)];
      const Interval b = bernsteinBound(ex.rows[static_cast<std::size_t>(r)], 2);
      const double margin = std::min(row.hi - b.upper(), b.lower() - row.lo);
      BoxResult& res = (*results)[static_cast<std::size_t>(r)];
      res.enclosure = res.depth < 0 ? b : hull(res.enclosure, b);
      if (res.depth < 0) res.depth = 0;
      res.depth = std::max(res.depth, depth);
      if (b.lower() >= row.lo && b.upper() <= row.hi) {
        res.margin = std::min(res.margin, margin);
        continue;
      }
      // A sample outside the bounds is a proof of violation.
      bool violated = false;
      for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const double t = ta + f * (tb - ta);
        const double v = sample(t, r);
        if (v < row.lo || v > row.hi) {
          res.status = Status::violated;
          res.witness_time = t;
          res.witness_value = v;
          res.margin = std::min(res.margin, std::min(row.hi - v, v - row.lo));
          violated = true;
          break;
        }
      }
      if (!violated) pending.push_back(r);
    }
    if (pending.empty()) return;
    if (depth >= max_depth_) {
      for (int r : pending) {
        BoxResult& res = (*results)[static_cast<std::size_t>(r)];
        if (res.status != Status::violated) res.status = Status::undecided;
        const Row& row = p_.rows()[static_cast<std::size_t>(r)];
        const Interval b = bernsteinBound(ex.rows[static_cast<std::size_t>(r)], 2);
        res.margin = std::min(res.margin, std::min(row.hi - b.upper(), b.lower() - row.lo));
      }
      return;
    }
    const double tm = 0.5 * (ta + tb);
    run(ta, tm, pending, depth + 1, results);
    run(tm, tb, pending, depth + 1, results);
  }

 private:
  double sample(double t, int r) {
    if (cached_t_ != t) {
      VectorX<double> q, v, a, jerk;
      jointState(p_, spline_, duration_, t, &q, &v, &a, &jerk);
      computeExpressions(p_, q, v, a, jerk, threadWorkspace<double>(p_.model()), &cached_);
      cached_t_ = t;
    }
    return cached_.rows[static_cast<std::size_t>(r)];
  }

  const Problem& p_;
  const BSpline& spline_;
  double duration_;
  int interval_, max_depth_;
  double cached_t_ = std::numeric_limits<double>::quiet_NaN();
  Expressions<double> cached_;
};

template <int N>
void certifyRows(const Problem& p, const Eigen::VectorXd& x, const CertificationSpec& spec, int threads,
                 Certificate* cert) {
  const BSpline spline = p.spline(x);
  const double duration = p.duration(x);
  const int ni = p.numIntervals(), nr = static_cast<int>(p.rows().size());
  std::vector<std::vector<BoxResult>> results(static_cast<std::size_t>(ni));
  parallelFor(ni, threads, [&](int i) {
    auto& res = results[static_cast<std::size_t>(i)];
    res.assign(static_cast<std::size_t>(nr), BoxResult{Interval(0.0), std::numeric_limits<double>::infinity(), Status::proven, 0, 0, -1});
    std::vector<int> rows(static_cast<std::size_t>(nr));
    for (int r = 0; r < nr; ++r) rows[static_cast<std::size_t>(r)] = r;
    const auto [ua, ub] = p.intervalParameter(i);
    IntervalCertifier<N> c(p, spline, duration, i, spec.max_depth);
    c.run(ua * duration, ub * duration, rows, 0, &res);
  });
  for (int i = 0; i < ni; ++i) {
    const auto [ua, ub] = p.intervalParameter(i);
    for (int r = 0; r < nr; ++r) {
      const Row& row = p.rows()[static_cast<std::size_t>(r)];
      const BoxResult& b = results[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)];
      CertificateEntry e;
      e.constraint = row.name;
      e.kind = toString(row.type);
      e.interval = i;
      e.t0 = ua * duration;
      e.t1 = ub * duration;
      e.enclosure = b.enclosure;
      e.lo = row.lo;
      e.hi = row.hi;
      e.margin = b.margin;
      e.status = b.status;
      e.witness_time = b.witness_time;
      e.witness_value = b.witness_value;
      e.depth = std::max(0, b.depth);
      cert->entries.push_back(e);
    }
  }
}

void certifyLimits(const Problem& p, const Eigen::VectorXd& x, Certificate* cert) {
  const Eigen::MatrixXd cp = p.controlPoints(x);
  const double duration = p.duration(x);
  const int n = p.numJoints(), m = p.numControlPoints(), k = p.order();
  const auto& model = p.model();
  const Eigen::VectorXd lo = model.lowerPositionLimits(), hi = model.upperPositionLimits();
  const auto add = [&](const std::string& name, const std::string& kind, const Interval& enc, double l, double h) {
    CertificateEntry e;
    e.constraint = name;
    e.kind = kind;
    e.enclosure = enc;
    e.lo = l;
    e.hi = h;
    e.t0 = 0.0;
    e.t1 = duration;
    e.margin = std::min(h - enc.upper(), enc.lower() - l);
    // Control points outside the limits do not prove the trajectory leaves them (the convex
    // hull is sufficient, not necessary): such a limit is undecided, not violated.
    e.status = (enc.lower() >= l && enc.upper() <= h) ? Status::proven : Status::undecided;
    cert->entries.push_back(e);
  };
  // The duration within its bounds (exact comparison).
  add("duration", "duration", Interval(duration), p.spec().duration.min, p.spec().duration.max);
  if (cert->entries.back().status != Status::proven) cert->entries.back().status = Status::violated;
  if (p.spec().constraints.joint_limits.position) {
    for (int j = 0; j < n; ++j) {
      const Interval enc(cp.row(j).minCoeff(), cp.row(j).maxCoeff());
      add("position[" + model.joints()[static_cast<std::size_t>(j)].name + "]", "position_limit", enc, lo[j], hi[j]);
    }
  }
  const Eigen::VectorXd& u = p.knots();
  const Interval t(duration);
  const auto coef = [&](int i, int kk, int off) {  // (kk) / (u_{i+K} - u_{i+off}), enclosed
    return Interval(static_cast<double>(kk)) / (Interval(u[i + k]) - Interval(u[i + off]));
  };
  const Eigen::VectorXd& vmax = p.velocityLimits();
  const Eigen::VectorXd& amax = p.accelerationLimits();
  for (int j = 0; j < n; ++j) {
    std::vector<Interval> q1;
    for (int i = 0; i + 1 < m; ++i) {
      const double gap = u[i + k] - u[i + 1];
      q1.push_back(gap > 0.0 ? coef(i, k - 1, 1) * (Interval(cp(j, i + 1)) - Interval(cp(j, i))) / t : Interval(0.0));
    }
    const std::string name = model.joints()[static_cast<std::size_t>(j)].name;
    if (std::isfinite(vmax[j])) {
      Interval enc = q1.front();
      for (const auto& v : q1) enc = hull(enc, v);
      add("velocity[" + name + "]", "velocity_limit", enc, -vmax[j], vmax[j]);
    }
    if (std::isfinite(amax[j]) && k >= 3) {
      std::optional<Interval> enc;
      for (int i = 0; i + 2 < m; ++i) {
        const double gap = u[i + k] - u[i + 2];
        if (!(gap > 0.0)) continue;
        const Interval a = coef(i, k - 2, 2) * (q1[static_cast<std::size_t>(i + 1)] - q1[static_cast<std::size_t>(i)]) / t;
        enc = enc ? hull(*enc, a) : a;
      }
      if (enc) add("acceleration[" + name + "]", "acceleration_limit", *enc, -amax[j], amax[j]);
    }
  }
  // Instants: interval arithmetic on the exact spline values at t = alpha T.
  for (const auto& ir : p.instantRows()) {
    const BSpline spline = p.spline(x);
    const double tt = ir.at * duration;
    // q, q' at the instant as rigorous enclosures: evaluate the span Taylor models at tt.
    int span = 0;
    for (int s = 0; s < spline.numSpans(); ++s) {
      const auto [a, b] = spline.spanTimeInterval(s, duration);
      if (tt >= a && tt <= b) {
        span = s;
        break;
      }
    }
    const SpanBasis<5, RemainderMode::rigorous> basis(spline, span, duration);
    VectorX<Interval> q(n), v(n);
    for (int j = 0; j < n; ++j) {
      q[j] = basis.combine(0, spline.controlPoints(), j).evaluate(tt);
      v[j] = basis.combine(1, spline.controlPoints(), j).evaluate(tt);
    }
    Data<Interval> data(model);
    forwardKinematics(model, data, q, v);
    const Interval e = ir.type == InstantType::position ? framePlacement(model, data, ir.frame).translation[ir.component]
                                                        : frameVelocity(model, data, ir.frame).linear[ir.component];
    CertificateEntry c;
    c.constraint = ir.name;
    c.kind = ir.type == InstantType::position ? "instant_position" : "instant_velocity";
    c.enclosure = e;
    c.lo = ir.target - ir.tolerance;
    c.hi = ir.target + ir.tolerance;
    c.t0 = c.t1 = tt;
    c.margin = std::min(c.hi - e.upper(), e.lower() - c.lo);
    c.status = (e.lower() >= c.lo && e.upper() <= c.hi) ? Status::proven : Status::violated;
    if (c.status == Status::violated && e.lower() < c.hi && e.upper() > c.lo) c.status = Status::undecided;
    cert->entries.push_back(c);
  }
}

}  // namespace

Certificate certify(const Problem& problem, const Eigen::VectorXd& x, const CertificationSpec& spec, int threads) {
  const auto start = std::chrono::steady_clock::now();
  Certificate cert;
  cert.order = spec.order;
  cert.max_depth = spec.max_depth;
  if (spec.order == 5) {
    certifyRows<5>(problem, x, spec, threads, &cert);
  } else {
    certifyRows<10>(problem, x, spec, threads, &cert);
  }
  certifyLimits(problem, x, &cert);
  for (const auto& e : cert.entries) {
    switch (e.status) {
      case Status::proven: ++cert.proven; break;
      case Status::violated: ++cert.violated; break;
      case Status::undecided: ++cert.undecided; break;
    }
  }
  cert.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return cert;
}

}  // namespace sipline::sip
