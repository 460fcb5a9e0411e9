// Definitions of contact.hpp (included at its bottom).
#pragma once

#include "sipline/dynamics/contact.hpp"
#include "sipline/dynamics/detail/checks.hpp"

namespace sipline {

namespace dynamics::detail {
[[noreturn]] void throwFrameNotOnRoot(const char* function, int frame, const Model& model);
void checkContactParameters(const char* function, double mu, const SupportRectangle& support);
}  // namespace dynamics::detail

template <class Scalar>
Force<Scalar> rootWrenchAt(const Model& model, const Data<Scalar>& data, int frame) {
  dynamics::detail::checkData("sipline::rootWrenchAt", model, data);
  dynamics::detail::checkFrame("sipline::rootWrenchAt", model, frame);
  const Frame& fr = model.frames()[frame];
  if (fr.body != 0) dynamics::detail::throwFrameNotOnRoot("sipline::rootWrenchAt", frame, model);
  return actInv(fr.placement, data.root_wrench);
}

template <class Scalar>
Vector3<Scalar> zmp(const Force<Scalar>& wrench_at_sole) {
  const Scalar& fz = wrench_at_sole.linear.z();
  return Vector3<Scalar>(-wrench_at_sole.angular.y() / fz, wrench_at_sole.angular.x() / fz,
                         Scalar(0.0));
}

template <class Scalar>
ContactConstraints<Scalar> contactConstraints(const Force<Scalar>& wrench_at_sole, double mu,
                                              const SupportRectangle& support) {
  dynamics::detail::checkContactParameters("sipline::contactConstraints", mu, support);
  const Vector3<Scalar>& f = wrench_at_sole.linear;
  const Vector3<Scalar>& n = wrench_at_sole.angular;
  const Scalar mu_fz = mu * f.z();
  return ContactConstraints<Scalar>{
      f.z(),
      mu_fz * mu_fz - f.x() * f.x() - f.y() * f.y(),
      -n.y() - support.x_min * f.z(),
      support.x_max * f.z() + n.y(),
      n.x() - support.y_min * f.z(),
      support.y_max * f.z() - n.x(),
  };
}

}  // namespace sipline
