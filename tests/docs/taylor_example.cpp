// docs/api.md, section sipline::taylor: the code between the markers is copied verbatim into the
// Markdown (tests/docs/check_snippets.py keeps the two identical).
// [example-begin taylor]
#include <gtest/gtest.h>

#include <cmath>
#include <sipline/taylor.hpp>

TEST(DocsExamples, Taylor) {
  using sipline::Interval;
  using sipline::RemainderMode;
  using sipline::TaylorModel;

  // Outward rounding: the interval 1/3 contains the real 1/3.
  const Interval third = Interval(1.0) / Interval(3.0);
  EXPECT_TRUE(contains(third, 1.0 / 3.0));
  EXPECT_LT(third.lower(), third.upper());

  // f(t) = sin(3 t) exp(-t) on t in [0, 0.5] s as an order-10 Taylor model:
  // f(t) in P(s) + R for every t, with s = (t - c) / r in [-1, 1].
  const auto t = TaylorModel<10>::identity(Interval(0.0, 0.5));
  const auto f = sin(3.0 * t) * exp(-t);  // remainder mode: rigorous (the default)
  const Interval range = bound(f);        // rigorous range over the whole domain
  for (int k = 0; k <= 100; ++k) {
    const double tk = 0.005 * k;
    EXPECT_TRUE(contains(range, std::sin(3.0 * tk) * std::exp(-tk)));
    EXPECT_TRUE(contains(f.evaluate(tk), std::sin(3.0 * tk) * std::exp(-tk)));
  }
  EXPECT_LT(width(f.remainder()), 1e-7);  // truncation and rounding, both bounded
  EXPECT_EQ(f.domain().center(), 0.25);
  EXPECT_EQ(f.coefficients().size(), 11u);  // c_0 .. c_10, the power basis in s

  // The paper's fast mode: the polynomial only, no remainder, no guarantee.
  const auto g = sin(3.0 * TaylorModel<5, RemainderMode::none>::identity(Interval(0.0, 0.5)));
  EXPECT_EQ(g.remainder(), Interval(0.0));
}
// [example-end]
