// A plan's output folder and the certificate read back whole (see plan_files.hpp).
#include "sipline/sip/plan_files.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "sipline/sip/io.hpp"
#include "sipline/sip/options.hpp"

namespace sipline::sip {

using nlohmann::json;

namespace {
// The files every folder has besides solution.json and certificate.json, and the stale ones.
std::vector<std::string> writeMotionFiles(
    const Problem& problem, const Eigen::VectorXd& x, bool certified, int samples,
    const std::function<std::string(const std::string&)>& path_of) {
  writeTrajectory(path_of("trajectory.csv"), problem, x, samples);
  std::vector<std::string> stale = {"view.html"};  // a page of the earlier plan
  try {
    const FigureModels models = figureModels(problem, x, "");
    writeModels(path_of("models.json"), problem, models);
  } catch (const std::invalid_argument&) {
    stale.emplace_back("models.json");  // the motion overflows: its Taylor models have no figure
  }
  const bool collisions = !problem.clearanceTerms().empty();
  if (collisions) writeCollisions(path_of("collisions.json"), problem);
  writeFigureFacts(path_of("figures.json"), problem);
  if (!certified) stale.emplace_back("certificate.json");
  if (!collisions) stale.emplace_back("collisions.json");
  return stale;
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  f.close();
  if (!f) throw std::runtime_error(path + ": writing failed");
}
}  // namespace

std::vector<std::string> writePlanFolder(
    const Problem& problem, const PlanResult& result, const PlanOptions& options, int samples,
    const std::function<std::string(const std::string&)>& path_of) {
  checkRange(samples, ranges::kSamples, "samples");
  writeSolution(path_of("solution.json"), problem, result, options);
  if (options.certify) writeCertificate(path_of("certificate.json"), problem, result.certificate);
  return writeMotionFiles(problem, result.x, options.certify, samples, path_of);
}

std::vector<std::string> writePlanFolder(
    const MotionFit& fit, const Certificate& certificate, int samples,
    const std::function<std::string(const std::string&)>& path_of) {
  checkRange(samples, ranges::kSamples, "samples");
  writeText(path_of("solution.json"), motionSolutionText(fit, certificate.taylor_order));
  writeText(path_of("certificate.json"), motionCertificateText(fit, certificate));
  return writeMotionFiles(fit.problem, fit.x, true, samples, path_of);
}

namespace {

// A number as certificate.json writes it: a JSON number, or "inf", "-inf", "nan".
double fileNumber(const json& v) {
  if (v.is_number()) return v.get<double>();
  const std::string s = v.get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  throw std::invalid_argument("'" + s + "' is not a number");
}

Status parseStatus(const std::string& s) {
  for (const Status v : {Status::proven, Status::violated, Status::undecided}) {
    if (s == toString(v)) return v;
  }
  throw std::invalid_argument("unknown status '" + s + "'");
}

CertificateEntry entryFromJson(const json& x) {
  CertificateEntry e;
  e.constraint = x.at("constraint").get<std::string>();
  e.kind = x.at("kind").get<std::string>();
  e.unit = x.at("unit").get<std::string>();
  e.interval = x.at("interval").get<int>();
  e.t0 = x.at("t").at(0).get<double>();
  e.t1 = x.at("t").at(1).get<double>();
  const double lo = fileNumber(x.at("enclosure").at(0)), hi = fileNumber(x.at("enclosure").at(1));
  if (!(lo <= hi)) throw std::invalid_argument("entry '" + e.constraint + "': bad enclosure");
  e.enclosure = Interval(lo, hi);
  e.lo = fileNumber(x.at("bounds").at(0));
  e.hi = fileNumber(x.at("bounds").at(1));
  e.margin = fileNumber(x.at("margin"));
  e.status = parseStatus(x.at("status").get<std::string>());
  e.depth = x.at("depth").get<int>();
  if (x.contains("witness")) {
    const json& w = x["witness"];
    e.witness_time = w.at("t").get<double>();
    e.witness_value = fileNumber(w.at("value"));
    if (w.contains("gap")) {
      e.witness_gap = w["gap"].get<double>();
      // depth = clearance - gap as written: the clearance whose difference gives it back.
      const double depth = w.at("depth").get<double>();
      double c = depth + e.witness_gap;
      for (int i = 0; i < 4 && c - e.witness_gap != depth; ++i) {
        c = std::nextafter(c, c - e.witness_gap < depth ? INFINITY : -INFINITY);
      }
      e.witness_clearance = c;
    }
  }
  if (x.contains("note")) e.note = x["note"].get<std::string>();
  if (x.contains("corner")) e.corner = x["corner"].get<std::string>();
  return e;
}

}  // namespace

Certificate certificateFromText(const std::string& text, const std::string& where,
                                std::string* problem_hash) {
  Certificate c;
  std::string hash;
  try {
    const json j = json::parse(text);
    if (j.at("format") != "sipline-certificate/1") {
      throw std::invalid_argument("field 'format' must be \"sipline-certificate/1\"");
    }
    hash = j.at("problem_hash").get<std::string>();
    c.motion_digest = j.at("motion_digest").get<std::string>();
    c.problem_hash = hash;
    c.elementary_functions = j.at("elementary_functions").get<std::string>();
    c.taylor_order = j.at("order").get<int>();
    c.max_depth = j.at("max_depth").get<int>();
    if (j.contains("point_certificate_at")) c.point = j["point_certificate_at"].get<std::string>();
    if (j.contains("uncertain")) {
      const json& u = j["uncertain"];
      for (const json& p : u.at("parameters")) {
        UncertainParameter q;
        q.name = p.at("name").get<std::string>();
        q.lo = p.at("range").at(0).get<double>();
        q.hi = p.at("range").at(1).get<double>();
        q.nominal = p.at("nominal").get<double>();
        // The offset axis is not recorded, only whether the box has one: ".offset.x/y/z".
        const auto at = q.name.rfind(".offset.");
        if (at != std::string::npos && q.name.size() == at + 9)
          q.offset_axis = q.name[at + 8] - 'x';
        c.parameters.push_back(q);
      }
      c.corners = u.at("corners").get<int>();
    }
    const json& s = j.at("summary");
    c.proven = s.at("proven").get<int>();
    c.violated = s.at("violated").get<int>();
    c.undecided = s.at("undecided").get<int>();
    c.seconds = s.at("seconds").get<double>();
    for (const json& x : j.at("entries")) c.entries.push_back(entryFromJson(x));
  } catch (const std::exception& e) {  // json's, and a malformed value's
    throw std::invalid_argument(where + ": not a certificate.json of this sipline: " + e.what());
  }
  if (certificateText(hash, c) != text) {
    throw std::invalid_argument(where +
                                ": the certificate does not read back to the same text (written "
                                "by another version of sipline?)");
  }
  if (problem_hash != nullptr) *problem_hash = hash;
  return c;
}

PlanStatus parsePlanStatus(const std::string& name, const std::string& where) {
  for (const PlanStatus s :
       {PlanStatus::converged_certified, PlanStatus::converged_not_certified,
        PlanStatus::certified_not_converged, PlanStatus::infeasible, PlanStatus::iteration_limit,
        PlanStatus::time_limit, PlanStatus::not_converged}) {
    if (name == toString(s)) return s;
  }
  throw std::invalid_argument(where + ": unknown plan status '" + name + "'");
}

}  // namespace sipline::sip
