// Numbers in messages (private to sip and its tools): the shortest text that reads back as the
// same double (std::to_chars), so 1e300 is "1e+300", 0.1 is "0.1" and 10 is "10", never
// "0.000000" or 300 digits; "inf", "-inf" and "nan" for the others.
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace sipline::sip::detail {

inline std::string numberText(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

}  // namespace sipline::sip::detail
