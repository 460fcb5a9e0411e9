// Python bindings of motions planned elsewhere (sip/motion.hpp, docs/motion-files.md):
// certify_motion (numpy knots in) and certify_motion_file (a CSV knot file or a JSON piecewise
// polynomial), each answering a MotionCertificate: the certificate of the B-spline built from the
// motion, its representation error and acceleration jumps, and the texts of the files
// `sipline certify --motion` writes.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include "bindings.hpp"
#include "sip_bindings.hpp"
#include "sipline/sip.hpp"

namespace sipline::python {

namespace {

using sip::Problem;

struct MotionCertificate {
  std::shared_ptr<sip::MotionFit> fit;
  sip::Certificate certificate;
};

py::object loads(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": cannot write");
}

MotionCertificate certifyPieces(const Problem& problem, const sip::MotionPieces& pieces,
                                std::optional<int> order, std::optional<int> max_depth, int threads,
                                const char* where) {
  auto fit = std::make_shared<sip::MotionFit>(sip::fitMotion(problem, pieces));
  const sip::CertifyOptions options =
      certifyArguments(fit->problem, order, max_depth, threads, where);
  MotionCertificate out{fit, {}};
  py::gil_scoped_release release;
  out.certificate = sip::certify(fit->problem, fit->x, options);
  return out;
}

// The names of w's columns: `wrenches` (a "w:" prefix dropped, none repeated), or every wrench
// row of the problem in its order (none: the problem has no extra contacts, an error).
std::vector<std::string> wrenchColumns(const Problem& problem,
                                       const std::optional<std::vector<std::string>>& wrenches,
                                       const char* where) {
  std::vector<std::string> out;
  if (wrenches) {
    for (std::size_t i = 0; i < wrenches->size(); ++i) {
      std::string name = (*wrenches)[i];
      if (name.starts_with("w:")) name = name.substr(2);
      for (std::size_t e = 0; e < i; ++e) {
        if (out[e] == name) {
          throw std::invalid_argument(std::string(where) + ": wrenches[" + std::to_string(i) +
                                      "] '" + name + "': repeated (also wrenches[" +
                                      std::to_string(e) + "])");
        }
      }
      out.push_back(name);
    }
    return out;
  }
  for (const std::string& r : problem.contactRowNames())
    if (!r.ends_with(".envelope")) out.push_back(r);
  if (out.empty()) {
    throw std::invalid_argument(std::string(where) +
                                ": w is given, but the problem has no extra contacts "
                                "(contacts:) whose wrenches it could be");
  }
  return out;
}

// certify_motion's arrays as the knots of a knot file: t (K,), q, v, a (K, joints) in the
// columns `joints` (default the problem's joint order), w (K, wrench rows) named by `wrenches`.
sip::MotionKnots knotsOf(const Problem& problem, const ArrayLike& t, const ArrayLike& q,
                         const ArrayLike& v, const ArrayLike& a,
                         const std::optional<std::vector<std::string>>& joints, const ArrayLike& w,
                         const std::optional<std::vector<std::string>>& wrenches) {
  const char* where = "certify_motion";
  sip::MotionKnots k;
  k.source = where;
  k.joints = joints ? *joints : problem.model().jointNames();
  const auto n = static_cast<Eigen::Index>(k.joints.size());
  const Eigen::VectorXd tv = toVector(t, where, "t");
  k.t.assign(tv.data(), tv.data() + tv.size());
  const auto knots = static_cast<Eigen::Index>(k.t.size());
  k.q = toMatrix(q, where, "q", knots, n).transpose();
  if (!v.is_none()) k.v = toMatrix(v, where, "v", knots, n).transpose();
  if (!a.is_none()) k.a = toMatrix(a, where, "a", knots, n).transpose();
  // The extra contacts' wrenches: the knot file's w:ROW columns, ROW named by `wrenches`
  // (default: every wrench row of the problem, in its order); fitMotion checks the names
  // against the problem as for a file (missing ones, unknown ones).
  if (wrenches && w.is_none()) {
    throw std::invalid_argument(std::string(where) +
                                ": wrenches names the columns of w, but w is not given");
  }
  if (!w.is_none()) {
    k.wrenches = wrenchColumns(problem, wrenches, where);
    k.w = toMatrix(w, where, "w", knots, static_cast<Eigen::Index>(k.wrenches.size())).transpose();
  }
  return k;
}

void bindMotionCertificateResults(py::class_<MotionCertificate>& cls);

// MotionCertificate: its verdict (the counts, the exit code, the time taken).
void bindMotionCertificate(py::module_& m) {
  py::class_<MotionCertificate> cls(
      m, "MotionCertificate",
      "The certificate of a motion planned elsewhere: of the B-spline built from its pieces "
      "(docs/motion-files.md, 'What the certificate proves').");
  cls.def_property_readonly(
         "proven", [](const MotionCertificate& c) { return c.certificate.proven; },
         "Entries proven.")
      .def_property_readonly(
          "violated", [](const MotionCertificate& c) { return c.certificate.violated; },
          "Entries violated (a sample outside the bounds).")
      .def_property_readonly(
          "undecided", [](const MotionCertificate& c) { return c.certificate.undecided; },
          "Entries neither proven nor violated at the depth allowed.")
      .def_property_readonly(
          "all_proven", [](const MotionCertificate& c) { return c.certificate.allProven(); },
          "No entry violated or undecided.")
      .def_property_readonly(
          "exit_code", [](const MotionCertificate& c) { return c.certificate.exitCode(); },
          "0 all proven, 1 any violated, 2 else undecided (as the CLI).")
      .def_property_readonly(
          "seconds", [](const MotionCertificate& c) { return c.certificate.seconds; },
          "[s] the certification took.");
  bindMotionCertificateResults(cls);
}

// MotionCertificate's motion (problem, x, representation error, jumps), entries and files.
void bindMotionCertificateResults(py::class_<MotionCertificate>& cls) {
  cls.def_property_readonly(
         "problem",
         [](const MotionCertificate& c) { return std::make_shared<Problem>(c.fit->problem); },
         "The motion's problem: the problem with the motion's spline and its boundary ties "
         "relaxed (motionProblem).")
      .def_property_readonly(
          "x", [](const MotionCertificate& c) { return toNumpy(c.fit->x); },
          "The decision vector of the certified B-spline (of problem).")
      .def_property_readonly(
          "representation_error",
          [](const MotionCertificate& c) {
            py::dict d;
            d["q"] = c.fit->deviation[0];
            d["qd"] = c.fit->deviation[1];
            d["qdd"] = c.fit->deviation[2];
            return d;
          },
          "Rigorous upper bounds of |declared interpolant - certified B-spline| over every piece.")
      .def_property_readonly(
          "acceleration_jumps",
          [](const MotionCertificate& c) {
            py::list out;
            for (const auto& j : c.fit->acceleration_jumps) {
              py::dict d;
              d["t"] = j.t;
              d["max"] = j.size;
              d["joint"] = j.joint;
              out.append(d);
            }
            return out;
          },
          "Where q'' jumps (C^1 motions): each interior breakpoint, the largest jump, its joint.")
      .def_property_readonly(
          "entries",
          [](const MotionCertificate& c) {
            return py::object(loads(sip::motionCertificateText(*c.fit, c.certificate))["entries"]);
          },
          "certificate.json's entries (dicts: constraint, kind, unit, interval, t, enclosure, "
          "bounds, margin, status, ...).")
      .def("summary",
           [](const MotionCertificate& c) { return sip::certificateSummary(c.certificate); })
      .def(
          "to_dict",
          [](const MotionCertificate& c) {
            return loads(sip::motionCertificateText(*c.fit, c.certificate));
          },
          "The content of certificate.json (with its motion block).")
      .def(
          "write_certificate",
          [](const MotionCertificate& c, const std::filesystem::path& path) {
            writeText(path.string(), sip::motionCertificateText(*c.fit, c.certificate));
          },
          py::arg("path"))
      .def(
          "write_solution",
          [](const MotionCertificate& c, const std::filesystem::path& path) {
            writeText(path.string(), sip::motionSolutionText(*c.fit, c.certificate.taylor_order));
          },
          py::arg("path"),
          "solution.json of the certified B-spline: `sipline certify`, `certify --check`, "
          "`view` and `plot` read it like a plan's.");
}

void bindCertifyMotion(py::module_& m) {
  m.def(
      "certify_motion",
      [](const std::shared_ptr<Problem>& problem, const ArrayLike& t, const ArrayLike& q,
         const ArrayLike& v, const ArrayLike& a, const std::string& interpolation,
         const std::optional<std::vector<std::string>>& joints, std::optional<int> order,
         std::optional<int> max_depth, int threads, const ArrayLike& w,
         const std::optional<std::vector<std::string>>& wrenches) {
        const sip::MotionKnots k = knotsOf(*problem, t, q, v, a, joints, w, wrenches);
        const sip::MotionPieces pieces = sip::interpolate(
            k, sip::parseInterpolation(interpolation, "certify_motion: interpolation"));
        return certifyPieces(*problem, pieces, order, max_depth, threads, "certify_motion");
      },
      py::arg("problem"), py::arg("t"), py::arg("q"), py::arg("v") = py::none(),
      py::arg("a") = py::none(), py::arg("interpolation") = "cubic-hermite",
      py::arg("joints") = py::none(), py::arg("order") = py::none(),
      py::arg("max_depth") = py::none(), py::arg("threads") = 1, py::arg("w") = py::none(),
      py::arg("wrenches") = py::none(),
      "Certifies a motion given as knots: t (K,) [s] from 0, q (K, joints) and, as the "
      "interpolation needs, v and a (K, joints); joints: the column names (default the "
      "problem's joint order). interpolation: cubic-hermite, quintic, natural-cubic, "
      "clamped-cubic or euler-semi-implicit (docs/motion-files.md). A problem with extra "
      "contacts (contacts:) needs their wrenches: w (K, rows) [N, N m in the contact frame's "
      "axes], linear between the knots, its columns named by wrenches as a knot file's w:ROW "
      "columns (e.g. 'l_sole.Fz'; default every wrench row of the problem in its order, "
      "Problem.contacts' components).");
}

void bindCertifyMotionFile(py::module_& m) {
  m.def(
      "certify_motion_file",
      [](const std::shared_ptr<Problem>& problem, const std::filesystem::path& path,
         const std::string& interpolation, std::optional<int> order, std::optional<int> max_depth,
         int threads, std::optional<double> step) {
        if (step && !(*step > 0.0 && std::isfinite(*step))) {
          throw std::invalid_argument("certify_motion_file: step " + std::to_string(*step) +
                                      ": the knots' step must be a positive finite number of "
                                      "seconds");
        }
        const sip::MotionPieces pieces = sip::readMotion(
            path.string(), interpolation, "certify_motion_file: interpolation", step ? *step : 0.0);
        return certifyPieces(*problem, pieces, order, max_depth, threads, "certify_motion_file");
      },
      py::arg("problem"), py::arg("path"), py::arg("interpolation") = "",
      py::arg("order") = py::none(), py::arg("max_depth") = py::none(), py::arg("threads") = 1,
      py::arg("step") = py::none(),
      "Certifies a motion file: a CSV knot file (interpolation required) or a JSON piecewise "
      "polynomial (sipline-ppoly/1, e.g. scipy's PPoly), as `sipline certify --motion`. step "
      "[s]: the knots are step apart (knot k at k step; the file's t column then optional), "
      "as `--step`.");
}

}  // namespace

void bindMotion(py::module_& m) {
  bindMotionCertificate(m);
  bindCertifyMotion(m);
  bindCertifyMotionFile(m);
}

}  // namespace sipline::python
