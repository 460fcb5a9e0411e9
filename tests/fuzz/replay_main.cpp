// The corpus replay driver: a plain main() (any compiler, no libFuzzer) that feeds every file
// named on the command line — directories are walked recursively — to LLVMFuzzerTestOneInput.
// Exits 0 when every input was accepted or cleanly rejected; an exception that escapes the harness
// fails the run, naming the input. A crash fails it too (the sanitizer build names the stack).
// Prints "N passed, 0 failed" so a runner can count the inputs.
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <typeinfo>
#include <vector>

#include "fuzz_harness.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  std::vector<fs::path> inputs;
  for (int i = 1; i < argc; ++i) {
    const fs::path p(argv[i]);
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p)) {
        if (e.is_regular_file() && e.path().filename().string()[0] != '.')
          inputs.push_back(e.path());
      }
    } else if (fs::is_regular_file(p)) {
      inputs.push_back(p);
    } else {
      std::cerr << "replay: " << p << ": no such file or directory\n";
      return 2;
    }
  }
  int passed = 0, failed = 0;
  for (const fs::path& p : inputs) {
    std::ifstream in(p, std::ios::binary);
    const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    try {
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
      ++passed;
    } catch (const std::exception& e) {
      ++failed;
      std::cerr << "FINDING " << p.string() << ": uncaught " << typeid(e).name() << ": " << e.what()
                << "\n";
    } catch (...) {
      ++failed;
      std::cerr << "FINDING " << p.string() << ": uncaught non-standard exception\n";
    }
  }
  std::cout << inputs.size() << " inputs replayed\n"
            << passed << " passed, " << failed << " failed\n";
  return failed == 0 && !inputs.empty() ? 0 : 1;
}
