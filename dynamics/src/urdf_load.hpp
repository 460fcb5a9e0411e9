// Private to the dynamics layer: reading a URDF with urdfdom (Model::fromUrdf,
// readUrdfCollisions share it, and its lock on console_bridge's global output handler).
#pragma once

#include <urdf_model/model.h>
#include <urdf_world/types.h>

#include <string>

namespace sipline::detail {

// Parses `urdf` (a file path, or XML when its first non-blank character is '<'); `source` is
// set to the path or "<URDF string>". Throws std::invalid_argument "who: source: ..." for a
// missing file or what urdfdom cannot parse (with the XML error's line and column).
urdf::ModelInterfaceSharedPtr loadUrdf(const std::string& urdf, const std::string& who,
                                       std::string& source);

// urdfdom's links own their children (shared pointers), so destroying a long chain recurses
// once per link: this cuts those edges first (the links are also owned by the model's link map).
struct UrdfTreeRelease {
  urdf::ModelInterface& urdf;
  ~UrdfTreeRelease();
};

}  // namespace sipline::detail
