// Numbers as text for the simulate layer's files and messages (private).
#pragma once

#include <cstdio>
#include <string>

namespace sipline::sim::detail {

// x with `digits` significant digits (%g): 17 reads back exactly (MJCF), 6 for messages.
inline std::string numberText(double x, int digits) {
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, x);
  return buffer;
}

}  // namespace sipline::sim::detail
