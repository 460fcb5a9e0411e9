// Numbers in messages of the sip layer and its tools: the bspline layer's numberText, which is the
// one formatter of every layer (common/sipline/common/number_text.hpp: the shortest text that
// reads back as the same double; "inf", "-inf", "nan" for the others), with its int and long
// overloads.
#pragma once

#include "sipline/bspline/detail/check.hpp"

namespace sipline::sip::detail {

using bspline::detail::numberText;

}  // namespace sipline::sip::detail
