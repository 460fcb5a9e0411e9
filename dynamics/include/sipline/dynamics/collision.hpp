// Collision geometry for certified clearance rows (docs/method.md, section 8): the URDF's
// <collision> primitives per link, and their coverings by spheres fixed in the link frame.
//
// A covering contains its primitive (never the other way round): a proven clearance of the
// covering is a proven clearance of the link. Every radius is rounded outwards by
// kCoveringSlack, which bounds the rounding of the double placement products.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sipline/dynamics/spatial.hpp"

namespace sipline {

// Outward rounding of every covering radius [m].
inline constexpr double kCoveringSlack = 1e-9;

// Default excess of a capsule's sphere covering over the capsule's radius [m].
inline constexpr double kDefaultMaxExcess = 0.01;

struct CollisionSphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // in the link frame [m]
  double radius = 0.0;                               // [m], > 0
};

// The points within `radius` of the segment a-b (a sphere-swept segment).
struct CollisionCapsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

// One URDF <collision> element, in the link frame: `origin` places the primitive (its centre,
// and for a cylinder its z axis; a box's edges along the origin's axes).
struct CollisionPrimitive {
  enum class Kind { sphere, cylinder, box, mesh };
  Kind kind = Kind::sphere;
  std::string name;  // the <collision name="..."> attribute, often empty
  Placement<double> origin = Placement<double>::identity();
  double radius = 0.0;                             // sphere, cylinder
  double length = 0.0;                             // cylinder, along origin's z
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // box: full edge lengths along origin's axes
  std::string mesh;                                // mesh: the file name (never read)
};

struct LinkCollisions {
  std::string link;
  std::vector<CollisionPrimitive> primitives;  // in the URDF's order
};

// The <collision> elements of every link of a URDF (a file path, or XML as in Model::fromUrdf),
// links in name order, links without <collision> left out. Throws std::invalid_argument naming
// the file and link for what cannot be parsed, a radius, length or box size that is not finite
// and > 0, or a non-finite origin.
std::vector<LinkCollisions> readUrdfCollisions(const std::string& urdf);

// The capsule covering a primitive (cylinder: its axis, box: its longest axis with radius the
// half-diagonal of the other two; a sphere is a capsule of length 0). Throws
// std::invalid_argument for a mesh or invalid sizes.
CollisionCapsule coverByCapsule(const CollisionPrimitive& primitive);

// The fewest spheres centred evenly on the segment (ends included) whose union covers the capsule
// with radius at most radius + max_excess (+ kCoveringSlack): R = sqrt(r^2 + (s/2)^2) for a
// spacing s. One sphere for a segment of length 0. Throws std::invalid_argument for a radius
// that is not finite and > 0, a max_excess not finite and > 0, a non-finite end, or more than
// 10000 spheres.
std::vector<CollisionSphere> coverCapsule(const CollisionCapsule& capsule,
                                          double max_excess = kDefaultMaxExcess);

// coverCapsule(coverByCapsule(primitive)); a sphere primitive is itself (radius + slack).
std::vector<CollisionSphere> coverPrimitive(const CollisionPrimitive& primitive,
                                            double max_excess = kDefaultMaxExcess);

}  // namespace sipline
