// A consumer of the installed simulate component: writes a two-link arm's MJCF and compiles it
// in MuJoCo.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <sipline/simulate.hpp>

int main() {
  const char* urdf = R"(<robot name="arm">
  <link name="base"/>
  <link name="l1"><inertial><origin xyz="0.25 0 0"/><mass value="1"/>
    <inertia ixx="0.01" iyy="0.02" izz="0.02" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="50" velocity="5"/></joint>
</robot>)";
  const sipline::Model model = sipline::Model::fromUrdf(urdf);
  const auto mj = sipline::sim::MujocoModel::compile(sipline::sim::modelMjcf(model), "arm");
  std::printf("MuJoCo model: %d joint(s), %d dof\n", mj.model()->njnt, mj.model()->nv);
  return mj.model()->nv == 1 ? 0 : 1;
}
