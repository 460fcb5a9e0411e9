// Definitions of taylor_kernels.hpp; included only by the generated per-order instantiation.
#pragma once

#include <algorithm>
#include <limits>

#include "evaluate/taylor_kernels.hpp"
#include "rows/expressions.hxx"
#include "rows/span_inputs.hpp"

namespace sipline::sip::detail {

template <int N, RemainderMode M>
void taylorIntervalRows(const Problem& p, const BSpline& spline, const BSpline* contact_spline,
                        double duration, int interval, int bernstein_depth,
                        std::vector<Interval>* enclosures, double* objective) {
  using TM = TaylorModel<N, M>;
  const Interval time = intervalTime(p, interval, duration);
  const auto in = spanInputs<N, M>(p, spline, duration, interval, time);
  const auto cin = spanContactInputs<N, M>(p, contact_spline, duration, interval, time);
  Expressions<TM> ex;
  computeExpressions(p, in[0], in[1], in[2], in[3], cin, threadWorkspace<TM>(p.model()), &ex);
  enclosures->resize(ex.rows.size());
  for (std::size_t r = 0; r < ex.rows.size(); ++r) {
    // A row outside its phase (an extra contact's) is not evaluated: the whole line.
    (*enclosures)[r] = p.rowActive(static_cast<int>(r), interval)
                           ? bernsteinBound(ex.rows[r], bernstein_depth)
                           : Interval::whole();
  }
  double obj = 0.0;
  const TimeDomain span(time);
  for (const auto& e : ex.objective) {
    // The polynomial part only (the documented objective, the same in every remainder mode).
    const TM sq = square(e);
    // A factor without a time domain is a constant on this interval (a contact's wrench outside
    // its phase, the constant 0; a factor a zero mass or gain leaves constant): like any constant
    // that meets a model it takes on the interval's domain, and integrates to c (tb - ta). (Its
    // remainder is not 0 in the rigorous mode, whose rounding term holds an underflow slack even
    // for 0 * 0; skipping only an all-zero remainder missed those and reached integral() without
    // a domain.)
    obj += integral(TM(sq.coefficients(), Interval(0.0), sq.domain().isSet() ? sq.domain() : span))
               .mid();
  }
  *objective = obj;
}

template <int N>
void rigorousRowRemainders(const Problem& p, const BSpline& spline, const BSpline* contact_spline,
                           double duration, int interval, std::vector<Interval>* remainders) {
  using TM = TaylorModel<N, RemainderMode::rigorous>;
  const Interval time = intervalTime(p, interval, duration);
  const auto in = spanInputs<N, RemainderMode::rigorous>(p, spline, duration, interval, time);
  const auto cin =
      spanContactInputs<N, RemainderMode::rigorous>(p, contact_spline, duration, interval, time);
  Expressions<TM> ex;
  computeExpressions(p, in[0], in[1], in[2], in[3], cin, threadWorkspace<TM>(p.model()), &ex);
  remainders->clear();
  for (const auto& e : ex.rows) {
    const auto bc = bernsteinCoefficients(e);
    remainders->push_back(e.remainder() + Interval(-bc.error, bc.error));
  }
}

template <int N, RemainderMode M>
RowModel taylorRowModel(const Problem& p, const BSpline& spline, const BSpline* contact_spline,
                        double duration, int interval, int row, int samples) {
  using TM = TaylorModel<N, M>;
  const Interval time = intervalTime(p, interval, duration);
  const auto in = spanInputs<N, M>(p, spline, duration, interval, time);
  const auto cin = spanContactInputs<N, M>(p, contact_spline, duration, interval, time);
  Expressions<TM> ex;
  computeExpressions(p, in[0], in[1], in[2], in[3], cin, threadWorkspace<TM>(p.model()), &ex);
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
  Workspace<double>& ws = threadWorkspace<double>(p.model());
  Expressions<double> d;
  for (int k = 0; k <= samples; ++k) {
    const double t = m.t0 + (m.t1 - m.t0) * k / samples;
    const auto s = jointStateAt(spline, duration, t);
    computeExpressions(p, s[0], s[1], s[2], s[3],
                       contactStateAt(p, contact_spline, duration, t, interval), ws, &d);
    m.sampled_min = std::min(m.sampled_min, d.rows[static_cast<std::size_t>(row)]);
    m.sampled_max = std::max(m.sampled_max, d.rows[static_cast<std::size_t>(row)]);
  }
  return m;
}

}  // namespace sipline::sip::detail

// Explicit instantiations for Taylor order N in every remainder mode.
#define SIPLINE_INSTANTIATE_TAYLOR_KERNELS_MODE(N, M)                                            \
  template void taylorIntervalRows<N, M>(const Problem&, const BSpline&, const BSpline*, double, \
                                         int, int, std::vector<Interval>*, double*);             \
  template RowModel taylorRowModel<N, M>(const Problem&, const BSpline&, const BSpline*, double, \
                                         int, int, int);
#define SIPLINE_INSTANTIATE_TAYLOR_KERNELS(N)                                                    \
  SIPLINE_INSTANTIATE_TAYLOR_KERNELS_MODE(N, RemainderMode::none)                                \
  SIPLINE_INSTANTIATE_TAYLOR_KERNELS_MODE(N, RemainderMode::truncation)                          \
  SIPLINE_INSTANTIATE_TAYLOR_KERNELS_MODE(N, RemainderMode::rigorous)                            \
  template void rigorousRowRemainders<N>(const Problem&, const BSpline&, const BSpline*, double, \
                                         int, std::vector<Interval>*);
