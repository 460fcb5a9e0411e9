// Resolution of a problem spec against its robot (see problem.hpp).
#include "sipline/sip/problem.hpp"
#include "sipline/sip/motion.hpp"

#include "rows/extra_contact.hpp"
#include "rows/frame_pose.hpp"
#include "rows/ground_wrench.hpp"
#include "rows/joint_power.hpp"
#include "rows/joint_torque.hpp"
#include "util/hash.hpp"
#include "util/number_text.hpp"

#include "sipline/taylor.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace sipline::sip {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kAxis[3] = {"x", "y", "z"};

// The problem hash: SHA-256 of the text, 64 hex digits (util/hash.hpp).
std::string problemHash(const std::string& text) { return detail::Sha256().add(text).hex(); }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The robot.frames entry named `name`, or null.
const FrameSpec* declaredFrame(const RobotSpec& robot, const std::string& name) {
  for (const FrameSpec& f : robot.frames) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

// robot.root naming a robot.frames entry (a sole frame on an ankle link): the URDF's text with
// that frame as a link, fixed to the URDF link its chain of frames sits on (their placements
// composed; the entry's own xyz and rpy verbatim when it sits on a link), for Model::fromUrdf
// to root there. Errors name the entry.
std::string urdfWithRootFrame(
    const RobotSpec& robot, const FrameSpec& root,
    const std::function<void(const SourceLocation&, const std::string&)>& fail) {
  const auto safe = [](const std::string& n) {
    return !n.empty() && std::all_of(n.begin(), n.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
  };
  if (!safe(root.name)) {
    fail(root.where, "a frame named by robot.root becomes a link of the URDF: its name '" +
                         root.name + "' must be letters, digits, '_', '-' or '.'");
  }
  Placement<double> x = placementFromXyzRpy(root.xyz, root.rpy);
  std::string link = root.parent;
  bool composed = false;
  for (int hops = 0; const FrameSpec* up = declaredFrame(robot, link); ++hops) {
    if (hops > static_cast<int>(robot.frames.size())) {
      fail(root.where, "the frames below robot.root '" + root.name + "' form a cycle");
    }
    x = placementFromXyzRpy(up->xyz, up->rpy) * x;
    link = up->parent;
    composed = true;
  }
  Eigen::Vector3d rpy = root.rpy;
  if (composed) {  // R = Rz(yaw) Ry(pitch) Rx(roll), as placementFromXyzRpy builds it
    const Eigen::Matrix3d& r = x.rotation;
    rpy = {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)),
           std::atan2(r(1, 0), r(0, 0))};
  }
  const Eigen::Vector3d& t = composed ? x.translation : root.xyz;
  std::string text = readFile(robot.urdf);
  const std::size_t end = text.rfind("</robot>");
  if (end == std::string::npos) fail(robot.urdf_where, "no </robot> in " + robot.urdf);
  std::ostringstream joint;
  joint << std::setprecision(17) << "<link name=\"" << root.name << "\"/><joint name=\""
        << root.name << "__robot_root\" type=\"fixed\"><parent link=\"" << link
        << "\"/><child link=\"" << root.name << "\"/><origin xyz=\"" << t.x() << " " << t.y() << " "
        << t.z() << "\" rpy=\"" << rpy.x() << " " << rpy.y() << " " << rpy.z() << "\"/></joint>\n";
  text.insert(end, joint.str());
  return text;
}

[[noreturn]] void failAt(const SourceLocation& where, const std::string& what) {
  throw std::invalid_argument(where.describe() + ": " + what);
}

// The robot of `robot`: the URDF rooted at robot.root (a link, or a robot.frames entry the URDF
// gains as a link). Errors blame the key that is wrong: the file (missing, malformed,
// unsupported) or the root.
Model loadRobot(const RobotSpec& robot) {
  if (robot.free_base) {
    try {
      return Model::fromUrdf(robot.urdf, robot.base_link, Model::Base::free);
    } catch (const std::invalid_argument& e) {
      bool file_loads = true;
      try {
        (void)Model::fromUrdf(robot.urdf);
      } catch (const std::invalid_argument&) {
        file_loads = false;
      }
      failAt(file_loads ? robot.where : robot.urdf_where,
             std::string("cannot load the robot with a free base: ") + e.what());
    }
  }
  if (const FrameSpec* root = declaredFrame(robot, robot.root_link)) {
    try {
      (void)Model::fromUrdf(robot.urdf);
    } catch (const std::invalid_argument& e) {
      failAt(robot.urdf_where, std::string("cannot load the robot: ") + e.what());
    }
    const std::string text = urdfWithRootFrame(robot, *root, failAt);
    try {
      return Model::fromUrdf(text, root->name);
    } catch (const std::invalid_argument& e) {
      failAt(robot.where, "cannot root the robot at frame '" + root->name + "' (on '" +
                              root->parent + "'): " + e.what());
    }
  }
  try {
    return Model::fromUrdf(robot.urdf, robot.root_link);
  } catch (const std::invalid_argument& e) {
    // If the URDF loads at its own root, the file is fine and the root link is the problem.
    bool file_loads = true;
    try {
      (void)Model::fromUrdf(robot.urdf);
    } catch (const std::invalid_argument&) {
      file_loads = false;
    }
    failAt(file_loads ? robot.where : robot.urdf_where,
           std::string("cannot load the robot: ") + e.what());
  }
}

// The start and end postures inside the joints' position limits.
void checkBoundaryPostures(const Model& model, const BoundarySpec& boundary,
                           const Eigen::VectorXd& start, const Eigen::VectorXd& end) {
  const Eigen::VectorXd lo = model.lowerPositionLimits(), hi = model.upperPositionLimits();
  for (Eigen::Index j = 0; j < start.size(); ++j) {
    for (const auto* posture : {&start, &end}) {
      const double v = (*posture)[j];
      if (v < lo[j] || v > hi[j]) {
        const SourceLocation& w = posture == &start ? boundary.where : boundary.where_end;
        failAt(w, std::string(posture == &start ? "start" : "end") + " posture of joint '" +
                      model.joints()[static_cast<std::size_t>(j)].name + "' (" +
                      detail::numberText(v) + ") is outside its limits [" +
                      detail::numberText(lo[j]) + ", " + detail::numberText(hi[j]) + "]");
      }
    }
  }
}

// Mimic joint ml (q_m = a q_k + b) narrows the range of its coordinate k to the positions that
// keep it within its own limits, and k's velocity limit to ml.velocity / |a|. a = 0: a constant
// joint, its value b must lie within its limits (nothing narrowed).
void narrowToMimic(const Model& model, const MimicLimit& ml, const SourceLocation& urdf_where,
                   Eigen::VectorXd& pos_lo, Eigen::VectorXd& pos_hi, Eigen::VectorXd& vel_limits) {
  const int k = ml.coordinate;
  const double a = ml.multiplier, b = ml.offset;
  const std::string& kname = model.joints()[static_cast<std::size_t>(k)].name;
  if (a == 0.0) {
    if (b < ml.lower || b > ml.upper) {
      failAt(urdf_where, "mimic joint '" + ml.name + "' is held at " + detail::numberText(b) +
                             " (multiplier 0), outside its limits [" +
                             detail::numberText(ml.lower) + ", " + detail::numberText(ml.upper) +
                             "]");
    }
    return;
  }
  // Bounds on q_k from one mimic bound: q_k >= (x - b) / a (a > 0) or <= (a < 0) for the
  // mimic's lower bound x, the other way round for its upper bound.
  const auto mapped = [&](double x) { return (Interval(x) - Interval(b)) / Interval(a); };
  if (std::isfinite(ml.lower)) {
    const Interval q = mapped(ml.lower);
    if (a > 0.0) {
      pos_lo[k] = std::max(pos_lo[k], q.upper());
    } else {
      pos_hi[k] = std::min(pos_hi[k], q.lower());
    }
  }
  if (std::isfinite(ml.upper)) {
    const Interval q = mapped(ml.upper);
    if (a > 0.0) {
      pos_hi[k] = std::min(pos_hi[k], q.lower());
    } else {
      pos_lo[k] = std::max(pos_lo[k], q.upper());
    }
  }
  if (!(pos_lo[k] <= pos_hi[k])) {
    failAt(urdf_where, "no position of joint '" + kname + "' keeps its mimic joint '" + ml.name +
                           "' (q = " + detail::numberText(a) + " q(" + kname + ") + " +
                           detail::numberText(b) + ") within its limits [" +
                           detail::numberText(ml.lower) + ", " + detail::numberText(ml.upper) +
                           "]");
  }
  if (std::isfinite(ml.velocity)) {
    vel_limits[k] =
        std::min(vel_limits[k], (Interval(ml.velocity) / Interval(std::fabs(a))).lower());
  }
}

// The boundary postures keep every mimic joint within its limits.
void checkMimicPostures(const Model& model, const BoundarySpec& boundary,
                        const std::vector<MimicLimit>& mimics, const Eigen::VectorXd& start,
                        const Eigen::VectorXd& end) {
  for (const MimicLimit& ml : mimics) {
    for (const auto* posture : {&start, &end}) {
      const double v = ml.multiplier * (*posture)[ml.coordinate] + ml.offset;
      if (v < ml.lower || v > ml.upper) {
        failAt(posture == &start ? boundary.where : boundary.where_end,
               std::string(posture == &start ? "start" : "end") + " posture of joint '" +
                   model.joints()[static_cast<std::size_t>(ml.coordinate)].name + "' (" +
                   detail::numberText((*posture)[ml.coordinate]) + ") puts its mimic joint '" +
                   ml.name + "' at " + detail::numberText(v) + ", outside its limits [" +
                   detail::numberText(ml.lower) + ", " + detail::numberText(ml.upper) + "]");
      }
    }
  }
}
}  // namespace

void Problem::fail(const SourceLocation& where, const std::string& what) const {
  throw std::invalid_argument(where.describe() + ": " + what);
}

int Problem::resolveJoint(const std::string& name, const SourceLocation& where) const {
  for (const Joint& j : model_->treeJoints()) {
    if (j.mimic && j.name == name) {
      fail(where, "joint '" + name + "' is a mimic of '" +
                      model_->joints()[static_cast<std::size_t>(j.coordinate)].name +
                      "' and follows it (q = " + std::to_string(j.multiplier) + " q + " +
                      std::to_string(j.offset) + "): name that joint instead");
    }
  }
  if (!model_->hasJoint(name)) fail(where, "unknown joint '" + name + "' in " + spec_.robot.urdf);
  const int j = model_->jointIndex(name);
  if (model_->joint(j).free_base && where.key.find("posture") != std::string::npos) {
    fail(where, "joint '" + name +
                    "' is a coordinate of the free base: its value in a posture follows from the "
                    "support in contact then (its sole on its target), it is not given");
  }
  return j;
}

int Problem::resolveFrame(const std::string& name, const SourceLocation& where) const {
  if (!model_->hasFrame(name)) fail(where, "unknown frame '" + name + "' in " + spec_.robot.urdf);
  return model_->frameIndex(name);
}

// robot.frames, in the order declared (a frame may sit on one declared before it); the one
// robot.root names is a link of the model already.
void Problem::addFrames(Model& model) const {
  for (const FrameSpec& f : spec_.robot.frames) {
    if (f.name == spec_.robot.root_link) continue;
    if (!model.hasFrame(f.parent)) {
      fail(f.where_parent, "unknown parent '" + f.parent + "' of frame '" + f.name + "' in " +
                               spec_.robot.urdf + " (a link or a frame declared above it)");
    }
    try {
      model.addFrame(f.name, f.parent, placementFromXyzRpy(f.xyz, f.rpy));
    } catch (const std::invalid_argument& e) {
      fail(f.where, e.what());
    }
  }
}

Problem::Problem(ProblemSpec spec) : spec_(std::move(spec)) {
  Model model = loadRobot(spec_.robot);
  addFrames(model);
  model_ = std::make_shared<const Model>(std::move(model));
  resolveUncertain();  // model_ becomes the nominal model (uncertain.cpp)
  resolveKnots();
  resolveBoundaryPostures();
  resolveGuessPostures();
  resolveJointLimits();
  resolveMimicLimits();
  {
    Data<double> data(*model_);
    forwardKinematics(*model_, data, start_);
    updateFramePlacements(*model_, data);
    resolveContacts(data);
  }
  buildLayout();
  buildRows();
  checkFrictionRanges();
  resolveTrack();
  // objective.track: the tracked motion's bytes are part of the problem (its objective).
  hash_ = problemHash(
      spec_.text + "\n--urdf--\n" +
      (spec_.robot.urdf.front() == '<' ? spec_.robot.urdf : readFile(spec_.robot.urdf)) +
      (track_ ? "\n--track--\n" + track_->motion->digest : std::string()));
}

// The knots (spline.knots, else uniform) and the number of knot spans; a bad knot vector blames
// the spline section.
void Problem::resolveKnots() {
  const int m = spec_.spline.control_points, k = spec_.spline.order;
  try {
    knots_ = spec_.spline.knots.empty() ? BSpline::uniformKnots(k, m)
                                        : Eigen::Map<const Eigen::VectorXd>(
                                              spec_.spline.knots.data(),
                                              static_cast<Eigen::Index>(spec_.spline.knots.size()));
    num_spans_ = BSpline(k, knots_, Eigen::MatrixXd::Zero(1, m)).numSpans();
  } catch (const std::invalid_argument& e) {
    SourceLocation w{spec_.source, 0, 0, "spline"};
    fail(w, e.what());
  }
}

// The start posture (zero but the joints boundary.start_posture names; a free base placed by
// resolveFreeBaseStart) and the end posture (the start's but the joints boundary.end_posture
// names), both within the joints' limits.
void Problem::resolveBoundaryPostures() {
  const int n = model_->nv();
  start_ = Eigen::VectorXd::Zero(n);
  for (const auto& [name, value] : spec_.boundary.start_posture) {
    SourceLocation w = spec_.boundary.where;
    w.key = "boundary.start_posture." + name;
    start_[resolveJoint(name, w)] = value;
  }
  if (freeBase()) resolveFreeBaseStart();
  end_ = start_;
  for (const auto& [name, value] : spec_.boundary.end_posture) {
    SourceLocation w = spec_.boundary.where;
    w.key = "boundary.end_posture." + name;
    end_[resolveJoint(name, w)] = value;
  }
  checkBoundaryPostures(*model_, spec_.boundary, start_, end_);
}

// initial_guess.postures: each the start posture but the joints it names, within their limits; a
// posture at u = 1 only where the end posture is free.
void Problem::resolveGuessPostures() {
  const int n = model_->nv();
  const Eigen::VectorXd lo = model_->lowerPositionLimits(), hi = model_->upperPositionLimits();
  const bool end_free = spec_.boundary.end_posture.empty() && !spec_.boundary.end_at_start_posture;
  for (const GuessPostureSpec& g : spec_.initial_guess.postures) {
    SourceLocation w = g.where;
    if (g.at == 1.0 && !end_free) {
      fail(w,
           "a guess posture at 1 needs a free end posture (end_at_start_posture: false, no "
           "end_posture): the end posture is given");
    }
    Eigen::VectorXd q = start_;
    for (const auto& [name, value] : g.posture) {
      w.key = g.where.key + "." + name;
      q[resolveJoint(name, w)] = value;
    }
    for (int j = 0; j < n; ++j) {
      if (q[j] < lo[j] || q[j] > hi[j]) {
        w.key = g.where.key;
        fail(w, "guess posture of joint '" + model_->joints()[j].name + "' (" +
                    detail::numberText(q[j]) + ") is outside its limits [" +
                    detail::numberText(lo[j]) + ", " + detail::numberText(hi[j]) + "]");
      }
    }
    guess_postures_.emplace_back(g.at, std::move(q));
  }
}

// The velocity limits (the URDF's with joint_limits.velocity, else none; a limit <= 0 is none)
// and the acceleration limit joint_limits.acceleration of every joint.
void Problem::resolveJointLimits() {
  const int n = model_->nv();
  vel_limits_ = spec_.constraints.joint_limits.velocity ? model_->velocityLimits()
                                                        : Eigen::VectorXd::Constant(n, kInf);
  for (int j = 0; j < n; ++j) {
    if (!(vel_limits_[j] > 0.0)) vel_limits_[j] = kInf;
  }
  acc_limits_ = Eigen::VectorXd::Constant(n, spec_.constraints.joint_limits.acceleration);
}

// Mimic joints: q_m = a q_k + b on coordinate k's spline. Position: q_m in [lo_m, hi_m] for
// every q_k in [L, U] with L, U the mapped bounds, (lo_m - b) / a and (hi_m - b) / a (swapped for
// a < 0), enclosed in interval arithmetic and rounded inwards, then intersected with k's range.
// a = 0: a constant joint, its value b must lie within its limits. Velocity: |v_m| = |a| |v_k|.
void Problem::resolveMimicLimits() {
  pos_lo_ = model_->lowerPositionLimits();
  pos_hi_ = model_->upperPositionLimits();
  const bool vel = spec_.constraints.joint_limits.velocity;
  for (int t = 0; t < model_->numTreeJoints(); ++t) {
    const Joint& m = model_->treeJoints()[static_cast<std::size_t>(t)];
    if (!m.mimic) continue;
    MimicLimit ml{t,
                  m.coordinate,
                  m.multiplier,
                  m.offset,
                  m.limits.lower,
                  m.limits.upper,
                  vel && m.limits.velocity > 0.0 ? m.limits.velocity : kInf,
                  m.name};
    mimics_.push_back(ml);
    narrowToMimic(*model_, ml, spec_.robot.urdf_where, pos_lo_, pos_hi_, vel_limits_);
  }
  checkMimicPostures(*model_, spec_.boundary, mimics_, start_, end_);
}

// The decision vector's blocks: the joints' free columns, the extra contacts' wrench points, T;
// and per interval the blocks it reads.
void Problem::buildLayout() {
  buildColumnBlocks();
  block_sizes_.assign(static_cast<std::size_t>(num_column_blocks_), numJoints());
  // The extra contacts' wrench points, one block each, between the columns and T.
  for (ExtraContact& c : contacts_) {
    c.wrench_blocks.clear();
    for (std::size_t i = 0; i < c.wrench_points.size(); ++i) {
      c.wrench_blocks.push_back(static_cast<int>(block_sizes_.size()));
      block_sizes_.push_back(c.components);
    }
  }
  block_sizes_.push_back(1);  // T
  num_parameters_ = 0;
  for (int s : block_sizes_) {
    block_offsets_.push_back(num_parameters_);
    num_parameters_ += s;
  }
  buildIntervalBlocks();
}

// The block of each control-point column (-1: fixed): the first columns (three with rest at
// start) one block if the start posture is free, each inner column its own, the last columns
// (three with rest at end) one block if the end is free, the start's block at a free start
// posture the end returns to, else fixed.
void Problem::buildColumnBlocks() {
  const int m = numControlPoints(), k = splineOrder();
  const bool rest_start = spec_.boundary.rest_at_start && k >= 3;
  const bool rest_end = spec_.boundary.rest_at_end && k >= 3;
  if ((spec_.boundary.rest_at_start || spec_.boundary.rest_at_end) && k < 3) {
    SourceLocation w{spec_.source, 0, 0, "spline.order"};
    fail(w, "rest at start or end needs spline order >= 3");
  }
  const int head = rest_start ? 3 : 1, tail = rest_end ? 3 : 1;
  if (m < head + tail) {
    SourceLocation w{spec_.source, 0, 0, "spline.control_points"};
    fail(w, "too few control points for the boundary conditions (need >= " +
                std::to_string(head + tail) + ")");
  }
  column_block_.assign(static_cast<std::size_t>(m), -1);
  int b = 0;
  const bool start_free = !spec_.boundary.fix_start_posture;
  if (start_free) {
    for (int c = 0; c < head; ++c) column_block_[c] = b;
    ++b;
  }
  for (int c = head; c < m - tail; ++c) column_block_[c] = b++;
  const bool end_given = !spec_.boundary.end_posture.empty();
  const bool end_fixed = end_given || spec_.boundary.end_at_start_posture;
  if (end_given && start_free) {
    SourceLocation w = spec_.boundary.where;
    w.key = "boundary.end_posture";
    fail(w, "a fixed end posture needs fix_start_posture: true");
  }
  for (int c = m - tail; c < m; ++c) {
    column_block_[c] = end_fixed ? ((start_free && !end_given) ? 0 : -1) : b;
  }
  if (!end_fixed) ++b;
  num_column_blocks_ = b;
}

// Per interval, the blocks it reads (sorted, unique): its span's free columns, the wrench points
// of the contacts active on it within the span's control points, then T.
void Problem::buildIntervalBlocks() {
  const int m = numControlPoints(), k = splineOrder();
  interval_blocks_.clear();
  for (int i = 0; i < numIntervals(); ++i) {
    const int span = intervalSpan(i);
    const BSpline probe(k, knots_, Eigen::MatrixXd::Zero(1, m));
    const int first = probe.spanFirstControlPoint(span);
    std::vector<int> used;
    for (int c = first; c < first + k; ++c) {
      if (column_block_[c] >= 0) used.push_back(column_block_[c]);
    }
    for (const ExtraContact& x : contacts_) {
      if (!x.activeOn(i)) continue;
      for (std::size_t w = 0; w < x.wrench_points.size(); ++w) {
        if (x.wrench_points[w] >= first && x.wrench_points[w] < first + k) {
          used.push_back(x.wrench_blocks[w]);
        }
      }
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    used.push_back(durationBlock());
    interval_blocks_.push_back(used);
  }
}

int Problem::intervalSpan(int i) const { return i / spec_.evaluation.subdivisions; }

std::pair<double, double> Problem::intervalParameter(int i) const {
  const int span = intervalSpan(i), sub = i % spec_.evaluation.subdivisions;
  const BSpline probe(splineOrder(), knots_, Eigen::MatrixXd::Zero(1, numControlPoints()));
  const auto [ua, ub] = probe.spanParameterInterval(span);
  const int d = spec_.evaluation.subdivisions;
  const double a = sub == 0 ? ua : ua + (ub - ua) * sub / d;
  const double b = sub == d - 1 ? ub : ua + (ub - ua) * (sub + 1) / d;
  return {a, b};
}

Eigen::MatrixXd Problem::controlPoints(const Eigen::VectorXd& x) const {
  if (x.size() != num_parameters_) {
    throw std::invalid_argument("Problem::controlPoints: X has " + std::to_string(x.size()) +
                                " entries, expected " + std::to_string(num_parameters_));
  }
  const int m = numControlPoints(), n = numJoints();
  Eigen::MatrixXd p(n, m);
  for (int c = 0; c < m; ++c) {
    const int b = column_block_[c];
    p.col(c) =
        b < 0 ? (c < m / 2 ? start_ : end_) : Eigen::VectorXd(x.segment(block_offsets_[b], n));
  }
  return p;
}

BSpline Problem::spline(const Eigen::VectorXd& x) const {
  return BSpline(splineOrder(), knots_, controlPoints(x));
}

Eigen::MatrixXd Problem::contactControlPoints(const Eigen::VectorXd& x) const {
  if (x.size() != num_parameters_) {
    throw std::invalid_argument("Problem::contactControlPoints: X has " + std::to_string(x.size()) +
                                " entries, expected " + std::to_string(num_parameters_));
  }
  Eigen::MatrixXd p = Eigen::MatrixXd::Zero(num_contact_rows_, numControlPoints());
  for (const ExtraContact& c : contacts_) {
    for (std::size_t w = 0; w < c.wrench_points.size(); ++w) {
      const int off = block_offsets_[c.wrench_blocks[w]];
      for (int e = 0; e < c.components; ++e) {
        p(c.row + e, c.wrench_points[w]) = wrench_unit_ * x[off + e];
      }
    }
    for (int i : c.envelope_points) p(c.envelopeRow(), i) = 1.0;
    if (c.ramp_row >= 0) p.row(c.ramp_row) = c.ramp_points.transpose();
  }
  return p;
}

std::string Problem::contactName(int contact) const {
  const ExtraContact& c = contacts_.at(static_cast<std::size_t>(contact));
  const std::string& frame = model_->frame(c.frame).name;
  const auto same = std::count_if(contacts_.begin(), contacts_.end(),
                                  [&](const ExtraContact& o) { return o.frame == c.frame; });
  if (same <= 1) return frame;
  std::ostringstream s;
  s << frame << '@' << c.start;
  return s.str();
}

std::vector<std::string> Problem::contactRowNames() const {
  static const char* kComponent[6] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz"};
  std::vector<std::string> names;
  for (const ExtraContact& c : contacts_) {
    const std::string name = contactName(c.index);
    for (int e = 0; e < c.components; ++e) names.push_back(name + "." + kComponent[e]);
    names.push_back(name + ".envelope");
    if (c.ramp_row >= 0) names.push_back(name + ".transfer");
  }
  return names;
}

BSpline Problem::contactSpline(const Eigen::VectorXd& x) const {
  if (contacts_.empty()) {
    throw std::invalid_argument("Problem::contactSpline: the problem has no extra contacts");
  }
  return BSpline(splineOrder(), knots_, contactControlPoints(x));
}

Eigen::VectorXd Problem::decisionVector(const Eigen::MatrixXd& p, double duration,
                                        const Eigen::MatrixXd& contact) const {
  Eigen::VectorXd x(num_parameters_);
  jointEntries(p, duration, x);
  if (contact.size() == 0 && num_contact_rows_ == 0) return x;
  contactEntries(contact, x);
  return x;
}

// The joints' control points P (n x m) into x, and T: P must satisfy the parameterisation
// exactly (the fixed postures, the tied columns).
void Problem::jointEntries(const Eigen::MatrixXd& p, double duration, Eigen::VectorXd& x) const {
  const int m = numControlPoints(), n = numJoints();
  if (p.rows() != n || p.cols() != m) {
    throw std::invalid_argument(
        "Problem::decisionVector: wrong control-point matrix size: expected " + std::to_string(n) +
        " x " + std::to_string(m) + " (joints x control points), got " + std::to_string(p.rows()) +
        " x " + std::to_string(p.cols()));
  }
  // The matrix must satisfy the parameterisation exactly (fixed postures, tied columns): the
  // motion certified is the matrix's own, never a repaired one.
  const auto mismatch = [&](int j, const std::string& what, double got, double want) {
    std::ostringstream msg;
    msg << std::setprecision(17) << "Problem::decisionVector: joint " << model_->joints()[j].name
        << ": " << what << " (got " << got << ", expected " << want << ", difference " << got - want
        << ")";
    throw std::invalid_argument(msg.str());
  };
  std::vector<int> first_column(block_sizes_.size(), -1);
  for (int c = 0; c < m; ++c) {
    const int b = column_block_[c];
    if (b < 0) {
      const Eigen::VectorXd& posture = c < m / 2 ? start_ : end_;
      for (int j = 0; j < n; ++j) {
        if (p(j, c) != posture[j]) {
          mismatch(j,
                   "column " + std::to_string(c) + " must equal the fixed " +
                       (c < m / 2 ? "start" : "end") + " posture",
                   p(j, c), posture[j]);
        }
      }
      continue;
    }
    const int first = first_column[static_cast<std::size_t>(b)];
    if (first >= 0) {
      for (int j = 0; j < n; ++j) {
        if (p(j, c) != p(j, first)) {
          mismatch(j,
                   "columns " + std::to_string(first) + " and " + std::to_string(c) +
                       " are tied by the rest conditions and must be equal",
                   p(j, c), p(j, first));
        }
      }
      continue;
    }
    first_column[static_cast<std::size_t>(b)] = c;
    x.segment(block_offsets_[b], n) = p.col(c);
  }
  x[num_parameters_ - 1] = duration;
}

// The contact spline's control points into x: exactly the parameterisation again (zero outside
// the wrench points, the fixed envelopes and ramps), each entry a double multiple of the unit.
void Problem::contactEntries(const Eigen::MatrixXd& contact, Eigen::VectorXd& x) const {
  const int m = numControlPoints();
  if (contact.rows() != num_contact_rows_ || contact.cols() != m) {
    throw std::invalid_argument(
        "Problem::decisionVector: wrong contact control-point matrix size: expected " +
        std::to_string(num_contact_rows_) + " x " + std::to_string(m) + ", got " +
        std::to_string(contact.rows()) + " x " + std::to_string(contact.cols()));
  }
  // Exactly the parameterisation again: zero outside the wrench points, the fixed envelopes.
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(num_contact_rows_, m);
  for (const ExtraContact& c : contacts_) {
    for (std::size_t w = 0; w < c.wrench_points.size(); ++w) {
      const int off = block_offsets_[c.wrench_blocks[w]];
      for (int e = 0; e < c.components; ++e) {
        const double v = contact(c.row + e, c.wrench_points[w]);
        x[off + e] = v / wrench_unit_;
        expected(c.row + e, c.wrench_points[w]) = v;
      }
    }
    for (int i : c.envelope_points) expected(c.envelopeRow(), i) = 1.0;
    if (c.ramp_row >= 0) expected.row(c.ramp_row) = c.ramp_points.transpose();
  }
  for (Eigen::Index r = 0; r < contact.rows(); ++r) {
    for (int c = 0; c < m; ++c) {
      if (contact(r, c) != expected(r, c)) {
        std::ostringstream msg;
        msg << std::setprecision(17) << "Problem::decisionVector: contact control point (" << r
            << ", " << c << ") is " << contact(r, c) << ", expected " << expected(r, c)
            << " (outside a contact's wrench points, or its envelope)";
        throw std::invalid_argument(msg.str());
      }
    }
  }
  // The round trip through the unit must be exact (the certified motion is the file's).
  const Eigen::MatrixXd back = contactControlPoints(x);
  for (Eigen::Index r = 0; r < contact.rows(); ++r) {
    for (int c = 0; c < m; ++c) {
      if (back(r, c) != contact(r, c)) {
        std::ostringstream msg;
        msg << std::setprecision(17) << "Problem::decisionVector: contact control point (" << r
            << ", " << c << ") " << contact(r, c) << " is not a double multiple of the wrench unit "
            << wrench_unit_ << " N";
        throw std::invalid_argument(msg.str());
      }
    }
  }
}

Eigen::VectorXd Problem::initialGuess() const {
  // Start posture at the start, end posture at the end, smooth blend between (rest at both ends).
  // With initial_guess.postures, the blend goes start -> each posture -> end, one smoothstep per
  // stretch between consecutive instants (a posture at 1 replaces the end).
  const int m = numControlPoints();
  std::vector<std::pair<double, Eigen::VectorXd>> keys{{0.0, start_}};
  for (const auto& g : guess_postures_) keys.push_back(g);
  if (keys.back().first < 1.0) keys.emplace_back(1.0, end_);
  Eigen::MatrixXd p(numJoints(), m);
  for (int c = 0; c < m; ++c) {
    const double u = m > 1 ? static_cast<double>(c) / (m - 1) : 0.0;
    std::size_t k = 1;
    while (k + 1 < keys.size() && u > keys[k].first) ++k;
    const double s = (u - keys[k - 1].first) / (keys[k].first - keys[k - 1].first);
    const double w = s * s * (3.0 - 2.0 * s);
    p.col(c) = (1.0 - w) * keys[k - 1].second + w * keys[k].second;
  }
  // Tied columns take one value: the first of the group, or the last column's for the group that
  // ends the spline (a free end posture: the guess's end).
  for (int c = m - 2; c >= 0 && column_block_[c] >= 0 && column_block_[c] == column_block_[m - 1];
       --c) {
    p.col(c) = p.col(m - 1);
  }
  for (int c = 1; c < m; ++c) {
    if (column_block_[c] >= 0 && column_block_[c] == column_block_[c - 1]) p.col(c) = p.col(c - 1);
    if (column_block_[c] < 0) p.col(c) = c < m / 2 ? start_ : end_;
  }
  for (int c = 0; c < m; ++c) {
    if (column_block_[c] < 0) p.col(c) = c < m / 2 ? start_ : end_;
  }
  Eigen::VectorXd x = decisionVector(p, spec_.duration.initial,
                                     contactControlPoints(Eigen::VectorXd::Zero(num_parameters_)));
  // The static split: each wrench's normal force M g / (1 + contacts in place at the start),
  // the root's included; the other components 0.
  int at_start = 0;
  for (const ExtraContact& c : contacts_) at_start += c.start == 0.0 ? 1 : 0;
  for (const ExtraContact& c : contacts_) {
    for (int b : c.wrench_blocks) {
      x[block_offsets_[b] + 2] = model_->totalMass() * 9.81 / (1.0 + at_start) / wrench_unit_;
    }
  }
  return x;
}

Eigen::VectorXd Problem::lowerBounds() const {
  Eigen::VectorXd l = Eigen::VectorXd::Constant(num_parameters_, -kInf);
  const Eigen::VectorXd lo = pos_lo_.array() + spec_.constraints.joint_limits.position_margin;
  if (spec_.constraints.joint_limits.position) {
    for (int b = 0; b < numColumnBlocks(); ++b) l.segment(block_offsets_[b], numJoints()) = lo;
  }
  // A contact pushes, never pulls: the normal force's control points are >= 0 (so is the
  // force, by the convex hull); the normal-force rows then ask for the minimum.
  for (const ExtraContact& c : contacts_) {
    for (int b : c.wrench_blocks) l[block_offsets_[b] + 2] = 0.0;
  }
  l[num_parameters_ - 1] = spec_.duration.min;
  return l;
}

Eigen::VectorXd Problem::upperBounds() const {
  Eigen::VectorXd u = Eigen::VectorXd::Constant(num_parameters_, kInf);
  const Eigen::VectorXd hi = pos_hi_.array() - spec_.constraints.joint_limits.position_margin;
  if (spec_.constraints.joint_limits.position) {
    for (int b = 0; b < numColumnBlocks(); ++b) u.segment(block_offsets_[b], numJoints()) = hi;
  }
  u[num_parameters_ - 1] = spec_.duration.max;
  return u;
}

// Held-pose rows are scaled by kHoldScale / tolerance (10 tolerances are one unit): 1 / tolerance
// makes every body motion that moves the held frame by a few millimetres a large residual, and
// the Gauss-Newton model of those kinematic rows is then valid only over tiny steps.
constexpr double kHoldScale = 0.1;

void Problem::buildRows() {
  // Frame placements at the start posture: the targets of held poses, the sole placement.
  Data<double> data(*model_);
  forwardKinematics(*model_, data, start_);
  updateFramePlacements(*model_, data);
  addTorqueRows();
  if (const PowerLimitSpec& s = spec_.constraints.power_limits; std::isfinite(s.max)) {
    std::vector<int> joints;
    for (const auto& name : s.joints) joints.push_back(resolveJoint(name, s.where));
    for (int j = 0; s.joints.empty() && j < numJoints(); ++j) {
      if (!model_->joint(j).free_base) joints.push_back(j);
    }
    for (Row& r : detail::jointPowerRows(*model_, joints, s.max)) rows_.push_back(std::move(r));
  }
  addContactRows(data);
  addHoldPoseRows(data);
  addFrameBoxRows();
  addCollisionRows(data);
  addExtraContactRows();
  addInstantRows();
  resolveObjective();
}

void Problem::addRowFrame(int frame) {
  if (std::find(row_frames_.begin(), row_frames_.end(), frame) == row_frames_.end()) {
    row_frames_.push_back(frame);
  }
}

void Problem::addTorqueRows() {
  const auto& c = spec_.constraints;
  const int n = numJoints();
  if (c.torque_limits.enabled) {
    Eigen::VectorXd lim = model_->effortLimits() * c.torque_limits.scale;
    // Mimic joints: their own torque (tree_tau) against their own effort limit.
    std::map<int, double> mimic_lim;
    for (const MimicLimit& ml : mimics_) {
      mimic_lim[ml.tree_joint] =
          model_->treeJoints()[static_cast<std::size_t>(ml.tree_joint)].limits.effort *
          c.torque_limits.scale;
    }
    for (const auto& override_limit : c.torque_limits.override_limits) {
      // (not a structured binding: clang before 16 cannot capture one in the lambda below)
      const std::string& name = override_limit.first;
      const double v = override_limit.second;
      SourceLocation w = c.torque_limits.where;
      w.key = "constraints.torque_limits.limits." + name;
      const auto mimic = std::find_if(mimics_.begin(), mimics_.end(),
                                      [&](const MimicLimit& ml) { return ml.name == name; });
      if (mimic != mimics_.end()) {
        mimic_lim[mimic->tree_joint] = v;
      } else {
        lim[resolveJoint(name, w)] = v;
      }
    }
    for (int j = 0; j < n; ++j) {
      if (!(lim[j] > 0.0) || !std::isfinite(lim[j])) continue;
      rows_.push_back(
          detail::jointRow(RowType::torque, "torque[" + model_->joints()[j].name + "]", j, lim[j]));
    }
    for (const auto& [t, l] : mimic_lim) {
      if (!(l > 0.0) || !std::isfinite(l)) continue;
      rows_.push_back(detail::jointRow(
          RowType::mimic_torque,
          "torque[" + model_->treeJoints()[static_cast<std::size_t>(t)].name + "]", t, l));
    }
  }
  if (std::isfinite(c.torque_change.max)) {
    std::vector<int> joints;
    for (const auto& name : c.torque_change.joints) {
      joints.push_back(resolveJoint(name, c.torque_change.where));
    }
    if (joints.empty()) {
      for (int j = 0; j < n; ++j) {
        if (!model_->joint(j).free_base) joints.push_back(j);
      }
    }
    const double max = c.torque_change.max;
    for (int j : joints) {
      rows_.push_back(detail::jointRow(RowType::torque_change,
                                       "torque_change[" + model_->joints()[j].name + "]", j, max));
    }
    needs_tau_dot_ = true;
  }
}

// The mu a contact's friction rows prove (cone and pyramid alike): its coefficient, or the least
// of its ranges where the problem gives any (uncertain.friction): mu^2 Fz^2 - |F_t|^2 grows with
// mu, and the pyramid of the least mu lies inside the pyramid of every mu of the range, so
// proving it proves them all. The one place that decides a friction row's mu.
double Problem::frictionCoefficient(const std::string& contact, double mu) const {
  bool ranged = false;
  double least = mu;
  for (const auto& r : spec_.uncertain.frictions) {
    if (r.contact != contact) continue;
    least = ranged ? std::min(least, r.lo) : r.lo;
    ranged = true;
  }
  return least;
}

// Friction, normal force and the ZMP of the ground wrench at the sole frame.
void Problem::addContactRows(const Data<double>& data) {
  const auto& s = spec_.constraints.contact;
  if (!s.enabled) return;
  const int f = resolveFrame(s.frame, s.where);
  if (model_->frame(f).body != 0) {
    fail(s.where, "contact frame '" + s.frame + "' must be on the root (support) link '" +
                      spec_.robot.root_link + "'");
  }
  sole_ = data.frame_placements[static_cast<std::size_t>(f)];
  const double mg = model_->totalMass() * 9.81;
  const int sides = s.friction_model == FrictionModel::cone ? 0 : s.pyramid_sides;
  for (Row& r : detail::frictionRows(RowType::friction, RowType::friction_pyramid, "friction",
                                     "friction_pyramid", f,
                                     frictionCoefficient(s.frame, s.friction), sides, mg)) {
    rows_.push_back(std::move(r));
  }
  for (Row& r : detail::supportRows(s, f, mg)) rows_.push_back(std::move(r));
  if (s.torsion) {
    for (Row& r : detail::torsionRows(RowType::torsion, "torsion", f,
                                      {s.zmp_x_min, s.zmp_x_max, s.zmp_y_min, s.zmp_y_max},
                                      frictionCoefficient(s.frame, s.friction), mg)) {
      rows_.push_back(std::move(r));
    }
  }
}

void Problem::addHoldPoseRows(const Data<double>& data) {
  for (const auto& h : spec_.constraints.hold_pose) {
    const int f = resolveFrame(h.frame, h.where);
    addRowFrame(f);
    const auto& pl = data.frame_placements[static_cast<std::size_t>(f)];
    if (h.position) {
      const double tol = h.position_tolerance;
      for (int k = 0; k < 3; ++k) {
        rows_.push_back(detail::poseRow(RowType::hold_position,
                                        "hold_position[" + h.frame + "]." + kAxis[k], f, k, -tol,
                                        tol, kHoldScale / tol, pl.translation[k]));
      }
    }
    if (h.orientation) {
      const double tol = h.orientation_tolerance;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          rows_.push_back(detail::poseRow(
              RowType::hold_rotation,
              "hold_rotation[" + h.frame + "]." + std::to_string(a) + std::to_string(b), f,
              3 * a + b, -tol, tol, kHoldScale / tol, pl.rotation(a, b)));
        }
      }
    }
  }
}

void Problem::addFrameBoxRows() {
  for (const auto& b : spec_.constraints.frame_box) {
    const int f = resolveFrame(b.frame, b.where);
    addRowFrame(f);
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(b.min[k]) && !std::isfinite(b.max[k])) continue;
      const double span = std::isfinite(b.max[k] - b.min[k]) ? b.max[k] - b.min[k] : 1.0;
      rows_.push_back(detail::poseRow(RowType::frame_box, "frame_box[" + b.frame + "]." + kAxis[k],
                                      f, k, b.min[k], b.max[k], 1.0 / span, 0.0));
    }
  }
}

// The rows of each extra contact (docs/method.md, section 7), active on its window's intervals:
// the held pose (scaled as hold_pose), the friction cone, the minimum normal force and, planar,
// the CoP in the polygon (shrunk by cop_margin) and, with torsion, the sole's wrench cone, all on
// the free wrench spline w^ (provable at touch-down and lift-off, where the wrench s w^ itself is
// 0).
void Problem::addExtraContactRows() {
  const double mg = model_->totalMass() * 9.81;
  for (const ExtraContact& c : contacts_) {
    const ExtraContactSpec& s = spec_.contacts[static_cast<std::size_t>(c.index)];
    const std::string name = "[" + contactName(c.index) + "]";
    addRowFrame(c.frame);
    const auto push = [&](Row r) {
      r.contact = c.index;
      r.frame = c.frame;
      rows_.push_back(r);
    };
    const double ptol = s.position_tolerance;
    for (int k = 0; k < 3; ++k) {
      push(detail::poseRow(RowType::contact_position, "contact_position" + name + "." + kAxis[k],
                           c.frame, k, -ptol, ptol, kHoldScale / ptol, c.target.translation[k]));
    }
    if (c.type == ContactType::planar) {
      const double rtol = s.orientation_tolerance;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          push(detail::poseRow(
              RowType::contact_rotation,
              "contact_rotation" + name + "." + std::to_string(a) + std::to_string(b), c.frame,
              3 * a + b, -rtol, rtol, kHoldScale / rtol, c.target.rotation(a, b)));
        }
      }
    }
    const int sides = s.friction_model == FrictionModel::cone ? 0 : s.pyramid_sides;
    for (Row& r :
         detail::frictionRows(RowType::contact_friction, RowType::contact_friction_pyramid,
                              "contact_friction" + name, "contact_friction_pyramid" + name, c.frame,
                              frictionCoefficient(contactName(c.index), s.friction), sides, mg)) {
      push(std::move(r));
    }
    push(Row{.type = RowType::contact_normal_force,
             .name = "contact_normal_force" + name,
             .lo = s.min_normal_force,
             .hi = kInf,
             .scale = 1.0 / mg});
    if (c.type == ContactType::planar) {
      for (Row& r : detail::copRows(s.polygon, name, c.index, c.frame, mg, s.cop_margin)) {
        push(std::move(r));
      }
    }
    if (c.type == ContactType::planar && s.torsion) {
      std::array<double, 4> rect{kInf, -kInf, kInf, -kInf};
      for (const Eigen::Vector2d& v : s.polygon) {
        rect = {std::min(rect[0], v.x()), std::max(rect[1], v.x()), std::min(rect[2], v.y()),
                std::max(rect[3], v.y())};
      }
      for (Row& r :
           detail::torsionRows(RowType::contact_torsion, "contact_torsion" + name, c.frame, rect,
                               frictionCoefficient(contactName(c.index), s.friction), mg)) {
        push(std::move(r));
      }
    }
  }
}

void Problem::addInstantRows() {
  for (const auto& a : spec_.constraints.at_instants) {
    const int f = resolveFrame(a.frame, a.where);
    for (int k = 0; k < 3; ++k) {
      if (a.position && std::isfinite((*a.position)[k])) {
        instants_.push_back({InstantType::position, "position[" + a.frame + "]." + kAxis[k], f, k,
                             a.at, (*a.position)[k], a.tolerance});
      }
      if (a.velocity && std::isfinite((*a.velocity)[k])) {
        instants_.push_back({InstantType::velocity, "velocity[" + a.frame + "]." + kAxis[k], f, k,
                             a.at, (*a.velocity)[k], a.tolerance});
      }
    }
  }
}

// objective.contact_wrench_weight: w_W / ((M g)^2 T0) * integral of sum_c |f_c|^2 + |n_c|^2 / l_c^2
// over the root's and the extra contacts' wrenches, as factors of the objective's sum of squares.
void Problem::resolveWrenchObjective() {
  const double ww = spec_.objective.contact_wrench_weight;
  if (!(ww > 0.0)) return;
  const SourceLocation where{spec_.source, 0, 0, "objective.contact_wrench_weight"};
  if (contacts_.empty()) {
    fail(where,
         "the contact-wrench term needs extra contacts (top-level 'contacts'): the root's "
         "wrench alone is fixed by the motion");
  }
  if (!(spec_.objective.weight > 0.0)) {
    fail(where,
         "the contact-wrench term needs objective.weight > 0 (the objective's weights "
         "multiply it)");
  }
  const double mg = model_->totalMass() * 9.81;
  const double gain = std::sqrt(ww / (mg * mg * spec_.duration.initial * spec_.objective.weight));
  const auto reach = [](const std::vector<Eigen::Vector2d>& polygon) {
    double l = 0.0;
    for (const auto& v : polygon) l = std::max(l, v.norm());
    return l > 0.0 ? l : 1.0;
  };
  if (spec_.constraints.contact.enabled) {
    const auto& s = spec_.constraints.contact;
    const double l = reach(
        {Eigen::Vector2d(s.zmp_x_min, s.zmp_y_min), Eigen::Vector2d(s.zmp_x_max, s.zmp_y_min),
         Eigen::Vector2d(s.zmp_x_max, s.zmp_y_max), Eigen::Vector2d(s.zmp_x_min, s.zmp_y_max)});
    for (int k = 0; k < 6; ++k) wrench_factors_.push_back({-1, k, k < 3 ? gain : gain / l});
  }
  for (const ExtraContact& c : contacts_) {
    const double l = reach(spec_.contacts[static_cast<std::size_t>(c.index)].polygon);
    for (int k = 0; k < c.components; ++k) {
      wrench_factors_.push_back({c.index, k, k < 3 ? gain : gain / l});
    }
  }
}

void Problem::resolveObjective() {
  objective_.type = spec_.objective.type;
  objective_.weight = spec_.objective.weight;
  resolveWrenchObjective();
  if (spec_.objective.type == ObjectiveType::none) return;
  for (const auto& name : spec_.objective.joints) {
    SourceLocation w{spec_.source, 0, 0, "objective.joints"};
    objective_joints_.push_back(resolveJoint(name, w));
  }
  if (objective_joints_.empty()) {
    for (int j = 0; j < numJoints(); ++j) {
      if (!model_->joint(j).free_base) objective_joints_.push_back(j);  // actuated only
    }
  }
  if (spec_.objective.type == ObjectiveType::torque_change_squared) needs_tau_dot_ = true;
}

namespace {
// R = Rz(yaw) Ry(pitch) Rx(roll), the URDF convention.
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  const double cr = std::cos(rpy.x()), sr = std::sin(rpy.x());
  const double cp = std::cos(rpy.y()), sp = std::sin(rpy.y());
  const double cy = std::cos(rpy.z()), sy = std::sin(rpy.z());
  Eigen::Matrix3d r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}
}  // namespace

// The top-level `contacts` (docs/method.md, section 7): frames, windows on knots, the wrench and
// envelope control points, the phase's intervals, the targets.
void Problem::resolveContacts(const Data<double>& start_data) {
  const int m = numControlPoints(), k = splineOrder();
  std::vector<double> knot_values;
  for (Eigen::Index i = 0; i < knots_.size(); ++i) {
    if (knot_values.empty() || knots_[i] != knot_values.back()) knot_values.push_back(knots_[i]);
  }
  const auto snap = [&](double value, const ExtraContactSpec& c, const char* which) {
    for (double u : knot_values) {
      if (std::abs(value - u) <= 1e-9) return u;
    }
    std::ostringstream msg;
    msg << "the window's " << which << " " << value
        << " is not on a knot of the spline (the knots are";
    for (double u : knot_values) msg << ' ' << u;
    msg << "): every evaluation interval must lie in one contact phase";
    fail(c.where_window, msg.str());
  };
  for (const ExtraContactSpec& c : spec_.contacts) {
    ExtraContact x;
    x.index = static_cast<int>(contacts_.size());
    x.type = c.type;
    x.components = c.type == ContactType::planar ? 6 : 3;
    x.row = num_contact_rows_;
    num_contact_rows_ += x.components + 1;
    x.frame = resolveFrame(c.frame, c.where);
    x.support = c.support;
    if (model_->frame(x.frame).body == 0) {
      fail(c.where, "frame '" + c.frame + "' is on the root body (" + model_->rootLink() +
                        "), whose contact is constraints.contact; an extra contact must be on a "
                        "moving body");
    }
    x.start = snap(c.start, c, "start");
    x.end = snap(c.end, c, "end");
    for (int i = 0; i < m; ++i) {
      const double lo = knots_[i], hi = knots_[i + k];
      if (lo < x.end && hi > x.start) x.wrench_points.push_back(i);
      if (c.envelope_whole_window ? lo < x.end && hi > x.start : lo >= x.start && hi <= x.end)
        x.envelope_points.push_back(i);
    }
    if (x.envelope_points.empty()) {
      fail(c.where_window,
           "the window [" + std::to_string(c.start) + ", " + std::to_string(c.end) +
               "] is too short for a wrench that vanishes smoothly at touch-down and lift-off: "
               "a window inside (0, 1) needs at least " +
               std::to_string(k) + " knot spans (the spline order)");
    }
    x.first_interval = numIntervals();
    x.last_interval = -1;
    for (int i = 0; i < numIntervals(); ++i) {
      const auto [ua, ub] = intervalParameter(i);
      if (ua >= x.start && ub <= x.end) {
        x.first_interval = std::min(x.first_interval, i);
        x.last_interval = std::max(x.last_interval, i);
      }
    }
    if (c.target_position) {
      x.target.translation = *c.target_position;
      if (c.target_rpy) x.target.rotation = rotationFromRpy(*c.target_rpy);
    } else {
      x.target = start_data.frame_placements[static_cast<std::size_t>(x.frame)];
    }
    contacts_.push_back(x);
  }
  // The power of two nearest M g: X and the contact control points convert exactly.
  const double mg = model_->totalMass() * 9.81;
  wrench_unit_ = mg > 0.0 && std::isfinite(mg) ? std::exp2(std::round(std::log2(mg))) : 1.0;
  if (freeBase()) resolveSupports();
}

namespace {
// The free base's coordinates (x, y, z, yaw, pitch, roll) of a base placement.
std::array<double, 6> baseCoordinates(const Placement<double>& base) {
  const Eigen::Matrix3d& r = base.rotation;
  return {base.translation.x(),
          base.translation.y(),
          base.translation.z(),
          std::atan2(r(1, 0), r(0, 0)),
          std::asin(std::clamp(-r(2, 0), -1.0, 1.0)),
          std::atan2(r(2, 1), r(2, 2))};
}
}  // namespace

// q with its free-base coordinates set so that frame `frame` sits at `target` (the world frame).
Eigen::VectorXd Problem::baseAt(const Placement<double>& target, int frame,
                                Eigen::VectorXd q) const {
  for (int k = 0; k < 6; ++k) q[k] = 0.0;
  Data<double> data(*model_);
  forwardKinematics(*model_, data, q);
  updateFramePlacements(*model_, data);
  // With the base coordinates at 0 the base link is at the world origin, so the frame's
  // placement is its placement in the base link, X: the base is then target * X^-1.
  const Placement<double> base =
      target * inverse(data.frame_placements[static_cast<std::size_t>(frame)]);
  const std::array<double, 6> b = baseCoordinates(base);
  for (int k = 0; k < 6; ++k) q[k] = b[static_cast<std::size_t>(k)];
  return q;
}

// robot.free_base: the world frame is the first support in contact at t = 0, its sole at the
// start posture; the base's start coordinates follow.
void Problem::resolveFreeBaseStart() {
  const SourceLocation where = spec_.robot.where;
  if (spec_.constraints.contact.enabled) {
    fail(spec_.constraints.contact.where,
         "with robot.free_base the supports are `contacts` entries with `support: true`; "
         "constraints.contact is the contact of a fixed root (robot.root)");
  }
  if (!spec_.uncertain.empty()) {
    fail(spec_.uncertain.where,
         "uncertain parameters with robot.free_base are not supported yet: the supports' "
         "wrenches depend on the model's inertias");
  }
  for (const ExtraContactSpec& c : spec_.contacts) {
    if (!c.support || c.start != 0.0) continue;
    start_ = baseAt(Placement<double>::identity(), resolveFrame(c.frame, c.where), start_);
    const Eigen::VectorXd lo = model_->lowerPositionLimits(), hi = model_->upperPositionLimits();
    for (int k = 0; k < 6; ++k) {
      if (!(start_[k] >= lo[k] && start_[k] <= hi[k])) {
        fail(where, "the start posture puts the free base's '" + model_->joint(k).name + "' at " +
                        detail::numberText(start_[k]) + ", outside its range [" +
                        detail::numberText(lo[k]) + ", " + detail::numberText(hi[k]) +
                        "] (the base tilted more than 1.5 rad from the sole of '" + c.frame + "')");
      }
    }
    return;
  }
  fail(where,
       "robot.free_base needs a support in contact at t = 0 (a `contacts` entry with "
       "`support: true` and a window starting at 0): its sole at the start posture is the world "
       "frame");
}

Problem::SupportRoles Problem::supportRoles(const std::vector<char>& active) const {
  SupportRoles r;
  int other = -1;
  for (const ExtraContact& c : contacts_) {
    if (!c.support || active[static_cast<std::size_t>(c.index)] == 0) continue;
    (r.carrier < 0 ? r.carrier : other) = c.index;
  }
  if (other < 0) return r;
  const ExtraContact& a = contacts_[static_cast<std::size_t>(r.carrier)];
  const ExtraContact& b = contacts_[static_cast<std::size_t>(other)];
  // The one that lifts off first carries; the other takes the weight over (or, both to the end,
  // the earlier one carries and the other is a free contact).
  if (b.end < a.end || (b.end == a.end && b.start < a.start)) {
    r.carrier = b.index;
    other = a.index;
  }
  const ExtraContact& arriving = contacts_[static_cast<std::size_t>(other)];
  if (arriving.ramp_row >= 0) r.arriving = other;
  return r;
}

namespace {

// robot.free_base's supports: planar (a sole carries moments too).
void checkSupportKinds(const Problem& p) {
  for (const ExtraContact& c : p.contacts()) {
    if (c.support && c.type != ContactType::planar) {
      failAt(p.spec().contacts[static_cast<std::size_t>(c.index)].where,
             "a support must be a planar contact (a sole: it carries moments too), not a point");
    }
  }
}

// One or two supports in contact on every interval (no flight phase).
void checkSupportCounts(const Problem& p) {
  for (int i = 0; i < p.numIntervals(); ++i) {
    int count = 0;
    std::string names;
    for (const ExtraContact& c : p.contacts()) {
      if (!c.support || !c.activeOn(i)) continue;
      ++count;
      names += (names.empty() ? "'" : ", '") + p.contactName(c.index) + "'";
    }
    const auto [ua, ub] = p.intervalParameter(i);
    if (count == 0 || count > 2) {
      std::ostringstream msg;
      msg << "robot.free_base: on [" << ua << ", " << ub << "] (fractions of T) "
          << (count == 0 ? "no support is in contact (flight phases are not supported: a "
                           "`support: true` contact must hold the robot on every interval)"
                         : "more than two supports are in contact (" + names + ")");
      failAt(p.spec().robot.where, msg.str());
    }
  }
}

// Two supports in contact together: one lifts off inside the other's window (a hand-over), or
// both stay to the end.
void checkSupportPairs(const Problem& p) {
  for (const ExtraContact& x : p.contacts()) {
    for (const ExtraContact& y : p.contacts()) {
      if (&x == &y || !x.support || !y.support || !(x.start < y.end && y.start < x.end)) continue;
      const bool x_first = x.end < y.end || (x.end == y.end && x.start <= y.start);
      if (!x_first) continue;
      const bool hand_over = x.end < y.end && x.start <= y.start;
      const bool to_the_end = x.end == 1.0 && y.end == 1.0;
      if (!hand_over && !to_the_end) {
        failAt(p.spec().contacts[static_cast<std::size_t>(y.index)].where_window,
               "supports '" + p.contactName(x.index) + "' and '" + p.contactName(y.index) +
                   "' are in contact together, but neither hands the load over to the other "
                   "(one must touch down while the other carries and lift off inside the "
                   "other's window), nor do both stay to the end");
      }
    }
  }
}

// The support b takes the load over from (lifts off inside b's window after b touched down), or
// nullptr; two of them are refused.
const ExtraContact* handingOver(const Problem& p, const ExtraContact& b) {
  const ExtraContact* leaving = nullptr;
  for (const ExtraContact& a : p.contacts()) {
    if (&a == &b || !a.support) continue;
    if (a.start < b.end && b.start < a.end && a.end < b.end && a.start <= b.start) {
      if (leaving != nullptr) {
        failAt(p.spec().contacts[static_cast<std::size_t>(b.index)].where_window,
               "support '" + p.contactName(b.index) + "' takes over from two supports ('" +
                   p.contactName(leaving->index) + "' and '" + p.contactName(a.index) + "')");
      }
      leaving = &a;
    }
  }
  return leaving;
}

// b's transfer ramp over its double support with `leaving` on [t1, t2]: control points 1 where
// the basis function reaches past t2, else 0 (0.5 when the stretch starts at 0); a stretch of
// fewer than K - 1 knot spans is refused.
Eigen::VectorXd transferRamp(const Problem& p, const ExtraContact& b, const ExtraContact& leaving) {
  const int m = p.numControlPoints(), k = p.splineOrder();
  const Eigen::VectorXd& knots = p.knots();
  const double t1 = b.start, t2 = leaving.end;
  Eigen::VectorXd ramp = Eigen::VectorXd::Zero(m);
  for (int i = 0; i < m; ++i) {
    if (knots[i + k] > t2) {
      ramp[i] = 1.0;
      if (t1 > 0.0 && knots[i] < t1) {
        failAt(p.spec().contacts[static_cast<std::size_t>(b.index)].where_window,
               "the double support of '" + p.contactName(leaving.index) + "' and '" +
                   p.contactName(b.index) + "' on [" + detail::numberText(t1) + ", " +
                   detail::numberText(t2) +
                   "] is too short to hand the weight over smoothly: it needs at least " +
                   std::to_string(k - 1) + " knot spans (the spline order less one)");
      }
    } else if (t1 == 0.0) {
      ramp[i] = 0.5;
    }
  }
  return ramp;
}

}  // namespace

// robot.free_base: every interval has one or two supports in contact; a support that lifts off
// inside another's window hands its load to it over their common stretch, through that one's
// transfer ramp sigma: control points 1 where the basis function reaches past the lift-off t2,
// else 0 (or 0.5 when the stretch starts at 0, the start's split then free), so that sigma = 0
// until the touch-down t1 and 1 from t2 on (docs/method.md, section 7, "A free base"). The guess
// postures' base coordinates follow from the support carrying there.
void Problem::resolveSupports() {
  checkSupportKinds(*this);
  checkSupportCounts(*this);
  checkSupportPairs(*this);
  for (ExtraContact& b : contacts_) {
    if (!b.support) continue;
    const ExtraContact* leaving = handingOver(*this, b);
    if (leaving == nullptr) continue;
    b.ramp_points = transferRamp(*this, b, *leaving);
    b.ramp_row = 0;  // numbered below
  }
  // The contact spline's rows again: each contact's wrench components, its envelope, its ramp.
  num_contact_rows_ = 0;
  for (ExtraContact& c : contacts_) {
    c.row = num_contact_rows_;
    num_contact_rows_ += c.components + 1;
    if (c.ramp_row >= 0) c.ramp_row = num_contact_rows_++;
  }
  // The guesses' base: where the guess is, the carrying support on its target.
  for (auto& [at, q] : guess_postures_) {
    std::vector<char> active(contacts_.size(), 0);
    for (const ExtraContact& c : contacts_) {
      active[static_cast<std::size_t>(c.index)] = c.activeAt(at);
    }
    const SupportRoles r = supportRoles(active);
    if (r.carrier < 0) continue;
    const ExtraContact& c = contacts_[static_cast<std::size_t>(r.carrier)];
    q = baseAt(c.target, c.frame, q);
  }
}

}  // namespace sipline::sip
