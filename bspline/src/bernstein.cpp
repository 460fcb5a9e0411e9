// Power -> Bernstein conversion matrices from exact integer numerators and denominators.
#include <cmath>
#include <string>

#include "sipline/bspline/bernstein.hpp"
#include "sipline/bspline/detail/check.hpp"

namespace sipline {

namespace {

// C(n, k) for 0 <= k <= n <= 40, exact in int64 (C(40, 20) < 2^38).
std::int64_t binomial(int n, int k) {
  if (k < 0 || k > n) return 0;
  std::int64_t c = 1;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;  // exact: c * (n-k+i) = C(n-k+i, i) * i
  return c;
}

void checkEntry(const char* fn, int order, int j, int k) {
  if (order < 0 || order > kMaxBernsteinOrder) {
    bspline::detail::throwInvalidArgument(fn, "order", "0 <= order <= 40", std::to_string(order));
  }
  if (j < 0 || j > order || k < 0 || k > order) {
    bspline::detail::throwInvalidArgument(fn, "j / k",
                                          "0 <= j, k <= order = " + std::to_string(order),
                                          std::to_string(j) + " / " + std::to_string(k));
  }
}

}  // namespace

std::pair<std::int64_t, std::int64_t> bernsteinEntryExact(int order, int j, int k) {
  checkEntry("sipline::bernsteinEntryExact", order, j, k);
  const int n = order;
  std::int64_t num = 0;
  for (int i = 0; i <= k; ++i) {
    const std::int64_t term = binomial(k, i) * binomial(n - k, j - i);
    num += ((k - i) % 2 == 0) ? term : -term;
  }
  return {num, binomial(n, j)};
}

Eigen::MatrixXd bernsteinMatrix(int order) {
  checkEntry("sipline::bernsteinMatrix", order, 0, 0);
  Eigen::MatrixXd b(order + 1, order + 1);
  for (int j = 0; j <= order; ++j) {
    for (int k = 0; k <= order; ++k) {
      const auto [num, den] = bernsteinEntryExact(order, j, k);
      // Both are integers below 2^53: exact doubles, one correctly rounded division.
      b(j, k) = static_cast<double>(num) / static_cast<double>(den);
    }
  }
  return b;
}

namespace bspline::detail {

void fillBernsteinMatrix(int order, double* transposed, double* column_max) {
  const Eigen::MatrixXd b = bernsteinMatrix(order);
  for (int k = 0; k <= order; ++k) {
    column_max[k] = 0.0;
    for (int j = 0; j <= order; ++j) {
      transposed[k * (order + 1) + j] = b(j, k);
      column_max[k] = std::fmax(column_max[k], std::fabs(b(j, k)));
    }
  }
}

}  // namespace bspline::detail

}  // namespace sipline
