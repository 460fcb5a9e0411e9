// Containment of the true value in rigorous Taylor-model enclosures, orders 1..12.
//
// This is the only test file that instantiates TaylorModel<N> for every order 1..12 (a typed
// test over the orders). For each order:
//  - EveryOperation: every arithmetic operation with models, doubles and Intervals and every
//    intrinsic, applied to operand models on random narrow (width 1e-3..1e-1) and wide (width
//    1..4) domains; the operands are affine in t or of the form p + q sin(t). At >= 1024 points
//    per operation (endpoints included) the MPFR value of the same formula must lie in
//    evaluate(model, t) and in bound(model). derivative() is checked against the derivative of
//    the model's own polynomial, integral() against closed-form antiderivatives.
//  - RandomExpressions: random nested expressions of depth >= 3 over sin cos exp sqrt log
//    + - * / (sqrt, log and divisors made positive: exp(.), 1.5 + sin(.), 2 + cos(.),
//    0.5 + square(.)), built once as a Taylor model from identity(domain) and once in MPFR at
//    the double t.
// Rigorous mode: zero misses allowed.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <vector>

#include "mpfr_reference.hpp"

namespace sipline::test {
namespace {

[[maybe_unused]] auto* const tally_environment =
    ::testing::AddGlobalTestEnvironment(new TallyPrinter);

// ---------------------------------------------------------------- every operation

// clang-format off
enum class Op {
  neg, add, sub, mul, div,                                  // with models
  add_d, d_add, sub_d, d_sub, mul_d, d_mul, div_d, d_div,   // with doubles
  add_i, i_add, sub_i, i_sub, mul_i, i_mul, div_i, i_div,   // with Intervals
  add_assign, sub_assign, mul_assign, div_assign,           // compound assignments
  sin, cos, exp, log, sqrt, inv, square,                    // intrinsics
  pow0, pow1, pow2, pow3, pow4, pow7, pow_m1, pow_m2, pow_m3,
  count
};
// clang-format on
constexpr int kOpCount = static_cast<int>(Op::count);

const char* opName(Op op) {
  static const char* const names[] = {
      "-u",       "u+v",      "u-v",      "u*v",       "u/w",       "u+d",      "d+u",
      "u-d",      "d-u",      "u*d",      "d*u",       "u/e",       "d/w",      "u+I",
      "I+u",      "u-I",      "I-u",      "u*I",       "I*u",       "u/J",      "I/w",
      "u+=v",     "u-=v",     "u*=v",     "u/=w",      "sin(u)",    "cos(u)",   "exp(u)",
      "log(w)",   "sqrt(w)",  "inv(w)",   "square(u)", "pow(u,0)",  "pow(u,1)", "pow(u,2)",
      "pow(u,3)", "pow(u,4)", "pow(u,7)", "pow(w,-1)", "pow(w,-2)", "pow(w,-3)"};
  static_assert(sizeof names / sizeof names[0] == kOpCount);
  return names[static_cast<int>(op)];
}

// The operation on operands u, v (any sign), w (positive), the double d, the nonzero double e,
// the interval operand y and the interval operand yz not containing 0. The same code runs on
// Taylor models (S = Interval) and on MPFR reals (S = Mp: one point of the interval).
template <class T, class S>
T applyOp(Op op, const T& u, const T& v, const T& w, double d, double e, const S& y, const S& yz) {
  switch (op) {
    case Op::neg:
      return -u;
    case Op::add:
      return u + v;
    case Op::sub:
      return u - v;
    case Op::mul:
      return u * v;
    case Op::div:
      return u / w;
    case Op::add_d:
      return u + d;
    case Op::d_add:
      return d + u;
    case Op::sub_d:
      return u - d;
    case Op::d_sub:
      return d - u;
    case Op::mul_d:
      return u * d;
    case Op::d_mul:
      return d * u;
    case Op::div_d:
      return u / e;
    case Op::d_div:
      return d / w;
    case Op::add_i:
      return u + y;
    case Op::i_add:
      return y + u;
    case Op::sub_i:
      return u - y;
    case Op::i_sub:
      return y - u;
    case Op::mul_i:
      return u * y;
    case Op::i_mul:
      return y * u;
    case Op::div_i:
      return u / yz;
    case Op::i_div:
      return y / w;
    case Op::add_assign: {
      T r = u;
      r += v;
      r += d;
      return r;
    }
    case Op::sub_assign: {
      T r = u;
      r -= v;
      r -= d;
      return r;
    }
    case Op::mul_assign: {
      T r = u;
      r *= v;
      r *= d;
      return r;
    }
    case Op::div_assign: {
      T r = u;
      r /= w;
      r /= e;
      return r;
    }
    case Op::sin:
      return sin(u);
    case Op::cos:
      return cos(u);
    case Op::exp:
      return exp(u);
    case Op::log:
      return log(w);
    case Op::sqrt:
      return sqrt(w);
    case Op::inv:
      return inv(w);
    case Op::square:
      return square(u);
    case Op::pow0:
      return pow(u, 0);
    case Op::pow1:
      return pow(u, 1);
    case Op::pow2:
      return pow(u, 2);
    case Op::pow3:
      return pow(u, 3);
    case Op::pow4:
      return pow(u, 4);
    case Op::pow7:
      return pow(u, 7);
    case Op::pow_m1:
      return pow(w, -1);
    case Op::pow_m2:
      return pow(w, -2);
    case Op::pow_m3:
      return pow(w, -3);
    case Op::count:
      break;
  }
  throw std::logic_error("applyOp: unknown operation");
}

// Antiderivative G with d/dt G(g(t)) = f(g(t)) q for the single-argument operations on an affine
// argument g = p + q (t - tc): integral over [t0, t1] = (G(g(t1)) - G(g(t0))) / q. Returns false
// when the operation has no such form here.
bool antiderivative(Op op, const Mp& g, Mp* out) {
  switch (op) {
    case Op::neg:
      *out = -(g * g) / 2.0;
      return true;
    case Op::sin:
      *out = -cos(g);
      return true;
    case Op::cos:
      *out = sin(g);
      return true;
    case Op::exp:
      *out = exp(g);
      return true;
    case Op::log:
      *out = g * log(g) - g;
      return true;
    case Op::sqrt:
      *out = 2.0 * g * sqrt(g) / 3.0;
      return true;
    case Op::inv:
    case Op::pow_m1:
      *out = log(g);
      return true;
    case Op::square:
      *out = pow(g, 3) / 3.0;
      return true;
    case Op::pow0:
      *out = g;
      return true;
    case Op::pow1:
      *out = pow(g, 2) / 2.0;
      return true;
    case Op::pow2:
      *out = pow(g, 3) / 3.0;
      return true;
    case Op::pow3:
      *out = pow(g, 4) / 4.0;
      return true;
    case Op::pow4:
      *out = pow(g, 5) / 5.0;
      return true;
    case Op::pow7:
      *out = pow(g, 8) / 8.0;
      return true;
    case Op::pow_m2:
      *out = -inv(g);
      return true;
    case Op::pow_m3:
      *out = -inv(g * g) / 2.0;
      return true;
    default:
      return false;
  }
}
// Whether the operation's argument is w (positive) rather than u.
bool usesW(Op op) {
  return op == Op::log || op == Op::sqrt || op == Op::inv || op == Op::pow_m1 || op == Op::pow_m2 ||
         op == Op::pow_m3;
}

// P'(s(t)) / r for the model's own polynomial P, in MPFR: what derivative() must enclose.
template <class TM>
Mp polynomialDerivative(const TM& x, double t) {
  const auto& c = x.coefficients();
  const double r = x.domain().halfWidth();
  const Mp s = (Mp(t) - x.domain().center()) / r;
  Mp d(0.0);
  for (int k = TM::kOrder; k >= 1; --k)
    d = d * s + Mp(c[static_cast<std::size_t>(k)]) * static_cast<double>(k);
  return d / r;
}

// Operand form: affine in t, or p + q sin(t).
enum class Shape { affine, sine };

struct Operands {
  double tc, pu, qu, pv, qv, pw, qw, d, e;
  Interval y, yz;
};

Operands randomOperands(Rng& rng, double tc, double r, Shape shape) {
  Operands o{};
  o.tc = tc;
  o.qu = randomSign(rng) * uniform(rng, 0.5, 2.0);
  o.pu = uniform(rng, -2.0, 2.0);
  o.qv = randomSign(rng) * uniform(rng, 0.5, 2.0);
  o.pv = uniform(rng, -2.0, 2.0);
  o.qw = randomSign(rng) * uniform(rng, 0.5, 2.0);
  // w stays >= 0.3 on the domain, and its variation is small enough that the cheap bound() of
  // w^3 (which pow(w, -3) = inv(w^3) needs positive) stays positive: for p + q sin(t) that bound
  // is about p +- |q| exp(r) (the sum of sin's Taylor coefficients in s), not p +- |q|.
  const double reach = std::fabs(o.qw) * (shape == Shape::affine ? r : std::exp(r));
  o.pw = 4.0 * reach + uniform(rng, 0.3, 3.0);
  o.d = randomSign(rng) * logUniform(rng, 0.25, 8.0);
  o.e = randomSign(rng) * logUniform(rng, 0.25, 8.0);
  const double a = uniform(rng, -3.0, 3.0);
  const double wy = rng() % 4 == 0 ? 0.0 : logUniform(rng, 1e-9, 0.5);
  o.y = Interval(a, a + wy);
  const double b = uniform(rng, 0.5, 3.0);
  o.yz = randomSign(rng) > 0 ? Interval(b, b + wy) : Interval(-b - wy, -b);
  return o;
}

template <int N>
void checkEveryOperation() {
  using TM = TaylorModel<N>;
  Rng rng(0x5EED0000u + N);
  constexpr int kDomainsPerKind = 5;  // x 2 widths x 2 shapes = 20 domains
  constexpr int kPoints = 64;         // per domain: 1280 points per operation and order
  Containment evaluate_check("rigorous");
  Containment bound_check("rigorous (bound)");
  Containment derivative_check("rigorous (derivative)");
  Containment residual_check("rigorous (exact residual)");
  std::array<long long, kOpCount> points{}, skips{};
  long long integrals = 0;

  for (Width wc : {Width::narrow, Width::wide}) {
    for (Shape shape : {Shape::affine, Shape::sine}) {
      for (int rep = 0; rep < kDomainsPerKind; ++rep) {
        const Interval dom = randomDomain(rng, wc);
        const TM x = TM::identity(dom);
        const double tc = x.domain().center();
        const Operands o = randomOperands(rng, tc, x.domain().halfWidth(), shape);
        const auto shaped = [&](double p, double q) {
          return shape == Shape::affine ? (x - o.tc) * q + p : sin(x) * q + p;
        };
        const TM u = shaped(o.pu, o.qu), v = shaped(o.pv, o.qv), w = shaped(o.pw, o.qw);

        // MPFR operands at the sample points.
        const std::vector<double> ts = samplePoints(rng, dom.lower(), dom.upper(), kPoints);
        std::vector<Mp> mu, mv, mw, my, myz;
        for (std::size_t i = 0; i < ts.size(); ++i) {
          const Mp g = shape == Shape::affine ? Mp(ts[i]) - o.tc : sin(Mp(ts[i]));
          mu.push_back(o.pu + o.qu * g);
          mv.push_back(o.pv + o.qv * g);
          mw.push_back(o.pw + o.qw * g);
          my.emplace_back(pointOf(o.y, static_cast<int>(i), rng));
          myz.emplace_back(pointOf(o.yz, static_cast<int>(i), rng));
        }

        for (int k = 0; k < kOpCount; ++k) {
          const Op op = static_cast<Op>(k);
          TM r;
          try {
            r = applyOp<TM, Interval>(op, u, v, w, o.d, o.e, o.y, o.yz);
          } catch (const std::domain_error& ex) {
            std::cout << "[ skipped  ] order " << N << " " << opName(op) << " on " << dom << ": "
                      << ex.what() << "\n";
            ++skips[static_cast<std::size_t>(k)];
            continue;
          }
          const Interval b = bound(r);
          const bool check_derivative =
              op == Op::mul || op == Op::sin || op == Op::exp || op == Op::inv;
          const TM dr = check_derivative ? derivative(r) : TM();
          for (std::size_t i = 0; i < ts.size(); ++i) {
            const Mp truth = applyOp<Mp, Mp>(op, mu[i], mv[i], mw[i], o.d, o.e, my[i], myz[i]);
            const auto what = [&] {
              std::ostringstream s;
              s << "order " << N << ", " << opName(op) << " on " << toString(dom)
                << " at t = " << describe(ts[i]) << "; u = " << describe(o.pu) << " + "
                << describe(o.qu)
                << (shape == Shape::affine ? " (t - " + describe(o.tc) + ")" : " sin(t)")
                << ", v: p = " << describe(o.pv) << " q = " << describe(o.qv)
                << ", w: p = " << describe(o.pw) << " q = " << describe(o.qw)
                << ", d = " << describe(o.d) << ", e = " << describe(o.e) << ", I = " << o.y
                << ", J = " << o.yz << "; model " << r;
              return s.str();
            };
            evaluate_check.check(evaluate(r, ts[i]), truth, what);
            checkModelResidual(residual_check, r, ts[i], truth, what);
            bound_check.check(b, truth, what);
            if (check_derivative) {
              const Mp dp = polynomialDerivative(r, ts[i]);
              derivative_check.check(evaluate(dr, ts[i]), dp,
                                     [&] { return "derivative of " + what(); });
              checkModelResidual(residual_check, dr, ts[i], dp,
                                 [&] { return "derivative of " + what(); });
            }
            ++points[static_cast<std::size_t>(k)];
          }
          // integral() against a closed form (affine operands only).
          Mp g0, g1;
          if (shape == Shape::affine) {
            const double p = usesW(op) ? o.pw : o.pu, q = usesW(op) ? o.qw : o.qu;
            const Mp a0 = p + q * (Mp(dom.lower()) - o.tc), a1 = p + q * (Mp(dom.upper()) - o.tc);
            if (antiderivative(op, a0, &g0) && antiderivative(op, a1, &g1)) {
              const Mp exact = (g1 - g0) / q;
              ++integrals;
              EXPECT_TRUE(inside(integral(r), exact))
                  << "integral of " << opName(op) << ", order " << N << " on " << dom << ": "
                  << integral(r) << " vs " << toString(exact) << "; model " << r;
            }
          }
        }
      }
    }
  }
  for (int k = 0; k < kOpCount; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    EXPECT_GE(points[kk], 1000) << opName(static_cast<Op>(k)) << ": " << skips[kk]
                                << " domains skipped";
    EXPECT_LE(skips[kk], 2) << opName(static_cast<Op>(k));
  }
  EXPECT_EQ(evaluate_check.misses(), 0);
  EXPECT_EQ(bound_check.misses(), 0);
  EXPECT_EQ(derivative_check.misses(), 0);
  EXPECT_EQ(residual_check.misses(), 0);
  EXPECT_GE(integrals, 100);
}

// ---------------------------------------------------------------- random expressions

struct Node {
  enum Kind {
    var,
    constant,
    add,
    sub,
    mul,
    div,
    sin,
    cos,
    exp,
    sqrt,
    log,
    square,
    add_d,
    mul_d
  } kind;
  double value = 0.0;  // constant, or the double of add_d / mul_d
  int a = -1, b = -1;  // children
};

struct Expression {
  std::vector<Node> nodes;  // children before parents; the root is last
  int add(Node n) {
    nodes.push_back(n);
    return static_cast<int>(nodes.size()) - 1;
  }
  std::string toString(int i = -1) const {
    if (i < 0) i = static_cast<int>(nodes.size()) - 1;
    const Node& n = nodes[static_cast<std::size_t>(i)];
    const auto c = [&](int j) { return toString(j); };
    switch (n.kind) {
      case Node::var:
        return "t";
      case Node::constant:
        return describe(n.value);
      case Node::add:
        return "(" + c(n.a) + " + " + c(n.b) + ")";
      case Node::sub:
        return "(" + c(n.a) + " - " + c(n.b) + ")";
      case Node::mul:
        return "(" + c(n.a) + " * " + c(n.b) + ")";
      case Node::div:
        return "(" + c(n.a) + " / " + c(n.b) + ")";
      case Node::sin:
        return "sin(" + c(n.a) + ")";
      case Node::cos:
        return "cos(" + c(n.a) + ")";
      case Node::exp:
        return "exp(" + c(n.a) + ")";
      case Node::sqrt:
        return "sqrt(" + c(n.a) + ")";
      case Node::log:
        return "log(" + c(n.a) + ")";
      case Node::square:
        return "square(" + c(n.a) + ")";
      case Node::add_d:
        return "(" + c(n.a) + " + " + describe(n.value) + ")";
      case Node::mul_d:
        return "(" + describe(n.value) + " * " + c(n.a) + ")";
    }
    return "?";
  }
};

// Something positive made from child c: exp(c), 1.5 + sin(c), 2 + cos(c), 0.5 + square(c).
int positive(Expression& e, int c, Rng& rng) {
  switch (rng() % 5) {
    case 0:
      return e.add({Node::add_d, 1.5, e.add({Node::sin, 0.0, c})});
    case 1:
      return e.add({Node::add_d, 2.0, e.add({Node::cos, 0.0, c})});
    case 2:
      return e.add({Node::add_d, 0.5, e.add({Node::square, 0.0, c})});
    default:
      return e.add({Node::exp, 0.0, c});
  }
}

// A random expression of depth exactly `depth` (operation nesting, positivity wrappers extra).
int generate(Expression& e, int depth, Rng& rng) {
  if (depth == 0) {
    if (rng() % 4 == 0) return e.add({Node::constant, uniform(rng, -2.0, 2.0)});
    return e.add({Node::var});
  }
  const int deep = generate(e, depth - 1, rng);
  const auto other = [&] {
    return generate(e, static_cast<int>(rng() % static_cast<unsigned>(depth)), rng);
  };
  const bool swap = (rng() & 1) != 0;
  const auto pair = [&](Node::Kind k) {
    const int o = other();
    return swap ? e.add({k, 0.0, deep, o}) : e.add({k, 0.0, o, deep});
  };
  switch (rng() % 11) {
    case 0:
      return pair(Node::add);
    case 1:
      return pair(Node::sub);
    case 2:
      return pair(Node::mul);
    case 3: {  // a / positive(b)
      const int o = other();
      return swap ? e.add({Node::div, 0.0, deep, positive(e, o, rng)})
                  : e.add({Node::div, 0.0, o, positive(e, deep, rng)});
    }
    case 4:
      return e.add({Node::sin, 0.0, deep});
    case 5:
      return e.add({Node::cos, 0.0, deep});
    case 6:
      return e.add({Node::exp, 0.0, deep});
    case 7:
      return e.add({Node::sqrt, 0.0, positive(e, deep, rng)});
    case 8:
      return e.add({Node::log, 0.0, positive(e, deep, rng)});
    case 9:
      return e.add({Node::add_d, uniform(rng, -2.0, 2.0), deep});
    default:
      return e.add({Node::mul_d, randomSign(rng) * uniform(rng, 0.25, 2.0), deep});
  }
}

// Evaluates every node (the root last) in the arithmetic of T: Taylor models, Intervals or MPFR.
template <class T>
std::vector<T> evaluateNodes(const Expression& e, const T& t) {
  std::vector<T> v;
  v.reserve(e.nodes.size());
  for (const Node& n : e.nodes) {
    const auto arg_a = [&]() -> const T& { return v[static_cast<std::size_t>(n.a)]; };
    const auto arg_b = [&]() -> const T& { return v[static_cast<std::size_t>(n.b)]; };
    switch (n.kind) {
      case Node::var:
        v.push_back(t);
        break;
      case Node::constant:
        v.push_back(T(n.value));
        break;
      case Node::add:
        v.push_back(arg_a() + arg_b());
        break;
      case Node::sub:
        v.push_back(arg_a() - arg_b());
        break;
      case Node::mul:
        v.push_back(arg_a() * arg_b());
        break;
      case Node::div:
        v.push_back(arg_a() / arg_b());
        break;
      case Node::sin:
        v.push_back(sin(arg_a()));
        break;
      case Node::cos:
        v.push_back(cos(arg_a()));
        break;
      case Node::exp:
        v.push_back(exp(arg_a()));
        break;
      case Node::sqrt:
        v.push_back(sqrt(arg_a()));
        break;
      case Node::log:
        v.push_back(log(arg_a()));
        break;
      case Node::square:
        v.push_back(square(arg_a()));
        break;
      case Node::add_d:
        v.push_back(arg_a() + n.value);
        break;
      case Node::mul_d:
        v.push_back(n.value * arg_a());
        break;
    }
  }
  return v;
}

// A random expression whose natural interval extension on dom is finite and moderate (|.| <=
// 1e3 at every node): keeps exp(exp(exp(t))) out; the Taylor model is built regardless of how
// its own bounds compare.
Expression randomExpression(Rng& rng, const Interval& dom, int depth) {
  for (int attempt = 0; attempt < 10000; ++attempt) {
    Expression e;
    generate(e, depth, rng);
    try {
      const auto v = evaluateNodes<Interval>(e, dom);
      bool ok = true;
      for (const Interval& x : v) ok = ok && mag(x) <= 1e3;
      if (ok) return e;
    } catch (const std::domain_error&) {
    }
  }
  throw std::runtime_error("randomExpression: no admissible expression");
}

template <int N>
void checkRandomExpressions() {
  using TM = TaylorModel<N>;
  Rng rng(0xE4940000u + N);
  constexpr int kExpressions = 40;  // built per width class
  constexpr int kPoints = 32;       // per expression: 1280 points per width class and order
  Containment check("rigorous");
  Containment residual_check("rigorous (exact residual)");
  for (Width wc : {Width::narrow, Width::wide}) {
    int built = 0, skipped = 0, tight = 0;
    long long points_before = check.checked();
    while (built < kExpressions && skipped < 4 * kExpressions) {
      const Interval dom = randomDomain(rng, wc);
      // Depth 3..5 on narrow domains, 3..4 on wide ones (deeper compositions on width 4 mostly
      // end in a domain_error from a loose bound, which tests nothing).
      const int depth = 3 + static_cast<int>(rng() % (wc == Width::narrow ? 3 : 2));
      const Expression e = randomExpression(rng, dom, depth);
      TM f;
      try {
        f = evaluateNodes<TM>(e, TM::identity(dom)).back();
      } catch (const std::domain_error& ex) {
        // The model of a positive subexpression had a cheap bound() reaching 0 under a log, sqrt
        // or division: its range is genuinely too wide to prove positivity.
        ++skipped;
        if (skipped <= 2) {
          std::cout << "[ skipped  ] " << e.toString() << " on " << dom << ": " << ex.what()
                    << "\n";
        }
        continue;
      }
      ++built;
      const Interval b = bound(f);
      double widest = 0.0, scale = 1.0;
      for (double t : samplePoints(rng, dom.lower(), dom.upper(), kPoints)) {
        const Mp truth = evaluateNodes<Mp>(e, Mp(t)).back();
        const Interval enc = evaluate(f, t);
        const auto what = [&] {
          return "order " + std::to_string(N) + ", f(t) = " + e.toString() + " on " +
                 toString(dom) + " at t = " + describe(t);
        };
        check.check(enc, truth, what);
        checkModelResidual(residual_check, f, t, truth, what);
        EXPECT_TRUE(inside(b, truth)) << "bound: " << what();
        widest = std::fmax(widest, sipline::width(enc));
        scale = std::fmax(scale, std::fabs(truth.toDouble()));
      }
      if (widest <= 1e-6 * scale) ++tight;
    }
    const char* name = wc == Width::narrow ? "narrow" : "wide";
    EXPECT_EQ(built, kExpressions) << name;
    EXPECT_GE(check.checked() - points_before, 1000) << name;
    // Most expressions are not skipped. On wide domains about a third are: the cheap bound() of
    // a composed model is often too loose to prove e.g. exp(sin(1.75 t)) > 0 on a width-1.2 domain.
    EXPECT_LE(skipped, wc == Width::narrow ? kExpressions / 20 : kExpressions - 1) << name;
    // Not vacuous: at high order on narrow domains nearly every enclosure is tight.
    if (wc == Width::narrow && N >= 8) {
      EXPECT_GE(tight, kExpressions * 9 / 10);
    }
    std::cout << "[ exprs    ] order " << N << " " << name << ": " << built << " built, " << skipped
              << " skipped, " << check.checked() - points_before << " points, " << tight
              << " with width <= 1e-6 max(1, |f|)\n";
  }
  EXPECT_EQ(check.misses(), 0);
  EXPECT_EQ(residual_check.misses(), 0);
}

// sin and cos of a model whose range about its centre, B(h), is narrow (|h| <= 1/8: the Lagrange
// term's sin and cos on xi = c0 + B(h) from sin c0 and cos c0 by a second-order bound, no further
// elementary call) or just wider (the interval sin and cos of xi), in both backends: centres at
// and near the extrema and zeros of sin and cos, and far out; u = c + a s + b s^2 on the domain
// (s its normalised variable), |a| + |b| around 1/8. At low orders the remainder carries most of
// the enclosure's width, so a remainder that misses shows.
template <int N>
void checkSinCosNarrowRanges() {
  using TM = TaylorModel<N>;
  Rng rng(0x51C05000u + N);
  Containment evaluate_check("rigorous");
  Containment residual_check("rigorous (exact residual)");
  const double half_pi = 1.5707963267948966;
  const double centres[] = {0.0,  0.7, half_pi, std::nextafter(half_pi, 4.0), 2.0, 3.14159265358979,
                            -1.3, 1e3, 0x1p30};
  const double spreads[] = {1e-6, 0.01, 0.1, 0.124, 0.125, 0.126, 0.2};
  for (ElementaryBackend backend : {ElementaryBackend::mpfr, ElementaryBackend::libm_4ulp}) {
    const ScopedElementaryBackend scoped(backend);
    for (double c : centres) {
      for (double rho : spreads) {
        const Interval dom(0.25, 0.75);
        const TM x = TM::identity(dom);
        const double tc = x.domain().center(), r = x.domain().halfWidth();
        const double b = N >= 2 ? 0.3 * rho : 0.0, a = rho - b;
        const TM s = (x - tc) * (1.0 / r);  // exact: r is a power of two
        const TM u = c + a * s + b * (s * s);
        const TM su = sin(u), cu = cos(u);
        for (double t : samplePoints(rng, dom.lower(), dom.upper(), 160)) {
          const Mp st = (Mp(t) - tc) / r;
          const Mp mu = Mp(c) + Mp(a) * st + Mp(b) * st * st;
          for (const auto& [model, truth, name] :
               {std::tuple<const TM&, Mp, const char*>{su, sin(mu), "sin"},
                std::tuple<const TM&, Mp, const char*>{cu, cos(mu), "cos"}}) {
            const auto what = [&, &name = name, &model = model] {
              std::ostringstream o;
              o << "order " << N << " " << name << "(" << describe(c) << " + " << describe(a)
                << " s + " << describe(b) << " s^2) at t = " << describe(t) << ", "
                << elementaryBackendName(backend) << "; model " << model;
              return o.str();
            };
            evaluate_check.check(evaluate(model, t), truth, what);
            checkModelResidual(residual_check, model, t, truth, what);
          }
        }
      }
    }
  }
}

// ---------------------------------------------------------------- the typed test over orders

template <class Order>
class ContainmentTest : public ::testing::Test {};

using Orders = ::testing::Types<std::integral_constant<int, 1>, std::integral_constant<int, 2>,
                                std::integral_constant<int, 3>, std::integral_constant<int, 4>,
                                std::integral_constant<int, 5>, std::integral_constant<int, 6>,
                                std::integral_constant<int, 7>, std::integral_constant<int, 8>,
                                std::integral_constant<int, 9>, std::integral_constant<int, 10>,
                                std::integral_constant<int, 11>, std::integral_constant<int, 12>>;

class OrderNames {
 public:
  template <class T>
  static std::string GetName(int) {  // NOLINT(readability-identifier-naming): gtest's interface
    return "Order" + std::to_string(T::value);
  }
};

TYPED_TEST_SUITE(ContainmentTest, Orders, OrderNames);

TYPED_TEST(ContainmentTest, EveryOperation) { checkEveryOperation<TypeParam::value>(); }

TYPED_TEST(ContainmentTest, RandomExpressions) { checkRandomExpressions<TypeParam::value>(); }

TYPED_TEST(ContainmentTest, SinCosNarrowRanges) { checkSinCosNarrowRanges<TypeParam::value>(); }

}  // namespace
}  // namespace sipline::test
