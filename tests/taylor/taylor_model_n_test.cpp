// TaylorModelN<N, D>: Taylor models in several variables.
//
// The contract f(x) - P(s(x)) in R is checked exactly: at random points x of random boxes, f(x)
// and the polynomial P at s(x) = (x - c) / r are evaluated in 200-bit MPFR (not with sipline's
// arithmetic), for random expression trees of every operation, orders 1..10 and 1..4 variables.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sipline/taylor/taylor_model_n.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mpfr_reference.hpp"

namespace sipline::test {
namespace {

template <int N, int D, RemainderMode M = RemainderMode::rigorous>
using TMN = TaylorModelN<N, D, M>;

template <int D>
BoxDomain<D> randomBox(Rng& rng) {
  std::array<Interval, D> axes{};
  for (auto& a : axes) a = randomDomain(rng, (rng() % 2) != 0 ? Width::narrow : Width::wide);
  return BoxDomain<D>(axes);
}

// P(s(x)) exactly (to 200 bits), s_i = (x_i - c_i) / r_i in MPFR; *scale receives sum |c_k|.
template <class TM>
Mp polynomialAt(const TM& m, const std::array<double, TM::kVariables>& x, Mp* scale = nullptr) {
  constexpr int D = TM::kVariables;
  std::array<Mp, D> s;
  for (int i = 0; i < D; ++i) {
    const TimeDomain& a = m.domain().axis(i);
    s[i] = (Mp(x[i]) - Mp(a.center())) / Mp(a.halfWidth());
  }
  Mp v(0.0);
  for (int k = 0; k < TM::kSize; ++k) {
    Mp term(m.coefficients()[k]);
    if (scale != nullptr) *scale += abs(term);
    const auto& e = TM::exponents(k);
    for (int i = 0; i < D; ++i)
      if (e[i] > 0) term = term * pow(s[i], e[i]);
    v += term;
  }
  return v;
}

// A random expression tree in the variables x_0..x_{D-1}, evaluable on models and on Mp. Each
// node keeps the argument of sqrt, log and inv away from 0 by construction (2 + sin, 1.5 + cos,
// 1 + square): the true function is defined on the whole box.
struct Node {
  enum Op {
    var,
    cst,
    add,
    sub,
    mul,
    scale,
    sin,
    cos,
    exp,
    sqrt,
    log,
    inv,
    sq,
    pw,
    div,
    // The functions TaylorModelN has beside those (extended trees only).
    tan,
    atan,
    asin,
    acos,
    sinh,
    cosh,
    atan2_right,  // atan2(a, 1.5 + cos b): x > 0
    atan2_upper,  // atan2(1.5 + cos b, a): y > 0
    atan2_lower,  // atan2(-1.5 - cos b, a): y < 0
    atan2_left    // atan2(0.5 + 0.5 sin^2 b, -2 - sin a): x < 0 < y
  } op;
  int index = 0;   // var: the variable; pw: the power
  double c = 0.0;  // cst, scale
  std::shared_ptr<Node> a, b;
};
using Expr = std::shared_ptr<Node>;

Expr randomExpr(Rng& rng, int D, int depth, bool extended = false) {
  auto n = std::make_shared<Node>();
  if (depth == 0 || rng() % 5 == 0) {
    if (rng() % 4 == 0) {
      n->op = Node::cst;
      n->c = uniform(rng, -2.0, 2.0);
    } else {
      n->op = Node::var;
      n->index = static_cast<int>(rng() % static_cast<unsigned>(D));
    }
    return n;
  }
  static constexpr Node::Op kOps[] = {Node::add, Node::sub, Node::mul,  Node::scale, Node::sin,
                                      Node::cos, Node::exp, Node::sqrt, Node::log,   Node::inv,
                                      Node::sq,  Node::pw,  Node::div,  Node::mul,   Node::add};
  static constexpr Node::Op kExtended[] = {
      Node::tan,  Node::atan,        Node::asin,        Node::acos,        Node::sinh,
      Node::cosh, Node::atan2_right, Node::atan2_upper, Node::atan2_lower, Node::atan2_left,
      Node::add,  Node::mul,         Node::sin};
  n->op = extended ? kExtended[rng() % (sizeof kExtended / sizeof kExtended[0])]
                   : kOps[rng() % (sizeof kOps / sizeof kOps[0])];
  n->a = randomExpr(rng, D, depth - 1, extended);
  if (n->op == Node::add || n->op == Node::sub || n->op == Node::mul || n->op == Node::div ||
      n->op >= Node::atan2_right)
    n->b = randomExpr(rng, D, depth - 1, extended);
  n->c = uniform(rng, -1.5, 1.5);
  n->index = 2 + static_cast<int>(rng() % 3);
  return n;
}

// Evaluation, with the guards written the same way for both scalar types.
template <class T, class Var>
T eval(const Expr& e, const Var& variable) {
  switch (e->op) {
    case Node::var:
      return variable(e->index);
    case Node::cst:
      return T(e->c) + 0.0 * variable(0);
    case Node::add:
      return eval<T>(e->a, variable) + eval<T>(e->b, variable);
    case Node::sub:
      return eval<T>(e->a, variable) - eval<T>(e->b, variable);
    case Node::mul:
      return eval<T>(e->a, variable) * eval<T>(e->b, variable);
    case Node::div:
      return eval<T>(e->a, variable) / (2.0 + sin(eval<T>(e->b, variable)));
    case Node::scale:
      return eval<T>(e->a, variable) * e->c;
    case Node::sin:
      return sin(eval<T>(e->a, variable));
    case Node::cos:
      return cos(eval<T>(e->a, variable));
    case Node::exp:
      return exp(sin(eval<T>(e->a, variable)));
    case Node::sqrt:
      return sqrt(1.5 + cos(eval<T>(e->a, variable)));
    case Node::log:
      return log(2.0 + sin(eval<T>(e->a, variable)));
    case Node::inv:
      return inv(1.0 + square(eval<T>(e->a, variable)));
    case Node::sq:
      return square(eval<T>(e->a, variable));
    case Node::pw:
      return pow(sin(eval<T>(e->a, variable)), e->index);
    case Node::tan:
      return tan(0.7 * sin(eval<T>(e->a, variable)));
    case Node::atan:
      return atan(eval<T>(e->a, variable));
    case Node::asin:
      return asin(0.6 * sin(eval<T>(e->a, variable)));
    case Node::acos:
      return acos(0.6 * cos(eval<T>(e->a, variable)));
    case Node::sinh:
      return sinh(sin(eval<T>(e->a, variable)));
    case Node::cosh:
      return cosh(eval<T>(e->a, variable) * 0.5);
    case Node::atan2_right:
      return atan2(eval<T>(e->a, variable), 1.5 + cos(eval<T>(e->b, variable)));
    case Node::atan2_upper:
      return atan2(1.5 + cos(eval<T>(e->b, variable)), eval<T>(e->a, variable));
    case Node::atan2_lower:
      return atan2(-1.5 - cos(eval<T>(e->b, variable)), eval<T>(e->a, variable));
    case Node::atan2_left:
      return atan2(0.5 + 0.5 * sin(eval<T>(e->b, variable)) * sin(eval<T>(e->b, variable)),
                   -2.0 - sin(eval<T>(e->a, variable)));
  }
  return T(0.0);
}

struct Counts {
  long long checked = 0, skipped = 0;
};

// Random trees on random boxes: f(x) - P(s(x)) in R and f(x) in evaluate(x) at sampled points
// (the corners included).
template <int N, int D>
void checkContract(Counts& counts, int trees, unsigned seed, bool extended = false) {
  Rng rng(seed + 100u * N + D);
  Containment contract("TaylorModelN contract N=" + std::to_string(N) + " D=" + std::to_string(D));
  Containment evaluation("TaylorModelN evaluate N=" + std::to_string(N) +
                         " D=" + std::to_string(D));
  for (int tree = 0; tree < trees; ++tree) {
    const Expr e = randomExpr(rng, D, 3, extended);
    const BoxDomain<D> box = randomBox<D>(rng);
    TMN<N, D> m;
    try {
      m = eval<TMN<N, D>>(e, [&](int i) { return TMN<N, D>::variable(i, box); });
    } catch (const std::domain_error&) {
      ++counts.skipped;  // an intrinsic's argument bound reached 0: a refusal, never wrong
      continue;
    }
    for (int p = 0; p < 12; ++p) {
      std::array<double, D> x{};
      for (int i = 0; i < D; ++i) {
        const TimeDomain& a = box.axis(i);
        x[i] = p == 0 ? a.lower() : p == 1 ? a.upper() : uniform(rng, a.lower(), a.upper());
      }
      const Mp f = eval<Mp>(e, [&](int i) { return Mp(x[i]); });
      Mp scale(0.0);
      const Mp residual = f - polynomialAt(m, x, &scale);
      // The reference's own rounding (200 bits) as the only tolerance.
      const Mp tol = (scale + abs(f)) * 0x1p-180;
      contract.checkResidual(m.remainder(), residual, tol,
                             [&] { return "remainder " + toString(m.remainder()); });
      const Interval v = m.evaluate(x);
      evaluation.check(v, f, [&] { return "evaluate " + toString(v); });
      ++counts.checked;
    }
  }
  EXPECT_EQ(contract.misses(), 0) << "N=" << N << " D=" << D;
  EXPECT_EQ(evaluation.misses(), 0) << "N=" << N << " D=" << D;
}

TEST(TaylorModelN, MonomialsAreGradedLexicographicAndIndexed) {
  using T = TMN<4, 3>;
  static_assert(T::kSize == 35);
  int previous_degree = 0;
  for (int k = 0; k < T::kSize; ++k) {
    const auto& a = T::exponents(k);
    const int degree = a[0] + a[1] + a[2];
    EXPECT_GE(degree, previous_degree);
    previous_degree = degree;
    EXPECT_EQ(T::indexOf(a), k);
  }
  EXPECT_EQ(T::exponents(1), (std::array<int, 3>{1, 0, 0}));
  EXPECT_EQ(T::exponents(3), (std::array<int, 3>{0, 0, 1}));
  EXPECT_EQ(T::exponents(4), (std::array<int, 3>{2, 0, 0}));
  EXPECT_THROW(T::indexOf({3, 2, 0}), std::out_of_range);
  EXPECT_THROW(T::indexOf({-1, 0, 0}), std::out_of_range);
  EXPECT_EQ((TMN<10, 4>::kSize), 1001);
}

TEST(TaylorModelN, ProductOfVariablesIsExactAndPlaced) {
  const BoxDomain<2> box({Interval(1.0, 3.0), Interval(-1.0, 0.0)});
  const auto x = TMN<3, 2>::variable(0, box), y = TMN<3, 2>::variable(1, box);
  const auto p = x * y;  // (2 + s1)(-0.5 + 0.5 s2) = -1 - 0.5 s1 + s2 + 0.5 s1 s2 (up to the
  // outward rounding of the axes' centres and half-widths)
  EXPECT_NEAR(p.coefficient({0, 0}), -1.0, 1e-15);
  EXPECT_NEAR(p.coefficient({1, 0}), -0.5, 1e-15);
  EXPECT_NEAR(p.coefficient({0, 1}), 1.0, 1e-15);
  EXPECT_NEAR(p.coefficient({1, 1}), 0.5, 1e-15);
  EXPECT_EQ(p.coefficient({2, 0}), 0.0);
  EXPECT_LT(mag(p.remainder()), 1e-14);  // the rounding bound only
  // Truncation: x^2 y^2 at order 3 leaves its degree-4 term in the remainder.
  const auto q = square(x * y);
  EXPECT_GE(mag(q.remainder()), 0.25);
}

TEST(TaylorModelN, EveryOperationEnclosesInMpfr) {
  Counts counts;
  checkContract<1, 1>(counts, 40, 1);
  checkContract<5, 1>(counts, 40, 2);
  checkContract<10, 1>(counts, 40, 3);
  checkContract<1, 2>(counts, 40, 4);
  checkContract<4, 2>(counts, 40, 5);
  checkContract<10, 2>(counts, 30, 6);
  checkContract<3, 3>(counts, 40, 7);
  checkContract<6, 3>(counts, 25, 8);
  checkContract<2, 4>(counts, 40, 9);
  checkContract<5, 4>(counts, 15, 10);
  checkContract<10, 4>(counts, 4, 11);
  EXPECT_GT(counts.checked, 20 * counts.skipped) << counts.skipped << " trees refused";
  EXPECT_GT(counts.checked, 3000);
}

TEST(TaylorModelN, SubBoxEvaluationEncloses) {
  Rng rng(21);
  Containment check("TaylorModelN sub-box");
  for (int trial = 0; trial < 60; ++trial) {
    const BoxDomain<3> box = randomBox<3>(rng);
    const Expr e = randomExpr(rng, 3, 3);
    TMN<6, 3> m;
    try {
      m = eval<TMN<6, 3>>(e, [&](int i) { return TMN<6, 3>::variable(i, box); });
    } catch (const std::domain_error&) {
      continue;
    }
    std::array<Interval, 3> sub{};
    for (int i = 0; i < 3; ++i) {
      const double a = uniform(rng, box.axis(i).lower(), box.axis(i).upper());
      const double b = uniform(rng, box.axis(i).lower(), box.axis(i).upper());
      sub[i] = Interval(std::fmin(a, b), std::fmax(a, b));
    }
    const Interval v = m.evaluate(sub);
    for (int p = 0; p < 8; ++p) {
      std::array<double, 3> x{};
      for (int i = 0; i < 3; ++i) x[i] = uniform(rng, sub[i].lower(), sub[i].upper());
      check.check(v, eval<Mp>(e, [&](int i) { return Mp(x[i]); }), [&] { return toString(v); });
    }
  }
  EXPECT_EQ(check.misses(), 0);
  EXPECT_GT(check.checked(), 200);
}

TEST(TaylorModelN, CalculusAndSubstitutionEnclose) {
  Rng rng(31);
  Containment integral("TaylorModelN integral"), subst("TaylorModelN substitute"),
      deriv("TaylorModelN derivative");
  for (int trial = 0; trial < 40; ++trial) {
    const BoxDomain<2> box = randomBox<2>(rng);
    const auto x = TMN<8, 2>::variable(0, box), y = TMN<8, 2>::variable(1, box);
    const double a = uniform(rng, -1.0, 1.0), b = uniform(rng, -1.0, 1.0);
    // f = sin(a x + y) + x y^2: its integral over x in closed form.
    const auto f = sin(a * x + y) + x * square(y);
    const TimeDomain& X = box.axis(0);
    const auto fi = f.integral(0);
    // g = (x + y) / 2 stays in x's interval only when y's does; substitute x := clamp-free g
    // on the boxes where it does.
    for (int p = 0; p < 10; ++p) {
      const double yv = uniform(rng, box.axis(1).lower(), box.axis(1).upper());
      const double xv = uniform(rng, X.lower(), X.upper());
      const Mp x0(X.lower()), x1(X.upper()), Y(yv);
      Mp exact;
      if (a == 0.0) {
        exact = (x1 - x0) * sin(Y);
      } else {
        exact = (cos(Mp(a) * x0 + Y) - cos(Mp(a) * x1 + Y)) / Mp(a);
      }
      exact += (x1 * x1 - x0 * x0) / Mp(2.0) * Y * Y;
      const Interval vi = fi.evaluate(std::array<double, 2>{xv, yv});
      integral.check(vi, exact, [&] { return toString(vi); });
      // The derivative in y of the polynomial part encloses dP/dy exactly: check against
      // a central difference of P in MPFR with a tiny step (P is a polynomial: the difference's
      // error is below 1e-40 at this step, far under the double roundings).
      const auto fy = f.derivative(1);
      const Mp h(1e-30);
      std::array<Mp, 2> s{(Mp(xv) - Mp(X.center())) / Mp(X.halfWidth()),
                          (Mp(yv) - Mp(box.axis(1).center())) / Mp(box.axis(1).halfWidth())};
      const auto polyAt = [&](const TMN<8, 2>& m, const Mp& s0, const Mp& s1) {
        Mp v(0.0);
        for (int k = 0; k < TMN<8, 2>::kSize; ++k) {
          const auto& e = TMN<8, 2>::exponents(k);
          v += Mp(m.coefficients()[k]) * pow(s0, e[0]) * pow(s1, e[1]);
        }
        return v;
      };
      const Mp dpdy = (polyAt(f, s[0], s[1] + h) - polyAt(f, s[0], s[1] - h)) / (Mp(2.0) * h) /
                      Mp(box.axis(1).halfWidth());
      // Tolerance: the difference quotient's own error (h^2 times the third derivative, and the
      // 200-bit rounding amplified by 1 / h), far below the doubles' rounding the remainder bounds.
      deriv.checkResidual(fy.remainder(), dpdy - polyAt(fy, s[0], s[1]), Mp(1e-25),
                          [&] { return toString(fy.remainder()); });
    }
    // Substitution: x := mid(X) + rad(X) sin(b y) stays in X; compare with f at that x.
    const auto g = X.center() + (0.999 * X.halfWidth()) * sin(b * y);
    TMN<8, 2> fg;
    try {
      fg = f.substitute(0, g);
    } catch (const std::domain_error&) {
      continue;
    }
    for (int p = 0; p < 10; ++p) {
      const double yv = uniform(rng, box.axis(1).lower(), box.axis(1).upper());
      const double xv = uniform(rng, X.lower(), X.upper());  // fg does not depend on x
      const Mp Y(yv);
      const Mp gx = Mp(X.center()) + Mp(0.999 * X.halfWidth()) * sin(Mp(b) * Y);
      const Mp exact = sin(Mp(a) * gx + Y) + gx * Y * Y;
      const Interval v = fg.evaluate(std::array<double, 2>{xv, yv});
      subst.check(v, exact, [&] { return toString(v); });
    }
  }
  EXPECT_EQ(integral.misses(), 0);
  EXPECT_EQ(deriv.misses(), 0);
  EXPECT_EQ(subst.misses(), 0);
  EXPECT_GT(integral.checked(), 100);
  EXPECT_GT(subst.checked(), 100);
}

// D = 1 against the univariate models: the same float operations in the same order give the
// same coefficients bit for bit; the remainders differ where documented (the multivariate
// product bounds the truncated terms by magnitudes per degree, the univariate one keeps the
// sign of even powers; the univariate powers use the symmetric product).
TEST(TaylorModelN, OneVariableHasTheUnivariateCoefficients) {
  Rng rng(41);
  int compared = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Interval dom = randomDomain(rng, Width::wide);
    const Expr e = randomExpr(rng, 1, 3);
    TaylorModel<7> u;
    TMN<7, 1> m;
    try {
      u = eval<TaylorModel<7>>(e, [&](int) { return TaylorModel<7>::identity(dom); });
      m = eval<TMN<7, 1>>(e, [&](int) { return TMN<7, 1>::variable(0, BoxDomain<1>({dom})); });
    } catch (const std::domain_error&) {
      continue;
    }
    for (int k = 0; k <= 7; ++k) EXPECT_EQ(u.coefficients()[k], m.coefficients()[k]) << k;
    EXPECT_TRUE(std::isfinite(m.remainder().upper()));
    ++compared;
  }
  EXPECT_GT(compared, 20);
  // The same with tan, atan, asin, acos, sinh, cosh and atan2.
  compared = 0;
  for (int trial = 0; trial < 30; ++trial) {
    const Interval dom = randomDomain(rng, Width::wide);
    const Expr e = randomExpr(rng, 1, 3, true);
    TaylorModel<7> u;
    TMN<7, 1> m;
    try {
      u = eval<TaylorModel<7>>(e, [&](int) { return TaylorModel<7>::identity(dom); });
      m = eval<TMN<7, 1>>(e, [&](int) { return TMN<7, 1>::variable(0, BoxDomain<1>({dom})); });
    } catch (const std::domain_error&) {
      continue;
    }
    for (int k = 0; k <= 7; ++k) EXPECT_EQ(u.coefficients()[k], m.coefficients()[k]) << k;
    ++compared;
  }
  EXPECT_GT(compared, 15);
}

// The three remainder modes compute the same polynomial; none keeps R = 0, truncation's R lies
// within the rigorous one (the rigorous remainder adds the rounding terms to the same sums).
TEST(TaylorModelN, RemainderModesShareThePolynomial) {
  Rng rng(51);
  int compared = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const BoxDomain<2> box = randomBox<2>(rng);
    const Expr e = randomExpr(rng, 2, 3);
    using R = TMN<6, 2, RemainderMode::rigorous>;
    using T = TMN<6, 2, RemainderMode::truncation>;
    using Z = TMN<6, 2, RemainderMode::none>;
    R r;
    T t;
    Z z;
    try {
      r = eval<R>(e, [&](int i) { return R::variable(i, box); });
      t = eval<T>(e, [&](int i) { return T::variable(i, box); });
      z = eval<Z>(e, [&](int i) { return Z::variable(i, box); });
    } catch (const std::domain_error&) {
      continue;
    }
    for (int k = 0; k < R::kSize; ++k) {
      EXPECT_EQ(r.coefficients()[k], t.coefficients()[k]) << k;
      EXPECT_EQ(r.coefficients()[k], z.coefficients()[k]) << k;
    }
    EXPECT_EQ(z.remainder(), Interval(0.0));
    EXPECT_TRUE(contains(r.remainder(), t.remainder()))
        << toString(t.remainder()) << " not in " << toString(r.remainder());
    ++compared;
  }
  EXPECT_GT(compared, 30);
}

TEST(TaylorModelN, TheOtherFunctionsOfIntervalEncloseInMpfr) {
  // tan, atan, asin, acos, sinh, cosh and atan2 (each of its branches) in random trees.
  Counts counts;
  checkContract<1, 1>(counts, 40, 21, true);
  checkContract<5, 1>(counts, 40, 22, true);
  checkContract<10, 1>(counts, 40, 23, true);
  checkContract<2, 2>(counts, 40, 24, true);
  checkContract<6, 2>(counts, 40, 25, true);
  checkContract<10, 2>(counts, 20, 26, true);
  checkContract<4, 3>(counts, 25, 27, true);
  checkContract<3, 4>(counts, 15, 28, true);
  EXPECT_GT(counts.checked, 10 * counts.skipped) << counts.skipped << " trees refused";
  EXPECT_GT(counts.checked, 2000);
}

TEST(TaylorModelN, TheOtherFunctionsHaveTheirSeriesAndDomains) {
  using T = TMN<6, 2>;
  const BoxDomain<2> box({Interval(-0.3, 0.2), Interval(0.1, 0.4)});
  const auto x = T::variable(0, box), y = T::variable(1, box);
  Rng rng(31);
  Containment check("TaylorModelN functions at points");
  const auto at = [&](const T& m, const std::function<Mp(const Mp&, const Mp&)>& f) {
    for (int p = 0; p < 50; ++p) {
      const double a = uniform(rng, -0.3, 0.2), b = uniform(rng, 0.1, 0.4);
      check.check(m.evaluate(std::array<double, 2>{a, b}), f(Mp(a), Mp(b)),
                  [&] { return "at (" + describe(a) + ", " + describe(b) + ")"; });
    }
    EXPECT_LT(width(m.remainder()), 0.1);  // order 6 on a box of width 0.5
  };
  at(tan(x + y), [](const Mp& a, const Mp& b) { return tan(a + b); });
  at(atan(3.0 * x * y), [](const Mp& a, const Mp& b) { return atan(3.0 * a * b); });
  at(asin(x + y), [](const Mp& a, const Mp& b) { return asin(a + b); });
  at(acos(x - y), [](const Mp& a, const Mp& b) { return acos(a - b); });
  at(sinh(x + 2.0 * y), [](const Mp& a, const Mp& b) { return sinh(a + 2.0 * b); });
  at(cosh(x * y + 1.0), [](const Mp& a, const Mp& b) { return cosh(a * b + 1.0); });
  at(atan2(y, x + 1.0), [](const Mp& a, const Mp& b) { return atan2(b, a + 1.0); });
  at(atan2(y + 1.0, x), [](const Mp& a, const Mp& b) { return atan2(b + 1.0, a); });
  at(atan2(-y - 1.0, x), [](const Mp& a, const Mp& b) { return atan2(-b - 1.0, a); });
  at(atan2(y + 1.0, x - 1.0), [](const Mp& a, const Mp& b) { return atan2(b + 1.0, a - 1.0); });
  EXPECT_EQ(check.misses(), 0);
  // Domains: std::domain_error naming TaylorModelN and the function.
  const auto message = [](const std::function<void()>& f) {
    try {
      f();
    } catch (const std::domain_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message([&] { (void)asin(x + 1.0); }),
              ::testing::AllOf(::testing::HasSubstr("TaylorModelN: asin"),
                               ::testing::HasSubstr("(-1, 1)")));
  EXPECT_THAT(message([&] { (void)acos(y * 10.0); }), ::testing::HasSubstr("TaylorModelN: acos"));
  EXPECT_THAT(message([&] { (void)tan(x + 1.5); }), ::testing::HasSubstr("TaylorModelN: tan"));
  EXPECT_THAT(message([&] { (void)atan2(x, x); }),
              ::testing::HasSubstr("TaylorModelN: atan2"));  // the origin is in the box
  EXPECT_THAT(message([&] { (void)atan2(x, y - 1.0); }),
              ::testing::HasSubstr("branch cut"));  // x < 0, y across 0
  EXPECT_THAT(message([&] { (void)inv(x); }), ::testing::HasSubstr("TaylorModelN: inv"));
  EXPECT_THAT(message([&] { (void)log(x); }), ::testing::HasSubstr("TaylorModelN: log"));
  EXPECT_THAT(message([&] { (void)sqrt(x); }), ::testing::HasSubstr("TaylorModelN: sqrt"));
  EXPECT_THAT(message([&] { (void)(x * std::nan("")); }),
              ::testing::HasSubstr("TaylorModelN: NaN operand"));
}

// The boxes of the issue-30 report: centres {-1, 0, 1}^2, widths 0.5 .. 6.
std::vector<BoxDomain<2>> wideBoxes() {
  std::vector<BoxDomain<2>> boxes;
  for (double cx : {-1.0, 0.0, 1.0})
    for (double cy : {-1.0, 0.0, 1.0})
      for (double w : {0.5, 1.0, 2.0, 3.0, 4.0, 6.0})
        boxes.emplace_back(std::array<Interval, 2>{Interval(cx - w / 2, cx + w / 2),
                                                   Interval(cy - w / 2, cy + w / 2)});
  return boxes;
}

// inv and sqrt of 1 + x^2 + y^2: the cheap bound of the argument (c0 - sum |c_k| for the odd and
// negative terms) reaches 0 on most of these boxes, so they were refused; the Bernstein range
// accepts every one, and the models enclose.
template <int N>
void checkWideBoxesAccepted() {
  using T = TMN<N, 2>;
  Rng rng(40 + N);
  Containment check("wide boxes N=" + std::to_string(N));
  int cheap_refuses = 0;
  for (const auto& box : wideBoxes()) {
    const auto x = T::variable(0, box), y = T::variable(1, box);
    const T arg = 1.0 + x * x + y * y;
    // What the old code judged: c0 + polynomialBound(arg - c0) + R.
    T h = arg;
    h -= arg.coefficients()[0];
    const Interval cheap = Interval(arg.coefficients()[0]) + h.bound();
    if (!(cheap.lower() > 0.0)) ++cheap_refuses;
    T mi, ms;
    ASSERT_NO_THROW(mi = inv(arg)) << toString(box.axis(0).interval());
    ASSERT_NO_THROW(ms = sqrt(arg)) << toString(box.axis(0).interval());
    for (int p = 0; p < 40; ++p) {
      const std::array<double, 2> v{uniform(rng, box.axis(0).lower(), box.axis(0).upper()),
                                    uniform(rng, box.axis(1).lower(), box.axis(1).upper())};
      const Mp a = 1.0 + Mp(v[0]) * Mp(v[0]) + Mp(v[1]) * Mp(v[1]);
      check.check(mi.evaluate(v), 1.0 / a, [&] { return "inv at " + describe(v[0]); });
      check.check(ms.evaluate(v), sqrt(a), [&] { return "sqrt at " + describe(v[0]); });
    }
  }
  EXPECT_EQ(check.misses(), 0);
  EXPECT_GE(cheap_refuses, 30) << "the old domain test refused only " << cheap_refuses;
}

TEST(TaylorModelN, InvAndSqrtOfOnePlusSquaresAreAcceptedOnWideBoxes) {
  checkWideBoxesAccepted<5>();
  checkWideBoxesAccepted<10>();
}

// sqrt(2 + sin x cos y): the argument's true range is within [1, 3], its cheap bound far wider
// on wide boxes, and the Lagrange remainder grew with it (xi near 0, B(h)^(N+1)). With the
// Bernstein range the remainder is far smaller than the old Lagrange term alone.
TEST(TaylorModelN, RemaindersShrinkWithTheTightArgumentRange) {
  using T = TMN<6, 2>;
  Rng rng(50);
  Containment check("sqrt(2 + sin x cos y)");
  int compared = 0, old_refused = 0;
  for (double w : {1.5, 2.0, 2.5}) {
    const BoxDomain<2> box(
        {Interval(0.2 - w / 2, 0.2 + w / 2), Interval(-0.3 - w / 2, -0.3 + w / 2)});
    const auto x = T::variable(0, box), y = T::variable(1, box);
    const T arg = 2.0 + sin(x) * cos(y);
    const T m = sqrt(arg);
    T h = arg;
    h -= arg.coefficients()[0];
    const Interval bh = h.bound();  // the old B(h)
    const double c0 = arg.coefficients()[0];
    if ((Interval(c0) + bh).lower() > 0.0) {
      // The old Lagrange term, binom(1/2, N+1) xi^(1/2 - N - 1) h^(N+1).
      Interval binom(1.0);
      for (int k = 0; k <= 6; ++k) binom = binom * Interval(0.5 - k) / Interval(k + 1.0);
      const Interval old = taylor::detail::lagrangeTerm<6>(
          c0, bh, [&](const Interval& z) { return binom * sqrt(z) * pow(inv(z), 7); });
      // With the old code the remainder held this Lagrange term: the ratio would be < 1.
      EXPECT_LT(10.0 * width(m.remainder()), width(old)) << "w = " << w;
      std::cout << "[ ratio    ] w = " << w << ": old Lagrange term " << width(old)
                << ", new remainder " << width(m.remainder()) << '\n';
    } else {
      ++old_refused;  // the old code refused the model outright
    }
    ++compared;
    for (int p = 0; p < 60; ++p) {
      const std::array<double, 2> v{uniform(rng, box.axis(0).lower(), box.axis(0).upper()),
                                    uniform(rng, box.axis(1).lower(), box.axis(1).upper())};
      check.check(m.evaluate(v), sqrt(2.0 + sin(Mp(v[0])) * cos(Mp(v[1]))),
                  [&] { return "at " + describe(v[0]) + ", " + describe(v[1]); });
    }
  }
  EXPECT_EQ(check.misses(), 0);
  EXPECT_EQ(compared, 3);
  EXPECT_LT(old_refused, 3);  // at least one box compares remainders
}

TEST(TaylorModelN, TightBoundEnclosesAndIsNoWiderThanTheCheapOne) {
  using T = TMN<8, 2>;
  Rng rng(60);
  Containment check("tightBound");
  for (const auto& box : wideBoxes()) {
    const auto x = T::variable(0, box), y = T::variable(1, box);
    const T m = sin(x) * cos(y) + 0.3 * x * y;
    const Interval tight = m.tightBound(), cheap = m.bound();
    EXPECT_GE(tight.lower(), cheap.lower());
    EXPECT_LE(tight.upper(), cheap.upper());
    for (int p = 0; p < 30; ++p) {
      const std::array<double, 2> v{uniform(rng, box.axis(0).lower(), box.axis(0).upper()),
                                    uniform(rng, box.axis(1).lower(), box.axis(1).upper())};
      check.check(tight, sin(Mp(v[0])) * cos(Mp(v[1])) + 0.3 * Mp(v[0]) * Mp(v[1]),
                  [&] { return "at " + describe(v[0]) + ", " + describe(v[1]); });
    }
  }
  EXPECT_EQ(check.misses(), 0);
}

TEST(TaylorModelN, BadInputIsAClearError) {
  const BoxDomain<2> box({Interval(0.0, 1.0), Interval(0.0, 1.0)});
  const BoxDomain<2> other({Interval(0.0, 2.0), Interval(0.0, 1.0)});
  using T = TMN<3, 2>;
  const auto x = T::variable(0, box);
  EXPECT_THROW(x + T::variable(0, other), std::domain_error);
  EXPECT_THROW(T::variable(2, box), std::out_of_range);
  EXPECT_THROW(inv(x), std::domain_error);        // 0 in [0, 1]
  EXPECT_THROW(log(x - 0.5), std::domain_error);  // not positive
  EXPECT_THROW(x.evaluate(std::array<double, 2>{1.5, 0.5}), std::domain_error);
  EXPECT_THROW(x * std::nan(""), std::domain_error);
  EXPECT_THROW(x / 0.0, std::domain_error);
  EXPECT_THROW(BoxDomain<2>({Interval(1.0, 1.0), Interval(0.0, 1.0)}), std::domain_error);
  EXPECT_THROW(x.substitute(1, x + 0.5), std::domain_error);  // range [0.5, 1.5] leaves [0, 1]
}

TEST(TaylorModelN, EigenMatrixProductEncloses) {
  using T = TMN<4, 2>;
  const BoxDomain<2> box({Interval(0.0, 0.5), Interval(1.0, 2.0)});
  Eigen::Matrix<T, 2, 2> a;
  a << T::variable(0, box), T(1.0), T::variable(1, box), sin(T::variable(0, box));
  const Eigen::Matrix<T, 2, 1> v(T::variable(1, box), T(2.0));
  const Eigen::Matrix<T, 2, 1> r = a * v;
  Containment check("TaylorModelN Eigen");
  for (const double x : {0.0, 0.2, 0.5}) {
    for (const double y : {1.0, 1.7, 2.0}) {
      const std::array<double, 2> p{x, y};
      check.check(r(0).evaluate(p), Mp(x) * Mp(y) + Mp(2.0), [] { return "r0"; });
      check.check(r(1).evaluate(p), Mp(y) * Mp(y) + 2.0 * sin(Mp(x)), [] { return "r1"; });
    }
  }
  EXPECT_EQ(check.misses(), 0);
}

}  // namespace
}  // namespace sipline::test
