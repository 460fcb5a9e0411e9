// A consumer of the installed sip component: a tiny problem (a 1-link arm swinging up under its
// torque limit) written here, planned and certified through the public API only.
#include <cstdio>
#include <fstream>
#include <sipline/sip.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: sip_consumer WORK_DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  std::ofstream(dir + "/arm.urdf") << R"(<robot name="arm">
    <link name="base"/>
    <link name="link"><inertial><origin xyz="0.25 0 0"/><mass value="1"/>
      <inertia ixx="0.005" iyy="0.005" izz="0.005" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <joint name="shoulder" type="revolute"><parent link="base"/><child link="link"/>
      <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="10" velocity="6"/></joint>
  </robot>)";
  std::ofstream(dir + "/arm.yaml") << R"(robot: {urdf: arm.urdf, root: base}
spline: {order: 5, control_points: 7}
duration: {min: 0.5, max: 3.0, initial: 1.5}
boundary:
  start_posture: {shoulder: 0.0}
  end_posture: {shoulder: 1.0}
  end_at_start_posture: false
evaluation: {order: 5}
certification: {order: 5}
solver: {max_outer_iterations: 20, max_inner_iterations: 30}
)";
  const auto problem = sipline::sip::Problem::load(dir + "/arm.yaml");
  sipline::sip::PlanOptions options = problem.spec().plan;
  options.alm.threads = 1;
  const auto result = sipline::sip::plan(problem, options);
  std::printf("status %s, T = %.3f s, certificate: %s\n", sipline::sip::toString(result.status),
              problem.duration(result.x),
              sipline::sip::certificateSummary(result.certificate).c_str());
  return result.status == sipline::sip::PlanStatus::converged_certified ? 0 : 1;
}
