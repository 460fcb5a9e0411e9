// What the output files show of a problem's collision rows (private to sip): the covering
// spheres the clearance terms use, each once, and the pairs with their rows. Defined in
// collisions.cpp; used by trajectory.csv (sphere centres, each pair's least g and gap over time)
// and collisions.json (the geometry), docs/certificate-format.md.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sipline/sip/problem.hpp"

namespace sipline::sip::detail {

// A covering sphere of a link: centre in the link's frame, named LINK.k (k = 0, 1, ... in the
// order the clearance terms first use them).
struct CoveringSphere {
  std::string name, link;
  int frame = -1;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};
std::vector<CoveringSphere> coveringSpheres(const Problem& problem);

// A collision pair (link a, link or obstacle b), its minimum clearance and its rows (indices of
// Problem::rows(), in order).
struct CollisionPair {
  std::string a, b;
  double clearance = 0.0;
  std::vector<int> rows;
};
std::vector<CollisionPair> collisionPairs(const Problem& problem);

}  // namespace sipline::sip::detail
