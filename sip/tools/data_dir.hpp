// Where the `sipline` command finds the files it ships: the plotting and reproduction scripts and
// the viewer page. They live in <prefix>/share/sipline, found relative to the running
// executable (<prefix>/bin/sipline), so an installed prefix can be moved anywhere; the build tree
// has the same layout (build/sip/sipline beside build/share/sipline). The environment variable
// SIPLINE_DATA_DIR overrides the folder. Nothing of the source tree is baked into the binary.
#pragma once

#include <filesystem>
#include <string>

namespace sipline::cli {

// $SIPLINE_DATA_DIR, else <folder of the executable>/../share/sipline.
std::filesystem::path dataDirectory();

// dataDirectory() / relative when it is a regular file; else std::invalid_argument naming `what`,
// the path looked up and the way to point at another folder.
std::filesystem::path dataFile(const std::string& relative, const std::string& what);

}  // namespace sipline::cli
