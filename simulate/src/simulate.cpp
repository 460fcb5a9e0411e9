// A plan replayed in MuJoCo (simulate.hpp).
#include "sipline/simulate/simulate.hpp"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "sipline/common/number_text.hpp"
#include "sipline/dynamics.hpp"
#include "sipline/simulate/mjcf.hpp"
#include "sipline/simulate/mujoco_model.hpp"
#include "sipline/sip.hpp"

namespace fs = std::filesystem;

namespace sipline::sim {
namespace {

std::string num(double x) { return common::numberText(x, 6); }

void requireFinite(double value, bool positive, const char* flag, const char* what) {
  if (!std::isfinite(value) || value < 0.0 || (positive && value == 0.0)) {
    throw std::invalid_argument(std::string(flag) + ": expected " + what + ", got " + num(value));
  }
}

// The plan of a `sipline plan` folder: its problem (re-loaded and checked by hash) and motion.
struct Plan {
  std::string solution_path;
  sip::Problem problem;
  Eigen::VectorXd x;
};

Plan loadPlan(const SimulateOptions& o) {
  if (o.dir.empty()) throw std::invalid_argument("simulate: DIR: expected a `sipline plan` folder");
  if (!fs::is_directory(o.dir)) {
    throw std::invalid_argument(o.dir +
                                ": no such folder (expected the output folder of "
                                "`sipline plan PROBLEM --out DIR`)");
  }
  const std::string path = (fs::path(o.dir) / "solution.json").string();
  if (!fs::is_regular_file(path)) {
    throw std::invalid_argument(o.dir +
                                ": no plan here (solution.json is missing; `sipline plan PROBLEM "
                                "--out " +
                                o.dir + "` writes it)");
  }
  const sip::SolutionFile s = sip::readSolution(path);
  sip::Problem problem = sip::loadProblemOf(s, path, o.problem);
  Eigen::VectorXd x = sip::decisionVectorOf(problem, s, path);
  return Plan{path, std::move(problem), std::move(x)};
}

std::string outDir(const SimulateOptions& o) {
  return o.out.empty() ? (fs::path(o.dir) / "sim").string() : o.out;
}

MjcfOptions mjcfOptions(const SimulateOptions& o, const sip::Problem& problem, double h) {
  MjcfOptions m;
  m.timestep = h;
  m.kp = Eigen::VectorXd::Constant(problem.numJoints(), o.kp);
  m.kd = Eigen::VectorXd::Constant(problem.numJoints(), o.kd);
  m.contact_timeconst = o.contact_timeconst;
  m.contact_dampratio = o.contact_dampratio;
  m.impratio = o.impratio;
  m.noslip_iterations = o.noslip_iterations;
  m.torsional_friction = o.torsional_friction;
  return m;
}

MujocoModel compileScene(const sip::Problem& problem, const MjcfOptions& m, SceneGeoms* geoms,
                         std::string* text) {
  *text = problemMjcf(problem, m, geoms);
  return MujocoModel::compile(
      *text, "the robot of " + problem.spec().source + " (" + problem.model().source() + ")");
}

// Per interval of the certificate, the hull of a normal-force row's enclosures (every corner of
// an uncertain box): [t0, t1] -> [lo, hi].
struct Enclosures {
  std::vector<std::array<double, 4>> boxes;  // t0, t1, lo, hi
  bool empty() const { return boxes.empty(); }
  // The enclosure at t (hull over the boxes that hold t); false when none does.
  bool at(double t, double* lo, double* hi) const {
    bool found = false;
    for (const auto& b : boxes) {
      if (t < b[0] - 1e-12 || t > b[1] + 1e-12) continue;
      *lo = found ? std::min(*lo, b[2]) : b[2];
      *hi = found ? std::max(*hi, b[3]) : b[3];
      found = true;
    }
    return found;
  }
};

Enclosures enclosuresOf(const sip::CertificateFile& c, const std::string& kind,
                        const std::string& constraint) {
  Enclosures e;
  for (const auto& entry : c.entries) {
    if (entry.kind != kind || entry.constraint != constraint || entry.interval < 0) continue;
    e.boxes.push_back({entry.t0, entry.t1, entry.enclosure_lo, entry.enclosure_hi});
  }
  return e;
}

// Rotation angle [rad] between two rotations.
double angleBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const double c = std::clamp(0.5 * ((a.transpose() * b).trace() - 1.0), -1.0, 1.0);
  return std::acos(c);
}

Placement<double> bodyPose(const mjData* d, int body) {
  Placement<double> p;
  for (int r = 0; r < 3; ++r) {
    p.translation[r] = d->xpos[3 * body + r];
    for (int c = 0; c < 3; ++c) p.rotation(r, c) = d->xmat[9 * body + 3 * r + c];
  }
  return p;
}

// A simulated contact geom: where its frame is, which plan contacts it stands for, its wrench.
struct SimContact {
  std::string geom, frame_name;
  int geom_id = -1, frame = -1, mj_body = -1;
  std::vector<int> windows;  // indices in SceneGeoms::contacts (the plan's contacts on it)
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();  // frame axes
};

// The certificate (if any) of this very motion: refused when it is another problem's or stale.
std::optional<sip::CertificateFile> certificateOf(const SimulateOptions& o, const Plan& plan) {
  const std::string cert_path = (fs::path(o.dir) / "certificate.json").string();
  if (!fs::is_regular_file(cert_path)) return std::nullopt;
  sip::CertificateFile cert = sip::readCertificate(cert_path);
  if (cert.problem_hash != plan.problem.hash()) {
    throw std::invalid_argument(cert_path + ": the certificate of another problem (problem_hash " +
                                cert.problem_hash + ", the plan's " + plan.problem.hash() + ")");
  }
  if (cert.motion_digest != sip::motionDigest(plan.problem, plan.x)) {
    throw std::invalid_argument(cert_path +
                                ": a stale certificate (its motion_digest is not the "
                                "solution's: the motion changed after certifying)");
  }
  return cert;
}

// The columns of the plan's samples (sip::sampleMotion): by name, and each joint's q, v, tau.
struct PlanColumns {
  std::map<std::string, int> index;
  std::vector<int> q, v, tau;  // per joint

  PlanColumns(const sip::MotionSamples& samples, const Model& model) {
    for (std::size_t c = 0; c < samples.columns.size(); ++c)
      index[samples.columns[c]] = static_cast<int>(c);
    for (int j = 0; j < model.nv(); ++j) {
      q.push_back((*this)("q:" + model.joint(j).name));
      v.push_back((*this)("qd:" + model.joint(j).name));
      tau.push_back((*this)("tau:" + model.joint(j).name));
    }
  }
  bool has(const std::string& name) const { return index.count(name) > 0; }
  int operator()(const std::string& name) const {
    const auto it = index.find(name);
    if (it == index.end()) throw std::logic_error("sampleMotion: no column " + name);
    return it->second;
  }
};

double at(const std::vector<double>& sample, int column) {
  return sample[static_cast<std::size_t>(column)];
}

// Where the robot's joints are in MuJoCo's model: per joint its qpos and qvel addresses and its
// actuator (-1 for a free base's coordinates, MuJoCo's free joint), the mimic joints' qpos (with
// their tree joint), the base body (baseBody) and a free base's free joint.
struct RobotAddresses {
  std::vector<int> qpos, qvel, actuator;
  std::vector<int> actuated;               // the joints with an actuator
  std::vector<std::pair<int, int>> mimic;  // (qpos of the mimic, its tree joint)
  int base_body = -1;
  int free_qpos = -1, free_qvel = -1;  // a free base's free joint (-1: none)
};

RobotAddresses robotAddresses(const MujocoModel& mj, const Model& model) {
  const mjModel* m = mj.model();
  RobotAddresses a;
  for (int j = 0; j < model.nv(); ++j) {
    if (model.joint(j).free_base) {
      a.qpos.push_back(-1), a.qvel.push_back(-1), a.actuator.push_back(-1);
      continue;
    }
    const int id = mj.id(mjOBJ_JOINT, model.joint(j).name);
    a.qpos.push_back(m->jnt_qposadr[id]);
    a.qvel.push_back(m->jnt_dofadr[id]);
    a.actuator.push_back(mj.id(mjOBJ_ACTUATOR, model.joint(j).name));
    a.actuated.push_back(j);
  }
  for (int t = 0; t < model.numTreeJoints(); ++t) {
    if (model.treeJoints()[t].mimic) {
      a.mimic.emplace_back(m->jnt_qposadr[mj.id(mjOBJ_JOINT, model.treeJoints()[t].name)], t);
    }
  }
  a.base_body = mj.id(mjOBJ_BODY, model.body(baseBody(model)).name);
  if (model.hasFreeBase()) {
    const int root = mj.id(mjOBJ_JOINT, "root");
    a.free_qpos = m->jnt_qposadr[root];
    a.free_qvel = m->jnt_dofadr[root];
  }
  return a;
}

// The contacts' geoms (one per sole; several windows of one frame share it).
std::vector<SimContact> simContacts(const SceneGeoms& scene, const MujocoModel& mj,
                                    const Model& model) {
  std::vector<SimContact> contacts;
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    const auto& c = scene.contacts[i];
    auto it = std::find_if(contacts.begin(), contacts.end(),
                           [&](const SimContact& s) { return s.geom == c.geom; });
    if (it == contacts.end()) {
      SimContact s;
      s.geom = c.geom;
      s.frame_name = c.frame;
      s.geom_id = mj.id(mjOBJ_GEOM, c.geom);
      s.frame = model.frameIndex(c.frame);
      s.mj_body = mj.id(mjOBJ_BODY, model.body(model.frame(s.frame).body).name);
      contacts.push_back(s);
      it = contacts.end() - 1;
    }
    it->windows.push_back(static_cast<int>(i));
  }
  return contacts;
}

// Per plan contact: its window [s], planned normal force column, enclosure, planned pose, and
// what is measured on it.
struct Window {
  double t0 = 0.0, t1 = 0.0;
  int fz_column = -1;
  Enclosures enclosure;
  bool scaled = false;  // the enclosure is of w^ (an extra contact): s w^ lies in hull(0, it)
  Eigen::Matrix3d planned_rotation = Eigen::Matrix3d::Identity();
  std::array<int, 3> position_columns{};  // the planned sole origin (x:F, y:F, z:F)
  // The planned wrench on the sole (F, M at its frame, its axes), its rectangle and mu: the
  // moment about the normal a rigid sole can take by friction (torsionBound). -1: none.
  std::array<int, 6> wrench_columns{-1, -1, -1, -1, -1, -1};
  std::array<double, 4> rect{};
  double mu = 0.0;
  int torsion_beyond = 0, torsion_counted = 0;
  double gap_start = 0.0;  // s, the end of the previous window on the same geom (or 0)
  // Measured.
  bool started = false;
  Eigen::Vector3d start_position = Eigen::Vector3d::Zero(), start_planned = Eigen::Vector3d::Zero();
  ContactMetrics metrics;
  int inside = 0, counted = 0;
};

// The root contact's window: the whole motion, the plan's ground wrench on the sole.
void rootWindow(Window& w, const sip::Problem& problem, const PlanColumns& column, double T,
                const std::optional<sip::CertificateFile>& cert) {
  w.t0 = 0.0, w.t1 = T;
  w.fz_column = column("Fz");
  w.planned_rotation = problem.solePlacement().rotation;
  const sip::ContactSpec& root = problem.spec().constraints.contact;
  w.wrench_columns = {column("Fx"), column("Fy"), column("Fz"),
                      column("Mx"), column("My"), column("Mz")};
  w.rect = {root.zmp_x_min, root.zmp_x_max, root.zmp_y_min, root.zmp_y_max};
  w.mu = root.friction;
  if (cert) w.enclosure = enclosuresOf(*cert, "normal_force", "normal_force");
}

// An extra contact's window: its planned wrench w = s w^ (the enclosure of w^'s row).
void extraWindow(Window& w, const SceneGeoms::Contact& c, const sip::Problem& problem,
                 const PlanColumns& column, double T,
                 const std::optional<sip::CertificateFile>& cert) {
  const sip::ExtraContact& x = problem.contacts()[static_cast<std::size_t>(c.extra)];
  w.t0 = x.start * T, w.t1 = x.end * T;
  w.fz_column = column("w:" + c.name + ".Fz");
  w.planned_rotation = x.target.rotation;
  w.scaled = true;
  const sip::ExtraContactSpec& xs = problem.spec().contacts[static_cast<std::size_t>(x.index)];
  if (x.type == sip::ContactType::planar && column.has("w:" + c.name + ".Mz")) {
    int k = 0;
    for (const char* a : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"})
      w.wrench_columns[static_cast<std::size_t>(k++)] = column("w:" + c.name + "." + a);
    w.rect = {xs.polygon.front().x(), xs.polygon.front().x(), xs.polygon.front().y(),
              xs.polygon.front().y()};
    for (const Eigen::Vector2d& p : xs.polygon) {
      w.rect = {std::min(w.rect[0], p.x()), std::max(w.rect[1], p.x()), std::min(w.rect[2], p.y()),
                std::max(w.rect[3], p.y())};
    }
    w.mu = xs.friction;
  }
  if (cert) {
    w.enclosure =
        enclosuresOf(*cert, "contact_normal_force", "contact_normal_force[" + c.name + "]");
  }
}

std::vector<Window> windowsOf(const SceneGeoms& scene, const sip::Problem& problem,
                              const PlanColumns& column, double T,
                              const std::optional<sip::CertificateFile>& cert) {
  std::vector<Window> windows(scene.contacts.size());
  for (std::size_t i = 0; i < scene.contacts.size(); ++i) {
    const auto& c = scene.contacts[i];
    Window& w = windows[i];
    w.metrics.name = c.name;
    w.metrics.geom = c.geom;
    if (c.extra < 0) {
      rootWindow(w, problem, column, T, cert);
    } else {
      extraWindow(w, c, problem, column, T, cert);
    }
    w.metrics.start = w.t0, w.metrics.end = w.t1;
    w.position_columns = {column("x:" + c.frame), column("y:" + c.frame), column("z:" + c.frame)};
    w.metrics.min_normal_force = HUGE_VAL, w.metrics.max_normal_force = -HUGE_VAL;
  }
  for (std::size_t i = 0; i < windows.size(); ++i) {
    for (std::size_t k = 0; k < windows.size(); ++k) {
      if (scene.contacts[k].geom == scene.contacts[i].geom && windows[k].t1 <= windows[i].t0) {
        windows[i].gap_start = std::max(windows[i].gap_start, windows[k].t1);
      }
    }
  }
  return windows;
}

// sim.csv's header line (docs/simulate.md, "The files"): q and v of every coordinate, the
// applied torque and the tracking error of every actuated joint (not a free base's coordinates).
std::string csvHeader(const Model& model, const std::vector<SimContact>& contacts) {
  std::ostringstream head;
  head << "t";
  for (const char* pre : {"q:", "v:"})
    for (int j = 0; j < model.nv(); ++j) head << "," << pre << model.joint(j).name;
  for (const char* pre : {"tau:", "err:"}) {
    for (int j = 0; j < model.nv(); ++j)
      if (!model.joint(j).free_base) head << "," << pre << model.joint(j).name;
  }
  for (const char* c :
       {"base:x", "base:y", "base:z", "base:qw", "base:qx", "base:qy", "base:qz", "base:tilt",
        "com:x", "com:y", "com:z", "com_plan:x", "com_plan:y", "com_plan:z"})
    head << "," << c;
  for (const SimContact& c : contacts) {
    for (const char* k :
         {"Fx", "Fy", "Fz", "Mx", "My", "Mz", "cop_x", "cop_y", "Fz_plan", "x", "y", "z"})
      head << "," << k << ":" << c.frame_name;
  }
  return head.str();
}

// A field of a sim.csv row.
void put(std::ostringstream& s, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, ",%.9g", v);
  s << buf;
}

// The planned wrench of window w at sample s against what a rigid sole takes by friction.
void countTorsion(Window& w, const std::vector<double>& s) {
  if (w.wrench_columns[0] < 0) return;
  std::array<double, 6> pw{};
  for (std::size_t a = 0; a < 6; ++a) pw[a] = at(s, w.wrench_columns[a]);
  if (!(pw[2] > 10.0)) return;  // a loaded plan: its moment about the normal at its CoP
  const double px = -pw[4] / pw[2], py = pw[3] / pw[2];
  const double torsion = std::abs(pw[5] - (px * pw[1] - py * pw[0]));
  const double bound = torsionBound(w.rect, w.mu, pw[2], px, py);
  ++w.torsion_counted;
  if (!(torsion <= bound * (1.0 + 1e-9) + 1e-9)) {
    ++w.torsion_beyond;
    if (!std::isnan(bound)) {
      w.metrics.max_torsion_ratio =
          std::max(w.metrics.max_torsion_ratio, torsion / std::max(bound, 1e-300));
    }
  }
}

// A loaded sole of window w, standing: its slip, planned motion, tilt and sink.
void measureLoadedSole(Window& w, const Placement<double>& fr, const std::vector<double>& s) {
  ++w.metrics.loaded_steps;
  Eigen::Vector3d planned;
  for (int a = 0; a < 3; ++a) planned[a] = at(s, w.position_columns[static_cast<std::size_t>(a)]);
  const Eigen::Vector3d offset = fr.translation - planned;
  if (!w.started) {
    w.started = true;
    w.start_position = fr.translation;
    w.start_planned = planned;
  }
  // The ground plane's normal is the planned sole's z axis.
  const Eigen::Vector3d n = w.planned_rotation.col(2);
  const Eigen::Vector3d delta = fr.translation - w.start_position;
  const Eigen::Vector3d planned_delta = planned - w.start_planned;
  w.metrics.max_slip = std::max(w.metrics.max_slip, (delta - n.dot(delta) * n).norm());
  w.metrics.max_planned_motion =
      std::max(w.metrics.max_planned_motion, (planned_delta - n.dot(planned_delta) * n).norm());
  w.metrics.max_tilt =
      std::max(w.metrics.max_tilt, std::acos(std::clamp(n.dot(fr.rotation.col(2)), -1.0, 1.0)));
  w.metrics.max_sink = std::max(w.metrics.max_sink, -n.dot(offset));
}

// The replay: MuJoCo's state stepped under feedforward plus PD around the plan's samples, one
// sim.csv row and the metrics per step.
class Replay {
 public:
  Replay(const SimulateOptions& options, const sip::Problem& problem, const MujocoModel& mj,
         const MjcfOptions& mo, const SceneGeoms& scene, const sip::MotionSamples& samples,
         const PlanColumns& column, std::vector<Window>& windows, SimulateResult& r)
      : options_(options),
        model_(problem.model()),
        m_(mj.model()),
        d_(mj.data()),
        kp_(mo.kp),
        kd_(mo.kd),
        samples_(samples),
        column_(column),
        at_(robotAddresses(mj, problem.model())),
        contacts_(simContacts(scene, mj, problem.model())),
        windows_(windows),
        r_(r),
        pdata_(problem.model()),
        free_base_(hasFreeBase(problem)) {}

  const std::vector<SimContact>& contacts() const { return contacts_; }

  // The start: the planned posture and velocity, the base where the plan has it (the world is
  // the root frame at t = 0); mimic joints on their coupling.
  void start() {
    const auto& s0 = samples_.values.front();
    for (int j : at_.actuated) {
      d_->qpos[at_.qpos[j]] = at(s0, column_.q[j]);
      d_->qvel[at_.qvel[j]] = at(s0, column_.v[j]);
    }
    if (at_.free_qpos >= 0) {
      BaseCoordinates q, v;
      for (int j = 0; j < 6; ++j) q[j] = at(s0, column_.q[j]), v[j] = at(s0, column_.v[j]);
      const FreeJointState f = freeJointState(model_, q, v);
      std::copy(f.qpos.begin(), f.qpos.end(), d_->qpos + at_.free_qpos);
      std::copy(f.qvel.begin(), f.qvel.end(), d_->qvel + at_.free_qvel);
    }
    for (const auto& [adr, t] : at_.mimic) {
      const Joint& jt = model_.treeJoints()[t];
      d_->qpos[adr] = jt.multiplier * at(s0, column_.q[jt.coordinate]) + jt.offset;
    }
  }

  // Settling: the start posture held (references and feedforward of t = 0) for `steps` steps.
  void settle(int steps) {
    const auto& s0 = samples_.values.front();
    for (int k = 0; k < steps; ++k) {
      for (int j : at_.actuated) {
        d_->ctrl[at_.actuator[j]] =
            at(s0, column_.tau[j]) + kp_[j] * at(s0, column_.q[j]) + kd_[j] * at(s0, column_.v[j]);
      }
      mj_step(m_, d_);
    }
    d_->time = 0.0;
  }

  // Step k of K at t = k h: the controls, MuJoCo's step (its forward pass alone at k = K), and
  // the row of the state the forces belong to.
  std::string step(int k, int K, double t) {
    const auto& s = samples_.values[static_cast<std::size_t>(k)];
    Eigen::VectorXd q(nj()), v(nj());
    control(s, &q, &v);
    // The forces at this state (mj_step's forward pass, then its integration to t + h).
    if (k < K) {
      mj_step(m_, d_);
    } else {
      mj_forward(m_, d_);
    }
    // The state the forces belong to is the one before the step: q, v (and the base's pose,
    // read from xpos/xmat, which mj_step computed before integrating).
    std::ostringstream row;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.9g", t);
    row << buf;
    recordJoints(row, s, t, q, v);
    recordBase(row, s, t);
    readContactWrenches();
    measureContacts(row, s, t);
    return row.str();
  }

  double rms() const { return count_sq_ > 0 ? std::sqrt(sum_sq_ / count_sq_) : 0.0; }

 private:
  int nj() const { return model_.nv(); }

  // The simulated q, v in sipline's coordinates (a free base's from MuJoCo's free joint, its yaw
  // the one nearest the plan's).
  void readState(const std::vector<double>& s, Eigen::VectorXd* q, Eigen::VectorXd* v) const {
    for (int j : at_.actuated) {
      (*q)[j] = d_->qpos[at_.qpos[j]];
      (*v)[j] = d_->qvel[at_.qvel[j]];
    }
    if (at_.free_qpos < 0) return;
    FreeJointState f;
    std::copy(d_->qpos + at_.free_qpos, d_->qpos + at_.free_qpos + 7, f.qpos.begin());
    std::copy(d_->qvel + at_.free_qvel, d_->qvel + at_.free_qvel + 6, f.qvel.begin());
    BaseCoordinates bq, bv;
    baseCoordinates(model_, f, at(s, column_.q[3]), &bq, &bv);
    q->head<6>() = bq;
    v->head<6>() = bv;
  }

  // Feedforward plus PD around the plan on every actuated joint: ctrl = tau_ff + kp q_ref +
  // kd v_ref; the commanded torque against the effort limit.
  void control(const std::vector<double>& s, Eigen::VectorXd* q, Eigen::VectorXd* v) {
    readState(s, q, v);
    for (int j : at_.actuated) {
      const double qr = at(s, column_.q[j]), vr = at(s, column_.v[j]);
      const double ff = at(s, column_.tau[j]);
      d_->ctrl[at_.actuator[j]] = ff + kp_[j] * qr + kd_[j] * vr;
      const double command = ff + kp_[j] * (qr - (*q)[j]) + kd_[j] * (vr - (*v)[j]);
      const double excess = std::abs(command) - model_.joint(j).limits.effort;
      if (excess > r_.max_torque_excess) {
        r_.max_torque_excess = excess;
        r_.torque_excess_joint = model_.joint(j).name;
      }
    }
  }

  // q, v, the actuated joints' applied torques and tracking errors; the largest error and the
  // RMS sums (over the actuated joints).
  void recordJoints(std::ostringstream& row, const std::vector<double>& s, double t,
                    const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    Eigen::VectorXd err(nj());
    for (int j = 0; j < nj(); ++j) err[j] = q[j] - at(s, column_.q[j]);
    for (int j : at_.actuated) {
      sum_sq_ += err[j] * err[j];
      ++count_sq_;
      if (std::abs(err[j]) > r_.max_tracking_error) {
        r_.max_tracking_error = std::abs(err[j]);
        r_.worst_joint = model_.joint(j).name;
        r_.worst_tracking_at = t;
      }
    }
    for (int j = 0; j < nj(); ++j) put(row, q[j]);
    for (int j = 0; j < nj(); ++j) put(row, v[j]);
    for (int j : at_.actuated) put(row, d_->actuator_force[at_.actuator[j]]);
    for (int j : at_.actuated) put(row, err[j]);
  }

  // The base body's planned orientation in the world: the identity for a fixed root (the world
  // is its frame at t = 0), a free base's from its planned coordinates.
  Eigen::Matrix3d plannedBaseRotation(const std::vector<double>& s) const {
    if (at_.free_qpos < 0) return Eigen::Matrix3d::Identity();
    BaseCoordinates q, v = BaseCoordinates::Zero();
    for (int j = 0; j < 6; ++j) q[j] = at(s, column_.q[j]);
    const FreeJointState f = freeJointState(model_, q, v);
    return Eigen::Quaterniond(f.qpos[3], f.qpos[4], f.qpos[5], f.qpos[6]).toRotationMatrix();
  }

  // The base body and the centre of mass against the plan's; a fall.
  void recordBase(std::ostringstream& row, const std::vector<double>& s, double t) {
    const Placement<double> base = bodyPose(d_, at_.base_body);
    const double tilt = angleBetween(base.rotation, plannedBaseRotation(s));
    Eigen::VectorXd qp(nj());
    for (int j = 0; j < nj(); ++j) qp[j] = at(s, column_.q[j]);
    const Eigen::Vector3d com_plan = centerOfMass(model_, pdata_, qp);
    const int rb = at_.base_body;
    const Eigen::Vector3d com(d_->subtree_com[3 * rb], d_->subtree_com[3 * rb + 1],
                              d_->subtree_com[3 * rb + 2]);
    for (int i = 0; i < 3; ++i) put(row, base.translation[i]);
    const Eigen::Quaterniond base_q(base.rotation);
    for (double c : {base_q.w(), base_q.x(), base_q.y(), base_q.z()}) put(row, c);
    put(row, tilt);
    for (int i = 0; i < 3; ++i) put(row, com[i]);
    for (int i = 0; i < 3; ++i) put(row, com_plan[i]);
    const double com_error = (com - com_plan).norm();
    r_.max_base_error = std::max(r_.max_base_error, com_error);
    if (!r_.fell && free_base_ &&
        (tilt > options_.fall_tilt || com_error > options_.fall_distance)) {
      r_.fell = true;
      r_.fell_at = t;
      r_.fall_reason = tilt > options_.fall_tilt
                           ? "the base tilted by " + num(tilt) + " rad (--fall-tilt " +
                                 num(options_.fall_tilt) + ")"
                           : "the centre of mass " + num(com_error) +
                                 " m from the plan's (--fall-distance " +
                                 num(options_.fall_distance) + ")";
    }
  }

  // MuJoCo's contact forces on each sole, summed at its frame, in its axes.
  void readContactWrenches() {
    for (SimContact& c : contacts_) {
      c.force.setZero();
      c.moment.setZero();
    }
    frames_.resize(contacts_.size());
    for (std::size_t i = 0; i < contacts_.size(); ++i)
      frames_[i] = bodyPose(d_, contacts_[i].mj_body) * model_.frame(contacts_[i].frame).placement;
    for (int i = 0; i < d_->ncon; ++i) {
      const mjContact& con = d_->contact[i];
      for (std::size_t ci = 0; ci < contacts_.size(); ++ci) {
        const bool first = con.geom1 == contacts_[ci].geom_id;
        if (!first && con.geom2 != contacts_[ci].geom_id) continue;
        mjtNum f[6];
        mj_contactForce(m_, d_, i, f);
        // The contact frame's rows are its axes in the world (the first the normal, from geom1
        // to geom2); the force acts on geom2 along it, on geom1 against it.
        Eigen::Vector3d world = Eigen::Vector3d::Zero();
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) world[b] += f[a] * con.frame[3 * a + b];
        if (first) world = -world;
        const Eigen::Vector3d p(con.pos[0], con.pos[1], con.pos[2]);
        const Placement<double>& fr = frames_[ci];
        contacts_[ci].force += fr.rotation.transpose() * world;
        contacts_[ci].moment += fr.rotation.transpose() * (p - fr.translation).cross(world);
      }
    }
  }

  // Each sole's wrench, CoP, planned normal force and origin; its windows' metrics.
  void measureContacts(std::ostringstream& row, const std::vector<double>& s, double t) {
    for (std::size_t ci = 0; ci < contacts_.size(); ++ci) {
      const SimContact& c = contacts_[ci];
      const double fz = c.force.z();
      double fz_plan = 0.0;
      for (int wi : c.windows) {
        Window& w = windows_[static_cast<std::size_t>(wi)];
        if (t > w.gap_start + 1e-12 && t < w.t0 - 1e-12 && fz > 1.0 && !r_.fell) {
          ContactMetrics& m = w.metrics;
          if (m.loaded_before_steps++ == 0) m.loaded_before_first = t;
          m.loaded_before_last = t;
          m.loaded_before_force = std::max(m.loaded_before_force, fz);
        }
        if (t < w.t0 - 1e-12 || t > w.t1 + 1e-12) continue;
        fz_plan += at(s, w.fz_column);
        countTorsion(w, s);
        w.metrics.min_normal_force = std::min(w.metrics.min_normal_force, fz);
        w.metrics.max_normal_force = std::max(w.metrics.max_normal_force, fz);
        if (fz > 1.0 && !r_.fell) measureLoadedSole(w, frames_[ci], s);
        double lo = 0.0, hi = 0.0;
        if (w.enclosure.at(t, &lo, &hi)) {
          if (w.scaled) lo = std::min(lo, 0.0), hi = std::max(hi, 0.0);
          ++w.counted;
          if (fz >= lo && fz <= hi) ++w.inside;
        }
      }
      for (int a = 0; a < 3; ++a) put(row, c.force[a]);
      for (int a = 0; a < 3; ++a) put(row, c.moment[a]);
      put(row, fz > 1e-6 ? -c.moment.y() / fz : 0.0);
      put(row, fz > 1e-6 ? c.moment.x() / fz : 0.0);
      put(row, fz_plan);
      for (int a = 0; a < 3; ++a) put(row, frames_[ci].translation[a]);
    }
  }

  const SimulateOptions& options_;
  const Model& model_;
  mjModel* m_;
  mjData* d_;
  const Eigen::VectorXd& kp_;
  const Eigen::VectorXd& kd_;
  const sip::MotionSamples& samples_;
  const PlanColumns& column_;
  const RobotAddresses at_;
  std::vector<SimContact> contacts_;
  std::vector<Window>& windows_;
  SimulateResult& r_;
  Data<double> pdata_;
  const bool free_base_;
  std::vector<Placement<double>> frames_;  // each sole's frame in the world, this step
  double sum_sq_ = 0.0;
  long count_sq_ = 0;
};

// The per-contact metrics once the replay ended.
void finishContacts(SimulateResult& r, std::vector<Window>& windows) {
  for (Window& w : windows) {
    if (w.counted > 0) w.metrics.normal_force_inside = static_cast<double>(w.inside) / w.counted;
    if (w.torsion_counted > 0) {
      w.metrics.torsion_beyond_friction = static_cast<double>(w.torsion_beyond) / w.torsion_counted;
    }
    if (!w.started) w.metrics.min_normal_force = w.metrics.max_normal_force = 0.0;
    r.max_slip = std::max(r.max_slip, w.metrics.max_slip);
    r.max_tilt = std::max(r.max_tilt, w.metrics.max_tilt);
    r.contacts.push_back(w.metrics);
  }
}

// The one-line verdict.
std::string verdictOf(const SimulateResult& r) {
  std::ostringstream v;
  if (!r.free_base) {
    v << "fixed base";
  } else if (r.fell) {
    v << "FELL at t = " << num(r.fell_at) << " s (" << r.fall_reason << ")";
  } else {
    v << "stands";
  }
  v << "; joint tracking max " << num(r.max_tracking_error) << " rad (" << r.worst_joint
    << " at t = " << num(r.worst_tracking_at) << " s), RMS " << num(r.rms_tracking_error);
  if (!r.contacts.empty()) {
    v << "; sole slip " << num(r.max_slip * 1e3) << " mm, tilt " << num(r.max_tilt) << " rad"
      << (r.fell ? " (until the fall)" : "");
  }
  for (const ContactMetrics& c : r.contacts) {
    if (c.loaded_before_steps > 0) {
      v << "; " << c.name << " loaded before its window at " << c.loaded_before_steps
        << " steps in " << num(c.loaded_before_first) << "-" << num(c.loaded_before_last)
        << " s (up to " << num(c.loaded_before_force) << " N)";
    }
  }
  if (r.max_torque_excess > 0.0) {
    v << "; torque " << num(r.max_torque_excess) << " N m beyond the limit ("
      << r.torque_excess_joint << ")";
  } else {
    v << "; torques within limits";
  }
  for (const ContactMetrics& c : r.contacts) {
    if (c.torsion_beyond_friction > 0.0) {
      v << "; the plan asks " << c.name
        << " for a moment about its normal beyond what friction gives a rigid sole "
        << num(100.0 * c.torsion_beyond_friction) << " % of the time";
      if (c.max_torsion_ratio > 0.0) v << " (up to " << num(c.max_torsion_ratio) << "x)";
    }
  }
  for (const ContactMetrics& c : r.contacts) {
    if (!std::isnan(c.normal_force_inside)) {
      v << "; " << c.name << " normal force in its certified enclosure "
        << num(100.0 * c.normal_force_inside) << " % of the time";
    }
  }
  return v.str();
}

nlohmann::json nullIfNan(double x) {
  return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x);
}

// metrics.json (docs/simulate.md, "The files").
nlohmann::json metricsJson(const SimulateOptions& options, const Plan& plan,
                           const SimulateResult& r, double settle) {
  const Model& model = plan.problem.model();
  nlohmann::json j;
  j["solution"] = plan.solution_path;
  j["problem"] = plan.problem.spec().source;
  j["mujoco"] = mj_versionString();
  j["timestep"] = r.timestep;
  j["steps"] = r.steps;
  j["duration"] = r.duration;
  j["plan_duration"] = r.plan_duration;
  j["free_base"] = r.free_base;
  nlohmann::json g = nlohmann::json::object();
  for (int i = 0; i < model.nv(); ++i) g[model.joint(i).name] = {{"kp", r.kp[i]}, {"kd", r.kd[i]}};
  j["gains"] = g;
  j["settle"] = settle;
  j["contact_timeconst"] = options.contact_timeconst;
  j["contact_dampratio"] = options.contact_dampratio;
  j["impratio"] = options.impratio;
  j["noslip_iterations"] = options.noslip_iterations;
  j["torsional_friction"] = options.torsional_friction;
  j["tracking"] = {{"max", r.max_tracking_error},
                   {"rms", r.rms_tracking_error},
                   {"joint", r.worst_joint},
                   {"at", r.worst_tracking_at}};
  j["max_slip"] = r.max_slip;
  j["max_tilt"] = r.max_tilt;
  j["fell"] = r.fell;
  j["fell_at"] = r.fell ? nlohmann::json(r.fell_at) : nlohmann::json(nullptr);
  j["fall_reason"] = r.fall_reason;
  j["fall_thresholds"] = {{"tilt", options.fall_tilt}, {"distance", options.fall_distance}};
  j["max_com_error"] = r.max_base_error;
  j["torque_beyond_limit"] = {{"max", std::max(0.0, r.max_torque_excess)},
                              {"joint", r.torque_excess_joint}};
  nlohmann::json cs = nlohmann::json::array();
  for (const ContactMetrics& c : r.contacts) {
    cs.push_back({{"name", c.name},
                  {"geom", c.geom},
                  {"window", {c.start, c.end}},
                  {"max_slip", c.max_slip},
                  {"max_tilt", c.max_tilt},
                  {"max_sink", c.max_sink},
                  {"loaded_steps", c.loaded_steps},
                  {"loaded_before_window",
                   {{"steps", c.loaded_before_steps},
                    {"first", nullIfNan(c.loaded_before_first)},
                    {"last", nullIfNan(c.loaded_before_last)},
                    {"max_normal_force", c.loaded_before_force}}},
                  {"max_planned_motion", c.max_planned_motion},
                  {"normal_force", {c.min_normal_force, c.max_normal_force}},
                  {"planned_torsion_beyond_friction", nullIfNan(c.torsion_beyond_friction)},
                  {"planned_torsion_ratio_max", c.max_torsion_ratio},
                  {"normal_force_inside_enclosure", nullIfNan(c.normal_force_inside)}});
  }
  j["contacts"] = cs;
  j["wall_seconds"] = r.wall_seconds;
  j["verdict"] = r.verdict;
  return j;
}

}  // namespace

void SimulateOptions::validate() const {
  requireFinite(kp, false, "--kp", "a finite gain >= 0 [N m/rad]");
  requireFinite(kd, false, "--kd", "a finite gain >= 0 [N m s/rad]");
  requireFinite(settle, false, "--settle", "a time in [0, 10] s");
  if (settle > 10.0) {
    throw std::invalid_argument("--settle: expected a time in [0, 10] s, got " + num(settle));
  }
  requireFinite(timestep, true, "--timestep", "a step in (0, 0.01] s");
  if (timestep > 0.01) {
    throw std::invalid_argument("--timestep: expected a step in (0, 0.01] s, got " + num(timestep));
  }
  if (!std::isnan(duration)) requireFinite(duration, true, "--duration", "a duration > 0 s");
  requireFinite(contact_timeconst, true, "--contact-timeconst", "a time constant > 0 s");
  if (contact_timeconst < 2.0 * timestep) {
    throw std::invalid_argument(
        "--contact-timeconst: expected at least two steps (2 x --timestep = " +
        num(2.0 * timestep) + " s), got " + num(contact_timeconst));
  }
  requireFinite(contact_dampratio, true, "--contact-dampratio", "a finite ratio > 0");
  if (!std::isfinite(impratio) || !(impratio >= 1.0)) {
    throw std::invalid_argument("--impratio: expected a finite ratio >= 1, got " + num(impratio));
  }
  if (noslip_iterations < 0 || noslip_iterations > 1000) {
    throw std::invalid_argument("--noslip-iterations: expected a count in [0, 1000], got " +
                                std::to_string(noslip_iterations));
  }
  requireFinite(torsional_friction, false, "--torsional-friction", "a finite length >= 0 [m]");
  requireFinite(fall_tilt, true, "--fall-tilt", "an angle > 0 rad");
  requireFinite(fall_distance, true, "--fall-distance", "a distance > 0 m");
}

std::string writeMjcf(const SimulateOptions& options, const std::string& path_in) {
  options.validate();
  const Plan plan = loadPlan(options);
  const double T = plan.problem.duration(plan.x);
  const int n = std::max(1, static_cast<int>(std::ceil(T / options.timestep - 1e-9)));
  std::string text;
  SceneGeoms geoms;
  compileScene(plan.problem, mjcfOptions(options, plan.problem, T / n), &geoms, &text);
  const std::string path =
      path_in.empty() ? (fs::path(outDir(options)) / "scene.xml").string() : path_in;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent);
  std::ofstream f(path);
  if (!(f << text)) throw std::invalid_argument(path + ": cannot write the MJCF");
  return path;
}

double torsionBound(const std::array<double, 4>& rect, double mu, double fz, double px, double py) {
  const double u = (px - rect[0]) / (rect[1] - rect[0]), v = (py - rect[2]) / (rect[3] - rect[2]);
  if (!(u >= -1e-9 && u <= 1.0 + 1e-9 && v >= -1e-9 && v <= 1.0 + 1e-9)) return std::nan("");
  const double a = std::clamp(u, 0.0, 1.0), b = std::clamp(v, 0.0, 1.0);
  const std::array<double, 4> w{(1 - a) * (1 - b), a * (1 - b), a * b, (1 - a) * b};
  const std::array<std::array<double, 2>, 4> corner{
      {{rect[0], rect[2]}, {rect[1], rect[2]}, {rect[1], rect[3]}, {rect[0], rect[3]}}};
  std::array<double, 4> dist{};
  for (int i = 0; i < 4; ++i) dist[i] = std::hypot(corner[i][0] - px, corner[i][1] - py);
  // w + t (1, -1, 1, -1) >= 0: t in [-min(w0, w2), min(w1, w3)]; the sum is linear in t.
  double best = 0.0;
  for (double t : {-std::min(w[0], w[2]), std::min(w[1], w[3])}) {
    best = std::max(best, (w[0] + t) * dist[0] + (w[1] - t) * dist[1] + (w[2] + t) * dist[2] +
                              (w[3] - t) * dist[3]);
  }
  return mu * fz * best;
}

namespace {

// The replay's steps: h = T / N <= timestep, so that the plan's samples fall on them, and the
// K of them --duration replays (refused beyond the plan).
struct Steps {
  int N = 1, K = 1;
  double h = 0.0;
};

Steps stepsOf(const SimulateOptions& options, const Plan& plan, double T) {
  const double D = std::isnan(options.duration) ? T : options.duration;
  if (D > T * (1.0 + 1e-12)) {
    throw std::invalid_argument("--duration: " + num(D) + " s is beyond the plan (" +
                                plan.solution_path + ": T = " + num(T) + " s)");
  }
  Steps s;
  s.N = std::max(1, static_cast<int>(std::ceil(T / options.timestep - 1e-9)));
  s.h = T / s.N;
  s.K = std::min(s.N, static_cast<int>(std::llround(D / s.h)));
  return s;
}

// The result before the replay: its output folder (created) and files, the settings.
SimulateResult startResult(const SimulateOptions& options, const sip::Problem& problem,
                           const MjcfOptions& mo, const Steps& st, double T) {
  const std::string out = outDir(options);
  fs::create_directories(out);
  SimulateResult r;
  r.out_dir = out;
  r.csv = (fs::path(out) / "sim.csv").string();
  r.metrics = (fs::path(out) / "metrics.json").string();
  r.kp = mo.kp, r.kd = mo.kd;
  r.timestep = st.h, r.duration = st.K * st.h, r.plan_duration = T, r.steps = st.K;
  r.free_base = hasFreeBase(problem);
  return r;
}

}  // namespace

SimulateResult simulate(const SimulateOptions& options,
                        const std::function<void(int, int)>& progress) {
  options.validate();
  const Plan plan = loadPlan(options);
  const sip::Problem& problem = plan.problem;
  const Model& model = problem.model();
  const double T = problem.duration(plan.x);
  const Steps st = stepsOf(options, plan, T);
  const int N = st.N, K = st.K;
  const double h = st.h;
  const std::optional<sip::CertificateFile> cert = certificateOf(options, plan);

  // The plan, sampled by the library at the steps; the scene.
  const sip::MotionSamples samples = sip::sampleMotion(problem, plan.x, N + 1);
  const PlanColumns column(samples, model);
  SceneGeoms scene;
  std::string mjcf;
  const MjcfOptions mo = mjcfOptions(options, problem, h);
  const MujocoModel mj = compileScene(problem, mo, &scene, &mjcf);
  std::vector<Window> windows = windowsOf(scene, problem, column, T, cert);

  SimulateResult r = startResult(options, problem, mo, st, T);
  Replay replay(options, problem, mj, mo, scene, samples, column, windows, r);
  std::ofstream csv(r.csv);
  if (!csv) throw std::invalid_argument(r.csv + ": cannot write");
  csv << csvHeader(model, replay.contacts()) << "\n";

  replay.start();
  const int settle_steps = static_cast<int>(std::llround(options.settle / h));
  replay.settle(settle_steps);
  const auto wall0 = std::chrono::steady_clock::now();
  const int report_every = std::max(1, K / 100);
  for (int k = 0; k <= K; ++k) {
    csv << replay.step(k, K, k * h) << "\n";
    if (progress && (k % report_every == 0 || k == K)) progress(k, K);
  }
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.rms_tracking_error = replay.rms();
  finishContacts(r, windows);
  csv.close();
  if (!csv) throw std::invalid_argument(r.csv + ": cannot write");
  r.verdict = verdictOf(r);

  std::ofstream mf(r.metrics);
  if (!(mf << metricsJson(options, plan, r, settle_steps * h).dump(2) << "\n")) {
    throw std::invalid_argument(r.metrics + ": cannot write");
  }
  return r;
}

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string field; std::getline(ss, field, ',');) out.push_back(field);
  return out;
}

// The columns readSimulation reads, from sim.csv's header line `head`.
struct SimColumns {
  int t = -1;
  std::vector<int> q;       // per coordinate of the model
  std::array<int, 7> base;  // base:x/y/z, base:qw/qx/qy/qz
};

SimColumns simColumns(const std::string& path, const std::vector<std::string>& head,
                      const Model& model) {
  auto find = [&](const std::string& name) {
    const auto it = std::find(head.begin(), head.end(), name);
    return it == head.end() ? -1 : static_cast<int>(it - head.begin());
  };
  SimColumns c;
  c.t = find("t");
  if (c.t < 0) throw std::invalid_argument(path + ": line 1: no column 't' (expected sim.csv)");
  for (const Joint& j : model.joints()) {
    const int k = find("q:" + j.name);
    if (k < 0) {
      throw std::invalid_argument(path + ": line 1: no column 'q:" + j.name +
                                  "' (a simulation of another robot?)");
    }
    c.q.push_back(k);
  }
  c.base = {find("base:x"),  find("base:y"),  find("base:z"), find("base:qw"),
            find("base:qx"), find("base:qy"), find("base:qz")};
  if (!std::all_of(c.base.begin(), c.base.end(), [](int k) { return k >= 0; })) {
    throw std::invalid_argument(path +
                                ": line 1: no base placement (base:x/y/z, base:qw/qx/qy/qz; "
                                "written by an older sipline simulate: run it again)");
  }
  return c;
}

// Field c of line `number` (its fields `v`) as a number, else an error naming the place.
double fieldValue(const std::string& path, int number, const std::vector<std::string>& head,
                  const std::vector<std::string>& v, int c) {
  const std::string& text = v[static_cast<std::size_t>(c)];
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    throw std::invalid_argument(path + ": line " + std::to_string(number) + ", column '" +
                                head[static_cast<std::size_t>(c)] + "': not a number: '" + text +
                                "'");
  }
  return x;
}

}  // namespace

SimulatedMotion readSimulation(const std::string& path, const Model& model) {
  std::ifstream f(path);
  if (!f) throw std::invalid_argument(path + ": cannot read the simulation");
  std::string line;
  if (!std::getline(f, line)) throw std::invalid_argument(path + ": empty (expected sim.csv)");
  const std::vector<std::string> head = splitCsv(line);
  const SimColumns c = simColumns(path, head, model);
  SimulatedMotion m;
  for (int number = 2; std::getline(f, line); ++number) {
    const std::vector<std::string> v = splitCsv(line);
    if (v.size() != head.size()) {
      throw std::invalid_argument(path + ": line " + std::to_string(number) + ": " +
                                  std::to_string(v.size()) + " fields, expected " +
                                  std::to_string(head.size()));
    }
    auto value = [&](int k) { return fieldValue(path, number, head, v, k); };
    m.t.push_back(value(c.t));
    Eigen::VectorXd q(model.nq());
    for (int j = 0; j < model.nq(); ++j) q[j] = value(c.q[static_cast<std::size_t>(j)]);
    m.q.push_back(q);
    // A free base's coordinates (q:base_x ...) place the robot in the world themselves.
    Placement<double> b = Placement<double>::identity();
    if (!model.hasFreeBase()) {
      b.translation = Eigen::Vector3d(value(c.base[0]), value(c.base[1]), value(c.base[2]));
      b.rotation =
          Eigen::Quaterniond(value(c.base[3]), value(c.base[4]), value(c.base[5]), value(c.base[6]))
              .normalized()
              .toRotationMatrix();
    }
    m.base.push_back(b);
  }
  if (m.t.size() < 2) throw std::invalid_argument(path + ": fewer than two steps");
  return m;
}

}  // namespace sipline::sim
