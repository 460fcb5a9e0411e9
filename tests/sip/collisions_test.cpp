// Collision pairs (sip/collisions.hpp, docs/method.md section 8): the `collisions:` section
// resolved into clearance rows, their enclosures against dense samples (double through the
// row pipeline, long double from the frames' kinematics), a motion that cuts through an obstacle
// between the instants of a 10-point grid and the certificate that finds it, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ceres/jet.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "rows/clearance.hpp"
#include "sipline/dynamics/collision.hpp"
#include "test_support.hpp"

namespace sipline::sip {
namespace {

using test::kDenseSamples;
using ::testing::HasSubstr;

std::string readData(const std::string& name) {
  std::ifstream in(test::dataPath(name));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The error of resolving problem text (a copy of planar_collide.yaml edited), or "" if none.
std::string errorOf(const std::string& yaml) {
  try {
    const Problem p(parseProblem(yaml, "collide.yaml", SIPLINE_SIP_TEST_DATA));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::vector<int> clearanceRows(const Problem& p) {
  std::vector<int> r;
  for (std::size_t i = 0; i < p.rows().size(); ++i) {
    if (p.rows()[i].type == RowType::clearance) r.push_back(static_cast<int>(i));
  }
  return r;
}

// The tip frame's position at time t of motion x.
Eigen::Vector3d framePosition(const Problem& p, const Eigen::VectorXd& x, const std::string& f,
                              double t) {
  Data<double> d(p.model());
  forwardKinematics(p.model(), d, p.spline(x).evaluateAtTime(t, p.duration(x)));
  updateFramePlacements(p.model(), d);
  return d.frame_placements[static_cast<std::size_t>(p.model().frameIndex(f))].translation;
}

TEST(Collisions, PairsBecomeOneRowPerSphere) {
  const Problem p = test::dataProblem("planar_collide.yaml");
  const auto spheres = [](double length, double r) {
    CollisionCapsule c;
    c.b = Eigen::Vector3d(length, 0.0, 0.0);
    c.radius = r;
    return static_cast<int>(coverCapsule(c, 0.01).size());
  };
  const int n1 = spheres(0.5, 0.04), n2 = spheres(0.45, 0.03);
  // link2-floor, link2-ball, link1-pole, link2-pole, link2-crate and the one self pair (base,
  // link2): link1 is joined to both by a joint.
  const std::vector<int> rows = clearanceRows(p);
  ASSERT_EQ(static_cast<int>(rows.size()), n2 + n2 + n1 + n2 + n2 + n2);
  ASSERT_EQ(p.clearanceTerms().size(), rows.size());
  std::map<std::string, int> per_pair;
  for (const ClearanceTerm& t : p.clearanceTerms()) ++per_pair[t.a + "," + t.b];
  EXPECT_EQ(per_pair["link2,floor"], n2);
  EXPECT_EQ(per_pair["link2,ball"], n2);
  EXPECT_EQ(per_pair["link1,pole"], n1);
  EXPECT_EQ(per_pair["base,link2"], n2);
  EXPECT_EQ(per_pair["link2,crate"], n2);
  EXPECT_EQ(per_pair.count("base,link1") + per_pair.count("link1,link2"), 0u);
  EXPECT_EQ(p.rows()[static_cast<std::size_t>(rows[0])].name, "clearance[link2,floor].0");
  for (const ClearanceTerm& t : p.clearanceTerms()) {
    EXPECT_EQ(t.clearance, t.b == "ball" ? 0.02 : 0.01);
    if (t.b == "pole") {
      EXPECT_EQ(t.kind, ClearanceKind::capsule);
      EXPECT_NEAR(t.half_length, 0.5 * std::sqrt(0.2 * 0.2 + 2.0 * 2.0), 1e-15);
      EXPECT_EQ(t.point, Eigen::Vector3d(-0.9, 0.0, -1.5));  // the end a
    }
    if (t.b == "crate") {
      EXPECT_EQ(t.kind, ClearanceKind::box);
      EXPECT_EQ(t.half_extents, Eigen::Vector3d(0.1, 0.2, 0.08));
      EXPECT_NEAR((t.rotation.transpose() * t.rotation - Eigen::Matrix3d::Identity()).norm(), 0.0,
                  1e-15);
    }
  }
}

// The max of two terms (rows/clearance.hpp, maxTerm) on Taylor models: crossing polynomial and
// non-polynomial functions of t, the max sampled in long double within the enclosure, whose
// lower bound is the better term's; the Interval form likewise.
TEST(Collisions, MaxOfTermsEnclosesTheMaxOnTaylorModels) {
  using TM = TaylorModel<10, RemainderMode::rigorous>;
  const Interval dom(0.2, 0.9);
  const TM x = TM::identity(dom);
  const TM a = x * x - 0.3, b = 0.5 - x, c = sin(3.0 * x) - 0.9;
  const auto fa = [](long double t) { return t * t - 0.3L; };
  const auto fb = [](long double t) { return 0.5L - t; };
  const auto fc = [](long double t) { return std::sin(3.0L * t) - 0.9L; };
  const TM ab = detail::maxTerm(a, b), abc = detail::maxTerm(ab, c), cb = detail::maxTerm(c, b);
  int checks = 0;
  for (int k = 0; k <= 4000; ++k) {
    const double t = 0.2 + 0.7 * k / 4000.0;
    const long double tl = t;
    const long double m2 = std::max(fa(tl), fb(tl)), m3 = std::max(m2, fc(tl));
    const long double m4 = std::max(fc(tl), fb(tl));
    for (const auto& [tm, v] : {std::pair{&ab, m2}, std::pair{&abc, m3}, std::pair{&cb, m4}}) {
      const Interval e = tm->evaluate(t);
      EXPECT_LE(e.lower(), v) << t;
      EXPECT_GE(e.upper(), v) << t;
      ++checks;
    }
  }
  EXPECT_EQ(checks, 3 * 4001);
  // The lower bound is the better term's: a >= -0.26 on the domain, b >= -0.4, so a's
  // polynomial is kept and the max's lower bound is a's.
  const Interval ea = bernsteinBound(a), eb = bernsteinBound(b), e = bernsteinBound(ab);
  EXPECT_GT(ea.lower(), eb.lower());
  EXPECT_EQ(e.lower(), ea.lower());
  EXPECT_EQ(ab.coefficients(), a.coefficients());
  EXPECT_GT(ab.remainder().upper(), a.remainder().upper());  // raised to cover b
  // A term below the other everywhere: the max is the other, unchanged.
  const TM low = b - 2.0;
  const TM top = detail::maxTerm(low, a);
  EXPECT_EQ(top.coefficients(), a.coefficients());
  EXPECT_EQ(top.remainder().lower(), a.remainder().lower());
  EXPECT_EQ(top.remainder().upper(), a.remainder().upper());
  // Intervals.
  const Interval ia = Interval(-1.0, 0.5), ib = Interval(-0.2, 0.1);
  const Interval im = detail::maxTerm(ia, ib);
  EXPECT_EQ(im.lower(), -0.2);
  EXPECT_EQ(im.upper(), 0.5);
  // Plain numbers and Jets: the larger by value, with its derivative.
  EXPECT_EQ(detail::maxTerm(-1.0, 2.0), 2.0);
  ceres::Jet<double, 1> ja(1.0, 0), jb(3.0, 0);
  ja.v[0] = 5.0;
  jb.v[0] = -2.0;
  EXPECT_EQ(detail::maxTerm(ja, jb).v[0], -2.0);
}

// Every dense sample of every row in the enclosure of each interval holding its instant.
void expectContained(const Problem& p, const Eigen::VectorXd& x, const Evaluation& ev) {
  test::Sampler s(p, x);
  const std::vector<int> rows = clearanceRows(p);
  Data<long double> dl(p.model());
  int misses = 0, checks = 0;
  std::ostringstream first;
  for (int k = 0; k < kDenseSamples; ++k) {
    const double t = s.duration * k / (kDenseSamples - 1);
    const auto& ex = s.at(t);
    // Long double: the kinematics of q(t) and the clearance polynomial, independent of the
    // double row pipeline (q(t) itself rounded to double: 1e-12 absorbs it).
    const Eigen::VectorXd q = s.spline.evaluateAtTime(t, s.duration);
    forwardKinematics(p.model(), dl,
                      Eigen::Matrix<long double, Eigen::Dynamic, 1>(q.cast<long double>()));
    updateFramePlacements(p.model(), dl);
    for (int i : test::intervalsAt(p, t, s.duration)) {
      const auto& enc = ev.enclosures[static_cast<std::size_t>(i)];
      for (int r : rows) {
        const auto& term = p.clearanceTerms()[static_cast<std::size_t>(
            p.rows()[static_cast<std::size_t>(r)].clearance)];
        const long double vl = detail::clearanceValue(term, dl.frame_placements);
        const double v = ex.rows[static_cast<std::size_t>(r)];
        const Interval& e = enc[static_cast<std::size_t>(r)];
        checks += 2;
        const bool ok_double = e.lower() <= v && v <= e.upper();
        const bool ok_long = e.lower() - 1e-12L <= vl && vl <= e.upper() + 1e-12L;
        if (!ok_double || !ok_long) {
          if (misses++ < 5) {
            first << "\n  " << p.rows()[static_cast<std::size_t>(r)].name << " at t = " << t << ": "
                  << v << " / " << static_cast<double>(vl) << " outside [" << e.lower() << ", "
                  << e.upper() << "]";
          }
        }
      }
    }
  }
  EXPECT_EQ(misses, 0) << misses << " of " << checks << " samples outside:" << first.str();
}

TEST(Collisions, ClearanceEnclosuresContainDenseSamplesOnRandomMotions) {
  const Problem p = test::dataProblem("planar_collide.yaml");
  for (unsigned seed : {3u, 17u, 29u}) {
    SCOPED_TRACE(seed);
    const Eigen::VectorXd x = test::wobbleMotion(p, 0.8, 1.1, seed);
    for (int order : {5, 10}) {
      EvaluateOptions o;
      o.taylor_order = order;
      expectContained(p, x, evaluate(p, x, o));
    }
    EvaluateOptions o;
    o.method = EvaluationMethod::interval;
    o.interval_depth = 3;
    expectContained(p, x, evaluate(p, x, o));
  }
}

TEST(Collisions, ACutThroughBetweenGridInstantsIsFoundByTheCertificate) {
  // The arm swings up (joint 1 by +2 rad in 1 s); a small post sits on the tip's path midway
  // between two instants of a 10-point grid. At the grid instants every clearance is positive
  // (a grid plan would pass); dense samples and the certificate see link 2 pass through it.
  ProblemSpec spec = test::dataSpec("planar_collide.yaml");
  spec.collisions.pairs.clear();
  spec.collisions.self_all = false;
  spec.collisions.obstacles.clear();
  const double T = 1.0;
  const Eigen::VectorXd x = test::bumpMotion(Problem(spec), {{"joint1", 2.0}}, T);
  const double t_star = 2.5 / 9.0 * T;
  ObstacleSpec post;
  post.name = "post";
  post.type = ObstacleType::sphere;
  post.point = framePosition(Problem(spec), x, "tip", t_star) - Eigen::Vector3d(0.03, 0.0, 0.0);
  post.radius = 0.02;
  spec.collisions.obstacles.push_back(post);
  CollisionPairSpec pair;
  pair.a = "link2";
  pair.b = "post";
  spec.collisions.pairs.push_back(pair);
  spec.collisions.clearance = 0.0;
  const Problem p(spec);
  const std::vector<int> rows = clearanceRows(p);
  ASSERT_FALSE(rows.empty());
  test::Sampler s(p, x);
  for (int k = 0; k < 10; ++k) {
    const auto& ex = s.at(T * k / 9.0);
    for (int r : rows) EXPECT_GT(ex.rows[static_cast<std::size_t>(r)], 0.0) << "instant " << k;
  }
  double worst = HUGE_VAL;
  for (int k = 0; k <= 2000; ++k) {
    const auto& ex = s.at(T * k / 2000.0);
    for (int r : rows) worst = std::min(worst, ex.rows[static_cast<std::size_t>(r)]);
  }
  EXPECT_LT(worst, 0.0);

  const Certificate c = certify(p, x, test::certifyOn(p, 1));
  // The bump is symmetric about T / 2: the arm passes the post on the way up, between instants
  // 2 and 3, and again on the way down, between instants 6 and 7.
  int violated = 0, up = 0;
  for (const CertificateEntry& e : c.entries) {
    if (e.kind != "clearance") continue;
    if (e.status == Status::violated) {
      ++violated;
      EXPECT_LT(e.witness_value, 0.0) << e.constraint;
      const double w = std::min(e.witness_time, T - e.witness_time);
      EXPECT_GT(w, 2.0 / 9.0 * T) << e.constraint << " at " << e.witness_time;
      EXPECT_LT(w, 3.0 / 9.0 * T) << e.constraint << " at " << e.witness_time;
      EXPECT_GE(e.witness_time, e.t0);
      EXPECT_LE(e.witness_time, e.t1);
      up += e.witness_time < T / 2;
      // The penetration: the true gap at the witness, from the sphere's own centre (long
      // double kinematics, independent of clearanceGap), below the clearance (0 here).
      const ClearanceTerm* term = nullptr;
      for (std::size_t r = 0; r < p.rows().size(); ++r) {
        if (p.rows()[r].name == e.constraint) {
          term = &p.clearanceTerms()[static_cast<std::size_t>(p.rows()[r].clearance)];
        }
      }
      ASSERT_NE(term, nullptr);
      Data<long double> dl(p.model());
      forwardKinematics(p.model(), dl,
                        Eigen::Matrix<long double, Eigen::Dynamic, 1>(
                            p.spline(x).evaluateAtTime(e.witness_time, T).cast<long double>()));
      updateFramePlacements(p.model(), dl);
      const auto& pose = dl.frame_placements[static_cast<std::size_t>(term->frame_a)];
      const Eigen::Matrix<long double, 3, 1> centre =
          pose.translation + pose.rotation * term->centre_a.cast<long double>();
      const long double gap =
          (centre - post.point.cast<long double>()).norm() - term->radius_a - post.radius;
      EXPECT_NEAR(e.witness_gap, static_cast<double>(gap), 1e-12);
      EXPECT_LT(e.witness_gap, 0.0);
      EXPECT_EQ(e.witness_clearance, 0.0);
    } else {
      EXPECT_TRUE(std::isnan(e.witness_gap));
    }
  }
  EXPECT_GT(violated, 0);
  EXPECT_GT(up, 0);
  EXPECT_EQ(c.exitCode(), 1);

  // The post moved 0.3 m out of the arm's plane: every clearance entry proven.
  spec.collisions.obstacles[0].point.y() += 0.3;
  const Problem clear(spec);
  const Certificate cc = certify(clear, x, test::certifyOn(clear, 1));
  int proven = 0;
  for (const CertificateEntry& e : cc.entries) {
    if (e.kind != "clearance") continue;
    EXPECT_EQ(e.status, Status::proven) << e.constraint << " interval " << e.interval;
    proven += e.status == Status::proven;
  }
  EXPECT_GT(proven, 0);
}

// The planar arm swinging up (joint 1 by +2 rad in 1 s, as above) past one obstacle `o` paired
// with link 2 at clearance 0: the problem and the certificate of that motion.
struct SwingPast {
  ProblemSpec spec;
  Eigen::VectorXd x;
  Eigen::Vector3d tip;  // the tip's position at t_star = 2.5 / 9 s
  SwingPast() : spec(test::dataSpec("planar_collide.yaml")) {
    spec.collisions.pairs.clear();
    spec.collisions.self_all = false;
    spec.collisions.obstacles.clear();
    spec.collisions.clearance = 0.0;
    x = test::bumpMotion(Problem(spec), {{"joint1", 2.0}}, 1.0);
    tip = framePosition(Problem(spec), x, "tip", 2.5 / 9.0);
  }
  Problem with(const ObstacleSpec& o) {
    ProblemSpec s = spec;
    s.collisions.obstacles.push_back(o);
    CollisionPairSpec pair;
    pair.a = "link2";
    pair.b = o.name;
    s.collisions.pairs.push_back(pair);
    return Problem(s);
  }
};

// The least true gap (clearanceGap) of the problem's clearance terms over dense samples of x.
double leastGap(const Problem& p, const Eigen::VectorXd& x) {
  Data<double> d(p.model());
  double least = HUGE_VAL;
  for (int k = 0; k <= 2000; ++k) {
    forwardKinematics(p.model(), d,
                      p.spline(x).evaluateAtTime(p.duration(x) * k / 2000.0, p.duration(x)));
    updateFramePlacements(p.model(), d);
    for (const ClearanceTerm& t : p.clearanceTerms()) {
      least = std::min(least, detail::clearanceGap(t, d.frame_placements));
    }
  }
  return least;
}

TEST(Collisions, ABoxEdgeBesideThePathIsProvenClearFaceByFace) {
  // A tall box turned 45 degrees about z, its vertical edge 0.1 m beside the tip's path (out of
  // the arm's plane): in front of the edge the two faces' separations cross (each 0.1 / sqrt(2)
  // = 0.071 m there, falling to 0 for one face 0.1 m along the path), so no single face is
  // positive over a whole interval near the edge; the max row is proven where one face is.
  SwingPast s;
  const double a = 0.05;
  ObstacleSpec box;
  box.name = "edge";
  box.type = ObstacleType::box;
  box.point = s.tip + Eigen::Vector3d(0.0, 0.1 + a * std::sqrt(2.0), 0.0);
  box.half_extents = Eigen::Vector3d(a, a, 0.4);
  box.rpy = Eigen::Vector3d(0.0, 0.0, std::numbers::pi / 4);
  const Problem p = s.with(box);
  const double gap = leastGap(p, s.x);
  EXPECT_GT(gap, 0.0);
  EXPECT_LT(gap, 0.08);  // the spheres (radius <= 0.04) pass within 0.1 m of the edge
  const Certificate c = certify(p, s.x, test::certifyOn(p, 1));
  int proven = 0, bisected = 0;
  for (const CertificateEntry& e : c.entries) {
    if (e.kind != "clearance") continue;
    EXPECT_EQ(e.status, Status::proven) << e.constraint << " interval " << e.interval;
    proven += e.status == Status::proven;
    bisected += e.depth > 0;
  }
  EXPECT_GT(proven, 0);
  EXPECT_GT(bisected, 0);
  // Proven entries whose interval sees the largest face change between samples: the max row
  // proved what no single face row would have.
  int switching = 0;
  Data<double> d(p.model());
  for (const CertificateEntry& e : c.entries) {
    if (e.kind != "clearance" || e.status != Status::proven) continue;
    const Row* row = nullptr;
    for (const Row& r : p.rows()) {
      if (r.name == e.constraint) row = &r;
    }
    ASSERT_NE(row, nullptr);
    const ClearanceTerm& t = p.clearanceTerms()[static_cast<std::size_t>(row->clearance)];
    std::set<int> faces;
    for (int k = 0; k <= 200; ++k) {
      const double time = e.t0 + (e.t1 - e.t0) * k / 200.0;
      forwardKinematics(p.model(), d, p.spline(s.x).evaluateAtTime(time, 1.0));
      updateFramePlacements(p.model(), d);
      const Eigen::Vector3d xi =
          t.rotation.transpose() *
          (detail::pointInRoot(d.frame_placements[static_cast<std::size_t>(t.frame_a)],
                               t.centre_a) -
           t.point);
      int best = 0;
      double top = -HUGE_VAL;
      for (int f = 0; f < 6; ++f) {
        const double v = (f % 2 == 0 ? xi[f / 2] : -xi[f / 2]) - t.half_extents[f / 2];
        if (v > top) {
          top = v;
          best = f;
        }
      }
      faces.insert(best);
    }
    switching += faces.size() > 1;
  }
  EXPECT_GT(switching, 0);
  // The box moved onto the path: between grid instants (as the post above), violated.
  box.point = s.tip;
  box.half_extents = Eigen::Vector3d(0.03, 0.03, 0.03);
  const Problem hit = s.with(box);
  EXPECT_LT(leastGap(hit, s.x), -0.03);
  const Certificate ch = certify(hit, s.x, test::certifyOn(hit, 1));
  int violated = 0;
  double deepest = HUGE_VAL;
  for (const CertificateEntry& e : ch.entries) {
    if (e.kind != "clearance" || e.status != Status::violated) continue;
    ++violated;
    EXPECT_LT(e.witness_value, 0.0) << e.constraint;
    EXPECT_GE(e.witness_time, e.t0);
    EXPECT_LE(e.witness_time, e.t1);
    deepest = std::min(deepest, e.witness_gap);
  }
  EXPECT_GT(violated, 0);
  EXPECT_EQ(ch.exitCode(), 1);
  // The deepest witness (65 samples per interval) as deep as dense samples, within 1 cm.
  EXPECT_LT(deepest, 0.0);
  EXPECT_NEAR(deepest, leastGap(hit, s.x), 0.01);
}

TEST(Collisions, ACapsulesEndCapsProveAPathPastItsEnd) {
  // A short rod along y whose line crosses the tip's path but whose near end stays 0.1 m out of
  // the arm's plane: the distance to the line alone is negative where the arm crosses it (that
  // bound would report a violation that is not there); with the end cap terms, proven.
  SwingPast s;
  ObstacleSpec rod;
  rod.name = "rod";
  rod.type = ObstacleType::capsule;
  rod.point = s.tip + Eigen::Vector3d(0.0, 0.1, 0.0);
  rod.b = s.tip + Eigen::Vector3d(0.0, 0.4, 0.0);
  rod.radius = 0.02;
  const Problem p = s.with(rod);
  const double gap = leastGap(p, s.x);
  EXPECT_GT(gap, 0.02);
  EXPECT_LT(gap, 0.1);
  // The radial term alone, sampled: negative.
  test::Sampler sm(p, s.x);
  double radial = HUGE_VAL;
  Data<double> d(p.model());
  for (int k = 0; k <= 2000; ++k) {
    const double t = k / 2000.0;
    forwardKinematics(p.model(), d, p.spline(s.x).evaluateAtTime(t, 1.0));
    updateFramePlacements(p.model(), d);
    for (const ClearanceTerm& term : p.clearanceTerms()) {
      const Eigen::Vector3d w =
          detail::pointInRoot(d.frame_placements[static_cast<std::size_t>(term.frame_a)],
                              term.centre_a) -
          term.point;
      const double tau = term.direction.dot(w);
      radial = std::min(radial, w.squaredNorm() - tau * tau - term.distance * term.distance);
    }
  }
  EXPECT_LT(radial, 0.0);
  const Certificate c = certify(p, s.x, test::certifyOn(p, 1));
  int proven = 0;
  for (const CertificateEntry& e : c.entries) {
    if (e.kind != "clearance") continue;
    EXPECT_EQ(e.status, Status::proven) << e.constraint << " interval " << e.interval;
    proven += e.status == Status::proven;
  }
  EXPECT_GT(proven, 0);
}

TEST(Collisions, UrdfCollisionPrimitivesBecomeTheLinksCoverings) {
  // tests/dynamics/data/collision_arm.urdf: a box on the base, a cylinder and a sphere on the
  // upper arm, a box and a mesh on the hand, nothing on the tip. Each link's rows are its
  // primitives' coverings (coverPrimitive), in the link's frame; the mesh is skipped.
  const std::string urdf =
      std::string(SIPLINE_SIP_TEST_DATA) + "/../../dynamics/data/collision_arm.urdf";
  const std::string text =
      "robot: {urdf: " + urdf +
      ", root: base}\n"
      "collisions:\n"
      "  obstacles: [{name: floor, type: plane, point: [0, 0, -0.01], normal: [0, 0, 1]}]\n"
      "  pairs: [{a: upper, b: floor}, {a: hand, b: floor}]\n"
      "  self: {all: true}\n";
  const Problem p(parseProblem(text, "urdf_collide.yaml", SIPLINE_SIP_TEST_DATA));
  std::map<std::string, std::vector<CollisionSphere>> cover;
  for (const LinkCollisions& lc : readUrdfCollisions(urdf)) {
    for (const CollisionPrimitive& prim : lc.primitives) {
      if (prim.kind == CollisionPrimitive::Kind::mesh) continue;
      for (const CollisionSphere& sp : coverPrimitive(prim)) cover[lc.link].push_back(sp);
    }
  }
  std::map<std::string, std::vector<const ClearanceTerm*>> terms;
  for (const ClearanceTerm& t : p.clearanceTerms()) terms[t.a + "," + t.b].push_back(&t);
  ASSERT_EQ(terms.size(), 3u);  // upper-floor, hand-floor and the one self pair base-hand
  ASSERT_EQ(terms["upper,floor"].size(), cover["upper"].size());
  ASSERT_EQ(terms["hand,floor"].size(), cover["hand"].size());
  ASSERT_EQ(terms["base,hand"].size(), cover["base"].size() * cover["hand"].size());
  for (std::size_t k = 0; k < cover["upper"].size(); ++k) {
    const ClearanceTerm& t = *terms["upper,floor"][k];
    EXPECT_EQ(t.kind, ClearanceKind::plane);
    EXPECT_EQ(t.frame_a, p.model().frameIndex("upper"));
    EXPECT_EQ(t.centre_a, cover["upper"][k].centre);
    EXPECT_EQ(t.radius_a, cover["upper"][k].radius);
  }
  EXPECT_THAT(
      errorOf("robot: {urdf: " + urdf +
              ", root: base}\n"
              "collisions:\n"
              "  obstacles: [{name: ball, type: sphere, centre: [1, 0, 0], radius: 0.1}]\n"
              "  pairs: [{a: tip, b: ball}]\n"),
      AllOf(HasSubstr("collisions.pairs[0].a"), HasSubstr("'tip' has no collision geometry")));
}

TEST(Collisions, BadInputNamesTheKeyAndThePair) {
  const std::string base = readData("planar_collide.yaml");
  EXPECT_EQ(errorOf(base), "");
  EXPECT_THAT(errorOf(replaced(base, "{a: link1, b: pole}", "{a: link9, b: pole}")),
              AllOf(HasSubstr("collide.yaml:"), HasSubstr("collisions.pairs[2].a"),
                    HasSubstr("unknown link or obstacle 'link9'")));
  EXPECT_THAT(errorOf(replaced(base, "{a: link1, b: pole}", "{a: link1, b: wall}")),
              AllOf(HasSubstr("collisions.pairs[2].b"), HasSubstr("'wall'")));
  EXPECT_THAT(errorOf(replaced(base, "clearance: 0.02}", "clearance: -0.02}")),
              AllOf(HasSubstr("collisions.pairs[1].clearance"), HasSubstr("outside")));
  EXPECT_THAT(
      errorOf(replaced(base, "a: [0.05, 0, 0], b: [0.5, 0, 0]", "a: [0.5, 0, 0], b: [0.5, 0, 0]")),
      AllOf(HasSubstr("collisions.geometry[2].capsules[0].b"), HasSubstr("degenerate capsule")));
  EXPECT_THAT(errorOf(replaced(base, "b: [-0.9, 0.2, 0.5]", "b: [-0.9, 0.0, -1.5]")),
              AllOf(HasSubstr("collisions.obstacles[2].b"), HasSubstr("degenerate capsule")));
  EXPECT_THAT(errorOf(replaced(base, "radius: 0.08", "radius: -0.08")),
              AllOf(HasSubstr("collisions.geometry[0].spheres[0].radius"), HasSubstr("> 0")));
  EXPECT_THAT(errorOf(replaced(base, "normal: [0, 0, 1]", "normal: [0, 0, 0]")),
              AllOf(HasSubstr("collisions.obstacles[0].normal"), HasSubstr("zero")));
  EXPECT_THAT(errorOf(replaced(base, "type: plane,", "type: plane, radius: 1,")),
              AllOf(HasSubstr("collisions.obstacles[0].radius"), HasSubstr("unknown key")));
  EXPECT_THAT(errorOf(replaced(base, "type: plane,", "type: cube,")),
              AllOf(HasSubstr("collisions.obstacles[0].type"), HasSubstr("unknown value 'cube'")));
  EXPECT_THAT(
      errorOf(replaced(base, "half_extents: [0.1, 0.2, 0.08]", "half_extents: [0.1, 0, 0.08]")),
      AllOf(HasSubstr("collisions.obstacles[3].half_extents"), HasSubstr("degenerate box"),
            HasSubstr("component 1")));
  EXPECT_THAT(
      errorOf(replaced(base, "half_extents: [0.1, 0.2, 0.08]", "half_extents: [-0.1, 0.2, 0.08]")),
      AllOf(HasSubstr("collisions.obstacles[3].half_extents"), HasSubstr("negative half-extent")));
  EXPECT_THAT(errorOf(replaced(base, "half_extents: [0.1, 0.2, 0.08]", "half_extents: [0.1, 0.2]")),
              AllOf(HasSubstr("collisions.obstacles[3].half_extents"), HasSubstr("3 numbers")));
  EXPECT_THAT(errorOf(replaced(base, "centre: [0.75, 0.05, -0.55]", "centre: [.inf, 0.05, -0.55]")),
              AllOf(HasSubstr("collisions.obstacles[3].centre"), HasSubstr("finite")));
  EXPECT_THAT(errorOf(replaced(base, "rpy: [0.2, 0.3, 0.4]}", "rpy: [0.2, 0.3, 0.4], radius: 1}")),
              AllOf(HasSubstr("collisions.obstacles[3].radius"), HasSubstr("unknown key")));
  EXPECT_THAT(errorOf(replaced(base, "half_extents: [0.1, 0.2, 0.08], ", "")),
              AllOf(HasSubstr("collide.yaml:"), HasSubstr("collisions.obstacles[3].half_extents"),
                    HasSubstr("missing required key")));
  EXPECT_THAT(errorOf(replaced(base, "centre: [0, 0, -0.05], ", "")),
              AllOf(HasSubstr("collisions.geometry[0].spheres[0].centre"),
                    HasSubstr("missing required key")));
  // The start posture (the tip near (0.40, 0, -1.03)) inside a box.
  EXPECT_THAT(errorOf(replaced(base, "centre: [0.75, 0.05, -0.55]", "centre: [0.4, 0.0, -1.0]")),
              AllOf(HasSubstr("collisions.pairs[4]"),
                    HasSubstr("start posture is already in collision: pair (link2, crate)")));
  EXPECT_THAT(errorOf(replaced(base, "{name: ball,", "{name: link1,")),
              AllOf(HasSubstr("collisions.obstacles[1].name"), HasSubstr("name of a link")));
  EXPECT_THAT(
      errorOf(replaced(base, "{a: link1, b: pole}", "{a: tip, b: pole}")),
      AllOf(HasSubstr("collisions.pairs[2].a"), HasSubstr("'tip' has no collision geometry")));
  EXPECT_THAT(errorOf(replaced(base, "{a: link1, b: pole}", "{a: pole, b: link1}")),
              AllOf(HasSubstr("collisions.pairs[2].a"), HasSubstr("is an obstacle")));
  EXPECT_THAT(errorOf(replaced(base, "{a: link1, b: pole}", "{a: link2, b: ball}")),
              HasSubstr("listed twice"));
  EXPECT_THAT(errorOf(replaced(base, "- link: link1", "- link: link7")),
              AllOf(HasSubstr("collisions.geometry[1].link"), HasSubstr("unknown link 'link7'")));
  EXPECT_THAT(errorOf(replaced(base, "all: true", "all: true\n    except: [[base, link9]]")),
              AllOf(HasSubstr("collisions.self.except[0]"), HasSubstr("unknown link 'link9'")));
  EXPECT_THAT(errorOf(replaced(base, "max_excess: 0.01", "max_excess: 0")),
              AllOf(HasSubstr("collisions.max_excess"), HasSubstr("outside")));
  // The start posture (joint 1 at -1.2: the tip near (0.40, 0, -1.03)) inside the ball.
  EXPECT_THAT(errorOf(replaced(base, "centre: [-0.6, 0.1, -0.7], radius: 0.1",
                               "centre: [0.40, 0.0, -1.0], radius: 0.1")),
              AllOf(HasSubstr("collisions.pairs[1]"),
                    HasSubstr("start posture is already in collision: pair (link2, ball)"),
                    HasSubstr("gap")));
  // A pole across link 1 at the start.
  EXPECT_THAT(errorOf(replaced(base, "a: [-0.9, 0.0, -1.5], b: [-0.9, 0.2, 0.5], radius: 0.05",
                               "a: [0.11, 1.0, -0.28], b: [0.11, -1.0, -0.28], radius: 0.005")),
              HasSubstr("start posture is already in collision: pair (link1, pole)"));
}

}  // namespace
}  // namespace sipline::sip
