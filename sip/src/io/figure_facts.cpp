// figures.json: the resolved problem's facts that the figures draw (see plan_files.hpp).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

#include "io/json_number.hpp"
#include "rows/rows.hpp"
#include "sipline/sip/plan_files.hpp"

namespace sipline::sip {

using nlohmann::json;

namespace {

// A contact's numbers from its rows (contact: Row::contact, -1 the root's at `frame`): the
// friction rows' payload (Row::mu, a pyramid face's Row::coef) and the normal-force row's lower
// bound.
void factsFromRows(const Problem& problem, int contact, int frame, ContactFacts& f) {
  for (const Row& r : problem.rows()) {
    if (r.contact != contact || (contact < 0 && r.frame != frame)) continue;
    if (rowTraits(r.type).normal_force) f.min_normal_force = r.lo;
    if (r.mu <= 0.0) continue;
    f.mu = r.mu;
    if (r.coef != std::array<double, 3>{}) f.faces.push_back(r.coef);
  }
  f.friction_model = f.faces.empty() ? "cone" : "pyramid";
}

// p (x, y, 0 in a frame placed at `pose` in the root frame) in the sole frame's x-y plane.
Eigen::Vector2d inSole(const Placement<double>& sole, const Placement<double>& pose,
                       const Eigen::Vector2d& p) {
  const Eigen::Vector3d root =
      pose.rotation * Eigen::Vector3d(p.x(), p.y(), 0.0) + pose.translation;
  const Eigen::Vector3d s = sole.rotation.transpose() * (root - sole.translation);
  return {s.x(), s.y()};
}

ContactFacts rootFacts(const Problem& problem) {
  const ContactSpec& c = problem.spec().constraints.contact;
  ContactFacts f;
  f.name = f.frame = c.frame;
  f.root = true;
  f.polygon = {{c.zmp_x_min, c.zmp_y_min},
               {c.zmp_x_max, c.zmp_y_min},
               {c.zmp_x_max, c.zmp_y_max},
               {c.zmp_x_min, c.zmp_y_max}};
  f.in_sole_frame = f.polygon;
  const Model& model = problem.model();
  int frame = -1;
  for (int i = 0; i < model.numFrames(); ++i) {
    if (model.frame(i).name == c.frame) frame = i;
  }
  factsFromRows(problem, -1, frame, f);
  return f;
}

ContactFacts extraFacts(const Problem& problem, int k) {
  const ExtraContact& c = problem.contacts()[static_cast<std::size_t>(k)];
  const ExtraContactSpec& s = problem.spec().contacts[static_cast<std::size_t>(c.index)];
  ContactFacts f;
  f.name = problem.contactName(k);
  f.frame = problem.model().frame(c.frame).name;
  f.planar = c.type == ContactType::planar;
  f.start = c.start;
  f.end = c.end;
  if (f.planar) f.polygon = s.polygon;
  const Placement<double>& sole = problem.solePlacement();
  for (const Eigen::Vector2d& p : f.planar ? f.polygon : std::vector<Eigen::Vector2d>{{0.0, 0.0}})
    f.in_sole_frame.push_back(inSole(sole, c.target, p));
  factsFromRows(problem, c.index, c.frame, f);
  return f;
}

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// The convex hull, counter-clockwise (Andrew's monotone chain).
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
    h[k++] = p[i];
  }
  h.resize(k - 1);
  return h;
}

}  // namespace

std::vector<ContactFacts> contactFacts(const Problem& problem) {
  std::vector<ContactFacts> out;
  if (problem.spec().constraints.contact.enabled) out.push_back(rootFacts(problem));
  for (int k = 0; k < static_cast<int>(problem.contacts().size()); ++k)
    out.push_back(extraFacts(problem, k));
  return out;
}

std::vector<SupportPhase> supportPhases(const Problem& problem) {
  const std::vector<ContactFacts> contacts = contactFacts(problem);
  if (contacts.empty() || !contacts.front().root) return {};
  std::set<double> ends = {0.0, 1.0};
  for (const ContactFacts& c : contacts) ends.insert({c.start, c.end});
  std::vector<SupportPhase> phases;
  for (auto a = ends.begin(), b = std::next(a); b != ends.end(); ++a, ++b) {
    SupportPhase phase;
    phase.start = *a;
    phase.end = *b;
    const double mid = 0.5 * (*a + *b);
    std::vector<Eigen::Vector2d> points;
    for (const ContactFacts& c : contacts) {
      if (mid < c.start || mid > c.end) continue;
      phase.contacts.push_back(c.name);
      points.insert(points.end(), c.in_sole_frame.begin(), c.in_sole_frame.end());
    }
    phase.hull = convexHull(points);
    // Consecutive phases with the same contacts are one.
    if (!phases.empty() && phases.back().contacts == phase.contacts) {
      phases.back().end = phase.end;
    } else {
      phases.push_back(phase);
    }
  }
  return phases;
}

namespace {

json points(const std::vector<Eigen::Vector2d>& p) {
  json a = json::array();
  for (const Eigen::Vector2d& v : p) a.push_back({v.x(), v.y()});
  return a;
}

json contactJson(const ContactFacts& c) {
  json j = {{"name", c.name},
            {"frame", c.frame},
            {"root", c.root},
            {"type", c.planar ? "planar" : "point"},
            {"window", {c.start, c.end}},
            {"friction_model", c.friction_model},
            {"mu", c.mu},
            {"min_normal_force", detail::jsonNumber(c.min_normal_force)},
            {"in_sole_frame", points(c.in_sole_frame)}};
  if (c.planar) j["polygon"] = points(c.polygon);
  if (!c.faces.empty()) j["faces"] = c.faces;
  return j;
}

}  // namespace

void writeFigureFacts(const std::string& path, const Problem& problem) {
  json j;
  j["format"] = "sipline-figures/1";
  j["problem_hash"] = problem.hash();
  const std::string& urdf = problem.spec().robot.urdf;  // a path, or the URDF text inline
  j["urdf"] = urdf.find('<') != std::string::npos
                  ? urdf
                  : std::filesystem::absolute(urdf).lexically_normal().string();
  j["root"] = problem.model().rootLink();
  j["spline"] = {{"order", problem.splineOrder()},
                 {"knots", std::vector<double>(problem.knots().begin(), problem.knots().end())}};
  json joints = json::array();
  for (const Joint& joint : problem.model().joints()) {
    joints.push_back({{"name", joint.name},
                      {"type", joint.type == JointType::prismatic ? "prismatic" : "revolute"}});
  }
  j["joints"] = joints;
  json rows = json::array();
  for (const Row& r : problem.rows()) {
    json x = {{"name", r.name}, {"kind", toString(r.type)}, {"unit", detail::rowUnit(problem, r)}};
    if (r.frame >= 0) x["frame"] = problem.model().frame(r.frame).name;
    if (r.component >= 0) x["component"] = r.component;
    rows.push_back(x);
  }
  j["rows"] = rows;
  json contacts = json::array();
  for (const ContactFacts& c : contactFacts(problem)) contacts.push_back(contactJson(c));
  j["contacts"] = contacts;
  json phases = json::array();
  for (const SupportPhase& p : supportPhases(problem)) {
    phases.push_back(
        {{"window", {p.start, p.end}}, {"contacts", p.contacts}, {"hull", points(p.hull)}});
  }
  j["support"] = phases;
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << j.dump(1) << "\n";
  out.close();
  if (!out) throw std::runtime_error(path + ": writing failed (disk full?)");
}

}  // namespace sipline::sip
