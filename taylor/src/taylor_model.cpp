// Non-template parts of the Taylor models: time domains, error messages, 1/k! table.
#include <array>
#include <cmath>
#include <limits>
#include <string>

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

void throwTaylorDomain(const char* function, const Interval& range, const char* why) {
  throwDomain(std::string("TaylorModel: ") + function + " of a model whose range " +
              toString(range) + " " + why);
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
