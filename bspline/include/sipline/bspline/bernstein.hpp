// Bernstein range bounds of Taylor models (paper, section III-C, eq. 13-16): power basis ->
// Bernstein basis conversion, rigorous min/max with optional de Casteljau subdivision.
#pragma once

#include <array>
#include <cstdint>
#include <utility>

#include <Eigen/Core>

#include "sipline/taylor/interval.hpp"
#include "sipline/taylor/taylor_model.hpp"

namespace sipline {

// Highest order with a conversion matrix (as TaylorModel).
inline constexpr int kMaxBernsteinOrder = 40;

// Power -> Bernstein conversion on the Taylor model's own normalised variable s in [-1, 1].
//
// With x = (s + 1) / 2 in [0, 1], a polynomial P(s) = sum_k a_k s^k of degree <= N is
//     P = sum_{j=0}^{N} b_j C(N, j) x^j (1 - x)^(N - j),   b = B a,
// and since s = x - (1 - x) and 1 = x + (1 - x), s^k = (x - (1-x))^k (x + (1-x))^(N-k), so
//     B_jk = [ sum_i (-1)^(k-i) C(k, i) C(N-k, j-i) ] / C(N, j)      (exact rationals).
// Numerators and denominators are integers below C(40, 20) < 2^53, so each entry is one correctly
// rounded division, |B~_jk - B_jk| <= u |B_jk|, and |B_jk| <= 1. Rows 0 and N are exact:
// b_0 = P(-1), b_N = P(1) (the end coefficients are function values).
//
// Range (eq. 16): since the Bernstein basis is non-negative and sums to 1,
//     min_j b_j <= P(s) <= max_j b_j for s in [-1, 1],
// and the model's function f satisfies f in P + R. Rigour: the double mat-vec b~ = B~ a has
//     |b~_j - b_j| <= e0 = (N + 3) u sum_k colmax_k |a_k|       (colmax_k = max_j |B~_jk|),
// one cheap error term shared by every coefficient (no interval arithmetic in the hot path).
//
// Subdivision: de Casteljau at x = 1/2 splits the Bernstein coefficients of [-1, 1] into those
// of its two halves (averages (c_i + c_{i+1}) / 2, each one rounding of relative size <= u);
// splitting every piece recursively `depth` times gives 2^depth pieces whose coefficients
// enclose P on their piece, with the error bound e0 + depth N u max_j |b~_j| (the averages are
// convex combinations, so errors do not grow otherwise). Each piece's end coefficients are
// again values of P, at the piece's ends; this is what prunes the subdivision: a piece whose
// coefficients all lie within the extremes already recorded (which include function values) is
// not split further, since its sub-pieces' coefficients are convex combinations of its own. The
// result equals full subdivision at a fraction of its 2^depth cost.

// The exact entry B_jk of order N as numerator / denominator (0 <= j, k <= N <= 40).
std::pair<std::int64_t, std::int64_t> bernsteinEntryExact(int order, int j, int k);
// The (N+1) x (N+1) double matrix B~ (entries rounded to nearest), b = B~ a.
Eigen::MatrixXd bernsteinMatrix(int order);

// Bernstein coefficients of a model's polynomial part, for an optimiser that constrains every
// coefficient (smooth) rather than their max (non-smooth).
template <int N>
struct BernsteinCoefficients {
  // b~_j, j = 0 .. N (units of the model).
  std::array<double, N + 1> value;
  // Rigorous bound of |b_j - b~_j| for every j (b: exact coefficients of the polynomial part).
  double error;
  // The model's remainder R.
  Interval remainder;

  // Enclosure of the exact b_j.
  Interval coefficient(int j) const;
  // Rigorous enclosure of f over the domain: [min b~ - error, max b~ + error] + R.
  Interval enclosure() const;
};

// Range bound with the location of the extremes.
struct BernsteinRange {
  // Rigorous enclosure of f over the model's domain.
  Interval bound;
  // The coefficients attaining the lower and upper ends: index (0 .. N) within their piece, and
  // the piece (0 .. 2^depth - 1, left to right; piece p covers s in [-1 + 2p/2^depth,
  // -1 + 2(p+1)/2^depth]). Their gradient w.r.t. the model's coefficients: bernsteinGradient.
  int arg_min = 0, arg_max = 0;
  std::int64_t piece_min = 0, piece_max = 0;
  // The extreme is an end coefficient of its piece, i.e. a value of P: the polynomial part's
  // bound is then sharp (up to the rounding error term).
  bool min_at_end = false, max_at_end = false;
};

// b~, its error bound and the remainder of `tm` (any remainder mode; the error term is
// rigorous whatever the mode, the remainder is what the mode put there).
template <int N, RemainderMode M>
BernsteinCoefficients<N> bernsteinCoefficients(const TaylorModel<N, M>& tm);

// Rigorous range of `tm` over its domain from its Bernstein coefficients after `depth`
// (0 <= depth <= 24, else std::invalid_argument) rounds of de Casteljau subdivision, plus the
// remainder (eq. 16). A drop-in for tm.bound() where tightness matters. Cost: one (N+1)^2
// double mat-vec at depth 0, plus N (N+1)/2 averages per split (at most 2^depth - 1 splits,
// usually far fewer thanks to the pruning).
template <int N, RemainderMode M>
BernsteinRange bernsteinRange(const TaylorModel<N, M>& tm, int depth = 0);

// bernsteinRange(tm, depth).bound.
template <int N, RemainderMode M>
Interval bernsteinBound(const TaylorModel<N, M>& tm, int depth = 0) {
  return bernsteinRange(tm, depth).bound;
}

// d b / d a_k (k = 0 .. N) of the coefficient `index` of piece `piece` after `depth` rounds of
// subdivision: the row of the linear map from the power coefficients (floating point, for
// gradients; not rigorous). 0 <= depth <= 24, 0 <= piece < 2^depth, 0 <= index <= N.
template <int N>
std::array<double, N + 1> bernsteinGradient(int depth, std::int64_t piece, int index);

}  // namespace sipline

#include "sipline/bspline/bernstein.hxx"
