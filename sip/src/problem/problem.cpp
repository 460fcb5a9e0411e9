// Resolution of a problem spec against its robot (see problem.hpp).
#include "sipline/sip/problem.hpp"

#include "util/hash.hpp"

#include "sipline/taylor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace sipline::sip {

const char* toString(RowType t) {
  switch (t) {
    case RowType::torque:
      return "torque";
    case RowType::torque_change:
      return "torque_change";
    case RowType::mimic_torque:
      return "mimic_torque";
    case RowType::friction:
      return "friction";
    case RowType::normal_force:
      return "normal_force";
    case RowType::zmp_x_min:
      return "zmp_x_min";
    case RowType::zmp_x_max:
      return "zmp_x_max";
    case RowType::zmp_y_min:
      return "zmp_y_min";
    case RowType::zmp_y_max:
      return "zmp_y_max";
    case RowType::hold_position:
      return "hold_position";
    case RowType::hold_rotation:
      return "hold_rotation";
    case RowType::frame_box:
      return "frame_box";
    default:
      return "clearance";
  }
}

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr const char* kAxis[3] = {"x", "y", "z"};

// The problem hash as solution files have always recorded it (no zero padding).
std::string fnv1a(const std::string& text) {
  std::string h = detail::Fnv1a().add(text).hex();
  const auto first = h.find_first_not_of('0');
  return first == std::string::npos ? "0" : h.substr(first);
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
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
  return model_->jointIndex(name);
}

int Problem::resolveFrame(const std::string& name, const SourceLocation& where) const {
  if (!model_->hasFrame(name)) fail(where, "unknown frame '" + name + "' in " + spec_.robot.urdf);
  return model_->frameIndex(name);
}

// robot.frames, in the order declared (a frame may sit on one declared before it).
void Problem::addFrames(Model& model) const {
  for (const FrameSpec& f : spec_.robot.frames) {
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
  std::optional<Model> model;
  try {
    model = Model::fromUrdf(spec_.robot.urdf, spec_.robot.root_link);
  } catch (const std::invalid_argument& e) {
    // Blame the key that is wrong: if the URDF loads at its own root, the file is fine and the
    // root link is the problem; otherwise the file is (missing, malformed, unsupported).
    bool file_loads = true;
    try {
      (void)Model::fromUrdf(spec_.robot.urdf);
    } catch (const std::invalid_argument&) {
      file_loads = false;
    }
    fail(file_loads ? spec_.robot.where : spec_.robot.urdf_where,
         std::string("cannot load the robot: ") + e.what());
  }
  addFrames(*model);
  model_ = std::make_shared<const Model>(std::move(*model));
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
  const int n = model_->nv();
  start_ = Eigen::VectorXd::Zero(n);
  for (const auto& [name, value] : spec_.boundary.start_posture) {
    SourceLocation w = spec_.boundary.where;
    w.key = "boundary.start_posture." + name;
    start_[resolveJoint(name, w)] = value;
  }
  end_ = start_;
  for (const auto& [name, value] : spec_.boundary.end_posture) {
    SourceLocation w = spec_.boundary.where;
    w.key = "boundary.end_posture." + name;
    end_[resolveJoint(name, w)] = value;
  }
  const Eigen::VectorXd lo = model_->lowerPositionLimits(), hi = model_->upperPositionLimits();
  for (int j = 0; j < n; ++j) {
    for (const auto* posture : {&start_, &end_}) {
      const double v = (*posture)[j];
      if (v < lo[j] || v > hi[j]) {
        SourceLocation w = spec_.boundary.where;
        fail(w, std::string(posture == &start_ ? "start" : "end") + " posture of joint '" +
                    model_->joints()[j].name + "' (" + std::to_string(v) +
                    ") is outside its limits [" + std::to_string(lo[j]) + ", " +
                    std::to_string(hi[j]) + "]");
      }
    }
  }
  vel_limits_ = spec_.constraints.joint_limits.velocity ? model_->velocityLimits()
                                                        : Eigen::VectorXd::Constant(n, kInf);
  for (int j = 0; j < n; ++j) {
    if (!(vel_limits_[j] > 0.0)) vel_limits_[j] = kInf;
  }
  acc_limits_ = Eigen::VectorXd::Constant(n, spec_.constraints.joint_limits.acceleration);
  resolveMimicLimits();
  buildLayout();
  buildRows();
  hash_ = fnv1a(spec_.text + "\n--urdf--\n" +
                (spec_.robot.urdf.front() == '<' ? spec_.robot.urdf : readFile(spec_.robot.urdf)));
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
    const int k = m.coordinate;
    const double a = m.multiplier, b = m.offset;
    MimicLimit ml{t,
                  k,
                  a,
                  b,
                  m.limits.lower,
                  m.limits.upper,
                  vel && m.limits.velocity > 0.0 ? m.limits.velocity : kInf,
                  m.name};
    mimics_.push_back(ml);
    const std::string& kname = model_->joints()[static_cast<std::size_t>(k)].name;
    if (a == 0.0) {
      if (b < m.limits.lower || b > m.limits.upper) {
        fail(spec_.robot.where, "mimic joint '" + m.name + "' is held at " + std::to_string(b) +
                                    " (multiplier 0), outside its limits [" +
                                    std::to_string(m.limits.lower) + ", " +
                                    std::to_string(m.limits.upper) + "]");
      }
      continue;
    }
    // Bounds on q_k from one mimic bound: q_k >= (x - b) / a (a > 0) or <= (a < 0) for the
    // mimic's lower bound x, the other way round for its upper bound.
    const auto mapped = [&](double x) { return (Interval(x) - Interval(b)) / Interval(a); };
    if (std::isfinite(m.limits.lower)) {
      const Interval q = mapped(m.limits.lower);
      if (a > 0.0) {
        pos_lo_[k] = std::max(pos_lo_[k], q.upper());
      } else {
        pos_hi_[k] = std::min(pos_hi_[k], q.lower());
      }
    }
    if (std::isfinite(m.limits.upper)) {
      const Interval q = mapped(m.limits.upper);
      if (a > 0.0) {
        pos_hi_[k] = std::min(pos_hi_[k], q.lower());
      } else {
        pos_lo_[k] = std::max(pos_lo_[k], q.upper());
      }
    }
    if (!(pos_lo_[k] <= pos_hi_[k])) {
      fail(spec_.robot.where, "no position of joint '" + kname + "' keeps its mimic joint '" +
                                  m.name + "' (q = " + std::to_string(a) + " q(" + kname + ") + " +
                                  std::to_string(b) + ") within its limits [" +
                                  std::to_string(m.limits.lower) + ", " +
                                  std::to_string(m.limits.upper) + "]");
    }
    if (std::isfinite(ml.velocity)) {
      vel_limits_[k] =
          std::min(vel_limits_[k], (Interval(ml.velocity) / Interval(std::fabs(a))).lower());
    }
  }
  for (const MimicLimit& ml : mimics_) {
    for (const auto* posture : {&start_, &end_}) {
      const double v = ml.multiplier * (*posture)[ml.coordinate] + ml.offset;
      if (v < ml.lower || v > ml.upper) {
        fail(spec_.boundary.where,
             std::string(posture == &start_ ? "start" : "end") + " posture of joint '" +
                 model_->joints()[static_cast<std::size_t>(ml.coordinate)].name + "' (" +
                 std::to_string((*posture)[ml.coordinate]) + ") puts its mimic joint '" + ml.name +
                 "' at " + std::to_string(v) + ", outside its limits [" + std::to_string(ml.lower) +
                 ", " + std::to_string(ml.upper) + "]");
      }
    }
  }
}

void Problem::buildLayout() {
  const int m = numControlPoints(), n = numJoints(), k = splineOrder();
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
  block_sizes_.assign(static_cast<std::size_t>(b), n);
  block_sizes_.push_back(1);  // T
  num_parameters_ = 0;
  for (int s : block_sizes_) {
    block_offsets_.push_back(num_parameters_);
    num_parameters_ += s;
  }
  interval_blocks_.clear();
  for (int i = 0; i < numIntervals(); ++i) {
    const int span = intervalSpan(i);
    const BSpline probe(k, knots_, Eigen::MatrixXd::Zero(1, m));
    const int first = probe.spanFirstControlPoint(span);
    std::vector<int> used;
    for (int c = first; c < first + k; ++c) {
      if (column_block_[c] >= 0) used.push_back(column_block_[c]);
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

Eigen::VectorXd Problem::decisionVector(const Eigen::MatrixXd& p, double duration) const {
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
  Eigen::VectorXd x(num_parameters_);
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
  return x;
}

Eigen::VectorXd Problem::initialGuess() const {
  // Start posture at the start, end posture at the end, smooth blend between (rest at both ends).
  const int m = numControlPoints();
  Eigen::MatrixXd p(numJoints(), m);
  for (int c = 0; c < m; ++c) {
    const double u = m > 1 ? static_cast<double>(c) / (m - 1) : 0.0;
    const double w = u * u * (3.0 - 2.0 * u);
    p.col(c) = (1.0 - w) * start_ + w * end_;
  }
  // Tied columns take one value: the first of the group.
  for (int c = 1; c < m; ++c) {
    if (column_block_[c] >= 0 && column_block_[c] == column_block_[c - 1]) p.col(c) = p.col(c - 1);
    if (column_block_[c] < 0) p.col(c) = c < m / 2 ? start_ : end_;
  }
  for (int c = 0; c < m; ++c) {
    if (column_block_[c] < 0) p.col(c) = c < m / 2 ? start_ : end_;
  }
  return decisionVector(p, spec_.duration.initial);
}

Eigen::VectorXd Problem::lowerBounds() const {
  Eigen::VectorXd l = Eigen::VectorXd::Constant(num_parameters_, -kInf);
  const Eigen::VectorXd lo = pos_lo_.array() + spec_.constraints.joint_limits.position_margin;
  if (spec_.constraints.joint_limits.position) {
    for (int b = 0; b < durationBlock(); ++b) l.segment(block_offsets_[b], numJoints()) = lo;
  }
  l[num_parameters_ - 1] = spec_.duration.min;
  return l;
}

Eigen::VectorXd Problem::upperBounds() const {
  Eigen::VectorXd u = Eigen::VectorXd::Constant(num_parameters_, kInf);
  const Eigen::VectorXd hi = pos_hi_.array() - spec_.constraints.joint_limits.position_margin;
  if (spec_.constraints.joint_limits.position) {
    for (int b = 0; b < durationBlock(); ++b) u.segment(block_offsets_[b], numJoints()) = hi;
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
  addContactRows(data);
  addHoldPoseRows(data);
  addFrameBoxRows();
  addCollisionRows(data);
  addInstantRows();
  resolveObjective();
  resolveContacts(data);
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
      rows_.push_back({RowType::torque, "torque[" + model_->joints()[j].name + "]", j, -1, -1,
                       -lim[j], lim[j], 1.0 / lim[j], 0.0});
    }
    for (const auto& [t, l] : mimic_lim) {
      if (!(l > 0.0) || !std::isfinite(l)) continue;
      rows_.push_back({RowType::mimic_torque,
                       "torque[" + model_->treeJoints()[static_cast<std::size_t>(t)].name + "]", t,
                       -1, -1, -l, l, 1.0 / l, 0.0});
    }
  }
  if (std::isfinite(c.torque_change.max)) {
    std::vector<int> joints;
    for (const auto& name : c.torque_change.joints) {
      joints.push_back(resolveJoint(name, c.torque_change.where));
    }
    if (joints.empty()) {
      for (int j = 0; j < n; ++j) joints.push_back(j);
    }
    const double max = c.torque_change.max;
    for (int j : joints) {
      rows_.push_back({RowType::torque_change, "torque_change[" + model_->joints()[j].name + "]", j,
                       -1, -1, -max, max, 1.0 / max, 0.0});
    }
    needs_tau_dot_ = true;
  }
}

// Friction, normal force and the ZMP of the ground wrench at the sole frame; each row carries
// the coefficient its expression needs (mu^2, or the ZMP bound).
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
  const double zs = 1.0 / (0.1 * mg);
  rows_.push_back({RowType::friction, "friction", -1, f, -1, 0.0, kInf, 1.0 / (mg * mg), 0.0,
                   s.friction * s.friction});
  rows_.push_back(
      {RowType::normal_force, "normal_force", -1, f, -1, s.min_normal_force, kInf, 1.0 / mg, 0.0});
  rows_.push_back({RowType::zmp_x_min, "zmp_x_min", -1, f, -1, 0.0, kInf, zs, 0.0, s.zmp_x_min});
  rows_.push_back({RowType::zmp_x_max, "zmp_x_max", -1, f, -1, 0.0, kInf, zs, 0.0, s.zmp_x_max});
  rows_.push_back({RowType::zmp_y_min, "zmp_y_min", -1, f, -1, 0.0, kInf, zs, 0.0, s.zmp_y_min});
  rows_.push_back({RowType::zmp_y_max, "zmp_y_max", -1, f, -1, 0.0, kInf, zs, 0.0, s.zmp_y_max});
}

void Problem::addHoldPoseRows(const Data<double>& data) {
  for (const auto& h : spec_.constraints.hold_pose) {
    const int f = resolveFrame(h.frame, h.where);
    addRowFrame(f);
    const auto& pl = data.frame_placements[static_cast<std::size_t>(f)];
    if (h.position) {
      const double tol = h.position_tolerance;
      for (int k = 0; k < 3; ++k) {
        rows_.push_back({RowType::hold_position, "hold_position[" + h.frame + "]." + kAxis[k], -1,
                         f, k, -tol, tol, kHoldScale / tol, pl.translation[k]});
      }
    }
    if (h.orientation) {
      const double tol = h.orientation_tolerance;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          rows_.push_back(
              {RowType::hold_rotation,
               "hold_rotation[" + h.frame + "]." + std::to_string(a) + std::to_string(b), -1, f,
               3 * a + b, -tol, tol, kHoldScale / tol, pl.rotation(a, b)});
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
      rows_.push_back({RowType::frame_box, "frame_box[" + b.frame + "]." + kAxis[k], -1, f, k,
                       b.min[k], b.max[k], 1.0 / span, 0.0});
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

void Problem::resolveObjective() {
  objective_.type = spec_.objective.type;
  objective_.weight = spec_.objective.weight;
  if (spec_.objective.type == ObjectiveType::none) return;
  for (const auto& name : spec_.objective.joints) {
    SourceLocation w{spec_.source, 0, 0, "objective.joints"};
    objective_joints_.push_back(resolveJoint(name, w));
  }
  if (objective_joints_.empty()) {
    for (int j = 0; j < numJoints(); ++j) objective_joints_.push_back(j);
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
    x.frame = resolveFrame(c.frame, c.where);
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
      if (lo >= x.start && hi <= x.end) x.envelope_points.push_back(i);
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
  if (!contacts_.empty()) {
    fail(spec_.contacts.front().where,
         "extra contacts are not available yet: the section is valid, but the planner, evaluate "
         "and certify do not take the contacts' wrenches yet (docs/problem-format.md, "
         "'contacts')");
  }
}

}  // namespace sipline::sip
