// Python bindings of the bspline layer: BSpline (clamped, one row of control points per joint,
// normalised time u in [0, 1]) with de Boor evaluation on numpy arrays, derivative splines and
// time scaling, and span_models: q, q', q'' of every joint on a knot span as Taylor models.
#include <pybind11/stl.h>

#include <optional>
#include <sipline/bspline.hpp>

#include "bindings.hpp"

namespace sipline::python {

namespace {

// f(x) for a float, or row-stacked for an array of floats: (n,) or (len(x), n).
template <class F>
py::object mapPoints(const py::handle& x, const char* where, const char* name, F f) {
  if (py::isinstance<py::float_>(x) || py::isinstance<py::int_>(x)) {
    const double v = x.cast<double>();
    if (!std::isfinite(v)) {
      throw py::value_error(std::string(where) + ": " + name + " must be finite");
    }
    return toNumpy(Eigen::VectorXd(f(v)));
  }
  const Eigen::VectorXd xs = toVector(x, where, name);
  Eigen::MatrixXd out;
  for (Eigen::Index i = 0; i < xs.size(); ++i) {
    const Eigen::VectorXd y = f(xs[i]);
    if (i == 0) out.resize(xs.size(), y.size());
    out.row(i) = y.transpose();
  }
  if (xs.size() == 0) return toNumpy(Eigen::MatrixXd(0, 0));
  return toNumpy(out);
}

template <int N, RemainderMode M>
py::dict spanModelsAs(const BSpline& spline, int span, double duration,
                      const std::optional<Interval>& time) {
  SpanModels<N, M> s;
  {
    py::gil_scoped_release release;
    s = time ? spanModels<N, M>(spline, span, duration, *time)
             : spanModels<N, M>(spline, span, duration);
  }
  py::dict d;
  d["q"] = s.q;
  d["v"] = s.v;
  d["a"] = s.a;
  return d;
}

void checkSpan(const BSpline& spline, int span, double duration, const char* where) {
  if (span < 0 || span >= spline.numSpans()) {
    throw py::value_error(std::string(where) + ": span " + std::to_string(span) +
                          " out of range [0, " + std::to_string(spline.numSpans()) + ")");
  }
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw py::value_error(std::string(where) + ": duration must be positive and finite");
  }
}

// The BSpline class: construction, its shape and control points.
py::class_<BSpline> bindSplineClass(py::module_& m) {
  py::class_<BSpline> c(m, "BSpline",
                        "A clamped B-spline of order K on u in [0, 1]: one row of control points "
                        "per joint (joints x control points).");
  c.def(py::init([](int order, const ArrayLike& control_points, const ArrayLike& knots) {
          const Eigen::MatrixXd cp = toMatrix(control_points, "BSpline", "control_points");
          if (knots.is_none()) return BSpline(order, cp);
          return BSpline(order, toVector(knots, "BSpline", "knots"), cp);
        }),
        py::arg("order"), py::arg("control_points"), py::arg("knots") = py::none(),
        "Uniform clamped knots unless knots (size m + K, clamped on [0, 1]) are given.")
      .def_static(
          "uniform_knots",
          [](int order, int num_control_points) {
            if (order < 1 || num_control_points < order) {
              throw py::value_error(
                  "BSpline.uniform_knots: needs order >= 1 and "
                  "num_control_points >= order");
            }
            return toNumpy(BSpline::uniformKnots(order, num_control_points));
          },
          py::arg("order"), py::arg("num_control_points"),
          "The uniform clamped knot vector of this order with num_control_points control points "
          "(num_control_points + order knots on [0, 1]).")
      .def_property_readonly("order", &BSpline::order, "The order K (degree K - 1).")
      .def_property_readonly("degree", &BSpline::degree, "The degree K - 1.")
      .def_property_readonly("num_joints", &BSpline::numJoints,
                             "Rows of control points (one per joint).")
      .def_property_readonly("num_control_points", &BSpline::numControlPoints,
                             "Control points per joint.")
      .def_property_readonly("num_spans", &BSpline::numSpans, "Knot spans of non-zero length.")
      .def_property_readonly(
          "knots", [](const BSpline& s) { return toNumpy(s.knots()); }, "The knot vector in u.")
      .def_property(
          "control_points", [](const BSpline& s) { return toNumpy(s.controlPoints()); },
          [](BSpline& s, const ArrayLike& cp) {
            s.setControlPoints(toMatrix(cp, "BSpline.control_points", "control_points",
                                        s.numJoints(), s.numControlPoints()));
          },
          "Joints x control points; set a matrix of the same shape.");
  return c;
}

// BSpline: spans, evaluation, derivative.
void bindSplineEvaluation(py::class_<BSpline>& c) {
  c.def("span_parameter_interval", &BSpline::spanParameterInterval, py::arg("span"),
        "(u_start, u_end) of knot span `span` in normalised time [0, 1].")
      .def("span_time_interval", &BSpline::spanTimeInterval, py::arg("span"), py::arg("duration"),
           "(t_start, t_end) [s] of knot span `span` for a motion of this duration [s] (> 0).")
      .def(
          "find_span",
          [](const BSpline& s, double u) {
            if (!(u >= 0.0 && u <= 1.0)) {
              throw py::value_error("BSpline.find_span: u must lie in [0, 1], got " +
                                    std::to_string(u));
            }
            return s.findSpan(u);
          },
          py::arg("u"), "The knot span containing u in [0, 1] (u = 1: the last span).")
      .def(
          "evaluate",
          [](const BSpline& s, const ArrayLike& u, int derivative_order) {
            if (derivative_order < 0) {
              throw py::value_error("BSpline.evaluate: derivative_order must be >= 0");
            }
            return mapPoints(u, "BSpline.evaluate", "u", [&](double v) {
              if (!(v >= 0.0 && v <= 1.0)) {
                throw py::value_error("BSpline.evaluate: u must lie in [0, 1], got " +
                                      std::to_string(v));
              }
              return s.evaluate(v, derivative_order);
            });
          },
          py::arg("u"), py::arg("derivative_order") = 0,
          "d^d S / du^d at u (a float: shape (joints,); an array: (len(u), joints)).")
      .def(
          "evaluate_at_time",
          [](const BSpline& s, const ArrayLike& t, double duration, int derivative_order) {
            if (derivative_order < 0) {
              throw py::value_error("BSpline.evaluate_at_time: derivative_order must be >= 0");
            }
            return mapPoints(t, "BSpline.evaluate_at_time", "t", [&](double v) {
              return s.evaluateAtTime(v, duration, derivative_order);
            });
          },
          py::arg("t"), py::arg("duration"), py::arg("derivative_order") = 0,
          "The d-th time derivative of q(t) = S(t / T) at t in [0, T].")
      .def("derivative", &BSpline::derivative, "S' (order K - 1), per unit of u.")
      .def("__repr__", [](const BSpline& s) {
        return "<sipline.BSpline order " + std::to_string(s.order()) + ", " +
               std::to_string(s.numJoints()) + " joints x " + std::to_string(s.numControlPoints()) +
               " control points>";
      });
}

// span_models: q, q', q'' of a span as Taylor models.
void bindSpanModels(py::module_& m) {
  m.def(
      "span_models",
      [](const BSpline& spline, int span, double duration, std::optional<Interval> time, int order,
         const std::string& mode) {
        checkSpan(spline, span, duration, "span_models");
        if (order == 10 && mode == "rigorous") {
          return spanModelsAs<10, RemainderMode::rigorous>(spline, span, duration, time);
        }
        if (order == 5 && mode == "rigorous") {
          return spanModelsAs<5, RemainderMode::rigorous>(spline, span, duration, time);
        }
        if (order == 10 && mode == "truncation") {
          return spanModelsAs<10, RemainderMode::truncation>(spline, span, duration, time);
        }
        if (order == 5 && mode == "truncation") {
          return spanModelsAs<5, RemainderMode::truncation>(spline, span, duration, time);
        }
        if (order == 10 && mode == "none") {
          return spanModelsAs<10, RemainderMode::none>(spline, span, duration, time);
        }
        if (order == 5 && mode == "none") {
          return spanModelsAs<5, RemainderMode::none>(spline, span, duration, time);
        }
        throw py::value_error(
            "span_models: order must be 5 or 10 and mode one of rigorous, "
            "truncation, none; got order " +
            std::to_string(order) + ", mode '" + mode + "'");
      },
      py::arg("spline"), py::arg("span"), py::arg("duration"), py::arg("time") = py::none(),
      py::arg("order") = 10, py::arg("mode") = "rigorous",
      "q, q', q'' of every joint on knot span `span` of a motion of duration T (or on the "
      "sub-interval `time` of it) as Taylor models: a dict of lists 'q', 'v', 'a'.");
}

}  // namespace

void bindBSpline(py::module_& m) {
  py::class_<BSpline> c = bindSplineClass(m);
  bindSplineEvaluation(c);
  bindSpanModels(m);
}

}  // namespace sipline::python
