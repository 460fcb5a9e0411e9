// Numbers as text in every layer's messages and files: the one formatter (internal: not
// installed, on the include path of each layer's sources, SiplineHelpers.cmake). A shared
// internal header rather than a taylor header because dynamics must not include taylor.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

namespace sipline::common {

// "inf", "-inf" and "nan" (any NaN), or null for a finite v.
inline const char* nonFiniteText(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return nullptr;
}

// The shortest text that reads back as the same double (std::to_chars): 0.1 is "0.1", not
// "0.10000000000000001", 10 is "10" and 1e300 is "1e+300", never "0.000000" or 300 digits;
// "inf", "-inf" and "nan" for the others.
inline std::string numberText(double v) {
  if (const char* s = nonFiniteText(v)) return s;
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// v with `digits` significant digits (printf's %.*g: 17 reads back exactly, 6 for messages),
// "inf", "-inf" and "nan" for the others.
inline std::string numberText(double v, int digits) {
  if (const char* s = nonFiniteText(v)) return s;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace sipline::common
