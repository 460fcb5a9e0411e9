// Collision avoidance (docs/method.md, section 8): the clearance terms a problem resolves its
// `collisions:` section into (CollisionsSpec, problem_spec.hpp), one per continuous row of type
// RowType::clearance (Row::clearance indexes Problem::clearanceTerms()).
#pragma once

#include <Eigen/Core>
#include <string>

namespace sipline::sip {

// The kind of a clearance term, with g >= 0 when the pair is clear by its minimum clearance.
// c_a = R_a centre_a + p_a is the robot sphere's centre in the root frame (frame_a's pose), D the
// distance its centre must keep from the other core (radii + minimum clearance):
//   spheres          g = |c_a - c_b|^2 - D^2          (self pair; c_b likewise from frame_b)
//   obstacle_sphere  g = |c_a - point|^2 - D^2
//   plane            g = direction . (c_a - point) - D  (direction: the unit normal)
//   capsule          w = c_a - point (point: the segment's end a), tau = direction . w
//                    (direction: unit axis, a to b), h = half_length:
//                    g = max(|w|^2 - tau^2 - D^2, 2D (tau - 2h - D), 2D (-tau - D)):
//                    the distance to the segment's line, or beyond an end cap (each term a
//                    lower bound of the distance to the segment; the caps scaled by 2D to m^2,
//                    the radial term's units near g = 0)
//   box              xi = rotation^T (c_a - point) (point: the centre, rotation: the box's axes
//                    in the root frame), g = max over k and +- of (+-xi_k - half_extents_k - D):
//                    the largest face separation, a lower bound of the distance (m)
// A max of terms is proven on a time box when one term's enclosure is >= 0 there
// (rows/clearance.hpp, maxTerm).
enum class ClearanceKind { spheres, obstacle_sphere, plane, capsule, box };
const char* toString(ClearanceKind k);

struct ClearanceTerm {
  ClearanceKind kind = ClearanceKind::spheres;
  int frame_a = -1, frame_b = -1;  // model frames (the links' frames); frame_b: self pairs only
  Eigen::Vector3d centre_a = Eigen::Vector3d::Zero(), centre_b = Eigen::Vector3d::Zero();
  double radius_a = 0.0, radius_b = 0.0;  // the spheres' radii (radius_b: self pairs)
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), direction = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // box: its axes in the root frame
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box [m]
  double half_length = 0.0;                                // capsule: half the segment [m]
  double distance = 0.0;                                   // D
  double clearance = 0.0;                                  // the pair's minimum clearance [m]
  std::string a, b;  // the pair's link and link or obstacle names
};

}  // namespace sipline::sip
