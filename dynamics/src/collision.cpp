// readUrdfCollisions and the sphere coverings (docs/method.md, section 8).

#include "sipline/dynamics/collision.hpp"

#include <urdf_model/model.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sipline/common/number_text.hpp"
#include "urdf_load.hpp"

namespace sipline {

using common::numberText;

namespace {

bool positive(double x) { return std::isfinite(x) && x > 0.0; }

// The next double above x, `count` times: an upward rounding of a computed non-negative value.
double up(double x, int count = 2) {
  for (int i = 0; i < count; ++i) x = std::nextafter(x, HUGE_VAL);
  return x;
}

std::string kindName(CollisionPrimitive::Kind kind) {
  switch (kind) {
    case CollisionPrimitive::Kind::sphere:
      return "sphere";
    case CollisionPrimitive::Kind::cylinder:
      return "cylinder";
    case CollisionPrimitive::Kind::box:
      return "box";
    case CollisionPrimitive::Kind::mesh:
      return "mesh";
  }
  return "?";
}

void checkPrimitive(const CollisionPrimitive& p, const std::string& who) {
  const std::string what = who + ": " + kindName(p.kind) + " primitive";
  if (!p.origin.rotation.allFinite() || !p.origin.translation.allFinite()) {
    throw std::invalid_argument(what + ": non-finite origin");
  }
  switch (p.kind) {
    case CollisionPrimitive::Kind::sphere:
      if (!positive(p.radius)) {
        throw std::invalid_argument(what + ": radius must be finite and > 0, got " +
                                    numberText(p.radius));
      }
      break;
    case CollisionPrimitive::Kind::cylinder:
      if (!positive(p.radius) || !positive(p.length)) {
        throw std::invalid_argument(what + ": radius and length must be finite and > 0, got " +
                                    numberText(p.radius) + " and " + numberText(p.length));
      }
      break;
    case CollisionPrimitive::Kind::box:
      for (int k = 0; k < 3; ++k) {
        if (!positive(p.size(k))) {
          throw std::invalid_argument(what + ": size must be finite and > 0, got (" +
                                      numberText(p.size(0)) + ", " + numberText(p.size(1)) + ", " +
                                      numberText(p.size(2)) + ")");
        }
      }
      break;
    case CollisionPrimitive::Kind::mesh:
      throw std::invalid_argument(what + " '" + p.mesh +
                                  "': a mesh has no primitive covering (give the link's "
                                  "spheres or capsules explicitly)");
  }
}

Placement<double> toPlacement(const urdf::Pose& pose) {
  const Eigen::Quaterniond quat(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
  Placement<double> m;
  m.rotation = quat.normalized().toRotationMatrix();
  m.translation = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return m;
}

}  // namespace

std::vector<LinkCollisions> readUrdfCollisions(const std::string& urdf) {
  const std::string who = "sipline::readUrdfCollisions";
  std::string source;
  const urdf::ModelInterfaceSharedPtr parsed = detail::loadUrdf(urdf, who, source);
  const detail::UrdfTreeRelease release{*parsed};
  std::vector<LinkCollisions> result;
  for (const auto& [name, link] : parsed->links_) {  // a map: name order
    LinkCollisions lc;
    lc.link = name;
    for (const urdf::CollisionSharedPtr& c : link->collision_array) {
      if (!c || !c->geometry) continue;
      CollisionPrimitive p;
      p.name = c->name;
      p.origin = toPlacement(c->origin);
      switch (c->geometry->type) {
        case urdf::Geometry::SPHERE:
          p.kind = CollisionPrimitive::Kind::sphere;
          p.radius = static_cast<const urdf::Sphere&>(*c->geometry).radius;
          break;
        case urdf::Geometry::CYLINDER: {
          const auto& cyl = static_cast<const urdf::Cylinder&>(*c->geometry);
          p.kind = CollisionPrimitive::Kind::cylinder;
          p.radius = cyl.radius;
          p.length = cyl.length;
          break;
        }
        case urdf::Geometry::BOX: {
          const auto& box = static_cast<const urdf::Box&>(*c->geometry);
          p.kind = CollisionPrimitive::Kind::box;
          p.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
          break;
        }
        case urdf::Geometry::MESH:
          p.kind = CollisionPrimitive::Kind::mesh;
          p.mesh = static_cast<const urdf::Mesh&>(*c->geometry).filename;
          break;
        // urdfdom's enum, not ours: a geometry type of a newer urdfdom is refused by name.
        default:
          throw std::invalid_argument(who + ": " + source + ": link '" + name +
                                      "': unknown <collision> geometry type");
      }
      if (p.kind != CollisionPrimitive::Kind::mesh) {
        checkPrimitive(p, who + ": " + source + ": link '" + name + "'");
      }
      lc.primitives.push_back(std::move(p));
    }
    if (!lc.primitives.empty()) result.push_back(std::move(lc));
  }
  return result;
}

CollisionCapsule coverByCapsule(const CollisionPrimitive& p) {
  checkPrimitive(p, "sipline::coverByCapsule");
  const Eigen::Vector3d centre = p.origin.translation;
  CollisionCapsule c;
  switch (p.kind) {
    case CollisionPrimitive::Kind::sphere:
      c.a = c.b = centre;
      c.radius = p.radius;
      return c;
    case CollisionPrimitive::Kind::cylinder: {
      const Eigen::Vector3d half = 0.5 * p.length * p.origin.rotation.col(2);
      c.a = centre - half;
      c.b = centre + half;
      c.radius = p.radius;
      return c;
    }
    case CollisionPrimitive::Kind::box: {
      // The longest edge is the axis; the radius is the half-diagonal of the other two.
      const Eigen::Vector3d e = 0.5 * p.size;
      int axis = 0;
      for (int k = 1; k < 3; ++k) {
        if (e(k) > e(axis)) axis = k;
      }
      const int i = (axis + 1) % 3, j = (axis + 2) % 3;
      const Eigen::Vector3d half = e(axis) * p.origin.rotation.col(axis);
      c.a = centre - half;
      c.b = centre + half;
      c.radius = up(std::sqrt(e(i) * e(i) + e(j) * e(j)));
      return c;
    }
    case CollisionPrimitive::Kind::mesh:
      break;
  }
  throw std::invalid_argument("sipline::coverByCapsule: a mesh has no primitive covering");
}

std::vector<CollisionSphere> coverCapsule(const CollisionCapsule& capsule, double max_excess) {
  const std::string who = "sipline::coverCapsule";
  if (!positive(capsule.radius)) {
    throw std::invalid_argument(who + ": radius must be finite and > 0, got " +
                                numberText(capsule.radius));
  }
  if (!positive(max_excess)) {
    throw std::invalid_argument(who + ": max_excess must be finite and > 0, got " +
                                numberText(max_excess));
  }
  if (!capsule.a.allFinite() || !capsule.b.allFinite()) {
    throw std::invalid_argument(who + ": non-finite segment end");
  }
  const double r = capsule.radius;
  const double length = (capsule.b - capsule.a).norm();
  if (length == 0.0) return {CollisionSphere{capsule.a, r + kCoveringSlack}};
  // Spacing s with sqrt(r^2 + s^2/4) <= r + e: s <= 2 sqrt(e (2 r + e)).
  const double s_max = 2.0 * std::sqrt(max_excess * (2.0 * r + max_excess));
  const double gaps = std::max(1.0, std::ceil(length / s_max));
  if (gaps > 9999.0) {
    throw std::invalid_argument(
        who + ": a capsule of length " + numberText(length) + " and radius " + numberText(r) +
        " needs more than 10000 spheres for max_excess " + numberText(max_excess));
  }
  const int n = static_cast<int>(gaps) + 1;
  const double s = length / gaps;
  // The radius from the computed spacing, rounded up, plus the slack for the centres' rounding.
  const double radius = up(std::sqrt(r * r + 0.25 * s * s), 4) + kCoveringSlack;
  std::vector<CollisionSphere> spheres;
  spheres.reserve(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) / gaps;
    spheres.push_back(CollisionSphere{capsule.a + t * (capsule.b - capsule.a), radius});
  }
  return spheres;
}

std::vector<CollisionSphere> coverPrimitive(const CollisionPrimitive& primitive,
                                            double max_excess) {
  return coverCapsule(coverByCapsule(primitive), max_excess);
}

}  // namespace sipline
