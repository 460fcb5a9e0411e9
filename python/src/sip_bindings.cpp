// Python bindings of the sip layer's operations: PlanOptions, plan (with progress reports through
// a Python callback; the GIL is released while planning and reacquired for each report),
// certify, evaluate, the motion's samples and the solution / certificate / trajectory files.
// Problem: problem_bindings.cpp; Certificate and PlanResult: result_bindings.cpp.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <sipline/sip/evaluate.hpp>
#include <sipline/sip/io.hpp>
#include <sipline/sip/plan_files.hpp>
#include <type_traits>

#include "sip_bindings.hpp"

namespace sipline::python {

using sip::EvaluationMethod;
using sip::PlanOptions;
using sip::Problem;

Eigen::VectorXd decision(const Problem& problem, const py::handle& x, const char* where) {
  Eigen::VectorXd v = toVector(x, where, "x", problem.numParameters());
  if (!(problem.duration(v) > 0.0)) {
    throw py::value_error(std::string(where) + ": x[-1], the duration T, must be positive, got " +
                          std::to_string(problem.duration(v)));
  }
  return v;
}

py::object jsonObject(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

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

namespace {

// Instants t [s] (a number or an array), finite.
std::vector<double> instants(const py::handle& t, const char* where) {
  if (py::isinstance<py::float_>(t) || py::isinstance<py::int_>(t)) return {t.cast<double>()};
  const Eigen::VectorXd v = toVector(t, where, "t");
  return {v.data(), v.data() + v.size()};
}

// The library's samples (sampleMotionAt) as (columns, (samples, columns) array).
py::tuple samplesTuple(const sip::MotionSamples& s) {
  Eigen::MatrixXd values(static_cast<Eigen::Index>(s.values.size()),
                         static_cast<Eigen::Index>(s.columns.size()));
  for (std::size_t k = 0; k < s.values.size(); ++k) {
    for (std::size_t c = 0; c < s.columns.size(); ++c) {
      values(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(c)) = s.values[k][c];
    }
  }
  return py::make_tuple(s.columns, toNumpy(values));
}

sip::MotionSamples samplesAt(const Problem& pr, const Eigen::VectorXd& x,
                             const std::vector<double>& t, const char* where) {
  try {
    py::gil_scoped_release release;
    return sip::sampleMotionAt(pr, x, t);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string(where) + ": " + e.what());
  }
}

}  // namespace

py::dict contactWrenchesDict(const Problem& pr, const Eigen::VectorXd& x, const py::handle& t,
                             const char* where) {
  py::dict d;
  const std::vector<double> times = instants(t, where);
  if (pr.contacts().empty()) return d;
  const sip::MotionSamples s = samplesAt(pr, x, times, where);
  const auto rows = pr.contactRowNames();
  for (std::size_t i = 0; i < pr.contacts().size(); ++i) {
    const sip::ExtraContact& c = pr.contacts()[i];
    const auto first =
        std::find(s.columns.begin(), s.columns.end(), "w:" + rows[static_cast<std::size_t>(c.row)]);
    const auto col = static_cast<std::size_t>(first - s.columns.begin());
    Eigen::MatrixXd w(static_cast<Eigen::Index>(times.size()), c.components);
    for (std::size_t k = 0; k < times.size(); ++k) {
      for (int e = 0; e < c.components; ++e)
        w(static_cast<Eigen::Index>(k), e) = s.values[k][col + e];
    }
    d[py::str(pr.contactName(static_cast<int>(i)))] = toNumpy(w);
  }
  return d;
}

namespace {

// `o` if its one validation (sipline/sip/options.hpp) passes, else ValueError with its message
// (naming each value's place: a keyword argument, a property, or the problem file's key).
template <class Options>
Options validated(const Options& o, const sip::OptionSources& sources) {
  if (std::string error; !o.IsValid(&error, sources)) throw py::value_error(error);
  return o;
}

// Thrown through sip::plan when the Python callback raised; the Python error is kept aside.
struct CallbackRaised {};

// PlanOptions travel as their bytes (a struct of numbers, flags and enums), tagged with the
// version that wrote them: sipline/_travel.py refuses another version's.
static_assert(std::is_trivially_copyable_v<PlanOptions>);

// A property of PlanOptions whose setter writes a copy, validates it (the property's name as the
// value's place: "PlanOptions.order: Taylor order 7 is not built; ...") and keeps it.
template <class T, class Get, class Set>
void optionProperty(py::class_<PlanOptions>& o, const char* name, const char* field, Get get,
                    Set set, const char* doc) {
  o.def_property(
      name, get,
      [name, field, set](PlanOptions& p, T v) {
        PlanOptions q = p;
        set(q, v);
        sip::OptionSources sources;
        sources.set(std::string("PlanOptions::") + field, std::string("PlanOptions.") + name);
        p = validated(q, sources);
      },
      doc);
}

void bindOptionFields(py::class_<PlanOptions>& o) {
  optionProperty<std::string>(
      o, "method", "method", [](const PlanOptions& p) { return sip::toString(p.method); },
      [](PlanOptions& p, const std::string& s) {
        p.method = sip::parseEvaluationMethod(s, "PlanOptions.method");
      },
      "taylor or grid");
  optionProperty<int>(
      o, "order", "taylor_order", [](const PlanOptions& p) { return p.taylor_order; },
      [](PlanOptions& p, int v) { p.taylor_order = v; },
      "Taylor order: one of sipline.built_taylor_orders()");
  o.def_readwrite("tighten_by_remainder", &PlanOptions::tighten_by_remainder,
                  "constrain each coefficient plus the row's rigorous remainder");
  optionProperty<int>(
      o, "grid_points", "grid_points", [](const PlanOptions& p) { return p.grid_points; },
      [](PlanOptions& p, int v) { p.grid_points = v; }, "instants per interval of the grid method");
  optionProperty<std::string>(
      o, "jacobian", "jacobian", [](const PlanOptions& p) { return sip::toString(p.jacobian); },
      [](PlanOptions& p, const std::string& v) {
        p.jacobian = sip::parseJacobianMode(v, "PlanOptions.jacobian");
      },
      "residual Jacobians: auto (analytic where every row has one), analytic or jet");
  optionProperty<double>(
      o, "safety", "safety", [](const PlanOptions& p) { return p.safety; },
      [](PlanOptions& p, double v) { p.safety = v; },
      "fraction of each limit kept free for certification, in [0, 1)");
  o.def_readwrite("certify", &PlanOptions::certify, "certify the plan's motion at the end")
      .def_readwrite("corners", &PlanOptions::corners,
                     "with uncertain parameters: optimise the rows that depend on them at every "
                     "corner of their box (True) or at the nominal model only");
}

void bindSolverFields(py::class_<PlanOptions>& o) {
  optionProperty<int>(
      o, "threads", "alm.threads", [](const PlanOptions& p) { return p.alm.threads; },
      [](PlanOptions& p, int v) { p.alm.threads = v; }, "threads (0: all cores)");
  optionProperty<int>(
      o, "max_outer_iterations", "alm.max_outer_iterations",
      [](const PlanOptions& p) { return p.alm.max_outer_iterations; },
      [](PlanOptions& p, int v) { p.alm.max_outer_iterations = v; },
      "outer (augmented-Lagrangian) iterations at most");
  optionProperty<int>(
      o, "max_inner_iterations", "alm.max_inner_iterations",
      [](const PlanOptions& p) { return p.alm.max_inner_iterations; },
      [](PlanOptions& p, int v) { p.alm.max_inner_iterations = v; },
      "Ceres iterations per outer iteration at most");
  optionProperty<double>(
      o, "constraint_tolerance", "alm.constraint_tolerance",
      [](const PlanOptions& p) { return p.alm.constraint_tolerance; },
      [](PlanOptions& p, double v) { p.alm.constraint_tolerance = v; },
      "converged when the scaled violation is at most this");
  optionProperty<double>(
      o, "time_limit", "alm.time_limit", [](const PlanOptions& p) { return p.alm.time_limit; },
      [](PlanOptions& p, double v) { p.alm.time_limit = v; }, "[s] for the whole solve");
  o.def("_to_bytes",
        [](const PlanOptions& p) {
          return py::bytes(reinterpret_cast<const char*>(&p), sizeof(PlanOptions));
        })
      .def_static("_from_bytes",
                  [](const py::bytes& b) {
                    const std::string s = b;
                    if (s.size() != sizeof(PlanOptions)) {
                      throw py::value_error("PlanOptions: a pickle of another build of sipline");
                    }
                    PlanOptions p;
                    std::memcpy(&p, s.data(), sizeof(PlanOptions));
                    return p;
                  })
      .def("__repr__", [](const PlanOptions& p) {
        return std::string("<sipline.PlanOptions method=") + sip::toString(p.method) +
               " order=" + std::to_string(p.taylor_order) +
               " tighten_by_remainder=" + (p.tighten_by_remainder ? "True" : "False") +
               " threads=" + std::to_string(p.alm.threads) + ">";
      });
}

// plan's x0: a decision vector within the problem's bounds.
Eigen::VectorXd startingPoint(const Problem& problem, const py::handle& x0) {
  Eigen::VectorXd start = decision(problem, x0, "plan: x0");
  const Eigen::VectorXd lo = problem.lowerBounds(), hi = problem.upperBounds();
  for (Eigen::Index i = 0; i < start.size(); ++i) {
    if (start[i] < lo[i] || start[i] > hi[i]) {
      throw py::value_error("plan: x0[" + std::to_string(i) + "] = " + std::to_string(start[i]) +
                            " lies outside its bounds [" + std::to_string(lo[i]) + ", " +
                            std::to_string(hi[i]) + "]");
    }
  }
  return start;
}

PyPlanResult planProblem(const std::shared_ptr<Problem>& problem,
                         std::optional<PlanOptions> options, const ArrayLike& x0,
                         const py::object& on_iteration) {
  PyPlanResult out;
  out.problem = problem;
  // The problem file's options (validated as they were read), or the caller's (validated by
  // their properties as they were set, and again by sip::plan).
  out.options = options ? *options : problem->spec().plan;
  std::optional<Eigen::VectorXd> start;
  if (!x0.is_none()) start = startingPoint(*problem, x0);
  if (!on_iteration.is_none() && !PyCallable_Check(on_iteration.ptr())) {
    throw py::type_error(
        "plan: on_iteration must be callable (it gets one dict per outer iteration)");
  }
  // Each report: reacquire the GIL, check for Ctrl-C, call the callback. A Python error stops
  // the plan and is raised again once the GIL is back.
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
}

// certify's at={name: value}: the problem at that point of its uncertain box.
Problem problemAt(const Problem& problem, const py::object& at) {
  if (!py::isinstance<py::dict>(at))
    throw py::type_error("certify: at must be a dict {parameter name: value}");
  std::string text;
  for (const auto& [name, value] : at.cast<py::dict>()) {
    if (!text.empty()) text += ',';
    text += py::str(name).cast<std::string>();
    text += '=';
    text += py::str(py::float_(value.cast<double>())).cast<std::string>();
  }
  return problem.atParameters(problem.parseParameterValues(text, "certify: at"));
}

PyCertificate certifyMotion(const std::shared_ptr<Problem>& problem, const ArrayLike& x,
                            std::optional<int> order, std::optional<int> max_depth, int threads,
                            const py::object& at) {
  const Eigen::VectorXd v = decision(*problem, x, "certify");
  std::optional<Problem> point;
  if (!at.is_none()) point.emplace(problemAt(*problem, at));
  const Problem& target = point ? *point : *problem;
  const sip::CertifyOptions options =
      certifyArguments(*problem, order, max_depth, threads, "certify");
  PyCertificate c;
  c.problem_hash = problem->hash();
  py::gil_scoped_release release;
  c.certificate = sip::certify(target, v, options);
  return c;
}

// evaluate's keyword arguments over the problem file's evaluation options (None: the file's).
struct EvaluateArguments {
  std::optional<std::string> method, remainder;
  std::optional<int> order, grid_points, interval_depth, bernstein_depth;
  int threads = 1;

  sip::EvaluateOptions options(const Problem& problem) const {
    sip::EvaluateOptions o = problem.spec().evaluate;
    sip::OptionSources sources = problem.spec().option_sources;
    const auto set = [&](auto& field, const auto& value, const char* name, const char* argument) {
      if (!value) return;
      field = *value;
      sources.set(std::string("EvaluateOptions::") + name, std::string("evaluate: ") + argument);
    };
    if (method) o.method = sip::parseEvaluationMethod(*method, "evaluate: method");
    if (remainder) o.remainder = sip::parseRemainderMode(*remainder, "evaluate: remainder");
    set(o.taylor_order, order, "taylor_order", "order");
    set(o.grid_points, grid_points, "grid_points", "grid_points");
    set(o.interval_depth, interval_depth, "interval_depth", "interval_depth");
    set(o.bernstein_depth, bernstein_depth, "bernstein_depth", "bernstein_depth");
    set(o.threads, std::optional<int>(threads), "threads", "threads");
    return validated(o, sources);
  }
};

py::array_t<double> vectorOf(const std::vector<double>& s) {
  return toNumpy(Eigen::VectorXd(
      Eigen::Map<const Eigen::VectorXd>(s.data(), static_cast<Eigen::Index>(s.size()))));
}

py::dict evaluationDict(const Problem& problem, const sip::Evaluation& e) {
  const auto intervals = static_cast<py::ssize_t>(e.enclosures.size());
  const auto rows = static_cast<py::ssize_t>(problem.rows().size());
  py::array_t<double> enc({intervals, rows, py::ssize_t{2}});
  auto w = enc.mutable_unchecked<3>();
  for (py::ssize_t i = 0; i < intervals; ++i) {
    for (py::ssize_t r = 0; r < rows; ++r) {
      const Interval& in = e.enclosures[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)];
      w(i, r, 0) = in.lower();
      w(i, r, 1) = in.upper();
    }
  }
  std::vector<std::string> names, instant_names;
  for (const auto& r : problem.rows()) names.push_back(r.name);
  for (const auto& r : problem.instantRows()) instant_names.push_back(r.name);
  py::dict d;
  d["rows"] = names;
  d["enclosures"] = enc;
  d["worst_margin"] = vectorOf(e.worst_margin);
  d["instant_rows"] = instant_names;
  d["instant_values"] = vectorOf(e.instant_values);
  d["instant_margin"] = vectorOf(e.instant_margin);
  d["objective"] = e.objective;
  d["seconds"] = e.seconds;
  return d;
}

void bindOperations(py::module_& m) {
  m.def("plan", &planProblem, py::arg("problem"), py::arg("options") = py::none(),
        py::arg("x0") = py::none(), py::arg("on_iteration") = py::none(),
        "Solves and (options.certify) certifies the problem. on_iteration(dict) is called after "
        "each outer iteration with the progress report's fields; an exception it raises stops "
        "the plan and propagates.");
  m.def("certify", &certifyMotion, py::arg("problem"), py::arg("x"), py::arg("order") = py::none(),
        py::arg("max_depth") = py::none(), py::arg("threads") = 1, py::arg("at") = py::none(),
        "Proves every constraint of x rigorously (order and depth: the problem's certification "
        "section unless given); with uncertain parameters for every value in their box, or with "
        "at={name: value} at that point only (the others nominal).");
  m.def(
      "evaluate",
      [](const std::shared_ptr<Problem>& problem, const ArrayLike& x,
         std::optional<std::string> method, std::optional<int> order,
         std::optional<std::string> remainder, std::optional<int> grid_points,
         std::optional<int> interval_depth, std::optional<int> bernstein_depth, int threads) {
        const Eigen::VectorXd v = decision(*problem, x, "evaluate");
        const sip::EvaluateOptions o =
            EvaluateArguments{method,         remainder,       order,  grid_points,
                              interval_depth, bernstein_depth, threads}
                .options(*problem);
        sip::Evaluation e;
        {
          py::gil_scoped_release release;
          e = sip::evaluate(*problem, v, o);
        }
        return evaluationDict(*problem, e);
      },
      py::arg("problem"), py::arg("x"), py::arg("method") = py::none(),
      py::arg("order") = py::none(), py::arg("remainder") = py::none(),
      py::arg("grid_points") = py::none(), py::arg("interval_depth") = py::none(),
      py::arg("bernstein_depth") = py::none(), py::arg("threads") = 1,
      "One evaluation of every constraint (method, order, remainder, grid_points, "
      "interval_depth, bernstein_depth: the problem file's evaluation section unless given): "
      "enclosures (intervals x rows x [lower, upper]), the worst margin per row (< 0: "
      "violated), the instant rows and the objective.");
  m.def(
      "_sample_motion",
      [](const std::shared_ptr<Problem>& problem, const ArrayLike& x, int samples) {
        const Eigen::VectorXd v = decision(*problem, x, "sample");
        sip::MotionSamples s;
        {
          py::gil_scoped_release release;
          s = sip::sampleMotion(*problem, v, samples);
        }
        return samplesTuple(s);
      },
      py::arg("problem"), py::arg("x"), py::arg("samples"),
      "The library's samples of the motion (trajectory.csv): (columns, (samples, columns)).");
}

py::dict solutionFileDict(const std::filesystem::path& path) {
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
}

void bindFiles(py::module_& m) {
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
      py::arg("path"), py::arg("problem"), py::arg("certificate"),
      "Writes certificate.json of the problem's certificate.");
  m.def(
      "write_trajectory",
      [](const std::filesystem::path& path, const std::shared_ptr<Problem>& problem,
         const ArrayLike& x, int samples) {
        const Eigen::VectorXd v = decision(*problem, x, "write_trajectory");
        if (samples < 2) throw py::value_error("write_trajectory: samples must be >= 2");
        py::gil_scoped_release release;
        sip::writeTrajectory(path.string(), *problem, v, samples);
      },
      py::arg("path"), py::arg("problem"), py::arg("x"), py::arg("samples") = 201,
      "Writes trajectory.csv: the motion at `samples` evenly spaced instants.");
  m.def("read_solution", &solutionFileDict, py::arg("path"),
        "Reads and checks solution.json: problem_file, problem_hash, control_points (array), "
        "duration, status, objective, order, tighten_by_remainder, method. Bad file: ValueError "
        "naming it.");
}

}  // namespace

sip::CertifyOptions certifyArguments(const Problem& problem, std::optional<int> order,
                                     std::optional<int> max_depth, int threads, const char* where) {
  sip::CertifyOptions o = problem.spec().certify;
  sip::OptionSources sources = problem.spec().option_sources;
  const std::string prefix = std::string(where) + ": ";
  if (order) {
    o.taylor_order = *order;
    sources.set("CertifyOptions::taylor_order", prefix + "order");
  }
  if (max_depth) {
    o.max_depth = *max_depth;
    sources.set("CertifyOptions::max_depth", prefix + "max_depth");
  }
  o.threads = threads;
  sources.set("CertifyOptions::threads", prefix + "threads");
  return validated(o, sources);
}

void bindSip(py::module_& m) {
  py::class_<PlanOptions> o(m, "PlanOptions",
                            "Options of plan(); Problem.plan_options() gives those of the "
                            "problem file's evaluation and solver sections. Pickles.");
  o.def(py::init<>());
  bindOptionFields(o);
  bindSolverFields(o);
  m.def("built_taylor_orders", &sip::builtTaylorOrders,
        "The Taylor orders this build's planner, evaluation and certification run (CMake "
        "SIPLINE_SIP_ORDERS).");
  bindProblem(m);
  bindResults(m);
  bindOperations(m);
  bindFiles(m);
}

}  // namespace sipline::python
