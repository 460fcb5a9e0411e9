// libFuzzer harness: the problem reader, sipline::sip::parseProblem (YAML text to ProblemSpec).
// Clean rejection: std::invalid_argument. parseProblem reads no file (the URDF path is only
// resolved against the base directory), so any input is safe to feed.
#include <stdexcept>

#include "fuzz_harness.hpp"
#include "sipline/sip/problem_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)sipline::sip::parseProblem(sipline::fuzz::text(data, size), "<fuzz input>",
                                     "/nonexistent/fuzz-base");
  } catch (const std::invalid_argument&) {
    // bad input, cleanly rejected
  }
  return 0;
}
