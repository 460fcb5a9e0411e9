// Numbers in messages of the sip layer and its tools: the bspline layer's numberText (the
// shortest text that reads back as the same double, std::to_chars: 1e300 is "1e+300", 0.1 is
// "0.1", 10 is "10", never "0.000000" or 300 digits; "inf", "-inf", "nan" for the others), one
// formatter for every layer above taylor.
#pragma once

#include "sipline/bspline/detail/check.hpp"

namespace sipline::sip::detail {

using bspline::detail::numberText;

}  // namespace sipline::sip::detail
