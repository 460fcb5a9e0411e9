// sipline::Data<Scalar> — the per-Scalar results and workspace of the dynamics algorithms for one
// (double) Model, Pinocchio-style: build it once per model and Scalar, reuse it for every call.
#pragma once

#include <vector>

#include "sipline/dynamics/detail/body_terms.hpp"
#include "sipline/dynamics/model.hpp"
#include "sipline/dynamics/spatial.hpp"

namespace sipline {

// Results of the algorithms, and their workspace. Sizes are fixed by the model at construction:
// n = model.numJoints() (coordinates), t = model.numTreeJoints(), b = model.numBodies() = t + 1,
// f = model.numFrames(). Each member says
// which algorithm fills it; the others leave it alone. Index 0 of the body arrays is the root
// body (fixed: identity placement, zero velocity and acceleration).
//
// Threads: the algorithms only read the Model, so one Model can serve many threads, each with
// its own Data. A Data must be used with a model of the same shape (checked: invalid_argument).
// Scalar requirements: construction from double; binary + - *, unary -, += -= *= with Scalar;
// * and / by double on either side; sin and cos, or sincos(x, &s, &c), found by ADL; Eigen's
// NumTraits (ceres/jet.h and sipline/taylor.hpp provide them; dual.hpp does for Dual).
template <class Scalar>
struct Data {
  explicit Data(const Model& model);

  // rnea: generalized forces [N m or N], size n: for a model without mimic joints the joint
  // torques; with mimic joints, tau_k + sum of multiplier_m tau_m over the mimics m of k.
  VectorX<Scalar> tau;
  // rnea: every tree joint's own torque (model.treeJoints(), size t): a mimic joint's is what its
  // coupling transmits (for its effort limit).
  VectorX<Scalar> tree_tau;
  // rnea: the wrench the ground exerts on the root body (force [N], moment [N m] about the root
  // frame's origin), in the root frame axes.
  Force<Scalar> root_wrench;

  // forwardKinematics: placement of each body frame in the root frame, size b.
  std::vector<Placement<Scalar>> body_placements;
  // forwardKinematics with v: angular velocity and velocity of the body origin, in body axes.
  std::vector<Motion<Scalar>> body_velocities;
  // forwardKinematics with v, a: angular acceleration and classical acceleration of the body
  // origin (gravity not included), in body axes.
  std::vector<Motion<Scalar>> body_accelerations;
  // updateFramePlacements: placement of each frame in the root frame, size f.
  std::vector<Placement<Scalar>> frame_placements;

  // centerOfMass: centre of mass position [m], velocity [m/s], acceleration [m/s^2] in the root
  // frame (velocity/acceleration only when v/a were given).
  Vector3<Scalar> com;
  Vector3<Scalar> com_velocity;
  Vector3<Scalar> com_acceleration;

  // ---- workspace (contents unspecified between calls) ----
  struct Workspace {
    std::vector<Scalar> sin_q, cos_q;            // per tree joint
    std::vector<Vector3<Scalar>> omega;          // per body: angular velocity, body axes
    std::vector<Vector3<Scalar>> domega;         // angular acceleration
    std::vector<Vector3<Scalar>> acc;            // classical acceleration of the origin - gravity
    std::vector<Vector3<Scalar>> force, moment;  // wrench from the parent, body axes, at origin
    std::vector<dynamics::detail::OmegaSquare<Scalar>> omega_square;  // Q(w) of each body
    std::vector<unsigned> omega_square_use;  // the entries of Q each body reads
    VectorX<Scalar> q, v, a;                 // inputs built by rneaDerivative
    VectorX<Scalar> tree_q, tree_v, tree_a;  // per tree joint, with mimic joints (else empty)
    Vector3<Scalar> scratch;
  } workspace;

  int num_joints = 0;
  int num_bodies = 0;
  int num_frames = 0;
};

template <class Scalar>
Data<Scalar>::Data(const Model& model)
    : num_joints(model.numJoints()), num_bodies(model.numBodies()), num_frames(model.numFrames()) {
  const Scalar zero(0.0);
  const Vector3<Scalar> zero3 = dynamics::detail::zero3<Scalar>();
  const Motion<Scalar> zero_motion{zero3, zero3};
  const Placement<Scalar> identity = Placement<Scalar>::identity();
  const int num_tree = model.numTreeJoints();
  tau = VectorX<Scalar>::Constant(num_joints, zero);
  tree_tau = VectorX<Scalar>::Constant(num_tree, zero);
  root_wrench = Force<Scalar>{zero3, zero3};
  body_placements.assign(num_bodies, identity);
  body_velocities.assign(num_bodies, zero_motion);
  body_accelerations.assign(num_bodies, zero_motion);
  frame_placements.assign(num_frames, identity);
  com = zero3;
  com_velocity = zero3;
  com_acceleration = zero3;
  workspace.sin_q.assign(num_tree, zero);
  workspace.cos_q.assign(num_tree, zero);
  workspace.omega.assign(num_bodies, zero3);
  workspace.domega.assign(num_bodies, zero3);
  workspace.acc.assign(num_bodies, zero3);
  workspace.force.assign(num_bodies, zero3);
  workspace.moment.assign(num_bodies, zero3);
  workspace.omega_square.assign(
      num_bodies, dynamics::detail::OmegaSquare<Scalar>{zero, zero, zero, zero, zero, zero});
  workspace.omega_square_use = dynamics::detail::omegaSquareUses(model);
  workspace.scratch = zero3;
  workspace.q = VectorX<Scalar>::Constant(num_joints, zero);
  workspace.v = VectorX<Scalar>::Constant(num_joints, zero);
  workspace.a = VectorX<Scalar>::Constant(num_joints, zero);
  if (model.hasMimicJoints()) {
    workspace.tree_q = VectorX<Scalar>::Constant(num_tree, zero);
    workspace.tree_v = VectorX<Scalar>::Constant(num_tree, zero);
    workspace.tree_a = VectorX<Scalar>::Constant(num_tree, zero);
  }
}

extern template struct Data<double>;

}  // namespace sipline
