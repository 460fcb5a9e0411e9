// Python bindings of the taylor layer (and the Bernstein bound of bspline): Interval and
// TaylorModel of orders 5 and 10 in the three remainder modes, as six classes
// TaylorModel{5,10}{,Truncation,None}; the pure-Python package adds the TaylorModel factory.
#include <pybind11/operators.h>
#include <pybind11/stl.h>

#include <sipline/bspline.hpp>
#include <sipline/sip/options.hpp>  // toString(RemainderMode)
#include <sipline/taylor.hpp>
#include <sstream>

#include "bindings.hpp"

namespace sipline::python {

namespace {

template <class T>
std::string text(const T& x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// A finite double for a time or constant argument (NaN or inf: ValueError naming it).
double finite(double v, const char* where) {
  if (!std::isfinite(v)) {
    throw py::value_error(std::string(where) + ": expected a finite number, got " +
                          std::to_string(v));
  }
  return v;
}

// Negation and the four operations of a scalar class with itself and with numbers (both sides).
template <class Class>
void bindNumberArithmetic(Class& c) {
  c.def(-py::self)
      .def(py::self + py::self)
      .def(py::self - py::self)
      .def(py::self * py::self)
      .def(py::self / py::self)
      .def(py::self + double())
      .def(py::self - double())
      .def(py::self * double())
      .def(py::self / double())
      .def(double() + py::self)
      .def(double() - py::self)
      .def(double() * py::self)
      .def(double() / py::self);
}

// Interval's comparisons, arithmetic with intervals and numbers (both sides), powers, abs and
// pickling.
void bindIntervalOperators(py::class_<Interval>& c) {
  c.def(py::self == py::self).def(py::self != py::self);
  bindNumberArithmetic(c);
  c.def(
       "__pow__", [](const Interval& x, int n) { return pow(x, n); }, py::is_operator())
      .def("__abs__", [](const Interval& x) { return abs(x); })
      .def(py::pickle(
          [](const Interval& x) { return py::make_tuple(x.lower(), x.upper()); },
          [](const py::tuple& t) { return Interval(t[0].cast<double>(), t[1].cast<double>()); }));
}

void bindInterval(py::module_& m) {
  py::class_<Interval> c(m, "Interval",
                         "A closed real interval [lower, upper] of doubles; every operation rounds "
                         "outward, so the result encloses every real result.");
  c.def(py::init<double>(), py::arg("value"),
        "The point interval [value, value] (NaN: ValueError).")
      .def(py::init<double, double>(), py::arg("lower"), py::arg("upper"),
           "[lower, upper]; lower > upper (empty) or a NaN bound: ValueError.")
      .def_static("whole", &Interval::whole, "(-inf, inf).")
      .def_property_readonly("lower", &Interval::lower, "The lower bound.")
      .def_property_readonly("upper", &Interval::upper, "The upper bound.")
      .def_property_readonly("mid", &Interval::mid, "The midpoint (rounded to nearest).")
      .def_property_readonly("rad", &Interval::rad, "The radius, rounded up.")
      .def_property_readonly(
          "width", [](const Interval& x) { return width(x); }, "upper - lower, rounded up")
      .def_property_readonly("mag", &Interval::mag, "max(|lower|, |upper|)")
      .def(
          "contains", [](const Interval& x, double v) { return contains(x, v); }, py::arg("value"))
      .def(
          "contains", [](const Interval& x, const Interval& y) { return contains(x, y); },
          py::arg("other"))
      .def(
          "contains_zero", [](const Interval& x) { return containsZero(x); },
          "Whether 0 lies in the interval.")
      .def(
          "hull", [](const Interval& a, const Interval& b) { return hull(a, b); }, py::arg("other"),
          "The smallest interval holding both.")
      .def(
          "intersect", [](const Interval& a, const Interval& b) { return intersect(a, b); },
          py::arg("other"), "The common part; disjoint intervals: ValueError.")
      .def(
          "to_numpy",
          [](const Interval& x) {
            py::array_t<double> a(2);
            a.mutable_at(0) = x.lower();
            a.mutable_at(1) = x.upper();
            return a;
          },
          "array([lower, upper])")
      .def("__iter__",
           [](const Interval& x) { return py::iter(py::make_tuple(x.lower(), x.upper())); })
      .def("__repr__", [](const Interval& x) { return "Interval" + text(x); })
      .def("__str__", [](const Interval& x) { return text(x); });
  bindIntervalOperators(c);
  py::implicitly_convertible<double, Interval>();
  py::implicitly_convertible<int, Interval>();
  m.def("pi", &pi, "An enclosure of pi.");
  m.def(
      "hull", [](const Interval& a, const Interval& b) { return hull(a, b); },
      "The smallest interval holding both arguments.");
}

// TaylorModel<N, M>: construction, coefficients, remainder, domain.
template <int N, RemainderMode M>
py::class_<TaylorModel<N, M>> bindModelClass(py::module_& m, const char* name) {
  using TM = TaylorModel<N, M>;
  using Coefficients = typename TM::Coefficients;
  py::class_<TM> c(m, name);
  c.doc() = std::string("Univariate Taylor model of order ") + std::to_string(N) +
            ", remainder mode " + sip::toString(M) +
            ": a polynomial in s = (t - c) / r on the time domain plus an interval remainder.";
  c.attr("order") = N;
  c.attr("mode") = sip::toString(M);
  c.def(py::init<double>(), py::arg("value"), "A constant without domain.")
      .def(py::init<const Interval&>(), py::arg("value"))
      .def(py::init([name](const ArrayLike& coefficients, const Interval& remainder,
                           const Interval& domain) {
             const Eigen::VectorXd v = toVector(coefficients, name, "coefficients", N + 1);
             Coefficients cs{};
             for (int k = 0; k <= N; ++k) cs[static_cast<std::size_t>(k)] = v[k];
             return TM(cs, remainder, TimeDomain(domain));
           }),
           py::arg("coefficients"), py::arg("remainder"), py::arg("domain"),
           "From the coefficients in s (shape (order + 1,)), a remainder and the domain [t0, t1].")
      .def_static("identity", &TM::identity, py::arg("domain"), "t itself on the domain [t0, t1].")
      .def_static(
          "constant",
          [](double v, const Interval& domain) {
            return TM::constant(finite(v, "constant"), domain);
          },
          py::arg("value"), py::arg("domain"), "The constant `value` on the domain [t0, t1].")
      .def_property_readonly(
          "coefficients",
          [](const TM& x) {
            py::array_t<double> a(N + 1);
            for (int k = 0; k <= N; ++k) a.mutable_at(k) = x.coefficient(k);
            return a;
          },
          "The coefficients of s^0 .. s^order, a new array.")
      .def_property_readonly("remainder", &TM::remainder,
                             "The interval remainder: the model is polynomial + remainder.")
      .def_property_readonly(
          "domain",
          [](const TM& x) -> py::object {
            if (!x.domain().isSet()) return py::none();
            return py::cast(x.domain().interval());
          },
          "The time domain [t0, t1], or None for a constant without one.");
  return c;
}

// TaylorModel<N, M>: bounds, evaluation, integral, derivative.
template <int N, RemainderMode M>
void bindModelQueries(py::class_<TaylorModel<N, M>>& c) {
  using TM = TaylorModel<N, M>;
  c.def("bound", &TM::bound, "A cheap rigorous bound of the model over its domain.")
      .def("polynomial_bound", &TM::polynomialBound,
           "A cheap rigorous range of the polynomial part alone over the domain (no remainder).")
      .def(
          "bernstein_bound",
          [](const TM& x, int depth) {
            py::gil_scoped_release release;
            return bernsteinBound(x, depth);
          },
          py::arg("depth") = 0,
          "Range from the Bernstein coefficients after `depth` (0..24) de Casteljau rounds.")
      .def(
          "bernstein_coefficients",
          [](const TM& x) {
            const auto b = bernsteinCoefficients(x);
            py::array_t<double> lo(N + 1), hi(N + 1);
            for (int j = 0; j <= N; ++j) {
              const Interval cj = b.coefficient(j);
              lo.mutable_at(j) = cj.lower();
              hi.mutable_at(j) = cj.upper();
            }
            return py::make_tuple(lo, hi);
          },
          "Enclosures of the exact Bernstein coefficients (lower, upper arrays); the remainder "
          "is not in them.")
      .def(
          "evaluate", [](const TM& x, double t) { return x.evaluate(finite(t, "evaluate")); },
          py::arg("t"), "Enclosure of f(t); t must lie in the domain.")
      .def(
          "evaluate",
          [](const TM& x, const py::array_t<double, py::array::forcecast>& ts) {
            const Eigen::VectorXd t = toVector(ts, "evaluate", "t");
            py::array_t<double> out({t.size(), Eigen::Index{2}});
            auto w = out.mutable_unchecked<2>();
            for (Eigen::Index i = 0; i < t.size(); ++i) {
              const Interval v = x.evaluate(t[i]);
              w(i, 0) = v.lower();
              w(i, 1) = v.upper();
            }
            return out;
          },
          py::arg("t"), "Enclosures at many instants: an array of shape (len(t), 2).")
      .def("integral", &TM::integral,
           "An enclosure of the model's integral over its whole domain (needs a domain).")
      .def("derivative", &TM::derivative,
           "d/dt of the polynomial part, a model of the same order. It does not enclose f' (a "
           "remainder says nothing of a derivative): its remainder is the differentiation's "
           "rounding only.")
      .def("__repr__", [](const TM& x) { return text(x); });
}

// TaylorModel<N, M>: arithmetic with models, numbers and Intervals.
template <int N, RemainderMode M>
void bindModelArithmetic(py::class_<TaylorModel<N, M>>& c) {
  using TM = TaylorModel<N, M>;
  bindNumberArithmetic(c);
  c.def(py::self + Interval())
      .def(py::self - Interval())
      .def(py::self * Interval())
      .def(py::self / Interval())
      .def(Interval() + py::self)
      .def(Interval() - py::self)
      .def(Interval() * py::self)
      .def(Interval() / py::self)
      .def(
          "__pow__", [](const TM& x, int n) { return pow(x, n); }, py::is_operator());
}

template <int N, RemainderMode M>
void bindTaylorModel(py::module_& m, const char* name) {
  using TM = TaylorModel<N, M>;
  py::class_<TM> c = bindModelClass<N, M>(m, name);
  bindModelQueries<N, M>(c);
  bindModelArithmetic<N, M>(c);

  m.def("sin", [](const TM& x) { return sin(x); });
  m.def("cos", [](const TM& x) { return cos(x); });
  m.def("exp", [](const TM& x) { return exp(x); });
  m.def("log", [](const TM& x) { return log(x); });
  m.def("sqrt", [](const TM& x) { return sqrt(x); });
  m.def("inv", [](const TM& x) { return inv(x); });
  m.def("square", [](const TM& x) { return square(x); });
  m.def("pow", [](const TM& x, int n) { return pow(x, n); });
  m.def("bound", [](const TM& x) { return x.bound(); });
  m.def(
      "bernstein_bound",
      [](const TM& x, int depth) {
        py::gil_scoped_release release;
        return bernsteinBound(x, depth);
      },
      py::arg("model"), py::arg("depth") = 0);
}

}  // namespace

void bindTaylor(py::module_& m) {
  bindInterval(m);
  // Taylor models first: the functions below try them before the Interval overloads (a float
  // converts to an Interval implicitly, never to a model).
  bindTaylorModel<5, RemainderMode::rigorous>(m, "TaylorModel5");
  bindTaylorModel<10, RemainderMode::rigorous>(m, "TaylorModel10");
  bindTaylorModel<5, RemainderMode::truncation>(m, "TaylorModel5Truncation");
  bindTaylorModel<10, RemainderMode::truncation>(m, "TaylorModel10Truncation");
  bindTaylorModel<5, RemainderMode::none>(m, "TaylorModel5None");
  bindTaylorModel<10, RemainderMode::none>(m, "TaylorModel10None");

  m.def("sin", [](const Interval& x) { return sin(x); });
  m.def("cos", [](const Interval& x) { return cos(x); });
  m.def(
      "tan", [](const Interval& x) { return tan(x); }, "Rigorous enclosure of tan.");
  m.def("exp", [](const Interval& x) { return exp(x); });
  m.def("log", [](const Interval& x) { return log(x); });
  m.def("sqrt", [](const Interval& x) { return sqrt(x); });
  m.def("inv", [](const Interval& x) { return inv(x); });
  m.def("square", [](const Interval& x) { return square(x); });
  m.def("pow", [](const Interval& x, int n) { return pow(x, n); });
  m.def(
      "abs", [](const Interval& x) { return abs(x); }, "Rigorous enclosure of |x|.");
  m.def(
      "atan", [](const Interval& x) { return atan(x); }, "Rigorous enclosure of atan.");
  m.def(
      "asin", [](const Interval& x) { return asin(x); }, "Rigorous enclosure of asin.");
  m.def(
      "acos", [](const Interval& x) { return acos(x); }, "Rigorous enclosure of acos.");
  m.def(
      "sinh", [](const Interval& x) { return sinh(x); }, "Rigorous enclosure of sinh.");
  m.def(
      "cosh", [](const Interval& x) { return cosh(x); }, "Rigorous enclosure of cosh.");
  m.def(
      "tanh", [](const Interval& x) { return tanh(x); }, "Rigorous enclosure of tanh.");
}

}  // namespace sipline::python
