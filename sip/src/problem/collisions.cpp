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

  // Covering spheres per frame: the URDF's <collision> primitives, then collisions.geometry.
  std::map<int, std::vector<CollisionSphere>> spheres;
  std::map<int, std::string> meshes;  // frames whose URDF geometry has a mesh (skipped)
  std::vector<LinkCollisions> urdf;
  try {
    urdf = readUrdfCollisions(spec_.robot.urdf);
  } catch (const std::invalid_argument& e) {
    fail(spec_.robot.urdf_where, std::string("cannot read the collision geometry: ") + e.what());
  }
  for (const LinkCollisions& lc : urdf) {
    if (!model_->hasFrame(lc.link)) continue;  // the dropped world link of a free base
    const int f = model_->frameIndex(lc.link);
    for (const CollisionPrimitive& p : lc.primitives) {
      if (p.kind == CollisionPrimitive::Kind::mesh) {
        meshes[f] = p.mesh;
        continue;
      }
      try {
        for (const CollisionSphere& s : coverPrimitive(p, c.max_excess)) spheres[f].push_back(s);
      } catch (const std::invalid_argument& e) {
        fail(spec_.robot.urdf_where,
             "link '" + lc.link + "': its <collision> geometry: " + e.what());
      }
    }
  }
  for (const LinkGeometrySpec& g : c.geometry) {
    if (!model_->hasFrame(g.link)) {
      fail(g.where, "unknown link '" + g.link + "' in " + spec_.robot.urdf);
    }
    const int f = model_->frameIndex(g.link);
    if (g.replace) {
      spheres[f].clear();
      meshes.erase(f);
    }
    for (std::size_t i = 0; i < g.sphere_radii.size(); ++i) {
      spheres[f].push_back(CollisionSphere{g.sphere_centres[i], g.sphere_radii[i]});
    }
    for (std::size_t i = 0; i < g.capsule_radii.size(); ++i) {
      try {
        for (const CollisionSphere& s :
             coverCapsule(CollisionCapsule{g.capsule_a[i], g.capsule_b[i], g.capsule_radii[i]},
                          c.max_excess)) {
          spheres[f].push_back(s);
        }
      } catch (const std::invalid_argument& e) {
        fail(g.where, e.what());
      }
    }
  }
  std::map<std::string, const ObstacleSpec*> obstacles;
  for (const ObstacleSpec& o : c.obstacles) {
    if (model_->hasFrame(o.name)) {
      fail(o.where, "obstacle '" + o.name + "' has the name of a link or frame of the robot");
    }
    obstacles[o.name] = &o;
  }
  const auto geometryOf = [&](const std::string& link, const SourceLocation& where) {
    if (!model_->hasFrame(link)) {
      fail(where, "unknown link or obstacle '" + link + "' (links of " + spec_.robot.urdf +
                      ", obstacles of collisions.obstacles)");
    }
    const int f = model_->frameIndex(link);
    if (spheres[f].empty()) {
      const auto m = meshes.find(f);
      fail(where, "link '" + link + "' has no collision geometry" +
                      (m != meshes.end() ? " (its URDF <collision> is the mesh '" + m->second +
                                               "': give spheres or capsules in "
                                               "collisions.geometry)"
                                         : " (no URDF <collision> primitive and none in "
                                           "collisions.geometry)"));
    }
    return f;
  };

  // The pairs: listed, then every other self pair with `self.all`.
  struct Pair {
    int a = -1, b = -1;  // frames; b = -1 for an obstacle
    const ObstacleSpec* obstacle = nullptr;
    double clearance = 0.0;
    SourceLocation where;
    std::string name_a, name_b;
  };
  std::vector<Pair> pairs;
  std::set<std::pair<std::string, std::string>> seen;
  const auto key = [](std::string x, std::string y) {
    if (y < x) std::swap(x, y);
    return std::make_pair(x, y);
  };
  for (const CollisionPairSpec& p : c.pairs) {
    Pair r;
    r.where = p.where;
    r.name_a = p.a;
    r.name_b = p.b;
    r.clearance = std::isnan(p.clearance) ? c.clearance : p.clearance;
    if (obstacles.count(p.a) != 0) {
      fail(p.where_a, "'a' must be a link of the robot; '" + p.a +
                          "' is an obstacle (write the obstacle as 'b')");
    }
    r.a = geometryOf(p.a, p.where_a);
    if (const auto o = obstacles.find(p.b); o != obstacles.end()) {
      r.obstacle = o->second;
    } else {
      r.b = geometryOf(p.b, p.where_b);
      if (r.b == r.a) fail(p.where_b, "a pair of link '" + p.a + "' with itself");
    }
    if (!seen.insert(key(p.a, p.b)).second) {
      fail(p.where, "the pair (" + p.a + ", " + p.b + ") is listed twice");
    }
    pairs.push_back(r);
  }
  if (c.self_all) {
    std::set<std::pair<std::string, std::string>> except;
    for (std::size_t i = 0; i < c.self_except.size(); ++i) {
      const auto& [x, y] = c.self_except[i];
      for (const std::string* n : {&x, &y}) {
        if (!model_->hasFrame(*n)) {
          fail(c.where_except[i], "unknown link '" + *n + "' in " + spec_.robot.urdf);
        }
      }
      except.insert(key(x, y));
    }
    std::vector<int> with;
    for (const auto& [f, s] : spheres) {
      if (!s.empty()) with.push_back(f);
    }
    for (std::size_t i = 0; i < with.size(); ++i) {
      for (std::size_t j = i + 1; j < with.size(); ++j) {
        const Frame& fa = model_->frame(with[i]);
        const Frame& fb = model_->frame(with[j]);
        if (fa.body == fb.body) continue;  // fixed to each other
        if (model_->body(fa.body).parent == fb.body || model_->body(fb.body).parent == fa.body) {
          continue;  // joined by one joint: their coverings meet at the joint
        }
        const auto k = key(fa.name, fb.name);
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

  // One term and row per sphere (pair of spheres) of each pair.
  for (const Pair& p : pairs) {
    std::vector<ClearanceTerm> terms;
    for (const CollisionSphere& sa : spheres[p.a]) {
      ClearanceTerm t;
      t.frame_a = p.a;
      t.centre_a = sa.centre;
      t.radius_a = sa.radius;
      t.clearance = p.clearance;
      t.a = p.name_a;
      t.b = p.name_b;
      if (p.obstacle == nullptr) {
        for (const CollisionSphere& sb : spheres[p.b]) {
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
      const ObstacleSpec& o = *p.obstacle;
      t.point = o.point;
      switch (o.type) {
        case ObstacleType::plane:
          t.kind = ClearanceKind::plane;
          t.direction = o.normal;
          t.distance = sa.radius + p.clearance + kCoveringSlack;
          break;
        case ObstacleType::sphere:
          t.kind = ClearanceKind::obstacle_sphere;
          t.radius_b = o.radius;
          t.distance = sa.radius + o.radius + p.clearance + kCoveringSlack;
          break;
        case ObstacleType::capsule:
          t.kind = ClearanceKind::capsule;
          t.point = o.point;  // the end a
          t.direction = (o.b - o.point).normalized();
          t.half_length = 0.5 * (o.b - o.point).norm();
          t.radius_b = o.radius;
          t.distance = sa.radius + o.radius + p.clearance + kCoveringSlack;
          break;
        case ObstacleType::box:
          // The rotation of rpy in double: its rounding (~1e-16 of the distance) is within the
          // covering slack.
          t.kind = ClearanceKind::box;
          t.rotation = placementFromXyzRpy(o.point, o.rpy).rotation;
          t.half_extents = o.half_extents;
          t.distance = sa.radius + p.clearance + kCoveringSlack;
          break;
      }
      terms.push_back(t);
    }
    const std::string base = "clearance[" + p.name_a + "," + p.name_b + "]";
    for (std::size_t k = 0; k < terms.size(); ++k) {
      const ClearanceTerm& t = terms[k];
      // The fixed start posture (and a fixed end posture) must already be clear.
      const double g = detail::clearanceValue(t, data.frame_placements);
      if (!std::isfinite(g)) {
        fail(p.where, "the clearance of pair (" + p.name_a + ", " + p.name_b + ") is " + num(g) +
                          " at the start posture: the pair's geometry cannot be evaluated "
                          "(a value overflows)");
      }
      if (spec_.boundary.fix_start_posture && !(g >= 0.0)) {
        fail(p.where, "the start posture is already in collision: pair (" + p.name_a + ", " +
                          p.name_b + "), sphere at (" + num(t.centre_a[0]) + ", " +
                          num(t.centre_a[1]) + ", " + num(t.centre_a[2]) + ") of '" + p.name_a +
                          "' (radius " + num(t.radius_a) + "): gap " +
                          num(detail::clearanceGap(t, data.frame_placements)) +
                          " m, below the clearance " + num(p.clearance) +
                          " m (the start posture is fixed: no motion can repair it)");
      }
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
  if (!spec_.boundary.end_posture.empty()) {
    Data<double> end(*model_);
    forwardKinematics(*model_, end, end_);
    updateFramePlacements(*model_, end);
    for (const ClearanceTerm& t : clearance_terms_) {
      const double g = detail::clearanceValue(t, end.frame_placements);
      if (!(g >= 0.0)) {
        const SourceLocation w = spec_.boundary.where_end;
        fail(w, "the end posture is in collision: pair (" + t.a + ", " + t.b + "), gap " +
                    num(detail::clearanceGap(t, end.frame_placements)) +
                    " m, below the clearance " + num(t.clearance) + " m");
      }
    }
  }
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
