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
// Usage: sip_payload_tightness PROBLEM.yaml SOLUTION.json
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "rows/span_inputs.hpp"
#include "sipline/bspline.hpp"
#include "sipline/dynamics.hpp"
#include "sipline/sip.hpp"

namespace {

using namespace sipline;
using namespace sipline::sip;
using TM = TaylorModel<10, RemainderMode::rigorous>;

double secondsSince(std::chrono::steady_clock::time_point a) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s PROBLEM.yaml SOLUTION.json\n", argv[0]);
    return 2;
  }
  try {
    const Problem problem = Problem::load(argv[1]);
    if (problem.uncertainParameters().size() != 1 ||
        problem.spec().uncertain.payloads.size() != 1) {
      throw std::invalid_argument(std::string(argv[1]) + ": needs exactly one payload range");
    }
    const SolutionFile s = readSolution(argv[2]);
    const Eigen::VectorXd x =
        problem.decisionVector(s.control_points, s.duration, s.contact_control_points);
    const UncertainParameter& u = problem.uncertainParameters()[0];
    const int frame = problem.model().frameIndex(problem.spec().uncertain.payloads[0].frame);
    if (problem.spec().uncertain.payloads[0].offset.norm() != 0.0) {
      throw std::invalid_argument(std::string(argv[1]) + ": the payload must sit at its frame");
    }
    const auto lo = problem.modelAt({u.lo}), hi = problem.modelAt({u.hi});
    const double mid = 0.5 * (u.lo + u.hi);
    const auto centre = problem.modelAt({mid});
    const Interval dm = hull(Interval(u.lo) - Interval(mid), Interval(u.hi) - Interval(mid));
    const BSpline spline = problem.spline(x);
    const double duration = problem.duration(x);
    const int n = problem.numJoints(), ni = problem.numIntervals();
    const Eigen::Vector3d g = problem.model().gravity();
    const auto nz = static_cast<std::size_t>(n);

    std::vector<std::vector<double>> w_corner(nz), w_interval(nz), w_sampled(nz);
    double t_corner = 0.0, t_interval = 0.0;
    for (int i = 0; i < ni; ++i) {
      const Interval time = detail::intervalTime(problem, i, duration);
      const auto in =
          detail::spanInputs<10, RemainderMode::rigorous>(problem, spline, duration, i, time);
      auto start = std::chrono::steady_clock::now();
      std::vector<Interval> corner(nz);
      bool first = true;
      for (const auto& model : {lo, hi}) {
        Data<TM> d(*model);
        const VectorX<TM>& tau = rnea(*model, d, in[0], in[1], in[2]);
        for (std::size_t j = 0; j < nz; ++j) {
          const Interval b = bernsteinBound(tau[static_cast<Eigen::Index>(j)], 2);
          corner[j] = first ? b : hull(corner[j], b);
        }
        first = false;
      }
      t_corner += secondsSince(start);

      start = std::chrono::steady_clock::now();
      Data<TM> k(*centre);
      forwardKinematics(*centre, k, in[0], in[1], in[2]);
      updateFramePlacements(*centre, k);
      const Motion<TM> acc = frameAcceleration(*centre, k, frame);
      const Placement<TM> place = framePlacement(*centre, k, frame);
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
      Data<TM> d(*centre);
      const VectorX<TM>& tau =
          rnea(*centre, d, in[0], in[1], in[2], std::span<const ExternalWrench<TM>>(external));
      std::vector<Interval> interval(nz);
      for (std::size_t j = 0; j < nz; ++j)
        interval[j] = bernsteinBound(tau[static_cast<Eigen::Index>(j)], 2);
      t_interval += secondsSince(start);

      std::vector<double> smin(nz, 1e300), smax(nz, -1e300);
      for (int km = 0; km <= 4; ++km) {
        const auto model = problem.modelAt({u.lo + (u.hi - u.lo) * km / 4.0});
        Data<double> dd(*model);
        for (int kt = 0; kt <= 40; ++kt) {
          const double t = time.lower() + (time.upper() - time.lower()) * kt / 40.0;
          const auto st = detail::jointStateAt(spline, duration, t);
          const Eigen::VectorXd& tq = rnea(*model, dd, st[0], st[1], st[2]);
          for (std::size_t j = 0; j < nz; ++j) {
            smin[j] = std::min(smin[j], tq[static_cast<Eigen::Index>(j)]);
            smax[j] = std::max(smax[j], tq[static_cast<Eigen::Index>(j)]);
          }
        }
      }
      for (std::size_t j = 0; j < nz; ++j) {
        if (!(interval[j].lower() <= smin[j] && smax[j] <= interval[j].upper()) ||
            !(corner[j].lower() <= smin[j] && smax[j] <= corner[j].upper())) {
          std::fprintf(stderr, "containment miss: joint %zu, interval %d\n", j, i);
          return 1;
        }
        w_corner[j].push_back(corner[j].upper() - corner[j].lower());
        w_interval[j].push_back(interval[j].upper() - interval[j].lower());
        w_sampled[j].push_back(smax[j] - smin[j]);
      }
    }
    std::printf("%s, %s in [%g, %g] kg, %d intervals, order 10 rigorous, Bernstein depth 2\n",
                argv[1], u.name.c_str(), u.lo, u.hi, ni);
    std::printf(
        "time per interval: corners %.3f ms (2 rnea), interval mass %.3f ms (1 rnea and "
        "kinematics)\n",
        1e3 * t_corner / ni, 1e3 * t_interval / ni);
    std::printf("%-14s %12s %12s %12s %10s\n", "joint", "sampled", "corners", "interval",
                "med ratio");
    std::vector<double> all;
    for (std::size_t j = 0; j < nz; ++j) {
      std::vector<double> ratio;
      double sc = 0.0, si = 0.0, ss = 0.0;
      for (std::size_t i = 0; i < w_corner[j].size(); ++i) {
        sc = std::max(sc, w_corner[j][i]);
        si = std::max(si, w_interval[j][i]);
        ss = std::max(ss, w_sampled[j][i]);
        if (w_corner[j][i] > 0.0) ratio.push_back(w_interval[j][i] / w_corner[j][i]);
      }
      std::sort(ratio.begin(), ratio.end());
      all.insert(all.end(), ratio.begin(), ratio.end());
      std::printf("%-14s %12.4g %12.4g %12.4g %10.3f\n", problem.model().joints()[j].name.c_str(),
                  ss, sc, si, ratio.empty() ? 0.0 : ratio[ratio.size() / 2]);
    }
    std::sort(all.begin(), all.end());
    if (!all.empty()) {
      std::printf("every joint and interval: width interval / corners, median %.3f, max %.3f\n",
                  all[all.size() / 2], all.back());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
