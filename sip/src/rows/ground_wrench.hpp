// The ground-wrench family (private to sip): the root contact's rows on the wrench the root link
// receives from the ground, at the sole frame in sole axes (F, M) (docs/method.md, section 2):
//   friction          mu^2 Fz^2 - Fx^2 - Fy^2 >= 0   (the exact cone)
//   friction_pyramid  coef . (Fx, Fy, Fz) >= 0       (one face of the inscribed pyramid)
//   normal_force      Fz >= f_min
//   zmp_x_min         -My - x_min Fz >= 0            (the ZMP in the support polygon, no division)
//   zmp_x_max         x_max Fz + My >= 0
//   zmp_y_min         Mx - y_min Fz >= 0
//   zmp_y_max         y_max Fz - Mx >= 0
//   torsion           c_k . (F, M) >= 0              (face k of a rectangular sole's wrench cone:
//                                                    the moment about the normal, torsion: true)
// With cop_margin m the ZMP rows take the polygon shrunk by m (x_min + m, x_max - m, ...).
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

// The faces of the contact wrench cone of a rigid rectangular sole rect = {x0, x1, y0, y1} (its
// frame's x-y plane) whose corners each carry a force in the pyramid |f_x|, |f_y| <= m f_z, m =
// mu cos(pi / 4) (1 - 1e-12) (inscribed in the cone of mu), beyond its CoP rows (Caron, Pham,
// Nakamura, "Stability of surface contacts for humanoid robots", ICRA 2015, eq. 17; docs/method.md
// section 2, "Torsion"). With the wrench (F, M) at the frame's origin and tau = M - c x F at the
// rectangle's centre c, of half sides X, Y:
//   faces 0..3   m (X + Y) F_z - tau_z - s1 (Y F_x + m tau_x) - s2 (X F_y + m tau_y) >= 0
//   faces 4..7   m (X + Y) F_z + tau_z - s1 (Y F_x - m tau_x) - s2 (X F_y - m tau_y) >= 0
//   faces 8..11  (X + Y) (m F_z -+ F_x) >= 0, (X + Y) (m F_z -+ F_y) >= 0 (the pyramid)
// for (s1, s2) in {(1, 1), (1, -1), (-1, 1), (-1, -1)}: each face is coef . (F, M) >= 0. Together
// with the CoP rows they are exactly the wrenches of four such corner forces, so a wrench proven in
// them is one a rigid sole can take by Coulomb friction. The F_z coefficient is lowered by 1e-9 of
// m (X + Y): the other coefficients are within a few ulps of their values, so the rounded faces
// keep that set's inside (the rounding costs at most ~1e-15 (X + Y + |c|) (1 + mu) F_z where the
// friction and CoP rows hold).
inline std::array<std::array<double, 6>, 12> torsionFaces(const std::array<double, 4>& rect,
                                                          double mu) {
  const double m = mu * std::cos(std::numbers::pi / 4.0) * (1.0 - 1e-12);
  const double cx = 0.5 * (rect[0] + rect[1]), cy = 0.5 * (rect[2] + rect[3]);
  const double hx = 0.5 * (rect[1] - rect[0]), hy = 0.5 * (rect[3] - rect[2]);
  const double r = m * (hx + hy), safe = 1e-9 * r;
  std::array<std::array<double, 6>, 12> faces{};
  const std::array<std::pair<double, double>, 4> signs{{{1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};
  // tau_x = M_x - c_y F_z, tau_y = M_y + c_x F_z, tau_z = M_z + c_y F_x - c_x F_y.
  for (std::size_t k = 0; k < 4; ++k) {
    const auto [s1, s2] = signs[k];
    faces[k] = {-cy - s1 * hy, cx - s2 * hx, r + s1 * m * cy - s2 * m * cx - safe,
                -s1 * m,       -s2 * m,      -1.0};
    faces[k + 4] = {cy - s1 * hy, -cx - s2 * hx, r - s1 * m * cy + s2 * m * cx - safe,
                    s1 * m,       s2 * m,        1.0};
  }
  const double l = hx + hy;
  faces[8] = {-l, 0.0, r - safe, 0.0, 0.0, 0.0};
  faces[9] = {l, 0.0, r - safe, 0.0, 0.0, 0.0};
  faces[10] = {0.0, -l, r - safe, 0.0, 0.0, 0.0};
  faces[11] = {0.0, l, r - safe, 0.0, 0.0, 0.0};
  return faces;
}

// The torsion rows of a rectangular sole `rect` with friction mu (the least of its range) on frame
// `frame`, of type `type`, named `prefix` + ".k", scaled as the ZMP rows (1 / (0.1 m g)).
inline std::vector<Row> torsionRows(RowType type, const std::string& prefix, int frame,
                                    const std::array<double, 4>& rect, double mu, double mg) {
  std::vector<Row> rows;
  const auto faces = torsionFaces(rect, mu);
  for (std::size_t k = 0; k < faces.size(); ++k) {
    rows.push_back(Row{.type = type,
                       .name = prefix + "." + std::to_string(k),
                       .lo = 0.0,
                       .hi = std::numeric_limits<double>::infinity(),
                       .scale = 1.0 / (0.1 * mg),
                       .frame = frame,
                       .component = static_cast<int>(k),
                       .mu = mu,
                       .wrench_coef = faces[k]});
  }
  return rows;
}

// The root contact's normal-force and ZMP rows on sole frame `frame` (s: constraints.contact),
// the ZMP's polygon shrunk by s.cop_margin.
inline std::vector<Row> supportRows(const ContactSpec& s, int frame, double mg) {
  const double inf = std::numeric_limits<double>::infinity(), zs = 1.0 / (0.1 * mg);
  std::vector<Row> rows;
  rows.push_back(Row{.type = RowType::normal_force,
                     .name = "normal_force",
                     .lo = s.min_normal_force,
                     .hi = inf,
                     .scale = 1.0 / mg,
                     .frame = frame});
  const double m = s.cop_margin;
  const std::array<std::pair<RowType, double>, 4> zmp{{{RowType::zmp_x_min, s.zmp_x_min + m},
                                                       {RowType::zmp_x_max, s.zmp_x_max - m},
                                                       {RowType::zmp_y_min, s.zmp_y_min + m},
                                                       {RowType::zmp_y_max, s.zmp_y_max - m}}};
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

// A face of the sole's wrench cone: coef . (F, M) (torsionFaces).
struct TorsionRow : GroundWrenchSupport {
  template <class S>
  static S value(const Row& row, const RowInputs<S>& in) {
    const auto& c = row.wrench_coef;
    return c[0] * in.force[0] + c[1] * in.force[1] + c[2] * in.force[2] + c[3] * in.moment[0] +
           c[4] * in.moment[1] + c[5] * in.moment[2];
  }
  static void node(const Row& row, const NodeValues& in, NodeRow& out) {
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> c(row.wrench_coef.data());
    out.value = c.dot(in.sole_wrench);
    out.d = c.transpose() * in.dsole_wrench;
  }
};

}  // namespace sipline::sip::detail
