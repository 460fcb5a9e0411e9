// Non-template parts of the Taylor models: time domains, error messages, 1/k! table.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "sipline/taylor/taylor_model.hpp"

namespace sipline {

TimeDomain::TimeDomain(const Interval& t) : lo_(t.lower()), hi_(t.upper()), set_(true) {
  if (!std::isfinite(lo_) || !std::isfinite(hi_) || !(lo_ < hi_)) {
    taylor::detail::throwDomain("TimeDomain: the domain " + toString(t) +
                                " must be finite with lower < upper");
  }
  center_ = t.mid();
  // Rounded up, so that [lo, hi] lies within [center - half, center + half].
  half_ = rounding::nextUp(std::fmax(hi_ - center_, center_ - lo_));
}

namespace taylor::detail {

void throwDifferentDomains(const TimeDomain& a, const TimeDomain& b) {
  throwDomain("TaylorModel: operands on different time domains " + toString(a.interval()) +
              " and " + toString(b.interval()));
}

void throwTaylorDomain(const char* type, const char* function, const Interval& range,
                       const char* why) {
  throwDomain(std::string(type) + ": " + function + " of a model whose range " + toString(range) +
              " " + why);
}

namespace {
// C(n, k) for 0 <= k <= n <= 40, exact in int64 (C(40, 20) < 2^38).
std::int64_t binomial64(int n, int k) {
  if (k < 0 || k > n) return 0;
  std::int64_t c = 1;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;  // exact: c * (n-k+i) = C(n-k+i, i) * i
  return c;
}
}  // namespace

std::pair<std::int64_t, std::int64_t> bernsteinEntry(int order, int j, int k) {
  std::int64_t num = 0;
  for (int i = 0; i <= k; ++i) {
    const std::int64_t term = binomial64(k, i) * binomial64(order - k, j - i);
    num += ((k - i) % 2 == 0) ? term : -term;
  }
  return {num, binomial64(order, j)};
}

void fillBernsteinTable(int order, double* transposed, double* column_max, Interval* enclosed) {
  for (int k = 0; k <= order; ++k) column_max[k] = 0.0;
  for (int j = 0; j <= order; ++j) {
    for (int k = 0; k <= order; ++k) {
      const auto [num, den] = bernsteinEntry(order, j, k);
      // Both are integers below 2^53: exact doubles; one correctly rounded division (nearest),
      // and its outward enclosure.
      const double n = static_cast<double>(num), d = static_cast<double>(den);
      const double b = n / d;
      transposed[k * (order + 1) + j] = b;
      column_max[k] = std::fmax(column_max[k], std::fabs(b));
      enclosed[j * (order + 1) + k] = Interval(n) / Interval(d);
    }
  }
}

}  // namespace taylor::detail

const Interval& inverseFactorial(int k) {
  static const std::array<Interval, 65> table = [] {
    std::array<Interval, 65> t;
    t[0] = Interval(1.0);
    for (int i = 1; i <= 64; ++i) t[i] = t[i - 1] / Interval(static_cast<double>(i));
    return t;
  }();
  if (k < 0 || k > 64)
    taylor::detail::throwDomain("inverseFactorial: k = " + std::to_string(k) + " outside [0, 64]");
  return table[static_cast<std::size_t>(k)];
}

}  // namespace sipline
