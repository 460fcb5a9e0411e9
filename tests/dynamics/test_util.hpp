// Shared helpers of the dynamics tests: model paths, smooth test trajectories with exact
// derivatives, finite differences.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <type_traits>

#include "sipline/dynamics.hpp"

namespace sipline::test {

inline std::string modelPath(const std::string& file) {
  return std::string(SIPLINE_MODELS_DIR) + "/" + file;
}
inline std::string dataPath(const std::string& file) {
  return std::string(SIPLINE_DYNAMICS_TEST_DATA) + "/" + file;
}

// q(t) = q0 + amp .* sin(w t + phase) per joint, with its first three derivatives (exact).
struct Trajectory {
  Eigen::VectorXd q0, amp, w, phase;

  // A trajectory inside the joint limits (or around 0 for continuous joints) with amplitudes up
  // to `amplitude` [rad or m, scaled down for prismatic joints] and frequencies in [1, 3] rad/s.
  static Trajectory random(const Model& model, unsigned seed, double amplitude = 0.4) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const int n = model.nq();
    Trajectory t{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
    for (int j = 0; j < n; ++j) {
      const JointLimits& l = model.joint(j).limits;
      const double scale = model.joint(j).type == JointType::prismatic ? 0.1 : 1.0;
      double lo = std::isfinite(l.lower) ? l.lower : -1.0;
      double hi = std::isfinite(l.upper) ? l.upper : 1.0;
      const double mid = 0.5 * (lo + hi);
      const double half = 0.5 * (hi - lo);
      t.amp(j) = std::min(amplitude * scale, 0.45 * half) * (0.5 + 0.5 * std::abs(u(gen)));
      t.q0(j) = mid + 0.3 * half * u(gen);
      t.w(j) = 2.0 + u(gen);
      t.phase(j) = 3.0 * u(gen);
    }
    return t;
  }

  Eigen::VectorXd derivative(double time, int order) const {
    Eigen::VectorXd r(q0.size());
    for (Eigen::Index j = 0; j < q0.size(); ++j) {
      const double arg = w(j) * time + phase(j);
      const double wk = std::pow(w(j), order);
      switch (order % 4) {
        case 0:
          r(j) = amp(j) * wk * std::sin(arg);
          break;
        case 1:
          r(j) = amp(j) * wk * std::cos(arg);
          break;
        case 2:
          r(j) = -amp(j) * wk * std::sin(arg);
          break;
        default:
          r(j) = -amp(j) * wk * std::cos(arg);
          break;
      }
      if (order == 0) r(j) += q0(j);
    }
    return r;
  }
  Eigen::VectorXd q(double t) const { return derivative(t, 0); }
  Eigen::VectorXd v(double t) const { return derivative(t, 1); }
  Eigen::VectorXd a(double t) const { return derivative(t, 2); }
  Eigen::VectorXd jerk(double t) const { return derivative(t, 3); }
};

// Fourth-order central differences of f at t with step h.
// (f returns a double or an Eigen vector; the result is evaluated, never an expression.)
template <class F>
std::invoke_result_t<F, double> firstDerivative(const F& f, double t, double h) {
  using R = std::invoke_result_t<F, double>;
  const R r = (f(t - 2 * h) - 8.0 * f(t - h) + 8.0 * f(t + h) - f(t + 2 * h)) / (12.0 * h);
  return r;
}
template <class F>
std::invoke_result_t<F, double> secondDerivative(const F& f, double t, double h) {
  using R = std::invoke_result_t<F, double>;
  const R r = (-f(t - 2 * h) + 16.0 * f(t - h) - 30.0 * f(t) + 16.0 * f(t + h) - f(t + 2 * h)) /
              (12.0 * h * h);
  return r;
}

inline Eigen::Matrix<double, 6, 1> stack(const Force<double>& f) {
  Eigen::Matrix<double, 6, 1> r;
  r << f.linear, f.angular;
  return r;
}

}  // namespace sipline::test
