// Python bindings of the sip layer: Problem.load, plan (with progress reports through a Python
// callback; the GIL is released while planning and reacquired for each report), certify,
// evaluate, and the solution / certificate files. Dicts returned here have the keys and values
// of the JSON files that io.hpp writes (docs/certificate-format.md), so a result in memory and
// the file written from it compare equal after json.load.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <sipline/dynamics.hpp>
#include <sipline/sip/certify.hpp>
#include <sipline/sip/evaluate.hpp>
#include <sipline/sip/io.hpp>
#include <sipline/sip/options.hpp>
#include <sipline/sip/plan.hpp>
#include <sipline/sip/problem.hpp>

#include "bindings.hpp"

namespace sipline::python {

namespace {

using sip::Certificate;
using sip::EvaluationMethod;
using sip::PlanOptions;
using sip::PlanResult;
using sip::Problem;

// The C++ parsers and range checks (sipline/sip/options.hpp), their std::invalid_argument
// becoming ValueError with the same message.
EvaluationMethod parseMethod(const std::string& s, const char* where) {
  return sip::parseEvaluationMethod(s, std::string(where) + ": method");
}
RemainderMode parseRemainder(const std::string& s, const char* where) {
  return sip::parseRemainderMode(s, std::string(where) + ": remainder");
}
int checkOrder(int order, const char* where) {
  return sip::checkTaylorOrder(order, std::string(where) + ": order");
}

// A decision vector for `problem`: numParameters finite entries, a positive duration last.
Eigen::VectorXd decision(const Problem& problem, const py::handle& x, const char* where) {
  Eigen::VectorXd v = toVector(x, where, "x", problem.numParameters());
  if (!(problem.duration(v) > 0.0)) {
    throw py::value_error(std::string(where) + ": x[-1], the duration T, must be positive, got " +
                          std::to_string(problem.duration(v)));
  }
  return v;
}

// A certificate with the hash of the problem it belongs to (certificate.json names it).
struct PyCertificate {
  Certificate certificate;
  std::string problem_hash;
};

// certificate.json's content: the file's own text (io.cpp) read by Python's json module, so the
// dict and the file cannot differ.
py::object certificateDict(const PyCertificate& pc) {
  return py::module_::import("json").attr("loads")(
      sip::certificateText(pc.problem_hash, pc.certificate));
}

// A plan's result with what its solution file needs besides it.
struct PyPlanResult {
  PlanResult result;
  PlanOptions options;
  std::shared_ptr<const Problem> problem;
};

py::dict iterationDict(const sip::AlmIteration& it) {
  py::dict d;
  d["outer"] = it.outer;
  d["inner_iterations"] = it.inner_iterations;
  d["objective"] = it.objective;
  d["max_violation"] = it.max_violation;
  d["penalty"] = it.penalty;
  d["elapsed"] = it.elapsed;
  d["worst"] = it.worst;
  d["evaluation_seconds"] = it.evaluation_seconds;
  d["linear_solver_seconds"] = it.linear_solver_seconds;
  return d;
}

// solution.json's content: the file's own text (io.cpp) read by Python's json module, so the
// dict and the file cannot differ.
py::object solutionDict(const PyPlanResult& p) {
  return py::module_::import("json").attr("loads")(
      sip::solutionText(*p.problem, p.result, p.options));
}

// ---- extra contacts (docs/method.md, section 7) ----
constexpr const char* kWrenchComponent[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};

// Each extra contact's wrench-spline control points w^ [N, N m] (components x control points,
// zero outside its wrench points), by contact name.
py::dict contactControlPointsDict(const Problem& pr, const Eigen::VectorXd& x) {
  py::dict d;
  if (pr.contacts().empty()) return d;
  const Eigen::MatrixXd cp = pr.contactControlPoints(x);
  for (std::size_t i = 0; i < pr.contacts().size(); ++i) {
    const sip::ExtraContact& c = pr.contacts()[i];
    d[py::str(pr.contactName(static_cast<int>(i)))] =
        toNumpy(Eigen::MatrixXd(cp.middleRows(c.row, c.components)));
  }
  return d;
}

// Instants t [s] in [0, T], finite.
Eigen::VectorXd instants(const py::handle& t, double duration, const char* where) {
  Eigen::VectorXd v;
  if (py::isinstance<py::float_>(t) || py::isinstance<py::int_>(t)) {
    v = Eigen::VectorXd::Constant(1, t.cast<double>());
  } else {
    v = toVector(t, where, "t");
  }
  for (Eigen::Index k = 0; k < v.size(); ++k) {
    if (!(v[k] >= 0.0 && v[k] <= duration)) {
      throw py::value_error(std::string(where) + ": t[" + std::to_string(k) +
                            "] = " + std::to_string(v[k]) + " lies outside [0, T] = [0, " +
                            std::to_string(duration) + "]");
    }
  }
  return v;
}

// The extra contacts' wrenches w = s w^ at the instants t, one (len(t), components) matrix per
// contact (0 outside its window), as the trajectory file's w: columns.
std::vector<Eigen::MatrixXd> contactWrenchesAt(const Problem& pr, const Eigen::VectorXd& x,
                                               const Eigen::VectorXd& t) {
  std::vector<Eigen::MatrixXd> out;
  if (pr.contacts().empty()) return out;
  const BSpline spline = pr.contactSpline(x);
  const double T = pr.duration(x);
  for (const sip::ExtraContact& c : pr.contacts()) {
    out.emplace_back(Eigen::MatrixXd::Zero(t.size(), c.components));
  }
  for (Eigen::Index k = 0; k < t.size(); ++k) {
    const Eigen::VectorXd v = spline.evaluateAtTime(t[k], T, 0);
    for (std::size_t i = 0; i < pr.contacts().size(); ++i) {
      const sip::ExtraContact& c = pr.contacts()[i];
      if (!c.activeAt(t[k] / T)) continue;
      for (int e = 0; e < c.components; ++e) {
        out[i](k, e) = v[c.envelopeRow()] * v[c.row + e];
      }
    }
  }
  return out;
}

py::dict contactWrenchesDict(const Problem& pr, const Eigen::VectorXd& x, const py::handle& t,
                             const char* where) {
  const Eigen::VectorXd times = instants(t, pr.duration(x), where);
  const auto w = contactWrenchesAt(pr, x, times);
  py::dict d;
  for (std::size_t i = 0; i < w.size(); ++i) {
    d[py::str(pr.contactName(static_cast<int>(i)))] = toNumpy(w[i]);
  }
  return d;
}

// Thrown through sip::plan when the Python callback raised; the Python error is kept aside.
struct CallbackRaised {};

void bindOptions(py::module_& m) {
  py::class_<PlanOptions> o(m, "PlanOptions",
                            "Options of plan(); Problem.plan_options() gives those of the "
                            "problem file's evaluation and solver sections.");
  o.def(py::init<>())
      .def_property(
          "method", [](const PlanOptions& p) { return sip::toString(p.method); },
          [](PlanOptions& p, const std::string& s) {
            p.method = parseMethod(s, "PlanOptions");
            if (p.method == EvaluationMethod::interval) {
              throw py::value_error("PlanOptions: method: plan supports taylor or grid");
            }
          },
          "taylor or grid")
      .def_property(
          "order", [](const PlanOptions& p) { return p.taylor_order; },
          [](PlanOptions& p, int v) { p.taylor_order = checkOrder(v, "PlanOptions"); },
          "Taylor order: one of sipline.built_taylor_orders()")
      .def_readwrite("tighten_by_remainder", &PlanOptions::tighten_by_remainder,
                     "constrain each coefficient plus the row's rigorous remainder")
      .def_readwrite("grid_points", &PlanOptions::grid_points)
      .def_property(
          "jacobian", [](const PlanOptions& p) { return sip::toString(p.jacobian); },
          [](PlanOptions& p, const std::string& v) {
            try {
              p.jacobian = sip::parseJacobianMode(v, "PlanOptions.jacobian");
            } catch (const std::invalid_argument& e) {
              throw py::value_error(e.what());
            }
          },
          "residual Jacobians: auto (analytic where every row has one), analytic or jet")
      .def_readwrite("safety", &PlanOptions::safety)
      .def_readwrite("certify", &PlanOptions::certify)
      .def_readwrite("corners", &PlanOptions::corners,
                     "with uncertain parameters: optimise the rows that depend on them at every "
                     "corner of their box (True) or at the nominal model only")
      .def_property(
          "threads", [](const PlanOptions& p) { return p.alm.threads; },
          [](PlanOptions& p, int v) { p.alm.threads = v; }, "threads (0: all cores)")
      .def_property(
          "max_outer_iterations", [](const PlanOptions& p) { return p.alm.max_outer_iterations; },
          [](PlanOptions& p, int v) { p.alm.max_outer_iterations = v; })
      .def_property(
          "max_inner_iterations", [](const PlanOptions& p) { return p.alm.max_inner_iterations; },
          [](PlanOptions& p, int v) { p.alm.max_inner_iterations = v; })
      .def_property(
          "constraint_tolerance", [](const PlanOptions& p) { return p.alm.constraint_tolerance; },
          [](PlanOptions& p, double v) { p.alm.constraint_tolerance = v; })
      .def_property(
          "time_limit", [](const PlanOptions& p) { return p.alm.time_limit; },
          [](PlanOptions& p, double v) { p.alm.time_limit = v; }, "[s] for the whole solve")
      .def("__repr__", [](const PlanOptions& p) {
        return std::string("<sipline.PlanOptions method=") + sip::toString(p.method) +
               " order=" + std::to_string(p.taylor_order) +
               " tighten_by_remainder=" + (p.tighten_by_remainder ? "True" : "False") +
               " threads=" + std::to_string(p.alm.threads) + ">";
      });
}

// Checks the plain-number options before they reach the solver.
void checkOptions(const PlanOptions& p) {
  const auto positive = [](double v, const char* name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw py::value_error(std::string("plan: options.") + name +
                            " must be a positive finite number, got " + std::to_string(v));
    }
  };
  checkOrder(p.taylor_order, "plan");
  if (p.grid_points < 2) throw py::value_error("plan: options.grid_points must be >= 2");
  if (!(p.safety >= 0.0 && p.safety < 1.0)) {
    throw py::value_error("plan: options.safety must be in [0, 1)");
  }
  if (p.alm.max_outer_iterations < 1 || p.alm.max_inner_iterations < 1) {
    throw py::value_error(
        "plan: options.max_outer_iterations and max_inner_iterations must be >= 1");
  }
  if (p.alm.threads < 0) throw py::value_error("plan: options.threads must be >= 0");
  positive(p.alm.constraint_tolerance, "constraint_tolerance");
  positive(p.alm.time_limit, "time_limit");
}

}  // namespace

void bindSip(py::module_& m) {
  bindOptions(m);
  m.def("built_taylor_orders", &sip::builtTaylorOrders,
        "The Taylor orders this build's planner, evaluation and certification run (CMake "
        "SIPLINE_SIP_ORDERS).");

  py::class_<Problem, std::shared_ptr<Problem>> p(
      m, "Problem", "A problem file resolved against its robot (docs/problem-format.md).");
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
      .def_property_readonly("source", [](const Problem& pr) { return pr.spec().source; })
      .def_property_readonly("hash", &Problem::hash)
      .def_property_readonly(
          "model", [](const Problem& pr) { return std::make_shared<Model>(pr.model()); },
          "A copy of the problem's model (its robot.frames included): frames added to it do not "
          "change the problem (declare them under robot.frames).")
      .def_property_readonly("num_joints", &Problem::numJoints)
      .def_property_readonly("joint_names",
                             [](const Problem& pr) { return pr.model().jointNames(); })
      .def_property_readonly("spline_order", &Problem::splineOrder)
      .def_property_readonly("num_control_points", &Problem::numControlPoints)
      .def_property_readonly("num_spans", &Problem::numSpans)
      .def_property_readonly("num_intervals", &Problem::numIntervals)
      .def_property_readonly("num_parameters", &Problem::numParameters,
                             "Size of the decision vector x (free control points, then T).")
      .def_property_readonly("knots", [](const Problem& pr) { return toNumpy(pr.knots()); })
      .def_property_readonly(
          "rows",
          [](const Problem& pr) {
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
          },
          "The continuous constraint rows: name, type, bounds [lo, hi].")
      .def_property_readonly(
          "uncertain_parameters",
          [](const Problem& pr) {
            py::list l;
            for (const auto& u : pr.uncertainParameters()) {
              py::dict d;
              d["name"] = u.name;
              d["range"] = py::make_tuple(u.lo, u.hi);
              d["nominal"] = u.nominal;
              l.append(d);
            }
            return l;
          },
          "The model parameters with a range (key uncertain): name, range (lo, hi), nominal.")
      .def_property_readonly("num_corners", &Problem::numCorners,
                             "Corners of the uncertain parameters' box (1 without any).")
      .def_property_readonly("instant_rows",
                             [](const Problem& pr) {
                               std::vector<std::string> names;
                               for (const auto& r : pr.instantRows()) names.push_back(r.name);
                               return names;
                             })
      .def(
          "interval_times",
          [](const Problem& pr, const py::handle& x) {
            const double T = pr.duration(decision(pr, x, "Problem.interval_times"));
            Eigen::MatrixXd t(pr.numIntervals(), 2);
            for (int i = 0; i < pr.numIntervals(); ++i) {
              const auto [ua, ub] = pr.intervalParameter(i);
              t(i, 0) = ua * T;
              t(i, 1) = ub * T;
            }
            return toNumpy(t);
          },
          py::arg("x"), "The time box [t0, t1] [s] of every evaluation interval, (intervals, 2).")
      .def(
          "spline",
          [](const Problem& pr, const py::handle& x) {
            return pr.spline(decision(pr, x, "Problem.spline"));
          },
          py::arg("x"), "The joint trajectories of x as a BSpline (u = t / T).")
      .def_property_readonly(
          "contacts",
          [](const Problem& pr) {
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
          },
          "The contacts besides the root's (key contacts): name (as in rows and files), frame, "
          "type (planar or point), window (fractions of T, on knots), intervals (the first and "
          "last evaluation interval of its phase), components (Fx .. Mz or Fx, Fy, Fz).")
      .def(
          "contact_control_points",
          [](const Problem& pr, const py::handle& x) {
            return contactControlPointsDict(pr, decision(pr, x, "Problem.contact_control_points"));
          },
          py::arg("x"),
          "Each extra contact's wrench-spline control points w^ [N, N m], {name: (components, "
          "control points)}, zero outside its wrench points; the wrench is w = s w^, s the "
          "contact's envelope (docs/method.md, section 7). {} without extra contacts.")
      .def(
          "contact_wrenches",
          [](const Problem& pr, const py::handle& x, const py::handle& t) {
            const Eigen::VectorXd v = decision(pr, x, "Problem.contact_wrenches");
            return contactWrenchesDict(pr, v, t, "Problem.contact_wrenches");
          },
          py::arg("x"), py::arg("t"),
          "Each extra contact's wrench w = s w^ at the instants t [s] (in [0, T]), {name: "
          "(len(t), components)} [N, N m], in the contact frame's axes, what the environment "
          "exerts on the robot; 0 outside its window (the trajectory file's w: columns).")
      .def("initial_guess", [](const Problem& pr) { return toNumpy(pr.initialGuess()); })
      .def("lower_bounds", [](const Problem& pr) { return toNumpy(pr.lowerBounds()); })
      .def("upper_bounds", [](const Problem& pr) { return toNumpy(pr.upperBounds()); })
      .def(
          "control_points",
          [](const Problem& pr, const py::handle& x) {
            return toNumpy(pr.controlPoints(decision(pr, x, "Problem.control_points")));
          },
          py::arg("x"), "The control points (joints x control points) of a decision vector.")
      .def(
          "duration",
          [](const Problem& pr, const py::handle& x) {
            return pr.duration(decision(pr, x, "Problem.duration"));
          },
          py::arg("x"))
      .def(
          "decision_vector",
          [](const Problem& pr, const py::handle& control_points, double duration) {
            const Eigen::MatrixXd cp =
                toMatrix(control_points, "Problem.decision_vector", "control_points",
                         pr.numJoints(), pr.numControlPoints());
            if (!(duration > 0.0) || !std::isfinite(duration)) {
              throw py::value_error(
                  "Problem.decision_vector: duration must be positive and finite");
            }
            return toNumpy(pr.decisionVector(cp, duration));
          },
          py::arg("control_points"), py::arg("duration"),
          "x from control points (joints x control points, with the problem's tied columns) "
          "and T.")
      .def(
          "plan_options", [](const Problem& pr) { return sip::planOptions(pr.spec()); },
          "The options of the problem file's evaluation and solver sections.")
      .def_property_readonly("certification",
                             [](const Problem& pr) {
                               py::dict d;
                               d["order"] = pr.spec().certification.taylor_order;
                               d["max_depth"] = pr.spec().certification.max_depth;
                               return d;
                             })
      .def("__repr__", [](const Problem& pr) {
        return "<sipline.Problem '" + pr.spec().source + "': " + std::to_string(pr.numJoints()) +
               " joints, " + std::to_string(pr.numIntervals()) + " intervals, " +
               std::to_string(pr.rows().size()) + " rows>";
      });

  py::class_<PyCertificate>(m, "Certificate",
                            "Per constraint and interval: proven, violated or undecided.")
      .def_property_readonly("proven", [](const PyCertificate& c) { return c.certificate.proven; })
      .def_property_readonly("violated",
                             [](const PyCertificate& c) { return c.certificate.violated; })
      .def_property_readonly("undecided",
                             [](const PyCertificate& c) { return c.certificate.undecided; })
      .def_property_readonly("all_proven",
                             [](const PyCertificate& c) { return c.certificate.allProven(); })
      .def_property_readonly(
          "exit_code", [](const PyCertificate& c) { return c.certificate.exitCode(); },
          "0 all proven, 1 any violated, 2 else undecided (as the CLI).")
      .def_property_readonly("order",
                             [](const PyCertificate& c) { return c.certificate.taylor_order; })
      .def_property_readonly("seconds",
                             [](const PyCertificate& c) { return c.certificate.seconds; })
      .def_property_readonly(
          "entries",
          [](const PyCertificate& c) { return py::object(certificateDict(c)["entries"]); })
      .def_property_readonly(
          "margins",
          [](const PyCertificate& c) {
            Eigen::VectorXd v(c.certificate.entries.size());
            for (std::size_t i = 0; i < c.certificate.entries.size(); ++i) {
              v[static_cast<Eigen::Index>(i)] = c.certificate.entries[i].margin;
            }
            return toNumpy(v);
          },
          "The margin of every entry, in the order of entries.")
      .def("summary", [](const PyCertificate& c) { return sip::certificateSummary(c.certificate); })
      .def("to_dict", &certificateDict, "The content of certificate.json.")
      .def("__repr__", [](const PyCertificate& c) {
        return "<sipline.Certificate " + sip::certificateSummary(c.certificate) + ">";
      });

  py::class_<PyPlanResult>(m, "PlanResult")
      .def_property_readonly("status",
                             [](const PyPlanResult& r) { return sip::toString(r.result.status); })
      .def_property_readonly("x", [](const PyPlanResult& r) { return toNumpy(r.result.x); })
      .def_property_readonly("duration",
                             [](const PyPlanResult& r) { return r.problem->duration(r.result.x); })
      .def_property_readonly(
          "control_points",
          [](const PyPlanResult& r) { return toNumpy(r.problem->controlPoints(r.result.x)); })
      .def_property_readonly(
          "contact_control_points",
          [](const PyPlanResult& r) { return contactControlPointsDict(*r.problem, r.result.x); },
          "Problem.contact_control_points of the result: {contact name: (components, control "
          "points)} [N, N m].")
      .def(
          "contact_wrenches",
          [](const PyPlanResult& r, const py::handle& t) {
            return contactWrenchesDict(*r.problem, r.result.x, t, "PlanResult.contact_wrenches");
          },
          py::arg("t"), "Problem.contact_wrenches of the result at the instants t [s].")
      .def_property_readonly("objective", [](const PyPlanResult& r) { return r.result.objective; })
      .def_property_readonly("worst", [](const PyPlanResult& r) { return r.result.worst; })
      .def_property_readonly("seconds", [](const PyPlanResult& r) { return r.result.seconds; })
      .def_property_readonly("options", [](const PyPlanResult& r) { return r.options; })
      .def_property_readonly(
          "certificate",
          [](const PyPlanResult& r) -> py::object {
            if (!r.options.certify) return py::none();
            return py::cast(PyCertificate{r.result.certificate, r.problem->hash()});
          })
      .def_property_readonly(
          "history",
          [](const PyPlanResult& r) {
            py::list l;
            for (const auto& it : r.result.alm.history) l.append(iterationDict(it));
            return l;
          },
          "One dict per outer iteration, as the progress reports.")
      .def("to_dict", &solutionDict, "The content of solution.json.")
      .def("__repr__", [](const PyPlanResult& r) {
        return std::string("<sipline.PlanResult ") + sip::toString(r.result.status) +
               ", T = " + std::to_string(r.problem->duration(r.result.x)) + " s>";
      });

  m.def(
      "plan",
      [](const std::shared_ptr<Problem>& problem, std::optional<PlanOptions> options,
         const py::handle& x0, const py::object& on_iteration) {
        PyPlanResult out;
        out.problem = problem;
        out.options = options ? *options : sip::planOptions(problem->spec());
        checkOptions(out.options);
        std::optional<Eigen::VectorXd> start;
        if (!x0.is_none()) {
          start = decision(*problem, x0, "plan: x0");
          const Eigen::VectorXd lo = problem->lowerBounds(), hi = problem->upperBounds();
          for (Eigen::Index i = 0; i < start->size(); ++i) {
            if ((*start)[i] < lo[i] || (*start)[i] > hi[i]) {
              throw py::value_error("plan: x0[" + std::to_string(i) + "] = " +
                                    std::to_string((*start)[i]) + " lies outside its bounds [" +
                                    std::to_string(lo[i]) + ", " + std::to_string(hi[i]) + "]");
            }
          }
        }
        if (!on_iteration.is_none() && !PyCallable_Check(on_iteration.ptr())) {
          throw py::type_error(
              "plan: on_iteration must be callable (it gets one dict per outer "
              "iteration)");
        }
        // Each report: reacquire the GIL, check for Ctrl-C, call the callback. A Python error
        // stops the plan and is raised again once the GIL is back.
        std::optional<py::error_already_set> raised;
        const auto report = [&](const sip::AlmIteration& it) {
          py::gil_scoped_acquire gil;
          try {
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            if (!on_iteration.is_none()) on_iteration(iterationDict(it));
          } catch (py::error_already_set& e) {
            raised.emplace(std::move(e));
            throw CallbackRaised{};
          }
        };
        try {
          py::gil_scoped_release release;
          out.result = sip::plan(*problem, out.options, start ? &*start : nullptr, report);
        } catch (const CallbackRaised&) {
          throw std::move(*raised);
        }
        return out;
      },
      py::arg("problem"), py::arg("options") = py::none(), py::arg("x0") = py::none(),
      py::arg("on_iteration") = py::none(),
      "Solves and (options.certify) certifies the problem. on_iteration(dict) is called after "
      "each outer iteration with the progress report's fields; an exception it raises stops the "
      "plan and propagates.");

  m.def(
      "certify",
      [](const std::shared_ptr<Problem>& problem, const py::handle& x, std::optional<int> order,
         std::optional<int> max_depth, int threads, const py::object& at) {
        const Eigen::VectorXd v = decision(*problem, x, "certify");
        // at: {name: value} of uncertain parameters, the model at that point only.
        std::optional<Problem> point;
        if (!at.is_none()) {
          if (!py::isinstance<py::dict>(at))
            throw py::type_error("certify: at must be a dict {parameter name: value}");
          std::string text;
          for (const auto& [name, value] : at.cast<py::dict>()) {
            if (!text.empty()) text += ',';
            text += py::str(name).cast<std::string>();
            text += '=';
            text += py::str(py::float_(value.cast<double>())).cast<std::string>();
          }
          try {
            point.emplace(
                problem->atParameters(problem->parseParameterValues(text, "certify: at")));
          } catch (const std::invalid_argument& e) {
            throw py::value_error(e.what());
          }
        }
        const Problem& target = point ? *point : *problem;
        sip::OptionOverrides overrides;
        if (order) overrides.taylor_order = checkOrder(*order, "certify");
        if (max_depth) {
          overrides.max_depth =
              sip::checkRange(*max_depth, sip::ranges::kCertifyDepth, "certify: max_depth");
        }
        overrides.threads = sip::checkRange(threads, sip::ranges::kThreads, "certify: threads");
        const sip::CertifyOptions options = sip::certifyOptions(problem->spec(), overrides);
        PyCertificate c;
        c.problem_hash = problem->hash();
        py::gil_scoped_release release;
        c.certificate = sip::certify(target, v, options);
        return c;
      },
      py::arg("problem"), py::arg("x"), py::arg("order") = py::none(),
      py::arg("max_depth") = py::none(), py::arg("threads") = 1, py::arg("at") = py::none(),
      "Proves every constraint of x rigorously (order and depth: the problem's certification "
      "section unless given); with uncertain parameters for every value in their box, or with "
      "at={name: value} at that point only (the others nominal).");

  m.def(
      "evaluate",
      [](const std::shared_ptr<Problem>& problem, const py::handle& x, const std::string& method,
         int order, const std::string& remainder, int grid_points, int interval_depth,
         int bernstein_depth, int threads) {
        const Eigen::VectorXd v = decision(*problem, x, "evaluate");
        sip::EvaluateOptions o;
        o.method = parseMethod(method, "evaluate");
        o.taylor_order = checkOrder(order, "evaluate");
        o.remainder = parseRemainder(remainder, "evaluate");
        if (grid_points < 2) throw py::value_error("evaluate: grid_points must be >= 2");
        if (interval_depth < 0 || interval_depth > 16) {
          throw py::value_error("evaluate: interval_depth must be in [0, 16]");
        }
        if (bernstein_depth < 0 || bernstein_depth > 24) {
          throw py::value_error("evaluate: bernstein_depth must be in [0, 24]");
        }
        if (threads < 0) throw py::value_error("evaluate: threads must be >= 0");
        o.grid_points = grid_points;
        o.interval_depth = interval_depth;
        o.bernstein_depth = bernstein_depth;
        o.threads = threads;
        sip::Evaluation e;
        {
          py::gil_scoped_release release;
          e = sip::evaluate(*problem, v, o);
        }
        const auto intervals = static_cast<py::ssize_t>(e.enclosures.size());
        const auto rows = static_cast<py::ssize_t>(problem->rows().size());
        py::array_t<double> enc({intervals, rows, py::ssize_t{2}});
        auto w = enc.mutable_unchecked<3>();
        for (py::ssize_t i = 0; i < intervals; ++i) {
          for (py::ssize_t r = 0; r < rows; ++r) {
            const Interval& in =
                e.enclosures[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)];
            w(i, r, 0) = in.lower();
            w(i, r, 1) = in.upper();
          }
        }
        const auto vec = [](const std::vector<double>& s) {
          return toNumpy(Eigen::VectorXd(
              Eigen::Map<const Eigen::VectorXd>(s.data(), static_cast<Eigen::Index>(s.size()))));
        };
        py::dict d;
        std::vector<std::string> names;
        for (const auto& r : problem->rows()) names.push_back(r.name);
        std::vector<std::string> instant_names;
        for (const auto& r : problem->instantRows()) instant_names.push_back(r.name);
        d["rows"] = names;
        d["enclosures"] = enc;
        d["worst_margin"] = vec(e.worst_margin);
        d["instant_rows"] = instant_names;
        d["instant_values"] = vec(e.instant_values);
        d["instant_margin"] = vec(e.instant_margin);
        d["objective"] = e.objective;
        d["seconds"] = e.seconds;
        return d;
      },
      py::arg("problem"), py::arg("x"), py::arg("method") = "taylor", py::arg("order") = 10,
      py::arg("remainder") = "rigorous", py::arg("grid_points") = 100,
      py::arg("interval_depth") = 4, py::arg("bernstein_depth") = 0, py::arg("threads") = 1,
      "One evaluation of every constraint: enclosures (intervals x rows x [lower, upper]), the "
      "worst margin per row (< 0: violated), the instant rows and the objective.");

  m.def(
      "_contact_dynamics",
      [](const std::shared_ptr<Problem>& problem, const py::handle& x, const py::handle& t) {
        const Eigen::VectorXd v = decision(*problem, x, "sample");
        const Eigen::VectorXd times = instants(t, problem->duration(v), "sample");
        const BSpline spline = problem->spline(v);
        const double T = problem->duration(v);
        const auto w = contactWrenchesAt(*problem, v, times);
        const Model& model = problem->model();
        Eigen::MatrixXd tau(times.size(), model.nv()), wrench(times.size(), 6);
        Data<double> data(model);
        for (Eigen::Index k = 0; k < times.size(); ++k) {
          std::vector<ExternalWrench<double>> external;
          for (std::size_t i = 0; i < problem->contacts().size(); ++i) {
            const sip::ExtraContact& c = problem->contacts()[i];
            ExternalWrench<double> e{c.frame, {}};
            e.wrench.linear = w[i].row(k).head(3).transpose();
            e.wrench.angular.setZero();
            if (c.components == 6) e.wrench.angular = w[i].row(k).tail(3).transpose();
            external.push_back(e);
          }
          const VectorX<double> q = spline.evaluateAtTime(times[k], T, 0),
                                qd = spline.evaluateAtTime(times[k], T, 1),
                                qdd = spline.evaluateAtTime(times[k], T, 2);
          tau.row(k) =
              rnea(model, data, q, qd, qdd, std::span<const ExternalWrench<double>>(external))
                  .transpose();
          wrench.row(k).head(3) = data.root_wrench.linear.transpose();
          wrench.row(k).tail(3) = data.root_wrench.angular.transpose();
        }
        return py::make_tuple(toNumpy(tau), toNumpy(wrench));
      },
      py::arg("problem"), py::arg("x"), py::arg("t"),
      "sample()'s torques and root wrench with the extra contacts' wrenches applied: (tau, "
      "wrench) at the instants t.");

  m.def(
      "write_solution",
      [](const std::filesystem::path& path, const PyPlanResult& r) {
        sip::writeSolution(path.string(), *r.problem, r.result, r.options);
      },
      py::arg("path"), py::arg("result"), "Writes solution.json of a plan result.");
  m.def(
      "write_certificate",
      [](const std::filesystem::path& path, const std::shared_ptr<Problem>& problem,
         const PyCertificate& c) {
        if (c.problem_hash != problem->hash()) {
          throw py::value_error("write_certificate: the certificate belongs to problem " +
                                c.problem_hash + ", not to " + problem->hash());
        }
        sip::writeCertificate(path.string(), *problem, c.certificate);
      },
      py::arg("path"), py::arg("problem"), py::arg("certificate"));
  m.def(
      "write_trajectory",
      [](const std::filesystem::path& path, const std::shared_ptr<Problem>& problem,
         const py::handle& x, int samples) {
        const Eigen::VectorXd v = decision(*problem, x, "write_trajectory");
        if (samples < 2) throw py::value_error("write_trajectory: samples must be >= 2");
        py::gil_scoped_release release;
        sip::writeTrajectory(path.string(), *problem, v, samples);
      },
      py::arg("path"), py::arg("problem"), py::arg("x"), py::arg("samples") = 201);
  m.def(
      "read_solution",
      [](const std::filesystem::path& path) {
        const sip::SolutionFile s = sip::readSolution(path.string());
        py::dict d;
        d["problem_file"] = s.problem_path;
        d["problem_hash"] = s.problem_hash;
        d["control_points"] = toNumpy(s.control_points);
        d["duration"] = s.duration;
        d["status"] = s.status;
        d["objective"] = s.objective;
        d["order"] = s.taylor_order;
        d["tighten_by_remainder"] = s.tighten_by_remainder;
        d["method"] = s.method;
        return d;
      },
      py::arg("path"),
      "Reads and checks solution.json: problem_file, problem_hash, control_points (array), "
      "duration, status, objective, order, tighten_by_remainder, method. Bad file: ValueError "
      "naming it.");
}

}  // namespace sipline::python
