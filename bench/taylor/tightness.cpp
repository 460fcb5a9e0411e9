// Enclosure tightness of the taylor layer: for a small table of functions and domains, the
// overestimation width(enclosure) / width(true range) - 1 of
//   - the natural interval extension (the expression evaluated in Interval arithmetic),
//   - Taylor models of order 3, 5, 10 (rigorous) bounded with the cheap bound(),
//   - the same models' own tightness: the polynomial's range (dense sampling) plus remainder,
// so that the model and the bounder are judged apart. The true range comes from dense sampling
// of the function in 200-bit MPFR. Usage: taylor_tightness [samples]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <optional>
#include <stdexcept>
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

// A model, or nothing when an intrinsic refused its argument's range (std::domain_error).
template <class TM, class F>
std::optional<TM> tryModel(const F& f, const Interval& dom) {
  try {
    return f(TM::identity(dom));
  } catch (const std::domain_error&) {
    return std::nullopt;
  }
}
template <class TM>
std::string cheapColumn(const std::optional<TM>& m, double tw) {
  return m ? overestimate(width(bound(*m)), tw) : std::string("   refused");
}
template <class TM>
std::string modelColumn(const std::optional<TM>& m, int samples, double tw) {
  return m ? overestimate(modelRange(*m, samples).width(), tw) : std::string("   refused");
}

// ---- two variables: the intrinsics on wide boxes (issue 30) ----
// 54 boxes: centres {-1, 0, 1}^2, widths {0.5, 1, 2, 3, 4, 6}. Per function and order: how many
// boxes an intrinsic refuses, and over the others the median and worst of the model's own width
// (the polynomial's range on a 101 x 101 grid in long double, plus the remainder) over the
// function's (a 201 x 201 long double grid).
template <class TM>
double modelWidthN(const TM& m) {
  long double lo = 1e300L, hi = -1e300L;
  for (int i = 0; i <= 100; ++i) {
    for (int j = 0; j <= 100; ++j) {
      const long double s[2] = {-1.0L + i / 50.0L, -1.0L + j / 50.0L};
      long double v = 0.0L;
      for (int k = 0; k < TM::kSize; ++k) {
        long double term = m.coefficients()[static_cast<std::size_t>(k)];
        const auto& e = TM::exponents(k);
        for (int a = 0; a < 2; ++a)
          for (int p = 0; p < e[static_cast<std::size_t>(a)]; ++p) term *= s[a];
        v += term;
      }
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  return static_cast<double>(hi - lo) + width(m.remainder());
}

struct Function2 {
  std::string name;
  std::function<long double(long double, long double)> truth;
  std::function<sipline::TaylorModelN<5, 2>(const sipline::TaylorModelN<5, 2>&,
                                            const sipline::TaylorModelN<5, 2>&)>
      tm5;
  std::function<sipline::TaylorModelN<10, 2>(const sipline::TaylorModelN<10, 2>&,
                                             const sipline::TaylorModelN<10, 2>&)>
      tm10;
};
template <class G, class T>
Function2 make2(std::string name, G g, T truth) {
  return {std::move(name), truth, g, g};
}

template <class TM, class F>
std::string wideBoxColumn(const F& f, const Function2& fn) {
  int refused = 0;
  std::vector<double> ratios;
  for (double cx : {-1.0, 0.0, 1.0}) {
    for (double cy : {-1.0, 0.0, 1.0}) {
      for (double w : {0.5, 1.0, 2.0, 3.0, 4.0, 6.0}) {
        const sipline::BoxDomain<2> box(
            {Interval(cx - w / 2, cx + w / 2), Interval(cy - w / 2, cy + w / 2)});
        long double lo = 1e300L, hi = -1e300L;
        for (int i = 0; i <= 200; ++i) {
          for (int j = 0; j <= 200; ++j) {
            const long double v =
                fn.truth(cx - w / 2 + w * i / 200.0L, cy - w / 2 + w * j / 200.0L);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
          }
        }
        try {
          const TM m = f(TM::variable(0, box), TM::variable(1, box));
          ratios.push_back(modelWidthN(m) / static_cast<double>(hi - lo));
        } catch (const std::domain_error&) {
          ++refused;
        }
      }
    }
  }
  char buf[96];
  if (ratios.empty()) {
    std::snprintf(buf, sizeof buf, "%2d refused", refused);
  } else {
    std::sort(ratios.begin(), ratios.end());
    std::snprintf(buf, sizeof buf, "%2d refused, median %9.3g, worst %9.3g", refused,
                  ratios[ratios.size() / 2], ratios.back());
  }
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
      // Wide domains, where the cheap bound of the intrinsic's argument fails (issue 30).
      make("inv(1 + t^2)", 0.5, {{-1.0, 1.0}, {-2.0, 2.0}, {-4.0, 4.0}},
           [](const auto& t) { return inv(1.0 + square(t)); }),
      make("sqrt(1 + t^2)", 0.5, {{-1.0, 1.0}, {-2.0, 2.0}, {-4.0, 4.0}},
           [](const auto& t) { return sqrt(1.0 + square(t)); }),
      make("sqrt(2 + sin t cos 2t)", 0.3, {{-1.0, 1.0}, {-2.0, 2.0}, {-4.0, 4.0}},
           [](const auto& t) { return sqrt(2.0 + sin(t) * cos(2.0 * t)); }),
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
      const auto tm3 = tryModel<sipline::TaylorModel<3>>(f.as_tm3, dom);
      const auto tm5 = tryModel<sipline::TaylorModel<5>>(f.as_tm5, dom);
      const auto tm10 = tryModel<sipline::TaylorModel<10>>(f.as_tm10, dom);
      char domain[40];
      std::snprintf(domain, sizeof domain, "[%.4g, %.4g]", a, b);
      const double tw = truth.width();
      std::printf("%-24s %-18s %11.4e | %s | %s %s %s | %s %s %s\n", f.name.c_str(), domain, tw,
                  overestimate(width(nie), tw).c_str(), cheapColumn(tm3, tw).c_str(),
                  cheapColumn(tm5, tw).c_str(), cheapColumn(tm10, tw).c_str(),
                  modelColumn(tm3, samples, tw).c_str(), modelColumn(tm5, samples, tw).c_str(),
                  modelColumn(tm10, samples, tw).c_str());
    }
  }
  std::printf(
      "\nbound() is the cheap Horner-like bound; the Bernstein bounder of the bspline layer "
      "tightens it.\n");

  std::printf(
      "\nTwo variables, 54 boxes (centres {-1, 0, 1}^2, widths 0.5..6): boxes refused, and "
      "width(model: grid range of P + R) / width(true range) over the others\n");
  std::printf("%-24s | %-46s | %-46s\n", "function", "TaylorModelN<5, 2>", "TaylorModelN<10, 2>");
  const std::vector<Function2> table2 = {
      make2(
          "inv(1 + x^2 + y^2)",
          [](const auto& x, const auto& y) { return inv(1.0 + square(x) + square(y)); },
          [](long double x, long double y) { return 1.0L / (1.0L + x * x + y * y); }),
      make2(
          "sqrt(1 + x^2 + y^2)",
          [](const auto& x, const auto& y) { return sqrt(1.0 + square(x) + square(y)); },
          [](long double x, long double y) { return std::sqrt(1.0L + x * x + y * y); }),
      make2(
          "sqrt(2 + sin x cos y)",
          [](const auto& x, const auto& y) { return sqrt(2.0 + sin(x) * cos(y)); },
          [](long double x, long double y) { return std::sqrt(2.0L + std::sin(x) * std::cos(y)); }),
  };
  for (const auto& f : table2) {
    std::printf("%-24s | %-46s | %-46s\n", f.name.c_str(),
                wideBoxColumn<sipline::TaylorModelN<5, 2>>(f.tm5, f).c_str(),
                wideBoxColumn<sipline::TaylorModelN<10, 2>>(f.tm10, f).c_str());
  }
  return 0;
}
