// sipline — command-line tool: plan, certify, evaluate, plot.
//
// Exit codes: 0 success (plan: certified — converged, or stopped by a limit with every
// constraint proven; certify: every constraint proven; certify --check: verified),
// 1 a constraint is violated (certify --check: not verified — the certificate belongs to another
// motion or problem, disagrees with the re-derived one, does not prove every constraint, or is a
// point certificate where the box's is asked), 2 a constraint is undecided, 3 the optimiser did
// not converge (infeasible, not converged, iteration or time limit), 4 bad input (message on stderr
// naming the place). The same table is in docs/certificate-format.md ("Exit codes").
#include <glog/logging.h>
#include <CLI/CLI.hpp>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "data_dir.hpp"
#include "sipline/sip.hpp"
#include "sipline/sip/plan_files.hpp"
#include "view_command.hpp"
#ifdef SIPLINE_HAVE_SIMULATE
#include "sipline/simulate.hpp"
#endif

namespace fs = std::filesystem;
using namespace sipline::sip;
using sipline::ElementaryBackend;

namespace {

constexpr int kExitInput = 4;

// A field of an options object set by a flag: the value, and the flag as its source.
template <class T>
void setByFlag(T& field, const T& value, const std::string& name, const char* flag,
               OptionSources& sources) {
  field = value;
  sources.set(name, flag);
}

// `o` if its one validation (options.hpp) passes; else the message, naming each value's place
// (a flag, or the problem file's key).
template <class Options>
Options validated(const Options& o, const OptionSources& sources) {
  if (std::string error; !o.IsValid(&error, sources)) throw std::invalid_argument(error);
  return o;
}

// The command line's option flags, as given (unset: the problem file decides). Each command
// sets the fields its flags name in a copy of the problem file's options (ProblemSpec::plan,
// ::evaluate, ::certify), the flag their source, and validates the copy once.
struct CliOptions {
  std::string method, remainder, tighten, jacobian, uncertain;
  int order = 0, grid_points = 0, threads = -1;
  int depth = -1;  // evaluate --depth / certify --max-depth
  bool fast_libm = false;

  // The flags plan and evaluate share into `o`, whose fields' names start with `type`.
  template <class Options>
  void setShared(Options& o, const std::string& type, OptionSources& s) const {
    if (!method.empty()) {
      setByFlag(o.method, parseEvaluationMethod(method, "--method"), type + "method", "--method",
                s);
    }
    if (order != 0) setByFlag(o.taylor_order, order, type + "taylor_order", "--order", s);
    if (grid_points != 0) {
      setByFlag(o.grid_points, grid_points, type + "grid_points", "--grid-points", s);
    }
  }

  PlanOptions planOptions(const ProblemSpec& spec, bool certify) const {
    PlanOptions o = spec.plan;
    OptionSources s = spec.option_sources;
    setShared(o, "PlanOptions::", s);
    if (!tighten.empty()) {
      if (tighten != "on" && tighten != "off") {
        throw std::invalid_argument("--tighten-by-remainder: expected on or off, got '" + tighten +
                                    "'");
      }
      setByFlag(o.tighten_by_remainder, tighten == "on", "PlanOptions::tighten_by_remainder",
                "--tighten-by-remainder", s);
    }
    if (!jacobian.empty()) {
      setByFlag(o.jacobian, parseJacobianMode(jacobian, "--jacobian"), "PlanOptions::jacobian",
                "--jacobian", s);
    }
    if (!uncertain.empty()) {
      if (uncertain != "corners" && uncertain != "nominal") {
        throw std::invalid_argument("--uncertain: expected corners or nominal, got '" + uncertain +
                                    "'");
      }
      setByFlag(o.corners, uncertain == "corners", "PlanOptions::corners", "--uncertain", s);
    }
    if (threads != -1) {
      setByFlag(o.alm.threads, threads, "PlanOptions::alm.threads", "--threads", s);
      setByFlag(o.certification.threads, threads, "PlanOptions::certification.threads", "--threads",
                s);
    }
    if (fast_libm) o.certification.elementary = ElementaryBackend::libm_4ulp;
    o.certify = certify;
    return validated(o, s);
  }

  EvaluateOptions evaluateOptions(const ProblemSpec& spec) const {
    EvaluateOptions o = spec.evaluate;
    OptionSources s = spec.option_sources;
    setShared(o, "EvaluateOptions::", s);
    if (!remainder.empty()) {
      setByFlag(o.remainder, parseRemainderMode(remainder, "--remainder"),
                "EvaluateOptions::remainder", "--remainder", s);
    }
    if (depth != -1) {
      setByFlag(o.interval_depth, depth, "EvaluateOptions::interval_depth", "--depth", s);
    }
    if (threads != -1) setByFlag(o.threads, threads, "EvaluateOptions::threads", "--threads", s);
    return validated(o, s);
  }

  // certify: all cores unless --threads says otherwise (the problem file's evaluation.threads is
  // the plan's).
  CertifyOptions certifyOptions(const ProblemSpec& spec) const {
    CertifyOptions o = spec.certify;
    OptionSources s = spec.option_sources;
    if (order != 0) setByFlag(o.taylor_order, order, "CertifyOptions::taylor_order", "--order", s);
    if (depth != -1) setByFlag(o.max_depth, depth, "CertifyOptions::max_depth", "--max-depth", s);
    o.threads = 0;
    if (threads != -1) setByFlag(o.threads, threads, "CertifyOptions::threads", "--threads", s);
    if (fast_libm) o.elementary = ElementaryBackend::libm_4ulp;
    return validated(o, s);
  }
};

void printOneSided(const Certificate& c);

void printIteration(const AlmIteration& it, const std::string& mode) {
  if (mode == "quiet") return;
  if (mode == "json") {
    nlohmann::json j = {{"outer", it.outer},
                        {"inner_iterations", it.inner_iterations},
                        {"objective", it.objective},
                        {"max_violation", it.max_violation},
                        {"penalty", it.penalty},
                        {"elapsed", it.elapsed},
                        {"worst", it.worst},
                        {"evaluation_seconds", it.evaluation_seconds},
                        {"linear_solver_seconds", it.linear_solver_seconds}};
    std::cerr << j.dump() << std::endl;
    return;
  }
  std::fprintf(stderr,
               "outer %3d  inner %4d  cost %.6e  max violation %.3e  rho %.1e  %.2f s%s%s\n",
               it.outer, it.inner_iterations, it.objective, it.max_violation, it.penalty,
               it.elapsed, it.worst.empty() ? "" : "  worst: ", it.worst.c_str());
}

std::string printfText(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// Before a refined solve (plan.hpp): what the last one ended with and what comes next.
void printRefinement(const PlanRefinement& next, const std::string& mode) {
  if (mode == "quiet") return;
  if (mode == "json") {
    std::cerr << nlohmann::json({{"refine", next.subdivisions},
                                 {"method", toString(next.method)},
                                 {"warm_start", next.warm_start},
                                 {"after", toString(next.status)},
                                 {"max_violation", next.max_violation},
                                 {"sampled_violation", next.sampled_violation}})
                     .dump()
              << std::endl;
    return;
  }
  if (next.method == EvaluationMethod::grid) {
    std::fprintf(stderr,
                 "continue: %s with the rows missed by %.3e, the motion's sampled values by "
                 "%.3e, and more intervals no help: a grid solve from the start, then the "
                 "optimiser's rows on %d interval%s per knot span from its motion\n",
                 toString(next.status), next.max_violation, next.sampled_violation,
                 next.subdivisions, next.subdivisions == 1 ? "" : "s");
    return;
  }
  std::fprintf(
      stderr,
      "refine: %s with the rows' enclosures missed by %.3e but the motion's sampled values "
      "by %.3e: the optimiser's rows again on %d intervals per knot span, from %s\n",
      toString(next.status), next.max_violation, next.sampled_violation, next.subdivisions,
      next.warm_start ? "the grid solve's motion" : "the start");
}

// The optimiser's Jacobian path (solver.jacobian, --jacobian), for the plan's header.
std::string jacobianPath(JacobianMode m) {
  return std::string(toString(m)) +
         (m == JacobianMode::automatic ? " (analytic where every row has one, else jets)" : "");
}

// What a SIGINT or SIGTERM must undo (async-signal-safe: fixed buffers, unlink and rmdir only):
// the temporary files staged so far, and an output folder this run created (removed only when
// still empty). The handler then re-raises the signal with its default action.
namespace interrupted {
constexpr int kMaxFiles = 16;
constexpr std::size_t kMaxPath = 4096;
char files[kMaxFiles][kMaxPath];
volatile std::sig_atomic_t file_count = 0;
char created_dir[kMaxPath];
volatile std::sig_atomic_t has_created_dir = 0;

extern "C" void onSignal(int sig) {
  for (int i = 0; i < file_count; ++i) ::unlink(files[i]);
  if (has_created_dir) ::rmdir(created_dir);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

bool copyPath(char* to, const std::string& from) {
  if (from.size() + 1 > kMaxPath) return false;
  std::memcpy(to, from.c_str(), from.size() + 1);
  return true;
}
void addFile(const std::string& path) {
  if (file_count < kMaxFiles && copyPath(files[file_count], path)) file_count = file_count + 1;
}
void clearFiles() { file_count = 0; }
void setCreatedDir(const std::string& path) {
  if (copyPath(created_dir, path)) has_created_dir = 1;
}
void clearCreatedDir() { has_created_dir = 0; }
// A signal the caller ignores (nohup, a background job's SIGINT) stays ignored.
void install() {
  for (const int sig : {SIGINT, SIGTERM}) {
    if (std::signal(sig, onSignal) == SIG_IGN) std::signal(sig, SIG_IGN);
  }
}
}  // namespace interrupted

// The files of one output folder, written to temporary names in that folder and renamed into
// place only once every one was written: a run that fails leaves the folder as it was. Files of
// an earlier run that this one does not write (a certificate after --no-certify, a view.html of
// another plan) are removed at the same commit, so no file of an earlier run survives beside the
// new ones. Temporary files of an earlier run that was killed (".NAME.tmpPID" of a process that
// no longer exists) are removed too; a SIGINT or SIGTERM removes this run's own, and the folder
// when this run created it and it is still empty.
class OutputFolder {
 public:
  explicit OutputFolder(const fs::path& dir) : dir_(dir) {
    std::error_code ec;
    const bool existed = fs::exists(dir_, ec);
    fs::create_directories(dir_);
    created_ = !existed;
    if (created_) interrupted::setCreatedDir(dir_.string());
    interrupted::install();
    removeDeadTemporaries();
  }
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  ~OutputFolder() {
    std::error_code ec;
    for (const auto& [tmp, final_path] : staged_) fs::remove(tmp, ec);  // not committed
    interrupted::clearFiles();
    if (created_ && !committed_) fs::remove(dir_, ec);  // only when empty (remove: rmdir)
    interrupted::clearCreatedDir();
  }
  // A temporary path for `name`, renamed to DIR/name by commit().
  std::string stage(const std::string& name) {
    const fs::path tmp = dir_ / ("." + name + ".tmp" + std::to_string(::getpid()));
    staged_.emplace_back(tmp, dir_ / name);
    interrupted::addFile(tmp.string());
    return tmp.string();
  }
  // Renames every staged file into place and removes `stale` (names in DIR) if present.
  void commit(const std::vector<std::string>& stale) {
    for (const auto& [tmp, final_path] : staged_) {
      if (fs::is_directory(final_path)) {
        throw std::invalid_argument(final_path.string() +
                                    " is a directory: nothing of the folder was changed");
      }
    }
    committed_ = true;
    interrupted::clearCreatedDir();
    for (const auto& [tmp, final_path] : staged_) fs::rename(tmp, final_path);
    staged_.clear();
    interrupted::clearFiles();
    std::error_code ec;
    for (const auto& name : stale) fs::remove(dir_ / name, ec);
  }

 private:
  // ".NAME.tmpPID" files whose process is gone (kill(PID, 0) says no such process).
  void removeDeadTemporaries() {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir_, ec)) {
      const std::string name = entry.path().filename().string();
      const auto at = name.rfind(".tmp");
      if (name.empty() || name[0] != '.' || at == std::string::npos || at + 4 >= name.size())
        continue;
      const std::string digits = name.substr(at + 4);
      if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9)
        continue;
      const pid_t pid = static_cast<pid_t>(std::stol(digits));
      if (pid == ::getpid() || pid <= 0) continue;
      if (::kill(pid, 0) == -1 && errno == ESRCH) fs::remove(entry.path(), ec);
    }
  }

  fs::path dir_;
  std::vector<std::pair<fs::path, fs::path>> staged_;
  bool created_ = false, committed_ = false;
};

// plan --start SOLUTION: the decision vector of an earlier solution's motion as the initial
// point (its layout must fit the problem, and it must lie within the problem's bounds).
Eigen::VectorXd startingPoint(const Problem& problem, const std::string& path) {
  const SolutionFile s = readSolution(path);
  const Eigen::VectorXd x0 = decisionVectorOf(problem, s, "--start " + path);
  const Eigen::VectorXd lo = problem.lowerBounds(), hi = problem.upperBounds();
  for (Eigen::Index i = 0; i < x0.size(); ++i) {
    if (!(x0[i] >= lo[i] && x0[i] <= hi[i])) {
      throw std::invalid_argument(
          "--start " + path + ": decision variable " + std::to_string(i) + " (" +
          numberText(x0[i]) + ") is outside this problem's bounds [" + numberText(lo[i]) + ", " +
          numberText(hi[i]) + "]" +
          (i == x0.size() - 1 ? " (the duration T)" : " (a control point: the joint limits)"));
    }
  }
  if (s.problem_hash != problem.hash()) {
    std::fprintf(stderr, "sipline plan: --start %s is a solution of another problem (hash %s)\n",
                 path.c_str(), s.problem_hash.c_str());
  }
  return x0;
}

// plan's first line on stderr: the problem's size and the solve's settings.
void printPlanHeader(const std::string& problem_path, const Problem& problem,
                     const PlanOptions& options, const std::string& progress) {
  if (progress != "quiet") {
    std::fprintf(
        stderr,
        "sipline plan: %s — %d joints, %d control points, %d intervals, %d decision variables, %zu "
        "continuous rows, method %s, Taylor order %d, tightening by the remainder %s, Jacobian "
        "%s, refinement up to %d intervals per knot span\n",
        problem_path.c_str(), problem.numJoints(), problem.numControlPoints(),
        problem.numIntervals(), problem.numParameters(), problem.rows().size(),
        toString(options.method), options.taylor_order, options.tighten_by_remainder ? "on" : "off",
        jacobianPath(options.jacobian).c_str(),
        std::max(options.max_subdivisions, problem.spec().evaluation.subdivisions));
  }
}

// Where the plan starts: --start's solution, --from-motion's fit (the motion kept in `motion`,
// its deviation printed), or nothing (the problem's own initial guess).
std::optional<Eigen::VectorXd> planStart(const Problem& problem, const std::string& start_path,
                                         const std::string& from_motion,
                                         const std::string& interpolation, double step,
                                         std::optional<MotionPieces>& motion) {
  if (!start_path.empty() && !from_motion.empty()) {
    throw std::invalid_argument("--start and --from-motion: give one starting point");
  }
  if (from_motion.empty() && (!interpolation.empty() || step > 0.0)) {
    throw std::invalid_argument("--interpolation and --step apply to --from-motion FILE only");
  }
  std::optional<Eigen::VectorXd> start;
  if (!start_path.empty()) start = startingPoint(problem, start_path);
  if (!from_motion.empty()) {
    motion = readMotion(from_motion, interpolation, "--interpolation", step);
    start = fitProblemToMotion(problem, *motion);
    const MotionDeviation fitted = motionDeviation(problem, *start, *motion);
    std::printf(
        "from motion %s: the problem's B-spline fitted to it (least squares), largest deviation "
        "%.4g (joint %s at t = %.4g s)\n",
        from_motion.c_str(), fitted.max, fitted.joint.c_str(), fitted.t);
  }
  return start;
}

// plan's report on stdout: the status, the motion's numbers, the certificate, the worst rows, the
// hint, the deviation from --from-motion's motion and the files written.
void printPlanResult(const Problem& problem, const PlanResult& r, const PlanOptions& options,
                     const std::optional<MotionPieces>& motion, const std::string& out_dir) {
  const std::string sol = (fs::path(out_dir) / "solution.json").string();
  const std::string cer = (fs::path(out_dir) / "certificate.json").string();
  const std::string tra = (fs::path(out_dir) / "trajectory.csv").string();
  std::printf("status: %s\n", toString(r.status));
  const std::string objective = std::isfinite(r.objective)
                                    ? printfText("%.6e", r.objective)
                                    : std::string("n/a (not evaluable at this motion)");
  std::printf("duration T = %.4f s, objective = %s, %d outer / %d inner iterations, %.2f s\n",
              problem.duration(r.x), objective.c_str(), r.alm.outer_iterations,
              r.alm.total_inner_iterations, r.seconds);
  if (r.refinements.size() > 1) {
    std::printf("refinement: %zu solves, the optimiser's rows on %d interval%s per knot span\n",
                r.refinements.size(), r.subdivisions, r.subdivisions == 1 ? "" : "s");
  }
  if (options.certify) {
    std::printf("certificate: %s\n", certificateSummary(r.certificate).c_str());
    printOneSided(r.certificate);
  }
  for (std::size_t i = 0; i < r.worst.size() && i < 5; ++i)
    std::printf("  worst: %s\n", r.worst[i].c_str());
  if (!r.hint.empty()) std::printf("hint: %s\n", r.hint.c_str());
  if (const TrackTerm* track = problem.track()) {
    // objective.track: the nearest certified motion to the tracked one (when certified).
    const MotionDeviation d = motionDeviation(problem, r.x, *track->motion);
    std::printf(
        "track: deviation from %s: largest |q - q_motion| = %.4g (joint %s at t = %.4g s of the "
        "motion; at equal fractions of the durations, %.4g s and %.4g s); the term w int |q - "
        "q_motion|^2 dt = %.4g (weight %g; solution.json: track)\n",
        track->motion->source.c_str(), d.max, d.joint.c_str(), d.t, track->duration,
        problem.duration(r.x), trackValue(problem, r.x), track->weight);
  }
  if (motion &&
      (problem.track() == nullptr || fs::weakly_canonical(problem.track()->motion->source) !=
                                         fs::weakly_canonical(motion->source))) {
    const MotionDeviation d = motionDeviation(problem, r.x, *motion);
    std::printf(
        "deviation from the motion: largest |q - q_motion| = %.4g (joint %s at t = %.4g s of the "
        "motion; compared at equal fractions of the durations, %.4g s and %.4g s)\n",
        d.max, d.joint.c_str(), d.t, motion->breakpoints.back(), problem.duration(r.x));
  }
  std::printf("wrote %s, %s, %s\n", sol.c_str(), options.certify ? cer.c_str() : "(no certificate)",
              tra.c_str());
}

int planCommand(const std::string& problem_path, const std::string& out_dir, const CliOptions& cli,
                const std::string& progress, bool no_certify, int samples,
                const std::string& start_path, const std::string& from_motion,
                const std::string& interpolation, double step) {
  if (!cli.remainder.empty()) {
    throw std::invalid_argument(
        "--remainder: plan does not take a remainder mode (its certificate is always rigorous); "
        "use --tighten-by-remainder on|off for the optimiser's tightening");
  }
  checkRange(samples, ranges::kSamples, "--samples");
  const Problem problem = Problem::load(problem_path);
  const PlanOptions options = cli.planOptions(problem.spec(), !no_certify);
  printPlanHeader(problem_path, problem, options, progress);
  // --from-motion: the problem's B-spline fitted to the motion (least squares), the start.
  std::optional<MotionPieces> motion;
  const std::optional<Eigen::VectorXd> start =
      planStart(problem, start_path, from_motion, interpolation, step, motion);
  OutputFolder folder(out_dir);  // created before the solve: a bad --out fails at once
  const PlanResult r = plan(
      problem, options, start ? &*start : nullptr,
      [&](const AlmIteration& it) { printIteration(it, progress); },
      [&](const PlanRefinement& next) { printRefinement(next, progress); });
  folder.commit(writePlanFolder(problem, r, options, samples,
                                [&](const std::string& name) { return folder.stage(name); }));
  printPlanResult(problem, r, options, motion, out_dir);
  switch (r.status) {
    case PlanStatus::converged_certified:
    case PlanStatus::certified_not_converged:
      return 0;
    case PlanStatus::converged_not_certified:
      return r.certificate.exitCode() == 0 ? 0 : r.certificate.exitCode();
    case PlanStatus::infeasible:
    case PlanStatus::iteration_limit:
    case PlanStatus::time_limit:
    case PlanStatus::not_converged:
      return 3;
  }
  return 3;
}

// X of a solution file; errors name the file.
Eigen::VectorXd decisionOf(const Problem& problem, const SolutionFile& s, const std::string& path) {
  return decisionVectorOf(problem, s, path);
}

// --at NAME=VALUE,...: each parameter named once (the library reads the values; a name given
// twice would silently take its last value).
void rejectRepeatedParameters(const std::string& text, const std::string& what) {
  std::vector<std::string> seen;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find(',', at), text.size());
    const std::string entry = text.substr(at, end - at);
    at = end + 1;
    const auto eq = entry.find('=');
    if (eq == std::string::npos) continue;  // the library's message names a malformed entry
    std::string name = entry.substr(0, eq);
    const auto a = name.find_first_not_of(" \t"), b = name.find_last_not_of(" \t");
    name = a == std::string::npos ? std::string() : name.substr(a, b - a + 1);
    if (std::find(seen.begin(), seen.end(), name) != seen.end()) {
      throw std::invalid_argument(what + ": parameter '" + name + "' is named twice in '" + text +
                                  "'");
    }
    seen.push_back(name);
  }
}

// The model of `loaded` at the parameter values `text` ("NAME=VALUE, ..."), and the canonical
// text of that point (every parameter, shortest round-trip numbers): Certificate::point.
std::pair<Problem, std::string> problemAtPoint(const Problem& loaded, const std::string& text,
                                               const std::string& what) {
  rejectRepeatedParameters(text, what);
  Problem p = loaded.atParameters(loaded.parseParameterValues(text, what));
  std::string point;
  for (const auto& u : p.uncertainParameters())
    point += (point.empty() ? "" : ", ") + u.name + "=" + numberText(u.nominal);
  if (point.empty()) {
    throw std::invalid_argument(what +
                                ": the problem has no uncertain parameters (nothing to "
                                "certify at a point)");
  }
  return {std::move(p), point};
}

void printUnproven(const Certificate& c);

int certifyCommand(const std::string& solution_path, const std::string& problem_override,
                   const std::string& out, const std::string& at, const CliOptions& cli) {
  const SolutionFile s = readSolution(solution_path);
  const Problem loaded = loadProblemOf(s, solution_path, problem_override);
  // --at: the model at these parameter values only (a point of the box, not the box): a point
  // certificate, written to its own file by default so that it never replaces the box's.
  std::string point;
  std::optional<Problem> at_point;
  if (!at.empty()) {
    auto [p, text] = problemAtPoint(loaded, at, "--at");
    at_point.emplace(std::move(p));
    point = text;
  }
  const Problem& problem = at_point ? *at_point : loaded;
  const Eigen::VectorXd x = decisionOf(problem, s, solution_path);
  Certificate c = certify(problem, x, cli.certifyOptions(problem.spec()));
  c.point = point;
  const fs::path path = out.empty()
                            ? fs::path(solution_path).parent_path() /
                                  (point.empty() ? "certificate.json" : "certificate_at.json")
                            : fs::path(out);
  {
    OutputFolder folder(path.parent_path().empty() ? fs::path(".") : path.parent_path());
    writeCertificate(folder.stage(path.filename().string()), problem, c);
    folder.commit({});
  }
  std::printf("certificate: %s\ncertified: %s\nwrote %s\n", certificateSummary(c).c_str(),
              certificateScope(c).c_str(), path.string().c_str());
  printOneSided(c);
  printUnproven(c);
  return c.exitCode();
}

// certify PROBLEM --motion FILE: a motion planned elsewhere (motion.hpp), converted into the
// B-spline its certificate proves; DIR gets solution.json (that B-spline, so that certify,
// certify --check, view and plot read it like a plan), certificate.json, trajectory.csv,
// models.json and figures.json.
int certifyMotionCommand(const std::string& problem_path, const std::string& motion_path,
                         const std::string& interpolation, const std::string& out_dir,
                         const CliOptions& cli, int samples, double step) {
  checkRange(samples, ranges::kSamples, "--samples");
  const Problem loaded = Problem::load(problem_path);
  const MotionFit fit =
      fitMotion(loaded, readMotion(motion_path, interpolation, "--interpolation", step));
  const Certificate c = certify(fit.problem, fit.x, cli.certifyOptions(fit.problem.spec()));
  {
    OutputFolder folder(out_dir);
    folder.commit(writePlanFolder(fit, c, samples,
                                  [&](const std::string& name) { return folder.stage(name); }));
  }
  const MotionPieces& m = fit.pieces;
  std::printf("motion: %s, %s, %zu pieces of degree %d, C^%d at the breakpoints, T = %.6g s\n",
              motion_path.c_str(), toString(m.interpolation), m.breakpoints.size() - 1, m.degree,
              m.continuity, m.breakpoints.back());
  std::printf("certificate: %s\ncertified: %s\n", certificateSummary(c).c_str(),
              certificateScope(c).c_str());
  std::printf(
      "certified motion: the B-spline of %s; the declared interpolant differs from it by at "
      "most %.3g in q, %.3g in q', %.3g in q'' (rigorous bounds)\n",
      (fs::path(out_dir) / "solution.json").string().c_str(), fit.deviation[0], fit.deviation[1],
      fit.deviation[2]);
  if (!m.wrenches.empty()) {
    std::printf(
        "the extra contacts' wrenches: linear between the breakpoints (C^0 B-spline), the "
        "certified ones differ from them by at most %.3g (rigorous bound, %s)\n",
        fit.wrench_deviation, fit.wrench_deviation_at.c_str());
  }
  if (m.interpolation == Interpolation::euler_semi_implicit) {
    std::printf(
        "euler-semi-implicit: q integrated from the first knot with the steps' constant "
        "accelerations departs from the file's knots by up to %.3g (joint %s at t = %.6g s)\n",
        m.knot_drift, m.knot_drift_joint.c_str(), m.knot_drift_time);
  }
  if (!fit.acceleration_jumps.empty()) {
    const auto worst = std::max_element(
        fit.acceleration_jumps.begin(), fit.acceleration_jumps.end(),
        [](const MotionFit::Jump& a, const MotionFit::Jump& b) { return a.size < b.size; });
    std::printf(
        "q'' jumps at %zu breakpoints (C^%d motion; largest %.4g at t = %.6g s, joint %s): the "
        "torque rows are certified piece by piece (certificate.json: motion.acceleration_jumps)\n",
        fit.acceleration_jumps.size(), m.continuity, worst->size, worst->t, worst->joint.c_str());
  }
  std::printf("wrote %s\n", out_dir.c_str());
  printUnproven(c);
  return c.exitCode();
}

// The entries that claim only their enclosure's lower end over the uncertain box (the friction
// cone, certified at the box's corners: CertificateEntry::one_sided).
void printOneSided(const Certificate& c) {
  int n = 0;
  for (const auto& e : c.entries) n += e.one_sided.empty() ? 0 : 1;
  if (n == 0) return;
  std::printf(
      "one-sided: %d friction entr%s certified at the box's corners: only the enclosure's lower "
      "end bounds the row over the box (the upper end is the corners' hull)\n",
      n, n == 1 ? "y" : "ies");
}

// The entries not proven (the first 10), with their witnesses.
void printUnproven(const Certificate& c) {
  int shown = 0;
  for (const auto& e : c.entries) {
    if (e.status == Status::proven || shown >= 10) continue;
    ++shown;
    std::printf("  %s %s on [%.4f, %.4f] s: enclosure [%.6g, %.6g]%s, bounds [%.6g, %.6g]",
                toString(e.status), e.constraint.c_str(), e.t0, e.t1, e.enclosure.lower(),
                e.enclosure.upper(), e.one_sided.empty() ? "" : " (lower end only)", e.lo, e.hi);
    if (e.status == Status::violated && e.interval >= 0)
      std::printf(", witness t = %.5f value %.6g", e.witness_time, e.witness_value);
    if (!e.note.empty()) std::printf(" (%s)", e.note.c_str());
    std::printf("\n");
  }
}

// The certification options of `spec` with the settings a certificate records (order, depth,
// elementary functions; validated naming the certificate's fields) and the threads of --threads.
CertifyOptions recordedSettings(const ProblemSpec& spec, const CertificateFile& c,
                                const std::string& certificate_path, const CliOptions& cli) {
  CertifyOptions o = spec.certify;
  OptionSources s = spec.option_sources;
  const std::string field = certificate_path + ": field ";
  s.set("CertifyOptions::taylor_order", field + "'order'");
  s.set("CertifyOptions::max_depth", field + "'max_depth'");
  o.taylor_order = c.taylor_order;
  o.max_depth = c.max_depth;
  if (c.elementary_functions != "mpfr" && c.elementary_functions != "libm+4ulp") {
    throw std::invalid_argument(field +
                                "'elementary_functions': expected \"mpfr\" or "
                                "\"libm+4ulp\", got '" +
                                c.elementary_functions + "'");
  }
  o.elementary = c.elementary_functions == "libm+4ulp" ? ElementaryBackend::libm_4ulp
                                                       : ElementaryBackend::mpfr;
  o.threads = 0;
  if (cli.threads != -1)
    setByFlag(o.threads, cli.threads, "CertifyOptions::threads", "--threads", s);
  return validated(o, s);
}

// check's verdict once the re-derived certificate d agrees with the recorded one c: every
// constraint proven, and the box's certificate (or, with --at, a point certificate made there).
int verdict(const CertificateFile& c, const Certificate& d, const Problem& loaded,
            const std::string& point, const std::string& at) {
  if (!d.allProven()) {
    std::printf("not verified: NOT all proven (%d violated, %d undecided)\n", d.violated,
                d.undecided);
    return 1;
  }
  if (!at.empty()) {
    if (c.point.empty()) {
      std::printf(
          "not verified: --at %s: this is the certificate of the box, not a point "
          "certificate\n",
          at.c_str());
      return 1;
    }
    const std::string asked = problemAtPoint(loaded, at, "--at").second;
    if (asked != point) {
      std::printf("not verified: point certificate at %s, not at %s\n", point.c_str(),
                  asked.c_str());
      return 1;
    }
    std::printf("verified: point certificate at %s, every constraint proven at that point\n",
                point.c_str());
    return 0;
  }
  if (!c.point.empty()) {
    std::printf(
        "not verified: point certificate at %s proves that model only, not the uncertain "
        "box (check it as a point certificate with --at \"%s\")\n",
        point.c_str(), point.c_str());
    return 1;
  }
  std::printf("verified: every constraint proven for %s\n", certificateScope(d).c_str());
  return 0;
}

// certify --check CERTIFICATE SOLUTION: trusts nothing the certificate says. Exit 0 (verified)
// only when the certificate belongs to the solution's motion (same problem hash, same motion
// digest), re-certifying that motion with the certificate's recorded settings (order, depth,
// elementary functions, its point) gives every entry, the box and the summary exactly as
// recorded, every constraint is proven, and it is a certificate of the whole box — or, with
// --at P, a point certificate made at P. Else exit 1 (not verified), naming what differs.
int checkCommand(const std::string& certificate_path, const std::string& solution_path,
                 const std::string& problem_override, const std::string& at,
                 const CliOptions& cli) {
  const CertificateFile c = readCertificate(certificate_path);
  const SolutionFile s = readSolution(solution_path);
  const std::string digest =
      motionDigest(s.problem_hash, s.control_points, s.duration, s.contact_control_points);
  std::vector<std::string> differs;
  if (c.problem_hash != s.problem_hash) {
    differs.push_back("the problem (certificate " + c.problem_hash + ", solution " +
                      s.problem_hash + ")");
  }
  if (c.motion_digest != digest) {
    differs.push_back("the motion: control points or duration (certificate digest " +
                      c.motion_digest + ", solution's motion " + digest + ")");
  }
  if (!differs.empty()) {
    std::printf("not verified: %s does not belong to %s:\n", certificate_path.c_str(),
                solution_path.c_str());
    for (const auto& d : differs) std::printf("  differs: %s\n", d.c_str());
    return 1;
  }
  const Problem loaded = loadProblemOf(s, solution_path, problem_override);
  std::string point;
  std::optional<Problem> at_point;
  if (!c.point.empty()) {
    auto [p, text] =
        problemAtPoint(loaded, c.point, certificate_path + ": field 'point_certificate_at'");
    at_point.emplace(std::move(p));
    point = text;
  }
  const Problem& problem = at_point ? *at_point : loaded;
  const Eigen::VectorXd x = decisionOf(problem, s, solution_path);
  Certificate d = certify(problem, x, recordedSettings(problem.spec(), c, certificate_path, cli));
  d.point = point;
  std::printf("%s belongs to %s (motion %s)\n", certificate_path.c_str(), solution_path.c_str(),
              digest.c_str());
  std::printf("certified: %s\n", certificateScope(d).c_str());
  printOneSided(d);
  std::printf("re-derived: %s\n", certificateSummary(d).c_str());
  const std::vector<std::string> disagree = certificateDisagreements(certificate_path, c, d);
  if (!disagree.empty()) {
    std::printf("not verified: the certificate disagrees with the re-derived one:\n");
    for (const auto& line : disagree) std::printf("  %s\n", line.c_str());
    return 1;
  }
  return verdict(c, d, loaded, point, at);
}

int evaluateCommand(const std::string& problem_path, const CliOptions& cli,
                    const std::string& solution, int repeat) {
  checkRange(repeat, {1, 10000}, "--repeat");
  const Problem problem = Problem::load(problem_path);
  const EvaluateOptions o = cli.evaluateOptions(problem.spec());
  Eigen::VectorXd x = problem.initialGuess();
  if (!solution.empty()) {
    const SolutionFile s = readSolution(solution);
    if (s.problem_hash != problem.hash()) {
      throw std::invalid_argument(solution + ": a solution of another problem (hash " +
                                  s.problem_hash + ", " + problem_path + " has " + problem.hash() +
                                  ")");
    }
    x = decisionOf(problem, s, solution);
  }
  Evaluation ev;
  std::vector<double> times;
  for (int k = 0; k < std::max(1, repeat); ++k) {
    ev = evaluate(problem, x, o);
    times.push_back(ev.seconds);
  }
  std::sort(times.begin(), times.end());
  std::printf("%-44s %14s %14s %12s\n", "constraint", "lower", "upper", "worst margin");
  for (std::size_t r = 0; r < problem.rows().size(); ++r) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& enc : ev.enclosures) {
      if (r >= enc.size() || (std::isinf(enc[r].lower()) && std::isinf(enc[r].upper())))
        continue;  // no grid sample
      lo = std::min(lo, enc[r].lower());
      hi = std::max(hi, enc[r].upper());
    }
    if (lo > hi) std::swap(lo, hi);  // no bound on any interval (or no sample): (-inf, inf)
    std::printf("%-44s %14.6g %14.6g %12.4g\n", problem.rows()[r].name.c_str(), lo, hi,
                ev.worst_margin[r]);
  }
  for (std::size_t i = 0; i < problem.instantRows().size(); ++i) {
    std::printf("%-44s %14.6g %14s %12.4g\n", problem.instantRows()[i].name.c_str(),
                ev.instant_values[i], "", ev.instant_margin[i]);
  }
  for (const std::string& note : ev.notes) std::printf("not evaluable: %s\n", note.c_str());
  std::printf("method %s, order %d, remainder %s: %d intervals, median %.3f ms over %zu runs\n",
              toString(o.method), o.taylor_order, toString(o.remainder), problem.numIntervals(),
              1e3 * times[times.size() / 2], times.size());
  return 0;
}

int modelsCommand(const std::string& solution_path, const std::string& problem_override,
                  const std::string& row, const std::string& out) {
  const SolutionFile s = readSolution(solution_path);
  const Problem problem = loadProblemOf(s, solution_path, problem_override);
  const Eigen::VectorXd x = decisionOf(problem, s, solution_path);
  const std::string path =
      out.empty() ? (fs::path(solution_path).parent_path() / "models.json").string() : out;
  writeModels(path, problem, x, row);
  std::printf("wrote %s\n", path.c_str());
  return 0;
}

// inspect ROBOT.urdf: the tree as sipline reads it (joints, limits, masses, merged links, mimic
// couplings), what a user checks before writing a problem. inspect PROBLEM.yaml: the model as
// the problem resolves it (rooted at its support link, its frames added, its payloads at their
// nominal values), its uncertain parameters and its rows.
int inspectCommand(const std::string& file, const std::string& root) {
  const std::string ext = fs::path(file).extension().string();
  {
    std::ifstream in(file);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (text.find_first_not_of(" \t\r\n") == std::string::npos) {
      throw std::invalid_argument(file +
                                  ": the file is empty: inspect reads a URDF robot description "
                                  "(XML) or a problem file (.yaml)");
    }
  }
  if (ext == ".json") {
    throw std::invalid_argument(file +
                                ": a JSON file: inspect reads a URDF robot description (XML) or a "
                                "problem file (.yaml); a solution or certificate is read by "
                                "'sipline certify' and 'sipline view'");
  }
  if (ext != ".yaml" && ext != ".yml") {
    const sipline::Model model = sipline::Model::fromUrdf(file, root);
    std::printf("%s", model.summary().text().c_str());
    return 0;
  }
  if (!root.empty()) {
    throw std::invalid_argument("inspect --root: a problem file names its root (robot.root)");
  }
  const Problem problem = Problem::load(file);
  std::printf("%s", problem.model().summary().text().c_str());
  bool ranged = false;
  for (const auto& u : problem.uncertainParameters()) {
    std::printf("uncertain %s in [%s, %s], nominal %s\n", u.name.c_str(), numberText(u.lo).c_str(),
                numberText(u.hi).c_str(), numberText(u.nominal).c_str());
    ranged = ranged || u.lo < u.hi;
  }
  for (const auto& f : problem.spec().uncertain.frictions) {
    std::printf("uncertain friction[%s] mu in [%s, %s]: its friction rows take mu = %s\n",
                f.contact.c_str(), numberText(f.lo).c_str(), numberText(f.hi).c_str(),
                numberText(f.lo).c_str());
  }
  int cone = 0;
  for (const Row& row : problem.rows())
    cone += rowTraits(row.type).uncertain == UncertainPolicy::cone_corners ? 1 : 0;
  if (ranged && cone > 0) {
    std::printf(
        "one-sided: the friction cone (%d row%s) is certified at the box's corners: its "
        "certificate entries claim only their enclosure's lower end over the box\n",
        cone, cone == 1 ? "" : "s");
  }
  std::printf(
      "%d control points per joint, %d intervals, %d decision variables, %zu continuous "
      "rows, %zu instant rows\n",
      problem.numControlPoints(), problem.numIntervals(), problem.numParameters(),
      problem.rows().size(), problem.instantRows().size());
  return 0;
}

// plot DIR: tools/plot.py run by python3 without a shell (posix_spawnp with an argument
// vector), so no character of DIR or --out is ever interpreted. Exit 0 when the plotter wrote
// its figures, 1 when it failed (its message on stderr), 4 when it cannot be started.
int plotCommand(const std::string& dir, const std::string& out) {
  const fs::path script = sipline::cli::dataFile("tools/plot.py", "plot: the script");
  // The interpreter: $SIPLINE_PYTHON (`python -m sipline` sets its own), else python3 on PATH.
  const char* env_python = std::getenv("SIPLINE_PYTHON");
  const std::string python =
      env_python != nullptr && *env_python != '\0' ? env_python : std::string("python3");
  std::vector<std::string> args = {python, script.string()};
  if (!out.empty()) {
    args.emplace_back("--out");
    args.push_back(out);
  }
  args.emplace_back("--");  // DIR is positional even when it starts with '-'
  args.push_back(dir);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  std::fflush(stderr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, python.c_str(), nullptr, nullptr, argv.data(), environ);
  if (spawned != 0) {
    throw std::invalid_argument("plot: cannot start " + python + ": " + std::strerror(spawned));
  }
  int wstatus = 0;
  while (waitpid(pid, &wstatus, 0) < 0) {
    if (errno != EINTR) {
      throw std::runtime_error("plot: waiting for " + python + ": " + std::strerror(errno));
    }
  }
  return WIFEXITED(wstatus) && WEXITSTATUS(wstatus) == 0 ? 0 : 1;
}

#ifdef SIPLINE_HAVE_SIMULATE
// `sipline simulate DIR`: the plan replayed in MuJoCo (simulate/), or its scene's MJCF. Exit 0
// when the robot stands (or a fixed base ran), 1 when it fell, 4 bad input.
int simulateCommand(const sipline::sim::SimulateOptions& options, bool write_mjcf,
                    const std::string& mjcf_path, const std::string& progress) {
  if (write_mjcf || !mjcf_path.empty()) {
    std::printf("wrote %s\n", sipline::sim::writeMjcf(options, mjcf_path).c_str());
    return 0;
  }
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  int last_quarter = -1;
  auto bar = [&](int step, int steps) {
    if (progress == "quiet" || steps <= 0) return;
    const double done = static_cast<double>(step) / steps;
    if (progress == "json") {
      std::cerr << nlohmann::json{{"step", step}, {"steps", steps}}.dump() << std::endl;
    } else if (tty) {
      const int width = 40, filled = static_cast<int>(done * width);
      std::fprintf(stderr, "\rsimulate [%s%s] %3d%%  step %d / %d",
                   std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
                   static_cast<int>(100 * done), step, steps);
      if (step == steps) std::fputc('\n', stderr);
    } else if (static_cast<int>(4 * done) > last_quarter) {
      last_quarter = static_cast<int>(4 * done);
      std::fprintf(stderr, "simulate: %3d%%  step %d / %d\n", 25 * last_quarter, step, steps);
    }
  };
  const sipline::sim::SimulateResult r = sipline::sim::simulate(options, bar);
  std::printf("%s\n", r.verdict.c_str());
  std::printf("wrote %s, %s (%d steps of %.4g ms in %.2f s wall)\n", r.csv.c_str(),
              r.metrics.c_str(), r.steps, 1e3 * r.timestep, r.wall_seconds);
  return r.fell ? 1 : 0;
}
#endif

// The command line's values, filled by CLI11 as it parses (each add*Command binds its options to
// these fields), then read by dispatch.
struct CommandLine {
  std::string problem, out_dir = "out", solution, progress = "text", out, problem_override;
  CliOptions cli;
  int repeat = 1, samples = 401;
  bool no_certify = false;
  std::string start_path, from_motion, plan_interpolation;  // plan
  std::string check, motion, interpolation, at;             // certify
  std::string row;                                          // models
  std::string inspect_urdf, inspect_root;                   // inspect
  ViewOptions view;                                         // view
#ifdef SIPLINE_HAVE_SIMULATE
  sipline::sim::SimulateOptions sim;  // simulate
  bool write_mjcf = false;
  std::string mjcf_path, sim_progress = "text";
#endif
  CLI::App *plan_cmd = nullptr, *cert_cmd = nullptr, *eval_cmd = nullptr, *models_cmd = nullptr,
           *inspect_cmd = nullptr, *plot_cmd = nullptr, *view_cmd = nullptr, *sim_cmd = nullptr;
  CLI::Option* cert_samples = nullptr;
  double plan_step = 0.0, cert_step = 0.0;  // --step H (plan --from-motion, certify --motion)
  CLI::Option *plan_step_opt = nullptr, *cert_step_opt = nullptr;
};

std::string ordersHelp() {
  std::string s;
  for (int o : builtTaylorOrders()) s += (s.empty() ? "" : ", ") + std::to_string(o);
  return "Taylor order: one of the built orders (" + s + ")";
}

void addPlanCommand(CLI::App& app, CommandLine& a) {
  a.plan_cmd = app.add_subcommand(
      "plan", "solve the problem, certify the result, write solution/certificate/trajectory");
  a.plan_cmd->add_option("problem", a.problem, "problem file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  a.plan_cmd->add_option("--out", a.out_dir, "output directory")->capture_default_str();
  a.plan_cmd
      ->add_option("--start", a.start_path,
                   "SOLUTION.json: start from this solution's motion instead of standing still "
                   "(e.g. a grid plan of the same problem)")
      ->check(CLI::ExistingFile);
  a.plan_cmd
      ->add_option("--from-motion", a.from_motion,
                   "FILE: start from a motion planned elsewhere (a knot file or a piecewise "
                   "polynomial, as certify --motion reads): the problem's B-spline fitted to it "
                   "by least squares; the plan reports its largest deviation from the motion")
      ->check(CLI::ExistingFile);
  a.plan_cmd->add_option("--interpolation", a.plan_interpolation,
                         "with --from-motion, a knot file's interpolation (as certify --motion)");
  a.plan_step_opt = a.plan_cmd->add_option(
      "--step", a.plan_step,
      "H [s]: with --from-motion, the knots' fixed step (as certify --motion)");
  a.plan_cmd->add_option("--method", a.cli.method,
                         "constraint evaluation: taylor (default) or grid");
  a.plan_cmd->add_option("--order", a.cli.order, ordersHelp());
  a.plan_cmd->add_option("--tighten-by-remainder", a.cli.tighten,
                         "on or off: constrain each coefficient plus the rigorous remainder "
                         "(default: the problem's solver.tighten_by_remainder)");
  a.plan_cmd->add_option("--remainder", a.cli.remainder, "(evaluate only; rejected with a hint)");
  a.plan_cmd->add_option("--grid-points", a.cli.grid_points, "instants of the grid method");
  a.plan_cmd->add_option("--jacobian", a.cli.jacobian,
                         "the optimiser's interval Jacobians: auto (default: analytic where every "
                         "row has one, else Jets), analytic or jet");
  a.plan_cmd->add_option("--uncertain", a.cli.uncertain,
                         "with uncertain parameters: corners (optimise every corner of their box) "
                         "or nominal (the nominal model only); the certificate is the box's");
  a.plan_cmd->add_option("--threads", a.cli.threads, "threads (0: all cores)");
  a.plan_cmd->add_option("--progress", a.progress, "text, quiet or json (JSON lines on stderr)")
      ->check(CLI::IsMember({"text", "quiet", "json"}));
  a.plan_cmd->add_flag("--no-certify", a.no_certify, "skip the certification");
  a.plan_cmd->add_flag("--fast-libm", a.cli.fast_libm,
                       "certify with libm widened by 4 ulps instead of MPFR (faster; rests on "
                       "glibc's error bounds)");
  a.plan_cmd->add_option("--samples", a.samples, "instants in trajectory.csv")
      ->capture_default_str();
}

void addCertifyCommand(CLI::App& app, CommandLine& a) {
  a.cert_cmd = app.add_subcommand(
      "certify",
      "re-check a saved solution rigorously (exit 0 proven, 1 violated, 2 undecided, 4 bad "
      "input; with --check: 0 verified, 1 not verified, 4 bad input)");
  a.cert_cmd->add_option("solution", a.solution, "solution.json (with --motion: PROBLEM.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  a.cert_cmd->add_option("--problem", a.problem_override,
                         "problem file (default: the one named in the solution)");
  a.cert_cmd->add_option("--out", a.out,
                         "certificate file (default: certificate.json next to the solution; "
                         "with --at: certificate_at.json, never the box's certificate.json)");
  a.cert_cmd
      ->add_option("--check", a.check,
                   "CERTIFICATE: verify it against the solution: re-certify the solution's motion "
                   "with the certificate's recorded settings and compare every entry; exit 0 "
                   "verified (it belongs, agrees, proves every constraint over the whole box, or "
                   "with --at at that point), 1 not verified")
      ->check(CLI::ExistingFile);
  a.cert_cmd->add_option("--order", a.cli.order, ordersHelp());
  a.cert_cmd->add_option("--max-depth", a.cli.depth, "bisection depth for undecided intervals");
  a.cert_cmd->add_flag(
      "--fast-libm", a.cli.fast_libm,
      "libm widened by 4 ulps instead of MPFR (faster; rests on glibc's error bounds)");
  a.cert_cmd->add_option("--threads", a.cli.threads, "threads (0: all cores)");
  a.cert_cmd
      ->add_option("--motion", a.motion,
                   "FILE: certify a motion planned elsewhere (knots as CSV with trajectory.csv's "
                   "column names, or a piecewise polynomial as JSON) for the problem given as "
                   "the positional argument (PROBLEM.yaml); --out is then a folder (default: out)")
      ->check(CLI::ExistingFile);
  a.cert_cmd->add_option("--interpolation", a.interpolation,
                         "with --motion, a knot file's interpolation: cubic-hermite, quintic, "
                         "natural-cubic, clamped-cubic, euler-semi-implicit");
  a.cert_step_opt = a.cert_cmd->add_option(
      "--step", a.cert_step,
      "H [s]: with --motion, the knots are H apart (knot k at k H: a fixed-step integrator's or "
      "DDP's nodes, as euler-semi-implicit joins them); the file's t column is then optional "
      "(checked when given)");
  a.cert_samples =
      a.cert_cmd->add_option("--samples", a.samples, "with --motion: instants in trajectory.csv")
          ->capture_default_str();
  a.cert_cmd->add_option(
      "--at", a.at,
      "NAME=VALUE,...: certify the model at these uncertain parameter values "
      "only (the others nominal) instead of their whole box: a point certificate "
      "(with --check: verify a point certificate made at these values)");
}

// evaluate, models, inspect and plot.
void addSmallCommands(CLI::App& app, CommandLine& a) {
  a.eval_cmd = app.add_subcommand("evaluate", "evaluate every constraint once and time it");
  a.eval_cmd->add_option("problem", a.problem, "problem file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  a.eval_cmd->add_option("--method", a.cli.method, "taylor, grid or interval");
  a.eval_cmd->add_option("--order", a.cli.order, ordersHelp());
  a.eval_cmd->add_option("--remainder", a.cli.remainder, "none, truncation or rigorous");
  a.eval_cmd
      ->add_option("--solution", a.solution,
                   "evaluate at this solution (default: the initial guess)")
      ->check(CLI::ExistingFile);
  a.eval_cmd->add_option("--grid-points", a.cli.grid_points, "instants of the grid method");
  a.eval_cmd->add_option("--depth", a.cli.depth, "bisection depth of the interval method");
  a.eval_cmd->add_option("--threads", a.cli.threads, "threads (0: all cores)");
  a.eval_cmd->add_option("--repeat", a.repeat, "repeat and report the median time")
      ->capture_default_str();

  a.models_cmd = app.add_subcommand(
      "models", "write one constraint's per-interval Taylor models (orders 5, 10) to JSON");
  a.models_cmd->add_option("solution", a.solution, "solution.json")
      ->required()
      ->check(CLI::ExistingFile);
  a.models_cmd->add_option("--problem", a.problem_override,
                           "problem file (default: the one named in the solution)");
  a.models_cmd->add_option(
      "--row", a.row,
      "constraint row name, e.g. 'torque[RLEG_JOINT2]' (default: the tightest torque)");
  a.models_cmd->add_option("--out", a.out,
                           "output file (default: models.json next to the solution)");

  a.inspect_cmd = app.add_subcommand(
      "inspect",
      "print a URDF's tree as sipline reads it: joints, limits, masses, merged links, mimic "
      "couplings; or a problem file's model (its root, frames and nominal payloads), uncertain "
      "parameters and rows");
  a.inspect_cmd->add_option("urdf", a.inspect_urdf, "URDF file, or a problem file (.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  a.inspect_cmd->add_option("--root", a.inspect_root,
                            "re-root the tree at this link (default: the URDF's root)");

  a.plot_cmd = app.add_subcommand("plot", "turn a plan's output directory into PNG figures");
  a.plot_cmd->add_option("dir", a.out_dir, "output directory of 'sipline plan'")
      ->required()
      ->check(CLI::ExistingDirectory);
  a.plot_cmd->add_option("--out", a.out, "directory for the PNGs (default: DIR/plots)");
}

void addViewCommand(CLI::App& app, CommandLine& a) {
  a.view_cmd = app.add_subcommand(
      "view", "write DIR/view.html: the motion in 3D and every row with its certified enclosures");
  a.view_cmd->add_option("dir", a.view.dir, "output directory of 'sipline plan'")->required();
  a.view_cmd->add_option("--out", a.view.out, "page to write (default: DIR/view.html)");
  a.view_cmd->add_option("--problem", a.view.problem,
                         "problem file (default: the one named in the solution)");
  a.view_cmd->add_option("--samples", a.view.samples, "instants in [0, T]")->capture_default_str();
  a.view_cmd->add_option(
      "--package-root", a.view.package_roots,
      "DIR (repeatable): a folder whose mesh files the page may embed besides the "
      "URDF's own (package://PKG/... is searched as DIR/PKG/...); meshes elsewhere "
      "are refused");
  a.view_cmd->add_option("--bundle", a.view.bundle,
                         "viewer page template (default: the built or installed one)");
}

void addSimulateCommand(CLI::App& app, CommandLine& a) {
  a.sim_cmd = app.add_subcommand(
      "simulate",
      "replay a plan in MuJoCo (feedforward torques + joint PD, 1 kHz): writes DIR/sim/sim.csv "
      "and metrics.json and prints a verdict (exit 0 stands, 1 fell, 4 bad input); "
      "--write-mjcf writes the scene for MuJoCo's own tools");
#ifdef SIPLINE_HAVE_SIMULATE
  a.sim_cmd->add_option("dir", a.sim.dir, "output directory of 'sipline plan'")->required();
  a.sim_cmd->add_option("--problem", a.sim.problem,
                        "problem file (default: the one named in the solution)");
  a.sim_cmd->add_option("--out", a.sim.out, "output directory (default: DIR/sim)");
  a.sim_cmd->add_option("--kp", a.sim.kp, "joint PD stiffness [N m/rad], every joint")
      ->capture_default_str();
  a.sim_cmd->add_option("--kd", a.sim.kd, "joint PD damping [N m s/rad], every joint")
      ->capture_default_str();
  a.sim_cmd
      ->add_option("--contact-timeconst", a.sim.contact_timeconst,
                   "time constant of MuJoCo's soft contacts [s] (MuJoCo's default: 0.02)")
      ->capture_default_str();
  a.sim_cmd
      ->add_option("--contact-dampratio", a.sim.contact_dampratio,
                   "damping ratio of MuJoCo's soft contacts (1: critical, MuJoCo's default)")
      ->capture_default_str();
  a.sim_cmd
      ->add_option("--impratio", a.sim.impratio,
                   "MuJoCo's impratio: friction stiffness over normal stiffness (>= 1)")
      ->capture_default_str();
  a.sim_cmd
      ->add_option("--noslip-iterations", a.sim.noslip_iterations,
                   "MuJoCo's noslip_iterations: the no-slip post-solver's passes (0: none)")
      ->capture_default_str();
  a.sim_cmd
      ->add_option("--torsional-friction", a.sim.torsional_friction,
                   "MuJoCo's torsional friction [m] on every contact (condim 4; 0: condim 3)")
      ->capture_default_str();
  a.sim_cmd
      ->add_option("--settle", a.sim.settle,
                   "stand in the start posture this long [s] before the replay")
      ->capture_default_str();
  a.sim_cmd->add_option("--timestep", a.sim.timestep, "largest step [s]")->capture_default_str();
  a.sim_cmd->add_option("--duration", a.sim.duration,
                        "replay the plan's first seconds (default: T)");
  a.sim_cmd->add_option("--fall-tilt", a.sim.fall_tilt, "fallen: base tilted beyond this [rad]")
      ->capture_default_str();
  a.sim_cmd
      ->add_option("--fall-distance", a.sim.fall_distance,
                   "fallen: centre of mass this far from the plan's [m]")
      ->capture_default_str();
  a.sim_cmd->add_flag("--write-mjcf", a.write_mjcf,
                      "write the scene's MJCF (OUT/scene.xml) instead of simulating");
  a.sim_cmd->add_option("--mjcf", a.mjcf_path, "write the scene's MJCF to this file instead");
  a.sim_cmd->add_option("--progress", a.sim_progress, "text, quiet or json (JSON lines on stderr)")
      ->check(CLI::IsMember({"text", "quiet", "json"}));
#else
  a.sim_cmd->allow_extras();
#endif
}

// Runs the parsed subcommand; bad input throws (main turns it into kExitInput).
int dispatch(CommandLine& a) {
  for (const auto& [opt, value] :
       {std::pair{a.plan_step_opt, a.plan_step}, {a.cert_step_opt, a.cert_step}}) {
    if (opt->count() > 0 && !(value > 0.0 && std::isfinite(value))) {
      throw std::invalid_argument("--step " + numberText(value) +
                                  ": the knots' step must be a positive finite number of seconds");
    }
  }
  if (*a.plan_cmd)
    return planCommand(a.problem, a.out_dir, a.cli, a.progress, a.no_certify, a.samples,
                       a.start_path, a.from_motion, a.plan_interpolation, a.plan_step);
  if (*a.cert_cmd && !a.motion.empty()) {
    if (!a.check.empty() || !a.at.empty() || !a.problem_override.empty()) {
      throw std::invalid_argument(
          "--motion certifies a motion file for the problem given as the positional argument: "
          "--check, --at and --problem do not apply (check the written certificate with "
          "certify --check DIR/certificate.json DIR/solution.json)");
    }
    return certifyMotionCommand(a.solution, a.motion, a.interpolation,
                                a.out.empty() ? "out" : a.out, a.cli, a.samples, a.cert_step);
  }
  if (*a.cert_cmd &&
      (!a.interpolation.empty() || a.cert_samples->count() > 0 || a.cert_step_opt->count() > 0)) {
    throw std::invalid_argument(
        "--interpolation, --step and --samples apply to --motion FILE only");
  }
  if (*a.cert_cmd && !a.check.empty()) {
    if (a.cli.order != 0 || a.cli.depth != -1 || a.cli.fast_libm || !a.out.empty()) {
      throw std::invalid_argument(
          "--check re-certifies with the certificate's recorded settings and writes nothing: "
          "--order, --max-depth, --fast-libm and --out do not apply");
    }
    return checkCommand(a.check, a.solution, a.problem_override, a.at, a.cli);
  }
  if (*a.cert_cmd) return certifyCommand(a.solution, a.problem_override, a.out, a.at, a.cli);
  if (*a.eval_cmd) return evaluateCommand(a.problem, a.cli, a.solution, a.repeat);
  if (*a.models_cmd) return modelsCommand(a.solution, a.problem_override, a.row, a.out);
  if (*a.plot_cmd) return plotCommand(a.out_dir, a.out);
  if (*a.inspect_cmd) return inspectCommand(a.inspect_urdf, a.inspect_root);
  if (*a.sim_cmd) {
#ifdef SIPLINE_HAVE_SIMULATE
    return simulateCommand(a.sim, a.write_mjcf, a.mjcf_path, a.sim_progress);
#else
    throw std::invalid_argument(
        "simulate: this sipline was built without MuJoCo. Install it (Debian 12: apt-get "
        "install libmujoco-dev, or scripts/install-deps.sh), then re-run cmake -S . -B build "
        "and rebuild: the simulate layer is built when MuJoCo's CMake package is found");
#endif
  }
  if (*a.view_cmd) {
    std::printf("wrote %s\n", writeView(a.view).c_str());
    return 0;
  }
  return kExitInput;
}

}  // namespace

int main(int argc, char** argv) {
  // Ceres logs a failed inner solve ("Terminating: Residual and Jacobian evaluation failed.")
  // at ERROR level, one line per outer iteration; the command reports the plan's status and its
  // worst rows itself, so glog shows only fatal messages.
  FLAGS_minloglevel = google::GLOG_FATAL;
  CLI::App app{
      "sipline — robot motions whose constraints hold at every instant (B-splines + Taylor "
      "models)"};
  app.require_subcommand(1);
  CommandLine a;
  addPlanCommand(app, a);
  addCertifyCommand(app, a);
  addSmallCommands(app, a);
  addViewCommand(app, a);
  addSimulateCommand(app, a);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitInput;
  }
  try {
    return dispatch(a);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sipline: error: %s\n", e.what());
    return kExitInput;
  } catch (const std::domain_error& e) {
    std::fprintf(stderr, "sipline: error: %s\n", e.what());
    return kExitInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sipline: error: %s\n", e.what());
    return kExitInput;
  }
}
