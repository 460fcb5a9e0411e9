// A double as the output files write it (private to sip's io): a JSON number when finite, else
// the string "inf", "-inf" or "nan" (JSON has no non-finite numbers; the readers take these back).
#pragma once

#include <cmath>

#include <nlohmann/json.hpp>

namespace sipline::sip::detail {

inline nlohmann::json jsonNumber(double v) {
  if (std::isfinite(v)) return v;
  return v > 0 ? "inf" : (v < 0 ? "-inf" : "nan");
}

}  // namespace sipline::sip::detail
