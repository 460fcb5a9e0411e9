// Collision geometry (collision.hpp): the URDF's <collision> primitives as urdfdom reads them,
// and the covering property of their sphere coverings checked in long double on dense samples
// of each primitive (inside, on the surface, at the box's corners and the worst points between
// two spheres of a capsule's covering), plus the bad input.

#include "sipline/dynamics/collision.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;
using Vec3L = Eigen::Matrix<long double, 3, 1>;
using Mat3L = Eigen::Matrix<long double, 3, 3>;

template <class F>
void expectInvalid(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception thrown";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const std::string& p : parts) {
      EXPECT_NE(what.find(p), std::string::npos) << "message '" << what << "' lacks '" << p << "'";
    }
  }
}

// The point of the primitive with local coordinates `local` (in the primitive's own axes), in the
// link frame, in long double.
Vec3L toLink(const CollisionPrimitive& p, const Vec3L& local) {
  const Mat3L r = p.origin.rotation.cast<long double>();
  return r * local + p.origin.translation.cast<long double>();
}

// Dense samples of a primitive, in its own axes: uniform inside, uniform on the surface, and the
// extreme points (box corners, cylinder rims).
std::vector<Vec3L> samplePrimitive(const CollisionPrimitive& p, unsigned seed, int count) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<long double> u(-1.0L, 1.0L);
  std::vector<Vec3L> pts;
  const auto unit = [&] {
    Vec3L v;
    do {
      v = Vec3L(u(rng), u(rng), u(rng));
    } while (v.norm() > 1.0L || v.norm() < 1e-3L);
    return v;
  };
  switch (p.kind) {
    case CollisionPrimitive::Kind::sphere: {
      const long double r = p.radius;
      for (int i = 0; i < count; ++i) {
        const Vec3L v = unit();
        pts.push_back(r * v);             // inside
        pts.push_back(r * v / v.norm());  // on the surface
      }
      break;
    }
    case CollisionPrimitive::Kind::cylinder: {
      const long double r = p.radius, h = 0.5L * p.length;
      for (int i = 0; i < count; ++i) {
        const long double a = 3.14159265358979323846L * u(rng);
        const long double rho = r * std::sqrt(std::abs(u(rng)));
        pts.push_back(Vec3L(rho * std::cos(a), rho * std::sin(a), h * u(rng)));
        pts.push_back(Vec3L(r * std::cos(a), r * std::sin(a), h * (i % 2 == 0 ? 1 : -1)));  // rims
        pts.push_back(Vec3L(r * std::cos(a), r * std::sin(a), h * u(rng)));  // mantle
      }
      break;
    }
    case CollisionPrimitive::Kind::box: {
      const Vec3L e = (0.5L * p.size.cast<long double>());
      for (int c = 0; c < 8; ++c) {
        pts.push_back(Vec3L(c & 1 ? e(0) : -e(0), c & 2 ? e(1) : -e(1), c & 4 ? e(2) : -e(2)));
      }
      for (int i = 0; i < count; ++i) {
        Vec3L v(e(0) * u(rng), e(1) * u(rng), e(2) * u(rng));
        pts.push_back(v);
        v(i % 3) = (u(rng) < 0 ? -1 : 1) * e(i % 3);  // on a face
        pts.push_back(v);
      }
      break;
    }
    case CollisionPrimitive::Kind::mesh:
      break;
  }
  return pts;
}

// The largest of min_k (|x - c_k| - R_k) over the points: <= 0 when every point is covered.
long double worstUncovered(const std::vector<Vec3L>& points,
                           const std::vector<CollisionSphere>& spheres) {
  long double worst = -INFINITY;
  for (const Vec3L& x : points) {
    long double best = INFINITY;
    for (const CollisionSphere& s : spheres) {
      best = std::min(
          best, (x - s.centre.cast<long double>()).norm() - static_cast<long double>(s.radius));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

TEST(Collision, ReadsTheUrdfPrimitivesPerLink) {
  const std::vector<LinkCollisions> links = readUrdfCollisions(dataPath("collision_arm.urdf"));
  ASSERT_EQ(links.size(), 3u);  // "tip" has none; name order
  EXPECT_EQ(links[0].link, "base");
  EXPECT_EQ(links[1].link, "hand");
  EXPECT_EQ(links[2].link, "upper");
  ASSERT_EQ(links[0].primitives.size(), 1u);
  const CollisionPrimitive& box = links[0].primitives[0];
  EXPECT_EQ(box.kind, CollisionPrimitive::Kind::box);
  EXPECT_EQ(box.name, "base_box");
  EXPECT_EQ(box.size, Eigen::Vector3d(0.3, 0.2, 0.1));
  EXPECT_EQ(box.origin.translation, Eigen::Vector3d(0.0, 0.0, 0.05));
  EXPECT_NEAR(box.origin.rotation(0, 0), std::cos(0.3), 1e-15);
  EXPECT_NEAR(box.origin.rotation(1, 0), std::sin(0.3), 1e-15);
  ASSERT_EQ(links[1].primitives.size(), 2u);
  EXPECT_EQ(links[1].primitives[1].kind, CollisionPrimitive::Kind::mesh);
  EXPECT_EQ(links[1].primitives[1].mesh, "package://collision_arm/hand.stl");
  ASSERT_EQ(links[2].primitives.size(), 2u);
  EXPECT_EQ(links[2].primitives[0].kind, CollisionPrimitive::Kind::cylinder);
  EXPECT_EQ(links[2].primitives[0].radius, 0.05);
  EXPECT_EQ(links[2].primitives[0].length, 0.4);
  EXPECT_EQ(links[2].primitives[1].kind, CollisionPrimitive::Kind::sphere);
  EXPECT_EQ(links[2].primitives[1].radius, 0.06);
  // The same file as an XML string.
  EXPECT_EQ(readUrdfCollisions(R"(<robot name="r"><link name="a"><collision>
      <geometry><sphere radius="0.5"/></geometry></collision></link></robot>)")[0]
                .primitives[0]
                .radius,
            0.5);
}

TEST(Collision, CoveringsContainDenseSamplesOfEveryPrimitive) {
  const std::vector<LinkCollisions> links = readUrdfCollisions(dataPath("collision_arm.urdf"));
  int checked = 0;
  for (const LinkCollisions& lc : links) {
    for (const CollisionPrimitive& p : lc.primitives) {
      if (p.kind == CollisionPrimitive::Kind::mesh) continue;
      for (const double excess : {0.002, 0.01, 0.05}) {
        const std::vector<CollisionSphere> spheres = coverPrimitive(p, excess);
        std::vector<Vec3L> pts;
        for (const Vec3L& local : samplePrimitive(p, 7u + static_cast<unsigned>(checked), 4000)) {
          pts.push_back(toLink(p, local));
        }
        EXPECT_LE(worstUncovered(pts, spheres), 0.0L) << lc.link << " excess " << excess;
        // Not covering by a wild excess: every radius within the capsule's radius + excess.
        const CollisionCapsule cap = coverByCapsule(p);
        for (const CollisionSphere& s : spheres) {
          EXPECT_GE(s.radius, cap.radius);
          EXPECT_LE(s.radius, cap.radius + excess + 2 * kCoveringSlack);
        }
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 4 * 3);
}

TEST(Collision, CapsuleCoveringContainsTheWorstPointsBetweenSpheres) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    CollisionCapsule cap;
    cap.a = Eigen::Vector3d(u(rng), u(rng), u(rng));
    cap.b = cap.a + 0.8 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    cap.radius = 0.005 + 0.1 * std::abs(u(rng));
    const double excess = 0.001 + 0.02 * std::abs(u(rng));
    const std::vector<CollisionSphere> spheres = coverCapsule(cap, excess);
    ASSERT_GE(spheres.size(), 2u);
    const Vec3L a = cap.a.cast<long double>(), b = cap.b.cast<long double>();
    const Vec3L axis = (b - a) / (b - a).norm();
    Vec3L n1 = axis.unitOrthogonal(), n2 = axis.cross(n1);
    std::vector<Vec3L> pts;
    const long double r = cap.radius;
    const int gaps = static_cast<int>(spheres.size()) - 1;
    for (int k = 0; k < gaps; ++k) {
      // Midway between two centres, on the surface: the farthest point from both.
      const Vec3L mid = a + (b - a) * ((k + 0.5L) / gaps);
      for (int j = 0; j < 16; ++j) {
        const long double ang = 2.0L * 3.14159265358979323846L * j / 16.0L;
        pts.push_back(mid + r * (std::cos(ang) * n1 + std::sin(ang) * n2));
      }
    }
    // The end caps.
    pts.push_back(a - r * axis);
    pts.push_back(b + r * axis);
    EXPECT_LE(worstUncovered(pts, spheres), 0.0L) << "trial " << trial;
    // The samples reach the covering's boundary: spheres 0.1 % smaller leave some uncovered.
    std::vector<CollisionSphere> smaller = spheres;
    for (CollisionSphere& s : smaller) s.radius *= 0.999;
    EXPECT_GT(worstUncovered(pts, smaller), 0.0L) << "trial " << trial;
    // One sphere fewer (same spacing rule) would not cover: the count is the least.
    if (gaps >= 2) {
      const long double s = (b - a).norm() / (gaps - 1);
      EXPECT_GT(std::sqrt(r * r + s * s / 4.0L), r + excess) << "trial " << trial;
    }
  }
  // A segment of length 0 is one sphere.
  CollisionCapsule point;
  point.a = point.b = Eigen::Vector3d(0.1, 0.2, 0.3);
  point.radius = 0.04;
  const std::vector<CollisionSphere> one = coverCapsule(point);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].centre, point.a);
  EXPECT_GE(one[0].radius, 0.04);
}

TEST(Collision, BoxCapsuleRunsAlongTheLongestEdge) {
  CollisionPrimitive box;
  box.kind = CollisionPrimitive::Kind::box;
  box.size = Eigen::Vector3d(0.1, 0.6, 0.2);
  box.origin.translation = Eigen::Vector3d(1.0, 2.0, 3.0);
  const CollisionCapsule cap = coverByCapsule(box);
  EXPECT_EQ(cap.a, Eigen::Vector3d(1.0, 1.7, 3.0));
  EXPECT_EQ(cap.b, Eigen::Vector3d(1.0, 2.3, 3.0));
  EXPECT_GE(cap.radius, std::sqrt(0.05 * 0.05 + 0.1 * 0.1));
  EXPECT_LE(cap.radius, std::sqrt(0.05 * 0.05 + 0.1 * 0.1) + 1e-15);
}

TEST(Collision, BadInputIsRefusedWithTheLink) {
  expectInvalid(
      [] {
        readUrdfCollisions(R"(<robot name="r"><link name="arm"><collision>
          <geometry><sphere radius="-0.1"/></geometry></collision></link></robot>)");
      },
      {"<URDF string>", "arm", "radius"});
  expectInvalid(
      [] {
        readUrdfCollisions(R"(<robot name="r"><link name="arm"><collision>
          <geometry><cylinder radius="0.1" length="0"/></geometry></collision></link></robot>)");
      },
      {"arm", "length"});
  expectInvalid([] { readUrdfCollisions(dataPath("no_such_file.urdf")); },
                {"readUrdfCollisions", "no_such_file.urdf", "cannot open"});
  expectInvalid([] { readUrdfCollisions(dataPath("malformed.urdf")); },
                {"readUrdfCollisions", "malformed.urdf"});
  const std::vector<LinkCollisions> links = readUrdfCollisions(dataPath("collision_arm.urdf"));
  expectInvalid([&] { coverPrimitive(links[1].primitives[1]); }, {"mesh", "hand.stl"});
  CollisionCapsule cap;
  cap.b = Eigen::Vector3d(0.0, 0.0, 1.0);
  cap.radius = 0.0;
  expectInvalid([&] { coverCapsule(cap); }, {"radius"});
  cap.radius = 0.1;
  expectInvalid([&] { coverCapsule(cap, -0.01); }, {"max_excess"});
  expectInvalid([&] { coverCapsule(cap, NAN); }, {"max_excess"});
  cap.b = Eigen::Vector3d(0.0, 0.0, 1000.0);
  expectInvalid([&] { coverCapsule(cap, 1e-9); }, {"10000 spheres"});
  cap.b = Eigen::Vector3d(0.0, NAN, 1.0);
  expectInvalid([&] { coverCapsule(cap); }, {"non-finite"});
}

}  // namespace
}  // namespace sipline
