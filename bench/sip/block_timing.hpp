// Shared by the sip and peer benchmarks: medians, process CPU time and the timing of residual
// blocks' Jacobians.
#pragma once

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <thread>
#include <vector>

#include <sipline/sip.hpp>

#include <sipline/sip/testing.hpp>  // the optimiser's residual blocks

namespace sipline::sip::bench {

// CPU time of this process so far (user + system) [s].
inline double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// One evaluation with Jacobians of every block at x, timed `repeats` times after a warm-up run;
// the median in seconds. The output (values and Jacobian blocks, ~1 MB per interval block) is
// allocated once, outside the timed runs, as Ceres allocates its own. With threads > 1 the blocks
// are split into that many contiguous runs, each evaluated on its own thread (as Ceres' parallel
// evaluation splits them).
inline double timeBlockJacobians(const Problem& p, const Eigen::VectorXd& x,
                                 const std::vector<testing::IntervalBlock>& blocks, int repeats,
                                 int threads = 1) {
  struct Output {
    std::vector<const double*> params;
    std::vector<std::vector<double>> jac;
    std::vector<double*> jp;
    std::vector<double> values;
  };
  std::vector<Output> out(blocks.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const auto& b = blocks[i];
    for (int blk : b.blocks()) {
      out[i].params.push_back(x.data() + p.blockOffset(blk));
      out[i].jac.emplace_back(static_cast<std::size_t>(b.numRows() * p.blockSizes()[blk]));
    }
    for (auto& j : out[i].jac) out[i].jp.push_back(j.data());
    out[i].values.resize(static_cast<std::size_t>(b.numRows()));
  }
  const auto run = [&](std::size_t first, std::size_t last) {
    for (std::size_t i = first; i < last; ++i) {
      blocks[i].evaluate(out[i].params, out[i].values.data(), &out[i].jp);
    }
  };
  const auto parts = static_cast<std::size_t>(std::max(1, threads));
  std::vector<double> t;
  for (int r = 0; r <= repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    for (std::size_t k = 1; k < parts; ++k) {
      pool.emplace_back(run, k * blocks.size() / parts, (k + 1) * blocks.size() / parts);
    }
    run(0, blocks.size() / parts);
    for (auto& th : pool) th.join();
    if (r > 0)
      t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return median(t);
}

}  // namespace sipline::sip::bench
