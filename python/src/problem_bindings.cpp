// Python bindings of sip::Problem: reading a problem (file or text), its shape (joints, spline,
// rows, uncertain parameters), the motion of a decision vector and the extra contacts. Pickling,
// dicts and typed edits are in sipline/_travel.py, over `text`, `source` and `base_dir`.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <sipline/sip/options.hpp>

#include "sip_bindings.hpp"

namespace sipline::python {

namespace {

using sip::Problem;
using ProblemClass = py::class_<Problem, std::shared_ptr<Problem>>;

constexpr const char* kWrenchComponent[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

void bindReading(ProblemClass& p) {
  p.def_static(
       "load",
       [](const std::filesystem::path& path) {
         return std::make_shared<Problem>(Problem::load(path.string()));
       },
       py::arg("path"), "Reads a YAML problem file; bad input: ValueError naming file, line, key.")
      .def_static(
          "from_yaml",
          [](const std::string& text, const std::string& source, const std::string& base_dir) {
            return std::make_shared<Problem>(sip::parseProblem(text, source, base_dir));
          },
          py::arg("text"), py::arg("source") = "<string>", py::arg("base_dir") = ".",
          "From problem text; `source` names it in messages, relative paths resolve against "
          "base_dir.")
      .def_property_readonly(
          "source", [](const Problem& pr) { return pr.spec().source; },
          "The file it was read from, or the name given to from_yaml.")
      .def_property_readonly(
          "text", [](const Problem& pr) { return pr.spec().text; },
          "The problem text as read (what the hash covers, with the URDF).")
      .def_property_readonly(
          "base_dir", [](const Problem& pr) { return pr.spec().base_dir; },
          "The folder its relative paths resolve against.")
      .def_property_readonly("hash", &Problem::hash,
                             "SHA-256 of the problem text and the URDF (solution files name it).")
      .def_property_readonly(
          "model",
          [](const Problem& pr) {
            const sip::RobotSpec& r = pr.spec().robot;
            return modelObject(pr.model(), r.urdf, r.free_base ? r.base_link : r.root_link,
                               r.free_base);
          },
          "A copy of the problem's model (its robot.frames included): frames added to it do not "
          "change the problem (declare them under robot.frames).")
      .def(
          "plan_options", [](const Problem& pr) { return pr.spec().plan; },
          "The options of the problem file's evaluation and solver sections.")
      .def_property_readonly(
          "certification",
          [](const Problem& pr) {
            py::dict d;
            d["order"] = pr.spec().certify.taylor_order;
            d["max_depth"] = pr.spec().certify.max_depth;
            return d;
          },
          "The certification section: {'order', 'max_depth'}.");
}

py::list rowList(const Problem& pr) {
  py::list l;
  for (const auto& r : pr.rows()) {
    py::dict d;
    d["name"] = r.name;
    d["type"] = sip::toString(r.type);
    d["lo"] = r.lo;
    d["hi"] = r.hi;
    l.append(d);
  }
  return l;
}

py::list uncertainList(const Problem& pr) {
  py::list l;
  for (const auto& u : pr.uncertainParameters()) {
    py::dict d;
    d["name"] = u.name;
    d["range"] = py::make_tuple(u.lo, u.hi);
    d["nominal"] = u.nominal;
    l.append(d);
  }
  return l;
}

void bindShape(ProblemClass& p) {
  p.def_property_readonly("num_joints", &Problem::numJoints, "Joints of the robot (nv).")
      .def_property_readonly(
          "joint_names", [](const Problem& pr) { return pr.model().jointNames(); },
          "The joints, in the order of q and of the control points' rows.")
      .def_property_readonly("spline_order", &Problem::splineOrder,
                             "The B-splines' order K (degree K - 1).")
      .def_property_readonly("num_control_points", &Problem::numControlPoints,
                             "Control points per joint.")
      .def_property_readonly("num_spans", &Problem::numSpans, "Knot spans of the splines.")
      .def_property_readonly("num_intervals", &Problem::numIntervals,
                             "Evaluation intervals (knot spans times subdivisions).")
      .def_property_readonly("num_parameters", &Problem::numParameters,
                             "Size of the decision vector x (free control points, then T).")
      .def_property_readonly(
          "knots", [](const Problem& pr) { return toNumpy(pr.knots()); }, "Knot vector in u.")
      .def_property_readonly("rows", &rowList,
                             "The continuous constraint rows: name, type, bounds [lo, hi].")
      .def_property_readonly(
          "uncertain_parameters", &uncertainList,
          "The model parameters with a range (key uncertain): name, range (lo, hi), nominal.")
      .def_property_readonly("num_corners", &Problem::numCorners,
                             "Corners of the uncertain parameters' box (1 without any).")
      .def_property_readonly(
          "instant_rows",
          [](const Problem& pr) {
            std::vector<std::string> names;
            for (const auto& r : pr.instantRows()) names.push_back(r.name);
            return names;
          },
          "Names of the rows that hold at chosen instants.")
      .def("__repr__", [](const Problem& pr) {
        return "<sipline.Problem '" + pr.spec().source + "': " + std::to_string(pr.numJoints()) +
               " joints, " + std::to_string(pr.numIntervals()) + " intervals, " +
               std::to_string(pr.rows().size()) + " rows>";
      });
}

py::array_t<double> intervalTimes(const Problem& pr, const ArrayLike& x) {
  const double T = pr.duration(decision(pr, x, "Problem.interval_times"));
  Eigen::MatrixXd t(pr.numIntervals(), 2);
  for (int i = 0; i < pr.numIntervals(); ++i) {
    const auto [ua, ub] = pr.intervalParameter(i);
    t(i, 0) = ua * T;
    t(i, 1) = ub * T;
  }
  return toNumpy(t);
}

Eigen::VectorXd decisionVector(const Problem& pr, const ArrayLike& control_points,
                               double duration) {
  const Eigen::MatrixXd cp = toMatrix(control_points, "Problem.decision_vector", "control_points",
                                      pr.numJoints(), pr.numControlPoints());
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw py::value_error("Problem.decision_vector: duration must be positive and finite");
  }
  return pr.decisionVector(cp, duration);
}

void bindMotion(ProblemClass& p) {
  p.def("interval_times", &intervalTimes, py::arg("x"),
        "The time box [t0, t1] [s] of every evaluation interval, (intervals, 2).")
      .def(
          "spline",
          [](const Problem& pr, const ArrayLike& x) {
            return pr.spline(decision(pr, x, "Problem.spline"));
          },
          py::arg("x"), "The joint trajectories of x as a BSpline (u = t / T).")
      .def(
          "initial_guess", [](const Problem& pr) { return toNumpy(pr.initialGuess()); },
          "The planner's starting point x0 (T = duration.initial).")
      .def(
          "lower_bounds", [](const Problem& pr) { return toNumpy(pr.lowerBounds()); },
          "Lower bounds of x.")
      .def(
          "upper_bounds", [](const Problem& pr) { return toNumpy(pr.upperBounds()); },
          "Upper bounds of x.")
      .def(
          "control_points",
          [](const Problem& pr, const ArrayLike& x) {
            return toNumpy(pr.controlPoints(decision(pr, x, "Problem.control_points")));
          },
          py::arg("x"), "The control points (joints x control points) of a decision vector.")
      .def(
          "duration",
          [](const Problem& pr, const ArrayLike& x) {
            return pr.duration(decision(pr, x, "Problem.duration"));
          },
          py::arg("x"), "T [s] of a decision vector (its last entry).")
      .def(
          "decision_vector",
          [](const Problem& pr, const ArrayLike& cp, double duration) {
            return toNumpy(decisionVector(pr, cp, duration));
          },
          py::arg("control_points"), py::arg("duration"),
          "x from control points (joints x control points, with the problem's tied columns) "
          "and T.");
}

py::list contactList(const Problem& pr) {
  py::list l;
  for (std::size_t i = 0; i < pr.contacts().size(); ++i) {
    const sip::ExtraContact& c = pr.contacts()[i];
    py::dict d;
    d["name"] = pr.contactName(static_cast<int>(i));
    d["frame"] = pr.model().frame(c.frame).name;
    d["type"] = c.type == sip::ContactType::planar ? "planar" : "point";
    d["window"] = py::make_tuple(c.start, c.end);
    d["intervals"] = py::make_tuple(c.first_interval, c.last_interval);
    std::vector<std::string> comps(kWrenchComponent, kWrenchComponent + c.components);
    d["components"] = comps;
    l.append(d);
  }
  return l;
}

void bindContacts(ProblemClass& p) {
  p.def_property_readonly(
       "contacts", &contactList,
       "The contacts besides the root's (key contacts): name (as in rows and files), frame, "
       "type (planar or point), window (fractions of T, on knots), intervals (the first and "
       "last evaluation interval of its phase), components (Fx .. Mz or Fx, Fy, Fz).")
      .def(
          "contact_control_points",
          [](const Problem& pr, const ArrayLike& x) {
            return contactControlPointsDict(pr, decision(pr, x, "Problem.contact_control_points"));
          },
          py::arg("x"),
          "Each extra contact's wrench-spline control points w^ [N, N m], {name: (components, "
          "control points)}, zero outside its wrench points; the wrench is w = s w^, s the "
          "contact's envelope (docs/method.md, section 7). {} without extra contacts.")
      .def(
          "contact_wrenches",
          [](const Problem& pr, const ArrayLike& x, const ArrayLike& t) {
            const Eigen::VectorXd v = decision(pr, x, "Problem.contact_wrenches");
            return contactWrenchesDict(pr, v, t, "Problem.contact_wrenches");
          },
          py::arg("x"), py::arg("t"),
          "Each extra contact's wrench w = s w^ at the instants t [s] (in [0, T]), {name: "
          "(len(t), components)} [N, N m], in the contact frame's axes, what the environment "
          "exerts on the robot; 0 outside its window (the trajectory file's w: columns).");
}

}  // namespace

void bindProblem(py::module_& m) {
  ProblemClass p(m, "Problem",
                 "A problem file resolved against its robot (docs/problem-format.md). Pickles "
                 "and deep-copies (its text, source and base_dir; the URDF is read again and "
                 "checked by the hash); Problem.from_dict, to_dict and the with_* edits give "
                 "changed copies.");
  bindReading(p);
  bindShape(p);
  bindMotion(p);
  bindContacts(p);
}

}  // namespace sipline::python
