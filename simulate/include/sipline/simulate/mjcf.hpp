// MuJoCo models (MJCF text) written from sipline's own Model, and a problem's scene around it.
//
// The robot: one MJCF <body> per sipline body, named after its first link, nested as the
// (possibly re-rooted) tree is; body b > 0 sits at its joint's constant placement in the parent
// body's frame (pos, quat) and turns (slides) about (along) its frame's z axis, the joint named
// as in the URDF: MuJoCo's q of every hinge is sipline's q, reversed joints included. Inertias are
// sipline's (mass, centre of mass and rotational inertia in the body frame, <inertial
// fullinertia>); geoms never add mass (compiler inertiafromgeom="false"), armature, damping and
// friction loss are zero. Gravity is the Model's, in the root frame. A mimic joint is a joint of
// its own held to its coordinate by an <equality joint> (q_m = offset + multiplier q_k).
//
// The root body is welded to the world (fixed base, the dynamics oracle) or carries a free joint
// (a problem with ground contacts); either way the world frame is the model's root frame at
// t = 0, so the plan's root-frame targets, obstacles and ground are world positions. A model
// with a free base (Model::Base::free) starts at its base link's body, which carries the free
// joint (baseBody): the world frame is its world link's.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/dynamics/model.hpp"
#include "sipline/sip/problem.hpp"

namespace sipline::sim {

// How the MJCF is written.
struct MjcfOptions {
  bool free_base = false;    // a free joint on the root body (else welded to the world)
  bool joint_limits = true;  // the URDF position limits as MuJoCo joint ranges
  double timestep = 1e-3;    // s, <option timestep>
  // Joint actuators (one per coordinate, named after its joint, in joints() order):
  //   force = ctrl - kp q - kd v, clamped to the URDF effort limit (forcerange),
  // so that ctrl = tau_ff + kp q_ref + kd v_ref is feedforward plus PD around (q_ref, v_ref),
  // with the damping term integrated implicitly (integrator="implicit"). kp, kd >= 0 per joint
  // (size nq) or empty (no actuators).
  Eigen::VectorXd kp, kd;
  // The contacts' softness, every geom's solref [s, 1]: MuJoCo's default is 0.02 s, critically
  // damped; the time constant must be at least two steps.
  double contact_timeconst = 0.005, contact_dampratio = 1.0;
  // <option impratio> (MuJoCo's default 1: friction as soft as the normal direction; > 1 makes
  // the elliptic cones' friction stiffer) and <option noslip_iterations> (MuJoCo's default 0;
  // > 0 runs its post-solver that removes the slip the soft friction constraint lets creep).
  double impratio = 1.0;
  int noslip_iterations = 0;
  // Torsional friction of the contacts [m] (MuJoCo's friction[1], the largest moment about the
  // normal per newton of normal force): 0 is condim 3, sliding friction at each contact point
  // only (a sole's moment about its normal comes from its corners' sliding friction); > 0 is
  // condim 4 on every geom.
  double torsional_friction = 0.0;
  // Visual sticks from each body's origin to its children's (no mass, no collision), so that the
  // robot can be seen in MuJoCo's viewer.
  bool sticks = true;
};

// Names the writer gives the scene's geoms (problemMjcf), for reading contacts back.
struct SceneGeoms {
  // One per contact: the root's first (when the problem has a root contact), then the extra
  // contacts in Problem::contacts() order: the geom standing for its sole (a box per polygon, a
  // sphere for a point contact) and the contact's name (Problem::contactName, or the root
  // contact's frame).
  struct Contact {
    std::string geom, name, frame;
    int extra = -1;  // index in Problem::contacts(); -1 for the root's contact
  };
  std::vector<Contact> contacts;
  std::string floor;  // the ground plane's geom ("" without contacts)
};

// The robot alone, root welded to the world unless options.free_base. Throws
// std::invalid_argument on a negative or non-finite gain, gains of the wrong size, a timestep
// that is not > 0, a contact time constant below two steps or a damping ratio that is not > 0.
std::string modelMjcf(const Model& model, const MjcfOptions& options = {});

// The problem's scene: the robot (free base when the problem has a root contact or extra
// contacts), a ground plane through the root contact's sole frame (the root frame's z = 0 plane
// without one) with friction mu of the root contact, a box under each planar contact's polygon
// (its bounding rectangle in the frame's x-y plane, 2 cm thick inside the foot: its bottom face
// is the sole) and a sphere of radius 5 mm touching the frame's x-y plane at its origin for a
// point contact, each with its contact's mu; a support pad (2 cm thick, 5 cm beyond the
// polygon's rectangle, its top face at the target) at the target pose of each extra contact off
// the ground plane; the collision geometry of
// `collisions:` (spheres and capsules in their links' frames) and the obstacles (plane, sphere,
// capsule, box; fixed in the world). Robot geoms collide with world geoms only (never with each
// other). Throws std::invalid_argument as modelMjcf.
std::string problemMjcf(const sip::Problem& problem, const MjcfOptions& options,
                        SceneGeoms* geoms = nullptr);

// The body MuJoCo's tree starts at: the root body (0) of a fixed base; for a free base
// (Model::Base::free) the base link's body (base_roll's child), which carries MuJoCo's free
// joint, while the world link and the massless links of the six base coordinates are MuJoCo's
// world and that free joint (their coordinates get no actuator: no torque acts on them).
int baseBody(const Model& model);

// A free base's six coordinates (base_x, base_y, base_z, base_yaw, base_pitch, base_roll: the
// base link at the URDF origin xyz rpy of them, R = Rz(yaw) Ry(pitch) Rx(roll)) as MuJoCo's free
// joint on baseBody, whose frame is sipline's body frame (x0, C) = its placement at zero
// coordinates, so that it is at (p + R x0, R C):
//   qpos = (its origin in the world, its orientation as a unit quaternion w x y z),
//   qvel = (its origin's velocity in the world, its angular velocity in its own axes),
// the angular velocity exactly from the Euler rates: w = yaw' z + pitch' Rz(yaw) y +
// roll' Rz(yaw) Ry(pitch) x in the world.
struct FreeJointState {
  std::array<double, 7> qpos{};
  std::array<double, 6> qvel{};
};
using BaseCoordinates = Eigen::Matrix<double, 6, 1>;

// The free joint's state of the coordinates q and their rates v (base_x .. base_roll).
// std::invalid_argument for a model without a free base.
FreeJointState freeJointState(const Model& model, const BaseCoordinates& q,
                              const BaseCoordinates& v);

// Back: the coordinates and rates of a free joint's state (its quaternion normalised), the yaw
// (a continuous coordinate) the one nearest `yaw_near` and the pitch in (-pi/2, pi/2) (Euler
// rates are singular at +-pi/2; the model limits it to +-1.5 rad). std::invalid_argument for a
// model without a free base.
void baseCoordinates(const Model& model, const FreeJointState& state, double yaw_near,
                     BaseCoordinates* q, BaseCoordinates* v);

// Whether the problem's robot floats (a root contact or extra contacts): problemMjcf's free base.
bool hasFreeBase(const sip::Problem& problem);

}  // namespace sipline::sim
