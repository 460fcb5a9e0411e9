// Shared by the libFuzzer harnesses of tests/fuzz: the entry point libFuzzer calls, and the rule
// every harness follows — a loader must either accept its input or reject it with
// std::invalid_argument (its documented error for bad input). Any other exception escapes the
// harness and is a finding: libFuzzer reports the uncaught exception as a crash, and the replay
// driver (replay_main.cpp) fails naming the input file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace sipline::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

}  // namespace sipline::fuzz
