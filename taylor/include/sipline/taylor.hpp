// sipline taylor layer: rigorous intervals and univariate Taylor models in time.
//   sipline::Interval            — outward-rounded closed intervals (interval.hpp)
//   sipline::TaylorModel<N, M>   — polynomial of order N in normalised time + interval remainder
//   Eigen support                — both usable as Eigen matrix scalars (eigen.hpp)
#pragma once

#include "sipline/taylor/fwd.hpp"
#include "sipline/taylor/interval.hpp"
#include "sipline/taylor/taylor_model.hpp"
#include "sipline/taylor/eigen.hpp"
