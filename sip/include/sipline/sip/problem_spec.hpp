// The problem description: what a problem file (YAML) says, as plain data.
//
// A problem names the robot (URDF and the support link that is fixed to the ground), the spline
// (order, number of control points, knots), the duration bounds, the boundary conditions, the
// constraints, the objective and the options of plan, evaluate and certify (options.hpp: the
// sections evaluation, solver and certification fill ProblemSpec::plan, ::evaluate, ::certify
// over their defaults, each value's place kept in ::option_sources). parseProblem()
// reads and validates the YAML: unknown keys, wrong types, missing required keys and values out
// of range are std::invalid_argument naming the file, line and key. Names of joints and frames
// are resolved later against the URDF (sip::Problem), again with the line of the key.
// Units: SI throughout (m, rad, s, N, N m); times at instants as fractions of the duration.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sipline/sip/options.hpp"
#include "sipline/taylor/fwd.hpp"

namespace sipline::sip {

// Where a value came from in the problem file, for error messages ("kick.yaml:12:5: key 'x'").
struct SourceLocation {
  std::string file;
  int line = 0;     // 1-based; 0 when unknown
  int column = 0;   // 1-based
  std::string key;  // dotted path, e.g. "constraints.torque_change.joints"
  std::string describe() const;
};

enum class ObjectiveType { torque_change_squared, torque_squared, none };

// A frame added to the robot (robot.frames): `name` rigidly attached to `parent` (a URDF link or
// a frame declared before it), at translation xyz [m] and URDF roll-pitch-yaw rpy [rad] in the
// parent frame (Model::addFrame, placementFromXyzRpy).
struct FrameSpec {
  std::string name, parent;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
  SourceLocation where, where_parent;  // the entry's `name` and `parent` keys
};

struct RobotSpec {
  std::string urdf;       // path, resolved relative to the problem file
  std::string root_link;  // support link fixed to the ground (the paper: the right foot)
  SourceLocation where;   // of robot.root: an unknown or unusable root link
  // robot.free_base (instead of robot.root): a floating base at this link ("" the URDF's root,
  // or its floating joint's child), Model::Base::free; its supports are `contacts` entries with
  // `support: true` (docs/method.md, section 7, "A free base").
  bool free_base = false;
  std::string base_link;
  SourceLocation urdf_where;      // of robot.urdf: a missing, malformed or unsupported URDF
  std::vector<FrameSpec> frames;  // added to the model before any name is resolved
};

struct SplineSpec {
  int order = 5;              // spline order K (degree K - 1); not the Taylor order
  int control_points = 14;    // per joint
  std::vector<double> knots;  // empty: uniform clamped knots on [0, 1]
};

struct DurationSpec {
  double min = 0.5, max = 5.0, initial = 1.5;  // s
};

struct BoundarySpec {
  bool rest_at_start = true;  // zero velocity and acceleration at t = 0
  bool rest_at_end = true;    // ... and at t = T
  // Joint values of the start posture (rad or m), by joint name; joints not named are 0.
  std::map<std::string, double> start_posture;
  bool fix_start_posture = true;     // the start posture is given, not optimised
  bool end_at_start_posture = true;  // the final posture equals the start posture
  // Joint values of a fixed end posture, by joint name (joints not named: the start posture's
  // value). When given, the motion ends there (end_at_start_posture is then ignored).
  std::map<std::string, double> end_posture;
  SourceLocation where;      // the `start_posture` key (the section's when absent)
  SourceLocation where_end;  // the `end_posture` key (the section's when absent)
};

// The initial guess's postures besides the start and end (top-level `initial_guess`): the guess
// blends start -> each posture at its instant -> end, smoothly over the control points. Joints not
// named take the start posture's value. A seed only: nothing constrains the motion to pass there.
struct GuessPostureSpec {
  double at = 0.5;  // fraction of the duration, in (0, 1]; 1 only where the end posture is free
  std::map<std::string, double> posture;
  SourceLocation where;  // the `posture` key
};
struct InitialGuessSpec {
  std::vector<GuessPostureSpec> postures;  // increasing `at`
};

struct JointLimitSpec {
  bool position = true;  // URDF position limits via control-point bounds
  bool velocity = true;  // URDF velocity limits, linear in control points and T
  double acceleration = std::numeric_limits<double>::infinity();  // |q''| bound, rad/s^2
  double position_margin = 0.0;  // rad, shrinks the URDF position range on both sides
};

struct TorqueLimitSpec {
  bool enabled = true;
  double scale = 1.0;                             // fraction of the URDF effort limit
  std::map<std::string, double> override_limits;  // N m, by joint name
  SourceLocation where;
};

struct TorqueChangeSpec {
  std::vector<std::string> joints;                       // empty: all joints
  double max = std::numeric_limits<double>::infinity();  // |dtau/dt| bound, N m / s
  SourceLocation where;
};

// constraints.power_limits: |tau_j q'_j| <= max, a joint's mechanical power [W].
struct PowerLimitSpec {
  std::vector<std::string> joints;                       // empty: all joints
  double max = std::numeric_limits<double>::infinity();  // W; rows only when finite
  SourceLocation where;
};

// How a contact's friction is constrained (docs/method.md, sections 2 and 7): the exact quadratic
// cone |F_t| <= mu F_z, or the inscribed linear pyramid of `pyramid_sides` faces (inside the
// cone: every wrench it admits the cone admits).
enum class FrictionModel { cone, pyramid };

struct ContactSpec {
  bool enabled = false;
  std::string frame;      // sole frame of the support foot (z up, origin on the sole)
  double friction = 0.7;  // Coulomb mu: Fx^2 + Fy^2 <= mu^2 Fz^2
  FrictionModel friction_model = FrictionModel::cone;  // the friction rows: cone or pyramid
  int pyramid_sides = 4;          // pyramid only: faces of the inscribed pyramid, 3 .. 64
  double min_normal_force = 0.0;  // Fz >= this, N
  // ZMP bounds in the sole frame: x_min Fz <= -My <= x_max Fz, y_min Fz <= Mx <= y_max Fz.
  double zmp_x_min = -0.1, zmp_x_max = 0.1, zmp_y_min = -0.05, zmp_y_max = 0.05;
  // The ZMP rows keep the CoP this far inside the polygon above [m] (0 <= m < half its narrower
  // side): the sole stays physical (the simulator's, the figures'), the plan keeps a margin.
  double cop_margin = 0.0;
  // The moment about the normal bounded by what friction on the rigid rectangular sole can give
  // (rows `torsion.k`, docs/method.md section 2, "Torsion").
  bool torsion = false;
  SourceLocation where;
};

// A frame held at a constant pose all along (continuous equality, paper IV-A).
struct HoldPoseSpec {
  std::string frame;
  bool position = true, orientation = true;
  double position_tolerance = 1e-3;     // m, certified bound on |p(t) - p(0)| per axis
  double orientation_tolerance = 1e-2;  // certified bound on |R(t) - R(0)| per entry
  SourceLocation where;
};

// A frame's origin kept inside an axis-aligned box of the root (ground) frame, all along.
struct FrameBoxSpec {
  std::string frame;
  Eigen::Vector3d min = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  SourceLocation where;
};

// A frame's origin position and/or linear velocity (root frame) at t = at * T.
struct InstantSpec {
  std::string frame;
  double at = 0.5;                          // fraction of the duration, in [0, 1]
  std::optional<Eigen::Vector3d> position;  // m
  std::optional<Eigen::Vector3d> velocity;  // m/s
  // Components that are free (NaN in the file or 'null') are not constrained.
  double tolerance = 1e-3;
  SourceLocation where;
};

// A contact besides the root's (docs/method.md, section 7; top-level list `contacts`): `frame`
// touches the environment during its window [start, end] (fractions of T, each a knot of the
// spline), held at a target pose; its wrench is a decision variable that vanishes at an interior
// window end (touch-down, lift-off).
enum class ContactType { planar, point };
struct ExtraContactSpec {
  std::string frame;
  double start = 0.0, end = 1.0;  // the window, fractions of the duration
  ContactType type = ContactType::planar;
  double friction = 0.7;  // Coulomb mu > 0: F_x^2 + F_y^2 <= mu^2 F_z^2 (contact frame)
  FrictionModel friction_model = FrictionModel::cone;  // the friction rows: cone or pyramid
  int pyramid_sides = 4;          // pyramid only: faces of the inscribed pyramid, 3 .. 64
  double min_normal_force = 0.0;  // N, on the window's core (ramped at touch-down and lift-off)
  // planar: the centre-of-pressure region, a convex polygon of the frame's x-y plane [m],
  // counter-clockwise (a clockwise list is reversed on reading).
  std::vector<Eigen::Vector2d> polygon;
  // planar: the CoP rows keep the CoP this far inside the polygon [m] (less than the distance of
  // its vertices' mean to its nearest edge); torsion: the moment about the normal bounded as the
  // root's (ContactSpec::torsion; the polygon must then be a rectangle along the frame's axes).
  double cop_margin = 0.0;
  bool torsion = false;
  // The target pose in the root frame: position [m] and, planar only, roll-pitch-yaw [rad]
  // (R = Rz(yaw) Ry(pitch) Rx(roll)). Unset (`target: window_start`): the frame's pose in the
  // start posture, for a window starting at 0.
  std::optional<Eigen::Vector3d> target_position;
  std::optional<Eigen::Vector3d> target_rpy;
  double position_tolerance = 1e-3;     // m, certified bound per axis of the held position
  double orientation_tolerance = 1e-2;  // certified bound per rotation-matrix entry
  // Not a key of the file: a motion planned elsewhere (motionProblem, docs/motion-files.md) gives
  // the wrench on the whole window, not vanishing at its ends: the envelope s_c is then 1 on the
  // window (its control points are the wrench points), so that w_c = w^_c there.
  bool envelope_whole_window = false;
  // With robot.free_base: a support (a foot), which carries what the dynamics leave to the
  // supports (docs/method.md, section 7, "A free base"); otherwise an error.
  bool support = false;
  SourceLocation where;         // the `frame` key
  SourceLocation where_window;  // the `window` key
  SourceLocation where_target;  // the `target` key (or the entry)
};

struct ConstraintsSpec {
  JointLimitSpec joint_limits;
  TorqueLimitSpec torque_limits;
  TorqueChangeSpec torque_change;
  PowerLimitSpec power_limits;
  ContactSpec contact;
  std::vector<HoldPoseSpec> hold_pose;
  std::vector<FrameBoxSpec> frame_box;
  std::vector<InstantSpec> at_instants;
};

// objective.track (docs/motion-files.md, Repair): the deviation from a motion planned elsewhere,
// w * integral over [0, T_ref] of sum_j (q_j(t T / T_ref) - q_ref_j(t))^2 dt (T_ref the motion's
// duration, T the plan's: compared at equal fractions of the durations), beside the objective.
struct TrackSpec {
  std::string motion;         // the motion file (resolved against the problem file); empty: none
  std::string interpolation;  // a knot file's (motion.hpp, Interpolation); empty for JSON
  double weight = 0.0;        // w > 0 [1 / (rad^2 s)]
  SourceLocation where, where_motion, where_interpolation;
};

struct ObjectiveSpec {
  ObjectiveType type = ObjectiveType::torque_change_squared;
  double weight = 1.0;
  std::vector<std::string> joints;  // empty: all
  // w_W of the contact-wrench term (docs/method.md, section 7): 0 off; needs extra contacts.
  double contact_wrench_weight = 0.0;
  TrackSpec track;  // objective.track
};

// The problem's own part of the `evaluation` section: its time intervals (the section's other
// keys are options: ProblemSpec::plan, ::evaluate).
struct EvaluationSpec {
  int subdivisions = 1;  // time intervals per knot span
};

// collisions: (docs/method.md, section 8). Geometry in a link's frame [m], adding to the covering
// spheres of the URDF's <collision> primitives or replacing them (replace: true).
struct LinkGeometrySpec {
  std::string link;
  bool replace = false;
  std::vector<Eigen::Vector3d> sphere_centres;
  std::vector<double> sphere_radii;
  std::vector<Eigen::Vector3d> capsule_a, capsule_b;
  std::vector<double> capsule_radii;
  SourceLocation where;  // of the entry's `link` key
};

enum class ObstacleType { plane, sphere, capsule, box };

// An obstacle fixed in the root frame (the support link's frame):
//   plane:   the half-space normal . (x - point) <= 0 (normal normalised, into free space)
//   sphere:  centre `point`, radius;   capsule: the segment point-b swept by radius
//   box:     centre `point`, axes rotated by rpy (URDF roll-pitch-yaw), half_extents > 0 along
//            them: |R^T (x - point)|_k <= half_extents_k.
struct ObstacleSpec {
  std::string name;
  ObstacleType type = ObstacleType::sphere;
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero(), rpy = Eigen::Vector3d::Zero();
  double radius = 0.0;
  SourceLocation where;
};

// Link a against link b (a self pair) or obstacle b, with its minimum clearance [m].
struct CollisionPairSpec {
  std::string a, b;
  double clearance = std::numeric_limits<double>::quiet_NaN();  // NaN: collisions.clearance
  SourceLocation where, where_a, where_b;
};

struct CollisionsSpec {
  double clearance = 0.0;    // default minimum clearance [m]
  double max_excess = 0.01;  // capsule coverings: sphere radius <= capsule radius + this [m]
  std::vector<LinkGeometrySpec> geometry;
  std::vector<ObstacleSpec> obstacles;
  std::vector<CollisionPairSpec> pairs;
  // self_all: every pair of links with geometry, except links of one body, a joint's parent and
  // child links' bodies, and self_except.
  bool self_all = false;
  std::vector<std::pair<std::string, std::string>> self_except;
  std::vector<SourceLocation> where_except;
  double self_clearance = std::numeric_limits<double>::quiet_NaN();  // NaN: clearance
  SourceLocation where;
};

// uncertain: (docs/method.md, section 9) ranges of model parameters that a certificate holds for.
// The certificate (and the planner, `plan: corners`) takes every row at every corner of the box;
// the model of the rows' scales, the objective and the figures is the nominal one.
struct PayloadSpec {  // a point mass rigidly attached to `frame`, at `offset` in the frame [m]
  std::string frame;
  double lo = 0.0, hi = 0.0;                                  // mass range [kg], 0 <= lo <= hi
  double nominal = std::numeric_limits<double>::quiet_NaN();  // NaN: the midpoint
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();           // fixed; with a box: the box's centre
  // An offset box (`offset: [[xlo, xhi], [ylo, yhi], [zlo, zhi]]`): the point anywhere in
  // [offset_lo, offset_hi] (per axis, lo <= hi), parameters payload[FRAME].offset.x/y/z.
  bool offset_box = false;
  Eigen::Vector3d offset_lo = Eigen::Vector3d::Zero(), offset_hi = Eigen::Vector3d::Zero();
  SourceLocation where;  // the entry's `frame` key
};
struct MassScaleSpec {  // the inertia of the body starting at `link` scaled by s in [lo, hi]
  std::string link;
  double lo = 1.0, hi = 1.0;
  double nominal = std::numeric_limits<double>::quiet_NaN();  // NaN: 1 if in range, else midpoint
  SourceLocation where;
};
struct FrictionRangeSpec {  // a contact's Coulomb mu in [lo, hi] (the rows take lo)
  std::string contact;      // the root contact's frame or an extra contact's name
  double lo = 0.0, hi = 0.0;
  SourceLocation where;
};
struct UncertainSpec {
  std::vector<PayloadSpec> payloads;         // key `payload`
  std::vector<MassScaleSpec> mass_scales;    // key `mass_scale`
  std::vector<FrictionRangeSpec> frictions;  // key `friction`
  SourceLocation where;
  bool empty() const { return payloads.empty() && mass_scales.empty() && frictions.empty(); }
};

struct ProblemSpec {
  std::string source;    // file the spec was read from ("<string>" when parsed from text)
  std::string base_dir;  // directory relative paths are resolved against
  std::string text;      // the problem text as read (hashed into solution files)
  RobotSpec robot;
  SplineSpec spline;
  DurationSpec duration;
  BoundarySpec boundary;
  ConstraintsSpec constraints;
  ObjectiveSpec objective;
  EvaluationSpec evaluation;
  // The options of the three operations as this file sets them (options.hpp): `evaluation`,
  // `solver`, `certification` and `uncertain.plan` over the defaults, and the place of each value
  // the file gives (for IsValid's messages).
  PlanOptions plan;
  EvaluateOptions evaluate;
  CertifyOptions certify;
  OptionSources option_sources;
  CollisionsSpec collisions;
  std::vector<ExtraContactSpec> contacts;  // the contacts besides the root's (`contacts`)
  UncertainSpec uncertain;                 // parameter ranges (`uncertain`)
  InitialGuessSpec initial_guess;
};

// Reads a problem file. Throws std::invalid_argument naming file, line and key on bad input.
ProblemSpec loadProblem(const std::string& path);
// Parses problem text; `source` names it in messages, `base_dir` resolves relative paths.
ProblemSpec parseProblem(const std::string& yaml, const std::string& source,
                         const std::string& base_dir);

const char* toString(ObjectiveType t);
const char* toString(ContactType t);

}  // namespace sipline::sip
