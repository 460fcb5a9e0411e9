// libFuzzer harness: what `sipline view DIR` reads — solution.json, certificate.json and the
// simulation DIR/sim/sim.csv — through the tool's own reader (writeView,
// sip/tools/view_command.cpp: readSolution, readCertificate, the problem and its URDF,
// sim::readSimulation when simulate is built). The input is those files one after the other, each
// but the last ended by a line
// "--8<--" (solution, certificate, then an optional sim.csv). They are written to a per-process
// folder and the page is written there from a stub bundle. The problem is the repo's file of the
// name the solution records (tests/fuzz/corpus/problem/, examples/, tests/sip/data/; a solution
// naming another is refused as missing): no other file is read. The seeds (corpus/view) are plans
// of corpus/problem's planar_everything.yaml and planar_root_frame.yaml, which ask for Taylor
// order 5, the fuzz build's only order (a seed asking for an order not built stops at the
// problem's load and covers only the readers). Clean rejection: std::invalid_argument.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fuzz_harness.hpp"
#include "view_command.hpp"

namespace fs = std::filesystem;

namespace {

// Never destroyed: the atexit handler that removes it runs after the statics' destructors.
const fs::path& folder() {
  static const fs::path* const dir = [] {
    const auto* d = new fs::path(fs::temp_directory_path() /
                                 ("sipline_fuzz_view_" + std::to_string(::getpid())));
    fs::create_directories(*d);
    std::ofstream(*d / "bundle.html") << "<html><script>const DATA = @SIPLINE_VIEW_DATA@;</script>";
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(folder(), ec);
    });
    return d;
  }();
  return *dir;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

// The repo's problem file named like the solution's `problem.file`, or a path that does not exist.
std::string repoProblem(const std::string& solution) {
  std::string name;
  try {
    const auto j = nlohmann::json::parse(solution);
    name = fs::path(j.at("problem").at("file").get<std::string>()).filename().string();
  } catch (const std::exception&) {
    return "/nonexistent/problem.yaml";
  }
  for (const char* dir : {"/tests/fuzz/corpus/problem/", "/examples/", "/tests/sip/data/"}) {
    const fs::path p = fs::path(SIPLINE_FUZZ_SOURCE_DIR + std::string(dir) + name);
    std::error_code ec;
    if (!name.empty() && fs::is_regular_file(p, ec)) return p.string();
  }
  return "/nonexistent/problem.yaml";
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input = sipline::fuzz::text(data, size);
  std::vector<std::string> parts;
  const std::string cut = "\n--8<--\n";
  std::size_t at = 0;
  while (parts.size() < 2) {
    const auto next = input.find(cut, at);
    if (next == std::string::npos) break;
    parts.push_back(input.substr(at, next - at));
    at = next + cut.size();
  }
  parts.push_back(input.substr(at));
  if (parts.size() < 2) return 0;  // no certificate
  const fs::path& dir = folder();
  fs::remove_all(dir / "sim");
  write(dir / "solution.json", parts[0]);
  write(dir / "certificate.json", parts[1]);
  if (parts.size() == 3) {
    fs::create_directories(dir / "sim");
    write(dir / "sim" / "sim.csv", parts[2]);
  }
  sipline::sip::ViewOptions options;
  options.dir = dir.string();
  options.out = (dir / "view.html").string();
  options.bundle = (dir / "bundle.html").string();
  options.problem = repoProblem(parts[0]);
  options.samples = 11;
  try {
    (void)sipline::sip::writeView(options);
  } catch (const std::invalid_argument&) {
    // bad input, cleanly rejected
  }
  return 0;
}
