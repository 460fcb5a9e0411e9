// Certification over a payload's offset box (see offset_box.hpp and docs/method.md, section 9).
#include "certify/offset_box.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "rows/span_inputs.hpp"
#include "rows/workspace.hpp"
#include "sipline/bspline.hpp"
#include "sipline/bspline/bernstein_n.hpp"
#include "taylor_dispatch.hpp"
#include "util/parallel.hpp"

namespace sipline::sip::detail {

namespace {

// A friction cone: over the offset box at its corners only (UncertainPolicy::cone_corners).
bool coneCorners(const Row& row) {
  return rowTraits(row.type).uncertain == UncertainPolicy::cone_corners;
}

// The payload's offset box: the parameters of its axes and their ranges.
struct OffsetBox {
  std::array<int, 3> param{-1, -1, -1};
  std::array<double, 3> lo{}, hi{}, centre{};
  std::string payload;  // "payload[FRAME].offset"
  // The offset at normalised coordinates s in {-1, 0, 1} per axis: lo, the centre, hi.
  double at(int axis, int s) const {
    const auto a = static_cast<std::size_t>(axis);
    return s < 0 ? lo[a] : (s > 0 ? hi[a] : centre[a]);
  }
};

OffsetBox offsetBoxOf(const Problem& p) {
  OffsetBox b;
  const auto& u = p.uncertainParameters();
  for (std::size_t k = 0; k < u.size(); ++k) {
    if (u[k].offset_axis < 0) continue;
    const auto a = static_cast<std::size_t>(u[k].offset_axis);
    b.param[a] = static_cast<int>(k);
    b.lo[a] = u[k].lo;
    b.hi[a] = u[k].hi;
    b.centre[a] = u[k].nominal;
    b.payload = u[k].name.substr(0, u[k].name.size() - 2);
  }
  return b;
}

std::string offsetText(const OffsetBox& box, const std::array<double, 3>& c) {
  std::ostringstream s;
  s.precision(6);
  for (int a = 0; a < 3; ++a)
    s << (a ? ", " : "") << box.payload << '.' << "xyz"[a] << '=' << c[static_cast<std::size_t>(a)];
  return s.str();
}

// The problems whose models have the payload at the interpolation nodes and at the box's corners.
struct OffsetModels {
  std::vector<Problem> nodes;                  // kNodes
  std::vector<Problem> corners;                // bit a of k: axis a at hi
  std::vector<std::array<double, 3>> offsets;  // of corners
};

OffsetModels offsetModels(const Problem& p, const OffsetBox& box, std::vector<double> values) {
  OffsetModels m;
  const auto with = [&](const std::array<double, 3>& c) {
    for (int a = 0; a < 3; ++a)
      values[static_cast<std::size_t>(box.param[static_cast<std::size_t>(a)])] =
          c[static_cast<std::size_t>(a)];
    return p.atParameters(values);
  };
  for (const auto& s : kNodes)
    m.nodes.push_back(with({box.at(0, s[0]), box.at(1, s[1]), box.at(2, s[2])}));
  for (int k = 0; k < 8; ++k) {
    const std::array<double, 3> c = {box.at(0, (k & 1) ? 1 : -1), box.at(1, (k & 2) ? 1 : -1),
                                     box.at(2, (k & 4) ? 1 : -1)};
    m.corners.push_back(with(c));
    m.offsets.push_back(c);
  }
  return m;
}

template <int N>
class OffsetBoxCertifier {
 public:
  using TM = TaylorModel<N, RemainderMode::rigorous>;
  OffsetBoxCertifier(const Problem& p, const OffsetModels& m, const OffsetBox& box,
                     const BSpline& spline, const BSpline* contact_spline, double duration,
                     int interval, int max_depth)
      : p_(p),
        m_(m),
        box_(box),
        spline_(spline),
        contact_spline_(contact_spline),
        duration_(duration),
        interval_(interval),
        max_depth_(max_depth) {}

  void run(double ta, double tb, const std::vector<int>& rows, int depth,
           std::vector<BoxResult>* results, std::vector<std::string>* where) {
    const Interval time(ta, tb);
    bool friction = false;
    for (int r : rows) friction = friction || coneCorners(p_.rows()[static_cast<std::size_t>(r)]);
    std::vector<Expressions<TM>> nodes, corners;
    modelExpressions(time, friction, &nodes, &corners);
    const BoxDomain<4> domain(std::array<Interval, 4>{time, Interval(-1.0, 1.0),
                                                      Interval(-1.0, 1.0), Interval(-1.0, 1.0)});
    std::vector<int> pending;
    for (int r : rows) {
      const auto rz = static_cast<std::size_t>(r);
      const Row& row = p_.rows()[rz];
      const Interval b = rowBound(row, rz, nodes, corners, domain);
      BoxResult& res = (*results)[rz];
      if (recordBound(res, b, row, depth)) continue;
      if (!findWitness(ta, tb, r, res, (*where)[rz])) {
        if (depth >= max_depth_) {
          if (res.status != Status::violated) res.status = Status::undecided;
          res.margin = std::min(res.margin, std::min(row.hi - b.upper(), b.lower() - row.lo));
        } else {
          pending.push_back(r);
        }
      }
    }
    if (pending.empty()) return;
    const double tm = 0.5 * (ta + tb);
    run(ta, tm, pending, depth + 1, results, where);
    run(tm, tb, pending, depth + 1, results, where);
  }

 private:
  // The rows' Taylor models on `time` at every interpolation node's model, and with `friction`
  // (a cone row among them) at every corner's model too.
  void modelExpressions(const Interval& time, bool friction, std::vector<Expressions<TM>>* nodes,
                        std::vector<Expressions<TM>>* corners) const {
    const auto in = spanInputs<N, RemainderMode::rigorous>(p_, spline_, duration_, interval_, time);
    const auto cin = spanContactInputs<N, RemainderMode::rigorous>(p_, contact_spline_, duration_,
                                                                   interval_, time);
    nodes->resize(m_.nodes.size());
    for (std::size_t k = 0; k < m_.nodes.size(); ++k) {
      Workspace<TM> ws(m_.nodes[k].model());
      computeExpressions(m_.nodes[k], in[0], in[1], in[2], in[3], cin, ws, &(*nodes)[k]);
    }
    if (friction) {
      corners->resize(m_.corners.size());
      for (std::size_t k = 0; k < m_.corners.size(); ++k) {
        Workspace<TM> ws(m_.corners[k].model());
        computeExpressions(m_.corners[k], in[0], in[1], in[2], in[3], cin, ws, &(*corners)[k]);
      }
    }
  }

  // A bound of row rz over the time interval and the whole offset box.
  static Interval rowBound(const Row& row, std::size_t rz,
                           const std::vector<Expressions<TM>>& nodes,
                           const std::vector<Expressions<TM>>& corners,
                           const BoxDomain<4>& domain) {
    Interval b;
    if (coneCorners(row)) {
      // mu^2 Fz^2 - |F_t|^2 with F affine in the offset: at the box's corners (convexity of
      // the cone where Fz >= 0; certifyRowsRobust asks for the normal force's proof).
      for (std::size_t k = 0; k < corners.size(); ++k) {
        const Interval bk = bernsteinBound(corners[k].rows[rz], 2);
        b = k == 0 ? bk : hull(b, bk);
      }
    } else {
      std::array<const TM*, 10> q{};
      for (std::size_t k = 0; k < 10; ++k) q[k] = &nodes[k].rows[rz];
      // The tensor Bernstein bound of degrees (N, 2, 2, 2), met with the cheap bound (both
      // enclose the row: so does their intersection).
      const TaylorModelN<N, 4> lifted = liftQuadratic<N>(q, domain);
      b = intersect(quadraticBernsteinBound(lifted), lifted.bound());
    }
    return b;
  }

  // A sample of row r outside its bounds, at the box's centre or a corner, at five instants of
  // [ta, tb]: a proof of violation, recorded in `res` and `where` (the offset). False if none.
  bool findWitness(double ta, double tb, int r, BoxResult& res, std::string& where) {
    const Row& row = p_.rows()[static_cast<std::size_t>(r)];
    for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const double t = ta + f * (tb - ta);
      for (int k = -1; k < 8; ++k) {
        const double v = sample(t, k, r);
        if (v < row.lo || v > row.hi) {
          res.status = Status::violated;
          res.witness_time = t;
          res.witness_value = v;
          res.margin = std::min(res.margin, std::min(row.hi - v, v - row.lo));
          where = offsetText(box_, k < 0 ? box_.centre : m_.offsets[static_cast<std::size_t>(k)]);
          return true;
        }
      }
    }
    return false;
  }

  // Row r at time t with the payload at corner k of the box (k = -1: its centre), in double.
  double sample(double t, int k, int r) {
    auto& cache = cache_[static_cast<std::size_t>(k + 1)];
    if (!(cache.first == t)) {
      const Problem& at = k < 0 ? m_.nodes[0] : m_.corners[static_cast<std::size_t>(k)];
      const auto in = jointStateAt(spline_, duration_, t);
      Workspace<double> ws(at.model());
      computeExpressions(at, in[0], in[1], in[2], in[3],
                         contactStateAt(at, contact_spline_, duration_, t, interval_), ws,
                         &cache.second);
      cache.first = t;
    }
    return cache.second.rows[static_cast<std::size_t>(r)];
  }

  const Problem& p_;
  const OffsetModels& m_;
  const OffsetBox& box_;
  const BSpline& spline_;
  const BSpline* contact_spline_;
  double duration_;
  int interval_, max_depth_;
  std::array<std::pair<double, Expressions<double>>, 9> cache_{
      {{std::numeric_limits<double>::quiet_NaN(), {}},
       {std::numeric_limits<double>::quiet_NaN(), {}},
       {std::numeric_limits<double>::quiet_NaN(), {}},
       {std::numeric_limits<double>::quiet_NaN(), {}},
       {std::numeric_limits<double>::quiet_NaN(), {}},
       {std::numeric_limits<double>::quiet_NaN(), {}},
       {std::numeric_limits<double>::quiet_NaN(), {}},
       {std::numeric_limits<double>::quiet_NaN(), {}},
       {std::numeric_limits<double>::quiet_NaN(), {}}}};
};

}  // namespace

bool hasOffsetBox(const Problem& p) {
  for (const auto& u : p.uncertainParameters())
    if (u.offset_axis >= 0) return true;
  return false;
}

void certifyOnOffsetBox(const Problem& p, const Eigen::VectorXd& x, const CertifyOptions& options,
                        const std::vector<double>& values,
                        std::vector<std::vector<BoxResult>>* results,
                        std::vector<std::vector<std::string>>* witness_at) {
  const OffsetBox box = offsetBoxOf(p);
  const OffsetModels models = offsetModels(p, box, values);
  const BSpline spline = p.spline(x);
  const auto contact_spline = contactSplineOf(p, x);
  const double duration = p.duration(x);
  const int ni = p.numIntervals(), nr = static_cast<int>(p.rows().size());
  results->assign(static_cast<std::size_t>(ni), {});
  witness_at->assign(static_cast<std::size_t>(ni), {});
  withTaylorOrder(options.taylor_order, [&]<int N>() {
    parallelFor(ni, options.threads, [&](int i) {
      const ScopedElementaryBackend backend(options.elementary);  // per worker thread
      auto& res = (*results)[static_cast<std::size_t>(i)];
      res.assign(static_cast<std::size_t>(nr), BoxResult{Interval(0.0),
                                                         std::numeric_limits<double>::infinity(),
                                                         Status::proven,
                                                         0,
                                                         0,
                                                         -1,
                                                         {}});
      (*witness_at)[static_cast<std::size_t>(i)].assign(static_cast<std::size_t>(nr), {});
      std::vector<int> rows;
      for (int r = 0; r < nr; ++r) {
        if (p.rowActive(r, i) &&
            Problem::dependsOnParameters(p.rows()[static_cast<std::size_t>(r)].type))
          rows.push_back(r);
      }
      try {
        const auto [ua, ub] = p.intervalParameter(i);
        OffsetBoxCertifier<N> c(p, models, box, spline, get(contact_spline), duration, i,
                                options.max_depth);
        c.run(ua * duration, ub * duration, rows, 0, &res,
              &(*witness_at)[static_cast<std::size_t>(i)]);
      } catch (const std::exception& error) {
        for (int r : rows) {
          BoxResult& b = res[static_cast<std::size_t>(r)];
          if (b.status == Status::violated) continue;
          b.status = Status::undecided;
          b.note = std::string("cannot evaluate: ") + error.what();
        }
      }
    });
  });
}

}  // namespace sipline::sip::detail
