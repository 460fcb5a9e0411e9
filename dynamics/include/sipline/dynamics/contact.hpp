// Contact quantities at the support foot from the root wrench (paper eq. 24): the wrench at a
// sole frame, the ZMP, and the contact conditions in the division-free form used by the Taylor-
// model constraints.
#pragma once

#include "sipline/dynamics/data.hpp"
#include "sipline/dynamics/model.hpp"

namespace sipline {

// The root wrench of the last rnea (ground on root body) expressed at frame `frame`: force and
// moment about the frame's origin, in the frame's axes. The frame must be attached to the root
// body (e.g. the sole of a model rooted at that sole or at its foot), so its placement is
// constant. Throws std::invalid_argument for a bad index or a frame on another body.
template <class Scalar>
Force<Scalar> rootWrenchAt(const Model& model, const Data<Scalar>& data, int frame);

// Zero-moment point of a contact wrench given at a sole frame whose x-y plane is the ground,
// in that frame [m]: (-n_y / f_z, n_x / f_z, 0). Needs Scalar division and f_z > 0; certified
// constraints should use contactConstraints instead.
template <class Scalar>
Vector3<Scalar> zmp(const Force<Scalar>& wrench_at_sole);

// Admissible ZMP region: a rectangle of the sole frame's x-y plane [m].
struct SupportRectangle {
  double x_min;
  double x_max;
  double y_min;
  double y_max;
};

// The contact conditions of paper eq. 24 for a wrench (f, n) at a sole frame, division-free:
// each member is >= 0 exactly when its condition holds (for f_z > 0).
template <class Scalar>
struct ContactConstraints {
  Scalar normal;       // f_z                                  (no take-off: f_z >= 0)
  Scalar friction;     // mu^2 f_z^2 - f_x^2 - f_y^2            (Coulomb cone, no sliding)
  Scalar zmp_x_lower;  // -n_y - x_min f_z                      (x_min <= zmp_x)
  Scalar zmp_x_upper;  // x_max f_z + n_y                       (zmp_x <= x_max)
  Scalar zmp_y_lower;  // n_x - y_min f_z                       (y_min <= zmp_y)
  Scalar zmp_y_upper;  // y_max f_z - n_x                       (zmp_y <= y_max)
};

// The constraints above for friction coefficient `mu` (>= 0) and ZMP rectangle `support`
// (x_min <= x_max, y_min <= y_max): 4 Scalar products. Throws std::invalid_argument otherwise.
template <class Scalar>
ContactConstraints<Scalar> contactConstraints(const Force<Scalar>& wrench_at_sole, double mu,
                                              const SupportRectangle& support);

}  // namespace sipline

#include "sipline/dynamics/contact.hxx"
