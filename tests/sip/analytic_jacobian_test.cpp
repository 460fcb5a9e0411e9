// The interval block with analytic Jacobians (sip/src/solve/analytic_blocks.hpp) against
// the optimiser's Jet block (makeIntervalResidual): the same values and the same Jacobian, to
// 1e-9 relative to each row's largest entry (both are exact derivatives of the same function up
// to rounding: the Jets carry it through rnea, the analytic block through rneaDerivatives and
// double matrix products), on every interval of problems with every row kind, both objectives,
// trees rooted at a sole, a fixed-base arm, a gripper with mimic joints (their own-torque rows),
// tied and fixed columns, clearance rows of every kind (max rows: the selected term's gradient).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include "evaluate/remainders.hpp"
#include "rows/clearance.hpp"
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
  // The rows evaluatePicked chooses have the Jacobian rows of the full evaluation, the values are
  // the same, and the extra column is left: many rows (every third, and every row whose value is
  // above -1: the analytic block maps all Bernstein coefficients at once) and few (every 40th:
  // one coefficient at a time).
  std::vector<int> sizes;
  for (int b : block.blocks()) sizes.push_back(p.blockSizes()[b]);
  int local = 0;
  for (int s : sizes) local += s;
  double largest = 0.0;
  for (const Eigen::MatrixXd& m : e.jacobians) largest = std::max(largest, m.cwiseAbs().maxCoeff());
  for (const bool many : {true, false}) {
    SCOPED_TRACE(many ? "many rows picked" : "few rows picked");
    Eigen::VectorXd picked_values(block.numRows());
    std::vector<int> rows;
    Eigen::MatrixXd chosen_jac;
    const auto pick = [&](double* v, std::vector<int>* chosen) {
      for (int r = 0; r < block.numRows(); ++r) {
        if (many ? (r % 3 == 0 || v[r] > -1.0) : r % 40 == 7) chosen->push_back(r);
      }
    };
    EXPECT_TRUE(
        block.evaluatePicked(params, sizes, picked_values.data(), pick, 2, &rows, &chosen_jac));
    EXPECT_EQ(picked_values, e.values);
    // Given the values (values_known, as the optimiser passes those of a values-only evaluation
    // at the same point): the same rows and Jacobian, bit for bit.
    {
      Eigen::VectorXd given = e.values;
      std::vector<int> given_rows;
      Eigen::MatrixXd given_jac;
      EXPECT_TRUE(block.evaluatePicked(params, sizes, given.data(), pick, 2, &given_rows,
                                       &given_jac, true));
      EXPECT_EQ(given, picked_values);
      EXPECT_EQ(given_rows, rows);
      EXPECT_TRUE(given_jac.leftCols(local) == chosen_jac.leftCols(local));
    }
    EXPECT_GT(rows.size(), 0u);
    EXPECT_EQ(chosen_jac.rows(), static_cast<Eigen::Index>(rows.size()));
    EXPECT_EQ(chosen_jac.cols(), local + 2);
    // (To rounding, relative to the block's largest entry: the two ways of mapping the
    // coefficients round differently, and a row's coefficients cancel.)
    for (std::size_t k = 0; k < rows.size(); ++k) {
      double err = 0.0, scale = 0.0;
      for (std::size_t b = 0, col = 0; b < e.jacobians.size(); col += e.jacobians[b].cols(), ++b) {
        const auto full = e.jacobians[b].row(rows[k]);
        scale = std::max(scale, full.cwiseAbs().maxCoeff());
        err = std::max(err, (chosen_jac.row(static_cast<Eigen::Index>(k))
                                 .segment(static_cast<Eigen::Index>(col), full.size()) -
                             full)
                                .cwiseAbs()
                                .maxCoeff());
      }
      EXPECT_LE(err, 1e-13 * largest) << block.label(rows[k]) << ": row scale " << scale;
    }
  }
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

TEST(AnalyticJacobian, FreeBaseSupportsMatchJets) {
  // A free base (docs/method.md, section 7, "A free base"): the right foot carries alone, hands
  // the load over to the left in [0.2, 0.6] (the left's transfer ramp), the left carries alone,
  // then the right lands again at 0.8 and both stay to the end (the right a free contact there,
  // its wrench acting on W). The supports' wrenches derive from the dynamics: the rows on them,
  // the torques and their rates (both objectives) through every joint, the arriving foot's
  // inputs and its ramp, the free contact's inputs.
  for (const char* objective : {"torque_change_squared", "torque_squared"}) {
    SCOPED_TRACE(objective);
    const std::string yaml = std::string(R"(robot: {urdf: hrp2_like.urdf, free_base: BODY}
spline: {order: 5, control_points: 14}
duration: {min: 1.0, max: 4.0, initial: 2.0}
boundary:
  end_at_start_posture: false
  start_posture: {RLEG_JOINT2: -0.3, RLEG_JOINT3: 0.6, RLEG_JOINT4: -0.3, LLEG_JOINT2: -0.3, LLEG_JOINT3: 0.6, LLEG_JOINT4: -0.3}
constraints:
  torque_limits: {scale: 1.0}
  torque_change: {joints: [RLEG_JOINT3, LLEG_JOINT3], max: 1.0e4}
  frame_box: [{frame: r_sole, min: [-1, -1, -0.005], max: [1, 1, 0.5]}]
objective: {type: )") + objective +
                             R"(, contact_wrench_weight: 5.0}
contacts:
  - {frame: r_sole, window: [0, 0.6], target: window_start, support: true, planar: &s {polygon: [[-0.08, -0.06], [0.12, -0.06], [0.12, 0.06], [-0.08, 0.06]], mu: 0.7, torsion: true}, min_normal_force: 10}
  - {frame: l_sole, window: [0.2, 1], target: {position: [0, 0.12, 0], rpy: [0, 0, 0]}, support: true, planar: *s, min_normal_force: 10}
  - {frame: r_sole, window: [0.8, 1], target: {position: [0.05, 0, 0], rpy: [0, 0, 0]}, support: true, planar: *s, min_normal_force: 10}
)";
    const Problem p(parseProblem(yaml, "f.yaml", SIPLINE_SIP_TEST_MODELS));
    auto tight = std::make_shared<Tightening>();
    tight->safety = 2e-3;
    tight->objective_scale = 1e-3;
    int analytic = 0, free_contact = 0;
    for (const unsigned seed : {5u, 6u}) {
      const Eigen::VectorXd x = randomX(p, 0.05, seed);
      tight->remainder = rowRemainders(p, x, 5, 2);
      for (int order : test::kSanitized ? std::vector<int>{5} : std::vector<int>{5, 10}) {
        ResidualOptions o;
        o.taylor_order = order;
        for (int i = 0; i < p.numIntervals(); ++i) {
          SCOPED_TRACE("seed " + std::to_string(seed) + " order " + std::to_string(order) +
                       " interval " + std::to_string(i));
          EXPECT_EQ(analyticJacobianSupport(p, i), "");
          if (p.intervalParameter(i).first >= 0.8 - 1e-12) ++free_contact;
          ++analytic;
          expectSameBlock(p, *makeIntervalResidual(p, i, o, tight),
                          *makeAnalyticIntervalResidual(p, i, o, tight), x);
        }
      }
    }
    EXPECT_EQ(analytic, 2 * (test::kSanitized ? 1 : 2) * p.numIntervals());
    EXPECT_GT(free_contact, 0);
  }
  // Mimic joints on a free base keep Jets (the G1-like hands), and say so.
  const Problem g1(parseProblem(R"(robot: {urdf: g1_like.urdf, free_base: ""}
spline: {order: 5, control_points: 8}
duration: {min: 1.0, max: 4.0, initial: 2.0}
contacts:
  - {frame: right_sole, window: [0, 1], target: window_start, support: true, planar: {polygon: [[-0.05, -0.03], [0.12, -0.03], [0.12, 0.03], [-0.05, 0.03]]}}
)",
                                "g1.yaml", SIPLINE_SIP_TEST_MODELS));
  ASSERT_TRUE(g1.model().hasMimicJoints());
  EXPECT_THAT(analyticJacobianSupport(g1, 0), testing::HasSubstr("mimic joints"));
}

TEST(AnalyticJacobian, AutomaticModeIsAnalyticWhereEveryRowHasOneAndJetsElsewhere) {
  // The kick's rows all have analytic Jacobians: auto builds the analytic block (its values and
  // Jacobian are the analytic block's to the last bit), and it differs from the Jet block by
  // rounding.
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
  // Clearance rows have analytic Jacobians too: auto is analytic on every interval of
  // planar_collide.
  const Problem collide = dataProblem("planar_collide.yaml");
  const Eigen::VectorXd xc = randomX(collide, 0.1, 4u);
  for (int i = 0; i < collide.numIntervals(); ++i) {
    EXPECT_EQ(analyticJacobianSupport(collide, i), "");
    o.jacobian = JacobianMode::automatic;
    const Evaluated a = evaluateBlock(collide, *makeIntervalResidual(collide, i, o, nullptr), xc);
    o.jacobian = JacobianMode::analytic;
    const Evaluated b = evaluateBlock(collide, *makeIntervalResidual(collide, i, o, nullptr), xc);
    EXPECT_EQ(a.values, b.values);
    for (std::size_t k = 0; k < a.jacobians.size(); ++k) EXPECT_EQ(a.jacobians[k], b.jacobians[k]);
  }
}

TEST(AnalyticJacobian, ContactPhasesMatchJets) {
  // Extra contacts (docs/method.md section 7): a planar sole contact over the whole motion (six
  // wrench components, its polygon's CoP rows) and a point hand contact from u = 0.5 on (three,
  // friction cone, held position); their wrench points are parameters of the intervals of their
  // phases and enter the dynamics as external wrenches w = s w^ (w' = s' w^ + s w^' in
  // d tau / dt). Every interval is analytic and the Jet block's twin: with torque-change rows
  // (the Dual pass) and the torque-change objective, with the torque objective and no
  // torque-change rows (the plain pass), each with and without the contact-wrench term.
  const std::string robot = R"(robot: {urdf: hrp2_like.urdf, root: r_sole}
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
  const std::vector<std::string> variants = {
      "constraints:\n  contact: {frame: r_sole}\n  torque_change: {max: 500}\n",
      "constraints:\n  contact: {frame: r_sole}\n  torque_change: {max: 500}\n"
      "objective: {contact_wrench_weight: 2.0}\n",
      "constraints:\n  contact: {frame: r_sole}\nobjective: {type: torque_squared}\n",
      "constraints:\n  contact: {frame: r_sole}\n"
      "objective: {type: torque_squared, contact_wrench_weight: 2.0}\n",
      // The linear friction pyramids (friction_model: pyramid) in place of the three cones.
      "constraints:\n  contact: {frame: r_sole, friction_model: pyramid}\n"
      "  torque_change: {max: 500}\n",
      // The soles' wrench cones (torsion) and CoP margins (cop_margin).
      "constraints:\n  contact: {frame: r_sole, torsion: true, cop_margin: 0.01}\n"
      "  torque_change: {max: 500}\n",
  };
  for (const std::string& v : variants) {
    SCOPED_TRACE(v);
    std::string text = robot + v;
    if (v.find("pyramid") != std::string::npos) {
      text.replace(text.find("planar: {"), 9, "planar: {friction_model: pyramid, ");
      text.replace(text.find("point: {mu: 0.4}"), 16,
                   "point: {mu: 0.4, friction_model: pyramid, pyramid_sides: 6}");
    }
    if (v.find("torsion") != std::string::npos) {
      text.replace(text.find("planar: {"), 9, "planar: {torsion: true, cop_margin: 0.01, ");
    }
    const Problem p(parseProblem(text, "c.yaml", SIPLINE_SIP_TEST_MODELS));
    if (v.find("torsion") != std::string::npos) {
      EXPECT_EQ(std::count_if(p.rows().begin(), p.rows().end(),
                              [](const Row& r) {
                                return r.type == RowType::torsion ||
                                       r.type == RowType::contact_torsion;
                              }),
                24);
    }
    if (v.find("pyramid") != std::string::npos) {
      int faces = 0;
      for (const Row& r : p.rows()) {
        faces += r.type == RowType::friction_pyramid || r.type == RowType::contact_friction_pyramid;
        EXPECT_NE(r.type, RowType::friction);
        EXPECT_NE(r.type, RowType::contact_friction);
      }
      EXPECT_EQ(faces, 4 + 4 + 6);
    }
    ASSERT_EQ(p.contacts().size(), 2u);
    // Wrench points away from 0 (the initial guess has none): random, of order 1 (M g).
    Eigen::VectorXd x = randomX(p, 0.1, 5u);
    std::mt19937 rng(9u);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const ExtraContact& c : p.contacts()) {
      for (int b : c.wrench_blocks) {
        for (int e = 0; e < p.blockSizes()[b]; ++e) x[p.blockOffset(b) + e] = 0.3 * u(rng);
      }
    }
    int in_phase = 0;
    // Order 5 only under the sanitizers (the same code; both orders took 73 s there).
    const std::vector<int> orders =
        test::kSanitized ? std::vector<int>{5} : std::vector<int>{5, 10};
    for (int order : orders) {
      ResidualOptions o;
      o.taylor_order = order;
      for (int i = 0; i < p.numIntervals(); ++i) {
        SCOPED_TRACE("order " + std::to_string(order) + " interval " + std::to_string(i));
        EXPECT_EQ(analyticJacobianSupport(p, i), "");
        if (p.contacts()[1].activeOn(i)) ++in_phase;
        expectSameBlock(p, *makeIntervalResidual(p, i, o, nullptr),
                        *makeAnalyticIntervalResidual(p, i, o, nullptr), x);
      }
    }
    EXPECT_GE(in_phase, static_cast<int>(orders.size()) * 4);
  }
}

TEST(AnalyticJacobian, MimicOwnTorquesInContactPhasesMatchJets) {
  // A model with mimic joints in an extra contact's phase: the tree joints' own torques
  // (mimic_torque rows) depend on the contact's wrench through the tree joints on the path from
  // the root to the contact's frame. The G1 squat (the left sole held all along; the mimic
  // fingers off that path) and the gripper with a point contact at the right pad (its slide the
  // mimic right_slide = -left_slide: the path has a mimic joint with multiplier -1) are analytic
  // on every interval and the Jet block's twin. A contact at the distal phalanx is not (its path
  // has proximal_joint and its mimic distal_joint, one coordinate twice): Jets there.
  const Problem g1 = dataProblem("g1_squat.yaml");
  ASSERT_TRUE(g1.model().hasMimicJoints());
  ASSERT_EQ(g1.contacts().size(), 1u);
  const auto mimic_rows = [](const Problem& p) {
    return std::count_if(p.rows().begin(), p.rows().end(),
                         [](const Row& r) { return r.type == RowType::mimic_torque; });
  };
  EXPECT_GT(mimic_rows(g1), 0);
  std::string gripper;
  {
    std::ifstream in(test::dataPath("gripper_close.yaml"));
    std::stringstream ss;
    ss << in.rdbuf();
    gripper = ss.str();
  }
  const auto withContact = [&](const std::string& frame) {
    return Problem(parseProblem(gripper + "contacts:\n  - frame: " + frame +
                                    "\n    window: [0, 1]\n    target: window_start\n"
                                    "    point: {mu: 0.5}\n",
                                "gripper_contact.yaml", SIPLINE_SIP_TEST_DATA));
  };
  const Problem pad = withContact("right_pad");
  EXPECT_GT(mimic_rows(pad), 0);
  for (const Problem* p : {&g1, &pad}) {
    SCOPED_TRACE(p == &g1 ? "g1 squat" : "gripper, contact at the right pad");
    Eigen::VectorXd x = randomX(*p, 0.1, 6u);
    std::mt19937 rng(11u);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const ExtraContact& c : p->contacts()) {
      for (int b : c.wrench_blocks) {
        for (int e = 0; e < p->blockSizes()[b]; ++e) x[p->blockOffset(b) + e] = 0.3 * u(rng);
      }
    }
    ResidualOptions o;
    o.taylor_order = test::kSanitized ? 5 : 10;
    for (int i = 0; i < p->numIntervals(); ++i) {
      SCOPED_TRACE("interval " + std::to_string(i));
      ASSERT_TRUE(p->contacts()[0].activeOn(i));
      EXPECT_EQ(analyticJacobianSupport(*p, i), "");
      expectSameBlock(*p, *makeIntervalResidual(*p, i, o, nullptr),
                      *makeAnalyticIntervalResidual(*p, i, o, nullptr), x);
    }
  }
  const Problem distal = withContact("distal");
  for (int i = 0; i < distal.numIntervals(); ++i) {
    EXPECT_THAT(analyticJacobianSupport(distal, i), testing::HasSubstr("proximal_joint"));
    ResidualOptions o;
    o.taylor_order = 5;
    EXPECT_THROW(makeAnalyticIntervalResidual(distal, i, o, nullptr), std::invalid_argument);
  }
}

TEST(AnalyticJacobian, GridBlocksMatchJets) {
  // The grid method's blocks (one instant each) with analytic Jacobians against their Jet blocks:
  // the kick with every row kind, a sole and a hand contact (their wrench points and envelopes,
  // instants in and out of the hand's phase, at its knot 0.5), the G1 squat (mimic joints in a
  // contact's phase), the gripper (tied start and end columns of the arm7 problem: a fixed start),
  // clearance rows; the objective scaled (Tightening::objective_scale) and not.
  std::vector<std::pair<std::string, Problem>> problems;
  problems.emplace_back("kick", dataProblem("kick_continuous.yaml"));
  problems.emplace_back("g1 squat", dataProblem("g1_squat.yaml"));
  problems.emplace_back("gripper", dataProblem("gripper_close.yaml"));
  problems.emplace_back("planar collide", dataProblem("planar_collide.yaml"));
  {
    ProblemSpec s = dataSpec("arm7_reach.yaml");
    s.boundary.fix_start_posture = false;
    s.boundary.end_at_start_posture = true;
    problems.emplace_back("arm7, free start tied to the end", Problem(s));
  }
  problems.emplace_back("two contacts",
                        Problem(parseProblem(R"(robot: {urdf: hrp2_like.urdf, root: r_sole}
contacts:
  - frame: l_sole
    window: [0, 1]
    target: window_start
    planar: {polygon: [[-0.1, -0.05], [0.1, -0.05], [0.1, 0.05], [-0.1, 0.05]]}
  - frame: l_hand
    window: [0.5, 1]
    target: {position: [0.3, 0.2, 0.8]}
    point: {mu: 0.4}
constraints:
  contact: {frame: r_sole}
  torque_change: {max: 500}
objective: {contact_wrench_weight: 2.0}
)",
                                             "c.yaml", SIPLINE_SIP_TEST_MODELS)));
  int in_hand_phase = 0;
  for (const auto& [label, p] : problems) {
    SCOPED_TRACE(label);
    Eigen::VectorXd x = randomX(p, 0.1, 7u);
    std::mt19937 rng(13u);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const ExtraContact& c : p.contacts()) {
      for (int b : c.wrench_blocks) {
        for (int e = 0; e < p.blockSizes()[b]; ++e) x[p.blockOffset(b) + e] = 0.3 * u(rng);
      }
    }
    auto scaled = std::make_shared<Tightening>();
    scaled->objective_scale = 0.37;
    for (const std::shared_ptr<Tightening>& t : {std::shared_ptr<Tightening>{}, scaled}) {
      const int points = 9;  // u = k / 8: the knots 0.25, 0.5, 0.75 and the ends among them
      const auto jet = makeGridResiduals(p, points, t, JacobianMode::jet);
      const auto analytic = makeGridResiduals(p, points, t, JacobianMode::analytic);
      const auto automatic = makeGridResiduals(p, points, t, JacobianMode::automatic);
      ASSERT_EQ(jet.size(), analytic.size());
      for (std::size_t k = 0; k < jet.size(); ++k) {
        SCOPED_TRACE("instant " + std::to_string(k));
        const double at = static_cast<double>(k) / (points - 1);
        EXPECT_EQ(analyticGridSupport(p, at), "");
        if (p.contacts().size() == 2 && p.contacts()[1].activeAt(at)) ++in_hand_phase;
        // Different classes: the Jet block's Jacobian rounds otherwise.
        EXPECT_NE(typeid(*jet[k]), typeid(*analytic[k]));
        EXPECT_EQ(typeid(*automatic[k]), typeid(*analytic[k]));
        expectSameBlock(p, *jet[k], *analytic[k], x);
      }
    }
  }
  EXPECT_GE(in_hand_phase, 2 * 5);
  // A contact whose frame's path has a mimic joint after the joint it follows: Jets there (auto),
  // an error for analytic.
  std::string gripper;
  {
    std::ifstream in(test::dataPath("gripper_close.yaml"));
    std::stringstream ss;
    ss << in.rdbuf();
    gripper = ss.str();
  }
  const Problem distal(parseProblem(gripper + "contacts:\n  - frame: distal\n    window: [0, 1]\n"
                                              "    target: window_start\n    point: {mu: 0.5}\n",
                                    "gripper_contact.yaml", SIPLINE_SIP_TEST_DATA));
  EXPECT_THAT(analyticGridSupport(distal, 0.5), testing::HasSubstr("proximal_joint"));
  const auto jet = makeGridResiduals(distal, 3, nullptr, JacobianMode::jet);
  const auto automatic = makeGridResiduals(distal, 3, nullptr, JacobianMode::automatic);
  for (std::size_t k = 0; k < jet.size(); ++k) EXPECT_EQ(typeid(*jet[k]), typeid(*automatic[k]));
  EXPECT_THROW(makeGridResiduals(distal, 3, nullptr, JacobianMode::analytic),
               std::invalid_argument);
  // A free base (its supports' wrenches derived from the dynamics): Jets, as on its intervals.
  const Problem free_base = dataProblem("free_base_squat.yaml");
  ASSERT_TRUE(free_base.freeBase());
  EXPECT_THAT(analyticGridSupport(free_base, 0.5), testing::HasSubstr("free base"));
  const auto fb_jet = makeGridResiduals(free_base, 3, nullptr, JacobianMode::jet);
  const auto fb_auto = makeGridResiduals(free_base, 3, nullptr, JacobianMode::automatic);
  for (std::size_t k = 0; k < fb_jet.size(); ++k) {
    EXPECT_EQ(typeid(*fb_jet[k]), typeid(*fb_auto[k]));
  }
}

TEST(AnalyticJacobian, ConcatenatedGridRunsStackTheirInstants) {
  // concatenateRuns: the grid's instants on the same parameter blocks (one knot span, and one
  // phase of each contact) as one block whose rows, kinds, labels, values and Jacobians are the
  // instants' one after the other, bit for bit; an instant on other blocks stays on its own.
  const Problem p = dataProblem("kick_continuous.yaml");
  const Eigen::VectorXd x = randomX(p, 0.1, 8u);
  const auto instants = makeGridResiduals(p, 41, nullptr, JacobianMode::automatic);
  const auto runs = concatenateRuns(p, instants);
  ASSERT_GT(runs.size(), 1u);
  ASSERT_LT(runs.size(), instants.size());
  std::size_t next = 0;
  for (const auto& run : runs) {
    const Evaluated whole = evaluateBlock(p, *run, x);
    int row = 0;
    while (row < run->numRows()) {
      ASSERT_LT(next, instants.size());
      const ResidualBlock& part = *instants[next++];
      ASSERT_EQ(part.blocks(), run->blocks());
      const Evaluated e = evaluateBlock(p, part, x);
      for (int r = 0; r < part.numRows(); ++r) {
        EXPECT_EQ(run->kind(row + r), part.kind(r));
        EXPECT_EQ(run->label(row + r), part.label(r));
        EXPECT_EQ(whole.values(row + r), e.values(r));
        for (std::size_t b = 0; b < e.jacobians.size(); ++b) {
          EXPECT_TRUE(whole.jacobians[b].row(row + r) == e.jacobians[b].row(r))
              << part.label(r) << " block " << b;
        }
      }
      row += part.numRows();
    }
    EXPECT_EQ(row, run->numRows());
    // A run ends where the next instant's parameter blocks differ.
    if (next < instants.size()) {
      EXPECT_NE(instants[next]->blocks(), run->blocks());
    }
  }
  EXPECT_EQ(next, instants.size());
}

TEST(AnalyticJacobian, ClearanceGradientIsTheJetDerivativeOfTheSelectedTerm) {
  // clearanceGradient against clearanceValue on Jets (the Jet block's expression) for every term
  // of planar_collide (a self pair of spheres, an obstacle sphere, a plane, capsules, a box), at
  // random centres around the other volume: the same value to the last bit, the same gradient,
  // and every term of the max rows is the selected one somewhere (both end caps and the side of
  // a capsule, the six faces of the box).
  using J6 = ceres::Jet<double, 6>;
  const Problem p = dataProblem("planar_collide.yaml");
  std::mt19937 rng(11u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::set<ClearanceKind> kinds;
  for (const ClearanceTerm& original : p.clearanceTerms()) {
    ClearanceTerm t = original;  // centres at the frame origins: c_a is the pose's translation
    t.centre_a.setZero();
    t.centre_b.setZero();
    kinds.insert(t.kind);
    std::set<std::vector<long>> selected;  // the distinct gradient directions of a max row
    const Eigen::Vector3d around = t.kind == ClearanceKind::capsule
                                       ? Eigen::Vector3d(t.point + t.half_length * t.direction)
                                       : t.point;
    const double spread = 2.0 * (t.half_length + t.half_extents.maxCoeff() + t.distance) + 0.2;
    for (int trial = 0; trial < 400; ++trial) {
      Eigen::Vector3d ca = around + spread * Eigen::Vector3d(u(rng), u(rng), u(rng));
      if (t.kind == ClearanceKind::capsule && trial % 2 == 0) {
        // Near the axis, past either end too (where an end cap's term is the larger).
        const double tau = -t.distance - 0.2 + (t.half_length + t.distance + 0.2) * (1.0 + u(rng));
        ca = t.point + tau * t.direction +
             2.0 * t.distance * Eigen::Vector3d(u(rng), u(rng), u(rng));
      }
      const Eigen::Vector3d cb = ca + 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      std::vector<Placement<double>> poses(static_cast<std::size_t>(p.model().numFrames()),
                                           Placement<double>::identity());
      std::vector<Placement<J6>> jets(poses.size());
      for (auto& m : jets) {
        m.rotation = Matrix3<J6>::Identity();
        m.translation = Vector3<J6>::Zero();
      }
      const auto set = [&](int frame, const Eigen::Vector3d& c, int first) {
        poses[static_cast<std::size_t>(frame)].translation = c;
        for (int k = 0; k < 3; ++k)
          jets[static_cast<std::size_t>(frame)].translation[k] = J6(c[k], first + k);
      };
      set(t.frame_a, ca, 0);
      if (t.frame_b >= 0) set(t.frame_b, cb, 3);
      Eigen::Vector3d ga, gb;
      const double g = clearanceGradient(t, ca, cb, &ga, &gb);
      EXPECT_EQ(g, clearanceValue(t, poses)) << toString(t.kind);
      const J6 gj = clearanceValue(t, jets);
      EXPECT_EQ(g, gj.a);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(ga[k], gj.v[k], 1e-12 * std::max(1.0, std::abs(gj.v[k]))) << toString(t.kind);
        const double expect_b = t.frame_b >= 0 ? gj.v[3 + k] : 0.0;
        EXPECT_NEAR(gb[k], expect_b, 1e-12 * std::max(1.0, std::abs(expect_b)));
      }
      std::vector<long> key;
      for (int k = 0; k < 3; ++k) key.push_back(std::lround(ga[k] * 1e6));
      if (t.kind == ClearanceKind::capsule) {
        const double cap = 2.0 * t.distance;
        const bool end_b = (ga - cap * t.direction).norm() < 1e-12;
        const bool end_a = (ga + cap * t.direction).norm() < 1e-12;
        key = {end_b ? 1L : end_a ? -1L : 0L};
      }
      selected.insert(key);
    }
    if (t.kind == ClearanceKind::capsule) {
      EXPECT_EQ(selected.size(), 3u) << t.a << "-" << t.b;
    }
    if (t.kind == ClearanceKind::box) {
      EXPECT_EQ(selected.size(), 6u) << t.a << "-" << t.b;
    }
  }
  EXPECT_EQ(kinds.size(), 5u);
}

TEST(AnalyticJacobian, ClearanceRowsMatchJets) {
  // Every interval of problems with clearance rows of every kind (planar_collide), capsule
  // coverings against a capsule obstacle (reach_around) and self pairs on the 30-DoF model
  // (kick_selfcollide), at random motions: the analytic block is the Jet block's twin.
  struct Case {
    std::string label;
    Problem problem;
    double amplitude;
  };
  std::vector<Case> cases;
  cases.push_back({"planar_collide", dataProblem("planar_collide.yaml"), 0.8});
  cases.push_back({"reach_around", Problem::load(test::examplePath("reach_around.yaml")), 0.5});
  cases.push_back(
      {"kick_selfcollide", Problem::load(test::examplePath("kick_selfcollide.yaml")), 0.15});
  for (const Case& c : cases) {
    const Problem& p = c.problem;
    const bool big = p.numJoints() > 10;
    for (unsigned seed : {6u, 7u}) {
      const Eigen::VectorXd x = randomX(p, c.amplitude, seed);
      auto tight = std::make_shared<Tightening>();
      tight->remainder = rowRemainders(p, x, 5, 2);
      tight->safety = 2e-3;
      tight->objective_scale = 1e-3;
      for (int order : test::kSanitized || big ? std::vector<int>{5} : std::vector<int>{5, 10}) {
        ResidualOptions o;
        o.taylor_order = order;
        for (int i = 0; i < p.numIntervals(); ++i) {
          SCOPED_TRACE(c.label + " seed " + std::to_string(seed) + " order " +
                       std::to_string(order) + " interval " + std::to_string(i));
          EXPECT_EQ(analyticJacobianSupport(p, i), "");
          expectSameBlock(p, *makeIntervalResidual(p, i, o, tight),
                          *makeAnalyticIntervalResidual(p, i, o, tight), x);
        }
      }
    }
  }
}

}  // namespace
}  // namespace sipline::sip
