// Definitions of certify_interval.hpp; included only by the generated per-order instantiation.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "certify/certify_interval.hpp"
#include "rows/expressions.hxx"
#include "rows/span_inputs.hpp"
#include "util/number_text.hpp"

namespace sipline::sip::detail {

template <int N>
class IntervalCertifier {
 public:
  using TM = TaylorModel<N, RemainderMode::rigorous>;
  IntervalCertifier(const Problem& p, const BSpline& spline, const BSpline* contact_spline,
                    double duration, int interval, int max_depth)
      : p_(p),
        spline_(spline),
        contact_spline_(contact_spline),
        duration_(duration),
        interval_(interval),
        max_depth_(max_depth) {}

  // Certifies `rows` on the time box [ta, tb]; fills results[row].
  void run(double ta, double tb, const std::vector<int>& rows, int depth,
           std::vector<BoxResult>* results) {
    const Interval time(ta, tb);
    const auto in = spanInputs<N, RemainderMode::rigorous>(p_, spline_, duration_, interval_, time);
    const auto cin = spanContactInputs<N, RemainderMode::rigorous>(p_, contact_spline_, duration_,
                                                                   interval_, time);
    Expressions<TM> ex;
    computeExpressions(p_, in[0], in[1], in[2], in[3], cin, threadWorkspace<TM>(p_.model()), &ex);
    std::vector<int> pending;
    for (int r : rows) {
      const Row& row = p_.rows()[static_cast<std::size_t>(r)];
      const Interval b = bernsteinBound(ex.rows[static_cast<std::size_t>(r)], 2);
      BoxResult& res = (*results)[static_cast<std::size_t>(r)];
      if (recordBound(res, b, row, depth)) continue;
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
      if (violated) continue;
      // A non-finite enclosure (NaN or an infinite end: the row's arithmetic overflows, e.g. a
      // capsule from -1e200 to 1e200) does not become finite by bisection, which would only
      // repeat it 2^max_depth times: undecided at once, with the reason.
      if (!std::isfinite(b.lower()) || !std::isfinite(b.upper())) {
        res.status = Status::undecided;
        res.note = "the enclosure is not finite ([" + numberText(b.lower()) + ", " +
                   numberText(b.upper()) + "] at depth " + std::to_string(depth) +
                   "): undecided without bisecting";
        continue;
      }
      pending.push_back(r);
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
      const auto in = jointStateAt(spline_, duration_, t);
      computeExpressions(p_, in[0], in[1], in[2], in[3],
                         contactStateAt(p_, contact_spline_, duration_, t, interval_),
                         threadWorkspace<double>(p_.model()), &cached_);
      cached_t_ = t;
    }
    return cached_.rows[static_cast<std::size_t>(r)];
  }

  const Problem& p_;
  const BSpline& spline_;
  const BSpline* contact_spline_;
  double duration_;
  int interval_, max_depth_;
  double cached_t_ = std::numeric_limits<double>::quiet_NaN();
  Expressions<double> cached_;
};

template <int N>
void certifyInterval(const Problem& p, const BSpline& spline, const BSpline* contact_spline,
                     double duration, int interval, int max_depth,
                     std::vector<BoxResult>* results) {
  const int nr = static_cast<int>(p.rows().size());
  std::vector<int> rows;
  for (int r = 0; r < nr; ++r) {
    if (p.rowActive(r, interval)) rows.push_back(r);
  }
  const auto [ua, ub] = p.intervalParameter(interval);
  IntervalCertifier<N> c(p, spline, contact_spline, duration, interval, max_depth);
  c.run(ua * duration, ub * duration, rows, 0, results);
}

}  // namespace sipline::sip::detail

#define SIPLINE_INSTANTIATE_CERTIFY_KERNEL(N)                                                   \
  template void certifyInterval<N>(const Problem&, const BSpline&, const BSpline*, double, int, \
                                   int, std::vector<BoxResult>*);
