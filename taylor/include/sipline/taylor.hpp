// sipline taylor layer: rigorous intervals and Taylor models in time and in several variables.
//   sipline::Interval              — outward-rounded closed intervals (interval.hpp)
//   sipline::TaylorModel<N, M>     — polynomial of order N in normalised time + interval remainder
//   sipline::TaylorModelN<N, D, M> — polynomial of total degree N in D variables on a box
//                                    + interval remainder (taylor_model_n.hpp)
//   Eigen support                  — all usable as Eigen matrix scalars (eigen.hpp,
//                                    taylor_model_n.hpp)
//   rounding helpers               — outward rounding of double bounds (rounding.hpp)
//   elementary backends            — libm+4ulp or MPFR for sin, cos, exp, ... per thread
//                                    (elementary.hpp)
#pragma once

#include "sipline/taylor/eigen.hpp"
#include "sipline/taylor/elementary.hpp"
#include "sipline/taylor/fwd.hpp"
#include "sipline/taylor/interval.hpp"
#include "sipline/taylor/rounding.hpp"
#include "sipline/taylor/taylor_model.hpp"
#include "sipline/taylor/taylor_model_n.hpp"
