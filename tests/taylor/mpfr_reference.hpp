// Test support for the taylor layer: 200-bit MPFR reference values, exact comparison of such a
// value with an Interval, random domains and sample points, and a counter of containment checks.
//
// The reference is independent of sipline's arithmetic: an Mp holds a real to 200 bits (GNU MPFR,
// round-to-nearest at every step), so for the functions and magnitudes used in these tests its
// error is ~1e-55 relative, far below the double ulps the enclosures are judged by. Comparisons
// with interval bounds are exact (mpfr_cmp_d).
#pragma once

#include <gtest/gtest.h>
#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <sipline/taylor.hpp>

namespace sipline::test {

inline constexpr mpfr_prec_t kPrecision = 200;

// A 200-bit MPFR real with value semantics and the operators generic test code needs.
class Mp {
 public:
  Mp() {
    mpfr_init2(v_, kPrecision);
    mpfr_set_zero(v_, 1);
  }
  Mp(double d) {  // NOLINT(google-explicit-constructor): exact, like a literal
    mpfr_init2(v_, kPrecision);
    mpfr_set_d(v_, d, MPFR_RNDN);
  }
  Mp(const Mp& o) {
    mpfr_init2(v_, kPrecision);
    mpfr_set(v_, o.v_, MPFR_RNDN);
  }
  Mp(Mp&& o) noexcept {
    mpfr_init2(v_, kPrecision);
    mpfr_swap(v_, o.v_);
  }
  Mp& operator=(const Mp& o) {
    if (this != &o) mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  Mp& operator=(Mp&& o) noexcept {
    mpfr_swap(v_, o.v_);
    return *this;
  }
  ~Mp() { mpfr_clear(v_); }

  mpfr_ptr get() noexcept { return v_; }
  mpfr_srcptr get() const noexcept { return v_; }
  double toDouble(mpfr_rnd_t rnd = MPFR_RNDN) const { return mpfr_get_d(v_, rnd); }
  bool isNan() const { return mpfr_nan_p(v_) != 0; }

  // r = f(a) or r = f(a, b) for an MPFR function with rounding argument.
  template <class F>
  static Mp apply(F f, const Mp& a) {
    Mp r;
    f(r.v_, a.v_, MPFR_RNDN);
    return r;
  }
  template <class F>
  static Mp apply(F f, const Mp& a, const Mp& b) {
    Mp r;
    f(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }

  Mp& operator+=(const Mp& y) {
    mpfr_add(v_, v_, y.v_, MPFR_RNDN);
    return *this;
  }
  Mp& operator-=(const Mp& y) {
    mpfr_sub(v_, v_, y.v_, MPFR_RNDN);
    return *this;
  }
  Mp& operator*=(const Mp& y) {
    mpfr_mul(v_, v_, y.v_, MPFR_RNDN);
    return *this;
  }
  Mp& operator/=(const Mp& y) {
    mpfr_div(v_, v_, y.v_, MPFR_RNDN);
    return *this;
  }

 private:
  mpfr_t v_;
};

inline Mp operator-(const Mp& x) { return Mp::apply(mpfr_neg, x); }
inline Mp operator+(Mp x, const Mp& y) { return x += y; }
inline Mp operator-(Mp x, const Mp& y) { return x -= y; }
inline Mp operator*(Mp x, const Mp& y) { return x *= y; }
inline Mp operator/(Mp x, const Mp& y) { return x /= y; }
inline Mp operator+(Mp x, double y) { return x += Mp(y); }
inline Mp operator+(double x, const Mp& y) { return Mp(x) += y; }
inline Mp operator-(Mp x, double y) { return x -= Mp(y); }
inline Mp operator-(double x, const Mp& y) { return Mp(x) -= y; }
inline Mp operator*(Mp x, double y) { return x *= Mp(y); }
inline Mp operator*(double x, const Mp& y) { return Mp(x) *= y; }
inline Mp operator/(Mp x, double y) { return x /= Mp(y); }
inline Mp operator/(double x, const Mp& y) { return Mp(x) /= y; }
inline bool operator<(const Mp& a, const Mp& b) { return mpfr_less_p(a.get(), b.get()) != 0; }
inline bool operator>(const Mp& a, const Mp& b) { return mpfr_greater_p(a.get(), b.get()) != 0; }
inline bool operator<=(const Mp& a, const Mp& b) { return mpfr_lessequal_p(a.get(), b.get()) != 0; }
inline bool operator>=(const Mp& a, const Mp& b) {
  return mpfr_greaterequal_p(a.get(), b.get()) != 0;
}

inline Mp sin(const Mp& x) { return Mp::apply(mpfr_sin, x); }
inline Mp cos(const Mp& x) { return Mp::apply(mpfr_cos, x); }
inline Mp tan(const Mp& x) { return Mp::apply(mpfr_tan, x); }
inline Mp exp(const Mp& x) { return Mp::apply(mpfr_exp, x); }
inline Mp log(const Mp& x) { return Mp::apply(mpfr_log, x); }
inline Mp sqrt(const Mp& x) { return Mp::apply(mpfr_sqrt, x); }
inline Mp atan(const Mp& x) { return Mp::apply(mpfr_atan, x); }
inline Mp asin(const Mp& x) { return Mp::apply(mpfr_asin, x); }
inline Mp acos(const Mp& x) { return Mp::apply(mpfr_acos, x); }
inline Mp sinh(const Mp& x) { return Mp::apply(mpfr_sinh, x); }
inline Mp cosh(const Mp& x) { return Mp::apply(mpfr_cosh, x); }
inline Mp tanh(const Mp& x) { return Mp::apply(mpfr_tanh, x); }
inline Mp atan2(const Mp& y, const Mp& x) { return Mp::apply(mpfr_atan2, y, x); }
inline Mp abs(const Mp& x) { return Mp::apply(mpfr_abs, x); }
inline Mp square(const Mp& x) { return Mp::apply(mpfr_sqr, x); }
inline Mp inv(const Mp& x) { return 1.0 / x; }
inline Mp pow(const Mp& x, int n) {
  Mp r;
  mpfr_pow_si(r.get(), x.get(), n, MPFR_RNDN);
  return r;
}
inline Mp mpPi() {
  Mp r;
  mpfr_const_pi(r.get(), MPFR_RNDN);
  return r;
}
inline Mp mpMin(const Mp& a, const Mp& b) { return a < b ? a : b; }
inline Mp mpMax(const Mp& a, const Mp& b) { return a > b ? a : b; }

inline std::string toString(const Mp& x) {
  char buf[128];
  mpfr_snprintf(buf, sizeof buf, "%.30Rg", x.get());
  return buf;
}

// Exact: lower(x) <= v <= upper(x).
inline bool inside(const Interval& x, const Mp& v) {
  if (v.isNan()) return false;
  return mpfr_cmp_d(v.get(), x.lower()) >= 0 && mpfr_cmp_d(v.get(), x.upper()) <= 0;
}

// Distance in ulps between the double d and the real v, counted on the double grid:
// 0 when d is v rounded either way, k when k doubles separate d from v.
inline double ulpsFrom(double d, const Mp& v) {
  const double below = v.toDouble(MPFR_RNDD), above = v.toDouble(MPFR_RNDU);
  const auto steps = [](double a, double b) {  // number of doubles from a up to b, a <= b
    double n = 0;
    while (a < b && n < 1e6) {
      a = std::nextafter(a, b);
      n += 1;
    }
    return n;
  };
  if (d <= below) return steps(d, below);
  if (d >= above) return steps(above, d);
  return 0;
}

// ---- random inputs ----

using Rng = std::mt19937_64;

inline double uniform(Rng& rng, double lo, double hi) {
  const double v = std::uniform_real_distribution<double>(lo, hi)(rng);
  return std::clamp(v, lo, hi);
}
// Log-uniform in [lo, hi], 0 < lo < hi.
inline double logUniform(Rng& rng, double lo, double hi) {
  return std::exp(uniform(rng, std::log(lo), std::log(hi)));
}
inline double randomSign(Rng& rng) { return (rng() & 1) != 0 ? 1.0 : -1.0; }

// n points of [lo, hi]: both endpoints, their neighbours inside, the midpoint, the rest uniform.
inline std::vector<double> samplePoints(Rng& rng, double lo, double hi, int n) {
  std::vector<double> t{lo, hi};
  if (lo < hi) {
    t.push_back(std::nextafter(lo, hi));
    t.push_back(std::nextafter(hi, lo));
    t.push_back(std::clamp(0.5 * lo + 0.5 * hi, lo, hi));
  }
  while (static_cast<int>(t.size()) < n) t.push_back(uniform(rng, lo, hi));
  t.resize(static_cast<std::size_t>(std::max(n, 2)));
  return t;
}

// The i-th of a sequence of points of the interval x that starts with its endpoints.
inline double pointOf(const Interval& x, int i, Rng& rng) {
  if (i % 8 == 0) return x.lower();
  if (i % 8 == 1) return x.upper();
  return uniform(rng, x.lower(), x.upper());
}

// A random time domain: narrow (width 1e-3..1e-1) or wide (width 1..4), lower end in [-3, 3]
// (occasionally shifted far, to exercise large centres).
enum class Width { narrow, wide };
inline Interval randomDomain(Rng& rng, Width w) {
  const double width = w == Width::narrow ? logUniform(rng, 1e-3, 1e-1) : uniform(rng, 1.0, 4.0);
  double t0 = uniform(rng, -3.0, 3.0);
  if (rng() % 8 == 0) t0 += randomSign(rng) * logUniform(rng, 10.0, 1e3);
  return {t0, t0 + width};
}

// ---- counting containment checks ----

// Number of points checked per remainder mode over the whole run, printed at exit.
struct Tally {
  std::map<std::string, long long> checked;
  static Tally& get() {
    static Tally t;
    return t;
  }
};

class TallyPrinter : public ::testing::Environment {
 public:
  void TearDown() override {
    for (const auto& [mode, n] : Tally::get().checked) {
      std::cout << "[ tally    ] " << mode << ": " << n << " sampled containment checks\n";
    }
    mpfr_free_cache();
  }
};

inline const char* modeName(RemainderMode m) {
  switch (m) {
    case RemainderMode::none:
      return "none";
    case RemainderMode::truncation:
      return "truncation";
    default:
      return "rigorous";
  }
}

// Counts checks of "the true value lies inside the enclosure" and reports the first misses
// with their inputs (the description is built only on a miss).
class Containment {
 public:
  // fail_on_miss: a miss is a test failure (rigorous mode); otherwise misses are only counted.
  explicit Containment(std::string mode, bool fail_on_miss = true)
      : mode_(std::move(mode)), fail_on_miss_(fail_on_miss) {}
  ~Containment() { Tally::get().checked[mode_] += checked_; }
  Containment(const Containment&) = delete;
  Containment& operator=(const Containment&) = delete;

  bool check(const Interval& enclosure, const Mp& truth, const std::function<std::string()>& what) {
    ++checked_;
    if (inside(enclosure, truth)) return true;
    ++misses_;
    if (fail_on_miss_ && misses_ <= 5) {
      ADD_FAILURE() << "containment miss: " << what() << "\n  enclosure "
                    << sipline::toString(enclosure) << "\n  true value " << toString(truth);
    }
    return false;
  }
  // The model's contract itself, without evaluate()'s rounding slack: f(t) - P(s(t)) in R, with
  // the residual computed in MPFR and a tolerance tol for the reference's own rounding.
  bool checkResidual(const Interval& remainder, const Mp& residual, const Mp& tol,
                     const std::function<std::string()>& what) {
    ++checked_;
    if (mpfr_cmp_d((residual + tol).get(), remainder.lower()) >= 0 &&
        mpfr_cmp_d((residual - tol).get(), remainder.upper()) <= 0) {
      return true;
    }
    ++misses_;
    if (fail_on_miss_ && misses_ <= 5) {
      ADD_FAILURE() << "residual outside the remainder: " << what() << "\n  remainder "
                    << sipline::toString(remainder)
                    << "\n  f(t) - P(s(t)) = " << toString(residual);
    }
    return false;
  }
  long long checked() const { return checked_; }
  long long misses() const { return misses_; }

 private:
  std::string mode_;
  bool fail_on_miss_;
  long long checked_ = 0, misses_ = 0;
};

// P(s(t)) of a Taylor model's own polynomial, s(t) = (t - c) / r exactly (to 200 bits); the
// constant coefficient for a model without domain. *scale receives sum |c_k|.
template <class TM>
Mp polynomialValue(const TM& m, double t, Mp* scale = nullptr) {
  const auto& c = m.coefficients();
  Mp v(0.0), a(0.0);
  if (!m.domain().isSet()) {
    v = Mp(c[0]);
    a = abs(v);
  } else {
    const Mp s = (Mp(t) - m.domain().center()) / m.domain().halfWidth();
    for (std::size_t k = c.size(); k-- > 0;) {
      v = v * s + Mp(c[k]);
      a += Mp(std::fabs(c[k]));
    }
  }
  if (scale != nullptr) *scale = a;
  return v;
}

// Checks f(t) in P(s(t)) + R exactly (Containment::checkResidual), with tolerance 2^-180 times
// the magnitudes involved.
template <class TM>
bool checkModelResidual(Containment& check, const TM& m, double t, const Mp& truth,
                        const std::function<std::string()>& what) {
  Mp scale;
  const Mp p = polynomialValue(m, t, &scale);
  Mp tol = (scale + abs(truth)) * 0x1p-180;
  return check.checkResidual(m.remainder(), truth - p, tol, what);
}

inline std::string describe(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace sipline::test
