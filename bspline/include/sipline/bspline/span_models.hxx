// Definitions of span_models.hpp (included at its bottom).
#pragma once

#include <cassert>
#include <cmath>
#include <limits>
#include <string>

#include "sipline/bspline/detail/check.hpp"
#include "sipline/taylor/rounding.hpp"

namespace sipline {

namespace bspline::detail {

// The span's time interval [u_mu T, u_{mu+1} T], checked.
inline Interval spanTime(const BSpline& spline, int span, double duration) {
  const auto [ta, tb] = spline.spanTimeInterval(span, duration);
  return {ta, tb};
}

// Checks that `time` lies in span `span`'s time interval up to 4 ulps.
inline void checkSpanTime(const BSpline& spline, int span, double duration, const Interval& time) {
  const auto [lo, hi] = spline.spanTimeInterval(span, duration);
  const double slack = 4.0 * std::numeric_limits<double>::epsilon() * std::fabs(hi);
  if (!(time.lower() >= lo - slack && time.upper() <= hi + slack && time.lower() < time.upper())) {
    throwInvalidArgument("sipline::SpanBasis", "time",
                         "a sub-interval [ta, tb], ta < tb, of span " + std::to_string(span) +
                             "'s time interval [" + numberText(lo) + ", " + numberText(hi) + "]",
                         toString(time));
  }
}

}  // namespace bspline::detail

template <int N, RemainderMode M>
SpanBasis<N, M>::SpanBasis(const BSpline& spline, int span, double duration)
    : SpanBasis(spline, span, duration, bspline::detail::spanTime(spline, span, duration)) {}

template <int N, RemainderMode M>
SpanBasis<N, M>::SpanBasis(const BSpline& spline, int span, double duration, const Interval& time)
    : span_(span),
      order_(spline.order()),
      first_(spline.spanFirstControlPoint(span)),
      duration_(duration),
      time_(time) {
  bspline::detail::checkDuration("sipline::SpanBasis", duration);
  bspline::detail::checkSpanTime(spline, span, duration, time);
  build(spline);
}

template <int N, RemainderMode M>
void SpanBasis<N, M>::build(const BSpline& spline) {
  const Eigen::VectorXd& kn = spline.knots();
  const int k_order = order_;
  const int mu = first_ + k_order - 1;
  const Interval inv_t = Interval(1.0) / Interval(duration_);
  const Model u = Model::identity(time_) * inv_t;
  const auto knot = [&](int i) { return kn[i]; };
  // 1 / (u_b - u_a), enclosed.
  const auto invGap = [&](int a, int b) { return inv(Interval(knot(b)) - Interval(knot(a))); };

  // levels[k - 1]: N_{mu-k+1,k} .. N_{mu,k} (k models), k = 1 .. K.
  std::vector<std::vector<Model>> levels(static_cast<std::size_t>(k_order));
  levels[0] = {Model::constant(1.0, time_)};
  for (int k = 2; k <= k_order; ++k) {
    const auto& prev = levels[static_cast<std::size_t>(k - 2)];  // order k - 1, from mu - k + 2
    auto& cur = levels[static_cast<std::size_t>(k - 1)];
    cur.assign(static_cast<std::size_t>(k), Model::constant(0.0, time_));
    // prev[b] = N_{i,k-1} with i = mu - k + 2 + b feeds N_{i,k} (cur[b + 1]) with the factor
    // L = (u - u_i)/(u_{i+k-1} - u_i), and N_{i-1,k} (cur[b]) with (u_{i+k-1} - u)/(u_{i+k-1} -
    // u_i) = 1 - L: one product per basis function of the previous order (The NURBS Book, A2.2).
    for (int b = 0; b < k - 1; ++b) {
      const int i = mu - k + 2 + b;
      const auto ub = static_cast<std::size_t>(b);
      const Model t = ((u - knot(i)) * invGap(i, i + k - 1)) * prev[ub];
      cur[ub] += prev[ub] - t;
      cur[ub + 1] += t;
    }
  }

  Interval scale(1.0);
  for (int d = 0; d <= kMaxDerivative; ++d) {
    auto& out = basis_[static_cast<std::size_t>(d)];
    if (d >= k_order) {
      out.assign(static_cast<std::size_t>(k_order), Model::constant(0.0, time_));
    } else {
      // Start from the order K - d level and raise it d times by differentiation:
      // d/du N_{i,k} = (k-1) [N_{i,k-1}/(u_{i+k-1} - u_i) - N_{i+1,k-1}/(u_{i+k} - u_{i+1})].
      std::vector<Model> v = levels[static_cast<std::size_t>(k_order - d - 1)];
      for (int k = k_order - d + 1; k <= k_order; ++k) {
        std::vector<Model> w(static_cast<std::size_t>(k), Model::constant(0.0, time_));
        const Interval km1(static_cast<double>(k - 1));
        for (int a = 0; a < k; ++a) {
          const int i = mu - k + 1 + a;
          const auto ua = static_cast<std::size_t>(a);
          if (a >= 1) w[ua] += v[ua - 1] * (km1 * invGap(i, i + k - 1));
          if (a <= k - 2) w[ua] -= v[ua] * (km1 * invGap(i + 1, i + k));
        }
        v = std::move(w);
      }
      if (d > 0) {
        for (auto& b : v) b *= scale;
      }
      out = std::move(v);
    }
    scale = scale * inv_t;
  }

  constexpr double kU = rounding::kUnitRoundoff;
  for (int d = 0; d <= kMaxDerivative; ++d) {
    auto& w = weight_[static_cast<std::size_t>(d)];
    w.resize(static_cast<std::size_t>(k_order));
    for (int i = 0; i < k_order; ++i) {
      const Model& b = basis_[static_cast<std::size_t>(d)][static_cast<std::size_t>(i)];
      double abs_sum = 0.0;
      for (double c : b.coefficients()) abs_sum += std::fabs(c);
      double e = mag(b.remainder());
      if constexpr (M == RemainderMode::rigorous) e += (k_order + 1) * kU * abs_sum;
      w[static_cast<std::size_t>(i)] = rounding::errorBound(e);
    }
  }
}

template <int N, RemainderMode M>
const std::vector<typename SpanBasis<N, M>::Model>& SpanBasis<N, M>::basis(
    int derivative_order) const {
  if (derivative_order < 0 || derivative_order > kMaxDerivative) {
    bspline::detail::throwInvalidArgument("sipline::SpanBasis::basis", "derivative_order",
                                          "0, 1, 2 or 3", std::to_string(derivative_order));
  }
  return basis_[static_cast<std::size_t>(derivative_order)];
}

template <int N, RemainderMode M>
typename SpanBasis<N, M>::Model SpanBasis<N, M>::combine(int derivative_order,
                                                         const Eigen::MatrixXd& control_points,
                                                         int joint) const {
  const auto& b = basis(derivative_order);
  const auto& w = weight_[static_cast<std::size_t>(derivative_order)];
  if (control_points.cols() < first_ + order_ || joint < 0 || joint >= control_points.rows()) {
    bspline::detail::throwInvalidArgument(
        "sipline::SpanBasis::combine", "control_points / joint",
        "at least " + std::to_string(first_ + order_) + " columns and joint < rows",
        std::to_string(control_points.rows()) + " x " + std::to_string(control_points.cols()) +
            ", joint " + std::to_string(joint));
  }
  typename Model::Coefficients c{};
  double err = 0.0;
  for (int i = 0; i < order_; ++i) {
    const double p = control_points(joint, first_ + i);
    const auto& bc = b[static_cast<std::size_t>(i)].coefficients();
    for (int k = 0; k <= N; ++k)
      c[static_cast<std::size_t>(k)] += p * bc[static_cast<std::size_t>(k)];
    if constexpr (M != RemainderMode::none) err += std::fabs(p) * w[static_cast<std::size_t>(i)];
  }
  Interval rem(0.0);
  if constexpr (M != RemainderMode::none) {
    const double e = rounding::errorBound(err);
    rem = Interval(-e, e);
  }
  return Model(c, rem, b.front().domain());
}

template <int N, RemainderMode M>
void SpanBasis<N, M>::evaluate(const Eigen::MatrixXd& control_points, SpanModels<N, M>* out) const {
  assert(out != nullptr);
  const auto n = static_cast<std::size_t>(control_points.rows());
  out->q.resize(n);
  out->v.resize(n);
  out->a.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int joint = static_cast<int>(j);
    out->q[j] = combine(0, control_points, joint);
    out->v[j] = combine(1, control_points, joint);
    out->a[j] = combine(2, control_points, joint);
  }
}

template <int N, RemainderMode M>
SpanModels<N, M> spanModels(const BSpline& spline, int span, double duration) {
  SpanModels<N, M> out;
  SpanBasis<N, M>(spline, span, duration).evaluate(spline.controlPoints(), &out);
  return out;
}

template <int N, RemainderMode M>
SpanModels<N, M> spanModels(const BSpline& spline, int span, double duration,
                            const Interval& time) {
  SpanModels<N, M> out;
  SpanBasis<N, M>(spline, span, duration, time).evaluate(spline.controlPoints(), &out);
  return out;
}

}  // namespace sipline
