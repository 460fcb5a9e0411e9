// A free base (robot.free_base, docs/method.md section 7, "A free base"): the reader's keys and
// errors, the world frame at the first support's sole, the supports' roles and the transfer
// ramp, the supports' derived wrenches against the independent long-double Newton-Euler (they
// carry everything the motion needs: the world's wrench on the base is 0), their continuity at
// touch-down and lift-off, the torque rates, and the rigorous enclosures against dense samples.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "../dynamics/reference_dynamics.hpp"
#include "rows/expressions.hpp"
#include "rows/span_inputs.hpp"
#include "sipline/sip/certify.hpp"
#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/sip/problem_spec.hpp"
#include "test_support.hpp"

namespace sipline::sip {
namespace {

using ::testing::HasSubstr;

// Right foot down all along, left foot lifting at 0.4 and landing 5 cm ahead at 0.7: a transfer
// from the start ([0, 0.4], the split at t = 0 free), single support, then both feet to the end
// (the left a free contact).
const char* kShift = R"(robot: {urdf: hrp2_like.urdf, free_base: BODY}
spline: {order: 5, control_points: 14}
duration: {min: 1.0, max: 4.0, initial: 2.0}
boundary:
  end_at_start_posture: false
  start_posture: {RLEG_JOINT2: -0.3, RLEG_JOINT3: 0.6, RLEG_JOINT4: -0.3, LLEG_JOINT2: -0.3, LLEG_JOINT3: 0.6, LLEG_JOINT4: -0.3}
constraints:
  torque_limits: {scale: 1.0}
contacts:
  - {frame: r_sole, window: [0, 1], target: window_start, support: true, planar: &s {polygon: [[-0.08, -0.06], [0.12, -0.06], [0.12, 0.06], [-0.08, 0.06]]}, min_normal_force: 10}
  - {frame: l_sole, window: [0, 0.4], target: window_start, support: true, planar: *s}
  - {frame: l_sole, window: [0.7, 1], target: {position: [0.05, 0.12, 0], rpy: [0, 0, 0]}, support: true, planar: *s}
)";

// The right foot lifts off at 0.6 inside the left's window [0.2, 1]: an interior transfer.
const char* kHandOver = R"(robot: {urdf: hrp2_like.urdf, free_base: BODY}
spline: {order: 5, control_points: 14}
duration: {min: 1.0, max: 4.0, initial: 2.0}
boundary:
  end_at_start_posture: false
  start_posture: {RLEG_JOINT2: -0.3, RLEG_JOINT3: 0.6, RLEG_JOINT4: -0.3, LLEG_JOINT2: -0.3, LLEG_JOINT3: 0.6, LLEG_JOINT4: -0.3}
constraints:
  torque_limits: {scale: 1.0}
contacts:
  - {frame: r_sole, window: [0, 0.6], target: window_start, support: true, planar: &s {polygon: [[-0.08, -0.06], [0.12, -0.06], [0.12, 0.06], [-0.08, 0.06]]}, min_normal_force: 10}
  - {frame: l_sole, window: [0.2, 1], target: {position: [0, 0.12, 0], rpy: [0, 0, 0]}, support: true, planar: *s, min_normal_force: 10}
)";

Problem freeProblem(const std::string& yaml) {
  return Problem(parseProblem(yaml, "f.yaml", SIPLINE_SIP_TEST_MODELS));
}

std::string problemError(const std::string& yaml) {
  try {
    (void)freeProblem(yaml);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// The initial guess with every joint's free control points and the wrench points shaken.
Eigen::VectorXd shaken(const Problem& p, double amp, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x = p.initialGuess();
  for (int b = 0; b < p.numColumnBlocks(); ++b) {
    for (int j = 0; j < p.numJoints(); ++j) x[p.blockOffset(b) + j] += amp * u(rng);
  }
  for (const ExtraContact& c : p.contacts()) {
    for (int b : c.wrench_blocks) {
      for (int e = 0; e < c.components; ++e)
        x[p.blockOffset(b) + e] += (e < 3 ? 0.05 : 0.005) * u(rng);
    }
  }
  return x;
}

TEST(FreeBase, KeysAndErrorsNameTheirPlace) {
  EXPECT_THAT(problemError(replaced(kShift, "free_base: BODY", "root: r_sole, free_base: BODY")),
              HasSubstr("not both"));
  EXPECT_THAT(problemError(replaced(kShift, "free_base: BODY", "root: r_sole")),
              HasSubstr("needs robot.free_base"));
  EXPECT_THAT(problemError(replaced(kShift, "free_base: BODY", "free_base: NOSUCH")),
              HasSubstr("unknown base link 'NOSUCH'"));
  EXPECT_THAT(
      problemError(replaced(kShift, "RLEG_JOINT2: -0.3,", "base_z: 0.7, RLEG_JOINT2: -0.3,")),
      HasSubstr("coordinate of the free base"));
  EXPECT_THAT(problemError(replaced(kShift, "torque_limits: {scale: 1.0}",
                                    "torque_limits: {scale: 1.0}\n  contact: {frame: r_sole}")),
              HasSubstr("constraints.contact is the contact of a fixed root"));
  // No support at t = 0; a flight phase; a point support; a transfer too short.
  EXPECT_THAT(
      problemError(replaced(kHandOver, "window: [0, 0.6], target: window_start",
                            "window: [0.1, 0.6], target: {position: [0, 0, 0], rpy: [0, 0, 0]}")),
      HasSubstr("needs a support in contact at t = 0"));
  EXPECT_THAT(problemError(replaced(kHandOver, "window: [0.2, 1]", "window: [0.7, 1]")),
              HasSubstr("no support is in contact"));
  EXPECT_THAT(problemError(replaced(kShift,
                                    "window: [0.7, 1], target: {position: [0.05, 0.12, 0], rpy: "
                                    "[0, 0, 0]}, support: true, planar: *s",
                                    "window: [0.7, 1], target: {position: [0.05, 0.12, 0]}, "
                                    "support: true, point: {mu: 0.5}")),
              HasSubstr("a support must be a planar contact"));
  EXPECT_THAT(problemError(replaced(kHandOver, "window: [0.2, 1]", "window: [0.5, 1]")),
              HasSubstr("too short to hand the weight over"));
  // A foot that touches down and lifts off while the other carries (a tap): no hand-over.
  EXPECT_THAT(problemError(replaced(replaced(kHandOver, "window: [0, 0.6]", "window: [0, 1]"),
                                    "window: [0.2, 1]", "window: [0.2, 0.7]")),
              HasSubstr("neither hands the load over"));
  EXPECT_THAT(problemError(replaced(kShift, "torque_limits: {scale: 1.0}",
                                    "torque_limits: {scale: 1.0}\nuncertain: {mass_scale: [{link: "
                                    "BODY, scale: [0.9, 1.1]}]}")),
              HasSubstr("not supported yet"));
}

TEST(FreeBase, TheWorldIsTheFirstSupportsSoleAndTheGuessesStandOnTheirTargets) {
  const Problem p = freeProblem(kShift);
  ASSERT_TRUE(p.freeBase());
  EXPECT_EQ(p.model().joint(0).name, "base_x");
  Data<double> data(p.model());
  forwardKinematics(p.model(), data, p.startPosture());
  updateFramePlacements(p.model(), data);
  const Placement<double>& r = data.frame_placements[p.model().frameIndex("r_sole")];
  EXPECT_LT(r.translation.norm(), 1e-12);
  EXPECT_LT((r.rotation - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(p.startPosture()[2], 0.678, 1e-3);  // the pelvis above the sole
  // Torque rows only for actuated joints.
  for (const Row& row : p.rows()) {
    EXPECT_EQ(row.name.find("torque[base_"), std::string::npos) << row.name;
  }
}

TEST(FreeBase, RolesAndTheTransferRampAreZeroAtTouchDownAndOneAtLiftOff) {
  const Problem p = freeProblem(kHandOver);
  const ExtraContact& right = p.contacts()[0];
  const ExtraContact& left = p.contacts()[1];
  EXPECT_LT(right.ramp_row, 0);
  ASSERT_GE(left.ramp_row, 0);
  EXPECT_EQ(p.contactRowNames().back(), "l_sole.transfer");
  for (int i = 0; i < p.numIntervals(); ++i) {
    std::vector<char> active(p.contacts().size(), 0);
    for (const ExtraContact& c : p.contacts()) active[c.index] = c.activeOn(i);
    const auto roles = p.supportRoles(active);
    const auto [ua, ub] = p.intervalParameter(i);
    if (ub <= 0.2) {
      EXPECT_EQ(roles.carrier, 0);
      EXPECT_EQ(roles.arriving, -1);
    } else if (ub <= 0.6) {
      EXPECT_EQ(roles.carrier, 0) << ua;  // the right foot lifts off first: it carries
      EXPECT_EQ(roles.arriving, 1) << ua;
    } else {
      EXPECT_EQ(roles.carrier, 1);
      EXPECT_EQ(roles.arriving, -1);
    }
  }
  const BSpline s = p.contactSpline(p.initialGuess());
  for (double u = 0.0; u <= 1.0; u += 0.01) {
    const double sigma = s.evaluate(u, 0)[left.ramp_row];
    if (u <= 0.2) {
      EXPECT_NEAR(sigma, 0.0, 1e-15) << u;
    }
    if (u >= 0.6) {
      EXPECT_NEAR(sigma, 1.0, 1e-15) << u;
    }
    EXPECT_GE(sigma, -1e-15);
    EXPECT_LE(sigma, 1.0 + 1e-15);
  }
  EXPECT_GT(s.evaluate(0.45, 0)[left.ramp_row], 0.1);
  // From the start: the ramp begins at 1/2 (the split at t = 0 is the free wrench's).
  const Problem q = freeProblem(kShift);
  const BSpline sq = q.contactSpline(q.initialGuess());
  EXPECT_NEAR(sq.evaluate(0.0, 0)[q.contacts()[0].ramp_row], 0.5, 1e-15);
  EXPECT_NEAR(sq.evaluate(0.4, 0)[q.contacts()[0].ramp_row], 1.0, 1e-15);
}

// The supports' wrenches on the robot (envelope times entries of freeBaseDynamics' inputs) with
// the free contacts': in the independent long-double Newton-Euler, the world's wrench on the base
// is 0 (they carry everything) and the torques are the library's; the arriving foot's wrench is
// 0 at touch-down, the lifting foot's at lift-off, and each support's is continuous there.
TEST(FreeBase, SupportsCarryEverythingTheMotionNeeds) {
  for (const char* yaml : {kShift, kHandOver}) {
    const Problem p = freeProblem(yaml);
    const Model& model = p.model();
    const Eigen::VectorXd x = shaken(p, 0.03, 5);
    const BSpline spline = p.spline(x);
    const auto cs = contactSplineOf(p, x);
    const double duration = p.duration(x), mg = model.totalMass() * 9.81;
    Workspace<double> ws(model);
    const auto acting = [&](double t, int interval) {
      const auto in = jointStateAt(spline, duration, t);
      const ContactInputs<double> cin = contactStateAt(p, get(cs), duration, t, interval);
      VectorX<double> tau, tau_dot, tree_tau;
      ContactInputs<double> rows_in;
      freeBaseDynamics(p, in[0], in[1], in[2], in[3], cin, ws, tau, tau_dot, tree_tau, rows_in);
      std::vector<std::array<double, 6>> w(p.contacts().size(), std::array<double, 6>{});
      for (const ExtraContact& c : p.contacts()) {
        if (!cin.active[c.index]) continue;
        for (int e = 0; e < 6; ++e) {
          w[c.index][e] = rows_in.value[c.envelopeRow()] * rows_in.value[c.row + e];
        }
      }
      return std::make_tuple(in, tau, w);
    };
    int checked = 0;
    for (int i = 0; i < p.numIntervals(); ++i) {
      const auto [ua, ub] = p.intervalParameter(i);
      for (double f : {0.0, 0.37, 1.0}) {
        const double t = (ua + f * (ub - ua)) * duration;
        const auto [in, tau, w] = acting(t, i);
        Data<double> data(model);
        forwardKinematics(model, data, in[0]);
        updateFramePlacements(model, data);
        std::vector<sipline::test::ReferenceExternal> ext;
        for (const ExtraContact& c : p.contacts()) {
          if (!c.activeOn(i)) continue;
          sipline::test::ReferenceExternal e;
          e.frame = c.frame;
          for (int k = 0; k < 3; ++k) {
            e.force[k] = w[c.index][k];
            e.moment[k] = w[c.index][k + 3];
          }
          ext.push_back(e);
        }
        const auto ref = sipline::test::referenceRnea(model, in[0], in[1], in[2], ext);
        EXPECT_LT(static_cast<double>(ref.root_force.norm()), 1e-9 * mg) << yaml << " t " << t;
        EXPECT_LT(static_cast<double>(ref.root_moment.norm()), 1e-9 * mg) << yaml << " t " << t;
        for (int j = 6; j < model.nv(); ++j) {
          const double r = static_cast<double>(ref.tau(j));
          EXPECT_NEAR(tau[j], r, 1e-9 * (1.0 + std::abs(r))) << model.joint(j).name << " t " << t;
        }
        ++checked;
      }
    }
    EXPECT_GT(checked, 20);
    // Touch-down, lift-off and the phase changes: each support's wrench from both sides.
    for (const ExtraContact& c : p.contacts()) {
      for (double u : {c.start, c.end}) {
        if (u == 0.0 || u == 1.0) continue;
        const auto sides = [&](double uu) {
          std::vector<int> at = test::intervalsAt(p, uu * duration, duration);
          return at;
        };
        for (int i : sides(u)) {
          const auto [in, tau, w] = acting(u * duration, i);
          if (!c.activeOn(i)) continue;
          for (int e = 0; e < 6; ++e) EXPECT_NEAR(w[c.index][e], 0.0, 1e-9 * mg) << u;
        }
      }
    }
    // Where the carrier changes (the end of a transfer) both sides give every support the same
    // wrench.
    for (int i = 0; i + 1 < p.numIntervals(); ++i) {
      const double u = p.intervalParameter(i).second;
      const auto [in0, tau0, w0] = acting(u * duration, i);
      const auto [in1, tau1, w1] = acting(u * duration, i + 1);
      for (const ExtraContact& c : p.contacts()) {
        if (!c.activeOn(i) || !c.activeOn(i + 1)) continue;
        for (int e = 0; e < 6; ++e) {
          EXPECT_NEAR(w0[c.index][e], w1[c.index][e], 1e-9 * mg) << c.index << " at " << u;
        }
      }
      for (int j = 0; j < model.nv(); ++j) EXPECT_NEAR(tau0[j], tau1[j], 1e-7 * mg) << u;
    }
  }
}

// With torque-change rows the supports' wrenches enter through Dual numbers: the torque rates
// are the central differences of the torques in time, across the transfer.
TEST(FreeBase, TorqueRatesAreTheTimeDerivativesOfTheTorques) {
  const Problem p =
      freeProblem(replaced(kHandOver, "torque_limits: {scale: 1.0}",
                           "torque_limits: {scale: 1.0}\n  torque_change: {max: 1e6}"));
  ASSERT_TRUE(p.needsTorqueDerivative());
  const Eigen::VectorXd x = shaken(p, 0.03, 9);
  test::Sampler sampler(p, x);
  const double duration = p.duration(x);
  std::vector<int> torque, change;
  for (std::size_t r = 0; r < p.rows().size(); ++r) {
    if (p.rows()[r].type == RowType::torque) torque.push_back(static_cast<int>(r));
    if (p.rows()[r].type == RowType::torque_change) change.push_back(static_cast<int>(r));
  }
  ASSERT_EQ(torque.size(), change.size());
  for (double u : {0.1, 0.33, 0.45, 0.58, 0.8}) {
    const double t = u * duration, h = 1e-5;
    const std::vector<double> rate = sampler.at(t).rows;
    const std::vector<double> plus = sampler.at(t + h).rows, minus = sampler.at(t - h).rows;
    for (std::size_t k = 0; k < torque.size(); ++k) {
      const Row& cr = p.rows()[change[k]];
      const double fd = (plus[torque[k]] - minus[torque[k]]) / (2 * h);
      const double got = rate[change[k]];
      EXPECT_NEAR(got, fd, 1e-4 * (1.0 + std::abs(fd))) << cr.name << " at " << u;
    }
  }
}

// Containment: every row's rigorous Taylor enclosure (each built order) holds its dense double
// samples on every interval where it is evaluated.
TEST(FreeBase, TaylorEnclosuresContainDenseSamples) {
  for (const char* yaml : {kShift, kHandOver}) {
    const Problem p = freeProblem(yaml);
    const Eigen::VectorXd x = shaken(p, 0.03, 3);
    const double duration = p.duration(x);
    test::Sampler sampler(p, x);
    const int per_interval = std::max(20, test::kDenseSamples / 10 / p.numIntervals());
    for (int order : builtTaylorOrders()) {
      EvaluateOptions o;
      o.taylor_order = order;
      o.remainder = RemainderMode::rigorous;
      const Evaluation ev = evaluate(p, x, o);
      for (int i = 0; i < p.numIntervals(); ++i) {
        const auto [ua, ub] = p.intervalParameter(i);
        for (int k = 0; k <= per_interval; ++k) {
          const double u = ua + (ub - ua) * k / per_interval;
          const std::vector<double>& v = sampler.at(u * duration, i).rows;
          for (std::size_t r = 0; r < p.rows().size(); ++r) {
            if (!p.rowActive(static_cast<int>(r), i)) continue;
            const Interval& enc = ev.enclosures[static_cast<std::size_t>(i)][r];
            ASSERT_TRUE(v[r] >= enc.lower() && v[r] <= enc.upper())
                << p.rows()[r].name << " order " << order << " interval " << i << " u " << u << ": "
                << v[r] << " outside [" << enc.lower() << ", " << enc.upper() << "]";
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace sipline::sip
