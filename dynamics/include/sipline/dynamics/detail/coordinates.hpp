// From the generalized coordinates to the tree joints (internal): mimic joints follow their
// independent joint, q_m = multiplier q_k + offset, v_m = multiplier v_k, a_m = multiplier a_k.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "sipline/dynamics/model.hpp"
#include "sipline/dynamics/spatial.hpp"

namespace sipline::dynamics::detail {

// out(j) for every tree joint j from x (one value per coordinate); `position` adds the offsets.
// out must have model.numTreeJoints() entries.
template <class S, class Derived>
void expandCoordinates(const Model& model, const Eigen::MatrixBase<Derived>& x, VectorX<S>& out,
                       bool position) {
  const std::vector<Joint>& tree = model.treeJoints();
  for (std::size_t j = 0; j < tree.size(); ++j) {
    const Joint& joint = tree[j];
    const S& xc = x(joint.coordinate);
    S& o = out(static_cast<Eigen::Index>(j));
    if (!joint.mimic || joint.multiplier == 1.0) {
      o = xc;
    } else if (joint.multiplier == -1.0) {
      o = -xc;
    } else {
      o = joint.multiplier * xc;
    }
    if (position && joint.mimic && joint.offset != 0.0) o += S(joint.offset);
  }
}

}  // namespace sipline::dynamics::detail
