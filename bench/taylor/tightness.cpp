// Enclosure tightness of the taylor layer: for a small table of functions and domains, the
// overestimation width(enclosure) / width(true range) - 1 of
//   - the natural interval extension (the expression evaluated in Interval arithmetic),
//   - Taylor models of order 3, 5, 10 (rigorous) bounded with the cheap bound(),
//   - the same models' own tightness: the polynomial's range (dense sampling) plus remainder,
// so that the model and the bounder are judged apart. The true range comes from dense sampling
// of the function in 200-bit MPFR. Usage: taylor_tightness [samples]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include <sipline/taylor.hpp>

#include "mpfr_real.hpp"

namespace {

using sipline::Interval;
using sipline::bench::MpfrReal;

// Each test function, written once for any scalar type.
struct Function {
  std::string name;
  double center;  // domains of width w are [center - w/2, center + w/2]
  std::vector<std::pair<double, double>> extra_domains;  // canonical domains from the literature
  template <class S>
  using Fn = std::function<S(const S&)>;
  Fn<Interval> as_interval;
  Fn<sipline::TaylorModel<3>> as_tm3;
  Fn<sipline::TaylorModel<5>> as_tm5;
  Fn<sipline::TaylorModel<10>> as_tm10;
  Fn<MpfrReal> as_mpfr;
};

template <class G>
Function make(std::string name, double center, std::vector<std::pair<double, double>> extra, G g) {
  return {std::move(name), center, std::move(extra), g, g, g, g, g};
}

struct Range {
  double lo, hi;
  double width() const { return hi - lo; }
};

Range sampledTrueRange(const Function& f, double a, double b, int samples) {
  Range r{1e300, -1e300};
  for (int i = 0; i <= samples; ++i) {
    const double t = a + (b - a) * i / samples;
    const double v = f.as_mpfr(MpfrReal(t)).toDouble();
    r.lo = std::min(r.lo, v);
    r.hi = std::max(r.hi, v);
  }
  return r;
}

// The model's own enclosure: the polynomial's sampled range (long double Horner in s) plus R.
template <class TM>
Range modelRange(const TM& tm, int samples) {
  const auto& c = tm.coefficients();
  long double lo = 1e300L, hi = -1e300L;
  for (int i = 0; i <= samples; ++i) {
    const long double s = -1.0L + 2.0L * i / samples;
    long double v = 0.0L;
    for (int k = static_cast<int>(c.size()) - 1; k >= 0; --k) v = v * s + c[k];
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  return {static_cast<double>(lo + tm.remainder().lower()),
          static_cast<double>(hi + tm.remainder().upper())};
}

std::string overestimate(double enclosure_width, double true_width) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%10.2e", enclosure_width / true_width - 1.0);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  const int samples = argc > 1 ? std::atoi(argv[1]) : 20000;
  const std::vector<Function> table = {
      make("1 - x^4 + x^5 (Makino)", 0.5, {{0.0, 1.0}},
           [](const auto& x) { return 1.0 - pow(x, 4) + pow(x, 5); }),
      make("0.1x^3 - 0.5x^2 + 1", 3.0, {{0.0, 6.0}},
           [](const auto& x) { return 0.1 * pow(x, 3) - 0.5 * pow(x, 2) + 1.0; }),
      make("sin(3t) exp(t)", 1.0, {}, [](const auto& t) { return sin(3.0 * t) * exp(t); }),
      make("torque-like mix", 0.8, {},
           [](const auto& t) {
             // Products of joint-angle sines/cosines as in rigid-body dynamics.
             const auto q1 = 0.3 + 1.2 * t - 0.4 * t * t;
             const auto q2 = -0.5 + 0.8 * t;
             return 12.0 * sin(q1) * cos(q2) + 3.5 * cos(q1) * cos(q1) * sin(q2) -
                    2.0 * sin(q1 + q2);
           }),
  };

  std::printf(
      "Overestimation width(enclosure)/width(true range) - 1  (true range: %d-point MPFR "
      "sampling)\n",
      samples);
  std::printf("%-24s %-18s %11s | %10s | %10s %10s %10s | %10s %10s %10s\n", "function", "domain",
              "true width", "interval", "bound() 3", "bound() 5", "bound() 10", "model 3",
              "model 5", "model 10");
  for (const auto& f : table) {
    std::vector<std::pair<double, double>> domains = f.extra_domains;
    for (double w : {1.0, 0.1, 0.01}) {
      const std::pair<double, double> d(f.center - w / 2, f.center + w / 2);
      if (std::find(domains.begin(), domains.end(), d) == domains.end()) domains.push_back(d);
    }
    for (const auto& [a, b] : domains) {
      const Interval dom(a, b);
      const Range truth = sampledTrueRange(f, a, b, samples);
      const Interval nie = f.as_interval(dom);
      const auto tm3 = f.as_tm3(sipline::TaylorModel<3>::identity(dom));
      const auto tm5 = f.as_tm5(sipline::TaylorModel<5>::identity(dom));
      const auto tm10 = f.as_tm10(sipline::TaylorModel<10>::identity(dom));
      char domain[40];
      std::snprintf(domain, sizeof domain, "[%.4g, %.4g]", a, b);
      const double tw = truth.width();
      std::printf("%-24s %-18s %11.4e | %s | %s %s %s | %s %s %s\n", f.name.c_str(), domain, tw,
                  overestimate(width(nie), tw).c_str(), overestimate(width(bound(tm3)), tw).c_str(),
                  overestimate(width(bound(tm5)), tw).c_str(),
                  overestimate(width(bound(tm10)), tw).c_str(),
                  overestimate(modelRange(tm3, samples).width(), tw).c_str(),
                  overestimate(modelRange(tm5, samples).width(), tw).c_str(),
                  overestimate(modelRange(tm10, samples).width(), tw).c_str());
    }
  }
  std::printf(
      "\nbound() is the cheap Horner-like bound; the Bernstein bounder of the bspline layer "
      "tightens it.\n");
  return 0;
}
