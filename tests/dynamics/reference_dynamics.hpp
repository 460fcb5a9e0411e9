// An independent inverse dynamics for the tests, in long double: Newton-Euler in the root
// (world) frame, about each body's centre of mass, with world-frame joint axes and points —
// none of the library's body-axes recursions, in-place helpers or constant-folding. It reads
// only the model's constants (joint placements, types, body inertias, gravity) and takes one
// value per tree joint (model.treeJoints(): mimic joints included, coupling already applied).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "sipline/dynamics.hpp"

namespace sipline::test {

using Vec3L = Eigen::Matrix<long double, 3, 1>;
using Mat3L = Eigen::Matrix<long double, 3, 3>;

struct ReferenceResult {
  Eigen::Matrix<long double, Eigen::Dynamic, 1> tau;  // one per tree joint
  Vec3L root_force, root_moment;                      // on the root, about the root origin
  std::vector<Mat3L> rotation;                        // body placements in the root frame
  std::vector<Vec3L> origin;
};

inline Mat3L toLong(const Eigen::Matrix3d& m) { return m.cast<long double>(); }
inline Vec3L toLong(const Eigen::Vector3d& v) { return v.cast<long double>(); }

// A wrench the environment exerts at model frame `frame` (force, moment about the frame's
// origin, in the frame's axes), as rnea's ExternalWrench.
struct ReferenceExternal {
  int frame = -1;
  Vec3L force = Vec3L::Zero(), moment = Vec3L::Zero();
};

// q, v, a: one value per tree joint (model.treeJoints()). `external`: wrenches subtracted from
// their bodies' Newton-Euler wrenches (in the world frame, about the body origin).
inline ReferenceResult referenceRnea(const Model& model, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                     const std::vector<ReferenceExternal>& external = {}) {
  const std::vector<Joint>& joints = model.treeJoints();
  const std::size_t nb = static_cast<std::size_t>(model.numBodies());
  const Vec3L g = toLong(model.gravity());
  ReferenceResult r;
  r.rotation.assign(nb, Mat3L::Identity());
  r.origin.assign(nb, Vec3L::Zero());
  std::vector<Vec3L> w(nb, Vec3L::Zero()), dw(nb, Vec3L::Zero());
  std::vector<Vec3L> vo(nb, Vec3L::Zero()), ao(nb, Vec3L::Zero()), axis(nb, Vec3L::Zero());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const Joint& joint = joints[j];
    const std::size_t i = static_cast<std::size_t>(joint.body);
    const std::size_t p = static_cast<std::size_t>(joint.parent_body);
    const long double qj = q(static_cast<Eigen::Index>(j));
    const long double vj = v(static_cast<Eigen::Index>(j));
    const long double aj = a(static_cast<Eigen::Index>(j));
    const Mat3L frame = r.rotation[p] * toLong(joint.placement.rotation);  // joint frame, q = 0
    const Vec3L z = frame.col(2);
    Vec3L o = r.origin[p] + r.rotation[p] * toLong(joint.placement.translation);
    Mat3L rot = frame;
    if (joint.type == JointType::revolute) {
      Mat3L rz = Mat3L::Identity();
      rz(0, 0) = std::cos(qj);
      rz(1, 1) = std::cos(qj);
      rz(0, 1) = -std::sin(qj);
      rz(1, 0) = std::sin(qj);
      rot = frame * rz;
    } else {
      o += z * qj;
    }
    r.rotation[i] = rot;
    r.origin[i] = o;
    axis[i] = z;
    const Vec3L d = o - r.origin[p];
    vo[i] = vo[p] + w[p].cross(d);
    ao[i] = ao[p] + dw[p].cross(d) + w[p].cross(w[p].cross(d));
    if (joint.type == JointType::revolute) {
      w[i] = w[p] + z * vj;
      dw[i] = dw[p] + w[p].cross(z) * vj + z * aj;
    } else {
      w[i] = w[p];
      dw[i] = dw[p];
      vo[i] += z * vj;
      ao[i] += 2.0L * w[p].cross(z) * vj + z * aj;
    }
  }
  // Each body's wrench (force, moment about its origin) from Newton-Euler about its centre of
  // mass, then summed from the leaves to the root (children have higher body indices).
  std::vector<Vec3L> f(nb), n(nb);
  for (std::size_t i = 0; i < nb; ++i) {
    const Inertia& in = model.bodies()[i].inertia;
    const long double m = in.mass;
    const Vec3L c = r.rotation[i] * toLong(in.com);  // centre of mass from the origin, world
    const Vec3L ac = ao[i] + dw[i].cross(c) + w[i].cross(w[i].cross(c));
    const Mat3L iw = r.rotation[i] * toLong(in.rotational) * r.rotation[i].transpose();
    f[i] = m * (ac - g);
    n[i] = iw * dw[i] + w[i].cross(iw * w[i]) + c.cross(f[i]);
  }
  for (const ReferenceExternal& e : external) {
    const Frame& fr = model.frames()[static_cast<std::size_t>(e.frame)];
    const std::size_t b = static_cast<std::size_t>(fr.body);
    const Mat3L rot = r.rotation[b] * toLong(fr.placement.rotation);  // frame axes, world
    const Vec3L arm = r.rotation[b] * toLong(fr.placement.translation);
    const Vec3L force = rot * e.force;
    f[b] -= force;
    n[b] -= rot * e.moment + arm.cross(force);
  }
  r.tau.resize(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t j = joints.size(); j-- > 0;) {
    const std::size_t i = static_cast<std::size_t>(joints[j].body);
    const std::size_t p = static_cast<std::size_t>(joints[j].parent_body);
    r.tau(static_cast<Eigen::Index>(j)) =
        joints[j].type == JointType::revolute ? axis[i].dot(n[i]) : axis[i].dot(f[i]);
    f[p] += f[i];
    n[p] += n[i] + (r.origin[i] - r.origin[p]).cross(f[i]);
  }
  r.root_force = f[0];
  r.root_moment = n[0];
  return r;
}

}  // namespace sipline::test
