// A consumer of the installed dynamics component alone: a pendulum read from URDF text; at rest
// at angle q its joint torque is the gravity moment m g l sin(q) (independent formula).
#include <cmath>
#include <cstdio>
#include <sipline/dynamics.hpp>

int main() {
  const char* urdf = R"(<robot name="pendulum">
    <link name="base"/>
    <link name="bob"><inertial><origin xyz="0 0 -0.5"/><mass value="2"/>
      <inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="hinge" type="revolute"><parent link="base"/><child link="bob"/>
      <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="50" velocity="5"/></joint>
  </robot>)";
  const sipline::Model model = sipline::Model::fromUrdf(urdf, "base");
  sipline::Data<double> data(model);
  const double q = 0.3;
  const Eigen::VectorXd qv = Eigen::VectorXd::Constant(1, q), zero = Eigen::VectorXd::Zero(1);
  const Eigen::VectorXd tau = sipline::rnea(model, data, qv, zero, zero);
  const double expected = -2.0 * 9.81 * 0.5 * std::sin(q);  // holds the bob against gravity
  const bool ok = model.nv() == 1 && std::fabs(std::fabs(tau[0]) - std::fabs(expected)) < 1e-9;
  std::printf("tau = %.12f, |m g l sin q| = %.12f: %s\n", tau[0], std::fabs(expected),
              ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
