// The analytic derivatives (rnea_derivatives.hpp) on the taylor layer's scalars: rigorous Taylor
// models of every derivative matrix over a time interval contain the same algorithm's results in
// long double (rounding ~1e-19 relative, far below the enclosures' widths) at sampled instants —
// what the optimiser's Jacobians of the Taylor coefficients will be built from.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sipline/dynamics.hpp"
#include "sipline/dynamics/rnea_derivatives.hpp"
#include "sipline/taylor.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;
using test::modelPath;

// q_j(t) = q0_j + amp_j sin(w_j t + phase_j) and its first two derivatives, for a Scalar t.
template <class S>
VectorX<S> sineAt(const test::Trajectory& tr, const S& t, int order) {
  using std::cos;
  using std::sin;
  VectorX<S> r(tr.q0.size());
  for (Eigen::Index j = 0; j < tr.q0.size(); ++j) {
    const S arg = tr.w(j) * t + tr.phase(j);
    const double k = std::pow(tr.w(j), order);
    if (order == 0) r(j) = tr.amp(j) * sin(arg) + tr.q0(j);
    if (order == 1) r(j) = (tr.amp(j) * k) * cos(arg);
    if (order == 2) r(j) = (-tr.amp(j) * k) * sin(arg);
  }
  return r;
}

// Every entry the derivatives produce, flattened: d tau / d (q, v, a), d root wrench / d (q, v,
// a), tree torques' derivatives (mimic joints), and per frame the Jacobian, rotation Jacobian,
// Jacobian time variation and velocity derivative.
template <class S>
std::vector<S> flatten(const Model& model, DerivativeData<S>& dd, const VectorX<S>& q,
                       const VectorX<S>& v, const VectorX<S>& a) {
  rneaDerivatives(model, dd, q, v, a);
  std::vector<S> r;
  const auto add = [&r](const auto& m) {
    for (Eigen::Index i = 0; i < m.size(); ++i) r.push_back(m(i));
  };
  add(dd.dtau_dq);
  add(dd.dtau_dv);
  add(dd.dtau_da);
  add(dd.dwrench_dq);
  add(dd.dwrench_dv);
  add(dd.dwrench_da);
  add(dd.dtree_tau_dq);
  for (int f = 0; f < model.numFrames(); ++f) {
    add(frameJacobian(model, dd, f));
    add(frameRotationJacobian(model, dd, f));
    add(frameJacobianTimeVariation(model, dd, f));
    add(frameVelocityDerivative(model, dd, f));
  }
  return r;
}

TEST(RneaDerivativesTaylor, RigorousEnclosuresContainPointDerivatives) {
  using TM = TaylorModel<8, RemainderMode::rigorous>;
  for (const auto& [file, root] :
       std::vector<std::pair<std::string, std::string>>{{modelPath("hrp2_like.urdf"), "r_sole"},
                                                        {modelPath("arm7.urdf"), ""},
                                                        {dataPath("gripper_mimic.urdf"), "tip"},
                                                        {dataPath("branchy.urdf"), "foot"}}) {
    const Model model = Model::fromUrdf(file, root);
    const test::Trajectory traj = test::Trajectory::random(model, 11, 0.6);
    const double t0 = 0.4, t1 = 0.5;
    const TM t = TM::identity(Interval(t0, t1));
    DerivativeData<TM> dd(model);
    const std::vector<TM> enclosure =
        flatten<TM>(model, dd, sineAt(traj, t, 0), sineAt(traj, t, 1), sineAt(traj, t, 2));
    DerivativeData<long double> ref_dd(model);
    double widest = 0.0;
    for (int k = 0; k <= 10; ++k) {
      const double tk = t0 + (t1 - t0) * k / 10.0;
      const long double tl = tk;
      const std::vector<long double> ref = flatten<long double>(
          model, ref_dd, sineAt(traj, tl, 0), sineAt(traj, tl, 1), sineAt(traj, tl, 2));
      ASSERT_EQ(ref.size(), enclosure.size());
      for (std::size_t i = 0; i < ref.size(); ++i) {
        const Interval e = evaluate(enclosure[i], tk);
        widest = std::max(widest, width(e) / (1.0 + std::abs(static_cast<double>(ref[i]))));
        ASSERT_TRUE(contains(e, static_cast<double>(ref[i])))
            << file << " entry " << i << " at t = " << tk << ": " << e << " does not contain "
            << static_cast<double>(ref[i]);
      }
    }
    // Containment must mean something: the enclosures are narrow (order 8 on 0.1 s).
    EXPECT_LT(widest, 1e-4) << file;
  }
}

}  // namespace
}  // namespace sipline
