// Problem files: strict YAML reading (yaml-cpp) with the place of every error.
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "sipline/sip/options.hpp"
#include "sipline/sip/problem_spec.hpp"
#include "util/bad_enumerator.hpp"
#include "util/number_text.hpp"

namespace sipline::sip {

std::string SourceLocation::describe() const {
  std::ostringstream s;
  s << (file.empty() ? "<problem>" : file);
  if (line > 0) s << ':' << line << ':' << column;
  if (!key.empty()) s << ": key '" << key << "'";
  return s.str();
}

const char* toString(ContactType t) {
  switch (t) {
    case ContactType::planar:
      return "planar";
    case ContactType::point:
      return "point";
  }
  detail::badEnumerator("toString(ContactType)");
}
const char* toString(ObjectiveType t) {
  switch (t) {
    case ObjectiveType::torque_change_squared:
      return "torque_change_squared";
    case ObjectiveType::torque_squared:
      return "torque_squared";
    case ObjectiveType::none:
      return "none";
  }
  detail::badEnumerator("toString(ObjectiveType)");
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Size limits (docs/problem-format.md): a million obstacles grew the problem to 7.5 GB, 20,000
// frames gave a 345 MB trajectory.csv.
constexpr std::size_t kMaxFrames = 1000;
constexpr std::size_t kMaxObstacles = 1000;
// Every point, length, radius and angle of the geometry (robot.frames, collisions, a payload's
// offset) and every joint position of a posture is at most this in magnitude [m or rad]: the rows
// square and multiply them (|b - a|^2 of a capsule, D^2 of a sphere pair, m c^2 of a payload), and
// past ~1e154 those overflow to inf and inf - inf = NaN. Far beyond any robot's workspace, far
// below overflow. The URDF's origins and position limits have the same bound (urdf.cpp).
constexpr double kMaxLength = 1e6;
// A problem file's size [bytes]: refused beyond it before it is parsed (a YAML document holds
// ~100 times its size in memory; the largest sections allowed, 1000 frames and 1000 obstacles,
// take a few hundred kB).
constexpr std::uintmax_t kMaxProblemBytes = 4u << 20;

void checkProblemSize(std::uintmax_t bytes, const std::string& source) {
  if (bytes > kMaxProblemBytes) {
    throw std::invalid_argument(source + ": the problem file has " + std::to_string(bytes) +
                                " bytes, more than the " + std::to_string(kMaxProblemBytes) +
                                " (4 MiB) a problem file may have");
  }
}

// A YAML mapping being read: knows its dotted path and file, rejects unknown keys.
class Reader {
 public:
  Reader(YAML::Node node, std::string path, const std::string* file)
      : node_(std::move(node)), path_(std::move(path)), file_(file) {
    if (!node_.IsMap()) fail(node_, path_, "expected a mapping");
    checkKeys();
  }

  SourceLocation where(const std::string& key = "") const {
    return locate(key.empty() || !has(key) ? node_ : node_[key], join(key));
  }

  // Every key of the mapping must be among `known`.
  void allowOnly(std::initializer_list<const char*> known) const {
    std::set<std::string> k(known.begin(), known.end());
    for (const auto& kv : node_) {
      const auto name = kv.first.as<std::string>();
      if (!k.count(name)) {
        std::string list;
        for (const auto& n : k) list += (list.empty() ? "" : ", ") + n;
        fail(kv.first, join(name), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node raw(const std::string& key) const { return node_[key]; }

  Reader child(const std::string& key) const {
    if (!has(key)) fail(node_, join(key), "missing required key");
    return {node_[key], join(key), file_};
  }

  template <class T>
  T get(const std::string& key) const {
    if (!has(key)) fail(node_, join(key), "missing required key");
    return convert<T>(node_[key], join(key));
  }
  template <class T>
  T get(const std::string& key, const T& fallback) const {
    return has(key) ? convert<T>(node_[key], join(key)) : fallback;
  }

  double number(const std::string& key, double fallback, double lo = -kInf,
                double hi = kInf) const {
    const double v = get<double>(key, fallback);
    if (has(key) && !(v >= lo && v <= hi)) {
      fail(node_[key], join(key),
           "value " + detail::numberText(v) + " outside [" + detail::numberText(lo) + ", " +
               detail::numberText(hi) + "]");
    }
    return v;
  }
  int integer(const std::string& key, int fallback, OptionRange range) const {
    return integer(key, fallback, range.min, range.max);
  }
  int integer(const std::string& key, int fallback, int lo, int hi) const {
    const int v = get<int>(key, fallback);
    if (!(v >= lo && v <= hi)) {
      fail(node_[key], join(key),
           "value " + std::to_string(v) + " outside [" + std::to_string(lo) + ", " +
               std::to_string(hi) + "]");
    }
    return v;
  }

  template <class T>
  T convert(const YAML::Node& n, const std::string& path) const {
    if constexpr (std::is_same_v<T, double>) {
      if (!n.IsScalar()) fail(n, path, "expected a number");
      const auto s = n.Scalar();
      if (s == "inf" || s == ".inf" || s == "+inf" || s == "+.inf") return kInf;
      if (s == "-inf" || s == "-.inf") return -kInf;
      if (s == ".nan" || s == ".NaN" || s == ".NAN" || s == "nan" || s == "NaN")
        fail(n, path, "NaN is not allowed");
      double v = 0.0;
      try {
        std::size_t used = 0;
        v = std::stod(s, &used);
        if (used != s.size()) throw std::invalid_argument("trailing");
      } catch (const std::exception&) {
        fail(n, path, "expected a number, got '" + s + "'");
      }
      if (std::isnan(v)) fail(n, path, "NaN is not allowed");
      return v;
    } else if constexpr (std::is_same_v<T, int>) {
      if (!n.IsScalar()) fail(n, path, "expected an integer");
      try {
        std::size_t used = 0;
        const int v = std::stoi(n.Scalar(), &used);
        if (used != n.Scalar().size()) throw std::invalid_argument("trailing");
        return v;
      } catch (const std::exception&) {
        fail(n, path, "expected an integer, got '" + n.Scalar() + "'");
      }
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!n.IsScalar()) fail(n, path, "expected true or false");
      const auto s = n.Scalar();
      if (s == "true" || s == "yes" || s == "on") return true;
      if (s == "false" || s == "no" || s == "off") return false;
      fail(n, path, "expected true or false, got '" + s + "'");
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (!n.IsScalar()) fail(n, path, "expected a string");
      return n.Scalar();
    } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
      if (!n.IsSequence()) fail(n, path, "expected a list of names");
      std::vector<std::string> r;
      for (std::size_t i = 0; i < n.size(); ++i)
        r.push_back(convert<std::string>(n[i], path + "[" + std::to_string(i) + "]"));
      return r;
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      if (!n.IsSequence()) fail(n, path, "expected a list of numbers");
      std::vector<double> r;
      for (std::size_t i = 0; i < n.size(); ++i)
        r.push_back(convert<double>(n[i], path + "[" + std::to_string(i) + "]"));
      return r;
    } else {
      static_assert(sizeof(T) == 0, "unsupported type");
    }
  }

  Eigen::Vector3d vector3(const std::string& key, bool allow_null_components) const {
    const auto n = node_[key];
    if (!n.IsSequence() || n.size() != 3)
      fail(n ? n : node_, join(key), "expected a list of 3 numbers");
    Eigen::Vector3d v;
    for (int i = 0; i < 3; ++i) {
      const auto e = n[static_cast<std::size_t>(i)];
      if (allow_null_components && (e.IsNull() || (e.IsScalar() && e.Scalar() == "free"))) {
        v[i] = std::numeric_limits<double>::quiet_NaN();
      } else {
        v[i] = convert<double>(e, join(key) + "[" + std::to_string(i) + "]");
      }
    }
    return v;
  }

  template <class E>
  E choice(const std::string& key, E fallback,
           std::initializer_list<std::pair<const char*, E>> options) const {
    if (!has(key)) return fallback;
    const auto s = get<std::string>(key);
    std::string list;
    for (const auto& [name, value] : options) {
      if (s == name) return value;
      list += (list.empty() ? "" : ", ") + std::string(name);
    }
    fail(node_[key], join(key), "unknown value '" + s + "' (expected one of: " + list + ")");
  }

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const std::string* file() const { return file_; }

  [[noreturn]] void fail(const YAML::Node& n, const std::string& path,
                         const std::string& what) const {
    throw std::invalid_argument(locate(n, path).describe() + ": " + what);
  }

 private:
  std::string join(const std::string& key) const {
    if (key.empty()) return path_;
    return path_.empty() ? key : path_ + "." + key;
  }
  SourceLocation locate(const YAML::Node& n, const std::string& path) const {
    SourceLocation loc;
    loc.file = *file_;
    loc.key = path;
    if (n.IsDefined()) {
      const auto m = n.Mark();
      if (m.line >= 0) {
        loc.line = m.line + 1;
        loc.column = m.column + 1;
      }
    }
    return loc;
  }

  // Every key a plain scalar, none twice (yaml-cpp keeps both and reads the first: silently).
  void checkKeys() const {
    std::map<std::string, int> seen;  // key -> line (1-based)
    for (const auto& kv : node_) {
      if (!kv.first.IsScalar())
        fail(kv.first, path_, "expected a plain key (a name), got a complex key");
      const std::string name = kv.first.Scalar();
      const int line = kv.first.Mark().line + 1;
      if (const auto it = seen.find(name); it != seen.end()) {
        fail(kv.first, join(name),
             "duplicate key (first at line " + std::to_string(it->second) + ", again at line " +
                 std::to_string(line) + ")");
      }
      seen.emplace(name, line);
    }
  }

  YAML::Node node_;
  std::string path_;
  const std::string* file_;
};

// `max_entries`: the most entries the list may have (docs/problem-format.md), checked before any
// is read, so that a huge list is refused before the problem allocates for it.
std::vector<Reader> listOfMaps(const Reader& r, const std::string& key,
                               std::size_t max_entries = static_cast<std::size_t>(-1)) {
  std::vector<Reader> out;
  if (!r.has(key)) return out;
  const auto n = r.raw(key);
  const std::string path = r.path().empty() ? key : r.path() + "." + key;
  if (!n.IsSequence()) r.fail(n, path, "expected a list");
  if (n.size() > max_entries) {
    r.fail(n, path,
           "at most " + std::to_string(max_entries) + " entries, got " + std::to_string(n.size()));
  }
  for (std::size_t i = 0; i < n.size(); ++i)
    out.emplace_back(n[i], path + "[" + std::to_string(i) + "]", r.file());
  return out;
}

// friction_model (cone | pyramid) and pyramid_sides (3 .. 64, only with the pyramid) of a
// contact's map.
template <class Spec>
void readFrictionModel(const Reader& r, Spec& s) {
  s.friction_model = r.choice("friction_model", FrictionModel::cone,
                              {{"cone", FrictionModel::cone}, {"pyramid", FrictionModel::pyramid}});
  if (r.has("pyramid_sides") && s.friction_model != FrictionModel::pyramid) {
    r.fail(r.raw("pyramid_sides"), r.path() + ".pyramid_sides",
           "pyramid_sides needs friction_model: pyramid");
  }
  s.pyramid_sides = r.integer("pyramid_sides", 4, 3, 64);
}

// constraints.joint_limits.
void readJointLimits(const Reader& j, JointLimitSpec& out) {
  j.allowOnly({"position", "velocity", "acceleration", "position_margin"});
  out.position = j.get<bool>("position", true);
  out.velocity = j.get<bool>("velocity", true);
  out.acceleration = j.number("acceleration", kInf, 0.0, kInf);
  out.position_margin = j.number("position_margin", 0.0, 0.0, 1.0);
}

// constraints.torque_limits: the scale and the per-joint overrides.
void readTorqueLimits(const Reader& t, TorqueLimitSpec& out) {
  t.allowOnly({"enabled", "scale", "limits"});
  out.enabled = t.get<bool>("enabled", true);
  out.scale = t.number("scale", 1.0, 1e-9, 1e9);
  out.where = t.where();
  if (!t.has("limits")) return;
  const auto l = t.child("limits");
  for (const auto& kv : l.node()) {
    const auto name = kv.first.as<std::string>();
    const double v = l.convert<double>(kv.second, l.path() + "." + name);
    if (!(v > 0.0)) l.fail(kv.second, l.path() + "." + name, "torque limit must be positive");
    out.override_limits[name] = v;
  }
}

// constraints.torque_change and constraints.power_limits: a bound `max` on some joints.
template <class Spec>
void readJointBound(const Reader& t, Spec& out) {
  t.allowOnly({"joints", "max"});
  out.joints = t.get<std::vector<std::string>>("joints", {});
  out.max = t.number("max", kInf, 1e-12, kInf);
  out.where = t.where("joints");
}

// constraints.contact: the root's contact (its friction, normal force, ZMP box and CoP margin).
void readRootContact(const Reader& k, ContactSpec& s) {
  k.allowOnly({"frame", "friction", "friction_model", "pyramid_sides", "min_normal_force", "zmp_x",
               "zmp_y", "cop_margin", "torsion"});
  s.enabled = true;
  s.frame = k.get<std::string>("frame");
  s.where = k.where("frame");
  s.friction = k.number("friction", 0.7, 0.0, 10.0);
  readFrictionModel(k, s);
  s.min_normal_force = k.number("min_normal_force", 0.0, 0.0, kInf);
  for (const char* axis : {"zmp_x", "zmp_y"}) {
    if (!k.has(axis)) continue;
    const auto v = k.get<std::vector<double>>(axis);
    if (v.size() != 2 || !(v[0] < v[1]))
      k.fail(k.raw(axis), k.path() + "." + axis, "expected [min, max] with min < max");
    (axis[4] == 'x' ? s.zmp_x_min : s.zmp_y_min) = v[0];
    (axis[4] == 'x' ? s.zmp_x_max : s.zmp_y_max) = v[1];
  }
  s.torsion = k.get<bool>("torsion", false);
  s.cop_margin = k.number("cop_margin", 0.0, 0.0, 1.0);
  const double half = 0.5 * std::min(s.zmp_x_max - s.zmp_x_min, s.zmp_y_max - s.zmp_y_min);
  if (!(s.cop_margin < half)) {
    k.fail(k.raw("cop_margin"), k.path() + ".cop_margin",
           "the margin must be less than half the ZMP range's narrower side (" +
               detail::numberText(half) + " m), got " + detail::numberText(s.cop_margin));
  }
}

// One entry of constraints.hold_pose.
HoldPoseSpec readHoldPose(const Reader& h) {
  h.allowOnly({"frame", "position", "orientation", "position_tolerance", "orientation_tolerance"});
  HoldPoseSpec s;
  s.frame = h.get<std::string>("frame");
  s.where = h.where("frame");
  s.position = h.get<bool>("position", true);
  s.orientation = h.get<bool>("orientation", true);
  s.position_tolerance = h.number("position_tolerance", 1e-3, 1e-12, 10.0);
  s.orientation_tolerance = h.number("orientation_tolerance", 1e-2, 1e-12, 2.0);
  return s;
}

// One entry of constraints.frame_box.
FrameBoxSpec readFrameBox(const Reader& b) {
  b.allowOnly({"frame", "min", "max"});
  FrameBoxSpec s;
  s.frame = b.get<std::string>("frame");
  s.where = b.where("frame");
  if (b.has("min")) s.min = b.vector3("min", false);
  if (b.has("max")) s.max = b.vector3("max", false);
  for (int i = 0; i < 3; ++i) {
    if (!(s.min[i] < s.max[i]))
      b.fail(b.node(), b.path(), "frame_box needs min < max on every axis");
  }
  return s;
}

// One entry of constraints.at_instants.
InstantSpec readInstant(const Reader& a) {
  a.allowOnly({"frame", "at", "position", "velocity", "tolerance"});
  InstantSpec s;
  s.frame = a.get<std::string>("frame");
  s.where = a.where("frame");
  s.at = a.number("at", 0.5, 0.0, 1.0);
  if (a.has("position")) s.position = a.vector3("position", true);
  if (a.has("velocity")) s.velocity = a.vector3("velocity", true);
  if (!s.position && !s.velocity)
    a.fail(a.node(), a.path(), "an instant constraint needs 'position' or 'velocity'");
  s.tolerance = a.number("tolerance", 1e-3, 1e-12, 10.0);
  return s;
}

void readConstraints(const Reader& c, ConstraintsSpec& out) {
  c.allowOnly({"joint_limits", "torque_limits", "torque_change", "power_limits", "contact",
               "hold_pose", "frame_box", "at_instants"});
  if (c.has("joint_limits")) readJointLimits(c.child("joint_limits"), out.joint_limits);
  if (c.has("torque_limits")) readTorqueLimits(c.child("torque_limits"), out.torque_limits);
  if (c.has("torque_change")) readJointBound(c.child("torque_change"), out.torque_change);
  if (c.has("power_limits")) readJointBound(c.child("power_limits"), out.power_limits);
  if (c.has("contact")) readRootContact(c.child("contact"), out.contact);
  for (const auto& h : listOfMaps(c, "hold_pose")) out.hold_pose.push_back(readHoldPose(h));
  for (const auto& b : listOfMaps(c, "frame_box")) out.frame_box.push_back(readFrameBox(b));
  for (const auto& a : listOfMaps(c, "at_instants")) out.at_instants.push_back(readInstant(a));
}

void readSpline(const Reader& s, ProblemSpec& p) {
  s.allowOnly({"order", "control_points", "knots"});
  p.spline.order = s.integer("order", 5, 1, 12);
  p.spline.control_points = s.integer("control_points", 14, 1, 1000);
  if (p.spline.control_points < p.spline.order) {
    s.fail(s.raw("control_points"), "spline.control_points",
           "needs at least 'order' (" + std::to_string(p.spline.order) + ") control points");
  }
  if (s.has("knots") && !(s.raw("knots").IsScalar() && s.raw("knots").Scalar() == "uniform")) {
    p.spline.knots = s.get<std::vector<double>>("knots");
    const auto need = static_cast<std::size_t>(p.spline.control_points + p.spline.order);
    if (p.spline.knots.size() != need) {
      s.fail(s.raw("knots"), "spline.knots",
             "expected " + std::to_string(need) + " knots (control_points + order), got " +
                 std::to_string(p.spline.knots.size()));
    }
    for (std::size_t i = 1; i < p.spline.knots.size(); ++i) {
      if (p.spline.knots[i] < p.spline.knots[i - 1])
        s.fail(s.raw("knots"), "spline.knots", "knots must be non-decreasing");
    }
  }
}

void readDuration(const Reader& d, ProblemSpec& p) {
  d.allowOnly({"min", "max", "initial"});
  p.duration.min = d.number("min", 0.5, 1e-6, 1e6);
  p.duration.max = d.number("max", 5.0, 1e-6, 1e6);
  if (!(p.duration.min <= p.duration.max)) d.fail(d.node(), "duration", "needs min <= max");
  p.duration.initial =
      d.number("initial", 0.5 * (p.duration.min + p.duration.max), p.duration.min, p.duration.max);
}

// A posture (boundary.start_posture, boundary.end_posture, an initial_guess posture): joint ->
// position, each finite and at most kMaxLength in magnitude (rad or m). A URDF's position limits
// are within that range too (urdf.cpp); a continuous joint has none, and a posture of 1e100 rad
// there made sin and cos of the Taylor models NaN, an error that named nothing.
std::map<std::string, double> readPosture(const Reader& q) {
  std::map<std::string, double> out;
  for (const auto& kv : q.node()) {
    const auto name = kv.first.as<std::string>();
    const std::string path = q.path() + "." + name;
    const double v = q.convert<double>(kv.second, path);
    if (!(std::fabs(v) <= kMaxLength)) {
      q.fail(kv.second, path,
             detail::numberText(v) + " is out of range: a joint position is at most " +
                 detail::numberText(kMaxLength) +
                 " in magnitude (rad or m; larger ones overflow the dynamics' products)");
    }
    out[name] = v;
  }
  return out;
}

void readBoundary(const Reader& b, ProblemSpec& p) {
  b.allowOnly({"rest_at_start", "rest_at_end", "start_posture", "fix_start_posture",
               "end_at_start_posture", "end_posture"});
  p.boundary.rest_at_start = b.get<bool>("rest_at_start", true);
  p.boundary.rest_at_end = b.get<bool>("rest_at_end", true);
  p.boundary.fix_start_posture = b.get<bool>("fix_start_posture", true);
  p.boundary.end_at_start_posture = b.get<bool>("end_at_start_posture", true);
  p.boundary.where = b.where("start_posture");
  p.boundary.where_end = b.where("end_posture");
  if (b.has("start_posture")) p.boundary.start_posture = readPosture(b.child("start_posture"));
  if (b.has("end_posture")) p.boundary.end_posture = readPosture(b.child("end_posture"));
}

void readObjective(const Reader& o, ProblemSpec& p) {
  o.allowOnly({"type", "weight", "joints", "contact_wrench_weight", "track"});
  p.objective.type = o.choice("type", ObjectiveType::torque_change_squared,
                              {{"torque_change_squared", ObjectiveType::torque_change_squared},
                               {"torque_squared", ObjectiveType::torque_squared},
                               {"none", ObjectiveType::none}});
  p.objective.weight = o.number("weight", 1.0, 0.0, 1e12);
  p.objective.joints = o.get<std::vector<std::string>>("joints", {});
  p.objective.contact_wrench_weight = o.number("contact_wrench_weight", 0.0, 0.0, 1e12);
  if (o.has("track")) {
    // objective.track: {motion: FILE, weight: w, interpolation: KIND}; the file is read (and its
    // joints, duration and start checked) when the problem is resolved.
    const Reader t = o.child("track");
    t.allowOnly({"motion", "weight", "interpolation"});
    TrackSpec& track = p.objective.track;
    track.where = t.where();
    track.motion = t.get<std::string>("motion");
    track.where_motion = t.where("motion");
    if (track.motion.empty()) {
      throw std::invalid_argument(track.where_motion.describe() + ": an empty file name");
    }
    if (std::filesystem::path(track.motion).is_relative()) {
      track.motion = (std::filesystem::path(p.base_dir) / track.motion).lexically_normal().string();
    }
    track.interpolation = t.get<std::string>("interpolation", "");
    track.where_interpolation = t.where("interpolation");
    const SourceLocation where_weight = t.where("weight");
    track.weight = t.get<double>("weight");
    if (!(track.weight > 0.0) || !std::isfinite(track.weight) || track.weight > 1e12) {
      throw std::invalid_argument(where_weight.describe() + ": value " +
                                  detail::numberText(track.weight) +
                                  " is not in (0, 1e12] (the weight of the deviation from the "
                                  "motion, 1 / (rad^2 s))");
    }
  }
}

// An option's key, when present: its value (checked for its type here, for its range by the
// options' IsValid at the end of the reading) into each field of `fields`, and the key's place
// into the sources under each field's qualified name (options.hpp).
template <class T>
void fillOption(const Reader& r, const std::string& key, const T& value, ProblemSpec& p,
                std::initializer_list<std::pair<const char*, T*>> fields) {
  for (const auto& [name, field] : fields) {
    *field = value;
    p.option_sources.set(name, r.where(key).describe());
  }
}
template <class T>
void fillOption(const Reader& r, const std::string& key, ProblemSpec& p,
                std::initializer_list<std::pair<const char*, T*>> fields) {
  if (r.has(key)) fillOption(r, key, r.get<T>(key), p, fields);
}

// evaluation: the problem's intervals (subdivisions) and the options of evaluate and plan.
void readEvaluation(const Reader& e, ProblemSpec& p) {
  e.allowOnly({"method", "order", "remainder", "subdivisions", "max_subdivisions", "grid_points",
               "interval_depth", "threads"});
  PlanOptions& plan = p.plan;
  EvaluateOptions& ev = p.evaluate;
  if (e.has("method")) {
    const auto m = e.choice("method", ev.method,
                            {{"taylor", EvaluationMethod::taylor},
                             {"grid", EvaluationMethod::grid},
                             {"interval", EvaluationMethod::interval}});
    fillOption(e, "method", m, p, {{"EvaluateOptions::method", &ev.method}});
    // plan: taylor or grid (the interval method evaluates; the optimiser then uses taylor)
    fillOption(e, "method", m == EvaluationMethod::grid ? m : EvaluationMethod::taylor, p,
               {{"PlanOptions::method", &plan.method}});
  }
  fillOption<int>(e, "order", p,
                  {{"PlanOptions::taylor_order", &plan.taylor_order},
                   {"EvaluateOptions::taylor_order", &ev.taylor_order}});
  if (e.has("remainder")) {
    fillOption(e, "remainder",
               e.choice("remainder", ev.remainder,
                        {{"none", RemainderMode::none},
                         {"truncation", RemainderMode::truncation},
                         {"rigorous", RemainderMode::rigorous}}),
               p, {{"EvaluateOptions::remainder", &ev.remainder}});
  }
  p.evaluation.subdivisions = e.integer("subdivisions", 1, ranges::kSubdivisions);
  // The refinement budget: the key, else the default or the floor `subdivisions` if more.
  plan.max_subdivisions = std::max(plan.max_subdivisions, p.evaluation.subdivisions);
  fillOption<int>(e, "max_subdivisions", p,
                  {{"PlanOptions::max_subdivisions", &plan.max_subdivisions}});
  fillOption<int>(e, "grid_points", p,
                  {{"PlanOptions::grid_points", &plan.grid_points},
                   {"EvaluateOptions::grid_points", &ev.grid_points}});
  fillOption<int>(e, "interval_depth", p,
                  {{"EvaluateOptions::interval_depth", &ev.interval_depth}});
  fillOption<int>(e, "threads", p,
                  {{"PlanOptions::alm.threads", &plan.alm.threads},
                   {"PlanOptions::certification.threads", &plan.certification.threads},
                   {"EvaluateOptions::threads", &ev.threads},
                   {"CertifyOptions::threads", &p.certify.threads}});
}

// solver: the optimiser's options (PlanOptions::alm and the plan's tightening and Jacobians).
void readSolver(const Reader& s, ProblemSpec& p) {
  s.allowOnly({"max_outer_iterations", "max_inner_iterations", "constraint_tolerance",
               "initial_penalty", "penalty_growth", "max_penalty", "time_limit",
               "tighten_by_remainder", "jacobian", "line_search"});
  AlmOptions& a = p.plan.alm;
  fillOption<int>(s, "max_outer_iterations", p,
                  {{"PlanOptions::alm.max_outer_iterations", &a.max_outer_iterations}});
  fillOption<int>(s, "max_inner_iterations", p,
                  {{"PlanOptions::alm.max_inner_iterations", &a.max_inner_iterations}});
  fillOption<double>(s, "constraint_tolerance", p,
                     {{"PlanOptions::alm.constraint_tolerance", &a.constraint_tolerance}});
  fillOption<double>(s, "initial_penalty", p,
                     {{"PlanOptions::alm.initial_penalty", &a.initial_penalty}});
  fillOption<double>(s, "penalty_growth", p,
                     {{"PlanOptions::alm.penalty_growth", &a.penalty_growth}});
  fillOption<double>(s, "max_penalty", p, {{"PlanOptions::alm.max_penalty", &a.max_penalty}});
  fillOption<double>(s, "time_limit", p, {{"PlanOptions::alm.time_limit", &a.time_limit}});
  fillOption<bool>(s, "tighten_by_remainder", p,
                   {{"PlanOptions::tighten_by_remainder", &p.plan.tighten_by_remainder}});
  if (s.has("jacobian")) {
    fillOption(s, "jacobian",
               s.choice("jacobian", p.plan.jacobian,
                        {{"auto", JacobianMode::automatic},
                         {"analytic", JacobianMode::analytic},
                         {"jet", JacobianMode::jet}}),
               p, {{"PlanOptions::jacobian", &p.plan.jacobian}});
  }
  if (s.has("line_search")) {
    fillOption(s, "line_search",
               s.choice("line_search", a.line_search,
                        {{"bisection", LineSearch::bisection},
                         {"cubic", LineSearch::cubic},
                         {"quadratic", LineSearch::quadratic}}),
               p, {{"PlanOptions::alm.line_search", &a.line_search}});
  }
}

// certification: the options of certify, and of the certificate at the end of a plan.
void readCertification(const Reader& c, ProblemSpec& p) {
  c.allowOnly({"order", "max_depth"});
  fillOption<int>(
      c, "order", p,
      {{"CertifyOptions::taylor_order", &p.certify.taylor_order},
       {"PlanOptions::certification.taylor_order", &p.plan.certification.taylor_order}});
  fillOption<int>(c, "max_depth", p,
                  {{"CertifyOptions::max_depth", &p.certify.max_depth},
                   {"PlanOptions::certification.max_depth", &p.plan.certification.max_depth}});
}

// The options' one validation (IsValid), its messages naming each value's key and place; then
// the refinement budget against the floor (the problem's subdivisions).
void checkOptions(const ProblemSpec& p) {
  std::string error;
  if (!p.plan.IsValid(&error, p.option_sources) || !p.evaluate.IsValid(&error, p.option_sources) ||
      !p.certify.IsValid(&error, p.option_sources)) {
    throw std::invalid_argument(error);
  }
  if (p.plan.max_subdivisions < p.evaluation.subdivisions) {
    throw std::invalid_argument(
        p.option_sources.of("PlanOptions::max_subdivisions") + ": value " +
        std::to_string(p.plan.max_subdivisions) + " below evaluation.subdivisions (" +
        std::to_string(p.evaluation.subdivisions) + "): the refinement budget starts at the floor");
  }
}

// A length or coordinate of the geometry within [-kMaxLength, kMaxLength] (finite), else an error
// at `node` naming `path`.
void checkLength(const Reader& r, const YAML::Node& node, const std::string& path, double v) {
  if (!std::isfinite(v)) r.fail(node, path, "expected finite numbers");
  if (std::fabs(v) > kMaxLength) {
    r.fail(node, path,
           detail::numberText(v) +
               " is too large: every point, length, radius and angle of the "
               "geometry is at most " +
               detail::numberText(kMaxLength) +
               " in magnitude (m or rad; their squares and products must not overflow)");
  }
}

// collisions: (docs/problem-format.md, "collisions").
double positiveRadius(const Reader& r, const std::string& key) {
  const double v = r.get<double>(key);
  if (!(std::isfinite(v) && v > 0.0)) {
    r.fail(r.raw(key), r.path() + "." + key,
           "a radius must be finite and > 0, got " + detail::numberText(v));
  }
  checkLength(r, r.raw(key), r.path() + "." + key, v);
  return v;
}

// A point or direction of the geometry (collisions, robot.frames, a payload's offset): three
// finite numbers, each at most kMaxLength in magnitude.
Eigen::Vector3d finiteVector(const Reader& r, const std::string& key) {
  if (!r.has(key)) r.fail(r.node(), r.path() + "." + key, "missing required key");
  const Eigen::Vector3d v = r.vector3(key, false);
  for (int k = 0; k < 3; ++k) checkLength(r, r.raw(key), r.path() + "." + key, v[k]);
  return v;
}

// robot.frames: a list of {name, parent, xyz, rpy}, the URDF <origin> convention.
void readFrames(const Reader& robot, RobotSpec& out) {
  for (const auto& f : listOfMaps(robot, "frames", kMaxFrames)) {
    f.allowOnly({"name", "parent", "xyz", "rpy"});
    FrameSpec s;
    s.name = f.get<std::string>("name");
    if (s.name.empty()) f.fail(f.raw("name"), f.path() + ".name", "a frame needs a name");
    s.parent = f.get<std::string>("parent");
    s.where = f.where("name");
    s.where_parent = f.where("parent");
    for (const char* key : {"xyz", "rpy"}) {
      if (!f.has(key)) continue;
      (key[0] == 'x' ? s.xyz : s.rpy) = finiteVector(f, key);
    }
    out.frames.push_back(s);
  }
}

// collisions.geometry[i]: a link's covering spheres and capsules.
LinkGeometrySpec readLinkGeometry(const Reader& g) {
  g.allowOnly({"link", "replace", "spheres", "capsules"});
  LinkGeometrySpec s;
  s.link = g.get<std::string>("link");
  s.where = g.where("link");
  s.replace = g.get<bool>("replace", false);
  for (const auto& sp : listOfMaps(g, "spheres")) {
    sp.allowOnly({"centre", "radius"});
    s.sphere_centres.push_back(finiteVector(sp, "centre"));
    s.sphere_radii.push_back(positiveRadius(sp, "radius"));
  }
  for (const auto& cp : listOfMaps(g, "capsules")) {
    cp.allowOnly({"a", "b", "radius"});
    const Eigen::Vector3d a = finiteVector(cp, "a"), b = finiteVector(cp, "b");
    if (!((a - b).norm() > 0.0)) {
      cp.fail(cp.raw("b"), cp.path() + ".b",
              "degenerate capsule: a and b are the same point (give a sphere)");
    }
    s.capsule_a.push_back(a);
    s.capsule_b.push_back(b);
    s.capsule_radii.push_back(positiveRadius(cp, "radius"));
  }
  if (s.replace && s.sphere_radii.empty() && s.capsule_radii.empty()) {
    g.fail(g.raw("replace"), g.path() + ".replace", "replace: true needs spheres or capsules");
  }
  return s;
}

// The shape keys of an obstacle of type s.type (plane, sphere, capsule, box).
void readObstacleShape(const Reader& o, ObstacleSpec& s) {
  switch (s.type) {
    case ObstacleType::plane:
      o.allowOnly({"name", "type", "point", "normal"});
      s.point = finiteVector(o, "point");
      s.normal = finiteVector(o, "normal");
      if (!(s.normal.norm() > 0.0))
        o.fail(o.raw("normal"), o.path() + ".normal", "the normal must not be zero");
      s.normal.normalize();
      break;
    case ObstacleType::sphere:
      o.allowOnly({"name", "type", "centre", "radius"});
      s.point = finiteVector(o, "centre");
      s.radius = positiveRadius(o, "radius");
      break;
    case ObstacleType::capsule:
      o.allowOnly({"name", "type", "a", "b", "radius"});
      s.point = finiteVector(o, "a");
      s.b = finiteVector(o, "b");
      if (!((s.point - s.b).norm() > 0.0)) {
        o.fail(o.raw("b"), o.path() + ".b",
               "degenerate capsule: a and b are the same point (give a sphere)");
      }
      s.radius = positiveRadius(o, "radius");
      break;
    case ObstacleType::box:
      o.allowOnly({"name", "type", "centre", "half_extents", "rpy"});
      s.point = finiteVector(o, "centre");
      s.half_extents = finiteVector(o, "half_extents");
      if (o.has("rpy")) s.rpy = finiteVector(o, "rpy");
      for (int k = 0; k < 3; ++k) {
        if (!(s.half_extents[k] > 0.0)) {
          o.fail(o.raw("half_extents"), o.path() + ".half_extents",
                 std::string(s.half_extents[k] < 0.0 ? "a negative half-extent"
                                                     : "degenerate box: a half-extent of 0") +
                     " (component " + std::to_string(k) +
                     "); half-extents are half the box's size, each > 0 [m]");
        }
      }
      break;
  }
}

// collisions.obstacles[i]; `names`: the obstacles' names so far (each once).
ObstacleSpec readObstacle(const Reader& o, std::set<std::string>& names) {
  ObstacleSpec s;
  s.name = o.get<std::string>("name");
  s.where = o.where("name");
  if (!names.insert(s.name).second)
    o.fail(o.raw("name"), o.path() + ".name", "duplicate obstacle name '" + s.name + "'");
  s.type = o.choice<ObstacleType>("type", ObstacleType::sphere,
                                  {{"plane", ObstacleType::plane},
                                   {"sphere", ObstacleType::sphere},
                                   {"capsule", ObstacleType::capsule},
                                   {"box", ObstacleType::box}});
  if (!o.has("type")) o.get<std::string>("type");  // required: the missing-key error
  readObstacleShape(o, s);
  return s;
}

// collisions.self: all, except (pairs of link names, each with its place) and clearance.
void readSelfPairs(const Reader& self, CollisionsSpec& out) {
  self.allowOnly({"all", "except", "clearance"});
  out.self_all = self.get<bool>("all", false);
  if (self.has("clearance")) out.self_clearance = self.number("clearance", 0.0, 0.0, 10.0);
  if (!self.has("except")) return;
  const YAML::Node list = self.raw("except");
  const std::string path = self.path() + ".except";
  if (!list.IsSequence()) self.fail(list, path, "expected a list of [link, link] pairs");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string at = path + "[" + std::to_string(i) + "]";
    if (!e.IsSequence() || e.size() != 2 || !e[0].IsScalar() || !e[1].IsScalar()) {
      self.fail(e, at, "expected a pair of link names [a, b]");
    }
    if (e[0].Scalar() == e[1].Scalar()) {
      self.fail(e, at,
                "a pair of one link with itself ('" + e[0].Scalar() +
                    "'): a link is never checked against itself; name two links");
    }
    out.self_except.emplace_back(e[0].Scalar(), e[1].Scalar());
    SourceLocation w = self.where("except");
    w.key = at;
    if (e.Mark().line >= 0) {
      w.line = e.Mark().line + 1;
      w.column = e.Mark().column + 1;
    }
    out.where_except.push_back(w);
  }
}

void readCollisions(const Reader& c, CollisionsSpec& out) {
  c.allowOnly({"clearance", "max_excess", "geometry", "obstacles", "pairs", "self"});
  out.where = c.where();
  out.clearance = c.number("clearance", 0.0, 0.0, 10.0);
  out.max_excess = c.number("max_excess", 0.01, 1e-6, 1.0);
  for (const auto& g : listOfMaps(c, "geometry")) out.geometry.push_back(readLinkGeometry(g));
  std::set<std::string> names;
  for (const auto& o : listOfMaps(c, "obstacles", kMaxObstacles))
    out.obstacles.push_back(readObstacle(o, names));
  for (const auto& p : listOfMaps(c, "pairs")) {
    p.allowOnly({"a", "b", "clearance"});
    CollisionPairSpec s;
    s.a = p.get<std::string>("a");
    s.b = p.get<std::string>("b");
    s.where = p.where();
    s.where_a = p.where("a");
    s.where_b = p.where("b");
    if (p.has("clearance")) s.clearance = p.number("clearance", 0.0, 0.0, 10.0);
    out.pairs.push_back(std::move(s));
  }
  if (c.has("self")) readSelfPairs(c.child("self"), out);
}

// A list of [x, y] pairs: a convex polygon with at least 3 vertices and positive area, returned
// counter-clockwise (a clockwise list is reversed).
std::vector<Eigen::Vector2d> readPolygon(const Reader& r, const std::string& key) {
  const YAML::Node n = r.raw(key);
  const std::string path = r.path() + "." + key;
  if (!n.IsSequence() || n.size() < 3)
    r.fail(n, path, "expected a list of at least 3 vertices [x, y] (m)");
  std::vector<Eigen::Vector2d> v;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string at = path + "[" + std::to_string(i) + "]";
    if (!n[i].IsSequence() || n[i].size() != 2) r.fail(n[i], at, "expected a vertex [x, y] (m)");
    const double x = r.convert<double>(n[i][0], at + "[0]");
    const double y = r.convert<double>(n[i][1], at + "[1]");
    if (!std::isfinite(x) || !std::isfinite(y)) r.fail(n[i], at, "a vertex must be finite");
    v.emplace_back(x, y);
  }
  const auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& c) {
    return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
  };
  double area = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i)
    area += cross(Eigen::Vector2d::Zero(), v[i], v[(i + 1) % v.size()]);
  if (area < 0.0) std::reverse(v.begin(), v.end());
  // Convex: every vertex not on an edge strictly left of it (no collinear or repeated vertex).
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d& a = v[i];
    const Eigen::Vector2d& b = v[(i + 1) % v.size()];
    for (std::size_t k = 0; k < v.size(); ++k) {
      if (k == i || k == (i + 1) % v.size()) continue;
      if (!(cross(a, b, v[k]) > 0.0))
        r.fail(n, path, "the polygon must be convex, with no repeated or collinear vertices");
    }
  }
  return v;
}

// A planar contact's cop_margin (less than the distance of the polygon's vertex mean, inside a
// convex polygon, to its nearest edge: the shrunk polygon then holds that point) and torsion (the
// closed form needs a rectangle along the frame's axes).
void readPlanarMargins(const Reader& t, ExtraContactSpec& s) {
  s.cop_margin = t.number("cop_margin", 0.0, 0.0, 1.0);
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& v : s.polygon) mean += v / static_cast<double>(s.polygon.size());
  double room = std::numeric_limits<double>::infinity();
  for (std::size_t e = 0; e < s.polygon.size(); ++e) {
    const Eigen::Vector2d a = s.polygon[e];
    const Eigen::Vector2d d = (s.polygon[(e + 1) % s.polygon.size()] - a).normalized();
    room = std::min(room, std::abs(d.x() * (mean - a).y() - d.y() * (mean - a).x()));
  }
  if (!(s.cop_margin < room)) {
    t.fail(
        t.raw("cop_margin"), t.path() + ".cop_margin",
        "the margin must be less than the distance of the polygon's centre to its nearest edge (" +
            detail::numberText(room) + " m), got " + detail::numberText(s.cop_margin));
  }
  s.torsion = t.get<bool>("torsion", false);
  if (!s.torsion) return;
  const auto [xl, xh] = std::minmax({s.polygon[0].x(), s.polygon[1].x(), s.polygon.back().x()});
  const auto [yl, yh] = std::minmax({s.polygon[0].y(), s.polygon[1].y(), s.polygon.back().y()});
  bool rectangle = s.polygon.size() == 4;
  for (const Eigen::Vector2d& v : s.polygon) {
    rectangle = rectangle && (v.x() == xl || v.x() == xh) && (v.y() == yl || v.y() == yh);
  }
  if (!rectangle) {
    t.fail(t.raw("torsion"), t.path() + ".torsion",
           "the torsion rows need a rectangular polygon with sides along the frame's x and y axes "
           "(4 vertices, each at [x_min or x_max, y_min or y_max])");
  }
}

// A contact's window [start, end] (fractions of T, start < end).
void readContactWindow(const Reader& c, ExtraContactSpec& s) {
  s.where_window = c.where("window");
  const auto w = c.get<std::vector<double>>("window");
  if (w.size() != 2) c.fail(c.raw("window"), c.path() + ".window", "expected [start, end]");
  s.start = w[0];
  s.end = w[1];
  if (!(s.start >= 0.0 && s.end <= 1.0))
    c.fail(c.raw("window"), c.path() + ".window", "the window must lie in [0, 1] (fractions of T)");
  if (!(s.start < s.end))
    c.fail(c.raw("window"), c.path() + ".window", "empty window: needs start < end");
}

// A contact's type (exactly one of the maps `planar`, `point`): a planar contact's polygon and
// margins, and either's friction.
void readContactType(const Reader& c, ExtraContactSpec& s) {
  if (c.has("planar") == c.has("point"))
    c.fail(c.node(), c.path(), "a contact needs exactly one of 'planar' or 'point'");
  const std::string type_key = c.has("planar") ? "planar" : "point";
  const Reader t = c.child(type_key);
  s.type = c.has("planar") ? ContactType::planar : ContactType::point;
  if (s.type == ContactType::planar) {
    t.allowOnly({"polygon", "mu", "friction_model", "pyramid_sides", "cop_margin", "torsion"});
    if (!t.has("polygon")) t.fail(t.node(), t.path() + ".polygon", "missing required key");
    s.polygon = readPolygon(t, "polygon");
    readPlanarMargins(t, s);
  } else {
    t.allowOnly({"mu", "friction_model", "pyramid_sides"});
  }
  readFrictionModel(t, s);
  s.friction = t.number("mu", 0.7);
  if (!(s.friction > 0.0 && s.friction <= 10.0)) {
    t.fail(t.raw("mu"), t.path() + ".mu",
           "the friction coefficient mu must be in (0, 10], got " + detail::numberText(s.friction));
  }
}

// A contact's target: 'window_start' (a window starting at 0) or a pose {position, rpy} (a point
// contact's position only).
void readContactTarget(const Reader& c, ExtraContactSpec& s) {
  s.where_target = c.where("target");
  if (!c.has("target")) {
    c.fail(c.node(), c.path() + ".target",
           "missing required key (a pose {position, rpy} or 'window_start')");
  }
  if (c.raw("target").IsScalar()) {
    if (c.get<std::string>("target") != "window_start") {
      c.fail(c.raw("target"), c.path() + ".target",
             "expected a pose {position: [x, y, z], rpy: [roll, pitch, yaw]} or 'window_start'");
    }
    if (s.start != 0.0) {
      c.fail(c.raw("target"), c.path() + ".target",
             "'window_start' needs a window starting at 0 (where the pose is the start "
             "posture's); give the touch-down pose");
    }
    return;
  }
  const Reader g = c.child("target");
  g.allowOnly({"position", "rpy"});
  if (!g.has("position")) g.fail(g.node(), g.path() + ".position", "missing required key");
  s.target_position = g.vector3("position", false);
  if (s.type == ContactType::planar) {
    if (!g.has("rpy"))
      g.fail(g.node(), g.path() + ".rpy", "missing required key (a planar contact's orientation)");
    s.target_rpy = g.vector3("rpy", false);
  } else if (g.has("rpy")) {
    g.fail(g.raw("rpy"), g.path() + ".rpy",
           "a point contact holds its position only (no orientation)");
  }
  for (const auto* v : {&s.target_position, &s.target_rpy}) {
    if (*v && !(*v)->allFinite()) g.fail(g.node(), g.path(), "the target must be finite");
  }
}

// Windows of one frame must not overlap (they may touch): `s` against the contacts read before.
void checkWindowOverlap(const Reader& c, const ExtraContactSpec& s,
                        const std::vector<ExtraContactSpec>& before) {
  for (const ExtraContactSpec& o : before) {
    if (o.frame == s.frame && s.start < o.end && o.start < s.end) {
      c.fail(c.raw("window"), c.path() + ".window",
             "overlaps the window [" + detail::numberText(o.start) + ", " +
                 detail::numberText(o.end) + "] of frame '" + s.frame + "' (line " +
                 std::to_string(o.where_window.line) + ")");
    }
  }
}

// The top-level list `contacts` (docs/problem-format.md): the contacts besides the root's.
void readContacts(const Reader& r, ProblemSpec& p) {
  for (const auto& c : listOfMaps(r, "contacts")) {
    c.allowOnly({"frame", "window", "target", "planar", "point", "min_normal_force",
                 "position_tolerance", "orientation_tolerance", "support"});
    ExtraContactSpec s;
    s.frame = c.get<std::string>("frame");
    s.where = c.where("frame");
    readContactWindow(c, s);
    readContactType(c, s);
    s.support = c.get<bool>("support", false);
    if (s.support && !p.robot.free_base) {
      c.fail(c.raw("support"), c.path() + ".support",
             "a support contact carries a free base: it needs robot.free_base (with robot.root "
             "the root's contact is constraints.contact)");
    }
    s.min_normal_force = c.number("min_normal_force", 0.0, 0.0, 1e9);
    s.position_tolerance = c.number("position_tolerance", 1e-3, 1e-12, 10.0);
    s.orientation_tolerance = c.number("orientation_tolerance", 1e-2, 1e-12, 2.0);
    readContactTarget(c, s);
    checkWindowOverlap(c, s, p.contacts);
    p.contacts.push_back(std::move(s));
  }
}

// A range [lo, hi] (lo <= hi, both finite, within [min, max]) at key `key` of `r`.
std::pair<double, double> readRange(const Reader& r, const std::string& key, double min,
                                    double max) {
  const auto v = r.get<std::vector<double>>(key);
  const std::string path = r.path() + "." + key;
  if (v.size() != 2) r.fail(r.raw(key), path, "expected a range [lo, hi]");
  if (!(v[0] <= v[1]) || !std::isfinite(v[0]) || !std::isfinite(v[1]))
    r.fail(r.raw(key), path, "expected a finite range [lo, hi] with lo <= hi");
  if (!(v[0] >= min && v[1] <= max)) {
    r.fail(
        r.raw(key), path,
        "the range must lie in [" + detail::numberText(min) + ", " + detail::numberText(max) + "]");
  }
  return {v[0], v[1]};
}

// A payload's `offset`: [x, y, z], or a box [[xlo, xhi], [ylo, yhi], [zlo, zhi]] (each axis
// finite, lo <= hi; a box needs a mass range with lo < hi).
void readPayloadOffset(const Reader& e, PayloadSpec& s) {
  const YAML::Node o = e.raw("offset");
  const std::string path = e.path() + ".offset";
  bool box = false;
  if (o.IsSequence()) {
    for (std::size_t i = 0; i < o.size(); ++i) box = box || o[i].IsSequence();
  }
  if (!box) {
    s.offset = finiteVector(e, "offset");
    return;
  }
  if (o.size() != 3) {
    e.fail(o, path,
           "expected [x, y, z] or an offset box [[xlo, xhi], [ylo, yhi], [zlo, zhi]] (three "
           "ranges, m in the frame)");
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string axis = path + "[" + std::to_string(i) + "]";
    if (!o[i].IsSequence() || o[i].size() != 2) {
      e.fail(o[i], axis, std::string("expected the range [lo, hi] of axis ") + "xyz"[i]);
    }
    double v[2];
    for (std::size_t k = 0; k < 2; ++k) {
      const YAML::Node n = o[i][k];
      const std::string t = n.IsScalar() ? n.Scalar() : std::string();
      if (t == ".nan" || t == ".NaN" || t == ".NAN" || t == "nan" || t == "NaN")
        e.fail(n, axis, "NaN is not allowed");
      if (t.find("inf") != std::string::npos || t.find("Inf") != std::string::npos)
        e.fail(n, axis, "expected a finite number, got '" + t + "'");
      try {
        std::size_t used = 0;
        v[k] = std::stod(t, &used);
        if (used != t.size()) throw std::invalid_argument("trailing");
      } catch (const std::exception&) {
        e.fail(n, axis, "expected a number, got '" + t + "'");
      }
      if (!std::isfinite(v[k])) e.fail(n, axis, "expected a finite number");
      checkLength(e, n, axis, v[k]);
    }
    if (!(v[0] <= v[1])) {
      e.fail(o[i], axis,
             std::string("empty range of axis ") + "xyz"[i] + ": expected [lo, hi] with lo <= hi");
    }
    s.offset_lo[static_cast<Eigen::Index>(i)] = v[0];
    s.offset_hi[static_cast<Eigen::Index>(i)] = v[1];
    s.offset[static_cast<Eigen::Index>(i)] = 0.5 * (v[0] + v[1]);
  }
  s.offset_box = true;
  if (!(s.lo < s.hi)) {
    e.fail(e.raw("mass"), e.path() + ".mass",
           "an offset box needs a mass range [lo, hi] with lo < hi (the box is certified with the "
           "mass at both ends of its range)");
  }
}

void readUncertain(const Reader& u, ProblemSpec& p) {
  UncertainSpec& out = p.uncertain;
  u.allowOnly({"payload", "mass_scale", "friction", "plan"});
  if (u.has("plan")) {
    fillOption(u, "plan", u.choice<bool>("plan", true, {{"corners", true}, {"nominal", false}}), p,
               {{"PlanOptions::corners", &p.plan.corners}});
  }
  out.where = u.where();
  for (const auto& e : listOfMaps(u, "payload")) {
    e.allowOnly({"frame", "mass", "nominal", "offset"});
    PayloadSpec s;
    s.frame = e.get<std::string>("frame");
    s.where = e.where("frame");
    std::tie(s.lo, s.hi) = readRange(e, "mass", 0.0, 1e6);
    if (e.has("nominal")) {
      s.nominal = e.number("nominal", 0.0, s.lo, s.hi);
    }
    if (e.has("offset")) readPayloadOffset(e, s);
    for (const PayloadSpec& o : out.payloads) {
      if (o.frame == s.frame) {
        e.fail(e.raw("frame"), e.path() + ".frame",
               "a second payload on frame '" + s.frame + "' (the first at line " +
                   std::to_string(o.where.line) +
                   "): one payload per frame, its parameters would share one name");
      }
    }
    out.payloads.push_back(s);
  }
  for (const auto& e : listOfMaps(u, "mass_scale")) {
    e.allowOnly({"link", "scale", "nominal"});
    MassScaleSpec s;
    s.link = e.get<std::string>("link");
    s.where = e.where("link");
    std::tie(s.lo, s.hi) = readRange(e, "scale", 0.0, 1e3);
    if (e.has("nominal")) s.nominal = e.number("nominal", 1.0, s.lo, s.hi);
    for (const MassScaleSpec& o : out.mass_scales) {
      if (o.link == s.link) {
        e.fail(e.raw("link"), e.path() + ".link",
               "a second mass scale of link '" + s.link + "' (the first at line " +
                   std::to_string(o.where.line) + "): one range per link");
      }
    }
    out.mass_scales.push_back(s);
  }
  for (const auto& e : listOfMaps(u, "friction")) {
    e.allowOnly({"contact", "mu"});
    FrictionRangeSpec s;
    s.contact = e.get<std::string>("contact");
    s.where = e.where("contact");
    std::tie(s.lo, s.hi) = readRange(e, "mu", 0.0, 10.0);
    if (!(s.lo > 0.0)) e.fail(e.raw("mu"), e.path() + ".mu", "the friction range must be > 0");
    for (const FrictionRangeSpec& o : out.frictions) {
      if (o.contact == s.contact) {
        e.fail(e.raw("contact"), e.path() + ".contact",
               "a second friction range of contact '" + s.contact + "' (the first at line " +
                   std::to_string(o.where.line) +
                   "): one range per contact, so that one place decides its mu");
      }
    }
    out.frictions.push_back(s);
  }
  if (out.empty()) u.fail(u.node(), u.path(), "no parameter range (payload, mass_scale, friction)");
}

// The top-level `initial_guess` (docs/problem-format.md): postures the initial guess passes by.
void readInitialGuess(const Reader& g, ProblemSpec& p) {
  g.allowOnly({"postures"});
  double last = 0.0;
  for (const auto& e : listOfMaps(g, "postures")) {
    e.allowOnly({"at", "posture"});
    GuessPostureSpec s;
    if (!e.has("at")) e.fail(e.node(), e.path() + ".at", "missing required key");
    s.at = e.number("at", 0.5, -kInf, kInf);
    if (!(s.at > last && s.at <= 1.0)) {
      e.fail(e.raw("at"), e.path() + ".at",
             "expected an instant in (" + detail::numberText(last) +
                 ", 1]: after 0 and after the posture above (increasing)");
    }
    last = s.at;
    if (!e.has("posture")) e.fail(e.node(), e.path() + ".posture", "missing required key");
    s.where = e.where("posture");
    s.posture = readPosture(e.child("posture"));
    p.initial_guess.postures.push_back(std::move(s));
  }
}

ProblemSpec readProblem(const YAML::Node& root, const std::string& source,
                        const std::string& base_dir) {
  ProblemSpec p;
  p.source = source;
  p.base_dir = base_dir;
  p.text = "";
  const Reader r(root, "", &p.source);
  r.allowOnly({"robot", "spline", "duration", "boundary", "constraints", "objective", "evaluation",
               "solver", "certification", "collisions", "contacts", "uncertain", "initial_guess"});

  const auto robot = r.child("robot");
  robot.allowOnly({"urdf", "root", "free_base", "frames"});
  p.robot.urdf = robot.get<std::string>("urdf");
  if (!p.robot.urdf.empty() && p.robot.urdf.front() != '<' &&
      std::filesystem::path(p.robot.urdf).is_relative()) {
    p.robot.urdf = (std::filesystem::path(base_dir) / p.robot.urdf).lexically_normal().string();
  }
  if (robot.has("free_base")) {
    if (robot.has("root")) {
      robot.fail(robot.raw("free_base"), robot.path() + ".free_base",
                 "give either robot.root (a support fixed to the ground) or robot.free_base (a "
                 "floating base held by its `support` contacts), not both");
    }
    p.robot.free_base = true;
    p.robot.base_link = robot.get<std::string>("free_base");
    p.robot.where = robot.where("free_base");
  } else {
    p.robot.root_link = robot.get<std::string>("root");
    p.robot.where = robot.where("root");
  }
  p.robot.urdf_where = robot.where("urdf");
  readFrames(robot, p.robot);

  if (r.has("spline")) readSpline(r.child("spline"), p);
  if (r.has("duration")) readDuration(r.child("duration"), p);
  if (r.has("boundary")) readBoundary(r.child("boundary"), p);
  if (r.has("constraints")) readConstraints(r.child("constraints"), p.constraints);
  if (r.has("objective")) readObjective(r.child("objective"), p);
  if (r.has("evaluation")) readEvaluation(r.child("evaluation"), p);
  if (r.has("solver")) readSolver(r.child("solver"), p);
  if (r.has("certification")) readCertification(r.child("certification"), p);
  if (r.has("collisions")) readCollisions(r.child("collisions"), p.collisions);
  readContacts(r, p);
  if (r.has("uncertain")) readUncertain(r.child("uncertain"), p);
  if (r.has("initial_guess")) readInitialGuess(r.child("initial_guess"), p);
  checkOptions(p);
  return p;
}

// Records where each document of a YAML stream starts, where its first node is, and how many
// node events it has.
class DocumentScan final : public YAML::EventHandler {
 public:
  YAML::Mark start;
  YAML::Mark first;  // the first node's place
  bool first_is_null = false;
  int events = 0;

  void OnDocumentStart(const YAML::Mark& mark) override {
    start = mark;
    events = 0;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, true); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, false); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark, false);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark, false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark, false);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark, bool is_null) {
    if (events++ == 0) {
      first = mark;
      first_is_null = is_null;
    }
  }
};

std::string placeOf(const std::string& source, const YAML::Mark& mark) {
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// Reads the stream's documents with yaml-cpp's parser, at most two of them (a problem file holds
// one). yaml-cpp 0.7's YAML::LoadAll never returns on a ',' outside a flow collection ([...] or
// {...}): its parser then yields empty documents forever without consuming the ','. Such a
// document is refused here, naming its place, and so is any document that starts where the
// previous one started (the parser made no progress).
void checkDocuments(const std::string& yaml, const std::string& source) {
  std::istringstream in(yaml);
  YAML::Parser parser(in);
  DocumentScan scan;
  int documents = 0;
  int previous_start = -1;
  while (parser.HandleNextDocument(scan)) {
    const bool bare_null = scan.events == 1 && scan.first_is_null;
    const auto at = static_cast<std::size_t>(scan.first.pos);
    if (bare_null && scan.first.pos >= 0 && at < yaml.size() && yaml[at] == ',') {
      throw std::invalid_argument(
          placeOf(source, scan.first) +
          ": malformed YAML: a ',' outside a flow collection (a ',' separates entries only "
          "inside [...] or {...})");
    }
    if (scan.start.pos == previous_start) {
      throw std::invalid_argument(placeOf(source, scan.start) +
                                  ": malformed YAML: the reader cannot go past this point");
    }
    previous_start = scan.start.pos;
    if (++documents == 2) {
      throw std::invalid_argument(source + ":" + std::to_string(scan.first.line + 1) +
                                  ": a second YAML document (a problem file holds one)");
    }
  }
}

}  // namespace

ProblemSpec parseProblem(const std::string& yaml, const std::string& source,
                         const std::string& base_dir) {
  checkProblemSize(yaml.size(), source);
  YAML::Node root;
  try {
    checkDocuments(yaml, source);
    root = YAML::Load(yaml);
  } catch (const YAML::DeepRecursion& e) {
    throw std::invalid_argument(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                                std::to_string(e.mark.column + 1) +
                                ": malformed YAML: nesting deeper than the reader allows");
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                                std::to_string(e.mark.column + 1) + ": malformed YAML: " + e.msg);
  }
  if (!root.IsMap())
    throw std::invalid_argument(source + ": a problem file must be a YAML mapping");
  try {
    ProblemSpec p = readProblem(root, source, base_dir);
    p.text = yaml;
    return p;
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(source + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
}

ProblemSpec loadProblem(const std::string& path) {
  if (std::filesystem::is_directory(path)) {
    throw std::invalid_argument(path + ": is a directory, not a problem file");
  }
  if (std::filesystem::exists(path) && !std::filesystem::is_regular_file(path)) {
    // A device or a pipe (/dev/zero, /dev/stdin) never ends or never holds a problem.
    throw std::invalid_argument(path + ": not a regular file, not a problem file");
  }
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open the problem file");
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (!ec) checkProblemSize(bytes, path);
  std::stringstream ss;
  ss << in.rdbuf();
  const auto dir = std::filesystem::path(path).parent_path().string();
  return parseProblem(ss.str(), path, dir.empty() ? "." : dir);
}

}  // namespace sipline::sip
