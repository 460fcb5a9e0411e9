// sipline elementary-function backends: who computes the bounds of Interval's sin, cos, exp, ...
//
// Two backends compute the same enclosures (every function of interval.hpp that is not an IEEE
// basic operation: sqrt, exp, log, sin, cos, tan, atan, atan2, asin, acos, sinh, cosh, tanh,
// pow(x, y)), and with them every Taylor-model intrinsic, whose series coefficients and Lagrange
// terms are Interval functions:
//   libm_4ulp  the fast default: glibc's result at each bound, moved rounding::kLibmUlps ulps
//              outward. Rigorous on the word of glibc's documented error bounds (at most 1-2 ulp
//              on x86-64), not on a proof.
//   mpfr       GNU MPFR at 53 bits with directed rounding (MPFR_RNDD for a lower bound, MPFR_RNDU
//              for an upper bound): each bound is the correctly rounded, outward-directed value
//              of the exact function, for any argument (MPFR reduces huge trigonometric arguments
//              exactly). Rests on no unproven error bound; about 10-50 times slower per call.
// The monotonic pieces, extremum locations and clamps are the same proven logic in both.
//
// The backend is chosen per thread: a thread starts with libm_4ulp, and a
// ScopedElementaryBackend switches its own thread for the guard's lifetime. Work handed to other
// threads (a thread pool, std::thread) runs with those threads' backend: set a guard inside each
// task that must use MPFR.
#pragma once

namespace sipline {

enum class ElementaryBackend {
  libm_4ulp,  // libm widened by rounding::kLibmUlps ulps (the default)
  mpfr,       // MPFR, correctly rounded with directed rounding
};

// The backend the calling thread uses now.
ElementaryBackend elementaryBackend() noexcept;

// The name a certificate records: "libm+4ulp" or "mpfr".
const char* elementaryBackendName(ElementaryBackend backend) noexcept;
// The name of the calling thread's backend: elementaryBackendName(elementaryBackend()).
const char* elementaryBackendName() noexcept;

// RAII: the calling thread uses `backend` until the guard is destroyed, then the previous one.
// Guards nest; each must be destroyed on the thread that made it.
class ScopedElementaryBackend {
 public:
  explicit ScopedElementaryBackend(ElementaryBackend backend) noexcept;
  ~ScopedElementaryBackend();
  ScopedElementaryBackend(const ScopedElementaryBackend&) = delete;
  ScopedElementaryBackend& operator=(const ScopedElementaryBackend&) = delete;

 private:
  ElementaryBackend previous_;
};

}  // namespace sipline
