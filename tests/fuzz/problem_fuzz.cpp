// libFuzzer harness: the problem reader and the problem it builds. sipline::sip::parseProblem (YAML
// text to ProblemSpec), then, when the spec names one of the repo's robots, sipline::sip::Problem
// on it: the URDF loaded and re-rooted, robot.frames added, the rows built (contacts, collisions
// with their coverings and the start-posture check, uncertain parameters with their models, mimic
// joints). A URDF path is replaced by the repo's file of the same name (models/, tests/sip/data/,
// tests/dynamics/data/) and skipped when there is none: a fuzzed path could name a device that
// never ends. An inline URDF (text starting with '<') is built as given. Clean rejection:
// std::invalid_argument.
#include <filesystem>
#include <stdexcept>
#include <string>

#include "fuzz_harness.hpp"
#include "sipline/sip/problem.hpp"
#include "sipline/sip/problem_spec.hpp"

namespace {

// The repo's URDF named like `path` (its file name), or "" when there is none.
std::string repoUrdf(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string name = fs::path(path).filename().string();
  if (name.empty() || name == "." || name == "..") return "";
  for (const char* dir : {"/models/", "/tests/sip/data/", "/tests/dynamics/data/"}) {
    const fs::path candidate = fs::path(SIPLINE_FUZZ_SOURCE_DIR + std::string(dir) + name);
    std::error_code ec;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
  }
  return "";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    sipline::sip::ProblemSpec spec = sipline::sip::parseProblem(
        sipline::fuzz::text(data, size), "<fuzz input>", "/nonexistent/fuzz-base");
    if (spec.robot.urdf.empty() || spec.robot.urdf.front() != '<') {
      spec.robot.urdf = repoUrdf(spec.robot.urdf);
      if (spec.robot.urdf.empty()) return 0;
    }
    const sipline::sip::Problem problem(std::move(spec));
    (void)problem.rows().size();
  } catch (const std::invalid_argument&) {
    // bad input, cleanly rejected
  }
  return 0;
}
