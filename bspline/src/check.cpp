// Message formatting of the bspline layer's argument checks.
#include "sipline/bspline/detail/check.hpp"

#include <stdexcept>

#include "sipline/common/number_text.hpp"

namespace sipline::bspline::detail {

void throwInvalidArgument(const std::string& function, const std::string& argument,
                          const std::string& expected, const std::string& got) {
  throw std::invalid_argument(function + ": argument '" + argument + "': expected " + expected +
                              ", got " + got);
}

std::string numberText(double v) { return common::numberText(v); }

}  // namespace sipline::bspline::detail
