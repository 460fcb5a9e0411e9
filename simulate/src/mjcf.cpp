// MJCF text from sipline's Model and a problem's scene (mjcf.hpp).
#include "sipline/simulate/mjcf.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "sipline/common/number_text.hpp"

namespace sipline::sim {
namespace {

// A double as MJCF reads it back exactly (17 significant digits; MuJoCo parses with strtod).
std::string num(double x) { return common::numberText(x, 17); }

std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

// XML attribute text: names come from URDF files, which may hold any character.
std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string pose(const Eigen::Vector3d& pos, const Eigen::Matrix3d& rot) {
  return " pos=\"" + vec(pos) + "\" quat=\"" + quat(rot) + "\"";
}

// Robot geoms collide with world geoms only: contype 1 / conaffinity 2 on the robot, 2 / 1 in
// the world (a pair collides when contype & conaffinity of either side is non-zero). Their condim
// is the <default>'s (3, or 4 with a torsional friction).
constexpr const char* kRobotCollision = " contype=\"1\" conaffinity=\"2\"";
constexpr const char* kWorldCollision = " contype=\"2\" conaffinity=\"1\"";
constexpr double kSoleThickness = 0.02;  // m, the box under a sole polygon
constexpr double kPointRadius = 0.005;   // m, the sphere of a point contact
constexpr double kPadMargin = 0.05;      // m, a support pad beyond its polygon's rectangle

// A geom's friction: sliding mu, torsional (a length, used when condim is 4) and rolling
// (unused at condim 3 and 4), MuJoCo's defaults for the last two.
std::string friction(double mu, double torsional) {
  return " friction=\"" + num(mu) + " " + num(torsional > 0.0 ? torsional : 0.005) + " 0.0001\"";
}

void checkSteps(const MjcfOptions& o) {
  if (!(o.timestep > 0.0) || !std::isfinite(o.timestep)) {
    throw std::invalid_argument("MJCF: timestep: expected a finite value > 0, got " +
                                num(o.timestep));
  }
  // MuJoCo replaces a time constant below two steps by two steps (mjDSBL_REFSAFE): refuse it.
  if (!std::isfinite(o.contact_timeconst) || o.contact_timeconst < 2.0 * o.timestep) {
    throw std::invalid_argument("MJCF: contact time constant: expected at least two steps (" +
                                num(2.0 * o.timestep) + " s), got " + num(o.contact_timeconst));
  }
  if (!std::isfinite(o.impratio) || !(o.impratio >= 1.0)) {
    throw std::invalid_argument("MJCF: impratio: expected a finite value >= 1, got " +
                                num(o.impratio));
  }
  if (!std::isfinite(o.torsional_friction) || o.torsional_friction < 0.0) {
    throw std::invalid_argument("MJCF: torsional friction: expected a finite length >= 0, got " +
                                num(o.torsional_friction));
  }
  if (o.noslip_iterations < 0) {
    throw std::invalid_argument("MJCF: noslip iterations: expected a count >= 0, got " +
                                std::to_string(o.noslip_iterations));
  }
  if (!std::isfinite(o.contact_dampratio) || !(o.contact_dampratio > 0.0)) {
    throw std::invalid_argument("MJCF: contact damping ratio: expected a finite value > 0, got " +
                                num(o.contact_dampratio));
  }
}

void checkOptions(const Model& model, const MjcfOptions& o) {
  checkSteps(o);
  if (o.kp.size() == 0 && o.kd.size() == 0) return;
  if (o.kp.size() != model.nv() || o.kd.size() != model.nv()) {
    throw std::invalid_argument("MJCF actuators: expected " + std::to_string(model.nv()) +
                                " gains kp and kd (one per joint), got " +
                                std::to_string(o.kp.size()) + " and " +
                                std::to_string(o.kd.size()));
  }
  for (int j = 0; j < model.nv(); ++j) {
    for (const auto& [name, g] : {std::pair{"kp", o.kp[j]}, std::pair{"kd", o.kd[j]}}) {
      if (!std::isfinite(g) || g < 0.0) {
        throw std::invalid_argument(std::string("MJCF actuators: gain ") + name + " of joint '" +
                                    model.joint(j).name + "': expected a finite value >= 0, got " +
                                    num(g));
      }
    }
  }
}

// Geoms attached to bodies, written inside their <body>.
using BodyGeoms = std::vector<std::vector<std::string>>;

class Writer {
 public:
  Writer(const Model& model, const MjcfOptions& options)
      : model_(model),
        options_(options),
        geoms_(static_cast<std::size_t>(model.numBodies())),
        base_(baseBody(model)) {
    checkOptions(model, options);
    children_.resize(static_cast<std::size_t>(model.numBodies()));
    for (int b = 1; b < model.numBodies(); ++b)
      children_[static_cast<std::size_t>(model.body(b).parent)].push_back(b);
  }

  BodyGeoms& geoms() { return geoms_; }
  std::vector<std::string>& world() { return world_; }

  // A geom on the body of `frame`, at `local` in the frame.
  void onFrame(int frame, const Placement<double>& local, const std::string& attributes) {
    const Frame& f = model_.frame(frame);
    const Placement<double> p = f.placement * local;
    geoms_[static_cast<std::size_t>(f.body)].push_back("<geom" + attributes +
                                                       pose(p.translation, p.rotation) + "/>");
  }

  std::string text() const {
    std::ostringstream s;
    s << "<mujoco model=\"" << escape(model_.name()) << "\">\n";
    s << "  <!-- written by sipline from " << escape(model_.source()) << " rooted at "
      << escape(model_.rootLink()) << " -->\n";
    s << "  <compiler angle=\"radian\" inertiafromgeom=\"false\" coordinate=\"local\"/>\n";
    s << "  <option timestep=\"" << num(options_.timestep) << "\" gravity=\""
      << vec(model_.gravity()) << "\" integrator=\"implicit\" cone=\"elliptic\" impratio=\""
      << num(options_.impratio) << "\" noslip_iterations=\"" << options_.noslip_iterations
      << "\"/>\n";
    s << "  <size njmax=\"2000\" nconmax=\"500\"/>\n";
    s << "  <default><geom solref=\"" << num(options_.contact_timeconst) << " "
      << num(options_.contact_dampratio) << "\" condim=\""
      << (options_.torsional_friction > 0.0 ? 4 : 3) << "\"/></default>\n";
    s << "  <visual><global offwidth=\"1280\" offheight=\"960\"/></visual>\n";
    s << "  <worldbody>\n";
    for (const std::string& g : world_) s << "    " << g << "\n";
    s << "    <light pos=\"0 0 4\" dir=\"0 0 -1\" directional=\"true\"/>\n";
    writeBaseChain(s);
    writeBody(s, base_, 2);
    s << "  </worldbody>\n";
    writeEqualities(s);
    writeActuators(s);
    s << "</mujoco>\n";
    return s.str();
  }

 private:
  void writeBody(std::ostringstream& s, int b, int depth) const {
    const std::string in(static_cast<std::size_t>(2 * depth), ' ');
    const Body& body = model_.body(b);
    s << in << "<body name=\"" << escape(body.name) << "\"";
    const bool top = b == base_;
    if (!top) {
      const Joint& j = model_.treeJoints()[static_cast<std::size_t>(body.joint)];
      s << pose(j.placement.translation, j.placement.rotation);
    }
    s << ">\n";
    if (top && (options_.free_base || model_.hasFreeBase()))
      s << in << "  <freejoint name=\"root\"/>\n";
    if (!top) writeJoint(s, model_.treeJoints()[static_cast<std::size_t>(body.joint)], in);
    const Inertia& i = body.inertia;
    if (i.mass > 0.0) {
      // Principal axes from Eigen's symmetric eigensolver (accurate to a few ulps): MuJoCo's own
      // diagonalisation of a fullinertia stops at a tolerance that costs 1e-8 relative in the
      // torques of a model with products of inertia (models/arm7.urdf).
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(i.rotational);
      Eigen::Matrix3d axes = eig.eigenvectors();
      if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
      Eigen::Vector3d principal = eig.eigenvalues().cwiseMax(0.0);  // increasing
      // A flat body lies on the boundary A + B = C of the triangle inequality that MuJoCo
      // checks; the eigensolver's rounding may cross it by an ulp: back onto it.
      if (principal[2] > principal[0] + principal[1] &&
          principal[2] - (principal[0] + principal[1]) <= 1e-12 * principal[2]) {
        principal[2] = principal[0] + principal[1];
      }
      s << in << "  <inertial" << pose(i.com, axes) << " mass=\"" << num(i.mass)
        << "\" diaginertia=\"" << vec(principal) << "\"/>\n";
    }
    for (const std::string& g : geoms_[static_cast<std::size_t>(b)]) s << in << "  " << g << "\n";
    for (int c : children_[static_cast<std::size_t>(b)]) {
      const Eigen::Vector3d t =
          model_.treeJoints()[static_cast<std::size_t>(model_.body(c).joint)].placement.translation;
      if (options_.sticks && t.norm() > 1e-4) {
        s << in << "  <geom type=\"capsule\" size=\"0.01\" fromto=\"0 0 0 " << vec(t)
          << "\" contype=\"0\" conaffinity=\"0\" group=\"1\" rgba=\"0.55 0.6 0.7 1\"/>\n";
      }
    }
    for (int c : children_[static_cast<std::size_t>(b)]) writeBody(s, c, depth + 1);
    s << in << "</body>\n";
  }

  // A free base's world link and the massless links of its six coordinates are MuJoCo's world
  // and free joint: the world link's geoms are the world's; the six links must carry none.
  void writeBaseChain(std::ostringstream& s) const {
    if (base_ == 0) return;
    for (const std::string& g : geoms_[0]) s << "    " << g << "\n";
    for (int b = 1; b < model_.numBodies(); ++b) {
      if (b == base_ ||
          !model_.treeJoints()[static_cast<std::size_t>(model_.body(b).joint)].free_base)
        continue;
      if (!geoms_[static_cast<std::size_t>(b)].empty()) {
        throw std::invalid_argument("MJCF: the free base's link '" + model_.body(b).name +
                                    "' carries geometry (it is MuJoCo's free joint)");
      }
    }
  }

  void writeJoint(std::ostringstream& s, const Joint& j, const std::string& in) const {
    s << in << "  <joint name=\"" << escape(j.name) << "\" type=\""
      << (j.type == JointType::revolute ? "hinge" : "slide")
      << "\" axis=\"0 0 1\" armature=\"0\" damping=\"0\" frictionloss=\"0\"";
    const bool bounded = !j.continuous && std::isfinite(j.limits.lower) &&
                         std::isfinite(j.limits.upper) && j.limits.lower < j.limits.upper;
    if (options_.joint_limits && bounded) {
      s << " limited=\"true\" range=\"" << num(j.limits.lower) << " " << num(j.limits.upper)
        << "\"";
    } else {
      s << " limited=\"false\"";
    }
    s << "/>\n";
  }

  void writeEqualities(std::ostringstream& s) const {
    if (!model_.hasMimicJoints()) return;
    s << "  <equality>\n";
    for (const Joint& j : model_.treeJoints()) {
      if (!j.mimic) continue;
      s << "    <joint joint1=\"" << escape(j.name) << "\" joint2=\""
        << escape(model_.joint(j.coordinate).name) << "\" polycoef=\"" << num(j.offset) << " "
        << num(j.multiplier) << " 0 0 0\"/>\n";
    }
    s << "  </equality>\n";
  }

  void writeActuators(std::ostringstream& s) const {
    if (options_.kp.size() == 0) return;
    s << "  <actuator>\n";
    for (int k = 0; k < model_.nv(); ++k) {
      const Joint& j = model_.joint(k);
      if (j.free_base) continue;  // MuJoCo's free joint: no actuator
      s << "    <general name=\"" << escape(j.name) << "\" joint=\"" << escape(j.name)
        << "\" gainprm=\"1\" biastype=\"affine\" biasprm=\"0 " << num(-options_.kp[k]) << " "
        << num(-options_.kd[k]) << "\" ctrllimited=\"false\"";
      if (std::isfinite(j.limits.effort)) {
        s << " forcelimited=\"true\" forcerange=\"" << num(-j.limits.effort) << " "
          << num(j.limits.effort) << "\"";
      }
      s << "/>\n";
    }
    s << "  </actuator>\n";
  }

  const Model& model_;
  const MjcfOptions& options_;
  std::vector<std::vector<int>> children_;
  BodyGeoms geoms_;
  std::vector<std::string> world_;
  int base_;  // the body MuJoCo's tree starts at (baseBody)
};

// A box with one face on the rectangle [x0, x1] x [y0, y1] of a frame's x-y plane, on the side
// `side` (+1: above, the frame's +z: a sole inside its foot; -1: below, a support pad under its
// contact): its placement in the frame; its half extents in `half`.
Placement<double> boxOn(double side, double x0, double x1, double y0, double y1, double thickness,
                        Eigen::Vector3d* half) {
  Placement<double> p = Placement<double>::identity();
  p.translation = Eigen::Vector3d(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * side * thickness);
  *half = Eigen::Vector3d(0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * thickness);
  return p;
}

std::string boxAttributes(const std::string& name, const Eigen::Vector3d& half) {
  return " name=\"" + escape(name) + "\" type=\"box\" size=\"" + vec(half) + "\"";
}

Eigen::Matrix3d rotationTo(const Eigen::Vector3d& normal) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), normal.normalized())
      .toRotationMatrix();
}

Eigen::Matrix3d rpyRotation(const Eigen::Vector3d& rpy) {
  return placementFromXyzRpy(Eigen::Vector3d::Zero(), rpy).rotation;
}

// The ground: through the root contact's sole frame, else the root frame's z = 0 plane.
Placement<double> groundOf(const sip::Problem& problem) {
  if (problem.spec().constraints.contact.enabled) return problem.solePlacement();
  return Placement<double>::identity();
}

// The ground plane (a robot with contacts): the smallest mu of the contacts, since a pair's
// friction is the larger of its two geoms' and each sole has its own.
void addFloor(Writer& w, const sip::Problem& problem, const Placement<double>& ground,
              const MjcfOptions& options, SceneGeoms& scene) {
  const sip::ProblemSpec& spec = problem.spec();
  double floor_mu = std::numeric_limits<double>::infinity();
  if (spec.constraints.contact.enabled) floor_mu = spec.constraints.contact.friction;
  for (const sip::ExtraContact& c : problem.contacts())
    floor_mu = std::min(floor_mu, spec.contacts[static_cast<std::size_t>(c.index)].friction);
  scene.floor = "floor";
  w.world().push_back("<geom name=\"floor\" type=\"plane\" size=\"0 0 1\"" +
                      pose(ground.translation, ground.rotation) +
                      friction(floor_mu, options.torsional_friction) + kWorldCollision +
                      " rgba=\"0.8 0.8 0.8 1\"/>");
}

// The root contact's sole: the box under its support polygon (the ZMP bounds).
void addRootSole(Writer& w, const sip::Problem& problem, const MjcfOptions& options,
                 SceneGeoms& scene) {
  const sip::ContactSpec& root = problem.spec().constraints.contact;
  Eigen::Vector3d half;
  const Placement<double> box = boxOn(1.0, root.zmp_x_min, root.zmp_x_max, root.zmp_y_min,
                                      root.zmp_y_max, kSoleThickness, &half);
  const std::string name = "sole:" + root.frame;
  w.onFrame(problem.model().frameIndex(root.frame), box,
            boxAttributes(name, half) + friction(root.friction, options.torsional_friction) +
                kRobotCollision + " rgba=\"0.2 0.5 0.9 1\"");
  scene.contacts.push_back({name, root.frame, root.frame, -1});
}

// A polygon's bounding rectangle {x0, x1, y0, y1} in its frame's x-y plane.
std::array<double, 4> boundingRectangle(const std::vector<Eigen::Vector2d>& polygon) {
  std::array<double, 4> r{polygon.front().x(), polygon.front().x(), polygon.front().y(),
                          polygon.front().y()};
  for (const Eigen::Vector2d& v : polygon) {
    r[0] = std::min(r[0], v.x()), r[1] = std::max(r[1], v.x());
    r[2] = std::min(r[2], v.y()), r[3] = std::max(r[3], v.y());
  }
  return r;
}

// The geom standing for an extra contact's sole: a box under its polygon's rectangle, or a
// sphere touching the frame's x-y plane at its origin for a point contact.
void addContactGeom(Writer& w, const sip::ExtraContact& c, const sip::ExtraContactSpec& s,
                    const std::array<double, 4>& rect, const std::string& name,
                    const MjcfOptions& options) {
  if (c.type == sip::ContactType::planar) {
    Eigen::Vector3d half;
    const Placement<double> box =
        boxOn(1.0, rect[0], rect[1], rect[2], rect[3], kSoleThickness, &half);
    w.onFrame(c.frame, box,
              boxAttributes(name, half) + friction(s.friction, options.torsional_friction) +
                  kRobotCollision + " rgba=\"0.2 0.5 0.9 1\"");
  } else {
    Placement<double> p = Placement<double>::identity();
    p.translation = Eigen::Vector3d(0, 0, kPointRadius);  // touching the plane at the origin
    w.onFrame(c.frame, p,
              " name=\"" + escape(name) + "\" type=\"sphere\" size=\"" + num(kPointRadius) + "\"" +
                  friction(s.friction, options.torsional_friction) + kRobotCollision +
                  " rgba=\"0.2 0.5 0.9 1\"");
  }
}

// A support pad at the target of an extra contact off the ground plane (the same plane: origin
// on it, normal along the ground's), its top face at the target.
void addSupportPad(Writer& w, const sip::Problem& problem, const sip::ExtraContact& c,
                   const sip::ExtraContactSpec& s, const std::array<double, 4>& rect,
                   const Placement<double>& ground, const MjcfOptions& options) {
  const Eigen::Vector3d ground_normal = ground.rotation.col(2);
  const Eigen::Vector3d normal = c.target.rotation.col(2);
  const bool on_ground =
      std::abs(ground_normal.dot(c.target.translation - ground.translation)) < 1e-6 &&
      (c.type == sip::ContactType::point || ground_normal.dot(normal) > 1.0 - 1e-9);
  if (on_ground) return;
  Eigen::Vector3d half;
  Placement<double> pad = Placement<double>::identity();
  if (c.type == sip::ContactType::planar) {
    pad = c.target * boxOn(-1.0, rect[0] - kPadMargin, rect[1] + kPadMargin, rect[2] - kPadMargin,
                           rect[3] + kPadMargin, kSoleThickness, &half);
  } else {
    // A point contact's pad: a square across the ground normal, its top at the target.
    pad.rotation = ground.rotation;
    pad.translation = c.target.translation;
    pad =
        pad * boxOn(-1.0, -kPadMargin, kPadMargin, -kPadMargin, kPadMargin, kSoleThickness, &half);
  }
  w.world().push_back("<geom" + boxAttributes("pad:" + problem.contactName(c.index), half) +
                      pose(pad.translation, pad.rotation) +
                      friction(s.friction, options.torsional_friction) + kWorldCollision +
                      " rgba=\"0.6 0.45 0.3 1\"/>");
}

// The extra contacts: a geom per sole (several windows of one frame share it), and a support
// pad at the target of a contact off the ground plane.
void addExtraContacts(Writer& w, const sip::Problem& problem, const Placement<double>& ground,
                      const MjcfOptions& options, SceneGeoms& scene) {
  const Model& model = problem.model();
  for (std::size_t k = 0; k < problem.contacts().size(); ++k) {
    const sip::ExtraContact& c = problem.contacts()[k];
    const sip::ExtraContactSpec& s = problem.spec().contacts[static_cast<std::size_t>(c.index)];
    const std::string frame_name = model.frame(c.frame).name;
    const std::string name = "sole:" + frame_name;
    bool shared = false;
    for (const auto& earlier : scene.contacts) shared = shared || earlier.geom == name;
    std::array<double, 4> rect{};
    if (c.type == sip::ContactType::planar) rect = boundingRectangle(s.polygon);
    if (!shared) addContactGeom(w, c, s, rect, name, options);
    scene.contacts.push_back({name, problem.contactName(c.index), frame_name, static_cast<int>(k)});
    addSupportPad(w, problem, c, s, rect, ground, options);
  }
}

// Collision geometry of `collisions:` on the robot's links: spheres and capsules.
void addCollisionGeometry(Writer& w, const Model& model, const sip::CollisionsSpec& col) {
  for (const sip::LinkGeometrySpec& g : col.geometry) {
    const int f = model.frameIndex(g.link);
    for (std::size_t i = 0; i < g.sphere_centres.size(); ++i) {
      Placement<double> p = Placement<double>::identity();
      p.translation = g.sphere_centres[i];
      w.onFrame(f, p,
                " name=\"collision:" + escape(g.link) + ":sphere" + std::to_string(i) +
                    "\" type=\"sphere\" size=\"" + num(g.sphere_radii[i]) + "\"" + kRobotCollision +
                    " rgba=\"0.9 0.6 0.2 0.4\"");
    }
    for (std::size_t i = 0; i < g.capsule_a.size(); ++i) {
      const Frame& fr = model.frame(f);
      const Eigen::Vector3d a = fr.placement.rotation * g.capsule_a[i] + fr.placement.translation;
      const Eigen::Vector3d b = fr.placement.rotation * g.capsule_b[i] + fr.placement.translation;
      std::string shape;
      if ((b - a).norm() > 1e-9) {
        shape = "type=\"capsule\" size=\"" + num(g.capsule_radii[i]) + "\" fromto=\"" + vec(a) +
                " " + vec(b) + "\"";
      } else {
        shape = "type=\"sphere\" size=\"" + num(g.capsule_radii[i]) + "\" pos=\"" + vec(a) + "\"";
      }
      w.geoms()[static_cast<std::size_t>(fr.body)].push_back(
          "<geom name=\"collision:" + escape(g.link) + ":capsule" + std::to_string(i) + "\" " +
          shape + kRobotCollision + " rgba=\"0.9 0.6 0.2 0.4\"/>");
    }
  }
}

// The obstacles, fixed in the root frame (= the world at t = 0).
void addObstacles(Writer& w, const sip::CollisionsSpec& col) {
  for (const sip::ObstacleSpec& o : col.obstacles) {
    const std::string head = "<geom name=\"obstacle:" + escape(o.name) + "\" ";
    const std::string tail = std::string(kWorldCollision) + " rgba=\"0.7 0.3 0.3 0.6\"/>";
    switch (o.type) {
      case sip::ObstacleType::plane:
        w.world().push_back(head + "type=\"plane\" size=\"0 0 1\"" +
                            pose(o.point, rotationTo(o.normal)) + tail);
        break;
      case sip::ObstacleType::sphere:
        w.world().push_back(head + "type=\"sphere\" size=\"" + num(o.radius) + "\" pos=\"" +
                            vec(o.point) + "\"" + tail);
        break;
      case sip::ObstacleType::capsule:
        w.world().push_back(head + "type=\"capsule\" size=\"" + num(o.radius) + "\" fromto=\"" +
                            vec(o.point) + " " + vec(o.b) + "\"" + tail);
        break;
      case sip::ObstacleType::box:
        w.world().push_back(head + "type=\"box\" size=\"" + vec(o.half_extents) + "\"" +
                            pose(o.point, rpyRotation(o.rpy)) + tail);
        break;
    }
  }
}

}  // namespace

int baseBody(const Model& model) {
  if (!model.hasFreeBase()) return 0;
  for (int b = 1; b < model.numBodies(); ++b) {
    const auto& joints = model.treeJoints();
    if (!joints[static_cast<std::size_t>(model.body(b).joint)].free_base) continue;
    bool last = true;
    for (int c = 1; c < model.numBodies(); ++c) {
      last = last && !(model.body(c).parent == b &&
                       joints[static_cast<std::size_t>(model.body(c).joint)].free_base);
    }
    if (last) return b;
  }
  throw std::logic_error("baseBody: a free-base model without its base coordinates");
}

std::string modelMjcf(const Model& model, const MjcfOptions& options) {
  return Writer(model, options).text();
}

bool hasFreeBase(const sip::Problem& problem) {
  return problem.spec().constraints.contact.enabled || !problem.contacts().empty();
}

std::string problemMjcf(const sip::Problem& problem, const MjcfOptions& options_in,
                        SceneGeoms* geoms) {
  MjcfOptions options = options_in;
  options.free_base = hasFreeBase(problem);
  Writer w(problem.model(), options);
  SceneGeoms scene;
  const Placement<double> ground = groundOf(problem);
  if (options.free_base) addFloor(w, problem, ground, options, scene);
  if (problem.spec().constraints.contact.enabled) addRootSole(w, problem, options, scene);
  addExtraContacts(w, problem, ground, options, scene);
  addCollisionGeometry(w, problem.model(), problem.spec().collisions);
  addObstacles(w, problem.spec().collisions);
  if (geoms) *geoms = scene;
  return w.text();
}

}  // namespace sipline::sim
