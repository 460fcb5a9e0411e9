// JSON and CSV files of the CLI (see io.hpp).
#include "sipline/sip/io.hpp"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

#include "io/json_number.hpp"
#include "problem/collision_output.hpp"
#include "sipline/common/number_text.hpp"
#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/motion.hpp"
#include "util/hash.hpp"
#include "util/number_text.hpp"

namespace sipline::sip {

using nlohmann::json;

namespace {

// The Taylor order of a solution or certificate file that records none: the files written before
// the order was recorded were all made at order 10 (not the build's default order, which may be
// another: such a file then asks for an order the build may not have, and is refused as such).
constexpr int kOrderOfFilesWithoutOrder = 10;

// A digest or hash of a file (`what` at `where`) made by an older sipline (64-bit FNV-1a, which
// binds nothing: colliding files are found in minutes) is refused with what to do instead.
void refuseLegacyDigest(const std::string& digest, const std::string& where,
                        const std::string& what, const std::string& remedy) {
  if (!detail::isLegacyDigest(digest)) {
    if (digest.size() == detail::kDigestHexDigits &&
        digest.find_first_not_of("0123456789abcdef") == std::string::npos)
      return;
    throw std::invalid_argument(where + ": field '" + what + "' must be a SHA-256 digest (" +
                                std::to_string(detail::kDigestHexDigits) +
                                " lower-case hex digits), got '" + digest + "'");
  }
  throw std::invalid_argument(where + ": field '" + what + "' '" + digest +
                              "' is a 64-bit FNV-1a digest of an older sipline, which no longer "
                              "binds a file (SHA-256 now): " +
                              remedy);
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << text;
  out.close();
  if (!out) throw std::runtime_error(path + ": writing failed (disk full?)");
}
}  // namespace

void writeSolution(const std::string& path, const Problem& problem, const PlanResult& result,
                   const PlanOptions& options) {
  writeText(path, solutionText(problem, result, options));
}

std::string solutionText(const Problem& problem, const PlanResult& result,
                         const PlanOptions& options) {
  json j;
  j["format"] = "sipline-solution/1";
  j["problem"] = {
      {"file", std::filesystem::absolute(problem.spec().source).lexically_normal().string()},
      {"hash", problem.hash()}};
  const Eigen::MatrixXd cp = problem.controlPoints(result.x);
  json rows = json::array();
  for (int r = 0; r < cp.rows(); ++r) {
    json row = json::array();
    for (int c = 0; c < cp.cols(); ++c) row.push_back(cp(r, c));
    rows.push_back(row);
  }
  j["joints"] = problem.model().jointNames();
  j["control_points"] = rows;
  j["duration"] = problem.duration(result.x);
  if (!problem.contacts().empty()) {
    const Eigen::MatrixXd w = problem.contactControlPoints(result.x);
    json wrows = json::array();
    for (int r = 0; r < w.rows(); ++r) {
      json row = json::array();
      for (int c = 0; c < w.cols(); ++c) row.push_back(w(r, c));
      wrows.push_back(row);
    }
    j["contact_rows"] = problem.contactRowNames();
    j["contact_control_points"] = wrows;
  }
  j["motion_digest"] = motionDigest(problem, result.x);
  j["status"] = toString(result.status);
  // null when the objective could not be evaluated at the motion (PlanResult::objective NaN).
  j["objective"] = std::isfinite(result.objective) ? json(result.objective) : json(nullptr);
  // objective.track: the term's value and the motion's largest joint deviation from the motion.
  if (problem.track() != nullptr) j["track"] = json::parse(trackSummaryJson(problem, result.x));
  j["options"] = {{"method", toString(options.method)},
                  {"order", options.taylor_order},
                  {"tighten_by_remainder", options.tighten_by_remainder},
                  {"grid_points", options.grid_points},
                  {"jacobian", toString(options.jacobian)},
                  {"line_search", toString(options.alm.line_search)}};
  j["solver"] = {{"outer_iterations", result.alm.outer_iterations},
                 {"inner_iterations", result.alm.total_inner_iterations},
                 {"max_violation", result.alm.max_violation},
                 {"sampled_violation", result.sampled_violation},
                 {"subdivisions", result.subdivisions},
                 {"seconds", result.seconds}};
  json solves = json::array();
  for (const PlanRefinement& f : result.refinements) {
    solves.push_back({{"subdivisions", f.subdivisions},
                      {"method", toString(f.method)},
                      {"warm_start", f.warm_start},
                      {"status", toString(f.status)},
                      {"outer_iterations", f.outer_iterations},
                      {"max_violation", f.max_violation},
                      {"sampled_violation", f.sampled_violation}});
  }
  j["solver"]["solves"] = solves;
  if (!result.hint.empty()) j["hint"] = result.hint;
  j["worst_constraints"] = result.worst;
  return j.dump(2) + "\n";
}

namespace {

// The rows of a matrix field `key` of a solution file: a non-empty list of rows of `cols` finite
// numbers each (cols < 0: as long as the first row). `shape`: what the message asks for.
Eigen::MatrixXd solutionMatrix(const json& rows, const std::string& key, long cols,
                               const std::string& shape, const std::string& path) {
  if (!rows.is_array() || rows.empty() || !rows[0].is_array() ||
      (cols >= 0 && static_cast<long>(rows[0].size()) != cols))
    throw std::invalid_argument(path + ": '" + key + "' must be " + shape);
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()),
                    static_cast<Eigen::Index>(rows[0].size()));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (!rows[r].is_array() || rows[r].size() != rows[0].size())
      throw std::invalid_argument(path + ": '" + key + "' rows differ in length");
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      if (!rows[r][c].is_number())
        throw std::invalid_argument(path + ": '" + key + "' has a non-number");
      const double v = rows[r][c].get<double>();
      if (!std::isfinite(v)) {
        throw std::invalid_argument(path + ": '" + key + "'[" + std::to_string(r) + "][" +
                                    std::to_string(c) + "] is not a finite number");
      }
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = v;
    }
  }
  return m;
}

// The contact wrenches' control points and the rows they name (both optional).
void readContactControlPoints(const json& j, SolutionFile& s, const std::string& path) {
  if (!j.contains("contact_control_points")) return;
  const json& w = j["contact_control_points"];
  s.contact_control_points =
      solutionMatrix(w, "contact_control_points", s.control_points.cols(),
                     "a list of rows as long as those of 'control_points'", path);
  if (j.contains("contact_rows")) {
    s.contact_rows = j["contact_rows"].get<std::vector<std::string>>();
    if (s.contact_rows.size() != w.size()) {
      throw std::invalid_argument(
          path + ": 'contact_rows' names " + std::to_string(s.contact_rows.size()) +
          " rows, 'contact_control_points' has " + std::to_string(w.size()));
    }
  }
}

// The duration (in the problem files' range: a motion of 1e-300 s has derivatives beyond double
// range) and the spline's knots, which must fit the control points.
void readSolutionTiming(
    const json& j, SolutionFile& s, const std::string& path,
    const std::function<const json&(const json&, const char*, const std::string&)>& need) {
  s.duration = need(j, "duration", "").get<double>();
  if (!(s.duration >= 1e-6 && s.duration <= 1e6)) {
    std::ostringstream msg;
    msg << path << ": field 'duration' " << s.duration << " s outside [1e-06, 1e+06]";
    throw std::invalid_argument(msg.str());
  }
  if (!j.contains("spline")) return;
  const json& sp = j["spline"];
  s.spline_order = need(sp, "order", "spline.").get<int>();
  s.knots = need(sp, "knots", "spline.").get<std::vector<double>>();
  const auto m = static_cast<Eigen::Index>(s.knots.size()) - s.spline_order;
  if (s.spline_order < 1 || m != s.control_points.cols()) {
    throw std::invalid_argument(path + ": 'spline': order " + std::to_string(s.spline_order) +
                                " and " + std::to_string(s.knots.size()) + " knots do not fit " +
                                std::to_string(s.control_points.cols()) +
                                " control points (knots = control points + order)");
  }
}

}  // namespace

SolutionFile readSolution(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the solution file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {  // syntax, and numbers out of double range (1e999)
    throw std::invalid_argument(path + ": malformed JSON: " + e.what());
  }
  const auto need = [&](const json& obj, const char* key, const std::string& where) -> const json& {
    if (!obj.is_object() || !obj.contains(key))
      throw std::invalid_argument(path + ": missing field '" + where + key + "'");
    return obj.at(key);
  };
  SolutionFile s;
  try {
    if (need(j, "format", "") != "sipline-solution/1") {
      throw std::invalid_argument(path + ": field 'format' must be \"sipline-solution/1\"");
    }
    const json& p = need(j, "problem", "");
    s.problem_path = need(p, "file", "problem.").get<std::string>();
    s.problem_hash = need(p, "hash", "problem.").get<std::string>();
    refuseLegacyDigest(s.problem_hash, path, "problem.hash",
                       "plan the problem again (sipline plan) to get a solution with a SHA-256 "
                       "problem hash");
    if (j.contains("motion_digest")) {
      refuseLegacyDigest(j["motion_digest"].get<std::string>(), path, "motion_digest",
                         "plan the problem again (sipline plan)");
    }
    s.control_points =
        solutionMatrix(need(j, "control_points", ""), "control_points", -1, "a list of rows", path);
    readContactControlPoints(j, s, path);
    readSolutionTiming(j, s, path, need);
    s.status = j.value("status", "");
    s.objective = j.contains("objective") && j["objective"].is_null()
                      ? std::numeric_limits<double>::quiet_NaN()
                      : j.value("objective", 0.0);
    if (j.contains("options")) {
      s.taylor_order = j["options"].value("order", kOrderOfFilesWithoutOrder);
      s.tighten_by_remainder = j["options"].value("tighten_by_remainder", true);
      s.method = j["options"].value("method", "taylor");
    }
  } catch (const json::exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return s;
}

Problem loadProblemOf(const SolutionFile& s, const std::string& solution_path,
                      const std::string& override_problem) {
  const std::string path = override_problem.empty() ? s.problem_path : override_problem;
  if (!std::filesystem::exists(path)) {
    throw std::invalid_argument(solution_path + ": its problem file '" + path +
                                "' does not exist (use --problem)");
  }
  Problem p = s.spline_order > 0 ? motionProblem(loadProblem(path), s.spline_order, s.knots)
                                 : Problem::load(path);
  if (p.hash() != s.problem_hash) {
    throw std::invalid_argument(solution_path + ": problem hash " + s.problem_hash +
                                " does not match " + path + " (hash " + p.hash() +
                                "): the problem or its URDF changed");
  }
  return p;
}

Eigen::VectorXd decisionVectorOf(const Problem& problem, const SolutionFile& s,
                                 const std::string& where) {
  const std::vector<std::string> expected = problem.contactRowNames();
  if (s.contact_rows != expected) {
    const auto list = [](const std::vector<std::string>& v) {
      std::string t;
      for (const auto& n : v) t += (t.empty() ? "" : ", ") + n;
      return "[" + t + "]";
    };
    std::string what;
    if (s.contact_rows.empty() && s.contact_control_points.size() > 0) {
      what = "missing field 'contact_rows' (the names of the rows of 'contact_control_points')";
    } else if (s.contact_rows.size() != expected.size()) {
      what = "'contact_rows' names " + std::to_string(s.contact_rows.size()) +
             " rows, the problem's contacts have " + std::to_string(expected.size());
    } else {
      std::size_t k = 0;
      while (s.contact_rows[k] == expected[k]) ++k;
      what = "'contact_rows'[" + std::to_string(k) + "] is '" + s.contact_rows[k] +
             "', the problem's row " + std::to_string(k) + " is '" + expected[k] + "'";
    }
    throw std::invalid_argument(where + ": " + what +
                                ": the contact control points' rows must be " + list(expected) +
                                " in this order");
  }
  try {
    return problem.decisionVector(s.control_points, s.duration, s.contact_control_points);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
}

void writeCertificate(const std::string& path, const Problem& problem, const Certificate& c) {
  writeText(path, certificateText(problem.hash(), c));
}

std::string certificateText(const std::string& problem_hash, const Certificate& c) {
  json j;
  j["format"] = "sipline-certificate/1";
  j["problem_hash"] = problem_hash;
  j["motion_digest"] = c.motion_digest;
  j["elementary_functions"] = c.elementary_functions;
  j["order"] = c.taylor_order;
  j["max_depth"] = c.max_depth;
  // What it proves: the whole box (or the only model), or one point of it (certify --at).
  j["scope"] = c.point.empty() ? "box" : "point";
  if (!c.point.empty()) j["point_certificate_at"] = c.point;
  if (!c.parameters.empty()) {
    json box = json::array();
    for (const auto& u : c.parameters)
      box.push_back({{"name", u.name}, {"range", {u.lo, u.hi}}, {"nominal", u.nominal}});
    bool offset_box = false;
    for (const auto& u : c.parameters) offset_box = offset_box || u.offset_axis >= 0;
    // With a payload's offset box: the corners of the other parameters, and at each the rows
    // over the whole offset box by Taylor models in (t, offset) (docs/method.md, section 9).
    j["uncertain"] = {{"parameters", box},
                      {"corners", c.corners},
                      {"method", offset_box ? "corners+taylor_model_n" : "corners"}};
  }
  j["summary"] = {{"proven", c.proven},
                  {"violated", c.violated},
                  {"undecided", c.undecided},
                  {"all_proven", c.allProven()},
                  {"seconds", c.seconds}};
  json entries = json::array();
  for (const auto& e : c.entries) {
    json x = {{"constraint", e.constraint},
              {"kind", e.kind},
              {"unit", e.unit},
              {"interval", e.interval},
              {"t", {e.t0, e.t1}},
              {"enclosure",
               {detail::jsonNumber(e.enclosure.lower()), detail::jsonNumber(e.enclosure.upper())}},
              {"bounds", {detail::jsonNumber(e.lo), detail::jsonNumber(e.hi)}},
              {"margin", detail::jsonNumber(e.margin)},
              {"status", toString(e.status)},
              {"depth", e.depth}};
    if (e.status == Status::violated && (e.interval >= 0 || e.kind.ends_with("_limit"))) {
      x["witness"] = {{"t", e.witness_time}, {"value", detail::jsonNumber(e.witness_value)}};
      if (std::isfinite(e.witness_gap)) {
        x["witness"]["gap"] = e.witness_gap;
        x["witness"]["depth"] = e.witness_clearance - e.witness_gap;
        x["witness"]["penetration"] = std::max(0.0, -e.witness_gap);
      }
    }
    if (!e.note.empty()) x["note"] = e.note;
    if (!e.corner.empty()) x["corner"] = e.corner;
    if (!e.one_sided.empty()) x["one_sided"] = e.one_sided;
    entries.push_back(x);
  }
  j["entries"] = entries;
  return j.dump(1) + "\n";
}

namespace {
// A number of a certificate field: a JSON number, or "inf", "-inf", "nan" as written.
double certificateNumber(const json& v, const std::string& where) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    const std::string t = v.get<std::string>();
    if (t == "inf") return std::numeric_limits<double>::infinity();
    if (t == "-inf") return -std::numeric_limits<double>::infinity();
    if (t == "nan") return std::numeric_limits<double>::quiet_NaN();
  }
  throw std::invalid_argument(where + ": expected a number (or \"inf\", \"-inf\", \"nan\"), got " +
                              v.dump());
}
// A pair [a, b] of certificate numbers.
std::pair<double, double> certificatePair(const json& e, const char* key,
                                          const std::string& where) {
  const std::string at = where + "." + key;
  if (!e.contains(key)) throw std::invalid_argument(where + ": missing field '" + key + "'");
  const json& v = e[key];
  if (!v.is_array() || v.size() != 2)
    throw std::invalid_argument(at + ": expected a pair [a, b], got " + v.dump());
  return {certificateNumber(v[0], at + "[0]"), certificateNumber(v[1], at + "[1]")};
}
// Field `key` of the object `o` (`where` names o) as a string, an integer or a bool; `fallback`
// when absent. A value of another type is an error naming the field and what it holds.
[[noreturn]] void wrongType(const std::string& where, const char* key, const char* want,
                            const json& v) {
  std::string got = v.dump();
  if (got.size() > 60) got = got.substr(0, 57) + "...";
  throw std::invalid_argument(where + ": field '" + key + "': expected " + want + ", got " + got);
}
std::string stringField(const json& o, const char* key, const std::string& where,
                        const std::string& fallback) {
  if (!o.contains(key)) return fallback;
  if (!o[key].is_string()) wrongType(where, key, "a string", o[key]);
  return o[key].get<std::string>();
}
int intField(const json& o, const char* key, const std::string& where, int fallback) {
  if (!o.contains(key)) return fallback;
  const json& v = o[key];
  if (!v.is_number_integer() || v.get<long long>() < std::numeric_limits<int>::min() ||
      v.get<long long>() > std::numeric_limits<int>::max())
    wrongType(where, key, "an integer", v);
  return v.get<int>();
}
bool boolField(const json& o, const char* key, const std::string& where, bool fallback) {
  if (!o.contains(key)) return fallback;
  if (!o[key].is_boolean()) wrongType(where, key, "true or false", o[key]);
  return o[key].get<bool>();
}
}  // namespace

namespace {

// The uncertain box a certificate records (field `uncertain`, optional); `where`: the field
// being read, for the caller's message on a type error.
void readCertificateBox(const json& j, const std::string& path, CertificateFile& c,
                        std::string& where) {
  if (!j.contains("uncertain")) return;
  where = path + ": field 'uncertain'";
  const json& u = j["uncertain"];
  if (!u.is_object()) throw std::invalid_argument(where + ": expected an object");
  c.corners = intField(u, "corners", where, 1);
  if (u.contains("parameters")) {
    if (!u["parameters"].is_array())
      throw std::invalid_argument(where + ".parameters: expected a list");
    for (std::size_t i = 0; i < u["parameters"].size(); ++i) {
      where = path + ": uncertain.parameters[" + std::to_string(i) + "]";
      const json& p = u["parameters"][i];
      if (!p.is_object()) throw std::invalid_argument(where + ": expected an object");
      UncertainParameter q;
      if (!p.contains("name")) throw std::invalid_argument(where + ": missing field 'name'");
      q.name = stringField(p, "name", where, "");
      std::tie(q.lo, q.hi) = certificatePair(p, "range", where);
      c.parameters.push_back(q);
    }
  }
}

// One entry of a certificate, every field type-checked; `where` names it ("PATH: entries[i]").
CertificateFileEntry readCertificateEntry(const json& e, std::string& where) {
  if (!e.is_object()) throw std::invalid_argument(where + ": expected an object");
  for (const char* key : {"constraint", "status", "t", "enclosure", "bounds"}) {
    if (!e.contains(key)) throw std::invalid_argument(where + ": missing field '" + key + "'");
  }
  CertificateFileEntry x;
  x.constraint = stringField(e, "constraint", where, "");
  where += " (" + x.constraint + ")";
  x.kind = stringField(e, "kind", where, "");
  x.unit = stringField(e, "unit", where, "");
  x.status = stringField(e, "status", where, "");
  if (x.status != "proven" && x.status != "violated" && x.status != "undecided") {
    throw std::invalid_argument(where + ": status '" + x.status +
                                "' is not proven, violated or undecided");
  }
  x.interval = intField(e, "interval", where, -1);
  x.depth = intField(e, "depth", where, 0);
  x.one_sided = stringField(e, "one_sided", where, "");
  if (!x.one_sided.empty() && x.one_sided != "lower") {
    throw std::invalid_argument(where +
                                ": field 'one_sided': expected \"lower\" (or no "
                                "field), got '" +
                                x.one_sided + "'");
  }
  (void)stringField(e, "note", where, "");
  (void)stringField(e, "corner", where, "");
  if (e.contains("witness")) {
    const json& w = e["witness"];
    if (!w.is_object()) wrongType(where, "witness", "an object", w);
    for (const char* key : {"t", "value"}) {
      if (!w.contains(key))
        throw std::invalid_argument(where + ".witness: missing field '" + key + "'");
    }
    x.has_witness = true;
    x.witness_t = certificateNumber(w["t"], where + ".witness.t");
    x.witness_value = certificateNumber(w["value"], where + ".witness.value");
  }
  std::tie(x.t0, x.t1) = certificatePair(e, "t", where);
  std::tie(x.enclosure_lo, x.enclosure_hi) = certificatePair(e, "enclosure", where);
  std::tie(x.lo, x.hi) = certificatePair(e, "bounds", where);
  x.margin = e.contains("margin") ? certificateNumber(e["margin"], where + ".margin") : 0.0;
  return x;
}

}  // namespace

CertificateFile readCertificate(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the certificate file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw std::invalid_argument(path + ": malformed JSON: " + e.what());
  }
  CertificateFile c;
  std::string where = path;  // the field being read, for nlohmann's type errors
  try {
    if (!j.is_object() || !j.contains("format") || j["format"] != "sipline-certificate/1") {
      throw std::invalid_argument(path + ": field 'format' must be \"sipline-certificate/1\"");
    }
    for (const char* key : {"problem_hash", "motion_digest", "summary", "entries"}) {
      if (!j.contains(key)) throw std::invalid_argument(path + ": missing field '" + key + "'");
    }
    c.problem_hash = stringField(j, "problem_hash", path, "");
    refuseLegacyDigest(c.problem_hash, path, "problem_hash",
                       "certify the solution again (sipline certify SOLUTION) after planning it "
                       "again");
    c.motion_digest = stringField(j, "motion_digest", path, "");
    refuseLegacyDigest(c.motion_digest, path, "motion_digest",
                       "certify the solution again (sipline certify SOLUTION)");
    where = path + ": field 'summary'";
    const json& summary = j["summary"];
    if (!summary.is_object()) throw std::invalid_argument(where + ": expected an object");
    c.all_proven = boolField(summary, "all_proven", where, false);
    c.proven = intField(summary, "proven", where, 0);
    c.violated = intField(summary, "violated", where, 0);
    c.undecided = intField(summary, "undecided", where, 0);
    if (summary.contains("seconds")) c.seconds = certificateNumber(summary["seconds"], where);
    where = path;
    c.taylor_order = intField(j, "order", path, kOrderOfFilesWithoutOrder);
    c.max_depth = intField(j, "max_depth", path, 6);
    c.elementary_functions = stringField(j, "elementary_functions", path, "mpfr");
    const std::string scope = stringField(j, "scope", path, "box");
    where = path + ": field 'scope'";
    if (scope != "box" && scope != "point")
      throw std::invalid_argument(where + ": expected \"box\" or \"point\", got '" + scope + "'");
    c.point = stringField(j, "point_certificate_at", path, "");
    if ((scope == "point") != !c.point.empty()) {
      throw std::invalid_argument(path +
                                  ": field 'scope' \"point\" goes with a non-empty "
                                  "'point_certificate_at', \"box\" without one");
    }
    readCertificateBox(j, path, c, where);
    const json& entries = j["entries"];
    if (!entries.is_array()) throw std::invalid_argument(path + ": field 'entries' must be a list");
    for (std::size_t i = 0; i < entries.size(); ++i) {
      where = path + ": entries[" + std::to_string(i) + "]";
      c.entries.push_back(readCertificateEntry(entries[i], where));
    }
  } catch (const json::exception& e) {
    throw std::invalid_argument(where + ": " + e.what());
  }
  return c;
}

namespace {
bool sameNumber(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }
std::string pairText(double a, double b) {
  std::string s = "[";
  s += detail::numberText(a);
  s += ", ";
  s += detail::numberText(b);
  s += "]";
  return s;
}

// At most max_lines lines, then one "... and N more".
class LimitedLines {
 public:
  explicit LimitedLines(int max_lines) : max_lines_(max_lines) {}
  void add(const std::string& line) {
    if (static_cast<int>(lines_.size()) < max_lines_) {
      lines_.push_back(line);
    } else {
      ++more_;
    }
  }
  std::vector<std::string> finish() && {
    if (more_ > 0) lines_.push_back("... and " + std::to_string(more_) + " more");
    return std::move(lines_);
  }

 private:
  int max_lines_;
  int more_ = 0;
  std::vector<std::string> lines_;
};

// The uncertain parameters recorded against those re-derived: their number, each name and range.
void parameterDisagreements(const std::string& path, const CertificateFile& recorded,
                            const Certificate& derived, LimitedLines& out) {
  if (recorded.parameters.size() != derived.parameters.size()) {
    out.add(path + ": records " + std::to_string(recorded.parameters.size()) +
            " uncertain parameters, the problem has " + std::to_string(derived.parameters.size()));
    return;
  }
  for (std::size_t i = 0; i < recorded.parameters.size(); ++i) {
    const auto& a = recorded.parameters[i];
    const auto& b = derived.parameters[i];
    if (a.name != b.name || !sameNumber(a.lo, b.lo) || !sameNumber(a.hi, b.hi)) {
      out.add(path + ": uncertain.parameters[" + std::to_string(i) + "]: records " + a.name +
              " in " + pairText(a.lo, a.hi) + ", re-derived " + b.name + " in " +
              pairText(b.lo, b.hi));
    }
  }
}

// What differs between a recorded entry and its re-derived one (a kind or unit the file does not
// record is not compared): each item "FIELD RECORDED[, re-derived DERIVED]".
std::vector<std::string> entryDisagreements(const CertificateFileEntry& a,
                                            const CertificateEntry& b) {
  std::vector<std::string> what;
  if (a.constraint != b.constraint) what.push_back("constraint '" + a.constraint + "'");
  if (!a.kind.empty() && a.kind != b.kind) what.push_back("kind '" + a.kind + "'");
  if (!a.unit.empty() && a.unit != b.unit) what.push_back("unit '" + a.unit + "'");
  if (a.interval != b.interval) what.push_back("interval " + std::to_string(a.interval));
  if (a.status != toString(b.status)) {
    what.push_back(std::string("status ") + a.status + ", re-derived " + toString(b.status));
  }
  if (!sameNumber(a.enclosure_lo, b.enclosure.lower()) ||
      !sameNumber(a.enclosure_hi, b.enclosure.upper())) {
    what.push_back("enclosure " + pairText(a.enclosure_lo, a.enclosure_hi) + ", re-derived " +
                   pairText(b.enclosure.lower(), b.enclosure.upper()));
  }
  if (!sameNumber(a.lo, b.lo) || !sameNumber(a.hi, b.hi)) {
    what.push_back("bounds " + pairText(a.lo, a.hi) + ", re-derived " + pairText(b.lo, b.hi));
  }
  if (!sameNumber(a.t0, b.t0) || !sameNumber(a.t1, b.t1)) {
    what.push_back("t " + pairText(a.t0, a.t1) + ", re-derived " + pairText(b.t0, b.t1));
  }
  if (a.one_sided != b.one_sided) {
    what.push_back("one_sided '" + a.one_sided + "', re-derived '" + b.one_sided + "'");
  }
  if (!sameNumber(a.margin, b.margin)) {
    what.push_back("margin " + detail::numberText(a.margin) + ", re-derived " +
                   detail::numberText(b.margin));
  }
  return what;
}
}  // namespace

std::vector<std::string> certificateDisagreements(const std::string& path,
                                                  const CertificateFile& recorded,
                                                  const Certificate& derived, int max_lines) {
  LimitedLines out(max_lines);
  if (recorded.point != derived.point) {
    out.add(path + ": certified " + (recorded.point.empty() ? "the box" : "at " + recorded.point) +
            ", re-derived " + (derived.point.empty() ? "for the box" : "at " + derived.point));
  }
  parameterDisagreements(path, recorded, derived, out);
  if (recorded.entries.size() != derived.entries.size()) {
    out.add(path + ": " + std::to_string(recorded.entries.size()) + " entries, the re-derived " +
            "certificate has " + std::to_string(derived.entries.size()));
  }
  const std::size_t n = std::min(recorded.entries.size(), derived.entries.size());
  for (std::size_t i = 0; i < n; ++i) {
    const CertificateEntry& b = derived.entries[i];
    const std::vector<std::string> what = entryDisagreements(recorded.entries[i], b);
    if (what.empty()) continue;
    std::string line = path + ": entries[" + std::to_string(i) + "] (" + b.constraint +
                       (b.interval >= 0 ? ", interval " + std::to_string(b.interval) : "") + "):";
    for (std::size_t k = 0; k < what.size(); ++k) line += (k == 0 ? " " : "; ") + what[k];
    out.add(line);
  }
  if (recorded.proven != derived.proven || recorded.violated != derived.violated ||
      recorded.undecided != derived.undecided || recorded.all_proven != derived.allProven()) {
    out.add(path + ": summary " + std::to_string(recorded.proven) + " proven, " +
            std::to_string(recorded.violated) + " violated, " + std::to_string(recorded.undecided) +
            " undecided" + (recorded.all_proven ? ", all proven" : "") + "; re-derived " +
            std::to_string(derived.proven) + " proven, " + std::to_string(derived.violated) +
            " violated, " + std::to_string(derived.undecided) + " undecided");
  }
  if (recorded.corners != derived.corners && !derived.parameters.empty()) {
    out.add(path + ": " + std::to_string(recorded.corners) + " corners, re-derived " +
            std::to_string(derived.corners));
  }
  return std::move(out).finish();
}

std::string numberText(double v) { return detail::numberText(v); }
std::string numberText(double v, int digits) { return common::numberText(v, digits); }

std::string certificateScope(const Certificate& c) {
  if (!c.point.empty())
    return "point certificate at " + c.point + " (that model only, not the uncertain box)";
  if (c.parameters.empty()) return "the problem's model (no uncertain parameters)";
  std::string s = "the whole uncertain box (";
  for (std::size_t i = 0; i < c.parameters.size(); ++i) {
    const auto& u = c.parameters[i];
    s += (i == 0 ? "" : ", ") + u.name + " in " + pairText(u.lo, u.hi);
  }
  return s + ")";
}

std::string certificateSummary(const Certificate& c) {
  std::ostringstream s;
  if (!c.point.empty()) s << "point certificate at " << c.point << ": ";
  s << c.proven << " proven, " << c.violated << " violated, " << c.undecided << " undecided ("
    << c.entries.size() << " checks, order " << c.taylor_order << ", " << c.elementary_functions
    << ", " << std::fixed << std::setprecision(3) << c.seconds << " s";
  if (!c.parameters.empty()) {
    s << ", " << c.corners << (c.corners == 1 ? " corner" : " corners") << " of "
      << c.parameters.size() << " uncertain parameter" << (c.parameters.size() == 1 ? "" : "s");
  }
  s << ")";
  return s.str();
}

void writeModels(const std::string& path, const Problem& problem, const FigureModels& models) {
  json j;
  j["format"] = "sipline-models/1";
  j["problem_hash"] = problem.hash();
  json sets = json::array();
  if (models.row >= 0) {
    const Row& row = problem.rows()[static_cast<std::size_t>(models.row)];
    j["row"] = row.name;
    j["bounds"] = {detail::jsonNumber(row.lo), detail::jsonNumber(row.hi)};
  } else {
    j["row"] = nullptr;  // a problem without continuous rows
    j["bounds"] = nullptr;
  }
  for (const auto& set : models.sets) {
    json intervals = json::array();
    for (const auto& m : set.intervals) {
      intervals.push_back({{"t", {m.t0, m.t1}},
                           {"center", m.center},
                           {"half_width", m.half_width},
                           {"coefficients", m.coefficients},
                           {"remainder", {m.remainder.lower(), m.remainder.upper()}},
                           {"enclosure", {m.enclosure.lower(), m.enclosure.upper()}},
                           {"sampled", {m.sampled_min, m.sampled_max}}});
    }
    sets.push_back({{"order", set.taylor_order},
                    {"remainder", toString(set.remainder)},
                    {"intervals", intervals}});
  }
  j["models"] = sets;
  writeText(path, j.dump(1) + "\n");
}

void writeModels(const std::string& path, const Problem& problem, const Eigen::VectorXd& x,
                 const std::string& row) {
  writeModels(path, problem, figureModels(problem, x, row));
}

void writeCollisions(const std::string& path, const Problem& problem) {
  const auto vec = [](const Eigen::Vector3d& v) { return json::array({v[0], v[1], v[2]}); };
  json j;
  j["format"] = "sipline-collisions/1";
  j["problem_hash"] = problem.hash();
  json spheres = json::array();
  for (const auto& s : detail::coveringSpheres(problem)) {
    spheres.push_back(
        {{"name", s.name}, {"link", s.link}, {"centre", vec(s.centre)}, {"radius", s.radius}});
  }
  j["spheres"] = spheres;
  json obstacles = json::array();
  for (const ObstacleSpec& o : problem.spec().collisions.obstacles) {
    json x = {{"name", o.name}};
    switch (o.type) {
      case ObstacleType::plane:
        x["type"] = "plane";
        x["point"] = vec(o.point);
        x["normal"] = vec(o.normal);
        break;
      case ObstacleType::sphere:
        x["type"] = "sphere";
        x["centre"] = vec(o.point);
        x["radius"] = o.radius;
        break;
      case ObstacleType::capsule:
        x["type"] = "capsule";
        x["a"] = vec(o.point);
        x["b"] = vec(o.b);
        x["radius"] = o.radius;
        break;
      case ObstacleType::box: {
        x["type"] = "box";
        x["centre"] = vec(o.point);
        x["half_extents"] = vec(o.half_extents);
        const Eigen::Matrix3d r = placementFromXyzRpy(o.point, o.rpy).rotation;
        x["rotation"] = json::array({vec(r.row(0)), vec(r.row(1)), vec(r.row(2))});
        break;
      }
    }
    obstacles.push_back(x);
  }
  j["obstacles"] = obstacles;
  json pairs = json::array();
  for (const auto& p : detail::collisionPairs(problem)) {
    json rows = json::array();
    for (int r : p.rows) rows.push_back(problem.rows()[static_cast<std::size_t>(r)].name);
    pairs.push_back({{"a", p.a}, {"b", p.b}, {"clearance", p.clearance}, {"rows", rows}});
  }
  j["pairs"] = pairs;
  writeText(path, j.dump(1) + "\n");
}

namespace {
// A CSV field (RFC 4180): quoted, its quotes doubled, when it holds a comma, a quote or a line
// break (a URDF name may).
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}
}  // namespace

void writeTrajectory(const std::string& path, const MotionSamples& samples) {
  std::ostringstream out;
  out << std::setprecision(17);
  for (std::size_t c = 0; c < samples.columns.size(); ++c) {
    out << (c == 0 ? "" : ",") << csvField(samples.columns[c]);
  }
  out << '\n';
  for (const auto& row : samples.values) {
    for (std::size_t c = 0; c < row.size(); ++c) out << (c == 0 ? "" : ",") << row[c];
    out << '\n';
  }
  writeText(path, out.str());
}

void writeTrajectory(const std::string& path, const Problem& problem, const Eigen::VectorXd& x,
                     int samples) {
  writeTrajectory(path, sampleMotion(problem, x, samples));
}

}  // namespace sipline::sip
