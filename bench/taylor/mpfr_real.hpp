// A minimal RAII MPFR number (200 bits) with the operations the tightness tables need: the
// reference "true" values that enclosures are judged against.
#pragma once

#include <mpfr.h>

namespace sipline::bench {

class MpfrReal {
 public:
  static constexpr mpfr_prec_t kBits = 200;
  MpfrReal() {
    mpfr_init2(v_, kBits);
    mpfr_set_d(v_, 0.0, MPFR_RNDN);
  }
  MpfrReal(double d) {
    mpfr_init2(v_, kBits);
    mpfr_set_d(v_, d, MPFR_RNDN);
  }  // NOLINT
  MpfrReal(const MpfrReal& o) {
    mpfr_init2(v_, kBits);
    mpfr_set(v_, o.v_, MPFR_RNDN);
  }
  MpfrReal& operator=(const MpfrReal& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  ~MpfrReal() { mpfr_clear(v_); }
  double toDouble() const { return mpfr_get_d(v_, MPFR_RNDN); }

  friend MpfrReal operator+(const MpfrReal& a, const MpfrReal& b) { return apply(mpfr_add, a, b); }
  friend MpfrReal operator-(const MpfrReal& a, const MpfrReal& b) { return apply(mpfr_sub, a, b); }
  friend MpfrReal operator*(const MpfrReal& a, const MpfrReal& b) { return apply(mpfr_mul, a, b); }
  friend MpfrReal operator/(const MpfrReal& a, const MpfrReal& b) { return apply(mpfr_div, a, b); }
  friend MpfrReal operator-(const MpfrReal& a) {
    MpfrReal r;
    mpfr_neg(r.v_, a.v_, MPFR_RNDN);
    return r;
  }
  friend MpfrReal sin(const MpfrReal& a) { return apply(mpfr_sin, a); }
  friend MpfrReal cos(const MpfrReal& a) { return apply(mpfr_cos, a); }
  friend MpfrReal exp(const MpfrReal& a) { return apply(mpfr_exp, a); }
  friend MpfrReal sqrt(const MpfrReal& a) { return apply(mpfr_sqrt, a); }
  friend MpfrReal inv(const MpfrReal& a) { return MpfrReal(1.0) / a; }
  friend MpfrReal square(const MpfrReal& a) { return a * a; }
  friend MpfrReal pow(const MpfrReal& a, int n) {
    MpfrReal r;
    mpfr_pow_si(r.v_, a.v_, n, MPFR_RNDN);
    return r;
  }

 private:
  template <class F>
  static MpfrReal apply(F f, const MpfrReal& a, const MpfrReal& b) {
    MpfrReal r;
    f(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  template <class F>
  static MpfrReal apply(F f, const MpfrReal& a) {
    MpfrReal r;
    f(r.v_, a.v_, MPFR_RNDN);
    return r;
  }
  mpfr_t v_;
};

}  // namespace sipline::bench
