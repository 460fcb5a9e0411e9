// A consumer of the installed taylor component: encloses sin(t) on [0, 0.1] and checks a point.
#include <cmath>
#include <cstdio>
#include <sipline/taylor.hpp>

int main() {
  const auto t = sipline::TaylorModel<8>::identity(sipline::Interval(0.0, 0.1));
  const sipline::Interval v = sipline::evaluate(sipline::sin(t), 0.05);
  const bool ok = sipline::contains(v, std::sin(0.05));
  std::printf("sin(0.05) in %s: %s\n", sipline::toString(v).c_str(), ok ? "yes" : "NO");
  return ok ? 0 : 1;
}
