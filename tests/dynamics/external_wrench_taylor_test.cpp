// External wrenches on the taylor layer's scalars: with time-varying contact wrenches as Taylor
// models (and intervals, and duals of Taylor models), the enclosures of the torques, the root
// wrench that remains and their time derivatives contain the long-double results at dense
// samples of the domain.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "sipline/dynamics.hpp"
#include "sipline/taylor.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;
using test::modelPath;

// q_j(t) = q0_j + amp_j sin(w_j t + phase_j) and its derivatives, for any Scalar made from t.
struct Motion1 {
  test::Trajectory traj;
  template <class S>
  VectorX<S> at(const S& t, int order) const {
    using std::cos;
    using std::sin;
    VectorX<S> r(traj.q0.size());
    for (Eigen::Index j = 0; j < r.size(); ++j) {
      const S arg = traj.w(j) * t + traj.phase(j);
      const double k = traj.amp(j) * std::pow(traj.w(j), order);
      switch (order) {
        case 0:
          r(j) = traj.amp(j) * sin(arg) + traj.q0(j);
          break;
        case 1:
          r(j) = k * cos(arg);
          break;
        case 2:
          r(j) = -k * sin(arg);
          break;
        default:
          r(j) = -k * cos(arg);
          break;
      }
    }
    return r;
  }
};

// Contact wrenches w_e(t) = base_e (1 + 0.5 sin(2 t + e)) at a few frames, and their rates.
struct Wrenches {
  std::vector<int> frames;
  std::vector<Eigen::Matrix<double, 6, 1>> base;

  Wrenches(const Model& model, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_int_distribution<int> pick(0, model.numFrames() - 1);
    for (int k = 0; k < 3; ++k) {
      frames.push_back(pick(gen));
      Eigen::Matrix<double, 6, 1> b;
      for (int i = 0; i < 6; ++i) b(i) = (i < 3 ? 300.0 : 40.0) * u(gen);
      base.push_back(b);
    }
  }
  template <class S>
  std::vector<ExternalWrench<S>> at(const S& t) const {
    using std::sin;
    std::vector<ExternalWrench<S>> r;
    for (std::size_t e = 0; e < frames.size(); ++e) {
      const S s = 1.0 + 0.5 * sin(2.0 * t + static_cast<double>(e));
      ExternalWrench<S> w;
      w.frame = frames[e];
      for (int i = 0; i < 3; ++i) {
        w.wrench.linear(i) = base[e](i) * s;
        w.wrench.angular(i) = base[e](i + 3) * s;
      }
      r.push_back(w);
    }
    return r;
  }
  template <class S>
  std::vector<ExternalWrench<Dual<S>>> dualAt(const S& t) const {
    using std::cos;
    using std::sin;
    std::vector<ExternalWrench<Dual<S>>> r;
    for (std::size_t e = 0; e < frames.size(); ++e) {
      const S s = 1.0 + 0.5 * sin(2.0 * t + static_cast<double>(e));
      const S ds = cos(2.0 * t + static_cast<double>(e));
      ExternalWrench<Dual<S>> w;
      w.frame = frames[e];
      for (int i = 0; i < 3; ++i) {
        w.wrench.linear(i) = Dual<S>(base[e](i) * s, base[e](i) * ds);
        w.wrench.angular(i) = Dual<S>(base[e](i + 3) * s, base[e](i + 3) * ds);
      }
      r.push_back(w);
    }
    return r;
  }
};

const std::vector<std::pair<std::string, std::string>>& models() {
  static const std::vector<std::pair<std::string, std::string>> m = {
      {modelPath("hrp2_like.urdf"), "r_sole"},
      {dataPath("branchy.urdf"), "foot"},
      {dataPath("gripper_mimic.urdf"), "tip"}};
  return m;
}

// tau, tree tau, root wrench and the root wrench at every root-body frame, stacked.
template <class S>
std::vector<S> outputs(const Model& model, Data<S>& data, const VectorX<S>& q, const VectorX<S>& v,
                       const VectorX<S>& a, const std::vector<ExternalWrench<S>>& ext) {
  rnea(model, data, q, v, a, ext);
  std::vector<S> r(data.tau.data(), data.tau.data() + data.tau.size());
  r.insert(r.end(), data.tree_tau.data(), data.tree_tau.data() + data.tree_tau.size());
  for (int k = 0; k < 3; ++k) r.push_back(data.root_wrench.linear(k));
  for (int k = 0; k < 3; ++k) r.push_back(data.root_wrench.angular(k));
  for (int f = 0; f < model.numFrames(); ++f) {
    if (model.frame(f).body != 0) continue;
    const Force<S> w = rootWrenchAt(model, data, f);
    for (int k = 0; k < 3; ++k) r.push_back(w.linear(k));
    for (int k = 0; k < 3; ++k) r.push_back(w.angular(k));
  }
  return r;
}

template <int N, RemainderMode M>
void checkTaylor(double t0, double t1, double guard) {
  using TM = TaylorModel<N, M>;
  for (const auto& [file, root] : models()) {
    const Model model = Model::fromUrdf(file, root);
    const Motion1 motion{test::Trajectory::random(model, 13, 0.6)};
    const Wrenches wrenches(model, 4);
    const TM t = TM::identity(Interval(t0, t1));
    Data<TM> data(model);
    const std::vector<TM> enc =
        outputs<TM>(model, data, motion.at(t, 0), motion.at(t, 1), motion.at(t, 2), wrenches.at(t));
    Data<long double> ref_data(model);
    double widest = 0.0;
    for (int k = 0; k <= 40; ++k) {
      const double tk = t0 + (t1 - t0) * k / 40.0;
      const long double tl = tk;
      const std::vector<long double> ref = outputs<long double>(
          model, ref_data, motion.at(tl, 0), motion.at(tl, 1), motion.at(tl, 2), wrenches.at(tl));
      ASSERT_EQ(ref.size(), enc.size());
      for (std::size_t i = 0; i < ref.size(); ++i) {
        const Interval e = evaluate(enc[i], tk);
        widest = std::max(widest, width(e) / (1.0 + std::abs(static_cast<double>(ref[i]))));
        ASSERT_TRUE(contains(e, static_cast<double>(ref[i])))
            << file << " output " << i << " at t = " << tk << ": " << e << " vs "
            << static_cast<double>(ref[i]);
      }
    }
    EXPECT_LT(widest, guard) << file;  // containment must not come from a useless width
  }
}

TEST(ExternalWrenchTaylor, Order10RigorousEnclosesPointResults) {
  checkTaylor<10, RemainderMode::rigorous>(0.2, 0.3, 1e-6);
}

TEST(ExternalWrenchTaylor, Order5RigorousEnclosesPointResults) {
  checkTaylor<5, RemainderMode::rigorous>(0.6, 0.7, 1e-2);
}

// The derivative: rneaDerivative on Dual<TaylorModel> with the wrenches' rates contains
// Dual<long double>'s exact values and derivatives.
TEST(ExternalWrenchTaylor, DerivativeEnclosesPointDerivative) {
  using TM = TaylorModel<8, RemainderMode::rigorous>;
  for (const auto& [file, root] : models()) {
    const Model model = Model::fromUrdf(file, root);
    const Motion1 motion{test::Trajectory::random(model, 6, 0.6)};
    const Wrenches wrenches(model, 9);
    const double t0 = 1.0, t1 = 1.1;
    const TM t = TM::identity(Interval(t0, t1));
    Data<Dual<TM>> data(model);
    const TorqueDerivative<TM> d =
        rneaDerivative(model, data, motion.at(t, 0), motion.at(t, 1), motion.at(t, 2),
                       motion.at(t, 3), wrenches.dualAt(t));
    Data<Dual<long double>> ref_data(model);
    for (int k = 0; k <= 20; ++k) {
      const double tk = t0 + (t1 - t0) * k / 20.0;
      const long double tl = tk;
      const TorqueDerivative<long double> ref =
          rneaDerivative(model, ref_data, motion.at(tl, 0), motion.at(tl, 1), motion.at(tl, 2),
                         motion.at(tl, 3), wrenches.dualAt(tl));
      for (int j = 0; j < model.nv(); ++j) {
        ASSERT_TRUE(contains(evaluate(d.tau(j), tk), static_cast<double>(ref.tau(j))));
        ASSERT_TRUE(contains(evaluate(d.tau_dot(j), tk), static_cast<double>(ref.tau_dot(j))))
            << file << " joint " << j << " t " << tk;
      }
      for (int i = 0; i < 3; ++i) {
        ASSERT_TRUE(contains(evaluate(d.root_wrench.linear(i), tk),
                             static_cast<double>(ref.root_wrench.linear(i))));
        ASSERT_TRUE(contains(evaluate(d.root_wrench_dot.linear(i), tk),
                             static_cast<double>(ref.root_wrench_dot.linear(i))));
        ASSERT_TRUE(contains(evaluate(d.root_wrench_dot.angular(i), tk),
                             static_cast<double>(ref.root_wrench_dot.angular(i))));
      }
    }
  }
}

// Intervals: a box of joint states and wrenches encloses the results at sampled points.
TEST(ExternalWrenchTaylor, IntervalBoxEnclosesSampledPoints) {
  for (const auto& [file, root] : models()) {
    const Model model = Model::fromUrdf(file, root);
    const int n = model.nv();
    const Motion1 motion{test::Trajectory::random(model, 23, 0.6)};
    const Wrenches wrenches(model, 2);
    const double radius = 1e-3;
    const Interval tbox(0.7 - radius, 0.7 + radius);
    VectorX<Interval> qi = motion.at(tbox, 0), vi = motion.at(tbox, 1), ai = motion.at(tbox, 2);
    Data<Interval> data(model);
    const std::vector<Interval> box = outputs<Interval>(model, data, qi, vi, ai, wrenches.at(tbox));
    Data<long double> ref_data(model);
    for (int k = 0; k <= 30; ++k) {
      const long double tl = 0.7L - radius + 2.0L * radius * k / 30.0L;
      const std::vector<long double> ref = outputs<long double>(
          model, ref_data, motion.at(tl, 0), motion.at(tl, 1), motion.at(tl, 2), wrenches.at(tl));
      for (std::size_t i = 0; i < ref.size(); ++i) {
        ASSERT_TRUE(contains(box[i], static_cast<double>(ref[i])))
            << file << " output " << i << ": " << box[i] << " vs " << static_cast<double>(ref[i]);
      }
    }
    (void)n;
  }
}

}  // namespace
}  // namespace sipline
