// What every residual block of the optimiser shares (private to sip): the scalar type's constant
// and seeded variable, the local layout of the parameter blocks a block uses, and evaluation in
// passes of kJetChunk forward-mode directions (values in double, Jacobians from Jets).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "rows/expressions.hpp"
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

// With the wrench blocks of the extra contacts in their phase at u (those of their wrench points
// among `cols`), sorted, T last.
inline std::vector<int> parameterBlocksAt(const Problem& p, const std::vector<int>& cols,
                                          double u) {
  std::vector<int> used = parameterBlocksOf(p, cols);
  used.pop_back();
  for (const ExtraContact& c : p.contacts()) {
    if (!c.activeAt(u)) continue;
    for (std::size_t w = 0; w < c.wrench_points.size(); ++w) {
      if (std::find(cols.begin(), cols.end(), c.wrench_points[w]) != cols.end()) {
        used.push_back(c.wrench_blocks[w]);
      }
    }
  }
  std::sort(used.begin(), used.end());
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

// The extra contacts' inputs at one instant (computeExpressions): for the contacts with
// active[c], the value and time derivative of each contact-spline row from the control points of
// `cols` — a wrench point's entries as the scalars of its block (times Problem::wrenchUnit()),
// the envelope's fixed 0 or 1 — with basis(d, col) the d-th u-derivative (d = 0, 1) of basis
// function col there and inv_t = 1 / T.
template <class T, class Basis>
ContactInputs<T> contactInputsAt(const Problem& p, const std::vector<char>& active,
                                 const std::vector<int>& cols, const Basis& basis, const T& inv_t,
                                 const LocalLayout& layout,
                                 const std::vector<const double*>& params, int start) {
  ContactInputs<T> in;
  in.active = active;
  if (p.contacts().empty()) return in;
  in.value = VectorX<T>::Constant(p.numContactRows(), constant<T>(0.0));
  in.rate = VectorX<T>::Constant(p.numContactRows(), constant<T>(0.0));
  for (const ExtraContact& c : p.contacts()) {
    if (!active[static_cast<std::size_t>(c.index)]) continue;
    for (std::size_t w = 0; w < c.wrench_points.size(); ++w) {
      const int col = c.wrench_points[w];
      if (std::find(cols.begin(), cols.end(), col) == cols.end()) continue;
      const double b0 = basis(0, col), b1 = basis(1, col);
      if (b0 == 0.0 && b1 == 0.0) continue;
      const int bp = layout.position(c.wrench_blocks[w]);
      for (int e = 0; e < c.components; ++e) {
        const T v = p.wrenchUnit() * variable<T>(params[static_cast<std::size_t>(bp)][e],
                                                 layout.offset[bp] + e, start);
        in.value[c.row + e] += b0 * v;
        in.rate[c.row + e] += b1 * v;
      }
    }
    double s = 0.0, ds = 0.0;
    for (int col : c.envelope_points) {
      if (std::find(cols.begin(), cols.end(), col) == cols.end()) continue;
      s += basis(0, col);
      ds += basis(1, col);
    }
    in.value[c.envelopeRow()] = constant<T>(s);
    in.rate[c.envelopeRow()] = constant<T>(ds);
    if (c.ramp_row >= 0) {  // a support's transfer ramp (fixed control points)
      double r = 0.0, dr = 0.0;
      for (int col : cols) {
        r += basis(0, col) * c.ramp_points[col];
        dr += basis(1, col) * c.ramp_points[col];
      }
      in.value[c.ramp_row] = constant<T>(r);
      in.rate[c.ramp_row] = constant<T>(dr);
    }
    for (int e = c.row; e <= c.lastRow(); ++e) in.rate[e] = in.rate[e] * inv_t;
  }
  return in;
}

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
