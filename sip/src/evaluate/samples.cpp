// The motion sampled densely in double (see evaluate.hpp, sampleMotion).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include <array>
#include <span>
#include <stdexcept>
#include <string>

#include "problem/collision_output.hpp"
#include "rows/clearance.hpp"
#include "rows/expressions.hpp"
#include "rows/span_inputs.hpp"
#include "sipline/sip/evaluate.hpp"
#include "sipline/sip/plan_files.hpp"

namespace sipline::sip {

namespace {

bool isHoldRow(const Row& row) { return rowTraits(row.type).pose_error; }

std::vector<std::string> sampleColumns(const Problem& problem) {
  const Model& model = problem.model();
  const auto names = model.jointNames();
  std::vector<std::string> c{"t"};
  for (const char* pre : {"q", "qd", "qdd", "tau"}) {
    for (const auto& n : names) c.push_back(std::string(pre) + ":" + n);
  }
  for (const auto& ml : problem.mimicLimits()) c.push_back("tau:" + ml.name);  // own torque
  for (const char* w : {"Fx", "Fy", "Fz", "Mx", "My", "Mz", "zmp_x", "zmp_y"}) c.emplace_back(w);
  // Each extra contact's wrench s w^ (0 outside its phase), in its frame's axes.
  const auto contact_rows = problem.contactRowNames();
  for (const ExtraContact& x : problem.contacts()) {
    for (int k = 0; k < x.components; ++k) {
      c.push_back("w:" + contact_rows[static_cast<std::size_t>(x.row + k)]);
    }
  }
  for (const auto& f : model.frames()) {
    for (const char* axis : {"x:", "y:", "z:"}) c.push_back(axis + f.name);
  }
  for (const auto& r : problem.rows()) {
    if (isHoldRow(r)) c.push_back("err:" + r.name);
  }
  // Collisions: each covering sphere's centre; each pair's least g over its rows and least
  // true gap [m] over its spheres.
  for (const auto& sp : detail::coveringSpheres(problem)) {
    for (const char* axis : {"cx:", "cy:", "cz:"}) c.push_back(axis + sp.name);
  }
  for (const auto& pair : detail::collisionPairs(problem)) {
    c.push_back("g:" + pair.a + "|" + pair.b);
    c.push_back("gap:" + pair.a + "|" + pair.b);
  }
  return c;
}

}  // namespace

MotionSamples sampleMotion(const Problem& problem, const Eigen::VectorXd& x, int samples) {
  const double duration = problem.duration(x);
  const int count = std::max(2, samples);
  std::vector<double> times(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    // The last sample at T itself: duration * k / (count - 1) can round past it, and then
    // t / T > 1 puts the instant outside a contact phase that ends at T.
    times[static_cast<std::size_t>(k)] = k == count - 1 ? duration : duration * k / (count - 1);
  }
  return sampleMotionAt(problem, x, times);
}

MotionSamples sampleMotionAt(const Problem& problem, const Eigen::VectorXd& x,
                             const std::vector<double>& times) {
  const BSpline spline = problem.spline(x);
  const auto contact_spline = detail::contactSplineOf(problem, x);
  const double duration = problem.duration(x);
  const Model& model = problem.model();
  MotionSamples out;
  out.columns = sampleColumns(problem);
  Data<double> data(model);
  detail::Workspace<double> ws(model);
  const Placement<double>& sole = problem.solePlacement();
  const auto spheres = detail::coveringSpheres(problem);
  const auto pairs = detail::collisionPairs(problem);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    if (!(t >= 0.0 && t <= duration)) {
      throw std::invalid_argument("t[" + std::to_string(k) + "] = " + std::to_string(t) +
                                  " lies outside [0, T] = [0, " + std::to_string(duration) + "]");
    }
    const auto in = detail::jointStateAt(spline, duration, t);
    const auto cin = detail::contactStateAt(problem, detail::get(contact_spline), duration, t, -1);
    const auto external = detail::contactWrenches(problem, cin);
    std::vector<double> row{t};
    row.reserve(out.columns.size());
    const VectorX<double> tau =
        rnea(model, data, in[0], in[1], in[2], std::span<const ExternalWrench<double>>(external));
    for (const VectorX<double>* vec : {&in[0], &in[1], &in[2], &tau}) {
      for (int j = 0; j < vec->size(); ++j) row.push_back((*vec)[j]);
    }
    for (const auto& ml : problem.mimicLimits()) row.push_back(data.tree_tau[ml.tree_joint]);
    const Eigen::Vector3d f = data.root_wrench.linear, n = data.root_wrench.angular;
    const Eigen::Vector3d force = sole.rotation.transpose() * f;
    const Eigen::Vector3d moment = sole.rotation.transpose() * (n - sole.translation.cross(f));
    for (int i = 0; i < 3; ++i) row.push_back(force[i]);
    for (int i = 0; i < 3; ++i) row.push_back(moment[i]);
    row.push_back(force[2] != 0.0 ? -moment[1] / force[2] : 0.0);
    row.push_back(force[2] != 0.0 ? moment[0] / force[2] : 0.0);
    for (const ExtraContact& c : problem.contacts()) {
      const bool on = cin.active[static_cast<std::size_t>(c.index)] != 0;
      for (int e = 0; e < c.components; ++e) {
        row.push_back(on ? cin.value[c.envelopeRow()] * cin.value[c.row + e] : 0.0);
      }
    }
    forwardKinematics(model, data, in[0]);
    updateFramePlacements(model, data);
    for (const auto& pl : data.frame_placements) {
      for (int i = 0; i < 3; ++i) row.push_back(pl.translation[i]);
    }
    detail::Expressions<double> ex;
    detail::computeExpressions(problem, in[0], in[1], in[2], in[3], cin, ws, &ex);
    for (std::size_t r = 0; r < problem.rows().size(); ++r) {
      if (isHoldRow(problem.rows()[r])) row.push_back(ex.rows[r]);
    }
    for (const auto& sp : spheres) {
      const Eigen::Vector3d c =
          detail::pointInRoot(data.frame_placements[static_cast<std::size_t>(sp.frame)], sp.centre);
      for (int i = 0; i < 3; ++i) row.push_back(c[i]);
    }
    for (const auto& pair : pairs) {
      double g = HUGE_VAL, gap = HUGE_VAL;
      for (int r : pair.rows) {
        const Row& pr = problem.rows()[static_cast<std::size_t>(r)];
        g = std::min(g, ex.rows[static_cast<std::size_t>(r)]);
        gap = std::min(gap, detail::clearanceGap(
                                problem.clearanceTerms()[static_cast<std::size_t>(pr.clearance)],
                                data.frame_placements));
      }
      row.push_back(g);
      row.push_back(gap);
    }
    out.values.push_back(std::move(row));
  }
  return out;
}

}  // namespace sipline::sip
