// libFuzzer harness: the solution reader, sipline::sip::readSolution(path). The input is written to
// a per-process temporary file, which is read back. Clean rejection: std::invalid_argument.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "fuzz_harness.hpp"
#include "sipline/sip/io.hpp"

namespace {

const std::string& tempPath() {
  static const std::string path =
      (std::filesystem::temp_directory_path() /
       ("sipline_fuzz_solution_" + std::to_string(::getpid()) + ".json"))
          .string();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = tempPath();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)sipline::sip::readSolution(path);
  } catch (const std::invalid_argument&) {
    // bad input, cleanly rejected
  }
  std::remove(path.c_str());
  return 0;
}
