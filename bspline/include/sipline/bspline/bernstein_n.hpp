// Bernstein range bounds of multivariate Taylor models (TaylorModelN<N, D>): the tensor-product
// extension of bernstein.hpp, with subdivision along the widest variable.
//
// A polynomial of total degree <= N in s in [-1, 1]^D is also of degree <= N in each variable,
// so it has tensor-product Bernstein coefficients b_J, J in {0..N}^D: applying the univariate
// conversion B (bernstein.hpp) along each axis in turn. The tensor basis is non-negative and sums
// to 1, so min_J b_J <= P(s) <= max_J b_J on the box, and the corner coefficients (every j_i 0 or
// N) are P's values at the box's corners. Rigour: the conversion and the subdivisions run in
// interval arithmetic (B's exact rational entries enclosed, every sum rounded outward), so every
// b_J is an interval containing the exact coefficient; no error term to add.
//
// Subdivision: de Casteljau at the midpoint along one axis splits a piece's coefficients into
// those of its two halves. The axis split is the widest of the piece (the one split least often;
// ties to the lowest index). A piece is split only while its coefficients reach beyond the
// corner values seen so far (its sub-pieces' coefficients are convex combinations of its own, so
// splitting it could not move the final bound), up to `depth` splits and `max_pieces` leaves.
// Cost: D (N + 1)^(D + 1) interval multiply-adds for the conversion, (N + 1)^(D - 1) N (N + 1) / 2
// interval averages per split.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sipline/bspline/bernstein.hpp"
#include "sipline/taylor/taylor_model_n.hpp"

namespace sipline {

struct BernsteinRangeN {
  // Rigorous enclosure of P over the box (the polynomial part only) and of f (P + R).
  Interval polynomial;
  Interval bound;
  // Leaves of the subdivision (1 at depth 0).
  int pieces = 1;
};

namespace bspline::detail {

// Tensor of (N + 1)^D intervals, axis 0 fastest.
template <int N, int D>
struct BernsteinTensor {
  static constexpr int kLine = N + 1;
  static int size() {
    int s = 1;
    for (int i = 0; i < D; ++i) s *= kLine;
    return s;
  }
  static int stride(int axis) {
    int s = 1;
    for (int i = 0; i < axis; ++i) s *= kLine;
    return s;
  }
  std::vector<Interval> b;
  std::array<int, D> splits{};  // how often each axis was halved

  // Range of the coefficients and the values at the corners (their hull's inner ends).
  void extremes(double* lo, double* hi) const {
    double l = b[0].lower(), h = b[0].upper();
    for (const Interval& v : b) {
      l = std::min(l, v.lower());
      h = std::max(h, v.upper());
    }
    *lo = l;
    *hi = h;
  }
  // min over corners of the upper ends (>= min P) and max of the lower ends (<= max P).
  void corners(double* lo_inner, double* hi_inner) const {
    double l = INFINITY, h = -INFINITY;
    for (int c = 0; c < (1 << D); ++c) {
      int idx = 0;
      for (int i = 0; i < D; ++i) idx += ((c >> i) & 1) * N * stride(i);
      l = std::min(l, b[static_cast<std::size_t>(idx)].upper());
      h = std::max(h, b[static_cast<std::size_t>(idx)].lower());
    }
    *lo_inner = l;
    *hi_inner = h;
  }
};

// The exact conversion matrix of order N, enclosed.
template <int N>
const std::array<Interval, (N + 1) * (N + 1)>& bernsteinMatrixEnclosed() {
  static const auto m = [] {
    std::array<Interval, (N + 1) * (N + 1)> r{};
    for (int j = 0; j <= N; ++j) {
      for (int k = 0; k <= N; ++k) {
        const auto [num, den] = bernsteinEntryExact(N, j, k);
        // |num|, den < 2^53: exact doubles; one outward-rounded division.
        r[static_cast<std::size_t>(j * (N + 1) + k)] =
            Interval(static_cast<double>(num)) / Interval(static_cast<double>(den));
      }
    }
    return r;
  }();
  return m;
}

// Applies B along `axis` to every line of t.
template <int N, int D>
void convertAxis(BernsteinTensor<N, D>& t, int axis) {
  const auto& m = bernsteinMatrixEnclosed<N>();
  const int stride = BernsteinTensor<N, D>::stride(axis), size = BernsteinTensor<N, D>::size();
  std::array<Interval, N + 1> line{};
  for (int base = 0; base < size; ++base) {
    if ((base / stride) % (N + 1) != 0) continue;  // not the first element of a line
    for (int k = 0; k <= N; ++k) line[k] = t.b[static_cast<std::size_t>(base + k * stride)];
    for (int j = 0; j <= N; ++j) {
      Interval s(0.0);
      for (int k = 0; k <= N; ++k) s += m[static_cast<std::size_t>(j * (N + 1) + k)] * line[k];
      t.b[static_cast<std::size_t>(base + j * stride)] = s;
    }
  }
}

// de Casteljau at the midpoint along `axis`: t becomes the lower half, the result the upper one.
template <int N, int D>
BernsteinTensor<N, D> splitAxis(BernsteinTensor<N, D>& t, int axis) {
  BernsteinTensor<N, D> upper = t;
  const int stride = BernsteinTensor<N, D>::stride(axis), size = BernsteinTensor<N, D>::size();
  std::array<Interval, N + 1> w{};
  const Interval half(0.5);
  for (int base = 0; base < size; ++base) {
    if ((base / stride) % (N + 1) != 0) continue;
    for (int k = 0; k <= N; ++k) w[k] = t.b[static_cast<std::size_t>(base + k * stride)];
    t.b[static_cast<std::size_t>(base)] = w[0];
    upper.b[static_cast<std::size_t>(base + N * stride)] = w[N];
    for (int level = 1; level <= N; ++level) {
      for (int k = 0; k + level <= N; ++k) w[k] = (w[k] + w[k + 1]) * half;
      t.b[static_cast<std::size_t>(base + level * stride)] = w[0];
      upper.b[static_cast<std::size_t>(base + (N - level) * stride)] = w[N - level];
    }
  }
  ++t.splits[static_cast<std::size_t>(axis)];
  upper.splits = t.splits;
  return upper;
}

}  // namespace bspline::detail

// Rigorous range of `tm` over its box from its tensor Bernstein coefficients, after at most
// `depth` splits per piece (0 <= depth <= 60) and at most `max_pieces` leaves (>= 1), plus the
// remainder. A drop-in for tm.bound() where tightness matters.
template <int N, int D, RemainderMode M>
BernsteinRangeN bernsteinRange(const TaylorModelN<N, D, M>& tm, int depth = 0,
                               int max_pieces = 1 << 12) {
  if (depth < 0 || depth > 60) {
    throw std::invalid_argument("sipline::bernsteinRange: depth " + std::to_string(depth) +
                                " outside [0, 60]");
  }
  if (max_pieces < 1) {
    throw std::invalid_argument("sipline::bernsteinRange: max_pieces " +
                                std::to_string(max_pieces) + " < 1");
  }
  using Tensor = bspline::detail::BernsteinTensor<N, D>;
  using TM = TaylorModelN<N, D, M>;
  Tensor t;
  t.b.assign(static_cast<std::size_t>(Tensor::size()), Interval(0.0));
  for (int k = 0; k < TM::kSize; ++k) {
    const auto& a = TM::exponents(k);
    int idx = 0;
    for (int i = 0; i < D; ++i) idx += a[static_cast<std::size_t>(i)] * Tensor::stride(i);
    t.b[static_cast<std::size_t>(idx)] = Interval(tm.coefficients()[static_cast<std::size_t>(k)]);
  }
  for (int axis = 0; axis < D; ++axis) bspline::detail::convertAxis(t, axis);

  double inner_lo = 0.0, inner_hi = 0.0;
  t.corners(&inner_lo, &inner_hi);
  double lo = INFINITY, hi = -INFINITY;
  int leaves = 0, open = 1;
  std::vector<Tensor> stack;
  stack.push_back(std::move(t));
  while (!stack.empty()) {
    Tensor p = std::move(stack.back());
    stack.pop_back();
    --open;
    double plo = 0.0, phi = 0.0;
    p.extremes(&plo, &phi);
    int used = 0;
    for (int s : p.splits) used += s;
    const bool decided = plo >= inner_lo && phi <= inner_hi;
    if (decided || used >= depth || leaves + open + 2 > max_pieces) {
      lo = std::min(lo, plo);
      hi = std::max(hi, phi);
      ++leaves;
      continue;
    }
    int axis = 0;
    for (int i = 1; i < D; ++i)
      if (p.splits[static_cast<std::size_t>(i)] < p.splits[static_cast<std::size_t>(axis)])
        axis = i;
    Tensor q = bspline::detail::splitAxis(p, axis);
    for (const Tensor* c : {&p, &q}) {
      double cl = 0.0, ch = 0.0;
      c->corners(&cl, &ch);
      inner_lo = std::min(inner_lo, cl);
      inner_hi = std::max(inner_hi, ch);
    }
    stack.push_back(std::move(q));
    stack.push_back(std::move(p));
    open += 2;
  }
  BernsteinRangeN r;
  r.polynomial = Interval(lo, hi);
  r.bound = r.polynomial + tm.remainder();
  r.pieces = leaves;
  return r;
}

// bernsteinRange(tm, depth).bound.
template <int N, int D, RemainderMode M>
Interval bernsteinBound(const TaylorModelN<N, D, M>& tm, int depth = 0) {
  return bernsteinRange(tm, depth).bound;
}

}  // namespace sipline
