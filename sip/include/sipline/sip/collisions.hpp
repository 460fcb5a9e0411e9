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
//   line             g = |w|^2 - (direction . w)^2 - D^2, w = c_a - point: the distance to the
//                    line through the capsule's segment (direction: unit axis), a lower bound of
//                    the distance to the segment (sound; conservative beyond the ends)
enum class ClearanceKind { spheres, obstacle_sphere, plane, line };
const char* toString(ClearanceKind k);

struct ClearanceTerm {
  ClearanceKind kind = ClearanceKind::spheres;
  int frame_a = -1, frame_b = -1;  // model frames (the links' frames); frame_b: self pairs only
  Eigen::Vector3d centre_a = Eigen::Vector3d::Zero(), centre_b = Eigen::Vector3d::Zero();
  double radius_a = 0.0, radius_b = 0.0;  // the spheres' radii (radius_b: self pairs)
  Eigen::Vector3d point = Eigen::Vector3d::Zero(), direction = Eigen::Vector3d::Zero();
  double distance = 0.0;   // D
  double clearance = 0.0;  // the pair's minimum clearance [m]
  std::string a, b;        // the pair's link and link or obstacle names
};

}  // namespace sipline::sip
