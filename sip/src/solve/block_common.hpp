// What every residual block of the optimiser shares (private to sip): the scalar type's constant
// and seeded variable, the local layout of the parameter blocks a block uses, and evaluation in
// passes of kJetChunk forward-mode directions (values in double, Jacobians from Jets).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "rows/jet.hpp"
#include "sipline/sip/problem.hpp"
#include "solve/alm.hpp"

namespace sipline::sip::detail {

// A residual block that can describe its rows.
class LabelledBlock : public ResidualBlock {
 public:
  std::string label(int row) const override = 0;
};

// The scalar type's constant and seeded variable.
template <class T>
inline T constant(double v) {
  return T(v);
}
template <class T>
inline T variable(double v, int local, int pass_start) {
  if constexpr (std::is_same_v<T, double>) {
    (void)local;
    (void)pass_start;
    return v;
  } else {
    T j(v);
    const int k = local - pass_start;
    if (k >= 0 && k < kJetChunk) j.v[k] = 1.0;
    return j;
  }
}
template <class T>
inline double valueOf(const T& x) {
  if constexpr (std::is_same_v<T, double>) {
    return x;
  } else {
    return x.a;
  }
}

// The parameter blocks of control-point columns `cols` (sorted, unique; fixed columns have none),
// then the duration's block: what a block whose rows depend on those columns and T uses.
inline std::vector<int> parameterBlocksOf(const Problem& p, const std::vector<int>& cols) {
  std::vector<int> used;
  for (int c : cols) {
    if (p.columnBlock(c) >= 0) used.push_back(p.columnBlock(c));
  }
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  used.push_back(p.durationBlock());
  return used;
}

// Local variables of a block set: entries of each used parameter block, in order.
struct LocalLayout {
  std::vector<int> blocks;  // parameter blocks (T last)
  std::vector<int> offset;  // local offset of each used block
  int size = 0;
  explicit LocalLayout(const Problem& p, std::vector<int> used) : blocks(std::move(used)) {
    for (int b : blocks) {
      offset.push_back(size);
      size += p.blockSizes()[b];
    }
  }
  int position(int block) const {
    const auto it = std::find(blocks.begin(), blocks.end(), block);
    return it == blocks.end() ? -1 : static_cast<int>(it - blocks.begin());
  }
};

// Writes the derivative parts of `values` (pass covering locals [start, start + kJetChunk)).
template <class T>
inline void scatterJacobian(const std::vector<T>& values, const LocalLayout& layout,
                            const Problem& p, int start, const std::vector<double*>& jacobians) {
  if constexpr (!std::is_same_v<T, double>) {
    const int rows = static_cast<int>(values.size());
    for (std::size_t bp = 0; bp < layout.blocks.size(); ++bp) {
      double* jac = jacobians[bp];
      if (jac == nullptr) continue;
      const int bs = p.blockSizes()[layout.blocks[bp]];
      for (int e = 0; e < bs; ++e) {
        const int k = layout.offset[bp] + e - start;
        if (k < 0 || k >= kJetChunk) continue;
        for (int r = 0; r < rows; ++r) jac[r * bs + e] = values[static_cast<std::size_t>(r)].v[k];
      }
    }
  }
}

// evaluate() of a block whose run<T>(params, start, &out) computes its rows in scalar type T:
// values only in double; with Jacobians, in passes of kJetChunk seeded locals (starting at
// `start`), values from the first pass. False when a value is not finite (Ceres rejects the step).
template <class Run>
inline bool evaluateInPasses(const Run& run, const LocalLayout& layout, const Problem& p, int rows,
                             double* values, const std::vector<double*>* jacobians) {
  if (jacobians == nullptr) {
    std::vector<double> v;
    run(&v, 0);
    std::copy(v.begin(), v.end(), values);
  } else {
    std::vector<Jet> v;
    for (int start = 0; start < layout.size; start += kJetChunk) {
      run(&v, start);
      if (start == 0) {
        for (std::size_t r = 0; r < v.size(); ++r) values[r] = v[r].a;
      }
      scatterJacobian(v, layout, p, start, *jacobians);
    }
  }
  return std::all_of(values, values + rows, [](double x) { return std::isfinite(x); });
}

}  // namespace sipline::sip::detail
