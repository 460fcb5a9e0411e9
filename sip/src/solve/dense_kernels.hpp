// The optimiser's hot dense double loops: the analytic interval Jacobian's chain rule at a node
// and its Bernstein / objective maps over the nodes (analytic_interval_block.cpp), and the Gram
// matrices of the compressed blocks (alm.cpp). They are compiled for the baseline x86-64 and for
// x86-64-v3 (AVX2, FMA), the copy the CPU can run chosen when the library is loaded (GCC's and
// Clang's target_clones; other compilers and targets: the baseline only). They compute the
// optimiser's Jacobians and steps, never a certified bound: which copy ran changes their last
// bits (fused multiply-adds), not the certificate's soundness.
#pragma once

#include <cstddef>

namespace sipline::sip::detail::kernels {

// out_i[r] = sum_k map[i * nodes + k] in_k[r] for i < outs, r < length: in_k = in + k in_stride,
// out_i = out + i out_stride (column-major matrices: out = in map^T, map row-major outs x nodes).
void mapNodes(const double* in, std::ptrdiff_t in_stride, int nodes, const double* map, int outs,
              double* out, std::ptrdiff_t out_stride, std::ptrdiff_t length);

// For each of `rows` rows (row-major, strides in_stride and out_stride):
// out[c] = sum_e w[e] in[e n + c] for c < n, or out[c] += that when `accumulate`.
void combine4(const double* in, std::ptrdiff_t in_stride, int n, const double* w, int rows,
              double* out, std::ptrdiff_t out_stride, bool accumulate);

// out[c] = scale in[c] for c < n.
void scaledCopy(const double* in, int n, double scale, double* out);

// The lower triangle (i >= j) of G = A^T A for A column-major m x n (leading dimension lda), into
// G column-major (leading dimension ldg); the strict upper triangle is left as it is.
void gramLower(const double* a, std::ptrdiff_t lda, int m, int n, double* g, std::ptrdiff_t ldg);

}  // namespace sipline::sip::detail::kernels
