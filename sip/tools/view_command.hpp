// `sipline view DIR`: one self-contained HTML page of a plan (the robot in 3D over [0, T], every
// constraint row over time with its certified enclosures, the ZMP in the support polygon).
//
// The page is the built viewer bundle (viewer/, bundled by esbuild) with the plan's data embedded
// as JSON: dense samples of q, every frame's placement, every row's value, its bounds and the
// certificate's entries, all computed here from the public API (nothing is recomputed in the
// page beyond interpolation for display). Mesh files of the URDF that exist are embedded too.
#pragma once

#include <string>
#include <vector>

namespace sipline::sip {

struct ViewOptions {
  std::string dir;      // output directory of `sipline plan` (solution.json, certificate.json)
  std::string out;      // page to write (default DIR/view.html)
  std::string problem;  // problem file replacing the one named in solution.json (moved checkout)
  std::string bundle;   // the viewer's page template (default: the built or installed bundle)
  int samples = 301;    // instants in [0, T] (ranges::kSamples)
  // Folders besides the URDF's whose mesh files the page may embed (package:// names are
  // searched in them; no other file is read).
  std::vector<std::string> package_roots;
};

// Writes the page and returns its path. Throws std::invalid_argument naming the file: a missing
// solution.json or certificate.json, malformed JSON or a malformed entry (file and entry named),
// a certificate or solution whose problem hash differs from the problem's, a stale certificate
// (its motion digest is not the solution's: the motion changed after certifying), a mesh file
// outside the URDF's folder and the package roots, a missing bundle.
std::string writeView(const ViewOptions& options);

// The bundle template used when ViewOptions::bundle is empty: $SIPLINE_VIEWER_BUNDLE, else the
// share/sipline/viewer/sipline-view.html beside the executable (data_dir.hpp).
std::string defaultViewerBundle();

}  // namespace sipline::sip
