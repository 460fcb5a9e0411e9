// Motions planned elsewhere (motion.hpp): every interpolation kind converted into the B-spline
// its certificate proves, checked against the interpolant computed independently in long
// double: the reported representation error bounds |interpolant - B-spline| at dense samples,
// and the certificate's enclosures hold every row at the interpolant's samples. Bad input is a
// placed std::invalid_argument.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <numbers>
#include <sstream>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "test_support.hpp"

namespace sipline::sip {
namespace {

using ::testing::HasSubstr;
using State = std::array<long double, 4>;  // q, q', q'', q'''
// The interpolant of joint j at t, computed independently of motion.cpp.
using Interpolant = std::function<State(int joint, long double t)>;

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::temp_directory_path() / name).string();
  std::ofstream(path) << text;
  return path;
}

// The knots' piece of t: i with t_i <= t <= t_{i+1}.
std::size_t pieceOf(const std::vector<double>& t, long double x) {
  std::size_t i = 0;
  while (i + 2 < t.size() && x > t[i + 1]) ++i;
  return i;
}

// A polynomial in s = (t - t_i) / h given by ascending coefficients, with its derivatives in t.
State evalScaled(const std::vector<long double>& c, long double s, long double h) {
  State out{0, 0, 0, 0};
  for (int d = 0; d < 4; ++d) {
    long double sum = 0.0L;
    for (std::size_t k = c.size(); k-- > static_cast<std::size_t>(d);) {
      long double f = 1.0L;
      for (int r = 0; r < d; ++r) f *= static_cast<long double>(k - r);
      sum = sum * s + f * c[k];
    }
    out[static_cast<std::size_t>(d)] = sum / std::pow(h, static_cast<long double>(d));
  }
  return out;
}

// Cubic Hermite from the basis h00, h10, h01, h11 (in s).
Interpolant hermite(const MotionKnots& k) {
  return [k](int j, long double t) {
    const std::size_t i = pieceOf(k.t, t);
    const long double h = static_cast<long double>(k.t[i + 1]) - k.t[i], s = (t - k.t[i]) / h;
    const long double q0 = k.q(j, i), q1 = k.q(j, i + 1), v0 = h * k.v(j, i),
                      v1 = h * k.v(j, i + 1);
    std::vector<long double> c(4, 0.0L);
    const long double h00[] = {1, 0, -3, 2}, h10[] = {0, 1, -2, 1}, h01[] = {0, 0, 3, -2},
                      h11[] = {0, 0, -1, 1};
    for (int p = 0; p < 4; ++p) c[p] = h00[p] * q0 + h10[p] * v0 + h01[p] * q1 + h11[p] * v1;
    return evalScaled(c, s, h);
  };
}

// Quintic Hermite from its six basis polynomials (in s).
Interpolant quinticHermite(const MotionKnots& k) {
  return [k](int j, long double t) {
    const std::size_t i = pieceOf(k.t, t);
    const long double h = static_cast<long double>(k.t[i + 1]) - k.t[i], s = (t - k.t[i]) / h;
    const long double w[6] = {k.q(j, i),         h * k.v(j, i),
                              h * h * k.a(j, i), h * h * k.a(j, i + 1),
                              h * k.v(j, i + 1), k.q(j, i + 1)};
    const long double B[6][6] = {
        {1, 0, 0, -10, 15, -6},    {0, 1, 0, -6, 8, -3}, {0, 0, 0.5L, -1.5L, 1.5L, -0.5L},
        {0, 0, 0, 0.5L, -1, 0.5L}, {0, 0, 0, -4, 7, -3}, {0, 0, 0, 10, -15, 6}};
    std::vector<long double> c(6, 0.0L);
    for (int b = 0; b < 6; ++b) {
      for (int p = 0; p < 6; ++p) c[p] += B[b][p] * w[b];
    }
    return evalScaled(c, s, h);
  };
}

// Natural or clamped cubic spline: the second derivatives from the full system (dense LU in long
// double), the pieces in their symmetric form.
Interpolant cubicSpline(const MotionKnots& k, bool clamped) {
  const int nk = static_cast<int>(k.t.size()), n = static_cast<int>(k.q.rows());
  using MatL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  MatL M(n, nk);
  for (int j = 0; j < n; ++j) {
    MatL A = MatL::Zero(nk, nk);
    Eigen::Matrix<long double, Eigen::Dynamic, 1> b =
        Eigen::Matrix<long double, Eigen::Dynamic, 1>::Zero(nk);
    const auto h = [&](int i) { return static_cast<long double>(k.t[i + 1]) - k.t[i]; };
    const auto slope = [&](int i) {
      return (k.q(j, i + 1) - static_cast<long double>(k.q(j, i))) / h(i);
    };
    for (int i = 1; i + 1 < nk; ++i) {
      A(i, i - 1) = h(i - 1);
      A(i, i) = 2 * (h(i - 1) + h(i));
      A(i, i + 1) = h(i);
      b[i] = 6 * (slope(i) - slope(i - 1));
    }
    if (clamped) {
      const long double s0 = k.v.size() ? k.v(j, 0) : 0.0, s1 = k.v.size() ? k.v(j, nk - 1) : 0.0;
      A(0, 0) = 2 * h(0);
      A(0, 1) = h(0);
      b[0] = 6 * (slope(0) - s0);
      A(nk - 1, nk - 2) = h(nk - 2);
      A(nk - 1, nk - 1) = 2 * h(nk - 2);
      b[nk - 1] = 6 * (s1 - slope(nk - 2));
    } else {
      A(0, 0) = 1;
      A(nk - 1, nk - 1) = 1;
    }
    M.row(j) = A.partialPivLu().solve(b).transpose();
  }
  return [k, M](int j, long double t) {
    const std::size_t i = pieceOf(k.t, t);
    const long double h = static_cast<long double>(k.t[i + 1]) - k.t[i];
    const long double A = k.t[i + 1] - t, B = t - k.t[i];
    const long double m0 = M(j, i), m1 = M(j, i + 1);
    const long double c0 = k.q(j, i) / h - m0 * h / 6, c1 = k.q(j, i + 1) / h - m1 * h / 6;
    return State{m0 * A * A * A / (6 * h) + m1 * B * B * B / (6 * h) + c0 * A + c1 * B,
                 -m0 * A * A / (2 * h) + m1 * B * B / (2 * h) - c0 + c1, m0 * A / h + m1 * B / h,
                 (m1 - m0) / h};
  };
}

// Piecewise-constant acceleration (v_{k+1} - v_k) / h_k, q integrated from q_0.
Interpolant euler(const MotionKnots& k) {
  return [k](int j, long double t) {
    long double q = k.q(j, 0);
    for (std::size_t i = 0;; ++i) {
      const long double h = static_cast<long double>(k.t[i + 1]) - k.t[i];
      const long double v0 = k.v(j, i), a = (k.v(j, i + 1) - v0) / h;
      if (t <= k.t[i + 1] || i + 2 == k.t.size()) {
        const long double s = t - k.t[i];
        return State{q + v0 * s + a * s * s / 2, v0 + a * s, a, 0.0L};
      }
      q += v0 * h + a * h * h / 2;
    }
  };
}

// Knots of a smooth analytic motion of the planar swing (start posture (-1.2, 0), T = 2 s) on
// non-uniform times, with exact q, q', q''.
MotionKnots swingKnots(int count) {
  MotionKnots k;
  k.source = "<test>";
  k.joints = {"joint1", "joint2"};
  const double T = 2.0;
  for (int i = 0; i < count; ++i) {
    const double s = static_cast<double>(i) / (count - 1);
    k.t.push_back(i == count - 1 ? T : T * (s + 0.04 * std::sin(2 * std::numbers::pi * s)));
  }
  k.q.resize(2, count);
  k.v.resize(2, count);
  k.a.resize(2, count);
  const double w = std::numbers::pi / T;
  for (int i = 0; i < count; ++i) {
    const double t = k.t[static_cast<std::size_t>(i)];
    const double amp[2] = {0.75, 0.3}, base[2] = {-1.2, 0.0};
    for (int j = 0; j < 2; ++j) {
      k.q(j, i) = base[j] + amp[j] * (1 - std::cos(w * t));
      k.v(j, i) = amp[j] * w * std::sin(w * t);
      k.a(j, i) = amp[j] * w * w * std::cos(w * t);
    }
  }
  return k;
}

// The containment checks of one motion: (1) at dense instants the interpolant's q, q', q''
// lie in the certified B-spline's rigorous span enclosure widened by the reported deviation,
// (2) every row at the interpolant's state (double, from the long-double samples) lies in the
// certificate's enclosure of each interval whose box holds the instant.
void expectContainment(const Problem& base, const MotionPieces& pieces, const Interpolant& f,
                       int samples) {
  const MotionFit fit = fitMotion(base, pieces);
  const Problem& p = fit.problem;
  const Certificate c = certify(p, fit.x, test::certifyOn(p, 2));
  std::map<std::pair<std::string, int>, const CertificateEntry*> by;
  for (const auto& e : c.entries) {
    if (e.interval >= 0) by[{e.constraint, e.interval}] = &e;
  }
  const BSpline spline = p.spline(fit.x);
  const double T = p.duration(fit.x);
  const int n = p.numJoints();
  Workspace<double> ws(p.model());
  Expressions<double> ex;
  int misses = 0;
  for (int s = 0; s < samples; ++s) {
    const long double t = static_cast<long double>(T) * s / (samples - 1);
    const double td = static_cast<double>(t);
    std::array<Eigen::VectorXd, 4> in;
    for (auto& v : in) v.resize(n);
    for (int j = 0; j < n; ++j) {
      const State st = f(j, t);
      for (int d = 0; d < 4; ++d) in[d][j] = static_cast<double>(st[d]);
    }
    // (1) the representation error.
    for (int span = 0; span < spline.numSpans(); ++span) {
      const auto [t0, t1] = spline.spanTimeInterval(span, T);
      if (td < t0 || td > t1) continue;
      const auto m = spanModels<10>(spline, span, T);
      for (int j = 0; j < n; ++j) {
        const State st = f(j, t);
        const std::array<const TaylorModel<10>*, 3> tm{&m.q[j], &m.v[j], &m.a[j]};
        for (int d = 0; d < 3; ++d) {
          const Interval e = tm[d]->evaluate(td);
          const long double dev = fit.deviation[d];
          // The sample instant td is t rounded: the interpolant moves by |f'| ulp(t) there.
          const long double slack = 1e-15L * (1 + std::fabs(st[d + 1]));
          if ((st[d] < e.lower() - dev - slack || st[d] > e.upper() + dev + slack) &&
              misses++ < 5) {
            ADD_FAILURE() << toString(pieces.interpolation) << " joint " << j << " derivative " << d
                          << " at t = " << td << ": " << static_cast<double>(st[d])
                          << " outside the B-spline's [" << e.lower() << ", " << e.upper()
                          << "] +- " << fit.deviation[d];
          }
        }
      }
    }
    // (2) the rows.
    computeExpressions(p, in[0], in[1], in[2], in[3], contactStateAt(p, nullptr, T, td, -1), ws,
                       &ex);
    for (int i : test::intervalsAt(p, td, T)) {
      for (std::size_t r = 0; r < p.rows().size(); ++r) {
        const CertificateEntry* e = by.at({p.rows()[r].name, i});
        if (!contains(e->enclosure, ex.rows[r]) && misses++ < 5) {
          ADD_FAILURE() << toString(pieces.interpolation) << " " << p.rows()[r].name
                        << " at t = " << td << ": " << ex.rows[r] << " outside ["
                        << e->enclosure.lower() << ", " << e->enclosure.upper() << "]";
        }
      }
    }
  }
  EXPECT_EQ(misses, 0);
  for (double d : fit.deviation) EXPECT_LT(d, 1e-8);
}

TEST(Motion, EveryKnotInterpolationHoldsTheLongDoubleInterpolant) {
  const Problem p = test::dataProblem("planar_swing.yaml");
  const MotionKnots k = swingKnots(13);
  const int samples = test::kSanitized ? 400 : 3000;
  expectContainment(p, interpolate(k, Interpolation::cubic_hermite), hermite(k), samples);
  expectContainment(p, interpolate(k, Interpolation::quintic), quinticHermite(k), samples);
  expectContainment(p, interpolate(k, Interpolation::natural_cubic), cubicSpline(k, false),
                    samples);
  expectContainment(p, interpolate(k, Interpolation::clamped_cubic), cubicSpline(k, true), samples);
  MotionKnots no_v = k;
  no_v.v.resize(0, 0);
  expectContainment(p, interpolate(no_v, Interpolation::clamped_cubic), cubicSpline(no_v, true),
                    samples);
  expectContainment(p, interpolate(k, Interpolation::euler_semi_implicit), euler(k), samples);
}

TEST(Motion, PiecewisePolynomialJsonHoldsItsPieces) {
  // A C^1 piecewise cubic of scipy's layout (descending powers of t - t_i): the Hermite pieces of
  // the swing knots, written with 17 digits.
  const MotionKnots k = swingKnots(7);
  const MotionPieces h = interpolate(k, Interpolation::cubic_hermite);
  std::ostringstream json;
  json << std::setprecision(17) << R"({"format": "sipline-ppoly/1", "breakpoints": [)";
  for (std::size_t i = 0; i < k.t.size(); ++i) json << (i ? ", " : "") << k.t[i];
  json << R"(], "coefficient_order": "descending", "continuity": 1, "joints": {)";
  std::vector<std::vector<std::vector<double>>> coef(2);
  for (int j = 0; j < 2; ++j) {
    json << (j ? ", " : "") << '"' << k.joints[j] << "\": [";
    for (std::size_t i = 0; i + 1 < k.t.size(); ++i) {
      json << (i ? ", " : "") << "[";
      std::vector<double> c;
      for (int p = 3; p >= 0; --p) {
        c.push_back(h.coefficients[j][i][p].mid());
        json << (p < 3 ? ", " : "") << c.back();
      }
      coef[j].push_back(c);
      json << "]";
    }
    json << "]";
  }
  json << "}}";
  const std::string path = writeFile("sipline_motion_ppoly.json", json.str());
  const MotionPieces pp = readMotion(path, "");
  EXPECT_EQ(pp.interpolation, Interpolation::piecewise_polynomial);
  EXPECT_EQ(pp.degree, 3);
  EXPECT_EQ(pp.continuity, 1);
  const Interpolant f = [k, coef](int j, long double t) {
    const std::size_t i = pieceOf(k.t, t);
    std::vector<long double> c(coef[j][i].rbegin(), coef[j][i].rend());
    return evalScaled(c, t - k.t[i], 1.0L);
  };
  expectContainment(test::dataProblem("planar_swing.yaml"), pp, f, 2000);
}

TEST(Motion, A30DofCubicHermiteKickHoldsItsInterpolant) {
  // The hand-made feasible kick sampled at 41 knots (q, q' of its B-spline) and joined by cubic
  // Hermite pieces: every row of the kick (torques, friction, ZMP, held poses) at the
  // interpolant's samples lies in the certificate's enclosures.
  const Problem kick = Problem::load(test::examplePath("kick.yaml"));
  const Eigen::VectorXd x = test::feasibleKick(kick);
  const BSpline s = kick.spline(x);
  const double T = kick.duration(x);
  MotionKnots k;
  k.source = "<kick>";
  k.joints = kick.model().jointNames();
  const int count = 41, n = kick.numJoints();
  k.q.resize(n, count);
  k.v.resize(n, count);
  for (int i = 0; i < count; ++i) {
    const double t = i == count - 1 ? T : T * i / (count - 1);
    k.t.push_back(t);
    k.q.col(i) = s.evaluateAtTime(t, T, 0);
    k.v.col(i) = s.evaluateAtTime(t, T, 1);
  }
  k.q.col(0) = kick.startPosture();
  expectContainment(kick, interpolate(k, Interpolation::cubic_hermite), hermite(k),
                    test::kSanitized ? 100 : 600);
}

TEST(Motion, ASubsampledTrajectoryCsvIsAMotionFile) {
  // A planned motion's samples as trajectory.csv, every 8th row kept: read back with its names,
  // quintic pieces through q, q', q'' of the plan differ from the plan by the interpolation
  // error only, and the file's other columns are ignored.
  const Problem p = test::dataProblem("planar_swing.yaml");
  const Eigen::VectorXd x = test::bumpMotion(p, {{"joint1", 0.3}, {"joint2", 0.2}}, 2.0);
  ASSERT_TRUE(certify(p, x, test::certifyOn(p, 2)).allProven());
  const MotionSamples samples = sampleMotion(p, x, 81);
  MotionSamples sub = samples;
  sub.values.clear();
  for (std::size_t r = 0; r < samples.values.size(); r += 8)
    sub.values.push_back(samples.values[r]);
  const std::string path =
      (std::filesystem::temp_directory_path() / "sipline_motion_sub.csv").string();
  writeTrajectory(path, sub);
  const MotionKnots k = readMotionKnots(path);
  EXPECT_EQ(k.t.size(), 11u);
  EXPECT_EQ(k.joints, (std::vector<std::string>{"joint1", "joint2"}));
  EXPECT_EQ(k.digest.size(), 64u);
  const MotionFit fit = fitMotion(p, interpolate(k, Interpolation::quintic));
  const BSpline planned = p.spline(x), got = fit.problem.spline(fit.x);
  for (int s = 0; s <= 200; ++s) {
    const double t = 2.0 * s / 200;
    EXPECT_LT(
        (planned.evaluateAtTime(t, 2.0) - got.evaluateAtTime(t, 2.0, 0)).cwiseAbs().maxCoeff(),
        1e-4);
  }
  const Certificate c = certify(fit.problem, fit.x, test::certifyOn(fit.problem, 2));
  EXPECT_TRUE(c.allProven()) << certificateSummary(c);
  // The solution written for it reads back as the same problem and motion.
  const std::string sol = writeFile("sipline_motion_solution.json", motionSolutionText(fit, 10));
  const SolutionFile f = readSolution(sol);
  EXPECT_EQ(f.spline_order, 6);
  const Problem again = loadProblemOf(f, sol);
  EXPECT_EQ(again.hash(), fit.problem.hash());
  EXPECT_EQ(decisionVectorOf(again, f, sol), fit.x);
  EXPECT_EQ(motionDigest(again, fit.x), c.motion_digest);
}

// The message of a bad motion: std::invalid_argument whose text has every `parts`.
void expectBad(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const std::invalid_argument& e) {
    for (const auto& part : parts) EXPECT_THAT(e.what(), HasSubstr(part));
  }
}

TEST(Motion, BadKnotFilesNameTheLineAndColumn) {
  const Problem p = test::dataProblem("planar_swing.yaml");
  const auto csv = [](const std::string& body) {
    return writeFile("sipline_bad_motion.csv", "t,q:joint1,q:joint2,qd:joint1,qd:joint2\n" + body);
  };
  const std::string ok = "0,-1.2,0,0,0\n1,-1,0.2,0,0\n";
  // A byte-order mark, CRLF line ends and quoted names read as plain ones.
  const MotionKnots bom = readMotionKnots(writeFile(
      "sipline_bom_motion.csv", "\xEF\xBB\xBFt,\"q:joint1\",q:joint2\r\n0,-1.2,0\r\n1,-1,0.2\r\n"));
  EXPECT_EQ(bom.joints, (std::vector<std::string>{"joint1", "joint2"}));
  EXPECT_EQ(bom.t, (std::vector<double>{0.0, 1.0}));
  EXPECT_EQ(bom.q(1, 1), 0.2);
  expectBad([&] { readMotionKnots(csv(ok + "1,-1,0.2,0,0\n")); },
            {"sipline_bad_motion.csv:4", "column 't'", "does not increase"});
  expectBad([&] { readMotionKnots(csv("0,-1.2,0,0,0\n1,nan,0.2,0,0\n")); },
            {"sipline_bad_motion.csv:3", "column 2 'q:joint1'", "not a finite number"});
  expectBad([&] { readMotionKnots(csv("0,-1.2,0,0\n")); }, {":2", "4 fields"});
  expectBad(
      [&] { readMotionKnots(writeFile("sipline_bad_motion.csv", "t,q:joint1,qq:x\n0,1,2\n")); },
      {":1", "column 3 'qq:x'", "unknown column"});
  expectBad(
      [&] { readMotionKnots(writeFile("sipline_bad_motion.csv", "t,q:a,q:b,qd:a\n0,1,2,3\n")); },
      {":1", "'qd:b' missing"});
  expectBad(
      [&] { interpolate(readMotionKnots(csv("0,-1.2,0,0,0\n")), Interpolation::cubic_hermite); },
      {"1 knot(s)", "at least 2"});
  expectBad(
      [&] {
        interpolate(readMotionKnots(writeFile(
                        "sipline_bad_motion.csv",
                        "t,q:joint1,q:joint2\n" + ok.substr(0, 0) + "0,-1.2,0\n1,-1,0\n")),
                    Interpolation::quintic);
      },
      {"quintic needs velocities", "qd:"});
  // Against the problem: an unknown joint, a missing joint, the duration, the start posture.
  expectBad(
      [&] {
        fitMotion(p, interpolate(readMotionKnots(writeFile(
                                     "sipline_bad_motion.csv",
                                     "t,q:joint1,q:joint2,q:elbow\n0,-1.2,0,0\n1,-1,0,0\n")),
                                 Interpolation::natural_cubic));
      },
      {"joint 'elbow' is not a joint of the robot"});
  expectBad(
      [&] {
        fitMotion(p, interpolate(readMotionKnots(writeFile("sipline_bad_motion.csv",
                                                           "t,q:joint1\n0,-1.2\n1,-1\n")),
                                 Interpolation::natural_cubic));
      },
      {"joint 'joint2' of the robot is missing", "q:joint2"});
  expectBad(
      [&] {
        fitMotion(p, interpolate(readMotionKnots(csv("0,-1.2,0,0,0\n9,-1,0.2,0,0\n")),
                                 Interpolation::cubic_hermite));
      },
      {"sipline_bad_motion.csv:3", "lasts 9 s", "duration [0.6, 3]"});
  expectBad(
      [&] {
        fitMotion(p, interpolate(readMotionKnots(csv("0.1,-1.2,0,0,0\n1,-1,0.2,0,0\n")),
                                 Interpolation::cubic_hermite));
      },
      {"sipline_bad_motion.csv:2", "must start at 0"});
  expectBad(
      [&] {
        fitMotion(p, interpolate(readMotionKnots(csv("0,-1.1,0,0,0\n1,-1,0.2,0,0\n")),
                                 Interpolation::cubic_hermite));
      },
      {"sipline_bad_motion.csv:2", "joint 'joint1' starts at -1.1", "start posture has -1.2"});
  expectBad([&] { readMotion(csv(ok), "cubic"); },
            {"--interpolation", "unknown interpolation 'cubic'"});
  expectBad([&] { readMotion(csv(ok), ""); }, {"needs --interpolation KIND"});
}

TEST(Motion, BadPiecewisePolynomialsNameTheKey) {
  const auto ppoly = [](const std::string& joints, const std::string& extra = "") {
    return writeFile("sipline_bad_ppoly.json",
                     R"({"format": "sipline-ppoly/1", "breakpoints": [0, 1, 2], )"
                     R"("coefficient_order": "ascending", )" +
                         extra + R"("joints": )" + joints + "}");
  };
  expectBad(
      [&] {
        readPiecewisePolynomial(ppoly(R"({"joint1": [[0, 1], [1, 1]]})", R"("colour": 1, )"));
      },
      {"key 'colour'", "unknown key"});
  expectBad([&] { readPiecewisePolynomial(ppoly(R"({"joint1": [[0, 1]]})")); },
            {"key 'joints.joint1'", "expected 2 pieces"});
  expectBad([&] { readPiecewisePolynomial(ppoly(R"({"joint1": [[0, 1], [1, 1, 0]]})")); },
            {"key 'joints.joint1[1]'", "3 coefficients"});
  expectBad([&] { readPiecewisePolynomial(ppoly(R"({"joint1": [[0, 1], [1.5, 1]]})")); },
            {"key 'joints.joint1[1]'", "derivative 0 jumps at breakpoint 1"});
  expectBad(
      [&] {
        readPiecewisePolynomial(ppoly(R"({"joint1": [[0, 1], [1, 2]]})", R"("continuity": 1, )"));
      },
      {"continuity", "at most 0"});
  expectBad([&] { readPiecewisePolynomial(ppoly(R"({"joint1": [[0, "x"], [1, 1]]})")); },
            {"key 'joints.joint1[0][1]'", "not a number"});
  expectBad(
      [&] {
        readPiecewisePolynomial(writeFile(
            "sipline_bad_ppoly.json", R"({"format": "sipline-ppoly/1", "breakpoints": [0, 1, 1],)"
                                      R"( "coefficient_order": "ascending", "joints": {}})"));
      },
      {"key 'breakpoints[2]'", "does not increase"});
}

TEST(Motion, AStepsWrenchesAreTheFilesOnTheirWindows) {
  // The step (two windows of the left sole, [0, 0.3] and [0.7, 1]) standing still with linear
  // wrenches between 11 knots: the certified wrench spline is the file's on every window's
  // piece (rigorous bound), and the certificate's enclosures hold every active row at dense
  // samples of the motion computed independently (the wrenches interpolated in long double).
  const Problem step = Problem::load(test::examplePath("step.yaml"));
  MotionKnots k;
  k.source = "step_motion.csv";
  k.joints = step.model().jointNames();
  const int count = 11;
  const double T = 2.5;
  for (int i = 0; i < count; ++i) k.t.push_back(i == count - 1 ? T : T * i / (count - 1));
  k.q.resize(step.numJoints(), count);
  k.v = Eigen::MatrixXd::Zero(step.numJoints(), count);
  for (int i = 0; i < count; ++i) k.q.col(i) = step.startPosture();
  for (const auto& r : step.contactRowNames()) {
    if (!r.ends_with(".envelope")) k.wrenches.push_back(r);
  }
  const auto rows = static_cast<Eigen::Index>(k.wrenches.size());
  k.w = Eigen::MatrixXd::Zero(rows, count);
  for (Eigen::Index r = 0; r < rows; ++r) {
    for (int i = 0; i < count; ++i) {
      const std::string& name = k.wrenches[static_cast<std::size_t>(r)];
      k.w(r, i) = name.ends_with(".Fz") ? 150.0 + 7.0 * i
                                        : (name.ends_with(".Fx") ? 3.0 * std::sin(i) : 0.1 * i);
    }
  }
  const MotionPieces pieces = interpolate(k, Interpolation::cubic_hermite);
  const MotionFit fit = fitMotion(step, pieces);
  EXPECT_LT(fit.wrench_deviation, 1e-9) << fit.wrench_deviation_at;
  EXPECT_FALSE(fit.wrench_deviation_at.empty());
  const Problem& p = fit.problem;
  ASSERT_EQ(p.contacts().size(), 2u);
  // The file's wrench, linear in long double.
  const auto wrenchAt = [&](Eigen::Index r, long double t) {
    const std::size_t i = pieceOf(k.t, t);
    const long double s = (t - k.t[i]) / (static_cast<long double>(k.t[i + 1]) - k.t[i]);
    return std::pair{
        (1 - s) * k.w(r, static_cast<Eigen::Index>(i)) +
            s * k.w(r, static_cast<Eigen::Index>(i + 1)),
        (k.w(r, static_cast<Eigen::Index>(i + 1)) - k.w(r, static_cast<Eigen::Index>(i))) /
            (static_cast<long double>(k.t[i + 1]) - k.t[i])};
  };
  const Certificate c = certify(p, fit.x, test::certifyOn(p, 2));
  std::map<std::pair<std::string, int>, const CertificateEntry*> by;
  for (const auto& e : c.entries) {
    if (e.interval >= 0) by[{e.constraint, e.interval}] = &e;
  }
  const BSpline ws = p.contactSpline(fit.x);
  const auto names = p.contactRowNames();
  Workspace<double> work(p.model());
  Expressions<double> ex;
  const int n = p.numJoints(), samples = test::kSanitized ? 150 : 700;
  int misses = 0, checked = 0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  for (int smp = 0; smp < samples; ++smp) {
    const long double t = static_cast<long double>(T) * (smp + 0.5L) / samples;
    const double td = static_cast<double>(t);
    for (int i : test::intervalsAt(p, td, T)) {
      ContactInputs<double> in;
      in.value = Eigen::VectorXd::Zero(p.numContactRows());
      in.rate = Eigen::VectorXd::Zero(p.numContactRows());
      for (const ExtraContact& xc : p.contacts()) {
        in.active.push_back(xc.activeOn(i) ? 1 : 0);
        if (!xc.activeOn(i)) continue;
        in.value[xc.envelopeRow()] = 1.0;
        for (int e = 0; e < xc.components; ++e) {
          const auto r =
              static_cast<Eigen::Index>(std::find(k.wrenches.begin(), k.wrenches.end(),
                                                  names[static_cast<std::size_t>(xc.row + e)]) -
                                        k.wrenches.begin());
          const auto [w, dw] = wrenchAt(r, t);
          in.value[xc.row + e] = static_cast<double>(w);
          in.rate[xc.row + e] = static_cast<double>(dw);
          // The certified wrench spline is the file's wrench.
          const double got = ws.evaluateAtTime(td, T, 0)[xc.row + e];
          if (std::fabs(got - static_cast<double>(w)) > 1e-9 && misses++ < 5) {
            ADD_FAILURE() << names[static_cast<std::size_t>(xc.row + e)] << " at t = " << td
                          << ": spline " << got << ", file " << static_cast<double>(w);
          }
        }
      }
      computeExpressions(p, Eigen::VectorXd(step.startPosture()), zero, zero, zero, in, work, &ex);
      for (std::size_t r = 0; r < p.rows().size(); ++r) {
        if (!p.rowActive(static_cast<int>(r), i)) continue;
        const CertificateEntry* e = by.at({p.rows()[r].name, i});
        ++checked;
        if (!contains(e->enclosure, ex.rows[r]) && misses++ < 5) {
          ADD_FAILURE() << p.rows()[r].name << " at t = " << td << ": " << ex.rows[r]
                        << " outside [" << e->enclosure.lower() << ", " << e->enclosure.upper()
                        << "]";
        }
      }
    }
  }
  EXPECT_EQ(misses, 0);
  EXPECT_GT(checked, samples * 10);
  // A wrench column the problem does not have, and a window end between breakpoints.
  MotionKnots extra = k;
  extra.wrenches.push_back("r_hand.Fx");
  extra.w.conservativeResize(rows + 1, count);
  extra.w.row(rows).setZero();
  expectBad([&] { fitMotion(step, interpolate(extra, Interpolation::cubic_hermite)); },
            {"step_motion.csv",
             "column 'w:r_hand.Fx' is not a wrench of the problem's extra "
             "contacts"});
  MotionKnots shifted = k;
  shifted.t[3] = 0.8;  // the breakpoint at 0.3 T = 0.75 s moved
  expectBad([&] { fitMotion(step, interpolate(shifted, Interpolation::cubic_hermite)); },
            {"step_motion.csv", "the contact window of 'l_sole'",
             "ends at 0.3 T = 0.75 s, not at "
             "a breakpoint of the motion"});
}

TEST(Motion, AContactProblemNamesTheMissingWrenchColumns) {
  const Problem step = Problem::load(test::examplePath("step.yaml"));
  MotionKnots k;
  k.source = "step_motion.csv";
  k.joints = step.model().jointNames();
  k.t = {0.0, step.spec().duration.initial};
  k.q.resize(step.numJoints(), 2);
  k.q.col(0) = step.startPosture();
  k.q.col(1) = step.startPosture();
  expectBad([&] { fitMotion(step, interpolate(k, Interpolation::natural_cubic)); },
            {"step_motion.csv", "extra contacts", "w:"});
}

}  // namespace
}  // namespace sipline::sip

namespace sipline::sip {
namespace {

TEST(Motion, TheProblemsBSplineFitsAMotionOfItsOwnLayout) {
  // A motion that is the problem's own B-spline (sampled as quintic knots) is fitted back by
  // least squares to within the interpolation error; the deviation is measured on the motion.
  const Problem p = test::dataProblem("planar_swing.yaml");
  const Eigen::VectorXd x = test::bumpMotion(p, {{"joint1", 0.3}, {"joint2", 0.2}}, 2.0);
  const BSpline s = p.spline(x);
  MotionKnots k;
  k.source = "<own>";
  k.joints = {"joint1", "joint2"};
  const int count = 41;
  k.q.resize(2, count);
  k.v.resize(2, count);
  k.a.resize(2, count);
  for (int i = 0; i < count; ++i) {
    const double t = i == count - 1 ? 2.0 : 2.0 * i / (count - 1);
    k.t.push_back(t);
    k.q.col(i) = s.evaluateAtTime(t, 2.0, 0);
    k.v.col(i) = s.evaluateAtTime(t, 2.0, 1);
    k.a.col(i) = s.evaluateAtTime(t, 2.0, 2);
  }
  const MotionPieces m = interpolate(k, Interpolation::quintic);
  const Eigen::VectorXd fitted = fitProblemToMotion(p, m);
  EXPECT_EQ(fitted.size(), x.size());
  EXPECT_LT((fitted - x).cwiseAbs().maxCoeff(), 1e-6);
  const MotionDeviation d = motionDeviation(p, fitted, m);
  EXPECT_LT(d.max, 1e-7);
  EXPECT_FALSE(d.joint.empty());
  // A motion elsewhere: the deviation names its joint and time.
  MotionKnots far = k;
  far.q.row(1).array() += 0.1;
  far.q(1, 0) = 0.0;  // still at the start posture
  const MotionDeviation dfar = motionDeviation(p, x, interpolate(far, Interpolation::quintic));
  EXPECT_NEAR(dfar.max, 0.1, 1e-6);
  EXPECT_EQ(dfar.joint, "joint2");
  expectBad([&] { fitProblemToMotion(p, interpolate(far, Interpolation::quintic), 1); },
            {"samples must be >= 2"});
}

}  // namespace
}  // namespace sipline::sip

// objective.track (problem.hpp, TrackTerm): the term is the integral of the squared deviation
// (checked against a long-double Simpson sum of the independently computed interpolant), the
// optimiser's residual blocks add up to it, a motion of the problem's own spline is its own
// projection, and bad entries are placed errors.
namespace sipline::sip {
namespace {

// A knot file (t, q:, qd:, qdd: of every joint given) of `k`.
std::string knotFile(const std::string& name, const MotionKnots& k) {
  std::ostringstream s;
  s << std::setprecision(17) << "t";
  for (const char* pre : {"q:", "qd:", "qdd:"}) {
    for (const auto& j : k.joints) s << "," << pre << j;
  }
  s << "\n";
  for (std::size_t i = 0; i < k.t.size(); ++i) {
    s << k.t[i];
    for (const Eigen::MatrixXd* m : {&k.q, &k.v, &k.a}) {
      for (Eigen::Index j = 0; j < m->rows(); ++j)
        s << "," << (*m)(j, static_cast<Eigen::Index>(i));
    }
    s << "\n";
  }
  return writeFile(name, s.str());
}

// The planar swing with `objective: {type: TYPE, track: TRACK}` (TRACK a YAML flow mapping).
ProblemSpec trackSpec(const std::string& track, const std::string& type = "torque_change_squared") {
  std::ifstream in(test::dataPath("planar_swing.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string old = "objective:\n  type: torque_change_squared\n";
  const auto at = yaml.find(old);
  EXPECT_NE(at, std::string::npos);
  yaml.replace(at, old.size(), "objective:\n  type: " + type + "\n  track: " + track + "\n");
  return parseProblem(yaml, test::dataPath("planar_swing.yaml"),
                      std::filesystem::path(test::dataPath("planar_swing.yaml")).parent_path());
}

TEST(MotionTrack, TheTermIsTheIntegralOfTheSquaredDeviation) {
  const MotionKnots k = swingKnots(13);
  const std::string file = knotFile("sipline_track_swing.csv", k);
  const Problem p(trackSpec("{motion: " + file + ", weight: 3.5, interpolation: cubic-hermite}"));
  ASSERT_NE(p.track(), nullptr);
  EXPECT_EQ(p.track()->duration, 2.0);
  const Interpolant f = hermite(k);
  const long double T_ref = 2.0L;
  std::vector<double> offsets;
  for (const auto& [amplitude, T] : {std::pair{0.3, 2.0}, {0.8, 2.7}, {-0.2, 1.1}}) {
    const Eigen::VectorXd x =
        test::wobbleMotion(Problem(test::dataSpec("planar_swing.yaml")), amplitude, T, 7u);
    const BSpline s = p.spline(x);
    // Simpson on [0, T_ref]: q at the same fraction u = t / T_ref of the plan's duration.
    const int panels = 2 * 20000;
    long double sum = 0.0L;
    for (int i = 0; i <= panels; ++i) {
      const long double t = T_ref * i / panels;
      const double u = i == panels ? 1.0 : static_cast<double>(t / T_ref);
      const Eigen::VectorXd q = s.evaluate(u);
      long double e = 0.0L;
      for (int j = 0; j < 2; ++j) {
        const long double d = q[j] - f(j, t)[0];
        e += d * d;
      }
      sum += (i == 0 || i == panels ? 1 : (i % 2 == 1 ? 4 : 2)) * e;
    }
    const double truth = static_cast<double>(3.5L * sum * (T_ref / panels) / 3.0L);
    const double value = trackValue(p, x);
    EXPECT_NEAR(value, truth, 1e-9 * truth + 1e-13) << "amplitude " << amplitude;
    // The optimiser's blocks: half their sum of squares is the term less its floor, and their
    // Jacobians are the (constant) slopes of their values.
    double half = 0.0;
    for (const auto& b : detail::makeTrackResiduals(p)) {
      std::vector<const double*> params;
      for (int blk : b->blocks()) params.push_back(x.data() + p.blockOffset(blk));
      std::vector<double> v(static_cast<std::size_t>(b->numRows()));
      std::vector<std::vector<double>> jac;
      std::vector<double*> jp;
      for (int blk : b->blocks()) {
        jac.emplace_back(static_cast<std::size_t>(b->numRows() * p.blockSizes()[blk]));
      }
      for (auto& j : jac) jp.push_back(j.data());
      ASSERT_TRUE(b->evaluate(params, v.data(), &jp));
      for (double r : v) half += 0.5 * r * r;
      for (std::size_t bi = 0; bi < b->blocks().size(); ++bi) {
        const int blk = b->blocks()[bi], size = p.blockSizes()[blk];
        for (int e = 0; e < size; ++e) {
          Eigen::VectorXd xp = x;
          xp[p.blockOffset(blk) + e] += 1e-3;
          std::vector<const double*> pp;
          for (int b2 : b->blocks()) pp.push_back(xp.data() + p.blockOffset(b2));
          std::vector<double> vp(v.size());
          ASSERT_TRUE(b->evaluate(pp, vp.data(), nullptr));
          for (int r = 0; r < b->numRows(); ++r) {
            EXPECT_NEAR(jac[bi][static_cast<std::size_t>(r * size + e)],
                        (vp[static_cast<std::size_t>(r)] - v[static_cast<std::size_t>(r)]) / 1e-3,
                        1e-8);
          }
        }
      }
    }
    // The rows of U on fixed columns only (no block) and the floor are constants.
    offsets.push_back(value - half);
  }
  const TrackTerm& t = *p.track();
  EXPECT_GE(offsets[0], t.weight * t.duration * t.floor);
  for (double o : offsets) EXPECT_NEAR(o, offsets[0], 1e-10);
}

TEST(MotionTrack, AMotionOfTheProblemsOwnSplineIsItsOwnProjection) {
  // Quintic knots of the problem's own B-spline (degree 4, its knots among the knot times)
  // reproduce it exactly: the projection is the control points, the floor and the term 0.
  const Problem base = test::dataProblem("planar_swing.yaml");
  const Eigen::VectorXd x = test::bumpMotion(base, {{"joint1", 0.3}, {"joint2", 0.2}}, 2.0);
  const BSpline s = base.spline(x);
  MotionKnots k;
  k.joints = {"joint1", "joint2"};
  const int count = 41;
  k.q.resize(2, count);
  k.v.resize(2, count);
  k.a.resize(2, count);
  for (int i = 0; i < count; ++i) {
    const double t = i == count - 1 ? 2.0 : 2.0 * i / (count - 1);
    k.t.push_back(t);
    k.q.col(i) = s.evaluateAtTime(t, 2.0, 0);
    k.v.col(i) = s.evaluateAtTime(t, 2.0, 1);
    k.a.col(i) = s.evaluateAtTime(t, 2.0, 2);
  }
  const std::string file = knotFile("sipline_track_own.csv", k);
  const Problem p(trackSpec("{motion: " + file + ", weight: 1, interpolation: quintic}"));
  EXPECT_LT((p.track()->reference - base.controlPoints(x)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(p.track()->floor, 1e-18);
  EXPECT_LT(trackValue(p, x), 1e-16);
  EXPECT_GT(trackValue(p, test::bumpMotion(base, {{"joint1", 0.31}}, 2.0)), 0.0);
  // solution.json's track block: the deviation of x from the motion (0 here).
  PlanResult r;
  r.x = x;
  const auto j = nlohmann::json::parse(solutionText(p, r, p.spec().plan));
  ASSERT_TRUE(j.contains("track"));
  EXPECT_LT(j["track"]["deviation"]["max"].get<double>(), 1e-9);
  EXPECT_EQ(j["track"]["weight"].get<double>(), 1.0);
  EXPECT_EQ(j["track"]["interpolation"].get<std::string>(), "quintic");
  // The motion's bytes are part of the problem's hash.
  MotionKnots other = k;
  other.q(0, 20) += 1e-3;
  const std::string file2 = knotFile("sipline_track_own2.csv", other);
  std::filesystem::copy_file(file2, file, std::filesystem::copy_options::overwrite_existing);
  EXPECT_NE(Problem(trackSpec("{motion: " + file + ", weight: 1, interpolation: quintic}")).hash(),
            p.hash());
}

TEST(Motion, AFixedStepGivesTheKnotTimes) {
  // --step H: states without times (crocoddyl's xs) are knots k H apart; given times are checked.
  const std::string states = writeFile("sipline_steps.csv",
                                       "q:joint1,q:joint2,qd:joint1,qd:joint2\n-1.2,0,0,0\n"
                                       "-1,0.2,0.5,0.5\n-0.9,0.3,0,0\n-0.8,0.3,0,0\n");
  const MotionPieces m = readMotion(states, "euler-semi-implicit", "--interpolation", 0.1);
  EXPECT_EQ(m.breakpoints, (std::vector<double>{0.0, 0.1, 0.2, 0.30000000000000004}));
  EXPECT_EQ(m.lines, (std::vector<int>{2, 3, 4, 5}));
  // The same knots with their times: the same pieces.
  const std::string timed = writeFile("sipline_steps_timed.csv",
                                      "t,q:joint1,q:joint2,qd:joint1,qd:joint2\n0,-1.2,0,0,0\n"
                                      "0.1,-1,0.2,0.5,0.5\n0.2,-0.9,0.3,0,0\n0.3,-0.8,0.3,0,0\n");
  const MotionPieces mt = readMotion(timed, "euler-semi-implicit", "--interpolation", 0.1);
  EXPECT_EQ(mt.breakpoints, m.breakpoints);
  EXPECT_EQ(mt.coefficients[1][2][2].mid(), m.coefficients[1][2][2].mid());
  expectBad([&] { readMotion(timed, "euler-semi-implicit", "--interpolation", 0.2); },
            {"sipline_steps_timed.csv:3: column 't': 0.1 s, but knot 1 of step 0.2 s (--step) is "
             "at 0.2 s"});
  expectBad([&] { readMotion(states, "euler-semi-implicit"); },
            {"sipline_steps.csv:1: no column 't'", "--step H"});
  expectBad([&] { readMotionKnots(states, -0.1); }, {"--step -0.1", "positive finite"});
  const std::string json = writeFile(
      "sipline_steps.json",
      R"({"format": "sipline-ppoly/1", "breakpoints": [0, 1], "coefficient_order": "ascending",
          "joints": {"joint1": [[-1.2]], "joint2": [[0]]}})");
  expectBad([&] { readMotion(json, "", "--interpolation", 0.1); },
            {"--step", "sipline_steps.json is a piecewise polynomial"});
}

TEST(MotionTrack, BadTrackEntriesArePlaced) {
  const std::string file = knotFile("sipline_track_bad.csv", swingKnots(5));
  const std::string where = "planar_swing.yaml:";
  for (const std::string weight : {"0", "-1", ".inf", "1e13"}) {
    expectBad([&] { trackSpec("{motion: " + file + ", weight: " + weight + "}"); },
              {where, "key 'objective.track.weight'", "is not in (0, 1e12]"});
  }
  expectBad([&] { trackSpec("{motion: " + file + ", weight: .nan}"); },
            {where, "key 'objective.track.weight'", "NaN is not allowed"});
  expectBad([&] { trackSpec("{motion: " + file + "}"); },
            {where, "objective.track.weight", "missing required key"});
  expectBad([&] { trackSpec("{weight: 1}"); },
            {where, "objective.track.motion", "missing required key"});
  expectBad([&] { trackSpec("{motion: " + file + ", weight: 1, wieght: 2}"); },
            {where, "objective.track.wieght", "unknown key"});
  expectBad([&] { Problem(trackSpec("{motion: no_such_motion.csv, weight: 1}")); },
            {where, "key 'objective.track.motion'", "no_such_motion.csv: cannot open"});
  expectBad(
      [&] { Problem(trackSpec("{motion: " + file + ", weight: 1}")); },
      {where, "key 'objective.track.motion'", "a knot file needs objective.track.interpolation"});
  expectBad([&] { Problem(trackSpec("{motion: " + file + ", weight: 1, interpolation: cubic}")); },
            {where, "key 'objective.track.motion'", "unknown interpolation 'cubic'"});
  // Joints that do not match the robot's, a motion that does not start at the start posture.
  MotionKnots k = swingKnots(5);
  k.joints[1] = "elbow";
  const std::string wrong = knotFile("sipline_track_joints.csv", k);
  expectBad(
      [&] { Problem(trackSpec("{motion: " + wrong + ", weight: 1, interpolation: quintic}")); },
      {where, "key 'objective.track.motion'", "joint 'elbow' is not a joint of the robot"});
  k = swingKnots(5);
  k.q(0, 0) += 0.1;
  const std::string moved = knotFile("sipline_track_start.csv", k);
  expectBad(
      [&] { Problem(trackSpec("{motion: " + moved + ", weight: 1, interpolation: quintic}")); },
      {where, "key 'objective.track.motion'", "joint 'joint1' starts at"});
}

}  // namespace
}  // namespace sipline::sip
