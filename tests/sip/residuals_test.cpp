// The optimiser's residual blocks (sip/residuals.hpp):
//  - Jacobians (Jets through the templated dynamics) against central finite differences on
//    random X, for interval blocks (orders 5 and 10, every row kind, both objectives, tied and
//    fixed columns), instant blocks, grid blocks and velocity / acceleration limit blocks;
//  - values against the quantities they stand for: the Bernstein coefficients of an interval
//    block bound the row at the interpolation nodes and track the rigorous enclosure, the
//    objective rows integrate the squared integrand (Simpson cross-check), the derivative
//    limit rows are the certificate's control-point hulls.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <sstream>

#include "test_support.hpp"

namespace sipline::sip {
namespace {

using test::dataProblem;
using test::dataSpec;

// A random decision vector: free columns at the start posture plus uniform noise of
// +-amplitude (clamped to the position limits), T uniform in the duration bounds.
Eigen::VectorXd randomX(const Problem& p, double amplitude, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd x = p.initialGuess();
  const Eigen::VectorXd lo = p.lowerBounds(), hi = p.upperBounds();
  for (int i = 0; i + 1 < x.size(); ++i) x[i] = std::clamp(x[i] + amplitude * u(rng), lo[i], hi[i]);
  const double tmin = p.spec().duration.min, tmax = p.spec().duration.max;
  x[x.size() - 1] = tmin + (tmax - tmin) * 0.5 * (1.0 + u(rng));
  return x;
}

std::vector<const double*> paramsOf(const Problem& p, const ResidualBlock& block,
                                    const Eigen::VectorXd& x) {
  std::vector<const double*> params;
  for (int b : block.blocks()) params.push_back(x.data() + p.blockOffset(b));
  return params;
}

Eigen::VectorXd valuesAt(const Problem& p, const ResidualBlock& block, const Eigen::VectorXd& x) {
  Eigen::VectorXd v(block.numRows());
  EXPECT_TRUE(block.evaluate(paramsOf(p, block, x), v.data(), nullptr));
  return v;
}

// Jacobian of `block` at x by its own evaluate() (dense: rows x numParameters(), zero outside
// the blocks it uses), and its values.
Eigen::MatrixXd analyticJacobian(const Problem& p, const ResidualBlock& block,
                                 const Eigen::VectorXd& x, Eigen::VectorXd* values) {
  const int rows = block.numRows();
  std::vector<std::vector<double>> storage;
  std::vector<double*> jac;
  for (int b : block.blocks()) {
    storage.emplace_back(static_cast<std::size_t>(rows * p.blockSizes()[b]), std::nan(""));
    jac.push_back(storage.back().data());
  }
  values->resize(rows);
  EXPECT_TRUE(block.evaluate(paramsOf(p, block, x), values->data(), &jac));
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(rows, p.numParameters());
  for (std::size_t k = 0; k < block.blocks().size(); ++k) {
    const int b = block.blocks()[k], bs = p.blockSizes()[b];
    for (int r = 0; r < rows; ++r) {
      for (int e = 0; e < bs; ++e)
        J(r, p.blockOffset(b) + e) = storage[k][static_cast<std::size_t>(r * bs + e)];
    }
  }
  return J;
}

// Compares the block's Jacobian with central differences in every parameter it uses:
// |J - J_fd| <= rtol * max(|J|, 1e-3 * (largest |J| of the row)) + noise entry-wise, noise =
// 1e-8 max(1, |value|) the difference quotient's own rounding (~1e-11 |value| / h). Also checks
// that the values with and without Jacobians agree and that the blocks' list is sorted, T last.
void expectJacobianMatchesFiniteDifferences(const Problem& p, const ResidualBlock& block,
                                            const Eigen::VectorXd& x, double rtol = 1e-5) {
  const auto& used = block.blocks();
  ASSERT_FALSE(used.empty());
  EXPECT_TRUE(std::is_sorted(used.begin(), used.end()));
  EXPECT_EQ(used.back(), p.durationBlock());
  Eigen::VectorXd v;
  const Eigen::MatrixXd J = analyticJacobian(p, block, x, &v);
  ASSERT_TRUE(J.allFinite()) << "a Jacobian entry was not written";
  const Eigen::VectorXd v_plain = valuesAt(p, block, x);
  for (int r = 0; r < block.numRows(); ++r) {
    EXPECT_NEAR(v[r], v_plain[r], 1e-12 * std::max(1.0, std::fabs(v[r]))) << describeRow(block, r);
  }
  Eigen::MatrixXd fd = Eigen::MatrixXd::Zero(block.numRows(), p.numParameters());
  for (int b : used) {
    for (int e = 0; e < p.blockSizes()[b]; ++e) {
      const int i = p.blockOffset(b) + e;
      // Five-point stencil: truncation O(h^4), so h can be large next to the values' rounding
      // noise (the dynamics and the order-10 interpolation leave up to ~1e-11 relative).
      const double h = 1e-3 * std::max(1.0, std::fabs(x[i]));
      const auto at = [&](double d) {
        Eigen::VectorXd xd = x;
        xd[i] += d;
        return valuesAt(p, block, xd);
      };
      fd.col(i) = (at(-2 * h) - 8.0 * at(-h) + 8.0 * at(h) - at(2 * h)) / (12.0 * h);
    }
  }
  int bad = 0;
  std::ostringstream first;
  for (int r = 0; r < block.numRows(); ++r) {
    const double row_mag = J.row(r).cwiseAbs().maxCoeff();
    const double noise = 1e-8 * std::max(1.0, std::fabs(v[r]));
    for (int i = 0; i < p.numParameters(); ++i) {
      const double err = std::fabs(J(r, i) - fd(r, i));
      if (err > rtol * std::max(std::fabs(J(r, i)), 1e-3 * row_mag) + noise) {
        if (bad++ < 5) {
          first << "\n  " << describeRow(block, r) << " d/dx[" << i << "]: jet " << J(r, i)
                << " fd " << fd(r, i);
        }
      }
    }
  }
  EXPECT_EQ(bad, 0) << bad << " Jacobian entries differ from central differences:" << first.str();
}

// Intervals to differentiate: first (fixed start columns), middle, last (end columns).
std::vector<int> someIntervals(const Problem& p) {
  if (test::kSanitized) return {p.numIntervals() / 2};
  return {0, p.numIntervals() / 2, p.numIntervals() - 1};
}

TEST(Residuals, KickIntervalJacobiansMatchFiniteDifferences) {
  // Every row kind (torque, torque change, contact, held pose, frame box) and the torque-change
  // objective; T enters every row.
  const Problem p = dataProblem("kick_continuous.yaml");
  const Eigen::VectorXd x = randomX(p, 0.15, 1u);
  auto tight = std::make_shared<Tightening>();
  tight->remainder = rowRemainders(p, x, 5, 2);
  tight->safety = 2e-3;
  tight->objective_scale = 1e-3;
  for (int order : test::kSanitized ? std::vector<int>{5} : std::vector<int>{5, 10}) {
    ResidualOptions o;
    o.taylor_order = order;
    for (int i : someIntervals(p)) {
      SCOPED_TRACE("order " + std::to_string(order) + " interval " + std::to_string(i));
      const auto block = makeIntervalResidual(p, i, o, order == 5 ? tight : nullptr);
      EXPECT_EQ(block->blocks(), p.intervalBlocks(i));
      expectJacobianMatchesFiniteDifferences(p, *block, x);
    }
  }
}

TEST(Residuals, TiedAndFixedColumnsJacobiansMatchFiniteDifferences) {
  // Start posture free (columns 0-2 one block, the end tied to it), a free end block, a fixed
  // end posture different from the start: each column structure of problem.hpp.
  std::vector<std::pair<std::string, ProblemSpec>> specs;
  {
    ProblemSpec s = dataSpec("arm7_reach.yaml");
    s.boundary.fix_start_posture = false;
    s.boundary.end_at_start_posture = true;
    specs.emplace_back("arm7, free start tied to the end", s);
  }
  specs.emplace_back("arm7, free end block (torque_squared objective)",
                     dataSpec("arm7_reach.yaml"));
  specs.emplace_back("planar, fixed end posture", dataSpec("planar_swing.yaml"));
  for (const auto& [label, spec] : specs) {
    SCOPED_TRACE(label);
    const Problem p(spec);
    const Eigen::VectorXd x = randomX(p, 0.3, 2u);
    for (int i : {0, p.numIntervals() - 1}) {
      SCOPED_TRACE("interval " + std::to_string(i));
      ResidualOptions o;
      o.taylor_order = 10;
      expectJacobianMatchesFiniteDifferences(p, *makeIntervalResidual(p, i, o, nullptr), x);
    }
    for (const auto& b : makeInstantResiduals(p, 1e-4))
      expectJacobianMatchesFiniteDifferences(p, *b, x);
    for (const auto& b : makeDerivativeLimitResiduals(p, 1e-3))
      expectJacobianMatchesFiniteDifferences(p, *b, x);
  }
}

TEST(Residuals, InstantJacobiansMatchFiniteDifferences) {
  // The kick's foot velocity at T / 2 (examples/kick.yaml) and the planar tip position at T.
  for (const std::string& file :
       {test::examplePath("kick.yaml"), test::dataPath("planar_reach.yaml")}) {
    SCOPED_TRACE(file);
    const Problem p = Problem::load(file);
    const Eigen::VectorXd x = randomX(p, 0.2, 3u);
    const auto blocks = makeInstantResiduals(p, 1e-4);
    ASSERT_EQ(blocks.size(), 1u);  // one instant (alpha) each
    EXPECT_EQ(blocks[0]->numRows(), 2 * static_cast<int>(p.instantRows().size()));
    for (int r = 0; r < blocks[0]->numRows(); ++r)
      EXPECT_EQ(blocks[0]->kind(r), RowKind::inequality);
    expectJacobianMatchesFiniteDifferences(p, *blocks[0], x);
  }
}

// at_instants.tolerance is documented as |value - target| <= tolerance: the optimiser's rows are
// that range, less twice the solver's constraint tolerance c, so a value off its target by less is
// feasible (both sides <= 0, no penalty), and one off by more violates exactly one side.
TEST(Residuals, InstantRowsAreRangesOfTheirTolerance) {
  const Problem base = Problem::load(test::examplePath("kick.yaml"));
  const Eigen::VectorXd x = randomX(base, 0.2, 3u);
  ASSERT_EQ(base.instantRows().size(), 1u);
  const InstantRow& ir = base.instantRows()[0];
  const double c = 1e-5;
  const auto rows = [&](const Problem& p) {
    const auto blocks = makeInstantResiduals(p, c);
    EXPECT_EQ(blocks[0]->numRows(), 2);
    std::vector<const double*> params;
    for (int b : blocks[0]->blocks()) params.push_back(x.data() + p.blockOffset(b));
    std::vector<double> v(static_cast<std::size_t>(blocks[0]->numRows()));
    EXPECT_TRUE(blocks[0]->evaluate(params, v.data(), nullptr));
    return v;
  };
  const auto withTarget = [&](double target) {
    ProblemSpec spec = base.spec();
    InstantSpec& in = spec.constraints.at_instants.at(0);
    (ir.type == InstantType::position ? *in.position : *in.velocity)[ir.component] = target;
    return Problem(spec);
  };
  const auto scaleOf = [](double target) { return 1.0 / std::max(std::fabs(target), 0.1); };
  const auto halfWidth = [&](double target) { return ir.tolerance - 2.0 * c / scaleOf(target); };
  // The value the row has at x, from the upper side with the file's target.
  const std::vector<double> v0 = rows(base);
  const double value = v0[0] / scaleOf(ir.target) + ir.target + halfWidth(ir.target);
  EXPECT_NEAR(v0[1], ((ir.target - halfWidth(ir.target)) - value) * scaleOf(ir.target), 1e-12);
  // A target half a tolerance away from the value: inside the range, both sides inactive (an
  // equality would have been violated by 0.5 tolerance).
  for (double off : {0.5, -0.5}) {
    const auto inside = rows(withTarget(value + off * ir.tolerance));
    EXPECT_LE(inside[0], 0.0) << off;
    EXPECT_LE(inside[1], 0.0) << off;
  }
  // Off by twice the tolerance: the upper side is violated by the excess over the half-width.
  const double far = value - 2.0 * ir.tolerance;
  const auto outside = rows(withTarget(far));
  EXPECT_NEAR(outside[0], (2.0 * ir.tolerance - halfWidth(far)) * scaleOf(far), 1e-9);
  EXPECT_LT(outside[1], 0.0);
}

TEST(Residuals, GridJacobiansMatchFiniteDifferences) {
  const Problem p = dataProblem("arm7_reach.yaml");
  const Eigen::VectorXd x = randomX(p, 0.3, 4u);
  auto state = std::make_shared<Tightening>();
  state->objective_scale = 0.01;
  const auto blocks = makeGridResiduals(p, 7, state);
  ASSERT_EQ(blocks.size(), 7u);
  for (std::size_t k : {std::size_t{0}, std::size_t{3}, std::size_t{6}}) {
    SCOPED_TRACE("grid instant " + std::to_string(k));
    expectJacobianMatchesFiniteDifferences(p, *blocks[k], x);
  }
}

TEST(Residuals, DerivativeLimitJacobiansMatchFiniteDifferences) {
  const Problem p = dataProblem("planar_reach.yaml");
  const Eigen::VectorXd x = randomX(p, 1.0, 5u);
  const auto blocks = makeDerivativeLimitResiduals(p, 0.0);
  int vel = 0, acc = 0;
  for (const auto& b : blocks) {
    const std::string label = describeRow(*b, 0);
    vel += label.rfind("velocity", 0) == 0;
    acc += label.rfind("acceleration", 0) == 0;
    EXPECT_EQ(b->numRows(), 2 * p.numJoints());
    expectJacobianMatchesFiniteDifferences(p, *b, x);
  }
  EXPECT_GT(vel, 0);
  EXPECT_GT(acc, 0);
}

TEST(Residuals, DerivativeLimitRowsAreTheCertificateHulls) {
  // max over the velocity blocks of (row + 1) * limit is the largest |derivative control
  // point| / T — the certificate's velocity enclosure; same for acceleration.
  const Problem p = dataProblem("planar_reach.yaml");
  const Eigen::VectorXd x = randomX(p, 1.0, 6u);
  const Certificate c = certify(p, x, test::certifyOn(p, 1));
  for (int j = 0; j < p.numJoints(); ++j) {
    const std::string joint = p.model().joints()[j].name;
    for (const char* what : {"velocity", "acceleration"}) {
      const double limit =
          std::string(what) == "velocity" ? p.velocityLimits()[j] : p.accelerationLimits()[j];
      double most = -HUGE_VAL;
      for (const auto& b : makeDerivativeLimitResiduals(p, 0.0)) {
        if (describeRow(*b, 0).rfind(what, 0) != 0) continue;
        const Eigen::VectorXd v = valuesAt(p, *b, x);
        most = std::max({most, (v[2 * j] + 1.0) * limit, (v[2 * j + 1] + 1.0) * limit});
      }
      const CertificateEntry* e = nullptr;
      for (const auto& en : c.entries) {
        if (en.constraint == std::string(what) + "[" + joint + "]") e = &en;
      }
      ASSERT_NE(e, nullptr) << what << " " << joint;
      EXPECT_NEAR(most, std::max(-e->enclosure.lower(), e->enclosure.upper()), 1e-9 * limit)
          << what << " " << joint;
    }
  }
}

TEST(Residuals, EveryFiniteVelocityLimitHasRows) {
  // A robot with one unlimited joint (URDF velocity 0): the other joints' velocity limits must
  // still reach the optimiser, as the certificate checks them.
  ProblemSpec spec = dataSpec("planar_reach.yaml");
  spec.robot.urdf = test::dataPath("planar_2link_joint2_unlimited.urdf");
  const Problem p(spec);
  ASSERT_TRUE(std::isfinite(p.velocityLimits()[0]));
  ASSERT_FALSE(std::isfinite(p.velocityLimits()[1]));
  const Certificate c = certify(p, p.initialGuess(), test::certifyOn(p, 1));
  bool certified_joint1 = false;
  for (const auto& e : c.entries)
    certified_joint1 = certified_joint1 || e.constraint == "velocity[joint1]";
  ASSERT_TRUE(certified_joint1);
  int rows = 0;
  for (const auto& b : makeDerivativeLimitResiduals(p, 0.0)) {
    for (int r = 0; r < b->numRows(); ++r)
      rows += describeRow(*b, r).rfind("velocity[joint1]", 0) == 0;
  }
  EXPECT_GT(rows, 0) << "joint1's velocity limit is certified but never given to the optimiser";
}

// The hull [min b, max b] of each row's Bernstein coefficients b on an interval block, recovered
// from its hi / lo sides (scale (b - hi), scale (lo - b)), for the rows evaluated on `interval`
// (every row when it is -1); `end` is the index after the last row side.
struct BernsteinHulls {
  std::vector<double> lo, hi;
  int end = 0;
};
BernsteinHulls bernsteinHulls(const Problem& p, const Eigen::VectorXd& v, int order,
                              int interval = -1) {
  BernsteinHulls h{std::vector<double>(p.rows().size(), HUGE_VAL),
                   std::vector<double>(p.rows().size(), -HUGE_VAL), 0};
  int& k = h.end;
  for (std::size_t r = 0; r < p.rows().size(); ++r) {
    if (interval >= 0 && !p.rowActive(static_cast<int>(r), interval)) continue;
    const Row& row = p.rows()[r];
    for (int c = 0; c <= order; ++c) {
      for (const bool upper : {true, false}) {
        if (!std::isfinite(upper ? row.hi : row.lo)) continue;
        const double b = upper ? v[k++] / row.scale + row.hi : row.lo - v[k++] / row.scale;
        h.lo[r] = std::min(h.lo[r], b);
        h.hi[r] = std::max(h.hi[r], b);
      }
    }
  }
  return h;
}

TEST(Residuals, IntervalRowsTrackTheRowAndItsRigorousEnclosure) {
  // Without tightening, row k of an interval block is scale (b_i - hi) or scale (lo - b_i), b_i
  // the Bernstein coefficients of the optimiser's polynomial of the row. Their hull contains the
  // row's true value at the interval's Chebyshev nodes (the polynomial interpolates there) and
  // is close to the rigorous order-10 enclosure.
  const Problem p = dataProblem("kick_continuous.yaml");
  const Eigen::VectorXd x = randomX(p, 0.05, 7u);
  EvaluateOptions eo;
  const Evaluation ev = evaluate(p, x, eo);
  ResidualOptions o;
  o.taylor_order = 10;
  test::Sampler s(p, x);
  const double T = p.duration(x);
  double worst = 0.0;
  for (int i : someIntervals(p)) {
    const auto block = makeIntervalResidual(p, i, o, nullptr);
    const Eigen::VectorXd v = valuesAt(p, *block, x);
    const BernsteinHulls h = bernsteinHulls(p, v, o.taylor_order);
    const std::vector<double>&bmin = h.lo, &bmax = h.hi;
    const int k = h.end;
    for (int j = 0; j < k; ++j) EXPECT_EQ(block->kind(j), RowKind::inequality);
    ASSERT_EQ(block->kind(k), RowKind::objective);
    const auto [ua, ub] = p.intervalParameter(i);
    for (int node = 0; node <= o.taylor_order; ++node) {
      const double sk =
          std::cos((2.0 * node + 1.0) * std::numbers::pi / (2.0 * (o.taylor_order + 1)));
      const auto& ex = s.at((0.5 * (ua + ub) + 0.5 * (ub - ua) * sk) * T);
      for (std::size_t r = 0; r < p.rows().size(); ++r) {
        const double unit = 1.0 / p.rows()[r].scale;
        EXPECT_GE(ex.rows[r], bmin[r] - 1e-9 * unit) << p.rows()[r].name << " node " << node;
        EXPECT_LE(ex.rows[r], bmax[r] + 1e-9 * unit) << p.rows()[r].name << " node " << node;
      }
    }
    for (std::size_t r = 0; r < p.rows().size(); ++r) {
      const Interval& e = ev.enclosures[i][r];
      worst =
          std::max(worst, std::max(std::fabs(bmax[r] - e.upper()), std::fabs(bmin[r] - e.lower())) *
                              p.rows()[r].scale);
    }
  }
  EXPECT_LT(worst, 1e-3) << "the optimiser's Bernstein hull strays from the rigorous enclosure";
}

TEST(Residuals, ObjectiveRowsIntegrateTheSquaredIntegrand) {
  // sum over intervals of |r_objective|^2 / 2 (objective scale 1) = w * int sum_j e_j(t)^2 dt,
  // against composite Simpson on dense samples of the integrand; for both objective types.
  for (const char* name : {"kick_continuous.yaml", "arm7_reach.yaml"}) {
    SCOPED_TRACE(name);
    const Problem p = dataProblem(name);
    const Eigen::VectorXd x = test::wobbleMotion(p, 0.05, 1.2, 9u);
    for (int order : {5, 10}) {
      ResidualOptions o;
      o.taylor_order = order;
      double sum = 0.0;
      for (int i = 0; i < p.numIntervals(); ++i) {
        const auto block = makeIntervalResidual(p, i, o, nullptr);
        const Eigen::VectorXd v = valuesAt(p, *block, x);
        for (int r = 0; r < block->numRows(); ++r) {
          if (block->kind(r) == RowKind::objective) sum += 0.5 * v[r] * v[r];
        }
      }
      const double simpson = test::simpsonObjective(p, x);
      EXPECT_NEAR(sum, simpson, (order == 10 ? 1e-6 : 1e-2) * simpson) << "order " << order;
      // ... and evaluate() reports the same integral, up to the order's truncation.
      EvaluateOptions eo;
      eo.taylor_order = order;
      eo.remainder = RemainderMode::none;
      EXPECT_NEAR(evaluate(p, x, eo).objective, sum, (order == 10 ? 1e-6 : 1e-2) * sum)
          << "order " << order;
    }
  }
}

TEST(Residuals, ClearanceRowJacobiansMatchFiniteDifferences) {
  // The collision pairs of every kind (sphere pairs, plane, obstacle sphere, capsule line) on the
  // planar arm: the interval rows (Bernstein coefficients) and grid rows.
  const Problem p = dataProblem("planar_collide.yaml");
  const Eigen::VectorXd x = randomX(p, 0.3, 5u);
  for (int i : someIntervals(p)) {
    SCOPED_TRACE("interval " + std::to_string(i));
    ResidualOptions o;
    o.taylor_order = 10;
    expectJacobianMatchesFiniteDifferences(p, *makeIntervalResidual(p, i, o, nullptr), x);
  }
  auto state = std::make_shared<Tightening>();
  state->objective_scale = 0.01;
  const auto blocks = makeGridResiduals(p, 5, state);
  for (std::size_t k : {std::size_t{1}, std::size_t{2}, std::size_t{3}}) {
    SCOPED_TRACE("grid instant " + std::to_string(k));
    expectJacobianMatchesFiniteDifferences(p, *blocks[k], x);
  }
}

TEST(Residuals, ContactWrenchJacobiansMatchFiniteDifferences) {
  // Double support (left sole) and a hand from u = 0.5 on (docs/method.md, section 7): the
  // wrench points enter the root rows, the torques, their rates and the contact rows, on the
  // intervals of each contact's phase, and the contact-wrench objective term; interval blocks
  // before and inside the hand's window, and grid instants.
  const std::string yaml = R"(robot: {urdf: hrp2_like.urdf, root: r_sole}
constraints:
  contact: {frame: r_sole}
  torque_change: {joints: [RLEG_JOINT3, LLEG_JOINT3, LARM_JOINT2], max: 1.0e4}
objective: {type: torque_change_squared, joints: [RLEG_JOINT4, LARM_JOINT3],
            contact_wrench_weight: 5.0}
contacts:
  - frame: l_sole
    window: [0, 1]
    target: window_start
    planar: {polygon: [[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]]}
  - frame: l_hand
    window: [0.5, 1]
    target: {position: [0.3, 0.2, 0.8]}
    point: {mu: 0.4}
)";
  const Problem p(parseProblem(yaml, "c.yaml", SIPLINE_SIP_TEST_MODELS));
  const Eigen::VectorXd x = randomX(p, 0.15, 6u);
  for (int i : test::kSanitized ? std::vector<int>{6} : std::vector<int>{2, 6}) {
    SCOPED_TRACE("interval " + std::to_string(i));
    ResidualOptions o;
    o.taylor_order = 5;
    const auto block = makeIntervalResidual(p, i, o, nullptr);
    EXPECT_EQ(block->blocks(), p.intervalBlocks(i));
    expectJacobianMatchesFiniteDifferences(p, *block, x);
  }
  auto state = std::make_shared<Tightening>();
  state->objective_scale = 0.01;
  const auto blocks = makeGridResiduals(p, 11, state);
  for (std::size_t k : {std::size_t{3}, std::size_t{7}}) {
    SCOPED_TRACE("grid instant " + std::to_string(k));
    expectJacobianMatchesFiniteDifferences(p, *blocks[k], x);
  }
}

TEST(Residuals, FreeBaseBlocksTrackTheSupportsAndTheirJacobiansMatchFiniteDifferences) {
  // A free base (docs/method.md, section 7, "A free base"): the right foot hands the load over
  // to the left between 0.2 and 0.6 through the left's transfer ramp. The optimiser's blocks
  // (Jets) read the ramp as the certificate does: their Bernstein hull holds the rows' samples
  // at the Chebyshev nodes, before, during and after the transfer; and their Jacobians, through
  // the supports' derived wrenches and the torque rates, match central differences.
  const std::string yaml = R"(robot: {urdf: hrp2_like.urdf, free_base: BODY}
spline: {order: 5, control_points: 14}
duration: {min: 1.0, max: 4.0, initial: 2.0}
boundary:
  end_at_start_posture: false
  start_posture: {RLEG_JOINT2: -0.3, RLEG_JOINT3: 0.6, RLEG_JOINT4: -0.3, LLEG_JOINT2: -0.3, LLEG_JOINT3: 0.6, LLEG_JOINT4: -0.3}
constraints:
  torque_limits: {scale: 1.0}
  torque_change: {joints: [RLEG_JOINT3, LLEG_JOINT3], max: 1.0e4}
objective: {type: torque_change_squared, contact_wrench_weight: 5.0}
contacts:
  - {frame: r_sole, window: [0, 0.6], target: window_start, support: true, planar: &s {polygon: [[-0.08, -0.06], [0.12, -0.06], [0.12, 0.06], [-0.08, 0.06]]}, min_normal_force: 10}
  - {frame: l_sole, window: [0.2, 1], target: {position: [0, 0.12, 0], rpy: [0, 0, 0]}, support: true, planar: *s, min_normal_force: 10}
)";
  const Problem p(parseProblem(yaml, "f.yaml", SIPLINE_SIP_TEST_MODELS));
  const Eigen::VectorXd x = randomX(p, 0.03, 4u);
  test::Sampler s(p, x);
  const double T = p.duration(x);
  ResidualOptions o;
  o.taylor_order = 5;
  for (int i : {1, 4, 8}) {  // single support, transfer, single support on the left
    SCOPED_TRACE("interval " + std::to_string(i));
    const auto block = makeIntervalResidual(p, i, o, nullptr);
    const Eigen::VectorXd v = valuesAt(p, *block, x);
    const BernsteinHulls h = bernsteinHulls(p, v, o.taylor_order, i);
    const std::vector<double>&bmin = h.lo, &bmax = h.hi;
    const auto [ua, ub] = p.intervalParameter(i);
    int checked = 0;
    for (int node = 0; node <= o.taylor_order; ++node) {
      const double sk =
          std::cos((2.0 * node + 1.0) * std::numbers::pi / (2.0 * (o.taylor_order + 1)));
      const auto& ex = s.at((0.5 * (ua + ub) + 0.5 * (ub - ua) * sk) * T, i);
      for (std::size_t r = 0; r < p.rows().size(); ++r) {
        if (!std::isfinite(bmin[r])) continue;
        const double unit = 1.0 / p.rows()[r].scale;
        EXPECT_GE(ex.rows[r], bmin[r] - 1e-9 * unit) << p.rows()[r].name << " node " << node;
        EXPECT_LE(ex.rows[r], bmax[r] + 1e-9 * unit) << p.rows()[r].name << " node " << node;
        ++checked;
      }
    }
    EXPECT_GT(checked, 100);
    if (!test::kSanitized || i == 4) expectJacobianMatchesFiniteDifferences(p, *block, x);
  }
  auto state = std::make_shared<Tightening>();
  state->objective_scale = 0.01;
  const auto blocks = makeGridResiduals(p, 11, state);
  SCOPED_TRACE("grid instant 3");
  expectJacobianMatchesFiniteDifferences(p, *blocks[3], x);
}

}  // namespace
}  // namespace sipline::sip
