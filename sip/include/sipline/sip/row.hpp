// sipline::sip rows: the continuous constraint rows of a problem, their types and the one traits
// table that says what each type is (name, unit, family, how it meets an uncertain box).
//
// A row is "e(t) in [lo, hi] for all t" for an expression e of the motion. Each row type belongs
// to a family, and each family is one file under sip/src/rows/ (private): how its rows are
// built, their value on any scalar (double, ceres::Jet, Interval, TaylorModel), their derivative
// for the analytic Jacobian and the joints they can depend on. Nothing outside sip/src/rows/
// switches on RowType; everything else asks rowTraits(). CONTRIBUTING.md, "Add a constraint
// kind", is the recipe.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

namespace sipline::sip {

enum class RowType {
  torque,         // tau_j
  torque_change,  // d tau_j / dt
  mimic_torque,   // tau_m, the own torque of mimic joint m (row.joint: index in treeJoints())
  friction,       // mu^2 Fz^2 - Fx^2 - Fy^2 >= 0 (ground wrench at the sole frame)
  normal_force,   // Fz >= f_min
  zmp_x_min,      // -My - x_min Fz >= 0
  zmp_x_max,      // x_max Fz + My >= 0
  zmp_y_min,      // Mx - y_min Fz >= 0
  zmp_y_max,      // y_max Fz - Mx >= 0
  hold_position,  // p_f(t)_k - p_f(0)_k in [-tol, tol]
  hold_rotation,  // R_f(t)_{ab} - R_f(0)_{ab} in [-tol, tol]
  frame_box,      // p_f(t)_k in [min_k, max_k]
  clearance,      // g >= 0: a collision pair's clearance term
                  // (Problem::clearanceTerms()[row.clearance])
  // An extra contact's rows (row.contact), on the intervals of its window only, on its free
  // wrench spline w^ (docs/method.md, section 7):
  contact_position,      // p_f(t)_k - target_k in [-tol, tol] (the held pose)
  contact_rotation,      // R_f(t)_ab - target_ab in [-tol, tol] (planar)
  contact_friction,      // mu^2 w^_z^2 - w^_x^2 - w^_y^2 >= 0 (the exact cone)
  contact_normal_force,  // w^_z >= f_min
  contact_cop,           // coef . (w^_Mx, w^_My, w^_Fz) >= 0: the CoP left of a polygon edge
  // The linear friction pyramid (friction_model: pyramid) in place of the cone, one row per face
  // k of n: coef . (F_x, F_y, F_z) >= 0, coef = (-cos a_k, -sin a_k, mu cos(pi / n)), a_k =
  // 2 pi k / n (docs/method.md, sections 2 and 7).
  friction_pyramid,          // the root's, on the ground wrench at the sole frame
  contact_friction_pyramid,  // an extra contact's, on w^
  joint_power,               // tau_j q'_j in [-max, max]: a joint's mechanical power
  // The moment about the normal of a rigid rectangular sole (torsion: true), one row per face k
  // of its contact wrench cone beyond the CoP rows (Caron, Pham, Nakamura, ICRA 2015; the
  // corners' friction pyramid inscribed in the cone): wrench_coef . (F, M) >= 0
  // (docs/method.md, section 2, "Torsion").
  torsion,          // the root's, on the ground wrench at the sole frame
  contact_torsion,  // an extra planar contact's, on w^
};

// The file under sip/src/rows/ that owns a row type.
enum class RowFamily {
  joint_torque,   // rows/joint_torque.hpp: torque, torque_change, mimic_torque
  ground_wrench,  // rows/ground_wrench.hpp: the root's ground wrench at the sole frame
  frame_pose,     // rows/frame_pose.hpp: held poses and position boxes of frames
  clearance,      // rows/clearance.hpp: collision pairs
  extra_contact,  // rows/extra_contact.hpp: a contact besides the root's, on its own wrench
  joint_power,    // rows/joint_power.hpp: a joint's mechanical power
};

inline constexpr std::array<std::string_view, 6> kRowFamilyNames{
    "joint_torque", "ground_wrench", "frame_pose", "clearance", "extra_contact", "joint_power"};
static_assert(kRowFamilyNames.size() == static_cast<std::size_t>(RowFamily::joint_power) + 1,
              "kRowFamilyNames: one name per RowFamily");
inline const char* toString(RowFamily f) {
  return kRowFamilyNames[static_cast<std::size_t>(f)].data();
}

// How a row meets the box of uncertain parameters (docs/method.md, section 9).
enum class UncertainPolicy {
  // The row does not read the model's inertias: certified once, at the nominal model.
  independent,
  // Affine in the inertial parameters: the box's corners prove it (an offset box: Taylor models
  // in time and offset prove the whole box).
  corners,
  // The friction cone, convex in the wrench where Fz >= 0: the corners prove the box only where
  // the normal force is proven >= 0 on the same interval (an offset box: at its corners too, so
  // the enclosure's upper end is the corners' hull only).
  cone_corners,
};

struct RowTraits {
  RowType type;
  std::string_view name;  // toString(type): the certificate's "kind"
  // The SI unit of e(t) ("1": dimensionless; a joint row of a prismatic joint: N, N/s). A
  // clearance row's unit depends on its term (rowUnit in sip/src/rows/rows.hpp).
  std::string_view unit;
  RowFamily family;
  UncertainPolicy uncertain;
  bool normal_force;    // bounds a contact's normal force from below (the cone's companion)
  bool pose_error;      // e(t) is a pose error: trajectory.csv has its column "err:NAME"
  bool contact_window;  // evaluated on its contact's window only (row.contact)
};

inline constexpr std::array kRowTraits{
    // type, name, unit, family, uncertain, normal_force, pose_error, contact_window
    RowTraits{RowType::torque, "torque", "N m", RowFamily::joint_torque, UncertainPolicy::corners,
              false, false, false},
    RowTraits{RowType::torque_change, "torque_change", "N m/s", RowFamily::joint_torque,
              UncertainPolicy::corners, false, false, false},
    RowTraits{RowType::mimic_torque, "mimic_torque", "N m", RowFamily::joint_torque,
              UncertainPolicy::corners, false, false, false},
    RowTraits{RowType::friction, "friction", "N^2", RowFamily::ground_wrench,
              UncertainPolicy::cone_corners, false, false, false},
    RowTraits{RowType::normal_force, "normal_force", "N", RowFamily::ground_wrench,
              UncertainPolicy::corners, true, false, false},
    RowTraits{RowType::zmp_x_min, "zmp_x_min", "N m", RowFamily::ground_wrench,
              UncertainPolicy::corners, false, false, false},
    RowTraits{RowType::zmp_x_max, "zmp_x_max", "N m", RowFamily::ground_wrench,
              UncertainPolicy::corners, false, false, false},
    RowTraits{RowType::zmp_y_min, "zmp_y_min", "N m", RowFamily::ground_wrench,
              UncertainPolicy::corners, false, false, false},
    RowTraits{RowType::zmp_y_max, "zmp_y_max", "N m", RowFamily::ground_wrench,
              UncertainPolicy::corners, false, false, false},
    RowTraits{RowType::hold_position, "hold_position", "m", RowFamily::frame_pose,
              UncertainPolicy::independent, false, true, false},
    RowTraits{RowType::hold_rotation, "hold_rotation", "1", RowFamily::frame_pose,
              UncertainPolicy::independent, false, true, false},
    RowTraits{RowType::frame_box, "frame_box", "m", RowFamily::frame_pose,
              UncertainPolicy::independent, false, false, false},
    RowTraits{RowType::clearance, "clearance", "m^2", RowFamily::clearance,
              UncertainPolicy::independent, false, false, false},
    RowTraits{RowType::contact_position, "contact_position", "m", RowFamily::extra_contact,
              UncertainPolicy::independent, false, false, true},
    RowTraits{RowType::contact_rotation, "contact_rotation", "1", RowFamily::extra_contact,
              UncertainPolicy::independent, false, false, true},
    RowTraits{RowType::contact_friction, "contact_friction", "N^2", RowFamily::extra_contact,
              UncertainPolicy::independent, false, false, true},
    RowTraits{RowType::contact_normal_force, "contact_normal_force", "N", RowFamily::extra_contact,
              UncertainPolicy::independent, true, false, true},
    RowTraits{RowType::contact_cop, "contact_cop", "N m", RowFamily::extra_contact,
              UncertainPolicy::independent, false, false, true},
    RowTraits{RowType::friction_pyramid, "friction_pyramid", "N", RowFamily::ground_wrench,
              UncertainPolicy::corners, false, false, false},
    RowTraits{RowType::contact_friction_pyramid, "contact_friction_pyramid", "N",
              RowFamily::extra_contact, UncertainPolicy::independent, false, false, true},
    RowTraits{RowType::joint_power, "joint_power", "W", RowFamily::joint_power,
              UncertainPolicy::corners, false, false, false},
    RowTraits{RowType::torsion, "torsion", "N m", RowFamily::ground_wrench,
              UncertainPolicy::corners, false, false, false},
    RowTraits{RowType::contact_torsion, "contact_torsion", "N m", RowFamily::extra_contact,
              UncertainPolicy::independent, false, false, true},
};

// The number of row types: the last enumerator's index + 1 (a new type goes last, or the check
// below fails where the table's entries and the enumerators part).
inline constexpr std::size_t kNumRowTypes = static_cast<std::size_t>(RowType::contact_torsion) + 1;

namespace detail {
consteval bool rowTraitsInEnumOrder() {
  if (kRowTraits.size() != kNumRowTypes) return false;
  for (std::size_t i = 0; i < kRowTraits.size(); ++i) {
    if (static_cast<std::size_t>(kRowTraits[i].type) != i) return false;
  }
  return true;
}
}  // namespace detail
static_assert(detail::rowTraitsInEnumOrder(),
              "kRowTraits: one entry per RowType, in the enumerators' order");

constexpr const RowTraits& rowTraits(RowType t) { return kRowTraits[static_cast<std::size_t>(t)]; }
inline const char* toString(RowType t) { return rowTraits(t).name.data(); }

// One continuous row. Every field has one meaning; a family reads only its own (the others keep
// their defaults).
struct Row {
  RowType type = RowType::torque;
  std::string name;                // e.g. "torque[RLEG_JOINT3]", "hold_position[r_hand].x"
  double lo = -1e300, hi = 1e300;  // bounds of the expression (SI units, rowTraits(type).unit)
  double scale = 1.0;              // 1 / typical magnitude, for the optimiser
  // joint_torque, joint_power: the joint (torque, torque_change, joint_power: index in
  // Model::joints(); mimic_torque: in Model::treeJoints()).
  int joint = -1;
  // The model frame the row reads: frame_pose, extra_contact (the contact's frame), ground_wrench
  // (the sole frame).
  int frame = -1;
  // frame_pose, contact_position, contact_rotation: the axis k, or 3a + b for rotation entries;
  // friction_pyramid, contact_friction_pyramid, torsion, contact_torsion: the face k;
  // contact_cop: the polygon's edge.
  int component = -1;
  double target = 0.0;  // hold_* and contact_position / contact_rotation: the held value
  // friction, contact_friction, the pyramids: the friction coefficient the row proves (the
  // least of an uncertain range: Problem::frictionCoefficient). The cone's expression uses mu^2.
  double mu = 0.0;
  double zmp_bound = 0.0;  // zmp_*: the support polygon's bound x_min, x_max, y_min or y_max [m]
  int clearance = -1;      // clearance: index in Problem::clearanceTerms()
  int contact = -1;        // extra_contact: index in Problem::contacts()
  // The linear rows' coefficients: friction_pyramid, contact_friction_pyramid: e = coef[0] F_x +
  // coef[1] F_y + coef[2] F_z (a face of the pyramid); contact_cop: e = coef[0] w^_Mx + coef[1]
  // w^_My + coef[2] w^_Fz (edge a -> b of unit direction d: (d_x, d_y, d_y a_x - d_x a_y)).
  std::array<double, 3> coef{};
  // torsion, contact_torsion: e = wrench_coef . (F_x, F_y, F_z, M_x, M_y, M_z) (the root's ground
  // wrench at the sole frame, or the contact's w^), a face of the sole's wrench cone.
  std::array<double, 6> wrench_coef{};
};

}  // namespace sipline::sip
