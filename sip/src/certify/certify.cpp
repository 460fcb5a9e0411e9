// Rigorous certification of a solution (see certify.hpp).
#include "sipline/sip/certify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "certify/certify_interval.hpp"
#include "sipline/bspline.hpp"
#include "taylor_dispatch.hpp"
#include "util/parallel.hpp"

namespace sipline::sip {

using detail::BoxResult;

const char* toString(Status s) {
  switch (s) {
    case Status::proven: return "proven";
    case Status::violated: return "violated";
    default: return "undecided";
  }
}

namespace {

void certifyRows(const Problem& p, const Eigen::VectorXd& x, const CertifyOptions& options,
                 Certificate* cert) {
  const BSpline spline = p.spline(x);
  const double duration = p.duration(x);
  const int ni = p.numIntervals(), nr = static_cast<int>(p.rows().size());
  std::vector<std::vector<BoxResult>> results(static_cast<std::size_t>(ni));
  detail::withTaylorOrder(options.taylor_order, [&]<int N>() {
    detail::parallelFor(ni, options.threads, [&](int i) {
      auto& res = results[static_cast<std::size_t>(i)];
      res.assign(static_cast<std::size_t>(nr),
                 BoxResult{Interval(0.0), std::numeric_limits<double>::infinity(), Status::proven,
                           0, 0, -1});
      detail::certifyInterval<N>(p, spline, duration, i, options.max_depth, &res);
    });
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
  const int n = p.numJoints(), m = p.numControlPoints(), k = p.splineOrder();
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
  add("duration", "duration", Interval(duration), p.minDuration(), p.maxDuration());
  if (cert->entries.back().status != Status::proven) cert->entries.back().status = Status::violated;
  if (p.positionLimited()) {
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

Certificate certify(const Problem& problem, const Eigen::VectorXd& x, const CertifyOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  Certificate cert;
  cert.taylor_order = checkTaylorOrder(options.taylor_order, "certify: Taylor order");
  cert.max_depth = checkRange(options.max_depth, ranges::kCertifyDepth, "certify: max_depth");
  certifyRows(problem, x, options, &cert);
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
