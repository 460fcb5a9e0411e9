// The dynamics algorithms on the taylor layer's scalars: sipline::Interval and
// sipline::TaylorModel<N> enclosures must contain the point results at sampled points of their
// domains. The reference is the same algorithm in long double along the same trajectory, whose
// own rounding (~1e-19 relative) is far below any enclosure's width.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "sipline/dynamics.hpp"
#include "sipline/taylor.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;
using test::modelPath;

// q_j(t) = q0_j + amp_j sin(w_j t + phase_j) and its derivatives, for any Scalar made from t.
struct SineTrajectory {
  Eigen::VectorXd q0, amp, w, phase;

  explicit SineTrajectory(const Model& model, unsigned seed) {
    const test::Trajectory t = test::Trajectory::random(model, seed, 0.6);
    q0 = t.q0;
    amp = t.amp;
    w = t.w;
    phase = t.phase;
  }

  // order 0..3: q, q', q'', q'''.
  template <class S>
  VectorX<S> at(const S& t, int order) const {
    using std::cos;
    using std::sin;
    VectorX<S> r(q0.size());
    for (Eigen::Index j = 0; j < q0.size(); ++j) {
      const S arg = w(j) * t + phase(j);
      const double k = std::pow(w(j), order);
      switch (order) {
        case 0:
          r(j) = amp(j) * sin(arg) + q0(j);
          break;
        case 1:
          r(j) = (amp(j) * k) * cos(arg);
          break;
        case 2:
          r(j) = (-amp(j) * k) * sin(arg);
          break;
        default:
          r(j) = (-amp(j) * k) * cos(arg);
          break;
      }
    }
    return r;
  }
};

// Everything one evaluation produces, stacked: tau, root wrench, every frame's translation and
// rotation, the contact constraints at the root, the centre of mass.
template <class S>
std::vector<S> outputs(const Model& model, Data<S>& data, const VectorX<S>& q, const VectorX<S>& v,
                       const VectorX<S>& a) {
  rnea(model, data, q, v, a);
  centerOfMass(model, data, q, v, a);
  updateFramePlacements(model, data);
  std::vector<S> r(data.tau.data(), data.tau.data() + data.tau.size());
  r.insert(r.end(), data.tree_tau.data(), data.tree_tau.data() + data.tree_tau.size());
  for (int k = 0; k < 3; ++k) r.push_back(data.root_wrench.linear(k));
  for (int k = 0; k < 3; ++k) r.push_back(data.root_wrench.angular(k));
  for (const Placement<S>& m : data.frame_placements) {
    for (int k = 0; k < 3; ++k) r.push_back(m.translation(k));
    for (int k = 0; k < 9; ++k) r.push_back(m.rotation(k));
  }
  const ContactConstraints<S> c =
      contactConstraints(data.root_wrench, 0.7, SupportRectangle{-0.09, 0.13, -0.06, 0.07});
  for (const S* x :
       {&c.normal, &c.friction, &c.zmp_x_lower, &c.zmp_x_upper, &c.zmp_y_lower, &c.zmp_y_upper}) {
    r.push_back(*x);
  }
  for (int k = 0; k < 3; ++k) r.push_back(data.com(k));
  for (int k = 0; k < 3; ++k) r.push_back(data.com_acceleration(k));
  for (int f = 0; f < model.numFrames(); ++f) {
    const Motion<S> fv = frameVelocity(model, data, f);
    for (int k = 0; k < 3; ++k) r.push_back(fv.linear(k));
  }
  return r;
}

struct ModelCase {
  std::string file;
  std::string root;
};

const std::vector<ModelCase>& cases() {
  static const std::vector<ModelCase> c = {{modelPath("hrp2_like.urdf"), "r_sole"},
                                           {dataPath("branchy.urdf"), "foot"},
                                           {dataPath("sparse_chain.urdf"), "l7"},
                                           {modelPath("arm7.urdf"), ""},
                                           // mimic joints (some reversed), massless links
                                           {dataPath("gripper_mimic.urdf"), "tip"},
                                           {dataPath("floating_biped.urdf"), "l_ankle"}};
  return c;
}

// Taylor models of q, q', q'' on one time interval: the enclosures of every output contain the
// long-double results at sampled instants.
template <int N, RemainderMode M>
void checkTaylorEnclosures(double t0, double t1) {
  using TM = TaylorModel<N, M>;
  for (const ModelCase& mc : cases()) {
    const Model model = Model::fromUrdf(mc.file, mc.root);
    const SineTrajectory traj(model, 17);
    const TM t = TM::identity(Interval(t0, t1));
    Data<TM> data(model);
    const std::vector<TM> enclosure =
        outputs<TM>(model, data, traj.at(t, 0), traj.at(t, 1), traj.at(t, 2));
    Data<long double> ref_data(model);
    double widest = 0.0;
    std::size_t widest_index = 0;
    for (int k = 0; k <= 20; ++k) {
      const double tk = t0 + (t1 - t0) * k / 20.0;
      const long double tl = tk;
      const std::vector<long double> ref =
          outputs<long double>(model, ref_data, traj.at(tl, 0), traj.at(tl, 1), traj.at(tl, 2));
      ASSERT_EQ(ref.size(), enclosure.size());
      for (std::size_t i = 0; i < ref.size(); ++i) {
        const Interval e = evaluate(enclosure[i], tk);
        const double relative = width(e) / (1.0 + std::abs(static_cast<double>(ref[i])));
        if (relative > widest) {
          widest = relative;
          widest_index = i;
        }
        ASSERT_TRUE(contains(e, static_cast<double>(ref[i])))
            << mc.file << " output " << i << " at t = " << tk << ": " << e << " does not contain "
            << static_cast<double>(ref[i]);
      }
    }
    // A guard against enclosures so wide that containment means nothing (observed: ~1e-9 for
    // order 10 on 0.1 s, ~1e-3 for order 5, relative to 1 + |value|).
    EXPECT_LT(widest, 1e-2) << mc.file << " output " << widest_index;
  }
}

TEST(TaylorScalar, Order5RigorousEnclosesPointResults) {
  checkTaylorEnclosures<5, RemainderMode::rigorous>(0.5, 0.6);
}

TEST(TaylorScalar, Order10RigorousEnclosesPointResults) {
  checkTaylorEnclosures<10, RemainderMode::rigorous>(0.5, 0.6);
  checkTaylorEnclosures<10, RemainderMode::rigorous>(1.2, 1.45);
}

TEST(TaylorScalar, Order10TruncationEnclosesPointResults) {
  // Without rounding errors in the remainder the enclosure is not a proof, but at these
  // magnitudes it still contains the true values.
  checkTaylorEnclosures<10, RemainderMode::truncation>(0.5, 0.6);
}

// One Data serves every time interval: nothing of a previous domain is read again.
TEST(TaylorScalar, DataIsReusableAcrossDomains) {
  using TM = TaylorModel<6, RemainderMode::rigorous>;
  for (const ModelCase& mc : cases()) {
    const Model model = Model::fromUrdf(mc.file, mc.root);
    const SineTrajectory traj(model, 3);
    Data<TM> data(model);
    Data<Dual<TM>> dual(model);
    for (const Interval& span : {Interval(0.0, 0.1), Interval(0.1, 0.2), Interval(0.7, 0.75)}) {
      const TM t = TM::identity(span);
      EXPECT_NO_THROW({
        outputs<TM>(model, data, traj.at(t, 0), traj.at(t, 1), traj.at(t, 2));
        rneaDerivative(model, dual, traj.at(t, 0), traj.at(t, 1), traj.at(t, 2), traj.at(t, 3));
      }) << mc.file;
      EXPECT_EQ(data.tau(0).domain(), TimeDomain(span));
    }
  }
}

// Without a remainder the polynomial is only an approximation: check that it is a close one.
TEST(TaylorScalar, Order10PolynomialApproximatesPointResults) {
  using TM = TaylorModel<10, RemainderMode::none>;
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  const SineTrajectory traj(model, 17);
  const TM t = TM::identity(Interval(0.5, 0.6));
  Data<TM> data(model);
  const std::vector<TM> poly =
      outputs<TM>(model, data, traj.at(t, 0), traj.at(t, 1), traj.at(t, 2));
  Data<long double> ref_data(model);
  for (double tk : {0.5, 0.53, 0.6}) {
    const long double tl = tk;
    const std::vector<long double> ref =
        outputs<long double>(model, ref_data, traj.at(tl, 0), traj.at(tl, 1), traj.at(tl, 2));
    for (std::size_t i = 0; i < ref.size(); ++i) {
      const double value = mid(evaluate(poly[i], tk));
      EXPECT_NEAR(value, static_cast<double>(ref[i]), 1e-9 * (1 + std::abs(double(ref[i]))));
    }
  }
}

// The time derivative of the torques as a rigorous Taylor model (rneaDerivative on
// Dual<TaylorModel>) contains the exact derivative (Dual<long double>) at sampled instants.
TEST(TaylorScalar, TorqueDerivativeEnclosesPointDerivative) {
  using TM = TaylorModel<8, RemainderMode::rigorous>;
  for (const ModelCase& mc : cases()) {
    const Model model = Model::fromUrdf(mc.file, mc.root);
    const SineTrajectory traj(model, 5);
    const double t0 = 0.2, t1 = 0.3;
    const TM t = TM::identity(Interval(t0, t1));
    Data<Dual<TM>> data(model);
    const TorqueDerivative<TM> d =
        rneaDerivative(model, data, traj.at(t, 0), traj.at(t, 1), traj.at(t, 2), traj.at(t, 3));
    Data<Dual<long double>> ref_data(model);
    for (int k = 0; k <= 10; ++k) {
      const double tk = t0 + (t1 - t0) * k / 10.0;
      const long double tl = tk;
      const TorqueDerivative<long double> ref = rneaDerivative(
          model, ref_data, traj.at(tl, 0), traj.at(tl, 1), traj.at(tl, 2), traj.at(tl, 3));
      for (int j = 0; j < model.nv(); ++j) {
        EXPECT_TRUE(contains(evaluate(d.tau(j), tk), static_cast<double>(ref.tau(j))));
        EXPECT_TRUE(contains(evaluate(d.tau_dot(j), tk), static_cast<double>(ref.tau_dot(j))))
            << mc.file << " joint " << j << " t " << tk << ": " << evaluate(d.tau_dot(j), tk)
            << " vs " << static_cast<double>(ref.tau_dot(j));
      }
      for (int k3 = 0; k3 < 3; ++k3) {
        EXPECT_TRUE(contains(evaluate(d.root_wrench_dot.linear(k3), tk),
                             static_cast<double>(ref.root_wrench_dot.linear(k3))));
        EXPECT_TRUE(contains(evaluate(d.root_wrench_dot.angular(k3), tk),
                             static_cast<double>(ref.root_wrench_dot.angular(k3))));
      }
    }
  }
}

// Intervals: a box of joint states encloses the results at every sampled point of the box.
TEST(TaylorScalar, IntervalBoxEnclosesSampledPoints) {
  for (const ModelCase& mc : cases()) {
    const Model model = Model::fromUrdf(mc.file, mc.root);
    const int n = model.nv();
    const SineTrajectory traj(model, 23);
    const Eigen::VectorXd q = traj.at(0.7, 0), v = traj.at(0.7, 1), a = traj.at(0.7, 2);
    const double radius = 1e-3;
    VectorX<Interval> qi(n), vi(n), ai(n);
    for (int j = 0; j < n; ++j) {
      qi(j) = Interval(q(j) - radius, q(j) + radius);
      vi(j) = Interval(v(j) - radius, v(j) + radius);
      ai(j) = Interval(a(j) - radius, a(j) + radius);
    }
    Data<Interval> data(model);
    const std::vector<Interval> box = outputs<Interval>(model, data, qi, vi, ai);
    std::mt19937 gen(1);
    std::uniform_real_distribution<double> u(-radius, radius);
    Data<long double> ref_data(model);
    for (int k = 0; k < 30; ++k) {
      VectorX<long double> qs(n), vs(n), as(n);
      for (int j = 0; j < n; ++j) {
        // Corners and interior points.
        const double sq = k < 2 ? (k == 0 ? -radius : radius) : u(gen);
        qs(j) = q(j) + sq;
        vs(j) = v(j) + (k < 2 ? sq : u(gen));
        as(j) = a(j) + (k < 2 ? sq : u(gen));
      }
      const std::vector<long double> ref = outputs<long double>(model, ref_data, qs, vs, as);
      for (std::size_t i = 0; i < ref.size(); ++i) {
        ASSERT_TRUE(contains(box[i], static_cast<double>(ref[i])))
            << mc.file << " output " << i << ": " << box[i] << " vs "
            << static_cast<double>(ref[i]);
      }
    }
  }
}

// Point intervals: the enclosure of the exact result of the double inputs, and tight.
TEST(TaylorScalar, PointIntervalsAreTight) {
  const Model model = Model::fromUrdf(modelPath("hrp2_like.urdf"), "r_sole");
  const int n = model.nv();
  const SineTrajectory traj(model, 2);
  const Eigen::VectorXd q = traj.at(0.3, 0), v = traj.at(0.3, 1), a = traj.at(0.3, 2);
  Data<Interval> data(model);
  const VectorX<Interval> qi = q.cast<Interval>(), vi = v.cast<Interval>(), ai = a.cast<Interval>();
  const std::vector<Interval> point = outputs<Interval>(model, data, qi, vi, ai);
  Data<long double> ref_data(model);
  const std::vector<long double> ref = outputs<long double>(
      model, ref_data, q.cast<long double>(), v.cast<long double>(), a.cast<long double>());
  for (std::size_t i = 0; i < ref.size(); ++i) {
    EXPECT_TRUE(contains(point[i], static_cast<double>(ref[i]))) << i;
    EXPECT_LT(width(point[i]), 1e-9 * (1 + std::abs(static_cast<double>(ref[i])))) << i;
  }
  (void)n;
}

}  // namespace
}  // namespace sipline
