// The motion sampled densely in double (see evaluate.hpp, sampleMotion).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include <array>
#include <limits>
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

// The ground wrench at the sole frame, in its axes, and its ZMP (0 where Fz = 0).
struct SoleWrench {
  Eigen::Vector3d force, moment;
  std::array<double, 2> zmp;
};
SoleWrench soleWrench(const Placement<double>& sole, const Force<double>& root_wrench) {
  SoleWrench w;
  const Eigen::Vector3d f = root_wrench.linear, n = root_wrench.angular;
  w.force = sole.rotation.transpose() * f;
  w.moment = sole.rotation.transpose() * (n - sole.translation.cross(f));
  w.zmp = {w.force[2] != 0.0 ? -w.moment[1] / w.force[2] : 0.0,
           w.force[2] != 0.0 ? w.moment[0] / w.force[2] : 0.0};
  return w;
}

// visit(k, t, joint state, contact state, external wrenches) at each instant times[k], each
// checked to lie in [0, T] (std::invalid_argument naming it otherwise).
template <class Visit>
void forEachInstant(const Problem& problem, const Eigen::VectorXd& x,
                    const std::vector<double>& times, Visit&& visit) {
  const BSpline spline = problem.spline(x);
  const auto contact_spline = detail::contactSplineOf(problem, x);
  const double duration = problem.duration(x);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double t = times[k];
    if (!(t >= 0.0 && t <= duration)) {
      throw std::invalid_argument("t[" + std::to_string(k) + "] = " + std::to_string(t) +
                                  " lies outside [0, T] = [0, " + std::to_string(duration) + "]");
    }
    const auto in = detail::jointStateAt(spline, duration, t);
    const auto cin = detail::contactStateAt(problem, detail::get(contact_spline), duration, t, -1);
    const auto external = detail::contactWrenches(problem, cin);
    visit(k, t, in, cin, external);
  }
}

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

// One instant's dynamic columns (sampleColumns' order): q, q', q'', tau, the mimic joints' own
// torques, the root's sole wrench and ZMP, each extra contact's wrench (0 outside its phase).
// Leaves data.tree_tau and data.root_wrench those of the instant.
void appendDynamics(const Problem& problem, const auto& in, const auto& cin, const auto& external,
                    Data<double>& data, detail::Workspace<double>& ws, std::vector<double>& row) {
  const Model& model = problem.model();
  // With a free base the supports' wrenches are derived (freeBaseDynamics); `acting` holds
  // every contact's wrench on the robot as envelope times entries.
  VectorX<double> tau, tau_dot, tree_tau;
  detail::ContactInputs<double> acting = cin;
  if (problem.freeBase()) {
    detail::freeBaseDynamics(problem, in[0], in[1], in[2], in[3], cin, ws, tau, tau_dot, tree_tau,
                             acting);
    data.root_wrench = Force<double>{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    data.tree_tau = tree_tau;  // no root contact: the supports carry the base
  } else {
    tau = rnea(model, data, in[0], in[1], in[2], std::span<const ExternalWrench<double>>(external));
  }
  for (const VectorX<double>* vec :
       std::initializer_list<const VectorX<double>*>{&in[0], &in[1], &in[2], &tau}) {
    for (int j = 0; j < vec->size(); ++j) row.push_back((*vec)[j]);
  }
  for (const auto& ml : problem.mimicLimits()) row.push_back(data.tree_tau[ml.tree_joint]);
  const SoleWrench w = soleWrench(problem.solePlacement(), data.root_wrench);
  for (int i = 0; i < 3; ++i) row.push_back(w.force[i]);
  for (int i = 0; i < 3; ++i) row.push_back(w.moment[i]);
  row.push_back(w.zmp[0]);
  row.push_back(w.zmp[1]);
  for (const ExtraContact& c : problem.contacts()) {
    const bool on = cin.active[static_cast<std::size_t>(c.index)] != 0;
    for (int e = 0; e < c.components; ++e) {
      row.push_back(on ? acting.value[c.envelopeRow()] * acting.value[c.row + e] : 0.0);
    }
  }
}

// One instant's geometric columns (sampleColumns' order): every frame's origin, the hold rows'
// errors, the covering spheres' centres, and per collision pair its least row value and the
// true gap of its coverings.
void appendGeometry(const Problem& problem, const auto& in, const auto& cin, const auto& spheres,
                    const auto& pairs, Data<double>& data, detail::Workspace<double>& ws,
                    std::vector<double>& row) {
  const Model& model = problem.model();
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
  const Model& model = problem.model();
  MotionSamples out;
  out.columns = sampleColumns(problem);
  Data<double> data(model);
  detail::Workspace<double> ws(model);
  const auto spheres = detail::coveringSpheres(problem);
  const auto pairs = detail::collisionPairs(problem);
  forEachInstant(problem, x, times,
                 [&](std::size_t, double t, const auto& in, const auto& cin, const auto& external) {
                   std::vector<double> row{t};
                   row.reserve(out.columns.size());
                   appendDynamics(problem, in, cin, external, data, ws, row);
                   appendGeometry(problem, in, cin, spheres, pairs, data, ws, row);
                   out.values.push_back(std::move(row));
                 });
  return out;
}

RowSamples sampleRowsAt(const Problem& problem, const Eigen::VectorXd& x,
                        const std::vector<double>& times) {
  const double duration = problem.duration(x);
  const Model& model = problem.model();
  RowSamples out;
  out.times = times;
  out.rows.assign(problem.rows().size(), std::vector<double>(times.size()));
  out.instants.assign(problem.instantRows().size(), std::vector<double>(times.size()));
  Data<double> data(model);
  detail::Workspace<double> ws(model);
  forEachInstant(
      problem, x, times,
      [&](std::size_t k, double t, const auto& in, const auto& cin, const auto& external) {
        rnea(model, data, in[0], in[1], in[2], std::span<const ExternalWrench<double>>(external));
        const SoleWrench w = soleWrench(problem.solePlacement(), data.root_wrench);
        out.zmp_x.push_back(w.zmp[0]);
        out.zmp_y.push_back(w.zmp[1]);
        detail::Expressions<double> ex;
        detail::computeExpressions(problem, in[0], in[1], in[2], in[3], cin, ws, &ex);
        const double u = duration > 0.0 ? std::min(1.0, t / duration) : 0.0;
        for (std::size_t r = 0; r < problem.rows().size(); ++r) {
          out.rows[r][k] = problem.rowActiveAt(static_cast<int>(r), u)
                               ? ex.rows[r]
                               : std::numeric_limits<double>::quiet_NaN();
        }
        forwardKinematics(model, data, in[0], in[1]);
        updateFramePlacements(model, data);
        for (std::size_t i = 0; i < problem.instantRows().size(); ++i) {
          const InstantRow& ir = problem.instantRows()[i];
          out.instants[i][k] = ir.type == InstantType::position
                                   ? framePlacement(model, data, ir.frame).translation[ir.component]
                                   : frameVelocity(model, data, ir.frame).linear[ir.component];
        }
        out.frames.push_back(data.frame_placements);
        out.q.push_back(in[0]);
        out.v.push_back(in[1]);
        out.a.push_back(in[2]);
      });
  return out;
}

}  // namespace sipline::sip
