// Python bindings of a plan's results: Certificate and PlanResult (their dicts are the content of
// certificate.json and solution.json, their to_json() the files' text), the output folder of a
// plan (PlanResult._write_folder, what `sipline plan --out DIR` writes, by the library's
// writePlanFolder), and both rebuilt from their files' text for pickling (sipline/_travel.py).
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <unistd.h>

#include <filesystem>
#include <limits>
#include <sipline/sip/io.hpp>
#include <sipline/sip/plan_files.hpp>

#include "sip_bindings.hpp"

namespace sipline::python {

namespace {

namespace fs = std::filesystem;
using sip::PlanOptions;
using sip::Problem;

std::string certificateJson(const PyCertificate& c) {
  return sip::certificateText(c.problem_hash, c.certificate);
}

std::string solutionJson(const PyPlanResult& r) {
  return sip::solutionText(*r.problem, r.result, r.options);
}

sip::AlmIteration iterationOf(const py::handle& h) {
  const py::dict d = h.cast<py::dict>();
  sip::AlmIteration it;
  it.outer = d["outer"].cast<int>();
  it.inner_iterations = d["inner_iterations"].cast<int>();
  it.objective = d["objective"].cast<double>();
  it.max_violation = d["max_violation"].cast<double>();
  it.penalty = d["penalty"].cast<double>();
  it.elapsed = d["elapsed"].cast<double>();
  it.worst = d["worst"].cast<std::string>();
  it.evaluation_seconds = d["evaluation_seconds"].cast<double>();
  it.linear_solver_seconds = d["linear_solver_seconds"].cast<double>();
  return it;
}

// Certificate's counts of entries by status and what they mean (all_proven, exit_code).
void bindCertificateCounts(py::class_<PyCertificate>& cls) {
  cls.def_property_readonly(
         "proven", [](const PyCertificate& c) { return c.certificate.proven; }, "Entries proven.")
      .def_property_readonly(
          "violated", [](const PyCertificate& c) { return c.certificate.violated; },
          "Entries violated (a sample outside the bounds).")
      .def_property_readonly(
          "undecided", [](const PyCertificate& c) { return c.certificate.undecided; },
          "Entries neither proven nor violated at the depth allowed.")
      .def_property_readonly(
          "one_sided",
          [](const PyCertificate& c) {
            int n = 0;
            for (const auto& e : c.certificate.entries) n += e.one_sided.empty() ? 0 : 1;
            return n;
          },
          "Entries whose enclosure claims only its lower end over the uncertain box (their "
          "'one_sided' is 'lower'): friction cones certified at the box's corners, the upper end "
          "the corners' hull (docs/method.md, section 9). 0 without a parameter range.")
      .def_property_readonly(
          "all_proven", [](const PyCertificate& c) { return c.certificate.allProven(); },
          "No entry violated or undecided.")
      .def_property_readonly(
          "exit_code", [](const PyCertificate& c) { return c.certificate.exitCode(); },
          "0 all proven, 1 any violated, 2 else undecided (as the CLI).");
}

void bindCertificate(py::module_& m) {
  py::class_<PyCertificate> cls(m, "Certificate",
                                "Per constraint and interval: proven, violated or undecided, with "
                                "the enclosure and margin (certificate.json). Pickles and "
                                "deep-copies (its certificate.json text).");
  bindCertificateCounts(cls);
  cls.def_property_readonly(
         "order", [](const PyCertificate& c) { return c.certificate.taylor_order; },
         "The Taylor order of the proof.")
      .def_property_readonly(
          "seconds", [](const PyCertificate& c) { return c.certificate.seconds; },
          "[s] the certification took.")
      .def_property_readonly(
          "problem_hash", [](const PyCertificate& c) { return c.problem_hash; },
          "The hash of the problem it belongs to.")
      .def_property_readonly(
          "entries",
          [](const PyCertificate& c) {
            return py::object(jsonObject(certificateJson(c))["entries"]);
          },
          "certificate.json's entries (dicts: constraint, kind, unit, interval, t, enclosure, "
          "bounds, margin, status, ...; one_sided: 'lower' where only the enclosure's lower end "
          "bounds the row over the uncertain box).")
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
      .def(
          "summary", [](const PyCertificate& c) { return sip::certificateSummary(c.certificate); },
          "One line: the counts and what it proves.")
      .def(
          "to_dict", [](const PyCertificate& c) { return jsonObject(certificateJson(c)); },
          "The content of certificate.json.")
      .def("to_json", &certificateJson, "The text of certificate.json.")
      .def("__repr__", [](const PyCertificate& c) {
        return "<sipline.Certificate " + sip::certificateSummary(c.certificate) + ">";
      });
  m.def(
      "_certificate_from_json",
      [](const std::string& text) {
        PyCertificate c;
        c.certificate = sip::certificateFromText(text, "certificate", &c.problem_hash);
        return c;
      },
      py::arg("text"), "A Certificate from certificate.json's text (pickling).");
}

void bindResultMotion(py::class_<PyPlanResult>& c) {
  c.def_property_readonly(
       "x", [](const PyPlanResult& r) { return toNumpy(r.result.x); }, "The decision vector.")
      .def_property_readonly(
          "duration", [](const PyPlanResult& r) { return r.problem->duration(r.result.x); },
          "T [s].")
      .def_property_readonly(
          "control_points",
          [](const PyPlanResult& r) { return toNumpy(r.problem->controlPoints(r.result.x)); },
          "Joints x control points.")
      .def_property_readonly(
          "contact_control_points",
          [](const PyPlanResult& r) { return contactControlPointsDict(*r.problem, r.result.x); },
          "Problem.contact_control_points of the result: {contact name: (components, control "
          "points)} [N, N m].")
      .def(
          "contact_wrenches",
          [](const PyPlanResult& r, const ArrayLike& t) {
            return contactWrenchesDict(*r.problem, r.result.x, t, "PlanResult.contact_wrenches");
          },
          py::arg("t"), "Problem.contact_wrenches of the result at the instants t [s].")
      .def_property_readonly(
          "problem",
          [](const PyPlanResult& r) { return std::const_pointer_cast<Problem>(r.problem); },
          "The problem it solves.");
}

void bindResultOutcome(py::class_<PyPlanResult>& c) {
  c.def_property_readonly(
       "status", [](const PyPlanResult& r) { return sip::toString(r.result.status); },
       "converged_certified, converged_not_certified, certified_not_converged, infeasible, "
       "iteration_limit or time_limit.")
      .def_property_readonly(
          "objective", [](const PyPlanResult& r) { return r.result.objective; },
          "The objective's integral at x.")
      .def_property_readonly(
          "worst", [](const PyPlanResult& r) { return r.result.worst; },
          "The binding / worst constraints of the optimiser.")
      .def_property_readonly(
          "seconds", [](const PyPlanResult& r) { return r.result.seconds; }, "[s] of the plan.")
      .def_property_readonly(
          "options", [](const PyPlanResult& r) { return r.options; }, "The PlanOptions used.")
      .def_property_readonly(
          "certificate",
          [](const PyPlanResult& r) -> py::object {
            if (!r.options.certify) return py::none();
            return py::cast(PyCertificate{r.result.certificate, r.problem->hash()});
          },
          "The Certificate (None when options.certify is off).")
      .def_property_readonly(
          "history",
          [](const PyPlanResult& r) {
            py::list l;
            for (const auto& it : r.result.alm.history) l.append(iterationDict(it));
            return l;
          },
          "One dict per outer iteration, as the progress reports.")
      .def(
          "to_dict", [](const PyPlanResult& r) { return jsonObject(solutionJson(r)); },
          "The content of solution.json.")
      .def("to_json", &solutionJson, "The text of solution.json.")
      .def("__repr__", [](const PyPlanResult& r) {
        return std::string("<sipline.PlanResult ") + sip::toString(r.result.status) +
               ", T = " + std::to_string(r.problem->duration(r.result.x)) + " s>";
      });
}

// DIR's files of a plan, each written to a temporary name in DIR and renamed once all are
// written (a failure leaves the folder as it was); files of an earlier plan that this one does
// not write go.
void writeFolder(const PyPlanResult& r, const fs::path& dir, int samples) {
  fs::create_directories(dir);
  std::vector<std::pair<fs::path, fs::path>> staged;
  std::vector<std::string> stale;
  try {
    py::gil_scoped_release release;
    stale = sip::writePlanFolder(
        *r.problem, r.result, r.options, samples, [&](const std::string& name) {
          const fs::path tmp = dir / ("." + name + ".tmp" + std::to_string(::getpid()));
          staged.emplace_back(tmp, dir / name);
          return tmp.string();
        });
  } catch (...) {
    std::error_code ec;
    for (const auto& [tmp, final_path] : staged) fs::remove(tmp, ec);
    throw;
  }
  for (const auto& [tmp, final_path] : staged) fs::rename(tmp, final_path);
  std::error_code ec;
  for (const auto& name : stale) fs::remove(dir / name, ec);
}

// A PlanResult from what its pickle holds: x, the options, solution.json's text (status,
// objective, solver counts, worst constraints), the certificate and the progress reports;
// solution.json written from it must be the pickled text again.
PyPlanResult restorePlanResult(const std::shared_ptr<Problem>& problem, const ArrayLike& x,
                               const PlanOptions& options, const std::string& solution,
                               const std::optional<PyCertificate>& certificate,
                               const py::list& history) {
  PyPlanResult r;
  r.problem = problem;
  r.options = options;
  r.result.x = decision(*problem, x, "PlanResult");
  const py::dict s = jsonObject(solution).cast<py::dict>();
  r.result.status =
      sip::parsePlanStatus(s["status"].cast<std::string>(), "PlanResult: solution.json");
  // null: an objective that could not be evaluated (NaN).
  r.result.objective = s["objective"].is_none() ? std::numeric_limits<double>::quiet_NaN()
                                                : s["objective"].cast<double>();
  const py::dict solver = s["solver"].cast<py::dict>();
  r.result.alm.outer_iterations = solver["outer_iterations"].cast<int>();
  r.result.alm.total_inner_iterations = solver["inner_iterations"].cast<int>();
  r.result.alm.max_violation = solver["max_violation"].cast<double>();
  r.result.sampled_violation = solver["sampled_violation"].cast<double>();
  r.result.subdivisions = solver["subdivisions"].cast<int>();
  for (const py::handle& h : solver["solves"].cast<py::list>()) {
    const py::dict f = h.cast<py::dict>();
    sip::PlanRefinement solve;
    solve.subdivisions = f["subdivisions"].cast<int>();
    if (f.contains("method")) {
      solve.method = sip::parseEvaluationMethod(f["method"].cast<std::string>(),
                                                "PlanResult: solution.json: solver.solves");
    }
    if (f.contains("warm_start")) solve.warm_start = f["warm_start"].cast<bool>();
    solve.status = sip::parsePlanStatus(f["status"].cast<std::string>(),
                                        "PlanResult: solution.json: solver.solves");
    solve.outer_iterations = f["outer_iterations"].cast<int>();
    solve.max_violation = f["max_violation"].cast<double>();
    solve.sampled_violation = f["sampled_violation"].cast<double>();
    r.result.refinements.push_back(solve);
  }
  r.result.seconds = solver["seconds"].cast<double>();
  if (s.contains("hint")) r.result.hint = s["hint"].cast<std::string>();
  r.result.worst = s["worst_constraints"].cast<std::vector<std::string>>();
  for (const py::handle& h : history) r.result.alm.history.push_back(iterationOf(h));
  if (certificate) {
    if (certificate->problem_hash != problem->hash()) {
      throw py::value_error("PlanResult: the certificate belongs to problem " +
                            certificate->problem_hash + ", not to " + problem->hash());
    }
    r.result.certificate = certificate->certificate;
  }
  if (solutionJson(r) != solution) {
    throw py::value_error(
        "PlanResult: the result does not give back its solution.json (pickled by another "
        "version of sipline?)");
  }
  return r;
}

}  // namespace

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

void bindResults(py::module_& m) {
  bindCertificate(m);
  py::class_<PyPlanResult> c(m, "PlanResult",
                             "What plan() returns: the motion (x, control points, T), the "
                             "optimiser's outcome and the certificate. to_dict() is "
                             "solution.json's content, write(DIR) the command line's output "
                             "folder; pickles and deep-copies (solution.json, certificate.json, "
                             "x, options, history).");
  bindResultMotion(c);
  bindResultOutcome(c);
  c.def("_write_folder", &writeFolder, py::arg("dir"), py::arg("samples") = 201,
        "The output folder of `sipline plan --out DIR` (writePlanFolder).")
      .def(
          "_with_problem",
          [](const PyPlanResult& r, const std::shared_ptr<Problem>& problem) {
            if (problem->hash() != r.problem->hash()) {
              throw py::value_error("PlanResult: problem " + problem->hash() + " is not " +
                                    r.problem->hash());
            }
            PyPlanResult out = r;
            out.problem = problem;
            return out;
          },
          py::arg("problem"), "The same result bound to another copy of its problem (same hash).");
  m.def("_restore_plan_result", &restorePlanResult, py::arg("problem"), py::arg("x"),
        py::arg("options"), py::arg("solution"), py::arg("certificate"), py::arg("history"));
}

}  // namespace sipline::python
