// The ground-wrench family (private to sip): the root contact's rows on the wrench the root link
// receives from the ground, at the sole frame in sole axes (F, M) (docs/method.md, section 2):
//   friction          mu^2 Fz^2 - Fx^2 - Fy^2 >= 0   (the exact cone)
//   friction_pyramid  coef . (Fx, Fy, Fz) >= 0       (one face of the inscribed pyramid)
//   normal_force      Fz >= f_min
//   zmp_x_min         -My - x_min Fz >= 0            (the ZMP in the support polygon,
//   division-free) zmp_x_max         x_max Fz + My >= 0 zmp_y_min         Mx - y_min Fz >= 0
//   zmp_y_max         y_max Fz - Mx >= 0
// Every one reads the root wrench, hence every joint; each is affine in the inertial parameters
// but the cone (UncertainPolicy::cone_corners).
#pragma once

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "rows/row_inputs.hpp"

namespace sipline::sip::detail {

// Face k of the n-sided friction pyramid inscribed in the cone |F_t| <= mu F_z:
// coef . (F_x, F_y, F_z) >= 0, coef = (-cos a_k, -sin a_k, mu cos(pi / n) (1 - 1e-12)), a_k =
// 2 pi k / n (docs/method.md, section 2). The face's distance mu cos(pi / n) F_z from the axis
// puts the polygon's corners on the cone; the relative 1e-12 keeps the pyramid of the rounded
// coefficients (each within 1e-16 of its value) inside the cone.
inline std::array<double, 3> pyramidFace(double mu, int n, int k) {
  const double a = 2.0 * std::numbers::pi * k / n;
  return {-std::cos(a), -std::sin(a), mu * std::cos(std::numbers::pi / n) * (1.0 - 1e-12)};
}

// The friction rows of a contact with coefficient mu (the least of its uncertain range) on frame
// `frame`: the cone (sides = 0) or the n-sided pyramid, named `prefix` ("friction", or
// "contact_friction[l_hand]") and `pyramid_prefix` + ".k". mg: the robot's weight [N].
inline std::vector<Row> frictionRows(RowType cone, RowType pyramid, const std::string& prefix,
                                     const std::string& pyramid_prefix, int frame, double mu,
                                     int sides, double mg) {
  std::vector<Row> rows;
  if (sides == 0) {
    rows.push_back(Row{.type = cone,
                       .name = prefix,
                       .lo = 0.0,
                       .hi = std::numeric_limits<double>::infinity(),
                       .scale = 1.0 / (mg * mg),
                       .frame = frame,
                       .mu = mu});
    return rows;
  }
  for (int k = 0; k < sides; ++k) {
    rows.push_back(Row{.type = pyramid,
                       .name = pyramid_prefix + "." + std::to_string(k),
                       .lo = 0.0,
                       .hi = std::numeric_limits<double>::infinity(),
                       .scale = 1.0 / mg,
                       .frame = frame,
                       .component = k,
                       .mu = mu,
                       .coef = pyramidFace(mu, sides, k)});
  }
  return rows;
}

// The root contact's normal-force and ZMP rows on sole frame `frame` (s: constraints.contact).
inline std::vector<Row> supportRows(const ContactSpec& s, int frame, double mg) {
  const double inf = std::numeric_limits<double>::infinity(), zs = 1.0 / (0.1 * mg);
  std::vector<Row> rows;
  rows.push_back(Row{.type = RowType::normal_force,
                     .name = "normal_force",
                     .lo = s.min_normal_force,
                     .hi = inf,
                     .scale = 1.0 / mg,
                     .frame = frame});
  const std::array<std::pair<RowType, double>, 4> zmp{{{RowType::zmp_x_min, s.zmp_x_min},
                                                       {RowType::zmp_x_max, s.zmp_x_max},
                                                       {RowType::zmp_y_min, s.zmp_y_min},
                                                       {RowType::zmp_y_max, s.zmp_y_max}}};
  for (const auto& [type, bound] : zmp) {
    rows.push_back(Row{.type = type,
                       .name = toString(type),
                       .lo = 0.0,
                       .hi = inf,
                       .scale = zs,
                       .frame = frame,
                       .zmp_bound = bound});
  }
  return rows;
}

// Every ground-wrench row reads the root wrench: every joint.
struct GroundWrenchSupport {
  static void support(const Row&, SupportMarks& marks) { marks.all(); }
};

struct FrictionConeRow : GroundWrenchSupport {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    const double mu2 = row.mu * row.mu;
    return mu2 * (in.force[2] * in.force[2]) - in.force[0] * in.force[0] -
           in.force[1] * in.force[1];
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    const double c = row.mu * row.mu;
    const auto& sw = in.sole_wrench;
    const auto& dsw = in.dsole_wrench;
    out.value = c * sw(2) * sw(2) - sw(0) * sw(0) - sw(1) * sw(1);
    out.d = 2.0 * c * sw(2) * dsw.row(2) - 2.0 * sw(0) * dsw.row(0) - 2.0 * sw(1) * dsw.row(1);
  }
};

struct FrictionPyramidRow : GroundWrenchSupport {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return row.coef[0] * in.force[0] + row.coef[1] * in.force[1] + row.coef[2] * in.force[2];
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    const auto& sw = in.sole_wrench;
    const auto& dsw = in.dsole_wrench;
    out.value = row.coef[0] * sw(0) + row.coef[1] * sw(1) + row.coef[2] * sw(2);
    out.d = row.coef[0] * dsw.row(0) + row.coef[1] * dsw.row(1) + row.coef[2] * dsw.row(2);
  }
};

struct NormalForceRow : GroundWrenchSupport {
  template <class S>
  static S value(const Row&, const RowInputs<S>& in) {
    return in.force[2];
  }
  static void node(const Row&, const NodeValues& in, NodeRow& out) {
    out.value = in.sole_wrench(2);
    out.d = in.dsole_wrench.row(2);
  }
};

// The ZMP in the support polygon, division-free (M = (Mx, My, Mz) at the sole).
struct ZmpXMinRow : GroundWrenchSupport {  // -My - x_min Fz
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return -in.moment[1] - row.zmp_bound * in.force[2];
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    const double c = row.zmp_bound;
    out.value = -in.sole_wrench(4) - c * in.sole_wrench(2);
    out.d = -in.dsole_wrench.row(4) - c * in.dsole_wrench.row(2);
  }
};

struct ZmpXMaxRow : GroundWrenchSupport {  // x_max Fz + My
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return row.zmp_bound * in.force[2] + in.moment[1];
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    const double c = row.zmp_bound;
    out.value = c * in.sole_wrench(2) + in.sole_wrench(4);
    out.d = c * in.dsole_wrench.row(2) + in.dsole_wrench.row(4);
  }
};

struct ZmpYMinRow : GroundWrenchSupport {  // Mx - y_min Fz
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return in.moment[0] - row.zmp_bound * in.force[2];
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    const double c = row.zmp_bound;
    out.value = in.sole_wrench(3) - c * in.sole_wrench(2);
    out.d = in.dsole_wrench.row(3) - c * in.dsole_wrench.row(2);
  }
};

struct ZmpYMaxRow : GroundWrenchSupport {  // y_max Fz - Mx
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    return row.zmp_bound * in.force[2] - in.moment[0];
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    const double c = row.zmp_bound;
    out.value = c * in.sole_wrench(2) - in.sole_wrench(3);
    out.d = c * in.dsole_wrench.row(2) - in.dsole_wrench.row(3);
  }
};

}  // namespace sipline::sip::detail
