import numpy as np
import pytest
import sympy

from rrp_pin.symbolic.identity import is_identity

a, b, c, k = sympy.symbols("a b c k")


@pytest.mark.parametrize(
    ("left", "right"),
    [
        (sympy.sin(a) ** 2, 1 - sympy.cos(a) ** 2),
        (sympy.cos(a + b), sympy.cos(a) * sympy.cos(b) - sympy.sin(a) * sympy.sin(b)),
        (k * sympy.sin(2 * a), 2 * k * sympy.sin(a) * sympy.cos(a)),
        (sympy.sin(a) ** 4 + sympy.cos(a) ** 4, 1 - 2 * sympy.sin(a) ** 2 * sympy.cos(a) ** 2),
        (
            sympy.cos(a + sympy.Rational(1, 2)),
            sympy.cos(a) * sympy.cos(sympy.Rational(1, 2))
            - sympy.sin(a) * sympy.sin(sympy.Rational(1, 2)),
        ),
        (a * sympy.sin(a) ** 2, a - a * sympy.cos(a) ** 2),
        (sympy.sin(a - b + c), sympy.expand_trig(sympy.sin(a - b + c))),
    ],
)
def test_true_identities_are_proven(left, right):
    assert is_identity(left, right, [a, b, c])


@pytest.mark.parametrize(
    ("left", "right"),
    [
        (sympy.sin(a), sympy.cos(a)),
        (sympy.cos(a + b), sympy.cos(a) * sympy.cos(b) + sympy.sin(a) * sympy.sin(b)),
        (sympy.sin(a) ** 2, 1 + sympy.cos(a) ** 2),
        (k * sympy.sin(a), sympy.sin(a)),
    ],
)
def test_false_identities_are_refused(left, right):
    assert not is_identity(left, right, [a, b])


def test_random_polynomials_plus_multiples_of_the_circle_are_equal_and_a_nudge_is_not():
    rng = np.random.default_rng(11)
    circle_a = sympy.sin(a) ** 2 + sympy.cos(a) ** 2 - 1
    circle_b = sympy.sin(b) ** 2 + sympy.cos(b) ** 2 - 1
    atoms = [sympy.sin(a), sympy.cos(a), sympy.sin(b), sympy.cos(b), k]
    for _ in range(15):
        poly = sum(
            int(rng.integers(-5, 6)) * sympy.Mul(*(atoms[i] for i in rng.integers(0, 5, 3)))
            for _ in range(4)
        )
        other = int(rng.integers(1, 4)) * atoms[int(rng.integers(0, 5))]
        hidden = poly + other * circle_a - k * circle_b * atoms[int(rng.integers(0, 4))]
        assert is_identity(hidden, poly, [a, b])
        assert not is_identity(hidden + sympy.Rational(1, 10**9) * sympy.sin(a), poly, [a, b])
