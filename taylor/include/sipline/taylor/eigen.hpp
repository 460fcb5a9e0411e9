// Eigen support: Interval and TaylorModel<N, M> as matrix scalars (NumTraits), and mixed
// double/Interval/TaylorModel products in Eigen expressions (ScalarBinaryOpTraits).
#pragma once

#include <Eigen/Core>
#include <limits>

#include "sipline/taylor/interval.hpp"
#include "sipline/taylor/taylor_model.hpp"

namespace Eigen {

template <>
struct NumTraits<sipline::Interval> : GenericNumTraits<double> {
  using Real = sipline::Interval;
  using NonInteger = sipline::Interval;
  using Nested = sipline::Interval;
  using Literal = sipline::Interval;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2,
    AddCost = 8,
    MulCost = 16
  };
  static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static Real dummy_precision() { return Real(1e-12); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static int digits10() { return std::numeric_limits<double>::digits10; }
};

template <int N, sipline::RemainderMode M>
struct NumTraits<sipline::TaylorModel<N, M>> : GenericNumTraits<double> {
  using Real = sipline::TaylorModel<N, M>;
  using NonInteger = Real;
  using Nested = Real;
  using Literal = Real;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = N + 5,
    AddCost = 2 * (N + 1),
    MulCost = (N + 1) * (N + 1)
  };
  static Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static Real dummy_precision() { return Real(1e-12); }
  static Real highest() { return Real(std::numeric_limits<double>::max()); }
  static Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static int digits10() { return std::numeric_limits<double>::digits10; }
};

// Matrix<TaylorModel> * double, double * Matrix<TaylorModel>, and likewise with Interval.
template <int N, sipline::RemainderMode M, typename BinaryOp>
struct ScalarBinaryOpTraits<sipline::TaylorModel<N, M>, double, BinaryOp> {
  using ReturnType = sipline::TaylorModel<N, M>;
};
template <int N, sipline::RemainderMode M, typename BinaryOp>
struct ScalarBinaryOpTraits<double, sipline::TaylorModel<N, M>, BinaryOp> {
  using ReturnType = sipline::TaylorModel<N, M>;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<sipline::Interval, double, BinaryOp> {
  using ReturnType = sipline::Interval;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, sipline::Interval, BinaryOp> {
  using ReturnType = sipline::Interval;
};

}  // namespace Eigen
