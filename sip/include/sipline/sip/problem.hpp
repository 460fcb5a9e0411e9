// sipline::sip::Problem — a problem description resolved against its robot: the model, the
// spline layout, the decision vector and the list of constraint rows.
//
// Decision vector X (what the optimiser moves), in parameter blocks of Ceres:
//   [free control-point columns ..., wrench points of the extra contacts ..., T]
// A column is the control points of all joints at one index i (one value per joint). With rest at
// both ends (zero velocity and acceleration, order K >= 3) columns 0..2 are equal and so are
// columns m-3..m-1 (bspline/parameterization.hpp gives the proof); the start columns are the
// fixed start posture unless `boundary.fix_start_posture` is false, the end columns are one free
// block (or fixed: the start posture with `end_at_start_posture`, or `boundary.end_posture`). Every
// interior column is its own block; T is the last block (size 1). A knot span depends on K
// consecutive columns and T only, and on the wrench points among them of the contacts in their
// phase there. Each extra contact's wrench spline (docs/method.md, section 7) has one block per
// basis function whose support meets its window (ExtraContact::wrench_blocks), in units of
// wrenchUnit() ~ M g (N for forces, N m for moments), so that they are of order 1 like the joint
// angles.
//
// Rows: every continuous constraint is a row "expression e(t) in [lo, hi] for all t" with a
// scale (1 / typical magnitude) for the optimiser. Discrete constraints are instant rows
// "e(alpha T) in [lo, hi]". Joint position limits are bounds of X; velocity and acceleration
// limits are rows on the derivative splines' control points.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/bspline.hpp"
#include "sipline/dynamics.hpp"
#include "sipline/sip/collisions.hpp"
#include "sipline/sip/problem_spec.hpp"
#include "sipline/sip/row.hpp"

namespace sipline::sip {

enum class InstantType { position, velocity };
struct InstantRow {
  InstantType type;
  std::string name;
  int frame = -1, component = 0;
  double at = 0.5;  // fraction of T
  double target = 0.0, tolerance = 1e-3;
};

// The limits of a mimic joint m (q_m = multiplier q_k + offset, k = coordinate), enforced on the
// spline of coordinate k through the coupling: position and velocity (the convex hull of the
// control points and of the derivative's control points, mapped by the affine coupling), and the
// effort limit as a continuous row (RowType::mimic_torque). velocity is +inf when the velocity
// limits are off or the URDF has none.
struct MimicLimit {
  int tree_joint = -1, coordinate = -1;
  double multiplier = 1.0, offset = 0.0;
  double lower = 0.0, upper = 0.0, velocity = 0.0;
  std::string name;
};

// A contact besides the root's, resolved against the robot and the knots (docs/method.md,
// section 7): the window snapped to knots, the control points of its wrench spline and of its
// envelope, the evaluation intervals of its phase and the held target pose.
struct ExtraContact {
  int frame = -1;  // model frame (on a moving body)
  ContactType type = ContactType::planar;
  double start = 0.0, end = 1.0;  // window in u = t / T, each a knot value
  // Evaluation intervals inside the window: first .. last (inclusive).
  int first_interval = 0, last_interval = -1;
  // J_c: the basis functions (control-point indices) whose support meets the window's interior,
  // the wrench spline's; I_c: those whose support lies in the window, the envelope's.
  std::vector<int> wrench_points, envelope_points;
  Placement<double> target = Placement<double>::identity();  // in the root frame
  int index = -1;  // its entry in Problem::spec().contacts
  // Decision variables: one parameter block per wrench point (parallel to wrench_points), of
  // `components` entries (6: F then M for a planar contact, 3: F for a point contact), each in
  // units of Problem::wrenchUnit().
  int components = 6;
  std::vector<int> wrench_blocks;
  // Its rows in Problem::contactControlPoints(): the wrench's components from `row`, then the
  // envelope s_c at row + components.
  int row = -1;
  int envelopeRow() const { return row + components; }
  // The contact's last row: the envelope's, or its transfer ramp's right after it.
  int lastRow() const { return ramp_row >= 0 ? ramp_row : envelopeRow(); }
  // robot.free_base: a support (ExtraContactSpec::support). One that touches down while another
  // support is in contact and lifts off inside its window takes the weight over through the
  // transfer ramp sigma (docs/method.md, section 7, "A free base"): its row of the contact
  // spline (-1 if none: else envelopeRow() + 1) and its fixed control points there (0, 0.5 or
  // 1).
  bool support = false;
  int ramp_row = -1;
  Eigen::VectorXd ramp_points;
  // Whether the contact acts on evaluation interval i (its phase), or at u = t / T.
  bool activeOn(int interval) const {
    return interval >= first_interval && interval <= last_interval;
  }
  bool activeAt(double u) const { return u >= start && u <= end; }
};

// One uncertain model parameter (spec `uncertain`, docs/method.md section 9): a payload's mass
// [kg] ("payload[r_hand].mass") or a body's mass scale ("mass_scale[BODY]"), with its range and
// the nominal value the problem's model() has. Friction ranges are not parameters of the model:
// the friction rows take the range's lower end (the cone only shrinks as mu does).
// A payload's offset box adds one parameter per axis ("payload[r_hand].offset.x", m in the
// frame, offset_axis 0..2): the rows are quadratic in the offset, so the certificate proves them
// over the whole box with Taylor models in (t, offset) instead of at its corners.
struct UncertainParameter {
  std::string name;
  double lo = 0.0, hi = 0.0, nominal = 0.0;
  int offset_axis = -1;  // 0, 1, 2: an axis of a payload's offset box; -1: a mass or a scale
};

struct MotionPieces;  // motion.hpp

// objective.track resolved (TrackSpec): the tracked motion r(u) = q_ref(u T_ref), u = t / T, and
// the term as a quadratic form in the control points P (numJoints x m):
//   w T_ref int_0^1 sum_j (q_j(u) - r_j(u))^2 du
//     = w T_ref (sum_j (P_j - R_j)^T G (P_j - R_j) + floor),
// G the Gram matrix of the B-spline basis on [0, 1] (G = U^T U, U upper triangular), R the L2
// projection of r onto the spline's space (G R_j = int N r_j) and floor what no spline of the
// problem can fit (sum_j int r_j^2 - R_j^T G R_j). The integrals are Gauss-Legendre sums exact for
// the polynomial pieces of the common refinement of the knots and the motion's breakpoints (up to
// rounding).
struct TrackTerm {
  std::shared_ptr<const MotionPieces> motion;
  std::vector<int> motion_rows;         // per joint of the model: its row in the motion
  double weight = 0.0, duration = 0.0;  // w, T_ref
  Eigen::MatrixXd gram_factor;          // U (m x m, upper triangular)
  Eigen::MatrixXd reference;            // R (numJoints x m)
  double floor = 0.0;
};

class Problem {
 public:
  // Resolves the spec (loads the URDF, checks names). Errors: std::invalid_argument naming the
  // problem file, line and key.
  explicit Problem(ProblemSpec spec);
  static Problem load(const std::string& path) { return Problem(loadProblem(path)); }

  const ProblemSpec& spec() const { return spec_; }
  const Model& model() const { return *model_; }
  int numJoints() const { return model_->nv(); }
  // The B-splines' order K (degree K - 1); the Taylor order is an option (options.hpp).
  int splineOrder() const { return spec_.spline.order; }
  int numControlPoints() const { return spec_.spline.control_points; }
  const Eigen::VectorXd& knots() const { return knots_; }
  int numSpans() const { return num_spans_; }
  // Time intervals of the evaluation: each knot span split into `subdivisions` pieces.
  int numIntervals() const { return num_spans_ * spec_.evaluation.subdivisions; }
  // Span and u-range [ua, ub] of evaluation interval i.
  int intervalSpan(int i) const;
  std::pair<double, double> intervalParameter(int i) const;

  // ---- decision vector ----
  int numBlocks() const { return static_cast<int>(block_sizes_.size()); }
  const std::vector<int>& blockSizes() const { return block_sizes_; }
  int numParameters() const { return num_parameters_; }
  int durationBlock() const { return numBlocks() - 1; }
  // The control-point column blocks are the first ones; the wrench blocks follow, T is last.
  int numColumnBlocks() const { return num_column_blocks_; }
  int blockOffset(int b) const { return block_offsets_[b]; }
  // Block of control-point column c, or -1 when it is fixed (start posture).
  int columnBlock(int c) const { return column_block_[c]; }
  // Parameter blocks that interval i depends on (sorted, T last).
  const std::vector<int>& intervalBlocks(int i) const { return interval_blocks_[i]; }
  Eigen::MatrixXd controlPoints(const Eigen::VectorXd& x) const;  // numJoints x m
  double duration(const Eigen::VectorXd& x) const { return x[num_parameters_ - 1]; }
  BSpline spline(const Eigen::VectorXd& x) const;
  // The start posture (values per joint), and X of "stand still in it for T = duration.initial".
  const Eigen::VectorXd& startPosture() const { return start_; }
  // The end posture (the start posture unless boundary.end_posture is given).
  const Eigen::VectorXd& endPosture() const { return end_; }
  // Value of joint j in fixed column c (columnBlock(c) == -1): start or end posture.
  double fixedValue(int c, int j) const { return (c < numControlPoints() / 2 ? start_ : end_)[j]; }
  Eigen::VectorXd initialGuess() const;
  // X from control points and T (the columns must satisfy the tied structure) and, with extra
  // contacts, the contacts' control points (contactControlPoints' layout: the wrench entries of
  // the wrench points, zero elsewhere, and the envelopes exactly).
  Eigen::VectorXd decisionVector(const Eigen::MatrixXd& control_points, double duration,
                                 const Eigen::MatrixXd& contact_control_points = {}) const;
  // ---- extra contacts' wrenches (docs/method.md, section 7) ----
  // Rows of the contact spline: per contact its wrench components (N, N m; zero at the control
  // points outside its wrench points) and its envelope (0 or 1). 0 without extra contacts.
  int numContactRows() const { return num_contact_rows_; }
  Eigen::MatrixXd contactControlPoints(const Eigen::VectorXd& x) const;  // rows x m
  // The contact spline (same order and knots as the joints'); only with extra contacts.
  BSpline contactSpline(const Eigen::VectorXd& x) const;
  // The wrench variables' unit [N]: the power of two nearest M g (so that X and the contact
  // control points convert exactly).
  double wrenchUnit() const { return wrench_unit_; }
  // A contact's name in rows and files: its frame, with "@start" when the frame has several
  // windows (e.g. "l_sole", "l_sole@0.5").
  std::string contactName(int contact) const;
  // Names of the contact spline's rows ("l_sole.Fx" .. "l_sole.Mz", "l_sole.envelope").
  std::vector<std::string> contactRowNames() const;
  // Bounds of X: control points within the joint position limits (convex hull), T in bounds.
  // With mimic joints, a coordinate's range is also narrowed to where its mimics stay within
  // theirs (positionLowerLimits / positionUpperLimits, before the position margin).
  Eigen::VectorXd lowerBounds() const;
  Eigen::VectorXd upperBounds() const;

  // ---- constraints ----
  const std::vector<Row>& rows() const { return rows_; }
  // Whether row r is evaluated on interval i, or at u = t / T: every row everywhere, except an
  // extra contact's rows, in its phase only.
  bool rowActive(int row, int interval) const {
    const int c = rows_[static_cast<std::size_t>(row)].contact;
    return c < 0 || contacts_[static_cast<std::size_t>(c)].activeOn(interval);
  }
  bool rowActiveAt(int row, double u) const {
    const int c = rows_[static_cast<std::size_t>(row)].contact;
    return c < 0 || contacts_[static_cast<std::size_t>(c)].activeAt(u);
  }
  const std::vector<InstantRow>& instantRows() const { return instants_; }
  // The collision pairs' clearance terms (docs/method.md, section 8), one per clearance row.
  const std::vector<ClearanceTerm>& clearanceTerms() const { return clearance_terms_; }
  // The contacts besides the root's, resolved (docs/method.md, section 7).
  const std::vector<ExtraContact>& contacts() const { return contacts_; }
  // robot.free_base (Model::hasFreeBase): where `active` (per contacts(), ContactInputs::active)
  // says which contacts are in their phase, the support that carries what the dynamics leave
  // (the wrench the world must exert, less the free contacts'), and the support that takes it
  // over through its transfer ramp (-1 if none; docs/method.md, section 7, "A free base"). A
  // support in contact that is neither is a free contact there (two supports to the end).
  struct SupportRoles {
    int carrier = -1, arriving = -1;
  };
  SupportRoles supportRoles(const std::vector<char>& active) const;
  bool freeBase() const { return model_->hasFreeBase(); }
  // Joints whose d tau / dt enters the objective (empty when the objective is not on it).
  const std::vector<int>& objectiveJoints() const { return objective_joints_; }
  // The contact-wrench term's integrand factors (objective.contact_wrench_weight, docs/method.md
  // section 7): gain * (component of the wrench), contact -1 the root's (at the sole frame) or an
  // extra contact's s w^ (0 outside its phase). gain^2 * objective().weight = w_W / ((M g)^2 T0),
  // divided by l_c^2 for a moment.
  struct WrenchFactor {
    int contact = -1, component = 0;
    double gain = 0.0;
  };
  const std::vector<WrenchFactor>& objectiveWrenchFactors() const { return wrench_factors_; }
  // Every objective factor: the joints' then the wrench components'.
  int numObjectiveFactors() const {
    return static_cast<int>(objective_joints_.size() + wrench_factors_.size());
  }
  // The objective's integrand (d tau / dt or tau of the objective joints) and weight.
  struct Objective {
    ObjectiveType type = ObjectiveType::none;
    double weight = 1.0;
  };
  const Objective& objective() const { return objective_; }
  // objective.track resolved (null without it).
  const TrackTerm* track() const { return track_ ? track_.get() : nullptr; }
  // Duration bounds [s], and whether the joint position limits are constraints.
  double minDuration() const { return spec_.duration.min; }
  double maxDuration() const { return spec_.duration.max; }
  double initialDuration() const { return spec_.duration.initial; }
  bool positionLimited() const { return spec_.constraints.joint_limits.position; }
  bool needsTorqueDerivative() const { return needs_tau_dot_; }
  // Sole frame placement in the root frame (constant), when contact rows exist.
  const Placement<double>& solePlacement() const { return sole_; }
  // Frames whose placement the rows need (forward kinematics on each interval).
  const std::vector<int>& rowFrames() const { return row_frames_; }
  // The position range of each coordinate: its URDF range intersected with the ranges its mimic
  // joints' limits map to through their couplings (rounded inwards: every point of it keeps
  // every mimic within its limits exactly).
  const Eigen::VectorXd& positionLowerLimits() const { return pos_lo_; }
  const Eigen::VectorXd& positionUpperLimits() const { return pos_hi_; }
  // The mimic joints (of a model with any), in tree order.
  const std::vector<MimicLimit>& mimicLimits() const { return mimics_; }
  // Velocity / acceleration limit vectors (per joint; +inf when unlimited). A coordinate that
  // mimic joints follow has the smallest of its own velocity limit and |v_m| / |multiplier|.
  const Eigen::VectorXd& velocityLimits() const { return vel_limits_; }
  const Eigen::VectorXd& accelerationLimits() const { return acc_limits_; }

  // ---- uncertain parameters (docs/method.md, section 9) ----
  // The model parameters with a range (empty without `uncertain`), and the corners of their box:
  // 2^p with p the parameters whose range is not a point (1 without any).
  const std::vector<UncertainParameter>& uncertainParameters() const { return uncertain_; }
  int numCorners() const;
  // The parameter values at corner k (bit i of k: parameter i at hi; a point range at lo).
  // An offset box's axes count as ranged parameters here: the planner's corners (`plan:
  // corners`) are the box's corners too; the certificate proves the offset's whole box.
  std::vector<double> cornerValues(int corner) const;
  // "payload[r_hand].mass=1, mass_scale[BODY]=0.9": corner k for messages and row names.
  std::string cornerName(int corner) const;
  // This problem with the model at corner k: the same decision vector, knots, rows and scales.
  // only_dependent_rows: just the rows whose value depends on the parameters
  // (dependsOnParameters), named "ROW @{cornerName}" (the planner's corner rows).
  Problem atCorner(int corner, bool only_dependent_rows = false) const;
  // This problem with the model at `values` (one per uncertainParameters(), each in its range),
  // which become its parameters' point ranges and nominal values: its certificate is of that
  // model alone.
  Problem atParameters(const std::vector<double>& values) const;
  // The values of "NAME=VALUE, ..." (names as in uncertainParameters(); the others nominal).
  // std::invalid_argument naming `what` on an unknown name, a value outside its range or a
  // malformed entry.
  std::vector<double> parseParameterValues(const std::string& text, const std::string& what) const;
  // The model with the parameters at `values` (one per uncertainParameters()).
  std::shared_ptr<const Model> modelAt(const std::vector<double>& values) const;
  // Whether a row type's value depends on the model's inertial parameters: the dynamics rows
  // (torques, their rates, the root contact's wrench rows). Kinematic rows and an extra
  // contact's rows (on its own wrench variables) do not (rowTraits(type).uncertain).
  static bool dependsOnParameters(RowType type) {
    return rowTraits(type).uncertain != UncertainPolicy::independent;
  }

  // The hash of the problem (for solution files): SHA-256 of the canonical spec text and the
  // URDF, 64 hex digits.
  const std::string& hash() const { return hash_; }

 private:
  [[noreturn]] void fail(const SourceLocation& where, const std::string& what) const;
  int resolveJoint(const std::string& name, const SourceLocation& where) const;
  int resolveFrame(const std::string& name, const SourceLocation& where) const;
  void addFrames(Model& model) const;
  void resolveKnots();
  void resolveBoundaryPostures();
  void resolveGuessPostures();
  void resolveJointLimits();
  void resolveMimicLimits();
  void buildLayout();
  void buildColumnBlocks();
  void buildIntervalBlocks();
  void buildRows();
  void addRowFrame(int frame);
  void addTorqueRows();
  void addContactRows(const Data<double>& data);
  double frictionCoefficient(const std::string& contact, double mu) const;
  void addHoldPoseRows(const Data<double>& data);
  void addFrameBoxRows();
  void addCollisionRows(const Data<double>& data);  // sip/src/problem/collisions.cpp
  void addExtraContactRows();
  void addInstantRows();
  void resolveObjective();
  void resolveWrenchObjective();
  void resolveTrack();  // sip/src/io/motion.cpp (it reads the motion)
  void resolveContacts(const Data<double>& start_data);
  void resolveFreeBaseStart();
  void resolveSupports();
  Eigen::VectorXd baseAt(const Placement<double>& target, int frame, Eigen::VectorXd q) const;
  void resolveUncertain();
  void checkFrictionRanges() const;
  // decisionVector's two parts: the joints' control points and T, then the contact spline's.
  void jointEntries(const Eigen::MatrixXd& p, double duration, Eigen::VectorXd& x) const;
  void contactEntries(const Eigen::MatrixXd& contact, Eigen::VectorXd& x) const;

  ProblemSpec spec_;
  std::shared_ptr<const Model> model_;
  Eigen::VectorXd knots_;
  int num_spans_ = 0;
  std::vector<int> block_sizes_, block_offsets_, column_block_;
  std::vector<std::vector<int>> interval_blocks_;
  int num_parameters_ = 0;
  Eigen::VectorXd start_, end_, vel_limits_, acc_limits_, pos_lo_, pos_hi_;
  // The initial guess's postures (initial_guess.postures): instant in (0, 1], joint values.
  std::vector<std::pair<double, Eigen::VectorXd>> guess_postures_;
  std::vector<MimicLimit> mimics_;
  std::vector<Row> rows_;
  std::vector<InstantRow> instants_;
  std::vector<ClearanceTerm> clearance_terms_;
  std::vector<int> objective_joints_, row_frames_;
  bool needs_tau_dot_ = false;
  Objective objective_;
  std::shared_ptr<const TrackTerm> track_;
  Placement<double> sole_ = Placement<double>::identity();
  std::string hash_;
  std::vector<ExtraContact> contacts_;
  std::vector<WrenchFactor> wrench_factors_;
  int num_contact_rows_ = 0, num_column_blocks_ = 0;
  double wrench_unit_ = 1.0;
  // uncertain: the model without payloads and scales, and how each parameter changes it.
  std::shared_ptr<const Model> base_model_;
  std::vector<UncertainParameter> uncertain_;
  struct ParameterEffect {
    int body = -1;                                  // the body it changes
    bool payload = true;                            // a payload's mass, else a mass scale
    Eigen::Vector3d com = Eigen::Vector3d::Zero();  // payload: its point in the body frame
    // payload with an offset box: its frame's placement on the body, and the parameters of its
    // offset's axes (the point is rotation * offset + translation).
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
    std::array<int, 3> offset_param{-1, -1, -1};
    bool axis = false;  // an offset box's axis: changes nothing itself (its payload reads it)
  };
  std::vector<ParameterEffect> effects_;
};

}  // namespace sipline::sip
