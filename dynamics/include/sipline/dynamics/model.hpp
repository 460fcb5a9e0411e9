// sipline::Model — a kinematic tree of rigid bodies read from a URDF and rooted at any link
// (the support link: the paper fixes HRP-2's right foot to the ground). The model is double;
// the algorithms (rnea.hpp, kinematics.hpp, ...) run on any Scalar with a Data<Scalar>.
#pragma once

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "sipline/dynamics/spatial.hpp"

namespace sipline {

// Revolute (URDF revolute and continuous) or prismatic. Every joint has one degree of freedom.
enum class JointType { revolute, prismatic };

// Limits of one joint, in the joint's units (rad, rad/s, N m for revolute; m, m/s, N for
// prismatic). A continuous joint has lower = -inf and upper = +inf; a velocity or effort limit
// absent from the URDF is +inf.
struct JointLimits {
  double lower;
  double upper;
  double velocity;
  double effort;
};

// One joint of the tree: joint j moves body j + 1 relative to body parent_body (< j + 1).
//
// The joint frame J is placed at q = 0 by the constant placement `placement` in the parent
// body's frame, with its z axis along the joint axis (the model build rotates every joint so);
// the body frame of the moved body is J after the motion:
//   revolute:  X_parent_body(q) = placement * Rz(q),   Rz(q) = rotation by q [rad] about z,
//   prismatic: X_parent_body(q) = placement * Tz(q),   Tz(q) = translation by q [m] along z.
// A reversed joint (one on the path from the URDF root to the model root) is traversed from the
// URDF child link to the URDF parent link: axis negated and placement inverted. q keeps the URDF
// meaning — the same q gives the same relative placement of the two URDF links as in the
// URDF-rooted model — and so does the torque (tau q' is the power the actuator delivers).
struct Joint {
  std::string name;
  JointType type = JointType::revolute;
  bool continuous = false;  // URDF continuous joint (revolute without position limits)
  bool reversed = false;    // traversed from the URDF child to the URDF parent
  int parent_body = 0;
  int body = 1;
  Placement<double> placement = Placement<double>::identity();
  Eigen::Vector3d urdf_axis = Eigen::Vector3d::UnitZ();  // unit axis in the URDF child link frame
  JointLimits limits{};
};

// A rigid body: URDF links welded together by fixed joints. Body 0 is the root body (fixed to the
// ground), whose frame is the root link's frame; the frame of body b > 0 is the joint frame of
// joint b - 1. The inertia is the combined inertia of its links, in the body frame.
struct Body {
  std::string name;  // the link the body starts with (the root link, or the link its joint moves)
  int parent = -1;   // parent body, -1 for the root
  int joint = -1;    // the joint that moves it (= index - 1), -1 for the root
  Inertia inertia;
  std::vector<std::string> links;  // the URDF links merged into it
};

// A named frame rigidly attached to a body: every URDF link is one (e.g. a sole or a hand).
struct Frame {
  std::string name;
  int body = 0;
  Placement<double> placement = Placement<double>::identity();  // frame in the body frame
};

// The kinematic tree.
//
// Indices. Bodies 0..n (0 = root); joints 0..n-1, joint j moves body j + 1; q, v, a and tau are
// indexed by joint (nq = nv = n). Parents precede children, so one forward loop over the joints
// visits every body after its parent.
//
// Joint order (stable, documented): depth-first pre-order of the tree rooted at the root link;
// the joints leaving a link are taken in lexicographic order of their names (urdfdom's order),
// fixed joints included, and a fixed joint's child link is explored at once as part of the same
// body. For HRP-2's names rooted at r_sole this is RLEG_JOINT5..0 (reversed), CHEST_JOINT0..1,
// HEAD_JOINT0..1, LARM_JOINT0..6, RARM_JOINT0..6, LLEG_JOINT0..5. The order depends on the root:
// map values between models by name (jointIndex).
//
// Gravity is a constant acceleration in the root frame, (0, 0, -9.81) m/s^2 unless set.
class Model {
 public:
  // Builds the tree from a URDF file path or a URDF XML string (a string whose first
  // non-blank character is '<' is XML), rooted at `root_link` (empty: the URDF's root link).
  // Joints: revolute, continuous, prismatic, fixed (merged). Mimic, floating and planar
  // joints are rejected. Links without <inertial> are massless; an inertial needs mass > 0 and a
  // positive definite inertia. Throws std::invalid_argument naming the file (or "<URDF string>")
  // and the offending link or joint: missing file, malformed XML, unknown root link, unsupported
  // joint, bad inertia, zero axis, lower limit above upper limit.
  static Model fromUrdf(const std::string& urdf, const std::string& root_link = "");

  // Sizes: nq = nv = number of joints = numBodies() - 1.
  int nq() const { return static_cast<int>(joints_.size()); }
  int nv() const { return static_cast<int>(joints_.size()); }
  int numJoints() const { return static_cast<int>(joints_.size()); }
  int numBodies() const { return static_cast<int>(bodies_.size()); }
  int numFrames() const { return static_cast<int>(frames_.size()); }

  const std::vector<Joint>& joints() const { return joints_; }
  // The joints of the tree, one per moving body: tree joint j moves body j + 1 (the algorithms
  // walk these). Today every tree joint is a generalized coordinate, so this is joints().
  const std::vector<Joint>& treeJoints() const { return joints_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Frame>& frames() const { return frames_; }
  // Precondition (assert): 0 <= index < size.
  const Joint& joint(int index) const;
  const Body& body(int index) const;
  const Frame& frame(int index) const;

  // Index of the joint / frame with this name; std::invalid_argument if there is none.
  int jointIndex(std::string_view name) const;
  int frameIndex(std::string_view name) const;
  bool hasJoint(std::string_view name) const;
  bool hasFrame(std::string_view name) const;
  std::vector<std::string> jointNames() const;

  // Limits per joint, size nq, in joint units (see JointLimits).
  Eigen::VectorXd lowerPositionLimits() const;
  Eigen::VectorXd upperPositionLimits() const;
  Eigen::VectorXd velocityLimits() const;
  Eigen::VectorXd effortLimits() const;

  // The robot name from the URDF, the root link, and where the URDF came from (path or
  // "<URDF string>").
  const std::string& name() const { return name_; }
  const std::string& rootLink() const { return root_link_; }
  const std::string& source() const { return source_; }

  // Sum of all body masses [kg].
  double totalMass() const { return total_mass_; }

  // Gravity acceleration in the root frame [m/s^2].
  const Eigen::Vector3d& gravity() const { return gravity_; }
  void setGravity(const Eigen::Vector3d& gravity) { gravity_ = gravity; }

 private:
  friend class ModelBuilder;

  std::string name_;
  std::string root_link_;
  std::string source_;
  std::vector<Joint> joints_;
  std::vector<Body> bodies_;
  std::vector<Frame> frames_;
  double total_mass_ = 0.0;
  Eigen::Vector3d gravity_{0.0, 0.0, -9.81};
};

}  // namespace sipline
