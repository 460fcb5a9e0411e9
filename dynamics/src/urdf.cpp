// Model::fromUrdf: reads a URDF with urdfdom and builds the tree rooted at any link.
//
// The URDF is an undirected tree of links; a depth-first walk from the chosen root link orients
// every joint away from the root. A joint walked from its URDF parent to its URDF child is kept
// as is; one walked the other way (on the path from the URDF root to the new root) is reversed.
// With o = the URDF joint origin (joint frame in the parent link), a = the unit axis, and the
// URDF law child = parent * o * Rot(a, q):
//   forward:  joint frame in the parent body = X_link * o * A,          child link = A^T
//   reversed: joint frame in the parent body = X_link * B,              URDF parent = B^T o^-1
// with A (B) a rotation taking z to a (to -a), because parent = child * Rot(-a, q) * o^-1 and
// Rot(u, q) = U Rz(q) U^T for any rotation U taking z to u. The same q thus gives the same
// relative placement of the two links in both orientations. Prismatic joints likewise.

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sipline/common/number_text.hpp"
#include "sipline/dynamics/model.hpp"
#include "urdf_load.hpp"

namespace sipline {

using common::numberText;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The ranges of a URDF's numbers (model.hpp, docs/problem-format.md "robot"). The dynamics
// multiply masses by lengths and by accelerations, inertias by angular velocities, and the
// objective and the rows square the torques and their rates: a 1e200 kg link or a joint origin of
// 1e300 m made those inf, then inf - inf = NaN inside the Taylor models, an error that named
// nothing. With masses at most 1e6 kg, inertias at most 1e12 kg m^2 (1e6 kg at 1e3 m from its
// axis), every origin coordinate, position limit and mimic offset at most 1e6 in magnitude (m or
// rad, the problem file's geometry limit) and durations of at least 1e-6 s, the largest torque
// rate's square stays below ~1e100, far from overflow (~1.8e308); and the heaviest links built
// weigh ~1e5 kg. A mimic multiplier, composed along its chain, is at most 1e6 in magnitude too.
constexpr double kMaxLength = 1e6;      // m or rad
constexpr double kMaxMass = 1e6;        // kg
constexpr double kMaxInertia = 1e12;    // kg m^2
constexpr double kMaxMultiplier = 1e6;  // mimic q_m = multiplier q_k + offset

// Collects urdfdom's error messages (it reports through console_bridge) during one parse.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!messages_.empty()) messages_ += "; ";
    messages_ += text;
  }
  const std::string& messages() const { return messages_; }

 private:
  std::string messages_;
};

[[noreturn]] void fail(const std::string& source, const std::string& what) {
  throw std::invalid_argument("sipline::Model::fromUrdf: " + source + ": " + what);
}

// Rounds rotation entries within 1e-14 of 0 or +-1 to them: URDF angles like 1.5708 or pi/2
// leave 6e-17 where a 0 is meant, and exact zeros make constant products free (spatial.hpp).
Eigen::Matrix3d snap(Eigen::Matrix3d r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double& x = r(i, j);
      if (std::abs(x) < 1e-14) x = 0.0;
      if (std::abs(x - 1.0) < 1e-14) x = 1.0;
      if (std::abs(x + 1.0) < 1e-14) x = -1.0;
    }
  }
  return r;
}

// Translation entries below 1e-15 m (left by products of rotations) are 0.
Eigen::Vector3d snapTranslation(Eigen::Vector3d t) {
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t(i)) < 1e-15) t(i) = 0.0;
  }
  return t;
}

// Inertia entries below 1e-14 times the largest (rounding left by rotating a diagonal tensor)
// are 0, and the tensor is made exactly symmetric; centre-of-mass entries below 1e-15 m are 0.
void snapInertia(Inertia& inertia) {
  Eigen::Matrix3d& i = inertia.rotational;
  i = (0.5 * (i + i.transpose())).eval();
  const double scale = i.cwiseAbs().maxCoeff();
  for (int k = 0; k < 9; ++k) {
    if (std::abs(i(k)) < 1e-14 * scale) i(k) = 0.0;
  }
  inertia.com = snapTranslation(inertia.com);
}

// The text of a URDF <origin>'s xyz, for messages.
std::string xyzText(const urdf::Vector3& v) {
  return "(" + numberText(v.x) + ", " + numberText(v.y) + ", " + numberText(v.z) + ")";
}

// Every coordinate of `v` is finite and at most kMaxLength in magnitude.
bool withinLength(const urdf::Vector3& v) {
  return std::fabs(v.x) <= kMaxLength && std::fabs(v.y) <= kMaxLength &&
         std::fabs(v.z) <= kMaxLength;
}

Placement<double> toPlacement(const urdf::Pose& pose) {
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  Placement<double> m;
  m.rotation = snap(quat.normalized().toRotationMatrix());
  m.translation = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return m;
}

Placement<double> rotationOnly(const Eigen::Matrix3d& r) {
  Placement<double> m;
  m.rotation = r;
  m.translation.setZero();
  return m;
}

// A rotation R with R z = a for a unit a: the smallest one (about z x a), through a half turn
// about x when a points downwards so the formula stays well conditioned. Exact (0, +-1 entries)
// for axis-aligned a.
Eigen::Matrix3d rotationFromZ(const Eigen::Vector3d& a) {
  const auto minimal = [](const Eigen::Vector3d& u) {
    // R = 1 + [w]x + [w]x^2 / (1 + c), w = z x u, c = z . u (Rodrigues), for c > -1.
    const Eigen::Vector3d w(-u.y(), u.x(), 0.0);
    Eigen::Matrix3d k;
    k << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
    return Eigen::Matrix3d(Eigen::Matrix3d::Identity() + k + k * k / (1.0 + u.z()));
  };
  if (a.z() < -0.5) {
    const Eigen::Matrix3d flip = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
    return snap(flip * minimal(flip * a));
  }
  return snap(minimal(a));
}

struct Edge {
  const urdf::Joint* joint;
  std::string other;  // the link at the other end
  bool reversed;      // walking it goes from the URDF child to the URDF parent
};

}  // namespace

// Builds a Model from a parsed URDF (friend of Model).
class ModelBuilder {
 public:
  ModelBuilder(const urdf::ModelInterface& urdf, std::string source)
      : urdf_(urdf), source_(std::move(source)) {}

  Model build(const std::string& root_link, Model::Base base) {
    checkTree();
    checkJoints();
    for (const auto& [joint_name, joint] : urdf_.joints_) {
      if (joint.get() == floating_) continue;  // the free base: dropped with its world link
      adjacency_[joint->parent_link_name].push_back({joint.get(), joint->child_link_name, false});
      adjacency_[joint->child_link_name].push_back({joint.get(), joint->parent_link_name, true});
    }
    // urdf_.joints_ is a map, so each adjacency list is already in joint-name order.
    std::string root = root_link;
    if (root.empty()) {
      if (!urdf_.getRoot()) fail(source_, "the URDF has no root link");
      root = floating_ ? floating_->child_link_name : urdf_.getRoot()->name;
    }
    const char* what = base == Model::Base::free ? "base" : "root";
    if (floating_ && root == floating_->parent_link_name) {
      fail(source_, "link '" + root + "' is the world side of the floating joint '" +
                        floating_->name +
                        "' (the free base), not a link of the robot: choose "
                        "another " +
                        what + " link (e.g. '" + floating_->child_link_name + "')");
    }
    if (urdf_.links_.find(root) == urdf_.links_.end()) {
      std::string names;
      for (const auto& [name, link] : urdf_.links_) names += (names.empty() ? "" : ", ") + name;
      fail(source_, std::string("unknown ") + what + " link '" + root + "' (links: " + names + ")");
    }
    if (base == Model::Base::free) root = addFreeBase(root);
    model_.name_ = urdf_.getName();
    model_.root_link_ = root;
    model_.source_ = source_;
    Body body;
    body.name = root;
    model_.bodies_.push_back(body);
    walk(root);
    checkConnected(root);
    resolveMimics();
    if (floating_) {
      model_.floating_joint_ = floating_->name;
      model_.world_link_ = floating_->parent_link_name;
    }
    for (Joint& j : model_.tree_joints_)
      j.placement.translation = snapTranslation(j.placement.translation);
    for (const Joint& j : model_.tree_joints_) {
      if (!j.mimic) model_.joints_.push_back(j);
    }
    for (Frame& f : model_.frames_) {
      f.placement.rotation = snap(f.placement.rotation);
      f.placement.translation = snapTranslation(f.placement.translation);
    }
    for (Body& b : model_.bodies_) {
      snapInertia(b.inertia);
      model_.total_mass_ += b.inertia.mass;
    }
    return std::move(model_);
  }

 private:
  // Model::Base::free: a massless world link and six joints to the base link `base`, each
  // moving a massless link (model.hpp, Model::Base): prismatic along the world's x, y, z, then
  // revolute about z (yaw), the new y (pitch) and the newest x (roll), so that the base's
  // placement is the URDF origin xyz rpy of its coordinates. Returns the world link's name (the
  // floating joint's parent if the URDF has one, else "world").
  std::string addFreeBase(const std::string& base) {
    const std::string world = floating_ ? floating_->parent_link_name : "world";
    const auto taken = [&](const std::string& name) {
      return urdf_.links_.count(name) != 0 || urdf_.joints_.count(name) != 0;
    };
    if (!floating_ && taken(world)) {
      fail(source_,
           "the free base's world link is named 'world', but the URDF has a link or "
           "joint of that name (give it a floating joint to 'world' instead)");
    }
    struct Axis {
      const char* name;
      int type;
      urdf::Vector3 axis;
      double limit;  // position limit [m or rad]; 0: continuous
    };
    const Axis axes[] = {{"x", urdf::Joint::PRISMATIC, {1, 0, 0}, 100.0},
                         {"y", urdf::Joint::PRISMATIC, {0, 1, 0}, 100.0},
                         {"z", urdf::Joint::PRISMATIC, {0, 0, 1}, 100.0},
                         {"yaw", urdf::Joint::CONTINUOUS, {0, 0, 1}, 0.0},
                         {"pitch", urdf::Joint::REVOLUTE, {0, 1, 0}, 1.5},
                         {"roll", urdf::Joint::REVOLUTE, {1, 0, 0}, 1.5}};
    std::string parent = world;
    for (std::size_t k = 0; k < std::size(axes); ++k) {
      auto j = std::make_unique<urdf::Joint>();
      j->name = std::string("base_") + axes[k].name;
      if (taken(j->name) || taken(j->name + "_link")) {
        fail(source_, "the free base's joint '" + j->name + "' (and its link '" + j->name +
                          "_link') clashes with a link or joint of the URDF of that name");
      }
      j->type = static_cast<decltype(j->type)>(axes[k].type);
      j->axis = axes[k].axis;
      j->parent_link_name = parent;
      j->child_link_name = k + 1 == std::size(axes) ? base : j->name + "_link";
      if (axes[k].limit > 0.0) {
        j->limits = std::make_shared<urdf::JointLimits>();
        j->limits->lower = -axes[k].limit;
        j->limits->upper = axes[k].limit;
      }
      adjacency_[parent].push_back({j.get(), j->child_link_name, false});
      parent = j->child_link_name;
      virtual_links_.insert(parent);
      virtual_joints_.push_back(std::move(j));
    }
    virtual_links_.erase(base);
    virtual_links_.insert(world);
    return world;
  }

  bool isFreeBaseJoint(const urdf::Joint& joint) const {
    for (const auto& v : virtual_joints_) {
      if (v.get() == &joint) return true;
    }
    return false;
  }

  // The <mimic> of tree joint `name` (null for none, and for the free base's joints).
  const urdf::JointMimic* mimicOf(const std::string& name) const {
    const auto it = urdf_.joints_.find(name);
    return it == urdf_.joints_.end() ? nullptr : it->second->mimic.get();
  }

  // A floating joint is the free base when its parent is a massless URDF root link with no other
  // joint (a simulator's "world"); any other floating joint is refused.
  void checkFloating(const urdf::Joint& joint) {
    const std::string where = "joint '" + joint.name + "'";
    const urdf::Link& world = *urdf_.links_.at(joint.parent_link_name);
    std::size_t joints_at_world = 0;
    for (const auto& [name, other] : urdf_.joints_) {
      if (other->parent_link_name == world.name || other->child_link_name == world.name) {
        ++joints_at_world;
      }
    }
    const bool massless = !world.inertial || world.inertial->mass == 0.0;
    if (floating_ || joints_at_world != 1 || !massless) {
      fail(source_, where +
                        ": a floating joint is supported only as the free base, from a "
                        "massless root link with no other joint (as 'world'); got parent "
                        "link '" +
                        world.name + "'" + (floating_ ? " and a second floating joint" : ""));
    }
    floating_ = &joint;
  }

  void checkMimic(const urdf::Joint& joint) const {
    const std::string where = "joint '" + joint.name + "'";
    const urdf::JointMimic& m = *joint.mimic;
    if (joint.type == urdf::Joint::FIXED) fail(source_, where + ": a fixed joint cannot mimic");
    const auto target = urdf_.joints_.find(m.joint_name);
    if (target == urdf_.joints_.end()) {
      fail(source_, where + ": <mimic joint=\"" + m.joint_name + "\"> names no joint");
    }
    const int type = target->second->type;
    if (type != urdf::Joint::REVOLUTE && type != urdf::Joint::CONTINUOUS &&
        type != urdf::Joint::PRISMATIC) {
      fail(source_, where + ": mimics joint '" + m.joint_name +
                        "', which is not revolute, continuous or prismatic");
    }
    if (!(std::fabs(m.multiplier) <= kMaxMultiplier) || !(std::fabs(m.offset) <= kMaxLength)) {
      fail(source_, where + ": mimic multiplier " + numberText(m.multiplier) + " and offset " +
                        numberText(m.offset) + " must be finite, each at most " +
                        numberText(kMaxMultiplier) +
                        " in magnitude (larger ones overflow the dynamics' products)");
    }
  }

  void checkJoints() {
    for (const auto& [name, joint] : urdf_.joints_) {
      const std::string where = "joint '" + name + "'";
      if (joint->mimic) checkMimic(*joint);
      if (const urdf::Vector3& o = joint->parent_to_joint_origin_transform.position;
          !withinLength(o)) {
        fail(source_, where + ": <origin> xyz " + xyzText(o) +
                          " must be finite, each coordinate at most " + numberText(kMaxLength) +
                          " m in magnitude (larger ones overflow the dynamics' products)");
      }
      switch (joint->type) {
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC:
        case urdf::Joint::FIXED:
          break;
        case urdf::Joint::FLOATING:
          checkFloating(*joint);
          continue;
        case urdf::Joint::PLANAR:
          fail(source_, where + ": planar joints are not supported");
        case urdf::Joint::UNKNOWN:
        // urdfdom's enum, not ours: a type of a newer urdfdom is refused here too, by name.
        default:
          fail(source_, where + ": unknown joint type");
      }
      if (joint->type == urdf::Joint::FIXED) continue;
      const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!(axis.norm() > 1e-9) || !axis.allFinite()) {
        fail(source_, where + ": the axis must be a non-zero vector, got (" + numberText(axis.x()) +
                          ", " + numberText(axis.y()) + ", " + numberText(axis.z()) + ")");
      }
      if (joint->type != urdf::Joint::CONTINUOUS && joint->limits &&
          !(joint->limits->lower <= joint->limits->upper)) {
        fail(source_, where + ": lower limit " + numberText(joint->limits->lower) +
                          " is above upper limit " + numberText(joint->limits->upper));
      }
      if (joint->type != urdf::Joint::CONTINUOUS && joint->limits &&
          !(std::fabs(joint->limits->lower) <= kMaxLength &&
            std::fabs(joint->limits->upper) <= kMaxLength)) {
        fail(source_, where + ": <limit> lower " + numberText(joint->limits->lower) +
                          " and upper " + numberText(joint->limits->upper) + " must be within [-" +
                          numberText(kMaxLength) + ", " + numberText(kMaxLength) +
                          "] (m or rad: positions beyond overflow the dynamics' products; a "
                          "revolute joint without limits is a continuous joint)");
      }
    }
  }

  // The inertia of link `link` in the body frame, given the link frame in the body.
  Inertia linkInertia(const urdf::Link& link, const Placement<double>& link_in_body) const {
    Inertia r;
    if (!link.inertial) return r;
    const urdf::Inertial& in = *link.inertial;
    const std::string where = "link '" + link.name + "'";
    if (!(in.mass >= 0.0 && in.mass <= kMaxMass)) {
      fail(source_, where + ": <inertial> field 'mass' must be finite and in [0, " +
                        numberText(kMaxMass) + "] kg, got " + numberText(in.mass) +
                        " (0 or no <inertial> for a massless link; a larger mass overflows the "
                        "dynamics' products)");
    }
    if (!withinLength(in.origin.position)) {
      fail(source_, where + ": <inertial> <origin> xyz " + xyzText(in.origin.position) +
                        " must be finite, each coordinate at most " + numberText(kMaxLength) +
                        " m in magnitude (larger ones overflow the dynamics' products)");
    }
    const std::pair<const char*, double> fields[] = {{"ixx", in.ixx}, {"ixy", in.ixy},
                                                     {"ixz", in.ixz}, {"iyy", in.iyy},
                                                     {"iyz", in.iyz}, {"izz", in.izz}};
    for (const auto& [field, value] : fields) {
      if (!(std::fabs(value) <= kMaxInertia)) {
        fail(source_, where + ": <inertia> field '" + field + "' must be finite, at most " +
                          numberText(kMaxInertia) + " kg m^2 in magnitude, got " +
                          numberText(value) + " (a larger one overflows the dynamics' products)");
      }
    }
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    // Positive semi-definite, up to the rounding of the printed entries (1e-12 of the largest).
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(inertia);
    const double smallest = eig.eigenvalues().minCoeff();
    if (!(smallest >= -1e-12 * eig.eigenvalues().cwiseAbs().maxCoeff())) {
      fail(source_, where + ": <inertia> is not positive semi-definite (ixx " + numberText(in.ixx) +
                        ", iyy " + numberText(in.iyy) + ", izz " + numberText(in.izz) + ", ixy " +
                        numberText(in.ixy) + ", ixz " + numberText(in.ixz) + ", iyz " +
                        numberText(in.iyz) + "; smallest eigenvalue " + numberText(smallest) + ")");
    }
    const Placement<double> com = link_in_body * toPlacement(in.origin);
    r.mass = in.mass;
    r.com = com.translation;
    r.rotational = com.rotation * inertia * com.rotation.transpose();
    return r;
  }

  JointLimits limits(const urdf::Joint& joint) const {
    JointLimits l{-kInf, kInf, kInf, kInf};
    if (joint.limits) {
      if (joint.type != urdf::Joint::CONTINUOUS) {
        l.lower = joint.limits->lower;
        l.upper = joint.limits->upper;
      }
      if (joint.limits->velocity > 0.0) l.velocity = joint.limits->velocity;
      if (joint.limits->effort > 0.0) l.effort = joint.limits->effort;
    }
    return l;
  }

  // One link of the walk: its frame, its body and the next of its edges to follow.
  struct Visit {
    std::string link;
    std::string from_joint;
    int body;
    Placement<double> link_in_body;
    std::size_t next_edge = 0;
  };

  // Adds link `v.link` to its body: a frame, and its inertia merged into the body's.
  void enter(const Visit& v) {
    visited_.insert(v.link);
    model_.frames_.push_back(
        Frame{v.link, v.body, v.link_in_body, "", Placement<double>::identity()});
    Body& b = model_.bodies_[static_cast<std::size_t>(v.body)];
    if (virtual_links_.count(v.link) == 0) {
      b.inertia = b.inertia + linkInertia(*urdf_.links_.at(v.link), v.link_in_body);
    }
    b.links.push_back(v.link);
  }

  // The walk from the link `from.link` along `edge`: a fixed joint continues the same body, a
  // moving joint starts a new body (and a Joint) there.
  Visit follow(const Visit& from, const Edge& edge) {
    const urdf::Joint& joint = *edge.joint;
    const Placement<double> origin = toPlacement(joint.parent_to_joint_origin_transform);
    if (joint.type == urdf::Joint::FIXED) {
      model_.fixed_joints_.push_back(joint.name);
      return Visit{
          edge.other, joint.name, from.body,
          edge.reversed ? from.link_in_body * inverse(origin) : from.link_in_body * origin};
    }
    const Eigen::Vector3d axis =
        Eigen::Vector3d(joint.axis.x, joint.axis.y, joint.axis.z).normalized();
    const Eigen::Matrix3d to_axis = rotationFromZ(edge.reversed ? Eigen::Vector3d(-axis) : axis);
    Joint j;
    j.name = joint.name;
    j.type = joint.type == urdf::Joint::PRISMATIC ? JointType::prismatic : JointType::revolute;
    j.continuous = joint.type == urdf::Joint::CONTINUOUS;
    j.reversed = edge.reversed;
    j.parent_body = from.body;
    j.body = static_cast<int>(model_.bodies_.size());
    j.urdf_axis = axis;
    j.limits = limits(joint);
    j.parent_link = joint.parent_link_name;
    j.child_link = joint.child_link_name;
    j.free_base = isFreeBaseJoint(joint);
    Placement<double> other_in_body;
    if (edge.reversed) {
      j.placement = from.link_in_body * rotationOnly(to_axis);
      other_in_body = rotationOnly(to_axis.transpose()) * inverse(origin);
    } else {
      j.placement = from.link_in_body * origin * rotationOnly(to_axis);
      other_in_body = rotationOnly(to_axis.transpose());
    }
    j.placement.rotation = snap(j.placement.rotation);
    other_in_body.rotation = snap(other_in_body.rotation);
    Body child;
    child.name = edge.other;
    child.parent = from.body;
    child.joint = static_cast<int>(model_.tree_joints_.size());
    model_.tree_joints_.push_back(j);
    model_.bodies_.push_back(child);
    return Visit{edge.other, joint.name, j.body, other_in_body};
  }

  // Depth-first pre-order walk from the root link with an explicit stack (no recursion: a chain
  // of any length fits), in the joint order documented in model.hpp. checkTree() made the graph
  // a forest, so meeting a visited link again means a cycle through the root's component.
  void walk(const std::string& root) {
    std::vector<Visit> stack;
    stack.push_back(Visit{root, "", 0, Placement<double>::identity()});
    enter(stack.back());
    while (!stack.empty()) {
      Visit& top = stack.back();
      const std::vector<Edge>& edges = adjacency_[top.link];
      if (top.next_edge == edges.size()) {
        stack.pop_back();
        continue;
      }
      const Edge& edge = edges[top.next_edge++];
      if (edge.joint->name == top.from_joint) continue;
      if (visited_.count(edge.other) != 0) {
        fail(source_, "joint '" + edge.joint->name + "' closes a cycle: link '" + edge.other +
                          "' is reached twice from the root link '" + root +
                          "' (a URDF must be a tree)");
      }
      Visit next = follow(top, edge);  // `top` may dangle after the push
      stack.push_back(std::move(next));
      enter(stack.back());
    }
  }

  // The URDF graph must be a tree: every joint names two distinct existing links, no link has
  // two parent joints, and (checked after the walk) every link is reached from the root.
  void checkTree() const {
    std::map<std::string, std::string> parent_joint;  // child link -> joint
    for (const auto& [name, joint] : urdf_.joints_) {
      const std::string where = "joint '" + name + "'";
      for (const std::string* l : {&joint->parent_link_name, &joint->child_link_name}) {
        if (urdf_.links_.find(*l) == urdf_.links_.end()) {
          fail(source_, where + ": no link named '" + *l + "'");
        }
      }
      if (joint->parent_link_name == joint->child_link_name) {
        fail(source_, where + ": its parent and child are the same link '" +
                          joint->child_link_name + "' (a self-loop; a URDF must be a tree)");
      }
      const auto [it, fresh] = parent_joint.emplace(joint->child_link_name, name);
      if (!fresh) {
        fail(source_, "link '" + joint->child_link_name + "' has two parent joints, '" +
                          it->second + "' and '" + name + "' (a URDF must be a tree)");
      }
    }
  }

  // Coordinates: the tree joints that are not mimic joints, in tree order; a mimic joint follows
  // the independent joint at the end of its <mimic> chain, q = multiplier q_k + offset with the
  // coefficients composed along the chain (q_a = c1 q_b + d1, q_b = c2 q_k + d2 gives
  // q_a = c1 c2 q_k + c1 d2 + d1). A chain that comes back to itself is refused.
  void resolveMimics() {
    std::vector<Joint>& tree = model_.tree_joints_;
    std::map<std::string, int> index;
    for (std::size_t j = 0; j < tree.size(); ++j) index[tree[j].name] = static_cast<int>(j);
    int coordinate = 0;
    for (Joint& j : tree) {
      if (mimicOf(j.name) == nullptr) j.coordinate = coordinate++;
    }
    for (Joint& j : tree) {
      const urdf::JointMimic* m = mimicOf(j.name);
      if (m == nullptr) continue;
      j.mimic = true;
      j.mimicked = m->joint_name;
      double c = 1.0, d = 0.0;
      std::set<std::string> seen{j.name};
      std::string at = j.name;
      while (m != nullptr) {
        d = c * m->offset + d;
        c = c * m->multiplier;
        at = m->joint_name;
        if (!seen.insert(at).second) {
          fail(source_, "joint '" + j.name + "': its <mimic> chain comes back to joint '" + at +
                            "' (a cycle of mimic joints)");
        }
        m = mimicOf(at);
      }
      if (!(std::fabs(c) <= kMaxMultiplier && std::fabs(d) <= kMaxLength)) {
        fail(source_, "joint '" + j.name + "': its <mimic> chain to joint '" + at +
                          "' composes to multiplier " + numberText(c) + " and offset " +
                          numberText(d) + ", beyond " + numberText(kMaxMultiplier) +
                          " in magnitude");
      }
      j.multiplier = c;
      j.offset = d;
      j.coordinate = tree[static_cast<std::size_t>(index.at(at))].coordinate;
    }
  }

  // After the walk: every link must have been reached from the root.
  void checkConnected(const std::string& root) const {
    std::string missing;
    std::size_t count = 0;
    for (const auto& [name, link] : urdf_.links_) {
      if (visited_.count(name) != 0) continue;
      if (floating_ && name == floating_->parent_link_name) continue;
      if (++count <= 10) missing += (missing.empty() ? "'" : ", '") + name + "'";
    }
    if (count == 0) return;
    if (count > 10) missing += ", ... (" + std::to_string(count) + " links)";
    fail(source_, "link " + missing + " not connected to the root link '" + root +
                      "' (a URDF must be one tree; a cycle of joints also leaves its links "
                      "without a path to the root)");
  }

  const urdf::ModelInterface& urdf_;
  std::string source_;
  std::map<std::string, std::vector<Edge>> adjacency_;
  std::set<std::string> visited_;
  const urdf::Joint* floating_ = nullptr;  // the free-base joint, if any
  // Model::Base::free: the six joints (and the links) added between the world and the base.
  std::vector<std::unique_ptr<urdf::Joint>> virtual_joints_;
  std::set<std::string> virtual_links_;
  Model model_;
};

namespace detail {

namespace {

// urdfdom links its tree with shared pointers (a link owns its children) before it checks the
// whole file; a cycle of joints there, in a file it then refuses, leaks the cycle (the model is
// dropped with the links still owning each other). So a self-loop or a cycle of joints is refused
// here, before urdfdom sees the file, by a scan of the <joint> elements' parent and child links.
// Returns the error ("" if none); the text of a file that is not XML is left to urdfdom.
std::string jointCycleError(const std::string& xml) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  const TiXmlElement* robot = doc.Error() ? nullptr : doc.FirstChildElement("robot");
  if (robot == nullptr) return "";
  struct Edge {
    std::string joint, child;
  };
  std::map<std::string, std::vector<Edge>> children;  // parent link -> (joint, child link)
  const auto linkOf = [](const TiXmlElement* joint, const char* which) {
    const TiXmlElement* e = joint->FirstChildElement(which);
    const char* name = e == nullptr ? nullptr : e->Attribute("link");
    return std::string(name == nullptr ? "" : name);
  };
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j != nullptr;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const std::string joint = name == nullptr ? "" : name;
    const std::string parent = linkOf(j, "parent"), child = linkOf(j, "child");
    if (parent.empty() || child.empty()) continue;  // urdfdom names what is missing
    if (parent == child) {
      return "joint '" + joint + "': its parent and child are the same link '" + child +
             "' (a self-loop; a URDF must be a tree)";
    }
    children[parent].push_back(Edge{joint, child});
  }
  // Depth-first search with an explicit stack (no recursion: any chain length); a link met
  // again while it is on the current path closes a cycle.
  enum class Mark { unseen, on_path, done };
  std::map<std::string, Mark> mark;
  struct Frame {
    std::string link;
    std::size_t next = 0;
    std::string via;  // the joint that led here
  };
  for (const auto& [start, unused] : children) {
    if (mark[start] != Mark::unseen) continue;
    std::vector<Frame> path{Frame{start, 0, ""}};
    mark[start] = Mark::on_path;
    while (!path.empty()) {
      Frame& top = path.back();
      const auto it = children.find(top.link);
      if (it == children.end() || top.next == it->second.size()) {
        mark[top.link] = Mark::done;
        path.pop_back();
        continue;
      }
      const Edge edge = it->second[top.next++];
      const Mark m = mark[edge.child];
      if (m == Mark::on_path) {
        std::string links, joints;
        bool in_cycle = false;
        for (const Frame& f : path) {
          in_cycle = in_cycle || f.link == edge.child;
          if (!in_cycle) continue;
          links += "'" + f.link + "' -> ";
          if (!f.via.empty() && f.link != edge.child) joints += "'" + f.via + "', ";
        }
        joints += "'" + edge.joint + "'";
        return "joint '" + edge.joint + "' closes a cycle of joints (" + joints + "): links " +
               links + "'" + edge.child + "' (link '" + edge.child +
               "' is reached twice; a URDF must be a tree)";
      }
      if (m == Mark::unseen) {
        mark[edge.child] = Mark::on_path;
        path.push_back(Frame{edge.child, 0, edge.joint});
      }
    }
  }
  return "";
}

}  // namespace

urdf::ModelInterfaceSharedPtr loadUrdf(const std::string& urdf, const std::string& who,
                                       std::string& source) {
  const auto first = urdf.find_first_not_of(" \t\r\n");
  const bool is_xml = first != std::string::npos && urdf[first] == '<';
  source = "<URDF string>";
  std::string xml;
  if (is_xml) {
    xml = urdf;
  } else {
    source = urdf;
    std::error_code ec;
    if (std::filesystem::exists(urdf, ec) && !std::filesystem::is_regular_file(urdf, ec)) {
      // A device or a pipe (/dev/zero) never ends or never holds a URDF.
      throw std::invalid_argument(who + ": " + source + ": not a regular file, not a URDF file");
    }
    constexpr std::uintmax_t kMaxBytes = std::uintmax_t{64} << 20;
    if (const auto bytes = std::filesystem::file_size(urdf, ec); !ec && bytes > kMaxBytes) {
      throw std::invalid_argument(who + ": " + source + ": " + std::to_string(bytes) +
                                  " bytes, more than the 64 MiB a URDF file may have");
    }
    std::ifstream file(urdf, std::ios::binary);
    if (!file) throw std::invalid_argument(who + ": " + source + ": cannot open the URDF file");
    std::ostringstream content;
    content << file.rdbuf();
    xml = content.str();
  }

  if (const std::string cycle = jointCycleError(xml); !cycle.empty()) {
    throw std::invalid_argument(who + ": " + source + ": " + cycle);
  }

  urdf::ModelInterfaceSharedPtr parsed;
  std::string messages;
  {
    // console_bridge's handler is global: one parse at a time.
    static std::mutex mutex;
    const std::lock_guard<std::mutex> lock(mutex);
    CapturingOutputHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      parsed = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      parsed.reset();
      messages = e.what();
    }
    console_bridge::restorePreviousOutputHandler();
    if (messages.empty()) messages = handler.messages();
  }
  if (!parsed) {
    // Locate XML syntax errors (urdfdom reports the message without the position).
    TiXmlDocument doc;
    doc.Parse(xml.c_str());
    std::string where;
    if (doc.Error()) {
      where = " (XML error at line " + std::to_string(doc.ErrorRow()) + ", column " +
              std::to_string(doc.ErrorCol()) + ": " + doc.ErrorDesc() + ")";
    }
    throw std::invalid_argument(who + ": " + source + ": urdfdom could not parse the URDF" +
                                (messages.empty() ? std::string() : ": " + messages) + where);
  }
  return parsed;
}

UrdfTreeRelease::~UrdfTreeRelease() {
  for (auto& [name, link] : urdf.links_) {
    link->child_links.clear();
    link->child_joints.clear();
  }
}

}  // namespace detail

Model Model::fromUrdf(const std::string& urdf, const std::string& root_link, Base base) {
  std::string source;
  const urdf::ModelInterfaceSharedPtr parsed =
      detail::loadUrdf(urdf, "sipline::Model::fromUrdf", source);
  const detail::UrdfTreeRelease release{*parsed};
  Model model = ModelBuilder(*parsed, source).build(root_link, base);
  model.free_base_ = base == Base::free;
  return model;
}

}  // namespace sipline
