// The Taylor-model work on one evaluation interval, templated on the Taylor order N and the
// remainder mode M (private to sip). Declared here, defined in taylor_kernels.hxx, instantiated
// once per built order in the generated instantiate_order_N.cpp; callers reach them through
// withTaylorModel / withTaylorOrder (taylor_dispatch.hpp).
#pragma once

#include <vector>

#include "sipline/bspline.hpp"
#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/taylor.hpp"

namespace sipline::sip::detail {

// `contact_spline`: Problem::contactSpline of the same X (null without extra contacts).
// Every row's Bernstein enclosure on interval i (subdivision depth `bernstein_depth`), and the
// integral of the objective integrand's square over it (polynomial part).
template <int N, RemainderMode M>
void taylorIntervalRows(const Problem& p, const BSpline& spline, const BSpline* contact_spline,
                        double duration, int interval, int bernstein_depth,
                        std::vector<Interval>* enclosures, double* objective);

// Every row's rigorous remainder on interval i plus its Bernstein conversion error: what the
// optimiser adds to a row's polynomial (the tightening).
template <int N>
void rigorousRowRemainders(const Problem& p, const BSpline& spline, const BSpline* contact_spline,
                           double duration, int interval, std::vector<Interval>* remainders);

// Row `row`'s model on interval i, with its extrema over `samples` + 1 double samples.
template <int N, RemainderMode M>
RowModel taylorRowModel(const Problem& p, const BSpline& spline, const BSpline* contact_spline,
                        double duration, int interval, int row, int samples);

}  // namespace sipline::sip::detail
