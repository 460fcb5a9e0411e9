// sipline/sip/testing.hpp: the public blocks, row values and offset-box models are the
// library's own.
#include "sipline/sip/testing.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "solve/blocks.hpp"
#include "test_support.hpp"

namespace sipline::sip {
namespace {

using ::testing::HasSubstr;

TEST(TestingIntervalBlock, IsTheOptimisersBlockOfTheInterval) {
  // The kick's interval 3 at the initial guess moved off its start: the same parameter blocks,
  // values and Jacobians, bit for bit, as the block plan() builds (analytic Jacobians).
  const Problem p = test::dataProblem("kick_continuous.yaml");
  Eigen::VectorXd x = p.initialGuess();
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += 1e-2 * std::sin(0.7 * static_cast<double>(i));
  const int interval = 3;
  const testing::IntervalBlock pub(p, interval, 5, JacobianMode::analytic);
  detail::ResidualOptions o;
  o.taylor_order = 5;
  o.jacobian = JacobianMode::analytic;
  const auto own = detail::makeIntervalResidual(p, interval, o, nullptr);
  ASSERT_EQ(pub.blocks(), own->blocks());
  ASSERT_EQ(pub.numRows(), own->numRows());
  std::vector<const double*> params;
  std::vector<std::vector<double>> ja, jb;
  std::vector<double*> pa, pb;
  for (int b : pub.blocks()) {
    params.push_back(x.data() + p.blockOffset(b));
    ja.emplace_back(static_cast<std::size_t>(pub.numRows() * p.blockSizes()[b]));
    jb.emplace_back(ja.back().size());
  }
  for (std::size_t k = 0; k < ja.size(); ++k) {
    pa.push_back(ja[k].data());
    pb.push_back(jb[k].data());
  }
  std::vector<double> va(static_cast<std::size_t>(pub.numRows())), vb(va.size());
  ASSERT_TRUE(pub.evaluate(params, va.data(), &pa));
  ASSERT_TRUE(own->evaluate(params, vb.data(), &pb));
  EXPECT_EQ(va, vb);
  EXPECT_EQ(ja, jb);
  double largest = 0.0;
  for (const auto& j : ja) {
    for (double v : j) largest = std::max(largest, std::abs(v));
  }
  EXPECT_GT(largest, 0.0);  // the Jacobians were written
}

TEST(TestingIntervalBlock, RefusesAnIntervalOutsideTheProblemAndAnOrderNotBuilt) {
  const Problem p = test::dataProblem("kick_continuous.yaml");
  EXPECT_THAT([&] { testing::IntervalBlock(p, p.numIntervals(), 5, JacobianMode::jet); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("outside [0, ")));
  EXPECT_THAT([&] { testing::IntervalBlock(p, -1, 5, JacobianMode::jet); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("interval -1")));
  EXPECT_THAT([&] { testing::IntervalBlock(p, 0, 13, JacobianMode::jet); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("Taylor order")));
}

TEST(TestingGridBlocks, AreTheOptimisersGridBlocks) {
  // The grid method's blocks of the step (extra contacts) at a moved initial guess: the same
  // rows, kinds, labels and values as makeGridResiduals, makeInstantResiduals and
  // makeDerivativeLimitResiduals give.
  const Problem p = Problem::load(test::examplePath("step.yaml"));
  Eigen::VectorXd x = p.initialGuess();
  for (Eigen::Index i = 0; i < x.size(); ++i) x[i] += 1e-2 * std::cos(0.3 * static_cast<double>(i));
  auto tightening = std::make_shared<detail::Tightening>();
  tightening->objective_scale = 0.5;
  std::vector<std::shared_ptr<detail::ResidualBlock>> own =
      detail::makeGridResiduals(p, 7, tightening);
  std::vector<testing::Block> pub = testing::gridBlocks(p, 7, 0.5);
  for (auto& b : detail::makeInstantResiduals(p, 1e-6)) own.push_back(b);
  for (auto& b : testing::instantBlocks(p, 1e-6)) pub.push_back(b);
  for (auto& b : detail::makeDerivativeLimitResiduals(p, 0.01)) own.push_back(b);
  for (auto& b : testing::derivativeLimitBlocks(p, 0.01)) pub.push_back(b);
  ASSERT_EQ(pub.size(), own.size());
  int objective_rows = 0;
  for (std::size_t k = 0; k < own.size(); ++k) {
    ASSERT_EQ(pub[k].blocks(), own[k]->blocks());
    ASSERT_EQ(pub[k].numRows(), own[k]->numRows());
    std::vector<const double*> params;
    for (int b : pub[k].blocks()) params.push_back(x.data() + p.blockOffset(b));
    std::vector<double> va(static_cast<std::size_t>(pub[k].numRows())), vb(va.size());
    ASSERT_TRUE(pub[k].evaluate(params, va.data(), nullptr));
    ASSERT_TRUE(own[k]->evaluate(params, vb.data(), nullptr));
    EXPECT_EQ(va, vb);
    for (int r = 0; r < own[k]->numRows(); ++r) {
      EXPECT_EQ(pub[k].label(r), detail::describeRow(*own[k], r));
      const detail::RowKind kind = own[k]->kind(r);
      EXPECT_EQ(pub[k].kind(r) == testing::BlockRow::objective, kind == detail::RowKind::objective);
      EXPECT_EQ(pub[k].kind(r) == testing::BlockRow::equality, kind == detail::RowKind::equality);
      objective_rows += kind == detail::RowKind::objective ? 1 : 0;
    }
  }
  EXPECT_GT(objective_rows, 0);
}

TEST(TestingRowValues, AreTheRowExpressionsAtAnInstant) {
  // The step's rows at t = 0.4 T with its contact spline: rowValues on double is
  // computeExpressions; on the Jet its values are the same and its derivative along q_0 is
  // the rows' central difference.
  const Problem p = Problem::load(test::examplePath("step.yaml"));
  const Eigen::VectorXd x = p.initialGuess();
  const BSpline spline = p.spline(x);
  const BSpline contact_spline = p.contactSpline(x);
  const double T = p.duration(x), t = 0.4 * T;
  const auto in = detail::jointStateAt(spline, T, t);
  const detail::ContactInputs<double> cin = detail::contactStateAt(p, &contact_spline, T, t, -1);
  detail::Expressions<double> ex;
  detail::Workspace<double> ws(p.model());
  detail::computeExpressions(p, in[0], in[1], in[2], in[3], cin, ws, &ex);
  const testing::ContactState<double> state{cin.active, cin.value, cin.rate};
  const std::vector<double> rows = testing::rowValues(p, in[0], in[1], in[2], in[3], state);
  EXPECT_EQ(rows, ex.rows);
  ASSERT_EQ(rows.size(), p.rows().size());

  const auto jets = [](const Eigen::VectorXd& v) {
    VectorX<testing::Jet> j(v.size());
    for (Eigen::Index i = 0; i < v.size(); ++i) j[i] = testing::Jet(v[i]);
    return j;
  };
  VectorX<testing::Jet> q = jets(in[0]);
  q[0].v[0] = 1.0;
  const testing::ContactState<testing::Jet> jstate{cin.active, jets(cin.value), jets(cin.rate)};
  const std::vector<testing::Jet> d =
      testing::rowValues(p, q, jets(in[1]), jets(in[2]), jets(in[3]), jstate);
  const double h = 1e-6;
  Eigen::VectorXd qp = in[0], qm = in[0];
  qp[0] += h;
  qm[0] -= h;
  const std::vector<double> rp = testing::rowValues(p, qp, in[1], in[2], in[3], state);
  const std::vector<double> rm = testing::rowValues(p, qm, in[1], in[2], in[3], state);
  double largest = 0.0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    EXPECT_EQ(d[r].a, rows[r]) << "row " << r;
    const double fd = (rp[r] - rm[r]) / (2 * h);
    EXPECT_NEAR(d[r].v[0], fd, 1e-5 * (1.0 + std::abs(fd))) << "row " << r;
    largest = std::max(largest, std::abs(d[r].v[0]));
  }
  EXPECT_GT(largest, 0.0);  // some row depends on q_0
}

TEST(TestingOffsetBox, LiftsAQuadraticExactlyAndBoundsIt) {
  // A quadratic in the offset, G(t, s) = 1 + t + 2 s_0 - s_1^2 + 3 s_0 s_2, given by its values
  // at offsetNodes() as constant-in-s Taylor models in t on [0, 1]: the lifted model's bound
  // holds every sample and is no wider than the true range plus its splitting slack.
  const Interval time(0.0, 1.0);
  const auto& nodes = testing::offsetNodes();
  std::vector<testing::TaylorModel10> q;
  const auto g = [](double t, const std::array<int, 3>& s) {
    return 1.0 + t + 2.0 * s[0] - s[1] * s[1] + 3.0 * s[0] * s[2];
  };
  for (const auto& s : nodes) {
    q.push_back(testing::TaylorModel10::identity(time) + g(0.0, s));
  }
  std::array<const testing::TaylorModel10*, 10> qp{};
  for (std::size_t k = 0; k < 10; ++k) qp[k] = &q[k];
  const BoxDomain<4> box(
      std::array<Interval, 4>{time, Interval(-1.0, 1.0), Interval(-1.0, 1.0), Interval(-1.0, 1.0)});
  const TaylorModelN<10, 4> lifted = testing::liftOffsetQuadratic(qp, box);
  const Interval b = testing::offsetQuadraticBound(lifted);
  // Sampled at t in {0, 1} and s in {-1, 0, 1}^3, where this G's extremes lie (affine in t, a
  // concave square in s_1, bilinear in s_0, s_2).
  double lo = INFINITY, hi = -INFINITY;
  for (double t : {0.0, 1.0}) {
    for (int a = -1; a <= 1; ++a) {
      for (int c = -1; c <= 1; ++c) {
        for (int e = -1; e <= 1; ++e) {
          const double v = g(t, {a, c, e});
          lo = std::min(lo, v);
          hi = std::max(hi, v);
          EXPECT_LE(b.lower(), v);
          EXPECT_GE(b.upper(), v);
        }
      }
    }
  }
  EXPECT_LE(b.upper() - b.lower(), 1.5 * (hi - lo));
}

}  // namespace
}  // namespace sipline::sip
