// sipline/sip/testing.hpp: the public interval block is the optimiser's own.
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

}  // namespace
}  // namespace sipline::sip
