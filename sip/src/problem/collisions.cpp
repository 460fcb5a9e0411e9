// Problem::addCollisionRows: the `collisions:` section resolved against the robot into clearance
// terms and rows (docs/method.md, section 8), with the fixed start (and end) posture checked
// clear before any planning.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "problem/collision_output.hpp"
#include "rows/clearance.hpp"
#include "sipline/dynamics/collision.hpp"
#include "sipline/sip/problem.hpp"
#include "util/number_text.hpp"

namespace sipline::sip {

const char* toString(ClearanceKind k) {
  switch (k) {
    case ClearanceKind::spheres:
      return "spheres";
    case ClearanceKind::obstacle_sphere:
      return "obstacle_sphere";
    case ClearanceKind::plane:
      return "plane";
    case ClearanceKind::capsule:
      return "capsule";
    case ClearanceKind::box:
      return "box";
  }
  detail::badEnumerator("toString(ClearanceKind)");
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double x) { return detail::numberText(x); }

[[noreturn]] void failAt(const SourceLocation& where, const std::string& what) {
  throw std::invalid_argument(where.describe() + ": " + what);
}

// Covering spheres per frame: the URDF's <collision> primitives, then collisions.geometry.
struct Coverings {
  std::map<int, std::vector<CollisionSphere>> spheres;
  std::map<int, std::string> meshes;  // frames whose URDF geometry has a mesh (skipped)
};

void addUrdfCoverings(const Model& model, const ProblemSpec& spec, Coverings& cov) {
  std::vector<LinkCollisions> urdf;
  try {
    urdf = readUrdfCollisions(spec.robot.urdf);
  } catch (const std::invalid_argument& e) {
    failAt(spec.robot.urdf_where, std::string("cannot read the collision geometry: ") + e.what());
  }
  for (const LinkCollisions& lc : urdf) {
    if (!model.hasFrame(lc.link)) continue;  // the dropped world link of a free base
    const int f = model.frameIndex(lc.link);
    for (const CollisionPrimitive& p : lc.primitives) {
      if (p.kind == CollisionPrimitive::Kind::mesh) {
        cov.meshes[f] = p.mesh;
        continue;
      }
      try {
        for (const CollisionSphere& s : coverPrimitive(p, spec.collisions.max_excess))
          cov.spheres[f].push_back(s);
      } catch (const std::invalid_argument& e) {
        failAt(spec.robot.urdf_where,
               "link '" + lc.link + "': its <collision> geometry: " + e.what());
      }
    }
  }
}

void addDeclaredCoverings(const Model& model, const ProblemSpec& spec, Coverings& cov) {
  const CollisionsSpec& c = spec.collisions;
  for (const LinkGeometrySpec& g : c.geometry) {
    if (!model.hasFrame(g.link))
      failAt(g.where, "unknown link '" + g.link + "' in " + spec.robot.urdf);
    const int f = model.frameIndex(g.link);
    if (g.replace) {
      cov.spheres[f].clear();
      cov.meshes.erase(f);
    }
    for (std::size_t i = 0; i < g.sphere_radii.size(); ++i) {
      cov.spheres[f].push_back(CollisionSphere{g.sphere_centres[i], g.sphere_radii[i]});
    }
    for (std::size_t i = 0; i < g.capsule_radii.size(); ++i) {
      try {
        for (const CollisionSphere& s :
             coverCapsule(CollisionCapsule{g.capsule_a[i], g.capsule_b[i], g.capsule_radii[i]},
                          c.max_excess)) {
          cov.spheres[f].push_back(s);
        }
      } catch (const std::invalid_argument& e) {
        failAt(g.where, e.what());
      }
    }
  }
}

// A pair of the section: two frames, or a frame and an obstacle (b = -1).
struct Pair {
  int a = -1, b = -1;
  const ObstacleSpec* obstacle = nullptr;
  double clearance = 0.0;
  SourceLocation where;
  std::string name_a, name_b;
};

using PairKey = std::pair<std::string, std::string>;
PairKey pairKey(std::string x, std::string y) {
  if (y < x) std::swap(x, y);
  return std::make_pair(x, y);
}

// The pairs listed in collisions.pairs, each name resolved (a frame with covering spheres, or an
// obstacle as `b`); `seen` receives their keys.
std::vector<Pair> listedPairs(const Model& model, const ProblemSpec& spec, const Coverings& cov,
                              std::set<PairKey>& seen) {
  const CollisionsSpec& c = spec.collisions;
  std::map<std::string, const ObstacleSpec*> obstacles;
  for (const ObstacleSpec& o : c.obstacles) {
    if (model.hasFrame(o.name)) {
      failAt(o.where, "obstacle '" + o.name + "' has the name of a link or frame of the robot");
    }
    obstacles[o.name] = &o;
  }
  const auto geometryOf = [&](const std::string& link, const SourceLocation& where) {
    if (!model.hasFrame(link)) {
      failAt(where, "unknown link or obstacle '" + link + "' (links of " + spec.robot.urdf +
                        ", obstacles of collisions.obstacles)");
    }
    const int f = model.frameIndex(link);
    if (const auto s = cov.spheres.find(f); s == cov.spheres.end() || s->second.empty()) {
      const auto m = cov.meshes.find(f);
      failAt(where,
             "link '" + link + "' has no collision geometry" +
                 (m != cov.meshes.end() ? " (its URDF <collision> is the mesh '" + m->second +
                                              "': give spheres or capsules in "
                                              "collisions.geometry)"
                                        : " (no URDF <collision> primitive and none in "
                                          "collisions.geometry)"));
    }
    return f;
  };
  std::vector<Pair> pairs;
  for (const CollisionPairSpec& p : c.pairs) {
    Pair r;
    r.where = p.where;
    r.name_a = p.a;
    r.name_b = p.b;
    r.clearance = std::isnan(p.clearance) ? c.clearance : p.clearance;
    if (obstacles.count(p.a) != 0) {
      failAt(p.where_a, "'a' must be a link of the robot; '" + p.a +
                            "' is an obstacle (write the obstacle as 'b')");
    }
    r.a = geometryOf(p.a, p.where_a);
    if (const auto o = obstacles.find(p.b); o != obstacles.end()) {
      r.obstacle = o->second;
    } else {
      r.b = geometryOf(p.b, p.where_b);
      if (r.b == r.a) failAt(p.where_b, "a pair of link '" + p.a + "' with itself");
    }
    if (!seen.insert(pairKey(p.a, p.b)).second) {
      failAt(p.where, "the pair (" + p.a + ", " + p.b + ") is listed twice");
    }
    pairs.push_back(r);
  }
  return pairs;
}

// `self.all`: every pair of frames with covering spheres on bodies neither fixed to each other
// nor joined by one joint, not excepted and not listed (`seen`), in frame order.
void addSelfPairs(const Model& model, const ProblemSpec& spec, const Coverings& cov,
                  std::set<PairKey>& seen, std::vector<Pair>& pairs) {
  const CollisionsSpec& c = spec.collisions;
  std::set<PairKey> except;
  for (std::size_t i = 0; i < c.self_except.size(); ++i) {
    const auto& [x, y] = c.self_except[i];
    for (const std::string* n : {&x, &y}) {
      if (!model.hasFrame(*n))
        failAt(c.where_except[i], "unknown link '" + *n + "' in " + spec.robot.urdf);
    }
    except.insert(pairKey(x, y));
  }
  std::vector<int> with;
  for (const auto& [f, s] : cov.spheres) {
    if (!s.empty()) with.push_back(f);
  }
  for (std::size_t i = 0; i < with.size(); ++i) {
    for (std::size_t j = i + 1; j < with.size(); ++j) {
      const Frame& fa = model.frame(with[i]);
      const Frame& fb = model.frame(with[j]);
      if (fa.body == fb.body) continue;  // fixed to each other
      if (model.body(fa.body).parent == fb.body || model.body(fb.body).parent == fa.body) {
        continue;  // joined by one joint: their coverings meet at the joint
      }
      const auto k = pairKey(fa.name, fb.name);
      if (except.count(k) != 0 || seen.count(k) != 0) continue;
      seen.insert(k);
      Pair r;
      r.a = with[i];
      r.b = with[j];
      r.name_a = fa.name;
      r.name_b = fb.name;
      r.clearance = std::isnan(c.self_clearance) ? c.clearance : c.self_clearance;
      r.where = c.where;
      r.where.key = "collisions.self";
      pairs.push_back(r);
    }
  }
}

// A sphere of the robot against an obstacle: the term's kind, geometry and distance.
void setObstacle(ClearanceTerm& t, const ObstacleSpec& o, double radius_a, double clearance) {
  t.point = o.point;
  switch (o.type) {
    case ObstacleType::plane:
      t.kind = ClearanceKind::plane;
      t.direction = o.normal;
      t.distance = radius_a + clearance + kCoveringSlack;
      break;
    case ObstacleType::sphere:
      t.kind = ClearanceKind::obstacle_sphere;
      t.radius_b = o.radius;
      t.distance = radius_a + o.radius + clearance + kCoveringSlack;
      break;
    case ObstacleType::capsule:
      t.kind = ClearanceKind::capsule;
      t.point = o.point;  // the end a
      t.direction = (o.b - o.point).normalized();
      t.half_length = 0.5 * (o.b - o.point).norm();
      t.radius_b = o.radius;
      t.distance = radius_a + o.radius + clearance + kCoveringSlack;
      break;
    case ObstacleType::box:
      // The rotation of rpy in double: its rounding (~1e-16 of the distance) is within the
      // covering slack.
      t.kind = ClearanceKind::box;
      t.rotation = placementFromXyzRpy(o.point, o.rpy).rotation;
      t.half_extents = o.half_extents;
      t.distance = radius_a + clearance + kCoveringSlack;
      break;
  }
}

// One term per sphere (pair of spheres) of a pair, in the order of its rows (docs/method.md 8).
std::vector<ClearanceTerm> pairTerms(const Pair& p, const Coverings& cov) {
  std::vector<ClearanceTerm> terms;
  for (const CollisionSphere& sa : cov.spheres.at(p.a)) {
    ClearanceTerm t;
    t.frame_a = p.a;
    t.centre_a = sa.centre;
    t.radius_a = sa.radius;
    t.clearance = p.clearance;
    t.a = p.name_a;
    t.b = p.name_b;
    if (p.obstacle == nullptr) {
      for (const CollisionSphere& sb : cov.spheres.at(p.b)) {
        ClearanceTerm u = t;
        u.kind = ClearanceKind::spheres;
        u.frame_b = p.b;
        u.centre_b = sb.centre;
        u.radius_b = sb.radius;
        u.distance = sa.radius + sb.radius + p.clearance + kCoveringSlack;
        terms.push_back(u);
      }
      continue;
    }
    setObstacle(t, *p.obstacle, sa.radius, p.clearance);
    terms.push_back(t);
  }
  return terms;
}

// The fixed start posture (and a fixed end posture) must already be clear.
void checkStartClear(const ClearanceTerm& t, const Pair& p, const Data<double>& data,
                     bool start_fixed) {
  const double g = detail::clearanceValue(t, data.frame_placements);
  if (!std::isfinite(g)) {
    failAt(p.where, "the clearance of pair (" + p.name_a + ", " + p.name_b + ") is " + num(g) +
                        " at the start posture: the pair's geometry cannot be evaluated "
                        "(a value overflows)");
  }
  if (start_fixed && !(g >= 0.0)) {
    failAt(p.where, "the start posture is already in collision: pair (" + p.name_a + ", " +
                        p.name_b + "), sphere at (" + num(t.centre_a[0]) + ", " +
                        num(t.centre_a[1]) + ", " + num(t.centre_a[2]) + ") of '" + p.name_a +
                        "' (radius " + num(t.radius_a) + "): gap " +
                        num(detail::clearanceGap(t, data.frame_placements)) +
                        " m, below the clearance " + num(p.clearance) +
                        " m (the start posture is fixed: no motion can repair it)");
  }
}

void checkEndClear(const Model& model, const ProblemSpec& spec, const Eigen::VectorXd& end_q,
                   const std::vector<ClearanceTerm>& terms) {
  if (spec.boundary.end_posture.empty()) return;
  Data<double> end(model);
  forwardKinematics(model, end, end_q);
  updateFramePlacements(model, end);
  for (const ClearanceTerm& t : terms) {
    const double g = detail::clearanceValue(t, end.frame_placements);
    if (!(g >= 0.0)) {
      failAt(spec.boundary.where_end, "the end posture is in collision: pair (" + t.a + ", " + t.b +
                                          "), gap " +
                                          num(detail::clearanceGap(t, end.frame_placements)) +
                                          " m, below the clearance " + num(t.clearance) + " m");
    }
  }
}

}  // namespace

void Problem::addCollisionRows(const Data<double>& data) {
  const CollisionsSpec& c = spec_.collisions;
  if (c.pairs.empty() && !c.self_all) {
    // No pair uses the geometry, but its names are checked all the same (a typo is an error
    // now, not once a pair is added).
    for (const LinkGeometrySpec& g : c.geometry) {
      if (!model_->hasFrame(g.link))
        fail(g.where, "unknown link '" + g.link + "' in " + spec_.robot.urdf);
    }
    return;
  }
  Coverings cov;
  addUrdfCoverings(*model_, spec_, cov);
  addDeclaredCoverings(*model_, spec_, cov);
  std::set<PairKey> seen;
  std::vector<Pair> pairs = listedPairs(*model_, spec_, cov, seen);
  if (c.self_all) addSelfPairs(*model_, spec_, cov, seen, pairs);
  for (const Pair& p : pairs) {
    const std::vector<ClearanceTerm> terms = pairTerms(p, cov);
    const std::string base = "clearance[" + p.name_a + "," + p.name_b + "]";
    for (std::size_t k = 0; k < terms.size(); ++k) {
      const ClearanceTerm& t = terms[k];
      checkStartClear(t, p, data, spec_.boundary.fix_start_posture);
      const double scale = t.kind == ClearanceKind::plane || t.kind == ClearanceKind::box
                               ? 1.0 / std::max(t.distance, 0.05)
                               : 1.0 / (std::max(t.distance, 0.05) * std::max(t.distance, 0.05));
      Row row{.type = RowType::clearance,
              .name = terms.size() == 1 ? base : base + "." + std::to_string(k),
              .lo = 0.0,
              .hi = kInf,
              .scale = scale,
              .frame = t.frame_a,
              .clearance = static_cast<int>(clearance_terms_.size())};
      clearance_terms_.push_back(t);
      rows_.push_back(row);
      addRowFrame(t.frame_a);
      if (t.frame_b >= 0) addRowFrame(t.frame_b);
    }
  }
  // A fixed end posture other than the start: clear as well.
  checkEndClear(*model_, spec_, end_, clearance_terms_);
}

}  // namespace sipline::sip

namespace sipline::sip::detail {

std::vector<CoveringSphere> coveringSpheres(const Problem& problem) {
  std::vector<CoveringSphere> out;
  std::map<std::string, int> per_link;
  const auto add = [&](int frame, const Eigen::Vector3d& centre, double radius) {
    for (const CoveringSphere& s : out) {
      if (s.frame == frame && s.centre == centre && s.radius == radius) return;
    }
    CoveringSphere s;
    s.link = problem.model().frame(frame).name;
    s.name = s.link + "." + std::to_string(per_link[s.link]++);
    s.frame = frame;
    s.centre = centre;
    s.radius = radius;
    out.push_back(s);
  };
  for (const ClearanceTerm& t : problem.clearanceTerms()) {
    add(t.frame_a, t.centre_a, t.radius_a);
    if (t.kind == ClearanceKind::spheres) add(t.frame_b, t.centre_b, t.radius_b);
  }
  return out;
}

std::vector<CollisionPair> collisionPairs(const Problem& problem) {
  std::vector<CollisionPair> out;
  for (std::size_t r = 0; r < problem.rows().size(); ++r) {
    const Row& row = problem.rows()[r];
    if (rowTraits(row.type).family != RowFamily::clearance) continue;
    const ClearanceTerm& t = problem.clearanceTerms()[static_cast<std::size_t>(row.clearance)];
    if (out.empty() || out.back().a != t.a || out.back().b != t.b) {
      out.push_back(CollisionPair{t.a, t.b, t.clearance, {}});
    }
    out.back().rows.push_back(static_cast<int>(r));
  }
  return out;
}

}  // namespace sipline::sip::detail
