// JSON and CSV files of the CLI (see io.hpp).
#include "sipline/sip/io.hpp"

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/expressions.hpp"

namespace sipline::sip {

using nlohmann::json;

namespace {
json number(double v) {
  if (std::isfinite(v)) return v;
  return v > 0 ? "inf" : (v < 0 ? "-inf" : "nan");
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << text;
}
}  // namespace

void writeSolution(const std::string& path, const Problem& problem, const PlanResult& result,
                   const PlanOptions& options) {
  json j;
  j["format"] = "sipline-solution/1";
  j["problem"] = {{"file", std::filesystem::absolute(problem.spec().source).lexically_normal().string()},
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
  j["status"] = toString(result.status);
  j["objective"] = result.objective;
  j["options"] = {{"method", toString(options.method)}, {"order", options.order},
                  {"remainder", toString(options.remainder)}, {"grid_points", options.grid_points}};
  j["solver"] = {{"outer_iterations", result.alm.outer_iterations},
                 {"inner_iterations", result.alm.total_inner_iterations},
                 {"max_violation", result.alm.max_violation},
                 {"seconds", result.seconds}};
  j["worst_constraints"] = result.worst;
  writeText(path, j.dump(2) + "\n");
}

SolutionFile readSolution(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the solution file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(path + ": malformed JSON: " + e.what());
  }
  const auto need = [&](const json& obj, const char* key, const std::string& where) -> const json& {
    if (!obj.is_object() || !obj.contains(key)) throw std::invalid_argument(path + ": missing field '" + where + key + "'");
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
    const json& cp = need(j, "control_points", "");
    if (!cp.is_array() || cp.empty() || !cp[0].is_array()) throw std::invalid_argument(path + ": 'control_points' must be a list of rows");
    s.control_points.resize(static_cast<Eigen::Index>(cp.size()), static_cast<Eigen::Index>(cp[0].size()));
    for (std::size_t r = 0; r < cp.size(); ++r) {
      if (!cp[r].is_array() || cp[r].size() != cp[0].size()) throw std::invalid_argument(path + ": 'control_points' rows differ in length");
      for (std::size_t c = 0; c < cp[r].size(); ++c) {
        if (!cp[r][c].is_number()) throw std::invalid_argument(path + ": 'control_points' has a non-number");
        s.control_points(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = cp[r][c].get<double>();
      }
    }
    s.duration = need(j, "duration", "").get<double>();
    if (!(s.duration > 0.0) || !std::isfinite(s.duration)) throw std::invalid_argument(path + ": 'duration' must be positive");
    s.status = j.value("status", "");
    s.objective = j.value("objective", 0.0);
    if (j.contains("options")) {
      s.order = j["options"].value("order", 10);
      s.remainder = j["options"].value("remainder", "rigorous");
      s.method = j["options"].value("method", "taylor");
    }
  } catch (const json::exception& e) {
    throw std::invalid_argument(path + ": " + e.what());
  }
  return s;
}

void writeCertificate(const std::string& path, const Problem& problem, const Certificate& c) {
  json j;
  j["format"] = "sipline-certificate/1";
  j["problem_hash"] = problem.hash();
  j["order"] = c.order;
  j["max_depth"] = c.max_depth;
  j["summary"] = {{"proven", c.proven}, {"violated", c.violated}, {"undecided", c.undecided},
                  {"all_proven", c.allProven()}, {"seconds", c.seconds}};
  json entries = json::array();
  for (const auto& e : c.entries) {
    json x = {{"constraint", e.constraint}, {"kind", e.kind}, {"interval", e.interval},
              {"t", {e.t0, e.t1}}, {"enclosure", {number(e.enclosure.lower()), number(e.enclosure.upper())}},
              {"bounds", {number(e.lo), number(e.hi)}}, {"margin", number(e.margin)},
              {"status", toString(e.status)}, {"depth", e.depth}};
    if (e.status == Status::violated && e.interval >= 0) x["witness"] = {{"t", e.witness_time}, {"value", e.witness_value}};
    entries.push_back(x);
  }
  j["entries"] = entries;
  writeText(path, j.dump(1) + "\n");
}

std::string certificateSummary(const Certificate& c) {
  std::ostringstream s;
  s << c.proven << " proven, " << c.violated << " violated, " << c.undecided << " undecided ("
    << c.entries.size() << " checks, order " << c.order << ", " << std::fixed << std::setprecision(3) << c.seconds << " s)";
  return s.str();
}

void writeModels(const std::string& path, const Problem& problem, const Eigen::VectorXd& x,
                 const std::string& row_name) {
  const auto& rows = problem.rows();
  int row = -1;
  if (!row_name.empty()) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (rows[r].name == row_name) row = static_cast<int>(r);
    }
    if (row < 0) throw std::invalid_argument("--row: no constraint row named '" + row_name + "'");
  } else {
    EvaluateOptions o;
    o.order = 5;
    o.remainder = Remainder::none;
    const Evaluation ev = evaluate(problem, x, o);
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (rows[r].type != RowType::torque) continue;
      const double rel = ev.worst_margin[r] * rows[r].scale;
      if (rel < best) {
        best = rel;
        row = static_cast<int>(r);
      }
    }
    if (row < 0) row = 0;
  }
  json j;
  j["format"] = "sipline-models/1";
  j["row"] = rows[static_cast<std::size_t>(row)].name;
  j["bounds"] = {number(rows[static_cast<std::size_t>(row)].lo), number(rows[static_cast<std::size_t>(row)].hi)};
  json models = json::array();
  for (int order : {5, 10}) {
    for (Remainder rem : {Remainder::none, Remainder::rigorous}) {
      json intervals = json::array();
      for (const auto& m : rowModels(problem, x, row, order, rem)) {
        intervals.push_back({{"t", {m.t0, m.t1}}, {"center", m.center}, {"half_width", m.half_width},
                             {"coefficients", m.coefficients},
                             {"remainder", {m.remainder.lower(), m.remainder.upper()}},
                             {"enclosure", {m.enclosure.lower(), m.enclosure.upper()}},
                             {"sampled", {m.sampled_min, m.sampled_max}}});
      }
      models.push_back({{"order", order}, {"remainder", toString(rem)}, {"intervals", intervals}});
    }
  }
  j["models"] = models;
  writeText(path, j.dump(1) + "\n");
}

void writeTrajectory(const std::string& path, const Problem& problem, const Eigen::VectorXd& x, int samples) {
  const BSpline spline = problem.spline(x);
  const double duration = problem.duration(x);
  const Model& model = problem.model();
  const auto names = model.jointNames();
  std::ostringstream out;
  out << std::setprecision(17) << "t";
  for (const char* pre : {"q", "qd", "qdd", "tau"}) {
    for (const auto& n : names) out << ',' << pre << ':' << n;
  }
  out << ",Fx,Fy,Fz,Mx,My,Mz,zmp_x,zmp_y";
  for (const auto& f : model.frames()) out << ",x:" << f.name << ",y:" << f.name << ",z:" << f.name;
  for (const auto& r : problem.rows()) {
    if (r.type == RowType::hold_position || r.type == RowType::hold_rotation) out << ",err:" << r.name;
  }
  out << '\n';
  Data<double> data(model);
  Workspace<double> ws(model);
  const Placement<double>& sole = problem.solePlacement();
  for (int k = 0; k < std::max(2, samples); ++k) {
    const double t = duration * k / (std::max(2, samples) - 1);
    VectorX<double> q, v, a, jerk;
    jointState(problem, spline, duration, t, &q, &v, &a, &jerk);
    const VectorX<double> tau = rnea(model, data, q, v, a);
    const Eigen::Vector3d f = data.root_wrench.linear, n = data.root_wrench.angular;
    const Eigen::Vector3d F = sole.rotation.transpose() * f;
    const Eigen::Vector3d M = sole.rotation.transpose() * (n - sole.translation.cross(f));
    out << t;
    const std::array<const VectorX<double>*, 4> columns = {&q, &v, &a, &tau};
    for (const VectorX<double>* vec : columns) {
      for (int j = 0; j < vec->size(); ++j) out << ',' << (*vec)[j];
    }
    out << ',' << F[0] << ',' << F[1] << ',' << F[2] << ',' << M[0] << ',' << M[1] << ',' << M[2];
    out << ',' << (F[2] != 0.0 ? -M[1] / F[2] : 0.0) << ',' << (F[2] != 0.0 ? M[0] / F[2] : 0.0);
    forwardKinematics(model, data, q);
    updateFramePlacements(model, data);
    for (const auto& pl : data.frame_placements) {
      out << ',' << pl.translation[0] << ',' << pl.translation[1] << ',' << pl.translation[2];
    }
    Expressions<double> ex;
    computeExpressions(problem, q, v, a, jerk, ws, &ex);
    for (std::size_t r = 0; r < problem.rows().size(); ++r) {
      const auto& row = problem.rows()[r];
      if (row.type == RowType::hold_position || row.type == RowType::hold_rotation) out << ',' << ex.rows[r];
    }
    out << '\n';
  }
  writeText(path, out.str());
}

}  // namespace sipline::sip
