// libFuzzer harness: the URDF loader, sipline::Model::fromUrdf from a string, at the URDF's root
// and, when the input names links, re-rooted at the last <link name="..."> found. Clean rejection:
// std::invalid_argument. fromUrdf treats a string whose first non-blank character is not '<' as a
// file path; such inputs are skipped (a fuzzed path could name a device that never ends).
#include <stdexcept>
#include <string>

#include "fuzz_harness.hpp"
#include "sipline/dynamics/model.hpp"

namespace {

// The name of the last <link name="..."> in the text, or "".
std::string lastLinkName(const std::string& s) {
  const std::string key = "<link name=\"";
  const auto at = s.rfind(key);
  if (at == std::string::npos) return "";
  const auto begin = at + key.size();
  const auto end = s.find('"', begin);
  return end == std::string::npos ? "" : s.substr(begin, end - begin);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string urdf = sipline::fuzz::text(data, size);
  const auto first = urdf.find_first_not_of(" \t\r\n\f\v");
  if (first == std::string::npos || urdf[first] != '<') return 0;  // a path, not XML
  for (const std::string& root : {std::string(), lastLinkName(urdf)}) {
    try {
      (void)sipline::Model::fromUrdf(urdf, root);
    } catch (const std::invalid_argument&) {
      // bad input, cleanly rejected
    }
  }
  return 0;
}
