// Private to the taylor layer's sources: the two elementary-function backends behind Interval's
// functions (interval.cpp). Each returns one bound of f at a double argument, rounded outward in
// the direction asked for: `up` false gives a double <= f(v), true a double >= f(v).
#pragma once

namespace sipline::taylor::detail {

// The pointwise functions of the backends.
enum class Elementary { exp, log, sqrt, sin, cos, tan, atan, asin, acos, sinh, cosh, tanh };

// MPFR at 53 bits, directed rounding: the correctly rounded value in the direction asked for
// (elementary_mpfr.cpp). The argument must lie in the function's domain.
double mpfrBound(Elementary f, double v, bool up);
// Both directed roundings of f(v) from one MPFR evaluation: *lo <= f(v) <= *hi.
void mpfrBounds(Elementary f, double v, double* lo, double* hi);
double mpfrAtan2(double y, double x, bool up);  // atan2(y, x), not both 0
double mpfrPow(double x, double y, bool up);    // x^y, x >= 0

// Which residues mod 4 the integers j in [2 lo / pi, 2 hi / pi] take, found with MPFR at a
// precision that covers the arguments' magnitude (any finite lo <= hi). Sets residue[r] for every
// r = j mod 4 of such a j; may also set one for an integer within 2^-70 of the range (never
// misses one). Returns false, leaving residue unset, when the range holds four or more integers.
// sin has its maxima at j = 1 mod 4 and minima at j = 3 mod 4, cos at j = 0 and j = 2, tan its
// poles at odd j.
bool mpfrQuarterTurns(double lo, double hi, bool residue[4]);

}  // namespace sipline::taylor::detail
