// Robust certificates (docs/method.md, section 9): how tight and how dear two rigorous ways of
// bounding the joint torques over (t, payload mass) are, on a planned motion of a problem with one
// payload range (e.g. examples/kick_payload.yaml and its solution.json):
//   corners   the torques' Taylor models (order 10, rigorous) at the model with the payload at
//             each end of its range, Bernstein-bounded, and the hull: what `sipline certify` does,
//             exact in the mass because the torques are affine in it;
//   interval  one Taylor model in t with the mass an interval: the model at the range's midpoint
//             plus the payload's deviation dm in [-r, r] as an external wrench dm (g - a_p(t)) on
//             its frame (a_p the frame origin's acceleration), dm multiplying Taylor models as an
//             interval (the univariate models' way with an interval-valued parameter).
// Both are checked against samples (5 masses x 41 instants per interval, double), which also give
// a lower bound of the true width. Prints per joint the largest width over the intervals, the
// median per-interval ratio interval / corners, and the time per interval of each way.
//
// With an offset box (`offset: [[xlo, xhi], ...]`, docs/method.md section 9) the comparison is
// over (t, offset) at each end of the mass range:
//   taylor_n  what `sipline certify` does: the torques' models at the ten interpolation offsets,
//             the exact quadratic in the offset lifted into TaylorModelN<10, 4> in (t, s), its
//             tensor Bernstein bound (4 splits);
//   interval  one Taylor model in t with the offset an interval vector: the model with the
//             payload at the box's centre plus the change of the payload's wrench on its frame,
//             m (g - a_c) at the point c and its moment c x m (g - a_c), for c = c0 + delta with
//             delta in the box minus its centre as intervals (the univariate models' way).
// Both are checked against samples (the box's 8 corners, its centre and 4 random offsets x 41
// instants per interval, each mass end).
//
// Usage: sip_payload_tightness PROBLEM.yaml SOLUTION.json
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "sipline/bspline.hpp"
#include "sipline/bspline/bernstein_n.hpp"
#include "sipline/dynamics.hpp"
#include "sipline/sip.hpp"
#include "sipline/sip/testing.hpp"  // the certificate's span inputs and offset-box models

namespace {

using namespace sipline;
using namespace sipline::sip;
using TM = testing::TaylorModel10;

double secondsSince(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

// The joint torques' range over the instants kt / 40 of `time` (kt = 0 .. 40) for each model
// of `models` (double samples): into smin, smax.
template <class ModelAt>
void sampledTorques(const BSpline& spline, double duration, const Interval& time, int count,
                    const ModelAt& modelAt, std::vector<double>* smin, std::vector<double>* smax) {
  const std::size_t nz = smin->size();
  for (int km = 0; km < count; ++km) {
    const auto model = modelAt(km);
    Data<double> dd(*model);
    for (int kt = 0; kt <= 40; ++kt) {
      const double t = time.lower() + (time.upper() - time.lower()) * kt / 40.0;
      const Eigen::VectorXd& tq =
          rnea(*model, dd, spline.evaluateAtTime(t, duration, 0),
               spline.evaluateAtTime(t, duration, 1), spline.evaluateAtTime(t, duration, 2));
      for (std::size_t j = 0; j < nz; ++j) {
        (*smin)[j] = std::min((*smin)[j], tq[static_cast<Eigen::Index>(j)]);
        (*smax)[j] = std::max((*smax)[j], tq[static_cast<Eigen::Index>(j)]);
      }
    }
  }
}

// The offsets sampled: the box's 8 corners, its centre c0 and 4 random offsets (seed 5).
std::vector<Eigen::Vector3d> sampledOffsets(const PayloadSpec& ps) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> offsets;
  for (int k = 0; k < 8; ++k) {
    offsets.emplace_back((k & 1) ? ps.offset_hi.x() : ps.offset_lo.x(),
                         (k & 2) ? ps.offset_hi.y() : ps.offset_lo.y(),
                         (k & 4) ? ps.offset_hi.z() : ps.offset_lo.z());
  }
  offsets.push_back(ps.offset);
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector3d c;
    for (int a = 0; a < 3; ++a)
      c[a] = ps.offset_lo[a] + (ps.offset_hi[a] - ps.offset_lo[a]) * unit(rng);
    offsets.push_back(c);
  }
  return offsets;
}

// The per-interval widths of each joint's torque bounds, per way of bounding.
struct Widths {
  explicit Widths(std::size_t nz) : n(nz), interval(nz), sampled(nz), full(nz) {}
  std::vector<std::vector<double>> n, interval, sampled, full;
};

using V3 = std::array<TM, 3>;
V3 cross(const V3& a, const V3& b) {
  return V3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// The torques with the offset an interval vector: the model with the payload of mass m at the
// box's centre c0, plus the change of the payload's wrench on its frame for c = c0 + delta (the
// univariate models' way). Bernstein-bounded at depth 2.
std::vector<Interval> intervalOffsetBounds(const Model& centre, int frame, double m,
                                           const Eigen::Vector3d& g, const Eigen::Vector3d& c0,
                                           const std::array<Interval, 3>& delta,
                                           const Interval& time, const auto& in, std::size_t nz) {
  Data<TM> k(centre);
  forwardKinematics(centre, k, in[0], in[1], in[2]);
  updateFramePlacements(centre, k);
  const Motion<TM> vel = frameVelocity(centre, k, frame);
  const Motion<TM> acc = frameAcceleration(centre, k, frame);
  const Placement<TM> place = framePlacement(centre, k, frame);
  // The payload's wrench on its frame (root axes, about the frame's origin) at the point c.
  const auto wrench = [&](const V3& rc, V3* f, V3* nm) {
    V3 w, a;
    for (int c = 0; c < 3; ++c) {
      w[static_cast<std::size_t>(c)] = vel.angular[c];
      a[static_cast<std::size_t>(c)] = acc.angular[c];
    }
    const V3 ar = cross(a, rc), wwr = cross(w, cross(w, rc));
    for (std::size_t c = 0; c < 3; ++c) {
      (*f)[c] = (TM::constant(g[static_cast<int>(c)], time) - acc.linear[static_cast<int>(c)] -
                 ar[c] - wwr[c]) *
                m;
    }
    *nm = cross(rc, *f);
  };
  V3 r0, r1;
  for (int a = 0; a < 3; ++a) {
    r0[static_cast<std::size_t>(a)] = TM::constant(0.0, time);
    r1[static_cast<std::size_t>(a)] = TM::constant(0.0, time);
    for (int b = 0; b < 3; ++b) {
      r0[static_cast<std::size_t>(a)] += place.rotation(a, b) * c0[b];
      r1[static_cast<std::size_t>(a)] +=
          place.rotation(a, b) * (Interval(c0[b]) + delta[static_cast<std::size_t>(b)]);
    }
  }
  V3 f0, n0, f1, n1;
  wrench(r0, &f0, &n0);
  wrench(r1, &f1, &n1);
  ExternalWrench<TM> w{frame, {}};
  for (int c = 0; c < 3; ++c) {  // the change, in the frame's axes
    w.wrench.linear[c] = TM::constant(0.0, time);
    w.wrench.angular[c] = TM::constant(0.0, time);
    for (int b = 0; b < 3; ++b) {
      const auto bz = static_cast<std::size_t>(b);
      w.wrench.linear[c] += place.rotation(b, c) * (f1[bz] - f0[bz]);
      w.wrench.angular[c] += place.rotation(b, c) * (n1[bz] - n0[bz]);
    }
  }
  const std::vector<ExternalWrench<TM>> external{w};
  Data<TM> d(centre);
  const VectorX<TM>& tau =
      rnea(centre, d, in[0], in[1], in[2], std::span<const ExternalWrench<TM>>(external));
  std::vector<Interval> by_interval(nz);
  for (std::size_t j = 0; j < nz; ++j)
    by_interval[j] = bernsteinBound(tau[static_cast<Eigen::Index>(j)], 2);
  return by_interval;
}

// What `sipline certify` does over an offset box: the torques' models at the ten interpolation
// offsets (`nodes`), the exact quadratic in the offset lifted into TaylorModelN<10, 4> in (t, s)
// (into lifted), its tensor Bernstein bound intersected with the model's bound.
std::vector<Interval> taylorNBounds(const std::vector<std::shared_ptr<const Model>>& nodes,
                                    const auto& in, const Interval& time, std::size_t nz,
                                    std::vector<TaylorModelN<10, 4>>* lifted) {
  std::vector<VectorX<TM>> tau_nodes;
  for (const auto& model : nodes) {
    Data<TM> d(*model);
    tau_nodes.push_back(rnea(*model, d, in[0], in[1], in[2]));
  }
  const BoxDomain<4> domain(
      std::array<Interval, 4>{time, Interval(-1.0, 1.0), Interval(-1.0, 1.0), Interval(-1.0, 1.0)});
  std::vector<Interval> by_n(nz);
  for (std::size_t j = 0; j < nz; ++j) {
    std::array<const TM*, 10> q{};
    for (std::size_t k = 0; k < 10; ++k) q[k] = &tau_nodes[k][static_cast<Eigen::Index>(j)];
    lifted->push_back(testing::liftOffsetQuadratic(q, domain));
    by_n[j] = intersect(testing::offsetQuadraticBound(lifted->back()), lifted->back().bound());
  }
  return by_n;
}

// The offset-box comparison's table: per joint the largest widths and the median ratio.
void printOffsetTable(const char* file, const Problem& problem, const PayloadSpec& ps,
                      const Widths& w, double t_n, double t_interval, double t_full) {
  const auto& u = problem.uncertainParameters();
  const int ni = problem.numIntervals();
  std::printf(
      "%s, %s in [%g, %g] kg, offset box [%g, %g] x [%g, %g] x [%g, %g] m, %d intervals x 2 "
      "masses, order 10 rigorous\n",
      file, u[0].name.c_str(), u[0].lo, u[0].hi, ps.offset_lo.x(), ps.offset_hi.x(),
      ps.offset_lo.y(), ps.offset_hi.y(), ps.offset_lo.z(), ps.offset_hi.z(), ni);
  const double runs = 2.0 * ni;
  std::printf(
      "time per interval and mass: taylor_n %.3f ms (10 rnea, lift, Bernstein of degrees (10, 2, "
      "2, 2)), interval offset %.3f ms (1 rnea and kinematics); the full tensor Bernstein bound "
      "(11^4, 4 splits) of the same models %.3f ms more\n",
      1e3 * t_n / runs, 1e3 * t_interval / runs, 1e3 * t_full / runs);
  std::printf("%-14s %12s %12s %12s %12s %10s %10s\n", "joint", "sampled", "taylor_n", "full 11^4",
              "interval", "med ratio", "n/sampled");
  std::vector<double> all;
  for (std::size_t j = 0; j < w.n.size(); ++j) {
    std::vector<double> ratio;
    double sn = 0.0, si = 0.0, ss = 0.0, sf = 0.0;
    for (std::size_t i = 0; i < w.n[j].size(); ++i) {
      sn = std::max(sn, w.n[j][i]);
      sf = std::max(sf, w.full[j][i]);
      si = std::max(si, w.interval[j][i]);
      ss = std::max(ss, w.sampled[j][i]);
      if (w.n[j][i] > 0.0) ratio.push_back(w.interval[j][i] / w.n[j][i]);
    }
    std::sort(ratio.begin(), ratio.end());
    all.insert(all.end(), ratio.begin(), ratio.end());
    std::printf("%-14s %12.4g %12.4g %12.4g %12.4g %10.3f %10.3f\n",
                problem.model().joints()[j].name.c_str(), ss, sn, sf, si,
                ratio.empty() ? 0.0 : ratio[ratio.size() / 2], ss > 0.0 ? sn / ss : 0.0);
  }
  std::sort(all.begin(), all.end());
  if (!all.empty()) {
    std::printf(
        "every joint, interval and mass: width interval / taylor_n, median %.3f, max %.3f\n",
        all[all.size() / 2], all.back());
  }
}

// The offset-box comparison (see the top of the file).
int offsetBoxComparison(const char* file, const Problem& problem, const Eigen::VectorXd& x) {
  const auto& u = problem.uncertainParameters();
  const PayloadSpec& ps = problem.spec().uncertain.payloads[0];
  const int frame = problem.model().frameIndex(ps.frame);
  const BSpline spline = problem.spline(x);
  const double duration = problem.duration(x);
  const int n = problem.numJoints(), ni = problem.numIntervals();
  const auto nz = static_cast<std::size_t>(n);
  const Eigen::Vector3d g = problem.model().gravity();
  const Eigen::Vector3d c0 = ps.offset;
  std::array<Interval, 3> delta;
  for (int a = 0; a < 3; ++a)
    delta[static_cast<std::size_t>(a)] = hull(Interval(ps.offset_lo[a]) - Interval(c0[a]),
                                              Interval(ps.offset_hi[a]) - Interval(c0[a]));
  const std::vector<Eigen::Vector3d> offsets = sampledOffsets(ps);
  Widths widths(nz);
  double t_n = 0.0, t_interval = 0.0, t_full = 0.0;
  int misses = 0;
  for (const double m : {u[0].lo, u[0].hi}) {
    const auto at = [&](const Eigen::Vector3d& c) {
      return problem.modelAt({m, c.x(), c.y(), c.z()});
    };
    std::vector<std::shared_ptr<const Model>> nodes;
    for (const auto& s : testing::offsetNodes()) {
      Eigen::Vector3d c;
      for (int a = 0; a < 3; ++a) {
        const auto az = static_cast<std::size_t>(a);
        c[a] = s[az] < 0 ? ps.offset_lo[a] : (s[az] > 0 ? ps.offset_hi[a] : c0[a]);
      }
      nodes.push_back(at(c));
    }
    const auto centre = at(c0);
    for (int i = 0; i < ni; ++i) {
      const Interval time = testing::intervalTime(problem, i, duration);
      const auto in = testing::jointInputs(problem, spline, duration, i, time);
      auto start = std::chrono::steady_clock::now();
      std::vector<TaylorModelN<10, 4>> lifted;
      const std::vector<Interval> by_n = taylorNBounds(nodes, in, time, nz, &lifted);
      t_n += secondsSince(start);
      start = std::chrono::steady_clock::now();
      for (std::size_t j = 0; j < nz; ++j) {
        const Interval full = bernsteinRange(lifted[j], 4).bound;
        widths.full[j].push_back(full.upper() - full.lower());
      }
      t_full += secondsSince(start);

      start = std::chrono::steady_clock::now();
      const std::vector<Interval> by_interval =
          intervalOffsetBounds(*centre, frame, m, g, c0, delta, time, in, nz);
      t_interval += secondsSince(start);

      std::vector<double> smin(nz, 1e300), smax(nz, -1e300);
      sampledTorques(
          spline, duration, time, static_cast<int>(offsets.size()),
          [&](int k) { return at(offsets[static_cast<std::size_t>(k)]); }, &smin, &smax);
      for (std::size_t j = 0; j < nz; ++j) {
        if (!(by_interval[j].lower() <= smin[j] && smax[j] <= by_interval[j].upper()) ||
            !(by_n[j].lower() <= smin[j] && smax[j] <= by_n[j].upper())) {
          std::fprintf(stderr, "containment miss: joint %zu, interval %d, m = %g\n", j, i, m);
          ++misses;
        }
        widths.n[j].push_back(by_n[j].upper() - by_n[j].lower());
        widths.interval[j].push_back(by_interval[j].upper() - by_interval[j].lower());
        widths.sampled[j].push_back(smax[j] - smin[j]);
      }
    }
  }
  if (misses > 0) return 1;
  printOffsetTable(file, problem, ps, widths, t_n, t_interval, t_full);
  return 0;
}

// The corners' way: the torques' models at the payload range's two ends, Bernstein-bounded at
// depth 2, and their hull.
std::vector<Interval> cornerBounds(const Model& lo, const Model& hi, const auto& in,
                                   std::size_t nz) {
  std::vector<Interval> corner(nz);
  bool first = true;
  for (const Model* model : {&lo, &hi}) {
    Data<TM> d(*model);
    const VectorX<TM>& tau = rnea(*model, d, in[0], in[1], in[2]);
    for (std::size_t j = 0; j < nz; ++j) {
      const Interval b = bernsteinBound(tau[static_cast<Eigen::Index>(j)], 2);
      corner[j] = first ? b : hull(corner[j], b);
    }
    first = false;
  }
  return corner;
}

// The interval way: the model at the range's midpoint plus the payload's deviation dm as an
// external wrench dm (g - a_p(t)) on its frame, Bernstein-bounded at depth 2.
std::vector<Interval> intervalMassBounds(const Model& centre, int frame, const Interval& dm,
                                         const Eigen::Vector3d& g, const Interval& time,
                                         const auto& in, std::size_t nz) {
  Data<TM> k(centre);
  forwardKinematics(centre, k, in[0], in[1], in[2]);
  updateFramePlacements(centre, k);
  const Motion<TM> acc = frameAcceleration(centre, k, frame);
  const Placement<TM> place = framePlacement(centre, k, frame);
  std::array<TM, 3> world;
  for (int c = 0; c < 3; ++c) {
    world[static_cast<std::size_t>(c)] = TM::constant(g[c], time) - acc.linear[c];
    world[static_cast<std::size_t>(c)] *= dm;
  }
  ExternalWrench<TM> w{frame, {}};
  for (int c = 0; c < 3; ++c) {  // the force in the frame's axes, R^T f; no moment
    w.wrench.linear[c] = place.rotation(0, c) * world[0] + place.rotation(1, c) * world[1] +
                         place.rotation(2, c) * world[2];
    w.wrench.angular[c] = TM::constant(0.0, time);
  }
  const std::vector<ExternalWrench<TM>> external{w};
  Data<TM> d(centre);
  const VectorX<TM>& tau =
      rnea(centre, d, in[0], in[1], in[2], std::span<const ExternalWrench<TM>>(external));
  std::vector<Interval> interval(nz);
  for (std::size_t j = 0; j < nz; ++j)
    interval[j] = bernsteinBound(tau[static_cast<Eigen::Index>(j)], 2);
  return interval;
}

// The mass comparison's table: per joint the largest widths and the median ratio.
void printMassTable(const char* file, const Problem& problem, const Widths& w, double t_corner,
                    double t_interval) {
  const UncertainParameter& u = problem.uncertainParameters()[0];
  const int ni = problem.numIntervals();
  std::printf("%s, %s in [%g, %g] kg, %d intervals, order 10 rigorous, Bernstein depth 2\n", file,
              u.name.c_str(), u.lo, u.hi, ni);
  std::printf(
      "time per interval: corners %.3f ms (2 rnea), interval mass %.3f ms (1 rnea and "
      "kinematics)\n",
      1e3 * t_corner / ni, 1e3 * t_interval / ni);
  std::printf("%-14s %12s %12s %12s %10s\n", "joint", "sampled", "corners", "interval",
              "med ratio");
  std::vector<double> all;
  for (std::size_t j = 0; j < w.n.size(); ++j) {
    std::vector<double> ratio;
    double sc = 0.0, si = 0.0, ss = 0.0;
    for (std::size_t i = 0; i < w.n[j].size(); ++i) {
      sc = std::max(sc, w.n[j][i]);
      si = std::max(si, w.interval[j][i]);
      ss = std::max(ss, w.sampled[j][i]);
      if (w.n[j][i] > 0.0) ratio.push_back(w.interval[j][i] / w.n[j][i]);
    }
    std::sort(ratio.begin(), ratio.end());
    all.insert(all.end(), ratio.begin(), ratio.end());
    std::printf("%-14s %12.4g %12.4g %12.4g %10.3f\n", problem.model().joints()[j].name.c_str(), ss,
                sc, si, ratio.empty() ? 0.0 : ratio[ratio.size() / 2]);
  }
  std::sort(all.begin(), all.end());
  if (!all.empty()) {
    std::printf("every joint and interval: width interval / corners, median %.3f, max %.3f\n",
                all[all.size() / 2], all.back());
  }
}

// The payload-mass comparison (see the top of the file): the corners' widths in Widths::n.
int massComparison(const char* file, const Problem& problem, const Eigen::VectorXd& x) {
  const UncertainParameter& u = problem.uncertainParameters()[0];
  const int frame = problem.model().frameIndex(problem.spec().uncertain.payloads[0].frame);
  if (problem.spec().uncertain.payloads[0].offset.norm() != 0.0) {
    throw std::invalid_argument(std::string(file) + ": the payload must sit at its frame");
  }
  const auto lo = problem.modelAt({u.lo}), hi = problem.modelAt({u.hi});
  const double mid = 0.5 * (u.lo + u.hi);
  const auto centre = problem.modelAt({mid});
  const Interval dm = hull(Interval(u.lo) - Interval(mid), Interval(u.hi) - Interval(mid));
  const BSpline spline = problem.spline(x);
  const double duration = problem.duration(x);
  const int ni = problem.numIntervals();
  const Eigen::Vector3d g = problem.model().gravity();
  const auto nz = static_cast<std::size_t>(problem.numJoints());
  Widths widths(nz);
  double t_corner = 0.0, t_interval = 0.0;
  for (int i = 0; i < ni; ++i) {
    const Interval time = testing::intervalTime(problem, i, duration);
    const auto in = testing::jointInputs(problem, spline, duration, i, time);
    auto start = std::chrono::steady_clock::now();
    const std::vector<Interval> corner = cornerBounds(*lo, *hi, in, nz);
    t_corner += secondsSince(start);
    start = std::chrono::steady_clock::now();
    const std::vector<Interval> interval = intervalMassBounds(*centre, frame, dm, g, time, in, nz);
    t_interval += secondsSince(start);
    std::vector<double> smin(nz, 1e300), smax(nz, -1e300);
    sampledTorques(
        spline, duration, time, 5,
        [&](int km) { return problem.modelAt({u.lo + (u.hi - u.lo) * km / 4.0}); }, &smin, &smax);
    for (std::size_t j = 0; j < nz; ++j) {
      if (!(interval[j].lower() <= smin[j] && smax[j] <= interval[j].upper()) ||
          !(corner[j].lower() <= smin[j] && smax[j] <= corner[j].upper())) {
        std::fprintf(stderr, "containment miss: joint %zu, interval %d\n", j, i);
        return 1;
      }
      widths.n[j].push_back(corner[j].upper() - corner[j].lower());
      widths.interval[j].push_back(interval[j].upper() - interval[j].lower());
      widths.sampled[j].push_back(smax[j] - smin[j]);
    }
  }
  printMassTable(file, problem, widths, t_corner, t_interval);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s PROBLEM.yaml SOLUTION.json\n", argv[0]);
    return 2;
  }
  try {
    const Problem problem = Problem::load(argv[1]);
    const SolutionFile s = readSolution(argv[2]);
    const Eigen::VectorXd x =
        problem.decisionVector(s.control_points, s.duration, s.contact_control_points);
    if (problem.spec().uncertain.payloads.size() == 1 &&
        problem.spec().uncertain.payloads[0].offset_box &&
        problem.uncertainParameters().size() == 4) {
      return offsetBoxComparison(argv[1], problem, x);
    }
    if (problem.uncertainParameters().size() != 1 ||
        problem.spec().uncertain.payloads.size() != 1) {
      throw std::invalid_argument(std::string(argv[1]) +
                                  ": needs exactly one payload range (and an offset box or none)");
    }
    return massComparison(argv[1], problem, x);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
