// The three evaluation methods (sip/evaluate.hpp) against dense double samples of the motion:
//  - taylor (orders 5 and 10, remainder rigorous) and interval enclosures contain every row's
//    value at 10^4 instants, each instant checked against the interval(s) whose time box holds it;
//  - grid hulls are exactly the hulls of those samples, and lie inside the rigorous enclosures;
//  - remainder none is the polynomial only (remainder exactly zero) and close to rigorous;
//  - threads do not change a bit of any result;
//  - the objective is the exact integral of the squared torque change (Simpson cross-check);
//  - instant rows are the frame's position / velocity at alpha T (finite-difference cross-check).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>

#include "test_support.hpp"

namespace sipline::sip {
namespace {

using test::dataProblem;
using test::kDenseSamples;

using test::feasibleKick;

// A motion of every joint (not feasible: the hand moves), to exercise every row's dynamics.
Eigen::VectorXd wobblyKick(const Problem& p) { return test::wobbleMotion(p, 0.05, 1.3, 7u); }

// Checks that every dense sample of every row lies in the enclosure of each interval holding its
// instant. Samples are double computations of the exact value, which the rigorous enclosure
// holds: `slack` (relative to the row's magnitude) is the sample's own rounding error.
void expectEnclosuresContainSamples(const Problem& p, const Eigen::VectorXd& x,
                                    const Evaluation& ev, int samples, double slack = 0.0) {
  test::Sampler s(p, x);
  const auto& rows = p.rows();
  ASSERT_EQ(ev.enclosures.size(), static_cast<std::size_t>(p.numIntervals()));
  int misses = 0, checks = 0;
  std::ostringstream first;
  for (int k = 0; k < samples; ++k) {
    const double t = s.duration * k / (samples - 1);
    const auto& ex = s.at(t);
    const auto intervals = test::intervalsAt(p, t, s.duration);
    ASSERT_FALSE(intervals.empty()) << "t = " << t;
    for (int i : intervals) {
      const auto& enc = ev.enclosures[static_cast<std::size_t>(i)];
      ASSERT_EQ(enc.size(), rows.size());
      for (std::size_t r = 0; r < rows.size(); ++r) {
        ++checks;
        const double v = ex.rows[r];
        const double tol = slack * std::max(1.0, std::fabs(v));
        if (!(enc[r].lower() - tol <= v && v <= enc[r].upper() + tol)) {
          if (misses++ < 5) {
            first << "\n  " << rows[r].name << " at t = " << t << " (interval " << i << "): " << v
                  << " outside [" << enc[r].lower() << ", " << enc[r].upper() << "]";
          }
        }
      }
    }
  }
  EXPECT_EQ(misses, 0) << misses << " of " << checks
                       << " samples outside their enclosure:" << first.str();
}

class KickEvaluation : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { problem_ = new Problem(dataProblem("kick_continuous.yaml")); }
  static void TearDownTestSuite() {
    delete problem_;
    problem_ = nullptr;
  }
  static const Problem& problem() { return *problem_; }
  static Problem* problem_;
};
Problem* KickEvaluation::problem_ = nullptr;

TEST_F(KickEvaluation, ProblemHasEveryRowKind) {
  // The containment tests below cover every continuous row type of the catalogue.
  std::set<RowType> kinds;
  for (const auto& r : problem().rows()) kinds.insert(r.type);
  for (RowType t :
       {RowType::torque, RowType::torque_change, RowType::friction, RowType::normal_force,
        RowType::zmp_x_min, RowType::zmp_x_max, RowType::zmp_y_min, RowType::zmp_y_max,
        RowType::hold_position, RowType::hold_rotation, RowType::frame_box, RowType::joint_power,
        RowType::torsion}) {
    EXPECT_TRUE(kinds.count(t)) << toString(t);
  }
  EXPECT_EQ(problem().numJoints(), 30);
  EXPECT_EQ(problem().numIntervals(), 10);
}

TEST_F(KickEvaluation, TaylorRigorousEnclosuresContainDenseSamples) {
  for (const auto& [label, x] : {std::pair{"feasible", feasibleKick(problem())},
                                 std::pair{"wobbly", wobblyKick(problem())}}) {
    for (int order : {5, 10}) {
      SCOPED_TRACE(std::string(label) + " motion, order " + std::to_string(order));
      EvaluateOptions o;
      o.method = EvaluationMethod::taylor;
      o.taylor_order = order;
      o.remainder = RemainderMode::rigorous;
      const Evaluation ev = evaluate(problem(), x, o);
      expectEnclosuresContainSamples(problem(), x, ev, kDenseSamples);
    }
  }
}

TEST_F(KickEvaluation, IntervalMethodEnclosuresContainDenseSamples) {
  const Eigen::VectorXd x = wobblyKick(problem());
  for (int depth : {0, 2}) {
    SCOPED_TRACE("depth " + std::to_string(depth));
    EvaluateOptions o;
    o.method = EvaluationMethod::interval;
    o.interval_depth = depth;
    const Evaluation ev = evaluate(problem(), x, o);
    expectEnclosuresContainSamples(problem(), x, ev, kDenseSamples / 4);
  }
}

TEST_F(KickEvaluation, GridHullsAreTheSampleHullsAndLieInsideTheTaylorEnclosures) {
  const Eigen::VectorXd x = wobblyKick(problem());
  EvaluateOptions g;
  g.method = EvaluationMethod::grid;
  g.grid_points = kDenseSamples;
  const Evaluation grid = evaluate(problem(), x, g);
  EvaluateOptions t;
  t.taylor_order = 10;
  const Evaluation taylor = evaluate(problem(), x, t);

  // Independent hulls: each sample goes to the interval holding its instant (the later one at a
  // shared boundary, or both: the hull must then lie within the union of the two hulls).
  const auto& rows = problem().rows();
  const int ni = problem().numIntervals();
  test::Sampler s(problem(), x);
  std::vector<std::vector<double>> lo(ni, std::vector<double>(rows.size(), HUGE_VAL)), hi = lo;
  for (auto& h : hi) std::fill(h.begin(), h.end(), -HUGE_VAL);
  std::vector<std::vector<double>> lo_any = lo, hi_any = hi;
  for (int k = 0; k < kDenseSamples; ++k) {
    const double tk = s.duration * k / (kDenseSamples - 1);
    const auto& ex = s.at(tk);
    const auto in = test::intervalsAt(problem(), tk, s.duration);
    for (int i : in) {
      for (std::size_t r = 0; r < rows.size(); ++r) {
        lo_any[i][r] = std::min(lo_any[i][r], ex.rows[r]);
        hi_any[i][r] = std::max(hi_any[i][r], ex.rows[r]);
      }
    }
    if (in.size() == 1) {
      for (std::size_t r = 0; r < rows.size(); ++r) {
        lo[in[0]][r] = std::min(lo[in[0]][r], ex.rows[r]);
        hi[in[0]][r] = std::max(hi[in[0]][r], ex.rows[r]);
      }
    }
  }
  for (int i = 0; i < ni; ++i) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const Interval& e = grid.enclosures[i][r];
      SCOPED_TRACE(rows[r].name + " on interval " + std::to_string(i));
      // The grid hull holds every interior sample and only samples of its closed box.
      EXPECT_LE(e.lower(), lo[i][r]);
      EXPECT_GE(e.upper(), hi[i][r]);
      EXPECT_GE(e.lower(), lo_any[i][r]);
      EXPECT_LE(e.upper(), hi_any[i][r]);
      // ... and lies inside the rigorous enclosure: what sampling sees, the proof covers.
      EXPECT_LE(taylor.enclosures[i][r].lower(), e.lower());
      EXPECT_GE(taylor.enclosures[i][r].upper(), e.upper());
    }
  }
  // Worst margins: the grid is optimistic, never more pessimistic than the proof.
  for (std::size_t r = 0; r < rows.size(); ++r)
    EXPECT_GE(grid.worst_margin[r], taylor.worst_margin[r]) << rows[r].name;
}

TEST_F(KickEvaluation, RemainderNoneIsThePolynomialOnlyAndCloseToRigorous) {
  const Eigen::VectorXd x = wobblyKick(problem());
  // A row of each kind: the model of `none` has a remainder of exactly zero and the same
  // polynomial as the rigorous model up to rounding.
  std::set<RowType> seen;
  for (std::size_t r = 0; r < problem().rows().size(); ++r) {
    const Row& row = problem().rows()[r];
    if (!seen.insert(row.type).second) continue;
    SCOPED_TRACE(row.name);
    for (int order : {5, 10}) {
      const auto none = rowModels(problem(), x, static_cast<int>(r), order, RemainderMode::none, 4);
      const auto rig =
          rowModels(problem(), x, static_cast<int>(r), order, RemainderMode::rigorous, 4);
      ASSERT_EQ(none.size(), static_cast<std::size_t>(problem().numIntervals()));
      ASSERT_EQ(rig.size(), none.size());
      for (std::size_t i = 0; i < none.size(); ++i) {
        EXPECT_EQ(none[i].remainder.lower(), 0.0) << "interval " << i;
        EXPECT_EQ(none[i].remainder.upper(), 0.0) << "interval " << i;
        ASSERT_EQ(none[i].coefficients.size(), static_cast<std::size_t>(order + 1));
        ASSERT_EQ(rig[i].coefficients.size(), none[i].coefficients.size());
        const double mag = 1.0 / row.scale;
        for (std::size_t k = 0; k < none[i].coefficients.size(); ++k) {
          EXPECT_NEAR(none[i].coefficients[k], rig[i].coefficients[k], 1e-9 * mag)
              << "interval " << i << " s^" << k;
        }
        EXPECT_EQ(none[i].t0, rig[i].t0);
        EXPECT_EQ(none[i].t1, rig[i].t1);
        // The rigorous remainder is a genuine interval around zero.
        EXPECT_LE(rig[i].remainder.lower(), 0.0);
        EXPECT_GE(rig[i].remainder.upper(), 0.0);
      }
    }
  }

  // Every row, every interval: the polynomial-only enclosure lies inside the rigorous one and
  // within a small distance of it (the remainder and Bernstein conversion error), measured in
  // units of the row's typical magnitude 1 / scale. On the smooth motion near the standing
  // posture that distance is small; on every motion order 10 is tighter than order 5.
  const auto distance = [&](const Eigen::VectorXd& xx, int order) {
    EvaluateOptions o;
    o.taylor_order = order;
    o.remainder = RemainderMode::none;
    const Evaluation none = evaluate(problem(), xx, o);
    o.remainder = RemainderMode::rigorous;
    const Evaluation rig = evaluate(problem(), xx, o);
    double worst = 0.0;
    for (int i = 0; i < problem().numIntervals(); ++i) {
      for (std::size_t r = 0; r < problem().rows().size(); ++r) {
        const Interval& a = none.enclosures[i][r];
        const Interval& b = rig.enclosures[i][r];
        const double unit = 1.0 / problem().rows()[r].scale;
        worst = std::max(
            worst,
            std::max(std::fabs(a.lower() - b.lower()), std::fabs(a.upper() - b.upper())) / unit);
        EXPECT_TRUE(contains(b, a))
            << problem().rows()[r].name << " interval " << i << ": none [" << a.lower() << ", "
            << a.upper() << "] rigorous [" << b.lower() << ", " << b.upper() << "]";
      }
    }
    return worst;
  };
  const Eigen::VectorXd smooth = feasibleKick(problem());
  const double smooth5 = distance(smooth, 5), smooth10 = distance(smooth, 10);
  EXPECT_LT(smooth10, 1e-4);
  EXPECT_LT(smooth5, 1e-2);
  EXPECT_LT(smooth10, smooth5);
  EXPECT_LT(distance(x, 10), distance(x, 5));
}

TEST_F(KickEvaluation, TruncationModeLiesBetweenNoneAndRigorous) {
  // The truncation remainder bounds what the polynomial leaves out except rounding: its
  // enclosures contain the polynomial-only ones, lie within the rigorous ones (up to rounding,
  // 1e-12 of the row's unit), are wider than none somewhere (its remainder is on), and contain
  // the dense samples (rounding is far below the truncation error here).
  const Eigen::VectorXd x = feasibleKick(problem());
  for (int order : {5, 10}) {
    SCOPED_TRACE("order " + std::to_string(order));
    EvaluateOptions o;
    o.taylor_order = order;
    o.remainder = RemainderMode::none;
    const Evaluation none = evaluate(problem(), x, o);
    o.remainder = RemainderMode::truncation;
    const Evaluation trunc = evaluate(problem(), x, o);
    o.remainder = RemainderMode::rigorous;
    const Evaluation rig = evaluate(problem(), x, o);
    const test::SampledRange dense = test::sampleRows(problem(), x, test::kDenseSamples);
    bool wider = false;
    for (int i = 0; i < problem().numIntervals(); ++i) {
      for (std::size_t r = 0; r < problem().rows().size(); ++r) {
        const Interval& a = none.enclosures[i][r];
        const Interval& b = trunc.enclosures[i][r];
        const Interval& c = rig.enclosures[i][r];
        const double eps = 1e-12 / problem().rows()[r].scale;
        EXPECT_TRUE(contains(b, a)) << problem().rows()[r].name << " interval " << i;
        EXPECT_GE(b.lower(), c.lower() - eps) << problem().rows()[r].name << " interval " << i;
        EXPECT_LE(b.upper(), c.upper() + eps) << problem().rows()[r].name << " interval " << i;
        wider = wider || b.lower() < a.lower() || b.upper() > a.upper();
      }
    }
    EXPECT_TRUE(wider) << "the truncation remainder is never nonzero: mode not wired";
    for (std::size_t r = 0; r < problem().rows().size(); ++r) {
      double lo = HUGE_VAL, hi = -HUGE_VAL;
      for (const auto& enc : trunc.enclosures) {
        lo = std::min(lo, enc[r].lower());
        hi = std::max(hi, enc[r].upper());
      }
      EXPECT_LE(lo, dense.min[r]) << problem().rows()[r].name;
      EXPECT_GE(hi, dense.max[r]) << problem().rows()[r].name;
    }
  }
}

TEST_F(KickEvaluation, ObjectiveIsThePolynomialPartInBothRemainderModes) {
  // evaluate.hpp: the objective is the integral of the objective integrand's polynomial part,
  // whatever the remainder mode: none and rigorous share that polynomial (up to the rounding of
  // its coefficients), so their objectives agree far below the order's truncation error.
  const Eigen::VectorXd x = feasibleKick(problem());
  for (int order : {5, 10}) {
    EvaluateOptions o;
    o.taylor_order = order;
    o.remainder = RemainderMode::none;
    const double none = evaluate(problem(), x, o).objective;
    o.remainder = RemainderMode::rigorous;
    const double rig = evaluate(problem(), x, o).objective;
    EXPECT_NEAR(none, rig, 1e-10 * none) << "order " << order;
  }
}

void expectBitwiseEqual(const Evaluation& a, const Evaluation& b) {
  ASSERT_EQ(a.enclosures.size(), b.enclosures.size());
  for (std::size_t i = 0; i < a.enclosures.size(); ++i) {
    ASSERT_EQ(a.enclosures[i].size(), b.enclosures[i].size());
    for (std::size_t r = 0; r < a.enclosures[i].size(); ++r) {
      // Bitwise: == on doubles would let -0 == +0 pass; compare the representations.
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.enclosures[i][r].lower()),
                std::bit_cast<std::uint64_t>(b.enclosures[i][r].lower()))
          << "interval " << i << " row " << r;
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.enclosures[i][r].upper()),
                std::bit_cast<std::uint64_t>(b.enclosures[i][r].upper()))
          << "interval " << i << " row " << r;
    }
  }
  EXPECT_EQ(std::bit_cast<std::uint64_t>(a.objective), std::bit_cast<std::uint64_t>(b.objective));
  ASSERT_EQ(a.worst_margin.size(), b.worst_margin.size());
  for (std::size_t r = 0; r < a.worst_margin.size(); ++r) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.worst_margin[r]),
              std::bit_cast<std::uint64_t>(b.worst_margin[r]));
  }
  EXPECT_EQ(a.instant_values, b.instant_values);
}

TEST_F(KickEvaluation, ParallelEqualsSerialBitwise) {
  const Eigen::VectorXd x = wobblyKick(problem());
  struct Case {
    EvaluationMethod method;
    int order;
    RemainderMode remainder;
  };
  for (const Case& c : {Case{EvaluationMethod::taylor, 5, RemainderMode::none},
                        Case{EvaluationMethod::taylor, 5, RemainderMode::rigorous},
                        Case{EvaluationMethod::taylor, 10, RemainderMode::none},
                        Case{EvaluationMethod::taylor, 10, RemainderMode::rigorous},
                        Case{EvaluationMethod::grid, 10, RemainderMode::rigorous},
                        Case{EvaluationMethod::interval, 10, RemainderMode::rigorous}}) {
    SCOPED_TRACE(std::string(toString(c.method)) + " order " + std::to_string(c.order) + " " +
                 toString(c.remainder));
    EvaluateOptions o;
    o.method = c.method;
    o.taylor_order = c.order;
    o.remainder = c.remainder;
    o.grid_points = 333;  // not a multiple of the intervals
    o.interval_depth = 1;
    o.threads = 1;
    const Evaluation serial = evaluate(problem(), x, o);
    o.threads = 2;
    const Evaluation two = evaluate(problem(), x, o);
    o.threads = 3;  // more threads than cores: another interleaving
    const Evaluation three = evaluate(problem(), x, o);
    expectBitwiseEqual(serial, two);
    expectBitwiseEqual(serial, three);
  }
  // The optimiser's remainders too.
  const auto r1 = rowRemainders(problem(), x, 10, 1), r2 = rowRemainders(problem(), x, 10, 2);
  ASSERT_EQ(r1.size(), r2.size());
  for (std::size_t i = 0; i < r1.size(); ++i) {
    ASSERT_EQ(r1[i].size(), r2[i].size());
    for (std::size_t r = 0; r < r1[i].size(); ++r) {
      EXPECT_EQ(r1[i][r].lower(), r2[i][r].lower());
      EXPECT_EQ(r1[i][r].upper(), r2[i][r].upper());
    }
  }
}

TEST_F(KickEvaluation, ObjectiveIsTheIntegralOfTheSquaredTorqueChange) {
  // Composite Simpson on dense samples of sum_j (d tau_j / dt)^2 (the samples' own integrand),
  // an independent quadrature of what the taylor method integrates exactly from its polynomials.
  const Eigen::VectorXd x = wobblyKick(problem());
  ASSERT_EQ(problem().spec().objective.type, ObjectiveType::torque_change_squared);
  const double simpson = test::simpsonObjective(problem(), x);
  ASSERT_GT(simpson, 0.0);
  EvaluateOptions o;
  o.taylor_order = 10;
  o.remainder = RemainderMode::none;
  EXPECT_NEAR(evaluate(problem(), x, o).objective, simpson, 1e-6 * simpson);
  EXPECT_NEAR(objectiveValue(problem(), x, 10), simpson, 1e-6 * simpson);
  // The grid method's trapezoid rule on the same instants converges to it too.
  o.method = EvaluationMethod::grid;
  o.grid_points = test::kSimpsonPanels + 1;
  EXPECT_NEAR(evaluate(problem(), x, o).objective, simpson, 1e-4 * simpson);
}

// examples/step.yaml: the left sole's contact windows end and start inside (0, 1), so on some
// intervals its wrench factors of the objective are constants without a time domain. Evaluating
// it (rigorous remainders, as the file says) once failed with "TaylorModel::integral: constant
// without a time domain"; its objective is the integral Simpson's rule gives from dense samples.
TEST(Evaluate, AProblemWithAContactWindowInsideTheMotionEvaluates) {
  const Problem p = Problem::load(test::examplePath("step.yaml"));
  ASSERT_FALSE(p.contacts().empty());
  ASSERT_GT(p.spec().objective.contact_wrench_weight, 0.0);
  const Eigen::VectorXd x = p.initialGuess();
  EvaluateOptions o;
  o.taylor_order = builtTaylorOrders().back();
  o.remainder = RemainderMode::rigorous;
  Evaluation ev;
  ASSERT_NO_THROW(ev = evaluate(p, x, o));
  const double simpson = test::simpsonObjective(p, x);
  ASSERT_GT(simpson, 0.0);
  // The polynomial part of the order-N square (documented): close, not exact.
  EXPECT_NEAR(ev.objective, simpson, 1e-2 * simpson);
  o.remainder = RemainderMode::none;
  EXPECT_EQ(evaluate(p, x, o).objective, ev.objective);
}

TEST(Evaluate, InstantRowsAreTheFramePositionAndVelocityAtAlphaT) {
  // examples/kick.yaml: the left sole's forward velocity at T / 2. Cross-check with a central
  // difference of the frame's position along the motion.
  const Problem p = Problem::load(test::examplePath("kick.yaml"));
  ASSERT_EQ(p.instantRows().size(), 1u);
  const InstantRow& ir = p.instantRows()[0];
  EXPECT_EQ(ir.type, InstantType::velocity);
  EXPECT_EQ(ir.component, 0);
  EXPECT_DOUBLE_EQ(ir.at, 0.5);
  EXPECT_DOUBLE_EQ(ir.target, 0.5);
  const Eigen::VectorXd x = test::wobbleMotion(p, 0.1, 1.2, 3u);
  EvaluateOptions o;
  o.method = EvaluationMethod::grid;
  o.grid_points = 3;
  const Evaluation ev = evaluate(p, x, o);
  ASSERT_EQ(ev.instant_values.size(), 1u);
  const BSpline spline = p.spline(x);
  const double T = p.duration(x), t = ir.at * T, h = 1e-5;
  Data<double> data(p.model());
  const auto pos = [&](double tt) {
    forwardKinematics(p.model(), data, Eigen::VectorXd(spline.evaluateAtTime(tt, T, 0)));
    return framePlacement(p.model(), data, ir.frame).translation[ir.component];
  };
  const double fd = (pos(t + h) - pos(t - h)) / (2 * h);
  EXPECT_NEAR(ev.instant_values[0], fd, 1e-6 * std::max(1.0, std::fabs(fd)));
  EXPECT_DOUBLE_EQ(ev.instant_margin[0],
                   ir.tolerance - std::fabs(ev.instant_values[0] - ir.target));
}

TEST(Evaluate, CoarseGridWithEmptyIntervalsReportsNoFalseViolation) {
  // 5 grid instants on 10 intervals leave intervals without a sample. The grid method knows
  // nothing there; it must not report a violation (a -inf margin) for a motion whose samples
  // are all within the bounds.
  const Problem p = dataProblem("kick_continuous.yaml");
  const Eigen::VectorXd x = feasibleKick(p);
  EvaluateOptions o;
  o.method = EvaluationMethod::grid;
  o.grid_points = 5;
  const Evaluation ev = evaluate(p, x, o);
  std::string wrong;
  for (std::size_t r = 0; r < p.rows().size(); ++r) {
    if (!(std::isfinite(ev.worst_margin[r]) && ev.worst_margin[r] >= 0.0)) {
      wrong += " " + p.rows()[r].name + " (" + std::to_string(ev.worst_margin[r]) + ")";
    }
  }
  EXPECT_EQ(wrong, "") << "rows reported violated by a 5-point grid on a feasible motion";
  // With a sample in every interval (10 points on 10 intervals) the same rows are all fine.
  o.grid_points = 10;
  for (double m : evaluate(p, x, o).worst_margin) EXPECT_GE(m, 0.0);
}

TEST(Evaluate, RejectsUnsupportedOrder) {
  const Problem p = dataProblem("planar_reach.yaml");
  EvaluateOptions o;
  o.taylor_order = 7;
  EXPECT_THROW(evaluate(p, p.initialGuess(), o), std::invalid_argument);
  EXPECT_THROW(rowModels(p, p.initialGuess(), 99, 10, RemainderMode::none), std::invalid_argument);
}

TEST(Evaluate, SmallProblemsContainDenseSamples) {
  // The planar arm (closed-form-checked dynamics in the dynamics tests) and the 7-DoF arm,
  // through the same pipeline, with subdivided intervals.
  for (const char* name : {"planar_reach.yaml", "arm7_reach.yaml"}) {
    SCOPED_TRACE(name);
    ProblemSpec spec = test::dataSpec(name);
    spec.evaluation.subdivisions = 3;
    const Problem p(spec);
    EXPECT_EQ(p.numIntervals(), 3 * p.numSpans());
    const Eigen::VectorXd x = test::wobbleMotion(p, 0.4, 0.9, 11u);
    for (int order : {5, 10}) {
      EvaluateOptions o;
      o.taylor_order = order;
      expectEnclosuresContainSamples(p, x, evaluate(p, x, o), kDenseSamples);
    }
    EvaluateOptions o;
    o.method = EvaluationMethod::interval;
    o.interval_depth = 3;
    expectEnclosuresContainSamples(p, x, evaluate(p, x, o), kDenseSamples);
  }
}

// robot.frames: the rows on declared frames (the biped's soles and a toe on a sole) are the
// kinematics of those frames written into the URDF as links on fixed joints (urdfdom's reading,
// the URDF walk's placement: none of addFrame), and their enclosures hold dense samples.
TEST(Evaluate, RowsOnDeclaredFramesAreTheirKinematics) {
  const Problem p = dataProblem("ankle_biped_step.yaml");
  std::ifstream in(std::string(SIPLINE_SIP_TEST_DATA) + "/../../dynamics/data/ankle_biped.urdf");
  std::stringstream xml;
  xml << in.rdbuf();
  std::string urdf = xml.str();
  urdf.replace(
      urdf.find("</robot>"), 8,
      "<link name=\"r_sole\"/><joint name=\"rs\" type=\"fixed\"><parent link=\"r_ankle\"/>"
      "<child link=\"r_sole\"/><origin xyz=\"0.03 0 -0.08\"/></joint>"
      "<link name=\"l_sole\"/><joint name=\"ls\" type=\"fixed\"><parent link=\"l_ankle\"/>"
      "<child link=\"l_sole\"/><origin xyz=\"0.03 0 -0.08\" rpy=\"-0.03 -0.05 0\"/></joint>"
      "<link name=\"l_toe\"/><joint name=\"lt\" type=\"fixed\"><parent link=\"l_sole\"/>"
      "<child link=\"l_toe\"/><origin xyz=\"0.08 0 0\"/></joint></robot>");
  const Model ref = Model::fromUrdf(urdf, "r_ankle");
  ASSERT_EQ(ref.jointNames(), p.model().jointNames());
  const Eigen::VectorXd x = test::wobbleMotion(p, 0.15, 1.2, 5u);
  test::Sampler s(p, x);
  Data<double> data(ref);
  const int box = test::rowIndex(p, "frame_box[l_toe].z");
  ASSERT_GE(box, 0);
  for (int k = 0; k <= 50; ++k) {
    const double t = s.duration * k / 50;
    const auto in_t = jointStateAt(s.spline, s.duration, t);
    const auto& ex = s.at(t);
    forwardKinematics(ref, data, in_t[0], in_t[1]);
    EXPECT_NEAR(ex.rows[static_cast<std::size_t>(box)],
                framePlacement(ref, data, ref.frameIndex("l_toe")).translation.z(), 1e-14);
  }
  // The instant row: the declared l_sole's velocity at T / 2.
  const Evaluation ev = evaluate(p, x, EvaluateOptions{});
  const auto in_mid = jointStateAt(s.spline, s.duration, 0.5 * s.duration);
  forwardKinematics(ref, data, in_mid[0], in_mid[1]);
  ASSERT_EQ(ev.instant_values.size(), 1u);
  EXPECT_NEAR(ev.instant_values[0], frameVelocity(ref, data, ref.frameIndex("l_sole")).linear.x(),
              1e-12);
  for (int order : {5, 10}) {
    EvaluateOptions o;
    o.taylor_order = order;
    expectEnclosuresContainSamples(p, x, evaluate(p, x, o), kDenseSamples);
  }
}

}  // namespace
}  // namespace sipline::sip
