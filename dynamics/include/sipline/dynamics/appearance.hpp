// What a viewer draws of a URDF beyond the model: the link tree as the file writes it (every
// joint, fixed ones and a free base's included) and the geometry of the <visual> and <collision>
// elements. Read with the same loader as Model::fromUrdf and readUrdfCollisions.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace sipline {

struct UrdfAppearance {
  // (parent link, child link) of every URDF joint, in the URDF's joint-name order.
  std::vector<std::pair<std::string, std::string>> edges;
  // Each mesh file name (as written, e.g. "package://robot/meshes/foot.stl") and the first link,
  // in name order, whose <visual> or <collision> names it.
  std::map<std::string, std::string> meshes;
  int primitives = 0;  // <visual> and <collision> elements with a box, cylinder or sphere
};

// `urdf`: a file path, or XML as in Model::fromUrdf. Throws std::invalid_argument naming the file
// for what cannot be read or parsed.
UrdfAppearance readUrdfAppearance(const std::string& urdf);

}  // namespace sipline
