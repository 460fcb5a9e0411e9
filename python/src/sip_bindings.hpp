// The sip layer's bindings, one function per area: sip_bindings.cpp (PlanOptions, plan, certify,
// evaluate, sampling, the files), problem_bindings.cpp (Problem), result_bindings.cpp
// (Certificate, PlanResult, and rebuilding both from their files' text for pickling). Dicts
// returned have the keys and values of the JSON files that io.hpp writes
// (docs/certificate-format.md), so a result in memory and the file written from it compare equal
// after json.load.
#pragma once

#include <memory>
#include <optional>
#include <sipline/sip/certify.hpp>
#include <sipline/sip/options.hpp>
#include <sipline/sip/plan.hpp>
#include <sipline/sip/problem.hpp>
#include <string>
#include <vector>

#include "bindings.hpp"

namespace sipline::python {

// A certificate with the hash of the problem it belongs to (certificate.json names it).
struct PyCertificate {
  sip::Certificate certificate;
  std::string problem_hash;
};

// A plan's result with what its solution file needs besides it.
struct PyPlanResult {
  sip::PlanResult result;
  sip::PlanOptions options;
  std::shared_ptr<const sip::Problem> problem;
};

// A decision vector for `problem`: numParameters finite entries, a positive duration last
// (ValueError prefixed with `where`).
Eigen::VectorXd decision(const sip::Problem& problem, const py::handle& x, const char* where);

// certify's keyword arguments (None: the problem file's certification section) over the
// problem's certification options, validated once: a wrong value is a ValueError naming its
// argument, "WHERE: order" (certify, certify_motion_file).
sip::CertifyOptions certifyArguments(const sip::Problem& problem, std::optional<int> order,
                                     std::optional<int> max_depth, int threads, const char* where);

// Python's json.loads(text): the dicts of the files' content.
py::object jsonObject(const std::string& text);

// Each extra contact's wrench-spline control points w^ [N, N m] (components x control points),
// by contact name; {} without extra contacts.
py::dict contactControlPointsDict(const sip::Problem& problem, const Eigen::VectorXd& x);
// Each extra contact's wrench at the instants t [s] (a number or an array, each in [0, T]), by
// contact name: (len(t), components), the trajectory file's w: columns (sampleMotionAt).
py::dict contactWrenchesDict(const sip::Problem& problem, const Eigen::VectorXd& x,
                             const py::handle& t, const char* where);

// A progress report as a dict (plan's on_iteration, PlanResult.history).
py::dict iterationDict(const sip::AlmIteration& it);

void bindProblem(py::module_& m);
void bindResults(py::module_& m);

}  // namespace sipline::python
