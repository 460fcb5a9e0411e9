// The augmented-Lagrangian solver (sip/src/solve/alm.hpp) with residual blocks handed to Ceres
// compressed (AlmOptions::compress_blocks: the QR factor of [J r] over the rows that are not
// identically zero, handed to Ceres in bands, one per parameter block) and as they are: the two
// give the same steps, so the same iterations and the same solution, on a small nonlinear
// least-squares problem with equality and inequality rows (many of them inactive) and on a real
// plan.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "solve/alm.hpp"
#include "test_support.hpp"

namespace sipline::sip {
namespace {

using detail::AlmProblem;
using detail::ResidualBlock;
using detail::RowKind;

// x in R^7 as blocks {3, 4}. Rows: 40 nonlinear objective rows a_k^T x + 0.3 sin(x_k) - b_k,
// one equality x_0 + x_3 = 0.5, the inequality |x|^2 <= 1.2 and 30 linear inequalities
// c_k^T x <= d_k, most of them inactive at the solution.
// Coupled: x_5 and x_6 enter only as their sum (J has two equal columns: the Gram matrix is
// singular and the compressed factor comes from the QR fallback).
class ToyBlock final : public ResidualBlock {
 public:
  explicit ToyBlock(bool coupled = false) : coupled_(coupled) {
    std::mt19937 rng(7);
    std::normal_distribution<double> n(0.0, 1.0);
    a_ = Eigen::MatrixXd::NullaryExpr(40, 7, [&] { return n(rng); });
    b_ = Eigen::VectorXd::NullaryExpr(40, [&] { return 2.0 * n(rng); });
    c_ = Eigen::MatrixXd::NullaryExpr(30, 7, [&] { return n(rng); });
    d_ = Eigen::VectorXd::NullaryExpr(30, [&] { return 0.5 + std::fabs(n(rng)); });
  }
  int numRows() const override { return 40 + 1 + 1 + 30; }
  const std::vector<int>& blocks() const override { return blocks_; }
  RowKind kind(int row) const override {
    if (row < 40) return RowKind::objective;
    return row == 40 ? RowKind::equality : RowKind::inequality;
  }
  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    Eigen::VectorXd x(7);
    for (int i = 0; i < 3; ++i) x[i] = params[0][i];
    for (int i = 0; i < 4; ++i) x[3 + i] = params[1][i];
    if (coupled_) {
      x[5] += x[6];
      x[6] = 0.0;
    }
    Eigen::MatrixXd j = Eigen::MatrixXd::Zero(numRows(), 7);
    for (int k = 0; k < 40; ++k) {
      values[k] = a_.row(k).dot(x) + 0.3 * std::sin(x[k % 7]) - b_[k];
      j.row(k) = a_.row(k);
      j(k, k % 7) += 0.3 * std::cos(x[k % 7]);
    }
    values[40] = x[0] + x[3] - 0.5;
    j(40, 0) = j(40, 3) = 1.0;
    values[41] = x.squaredNorm() - 1.2;
    j.row(41) = 2.0 * x.transpose();
    for (int k = 0; k < 30; ++k) {
      values[42 + k] = c_.row(k).dot(x) - d_[k];
      j.row(42 + k) = c_.row(k);
    }
    if (coupled_) j.col(6) = j.col(5);
    if (jacobians != nullptr) {
      for (int r = 0; r < numRows(); ++r) {
        for (int i = 0; i < 3; ++i) (*jacobians)[0][r * 3 + i] = j(r, i);
        for (int i = 0; i < 4; ++i) (*jacobians)[1][r * 4 + i] = j(r, 3 + i);
      }
    }
    return true;
  }

 private:
  bool coupled_;
  std::vector<int> blocks_{0, 1};
  Eigen::MatrixXd a_, c_;
  Eigen::VectorXd b_, d_;
};

AlmResult solveToy(bool compress, double lower = -10.0, bool coupled = false, double upper = 10.0) {
  AlmProblem problem({3, 4});
  problem.setBounds(Eigen::VectorXd::Constant(7, lower), Eigen::VectorXd::Constant(7, upper));
  problem.add(std::make_shared<ToyBlock>(coupled));
  AlmOptions o;
  o.progress = AlmOptions::Progress::quiet;
  o.compress_blocks = compress;
  o.constraint_tolerance = 1e-5;
  return problem.solve(Eigen::VectorXd::Constant(7, 0.1), o);
}

TEST(Alm, CompressedBlocksTakeTheSameStepsAsTheRows) {
  const AlmResult rows = solveToy(false), compressed = solveToy(true);
  ASSERT_EQ(rows.status, AlmStatus::converged)
      << rows.outer_iterations << " outer, violation " << rows.max_violation << ", objective "
      << rows.objective;
  EXPECT_EQ(compressed.status, rows.status);
  EXPECT_EQ(compressed.outer_iterations, rows.outer_iterations);
  EXPECT_EQ(compressed.total_inner_iterations, rows.total_inner_iterations);
  EXPECT_LE((compressed.x - rows.x).lpNorm<Eigen::Infinity>(), 1e-8);
  EXPECT_NEAR(compressed.objective, rows.objective, 1e-9 * std::fabs(rows.objective));
  // The equality holds, some inequality binds and many are inactive (rows the compressed factor
  // leaves out).
  const ToyBlock toy;
  Eigen::VectorXd v(toy.numRows());
  ASSERT_TRUE(toy.evaluate({rows.x.data(), rows.x.data() + 3}, v.data(), nullptr));
  EXPECT_NEAR(v[40], 0.0, 1e-5);
  const Eigen::VectorXd g = v.tail(31);
  EXPECT_NEAR(g.maxCoeff(), 0.0, 1e-5);
  EXPECT_GE((g.array() < -0.1).count(), 10);
}

TEST(Alm, CompressedBlocksKeepActiveBounds) {
  // A lower bound that binds: Ceres' bound handling sees the same model either way.
  const AlmResult rows = solveToy(false, -0.2), compressed = solveToy(true, -0.2);
  EXPECT_EQ(compressed.status, rows.status);
  EXPECT_EQ(compressed.total_inner_iterations, rows.total_inner_iterations);
  EXPECT_LE((compressed.x - rows.x).lpNorm<Eigen::Infinity>(), 1e-8);
  EXPECT_GE(rows.x.minCoeff(), -0.2);
  EXPECT_NEAR(rows.x.minCoeff(), -0.2, 1e-9);
}

TEST(Alm, CompressedRankDeficientBlocksTakeTheSameSteps) {
  const AlmResult rows = solveToy(false, -10.0, true), compressed = solveToy(true, -10.0, true);
  EXPECT_EQ(compressed.status, rows.status);
  EXPECT_EQ(compressed.total_inner_iterations, rows.total_inner_iterations);
  EXPECT_LE((compressed.x - rows.x).lpNorm<Eigen::Infinity>(), 1e-7);
  EXPECT_NEAR(compressed.objective, rows.objective, 1e-9 * std::fabs(rows.objective));
}

// Rows c^T x <= 100 on a box of half-width 1: every row inactive at every point.
class SlackBlock final : public ResidualBlock {
 public:
  int numRows() const override { return 20; }
  const std::vector<int>& blocks() const override { return blocks_; }
  RowKind kind(int) const override { return RowKind::inequality; }
  bool evaluate(const std::vector<const double*>& params, double* values,
                const std::vector<double*>* jacobians) const override {
    for (int r = 0; r < numRows(); ++r) {
      values[r] = params[0][r % 3] - 100.0;
      if (jacobians != nullptr) {
        for (int i = 0; i < 3; ++i) (*jacobians)[0][r * 3 + i] = i == r % 3 ? 1.0 : 0.0;
      }
    }
    return true;
  }

 private:
  std::vector<int> blocks_{0};
};

TEST(Alm, CompressedBlocksWithEveryRowInactive) {
  // A block of 20 rows for 3 variables, none of them ever active: its factor is empty.
  for (bool compress : {false, true}) {
    AlmProblem problem({3, 4});
    problem.setBounds(Eigen::VectorXd::Constant(7, -1.0), Eigen::VectorXd::Constant(7, 1.0));
    problem.add(std::make_shared<ToyBlock>());
    problem.add(std::make_shared<SlackBlock>());
    AlmOptions o;
    o.progress = AlmOptions::Progress::quiet;
    o.compress_blocks = compress;
    o.constraint_tolerance = 1e-5;
    const AlmResult r = problem.solve(Eigen::VectorXd::Constant(7, 0.1), o);
    const AlmResult ref = solveToy(compress, -1.0, false, 1.0);
    EXPECT_EQ(r.status, ref.status);
    EXPECT_EQ(r.total_inner_iterations, ref.total_inner_iterations);
    EXPECT_LE((r.x - ref.x).lpNorm<Eigen::Infinity>(), 1e-9);
  }
}

TEST(Alm, CompressedBlocksPlanTheSameMotion) {
  // A real plan: the planar arm's swing (one interval block per span, many inactive rows).
  const Problem p = test::dataProblem("planar_swing.yaml");
  PlanOptions o = p.spec().plan;
  o.alm.progress = AlmOptions::Progress::quiet;
  o.alm.compress_blocks = false;
  const PlanResult rows = plan(p, o);
  o.alm.compress_blocks = true;
  const PlanResult compressed = plan(p, o);
  ASSERT_EQ(rows.status, PlanStatus::converged_certified);
  EXPECT_EQ(compressed.status, rows.status);
  EXPECT_EQ(compressed.alm.outer_iterations, rows.alm.outer_iterations);
  EXPECT_EQ(compressed.alm.total_inner_iterations, rows.alm.total_inner_iterations);
  EXPECT_LE((compressed.x - rows.x).lpNorm<Eigen::Infinity>(), 1e-7);
  EXPECT_NEAR(compressed.objective, rows.objective, 1e-8 * std::fabs(rows.objective));
}

TEST(Alm, StopAfterEndsTheSolveAtTheIterationItNames) {
  // stop_after sees each outer iteration that neither converged nor ran out of time, with its
  // end point; true stops the solve there (status stopped), its end point the result's x.
  AlmProblem problem({3, 4});
  problem.setBounds(Eigen::VectorXd::Constant(7, -10.0), Eigen::VectorXd::Constant(7, 10.0));
  problem.add(std::make_shared<ToyBlock>());
  AlmOptions o;
  o.progress = AlmOptions::Progress::quiet;
  o.constraint_tolerance = 1e-5;
  const AlmResult full = problem.solve(Eigen::VectorXd::Constant(7, 0.1), o);
  ASSERT_EQ(full.status, AlmStatus::converged);
  ASSERT_GE(full.outer_iterations, 3);
  std::vector<int> seen;
  Eigen::VectorXd at;
  const AlmResult stopped = problem.solve(Eigen::VectorXd::Constant(7, 0.1), o, {}, {},
                                          [&](const AlmIteration& it, const Eigen::VectorXd& x) {
                                            seen.push_back(it.outer);
                                            at = x;
                                            return it.outer == 2;
                                          });
  EXPECT_EQ(stopped.status, AlmStatus::stopped);
  EXPECT_STREQ(toString(stopped.status), "stopped");
  EXPECT_EQ(stopped.outer_iterations, 2);
  EXPECT_EQ(seen, (std::vector<int>{1, 2}));
  EXPECT_EQ(stopped.x, at);
  // The same iterates as the solve without it, up to there.
  EXPECT_EQ(stopped.history[1].max_violation, full.history[1].max_violation);
  // Never asking to stop changes nothing: the converged iteration is not shown to it.
  seen.clear();
  const AlmResult asked = problem.solve(Eigen::VectorXd::Constant(7, 0.1), o, {}, {},
                                        [&](const AlmIteration& it, const Eigen::VectorXd&) {
                                          seen.push_back(it.outer);
                                          return false;
                                        });
  EXPECT_EQ(asked.status, AlmStatus::converged);
  EXPECT_EQ(asked.x, full.x);
  EXPECT_EQ(static_cast<int>(seen.size()), full.outer_iterations - 1);
}

TEST(Alm, SafeguardedPenaltyWaitsForTheInnerSolve) {
  // The planar arm's swing with 3 Ceres iterations per outer iteration: most inner solves stop
  // while still descending. The classical rule raises rho at every outer iteration whose
  // violation did not shrink 4x: rho reaches its cap with the violation still large and the
  // feasible problem ends infeasible. Safeguarded, those iterations keep rho, and the plan
  // converges and certifies.
  const Problem p = test::dataProblem("planar_swing.yaml");
  PlanOptions o = p.spec().plan;
  o.alm.progress = AlmOptions::Progress::quiet;
  o.alm.max_inner_iterations = 3;
  o.alm.safeguard_penalty = false;
  o.max_subdivisions = 1;  // no refined solve after the first
  // The ALM's rule alone: the first solve's iterations (a continuation may follow it).
  std::vector<AlmIteration> first;
  bool later = false;
  const PlanResult naive = plan(p, o, nullptr, [&](const AlmIteration& it) {
    later = later || (!first.empty() && it.outer == 1);
    if (!later) first.push_back(it);
  });
  ASSERT_FALSE(naive.refinements.empty());
  // Stopped at the penalty cap with the violation not shrinking (AlmStatus::infeasible), without
  // evidence of a conflict in the motion's samples: not_converged.
  EXPECT_EQ(naive.refinements.front().status, PlanStatus::not_converged)
      << toString(naive.refinements.front().status);
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first.back().penalty, o.alm.max_penalty);
  o.alm.safeguard_penalty = true;
  const PlanResult guarded = plan(p, o);
  EXPECT_EQ(guarded.status, PlanStatus::converged_certified)
      << toString(guarded.alm.status) << " after " << guarded.alm.outer_iterations
      << " outer iterations, violation " << guarded.alm.max_violation;
  // An increase waits for an inner solve that met its tolerance, or for 3 deferred outer
  // iterations in a row: some outer iteration kept rho although its violation did not shrink 4x.
  bool kept = false;
  for (std::size_t k = 1; k + 1 < guarded.alm.history.size(); ++k) {
    const auto& h = guarded.alm.history;
    if (h[k].max_violation > 0.25 * h[k - 1].max_violation && h[k + 1].penalty == h[k].penalty) {
      kept = true;
    }
  }
  EXPECT_TRUE(kept);
}

TEST(Alm, AFixedDurationIsHeldWhileTheRestMoves) {
  // duration.min = duration.max: T's bounds meet. Ceres takes no step in a box of width 0 (its
  // solves ended at once, 0 inner iterations, and the plan stalled); the coordinate is held
  // constant instead and the others are optimised.
  ProblemSpec s = test::dataSpec("planar_swing.yaml");
  s.duration.min = s.duration.max = s.duration.initial = 1.5;
  const Problem p(std::move(s));
  PlanOptions o = p.spec().plan;
  o.alm.progress = AlmOptions::Progress::quiet;
  const PlanResult r = plan(p, o);
  EXPECT_EQ(r.status, PlanStatus::converged_certified) << toString(r.status);
  EXPECT_GT(r.alm.total_inner_iterations, 0);
  EXPECT_EQ(p.duration(r.x), 1.5);
}

}  // namespace
}  // namespace sipline::sip
