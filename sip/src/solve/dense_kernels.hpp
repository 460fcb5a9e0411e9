// The optimiser's hot dense double loops: the analytic interval Jacobian's chain rule at a node
// and its Bernstein / objective maps over the nodes (analytic_interval_block.cpp), and the Gram
// matrices of the compressed blocks (alm.cpp). They are compiled for the baseline x86-64 and for
// x86-64-v3 (AVX2, FMA), the copy the CPU can run chosen when the library is loaded (GCC's and
// Clang's target_clones; other compilers and targets: the baseline only). They compute the
// optimiser's Jacobians and steps, never a certified bound: which copy ran changes their last
// bits (fused multiply-adds), not the certificate's soundness. This file alone is compiled with
// floating-point contraction on (sip/CMakeLists.txt; the rest of the project has it off, which
// the directed-rounding arithmetic of the taylor layer needs).
#pragma once

#include <cstddef>

namespace sipline::sip::detail::kernels {

// out_i[r] = sum_k map[i * nodes + k] in_k[r] for i < outs, r < length: in_k = in + k in_stride,
// out_i = out + i out_stride (column-major matrices: out = in map^T, map row-major outs x nodes).
void mapNodes(const double* in, std::ptrdiff_t in_stride, int nodes, const double* map, int outs,
              double* out, std::ptrdiff_t out_stride, std::ptrdiff_t length);

// The chain rule at a node: for each of `rows` rows, its inputs a = in[r] + c0 and its outputs
// o = out + r out_stride, and each target t < targets with offset[t] >= 0:
// o[offset[t] + c] = sum_e w[4 t + e] a[e n + c] for c < count, or += that when accumulate[t].
// A row's inputs are read once for all targets. (A run of columns c0.. of rows of 4 n inputs:
// count <= n - c0, out already offset by c0.)
void chainRule(const double* const* in, int c0, int n, int count, int targets, const double* w,
               const int* offset, const unsigned char* accumulate, int rows, double* out,
               std::ptrdiff_t out_stride);

// out[b][c] = scale in[offset[b] + c] for c < size[b], b < copies (pieces of one line into
// several outputs), by non-temporal stores (x86: straight to memory, no read of the destination's
// cache lines), for output that is large and not read again soon; streamFence() orders them
// before anything is read from them (call it once, after the last).
void scaledCopiesStreaming(const double* in, int copies, const int* offset, const int* size,
                           double* const* out, double scale);
void streamFence();

// The Cholesky factor L (lower triangular, L L^T = A) of the symmetric n x n matrix A, in place:
// A column-major (leading dimension lda), only its lower triangle (i >= j) read and overwritten
// by L's; the strict upper triangle is left as it is. Returns false (A's lower triangle then
// partly overwritten) when a pivot is not positive: A is not positive definite to rounding, or
// holds a NaN.
bool choleskyLower(double* a, std::ptrdiff_t lda, int n);

// The lower triangle (i >= j) of G = A^T A for A column-major m x n (leading dimension lda), into
// G column-major (leading dimension ldg); the strict upper triangle is left as it is.
void gramLower(const double* a, std::ptrdiff_t lda, int m, int n, double* g, std::ptrdiff_t ldg);

}  // namespace sipline::sip::detail::kernels
