// The frame-pose family (private to sip): rows on a frame's placement in the root frame.
//   hold_position  p_f(t)_k - p_f(0)_k in [-tol, tol]      (constraints.hold_pose)
//   hold_rotation  R_f(t)_ab - R_f(0)_ab in [-tol, tol]
//   frame_box      p_f(t)_k in [min_k, max_k]              (constraints.frame_box)
// Kinematic: independent of the inertial parameters; they read the joints moving the frame.
#pragma once

#include <string>

#include "rows/row_inputs.hpp"

namespace sipline::sip::detail {

// A pose row: e = (entry `component` of the frame's position, or of its rotation 3a + b) -
// target in [lo, hi].
inline Row poseRow(RowType type, std::string name, int frame, int component, double lo, double hi,
                   double scale, double target) {
  return Row{.type = type,
             .name = std::move(name),
             .lo = lo,
             .hi = hi,
             .scale = scale,
             .frame = frame,
             .component = component,
             .target = target};
}

struct FrameSupport {
  static void support(const Row& row, SupportMarks& marks) { marks.frameAncestors(row.frame); }
};

// p_f(t)_k - target (target 0: frame_box).
struct PositionRow : FrameSupport {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return in.placements[static_cast<std::size_t>(row.frame)].translation[row.component] -
           row.target;
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    out.d.setZero();
    out.value = in.frames.pose(row.frame).translation(row.component) - row.target;
    out.d.head(in.joints) = in.frames.jacobian(row.frame).row(row.component);
  }
};

// R_f(t)_ab - target.
struct RotationRow : FrameSupport {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return in.placements[static_cast<std::size_t>(row.frame)].rotation(row.component / 3,
                                                                       row.component % 3) -
           row.target;
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    out.d.setZero();
    out.value =
        in.frames.pose(row.frame).rotation(row.component / 3, row.component % 3) - row.target;
    out.d.head(in.joints) = in.frames.rotationJacobian(row.frame).row(row.component);
  }
};

// p_f(t)_k itself.
struct FrameBoxRow : FrameSupport {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return in.placements[static_cast<std::size_t>(row.frame)].translation[row.component];
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    out.d.setZero();
    out.value = in.frames.pose(row.frame).translation(row.component);
    out.d.head(in.joints) = in.frames.jacobian(row.frame).row(row.component);
  }
};

}  // namespace sipline::sip::detail
