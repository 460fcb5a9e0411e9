// `sipline simulate DIR`: a plan's motion replayed in MuJoCo, an independent physics engine with
// its own (soft) contact model.
//
// The plan (DIR/solution.json, read with sip's readers; its problem re-loaded and checked by
// hash) is sampled by the library (sip::sampleMotion) every h <= `timestep` seconds (h = T / N,
// N = ceil(T / timestep), so that the samples fall on the steps). The scene is problemMjcf's: a
// free base standing on the ground when the problem has contacts (on a robot.free_base plan its
// six coordinates are that free joint, mapped by freeJointState and baseCoordinates, with no
// torque on them), the soles as boxes, the collision geometry and obstacles. At each step t_k = k h
// every actuated joint j gets
//   tau_j = tau_plan_j(t_k) + kp_j (q_plan_j(t_k) - q_j) + kd_j (v_plan_j(t_k) - v_j),
// clamped to the URDF effort limit (MuJoCo's actuator forcerange), with tau_plan the planned
// inverse-dynamics torques (the contact wrenches of the plan implied: the root's is what the
// ground gives the sole, the extra contacts' their planned wrenches) and the damping term
// integrated implicitly. MuJoCo's contact forces on each sole are read back as a wrench at the
// contact frame, in its axes, and its centre of pressure.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sipline/dynamics/model.hpp"

namespace sipline::sim {

// What `sipline simulate` does, validated once (validate()); every field names its flag in
// messages.
struct SimulateOptions {
  std::string dir;      // output folder of `sipline plan` (solution.json; certificate.json if any)
  std::string problem;  // problem file replacing the one named in solution.json ("" : that one)
  std::string out;      // output folder ("" : DIR/sim)
  // Joint PD gains around the planned motion, one pair for every joint [N m/rad, N m s/rad]
  // (N/m, N s/m for a prismatic joint); --kp, --kd, both finite and >= 0. The defaults hold
  // hrp2_like's kick, squat and step (docs/simulate.md): kp well above the support ankle's
  // gravitational stiffness m g h (about 400 N m/rad), and the explicit stiffness term stable on
  // the lightest link at 1 kHz (sqrt(kp / I) h < 2 for I >= 5e-4 kg m^2); the damping term is
  // integrated implicitly (any kd is stable). A joint-scaled bandwidth (kp_j = M_jj w^2) was
  // tried and dropped: the support ankle's M_jj is the whole robot's, and its stiffness on the
  // light foot that MuJoCo's soft contact lets move is unstable at 1 kHz.
  double kp = 2000.0, kd = 100.0;
  // s, the time constant of MuJoCo's soft contacts (every geom's solref, critically damped;
  // --contact-timeconst, at least two steps). MuJoCo's default, 0.02 s, is a soft floor: the
  // certified step falls on it (docs/simulate.md).
  double contact_timeconst = 0.005;
  // Their damping ratio (every geom's solref; --contact-dampratio, finite, > 0): 1, critically
  // damped, is MuJoCo's default; above 1 overdamped.
  double contact_dampratio = 1.0;
  double impratio = 1.0;  // MuJoCo's <option impratio> (--impratio, finite, >= 1)
  // MuJoCo's <option noslip_iterations> (--noslip-iterations, >= 0): its post-solver that
  // removes the creep of the soft friction constraint: a loaded sole sliding under a tangential
  // force well inside its friction cone (docs/simulate.md, "A step that lands"). MuJoCo's
  // default is 0.
  int noslip_iterations = 10;
  // m, MuJoCo's torsional friction on every contact (condim 4; --torsional-friction, finite,
  // >= 0; 0: condim 3, none).
  double torsional_friction = 0.0;
  // s, the robot first stands this long in the plan's start posture (references and
  // feedforward of t = 0) so that it settles on MuJoCo's soft contacts; the replay, its files
  // and its metrics start after it (--settle, in [0, 10]).
  double settle = 0.5;
  double timestep = 1e-3;  // s, the largest step (--timestep), in (0, 0.01]
  // s, how much of the plan to replay (--duration; NaN: all of it, T); in (0, T].
  double duration = std::numeric_limits<double>::quiet_NaN();
  // The robot has fallen when its base (the root body) is tilted by more than `fall_tilt` [rad]
  // from its planned orientation, or its centre of mass is more than `fall_distance` [m] from
  // the planned one (--fall-tilt, --fall-distance; both finite and > 0).
  double fall_tilt = 0.5, fall_distance = 0.1;

  // std::invalid_argument naming the flag: a non-finite or negative gain, a timestep or
  // duration out of range, a non-positive fall threshold.
  void validate() const;
};

// One simulated contact (a sole geom): how it moved while its plan held it.
struct ContactMetrics {
  std::string name;               // the contact (the root's: its frame; an extra contact's name)
  std::string geom;               // the MJCF geom of its sole
  double start = 0.0, end = 0.0;  // s, the window the plan holds it in
  // Measured at the steps of its window where it carries load (simulated normal force > 1 N),
  // until the robot falls:
  //   slip: the largest displacement in the ground plane of the simulated sole origin from
  //         where it was at the first loaded step [m];
  //   planned_motion: the same for the planned sole over the same steps [m] (a held sole may
  //         move within its position tolerance in the plan: the simulation then drags it);
  //   tilt: the largest angle between the simulated sole's z axis and the planned one [rad];
  //   sink: the deepest the simulated sole lies below the planned one, along the normal [m].
  double max_slip = 0.0, max_planned_motion = 0.0, max_tilt = 0.0, max_sink = 0.0;
  int loaded_steps = 0;
  // Before the window: the steps at which the sole is loaded (simulated normal force > 1 N)
  // between the end of the previous window on the same geom (or t = 0) and this window's start,
  // where the plan has it in the air (a late lift-off, a scrape, an early touch-down): their
  // count, the first and the last [s] (NaN: none) and the largest normal force [N]. Not in the
  // slip (measured from the window's start), reported beside it.
  int loaded_before_steps = 0;
  double loaded_before_first = std::numeric_limits<double>::quiet_NaN();
  double loaded_before_last = std::numeric_limits<double>::quiet_NaN();
  double loaded_before_force = 0.0;
  // Share of the window's steps at which the simulated normal force lies inside the
  // certificate's enclosure of the normal-force row on the step's interval (NaN without a
  // certificate or without such rows).
  double normal_force_inside = std::numeric_limits<double>::quiet_NaN();
  double min_normal_force = 0.0, max_normal_force = 0.0;  // N, over the window
  // The plan's own wrench on this sole against what a rigid flat sole can take by friction: the
  // share of the window's loaded samples (planned F_z > 10 N) whose moment about the normal at
  // their centre of pressure exceeds mu F_z max sum_i w_i |r_i - p| (the pressure on the
  // rectangle's corners averaging to the CoP, each corner's tangential force at most mu times
  // its pressure: a necessary condition, which sipline's contact rows do not impose), or whose
  // CoP lies outside the rectangle; and the largest ratio of the moment to that bound (0 when
  // within). NaN without a planned wrench (a point contact).
  double torsion_beyond_friction = std::numeric_limits<double>::quiet_NaN();
  double max_torsion_ratio = 0.0;
};

struct SimulateResult {
  std::string out_dir, csv, metrics;  // the files written
  int steps = 0;
  double timestep = 0.0, duration = 0.0, plan_duration = 0.0;  // s
  bool free_base = false;
  double max_tracking_error = 0.0, rms_tracking_error = 0.0;  // rad (m), over joints and steps
  std::string worst_joint;
  double worst_tracking_at = 0.0;         // s
  double max_slip = 0.0, max_tilt = 0.0;  // over the contacts
  bool fell = false;
  double fell_at = std::numeric_limits<double>::quiet_NaN();  // s
  std::string fall_reason;
  double max_torque_excess = 0.0;  // N m: largest |commanded torque| - effort limit (0: within)
  std::string torque_excess_joint;
  double max_base_error = 0.0;  // m, largest distance of the centre of mass from the planned one
  std::vector<ContactMetrics> contacts;
  Eigen::VectorXd kp, kd;     // the gains used, per joint
  double wall_seconds = 0.0;  // the simulation loop alone
  std::string verdict;        // one line
};

// The largest moment about the normal [N m] a rigid rectangular sole rect = {x0, x1, y0, y1}
// can take by friction mu under the normal force fz with its centre of pressure at (px, py): the
// pressure is a distribution on the rectangle averaging to p, whose extreme points put it on the
// corners (weights w_i >= 0, bilinear in p, plus t (1, -1, 1, -1)), and each point's tangential
// force is at most mu times its pressure, so |M_n at p| <= mu fz max_w sum_i w_i |r_i - p|: a
// necessary condition (the net tangential force is not accounted for). mu fz a sqrt(2) at the
// centre of a square of half side a, 0 at a corner; NaN when p lies outside the rectangle.
double torsionBound(const std::array<double, 4>& rect, double mu, double fz, double px, double py);

// Replays the plan of options.dir and writes OUT/sim.csv and OUT/metrics.json (formats in
// docs/simulate.md). `progress(step, steps)` is called every few steps. Throws
// std::invalid_argument naming the place: a DIR without a plan (no solution.json), a problem
// or certificate of another problem, a robot MuJoCo does not compile (its message names the
// link), options.validate()'s, --duration beyond the plan's T.
SimulateResult simulate(const SimulateOptions& options,
                        const std::function<void(int, int)>& progress = {});

// Writes the scene's MJCF of the plan of options.dir to `path` ("" : OUT/scene.xml, OUT as in
// simulate) after compiling it in MuJoCo; returns the path. Errors as simulate.
std::string writeMjcf(const SimulateOptions& options, const std::string& path = "");

// A simulation's motion as sim.csv records it: per step the time [s], the joint positions in
// `model`'s joint order (columns q:JOINT) and the base's placement in the world (base:x/y/z,
// base:qw/qx/qy/qz; the identity for a fixed base, and for a model with a free base, whose
// coordinates q:base_x ... place it themselves). For `sipline view`'s overlay.
struct SimulatedMotion {
  std::vector<double> t;
  std::vector<Eigen::VectorXd> q;
  std::vector<Placement<double>> base;
};

// Reads a sim.csv written by simulate() for the robot `model`. Throws std::invalid_argument
// naming the file: it cannot be read, a joint's or the base's column is missing, a row has the
// wrong number of fields or a field that is not a number (its line), fewer than two rows.
SimulatedMotion readSimulation(const std::string& path, const Model& model);

}  // namespace sipline::sim
