// Collision pairs (sip/collisions.hpp, docs/method.md section 8): the `collisions:` section
// resolved into clearance rows, their enclosures against dense samples (double through the
// row pipeline, long double from the frames' kinematics), a motion that cuts through an obstacle
// between the instants of a 10-point grid and the certificate that finds it, and bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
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
  // link2-floor, link2-ball, link1-pole, link2-pole, and the one self pair (base, link2): link1
  // is joined to both by a joint.
  const std::vector<int> rows = clearanceRows(p);
  ASSERT_EQ(static_cast<int>(rows.size()), n2 + n2 + n1 + n2 + n2);
  ASSERT_EQ(p.clearanceTerms().size(), rows.size());
  std::map<std::string, int> per_pair;
  for (const ClearanceTerm& t : p.clearanceTerms()) ++per_pair[t.a + "," + t.b];
  EXPECT_EQ(per_pair["link2,floor"], n2);
  EXPECT_EQ(per_pair["link2,ball"], n2);
  EXPECT_EQ(per_pair["link1,pole"], n1);
  EXPECT_EQ(per_pair["base,link2"], n2);
  EXPECT_EQ(per_pair.count("base,link1") + per_pair.count("link1,link2"), 0u);
  EXPECT_EQ(p.rows()[static_cast<std::size_t>(rows[0])].name, "clearance[link2,floor].0");
  for (const ClearanceTerm& t : p.clearanceTerms()) {
    EXPECT_EQ(t.clearance, t.b == "ball" ? 0.02 : 0.01);
  }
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

  const Certificate c = certify(p, x, certifyOptions(p.spec(), {.threads = 1}));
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
    }
  }
  EXPECT_GT(violated, 0);
  EXPECT_GT(up, 0);
  EXPECT_EQ(c.exitCode(), 1);

  // The post moved 0.3 m out of the arm's plane: every clearance entry proven.
  spec.collisions.obstacles[0].point.y() += 0.3;
  const Problem clear(spec);
  const Certificate cc = certify(clear, x, certifyOptions(clear.spec(), {.threads = 1}));
  int proven = 0;
  for (const CertificateEntry& e : cc.entries) {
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
