// The optimiser's scalar: forward-mode derivatives in chunks of kJetChunk directions (private).
#pragma once

#include <ceres/jet.h>

namespace sipline::sip::detail {

inline constexpr int kJetChunk = 32;
using Jet = ceres::Jet<double, kJetChunk>;

}  // namespace sipline::sip::detail
