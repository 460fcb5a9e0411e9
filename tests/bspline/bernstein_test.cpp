// Tests of bspline/bernstein.hpp: exact conversion matrices, rigorous coefficient errors, range
// bounds that contain the exact range (MPFR), Makino's example, subdivision, gradients, cache.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include <sipline/bspline.hpp>

#include "test_util.hpp"

namespace sipline {
namespace {

using test::Mp;

// P(s) = sum_k a_k s^k in MPFR.
template <std::size_t L>
Mp mpPolynomial(const std::array<double, L>& a, const Mp& s) {
  Mp v(0.0);
  for (std::size_t k = L; k-- > 0;) v = v * s + Mp(a[k]);
  return v;
}

// Exact Bernstein coefficients (MPFR, exact rational matrix) of power coefficients a.
template <std::size_t L>
std::vector<Mp> mpBernstein(const std::array<double, L>& a) {
  const int n = static_cast<int>(L) - 1;
  std::vector<Mp> b(L, Mp(0.0));
  for (int j = 0; j <= n; ++j) {
    for (int k = 0; k <= n; ++k) {
      const auto [num, den] = bernsteinEntryExact(n, j, k);
      b[static_cast<std::size_t>(j)] = b[static_cast<std::size_t>(j)] +
                                       Mp(static_cast<double>(num)) / Mp(static_cast<double>(den)) *
                                           Mp(a[static_cast<std::size_t>(k)]);
    }
  }
  return b;
}

// The exact range of P over [-1, 1], to working precision: dense MPFR sampling, then the
// extrema refined by golden-section search on each sampled local extremum.
template <std::size_t L>
std::pair<Mp, Mp> mpRange(const std::array<double, L>& a, int samples = 2000) {
  Mp lo = mpPolynomial(a, Mp(-1.0)), hi = lo;
  std::vector<Mp> v(static_cast<std::size_t>(samples + 1));
  const auto sAt = [&](int i) {
    return Mp(-1.0) + Mp(2.0) * Mp(static_cast<double>(i)) / Mp(samples);
  };
  for (int i = 0; i <= samples; ++i) v[static_cast<std::size_t>(i)] = mpPolynomial(a, sAt(i));
  for (int i = 0; i <= samples; ++i) {
    const Mp& x = v[static_cast<std::size_t>(i)];
    if (x < lo) lo = x;
    if (hi < x) hi = x;
    if (i == 0 || i == samples) continue;
    for (int sign : {1, -1}) {  // local max (sign 1) or min (sign -1) of the samples
      const Mp a0 = Mp(sign) * v[static_cast<std::size_t>(i - 1)], a1 = Mp(sign) * x,
               a2 = Mp(sign) * v[static_cast<std::size_t>(i + 1)];
      if (!(a0 <= a1 && a2 <= a1)) continue;
      Mp l = sAt(i - 1), r = sAt(i + 1);
      for (int it = 0; it < 120; ++it) {  // ternary search on a unimodal bracket
        const Mp m1 = l + (r - l) / Mp(3.0), m2 = r - (r - l) / Mp(3.0);
        if (Mp(sign) * mpPolynomial(a, m1) < Mp(sign) * mpPolynomial(a, m2))
          l = m1;
        else
          r = m2;
      }
      const Mp e = mpPolynomial(a, l);
      if (e < lo) lo = e;
      if (hi < e) hi = e;
    }
  }
  return {lo, hi};
}

TEST(Bernstein, ExactEntriesAndRoundedMatrix) {
  for (int n : {0, 1, 2, 5, 10, 17, 40}) {
    const Eigen::MatrixXd b = bernsteinMatrix(n);
    for (int k = 0; k <= n; ++k) {
      EXPECT_EQ(b(0, k), (k % 2 == 0) ? 1.0 : -1.0);  // b_0 = P(-1)
      EXPECT_EQ(b(n, k), 1.0);                        // b_N = P(1)
      for (int j = 0; j <= n; ++j) {
        const auto [num, den] = bernsteinEntryExact(n, j, k);
        EXPECT_EQ(b(j, k), static_cast<double>(num) / static_cast<double>(den));
        EXPECT_LE(std::abs(num), den);  // |B_jk| <= 1
      }
    }
  }
  EXPECT_THROW(bernsteinMatrix(41), std::invalid_argument);
  EXPECT_THROW(bernsteinEntryExact(5, 6, 0), std::invalid_argument);
}

TEST(Bernstein, MatrixReproducesTheMonomials) {
  // sum_j B_jk C(N, j) x^j (1-x)^(N-j) = (2x - 1)^k, checked in long double.
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int n : {3, 5, 10, 20}) {
    const Eigen::MatrixXd b = bernsteinMatrix(n);
    for (int it = 0; it < 50; ++it) {
      const long double x = unit(rng);
      for (int k = 0; k <= n; ++k) {
        long double sum = 0.0L, binom = 1.0L;
        for (int j = 0; j <= n; ++j) {
          sum += b(j, k) * binom * std::pow(x, j) * std::pow(1.0L - x, n - j);
          binom = binom * (n - j) / (j + 1);
        }
        EXPECT_NEAR(static_cast<double>(sum), std::pow(2.0 * static_cast<double>(x) - 1.0, k),
                    1e-12);
      }
    }
  }
}

TEST(Bernstein, CoefficientErrorBoundIsRigorous) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-30, 30);
  for (int it = 0; it < 300; ++it) {
    std::array<double, 11> a;
    for (auto& v : a)
      v = std::ldexp(unit(rng), it % 3 == 0 ? expo(rng) : 0);  // wild magnitudes too
    const TaylorModel<10> tm(a, Interval(0.0), TimeDomain(Interval(0.0, 1.0)));
    const auto bc = bernsteinCoefficients(tm);
    const auto exact = mpBernstein(a);
    for (int j = 0; j <= 10; ++j) {
      const Interval enc = bc.coefficient(j);
      EXPECT_TRUE(test::insideMp(exact[static_cast<std::size_t>(j)], enc.lower(), enc.upper()));
    }
    // The end coefficients are the end values.
    EXPECT_TRUE(test::insideMp(mpPolynomial(a, Mp(-1.0)), bc.coefficient(0).lower(),
                               bc.coefficient(0).upper()));
    EXPECT_TRUE(test::insideMp(mpPolynomial(a, Mp(1.0)), bc.coefficient(10).lower(),
                               bc.coefficient(10).upper()));
  }
}

TEST(Bernstein, MakinosPolynomial) {
  // 1 - x^4 + x^5 on [0, 1]: Bernstein coefficients 1, 1, 1, 1, 0.8, 1; true minimum at x = 0.8.
  const auto x = TaylorModel<5>::identity(Interval(0.0, 1.0));
  const auto f = 1.0 - pow(x, 4) + pow(x, 5);
  const Interval b0 = bernsteinBound(f, 0);
  EXPECT_NEAR(b0.lower(), 0.8, 1e-13);
  EXPECT_NEAR(b0.upper(), 1.0, 1e-13);
  EXPECT_LE(b0.lower(), 0.8);
  EXPECT_GE(b0.upper(), 1.0);
  const double true_min = 1.0 - std::pow(0.8, 4) + std::pow(0.8, 5);  // 0.91808
  EXPECT_NEAR(true_min, 0.91808, 1e-12);
  // The Horner-like bound() is looser.
  EXPECT_LT(f.bound().lower(), b0.lower());
  double previous = b0.lower();
  for (int depth : {1, 2, 4, 6, 8, 12}) {
    const auto r = bernsteinRange(f, depth);
    EXPECT_LE(r.bound.lower(), true_min);
    EXPECT_GE(r.bound.upper(), 1.0);
    EXPECT_GE(r.bound.lower(), previous - 1e-14) << "depth " << depth;
    previous = r.bound.lower();
    EXPECT_TRUE(r.max_at_end);
  }
  EXPECT_NEAR(previous, true_min, 1e-6);  // depth 12: within (2^-12)^2-ish
}

TEST(Bernstein, ContainsTheExactRangeOfRandomPolynomials) {
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int it = 0; it < 40; ++it) {
    std::array<double, 8> a;
    for (auto& v : a) v = unit(rng);
    const TaylorModel<7> tm(a, Interval(0.0), TimeDomain(Interval(-2.0, 3.0)));
    const auto [lo, hi] = mpRange(a, 400);
    double prev_width = INFINITY;
    for (int depth : {0, 1, 3, 6}) {
      const auto r = bernsteinRange(tm, depth);
      EXPECT_TRUE(test::insideMp(lo, r.bound.lower(), r.bound.upper())) << depth;
      EXPECT_TRUE(test::insideMp(hi, r.bound.lower(), r.bound.upper())) << depth;
      EXPECT_LE(width(r.bound), prev_width * (1 + 1e-12));
      prev_width = width(r.bound);
    }
    // Depth 6 is close to the exact range.
    const Interval d6 = bernsteinBound(tm, 6);
    EXPECT_LT(width(d6) - (hi - lo).toDouble(), 0.02 * (hi - lo).toDouble() + 1e-12);
    // And the range is never looser than the Horner-like bound.
    EXPECT_LE(width(bernsteinBound(tm)), width(tm.bound()) * (1 + 1e-12));
  }
}

TEST(Bernstein, ExactLeafCoefficientsInsideTheSubdividedBound) {
  // The exact coefficients of every piece (MPFR de Casteljau of the exact conversion) lie within
  // the bound: checks the subdivision's rounding term.
  std::mt19937 rng(24);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int it = 0; it < 20; ++it) {
    std::array<double, 6> a;
    for (auto& v : a) v = std::ldexp(unit(rng), it);
    const TaylorModel<5> tm(a, Interval(0.0), TimeDomain(Interval(0.0, 1.0)));
    for (int depth : {1, 4, 7}) {
      const Interval bound = bernsteinBound(tm, depth);
      std::vector<std::vector<Mp>> pieces{mpBernstein(a)};
      for (int l = 0; l < depth; ++l) {
        std::vector<std::vector<Mp>> next;
        for (const auto& b : pieces) {
          std::vector<Mp> w = b, left(6), right(6);
          left[0] = w[0];
          right[5] = w[5];
          for (int r = 1; r <= 5; ++r) {
            for (int i = 0; i <= 5 - r; ++i)
              w[static_cast<std::size_t>(i)] =
                  (w[static_cast<std::size_t>(i)] + w[static_cast<std::size_t>(i + 1)]) / Mp(2.0);
            left[static_cast<std::size_t>(r)] = w[0];
            right[static_cast<std::size_t>(5 - r)] = w[static_cast<std::size_t>(5 - r)];
          }
          next.push_back(left);
          next.push_back(right);
        }
        pieces = next;
      }
      Mp lo = pieces[0][0], hi = lo;
      for (const auto& b : pieces) {
        for (const auto& v : b) {
          if (v < lo) lo = v;
          if (hi < v) hi = v;
        }
      }
      EXPECT_TRUE(test::insideMp(lo, bound.lower(), bound.upper()));
      EXPECT_TRUE(test::insideMp(hi, bound.lower(), bound.upper()));
      // Tight (the pruned subdivision gives the full one's extremes): within the rounding term.
      EXPECT_LT((Mp(bound.upper()) - hi).toDouble(), 1e-13 * std::ldexp(1.0, it));
      EXPECT_LT((lo - Mp(bound.lower())).toDouble(), 1e-13 * std::ldexp(1.0, it));
    }
  }
}

TEST(Bernstein, RigorousModeNeverExcludesASampledValue) {
  // f(t) = sin(3t) exp(t) + t^2 cos(t) as a rigorous TaylorModel<8>, sampled in MPFR.
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (double w : {1.0, 0.1, 0.01}) {
    for (double t0 : {-1.0, 0.0, 0.7}) {
      const Interval dom(t0, t0 + w);
      const auto t = TaylorModel<8>::identity(dom);
      const auto f = sin(3.0 * t) * exp(t) + t * t * cos(t);
      for (int depth : {0, 2, 4}) {
        const Interval b = bernsteinBound(f, depth);
        for (int it = 0; it < 300; ++it) {
          const double ts = t0 + w * unit(rng);
          const Mp tm(ts);
          const Mp v = sin(Mp(3.0) * tm) * exp(tm) + tm * tm * cos(tm);
          EXPECT_TRUE(test::insideMp(v, b.lower(), b.upper())) << "t=" << ts << " depth " << depth;
        }
      }
    }
  }
}

TEST(Bernstein, ArgExtremaAndGradients) {
  std::mt19937 rng(26);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int it = 0; it < 30; ++it) {
    std::array<double, 6> a;
    for (auto& v : a) v = unit(rng);
    const TaylorModel<5, RemainderMode::none> tm(a, Interval(0.0), TimeDomain(Interval(0.0, 1.0)));
    for (int depth : {0, 3}) {
      const auto r = bernsteinRange(tm, depth);
      const auto gmin = bernsteinGradient<5>(depth, r.piece_min, r.arg_min);
      const auto gmax = bernsteinGradient<5>(depth, r.piece_max, r.arg_max);
      double vmin = 0.0, vmax = 0.0;
      for (int k = 0; k <= 5; ++k) {
        vmin += gmin[k] * a[k];
        vmax += gmax[k] * a[k];
      }
      // The located coefficients are the ends of the bound (up to its rounding term).
      EXPECT_NEAR(vmin, r.bound.lower(), 1e-13);
      EXPECT_NEAR(vmax, r.bound.upper(), 1e-13);
      EXPECT_EQ(r.min_at_end, r.arg_min == 0 || r.arg_min == 5);
    }
  }
  // A monotone polynomial: both extremes at the ends, and then the bound is the exact range.
  const auto x = TaylorModel<4>::identity(Interval(0.0, 1.0));
  const auto f = x * x * x + x;
  const auto r = bernsteinRange(f);
  EXPECT_TRUE(r.min_at_end && r.max_at_end);
  EXPECT_NEAR(r.bound.lower(), 0.0, 1e-14);
  EXPECT_NEAR(r.bound.upper(), 2.0, 1e-14);
  EXPECT_THROW(bernsteinGradient<4>(2, 4, 0), std::invalid_argument);
  EXPECT_THROW(bernsteinGradient<4>(2, 0, 5), std::invalid_argument);
}

TEST(Bernstein, RemainderIsAdded) {
  const auto x = TaylorModel<3>::identity(Interval(0.0, 1.0));
  const auto f = x * x + Interval(-0.25, 0.5);
  const Interval b = bernsteinBound(f);
  EXPECT_LE(b.lower(), -0.25);
  EXPECT_GE(b.upper(), 1.5);
  EXPECT_NEAR(b.lower(), -0.25, 1e-14);
  EXPECT_NEAR(b.upper(), 1.5, 1e-14);
  const auto bc = bernsteinCoefficients(f);
  EXPECT_TRUE(contains(bc.enclosure(), b));
  EXPECT_TRUE(contains(b, bc.enclosure()));
}

TEST(Bernstein, CacheIsThreadSafe) {
  // First use of order 23 from several threads at once.
  std::array<double, 24> a;
  for (int k = 0; k <= 23; ++k) a[k] = std::sin(k + 1.0);
  const TaylorModel<23> tm(a, Interval(0.0), TimeDomain(Interval(0.0, 1.0)));
  std::vector<Interval> results(8);
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) threads.emplace_back([&, i] { results[i] = bernsteinBound(tm, 2); });
  for (auto& t : threads) t.join();
  for (const auto& r : results) EXPECT_EQ(r, results[0]);
}

TEST(Bernstein, BadDepth) {
  const auto x = TaylorModel<3>::identity(Interval(0.0, 1.0));
  EXPECT_THROW(bernsteinBound(x, -1), std::invalid_argument);
  EXPECT_THROW(bernsteinBound(x, 25), std::invalid_argument);
}

}  // namespace
}  // namespace sipline
