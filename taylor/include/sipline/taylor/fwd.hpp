// Forward declarations of the taylor layer's types.
#pragma once

namespace sipline {

class Interval;

// How much of the error a Taylor model's remainder accounts for.
//  none:       the polynomial only — the paper's fast mode; the remainder stays 0 (unsafe).
//  truncation: truncation error of products and of the intrinsic functions' series (the
//              enclosure ignores floating-point rounding).
//  rigorous:   truncation plus every floating-point rounding error: the enclosure is a proof.
//              The elementary-function values it rests on (the intrinsics' series coefficients
//              and Lagrange terms, Interval's sin, exp, ...) come from libm widened outward by
//              rounding::kLibmUlps = 4 ulp per bound (rigorous on glibc's documented error
//              bounds), unless a per-thread ScopedElementaryBackend (elementary.hpp) selects
//              MPFR with directed rounding for the calling thread.
enum class RemainderMode { none, truncation, rigorous };

template <int N, RemainderMode M = RemainderMode::rigorous>
class TaylorModel;

class TimeDomain;

}  // namespace sipline
