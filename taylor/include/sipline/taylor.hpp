// sipline taylor layer: rigorous intervals and univariate Taylor models in time.
//   sipline::Interval            — outward-rounded closed intervals (interval.hpp)
//   sipline::TaylorModel<N, M>   — polynomial of order N in normalised time + interval remainder
//   Eigen support                — both usable as Eigen matrix scalars (eigen.hpp)
//   rounding helpers             — outward rounding of double bounds (rounding.hpp)
//   elementary backends          — libm+4ulp or MPFR for sin, cos, exp, ... per thread
//                                  (elementary.hpp)
#pragma once

#include "sipline/taylor/eigen.hpp"
#include "sipline/taylor/elementary.hpp"
#include "sipline/taylor/fwd.hpp"
#include "sipline/taylor/interval.hpp"
#include "sipline/taylor/rounding.hpp"
#include "sipline/taylor/taylor_model.hpp"
