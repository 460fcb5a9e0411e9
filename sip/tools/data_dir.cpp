// The command's data folder (see data_dir.hpp).
#include "data_dir.hpp"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace fs = std::filesystem;

namespace sipline::cli {

fs::path dataDirectory() {
  if (const char* env = std::getenv("SIPLINE_DATA_DIR"); env != nullptr && *env != '\0') {
    return fs::path(env);
  }
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return fs::path("share") / "sipline";  // no /proc: relative to the working directory
  return (exe.parent_path().parent_path() / "share" / "sipline").lexically_normal();
}

fs::path dataFile(const std::string& relative, const std::string& what) {
  const fs::path path = dataDirectory() / relative;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw std::invalid_argument(what + " " + path.string() +
                                " not found (the folder share/sipline beside the executable's "
                                "bin/, or set SIPLINE_DATA_DIR)");
  }
  return path;
}

}  // namespace sipline::cli
