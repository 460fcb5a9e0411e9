// Certification (sip/certify.hpp): the verdicts against what dense sampling of the motion shows.
//  - a hand-made feasible kick motion is proven, and every certified enclosure holds the samples;
//  - a torque limit set between the coarse-grid maximum and the true peak (which falls between
//    grid samples) is missed by a 10-point grid and reported violated by certify, with a witness
//    inside the interval — the method's point;
//  - bisection decides what one box leaves undecided;
//  - joint limits: control-point hulls hold the sampled q, q', q''; a control point outside a
//    position limit is proven on the curve (span polynomials) when the curve stays inside, a
//    sample outside a limit is a witness (violated), a too fast motion is violated;
//  - instants: proven within the tolerance, violated outside it.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_support.hpp"

namespace sipline::sip {
namespace {

using test::dataProblem;
using test::kDenseSamples;

using test::feasibleKick;

const CertificateEntry* findEntry(const Certificate& c, const std::string& name,
                                  int interval = -1) {
  for (const auto& e : c.entries) {
    if (e.constraint == name && (interval < 0 || e.interval == interval)) return &e;
  }
  return nullptr;
}

std::string notProven(const Certificate& c) {
  std::string s;
  for (const auto& e : c.entries) {
    if (e.status != Status::proven) {
      s += "\n  " + std::string(toString(e.status)) + " " + e.constraint + " interval " +
           std::to_string(e.interval) + " [" + std::to_string(e.enclosure.lower()) + ", " +
           std::to_string(e.enclosure.upper()) + "] bounds [" + std::to_string(e.lo) + ", " +
           std::to_string(e.hi) + "]";
    }
  }
  return s;
}

class KickCertification : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ = new Problem(dataProblem("kick_continuous.yaml"));
    x_ = new Eigen::VectorXd(feasibleKick(*problem_));
    certificate_ = new Certificate(certify(*problem_, *x_, test::certifyOn(*problem_, 2)));
  }
  static void TearDownTestSuite() {
    delete certificate_;
    delete x_;
    delete problem_;
  }
  static const Problem& problem() { return *problem_; }
  static const Eigen::VectorXd& x() { return *x_; }
  static const Certificate& certificate() { return *certificate_; }

 private:
  static Problem* problem_;
  static Eigen::VectorXd* x_;
  static Certificate* certificate_;
};
Problem* KickCertification::problem_ = nullptr;
Eigen::VectorXd* KickCertification::x_ = nullptr;
Certificate* KickCertification::certificate_ = nullptr;

TEST_F(KickCertification, HandMadeFeasibleMotionIsProven) {
  const Certificate& c = certificate();
  EXPECT_TRUE(c.allProven()) << notProven(c);
  EXPECT_EQ(c.exitCode(), 0);
  EXPECT_EQ(c.violated, 0);
  EXPECT_EQ(c.undecided, 0);
  EXPECT_EQ(c.taylor_order, 10);
  EXPECT_EQ(c.max_depth, 6);
  // One entry per row and interval, one position and one velocity limit per joint (no
  // acceleration limit, no instant in this problem), and the duration.
  const int n = problem().numJoints();
  const std::size_t expected =
      problem().rows().size() * problem().numIntervals() + 2 * static_cast<std::size_t>(n) + 1;
  EXPECT_EQ(c.entries.size(), expected);
  EXPECT_EQ(c.proven, static_cast<int>(expected));
  for (const auto& e : c.entries) {
    SCOPED_TRACE(e.constraint + " interval " + std::to_string(e.interval));
    EXPECT_GE(e.margin, 0.0);
    EXPECT_GE(e.enclosure.lower(), e.lo);
    EXPECT_LE(e.enclosure.upper(), e.hi);
    EXPECT_DOUBLE_EQ(e.margin, std::min(e.hi - e.enclosure.upper(), e.enclosure.lower() - e.lo));
  }
}

TEST_F(KickCertification, CertifiedEnclosuresHoldTheDenseSamples) {
  // The certificate's enclosure of row r on interval i (hull over its bisection boxes) holds
  // every sample of r in [t0, t1], and its margin is no larger than the sampled margin.
  const Certificate& c = certificate();
  const auto& rows = problem().rows();
  std::map<std::pair<std::string, int>, const CertificateEntry*> by;
  for (const auto& e : c.entries) {
    if (e.interval >= 0) by[{e.constraint, e.interval}] = &e;
  }
  ASSERT_EQ(by.size(), rows.size() * problem().numIntervals());
  test::Sampler s(problem(), x());
  int misses = 0;
  std::vector<std::vector<double>> sampled_margin(problem().numIntervals(),
                                                  std::vector<double>(rows.size(), HUGE_VAL));
  for (int k = 0; k < kDenseSamples; ++k) {
    const double t = s.duration * k / (kDenseSamples - 1);
    const auto& ex = s.at(t);
    for (int i : test::intervalsAt(problem(), t, s.duration)) {
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const CertificateEntry* e = by.at({rows[r].name, i});
        if (!contains(e->enclosure, ex.rows[r]) && misses++ < 5) {
          ADD_FAILURE() << rows[r].name << " at t = " << t << ": " << ex.rows[r]
                        << " outside the certified [" << e->enclosure.lower() << ", "
                        << e->enclosure.upper() << "]";
        }
        sampled_margin[i][r] = std::min(sampled_margin[i][r],
                                        std::min(rows[r].hi - ex.rows[r], ex.rows[r] - rows[r].lo));
      }
    }
  }
  EXPECT_EQ(misses, 0);
  for (int i = 0; i < problem().numIntervals(); ++i) {
    for (std::size_t r = 0; r < rows.size(); ++r) {
      EXPECT_LE(by.at({rows[r].name, i})->margin, sampled_margin[i][r])
          << rows[r].name << " interval " << i;
    }
  }
}

TEST_F(KickCertification, JointLimitEnclosuresHoldTheSampledMotion) {
  // Position and velocity entries are control-point hulls: they contain q and q' everywhere.
  const BSpline spline = problem().spline(x());
  const double T = problem().duration(x());
  const int n = problem().numJoints();
  Eigen::VectorXd qmin = Eigen::VectorXd::Constant(n, HUGE_VAL), qmax = -qmin, vmin = qmin,
                  vmax = qmax;
  const int samples = kDenseSamples / 10;
  for (int k = 0; k < samples; ++k) {
    const double t = T * k / (samples - 1);
    const Eigen::VectorXd q = spline.evaluateAtTime(t, T, 0), v = spline.evaluateAtTime(t, T, 1);
    qmin = qmin.cwiseMin(q);
    qmax = qmax.cwiseMax(q);
    vmin = vmin.cwiseMin(v);
    vmax = vmax.cwiseMax(v);
  }
  for (int j = 0; j < n; ++j) {
    const std::string name = problem().model().joints()[j].name;
    const CertificateEntry* pos = findEntry(certificate(), "position[" + name + "]");
    const CertificateEntry* vel = findEntry(certificate(), "velocity[" + name + "]");
    ASSERT_NE(pos, nullptr) << name;
    ASSERT_NE(vel, nullptr) << name;
    EXPECT_EQ(pos->kind, "position_limit");
    EXPECT_EQ(vel->kind, "velocity_limit");
    // The hulls are exact (control points); the double samples carry their rounding.
    const double ulps = 1e-12;
    EXPECT_LE(pos->enclosure.lower(), qmin[j] + ulps * std::max(1.0, std::fabs(qmin[j]))) << name;
    EXPECT_GE(pos->enclosure.upper(), qmax[j] - ulps * std::max(1.0, std::fabs(qmax[j]))) << name;
    EXPECT_LE(vel->enclosure.lower(), vmin[j] + ulps) << name;
    EXPECT_GE(vel->enclosure.upper(), vmax[j] - ulps) << name;
    EXPECT_DOUBLE_EQ(pos->lo, problem().model().lowerPositionLimits()[j]);
    EXPECT_DOUBLE_EQ(vel->hi, problem().velocityLimits()[j]);
  }
}

TEST_F(KickCertification, ParallelEqualsSerial) {
  const Certificate serial = certify(problem(), x(), test::certifyOn(problem(), 1));
  const Certificate& two = certificate();
  ASSERT_EQ(serial.entries.size(), two.entries.size());
  for (std::size_t k = 0; k < serial.entries.size(); ++k) {
    const auto& a = serial.entries[k];
    const auto& b = two.entries[k];
    EXPECT_EQ(a.constraint, b.constraint);
    EXPECT_EQ(a.interval, b.interval);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.enclosure.lower(), b.enclosure.lower()) << a.constraint;
    EXPECT_EQ(a.enclosure.upper(), b.enclosure.upper()) << a.constraint;
    EXPECT_EQ(a.margin, b.margin) << a.constraint;
    EXPECT_EQ(a.depth, b.depth) << a.constraint;
  }
}

TEST_F(KickCertification, TorquePeakBetweenGridSamplesIsViolatedButMissedByTheGrid) {
  // The bump motion's torques peak at T / 2, which is not one of the 10 grid instants k T / 9.
  // Pick the torque row whose dense maximum |tau| exceeds the coarse-grid maximum the most and
  // set its limit halfway between the two.
  const Problem& p0 = problem();
  const auto dense = test::sampleRows(p0, x(), kDenseSamples | 1);  // odd: T / 2 is a sample
  EvaluateOptions coarse;
  coarse.method = EvaluationMethod::grid;
  coarse.grid_points = 10;
  const Evaluation grid0 = evaluate(p0, x(), coarse);
  int best = -1;
  double best_gap = 0.0, limit = 0.0;
  for (std::size_t r = 0; r < p0.rows().size(); ++r) {
    if (p0.rows()[r].type != RowType::torque) continue;
    double coarse_max = 0.0;
    for (const auto& enc : grid0.enclosures) coarse_max = std::max(coarse_max, mag(enc[r]));
    const double dense_max = std::max(std::fabs(dense.min[r]), std::fabs(dense.max[r]));
    const double gap = (dense_max - coarse_max) / p0.rows()[r].hi;
    if (gap > best_gap) {
      best_gap = gap;
      best = static_cast<int>(r);
      limit = 0.5 * (dense_max + coarse_max);
    }
  }
  ASSERT_GE(best, 0) << "no torque peaks between the grid samples";
  ASSERT_GT(best_gap, 1e-4) << "the peak is too flat to separate grid and dense maxima";
  const Row& row0 = p0.rows()[static_cast<std::size_t>(best)];
  const std::string joint = p0.model().joints()[row0.joint].name;

  ProblemSpec spec = p0.spec();
  spec.constraints.torque_limits.override_limits[joint] = limit;
  const Problem p(spec);
  const int r = test::rowIndex(p, row0.name);
  ASSERT_GE(r, 0);
  ASSERT_DOUBLE_EQ(p.rows()[r].hi, limit);
  const Eigen::VectorXd& x = this->x();  // same layout: the spec changed only a limit

  // The classical method at 10 instants sees no violation ...
  const Evaluation grid = evaluate(p, x, coarse);
  EXPECT_GE(grid.worst_margin[r], 0.0) << row0.name << " limit " << limit;
  // ... a dense grid and the rigorous enclosure do.
  EXPECT_LT(std::min(limit - std::fabs(dense.min[r]), limit - std::fabs(dense.max[r])), 0.0);
  EvaluateOptions rigorous;
  EXPECT_LT(evaluate(p, x, rigorous).worst_margin[r], 0.0);

  // Certification: this row is violated, with a witness inside its interval that is not a grid
  // instant; every other check stays proven.
  const Certificate c = certify(p, x, test::certifyOn(p, 2));
  EXPECT_EQ(c.exitCode(), 1);
  int violated = 0;
  for (const auto& e : c.entries) {
    if (e.constraint != row0.name) {
      EXPECT_EQ(e.status, Status::proven) << e.constraint << " interval " << e.interval;
      continue;
    }
    if (e.status != Status::violated) continue;
    ++violated;
    SCOPED_TRACE("interval " + std::to_string(e.interval));
    EXPECT_LE(e.t0, e.witness_time);
    EXPECT_LE(e.witness_time, e.t1);
    EXPECT_GT(std::fabs(e.witness_value), limit);
    EXPECT_LT(e.margin, 0.0);
    // The witness is a true sample of the row.
    test::Sampler s(p, x);
    EXPECT_EQ(s.at(e.witness_time).rows[r], e.witness_value);
    for (int k = 0; k < 10; ++k)
      EXPECT_NE(e.witness_time, p.duration(x) * k / 9) << "witness on a grid instant";
  }
  EXPECT_GE(violated, 1);
  EXPECT_EQ(c.violated, violated);
}

TEST_F(KickCertification, BisectionDecidesWhatOneBoxLeavesUndecided) {
  // A limit just above the true peak of a torque row: the single-box enclosure of the peak's
  // interval crosses it, no sample does. Depth 0 leaves it undecided; bisection proves it.
  const Problem& p0 = problem();
  EvaluateOptions o;      // taylor order 10 rigorous, one box per interval
  o.bernstein_depth = 2;  // as certify bounds each box
  const Evaluation ev = evaluate(p0, x(), o);
  const auto dense = test::sampleRows(p0, x(), kDenseSamples | 1);
  int best = -1;
  double best_ratio = 0.0;
  for (std::size_t r = 0; r < p0.rows().size(); ++r) {
    // A loaded joint whose peak is its positive maximum (the limit is symmetric).
    if (p0.rows()[r].type != RowType::torque || dense.max[r] < 1.0 || dense.max[r] < -dense.min[r])
      continue;
    double upper = -HUGE_VAL;
    for (const auto& enc : ev.enclosures) upper = std::max(upper, enc[r].upper());
    const double ratio = (upper - dense.max[r]) / dense.max[r];  // overestimation of the peak
    if (ratio > best_ratio) {
      best_ratio = ratio;
      best = static_cast<int>(r);
    }
  }
  ASSERT_GE(best, 0);
  ASSERT_GT(best_ratio, 1e-9) << "no row overestimates its peak";
  const Row& row0 = p0.rows()[static_cast<std::size_t>(best)];
  double upper = -HUGE_VAL;
  for (const auto& enc : ev.enclosures)
    upper = std::max(upper, enc[static_cast<std::size_t>(best)].upper());
  const double limit = dense.max[best] + 0.25 * (upper - dense.max[best]);
  ASSERT_GT(limit, std::fabs(dense.min[best]));

  ProblemSpec spec = p0.spec();
  spec.constraints.torque_limits.override_limits[p0.model().joints()[row0.joint].name] = limit;
  const Problem p(spec);
  const CertifyOptions shallow{10, 0, 2}, deep{10, 8, 2};
  const Certificate c0 = certify(p, x(), shallow);
  const Certificate c8 = certify(p, x(), deep);
  EXPECT_EQ(c0.exitCode(), 2) << notProven(c0);
  EXPECT_EQ(c0.violated, 0);
  EXPECT_GE(c0.undecided, 1);
  EXPECT_EQ(c8.exitCode(), 0) << notProven(c8);
  int deepened = 0;
  for (const auto& e : c8.entries) {
    if (e.constraint == row0.name && e.depth > 0) ++deepened;
  }
  EXPECT_GE(deepened, 1);
}

TEST(Certify, KickExampleStandingStillProvesEverythingButTheKick) {
  // examples/kick.yaml at its initial guess (standing still): every continuous constraint and
  // joint limit holds; the left foot's 0.5 m/s at T / 2 does not (it is still).
  const Problem p = Problem::load(test::examplePath("kick.yaml"));
  const Certificate c = certify(p, p.initialGuess(), test::certifyOn(p, 2));
  EXPECT_EQ(c.exitCode(), 1);
  EXPECT_EQ(c.violated, 1) << notProven(c);
  EXPECT_EQ(c.undecided, 0) << notProven(c);
  const CertificateEntry* kick = findEntry(c, "velocity[l_sole].x");
  ASSERT_NE(kick, nullptr);
  EXPECT_EQ(kick->kind, "instant_velocity");
  EXPECT_EQ(kick->status, Status::violated);
  EXPECT_TRUE(contains(kick->enclosure, 0.0));
  EXPECT_DOUBLE_EQ(kick->lo, 0.5 - 1e-3);
  EXPECT_DOUBLE_EQ(kick->hi, 0.5 + 1e-3);
  EXPECT_DOUBLE_EQ(kick->t0, 0.5 * p.spec().duration.initial);
}

TEST(Certify, JointPowerAboveItsLimitIsViolatedWithAWitnessAndProvenBelow) {
  // A joint's power tau_j q'_j (rows/joint_power.hpp) on the kick's wobbly motion: with the
  // limit below the motion's peak power some interval has a witness beyond it (a sampled
  // tau q' outside the bounds), with a limit far above every interval is proven, and the rows'
  // enclosures hold the witness.
  ProblemSpec spec = test::dataSpec("kick_continuous.yaml");
  spec.constraints.power_limits.joints = {"RLEG_JOINT3"};
  spec.constraints.power_limits.max = 1e9;
  const Problem loose(spec);
  const Eigen::VectorXd x = test::wobbleMotion(loose, 0.05, 1.3, 7u);
  const Certificate proven = certify(loose, x, test::certifyOn(loose, 2));
  double peak = 0.0;
  int rows = 0;
  for (const CertificateEntry& e : proven.entries) {
    if (e.kind != "joint_power") continue;
    ++rows;
    EXPECT_EQ(e.status, Status::proven) << e.constraint << " interval " << e.interval;
    peak = std::max({peak, std::fabs(e.enclosure.lower()), std::fabs(e.enclosure.upper())});
  }
  EXPECT_EQ(rows, loose.numIntervals());
  ASSERT_GT(peak, 1e-3);

  spec.constraints.power_limits.max = 0.25 * peak;
  const Problem tight(spec);
  const Certificate c = certify(tight, x, test::certifyOn(tight, 2));
  int violated = 0;
  for (const CertificateEntry& e : c.entries) {
    if (e.kind != "joint_power" || e.status != Status::violated) continue;
    ++violated;
    EXPECT_GT(std::fabs(e.witness_value), 0.25 * peak) << e.constraint;
    EXPECT_TRUE(contains(e.enclosure, e.witness_value)) << e.constraint;
    EXPECT_GE(e.witness_time, e.t0);
    EXPECT_LE(e.witness_time, e.t1);
  }
  EXPECT_GE(violated, 1) << notProven(c);
}

TEST(Certify, TorsionBeyondTheSolesFrictionIsViolatedWithAWitness) {
  // The sole's wrench-cone rows torsion.k (rows/ground_wrench.hpp, torsionFaces) on the kick's
  // feasible motion: at the kick's mu 0.7 the standing sole's moment about its normal is within
  // what friction gives (every entry proven); at mu 0.002 the sole can take at most m (X + Y) F_z
  // = 0.00024 F_z ~ 0.5 N m by friction, less than the swinging leg asks: an entry is violated,
  // with a sampled witness below 0 inside its enclosure and its interval.
  ProblemSpec spec = test::dataSpec("kick_continuous.yaml");
  ASSERT_TRUE(spec.constraints.contact.torsion);
  const Problem loose(spec);
  const Eigen::VectorXd x = feasibleKick(loose);
  const auto torsion = [](const Certificate& c, Status status) {
    int n = 0;
    for (const CertificateEntry& e : c.entries) n += e.kind == "torsion" && e.status == status;
    return n;
  };
  const Certificate proven = certify(loose, x, test::certifyOn(loose, 2));
  EXPECT_EQ(torsion(proven, Status::proven), 12 * loose.numIntervals()) << notProven(proven);
  spec.constraints.contact.friction = 0.002;
  const Problem tight(spec);
  const Certificate c = certify(tight, x, test::certifyOn(tight, 2));
  EXPECT_GE(torsion(c, Status::violated), 1) << notProven(c);
  for (const CertificateEntry& e : c.entries) {
    if (e.kind != "torsion" || e.status != Status::violated) continue;
    EXPECT_EQ(e.unit, "N m");
    EXPECT_LT(e.witness_value, 0.0) << e.constraint;
    EXPECT_TRUE(contains(e.enclosure, e.witness_value)) << e.constraint;
    EXPECT_GE(e.witness_time, e.t0);
    EXPECT_LE(e.witness_time, e.t1);
  }
}

TEST(Certify, ACopMarginShrinksTheZmpRowsByMarginTimesTheNormalForce) {
  // cop_margin m (constraints.contact): each ZMP row is the margin-free row minus m F_z (checked
  // at samples of the feasible kick), the kick's CoP proven inside the sole at m = 0 and, at
  // m = 0.059 (1 mm of room across the sole's 12 cm width), a ZMP entry violated with a witness.
  ProblemSpec spec = test::dataSpec("kick_continuous.yaml");
  const Problem plain(spec);
  const Eigen::VectorXd x = feasibleKick(plain);
  spec.constraints.contact.cop_margin = 0.059;
  const Problem shrunk(spec);
  test::Sampler a(plain, x), b(shrunk, x);
  const int fz = test::rowIndex(plain, "normal_force");
  for (const char* zmp : {"zmp_x_min", "zmp_x_max", "zmp_y_min", "zmp_y_max"}) {
    const int r = test::rowIndex(plain, zmp);
    ASSERT_EQ(r, test::rowIndex(shrunk, zmp));
    for (int k = 0; k <= 20; ++k) {
      const double t = a.duration * k / 20.0;
      const double v = a.at(t).rows[r], f = a.at(t).rows[fz];
      EXPECT_NEAR(b.at(t).rows[r], v - 0.059 * f, 1e-9 * (std::fabs(v) + f)) << zmp << " t " << t;
    }
  }
  const Certificate c = certify(shrunk, x, test::certifyOn(shrunk, 2));
  int violated = 0;
  for (const CertificateEntry& e : c.entries) {
    if (e.kind.rfind("zmp_", 0) != 0 || e.status != Status::violated) continue;
    ++violated;
    EXPECT_LT(e.witness_value, 0.0) << e.constraint;
    EXPECT_TRUE(contains(e.enclosure, e.witness_value)) << e.constraint;
  }
  EXPECT_GE(violated, 1) << notProven(c);
}

// The planar arm's end posture as the motion's last columns (a free block).
Eigen::VectorXd planarMotion(const Problem& p, double q1_end, double q2_end, double duration) {
  Eigen::MatrixXd cp = p.controlPoints(p.initialGuess());
  const int m = p.numControlPoints();
  for (int c = 0; c < m; ++c) {
    const double w = c < 3 ? 0.0 : (c >= m - 3 ? 1.0 : static_cast<double>(c - 2) / (m - 4));
    cp(0, c) = (1 - w) * cp(0, c) + w * q1_end;
    cp(1, c) = (1 - w) * cp(1, c) + w * q2_end;
  }
  return p.decisionVector(cp, duration);
}

TEST(Certify, InstantPositionWithinToleranceIsProvenOutsideViolated) {
  ProblemSpec spec = test::dataSpec("planar_reach.yaml");
  spec.constraints.torque_limits.enabled = false;  // this straight-line motion is not the optimum
  const Problem p(spec);
  ASSERT_EQ(p.instantRows().size(), 2u);  // tip x and z at t = T
  // q = (0.3, 0.6) puts the tip at (0.88403, 0.56899): within 1e-3 of the target (0.884, 0.569).
  const Certificate ok = certify(p, planarMotion(p, 0.3, 0.6, 3.0), test::certifyOn(p, 1));
  for (const char* name : {"position[tip].x", "position[tip].z"}) {
    const CertificateEntry* e = findEntry(ok, name);
    ASSERT_NE(e, nullptr) << name;
    EXPECT_EQ(e->kind, "instant_position");
    EXPECT_EQ(e->status, Status::proven)
        << name << " [" << e->enclosure.lower() << ", " << e->enclosure.upper() << "]";
    EXPECT_GE(e->margin, 0.0);
    EXPECT_DOUBLE_EQ(e->t0, 3.0);
  }
  EXPECT_EQ(ok.exitCode(), 0) << notProven(ok);
  // The elbow 0.1 rad further: the tip misses by centimetres.
  const Certificate bad = certify(p, planarMotion(p, 0.3, 0.7, 3.0), test::certifyOn(p, 1));
  EXPECT_EQ(bad.exitCode(), 1);
  EXPECT_EQ(findEntry(bad, "position[tip].x")->status, Status::violated);
  EXPECT_EQ(findEntry(bad, "position[tip].z")->status, Status::violated);
}

TEST(Certify, ControlPointOutsideAPositionLimitIsProvenOnTheCurve) {
  // Joint 2's interior control points at 3.2 rad, beyond its 3.14159 limit, while the curve
  // (a weighted average of the control points) stays inside: the convex hull cannot prove the
  // limit, the span polynomials can (Bernstein bounds with subdivision), and their enclosure
  // contains every sample of the curve.
  ProblemSpec spec = test::dataSpec("planar_reach.yaml");
  spec.constraints.torque_limits.enabled = false;
  spec.constraints.at_instants.clear();
  spec.duration.max = 6.0;
  const Problem p(spec);
  Eigen::MatrixXd cp = p.controlPoints(p.initialGuess());
  cp(1, 3) = cp(1, 4) = 3.2;
  const Eigen::VectorXd x = p.decisionVector(cp, 5.0);  // slow: velocities and accelerations proven
  const BSpline spline = p.spline(x);
  double qmax = -HUGE_VAL;
  for (int k = 0; k <= 1000; ++k) qmax = std::max(qmax, spline.evaluate(k / 1000.0)[1]);
  ASSERT_LT(qmax, 3.14159);
  const Certificate c = certify(p, x, test::certifyOn(p, 1));
  const CertificateEntry* e = findEntry(c, "position[joint2]");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->status, Status::proven) << notProven(c);
  EXPECT_GE(e->enclosure.upper(), qmax);
  EXPECT_LE(e->enclosure.upper(), e->hi);
  EXPECT_GT(e->margin, 0.0);
  EXPECT_EQ(c.exitCode(), 0) << notProven(c);
}

TEST(Certify, ALimitLeftByTheCurveIsViolatedWithAWitness) {
  // A sample of the curve outside a limit is a proof of violation: a control-point column moved
  // 0.05 rad past joint 2's position limit (the curve follows it out), and a swing 1.5x faster
  // than joint 1's velocity limit allows. Each entry names a witness time and value outside.
  ProblemSpec spec = test::dataSpec("planar_reach.yaml");
  spec.constraints.torque_limits.enabled = false;
  spec.constraints.at_instants.clear();
  spec.duration.max = 6.0;
  const Problem p(spec);
  Eigen::MatrixXd cp = p.controlPoints(p.initialGuess());
  const double limit = p.model().upperPositionLimits()[1];
  for (int c = 3; c < cp.cols(); ++c) cp(1, c) = limit + 0.05;  // the free columns
  const Certificate c = certify(p, p.decisionVector(cp, 5.0), test::certifyOn(p, 1));
  const CertificateEntry* e = findEntry(c, "position[joint2]");
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->status, Status::violated);
  EXPECT_GT(e->witness_value, limit);
  EXPECT_GE(e->witness_time, 0.0);
  EXPECT_LE(e->witness_time, 5.0);
  EXPECT_NEAR(p.spline(p.decisionVector(cp, 5.0)).evaluateAtTime(e->witness_time, 5.0)[1],
              e->witness_value, 1e-12);
  EXPECT_EQ(c.exitCode(), 1);

  // Velocity: the same swing in a duration that makes joint 1 peak at 1.5x its limit.
  const Problem q = dataProblem("planar_reach.yaml");
  const double vlim = q.velocityLimits()[0];
  double peak = 0.0;
  const Eigen::VectorXd slow = planarMotion(q, 1.5, 1.5, 3.0);
  for (int k = 0; k <= 2000; ++k) {
    peak = std::max(peak, std::fabs(q.spline(slow).evaluateAtTime(3.0 * k / 2000, 3.0, 1)[0]));
  }
  const double T = 3.0 * peak / (1.5 * vlim);  // velocities scale with 1 / T
  const Certificate cv = certify(q, planarMotion(q, 1.5, 1.5, T), test::certifyOn(q, 1));
  const CertificateEntry* v = findEntry(cv, "velocity[joint1]");
  ASSERT_NE(v, nullptr);
  EXPECT_EQ(v->status, Status::violated);
  EXPECT_GT(std::fabs(v->witness_value), vlim);
}

TEST(Certify, AMotionThatOverflowsIsAVerdictNotAnException) {
  // A control point of 1e300 rad: the dynamics overflow on the intervals it touches. certify
  // returns a certificate (no exception): nothing there is proven, a row is violated by a witness
  // or undecided with a note saying why it could not be evaluated.
  const Problem p = dataProblem("planar_swing.yaml");
  Eigen::MatrixXd cp = p.controlPoints(p.initialGuess());
  cp(0, 3) = 1e300;
  const Eigen::VectorXd x = p.decisionVector(cp, 1.5);
  Certificate c;
  ASSERT_NO_THROW(c = certify(p, x, test::certifyOn(p, 1)));
  EXPECT_EQ(findEntry(c, "position[joint1]")->status, Status::violated);
  int notes = 0, touched = 0;
  for (const auto& e : c.entries) {
    if (e.interval < 0 || e.kind != "torque") continue;
    ++touched;
    EXPECT_NE(e.status, Status::proven) << e.constraint << " interval " << e.interval;
    if (e.status == Status::undecided && e.note.rfind("cannot evaluate", 0) == 0) ++notes;
  }
  EXPECT_GT(touched, 0);
  EXPECT_NE(c.exitCode(), 0);
  EXPECT_GT(notes, 0) << "no entry records why it could not be evaluated";
}

TEST(Certify, VelocityAndAccelerationEnclosuresHoldTheMotion) {
  // Fast and slow versions of one swing: the control-point hulls of q' and q'' contain the
  // sampled derivatives; the slow one is proven, the fast one exceeds 5 rad/s and is not.
  const Problem p = dataProblem("planar_reach.yaml");
  ASSERT_TRUE(std::isfinite(p.accelerationLimits()[0]));
  for (double T : {3.0, 0.6}) {
    SCOPED_TRACE("T = " + std::to_string(T));
    const Eigen::VectorXd x = planarMotion(p, 1.5, 1.5, T);
    const BSpline spline = p.spline(x);
    Eigen::Vector2d vmax = Eigen::Vector2d::Constant(-HUGE_VAL), vmin = -vmax, amax = vmax,
                    amin = vmin;
    for (int k = 0; k <= 2000; ++k) {
      const double t = T * k / 2000;
      const Eigen::VectorXd v = spline.evaluateAtTime(t, T, 1), a = spline.evaluateAtTime(t, T, 2);
      vmax = vmax.cwiseMax(v);
      vmin = vmin.cwiseMin(v);
      amax = amax.cwiseMax(a);
      amin = amin.cwiseMin(a);
    }
    const Certificate c = certify(p, x, test::certifyOn(p, 1));
    bool fast = false;
    for (int j = 0; j < 2; ++j) {
      const std::string name = j == 0 ? "joint1" : "joint2";
      const CertificateEntry* v = findEntry(c, "velocity[" + name + "]");
      const CertificateEntry* a = findEntry(c, "acceleration[" + name + "]");
      ASSERT_NE(v, nullptr);
      ASSERT_NE(a, nullptr);
      EXPECT_EQ(a->kind, "acceleration_limit");
      EXPECT_LE(v->enclosure.lower(), vmin[j]);
      EXPECT_GE(v->enclosure.upper(), vmax[j]);
      EXPECT_LE(a->enclosure.lower(), amin[j]);
      EXPECT_GE(a->enclosure.upper(), amax[j]);
      EXPECT_DOUBLE_EQ(a->hi, 20.0);
      const bool exceeds = std::max(vmax[j], -vmin[j]) > 5.0;
      fast = fast || exceeds;
      if (exceeds) {
        EXPECT_EQ(v->status, Status::violated) << name << ": a sample past the limit is a witness";
      }
      if (v->status == Status::proven) {
        EXPECT_LE(std::max(vmax[j], -vmin[j]), 5.0);
      }
    }
    EXPECT_EQ(fast, T < 1.0) << "the fast swing must exceed the velocity limit, the slow one not";
    if (T > 1.0) {
      EXPECT_EQ(findEntry(c, "velocity[joint1]")->status, Status::proven);
      EXPECT_EQ(findEntry(c, "acceleration[joint1]")->status, Status::proven);
    }
  }
}

TEST(Certify, DurationOutsideItsBoundsIsNotProven) {
  // duration: {min: 0.6, max: 3.0}. T is part of the solution like the control points, whose
  // position bounds are certified; a T outside its bounds is not a solution of the problem.
  ProblemSpec spec = test::dataSpec("planar_reach.yaml");
  spec.constraints.torque_limits.enabled = false;
  spec.constraints.at_instants.clear();
  spec.constraints.joint_limits.velocity = false;
  spec.constraints.joint_limits.acceleration = std::numeric_limits<double>::infinity();
  const Problem p(spec);
  const Eigen::VectorXd slow = planarMotion(p, 0.0, 0.0, 3.0);
  EXPECT_EQ(certify(p, slow, test::certifyOn(p, 1)).exitCode(), 0);
  for (double T : {0.3, 4.0}) {
    const Certificate c = certify(p, planarMotion(p, 0.0, 0.0, T), test::certifyOn(p, 1));
    EXPECT_NE(c.exitCode(), 0) << "T = " << T
                               << " outside [0.6, 3.0] certified: " << certificateSummary(c);
  }
}

}  // namespace
}  // namespace sipline::sip

namespace sipline::sip {
namespace {

TEST(CertificateUnits, ContactEntriesCarryTheirKindsUnits) {
  // The step's certificate at its initial guess: every extra contact's entry carries the unit
  // the traits table gives its kind (the viewer and the plots print it), never none, and the
  // step has the four kinds of a planar contact's position, friction, normal force and CoP.
  const Problem p = Problem::load(test::examplePath("step.yaml"));
  const Certificate c = certify(p, p.initialGuess(), test::certifyOn(p, 2));
  std::map<std::string, std::string> unit_of;
  for (const Row& row : p.rows()) {
    if (rowTraits(row.type).family == RowFamily::extra_contact)
      unit_of[std::string(rowTraits(row.type).name)] = std::string(rowTraits(row.type).unit);
  }
  for (const char* kind :
       {"contact_position", "contact_friction", "contact_normal_force", "contact_cop"}) {
    EXPECT_TRUE(unit_of.count(kind)) << kind;
  }
  int contact_entries = 0;
  for (const CertificateEntry& e : c.entries) {
    const auto it = unit_of.find(e.kind);
    if (it == unit_of.end()) continue;
    ++contact_entries;
    EXPECT_FALSE(e.unit.empty()) << e.constraint;
    EXPECT_EQ(e.unit, it->second) << e.constraint;
  }
  EXPECT_GT(contact_entries, 0);
  EXPECT_EQ(unit_of["contact_position"], "m");
  EXPECT_EQ(unit_of["contact_normal_force"], "N");
}

}  // namespace
}  // namespace sipline::sip
