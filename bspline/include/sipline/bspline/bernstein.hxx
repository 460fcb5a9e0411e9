// Definitions of bernstein.hpp (included at its bottom).
#pragma once

#include <cmath>
#include <string>

#include "sipline/bspline/detail/check.hpp"
#include "sipline/taylor/rounding.hpp"

namespace sipline {

namespace bspline::detail {

// Fills the transposed double matrix (column k of B~ at t[k (n+1) .. k (n+1) + n]) and the column
// maxima of |B~| for order n. Defined in bernstein.cpp.
void fillBernsteinMatrix(int order, double* transposed, double* column_max);

// The cached conversion matrix of order N, stored by columns so that b += a_k B~(:, k) runs
// over j with unit stride. Built once (thread-safe static initialisation).
template <int N>
struct BernsteinTable {
  std::array<double, (N + 1) * (N + 1)> transposed;
  std::array<double, N + 1> column_max;
};

template <int N>
const BernsteinTable<N>& bernsteinTable() {
  static_assert(N >= 0 && N <= kMaxBernsteinOrder, "Bernstein order must be in [0, 40]");
  static const BernsteinTable<N> table = [] {
    BernsteinTable<N> t{};
    fillBernsteinMatrix(N, t.transposed.data(), t.column_max.data());
    return t;
  }();
  return table;
}

// b~ = B~ a and the shared error bound e0 (see bernstein.hpp).
template <int N>
double toBernstein(const std::array<double, N + 1>& a, std::array<double, N + 1>* b) {
  const auto& t = bernsteinTable<N>();
  double s = 0.0;
  for (int k = 0; k <= N; ++k) s += t.column_max[k] * std::fabs(a[k]);
  b->fill(0.0);
  for (int k = 0; k <= N; ++k) {
    const double ak = a[k];
    const double* col = t.transposed.data() + k * (N + 1);
    for (int j = 0; j <= N; ++j) (*b)[j] += col[j] * ak;
  }
  return rounding::errorBound((N + 3) * rounding::kUnitRoundoff * s);
}

// de Casteljau at the midpoint: the coefficients of the left and right halves.
template <int N>
void splitHalf(const std::array<double, N + 1>& b, std::array<double, N + 1>* left,
               std::array<double, N + 1>* right) {
  std::array<double, N + 1> w = b;
  (*left)[0] = w[0];
  (*right)[N] = w[N];
  for (int r = 1; r <= N; ++r) {
    for (int i = 0; i <= N - r; ++i) w[i] = (w[i] + w[i + 1]) * 0.5;
    (*left)[r] = w[0];
    (*right)[N - r] = w[N - r];
  }
}

struct Extremes {
  double lo, hi;
  int arg_lo, arg_hi;
  std::int64_t piece_lo, piece_hi;
};

template <int N>
void scanPiece(const std::array<double, N + 1>& b, std::int64_t piece, Extremes* e) {
  for (int j = 0; j <= N; ++j) {
    if (b[j] < e->lo) {
      e->lo = b[j];
      e->arg_lo = j;
      e->piece_lo = piece;
    }
    if (b[j] > e->hi) {
      e->hi = b[j];
      e->arg_hi = j;
      e->piece_hi = piece;
    }
  }
}

// Records value v as coefficient `index` of the full-depth piece `piece`.
inline void record(double v, int index, std::int64_t piece, Extremes* e) {
  if (v < e->lo) {
    e->lo = v;
    e->arg_lo = index;
    e->piece_lo = piece;
  }
  if (v > e->hi) {
    e->hi = v;
    e->arg_hi = index;
    e->piece_hi = piece;
  }
}

// Depth-first subdivision with pruning. A piece at `depth` levels above the leaves first
// records its end coefficients (values of P, and end coefficients of its first and last
// full-depth sub-pieces). If then all its coefficients lie within the extremes recorded so far,
// its sub-pieces' coefficients (convex combinations of its own) cannot move them: it is not
// split. The result equals full subdivision to `depth` (min/max over all 2^depth pieces'
// coefficients), and it is rigorous for the same reason: every pruned piece's coefficients are >=
// the final minimum and <= the final maximum.
template <int N>
void subdivide(const std::array<double, N + 1>& b, int depth, std::int64_t piece, Extremes* e) {
  if (depth == 0) {
    scanPiece<N>(b, piece, e);
    return;
  }
  const std::int64_t first = piece << depth, last = ((piece + 1) << depth) - 1;
  record(b[0], 0, first, e);
  record(b[N], N, last, e);
  double lo = b[0], hi = b[0];
  for (int j = 1; j <= N; ++j) {
    lo = std::fmin(lo, b[j]);
    hi = std::fmax(hi, b[j]);
  }
  if (lo >= e->lo && hi <= e->hi) return;
  std::array<double, N + 1> left, right;
  splitHalf<N>(b, &left, &right);
  subdivide<N>(left, depth - 1, 2 * piece, e);
  subdivide<N>(right, depth - 1, 2 * piece + 1, e);
}

inline void checkDepth(const char* fn, int depth) {
  if (depth < 0 || depth > 24) {
    throwInvalidArgument(fn, "depth", "0 <= depth <= 24", std::to_string(depth));
  }
}

// [lo - err, hi + err] rounded outward, plus the remainder; the whole line if anything overflowed.
inline Interval widenedBound(double lo, double hi, double err, const Interval& remainder) {
  const double l = rounding::nextDown(lo - err), h = rounding::nextUp(hi + err);
  if (!(l <= h)) return Interval::whole();
  return Interval(l, h) + remainder;
}

}  // namespace bspline::detail

template <int N>
Interval BernsteinCoefficients<N>::coefficient(int j) const {
  if (j < 0 || j > N) {
    bspline::detail::throwInvalidArgument("sipline::BernsteinCoefficients::coefficient", "j",
                                          "0 <= j <= " + std::to_string(N), std::to_string(j));
  }
  const double v = value[static_cast<std::size_t>(j)];
  const double l = rounding::nextDown(v - error), h = rounding::nextUp(v + error);
  return l <= h ? Interval(l, h) : Interval::whole();
}

template <int N>
Interval BernsteinCoefficients<N>::enclosure() const {
  double lo = value[0], hi = value[0];
  for (double v : value) {
    lo = std::fmin(lo, v);
    hi = std::fmax(hi, v);
  }
  return bspline::detail::widenedBound(lo, hi, error, remainder);
}

template <int N, RemainderMode M>
BernsteinCoefficients<N> bernsteinCoefficients(const TaylorModel<N, M>& tm) {
  BernsteinCoefficients<N> r;
  r.error = bspline::detail::toBernstein<N>(tm.coefficients(), &r.value);
  r.remainder = tm.remainder();
  return r;
}

template <int N, RemainderMode M>
BernsteinRange bernsteinRange(const TaylorModel<N, M>& tm, int depth) {
  std::array<double, N + 1> b;
  double err = bspline::detail::toBernstein<N>(tm.coefficients(), &b);
  bspline::detail::Extremes e{b[0], b[0], 0, 0, 0, 0};
  if (depth == 0) {
    bspline::detail::scanPiece<N>(b, 0, &e);
  } else {
    bspline::detail::checkDepth("sipline::bernsteinRange", depth);
    double big = 0.0;
    for (double v : b) big = std::fmax(big, std::fabs(v));
    err =
        rounding::errorBound(err + rounding::errorBound(depth * N * rounding::kUnitRoundoff * big));
    bspline::detail::subdivide<N>(b, depth, 0, &e);
  }
  BernsteinRange r;
  r.bound = bspline::detail::widenedBound(e.lo, e.hi, err, tm.remainder());
  r.arg_min = e.arg_lo;
  r.arg_max = e.arg_hi;
  r.piece_min = e.piece_lo;
  r.piece_max = e.piece_hi;
  r.min_at_end = e.arg_lo == 0 || e.arg_lo == N;
  r.max_at_end = e.arg_hi == 0 || e.arg_hi == N;
  return r;
}

template <int N>
std::array<double, N + 1> bernsteinGradient(int depth, std::int64_t piece, int index) {
  const char* fn = "sipline::bernsteinGradient";
  bspline::detail::checkDepth(fn, depth);
  if (piece < 0 || piece >= (std::int64_t{1} << depth)) {
    bspline::detail::throwInvalidArgument(fn, "piece", "0 <= piece < 2^depth",
                                          std::to_string(piece));
  }
  if (index < 0 || index > N) {
    bspline::detail::throwInvalidArgument(fn, "index", "0 <= index <= " + std::to_string(N),
                                          std::to_string(index));
  }
  const auto& t = bspline::detail::bernsteinTable<N>();
  std::array<double, N + 1> g{};
  for (int k = 0; k <= N; ++k) {
    std::array<double, N + 1> c, left, right;
    for (int j = 0; j <= N; ++j) c[j] = t.transposed[k * (N + 1) + j];
    for (int level = depth - 1; level >= 0; --level) {
      bspline::detail::splitHalf<N>(c, &left, &right);
      c = ((piece >> level) & 1) ? right : left;
    }
    g[k] = c[index];
  }
  return g;
}

}  // namespace sipline
