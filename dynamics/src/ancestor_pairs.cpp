// The ancestor pairs of derivativesBackwardPass by rows and columns (rnea_derivatives.hxx,
// ancestorPairsByRows) for double and Dual<double>: machine-specific code (GCC's vector
// extension, an AVX2 clone chosen at run time) kept out of the installed headers.
#include <cstddef>
#include <cstring>

#include "sipline/dynamics/rnea_derivatives.hpp"

namespace sipline::dynamics::detail {

namespace {

#if defined(SIPLINE_PAIRS_BY_ROWS)
// Lanes of doubles (GCC's vector extension): the pair loops below run on 2 (SSE2, the x86-64
// baseline) or 4 (AVX2, when the processor has it) joints j at a time. Each lane rounds every
// operation as the scalar operation does (no contraction into FMAs: AVX2 without FMA), so the
// results are those of the scalar loop, whichever width runs.
using Double2 = double __attribute__((vector_size(16)));
using Double4 = double __attribute__((vector_size(32)));
template <int W>
struct Lanes;
template <>
struct Lanes<2> {
  using Type = Double2;
};
template <>
struct Lanes<4> {
  using Type = Double4;
};

// Results through references, not by value: the helpers are inlined into the kernel of their
// width, and no function of the baseline ABI passes a 32-byte vector.
template <class V>
[[gnu::always_inline]] inline void loadLanes(V& out, const double* p) {
  std::memcpy(&out, p, sizeof out);
}
template <class V>
[[gnu::always_inline]] inline void splatLanes(V& out, double c) {
  double lanes[sizeof(V) / sizeof(double)];
  for (double& x : lanes) x = c;
  std::memcpy(&out, lanes, sizeof out);
}

// sum_r x_r y_r, r = 0..N-1, for W joints at once, with x_r's parts at x_value[r * stride]
// (x_tangent) and y's parts y_value[r], y_tangent[r] (each the same in all lanes): term by term
// as dot6 on the Scalar, the value sum_r x_r y_r from r = 0 and the tangent
// sum_r (x_r y'_r + x'_r y_r) in that order — or, with kXFirst false, as dot6(y, x): the
// tangent's terms y_r x'_r + y'_r x_r (the same products, added in the other order).
template <int N, bool kTangent, bool kXFirst, class V>
[[gnu::always_inline]] inline void partsDot(const double* x_value, const double* x_tangent,
                                            std::ptrdiff_t stride, const V* y_value,
                                            const V* y_tangent, V& value, V& tangent) {
  V xv, xt;
  loadLanes(xv, x_value);
  value = xv * y_value[0];
  if constexpr (kTangent) {
    loadLanes(xt, x_tangent);
    tangent = kXFirst ? xv * y_tangent[0] + xt * y_value[0] : y_value[0] * xt + y_tangent[0] * xv;
  }
  for (int r = 1; r < N; ++r) {
    loadLanes(xv, x_value + r * stride);
    value += xv * y_value[r];
    if constexpr (kTangent) {
      loadLanes(xt, x_tangent + r * stride);
      tangent +=
          kXFirst ? xv * y_tangent[r] + xt * y_value[r] : y_value[r] * xt + y_tangent[r] * xv;
    }
  }
}

// The entries of the ancestor pairs (k, j), k an ancestor of j or j itself, for kPairsByRows
// Scalars and a tree in depth-first pre-order, W joints at a time: those of
// derivativesBackwardPass's chain loop, each computed with the same operations in the same
// order (the same results), but by rows and columns: the subtree [k, end) of each k is
// contiguous, so row k (S_k . Fq_j, ...) and column k (Fa_j . alpha_k + w_j . psi_k, ...) are
// loops over j on the parts stored by component instead of one walk up the chain per j.
template <class S, int W>
[[gnu::always_inline]] inline void ancestorPairsLanes(DerivativeData<S>& data, MatrixX<S>& dq,
                                                      MatrixX<S>& dv, MatrixX<S>& da) {
  using P = CheapParts<S>;
  using V = typename Lanes<W>::Type;
  constexpr bool kTangent = P::kTangent;
  auto& ws = data.workspace;
  const int t = data.num_tree_joints;
  const std::ptrdiff_t st = t;
  const double* const value = ws.column_value.data();
  const double* const tangent = kTangent ? ws.column_tangent.data() : value;
  S* const pq = dq.data();
  S* const pv = dv.data();
  S* const pa = da.data();
  const auto make = [](const V& v, const V& tg, int lane) {
    if constexpr (kTangent) {
      return P::make(v[lane], tg[lane]);
    } else {
      return P::make(v[lane], 0.0);
    }
  };
  for (int k = 0; k < t; ++k) {
    const int end = ws.subtree_end[static_cast<std::size_t>(k)];
    // S_k, alpha_k, psi_k by parts, each in all lanes.
    V sv[6]{}, stg[6]{}, av[6]{}, atg[6]{}, psv[6]{}, pst[6]{};
    for (int r = 0; r < 6; ++r) {
      splatLanes(sv[r], P::value(ws.axis[k](r)));
      splatLanes(av[r], P::value(ws.alpha[k](r)));
      splatLanes(psv[r], P::value(ws.psi[k](r)));
      splatLanes(stg[r], P::tangent(ws.axis[k](r)));
      splatLanes(atg[r], P::tangent(ws.alpha[k](r)));
      splatLanes(pst[r], P::tangent(ws.psi[k](r)));
    }
    // Row k: (k, j) = S_k . F_j for F = Fq, Fv, Fa, j in the subtree (k itself included). The
    // last lanes of the last group may run past the subtree (to the next component or the
    // padding): not stored.
    for (int j = k; j < end; j += W) {
      V q_value, v_value, a_value, q_tangent{}, v_tangent{}, a_tangent{};
      const std::ptrdiff_t fq = kColumnFq * st + j, fv = kColumnFv * st + j,
                           fa = kColumnFa * st + j;
      partsDot<6, kTangent, false>(value + fq, tangent + fq, st, sv, stg, q_value, q_tangent);
      partsDot<6, kTangent, false>(value + fv, tangent + fv, st, sv, stg, v_value, v_tangent);
      partsDot<6, kTangent, false>(value + fa, tangent + fa, st, sv, stg, a_value, a_tangent);
      for (int lane = 0; lane < W && j + lane < end; ++lane) {
        const std::ptrdiff_t e = k + (j + lane) * st;
        pq[e] = make(q_value, q_tangent, lane);
        pv[e] = make(v_value, v_tangent, lane);
        pa[e] = make(a_value, a_tangent, lane);
      }
    }
    // Column k: (j, k) = Fa_j . alpha_k + w_j . psi_k,w and 2 u_j . psi_k + w_j . S_k,w for the
    // descendants j; (j, k) of the mass matrix is (k, j).
    for (int j = k + 1; j < end; j += W) {
      V x_value, y_value, x_tangent{}, y_tangent{};
      const std::ptrdiff_t fa = kColumnFa * st + j, u = kColumnTwoU * st + j, w = kColumnW * st + j;
      partsDot<6, kTangent, true>(value + fa, tangent + fa, st, av, atg, x_value, x_tangent);
      partsDot<3, kTangent, true>(value + w, tangent + w, st, psv + 3, pst + 3, y_value, y_tangent);
      const V q_value = x_value + y_value;
      const V q_tangent = x_tangent + y_tangent;
      partsDot<6, kTangent, true>(value + u, tangent + u, st, psv, pst, x_value, x_tangent);
      partsDot<3, kTangent, true>(value + w, tangent + w, st, sv + 3, stg + 3, y_value, y_tangent);
      const V v_value = x_value + y_value;
      const V v_tangent = x_tangent + y_tangent;
      for (int lane = 0; lane < W && j + lane < end; ++lane) {
        const std::ptrdiff_t e = (j + lane) + k * st;
        pq[e] = make(q_value, q_tangent, lane);
        pv[e] = make(v_value, v_tangent, lane);
        pa[e] = pa[k + (j + lane) * st];
      }
    }
  }
}

// The two widths as functions: the baseline's 2 lanes, and 4 lanes compiled for AVX2.
template <class S>
void ancestorPairsByRows2(DerivativeData<S>& data, MatrixX<S>& dq, MatrixX<S>& dv, MatrixX<S>& da) {
  ancestorPairsLanes<S, 2>(data, dq, dv, da);
}
#if defined(__x86_64__)
#define SIPLINE_PAIRS_AVX2 1
template <class S>
[[gnu::target("avx2")]] void ancestorPairsByRows4(DerivativeData<S>& data, MatrixX<S>& dq,
                                                  MatrixX<S>& dv, MatrixX<S>& da) {
  ancestorPairsLanes<S, 4>(data, dq, dv, da);
}

// Whether the processor runs AVX2 (asked once).
inline bool haveAvx2() {
  static const bool have = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return have;
}
#endif
#endif  // __GNUC__

}  // namespace

// ancestorPairsLanes at the widest width the processor runs.
template <class S>
void ancestorPairsByRows(DerivativeData<S>& data, MatrixX<S>& dq, MatrixX<S>& dv, MatrixX<S>& da) {
#if defined(SIPLINE_PAIRS_AVX2)
  if (haveAvx2()) {
    ancestorPairsByRows4<S>(data, dq, dv, da);
    return;
  }
#endif
#if defined(SIPLINE_PAIRS_BY_ROWS)
  ancestorPairsByRows2<S>(data, dq, dv, da);
#else
  (void)data, (void)dq, (void)dv, (void)da;
#endif
}

template <class S>
bool ancestorPairsByRowsAt(int lanes, DerivativeData<S>& data, MatrixX<S>& dq, MatrixX<S>& dv,
                           MatrixX<S>& da) {
#if defined(SIPLINE_PAIRS_AVX2)
  if (lanes == 4 && haveAvx2()) {
    ancestorPairsByRows4<S>(data, dq, dv, da);
    return true;
  }
#endif
#if defined(SIPLINE_PAIRS_BY_ROWS)
  if (lanes == 2) {
    ancestorPairsByRows2<S>(data, dq, dv, da);
    return true;
  }
#endif
  (void)lanes, (void)data, (void)dq, (void)dv, (void)da;
  return false;
}

template bool ancestorPairsByRowsAt<double>(int, DerivativeData<double>&, MatrixX<double>&,
                                            MatrixX<double>&, MatrixX<double>&);
template bool ancestorPairsByRowsAt<Dual<double>>(int, DerivativeData<Dual<double>>&,
                                                  MatrixX<Dual<double>>&, MatrixX<Dual<double>>&,
                                                  MatrixX<Dual<double>>&);
template void ancestorPairsByRows<double>(DerivativeData<double>&, MatrixX<double>&,
                                          MatrixX<double>&, MatrixX<double>&);
template void ancestorPairsByRows<Dual<double>>(DerivativeData<Dual<double>>&,
                                                MatrixX<Dual<double>>&, MatrixX<Dual<double>>&,
                                                MatrixX<Dual<double>>&);

}  // namespace sipline::dynamics::detail
