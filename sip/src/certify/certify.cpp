// Rigorous certification of a solution (see certify.hpp).
#include "sipline/sip/certify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

#include "certify/certify_interval.hpp"
#include "certify/offset_box.hpp"
#include "rows/rows.hpp"
#include "rows/span_inputs.hpp"
#include "sipline/bspline.hpp"
#include "taylor_dispatch.hpp"
#include "util/hash.hpp"
#include "util/parallel.hpp"

namespace sipline::sip {

using detail::BoxResult;

const char* toString(Status s) {
  switch (s) {
    case Status::proven:
      return "proven";
    case Status::violated:
      return "violated";
    case Status::undecided:
      return "undecided";
  }
  return "undecided";  // not an enumerator (the switch names every one: -Werror=switch)
}

namespace {

// Samples of a violated clearance entry's interval searched for its deepest point.
constexpr int kClearanceWitnessSamples = 64;

// A violated clearance entry: its witness moved to the least of the row's values at the
// certifier's witness and kClearanceWitnessSamples + 1 even samples of the interval (still a
// value below 0: a witness), with the true gap of the pair's surfaces there.
void deepestClearanceWitness(const Problem& p, const BSpline& spline, double duration,
                             const ClearanceTerm& term, CertificateEntry* e) {
  Data<double> d(p.model());
  const auto at = [&](double t) {
    forwardKinematics(p.model(), d, spline.evaluateAtTime(t, duration));
    updateFramePlacements(p.model(), d);
    return detail::clearanceValue(term, d.frame_placements);
  };
  double best_t = e->witness_time, best = e->witness_value;
  for (int k = 0; k <= kClearanceWitnessSamples; ++k) {
    const double t = e->t0 + (e->t1 - e->t0) * k / kClearanceWitnessSamples;
    const double v = at(t);
    if (v < best) {
      best = v;
      best_t = t;
    }
  }
  at(best_t);
  e->witness_time = best_t;
  e->witness_value = best;
  e->witness_gap = detail::clearanceGap(term, d.frame_placements);
  e->witness_clearance = term.clearance;
}

// The unit of a joint's position (d = 0), velocity (1) or acceleration (2).
std::string jointUnit(JointType type, int d) {
  const std::string base = type == JointType::prismatic ? "m" : "rad";
  return d == 0 ? base : (d == 1 ? base + "/s" : base + "/s^2");
}

// The entry of row `row` on interval i ([t0, t1]) from its verdict.
CertificateEntry entryOf(const Problem& p, const Row& row, int i, double t0, double t1,
                         const BoxResult& b) {
  CertificateEntry e;
  e.constraint = row.name;
  e.kind = toString(row.type);
  e.unit = detail::rowUnit(p, row);
  e.interval = i;
  e.t0 = t0;
  e.t1 = t1;
  e.enclosure = b.enclosure;
  e.lo = row.lo;
  e.hi = row.hi;
  e.margin = b.margin;
  e.status = b.status;
  e.witness_time = b.witness_time;
  e.witness_value = b.witness_value;
  e.depth = std::max(0, b.depth);
  e.note = b.note;
  return e;
}

// `row_of` (optional) receives each entry's row index.
void certifyRows(const Problem& p, const Eigen::VectorXd& x, const CertifyOptions& options,
                 Certificate* cert, std::vector<int>* row_of = nullptr) {
  const BSpline spline = p.spline(x);
  const auto contact_spline = detail::contactSplineOf(p, x);
  const double duration = p.duration(x);
  const int ni = p.numIntervals(), nr = static_cast<int>(p.rows().size());
  std::vector<std::vector<BoxResult>> results(static_cast<std::size_t>(ni));
  detail::withTaylorOrder(options.taylor_order, [&]<int N>() {
    detail::parallelFor(ni, options.threads, [&](int i) {
      const ScopedElementaryBackend backend(options.elementary);  // per worker thread
      auto& res = results[static_cast<std::size_t>(i)];
      res.assign(static_cast<std::size_t>(nr), BoxResult{Interval(0.0),
                                                         std::numeric_limits<double>::infinity(),
                                                         Status::proven,
                                                         0,
                                                         0,
                                                         -1,
                                                         {}});
      try {
        detail::certifyInterval<N>(p, spline, detail::get(contact_spline), duration, i,
                                   options.max_depth, &res);
      } catch (const std::exception& error) {
        // The evaluation itself failed on this interval (non-finite values: an overflowing
        // motion): no row is proven there, and the reason is recorded.
        for (auto& r : res) {
          if (r.status == Status::violated) continue;
          r.status = Status::undecided;
          r.note = std::string("cannot evaluate: ") + error.what();
        }
      }
    });
  });
  for (int i = 0; i < ni; ++i) {
    const auto [ua, ub] = p.intervalParameter(i);
    for (int r = 0; r < nr; ++r) {
      if (!p.rowActive(r, i)) continue;  // an extra contact's row outside its phase
      const Row& row = p.rows()[static_cast<std::size_t>(r)];
      CertificateEntry e =
          entryOf(p, row, i, ua * duration, ub * duration,
                  results[static_cast<std::size_t>(i)][static_cast<std::size_t>(r)]);
      if (rowTraits(row.type).family == RowFamily::clearance && e.status == Status::violated) {
        deepestClearanceWitness(p, spline, duration,
                                p.clearanceTerms()[static_cast<std::size_t>(row.clearance)], &e);
      }
      cert->entries.push_back(e);
      if (row_of != nullptr) row_of->push_back(r);
    }
  }
}

// The corners' verdicts of the dependent entries (those of rows that depend on the uncertain
// parameters), merged into the nominal model's certificate entry by entry.
class CornerMerge {
 public:
  explicit CornerMerge(Certificate* cert) : cert_(cert), seen_(cert->entries.size(), false) {}

  // Entry k's verdict at one corner: `name` the corner, `witness_name` where a witness is.
  void merge(std::size_t k, const CertificateEntry& a, const std::string& name,
             const std::string& witness_name) {
    CertificateEntry& e = cert_->entries[k];
    if (!seen_[k]) {  // the corners replace the nominal model's verdict
      seen_[k] = true;
      e = a;
      e.corner = a.status == Status::violated ? witness_name : name;
      return;
    }
    e.enclosure = hull(e.enclosure, a.enclosure);
    e.depth = std::max(e.depth, a.depth);
    if (a.margin < e.margin) {
      e.margin = a.margin;
      if (e.status != Status::violated) e.corner = name;
    }
    if (a.status == Status::violated && e.status != Status::violated) {
      e.status = Status::violated;
      e.witness_time = a.witness_time;
      e.witness_value = a.witness_value;
      e.note = a.note;
      e.corner = witness_name;
    } else if (a.status == Status::undecided && e.status == Status::proven) {
      e.status = Status::undecided;
      e.note = a.note;
    }
  }

 private:
  Certificate* cert_;
  std::vector<bool> seen_;
};

// A payload's offset box: the rows are quadratic in the offset. At each corner of the other
// (affine) parameters, every dependent row is proven over the whole offset box. The number of
// corners certified.
int mergeOffsetBoxCorners(const Problem& p, const Eigen::VectorXd& x, const CertifyOptions& options,
                          const std::vector<int>& row_of, const std::vector<std::size_t>& dependent,
                          Certificate* cert) {
  CornerMerge corners(cert);
  const auto& u = p.uncertainParameters();
  std::vector<std::size_t> ranged;
  for (std::size_t j = 0; j < u.size(); ++j)
    if (u[j].offset_axis < 0 && u[j].lo < u[j].hi) ranged.push_back(j);
  const double duration = p.duration(x);
  for (int c = 0; c < (1 << ranged.size()); ++c) {
    std::vector<double> values;
    for (const auto& v : u) values.push_back(v.offset_axis < 0 ? v.lo : v.nominal);
    for (std::size_t b = 0; b < ranged.size(); ++b)
      values[ranged[b]] = (c >> b) & 1 ? u[ranged[b]].hi : u[ranged[b]].lo;
    std::string name;
    for (std::size_t j = 0; j < u.size(); ++j) {
      if (u[j].offset_axis >= 0) continue;
      std::ostringstream s;
      s.precision(6);
      s << (name.empty() ? "" : ", ") << u[j].name << '=' << values[j];
      name += s.str();
    }
    std::vector<std::vector<detail::BoxResult>> results;
    std::vector<std::vector<std::string>> where;
    detail::certifyOnOffsetBox(p, x, options, values, &results, &where);
    for (const std::size_t k : dependent) {
      const auto r = static_cast<std::size_t>(row_of[k]);
      const auto i = static_cast<std::size_t>(cert->entries[k].interval);
      const auto [ua, ub] = p.intervalParameter(static_cast<int>(i));
      const CertificateEntry a =
          entryOf(p, p.rows()[r], static_cast<int>(i), ua * duration, ub * duration, results[i][r]);
      const std::string offset = where[i][r];
      corners.merge(k, a, name, offset.empty() ? name : name + ", " + offset);
    }
  }
  return 1 << ranged.size();
}

// Every row at each corner of the box (Problem::atCorner), the dependent entries merged. The
// number of corners certified.
int mergeModelCorners(const Problem& p, const Eigen::VectorXd& x, const CertifyOptions& options,
                      const std::vector<std::size_t>& dependent, Certificate* cert) {
  CornerMerge corners(cert);
  const std::size_t count = cert->entries.size();
  for (int c = 0; c < p.numCorners(); ++c) {
    Certificate at;
    std::vector<int> rows_at;
    certifyRows(p.atCorner(c), x, options, &at, &rows_at);
    if (at.entries.size() != count) {
      throw std::logic_error("certify: corner " + p.cornerName(c) + " has " +
                             std::to_string(at.entries.size()) + " entries, the nominal model " +
                             std::to_string(count));
    }
    const std::string name = p.cornerName(c);
    for (const std::size_t k : dependent) corners.merge(k, at.entries[k], name, name);
  }
  return p.numCorners();
}

// A friction cone certified at the box's corners: its enclosure is the corners' hull. Its lower
// end bounds the row over the box where the entry is proven (the cone's convexity, method.md
// section 9); its upper end does not (the quadratic can exceed its corners' values inside). It is
// proven only beside a proven normal-force entry of its contact and interval with a bound >= 0.
void settleFrictionCones(const Problem& p, const std::vector<int>& row_of,
                         const std::vector<std::size_t>& dependent, Certificate* cert) {
  const bool ranged = cert->corners > 1 || detail::hasOffsetBox(p);
  for (const std::size_t k : dependent) {
    const Row& row = p.rows()[static_cast<std::size_t>(row_of[k])];
    if (ranged && rowTraits(row.type).uncertain == UncertainPolicy::cone_corners)
      cert->entries[k].one_sided = "lower";
  }
  for (const std::size_t k : dependent) {
    CertificateEntry& e = cert->entries[k];
    const Row& row = p.rows()[static_cast<std::size_t>(row_of[k])];
    if (rowTraits(row.type).uncertain != UncertainPolicy::cone_corners ||
        e.status != Status::proven)
      continue;
    bool normal_proven = false;
    for (const std::size_t n : dependent) {
      const Row& other = p.rows()[static_cast<std::size_t>(row_of[n])];
      if (rowTraits(other.type).normal_force && other.contact == row.contact &&
          cert->entries[n].interval == e.interval)
        normal_proven = cert->entries[n].status == Status::proven && other.lo >= 0.0;
    }
    if (!normal_proven) {
      e.status = Status::undecided;
      e.note =
          "the friction cone at the corners proves the parameter box only where Fz >= 0 is "
          "proven, and the normal force is not proven on this interval";
    }
  }
}

// The rows at every corner of the uncertain parameters' box. A row that does not depend on them
// is the nominal model's entry; one that does is proven when proven at every corner (its
// enclosure the hull, its margin the least, `corner` the corner of that margin), violated when
// some corner has a witness (that corner's), else undecided. The root contact's friction cone
// mu^2 Fz^2 >= |F_t|^2 is a convex set of the parameters only where Fz >= 0, so a friction entry
// is proven only beside a proven normal-force entry of its interval (min_normal_force >= 0).
void certifyRowsRobust(const Problem& p, const Eigen::VectorXd& x, const CertifyOptions& options,
                       Certificate* cert) {
  std::vector<int> row_of;
  certifyRows(p, x, options, cert, &row_of);  // the nominal model: every row
  std::vector<std::size_t> dependent;
  for (std::size_t k = 0; k < cert->entries.size(); ++k) {
    const Row& row = p.rows()[static_cast<std::size_t>(row_of[k])];
    if (Problem::dependsOnParameters(row.type)) dependent.push_back(k);
  }
  cert->corners = detail::hasOffsetBox(p)
                      ? mergeOffsetBoxCorners(p, x, options, row_of, dependent, cert)
                      : mergeModelCorners(p, x, options, dependent, cert);
  settleFrictionCones(p, row_of, dependent, cert);
  cert->parameters = p.uncertainParameters();
}

// The d-th time derivative of joint j's trajectory within [lo, hi] for all t (d = 0 position,
// 1 velocity, 2 acceleration). `hull` encloses it (the derivative spline's control points:
// the convex hull); when the hull is not inside, each span's exact polynomial is bounded
// rigorously (span models, Bernstein coefficients with up to `max_depth` subdivisions, at most
// kMaxCurveDepth), and a double sample outside the bounds is a witness of violation. Undecided
// only when neither proof nor witness is found.
constexpr int kMaxCurveDepth = 10;
constexpr int kWitnessSamples = 64;

// With multiplier c and offset o, the curve is c q_j^(d) + o (a mimic joint's, o = 0 for d > 0).
void curveVerdict(const BSpline& spline, double duration, int j, int d, const Interval& hull_enc,
                  int max_depth, CertificateEntry* e, double c = 1.0, double o = 0.0) {
  e->enclosure = hull_enc;
  e->margin = std::min(e->hi - hull_enc.upper(), hull_enc.lower() - e->lo);
  if (hull_enc.lower() >= e->lo && hull_enc.upper() <= e->hi) {
    e->status = Status::proven;
    return;
  }
  bool proven = true, witness = false;
  std::optional<Interval> enc;
  double margin = std::numeric_limits<double>::infinity();
  const int depth_cap = std::min(max_depth, kMaxCurveDepth);
  for (int span = 0; span < spline.numSpans(); ++span) {
    const SpanBasis<10, RemainderMode::rigorous> basis(spline, span, duration);
    auto tm = basis.combine(d, spline.controlPoints(), j);
    if (c != 1.0 || o != 0.0) {
      tm *= c;
      tm += o;
    }
    Interval b = bernsteinBound(tm, 0);
    int depth = 0;
    while (!(b.lower() >= e->lo && b.upper() <= e->hi) && depth < depth_cap) {
      b = bernsteinBound(tm, ++depth);
    }
    enc = enc ? hull(*enc, b) : b;
    e->depth = std::max(e->depth, depth);
    margin = std::min(margin, std::min(e->hi - b.upper(), b.lower() - e->lo));
    if (b.lower() >= e->lo && b.upper() <= e->hi) continue;
    proven = false;
    const auto [ta, tb] = spline.spanTimeInterval(span, duration);
    for (int k = 0; k <= kWitnessSamples && !witness; ++k) {
      const double t = ta + (tb - ta) * k / kWitnessSamples;
      const double v = c * spline.evaluateAtTime(std::min(t, duration), duration, d)[j] + o;
      if (v < e->lo || v > e->hi || !std::isfinite(v)) {
        witness = true;
        e->witness_time = t;
        e->witness_value = v;
      }
    }
  }
  e->enclosure = *enc;
  e->margin = margin;
  e->status = proven ? Status::proven : (witness ? Status::violated : Status::undecided);
}

void certifyDuration(const Problem& p, double duration, Certificate* cert) {
  CertificateEntry e;
  e.constraint = "duration";
  e.kind = "duration";
  e.unit = "s";
  e.enclosure = Interval(duration);
  e.lo = p.minDuration();
  e.hi = p.maxDuration();
  e.t1 = duration;
  e.margin = std::min(e.hi - duration, duration - e.lo);
  // Exact comparisons: the duration is a number, not a range.
  e.status = duration >= e.lo && duration <= e.hi ? Status::proven : Status::violated;
  if (e.status == Status::violated) e.witness_value = duration;
  cert->entries.push_back(e);
}

// The image c x + o of an interval x = range (an affine map: the hull of its ends' images). An
// end whose image is exact in double (the product's fma residual and the sum's TwoSum error both
// 0) stays a point; any other end is mapped in interval arithmetic. Interval arithmetic alone
// moves exact ends outward too: with c < 0 a hull end at 0 maps to -0, one step above which is
// the smallest subnormal, past a bound 0, so a follower at its limit was undecided.
Interval affineImage(double c, const Interval& range, double o) {
  const auto end = [&](double v) {
    const double prod = c * v, rest = std::fma(c, v, -prod);
    const double sum = prod + o, back = sum - prod;
    const double error = (prod - (sum - back)) + (o - back);
    // The fma residual is the product's exact error only where that error is representable: a
    // product far above the subnormal range, or an exact zero factor.
    const bool product_exact = rest == 0.0 && (c == 0.0 || v == 0.0 || std::fabs(prod) >= 0x1p-960);
    if (std::isfinite(sum) && product_exact && error == 0.0) return Interval(sum);
    return Interval(c) * Interval(v) + Interval(o);
  };
  return hull(end(range.lower()), end(range.upper()));
}

// The joints' trajectories of a solution as the limits see them: the control points of the
// spline and of its derivative splines (interval arithmetic: their convex hull encloses the
// derivative), and the entries of the curves' limits (curveVerdict).
class JointCurves {
 public:
  JointCurves(const Problem& p, const Eigen::VectorXd& x, int max_depth, Certificate* cert)
      : p_(p),
        cp_(p.controlPoints(x)),
        spline_(p.spline(x)),
        duration_(p.duration(x)),
        max_depth_(max_depth),
        cert_(cert) {}

  // The hull of coordinate j's control points (it encloses the position).
  Interval positionHull(int j) const {
    return Interval(cp_.row(j).minCoeff(), cp_.row(j).maxCoeff());
  }

  // The control points of coordinate j's first derivative spline (0 where the knot gap is empty).
  std::vector<Interval> velocityPoints(int j) const {
    std::vector<Interval> q1;
    for (int i = 0; i + 1 < p_.numControlPoints(); ++i) {
      const double gap = u()[i + k()] - u()[i + 1];
      q1.push_back(gap > 0.0
                       ? coef(i, k() - 1, 1) * (Interval(cp_(j, i + 1)) - Interval(cp_(j, i))) /
                             Interval(duration_)
                       : Interval(0.0));
    }
    return q1;
  }

  // The hull of the second derivative spline's control points, from the first's q1 (none when
  // no knot gap is positive).
  std::optional<Interval> accelerationHull(const std::vector<Interval>& q1) const {
    std::optional<Interval> enc;
    for (int i = 0; i + 2 < p_.numControlPoints(); ++i) {
      const double gap = u()[i + k()] - u()[i + 2];
      if (!(gap > 0.0)) continue;
      const Interval a = coef(i, k() - 2, 2) *
                         (q1[static_cast<std::size_t>(i + 1)] - q1[static_cast<std::size_t>(i)]) /
                         Interval(duration_);
      enc = enc ? hull(*enc, a) : a;
    }
    return enc;
  }

  // The entry "c q_j^(d) + o in [l, h] for all t" of the curve's enclosure hull_enc.
  void add(const std::string& name, const std::string& kind, const std::string& unit, int j, int d,
           const Interval& hull_enc, double l, double h, double c = 1.0, double o = 0.0) const {
    CertificateEntry e;
    e.constraint = name;
    e.kind = kind;
    e.unit = unit;
    e.lo = l;
    e.hi = h;
    e.t1 = duration_;
    curveVerdict(spline_, duration_, j, d, hull_enc, max_depth_, &e, c, o);
    cert_->entries.push_back(e);
  }

 private:
  const Eigen::VectorXd& u() const { return p_.knots(); }
  int k() const { return p_.splineOrder(); }
  // kk / (u_{i+K} - u_{i+off}), enclosed.
  Interval coef(int i, int kk, int off) const {
    return Interval(static_cast<double>(kk)) / (Interval(u()[i + k()]) - Interval(u()[i + off]));
  }

  const Problem& p_;
  const Eigen::MatrixXd cp_;
  const BSpline spline_;
  const double duration_;
  const int max_depth_;
  Certificate* cert_;
};

// Each joint's position, velocity and acceleration limits.
void certifyTreeJointLimits(const Problem& p, const JointCurves& curves) {
  const auto& model = p.model();
  const Eigen::VectorXd lo = model.lowerPositionLimits(), hi = model.upperPositionLimits();
  const Eigen::VectorXd& vmax = p.velocityLimits();
  const Eigen::VectorXd& amax = p.accelerationLimits();
  for (int j = 0; j < p.numJoints(); ++j) {
    const Joint& joint = model.joints()[static_cast<std::size_t>(j)];
    const std::string& name = joint.name;
    if (p.positionLimited()) {
      curves.add("position[" + name + "]", "position_limit", jointUnit(joint.type, 0), j, 0,
                 curves.positionHull(j), lo[j], hi[j]);
    }
    const std::vector<Interval> q1 = curves.velocityPoints(j);
    if (std::isfinite(vmax[j])) {
      Interval enc = q1.front();
      for (const auto& v : q1) enc = hull(enc, v);
      curves.add("velocity[" + name + "]", "velocity_limit", jointUnit(joint.type, 1), j, 1, enc,
                 -vmax[j], vmax[j]);
    }
    if (std::isfinite(amax[j]) && p.splineOrder() >= 3) {
      if (const std::optional<Interval> enc = curves.accelerationHull(q1)) {
        curves.add("acceleration[" + name + "]", "acceleration_limit", jointUnit(joint.type, 2), j,
                   2, *enc, -amax[j], amax[j]);
      }
    }
  }
}

// Mimic joints: position and velocity through the coupling q_m = c q_k + o (hull of k's control
// points, or of its derivative's, mapped in interval arithmetic).
void certifyMimicJointLimits(const Problem& p, const JointCurves& curves) {
  for (const MimicLimit& ml : p.mimicLimits()) {
    const int j = ml.coordinate;
    const JointType type = p.model().treeJoints()[static_cast<std::size_t>(ml.tree_joint)].type;
    if (p.positionLimited() && (std::isfinite(ml.lower) || std::isfinite(ml.upper))) {
      curves.add("position[" + ml.name + "]", "position_limit", jointUnit(type, 0), j, 0,
                 affineImage(ml.multiplier, curves.positionHull(j), ml.offset), ml.lower, ml.upper,
                 ml.multiplier, ml.offset);
    }
    if (std::isfinite(ml.velocity)) {
      std::optional<Interval> enc;
      for (const Interval& v : curves.velocityPoints(j)) enc = enc ? hull(*enc, v) : v;
      if (enc) {
        curves.add("velocity[" + ml.name + "]", "velocity_limit", jointUnit(type, 1), j, 1,
                   affineImage(ml.multiplier, *enc, 0.0), -ml.velocity, ml.velocity, ml.multiplier,
                   0.0);
      }
    }
  }
}

void certifyJointLimits(const Problem& p, const Eigen::VectorXd& x, int max_depth,
                        Certificate* cert) {
  const JointCurves curves(p, x, max_depth, cert);
  certifyTreeJointLimits(p, curves);
  certifyMimicJointLimits(p, curves);
}

void certifyInstants(const Problem& p, const Eigen::VectorXd& x, Certificate* cert) {
  const double duration = p.duration(x);
  const int n = p.numJoints();
  const auto& model = p.model();
  // Instants: interval arithmetic on the exact spline values at t = alpha T.
  for (const auto& ir : p.instantRows()) {
    const BSpline spline = p.spline(x);
    const double tt = ir.at * duration;
    // q, q' at the instant as rigorous enclosures: evaluate the span Taylor models at tt.
    int span = 0;
    for (int s = 0; s < spline.numSpans(); ++s) {
      const auto [a, b] = spline.spanTimeInterval(s, duration);
      if (tt >= a && tt <= b) {
        span = s;
        break;
      }
    }
    const SpanBasis<5, RemainderMode::rigorous> basis(spline, span, duration);
    VectorX<Interval> q(n), v(n);
    for (int j = 0; j < n; ++j) {
      q[j] = basis.combine(0, spline.controlPoints(), j).evaluate(tt);
      v[j] = basis.combine(1, spline.controlPoints(), j).evaluate(tt);
    }
    Data<Interval> data(model);
    forwardKinematics(model, data, q, v);
    const Interval e = ir.type == InstantType::position
                           ? framePlacement(model, data, ir.frame).translation[ir.component]
                           : frameVelocity(model, data, ir.frame).linear[ir.component];
    CertificateEntry c;
    c.constraint = ir.name;
    c.kind = ir.type == InstantType::position ? "instant_position" : "instant_velocity";
    c.unit = ir.type == InstantType::position ? "m" : "m/s";
    c.enclosure = e;
    c.lo = ir.target - ir.tolerance;
    c.hi = ir.target + ir.tolerance;
    c.t0 = c.t1 = tt;
    c.margin = std::min(c.hi - e.upper(), e.lower() - c.lo);
    c.status = (e.lower() >= c.lo && e.upper() <= c.hi) ? Status::proven : Status::violated;
    if (c.status == Status::violated && e.lower() < c.hi && e.upper() > c.lo)
      c.status = Status::undecided;
    cert->entries.push_back(c);
  }
}

}  // namespace

std::string motionDigest(const std::string& problem_hash, const Eigen::MatrixXd& control_points,
                         double duration, const Eigen::MatrixXd& contact_control_points) {
  detail::Sha256 h;
  h.add(problem_hash).add("|");
  h.add(static_cast<double>(control_points.rows())).add(static_cast<double>(control_points.cols()));
  for (Eigen::Index r = 0; r < control_points.rows(); ++r) {
    for (Eigen::Index c = 0; c < control_points.cols(); ++c) h.add(control_points(r, c));
  }
  h.add(duration);
  if (contact_control_points.size() > 0) {
    const Eigen::MatrixXd& w = contact_control_points;
    h.add("|contacts|").add(static_cast<double>(w.rows())).add(static_cast<double>(w.cols()));
    for (Eigen::Index r = 0; r < w.rows(); ++r) {
      for (Eigen::Index c = 0; c < w.cols(); ++c) h.add(w(r, c));
    }
  }
  return h.hex();
}

std::string motionDigest(const Problem& problem, const Eigen::VectorXd& x) {
  return motionDigest(problem.hash(), problem.controlPoints(x), problem.duration(x),
                      problem.contactControlPoints(x));
}

Certificate certify(const Problem& problem, const Eigen::VectorXd& x, const CertifyOptions& options,
                    bool nominal_only) {
  const auto start = std::chrono::steady_clock::now();
  Certificate cert;
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument(error);
  cert.taylor_order = options.taylor_order;
  cert.max_depth = options.max_depth;
  const ScopedElementaryBackend backend(options.elementary);  // the limits and instants below
  cert.elementary_functions = elementaryBackendName(options.elementary);
  cert.problem_hash = problem.hash();
  cert.motion_digest = motionDigest(problem, x);
  bool point_box = true;  // every range a point: the model is the box (certify --at)
  for (const auto& u : problem.uncertainParameters()) point_box = point_box && u.lo == u.hi;
  if (problem.uncertainParameters().empty() || nominal_only || point_box) {
    certifyRows(problem, x, options, &cert);
    if (!nominal_only) cert.parameters = problem.uncertainParameters();
  } else {
    certifyRowsRobust(problem, x, options, &cert);
  }
  certifyDuration(problem, problem.duration(x), &cert);
  certifyJointLimits(problem, x, cert.max_depth, &cert);
  certifyInstants(problem, x, &cert);
  for (const auto& e : cert.entries) {
    switch (e.status) {
      case Status::proven:
        ++cert.proven;
        break;
      case Status::violated:
        ++cert.violated;
        break;
      case Status::undecided:
        ++cert.undecided;
        break;
    }
  }
  cert.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return cert;
}

}  // namespace sipline::sip
