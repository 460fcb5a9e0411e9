// The interval block with analytic Jacobians (sip/src/solve/analytic_blocks.hpp) against
// the optimiser's Jet block (makeIntervalResidual): the same values and the same Jacobian, to
// 1e-9 relative to each row's largest entry (both are exact derivatives of the same function up
// to rounding: the Jets carry it through rnea, the analytic block through rneaDerivatives and
// double matrix products), on every interval of problems with every row kind, both objectives,
// trees rooted at a sole, a fixed-base arm, a gripper with mimic joints (their own-torque rows),
// tied and fixed columns.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "evaluate/remainders.hpp"
#include "problem/unfinished_contacts.hpp"
#include "solve/analytic_blocks.hpp"
#include "test_support.hpp"

namespace sipline::sip {
namespace {

using test::dataProblem;
using test::dataSpec;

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

struct Evaluated {
  Eigen::VectorXd values;
  std::vector<Eigen::MatrixXd> jacobians;  // per parameter block, rows x block size
};

Evaluated evaluateBlock(const Problem& p, const ResidualBlock& block, const Eigen::VectorXd& x) {
  std::vector<const double*> params;
  Evaluated e;
  e.values.resize(block.numRows());
  std::vector<double*> jac;
  for (int b : block.blocks()) {
    params.push_back(x.data() + p.blockOffset(b));
    e.jacobians.emplace_back(block.numRows(), p.blockSizes()[b]);
  }
  // Row-major buffers, as Ceres passes them.
  std::vector<std::vector<double>> buffers;
  for (const Eigen::MatrixXd& m : e.jacobians) {
    buffers.emplace_back(static_cast<std::size_t>(m.size()), 0.0);
  }
  for (auto& buf : buffers) jac.push_back(buf.data());
  EXPECT_TRUE(block.evaluate(params, e.values.data(), &jac));
  for (std::size_t k = 0; k < buffers.size(); ++k) {
    Eigen::MatrixXd& m = e.jacobians[k];
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
      for (Eigen::Index c = 0; c < m.cols(); ++c) {
        m(r, c) = buffers[k][static_cast<std::size_t>(r * m.cols() + c)];
      }
    }
  }
  // Values alone (no Jacobians) are the same as with them.
  Eigen::VectorXd alone(block.numRows());
  EXPECT_TRUE(block.evaluate(params, alone.data(), nullptr));
  EXPECT_EQ(alone, e.values);
  return e;
}

void expectSameBlock(const Problem& p, const ResidualBlock& jet, const ResidualBlock& analytic,
                     const Eigen::VectorXd& x) {
  ASSERT_EQ(jet.numRows(), analytic.numRows());
  ASSERT_EQ(jet.blocks(), analytic.blocks());
  for (int r = 0; r < jet.numRows(); ++r) {
    ASSERT_EQ(jet.kind(r), analytic.kind(r));
    ASSERT_EQ(jet.label(r), analytic.label(r));  // the plan's worst-row report is the same
  }
  const Evaluated a = evaluateBlock(p, jet, x), b = evaluateBlock(p, analytic, x);
  for (int r = 0; r < jet.numRows(); ++r) {
    EXPECT_NEAR(b.values(r), a.values(r), 1e-9 * std::max(1.0, std::abs(a.values(r))))
        << jet.label(r);
    double scale = 1.0, err = 0.0;
    for (std::size_t k = 0; k < a.jacobians.size(); ++k) {
      scale = std::max(scale, a.jacobians[k].row(r).cwiseAbs().maxCoeff());
      err = std::max(err, (a.jacobians[k].row(r) - b.jacobians[k].row(r)).cwiseAbs().maxCoeff());
    }
    EXPECT_LE(err, 1e-9 * scale) << jet.label(r) << ": scale " << scale;
  }
}

TEST(AnalyticJacobian, KickIntervalBlocksMatchJets) {
  // Every row kind (torque, torque change, contact, held pose, frame box), the torque-change
  // objective, remainders and safety margins; T enters every row.
  const Problem p = dataProblem("kick_continuous.yaml");
  const Eigen::VectorXd x = randomX(p, 0.15, 1u);
  auto tight = std::make_shared<Tightening>();
  tight->remainder = rowRemainders(p, x, 5, 2);
  tight->safety = 2e-3;
  tight->objective_scale = 1e-3;
  for (int order : test::kSanitized ? std::vector<int>{5} : std::vector<int>{5, 10}) {
    ResidualOptions o;
    o.taylor_order = order;
    for (int i = 0; i < p.numIntervals(); ++i) {
      SCOPED_TRACE("order " + std::to_string(order) + " interval " + std::to_string(i));
      const auto jet = makeIntervalResidual(p, i, o, tight);
      const auto analytic = makeAnalyticIntervalResidual(p, i, o, tight);
      expectSameBlock(p, *jet, *analytic, x);
    }
  }
}

TEST(AnalyticJacobian, TiedFixedColumnsAndTorqueObjectiveMatchJets) {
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
  specs.emplace_back("humanoid lift", dataSpec("humanoid_lift.yaml"));
  specs.emplace_back("gripper with mimic joints (own-torque rows)", dataSpec("gripper_close.yaml"));
  for (const auto& [label, spec] : specs) {
    SCOPED_TRACE(label);
    const Problem p(spec);
    const Eigen::VectorXd x = randomX(p, 0.3, 2u);
    ResidualOptions o;
    o.taylor_order = 10;
    for (int i : {0, p.numIntervals() / 2, p.numIntervals() - 1}) {
      SCOPED_TRACE("interval " + std::to_string(i));
      expectSameBlock(p, *makeIntervalResidual(p, i, o, nullptr),
                      *makeAnalyticIntervalResidual(p, i, o, nullptr), x);
    }
  }
}

// Rows the analytic block does not differentiate yet are refused when the block is made, naming
// one.
TEST(AnalyticJacobian, AutomaticModeIsAnalyticWhereEveryRowHasOneAndJetsElsewhere) {
  // The kick's rows all have analytic Jacobians: auto builds the analytic block (its values and
  // Jacobian are the analytic block's to the last bit); planar_collide has clearance rows: auto
  // builds the Jet block, and analytic is refused naming the row.
  const Problem kick = dataProblem("kick_continuous.yaml");
  const Eigen::VectorXd x = randomX(kick, 0.1, 3u);
  ResidualOptions o;
  o.taylor_order = 5;
  for (int i = 0; i < kick.numIntervals(); ++i) {
    EXPECT_EQ(analyticJacobianSupport(kick, i), "");
    o.jacobian = JacobianMode::automatic;
    const Evaluated a = evaluateBlock(kick, *makeIntervalResidual(kick, i, o, nullptr), x);
    o.jacobian = JacobianMode::analytic;
    const Evaluated b = evaluateBlock(kick, *makeIntervalResidual(kick, i, o, nullptr), x);
    o.jacobian = JacobianMode::jet;
    const Evaluated c = evaluateBlock(kick, *makeIntervalResidual(kick, i, o, nullptr), x);
    EXPECT_EQ(a.values, b.values);
    double jet_vs_analytic = 0.0;
    for (std::size_t k = 0; k < a.jacobians.size(); ++k) {
      EXPECT_EQ(a.jacobians[k], b.jacobians[k]) << "interval " << i << " block " << k;
      jet_vs_analytic =
          std::max(jet_vs_analytic, (c.jacobians[k] - b.jacobians[k]).cwiseAbs().maxCoeff());
    }
    // The two paths round differently: the comparison above tells them apart.
    EXPECT_GT(jet_vs_analytic, 0.0) << "interval " << i;
  }
  const Problem collide = dataProblem("planar_collide.yaml");
  EXPECT_THAT(analyticJacobianSupport(collide, 0), ::testing::HasSubstr("clearance"));
  o.jacobian = JacobianMode::automatic;
  const auto block = makeIntervalResidual(collide, 0, o, nullptr);
  o.jacobian = JacobianMode::jet;
  const auto jet = makeIntervalResidual(collide, 0, o, nullptr);
  const Eigen::VectorXd xc = randomX(collide, 0.1, 4u);
  const Evaluated a = evaluateBlock(collide, *block, xc), c = evaluateBlock(collide, *jet, xc);
  EXPECT_EQ(a.values, c.values);
  for (std::size_t k = 0; k < a.jacobians.size(); ++k) EXPECT_EQ(a.jacobians[k], c.jacobians[k]);
  o.jacobian = JacobianMode::analytic;
  EXPECT_THROW(makeIntervalResidual(collide, 0, o, nullptr), std::invalid_argument);
}

TEST(AnalyticJacobian, IntervalsOutsideAnExtraContactsPhaseAreAnalyticTheOthersJets) {
  // The hand on a point from u = 0.5 on: on the intervals before, neither its wrench nor its rows
  // enter, and the analytic block is the Jet block's twin; on the intervals of its phase, auto
  // falls back to Jets (the wrench is not differentiated analytically), naming the contact.
  const std::string yaml = R"(robot: {urdf: hrp2_like.urdf, root: r_sole}
constraints:
  contact: {frame: r_sole}
  torque_change: {max: 500}
contacts:
  - frame: l_hand
    window: [0.5, 1]
    target: {position: [0.3, 0.2, 0.8]}
    point: {mu: 0.4}
)";
  const detail::UnfinishedContacts allow;
  const Problem p(parseProblem(yaml, "c.yaml", SIPLINE_SIP_TEST_MODELS));
  const Eigen::VectorXd x = randomX(p, 0.1, 5u);
  ResidualOptions o;
  o.taylor_order = 5;
  int analytic = 0, jets = 0;
  for (int i = 0; i < p.numIntervals(); ++i) {
    const std::string why = analyticJacobianSupport(p, i);
    if (!why.empty()) {
      ++jets;
      EXPECT_TRUE(p.contacts()[0].activeOn(i) || why.find("parameters") != std::string::npos)
          << why;
      EXPECT_THROW(makeAnalyticIntervalResidual(p, i, o, nullptr), std::invalid_argument);
      continue;
    }
    ++analytic;
    EXPECT_FALSE(p.contacts()[0].activeOn(i)) << "interval " << i;
    SCOPED_TRACE("interval " + std::to_string(i));
    expectSameBlock(p, *makeIntervalResidual(p, i, o, nullptr),
                    *makeAnalyticIntervalResidual(p, i, o, nullptr), x);
  }
  EXPECT_GE(analytic, 4);
  EXPECT_GE(jets, 5);
}

TEST(AnalyticJacobian, ClearanceRowsAreRefused) {
  const Problem p = dataProblem("planar_collide.yaml");
  ResidualOptions o;
  o.taylor_order = 5;
  try {
    makeAnalyticIntervalResidual(p, 0, o, nullptr);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("clearance"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sipline::sip
