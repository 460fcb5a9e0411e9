// sipline/dynamics/appearance.hpp: the link tree and the geometry a viewer draws of a URDF.
#include "sipline/dynamics/appearance.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace sipline {
namespace {

TEST(UrdfAppearance, EveryJointIsAnEdgeAndEveryGeometryIsCounted) {
  const std::string path = std::string(SIPLINE_MODELS_DIR) + "/hrp2_like.urdf";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string urdf = text.str();
  const auto count = [&](const std::string& pattern) {
    const std::regex re(pattern);
    return static_cast<int>(
        std::distance(std::sregex_iterator(urdf.begin(), urdf.end(), re), std::sregex_iterator()));
  };
  const UrdfAppearance a = readUrdfAppearance(path);
  EXPECT_EQ(static_cast<int>(a.edges.size()), count("<joint[\\s>]"));
  EXPECT_EQ(a.primitives, count("<(box|cylinder|sphere)[\\s/>]"));
  EXPECT_EQ(a.meshes.size(), static_cast<std::size_t>(count("<mesh[\\s/>]")));
}

TEST(UrdfAppearance, MeshesAreNamedWithTheirFirstLink) {
  const std::string urdf = R"(<robot name="r">
  <link name="b"><visual><geometry><mesh filename="package://r/m.stl"/></geometry></visual>
    <collision><geometry><box size="1 1 1"/></geometry></collision></link>
  <link name="a"><visual><geometry><mesh filename="package://r/m.stl"/></geometry></visual></link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)";
  const UrdfAppearance a = readUrdfAppearance(urdf);
  ASSERT_EQ(a.edges.size(), 1u);
  EXPECT_EQ(a.edges[0], std::make_pair(std::string("a"), std::string("b")));
  ASSERT_EQ(a.meshes.size(), 1u);
  EXPECT_EQ(a.meshes.at("package://r/m.stl"), "a");  // links in name order: "a" before "b"
  EXPECT_EQ(a.primitives, 1);
}

TEST(UrdfAppearance, AnUnreadableFileIsNamed) {
  try {
    (void)readUrdfAppearance("/nonexistent/robot.urdf");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos) << e.what();
  }
  EXPECT_THROW((void)readUrdfAppearance("<robot name=\"r\"><link></robot>"), std::invalid_argument);
}

}  // namespace
}  // namespace sipline
