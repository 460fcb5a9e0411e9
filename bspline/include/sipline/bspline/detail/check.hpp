// Argument checking of the bspline layer's public API: one message format for bad user input.
//   "<function>: argument '<name>': expected <what>, got <value>"
#pragma once

#include <sstream>
#include <string>

namespace sipline::bspline::detail {

// Throws std::invalid_argument with the message above.
[[noreturn]] void throwInvalidArgument(const std::string& function, const std::string& argument,
                                       const std::string& expected, const std::string& got);

// A number as text, with enough digits to be read back.
std::string numberText(double v);

inline std::string numberText(int v) { return std::to_string(v); }
inline std::string numberText(long v) { return std::to_string(v); }

}  // namespace sipline::bspline::detail
