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
//
// Mimic joints (URDF <mimic>) are tree joints without a generalized coordinate of their own:
//   q_this = multiplier * q(coordinate) + offset,  v_this = multiplier * v(coordinate), ...
// with `coordinate` the index in q of the independent joint they follow (a mimic of a mimic is
// resolved to that independent joint, the coefficients composed). For an independent joint,
// coordinate is its own index in q, multiplier 1 and offset 0.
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
  std::string parent_link;  // the URDF parent and child links
  std::string child_link;
  int coordinate = -1;  // index in q (and in joints()) of the generalized coordinate driving it
  bool mimic = false;   // a URDF mimic joint
  double multiplier = 1.0;
  double offset = 0.0;
  std::string mimicked;  // the joint its URDF <mimic> names ("" if none)
  // One of the six coordinates of a free base (Model::Base::free): unactuated, no URDF joint.
  bool free_base = false;
};

// A rigid body: URDF links welded together by fixed joints. Body 0 is the root body (fixed to the
// ground), whose frame is the root link's frame; the frame of body b > 0 is the joint frame of
// tree joint b - 1 (treeJoints()). The inertia is the combined inertia of its links, in the body
// frame.
struct Body {
  std::string name;  // the link the body starts with (the root link, or the link its joint moves)
  int parent = -1;   // parent body, -1 for the root
  int joint = -1;    // the tree joint that moves it (= index - 1), -1 for the root
  Inertia inertia;
  std::vector<std::string> links;  // the URDF links merged into it
};

// A named frame rigidly attached to a body: every URDF link is one (e.g. a sole or a hand), and
// so is every frame added by Model::addFrame.
struct Frame {
  std::string name;
  int body = 0;
  Placement<double> placement = Placement<double>::identity();  // frame in the body frame
  // Added frames (addFrame): the frame it was declared on and its placement there ("" and the
  // identity for a URDF link).
  std::string parent;
  Placement<double> placement_in_parent = Placement<double>::identity();
};

// A placement in the URDF convention of <origin xyz rpy>: translation xyz [m] and fixed-axis
// roll, pitch, yaw [rad], R = Rz(yaw) Ry(pitch) Rx(roll). Throws std::invalid_argument on a
// non-finite entry.
Placement<double> placementFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

class Model;

// A structured description of a model: its joints (type, axis, limits, coupling), its bodies
// (mass, merged links), total mass, the merged fixed joints and the dropped floating joint.
// text() renders it for a terminal, one line per joint and per body.
struct ModelSummary {
  struct JointRow {
    std::string name;
    std::string type;  // "revolute", "continuous" or "prismatic"
    std::string parent_link, child_link;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the URDF child link frame
    JointLimits limits{};
    bool reversed = false;
    int coordinate = -1;      // index in q of the coordinate driving it
    std::string mimicked;     // "" unless a mimic joint: the joint its <mimic> names
    std::string driven_by;    // the independent joint it follows ("" unless a mimic joint)
    double multiplier = 1.0;  // q = multiplier * q(driven_by) + offset
    double offset = 0.0;
  };
  struct BodyRow {
    std::string name;
    double mass = 0.0;
    std::vector<std::string> links;  // the URDF links merged into it
  };
  struct FrameRow {  // a frame added by Model::addFrame
    std::string name, parent, body;
    Placement<double> placement_in_parent = Placement<double>::identity();
  };
  std::string name, source, root_link;
  int nq = 0;
  double total_mass = 0.0;
  std::vector<JointRow> joints;  // every moving joint, tree order
  std::vector<BodyRow> bodies;
  std::vector<FrameRow> added_frames;      // Model::addFrame, in the order added
  std::vector<std::string> fixed_joints;   // merged
  std::string floating_joint, world_link;  // dropped free-base joint and link ("" if none)
  bool free_base = false;                  // Model::Base::free: joints base_x .. base_roll first

  std::string text() const;
};

// The kinematic tree.
//
// Indices. Bodies 0..n (0 = root); tree joints 0..n-1 (treeJoints()), tree joint j moves body
// j + 1. Parents precede children, so one forward loop over the tree joints visits every body
// after its parent. The generalized coordinates are the tree joints that are not mimic joints,
// in the same order: joints() (size nq = nv), and q, v, a and tau are indexed by them. Without
// mimic joints, joints() and treeJoints() are the same list.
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
  // Joints: revolute, continuous, prismatic, fixed (merged), mimic (see Joint), and one floating
  // joint from a massless URDF root link with no other joint (a simulator's "world"): the free
  // base, dropped with that link (the model's root is still the caller's choice; empty: the
  // floating joint's child). Planar joints and other floating joints are rejected. Links
  // without <inertial>, or with mass 0, are massless; an inertia must be positive semi-definite.
  // Ranges: mass <= 1e6 kg, inertia entries <= 1e12 kg m^2, origins, position limits, mimic
  // offsets and multipliers <= 1e6 in magnitude (urdf.cpp). Meshes are never read. The graph must
  // be a tree. Throws std::invalid_argument naming the file (or "<URDF string>") and the link or
  // joint (and field): missing file, malformed XML, unknown root link, not a tree, unsupported
  // joint, bad mimic, a number out of its range or NaN, non-PSD inertia, zero axis, lower > upper.
  //
  // Base::free (a floating base, for motions whose supports alternate, as a walk's): the model's
  // root is a massless world link (the URDF floating joint's parent if there is one, else
  // "world"), and six joints lead from it to the base link `root_link` (empty: the floating
  // joint's child, else the URDF's root link), each moving a massless link "<joint>_link":
  //   base_x, base_y, base_z    prismatic along the world's x, y, z, limits [-100, 100] m,
  //   base_yaw                  revolute about z, continuous,
  //   base_pitch, base_roll     revolute about the new y, then the newest x, limits +-1.5 rad,
  // so the base link's placement in the world is the URDF <origin xyz rpy> of (base_x, base_y,
  // base_z, base_roll, base_pitch, base_yaw). They come first in joints() (Joint::free_base) and
  // are not actuated: their generalized forces are what the environment must supply, and
  // root_wrench is the whole wrench on the robot from the world (at the world origin). Errors
  // as above, and a URDF without a floating joint that has a link or joint named "world", or a
  // joint or link named like the six.
  enum class Base { fixed, free };
  static Model fromUrdf(const std::string& urdf, const std::string& root_link = "",
                        Base base = Base::fixed);
  // Whether the model was built with Base::free (its first six coordinates are the base's).
  bool hasFreeBase() const { return free_base_; }

  // Sizes: nq = nv = number of generalized coordinates (joints()) = numTreeJoints() minus the
  // mimic joints; numTreeJoints() = numBodies() - 1.
  int nq() const { return static_cast<int>(joints_.size()); }
  int nv() const { return static_cast<int>(joints_.size()); }
  int numJoints() const { return static_cast<int>(joints_.size()); }
  int numTreeJoints() const { return static_cast<int>(tree_joints_.size()); }
  bool hasMimicJoints() const { return tree_joints_.size() != joints_.size(); }
  int numBodies() const { return static_cast<int>(bodies_.size()); }
  int numFrames() const { return static_cast<int>(frames_.size()); }

  // The generalized coordinates (independent joints), size nq.
  const std::vector<Joint>& joints() const { return joints_; }
  // The joints of the tree, one per moving body: tree joint j moves body j + 1 (the algorithms
  // walk these), mimic joints included.
  const std::vector<Joint>& treeJoints() const { return tree_joints_; }
  const std::vector<Body>& bodies() const { return bodies_; }
  const std::vector<Frame>& frames() const { return frames_; }
  // Precondition (assert): 0 <= index < size.
  const Joint& joint(int index) const;
  const Body& body(int index) const;
  const Frame& frame(int index) const;

  // Index of the joint (in joints(), i.e. in q) / frame with this name; std::invalid_argument if
  // there is none (a mimic joint has no index in q: see treeJointIndex).
  int jointIndex(std::string_view name) const;
  // Index in treeJoints() of the moving joint with this name; std::invalid_argument if none.
  int treeJointIndex(std::string_view name) const;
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

  // The floating joint dropped as the free base and its world-side link ("" if none).
  const std::string& floatingJoint() const { return floating_joint_; }
  const std::string& worldLink() const { return world_link_; }

  // Adds a frame named `name` rigidly attached to `parent` (a URDF link or a frame added
  // before), placed by `placement_in_parent` (the new frame in the parent frame): it moves with
  // the parent's body, at parent placement * placement_in_parent. Returns its index (the last
  // frame). Use it before building a Data: a Data built before no longer fits the model (the
  // algorithms refuse it). Throws std::invalid_argument naming the frame and the cause: empty
  // name, a name already taken by a link or frame, unknown parent, a non-finite entry, a
  // rotation that is not orthonormal (|R^T R - 1| > 1e-9 in some entry) or not proper (det < 0).
  int addFrame(const std::string& name, const std::string& parent,
               const Placement<double>& placement_in_parent);

  // Replaces body `index`'s inertia (body frame), e.g. with a payload added or its mass scaled
  // (sip's `uncertain:` parameters); totalMass() follows. Throws std::invalid_argument naming
  // the body: an index out of range, a negative or non-finite mass, a non-finite centre of mass
  // or rotational inertia.
  void setBodyInertia(int index, const Inertia& inertia);

  // What a user checks first (`sipline inspect`): see ModelSummary.
  ModelSummary summary() const;

  // Gravity acceleration in the root frame [m/s^2].
  const Eigen::Vector3d& gravity() const { return gravity_; }
  void setGravity(const Eigen::Vector3d& gravity) { gravity_ = gravity; }

 private:
  friend class ModelBuilder;

  std::string name_;
  std::string root_link_;
  std::string source_;
  std::vector<Joint> joints_;
  std::vector<Joint> tree_joints_;
  std::vector<Body> bodies_;
  std::vector<Frame> frames_;
  double total_mass_ = 0.0;
  std::string floating_joint_;
  std::string world_link_;
  std::vector<std::string> fixed_joints_;
  Eigen::Vector3d gravity_{0.0, 0.0, -9.81};
  bool free_base_ = false;
};

}  // namespace sipline
