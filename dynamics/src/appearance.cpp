// readUrdfAppearance: the link tree and the visual and collision geometry a viewer draws.
#include "sipline/dynamics/appearance.hpp"

#include <urdf_model/model.h>

#include <memory>

#include "urdf_load.hpp"

namespace sipline {

UrdfAppearance readUrdfAppearance(const std::string& urdf) {
  std::string source;
  const urdf::ModelInterfaceSharedPtr parsed =
      detail::loadUrdf(urdf, "sipline::readUrdfAppearance", source);
  const detail::UrdfTreeRelease release{*parsed};
  UrdfAppearance out;
  for (const auto& [name, joint] : parsed->joints_) {  // a map: name order
    out.edges.emplace_back(joint->parent_link_name, joint->child_link_name);
  }
  const auto visit = [&](const urdf::GeometrySharedPtr& g, const std::string& link) {
    if (!g) return;
    if (g->type == urdf::Geometry::MESH) {
      out.meshes.try_emplace(std::static_pointer_cast<urdf::Mesh>(g)->filename, link);
    } else {
      ++out.primitives;
    }
  };
  for (const auto& [name, link] : parsed->links_) {
    for (const auto& v : link->visual_array) visit(v ? v->geometry : nullptr, name);
    for (const auto& c : link->collision_array) visit(c ? c->geometry : nullptr, name);
  }
  return out;
}

}  // namespace sipline
