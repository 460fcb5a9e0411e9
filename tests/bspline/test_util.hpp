// Test helpers of the bspline layer: an MPFR number, random splines, independent reference
// evaluations (naive Cox-de Boor in double and in MPFR).
#pragma once

#include <mpfr.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/bspline/bspline.hpp"

namespace sipline::test {

// A 256-bit MPFR number with value semantics (round to nearest).
class Mp {
 public:
  static constexpr mpfr_prec_t kPrecision = 256;
  Mp() { mpfr_init2(v_, kPrecision), mpfr_set_zero(v_, 1); }
  Mp(double d) { mpfr_init2(v_, kPrecision), mpfr_set_d(v_, d, MPFR_RNDN); }  // NOLINT
  Mp(const Mp& o) { mpfr_init2(v_, kPrecision), mpfr_set(v_, o.v_, MPFR_RNDN); }
  Mp& operator=(const Mp& o) {
    mpfr_set(v_, o.v_, MPFR_RNDN);
    return *this;
  }
  ~Mp() { mpfr_clear(v_); }
  mpfr_ptr get() { return v_; }
  mpfr_srcptr get() const { return v_; }
  double toDouble() const { return mpfr_get_d(v_, MPFR_RNDN); }
  long double toLongDouble() const { return mpfr_get_ld(v_, MPFR_RNDN); }

  friend Mp operator+(const Mp& a, const Mp& b) {
    Mp r;
    mpfr_add(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  friend Mp operator-(const Mp& a, const Mp& b) {
    Mp r;
    mpfr_sub(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  friend Mp operator*(const Mp& a, const Mp& b) {
    Mp r;
    mpfr_mul(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  friend Mp operator/(const Mp& a, const Mp& b) {
    Mp r;
    mpfr_div(r.v_, a.v_, b.v_, MPFR_RNDN);
    return r;
  }
  friend bool operator<(const Mp& a, const Mp& b) { return mpfr_less_p(a.v_, b.v_) != 0; }
  friend bool operator<=(const Mp& a, const Mp& b) { return mpfr_lessequal_p(a.v_, b.v_) != 0; }
  friend Mp sin(const Mp& a) {
    Mp r;
    mpfr_sin(r.v_, a.v_, MPFR_RNDN);
    return r;
  }
  friend Mp cos(const Mp& a) {
    Mp r;
    mpfr_cos(r.v_, a.v_, MPFR_RNDN);
    return r;
  }
  friend Mp exp(const Mp& a) {
    Mp r;
    mpfr_exp(r.v_, a.v_, MPFR_RNDN);
    return r;
  }

 private:
  mpfr_t v_;
};

// Is the (high-precision) value v inside the double interval [lo, hi]?
inline bool insideMp(const Mp& v, double lo, double hi) { return Mp(lo) <= v && v <= Mp(hi); }

// Random spline of order k with m control points and n joints; random non-uniform clamped knots
// (some interior knots repeated) when `uniform` is false.
inline BSpline randomSpline(std::mt19937& rng, int k, int m, int n, bool uniform) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), coord(-2.0, 2.0);
  Eigen::MatrixXd p(n, m);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < m; ++i) p(j, i) = coord(rng);
  if (uniform) return BSpline(k, p);
  std::vector<double> interior(static_cast<std::size_t>(m - k));
  for (auto& v : interior) v = 0.02 + 0.96 * unit(rng);
  std::sort(interior.begin(), interior.end());
  // Double a knot now and then (multiplicity 2 <= K - 1 keeps S continuous for K >= 3).
  for (std::size_t i = 1; i < interior.size(); ++i) {
    if (unit(rng) < 0.15 && k >= 3) {
      interior[i] = interior[i - 1];
      ++i;  // no triple knots
    }
  }
  Eigen::VectorXd knots(m + k);
  for (int i = 0; i < k; ++i) {
    knots[i] = 0.0;
    knots[m + i] = 1.0;
  }
  for (int i = 0; i < m - k; ++i) knots[k + i] = interior[static_cast<std::size_t>(i)];
  return BSpline(k, knots, p);
}

// Naive Cox-de Boor N_{i,k}(u) straight from the definition (0/0 := 0), with the last non-empty
// interval closed at u = 1.
template <class Real>
Real naiveBasis(const Eigen::VectorXd& kn, int i, int k, const Real& u, int last_span) {
  if (k == 1) {
    const bool inside = (Real(kn[i]) <= u && u < Real(kn[i + 1])) ||
                        (i == last_span && u <= Real(kn[i + 1]) && Real(kn[i]) <= u);
    return Real(inside ? 1.0 : 0.0);
  }
  Real r(0.0);
  const double d1 = kn[i + k - 1] - kn[i], d2 = kn[i + k] - kn[i + 1];
  if (d1 > 0.0) r = r + (u - Real(kn[i])) / Real(d1) * naiveBasis<Real>(kn, i, k - 1, u, last_span);
  if (d2 > 0.0)
    r = r + (Real(kn[i + k]) - u) / Real(d2) * naiveBasis<Real>(kn, i + 1, k - 1, u, last_span);
  return r;
}

// Index of the last non-empty knot interval.
inline int lastSpan(const BSpline& s) { return s.spanKnotIndex(s.numSpans() - 1); }

// d^d S / du^d of one joint at u in high precision: the derivative control points (differences
// in MPFR) and de Boor, as an independent implementation. u is the exact quotient t / T when
// given as an Mp.
inline Mp mpEvaluate(const BSpline& s, int joint, const Mp& u, int d) {
  const int k = s.order(), m = s.numControlPoints();
  const Eigen::VectorXd& kn = s.knots();
  std::vector<Mp> p(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i) p[static_cast<std::size_t>(i)] = Mp(s.controlPoints()(joint, i));
  if (d >= k) return Mp(0.0);
  // Difference levels over all control points.
  for (int l = 1; l <= d; ++l) {
    for (int i = 0; i < m - l; ++i) {
      const double du = kn[i + k] - kn[i + l];
      const auto ui = static_cast<std::size_t>(i);
      p[ui] = du > 0.0 ? Mp(static_cast<double>(k - l)) * (p[ui + 1] - p[ui]) /
                             (Mp(kn[i + k]) - Mp(kn[i + l]))
                       : Mp(0.0);
    }
  }
  // Naive basis of order k - d on knots u_{d..}.
  const int kd = k - d, md = m - d;
  Eigen::VectorXd knd = kn.segment(d, md + kd);
  int last = 0;
  for (int mu = kd - 1; mu <= md - 1; ++mu)
    if (knd[mu] < knd[mu + 1]) last = mu;
  Mp r(0.0);
  for (int i = 0; i < md; ++i) {
    // N_{i,kd} vanishes outside [u_i, u_{i+kd}]: skip the recursion there.
    if (u < Mp(knd[i]) || Mp(knd[i + kd]) < u) continue;
    r = r + p[static_cast<std::size_t>(i)] * naiveBasis<Mp>(knd, i, kd, u, last);
  }
  return r;
}

}  // namespace sipline::test
