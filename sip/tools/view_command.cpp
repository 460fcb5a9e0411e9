// `sipline view DIR`: the plan's data for the viewer page, embedded into the built bundle.
#include "view_command.hpp"

#include "data_dir.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sipline/dynamics/appearance.hpp"
#include "sipline/sip.hpp"
#include "sipline/sip/plan_files.hpp"
#ifdef SIPLINE_HAVE_SIMULATE
#include "sipline/simulate/simulate.hpp"
#endif

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace sipline::sip {
namespace {

constexpr const char* kDataMarker = "@SIPLINE_VIEW_DATA@";

std::string readText(const fs::path& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path.string() + ": cannot open " + what);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A double rounded to `digits` significant digits (the page draws, it does not compute), and
// the strings "inf", "-inf", "nan" for non-finite values, as in the other output files.
json num(double v, int digits = 7) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return std::strtod(numberText(v, digits).c_str(), nullptr);
}

json readJson(const fs::path& path) {
  const std::string text = readText(path, "the file");
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw std::invalid_argument(path.string() + ": malformed JSON: " + e.what());
  }
}

std::string base64(const std::string& bytes) {
  static const char* tab = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    out += tab[(n >> 18) & 63];
    out += tab[(n >> 12) & 63];
    out += tab[(n >> 6) & 63];
    out += tab[n & 63];
  }
  if (i + 1 == bytes.size()) {
    const unsigned n = static_cast<unsigned char>(bytes[i]) << 16;
    out += tab[(n >> 18) & 63];
    out += tab[(n >> 12) & 63];
    out += "==";
  } else if (i + 2 == bytes.size()) {
    const unsigned n = (static_cast<unsigned char>(bytes[i]) << 16) |
                       (static_cast<unsigned char>(bytes[i + 1]) << 8);
    out += tab[(n >> 18) & 63];
    out += tab[(n >> 12) & 63];
    out += tab[(n >> 6) & 63];
    out += '=';
  }
  return out;
}

// Whether `path` (made absolute, `..` and symbolic links resolved) lies under `root`.
bool under(const fs::path& path, const fs::path& root) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  if (ec) return false;
  const fs::path r = fs::weakly_canonical(fs::absolute(root), ec);
  if (ec) return false;
  auto pi = p.begin();
  for (auto ri = r.begin(); ri != r.end(); ++ri, ++pi) {
    if (ri->empty()) continue;  // a trailing separator
    if (pi == p.end() || *pi != *ri) return false;
  }
  return true;
}

// A mesh file of the URDF on disk: relative to the URDF's folder, absolute, file:// or
// package://PKG/REL (searched as PKG/REL and REL in each package root, then in the URDF's folder).
// Only a file under the URDF's folder or a package root is read; any other — an absolute path
// elsewhere, file:///etc/..., package://x/../../../etc/hostname — is refused: the page embeds the
// files it reads, so it reads only the robot's own.
struct MeshFile {
  std::optional<fs::path> path;  // the file, when found and allowed
  std::string refused;           // why not, when the name points outside every root
};
MeshFile resolveMesh(const std::string& filename, const fs::path& urdf_dir,
                     const std::vector<std::string>& package_roots) {
  std::vector<fs::path> roots = {urdf_dir.empty() ? fs::path(".") : urdf_dir};
  for (const auto& r : package_roots) roots.emplace_back(r);
  std::string name = filename;
  if (name.rfind("file://", 0) == 0) name = name.substr(7);
  std::vector<fs::path> candidates;
  if (name.rfind("package://", 0) == 0) {
    const std::string rest = name.substr(10);
    const auto slash = rest.find('/');
    const std::string rel = slash == std::string::npos ? rest : rest.substr(slash + 1);
    for (std::size_t k = roots.size(); k-- > 0;) {  // the declared roots first, the URDF's last
      candidates.push_back(roots[k] / rest);
      candidates.push_back(roots[k] / rel);
    }
  } else {
    const fs::path p(name);
    candidates.push_back(p.is_absolute() ? p : roots[0] / p);
  }
  MeshFile m;
  for (const auto& c : candidates) {
    bool allowed = false;
    for (const auto& r : roots) allowed = allowed || under(c, r);
    if (!allowed) {
      if (m.refused.empty()) m.refused = c.lexically_normal().string();
      continue;
    }
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) {
      m.path = c;
      m.refused.clear();
      return m;
    }
  }
  return m;
}

// The URDF's text (the page draws its visuals) and what the library reads of its appearance:
// the link tree's edges, the mesh files of the visual and collision elements.
struct UrdfInfo {
  std::string text;
  UrdfAppearance appearance;
};

UrdfInfo readUrdf(const std::string& urdf_path) {
  UrdfInfo info;
  info.text = readText(urdf_path, "the URDF");
  try {
    info.appearance = readUrdfAppearance(urdf_path);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(urdf_path + ": the URDF cannot be parsed (" + e.what() + ")");
  }
  return info;
}

int statusRank(const std::string& s) { return s == "violated" ? 0 : (s == "undecided" ? 1 : 2); }

// A unit for the page: the certificate's ("N^2", "rad/s^2") with superscripts.
std::string pageUnit(std::string unit) {
  for (std::size_t at = unit.find("^2"); at != std::string::npos; at = unit.find("^2", at)) {
    unit.replace(at, 2, "\u00b2");
  }
  return unit;
}

// One row of the page: a certificate constraint with its entries, and its value over time.
struct ViewRow {
  std::string name, kind, unit;
  double lo = 0.0, hi = 0.0;
  std::vector<json> entries;
  std::vector<double> values;  // at the sample times (empty: no value series)
  std::string status = "proven";
  double margin = std::numeric_limits<double>::infinity();
  double worst_t = 0.0;
  double at = -1.0;  // instant rows: the instant [s]
};

}  // namespace

std::string defaultViewerBundle() {
  if (const char* env = std::getenv("SIPLINE_VIEWER_BUNDLE"); env && *env) return env;
  return cli::dataFile("viewer/sipline-view.html", "view: the viewer bundle").string();
}

namespace {

// The files of a plan's folder that the page is made of, checked: the bundle with its data marker,
// the solution and the certificate (theirs, of this motion, the box's).
struct ViewInputs {
  std::string page;
  std::size_t marker = 0;
  SolutionFile solution;
  json solution_json;
  CertificateFile cert;  // every field and entry checked (readCertificate: placed messages)
  std::string solution_path, certificate_path;
};

ViewInputs readViewInputs(const ViewOptions& options) {
  ViewInputs in;
  const fs::path dir(options.dir);
  if (!fs::is_directory(dir))
    throw std::invalid_argument(options.dir +
                                ": not a directory (an output directory of 'sipline plan')");
  const fs::path solution_path = dir / "solution.json", certificate_path = dir / "certificate.json";
  if (!fs::is_regular_file(solution_path)) {
    throw std::invalid_argument(solution_path.string() +
                                " not found: DIR must be an output directory of 'sipline plan'");
  }
  if (!fs::is_regular_file(certificate_path)) {
    throw std::invalid_argument(certificate_path.string() +
                                " not found (planned with --no-certify? run 'sipline certify " +
                                solution_path.string() + "')");
  }
  checkRange(options.samples, ranges::kSamples, "--samples");
  const std::string bundle_path = options.bundle.empty() ? defaultViewerBundle() : options.bundle;
  if (!fs::is_regular_file(bundle_path)) {
    throw std::invalid_argument(
        "view: the viewer bundle " + bundle_path +
        " is not built (build the CMake target sipline_viewer: npm ci + esbuild)");
  }
  in.page = readText(bundle_path, "the viewer bundle");
  in.marker = in.page.find(kDataMarker);
  if (in.marker == std::string::npos)
    throw std::invalid_argument(bundle_path + ": no data marker " + std::string(kDataMarker));

  in.solution = readSolution(solution_path.string());
  const SolutionFile& solution = in.solution;
  in.solution_json = readJson(solution_path);
  in.solution_path = solution_path.string();
  in.certificate_path = certificate_path.string();
  const std::string& cpath = in.certificate_path;
  // Every field and entry checked (placed messages), the digests of this sipline.
  in.cert = readCertificate(cpath);
  const CertificateFile& recorded = in.cert;
  if (recorded.problem_hash != solution.problem_hash) {
    throw std::invalid_argument(cpath + ": problem hash " + recorded.problem_hash +
                                " differs from the solution's (" + solution_path.string() + ": " +
                                solution.problem_hash + "): the certificate is of another problem");
  }
  const std::string digest = motionDigest(solution.problem_hash, solution.control_points,
                                          solution.duration, solution.contact_control_points);
  if (recorded.motion_digest != digest) {
    throw std::invalid_argument(
        cpath + ": the certificate is stale: it proves the motion " + recorded.motion_digest +
        ", not the motion of " + solution_path.string() + " (" + digest +
        "): the solution changed after it was certified; run 'sipline certify " +
        solution_path.string() + "'");
  }
  if (!recorded.point.empty()) {
    throw std::invalid_argument(cpath + ": a point certificate at " + recorded.point +
                                " (that model only, not the uncertain box): the page shows the "
                                "box's certificate; run 'sipline certify " +
                                solution_path.string() + "' without --at");
  }
  return in;
}

// Source of each row's value: a continuous row, q/q'/q'' of a joint, or an instant row.
struct Source {
  int kind = -1;  // 0 row, 1 q, 2 qd, 3 qdd, 4 instant
  int index = -1;
};

std::vector<Source> rowSources(const std::vector<ViewRow>& rows, const Problem& problem) {
  std::map<std::string, int> problem_row, instant_row;
  for (std::size_t i = 0; i < problem.rows().size(); ++i)
    problem_row[problem.rows()[i].name] = static_cast<int>(i);
  for (std::size_t i = 0; i < problem.instantRows().size(); ++i)
    instant_row[problem.instantRows()[i].name] = static_cast<int>(i);
  const auto names = problem.model().jointNames();
  std::map<std::string, int> joint_of;
  for (int j = 0; j < problem.model().nv(); ++j) joint_of[names[static_cast<std::size_t>(j)]] = j;
  const auto argOf = [](const std::string& name) {
    const auto a = name.find('['), b = name.find(']');
    return (a == std::string::npos || b == std::string::npos || b < a)
               ? std::string()
               : name.substr(a + 1, b - a - 1);
  };
  std::vector<Source> sources(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const ViewRow& vr = rows[r];
    if (auto it = problem_row.find(vr.name); it != problem_row.end() &&
                                             vr.kind.find("limit") == std::string::npos &&
                                             vr.kind.rfind("instant", 0) != 0) {
      sources[r] = {0, it->second};
    } else if (vr.kind == "position_limit" || vr.kind == "velocity_limit" ||
               vr.kind == "acceleration_limit") {
      if (auto jt = joint_of.find(argOf(vr.name)); jt != joint_of.end()) {
        sources[r] = {vr.kind == "position_limit" ? 1 : (vr.kind == "velocity_limit" ? 2 : 3),
                      jt->second};
      }
    } else if (auto kt = instant_row.find(vr.name); kt != instant_row.end()) {
      sources[r] = {4, kt->second};
    }
  }
  return sources;
}

// Each row's values at the sample times, from its source.
void fillValues(std::vector<ViewRow>& rows, const std::vector<Source>& sources,
                const RowSamples& samples) {
  const std::size_t ns = samples.times.size();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const Source& src = sources[r];
    const auto i = static_cast<std::size_t>(src.index);
    auto& values = rows[r].values;
    values.reserve(ns);
    for (std::size_t kk = 0; kk < ns; ++kk) {
      if (src.kind == 0) values.push_back(samples.rows[i][kk]);
      if (src.kind == 1) values.push_back(samples.q[kk][src.index]);
      if (src.kind == 2) values.push_back(samples.v[kk][src.index]);
      if (src.kind == 3) values.push_back(samples.a[kk][src.index]);
      if (src.kind == 4) values.push_back(samples.instants[i][kk]);
    }
  }
}

// Worst instant of each row: its witness when violated, else where the sampled margin is least.
void setWorstInstants(std::vector<ViewRow>& rows, const std::vector<double>& times) {
  for (auto& r : rows) {
    if (r.kind.rfind("instant", 0) == 0) {
      r.worst_t = r.at;
      continue;
    }
    // The witness of the entry violated the most (its margin is the worst margin seen).
    bool witness = false;
    double worst_margin = std::numeric_limits<double>::infinity();
    for (const auto& e : r.entries) {
      if (!e.contains("witness") || r.status != "violated") continue;
      const double m = e["margin"].is_number() ? e["margin"].get<double>()
                                               : -std::numeric_limits<double>::infinity();
      if (!witness || m < worst_margin) {
        r.worst_t = e["witness"]["t"].get<double>();
        worst_margin = m;
        witness = true;
      }
    }
    if (witness || r.values.empty()) continue;
    // Only where the row is evaluated: an extra contact's rows are NaN outside its phase.
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < times.size(); ++k) {
      const double v = r.values[k];
      if (std::isnan(v)) continue;
      const double m = std::min(r.hi - v, v - r.lo);
      if (m < best) {
        best = m;
        r.worst_t = times[k];
      }
    }
  }
}

// The margin relative to the row's scale (its bounds' span when finite, else its largest value).
double relativeMargin(const ViewRow& r) {
  double scale = std::isfinite(r.hi - r.lo) ? r.hi - r.lo : 0.0;
  if (scale <= 0.0) {
    for (double v : r.values) scale = std::max(scale, std::abs(v));
    if (std::isfinite(r.lo)) scale = std::max(scale, std::abs(r.lo));
    if (std::isfinite(r.hi)) scale = std::max(scale, std::abs(r.hi));
  }
  return r.margin / std::max(scale, 1e-300);
}

// Worst first: by verdict, then by the relative margin.
std::vector<std::size_t> worstFirst(const std::vector<ViewRow>& rows) {
  std::vector<std::size_t> order(rows.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const int ra = statusRank(rows[a].status), rb = statusRank(rows[b].status);
    if (ra != rb) return ra < rb;
    return relativeMargin(rows[a]) < relativeMargin(rows[b]);
  });
  return order;
}

json rowsJson(const std::vector<ViewRow>& rows, const std::vector<std::size_t>& order) {
  json rj = json::array();
  for (std::size_t i : order) {
    const ViewRow& r = rows[i];
    json v = {{"name", r.name},
              {"kind", r.kind},
              {"unit", r.unit},
              {"bounds", {num(r.lo, 12), num(r.hi, 12)}},
              {"status", r.status},
              {"margin", num(r.margin, 6)},
              {"relative_margin", num(relativeMargin(r), 4)},
              {"worst_t", num(r.worst_t, 10)},
              {"entries", r.entries}};
    if (r.at >= 0.0) v["at"] = num(r.at, 10);
    if (!r.values.empty()) {
      json vals = json::array();
      for (double value : r.values) vals.push_back(num(value, 10));
      v["values"] = vals;
    }
    rj.push_back(v);
  }
  return rj;
}

// The page's instants in [0, T]: the last at T itself.
std::vector<double> sampleTimes(double duration, int ns) {
  std::vector<double> times(static_cast<std::size_t>(ns));
  for (int k = 0; k < ns; ++k) {
    times[static_cast<std::size_t>(k)] = k == ns - 1 ? duration : duration * k / (ns - 1);
  }
  return times;
}

// The plan's header: problem, status, solver, certificate summary, times and joints.
json pageHeader(const ViewOptions& options, const ViewInputs& in, const Problem& problem,
                double duration, const std::vector<double>& times) {
  json d;
  d["format"] = "sipline-view/1";
  const fs::path problem_file =
      options.problem.empty() ? fs::path(in.solution.problem_path) : fs::path(options.problem);
  d["problem"] = {{"file", problem_file.string()},
                  {"name", problem_file.stem().string()},
                  {"hash", problem.hash()}};
  d["status"] = in.solution.status;
  d["duration"] = duration;
  d["objective"] = in.solution.objective;
  if (in.solution_json.contains("solver")) d["solver"] = in.solution_json["solver"];
  if (in.solution_json.contains("options")) d["options"] = in.solution_json["options"];
  const CertificateFile& c = in.cert;
  d["certificate"] = {{"order", c.taylor_order},
                      {"max_depth", c.max_depth},
                      {"summary",
                       {{"proven", c.proven},
                        {"violated", c.violated},
                        {"undecided", c.undecided},
                        {"all_proven", c.all_proven},
                        {"seconds", c.seconds}}},
                      {"entries", c.entries.size()}};
  json tj = json::array();
  for (double t : times) tj.push_back(num(t, 10));
  d["times"] = tj;
  const Model& model = problem.model();
  const auto names = model.jointNames();
  json jl = json::array();
  const Eigen::VectorXd qlo = model.lowerPositionLimits(), qhi = model.upperPositionLimits(),
                        eff = model.effortLimits();
  for (int j = 0; j < model.nv(); ++j) {
    jl.push_back({{"name", names[static_cast<std::size_t>(j)]},
                  {"lower", num(qlo[j])},
                  {"upper", num(qhi[j])},
                  {"effort", num(eff[j])}});
  }
  d["joints"] = jl;
  return d;
}

// q and every frame's placement at each sample (d["q"], d["placements"]: [sample][frame * 12],
// x y z then R row by row, root frame) and the frames' names (d["frames"]).
void addMotion(json& d, const Model& model, const RowSamples& samples) {
  json q_samples = json::array(), placements = json::array();
  for (std::size_t kk = 0; kk < samples.times.size(); ++kk) {
    json qk = json::array(), pk = json::array();
    for (int j = 0; j < model.nv(); ++j) qk.push_back(num(samples.q[kk][j]));
    for (const auto& pl : samples.frames[kk]) {
      for (int i = 0; i < 3; ++i) pk.push_back(num(pl.translation[i], 7));
      for (int i = 0; i < 3; ++i) {
        for (int c = 0; c < 3; ++c) pk.push_back(num(pl.rotation(i, c), 7));
      }
    }
    q_samples.push_back(qk);
    placements.push_back(pk);
  }
  d["q"] = q_samples;
  json fj = json::array();
  for (int f = 0; f < model.numFrames(); ++f) fj.push_back(model.frame(f).name);
  d["frames"] = fj;
  d["placements"] = placements;
}

std::map<std::string, int> frameIndex(const Model& model) {
  std::map<std::string, int> frame_of;
  for (int f = 0; f < model.numFrames(); ++f) frame_of[model.frame(f).name] = f;
  return frame_of;
}

#ifdef SIPLINE_HAVE_SIMULATE
// The simulated robot (DIR/sim/sim.csv of `sipline simulate`), overlaid: at each of the page's
// instants, the step nearest it, every frame's origin in the world (= the root frame at t = 0):
// the simulated base's placement times the frame's for the simulated q. Null without sim.csv.
json simulationJson(const fs::path& dir, const Model& model, const std::vector<double>& times) {
  const fs::path sim_csv = dir / "sim" / "sim.csv";
  if (!fs::is_regular_file(sim_csv)) return nullptr;
  const sim::SimulatedMotion sm = sim::readSimulation(sim_csv.string(), model);
  Data<double> sdata(model);
  json sp = json::array();
  std::size_t row = 0;
  for (const double tk : times) {
    while (row + 1 < sm.t.size() && std::abs(sm.t[row + 1] - tk) <= std::abs(sm.t[row] - tk)) ++row;
    forwardKinematics(model, sdata, sm.q[row]);
    updateFramePlacements(model, sdata);
    json pk = json::array();
    for (const auto& pl : sdata.frame_placements) {
      const Eigen::Vector3d w = sm.base[row].rotation * pl.translation + sm.base[row].translation;
      for (int i = 0; i < 3; ++i) pk.push_back(num(w[i], 7));
    }
    sp.push_back(pk);
  }
  return {{"source", sim_csv.string()}, {"positions", sp}};  // [sample][frame * 3]
}
#endif

// The URDF's meshes that exist, embedded (d["robot"]["meshes"]); a mesh outside the URDF's folder
// and the package roots is refused, a missing one named in a note.
void embedMeshes(json& robot, json& notes, const UrdfInfo& info, const std::string& urdf_path,
                 const ViewOptions& options) {
  json meshes = json::object(), missing = json::array();
  for (const auto& [m, link] : info.appearance.meshes) {
    const MeshFile file = resolveMesh(m, fs::path(urdf_path).parent_path(), options.package_roots);
    if (file.path) {
      meshes[m] = base64(readText(*file.path, "the mesh file"));
    } else if (!file.refused.empty()) {
      throw std::invalid_argument(
          urdf_path + ": link '" + link + "': mesh '" + m + "' resolves to " + file.refused +
          ", outside the URDF's folder " + fs::path(urdf_path).parent_path().string() +
          (options.package_roots.empty() ? std::string()
                                         : std::string(" and every --package-root")) +
          ": not read (declare its folder with --package-root DIR)");
    } else {
      missing.push_back(m);
    }
  }
  robot["meshes"] = meshes;
  robot["missing_meshes"] = missing;
  if (!missing.empty()) {
    notes.push_back(std::to_string(missing.size()) + " mesh file(s) of the URDF not found (e.g. " +
                    missing[0].get<std::string>() + "): drawn as the stick figure");
  }
}

// Robot geometry: the URDF (link tree, visuals), its mesh files where they exist.
json robotJson(const Problem& problem, const ViewOptions& options, json& notes) {
  const Model& model = problem.model();
  const std::string urdf_path = problem.spec().robot.urdf;
  json robot = {{"name", model.name()}, {"root", model.rootLink()}, {"urdf_file", urdf_path}};
  if (!fs::is_regular_file(urdf_path)) {
    notes.push_back("the URDF " + urdf_path +
                    " is not a file: the robot is drawn as its stick figure");
    return robot;
  }
  const UrdfInfo info = readUrdf(urdf_path);
  robot["urdf"] = info.text;
  std::map<std::string, int> frame_of = frameIndex(model);
  json edges = json::array();
  for (const auto& [p, c] : info.appearance.edges) {
    if (frame_of.count(p) && frame_of.count(c)) edges.push_back({frame_of[p], frame_of[c]});
  }
  robot["edges"] = edges;
  embedMeshes(robot, notes, info, urdf_path, options);
  if (info.appearance.meshes.empty() && info.appearance.primitives == 0) {
    notes.push_back(
        "the URDF has no visual or collision geometry: the robot is drawn as its stick figure");
  }
  return robot;
}

// The root's contact: its sole's placement, friction, polygon and the ZMP at each sample.
json contactsJson(const Problem& problem, const RowSamples& samples) {
  const auto& contact = problem.spec().constraints.contact;
  if (!contact.enabled) return json::array();
  const Placement<double>& sole = problem.solePlacement();
  json sp = json::array();
  for (int i = 0; i < 3; ++i) sp.push_back(num(sole.translation[i], 10));
  for (int i = 0; i < 3; ++i) {
    for (int c = 0; c < 3; ++c) sp.push_back(num(sole.rotation(i, c), 10));
  }
  json zx = json::array(), zy = json::array();
  for (std::size_t k = 0; k < samples.times.size(); ++k) {
    zx.push_back(num(samples.zmp_x[k]));
    zy.push_back(num(samples.zmp_y[k]));
  }
  return json::array(
      {{{"frame", contact.frame},
        {"placement", sp},
        {"friction", contact.friction},
        {"polygon", {contact.zmp_x_min, contact.zmp_x_max, contact.zmp_y_min, contact.zmp_y_max}},
        {"zmp_x", zx},
        {"zmp_y", zy}}});
}

// The support polygon over time (supportPhases): each phase's interval [s], the contacts in place
// and their hull in the sole frame [m].
json supportJson(const Problem& problem, double duration) {
  json phases = json::array();
  for (const SupportPhase& p : supportPhases(problem)) {
    json hull = json::array();
    for (const Eigen::Vector2d& v : p.hull) hull.push_back({num(v.x()), num(v.y())});
    phases.push_back({{"t", {num(p.start * duration, 10), num(p.end * duration, 10)}},
                      {"contacts", p.contacts},
                      {"hull", hull}});
  }
  return phases;
}

// Frames whose path the page draws: those the rows name (the swing foot, a held hand), never the
// support frame itself.
json pathFrames(const Problem& problem) {
  std::set<int> path_frames;
  for (int f : problem.rowFrames()) path_frames.insert(f);
  for (const auto& ir : problem.instantRows()) path_frames.insert(ir.frame);
  const auto& contact = problem.spec().constraints.contact;
  std::map<std::string, int> frame_of = frameIndex(problem.model());
  if (contact.enabled && frame_of.count(contact.frame)) path_frames.erase(frame_of[contact.frame]);
  return json(std::vector<int>(path_frames.begin(), path_frames.end()));
}

// The page's data (format sipline-view/1, viewer/README.md) from the checked inputs and the rows
// read from the certificate.
json pageData(const ViewOptions& options, const ViewInputs& in, const Problem& problem,
              const Eigen::VectorXd& x, std::vector<ViewRow>& rows) {
  const double duration = problem.duration(x);
  const std::vector<double> times = sampleTimes(duration, options.samples);
  // The motion sampled by the library (sampleRowsAt): the last sample at T itself.
  const RowSamples samples = sampleRowsAt(problem, x, times);
  fillValues(rows, rowSources(rows, problem), samples);
  setWorstInstants(rows, times);
  json d = pageHeader(options, in, problem, duration, times);
  addMotion(d, problem.model(), samples);
#ifdef SIPLINE_HAVE_SIMULATE
  if (json sim = simulationJson(fs::path(options.dir), problem.model(), times); !sim.is_null())
    d["simulation"] = sim;
#endif
  d["rows"] = rowsJson(rows, worstFirst(rows));
  json notes = json::array();
  d["robot"] = robotJson(problem, options, notes);
  d["contacts"] = contactsJson(problem, samples);
  d["support"] = supportJson(problem, duration);
  d["path_frames"] = pathFrames(problem);
  if (d.contains("simulation")) {
    notes.push_back("orange: the robot as MuJoCo moved it (" +
                    d["simulation"]["source"].get<std::string>() +
                    ", sipline simulate), over the planned one");
  }
  d["notes"] = notes;
  return d;
}

// The bundle with the data in place of its marker. '<' only occurs inside JSON strings: \u003c
// keeps "</script>" of the URDF text out of the page.
std::string writePage(const ViewOptions& options, const ViewInputs& in, const json& d) {
  std::string text = d.dump();
  std::string safe;
  safe.reserve(text.size() + 1024);
  for (char c : text) {
    if (c == '<') {
      safe += "\\u003c";
    } else {
      safe += c;
    }
  }
  const std::string out =
      options.out.empty() ? (fs::path(options.dir) / "view.html").string() : options.out;
  std::ofstream o(out, std::ios::binary);
  if (!o) throw std::invalid_argument(out + ": cannot write the page");
  o << in.page.substr(0, in.marker) << safe
    << in.page.substr(in.marker + std::string(kDataMarker).size());
  if (!o) throw std::invalid_argument(out + ": cannot write the page");
  return out;
}

// The page's rows: the certificate's constraints in their order of first appearance, each with
// its entries (the certificate's numbers, rounded for the page).
std::vector<ViewRow> certificateRows(const CertificateFile& cert) {
  std::vector<ViewRow> rows;
  std::map<std::string, std::size_t> row_index;
  for (const CertificateFileEntry& e : cert.entries) {
    auto [it, fresh] = row_index.try_emplace(e.constraint, rows.size());
    if (fresh) {
      ViewRow r;
      r.name = e.constraint;
      r.kind = e.kind;
      r.unit = pageUnit(e.unit);
      r.lo = e.lo;
      r.hi = e.hi;
      rows.push_back(r);
    }
    ViewRow& r = rows[it->second];
    json v = {{"interval", e.interval},
              {"t", {num(e.t0, 10), num(e.t1, 10)}},
              {"enclosure", {num(e.enclosure_lo, 12), num(e.enclosure_hi, 12)}},
              {"margin", num(e.margin, 6)},
              {"status", e.status},
              {"depth", e.depth}};
    if (!e.one_sided.empty()) v["one_sided"] = e.one_sided;
    if (e.has_witness)
      v["witness"] = {{"t", num(e.witness_t, 10)}, {"value", num(e.witness_value, 10)}};
    if (statusRank(e.status) < statusRank(r.status)) r.status = e.status;
    if (e.margin < r.margin) {
      r.margin = e.margin;
      r.worst_t = 0.5 * (e.t0 + e.t1);
    }
    if (r.kind.rfind("instant", 0) == 0) r.at = e.t0;
    r.entries.push_back(v);
  }
  return rows;
}

}  // namespace

std::string writeView(const ViewOptions& options) {
  const ViewInputs in = readViewInputs(options);
  const Problem problem = loadProblemOf(in.solution, in.solution_path, options.problem);
  const Eigen::VectorXd x = decisionVectorOf(problem, in.solution, in.solution_path);
  std::vector<ViewRow> rows = certificateRows(in.cert);
  const json d = pageData(options, in, problem, x, rows);
  return writePage(options, in, d);
}

}  // namespace sipline::sip
