// Frames added to a model (Model::addFrame, placementFromXyzRpy): a sole declared on a robot
// whose URDF has only ankle links. Checked against the same frames written into the URDF as
// massless links on fixed joints (urdfdom reads their rpy, the URDF walk places them), and the
// rpy convention against rotation matrices written out by hand in long double.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "sipline/dynamics.hpp"
#include "test_util.hpp"

namespace sipline {
namespace {

using test::dataPath;

template <class F>
void expectInvalid(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception thrown";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const std::string& p : parts) {
      EXPECT_NE(what.find(p), std::string::npos) << "message '" << what << "' lacks '" << p << "'";
    }
  }
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Declared {
  const char* name;
  const char* parent;
  Eigen::Vector3d xyz, rpy;
};
// A frame on a frame (l_toe on l_sole) too.
const std::vector<Declared> kFrames = {
    {"r_sole", "r_ankle", {0.03, 0.0, -0.08}, {0.0, 0.0, 0.0}},
    {"l_sole", "l_ankle", {0.04, 0.01, -0.08}, {0.1, -0.2, 0.3}},
    {"l_toe", "l_sole", {0.1, -0.02, 0.01}, {-0.4, 0.25, 1.2}},
};

Model withAddedFrames(const std::string& root) {
  Model model = Model::fromUrdf(dataPath("ankle_biped.urdf"), root);
  for (const Declared& d : kFrames)
    model.addFrame(d.name, d.parent, placementFromXyzRpy(d.xyz, d.rpy));
  return model;
}

// The same frames as URDF links "NAME_ref" on fixed joints.
Model withUrdfFrames(const std::string& root) {
  std::string xml = readFile(dataPath("ankle_biped.urdf"));
  std::ostringstream extra;
  extra.precision(17);
  for (const Declared& d : kFrames) {
    const std::string parent = std::string(d.parent) == "l_sole" ? "l_sole_ref" : d.parent;
    extra << "<link name=\"" << d.name << "_ref\"/><joint name=\"" << d.name
          << "_fixed\" type=\"fixed\"><parent link=\"" << parent << "\"/><child link=\"" << d.name
          << "_ref\"/><origin xyz=\"" << d.xyz.x() << " " << d.xyz.y() << " " << d.xyz.z()
          << "\" rpy=\"" << d.rpy.x() << " " << d.rpy.y() << " " << d.rpy.z() << "\"/></joint>";
  }
  xml.replace(xml.find("</robot>"), 8, extra.str() + "</robot>");
  return Model::fromUrdf(xml, root);
}

TEST(AddFrame, MatchesTheFrameWrittenIntoTheUrdf) {
  for (const char* root : {"", "r_ankle", "l_ankle", "r_shin"}) {
    const Model model = withAddedFrames(root);
    const Model urdf = withUrdfFrames(root);
    ASSERT_EQ(model.nq(), 6);
    ASSERT_EQ(urdf.nq(), 6);
    EXPECT_EQ(model.numFrames(), 7 + 3);
    Data<double> data(model), udata(urdf);
    const test::Trajectory traj = test::Trajectory::random(model, 11u);
    for (double t : {0.0, 0.4, 1.3}) {
      // The joint order is the same in both models (fixed joints add no coordinate).
      const Eigen::VectorXd q = traj.q(t), v = traj.v(t), a = traj.a(t);
      forwardKinematics(model, data, q, v, a);
      forwardKinematics(urdf, udata, q, v, a);
      for (const Declared& d : kFrames) {
        const int f = model.frameIndex(d.name);
        const int uf = urdf.frameIndex(std::string(d.name) + "_ref");
        EXPECT_EQ(model.frame(f).body, urdf.frame(uf).body) << root << " " << d.name;
        EXPECT_EQ(model.frame(f).parent, d.parent);
        const Placement<double> m = framePlacement(model, data, f);
        const Placement<double> u = framePlacement(urdf, udata, uf);
        EXPECT_LT((m.translation - u.translation).cwiseAbs().maxCoeff(), 1e-14) << root << d.name;
        EXPECT_LT((m.rotation - u.rotation).cwiseAbs().maxCoeff(), 1e-14) << root << d.name;
        const Motion<double> mv = frameVelocity(model, data, f),
                             uv = frameVelocity(urdf, udata, uf);
        EXPECT_LT((mv.linear - uv.linear).norm(), 1e-13) << root << d.name;
        EXPECT_LT((mv.angular - uv.angular).norm(), 1e-13) << root << d.name;
        const Motion<double> ma = frameAcceleration(model, data, f);
        const Motion<double> ua = frameAcceleration(urdf, udata, uf);
        EXPECT_LT((ma.linear - ua.linear).norm(), 1e-12) << root << d.name;
        EXPECT_LT((ma.angular - ua.angular).norm(), 1e-12) << root << d.name;
        // And the parent's placement composed with the declared one, in long double.
        const Placement<double> pp = framePlacement(model, data, model.frameIndex(d.parent));
        const Placement<double> x = placementFromXyzRpy(d.xyz, d.rpy);
        const Eigen::Matrix3<long double> r =
            pp.rotation.cast<long double>() * x.rotation.cast<long double>();
        const Eigen::Vector3<long double> p =
            pp.rotation.cast<long double>() * x.translation.cast<long double>() +
            pp.translation.cast<long double>();
        EXPECT_LT(static_cast<double>((m.rotation.cast<long double>() - r).cwiseAbs().maxCoeff()),
                  1e-15);
        EXPECT_LT(
            static_cast<double>((m.translation.cast<long double>() - p).cwiseAbs().maxCoeff()),
            1e-15);
      }
    }
  }
}

TEST(AddFrame, RpyIsTheUrdfConvention) {
  // R = Rz(yaw) Ry(pitch) Rx(roll), entries written out (long double).
  for (const Eigen::Vector3d& rpy : {Eigen::Vector3d(0.1, -0.2, 0.3),
                                     Eigen::Vector3d(-2.0, 1.2, 3.0), Eigen::Vector3d(0, 0, 0)}) {
    const long double cr = std::cos(static_cast<long double>(rpy.x()));
    const long double sr = std::sin(static_cast<long double>(rpy.x()));
    const long double cp = std::cos(static_cast<long double>(rpy.y()));
    const long double sp = std::sin(static_cast<long double>(rpy.y()));
    const long double cy = std::cos(static_cast<long double>(rpy.z()));
    const long double sy = std::sin(static_cast<long double>(rpy.z()));
    Eigen::Matrix3<long double> r;
    r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
        -sp, cp * sr, cp * cr;
    const Placement<double> m = placementFromXyzRpy({1.0, -2.0, 0.5}, rpy);
    EXPECT_LT(static_cast<double>((m.rotation.cast<long double>() - r).cwiseAbs().maxCoeff()),
              1e-15);
    EXPECT_EQ(m.translation, Eigen::Vector3d(1.0, -2.0, 0.5));
  }
  expectInvalid([] { placementFromXyzRpy({0, 0, std::nan("")}, {0, 0, 0}); }, {"non-finite"});
  expectInvalid(
      [] {
        placementFromXyzRpy({0, 0, 0}, {0, std::numeric_limits<double>::infinity(), 0});
      },
      {"non-finite"});
}

TEST(AddFrame, BadInputIsAnErrorNamingTheFrame) {
  Model model = Model::fromUrdf(dataPath("ankle_biped.urdf"), "r_ankle");
  const Placement<double> id = Placement<double>::identity();
  const int before = model.numFrames();
  expectInvalid([&] { model.addFrame("r_shin", "r_ankle", id); },
                {"addFrame", "'r_shin'", "taken by a link", "ankle_biped.urdf"});
  model.addFrame("r_sole", "r_ankle", id);
  expectInvalid([&] { model.addFrame("r_sole", "pelvis", id); },
                {"'r_sole'", "taken by a frame added on 'r_ankle'"});
  expectInvalid([&] { model.addFrame("x", "r_foot", id); }, {"'x'", "unknown parent 'r_foot'"});
  expectInvalid([&] { model.addFrame("", "r_ankle", id); }, {"name is empty"});
  Placement<double> bad = id;
  bad.rotation(1, 2) = std::nan("");
  expectInvalid([&] { model.addFrame("y", "r_ankle", bad); }, {"'y'", "rotation", "non-finite"});
  bad = id;
  bad.translation.x() = std::numeric_limits<double>::infinity();
  expectInvalid([&] { model.addFrame("y", "r_ankle", bad); }, {"translation", "non-finite"});
  bad = id;
  bad.rotation *= 1.01;
  expectInvalid([&] { model.addFrame("y", "r_ankle", bad); }, {"'y'", "not orthonormal"});
  bad = id;
  bad.rotation(0, 1) = 1e-6;  // a rounded matrix from somewhere: still refused (1e-6 > 1e-9)
  expectInvalid([&] { model.addFrame("y", "r_ankle", bad); }, {"not orthonormal"});
  bad = id;
  bad.rotation(2, 2) = -1.0;
  expectInvalid([&] { model.addFrame("y", "r_ankle", bad); }, {"'y'", "reflection"});
  EXPECT_EQ(model.numFrames(), before + 1);  // nothing added by a failed call
  // Within the tolerance: accepted (rounding of a rotation given to 1e-12).
  bad = placementFromXyzRpy({0, 0, 0}, {0.3, 0.2, 0.1});
  bad.rotation(0, 0) += 1e-12;
  EXPECT_EQ(model.addFrame("z", "r_sole", bad), before + 1);
  // A Data built before the frames were added no longer fits the model.
  Data<double> old(Model::fromUrdf(dataPath("ankle_biped.urdf"), "r_ankle"));
  expectInvalid([&] { forwardKinematics(model, old, Eigen::VectorXd::Zero(6)); },
                {"forwardKinematics", "frames"});
}

TEST(AddFrame, SummaryListsAddedFrames) {
  const Model model = withAddedFrames("r_ankle");
  const ModelSummary s = model.summary();
  ASSERT_EQ(s.added_frames.size(), 3u);
  EXPECT_EQ(s.added_frames[1].name, "l_sole");
  EXPECT_EQ(s.added_frames[1].parent, "l_ankle");
  EXPECT_EQ(s.added_frames[2].body, "l_ankle");  // l_toe on l_sole moves with the l_ankle body
  EXPECT_NE(s.text().find("l_toe: on l_sole (body l_ankle)"), std::string::npos) << s.text();
}

}  // namespace
}  // namespace sipline
