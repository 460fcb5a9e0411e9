// A consumer of the installed bspline component: Makino's 1 - x^4 + x^5 on [0, 1] has the
// Bernstein bound [0.8, 1]; a uniform quintic spline's span model contains its value.
#include <cstdio>
#include <sipline/bspline.hpp>

int main() {
  const auto x = sipline::TaylorModel<5>::identity(sipline::Interval(0.0, 1.0));
  const sipline::Interval b = sipline::bernsteinBound(1.0 - pow(x, 4) + pow(x, 5));
  const bool bound_ok = b.lower() <= 0.8 && b.lower() > 0.8 - 1e-12 && b.upper() >= 1.0;

  const sipline::BSpline s(5, Eigen::MatrixXd::Ones(2, 14));
  const auto m = sipline::spanModels<5>(s, 3, 2.0);
  const bool span_ok = sipline::contains(m.q[1].evaluate(0.7), 1.0);
  std::printf("bernstein bound %s, span model %s: %s\n", sipline::toString(b).c_str(),
              sipline::toString(m.q[1].evaluate(0.7)).c_str(),
              bound_ok && span_ok ? "ok" : "WRONG");
  return bound_ok && span_ok ? 0 : 1;
}
