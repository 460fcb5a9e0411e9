#include "solve/dense_kernels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__) && defined(__ELF__) && \
    !defined(SIPLINE_NO_TARGET_CLONES)
#define SIPLINE_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define SIPLINE_CLONES
#endif
// The helpers below must be inlined into each clone, to be compiled for its instruction set.
#if defined(__GNUC__) || defined(__clang__)
#define SIPLINE_INLINE inline __attribute__((always_inline))
#else
#define SIPLINE_INLINE inline
#endif

namespace sipline::sip::detail::kernels {

namespace {

#if defined(__GNUC__) || defined(__clang__)
// Four doubles; each clone lowers it to its own vector width (two SSE2 registers, one AVX2).
// The helpers below are internal and inlined: no V4 crosses a call, whatever -Wpsabi says about
// the baseline clone's calling convention.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif
using V4 = double __attribute__((vector_size(32)));
SIPLINE_INLINE V4 load(const double* p) {
  V4 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
SIPLINE_INLINE void store(double* p, const V4& v) { std::memcpy(p, &v, sizeof v); }
SIPLINE_INLINE V4 splat(double x) { return V4{x, x, x, x}; }

// 16 consecutive r for every output: each input's block (nodes x 16 doubles) stays in the
// first-level cache while the outputs are formed, the 16 sums in registers.
SIPLINE_INLINE void mapBlock16(const double* in, std::ptrdiff_t in_stride, int nodes,
                               const double* map, int outs, double* out,
                               std::ptrdiff_t out_stride) {
  for (int i = 0; i < outs; ++i) {
    const double* m = map + static_cast<std::ptrdiff_t>(i) * nodes;
    V4 m0 = splat(m[0]);
    V4 a0 = m0 * load(in), a1 = m0 * load(in + 4), a2 = m0 * load(in + 8), a3 = m0 * load(in + 12);
    for (int k = 1; k < nodes; ++k) {
      const double* ink = in + k * in_stride;
      const V4 mk = splat(m[k]);
      a0 += mk * load(ink);
      a1 += mk * load(ink + 4);
      a2 += mk * load(ink + 8);
      a3 += mk * load(ink + 12);
    }
    double* o = out + i * out_stride;
    store(o, a0);
    store(o + 4, a1);
    store(o + 8, a2);
    store(o + 12, a3);
  }
}
// 8 consecutive r (a tail of 8 or more; a support's run of joints).
SIPLINE_INLINE void mapBlock8(const double* in, std::ptrdiff_t in_stride, int nodes,
                              const double* map, int outs, double* out, std::ptrdiff_t out_stride) {
  for (int i = 0; i < outs; ++i) {
    const double* m = map + static_cast<std::ptrdiff_t>(i) * nodes;
    V4 m0 = splat(m[0]);
    V4 a0 = m0 * load(in), a1 = m0 * load(in + 4);
    for (int k = 1; k < nodes; ++k) {
      const double* ink = in + k * in_stride;
      const V4 mk = splat(m[k]);
      a0 += mk * load(ink);
      a1 += mk * load(ink + 4);
    }
    double* o = out + i * out_stride;
    store(o, a0);
    store(o + 4, a1);
  }
}
// 4 consecutive r (the tail of a length that is not a multiple of 8).
SIPLINE_INLINE void mapBlock4(const double* in, std::ptrdiff_t in_stride, int nodes,
                              const double* map, int outs, double* out, std::ptrdiff_t out_stride) {
  for (int i = 0; i < outs; ++i) {
    const double* m = map + static_cast<std::ptrdiff_t>(i) * nodes;
    V4 a = splat(m[0]) * load(in);
    for (int k = 1; k < nodes; ++k) a += splat(m[k]) * load(in + k * in_stride);
    store(out + i * out_stride, a);
  }
}
constexpr int kBlock = 16;
#else
constexpr int kBlock = 0;  // no vector block: every r by the scalar loop
SIPLINE_INLINE void mapBlock16(const double*, std::ptrdiff_t, int, const double*, int, double*,
                               std::ptrdiff_t) {}
SIPLINE_INLINE void mapBlock8(const double*, std::ptrdiff_t, int, const double*, int, double*,
                              std::ptrdiff_t) {}
SIPLINE_INLINE void mapBlock4(const double*, std::ptrdiff_t, int, const double*, int, double*,
                              std::ptrdiff_t) {}
#endif

// One r for every output.
SIPLINE_INLINE void mapOne(const double* in, std::ptrdiff_t in_stride, int nodes, const double* map,
                           int outs, double* out, std::ptrdiff_t out_stride) {
  for (int i = 0; i < outs; ++i) {
    const double* m = map + static_cast<std::ptrdiff_t>(i) * nodes;
    double acc = m[0] * in[0];
    for (int k = 1; k < nodes; ++k) acc += m[k] * in[k * in_stride];
    out[i * out_stride] = acc;
  }
}

}  // namespace

SIPLINE_CLONES
void mapNodes(const double* in, std::ptrdiff_t in_stride, int nodes, const double* map, int outs,
              double* out, std::ptrdiff_t out_stride, std::ptrdiff_t length) {
  std::ptrdiff_t r0 = 0;
  if (kBlock > 0) {
    for (; r0 + kBlock <= length; r0 += kBlock) {
      mapBlock16(in + r0, in_stride, nodes, map, outs, out + r0, out_stride);
    }
    if (r0 + 8 <= length) {
      mapBlock8(in + r0, in_stride, nodes, map, outs, out + r0, out_stride);
      r0 += 8;
    }
    if (r0 + 4 <= length) {
      mapBlock4(in + r0, in_stride, nodes, map, outs, out + r0, out_stride);
      r0 += 4;
    }
  }
  for (; r0 < length; ++r0) mapOne(in + r0, in_stride, nodes, map, outs, out + r0, out_stride);
}

SIPLINE_CLONES
void chainRule(const double* const* in, int c0, int n, int count, int targets, const double* w,
               const int* offset, const unsigned char* accumulate, int rows, double* out,
               std::ptrdiff_t out_stride) {
  for (int r = 0; r < rows; ++r) {
    const double* a = in[r] + c0;  // its inputs stay in the first-level cache
    double* o_row = out + r * out_stride;
    for (int t = 0; t < targets; ++t) {
      if (offset[t] < 0) continue;
      double* o = o_row + offset[t];
      const double* wt = w + 4 * t;
      const bool add = accumulate[t] != 0;
      int c = 0;
#if defined(__GNUC__) || defined(__clang__)
      const V4 v0 = splat(wt[0]), v1 = splat(wt[1]), v2 = splat(wt[2]), v3 = splat(wt[3]);
      for (; c + 4 <= count; c += 4) {
        V4 sum = v0 * load(a + c) + v1 * load(a + n + c) + v2 * load(a + 2 * n + c) +
                 v3 * load(a + 3 * n + c);
        if (add) sum += load(o + c);
        store(o + c, sum);
      }
#endif
      for (; c < count; ++c) {
        const double sum =
            wt[0] * a[c] + wt[1] * a[n + c] + wt[2] * a[2 * n + c] + wt[3] * a[3 * n + c];
        o[c] = add ? o[c] + sum : sum;
      }
    }
  }
}

void scaledCopiesStreaming(const double* in, int copies, const int* offset, const int* size,
                           double* const* out, double scale) {
#if defined(__SSE2__)
  const __m128d v = _mm_set1_pd(scale);
#endif
  for (int b = 0; b < copies; ++b) {
    const double* i = in + offset[b];
    double* o = out[b];
    const int n = size[b];
    int c = 0;
#if defined(__SSE2__)
    if (n > 0 && (reinterpret_cast<std::uintptr_t>(o) & 15U) != 0) {
      o[0] = scale * i[0];  // to the next 16-byte boundary
      c = 1;
    }
    for (; c + 2 <= n; c += 2) _mm_stream_pd(o + c, _mm_mul_pd(v, _mm_loadu_pd(i + c)));
#endif
    for (; c < n; ++c) o[c] = scale * i[c];
  }
}

void streamFence() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}

SIPLINE_CLONES
bool choleskyLower(double* a, std::ptrdiff_t lda, int n) {
  // Left-looking by panels of 4 columns: a panel's columns get the updates of every column left
  // of it (4 rows x 4 columns of sums at a time), then the panel is factored column by column.
  const auto at = [&](int i, int j) -> double& {
    return a[static_cast<std::ptrdiff_t>(j) * lda + i];
  };
  for (int j0 = 0; j0 < n; j0 += 4) {
    const int w = std::min(4, n - j0);
    if (j0 > 0) {
      const auto scalarRow = [&](int i) {
        for (int p = 0; p < w; ++p) {
          if (i < j0 + p) continue;  // the upper triangle
          double sum = 0.0;
          for (int k = 0; k < j0; ++k) sum += at(i, k) * at(j0 + p, k);
          at(i, j0 + p) -= sum;
        }
      };
      for (int i = j0; i < j0 + w; ++i) scalarRow(i);  // the panel's diagonal block
      int i = j0 + w;
#if defined(__GNUC__) || defined(__clang__)
      if (w == 4) {
        for (; i + 4 <= n; i += 4) {
          V4 acc[4] = {};
          for (int k = 0; k < j0; ++k) {
            const double* col = a + static_cast<std::ptrdiff_t>(k) * lda;
            const V4 x = load(col + i);
            for (int p = 0; p < 4; ++p) acc[p] += x * splat(col[j0 + p]);
          }
          for (int p = 0; p < 4; ++p) {
            double* c = a + static_cast<std::ptrdiff_t>(j0 + p) * lda + i;
            store(c, load(c) - acc[p]);
          }
        }
      }
#endif
      for (; i < n; ++i) scalarRow(i);
    }
    for (int p = 0; p < w; ++p) {
      const int j = j0 + p;
      const double d = at(j, j);
      if (!(d > 0.0)) return false;
      const double l = std::sqrt(d);
      at(j, j) = l;
      const double inv = 1.0 / l;
      for (int i = j + 1; i < n; ++i) at(i, j) *= inv;
      for (int q = p + 1; q < w; ++q) {
        const int c = j0 + q;
        const double f = at(c, j);
        for (int i = c; i < n; ++i) at(i, c) -= at(i, j) * f;
      }
    }
  }
  return true;
}

SIPLINE_CLONES
void gramLower(const double* a, std::ptrdiff_t lda, int m, int n, double* g, std::ptrdiff_t ldg) {
  // Blocks of 4 x 2 entries (columns i..i+3 against j, j+1): 6 column loads feed 8 sums. Past
  // the last column a block repeats it and drops those sums.
  const auto col = [&](int c) { return a + static_cast<std::ptrdiff_t>(std::min(c, n - 1)) * lda; };
  for (int j = 0; j < n; j += 2) {
    const double* bj[2] = {col(j), col(j + 1)};
    for (int i = j; i < n; i += 4) {
      const double* ai[4] = {col(i), col(i + 1), col(i + 2), col(i + 3)};
      double sum[4][2] = {};
      int r = 0;
#if defined(__GNUC__) || defined(__clang__)
      V4 acc[4][2] = {};
      for (; r + 4 <= m; r += 4) {
        const V4 b0 = load(bj[0] + r), b1 = load(bj[1] + r);
        for (int p = 0; p < 4; ++p) {
          const V4 x = load(ai[p] + r);
          acc[p][0] += x * b0;
          acc[p][1] += x * b1;
        }
      }
      for (int p = 0; p < 4; ++p) {
        for (int q = 0; q < 2; ++q) {
          sum[p][q] = (acc[p][q][0] + acc[p][q][1]) + (acc[p][q][2] + acc[p][q][3]);
        }
      }
#endif
      for (; r < m; ++r) {
        for (int p = 0; p < 4; ++p) {
          sum[p][0] += ai[p][r] * bj[0][r];
          sum[p][1] += ai[p][r] * bj[1][r];
        }
      }
      for (int q = 0; q < 2 && j + q < n; ++q) {
        for (int p = 0; p < 4 && i + p < n; ++p) {
          if (i + p >= j + q) g[static_cast<std::ptrdiff_t>(j + q) * ldg + i + p] = sum[p][q];
        }
      }
    }
  }
}

}  // namespace sipline::sip::detail::kernels
