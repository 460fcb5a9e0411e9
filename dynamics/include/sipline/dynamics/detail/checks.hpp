// Argument checks at the boundary of the dynamics algorithms: wrong sizes are user errors
// (std::invalid_argument naming the function, the argument, the size got and expected).
#pragma once

#include <Eigen/Core>

#include "sipline/dynamics/data.hpp"
#include "sipline/dynamics/model.hpp"

namespace sipline::dynamics::detail {

[[noreturn]] void throwSizeError(const char* function, const char* argument, Eigen::Index rows,
                                 Eigen::Index cols, Eigen::Index expected);
[[noreturn]] void throwDataError(const char* function, int data_joints, int data_frames,
                                 const Model& model);
[[noreturn]] void throwFrameError(const char* function, int frame, const Model& model);

// x must be a column vector of size `expected`.
template <class Derived>
inline void checkVector(const char* function, const char* argument,
                        const Eigen::MatrixBase<Derived>& x, int expected) {
  if (x.rows() != expected || x.cols() != 1) {
    throwSizeError(function, argument, x.rows(), x.cols(), expected);
  }
}

// data must have been built for a model of this shape.
template <class Scalar>
inline void checkData(const char* function, const Model& model, const Data<Scalar>& data) {
  if (data.num_joints != model.numJoints() || data.num_bodies != model.numBodies() ||
      data.num_frames != model.numFrames()) {
    throwDataError(function, data.num_joints, data.num_frames, model);
  }
}

inline void checkFrame(const char* function, const Model& model, int frame) {
  if (frame < 0 || frame >= model.numFrames()) throwFrameError(function, frame, model);
}

}  // namespace sipline::dynamics::detail
