// sipline bspline layer: B-spline joint trajectories and rigorous range bounds.
//   sipline::BSpline               — clamped B-spline, de Boor evaluation, derivative splines
//                                    (bspline/bspline.hpp)
//   sipline::SpanBasis, spanModels — q, q', q'' on a knot span as Taylor models in time
//                                    (bspline/span_models.hpp)
//   sipline::RestParameterization  — decision vector X <-> control points, rest at both ends
//                                    (bspline/parameterization.hpp)
//   sipline::LimitConstraints      — position/velocity/acceleration limits without sampling
//                                    (bspline/limits.hpp)
//   sipline::bernsteinBound        — Bernstein range bounds of Taylor models, de Casteljau
//                                    subdivision (bspline/bernstein.hpp)
#pragma once

#include "sipline/bspline/bernstein.hpp"
#include "sipline/bspline/bspline.hpp"
#include "sipline/bspline/limits.hpp"
#include "sipline/bspline/parameterization.hpp"
#include "sipline/bspline/span_models.hpp"
