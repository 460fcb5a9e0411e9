// The end of an exhaustive switch over a closed enum (private to sip).
#pragma once

#include <stdexcept>
#include <string>

namespace sipline::sip::detail {

// After an exhaustive switch over a closed enum (no default: the compiler names a missing
// case), a value outside its enumerators: a programming error.
[[noreturn]] inline void badEnumerator(const char* where) {
  throw std::logic_error(std::string(where) + ": a value outside the enumerators");
}

}  // namespace sipline::sip::detail
