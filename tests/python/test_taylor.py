"""Interval and TaylorModel from Python: every enclosure is checked against the true function
sampled in 200-bit arithmetic (mpmath), as the C++ containment tests do."""

import fractions
import pickle
import random

import mpmath
import numpy as np
import pytest

import sipline
from sipline import Interval, TaylorModel

mpmath.mp.prec = 200


def inside(interval, value):
    """value (an mpmath number or Fraction) lies in the interval, compared exactly."""
    if isinstance(value, fractions.Fraction):
        return fractions.Fraction(interval.lower) <= value <= fractions.Fraction(interval.upper)
    return mpmath.mpf(interval.lower) <= value <= mpmath.mpf(interval.upper)


def test_interval_basics():
    x = Interval(1.0, 2.0)
    assert (x.lower, x.upper) == (1.0, 2.0)
    assert x.mid == 1.5 and x.width >= 1.0
    assert x.contains(1.5) and not x.contains(2.5)
    assert x.contains(Interval(1.2, 1.3))
    assert Interval(3.0) == Interval(3.0, 3.0)
    assert list(x) == [1.0, 2.0]
    np.testing.assert_array_equal(x.to_numpy(), [1.0, 2.0])
    assert x.hull(Interval(5.0)) == Interval(1.0, 5.0)
    assert x.intersect(Interval(1.5, 9.0)) == Interval(1.5, 2.0)
    assert pickle.loads(pickle.dumps(x)) == x
    assert inside(sipline.pi(), +mpmath.pi)
    assert (x ** 2).contains(4.0) and abs(Interval(-3.0, 1.0)) == Interval(0.0, 3.0)
    assert "1" in repr(x)


def test_interval_arithmetic_encloses_exact_results():
    rng = random.Random(7)
    for _ in range(300):
        a, b = rng.uniform(-10, 10), rng.uniform(-10, 10)
        if abs(b) < 1e-3:
            continue
        fa, fb = fractions.Fraction(a), fractions.Fraction(b)
        x, y = Interval(a), Interval(b)
        assert inside(x + y, fa + fb)
        assert inside(x - y, fa - fb)
        assert inside(x * y, fa * fb)
        assert inside(x / y, fa / fb)
        # mixed with Python floats on either side
        assert inside(a * y, fa * fb) and inside(x + b, fa + fb) and inside(a / y, fa / fb)


@pytest.mark.parametrize("name,domain", [
    ("sin", (-4.0, 4.0)), ("cos", (-4.0, 4.0)), ("exp", (-5.0, 5.0)), ("log", (0.01, 50.0)),
    ("sqrt", (0.0, 9.0)), ("atan", (-9.0, 9.0)), ("tanh", (-3.0, 3.0)), ("sinh", (-3.0, 3.0)),
    ("cosh", (-3.0, 3.0)), ("asin", (-1.0, 1.0)), ("acos", (-1.0, 1.0)), ("tan", (-1.5, 1.5)),
])
def test_interval_functions_enclose_true_values(name, domain):
    f_interval = getattr(sipline, name)
    f_true = getattr(mpmath, name)
    rng = random.Random(name)
    for _ in range(100):
        lo = rng.uniform(*domain)
        hi = min(domain[1], lo + rng.uniform(0.0, 0.5))
        y = f_interval(Interval(lo, hi))
        for t in (lo, hi, 0.5 * (lo + hi)):
            assert inside(y, f_true(mpmath.mpf(t))), (name, lo, hi, t, y)


CASES = {
    # name: (Python model expression, mpmath truth, domain)
    "sin3t_exp": (lambda t: sipline.sin(3.0 * t) * sipline.exp(t),
                  lambda t: mpmath.sin(3 * t) * mpmath.exp(t), (0.0, 0.1)),
    "log_sqrt": (lambda t: sipline.log(1.0 + t) + sipline.sqrt(2.0 + t),
                 lambda t: mpmath.log(1 + t) + mpmath.sqrt(2 + t), (0.2, 0.7)),
    "quotient": (lambda t: (t * t - 0.3) / (1.5 + sipline.cos(t)),
                 lambda t: (t * t - mpmath.mpf("0.3")) / (mpmath.mpf("1.5") + mpmath.cos(t)),
                 (-1.0, 1.0)),
    "powers": (lambda t: t ** 3 - 2.0 * sipline.square(t) + sipline.inv(2.0 + t) + t ** -2,
               lambda t: t ** 3 - 2 * t ** 2 + 1 / (2 + t) + t ** -2, (0.5, 0.9)),
    "interval_coefficient": (lambda t: Interval(0.999, 1.001) * t + 1.0 - Interval(0.25),
                             lambda t: t + mpmath.mpf("0.75"), (1.0, 2.0)),
}


@pytest.mark.parametrize("order", [5, 10])
@pytest.mark.parametrize("case", sorted(CASES))
def test_rigorous_models_enclose_true_values(order, case):
    expr, truth, domain = CASES[case]
    t = TaylorModel.identity(domain, order=order)
    assert type(t) is TaylorModel.type(order, "rigorous") and t.order == order
    f = expr(t)
    bound, bern = f.bound(), f.bernstein_bound()
    bern3 = sipline.bernstein_bound(f, 3)
    assert bern3.width <= bern.width * (1 + 1e-12) + 1e-300
    samples = np.linspace(domain[0], domain[1], 41)
    enclosures = f.evaluate(samples)
    assert enclosures.shape == (41, 2)
    for s, (lo, hi) in zip(samples, enclosures):
        v = truth(mpmath.mpf(float(s)))
        assert mpmath.mpf(lo) <= v <= mpmath.mpf(hi), (case, order, s)
        assert inside(f.evaluate(float(s)), v)
        for b in (bound, bern, bern3):
            assert inside(b, v), (case, order, s, b)


def test_remainder_modes():
    dom = (0.0, 0.5)
    models = {mode: sipline.sin(TaylorModel.identity(dom, order=5, mode=mode))
              for mode in ("rigorous", "truncation", "none")}
    assert models["none"].remainder == Interval(0.0)
    assert models["truncation"].remainder.width > 0.0
    assert models["rigorous"].remainder.contains(models["truncation"].remainder)
    np.testing.assert_allclose(models["none"].coefficients, models["rigorous"].coefficients,
                               rtol=0, atol=1e-15)
    assert TaylorModel.type(10, "none").mode == "none"
    with pytest.raises(ValueError, match="order must be 5 or 10"):
        TaylorModel.identity(dom, order=7)
    with pytest.raises(TypeError):
        TaylorModel()


def test_coefficients_derivative_integral():
    t = TaylorModel.identity(Interval(0.0, 0.1))
    c = t.coefficients
    assert c.shape == (11,) and c[0] == 0.05 and not c[2:].any()
    assert c[0] - c[1] <= 0.0 and c[0] + c[1] >= 0.1 and c[1] == pytest.approx(0.05)
    assert t.domain == Interval(0.0, 0.1)
    assert sipline.TaylorModel10(2.0).domain is None
    assert t.derivative().evaluate(0.03).contains(1.0)
    assert inside(t.integral(), fractions.Fraction(0.1) ** 2 / 2)
    assert inside(sipline.exp(t).integral(), mpmath.exp(mpmath.mpf(0.1)) - 1)
    # from coefficients: 1 + 2 s on [1, 3], s = t - 2, so f(t) = 2 t - 3
    f = TaylorModel.from_coefficients([1.0, 2.0, 0, 0, 0, 0], (0.0, 0.0), (1.0, 3.0), order=5)
    assert f.evaluate(2.5).contains(2.0)
    lo, hi = f.bernstein_coefficients()
    assert lo.shape == (6,) and lo[0] <= -1.0 <= hi[0] and lo[-1] <= 3.0 <= hi[-1]
