// A free base's six coordinates as MuJoCo's free joint (mjcf.hpp, freeJointState).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sipline/dynamics.hpp"
#include "sipline/simulate/mjcf.hpp"

namespace sipline::sim {
namespace {

// The base body's placement at zero coordinates (x0, C).
Placement<double> basePlacementAtZero(const Model& model) {
  if (!model.hasFreeBase()) {
    throw std::invalid_argument("free joint: the model '" + model.name() +
                                "' has no free base (robot.free_base)");
  }
  Data<double> data(model);
  forwardKinematics(model, data, Eigen::VectorXd::Zero(model.nq()));
  return data.body_placements[static_cast<std::size_t>(baseBody(model))];
}

// The columns of the map from the Euler rates (yaw', pitch', roll') to the angular velocity in
// the world: z, Rz(yaw) y, Rz(yaw) Ry(pitch) x.
Eigen::Matrix3d eulerRateMap(double yaw, double pitch) {
  const double cy = std::cos(yaw), sy = std::sin(yaw), cp = std::cos(pitch), sp = std::sin(pitch);
  Eigen::Matrix3d e;
  e.col(0) = Eigen::Vector3d(0.0, 0.0, 1.0);
  e.col(1) = Eigen::Vector3d(-sy, cy, 0.0);
  e.col(2) = Eigen::Vector3d(cy * cp, sy * cp, -sp);
  return e;
}

}  // namespace

FreeJointState freeJointState(const Model& model, const BaseCoordinates& q,
                              const BaseCoordinates& v) {
  const Placement<double> zero = basePlacementAtZero(model);
  const Placement<double> urdf =
      placementFromXyzRpy(q.head<3>(), Eigen::Vector3d(q[5], q[4], q[3]));
  const Eigen::Vector3d arm = urdf.rotation * zero.translation;
  const Eigen::Vector3d origin = urdf.translation + arm;
  const Eigen::Quaterniond orientation(urdf.rotation * zero.rotation);
  const Eigen::Vector3d omega = eulerRateMap(q[3], q[4]) * v.tail<3>();
  const Eigen::Vector3d velocity = v.head<3>() + omega.cross(arm);
  const Eigen::Vector3d omega_body = (urdf.rotation * zero.rotation).transpose() * omega;
  FreeJointState s;
  s.qpos = {origin.x(),      origin.y(),      origin.z(),     orientation.w(),
            orientation.x(), orientation.y(), orientation.z()};
  s.qvel = {velocity.x(),   velocity.y(),   velocity.z(),
            omega_body.x(), omega_body.y(), omega_body.z()};
  return s;
}

void baseCoordinates(const Model& model, const FreeJointState& s, double yaw_near,
                     BaseCoordinates* q, BaseCoordinates* v) {
  const Placement<double> zero = basePlacementAtZero(model);
  const Eigen::Matrix3d body = Eigen::Quaterniond(s.qpos[3], s.qpos[4], s.qpos[5], s.qpos[6])
                                   .normalized()
                                   .toRotationMatrix();
  const Eigen::Matrix3d r = body * zero.rotation.transpose();  // Rz(yaw) Ry(pitch) Rx(roll)
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  double yaw = std::atan2(r(1, 0), r(0, 0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  yaw += 2.0 * M_PI * std::round((yaw_near - yaw) / (2.0 * M_PI));
  const Eigen::Vector3d arm = r * zero.translation;
  const Eigen::Vector3d origin(s.qpos[0], s.qpos[1], s.qpos[2]);
  const Eigen::Vector3d omega = body * Eigen::Vector3d(s.qvel[3], s.qvel[4], s.qvel[5]);
  const Eigen::Vector3d rates = eulerRateMap(yaw, pitch).partialPivLu().solve(omega);
  const Eigen::Vector3d velocity =
      Eigen::Vector3d(s.qvel[0], s.qvel[1], s.qvel[2]) - omega.cross(arm);
  q->head<3>() = origin - arm;
  (*q)[3] = yaw, (*q)[4] = pitch, (*q)[5] = roll;
  v->head<3>() = velocity;
  v->tail<3>() = rates;
}

}  // namespace sipline::sim
