// The optimiser's dense loops (sip/src/solve/dense_kernels.hpp) against long-double sums. This
// file is built twice: into sip_test, against the library (the copy the CPU can run: x86-64-v3
// where it has AVX2 and FMA), and as dense_kernels_baseline_test with the kernels compiled for
// the baseline only (SIPLINE_NO_TARGET_CLONES), so that both copies are tested on any machine.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

#include "solve/dense_kernels.hpp"

#ifdef SIPLINE_NO_TARGET_CLONES
#define KERNELS_SUITE DenseKernelsBaseline
#else
#define KERNELS_SUITE DenseKernels
#endif

namespace sipline::sip::detail {
namespace {

// The dense loops of the analytic Jacobian against long-double sums, on sizes with and without
// their vector blocks' tails (16 for the node maps, 4 for the others) and strided operands.
TEST(KERNELS_SUITE, MapNodesChainRuleAndStreamingCopyAgreeWithLongDoubleSums) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const int length : {1, 8, 12, 15, 16, 17, 29, 121, 250}) {
    for (const int nodes : {1, 6, 11}) {
      const int outs = nodes + 1;
      const std::ptrdiff_t in_stride = length + 3, out_stride = length + 5;
      std::vector<double> in(static_cast<std::size_t>(nodes * in_stride)), map;
      for (double& v : in) v = u(rng);
      for (int k = 0; k < outs * nodes; ++k) map.push_back(u(rng));
      std::vector<double> out(static_cast<std::size_t>(outs * out_stride), 42.0);
      kernels::mapNodes(in.data(), in_stride, nodes, map.data(), outs, out.data(), out_stride,
                        length);
      for (int i = 0; i < outs; ++i) {
        for (int r = 0; r < out_stride; ++r) {
          const double got = out[static_cast<std::size_t>(i * out_stride + r)];
          if (r >= length) {  // past `length`: untouched
            EXPECT_EQ(got, 42.0);
            continue;
          }
          long double sum = 0.0L;
          for (int k = 0; k < nodes; ++k) {
            sum += static_cast<long double>(map[static_cast<std::size_t>(i * nodes + k)]) *
                   in[static_cast<std::size_t>(k * in_stride + r)];
          }
          EXPECT_NEAR(got, static_cast<double>(sum), 1e-14) << length << " " << nodes;
        }
      }
    }
  }
  for (const int n : {1, 3, 4, 5, 30}) {
    // Three targets: one written, one skipped (offset -1), one added to; each at its own offset
    // in rows wider than the targets; all n columns, then a run of them (columns c0..c0 + count).
    const int rows = 3, in_stride = 4 * n + 2, out_stride = 3 * n + 7;
    std::vector<double> in(static_cast<std::size_t>(rows * in_stride));
    for (double& v : in) v = u(rng);
    std::vector<double> w(12);
    for (double& v : w) v = u(rng);
    const int offset[3] = {1, -1, 2 + n};
    const unsigned char accumulate[3] = {0, 0, 1};
    for (const auto& [c0, count] : {std::pair{0, n}, std::pair{n / 3, n - n / 3 - n / 4}}) {
      std::vector<double> out(static_cast<std::size_t>(rows * out_stride), 0.5);
      std::vector<const double*> row_inputs;
      for (int r = 0; r < rows; ++r) row_inputs.push_back(in.data() + r * in_stride);
      kernels::chainRule(row_inputs.data(), c0, n, count, 3, w.data(), offset, accumulate, rows,
                         out.data() + c0, out_stride);
      for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < out_stride; ++c) {
          const double got = out[static_cast<std::size_t>(r * out_stride + c)];
          int t = -1;
          for (const int target : {0, 2}) {
            if (c >= offset[target] + c0 && c < offset[target] + c0 + count) t = target;
          }
          if (t < 0) {
            EXPECT_EQ(got, 0.5) << n << " run " << c0 << " column " << c;
            continue;
          }
          const int j = c - offset[t];
          long double sum = accumulate[t] != 0 ? 0.5L : 0.0L;
          for (int e = 0; e < 4; ++e) {
            sum += static_cast<long double>(w[static_cast<std::size_t>(4 * t + e)]) *
                   in[static_cast<std::size_t>(r * in_stride + e * n + j)];
          }
          EXPECT_NEAR(got, static_cast<double>(sum), 1e-14) << n << " target " << t;
        }
      }
    }
    for (const int shift : {0, 1}) {  // 16-byte aligned and not
      // Two pieces of the line: its first n entries, and its n - 1 entries from the second on
      // (none when n = 1), into two outputs.
      std::vector<double> first(static_cast<std::size_t>(n + 2), 9.0);
      std::vector<double> second(static_cast<std::size_t>(n + 2), 9.0);
      const int piece_offset[2] = {0, 1}, piece_size[2] = {n, n - 1};
      double* const out[2] = {first.data() + shift, second.data() + 1 - shift};
      kernels::scaledCopiesStreaming(in.data(), 2, piece_offset, piece_size, out, -2.5);
      kernels::streamFence();
      for (int c = 0; c < n + 2; ++c) {
        const double want =
            c >= shift && c < n + shift ? -2.5 * in[static_cast<std::size_t>(c - shift)] : 9.0;
        EXPECT_EQ(first[static_cast<std::size_t>(c)], want);
        const int at = c - (1 - shift);
        const double want2 =
            at >= 0 && at < n - 1 ? -2.5 * in[static_cast<std::size_t>(at + 1)] : 9.0;
        EXPECT_EQ(second[static_cast<std::size_t>(c)], want2);
      }
    }
  }
}

// The Gram matrix's lower triangle against long-double dot products; the upper one untouched.
TEST(KERNELS_SUITE, GramLowerAgreesWithLongDoubleDotProducts) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const int m : {1, 3, 4, 7, 333}) {
    for (const int n : {1, 2, 5, 8, 122}) {
      const std::ptrdiff_t lda = m + 1, ldg = n + 2;
      std::vector<double> a(static_cast<std::size_t>(lda * n));
      for (double& v : a) v = u(rng);
      std::vector<double> g(static_cast<std::size_t>(ldg * n), 42.0);
      kernels::gramLower(a.data(), lda, m, n, g.data(), ldg);
      for (int j = 0; j < n; ++j) {
        for (int i = 0; i < ldg; ++i) {
          const double got = g[static_cast<std::size_t>(j * ldg + i)];
          if (i < j || i >= n) {
            EXPECT_EQ(got, 42.0);
            continue;
          }
          long double dot = 0.0L;
          for (int r = 0; r < m; ++r) {
            dot += static_cast<long double>(a[static_cast<std::size_t>(i * lda + r)]) *
                   a[static_cast<std::size_t>(j * lda + r)];
          }
          EXPECT_NEAR(got, static_cast<double>(dot), 1e-12) << m << " x " << n;
        }
      }
    }
  }
}

// The Cholesky factor of random symmetric positive definite matrices (B^T B + n I, the upper
// triangle holding a marker): L L^T equals A to rounding against long-double sums, L is lower
// triangular with a positive diagonal, the marker is untouched; a matrix with a negative
// eigenvalue and one with a NaN are refused.
TEST(KERNELS_SUITE, CholeskyLowerAgreesWithLongDoubleProducts) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const int n : {1, 2, 3, 4, 5, 7, 8, 9, 16, 33, 151}) {
    const std::ptrdiff_t lda = n + 3;
    std::vector<double> b(static_cast<std::size_t>(n * n));
    for (double& v : b) v = u(rng);
    std::vector<double> a(static_cast<std::size_t>(lda * n), 7.0), a0;
    for (int j = 0; j < n; ++j) {
      for (int i = j; i < n; ++i) {
        long double sum = i == j ? n : 0;
        for (int k = 0; k < n; ++k) {
          sum += static_cast<long double>(b[static_cast<std::size_t>(k * n + i)]) *
                 b[static_cast<std::size_t>(k * n + j)];
        }
        a[static_cast<std::size_t>(j * lda + i)] = static_cast<double>(sum);
      }
    }
    a0 = a;
    ASSERT_TRUE(kernels::choleskyLower(a.data(), lda, n)) << n;
    const auto l = [&](int i, int j) { return a[static_cast<std::size_t>(j * lda + i)]; };
    for (int j = 0; j < n; ++j) {
      EXPECT_GT(l(j, j), 0.0);
      for (int i = 0; i < j; ++i) EXPECT_EQ(l(i, j), 7.0) << n << " upper " << i << " " << j;
      for (int i = j; i < n; ++i) {
        long double sum = 0;
        for (int k = 0; k <= j; ++k) sum += static_cast<long double>(l(i, k)) * l(j, k);
        const double want = a0[static_cast<std::size_t>(j * lda + i)];
        EXPECT_NEAR(static_cast<double>(sum), want, 1e-13 * n)
            << n << " (" << i << ", " << j << ")";
      }
    }
    if (n < 2) continue;
    std::vector<double> bad = a0;
    bad[static_cast<std::size_t>((n - 1) * lda + n - 1)] = -1.0;  // the last pivot negative
    EXPECT_FALSE(kernels::choleskyLower(bad.data(), lda, n)) << n;
    bad = a0;
    bad[static_cast<std::size_t>(n - 1)] = std::nan("");  // entry (n - 1, 0)
    EXPECT_FALSE(kernels::choleskyLower(bad.data(), lda, n)) << n;
  }
}

}  // namespace
}  // namespace sipline::sip::detail
