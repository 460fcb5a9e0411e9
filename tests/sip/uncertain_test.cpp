// Uncertain parameters (problem key `uncertain`, docs/method.md section 9): the payload model
// against an independent oracle (the payload as a URDF link), the box certificate against the
// true rows at parameter values inside the box (long-double Newton-Euler), the verdicts of the
// corner split, and the errors of bad input.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <random>
#include <sstream>

#include "../dynamics/reference_dynamics.hpp"
#include "certify/offset_box.hpp"
#include "test_support.hpp"

namespace sipline::sip {
namespace {

using test::dataPath;
using test::dataSpec;
using ::testing::HasSubstr;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The kick test problem with a payload of [lo, hi] kg at the right hand, `offset` in its frame.
ProblemSpec payloadSpec(double lo, double hi, const Eigen::Vector3d& offset) {
  ProblemSpec spec = dataSpec("kick_continuous.yaml");
  PayloadSpec pl;
  pl.frame = "r_hand";
  pl.lo = lo;
  pl.hi = hi;
  pl.offset = offset;
  spec.uncertain.payloads.push_back(pl);
  return spec;
}

const Eigen::Vector3d kOffset(0.02, -0.01, -0.06);

TEST(Uncertain, APayloadIsAFixedLinkOfItsMass) {
  const Problem p(payloadSpec(0.2, 1.5, kOffset));
  ASSERT_EQ(p.uncertainParameters().size(), 1u);
  EXPECT_EQ(p.uncertainParameters()[0].name, "payload[r_hand].mass");
  EXPECT_DOUBLE_EQ(p.uncertainParameters()[0].nominal, 0.85);
  EXPECT_EQ(p.numCorners(), 2);
  // The oracle: the URDF with a link of mass m welded to r_hand at the offset.
  const std::string urdf = readText(p.spec().robot.urdf);
  const std::size_t end = urdf.rfind("</robot>");
  ASSERT_NE(end, std::string::npos);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double m : {0.2, 0.85, 1.5}) {
    std::ostringstream link;
    link.precision(17);
    link << "<link name=\"payload\"><inertial><origin xyz=\"" << kOffset.x() << " " << kOffset.y()
         << " " << kOffset.z() << "\"/><mass value=\"" << m
         << "\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/>"
            "</inertial></link><joint name=\"payload_joint\" type=\"fixed\"><parent "
            "link=\"r_hand\"/><child link=\"payload\"/></joint>";
    const Model oracle =
        Model::fromUrdf(urdf.substr(0, end) + link.str() + "</robot>", p.spec().robot.root_link);
    const auto model = p.modelAt({m});
    EXPECT_NEAR(model->totalMass(), p.modelAt({0.2})->totalMass() + (m - 0.2), 1e-12);
    ASSERT_EQ(oracle.nv(), model->nv());
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd q(model->nv()), v(model->nv()), a(model->nv());
      for (int j = 0; j < model->nv(); ++j) {
        q[j] = 0.5 * u(rng);
        v[j] = u(rng);
        a[j] = 3.0 * u(rng);
      }
      Data<double> d(*model);
      const Eigen::VectorXd tau = rnea(*model, d, q, v, a);
      const auto ref = sipline::test::referenceRnea(oracle, q, v, a);
      for (int j = 0; j < model->nv(); ++j) {
        const int jo = oracle.jointIndex(model->joints()[static_cast<std::size_t>(j)].name);
        EXPECT_NEAR(tau[j], static_cast<double>(ref.tau[jo]), 1e-9 * (1.0 + std::abs(tau[j])))
            << "m = " << m << ", joint " << model->joints()[static_cast<std::size_t>(j)].name;
      }
    }
  }
}

TEST(Uncertain, CornersMassScalesAndPointRanges) {
  ProblemSpec spec = payloadSpec(0.1, 1.0, Eigen::Vector3d::Zero());
  MassScaleSpec s;
  s.link = "CHEST_LINK1";
  s.lo = 0.9;
  s.hi = 1.2;
  spec.uncertain.mass_scales.push_back(s);
  PayloadSpec fixed;  // a point range: a fixed payload, no corner of its own
  fixed.frame = "l_hand";
  fixed.lo = fixed.hi = 0.3;
  spec.uncertain.payloads.push_back(fixed);
  const Problem p(spec);
  ASSERT_EQ(p.uncertainParameters().size(), 3u);
  EXPECT_EQ(p.uncertainParameters()[0].name, "mass_scale[CHEST_LINK1]");
  EXPECT_DOUBLE_EQ(p.uncertainParameters()[0].nominal, 1.0);
  EXPECT_EQ(p.numCorners(), 4);
  EXPECT_EQ(p.cornerValues(3), (std::vector<double>{1.2, 1.0, 0.3}));
  EXPECT_EQ(p.cornerValues(0), (std::vector<double>{0.9, 0.1, 0.3}));
  const Problem base(dataSpec("kick_continuous.yaml"));
  const int chest = [&] {
    for (int b = 0; b < base.model().numBodies(); ++b)
      if (base.model().body(b).name == "CHEST_LINK1") return b;
    return -1;
  }();
  ASSERT_GE(chest, 0);
  const auto m = p.modelAt({1.2, 0.0 + 0.1, 0.3});
  EXPECT_NEAR(m->body(chest).inertia.mass, 1.2 * base.model().body(chest).inertia.mass, 1e-12);
  EXPECT_NEAR(m->totalMass(),
              base.model().totalMass() + 0.2 * base.model().body(chest).inertia.mass + 0.4, 1e-9);
  // The nominal model is the problem's.
  EXPECT_NEAR(p.model().totalMass(), base.model().totalMass() + 0.55 + 0.3, 1e-9);
  // The planner's corner problems: the rows that depend on the parameters, named by corner.
  const Problem c = p.atCorner(3, true);
  ASSERT_FALSE(c.rows().empty());
  for (const Row& r : c.rows()) {
    EXPECT_TRUE(Problem::dependsOnParameters(r.type)) << r.name;
    EXPECT_THAT(r.name, HasSubstr("@{mass_scale[CHEST_LINK1]=1.2, payload[r_hand].mass=1, "
                                  "payload[l_hand].mass=0.3}"));
  }
  EXPECT_EQ(p.atCorner(1).rows().size(), p.rows().size());
  EXPECT_THROW((void)p.modelAt({1.3, 0.5, 0.3}), std::invalid_argument);
  EXPECT_EQ(p.parseParameterValues("payload[r_hand].mass=0.25", "--at"),
            (std::vector<double>{1.0, 0.25, 0.3}));
  for (const char* bad : {"payload[r_hand].mass=2", "nope=1", "payload[r_hand].mass", "=1",
                          "payload[r_hand].mass=x"}) {
    EXPECT_THROW((void)p.parseParameterValues(bad, "--at"), std::invalid_argument) << bad;
  }
}

// The box certificate of a hand-made kick with a payload of 0.1-2 kg holds for every payload in
// between: the torques and the normal force at dense instants, for payloads across the box, from
// an independent long-double Newton-Euler of the URDF's model with the payload, lie within the
// certified enclosures of their intervals.
TEST(Uncertain, TheBoxCertificateContainsTheRowsAtEveryPayload) {
  const double lo = 0.1, hi = 2.0;
  const Problem p(payloadSpec(lo, hi, kOffset));
  const Eigen::VectorXd x = test::feasibleKick(p);
  const Certificate c = certify(p, x, test::certifyOn(p, 2));
  ASSERT_EQ(c.parameters.size(), 1u);
  EXPECT_EQ(c.corners, 2);
  const BSpline spline = p.spline(x);
  const double duration = p.duration(x);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<double> masses = {lo, hi, 0.5 * (lo + hi)};
  for (int k = 0; k < 4; ++k) masses.push_back(lo + (hi - lo) * unit(rng));
  const int samples = test::kSanitized ? 150 : 1500;
  // The samples outside their entry's enclosure, and how many were checked.
  const auto misses = [&](const Certificate& cert, int* checked, std::string* first) {
    std::map<std::pair<std::string, int>, const CertificateEntry*> entry;
    for (const auto& e : cert.entries) entry[{e.constraint, e.interval}] = &e;
    int missed = 0;
    const auto check = [&](const std::string& row, int i, long double v, double t, double m) {
      const auto it = entry.find({row, i});
      if (it == entry.end()) return;
      ++*checked;
      const Interval& e = it->second->enclosure;
      if (v >= e.lower() && v <= e.upper()) return;
      if (missed++ == 0) {
        std::ostringstream s;
        s << row << " at t = " << t << ", m = " << m << ": " << static_cast<double>(v)
          << " outside [" << e.lower() << ", " << e.upper() << "]";
        *first = s.str();
      }
    };
    for (const double m : masses) {
      const auto model = p.modelAt({m});
      for (int s = 0; s <= samples; ++s) {
        const double t = duration * s / samples;
        const Eigen::VectorXd q = spline.evaluateAtTime(t, duration, 0);
        const Eigen::VectorXd v = spline.evaluateAtTime(t, duration, 1);
        const Eigen::VectorXd a = spline.evaluateAtTime(t, duration, 2);
        const auto ref = sipline::test::referenceRnea(*model, q, v, a);
        for (const int i : test::intervalsAt(p, t, duration)) {
          for (int j = 0; j < model->nv(); ++j)
            check("torque[" + model->joints()[static_cast<std::size_t>(j)].name + "]", i,
                  ref.tau[j], t, m);
          // The ground's normal force on the support sole (the root frame is the sole's).
          check("normal_force", i, ref.root_force.z(), t, m);
        }
      }
    }
    return missed;
  };
  int checked = 0;
  std::string first;
  EXPECT_EQ(misses(c, &checked, &first), 0) << first;
  // The same check catches a certificate of the nominal payload alone.
  int checked_nominal = 0;
  const Certificate nominal = certify(p, x, test::certifyOn(p, 2), true);
  EXPECT_TRUE(nominal.parameters.empty());
  EXPECT_GT(misses(nominal, &checked_nominal, &first), 0);
  EXPECT_GT(checked, 1000);
  // The box is wider than any one payload's: the hull over the corners.
  const Certificate at_lo = certify(p.atParameters({lo}), x, test::certifyOn(p, 2));
  ASSERT_EQ(at_lo.entries.size(), c.entries.size());
  int wider = 0;
  for (std::size_t k = 0; k < c.entries.size(); ++k) {
    const auto& box = c.entries[k].enclosure;
    const auto& pt = at_lo.entries[k].enclosure;
    EXPECT_LE(box.lower(), pt.lower()) << c.entries[k].constraint;
    EXPECT_GE(box.upper(), pt.upper()) << c.entries[k].constraint;
    if (c.entries[k].kind == "torque" && box.upper() - box.lower() > pt.upper() - pt.lower() + 1e-6)
      ++wider;
  }
  EXPECT_GT(wider, 0);
}

// A torque limit between what the lightest and the heaviest payload need: the certificate at the
// light payload proves it, the box certificate finds it violated at the heavy corner.
TEST(Uncertain, ThePointCertificateMissesWhatTheBoxFinds) {
  const double lo = 0.1, hi = 2.0;
  const Problem probe(payloadSpec(lo, hi, kOffset));
  const Eigen::VectorXd x = test::feasibleKick(probe);
  const auto opts = test::certifyOn(probe, 2);
  const Certificate light = certify(probe.atParameters({lo}), x, opts);
  const Certificate heavy = certify(probe.atParameters({hi}), x, opts);
  // The torque row the payload changes most: its largest |tau| over the motion at each payload.
  std::string joint;
  double need_lo = 0.0, need_hi = 0.0, gap = 0.0;
  for (const auto& m : probe.model().joints()) {
    double a = 0.0, b = 0.0;
    for (std::size_t k = 0; k < light.entries.size(); ++k) {
      if (light.entries[k].constraint != "torque[" + m.name + "]") continue;
      const auto mag = [](const Interval& e) {
        return std::max(std::abs(e.lower()), std::abs(e.upper()));
      };
      a = std::max(a, mag(light.entries[k].enclosure));
      b = std::max(b, mag(heavy.entries[k].enclosure));
    }
    if (b - a > gap) {
      gap = b - a;
      joint = m.name;
      need_lo = a;
      need_hi = b;
    }
  }
  ASSERT_GT(gap, 0.1) << "no torque row depends on the payload";
  ProblemSpec spec = payloadSpec(lo, hi, kOffset);
  spec.constraints.torque_limits.override_limits[joint] = 0.5 * (need_lo + need_hi);
  const Problem p(spec);
  const Certificate at_light = certify(p.atParameters({lo}), x, opts);
  const Certificate box = certify(p, x, opts);
  const auto status = [&](const Certificate& c) {
    Status worst = Status::proven;
    std::string corner;
    for (const auto& e : c.entries) {
      if (e.constraint != "torque[" + joint + "]") continue;
      if (e.status == Status::violated) {
        worst = Status::violated;
        corner = e.corner;
      }
    }
    return std::pair{worst, corner};
  };
  EXPECT_EQ(status(at_light).first, Status::proven) << joint;
  const auto [verdict, corner] = status(box);
  EXPECT_EQ(verdict, Status::violated) << joint;
  EXPECT_EQ(corner, "payload[r_hand].mass=2");
  EXPECT_GT(box.violated, 0);
}

// ---- a payload's offset box (docs/method.md, section 9) ----

// The kick test problem with a payload of [lo, hi] kg at the right hand anywhere in the box
// [box_lo, box_hi] of its frame.
ProblemSpec offsetBoxSpec(double lo, double hi, const Eigen::Vector3d& box_lo,
                          const Eigen::Vector3d& box_hi) {
  ProblemSpec spec = payloadSpec(lo, hi, 0.5 * (box_lo + box_hi));
  PayloadSpec& pl = spec.uncertain.payloads.back();
  pl.offset_box = true;
  pl.offset_lo = box_lo;
  pl.offset_hi = box_hi;
  return spec;
}

const Eigen::Vector3d kBoxLo(-0.02, -0.04, -0.12), kBoxHi(0.06, 0.02, 0.0);

TEST(Uncertain, AnOffsetBoxAddsItsAxesAsParameters) {
  const Problem p(parseProblem(
      readText(dataPath("kick_continuous.yaml")) +
          "\nuncertain:\n  payload: [{frame: r_hand, mass: [0.2, 1.5], offset: [[-0.02, 0.06], "
          "[-0.04, 0.02], [-0.12, 0]]}]\n",
      "u.yaml", SIPLINE_SIP_TEST_DATA));
  const auto& u = p.uncertainParameters();
  ASSERT_EQ(u.size(), 4u);
  EXPECT_EQ(u[0].name, "payload[r_hand].mass");
  EXPECT_EQ(u[0].offset_axis, -1);
  const char* names[] = {"payload[r_hand].offset.x", "payload[r_hand].offset.y",
                         "payload[r_hand].offset.z"};
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(u[static_cast<std::size_t>(a + 1)].name, names[a]);
    EXPECT_EQ(u[static_cast<std::size_t>(a + 1)].offset_axis, a);
    EXPECT_DOUBLE_EQ(u[static_cast<std::size_t>(a + 1)].lo, kBoxLo[a]);
    EXPECT_DOUBLE_EQ(u[static_cast<std::size_t>(a + 1)].hi, kBoxHi[a]);
    EXPECT_DOUBLE_EQ(u[static_cast<std::size_t>(a + 1)].nominal, 0.5 * (kBoxLo[a] + kBoxHi[a]));
  }
  EXPECT_EQ(p.numCorners(), 16);  // the planner's corners: the mass's and the box's
  EXPECT_EQ(p.cornerName(15),
            "payload[r_hand].mass=1.5, payload[r_hand].offset.x=0.06, "
            "payload[r_hand].offset.y=0.02, payload[r_hand].offset.z=0");
  // The model at (m, c) is the fixed payload's model at that offset.
  const Eigen::Vector3d c(0.01, -0.03, -0.05);
  const Problem fixed(payloadSpec(0.2, 1.5, c));
  const auto a = p.modelAt({0.7, c.x(), c.y(), c.z()});
  const auto b = fixed.modelAt({0.7});
  Eigen::VectorXd q = Eigen::VectorXd::Constant(a->nv(), 0.3), v = q, acc = q;
  Data<double> da(*a), db(*b);
  const Eigen::VectorXd ta = rnea(*a, da, q, v, acc), tb = rnea(*b, db, q, v, acc);
  EXPECT_LT((ta - tb).norm(), 1e-12 * (1.0 + tb.norm()));
  EXPECT_EQ(p.parseParameterValues("payload[r_hand].offset.z=-0.1", "--at"),
            (std::vector<double>{0.85, 0.5 * (kBoxLo.x() + kBoxHi.x()),
                                 0.5 * (kBoxLo.y() + kBoxHi.y()), -0.1}));
  EXPECT_THROW((void)p.parseParameterValues("payload[r_hand].offset.z=0.1", "--at"),
               std::invalid_argument);
}

// The range bound of the lifted models (degrees (N, 2, 2, 2)): random polynomials of degree <= 2
// in each offset variable, their values at random points and the box's corners in long double
// inside the bound, the bound no more than 10 % wider than the full tensor bound's (11^4
// coefficients, 4 splits) on these random polynomials (on the kick's rows they agree to 4
// digits), and a model of degree 3 in an offset refused.
TEST(Uncertain, TheQuadraticBernsteinBoundContainsTheLiftedPolynomial) {
  using TMN = TaylorModelN<10, 4>;
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const BoxDomain<4> box(std::array<Interval, 4>{Interval(0.2, 0.3), Interval(-1.0, 1.0),
                                                 Interval(-1.0, 1.0), Interval(-1.0, 1.0)});
  for (int trial = 0; trial < 20; ++trial) {
    TMN::Coefficients c{};
    for (int k = 0; k < TMN::kSize; ++k) {
      const auto& e = TMN::exponents(k);
      if (e[1] <= 2 && e[2] <= 2 && e[3] <= 2)
        c[static_cast<std::size_t>(k)] = u(rng) * std::pow(0.5, e[0]);
    }
    const TMN m(c, Interval(-1e-9, 1e-9), box);
    const Interval b = detail::quadraticBernsteinBound(m);
    const Interval full = bernsteinRange(m, 4).bound;
    long double lo = INFINITY, hi = -INFINITY;
    for (int s = 0; s < 2000; ++s) {
      std::array<long double, 4> x;
      for (auto& v : x) v = u(rng);
      if (s < 16) {  // the box's corners (in t and s)
        for (int a = 0; a < 4; ++a) x[static_cast<std::size_t>(a)] = (s >> a) & 1 ? 1.0L : -1.0L;
      }
      long double value = 0.0L;
      for (int k = 0; k < TMN::kSize; ++k) {
        const auto& e = TMN::exponents(k);
        long double term = c[static_cast<std::size_t>(k)];
        for (int a = 0; a < 4; ++a) {
          for (int p = 0; p < e[static_cast<std::size_t>(a)]; ++p)
            term *= x[static_cast<std::size_t>(a)];
        }
        value += term;
      }
      lo = std::min(lo, value);
      hi = std::max(hi, value);
      ASSERT_GE(value, b.lower()) << "trial " << trial;
      ASSERT_LE(value, b.upper()) << "trial " << trial;
    }
    EXPECT_LE(b.upper() - b.lower(), 1.1 * (full.upper() - full.lower())) << "trial " << trial;
    EXPECT_GE(b.upper() - b.lower(), static_cast<double>(hi - lo)) << "trial " << trial;
  }
  TMN::Coefficients cubic{};
  cubic[static_cast<std::size_t>(TMN::indexOf({0, 3, 0, 0}))] = 1.0;
  EXPECT_THROW((void)detail::quadraticBernsteinBound(TMN(cubic, Interval(0.0), box)),
               std::logic_error);
}

// The offset-box certificate holds for every payload mass and every offset in the box: the torques
// and the normal force at dense instants, for (m, c) sampled across the box (its corners, its
// centre, random points), from the independent long-double Newton-Euler of the model with the
// payload there, lie within the certified enclosures of their intervals. The same check finds
// misses in the certificate of the fixed payload at the box's centre.
TEST(Uncertain, TheOffsetBoxCertificateContainsTheRowsAtEveryOffset) {
  const double lo = 0.1, hi = 2.0;
  const Problem p(offsetBoxSpec(lo, hi, kBoxLo, kBoxHi));
  const Eigen::VectorXd x = test::feasibleKick(p);
  const auto opts = test::certifyOn(p, 2);
  const Certificate c = certify(p, x, opts);
  ASSERT_EQ(c.parameters.size(), 4u);
  EXPECT_EQ(c.corners, 2);  // the mass's; the box is proven whole at each
  EXPECT_THAT(certificateText(p.hash(), c), HasSubstr("corners+taylor_model_n"));
  const Problem centre(payloadSpec(lo, hi, 0.5 * (kBoxLo + kBoxHi)));
  const Certificate point = certify(centre, x, opts);
  ASSERT_EQ(point.entries.size(), c.entries.size());
  const BSpline spline = p.spline(x);
  const double duration = p.duration(x);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<double>> values;
  for (int k = 0; k < 16; ++k) {  // the box's corners
    values.push_back({(k & 1) ? hi : lo, (k & 2) ? kBoxHi.x() : kBoxLo.x(),
                      (k & 4) ? kBoxHi.y() : kBoxLo.y(), (k & 8) ? kBoxHi.z() : kBoxLo.z()});
  }
  for (int k = 0; k < 6; ++k) {
    std::vector<double> v = {lo + (hi - lo) * unit(rng)};
    for (int a = 0; a < 3; ++a) v.push_back(kBoxLo[a] + (kBoxHi[a] - kBoxLo[a]) * unit(rng));
    values.push_back(v);
  }
  const int samples = test::kSanitized ? 80 : 400;
  const auto misses = [&](const Certificate& cert, int* checked, std::string* first) {
    std::map<std::pair<std::string, int>, const CertificateEntry*> entry;
    for (const auto& e : cert.entries) entry[{e.constraint, e.interval}] = &e;
    int missed = 0;
    for (const auto& v : values) {
      const auto model = p.modelAt(v);
      for (int s = 0; s <= samples; ++s) {
        const double t = duration * s / samples;
        const auto ref = sipline::test::referenceRnea(*model, spline.evaluateAtTime(t, duration, 0),
                                                      spline.evaluateAtTime(t, duration, 1),
                                                      spline.evaluateAtTime(t, duration, 2));
        const auto check = [&](const std::string& row, int i, long double value) {
          const auto it = entry.find({row, i});
          if (it == entry.end()) return;
          ++*checked;
          const Interval& e = it->second->enclosure;
          if (value >= e.lower() && value <= e.upper()) return;
          if (missed++ == 0) {
            std::ostringstream o;
            o << row << " at t = " << t << ", m = " << v[0] << ", c = (" << v[1] << ", " << v[2]
              << ", " << v[3] << "): " << static_cast<double>(value) << " outside [" << e.lower()
              << ", " << e.upper() << "]";
            *first = o.str();
          }
        };
        for (const int i : test::intervalsAt(p, t, duration)) {
          for (int j = 0; j < model->nv(); ++j)
            check("torque[" + model->joints()[static_cast<std::size_t>(j)].name + "]", i,
                  ref.tau[j]);
          check("normal_force", i, ref.root_force.z());
        }
      }
    }
    return missed;
  };
  int checked = 0, checked_point = 0;
  std::string first, first_point;
  EXPECT_EQ(misses(c, &checked, &first), 0) << first;
  EXPECT_GT(checked, 10000);
  EXPECT_GT(misses(point, &checked_point, &first_point), 0);
  // The box's enclosures are wider than the centre's where the offset matters.
  int wider = 0;
  for (std::size_t k = 0; k < c.entries.size(); ++k) {
    const auto& box = c.entries[k].enclosure;
    const auto& pt = point.entries[k].enclosure;
    if (c.entries[k].kind == "torque" && box.upper() - box.lower() > pt.upper() - pt.lower() + 1e-3)
      ++wider;
  }
  EXPECT_GT(wider, 0);
}

// The friction cone over an uncertain box is certified at the box's corners (the cone is convex
// in the wrench where Fz >= 0 is proven): its enclosure is the corners' hull, so the certificate
// marks those entries one-sided ("lower") and claims only the lower end. Sampled inside the box
// (long-double Newton-Euler at random (m, c) and instants), the row is never below a proven entry's
// lower end; above the upper end it may be, which is why that end is not claimed. Every other
// entry, and every entry of a certificate without a ranged parameter, claims both ends.
TEST(Uncertain, FrictionEntriesOverABoxClaimOnlyTheirLowerEnd) {
  const double lo = 0.1, hi = 2.0;
  const Problem p(offsetBoxSpec(lo, hi, kBoxLo, kBoxHi));
  const Eigen::VectorXd x = test::feasibleKick(p);
  const Certificate c = certify(p, x, test::certifyOn(p, 2));
  std::map<int, const CertificateEntry*> friction;
  for (const auto& e : c.entries) {
    if (e.kind == "friction") {
      EXPECT_EQ(e.one_sided, "lower") << e.constraint << " interval " << e.interval;
      friction[e.interval] = &e;
    } else {
      EXPECT_EQ(e.one_sided, "") << e.constraint << " interval " << e.interval;
    }
  }
  ASSERT_FALSE(friction.empty());
  EXPECT_THAT(certificateText(p.hash(), c), HasSubstr("\"one_sided\": \"lower\""));
  // The mass range alone (corners only): the same cone, the same mark.
  const Problem mass_only(payloadSpec(lo, hi, Eigen::Vector3d(0.0, 0.0, -0.05)));
  for (const auto& e : certify(mass_only, x, test::certifyOn(mass_only, 2)).entries)
    EXPECT_EQ(e.one_sided, e.kind == "friction" ? "lower" : "") << e.constraint;
  // A point range is no box: both ends are claimed.
  const Problem fixed(payloadSpec(0.5, 0.5, Eigen::Vector3d(0.0, 0.0, -0.05)));
  for (const auto& e : certify(fixed, x, test::certifyOn(fixed, 2)).entries)
    EXPECT_EQ(e.one_sided, "") << e.constraint;

  const long double mu = p.spec().constraints.contact.friction;
  const BSpline spline = p.spline(x);
  const double duration = p.duration(x);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int points = test::kSanitized ? 6 : 24, samples = test::kSanitized ? 60 : 300;
  int checked = 0, below = 0, above = 0;
  long double worst_above = 0.0L;
  std::string first;
  for (int k = 0; k < points; ++k) {
    std::vector<double> v = {lo + (hi - lo) * unit(rng)};
    for (int a = 0; a < 3; ++a) v.push_back(kBoxLo[a] + (kBoxHi[a] - kBoxLo[a]) * unit(rng));
    const auto model = p.modelAt(v);
    for (int s = 0; s <= samples; ++s) {
      const double t = duration * s / samples;
      const auto ref = sipline::test::referenceRnea(*model, spline.evaluateAtTime(t, duration, 0),
                                                    spline.evaluateAtTime(t, duration, 1),
                                                    spline.evaluateAtTime(t, duration, 2));
      const auto& f = ref.root_force;
      const long double value = mu * mu * f.z() * f.z() - f.x() * f.x() - f.y() * f.y();
      for (const int i : test::intervalsAt(p, t, duration)) {
        const auto it = friction.find(i);
        if (it == friction.end() || it->second->status != Status::proven) continue;
        ++checked;
        const Interval& e = it->second->enclosure;
        if (value < e.lower() && below++ == 0) {
          std::ostringstream o;
          o << "friction at t = " << t << ", m = " << v[0] << ": " << static_cast<double>(value)
            << " below the claimed lower end " << e.lower();
          first = o.str();
        }
        if (value > e.upper()) {
          ++above;
          worst_above = std::max(worst_above, value - e.upper());
        }
      }
    }
  }
  EXPECT_EQ(below, 0) << first;
  EXPECT_GT(checked, test::kSanitized ? 300 : 1000);  // 6 x 61 samples under the sanitizers
  // Not claimed, so not asserted: how far inside the box the row exceeds the corners' hull.
  RecordProperty("samples_above_the_unclaimed_upper_end", above);
  RecordProperty("most_above_the_unclaimed_upper_end_N2",
                 std::to_string(static_cast<double>(worst_above)));
}

// A torque limit between what the fixed payload at the box's centre needs and what the box's
// worst offset needs: the fixed-offset certificate proves it, the box certificate finds it
// violated, with a witness offset in the box.
TEST(Uncertain, ThePointOffsetCertificateMissesWhatTheBoxFinds) {
  const double lo = 0.1, hi = 2.0;
  const Problem probe(offsetBoxSpec(lo, hi, kBoxLo, kBoxHi));
  const Eigen::VectorXd x = test::feasibleKick(probe);
  const auto opts = test::certifyOn(probe, 2);
  const Problem centre_probe(payloadSpec(lo, hi, 0.5 * (kBoxLo + kBoxHi)));
  const Certificate at_centre = certify(centre_probe, x, opts);
  // What each torque needs: at the centre (its certificate's enclosures), and over the box
  // (sampled at its corners with the heavy payload).
  const BSpline spline = probe.spline(x);
  const double duration = probe.duration(x);
  const auto& joints = probe.model().joints();
  std::vector<double> need_box(joints.size(), 0.0);
  for (int k = 0; k < 8; ++k) {
    const auto model =
        probe.modelAt({hi, (k & 1) ? kBoxHi.x() : kBoxLo.x(), (k & 2) ? kBoxHi.y() : kBoxLo.y(),
                       (k & 4) ? kBoxHi.z() : kBoxLo.z()});
    Data<double> d(*model);
    for (int s = 0; s <= 400; ++s) {
      const double t = duration * s / 400;
      const Eigen::VectorXd tau =
          rnea(*model, d, spline.evaluateAtTime(t, duration, 0),
               spline.evaluateAtTime(t, duration, 1), spline.evaluateAtTime(t, duration, 2));
      for (std::size_t j = 0; j < joints.size(); ++j)
        need_box[j] = std::max(need_box[j], std::abs(tau[static_cast<Eigen::Index>(j)]));
    }
  }
  std::string joint;
  double need_centre = 0.0, need_worst = 0.0, gap = 0.0;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    double a = 0.0;
    for (const auto& e : at_centre.entries) {
      if (e.constraint != "torque[" + joints[j].name + "]") continue;
      a = std::max({a, std::abs(e.enclosure.lower()), std::abs(e.enclosure.upper())});
    }
    if (need_box[j] - a > gap) {
      gap = need_box[j] - a;
      joint = joints[j].name;
      need_centre = a;
      need_worst = need_box[j];
    }
  }
  ASSERT_GT(gap, 0.05) << "no torque row depends on the offset";
  const double limit = 0.5 * (need_centre + need_worst);
  ProblemSpec spec = offsetBoxSpec(lo, hi, kBoxLo, kBoxHi);
  spec.constraints.torque_limits.override_limits[joint] = limit;
  ProblemSpec fixed_spec = payloadSpec(lo, hi, 0.5 * (kBoxLo + kBoxHi));
  fixed_spec.constraints.torque_limits.override_limits[joint] = limit;
  const Certificate fixed = certify(Problem(fixed_spec), x, opts);
  const Certificate box = certify(Problem(spec), x, opts);
  const auto verdict = [&](const Certificate& c, std::string* corner) {
    Status worst = Status::proven;
    for (const auto& e : c.entries) {
      if (e.constraint != "torque[" + joint + "]") continue;
      if (e.status == Status::violated) {
        worst = Status::violated;
        *corner = e.corner;
      } else if (e.status == Status::undecided && worst == Status::proven) {
        worst = Status::undecided;
      }
    }
    return worst;
  };
  std::string corner;
  EXPECT_EQ(verdict(fixed, &corner), Status::proven) << joint << " limit " << limit;
  EXPECT_EQ(verdict(box, &corner), Status::violated) << joint << " limit " << limit;
  EXPECT_THAT(corner, HasSubstr("payload[r_hand].mass=2, payload[r_hand].offset.x="));
}

TEST(Uncertain, FrictionRangesTakeTheirLowerEnd) {
  ProblemSpec spec = dataSpec("kick_continuous.yaml");
  FrictionRangeSpec f;
  f.contact = spec.constraints.contact.frame;
  f.lo = 0.4;
  f.hi = 0.9;
  spec.uncertain.frictions.push_back(f);
  const Problem p(spec);
  EXPECT_TRUE(p.uncertainParameters().empty());
  EXPECT_EQ(p.numCorners(), 1);
  bool seen = false;
  for (const Row& r : p.rows()) {
    if (r.type != RowType::friction) continue;
    seen = true;
    EXPECT_DOUBLE_EQ(r.mu, 0.4);
  }
  EXPECT_TRUE(seen);
}

std::string kickWith(const std::string& uncertain) {
  std::string text = readText(dataPath("kick_continuous.yaml"));
  return text + "\nuncertain:\n" + uncertain;
}

void expectError(const std::string& yaml, const std::string& what) {
  try {
    const Problem p(parseProblem(yaml, "u.yaml", SIPLINE_SIP_TEST_DATA));
    ADD_FAILURE() << "accepted: " << what;
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr(what)) << yaml;
    EXPECT_THAT(e.what(), HasSubstr("u.yaml:")) << e.what();
  }
}

TEST(Uncertain, BadInputIsRefusedNamingItsPlace) {
  expectError(kickWith("  payload: [{frame: r_hand, mass: [1.0, 0.5]}]\n"), "lo <= hi");
  expectError(kickWith("  payload: [{frame: r_hand, mass: [0.5]}]\n"), "expected a range");
  expectError(kickWith("  payload: [{frame: r_hand, mass: [-1, 0.5]}]\n"), "must lie in");
  expectError(kickWith("  payload: [{frame: r_hand, mass: [0.1, .nan]}]\n"), "NaN");
  expectError(kickWith("  payload: [{frame: r_hand, mass: [0.1, 1], nominal: 2}]\n"),
              "uncertain.payload[0].nominal");
  expectError(kickWith("  payload: [{frame: nowhere, mass: [0.1, 1]}]\n"),
              "unknown frame 'nowhere'");
  expectError(kickWith("  payload: [{frame: r_hand, mass: [0.1, 1], zzz: 1}]\n"), "unknown key");
  expectError(kickWith("  payload: [{frame: r_hand, mass: [0.1, 1], offset: [0, 0]}]\n"),
              "uncertain.payload[0].offset");
  expectError(kickWith("  mass_scale: [{link: r_hand, scale: [0.9, 1.1]}]\n"),
              "welded by fixed joints into body");
  expectError(kickWith("  mass_scale: [{link: nope, scale: [0.9, 1.1]}]\n"), "unknown link 'nope'");
  expectError(kickWith("  friction: [{contact: l_sole, mu: [0.4, 0.8]}]\n"),
              "unknown contact 'l_sole'");
  expectError(kickWith("  friction: [{contact: r_sole, mu: [0.2, 0.5]}]\n"),
              "must contain its coefficient");
  expectError(kickWith("  friction: [{contact: r_sole, mu: [0, 0.8]}]\n"), "must be > 0");
  expectError(kickWith("  plan: sometimes\n  payload: [{frame: r_hand, mass: [0.1, 1]}]\n"),
              "unknown value 'sometimes'");
  expectError(kickWith("  plan: corners\n"), "no parameter range");
  std::string many = "  payload:\n";
  for (const char* f :
       {"r_hand", "l_hand", "r_sole", "l_sole", "RARM_LINK3", "LARM_LINK3", "CHEST_LINK1"}) {
    many += "    - {frame: " + std::string(f) + ", mass: [0.1, 0.2]}\n";
  }
  expectError(kickWith(many), "at most 6");
}

TEST(Uncertain, BadOffsetBoxesAreRefusedNamingTheKey) {
  const auto box = [](const std::string& offset, const std::string& mass = "[0.1, 1]") {
    return kickWith("  payload: [{frame: r_hand, mass: " + mass + ", offset: " + offset + "}]\n");
  };
  expectError(box("[[0, 0.1], [0.1, 0], [0, 0]]"), "uncertain.payload[0].offset[1]");
  expectError(box("[[0, 0.1], [0.1, 0], [0, 0]]"), "empty range of axis y");
  expectError(box("[[0, .nan], [0, 0], [0, 0]]"), "NaN");
  expectError(box("[[0, .inf], [0, 0], [0, 0]]"), "finite");
  expectError(box("[[0, 0.1], [0, 0]]"), "uncertain.payload[0].offset");
  expectError(box("[[0, 0.1], [0], [0, 0]]"), "range [lo, hi] of axis y");
  expectError(box("[[0, 0.1], 0, [0, 0]]"), "uncertain.payload[0].offset[1]");
  expectError(box("[[0, 0.1], [0, 0], [0, 0]]", "[0.5, 0.5]"), "uncertain.payload[0].mass");
  expectError(kickWith("  payload:\n    - {frame: r_hand, mass: [0.1, 1], offset: [[0, 0.1], [0, "
                       "0], [0, 0]]}\n    - {frame: l_hand, mass: [0.1, 1], offset: [[0, 0.1], "
                       "[0, 0], [0, 0]]}\n"),
              "a second payload with an offset box");
}

}  // namespace
}  // namespace sipline::sip
