// Message formatting of the bspline layer's argument checks.
#include "sipline/bspline/detail/check.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace sipline::bspline::detail {

void throwInvalidArgument(const std::string& function, const std::string& argument,
                          const std::string& expected, const std::string& got) {
  throw std::invalid_argument(function + ": argument '" + argument + "': expected " + expected +
                              ", got " + got);
}

// The shortest text that reads back as the same double (std::to_chars): 0.1 is "0.1", not
// "0.10000000000000001", and 1e300 is "1e+300"; "inf", "-inf" and "nan" for the others.
std::string numberText(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace sipline::bspline::detail
