// Motions planned elsewhere: knot files, piecewise polynomials, their conversion into the
// B-spline a certificate proves (see motion.hpp).
#include "sipline/sip/motion.hpp"

#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>

#include "sipline/bspline/bernstein.hpp"
#include "sipline/bspline/span_models.hpp"
#include "sipline/sip/io.hpp"
#include "sipline/sip/options.hpp"
#include "util/hash.hpp"

namespace sipline::sip {

using nlohmann::json;

namespace {

// The Taylor order of the representation-error bound: exact for pieces up to degree 9 (the
// largest a motion may have), so the remainders hold rounding only.
constexpr int kFitOrder = 10;
using FitModel = TaylorModel<kFitOrder, RemainderMode::rigorous>;
constexpr int kMaxDegree = 9;
// How far the motion's first knot may be from the problem's start posture (rad or m per joint).
constexpr double kStartTolerance = 1e-6;

constexpr std::array<std::pair<Interpolation, const char*>, 6> kKinds{{
    {Interpolation::cubic_hermite, "cubic-hermite"},
    {Interpolation::quintic, "quintic"},
    {Interpolation::natural_cubic, "natural-cubic"},
    {Interpolation::clamped_cubic, "clamped-cubic"},
    {Interpolation::euler_semi_implicit, "euler-semi-implicit"},
    {Interpolation::piecewise_polynomial, "piecewise-polynomial"},
}};

std::string readBytes(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the " + what);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string sha256(const std::string& bytes) {
  detail::Sha256 h;
  h.add(bytes);
  return h.hex();
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// One CSV record: fields split at commas outside double quotes ("" inside quotes is a quote).
std::vector<std::string> csvFields(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cur += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

// The columns of trajectory.csv that are outputs (what sipline computes), ignored on reading.
bool outputColumn(const std::string& name) {
  static const char* kPrefixes[] = {
      "tau:", "x:", "y:", "z:", "err:", "cx:", "cy:", "cz:", "g:", "gap:"};
  static const char* kNames[] = {"Fx", "Fy", "Fz", "Mx", "My", "Mz", "zmp_x", "zmp_y"};
  for (const char* p : kPrefixes) {
    if (name.starts_with(p)) return true;
  }
  return std::find_if(std::begin(kNames), std::end(kNames),
                      [&](const char* n) { return name == n; }) != std::end(kNames);
}

// Blossom of p(x) = sum_k c_k (x - a)^k at (x_1 .. x_d), d = c.size() - 1:
// sum_k c_k e_k(x_1 - a, ..., x_d - a) / binom(d, k), e_k the elementary symmetric polynomials.
long double blossom(const std::vector<long double>& c, double a, const std::vector<double>& x) {
  const int d = static_cast<int>(c.size()) - 1;
  std::vector<long double> e(static_cast<std::size_t>(d) + 1, 0.0L);
  e[0] = 1.0L;
  for (int r = 0; r < d; ++r) {
    const long double y = static_cast<long double>(x[static_cast<std::size_t>(r)]) - a;
    for (int k = r + 1; k >= 1; --k) e[k] += e[k - 1] * y;
  }
  long double sum = 0.0L, binom = 1.0L;
  for (int k = 0; k <= d; ++k) {
    sum += c[static_cast<std::size_t>(k)] * e[static_cast<std::size_t>(k)] / binom;
    binom = binom * static_cast<long double>(d - k) / static_cast<long double>(k + 1);
  }
  return sum;
}

// The polynomial with interval coefficients c (ascending powers of t - a) as a Taylor model on
// `domain`, and its derivative of order `derivative` (coefficients k (k-1) .. c_k, exact).
FitModel pieceModel(const std::vector<Interval>& c, double a, const Interval& domain,
                    int derivative) {
  std::vector<Interval> d(c);
  for (int r = 0; r < derivative; ++r) {
    if (d.size() == 1) {
      d[0] = Interval(0.0);
      continue;
    }
    for (std::size_t k = 1; k < d.size(); ++k) d[k - 1] = d[k] * Interval(static_cast<double>(k));
    d.pop_back();
  }
  const FitModel s = FitModel::identity(domain) - Interval(a);
  FitModel p = FitModel::constant(0.0, domain) + d.back();
  for (std::size_t k = d.size() - 1; k-- > 0;) p = p * s + d[k];
  return p;
}

long double evalMid(const std::vector<Interval>& c, long double s, int derivative) {
  long double sum = 0.0L;
  for (std::size_t k = c.size(); k-- > static_cast<std::size_t>(derivative);) {
    long double f = 1.0L;
    for (int r = 0; r < derivative; ++r) f *= static_cast<long double>(k - r);
    sum = sum * s + f * static_cast<long double>(c[k].mid());
  }
  return sum;
}

// The ends of knot interval i of one joint, each number of the file enclosed: h = t_{i+1} - t_i,
// q, q' and q'' at both ends (q' and q'' 0 when the knots have none).
struct PieceEnds {
  Interval h, q0, q1, v0, v1, a0, a1;
};

// coefficients[j][i] = piece(ends, j, i) for every joint j and piece i: every kind's pieces from
// their knot interval's ends (a joint's pieces in order, i ascending).
template <class Piece>
void fillPieces(const MotionKnots& k, MotionPieces& p, const Piece& piece) {
  const auto I = [](double v) { return Interval(v); };
  const std::size_t n = k.joints.size(), np = k.t.size() - 1;
  // The kinds that need q' or q'' have checked their shape (interpolate, need).
  const auto shaped = [&](const Eigen::MatrixXd& m) {
    return m.rows() == static_cast<Eigen::Index>(n) &&
           m.cols() == static_cast<Eigen::Index>(np + 1);
  };
  const bool has_v = shaped(k.v), has_a = shaped(k.a);
  for (std::size_t j = 0; j < n; ++j) {
    const auto ji = static_cast<Eigen::Index>(j);
    for (std::size_t i = 0; i < np; ++i) {
      const auto ii = static_cast<Eigen::Index>(i);
      PieceEnds e{I(k.t[i + 1]) - I(k.t[i]),
                  I(k.q(ji, ii)),
                  I(k.q(ji, ii + 1)),
                  I(has_v ? k.v(ji, ii) : 0.0),
                  I(has_v ? k.v(ji, ii + 1) : 0.0),
                  I(has_a ? k.a(ji, ii) : 0.0),
                  I(has_a ? k.a(ji, ii + 1) : 0.0)};
      p.coefficients[j][i] = piece(e, j, i);
    }
  }
}

std::string place(const MotionKnots& k, std::size_t knot) {
  const int line = knot < k.lines.size() ? k.lines[knot] : 0;
  return line > 0 ? k.source + ":" + std::to_string(line)
                  : k.source + ": knot " + std::to_string(knot);
}

}  // namespace

const char* toString(Interpolation kind) {
  for (const auto& [k, name] : kKinds) {
    if (k == kind) return name;
  }
  return "?";
}

Interpolation parseInterpolation(const std::string& text, const std::string& where) {
  for (const auto& [k, name] : kKinds) {
    if (text == name) return k;
  }
  std::string list;
  for (const auto& [k, name] : kKinds) list += (list.empty() ? "" : ", ") + std::string(name);
  throw std::invalid_argument(where + ": unknown interpolation '" + text + "' (expected one of " +
                              list + ")");
}

namespace {

// A knot file's header: its column names, the line they are on, and what each column is.
struct KnotColumns {
  std::vector<std::string> header;
  int line = 0;
  // -1 ignored, 0 t, 1 + 3 j + d: joint j's derivative d (q, qd, qdd).
  std::vector<int> role;
  std::vector<int> wrench_of;           // a w: column's wrench row (-1: none)
  std::array<std::vector<int>, 3> has;  // per derivative: the joints with a column
  int t_col = -1;
};

// The first line that is not blank (a UTF-8 byte-order mark removed), split into fields; empty
// when the file has none. `number` counts the lines read.
std::vector<std::string> headerFields(std::istream& in, int* number, int* header_line) {
  std::string line;
  while (std::getline(in, line)) {
    ++*number;
    // A UTF-8 byte-order mark (spreadsheets and some writers put one first) is not a column name.
    if (*number == 1 && line.starts_with("\xEF\xBB\xBF")) line.erase(0, 3);
    if (trim(line).empty()) continue;
    *header_line = *number;
    return csvFields(line);
  }
  return {};
}

// What each header column is; the joints and wrench rows into `out` in the columns' order.
KnotColumns classifyColumns(std::vector<std::string> header, int header_line,
                            const std::string& path, MotionKnots& out) {
  KnotColumns k;
  k.header = std::move(header);
  k.line = header_line;
  const std::vector<std::string>& hd = k.header;
  const auto col = [&](std::size_t c) {
    return path + ":" + std::to_string(header_line) + ": column " + std::to_string(c + 1) + " '" +
           hd[c] + "'";
  };
  k.role.assign(hd.size(), -1);
  k.wrench_of.assign(hd.size(), -1);
  std::map<std::string, int> joint_index;
  for (std::size_t c = 0; c < hd.size(); ++c) {
    const std::string& h = hd[c];
    for (std::size_t e = 0; e < c; ++e) {
      if (hd[e] == h) {
        throw std::invalid_argument(col(c) + ": repeated (also column " + std::to_string(e + 1) +
                                    ")");
      }
    }
    if (h == "t") {
      k.t_col = static_cast<int>(c);
      k.role[c] = 0;
      continue;
    }
    if (h.starts_with("w:")) {
      // An extra contact's wrench component (fitMotion checks the names against the problem).
      if (h.size() == 2) throw std::invalid_argument(col(c) + ": no wrench row after the prefix");
      k.wrench_of[c] = static_cast<int>(out.wrenches.size());
      out.wrenches.push_back(h.substr(2));
      continue;
    }
    int d = -1;
    std::string name;
    for (const auto& [pre, deriv] :
         {std::pair<const char*, int>{"q:", 0}, {"qd:", 1}, {"qdd:", 2}}) {
      if (h.starts_with(pre)) {
        d = deriv;
        name = h.substr(std::string(pre).size());
      }
    }
    if (d < 0) {
      if (outputColumn(h)) continue;
      throw std::invalid_argument(
          col(c) +
          ": unknown column (expected t, q:JOINT, qd:JOINT, qdd:JOINT, or a column of "
          "trajectory.csv that sipline computes, which is ignored)");
    }
    if (name.empty()) throw std::invalid_argument(col(c) + ": no joint name after the prefix");
    if (!joint_index.count(name)) {
      if (d != 0) {
        throw std::invalid_argument(col(c) + ": joint '" + name +
                                    "' has no position column 'q:" + name + "' before it");
      }
      joint_index[name] = static_cast<int>(out.joints.size());
      out.joints.push_back(name);
    }
    const int j = joint_index[name];
    k.has[static_cast<std::size_t>(d)].push_back(j);
    k.role[c] = 1 + 3 * j + d;
  }
  return k;
}

// The header gives the knot times (or the step does), some joint, and qd (qdd) for every joint
// or none.
void checkColumns(const KnotColumns& k, const std::string& path, double step,
                  const MotionKnots& out) {
  const std::string at = path + ":" + std::to_string(k.line);
  if (k.t_col < 0 && step == 0.0) {
    throw std::invalid_argument(at +
                                ": no column 't' (the knot times, s; or give the fixed step: "
                                "--step H)");
  }
  if (out.joints.empty()) throw std::invalid_argument(at + ": no joint columns (q:JOINT)");
  const std::size_t n = out.joints.size();
  for (int d = 1; d <= 2; ++d) {
    const auto& h = k.has[static_cast<std::size_t>(d)];
    if (h.empty() || h.size() == n) continue;
    for (std::size_t j = 0; j < n; ++j) {
      if (std::find(h.begin(), h.end(), static_cast<int>(j)) == h.end()) {
        throw std::invalid_argument(at + ": column '" + (d == 1 ? "qd:" : "qdd:") + out.joints[j] +
                                    "' missing (the file gives " + (d == 1 ? "qd" : "qdd") +
                                    " for other joints: give it for every joint or none)");
      }
    }
  }
}

// The numbers of one record `f` (line `number`) in the columns that are read (0 elsewhere).
std::vector<double> recordValues(const std::vector<std::string>& f, const KnotColumns& k,
                                 const std::string& path, int number) {
  if (f.size() != k.header.size()) {
    throw std::invalid_argument(path + ":" + std::to_string(number) + ": " +
                                std::to_string(f.size()) + " fields, the header has " +
                                std::to_string(k.header.size()));
  }
  std::vector<double> values(k.header.size(), 0.0);
  for (std::size_t c = 0; c < f.size(); ++c) {
    if (k.role[c] < 0 && k.wrench_of[c] < 0) continue;
    double v = 0.0;
    const char* b = f[c].data();
    const char* e = b + f[c].size();
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (f[c].empty() || ec != std::errc() || ptr != e || !std::isfinite(v)) {
      throw std::invalid_argument(path + ":" + std::to_string(number) + ": column " +
                                  std::to_string(c + 1) + " '" + k.header[c] + "': '" + f[c] +
                                  "' is not a finite number");
    }
    values[c] = v;
  }
  return values;
}

// The time of the knot of a record (line `number`): its t column, or k H with step H > 0 (a
// given time then checked against it); it must exceed the knot before.
double knotTime(const std::vector<double>& values, const KnotColumns& k, double step,
                const std::string& path, int number, const MotionKnots& out) {
  double t = k.t_col >= 0 ? values[static_cast<std::size_t>(k.t_col)] : 0.0;
  if (step > 0.0) {
    // Knot k at k H (one rounding); a given time must be that one.
    const double at = static_cast<double>(out.t.size()) * step;
    if (k.t_col >= 0 && !(std::fabs(t - at) <= 1e-9 * std::max(at, step))) {
      throw std::invalid_argument(path + ":" + std::to_string(number) +
                                  ": column 't': " + numberText(t) + " s, but knot " +
                                  std::to_string(out.t.size()) + " of step " + numberText(step) +
                                  " s (--step) is at " + numberText(at) + " s");
    }
    t = at;
  }
  if (!out.t.empty() && !(t > out.t.back())) {
    throw std::invalid_argument(
        path + ":" + std::to_string(number) + ": column 't': " + numberText(t) +
        " s does not increase (the knot before, line " + std::to_string(out.lines.back()) +
        ", is at " + numberText(out.t.back()) + " s)");
  }
  return t;
}

// q, v, a (when given) and the wrenches of `out`, joints (rows) x knots, from the records.
void fillKnotMatrices(const std::vector<std::vector<double>>& rows, const KnotColumns& k,
                      MotionKnots& out) {
  const auto n = static_cast<Eigen::Index>(out.joints.size());
  const auto nk = static_cast<Eigen::Index>(rows.size());
  out.q.setZero(n, nk);
  if (!k.has[1].empty()) out.v.setZero(n, nk);
  if (!k.has[2].empty()) out.a.setZero(n, nk);
  if (!out.wrenches.empty()) out.w.setZero(static_cast<Eigen::Index>(out.wrenches.size()), nk);
  for (Eigen::Index r = 0; r < nk; ++r) {
    for (std::size_t c = 0; c < k.header.size(); ++c) {
      if (k.wrench_of[c] >= 0) out.w(k.wrench_of[c], r) = rows[static_cast<std::size_t>(r)][c];
      if (k.role[c] < 1) continue;
      const int j = (k.role[c] - 1) / 3, d = (k.role[c] - 1) % 3;
      Eigen::MatrixXd& m = d == 0 ? out.q : (d == 1 ? out.v : out.a);
      m(j, r) = rows[static_cast<std::size_t>(r)][c];
    }
  }
}

}  // namespace

MotionKnots readMotionKnots(const std::string& path, double step) {
  if (!(step >= 0.0) || !std::isfinite(step)) {
    throw std::invalid_argument("--step " + numberText(step) +
                                ": the step must be a positive finite number of seconds");
  }
  const std::string bytes = readBytes(path, "motion file");
  MotionKnots out;
  out.source = path;
  out.digest = sha256(bytes);
  std::istringstream in(bytes);
  int number = 0, header_line = 0;
  std::vector<std::string> header = headerFields(in, &number, &header_line);
  if (header.empty()) throw std::invalid_argument(path + ": the motion file is empty");
  const KnotColumns columns = classifyColumns(std::move(header), header_line, path, out);
  checkColumns(columns, path, step, out);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    ++number;
    if (trim(line).empty()) continue;
    std::vector<double> values = recordValues(csvFields(line), columns, path, number);
    out.t.push_back(knotTime(values, columns, step, path, number, out));
    out.lines.push_back(number);
    rows.push_back(std::move(values));
  }
  fillKnotMatrices(rows, columns, out);
  return out;
}

namespace {

// The knots' shape and numbers: at least 2 knots, q joints x knots, the times finite and strictly
// increasing, the wrenches wrench rows x knots, every value finite.
void checkKnots(const MotionKnots& knots, Interpolation kind) {
  const std::size_t nk = knots.t.size();
  const auto n = static_cast<std::size_t>(knots.q.rows());
  if (nk < 2) {
    throw std::invalid_argument(knots.source + ": " + std::to_string(nk) +
                                " knot(s): interpolation " + toString(kind) +
                                " needs at least 2 knots");
  }
  if (knots.q.cols() != static_cast<Eigen::Index>(nk) || knots.joints.size() != n) {
    throw std::invalid_argument(knots.source + ": q has " + std::to_string(knots.q.cols()) +
                                " columns for " + std::to_string(nk) + " knots and " +
                                std::to_string(knots.q.rows()) + " rows for " +
                                std::to_string(knots.joints.size()) + " joints");
  }
  for (std::size_t i = 0; i < nk; ++i) {
    if (!std::isfinite(knots.t[i]) || (i > 0 && !(knots.t[i] > knots.t[i - 1]))) {
      throw std::invalid_argument(place(knots, i) + ": t = " + numberText(knots.t[i]) +
                                  " s: the knot times must be finite and strictly increasing");
    }
  }
  if (knots.w.rows() != static_cast<Eigen::Index>(knots.wrenches.size()) ||
      (knots.w.size() != 0 && knots.w.cols() != static_cast<Eigen::Index>(nk))) {
    throw std::invalid_argument(knots.source + ": the wrenches must be wrench rows x knots");
  }
  for (const Eigen::MatrixXd* m : {&knots.q, &knots.v, &knots.a, &knots.w}) {
    for (Eigen::Index j = 0; j < m->rows(); ++j) {
      for (Eigen::Index i = 0; i < m->cols(); ++i) {
        if (!std::isfinite((*m)(j, i))) {
          throw std::invalid_argument(
              place(knots, static_cast<std::size_t>(i)) +
              (m == &knots.w ? ": wrench '" + knots.wrenches[static_cast<std::size_t>(j)]
                             : ": joint '" + knots.joints[static_cast<std::size_t>(j)]) +
              "': a value is not a finite number");
        }
      }
    }
  }
}

// The kind needs the derivative m (knots.v or knots.a, from the columns `column`JOINT) at every
// knot: given, joints x knots.
void need(const MotionKnots& knots, Interpolation kind, const Eigen::MatrixXd& m,
          const char* column, const char* what) {
  if (m.size() == 0) {
    throw std::invalid_argument(knots.source + ": interpolation " + toString(kind) + " needs " +
                                what + " at every knot: no '" + column + "JOINT' columns");
  }
  if (m.rows() != knots.q.rows() || m.cols() != static_cast<Eigen::Index>(knots.t.size())) {
    throw std::invalid_argument(knots.source + ": " + column + " must be joints x knots");
  }
}

// The wrenches: linear between the knots, whatever joins the joints.
void linearWrenches(const MotionKnots& knots, MotionPieces& p) {
  const std::size_t np = knots.t.size() - 1;
  p.wrenches = knots.wrenches;
  p.wrench_coefficients.assign(knots.wrenches.size(), std::vector<std::vector<Interval>>(np));
  for (std::size_t r = 0; r < knots.wrenches.size(); ++r) {
    for (std::size_t i = 0; i < np; ++i) {
      const auto ri = static_cast<Eigen::Index>(r), ii = static_cast<Eigen::Index>(i);
      const Interval w0(knots.w(ri, ii)), w1(knots.w(ri, ii + 1));
      p.wrench_coefficients[r][i] = {w0,
                                     (w1 - w0) / (Interval(knots.t[i + 1]) - Interval(knots.t[i]))};
    }
  }
}

// Cubic Hermite: the cubic through q and q' at both ends of each piece.
void cubicHermitePieces(const MotionKnots& knots, MotionPieces& p) {
  need(knots, p.interpolation, knots.v, "qd:", "velocities (qd)");
  p.degree = 3;
  p.continuity = 1;
  fillPieces(knots, p, [](const PieceEnds& e, std::size_t, std::size_t) {
    const Interval s = (e.q1 - e.q0) / e.h;  // the chord's slope
    return std::vector<Interval>{e.q0, e.v0,
                                 (Interval(3.0) * s - Interval(2.0) * e.v0 - e.v1) / e.h,
                                 (e.v0 + e.v1 - Interval(2.0) * s) / (e.h * e.h)};
  });
}

// Quintic: the quintic through q, q' and q'' at both ends of each piece.
void quinticPieces(const MotionKnots& knots, MotionPieces& p) {
  need(knots, p.interpolation, knots.v, "qd:", "velocities (qd)");
  need(knots, p.interpolation, knots.a, "qdd:", "accelerations (qdd)");
  p.degree = 5;
  p.continuity = 2;
  fillPieces(knots, p, [](const PieceEnds& e, std::size_t, std::size_t) {
    // The end conditions on c3 h^3 + c4 h^4 + c5 h^5 and its derivatives:
    // D = q1 - q0 - v0 h - a0 h^2 / 2, E = v1 - v0 - a0 h, F = a1 - a0.
    const Interval h = e.h, h2 = h * h;
    const Interval D = e.q1 - e.q0 - e.v0 * h - e.a0 * h2 / Interval(2.0);
    const Interval E = e.v1 - e.v0 - e.a0 * h;
    const Interval F = e.a1 - e.a0;
    const Interval c3 =
        (Interval(10.0) * D - Interval(4.0) * E * h + F * h2 / Interval(2.0)) / (h2 * h);
    const Interval c4 = (Interval(-15.0) * D + Interval(7.0) * E * h - F * h2) / (h2 * h2);
    const Interval c5 =
        (Interval(6.0) * D - Interval(3.0) * E * h + F * h2 / Interval(2.0)) / (h2 * h2 * h);
    return std::vector<Interval>{e.q0, e.v0, e.a0 / Interval(2.0), c3, c4, c5};
  });
}

// The cubic spline's second derivatives M (joints x knots): per joint the tridiagonal system
// (Thomas, long double), in floating point; natural (M = 0 at the ends) or clamped (q' at the
// ends: the first and last knots' qd, 0 without them).
Eigen::MatrixXd splineSecondDerivatives(const MotionKnots& knots, bool clamped) {
  const std::size_t nk = knots.t.size(), np = nk - 1;
  const auto n = static_cast<std::size_t>(knots.q.rows());
  std::vector<long double> h(np);
  for (std::size_t i = 0; i < np; ++i) h[i] = static_cast<long double>(knots.t[i + 1]) - knots.t[i];
  Eigen::MatrixXd M(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(nk));
  for (std::size_t j = 0; j < n; ++j) {
    const auto ji = static_cast<Eigen::Index>(j);
    const auto qv = [&](std::size_t i) {
      return static_cast<long double>(knots.q(ji, static_cast<Eigen::Index>(i)));
    };
    std::vector<long double> lo(nk, 0.0L), di(nk, 1.0L), up(nk, 0.0L), rhs(nk, 0.0L);
    for (std::size_t i = 1; i + 1 < nk; ++i) {
      lo[i] = h[i - 1];
      di[i] = 2.0L * (h[i - 1] + h[i]);
      up[i] = h[i];
      rhs[i] = 6.0L * ((qv(i + 1) - qv(i)) / h[i] - (qv(i) - qv(i - 1)) / h[i - 1]);
    }
    if (clamped) {
      const long double s0 = knots.v.size() ? knots.v(ji, 0) : 0.0L;
      const long double s1 = knots.v.size() ? knots.v(ji, static_cast<Eigen::Index>(nk - 1)) : 0.0L;
      di[0] = 2.0L * h[0];
      up[0] = h[0];
      rhs[0] = 6.0L * ((qv(1) - qv(0)) / h[0] - s0);
      lo[nk - 1] = h[np - 1];
      di[nk - 1] = 2.0L * h[np - 1];
      rhs[nk - 1] = 6.0L * (s1 - (qv(nk - 1) - qv(nk - 2)) / h[np - 1]);
    }
    for (std::size_t i = 1; i < nk; ++i) {
      const long double w = lo[i] / di[i - 1];
      di[i] -= w * up[i - 1];
      rhs[i] -= w * rhs[i - 1];
    }
    long double next = rhs[nk - 1] / di[nk - 1];
    M(ji, static_cast<Eigen::Index>(nk - 1)) = static_cast<double>(next);
    for (std::size_t i = nk - 1; i-- > 0;) {
      next = (rhs[i] - up[i] * next) / di[i];
      M(ji, static_cast<Eigen::Index>(i)) = static_cast<double>(next);
    }
  }
  return M;
}

// Natural or clamped cubic spline: C^2 cubics through the knots.
void splineCubicPieces(const MotionKnots& knots, MotionPieces& p) {
  p.degree = 3;
  p.continuity = 2;
  const bool clamped = p.interpolation == Interpolation::clamped_cubic;
  if (knots.v.size() != 0 && (knots.v.rows() != knots.q.rows() ||
                              knots.v.cols() != static_cast<Eigen::Index>(knots.t.size()))) {
    throw std::invalid_argument(knots.source + ": qd must be joints x knots");
  }
  const Eigen::MatrixXd M = splineSecondDerivatives(knots, clamped);
  // The cubic through q_i, q_{i+1} with q'' = M_i, M_{i+1} at its ends.
  fillPieces(knots, p, [&](const PieceEnds& e, std::size_t j, std::size_t i) {
    const auto ji = static_cast<Eigen::Index>(j), ii = static_cast<Eigen::Index>(i);
    const Interval m0(M(ji, ii)), m1(M(ji, ii + 1));
    return std::vector<Interval>{
        e.q0, (e.q1 - e.q0) / e.h - e.h * (Interval(2.0) * m0 + m1) / Interval(6.0),
        m0 / Interval(2.0), (m1 - m0) / (Interval(6.0) * e.h)};
  });
}

// Semi-implicit Euler: q integrated from q_0 with q' linear on each piece; the largest drift of
// the integrated q from the knots' q is recorded.
void eulerPieces(const MotionKnots& knots, MotionPieces& p) {
  need(knots, p.interpolation, knots.v, "qd:", "velocities (qd)");
  p.degree = 2;
  p.continuity = 1;
  // q integrated from q_0 along the pieces of each joint (fillPieces goes through a joint's
  // pieces in order): its value at the piece's start.
  Interval q(0.0);
  fillPieces(knots, p, [&](const PieceEnds& e, std::size_t j, std::size_t i) {
    if (i == 0) q = e.q0;
    const Interval a = (e.v1 - e.v0) / e.h;
    std::vector<Interval> c{q, e.v0, a / Interval(2.0)};
    q = q + e.v0 * e.h + a * e.h * e.h / Interval(2.0);
    const double drift = mag(q - e.q1);
    if (drift > p.knot_drift) {
      p.knot_drift = drift;
      p.knot_drift_joint = knots.joints[j];
      p.knot_drift_time = knots.t[i + 1];
    }
    return c;
  });
}

}  // namespace

MotionPieces interpolate(const MotionKnots& knots, Interpolation kind) {
  if (kind == Interpolation::piecewise_polynomial) {
    throw std::invalid_argument(knots.source +
                                ": piecewise-polynomial is the interpolation of a JSON motion "
                                "file, not of knots");
  }
  checkKnots(knots, kind);
  MotionPieces p;
  p.source = knots.source;
  p.interpolation = kind;
  p.breakpoints = knots.t;
  p.joints = knots.joints;
  p.lines = knots.lines;
  p.digest = knots.digest;
  p.coefficients.assign(knots.joints.size(),
                        std::vector<std::vector<Interval>>(knots.t.size() - 1));
  linearWrenches(knots, p);
  switch (kind) {
    case Interpolation::cubic_hermite:
      cubicHermitePieces(knots, p);
      break;
    case Interpolation::quintic:
      quinticPieces(knots, p);
      break;
    case Interpolation::natural_cubic:
    case Interpolation::clamped_cubic:
      splineCubicPieces(knots, p);
      break;
    case Interpolation::euler_semi_implicit:
      eulerPieces(knots, p);
      break;
    case Interpolation::piecewise_polynomial:
      break;  // rejected above
  }
  return p;
}

namespace {

// std::invalid_argument naming the file and the key (none: the file as a whole).
[[noreturn]] void failKey(const std::string& path, const std::string& key,
                          const std::string& what) {
  throw std::invalid_argument(path + ": " + (key.empty() ? "" : "key '" + key + "': ") + what);
}

// The top level of a sipline-ppoly/1 file: only its keys, the required ones, the format; true when
// the coefficients are in descending powers.
bool checkPpolyKeys(const json& j, const std::string& path) {
  if (!j.is_object()) failKey(path, "", "expected an object (format sipline-ppoly/1)");
  for (const auto& [key, value] : j.items()) {
    static const char* kKeys[] = {"format", "breakpoints", "coefficient_order", "continuity",
                                  "joints"};
    const std::string& name = key;  // clang 14 cannot capture a structured binding
    if (std::find_if(std::begin(kKeys), std::end(kKeys),
                     [&](const char* k) { return name == k; }) == std::end(kKeys)) {
      failKey(path, key,
              "unknown key (expected format, breakpoints, coefficient_order, continuity, "
              "joints)");
    }
  }
  for (const char* key : {"format", "breakpoints", "coefficient_order", "joints"}) {
    if (!j.contains(key)) failKey(path, key, "missing");
  }
  if (j["format"] != "sipline-ppoly/1") failKey(path, "format", "expected \"sipline-ppoly/1\"");
  const json& order = j["coefficient_order"];
  if (order != "descending" && order != "ascending") {
    failKey(path, "coefficient_order",
            "expected \"descending\" (scipy PPoly.c: highest power first) or \"ascending\" "
            "(Drake, CasADi: constant term first)");
  }
  return order == "descending";
}

// breakpoints: at least 2 finite numbers, strictly increasing.
std::vector<double> readBreakpoints(const json& bp, const std::string& path) {
  if (!bp.is_array() || bp.size() < 2) failKey(path, "breakpoints", "expected at least 2 numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < bp.size(); ++i) {
    const std::string key = "breakpoints[" + std::to_string(i) + "]";
    if (!bp[i].is_number()) failKey(path, key, "not a number");
    const double t = bp[i].get<double>();
    if (!std::isfinite(t)) failKey(path, key, "not a finite number");
    if (!out.empty() && !(t > out.back())) {
      failKey(path, key,
              numberText(t) + " s does not increase (breakpoints[" + std::to_string(i - 1) +
                  "] is " + numberText(out.back()) + " s)");
    }
    out.push_back(t);
  }
  return out;
}

// joints: NAME: np pieces each, every piece of every joint with as many finite coefficients (the
// first piece's), stored in ascending powers. The pieces' degree (-1 before the first).
int readJointPieces(const json& joints, const std::string& path, std::size_t np, bool descending,
                    MotionPieces& p) {
  if (!joints.is_object() || joints.empty()) {
    failKey(path, "joints", "expected an object NAME: pieces");
  }
  int degree = -1;
  for (const auto& [name, pieces] : joints.items()) {
    const std::string key = "joints." + name;
    if (!pieces.is_array() || pieces.size() != np) {
      failKey(path, key,
              "expected " + std::to_string(np) + " pieces (one per interval of breakpoints)");
    }
    std::vector<std::vector<Interval>> cs;
    for (std::size_t i = 0; i < np; ++i) {
      const std::string pk = key + "[" + std::to_string(i) + "]";
      const json& c = pieces[i];
      if (!c.is_array() || c.empty()) failKey(path, pk, "expected a list of coefficients");
      if (degree < 0) degree = static_cast<int>(c.size()) - 1;
      if (static_cast<int>(c.size()) != degree + 1) {
        failKey(path, pk,
                std::to_string(c.size()) + " coefficients, the first piece has " +
                    std::to_string(degree + 1) + " (every piece of every joint: as many)");
      }
      std::vector<Interval> row(c.size());
      for (std::size_t k = 0; k < c.size(); ++k) {
        const std::string ck = pk + "[" + std::to_string(k) + "]";
        if (!c[k].is_number()) failKey(path, ck, "not a number");
        const double v = c[k].get<double>();
        if (!std::isfinite(v)) failKey(path, ck, "not a finite number");
        row[descending ? c.size() - 1 - k : k] = Interval(v);
      }
      cs.push_back(std::move(row));
    }
    p.joints.push_back(name);
    p.coefficients.push_back(std::move(cs));
  }
  return degree;
}

// The declared continuity holds at every interior breakpoint (up to rounding of the file's
// numbers: a relative 1e-8).
void checkDeclaredContinuity(const MotionPieces& p, const std::string& path) {
  const std::size_t np = p.breakpoints.size() - 1;
  for (std::size_t jn = 0; jn < p.joints.size(); ++jn) {
    for (std::size_t i = 1; i < np; ++i) {
      const long double h = static_cast<long double>(p.breakpoints[i]) - p.breakpoints[i - 1];
      for (int d = 0; d <= p.continuity; ++d) {
        const long double left = evalMid(p.coefficients[jn][i - 1], h, d);
        const long double right = evalMid(p.coefficients[jn][i], 0.0L, d);
        const long double scale = 1.0L + std::max(std::fabs(left), std::fabs(right));
        if (std::fabs(left - right) > 1e-8L * scale) {
          std::ostringstream msg;
          msg << std::setprecision(17) << "derivative " << d << " jumps at breakpoint "
              << p.breakpoints[i] << " s: piece " << i - 1 << " ends at "
              << static_cast<double>(left) << ", piece " << i << " starts at "
              << static_cast<double>(right) << " (declared continuity C^" << p.continuity << ")";
          failKey(path, "joints." + p.joints[jn] + "[" + std::to_string(i) + "]", msg.str());
        }
      }
    }
  }
}

}  // namespace

MotionPieces readPiecewisePolynomial(const std::string& path) {
  const std::string bytes = readBytes(path, "motion file");
  json j;
  try {
    j = json::parse(bytes);
  } catch (const json::exception& e) {
    throw std::invalid_argument(path + ": malformed JSON: " + e.what());
  }
  const bool descending = checkPpolyKeys(j, path);
  MotionPieces p;
  p.source = path;
  p.interpolation = Interpolation::piecewise_polynomial;
  p.digest = sha256(bytes);
  p.breakpoints = readBreakpoints(j["breakpoints"], path);
  const std::size_t np = p.breakpoints.size() - 1;
  p.continuity = 0;
  if (j.contains("continuity")) {
    if (!j["continuity"].is_number_integer() || j["continuity"].get<int>() < 0)
      failKey(path, "continuity", "expected an integer >= 0");
    p.continuity = j["continuity"].get<int>();
  }
  const int degree = readJointPieces(j["joints"], path, np, descending, p);
  if (degree > kMaxDegree) {
    failKey(path, "joints",
            "degree " + std::to_string(degree) + " pieces: at most degree " +
                std::to_string(kMaxDegree));
  }
  p.degree = degree;
  if (p.continuity >= degree && degree > 0) {
    failKey(path, "continuity",
            "C^" + std::to_string(p.continuity) + " pieces of degree " + std::to_string(degree) +
                " are one polynomial: at most " + std::to_string(degree - 1));
  }
  checkDeclaredContinuity(p, path);
  return p;
}

MotionPieces readMotion(const std::string& path, const std::string& interpolation,
                        const std::string& where, double step) {
  bool is_json = std::filesystem::path(path).extension() == ".json";
  if (!is_json) {
    std::ifstream in(path);
    if (!in) throw std::invalid_argument(path + ": cannot open the motion file");
    char c = 0;
    while (in.get(c) && std::isspace(static_cast<unsigned char>(c))) {
    }
    is_json = c == '{';
  }
  if (is_json) {
    if (!interpolation.empty() && interpolation != "piecewise-polynomial") {
      throw std::invalid_argument(where + " " + interpolation + ": " + path +
                                  " is a piecewise polynomial (JSON): its pieces are given "
                                  "(omit the flag or give piecewise-polynomial)");
    }
    if (step != 0.0) {
      throw std::invalid_argument("--step: " + path +
                                  " is a piecewise polynomial (JSON): its breakpoints are given");
    }
    return readPiecewisePolynomial(path);
  }
  if (interpolation.empty()) {
    throw std::invalid_argument(path + ": a knot file needs " + where +
                                " KIND (cubic-hermite, quintic, natural-cubic, clamped-cubic, "
                                "euler-semi-implicit)");
  }
  const Interpolation kind = parseInterpolation(interpolation, where);
  return interpolate(readMotionKnots(path, step), kind);
}

Problem motionProblem(const ProblemSpec& spec, int order, const std::vector<double>& knots) {
  ProblemSpec s = spec;
  s.spline.order = order;
  s.spline.knots = knots;
  s.spline.control_points = static_cast<int>(knots.size()) - order;
  s.boundary.rest_at_start = false;
  s.boundary.rest_at_end = false;
  s.boundary.fix_start_posture = false;
  s.boundary.end_at_start_posture = false;
  s.boundary.end_posture.clear();
  std::ostringstream layout;
  layout << "\n# sipline motion layout: order " << order << ", knots";
  for (double u : knots) layout << ' ' << numberText(u);
  // The extra contacts' wrenches are the motion's own on their whole windows (fitMotion).
  for (ExtraContactSpec& c : s.contacts) c.envelope_whole_window = true;
  if (!s.contacts.empty()) layout << "; contact envelopes 1 on their whole windows";
  s.text += layout.str();
  s.text += '\n';
  return Problem(std::move(s));
}

namespace {
// "FILE:LINE" of breakpoint i (the file alone when its line is unknown).
std::string breakpointPlace(const MotionPieces& m, std::size_t i) {
  return i < m.lines.size() && m.lines[i] > 0 ? m.source + ":" + std::to_string(m.lines[i])
                                              : m.source;
}

// The checks every motion passes against a problem (fitMotion, fitProblemToMotion): each joint of
// the model given and none other (the answer: the motion's row of each model joint), t_0 = 0, the
// duration within the problem's bounds, the start at the problem's start posture (when fixed).
std::vector<int> checkedMotionRows(const Problem& problem, const MotionPieces& motion) {
  const Model& model = problem.model();
  const std::vector<std::string> names = model.jointNames();
  const ProblemSpec& spec = problem.spec();
  const std::string& src = motion.source;
  const auto lineOf = [&](std::size_t i) { return breakpointPlace(motion, i); };
  // Joints: each of the model's, none other.
  std::vector<int> row_of(names.size(), -1);
  for (std::size_t r = 0; r < motion.joints.size(); ++r) {
    const auto it = std::find(names.begin(), names.end(), motion.joints[r]);
    if (it == names.end()) {
      std::string list;
      for (const auto& nm : names) list += (list.empty() ? "" : ", ") + nm;
      throw std::invalid_argument(src + ": joint '" + motion.joints[r] +
                                  "' is not a joint of the robot (" + list + ")");
    }
    row_of[static_cast<std::size_t>(it - names.begin())] = static_cast<int>(r);
  }
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (row_of[j] < 0) {
      throw std::invalid_argument(src + ": joint '" + names[j] +
                                  "' of the robot is missing (column 'q:" + names[j] +
                                  "', or key 'joints." + names[j] + "')");
    }
  }
  const std::vector<double>& bp = motion.breakpoints;
  const std::size_t np = bp.size() - 1;
  if (bp.size() < 2) throw std::invalid_argument(src + ": fewer than 2 breakpoints");
  if (bp.front() != 0.0) {
    throw std::invalid_argument(lineOf(0) + ": the motion starts at t = " + numberText(bp.front()) +
                                " s: it must start at 0");
  }
  const double T = bp.back();
  if (!(T >= spec.duration.min && T <= spec.duration.max)) {
    throw std::invalid_argument(
        lineOf(np) + ": the motion lasts " + numberText(T) +
        " s, outside the problem's duration [" + numberText(spec.duration.min) + ", " +
        numberText(spec.duration.max) + "] s (" + spec.source + ": key 'duration')");
  }
  const int d = motion.degree, c = motion.continuity;
  if (d < 1 || d > kMaxDegree || c < 0 || c >= d) {
    throw std::invalid_argument(src + ": pieces of degree " + std::to_string(d) +
                                " and continuity " + std::to_string(c) +
                                ": need degree 1 .. 9 and continuity < degree");
  }
  const int n = static_cast<int>(names.size());
  const auto coef = [&](int joint, std::size_t piece) -> const std::vector<Interval>& {
    return motion
        .coefficients[static_cast<std::size_t>(row_of[static_cast<std::size_t>(joint)])][piece];
  };
  if (spec.boundary.fix_start_posture) {
    for (int j = 0; j < n; ++j) {
      const double q0 = coef(j, 0)[0].mid(), want = problem.startPosture()[j];
      if (!(std::fabs(q0 - want) <= kStartTolerance)) {
        throw std::invalid_argument(lineOf(0) + ": joint '" + names[static_cast<std::size_t>(j)] +
                                    "' starts at " + numberText(q0) +
                                    ", the problem's start posture has " + numberText(want) +
                                    " (boundary.start_posture, " + spec.source + "; tolerance " +
                                    numberText(kStartTolerance) + ")");
      }
    }
  }
  return row_of;
}
}  // namespace

namespace {

// Per wrench row of the problem's extra contacts (Problem::contactRowNames(); -1 for the
// envelopes): its row in the motion. Every wrench row given, none other.
std::vector<int> wrenchRowsOf(const Problem& problem, const MotionPieces& motion) {
  const std::string& src = motion.source;
  std::vector<int> wrench_row_of;
  if (!problem.contacts().empty()) {
    std::string missing;
    for (const auto& r : problem.contactRowNames()) {
      const auto it = std::find(motion.wrenches.begin(), motion.wrenches.end(), r);
      if (r.ends_with(".envelope")) {
        wrench_row_of.push_back(-1);
      } else if (it == motion.wrenches.end()) {
        missing += (missing.empty() ? "" : ", ") + ("w:" + r);
      } else {
        wrench_row_of.push_back(static_cast<int>(it - motion.wrenches.begin()));
      }
    }
    if (!missing.empty()) {
      SourceLocation w = problem.spec().contacts.front().where;
      throw std::invalid_argument(src + ": the problem has extra contacts (" + w.describe() +
                                  "): their wrench columns are missing: " + missing +
                                  " (N, N m in the contact frame's axes, as trajectory.csv "
                                  "writes them)");
    }
  }
  const auto names_rows = problem.contactRowNames();
  for (const auto& r : motion.wrenches) {
    if (std::find(names_rows.begin(), names_rows.end(), r) == names_rows.end() ||
        r.ends_with(".envelope")) {
      std::string list;
      for (const auto& x : names_rows) {
        if (!x.ends_with(".envelope")) list += (list.empty() ? "" : ", ") + ("w:" + x);
      }
      throw std::invalid_argument(src + ": column 'w:" + r +
                                  "' is not a wrench of the problem's extra contacts (" +
                                  (list.empty() ? std::string("it has none") : list) + ")");
    }
  }
  return wrench_row_of;
}

// Each contact window's ends (inside (0, 1) T) at breakpoints of the motion.
void checkWindowsAtBreakpoints(const ProblemSpec& spec, const MotionPieces& motion) {
  const std::vector<double>& bp = motion.breakpoints;
  const double T = bp.back();
  for (const ExtraContactSpec& cs : spec.contacts) {
    for (const double e : {cs.start, cs.end}) {
      if (e == 0.0 || e == 1.0) continue;
      const bool on =
          std::any_of(bp.begin(), bp.end(), [&](double t) { return std::fabs(t / T - e) <= 1e-9; });
      if (!on) {
        throw std::invalid_argument(motion.source + ": the contact window of '" + cs.frame + "' (" +
                                    cs.where_window.describe() + ") ends at " + numberText(e) +
                                    " T = " + numberText(e * T) +
                                    " s, not at a breakpoint of the motion: every piece must lie "
                                    "in one contact phase");
      }
    }
  }
}

// The motion's pieces as the B-spline of order K = degree + 1 on time knots tk: the joints'
// coefficients by model joint, the blossoms that give the control points.
struct MotionLayout {
  const MotionPieces& motion;
  const std::vector<int>& row_of;  // per model joint: its row in the motion
  std::vector<double> tk;          // the time knots [s]
  int d = 0, K = 0;                // the pieces' degree, the B-spline's order d + 1

  const std::vector<Interval>& coef(int joint, std::size_t piece) const {
    return motion
        .coefficients[static_cast<std::size_t>(row_of[static_cast<std::size_t>(joint)])][piece];
  }
  int numControlPoints() const { return static_cast<int>(tk.size()) - K; }
  // The blossom's arguments of control point i (tau_{i+1} .. tau_{i+d}) into args, and the
  // piece whose interval holds their middle, before clamping (0 left of the first breakpoint).
  std::size_t blossomArguments(int i, std::vector<double>* args) const {
    for (int r = 0; r < d; ++r)
      (*args)[static_cast<std::size_t>(r)] = tk[static_cast<std::size_t>(i + 1 + r)];
    const double middle = 0.5 * (args->front() + args->back());
    const std::vector<double>& bp = motion.breakpoints;
    const auto piece =
        static_cast<std::size_t>(std::upper_bound(bp.begin(), bp.end(), middle) - bp.begin());
    return piece == 0 ? 0 : piece - 1;
  }
  // The blossom at args of piece `piece` with coefficients c (their midpoints, a polynomial of
  // lower degree than d padded: the blossom is of degree d).
  double blossomOf(const std::vector<Interval>& c, std::size_t piece,
                   const std::vector<double>& args) const {
    std::vector<long double> mid(c.size());
    for (std::size_t k = 0; k < c.size(); ++k) mid[k] = c[k].mid();
    mid.resize(static_cast<std::size_t>(d) + 1, 0.0L);
    return static_cast<double>(blossom(mid, motion.breakpoints[piece], args));
  }
};

// Knots in time: K zeros, each interior breakpoint `mult` times, K times T.
std::vector<double> timeKnots(const std::vector<double>& bp, int K, int mult) {
  const std::size_t np = bp.size() - 1;
  std::vector<double> tk(static_cast<std::size_t>(K), 0.0);
  for (std::size_t i = 1; i < np; ++i) tk.insert(tk.end(), static_cast<std::size_t>(mult), bp[i]);
  tk.insert(tk.end(), static_cast<std::size_t>(K), bp.back());
  return tk;
}

// Control point i of each joint: the blossom of a piece in its support at (tau_{i+1} ..
// tau_{i+d}).
Eigen::MatrixXd jointControlPoints(const MotionLayout& L, int n) {
  const std::size_t np = L.motion.breakpoints.size() - 1;
  const int m = L.numControlPoints();
  Eigen::MatrixXd P(n, m);
  std::vector<double> args(static_cast<std::size_t>(L.d));
  for (int i = 0; i < m; ++i) {
    const std::size_t piece = std::min(np - 1, L.blossomArguments(i, &args));
    for (int j = 0; j < n; ++j) P(j, i) = L.blossomOf(L.coef(j, piece), piece, args);
  }
  return P;
}

// The contacts' control points of the motion problem mp: on each wrench point, the blossom of
// the wrench's piece in its support inside the window (the file's wrench on the window; outside
// it no row reads it); the envelope 1 on the wrench points (motionProblem).
Eigen::MatrixXd contactControlPoints(const Problem& mp, const MotionLayout& L,
                                     const std::vector<int>& wrench_row_of) {
  const std::vector<double>& bp = L.motion.breakpoints;
  const std::size_t np = bp.size() - 1;
  const double T = bp.back();
  Eigen::MatrixXd W = Eigen::MatrixXd::Zero(mp.numContactRows(), L.numControlPoints());
  std::vector<double> args(static_cast<std::size_t>(L.d));
  for (const ExtraContact& xc : mp.contacts()) {
    const double ts = xc.start * T, te = xc.end * T;
    std::size_t first = np, last = 0;  // the pieces inside the window
    for (std::size_t i = 0; i < np; ++i) {
      if (bp[i] >= ts - 1e-9 * T && bp[i + 1] <= te + 1e-9 * T) {
        first = std::min(first, i);
        last = std::max(last, i);
      }
    }
    for (int i : xc.wrench_points) {
      const std::size_t piece = std::clamp(L.blossomArguments(i, &args), first, last);
      for (int e = 0; e < xc.components; ++e) {
        const int row = wrench_row_of[static_cast<std::size_t>(xc.row + e)];
        const auto& cw = L.motion.wrench_coefficients[static_cast<std::size_t>(row)][piece];
        // Rounded to the wrench unit's multiples that double holds (a power of two: exact).
        W(xc.row + e, i) = L.blossomOf(cw, piece, args);
      }
    }
    for (int i : xc.envelope_points) W(xc.envelopeRow(), i) = 1.0;
    if (xc.ramp_row >= 0) W.row(xc.ramp_row) = xc.ramp_points.transpose();
  }
  return W;
}

// The representation error: on each span's time domain, |declared piece - B-spline| for q, q',
// q'' (span i is piece i: one non-empty span per piece).
void jointDeviation(const MotionLayout& L, const std::vector<std::string>& names, MotionFit& fit) {
  const std::vector<double>& bp = L.motion.breakpoints;
  const std::size_t np = bp.size() - 1;
  const double T = bp.back();
  const int n = static_cast<int>(names.size());
  const BSpline spline = fit.problem.spline(fit.x);
  if (spline.numSpans() != static_cast<int>(np)) {
    throw std::logic_error("fitMotion: the B-spline has " + std::to_string(spline.numSpans()) +
                           " spans for " + std::to_string(np) + " pieces");
  }
  for (std::size_t i = 0; i < np; ++i) {
    const SpanModels<kFitOrder> s = spanModels<kFitOrder>(spline, static_cast<int>(i), T);
    const Interval domain = s.q.front().domain().interval();
    for (int j = 0; j < n; ++j) {
      const auto& cj = L.coef(j, i);
      const std::array<const FitModel*, 3> sm{&s.q[static_cast<std::size_t>(j)],
                                              &s.v[static_cast<std::size_t>(j)],
                                              &s.a[static_cast<std::size_t>(j)]};
      for (int der = 0; der < 3; ++der) {
        const FitModel diff =
            pieceModel(cj, bp[i], domain, der) - *sm[static_cast<std::size_t>(der)];
        const double e = mag(bernsteinBound(diff));
        const auto k = static_cast<std::size_t>(der);
        if (fit.deviation_at[k].empty() || e > fit.deviation[k]) {
          fit.deviation[k] = e;
          fit.deviation_at[k] = names[static_cast<std::size_t>(j)] + " on [" + numberText(bp[i]) +
                                ", " + numberText(bp[i + 1]) + "] s";
        }
      }
    }
  }
}

// The wrenches' representation error on the pieces inside each window.
void wrenchDeviation(const MotionLayout& L, const std::vector<int>& wrench_row_of, MotionFit& fit) {
  const std::vector<double>& bp = L.motion.breakpoints;
  const std::size_t np = bp.size() - 1;
  const double T = bp.back();
  const BSpline ws = fit.problem.contactSpline(fit.x);
  for (const ExtraContact& xc : fit.problem.contacts()) {
    for (std::size_t i = 0; i < np; ++i) {
      const double ua = bp[i] / T, ub = bp[i + 1] == T ? 1.0 : bp[i + 1] / T;
      if (ua < xc.start - 1e-9 || ub > xc.end + 1e-9) continue;
      const SpanModels<kFitOrder> sm = spanModels<kFitOrder>(ws, static_cast<int>(i), T);
      const Interval domain = sm.q.front().domain().interval();
      for (int e = 0; e < xc.components; ++e) {
        const int row = wrench_row_of[static_cast<std::size_t>(xc.row + e)];
        const auto& cw = L.motion.wrench_coefficients[static_cast<std::size_t>(row)][i];
        const FitModel diff =
            pieceModel(cw, bp[i], domain, 0) - sm.q[static_cast<std::size_t>(xc.row + e)];
        const double err = mag(bernsteinBound(diff));
        if (fit.wrench_deviation_at.empty() || err > fit.wrench_deviation) {
          fit.wrench_deviation = err;
          fit.wrench_deviation_at = "w:" + L.motion.wrenches[static_cast<std::size_t>(row)] +
                                    " on [" + numberText(bp[i]) + ", " + numberText(bp[i + 1]) +
                                    "] s";
        }
      }
    }
  }
}

// Where q'' jumps: at each interior breakpoint the largest jump over the joints (midpoint values).
std::vector<MotionFit::Jump> accelerationJumps(const MotionLayout& L,
                                               const std::vector<std::string>& names) {
  const std::vector<double>& bp = L.motion.breakpoints;
  const int n = static_cast<int>(names.size());
  std::vector<MotionFit::Jump> jumps;
  for (std::size_t i = 1; i + 1 < bp.size(); ++i) {
    MotionFit::Jump jump{bp[i], 0.0, ""};
    const long double h = static_cast<long double>(bp[i]) - bp[i - 1];
    for (int j = 0; j < n; ++j) {
      const double size = static_cast<double>(
          std::fabs(evalMid(L.coef(j, i), 0.0L, 2) - evalMid(L.coef(j, i - 1), h, 2)));
      if (size > jump.size || jump.joint.empty()) {
        jump.size = std::max(size, jump.size);
        jump.joint = names[static_cast<std::size_t>(j)];
      }
    }
    jumps.push_back(jump);
  }
  return jumps;
}

}  // namespace

MotionFit fitMotion(const Problem& problem, const MotionPieces& motion) {
  const std::vector<int> row_of = checkedMotionRows(problem, motion);
  const std::vector<std::string> names = problem.model().jointNames();
  const ProblemSpec& spec = problem.spec();
  const std::vector<int> wrench_row_of = wrenchRowsOf(problem, motion);
  const std::vector<double>& bp = motion.breakpoints;
  const std::size_t np = bp.size() - 1;
  const double T = bp.back();
  // Knots in time: K zeros, each interior breakpoint d - c times, K times T (K = d + 1). With
  // extra contacts d times (C^0: the wrenches are linear pieces; the joints' pieces are still
  // exactly the B-spline's).
  const bool contacts = !problem.contacts().empty();
  MotionLayout L{motion, row_of, {}, motion.degree, motion.degree + 1};
  const int mult = contacts ? L.d : L.d - motion.continuity;
  // Each window's ends at breakpoints (the motion problem's knots).
  checkWindowsAtBreakpoints(spec, motion);
  L.tk = timeKnots(bp, L.K, mult);
  std::vector<double> uk(L.tk.size());
  for (std::size_t i = 0; i < L.tk.size(); ++i) uk[i] = L.tk[i] == T ? 1.0 : L.tk[i] / T;
  for (std::size_t i = 1; i < np; ++i) {
    if (!(bp[i] / T > bp[i - 1] / T) || !(bp[i] / T < 1.0)) {
      throw std::invalid_argument(breakpointPlace(motion, i) + ": breakpoint " + numberText(bp[i]) +
                                  " s is too close to its neighbour: t / T does not increase");
    }
  }
  const Eigen::MatrixXd P = jointControlPoints(L, static_cast<int>(names.size()));
  MotionFit fit{motionProblem(spec, L.K, uk), Eigen::VectorXd(), {}, {}, 0.0, {}, {}, motion};
  Eigen::MatrixXd W;
  if (contacts) W = contactControlPoints(fit.problem, L, wrench_row_of);
  fit.x = fit.problem.decisionVector(P, T, W);
  jointDeviation(L, names, fit);
  if (contacts) wrenchDeviation(L, wrench_row_of, fit);
  if (motion.continuity < 2) fit.acceleration_jumps = accelerationJumps(L, names);
  return fit;
}

namespace {
// Joint `row` of the motion at t (midpoint coefficients, long double), t in [0, T].
double motionValue(const MotionPieces& m, std::size_t row, double t) {
  const auto& bp = m.breakpoints;
  std::size_t i = static_cast<std::size_t>(std::upper_bound(bp.begin(), bp.end(), t) - bp.begin());
  i = std::min(bp.size() - 2, i == 0 ? 0 : i - 1);
  return static_cast<double>(
      evalMid(m.coefficients[row][i], static_cast<long double>(t) - bp[i], 0));
}
}  // namespace

Eigen::VectorXd fitProblemToMotion(const Problem& problem, const MotionPieces& motion,
                                   int samples) {
  const std::vector<int> row_of = checkedMotionRows(problem, motion);
  if (samples < 2) throw std::invalid_argument("fitProblemToMotion: samples must be >= 2");
  const int n = problem.numJoints(), m = problem.numControlPoints(), K = problem.splineOrder();
  const int blocks = problem.numColumnBlocks();
  const double T = motion.breakpoints.back();
  const BSpline probe(K, problem.knots(), Eigen::MatrixXd::Zero(1, m));
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(samples, blocks), R(samples, n);
  for (int s = 0; s < samples; ++s) {
    const double u = s == samples - 1 ? 1.0 : static_cast<double>(s) / (samples - 1);
    const double t = s == samples - 1 ? T : u * T;
    for (int j = 0; j < n; ++j)
      R(s, j) =
          motionValue(motion, static_cast<std::size_t>(row_of[static_cast<std::size_t>(j)]), t);
    int first = 0;
    const Eigen::VectorXd N = probe.basisFunctions(u, &first);
    for (int i = 0; i < K; ++i) {
      const int col = first + i, b = problem.columnBlock(col);
      if (b >= 0) {
        A(s, b) += N[i];
      } else {
        for (int j = 0; j < n; ++j) R(s, j) -= N[i] * problem.fixedValue(col, j);
      }
    }
  }
  const Eigen::MatrixXd P = A.colPivHouseholderQr().solve(R);  // blocks x joints
  Eigen::VectorXd x = problem.initialGuess();
  for (int b = 0; b < blocks; ++b) x.segment(problem.blockOffset(b), n) = P.row(b).transpose();
  x[x.size() - 1] = T;
  const Eigen::VectorXd lo = problem.lowerBounds(), hi = problem.upperBounds();
  return x.cwiseMax(lo).cwiseMin(hi);
}

MotionDeviation motionDeviation(const Problem& problem, const Eigen::VectorXd& x,
                                const MotionPieces& motion, int samples) {
  const std::vector<int> row_of = checkedMotionRows(problem, motion);
  const BSpline spline = problem.spline(x);
  const double T = motion.breakpoints.back();
  const auto names = problem.model().jointNames();
  MotionDeviation out;
  for (int s = 0; s < samples; ++s) {
    const double u = s == samples - 1 ? 1.0 : static_cast<double>(s) / (samples - 1);
    const Eigen::VectorXd q = spline.evaluate(u);
    for (int j = 0; j < problem.numJoints(); ++j) {
      const double e = std::fabs(
          q[j] - motionValue(motion, static_cast<std::size_t>(row_of[static_cast<std::size_t>(j)]),
                             u * T));
      if (e > out.max || out.joint.empty()) {
        out.max = std::max(e, out.max);
        out.joint = names[static_cast<std::size_t>(j)];
        out.t = u * T;
      }
    }
  }
  return out;
}

// ---- objective.track ----

namespace {
// The n-point Gauss-Legendre rule on [0, 1] (nodes and weights, long double): exact for
// polynomials of degree up to 2 n - 1.
struct GaussRule {
  std::vector<long double> x, w;
};
GaussRule gaussLegendre(int n) {
  GaussRule g;
  for (int i = 0; i < n; ++i) {
    // Newton on P_n from the Chebyshev-like guess; P_n and P_n' by the three-term recurrence.
    long double z = std::cos(3.14159265358979323846264338327950288L * (i + 0.75L) / (n + 0.5L));
    long double dp = 0.0L;
    for (int it = 0; it < 100; ++it) {
      long double p0 = 1.0L, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const long double p2 = ((2.0L * k - 1.0L) * z * p1 - (k - 1.0L) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0L);
      const long double step = p1 / dp;
      z -= step;
      if (std::fabs(step) < 1e-19L) break;
    }
    g.x.push_back((1.0L - z) / 2.0L);
    g.w.push_back(1.0L / ((1.0L - z * z) * dp * dp));  // 2 / ((1 - z^2) P'^2), halved for [0, 1]
  }
  return g;
}

// The subintervals of [0, 1] on which both the problem's B-spline (its knots) and the motion
// (its breakpoints over T_ref) are single polynomials, and the motion's piece on each.
struct CommonPiece {
  double a = 0.0, b = 0.0;
  std::size_t piece = 0;
};
std::vector<CommonPiece> commonPieces(const Eigen::VectorXd& knots, const MotionPieces& m) {
  const std::vector<double>& bp = m.breakpoints;
  const double T = bp.back();
  std::vector<double> cuts(knots.data(), knots.data() + knots.size());
  for (double t : bp) cuts.push_back(t == T ? 1.0 : t / T);
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<CommonPiece> out;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double a = std::max(cuts[i], 0.0), b = std::min(cuts[i + 1], 1.0);
    if (!(b > a)) continue;
    const double mid = 0.5 * (a + b) * T;
    std::size_t p =
        static_cast<std::size_t>(std::upper_bound(bp.begin(), bp.end(), mid) - bp.begin());
    p = std::min(bp.size() - 2, p == 0 ? 0 : p - 1);
    out.push_back({a, b, p});
  }
  return out;
}

// Enough Gauss-Legendre points for the products of a basis function (degree K - 1) or of the
// motion (degree d) with either.
int trackRulePoints(int order, int degree) { return std::max(order - 1, degree) + 1; }
}  // namespace

void Problem::resolveTrack() {
  const TrackSpec& ts = spec_.objective.track;
  if (ts.motion.empty()) return;
  auto term = std::make_shared<TrackTerm>();
  auto motion = std::make_shared<MotionPieces>();
  try {
    *motion = readMotion(ts.motion, ts.interpolation, "objective.track.interpolation");
    term->motion_rows = checkedMotionRows(*this, *motion);
  } catch (const std::invalid_argument& e) {
    fail(ts.where_motion, e.what());
  }
  term->weight = ts.weight;
  term->duration = motion->breakpoints.back();
  const int n = numJoints(), m = numControlPoints(), K = splineOrder();
  const BSpline probe(K, knots_, Eigen::MatrixXd::Zero(1, m));
  const GaussRule rule = gaussLegendre(trackRulePoints(K, motion->degree));
  // G = int N N^T du, B(:, j) = int N r_j du, rr_j = int r_j^2 du (long double sums).
  Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic> G =
      Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>::Zero(m, m);
  Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic> B =
      Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>::Zero(m, n);
  std::vector<long double> rr(static_cast<std::size_t>(n), 0.0L);
  const long double T = term->duration;
  for (const CommonPiece& c : commonPieces(knots_, *motion)) {
    const long double h = static_cast<long double>(c.b) - c.a;
    const long double t0 = motion->breakpoints[c.piece];
    for (std::size_t g = 0; g < rule.x.size(); ++g) {
      const long double u = c.a + h * rule.x[g], wg = h * rule.w[g];
      int first = 0;
      const Eigen::VectorXd N = probe.basisFunctions(static_cast<double>(u), &first);
      for (int a = 0; a < K; ++a) {
        for (int b = 0; b < K; ++b) G(first + a, first + b) += wg * N[a] * N[b];
      }
      for (int j = 0; j < n; ++j) {
        const auto& coef =
            motion->coefficients[static_cast<std::size_t>(term->motion_rows[j])][c.piece];
        const long double r = evalMid(coef, u * T - t0, 0);
        for (int a = 0; a < K; ++a) B(first + a, j) += wg * N[a] * r;
        rr[static_cast<std::size_t>(j)] += wg * r * r;
      }
    }
  }
  const Eigen::MatrixXd Gd = G.cast<double>();
  const Eigen::LLT<Eigen::MatrixXd> llt(Gd);
  if (llt.info() != Eigen::Success) {
    fail(ts.where, "the Gram matrix of the spline's basis is not positive definite");
  }
  term->gram_factor = llt.matrixU();
  term->reference = llt.solve(B.cast<double>()).transpose();  // n x m
  double floor = 0.0;
  for (int j = 0; j < n; ++j) {
    const Eigen::VectorXd rj = term->reference.row(j).transpose();
    floor += static_cast<double>(rr[static_cast<std::size_t>(j)]) - rj.dot(Gd * rj);
  }
  term->floor = std::max(0.0, floor);
  term->motion = std::move(motion);
  track_ = std::move(term);
}

double trackValue(const Problem& problem, const Eigen::VectorXd& x) {
  const TrackTerm* t = problem.track();
  if (t == nullptr) return 0.0;
  const Eigen::MatrixXd d = problem.controlPoints(x) - t->reference;  // n x m
  const double quad = (t->gram_factor * d.transpose()).squaredNorm();
  return t->weight * t->duration * (quad + t->floor);
}

std::string trackSummaryJson(const Problem& problem, const Eigen::VectorXd& x) {
  const TrackTerm* t = problem.track();
  if (t == nullptr) return "null";
  const MotionPieces& m = *t->motion;
  const MotionDeviation d = motionDeviation(problem, x, m);
  const json j = {{"motion", std::filesystem::absolute(m.source).lexically_normal().string()},
                  {"sha256", m.digest},
                  {"interpolation", toString(m.interpolation)},
                  {"weight", t->weight},
                  {"motion_duration", t->duration},
                  {"value", trackValue(problem, x)},
                  {"floor", t->weight * t->duration * t->floor},
                  // The largest |q(u T) - q_motion(u T_ref)| at 1000 fractions u of the durations.
                  {"deviation", {{"max", d.max}, {"joint", d.joint}, {"t", d.t}}}};
  return j.dump();
}

namespace {
json motionJson(const MotionFit& fit) {
  const MotionPieces& m = fit.pieces;
  json j = {
      {"file", m.source.empty() || m.source.front() == '<'
                   ? m.source
                   : std::filesystem::absolute(m.source).lexically_normal().string()},
      {"sha256", m.digest},
      {"interpolation", toString(m.interpolation)},
      {"pieces", m.breakpoints.size() - 1},
      {"degree", m.degree},
      {"continuity", m.continuity},
      // What the certificate proves: the B-spline of solution.json; the declared interpolant
      // differs from it by at most these (rigorous upper bounds over every piece).
      {"certified", "the B-spline of solution.json (order degree + 1, the breakpoints as knots)"},
      {"representation_error",
       {{"q", fit.deviation[0]},
        {"qd", fit.deviation[1]},
        {"qdd", fit.deviation[2]},
        {"q_at", fit.deviation_at[0]},
        {"qd_at", fit.deviation_at[1]},
        {"qdd_at", fit.deviation_at[2]}}}};
  if (!m.wrenches.empty()) {
    // The extra contacts' wrenches: linear between the breakpoints, the same kind of bound.
    j["wrench_representation_error"] = {{"max", fit.wrench_deviation},
                                        {"at", fit.wrench_deviation_at}};
  }
  if (m.interpolation == Interpolation::euler_semi_implicit) {
    j["knot_drift"] = {
        {"max", m.knot_drift}, {"joint", m.knot_drift_joint}, {"t", m.knot_drift_time}};
  }
  if (m.continuity < 2) {
    // The torque rows are certified piece by piece; q'' jumps at these breakpoints.
    json jumps = json::array();
    for (const auto& jp : fit.acceleration_jumps)
      jumps.push_back({{"t", jp.t}, {"max", jp.size}, {"joint", jp.joint}});
    j["acceleration_jumps"] = jumps;
  }
  return j;
}
}  // namespace

std::string motionSummaryJson(const MotionFit& fit) { return motionJson(fit).dump(); }

std::string motionSolutionText(const MotionFit& fit, int taylor_order) {
  PlanResult r;
  r.status = PlanStatus::converged_certified;
  r.x = fit.x;
  PlanOptions options = fit.problem.spec().plan;
  options.taylor_order = taylor_order;
  json j = json::parse(solutionText(fit.problem, r, options));
  j["status"] = "motion";
  j.erase("objective");
  j.erase("track");
  j.erase("solver");
  j.erase("worst_constraints");
  const Eigen::VectorXd& knots = fit.problem.knots();
  j["spline"] = {{"order", fit.problem.splineOrder()},
                 {"knots", std::vector<double>(knots.data(), knots.data() + knots.size())}};
  j["motion"] = motionJson(fit);
  return j.dump(2) + "\n";
}

std::string motionCertificateText(const MotionFit& fit, const Certificate& certificate) {
  json j = json::parse(certificateText(fit.problem.hash(), certificate));
  j["motion"] = motionJson(fit);
  return j.dump(1) + "\n";
}

}  // namespace sipline::sip
