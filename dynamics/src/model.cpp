// Model queries, Inertia algebra and the error reporting of the dynamics algorithms.

#include "sipline/dynamics/model.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sipline/common/number_text.hpp"
#include "sipline/dynamics/contact.hpp"
#include "sipline/dynamics/detail/body_terms.hpp"
#include "sipline/dynamics/detail/checks.hpp"

namespace sipline {

using common::numberText;

namespace {
// |d|^2 1 - d d^T: the parallel-axis term of a unit mass at offset d.
Eigen::Matrix3d parallelAxis(const Eigen::Vector3d& d) {
  return d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose();
}
}  // namespace

Eigen::Matrix3d Inertia::aboutOrigin() const { return rotational + mass * parallelAxis(com); }

Inertia Inertia::operator+(const Inertia& other) const {
  Inertia r;
  r.mass = mass + other.mass;
  if (r.mass == 0.0) {  // massless parts: a rotational inertia is the same about any point
    r.rotational = rotational + other.rotational;
    return r;
  }
  r.com = (mass * com + other.mass * other.com) / r.mass;
  r.rotational = rotational + mass * parallelAxis(com - r.com) + other.rotational +
                 other.mass * parallelAxis(other.com - r.com);
  return r;
}

Inertia Inertia::expressedIn(const Placement<double>& b_in_a) const {
  Inertia r;
  r.mass = mass;
  r.com = b_in_a.rotation * com + b_in_a.translation;
  r.rotational = b_in_a.rotation * rotational * b_in_a.rotation.transpose();
  return r;
}

const Joint& Model::joint(int index) const {
  assert(index >= 0 && index < numJoints());
  return joints_[static_cast<std::size_t>(index)];
}

const Body& Model::body(int index) const {
  assert(index >= 0 && index < numBodies());
  return bodies_[static_cast<std::size_t>(index)];
}

const Frame& Model::frame(int index) const {
  assert(index >= 0 && index < numFrames());
  return frames_[static_cast<std::size_t>(index)];
}

bool Model::hasJoint(std::string_view name) const {
  for (const Joint& j : joints_) {
    if (j.name == name) return true;
  }
  return false;
}

bool Model::hasFrame(std::string_view name) const {
  for (const Frame& f : frames_) {
    if (f.name == name) return true;
  }
  return false;
}

int Model::jointIndex(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  for (const Joint& j : tree_joints_) {
    if (j.name == name && j.mimic) {
      throw std::invalid_argument("sipline::Model::jointIndex: joint '" + std::string(name) +
                                  "' in " + source_ + " is a mimic of '" +
                                  joints_[static_cast<std::size_t>(j.coordinate)].name +
                                  "' and has no index in q (see treeJointIndex)");
    }
  }
  throw std::invalid_argument("sipline::Model::jointIndex: no joint named '" + std::string(name) +
                              "' in " + source_ + " (fixed joints are merged and have no index)");
}

int Model::treeJointIndex(std::string_view name) const {
  for (std::size_t i = 0; i < tree_joints_.size(); ++i) {
    if (tree_joints_[i].name == name) return static_cast<int>(i);
  }
  throw std::invalid_argument("sipline::Model::treeJointIndex: no moving joint named '" +
                              std::string(name) + "' in " + source_);
}

Placement<double> placementFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  if (!xyz.allFinite() || !rpy.allFinite()) {
    throw std::invalid_argument("sipline::placementFromXyzRpy: non-finite xyz or rpy");
  }
  Placement<double> m;
  m.rotation = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  m.translation = xyz;
  return m;
}

void Model::setBodyInertia(int index, const Inertia& inertia) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("sipline::Model::setBodyInertia: body " + std::to_string(index) +
                                (index >= 0 && index < numBodies()
                                     ? " '" + bodies_[static_cast<std::size_t>(index)].name + "'"
                                     : std::string()) +
                                " (" + source_ + "): " + what);
  };
  if (index < 0 || index >= numBodies()) fail("no such body");
  if (!(inertia.mass >= 0.0) || !std::isfinite(inertia.mass)) fail("the mass must be finite, >= 0");
  if (!inertia.com.allFinite() || !inertia.rotational.allFinite())
    fail("the centre of mass and the rotational inertia must be finite");
  bodies_[static_cast<std::size_t>(index)].inertia = inertia;
  total_mass_ = 0.0;
  for (const Body& b : bodies_) total_mass_ += b.inertia.mass;
}

int Model::addFrame(const std::string& name, const std::string& parent,
                    const Placement<double>& placement_in_parent) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("sipline::Model::addFrame: frame '" + name + "' (" + source_ +
                                "): " + what);
  };
  if (name.empty()) fail("the name is empty");
  if (hasFrame(name)) {
    const Frame& f = frames_[static_cast<std::size_t>(frameIndex(name))];
    fail("the name is taken by " + (f.parent.empty() ? std::string("a link of the URDF")
                                                     : "a frame added on '" + f.parent + "'"));
  }
  if (!hasFrame(parent)) {
    fail("unknown parent '" + parent + "' (a URDF link or a frame added before)");
  }
  const Eigen::Matrix3d& r = placement_in_parent.rotation;
  if (!r.allFinite()) fail("the rotation has a non-finite entry");
  if (!placement_in_parent.translation.allFinite()) fail("the translation has a non-finite entry");
  const double defect = (r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(defect <= 1e-9)) {
    fail("the rotation is not orthonormal (largest entry of R^T R - 1: " + std::to_string(defect) +
         ")");
  }
  if (!(r.determinant() > 0.0)) fail("the rotation is a reflection (determinant < 0)");
  const Frame& p = frames_[static_cast<std::size_t>(frameIndex(parent))];
  Frame f;
  f.name = name;
  f.body = p.body;
  f.placement.rotation = p.placement.rotation * r;
  f.placement.translation =
      p.placement.rotation * placement_in_parent.translation + p.placement.translation;
  f.parent = parent;
  f.placement_in_parent = placement_in_parent;
  frames_.push_back(f);
  return numFrames() - 1;
}

ModelSummary Model::summary() const {
  ModelSummary s;
  s.name = name_;
  s.source = source_;
  s.root_link = root_link_;
  s.nq = nq();
  s.total_mass = total_mass_;
  s.fixed_joints = fixed_joints_;
  s.floating_joint = floating_joint_;
  s.free_base = free_base_;
  s.world_link = world_link_;
  for (const Joint& j : tree_joints_) {
    ModelSummary::JointRow r;
    r.name = j.name;
    r.type = j.type == JointType::prismatic ? "prismatic"
             : j.continuous                 ? "continuous"
                                            : "revolute";
    r.parent_link = j.parent_link;
    r.child_link = j.child_link;
    r.axis = j.urdf_axis;
    r.limits = j.limits;
    r.reversed = j.reversed;
    r.coordinate = j.coordinate;
    if (j.mimic) {
      r.mimicked = j.mimicked;
      r.driven_by = joints_[static_cast<std::size_t>(j.coordinate)].name;
      r.multiplier = j.multiplier;
      r.offset = j.offset;
    }
    s.joints.push_back(r);
  }
  for (const Body& b : bodies_) s.bodies.push_back({b.name, b.inertia.mass, b.links});
  for (const Frame& f : frames_) {
    if (!f.parent.empty()) {
      s.added_frames.push_back({f.name, f.parent, bodies_[static_cast<std::size_t>(f.body)].name,
                                f.placement_in_parent});
    }
  }
  return s;
}

namespace {
std::string num(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}
}  // namespace

std::string ModelSummary::text() const {
  std::ostringstream os;
  os << "robot '" << name << "' (" << source << "), root link '" << root_link << "'\n";
  os << nq << " coordinates, " << joints.size() << " moving joints, " << bodies.size()
     << " bodies, total mass " << num(total_mass) << " kg\n";
  if (!floating_joint.empty()) {
    os << "free base: floating joint '" << floating_joint << "' from link '" << world_link
       << "' dropped\n";
  }
  if (free_base) {
    os << "free base: coordinates base_x, base_y, base_z, base_yaw, base_pitch, base_roll from "
          "link '"
       << root_link << "' (unactuated)\n";
  }
  os << "joints:\n";
  for (const JointRow& j : joints) {
    os << "  " << (j.mimicked.empty() ? "q[" + std::to_string(j.coordinate) + "] " : "mimic ")
       << j.name << ": " << j.type << ", " << j.parent_link << " -> " << j.child_link << ", axis ("
       << num(j.axis.x()) << ", " << num(j.axis.y()) << ", " << num(j.axis.z()) << ")"
       << (j.reversed ? " reversed" : "") << ", position [" << num(j.limits.lower) << ", "
       << num(j.limits.upper) << "], velocity " << num(j.limits.velocity) << ", effort "
       << num(j.limits.effort);
    if (!j.mimicked.empty()) {
      os << ", q = " << num(j.multiplier) << " q(" << j.driven_by << ") + " << num(j.offset)
         << " (mimics " << j.mimicked << ")";
    }
    os << "\n";
  }
  os << "bodies:\n";
  for (const BodyRow& b : bodies) {
    os << "  " << b.name << ": mass " << num(b.mass) << " kg, links";
    for (const std::string& l : b.links) os << " " << l;
    os << "\n";
  }
  if (!added_frames.empty()) {
    os << "added frames:\n";
    for (const FrameRow& f : added_frames) {
      const Eigen::Vector3d& t = f.placement_in_parent.translation;
      // rpy as placementFromXyzRpy takes it: R = Rz(yaw) Ry(pitch) Rx(roll).
      const Eigen::Matrix3d& r = f.placement_in_parent.rotation;
      // Angles below 1e-15 rad are the conversion's rounding: printed 0 (and never -0).
      const auto angle = [](double a) { return std::fabs(a) < 1e-15 ? 0.0 : a; };
      const double pitch = angle(std::asin(std::clamp(-r(2, 0), -1.0, 1.0)));
      const double roll = angle(std::atan2(r(2, 1), r(2, 2)));
      const double yaw = angle(std::atan2(r(1, 0), r(0, 0)));
      os << "  " << f.name << ": on " << f.parent << " (body " << f.body << "), xyz (" << num(t.x())
         << ", " << num(t.y()) << ", " << num(t.z()) << "), rpy (" << num(roll) << ", "
         << num(pitch) << ", " << num(yaw) << ")\n";
    }
  }
  if (!fixed_joints.empty()) {
    os << "merged fixed joints:";
    for (const std::string& f : fixed_joints) os << " " << f;
    os << "\n";
  }
  return os.str();
}

int Model::frameIndex(std::string_view name) const {
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (frames_[i].name == name) return static_cast<int>(i);
  }
  throw std::invalid_argument("sipline::Model::frameIndex: no frame (link) named '" +
                              std::string(name) + "' in " + source_);
}

std::vector<std::string> Model::jointNames() const {
  std::vector<std::string> names;
  names.reserve(joints_.size());
  for (const Joint& j : joints_) names.push_back(j.name);
  return names;
}

Eigen::VectorXd Model::lowerPositionLimits() const {
  Eigen::VectorXd r(nq());
  for (int i = 0; i < nq(); ++i) r(i) = joints_[static_cast<std::size_t>(i)].limits.lower;
  return r;
}

Eigen::VectorXd Model::upperPositionLimits() const {
  Eigen::VectorXd r(nq());
  for (int i = 0; i < nq(); ++i) r(i) = joints_[static_cast<std::size_t>(i)].limits.upper;
  return r;
}

Eigen::VectorXd Model::velocityLimits() const {
  Eigen::VectorXd r(nv());
  for (int i = 0; i < nv(); ++i) r(i) = joints_[static_cast<std::size_t>(i)].limits.velocity;
  return r;
}

Eigen::VectorXd Model::effortLimits() const {
  Eigen::VectorXd r(nv());
  for (int i = 0; i < nv(); ++i) r(i) = joints_[static_cast<std::size_t>(i)].limits.effort;
  return r;
}

namespace dynamics::detail {

std::vector<unsigned> omegaSquareUses(const Model& model) {
  std::vector<unsigned> uses(static_cast<std::size_t>(model.numBodies()), 0u);
  const auto useFor = [](unsigned& use, const Eigen::Vector3d& r) {  // Q r
    if (r.x() != 0.0) use |= kSxx | kXy | kXz;
    if (r.y() != 0.0) use |= kXy | kSyy | kYz;
    if (r.z() != 0.0) use |= kXz | kYz | kSzz;
  };
  for (int b = 0; b < model.numBodies(); ++b) {
    unsigned& use = uses[static_cast<std::size_t>(b)];
    const Inertia& inertia = model.body(b).inertia;
    if (inertia.mass != 0.0) useFor(use, inertia.com);
    // w x (I w), see addGyroscopic.
    const Eigen::Matrix3d& i = inertia.rotational;
    if (i(2, 2) != i(1, 1)) use |= kYz;
    if (i(0, 0) != i(2, 2)) use |= kXz;
    if (i(1, 1) != i(0, 0)) use |= kXy;
    if (i(0, 1) != 0.0) use |= kXz | kYz | kSyy | kSxx;
    if (i(0, 2) != 0.0) use |= kXy | kYz | kSxx | kSzz;
    if (i(1, 2) != 0.0) use |= kXy | kXz | kSzz | kSyy;
  }
  for (const Joint& j : model.treeJoints()) {
    unsigned& parent_use = uses[static_cast<std::size_t>(j.parent_body)];
    useFor(parent_use, j.placement.translation);
    if (j.type == JointType::prismatic) uses[static_cast<std::size_t>(j.body)] |= kXz | kYz | kSzz;
  }
  uses[0] = kAllEntries;  // the root body is at rest: never read
  return uses;
}

void throwSizeError(const char* function, const char* argument, Eigen::Index rows,
                    Eigen::Index cols, Eigen::Index expected) {
  throw std::invalid_argument(std::string(function) + ": " + argument + " has size " +
                              std::to_string(rows) + "x" + std::to_string(cols) +
                              ", expected a vector of size " + std::to_string(expected) +
                              " (the model's number of joints)");
}

void throwDataError(const char* function, int data_joints, int data_frames, const Model& model) {
  throw std::invalid_argument(
      std::string(function) + ": the Data was built for a model with " +
      std::to_string(data_joints) + " joints and " + std::to_string(data_frames) +
      " frames, got a model with " + std::to_string(model.numJoints()) + " joints and " +
      std::to_string(model.numFrames()) + " frames (" + model.source() + ")");
}

void throwFrameError(const char* function, int frame, const Model& model) {
  throw std::invalid_argument(std::string(function) + ": frame index " + std::to_string(frame) +
                              " out of range [0, " + std::to_string(model.numFrames()) + ")");
}

void throwMasslessModel(const char* function, const Model& model) {
  throw std::invalid_argument(std::string(function) + ": the model has no mass (" + model.source() +
                              ")");
}

void throwFrameNotOnRoot(const char* function, int frame, const Model& model) {
  const Frame& f = model.frame(frame);
  throw std::invalid_argument(std::string(function) + ": frame '" + f.name +
                              "' is not attached to the root body '" + model.rootLink() +
                              "' (it moves with body '" + model.body(f.body).name + "')");
}

void checkContactParameters(const char* function, double mu, const SupportRectangle& support) {
  if (!(mu >= 0.0)) {
    throw std::invalid_argument(std::string(function) +
                                ": the friction coefficient must be >= 0, got " + numberText(mu));
  }
  if (!(support.x_min <= support.x_max) || !(support.y_min <= support.y_max)) {
    throw std::invalid_argument(std::string(function) + ": empty support rectangle x [" +
                                numberText(support.x_min) + ", " + numberText(support.x_max) +
                                "], y [" + numberText(support.y_min) + ", " +
                                numberText(support.y_max) + "]");
  }
}

}  // namespace dynamics::detail

}  // namespace sipline
