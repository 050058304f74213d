import logging
import math

import numpy as np
import pytest
import sympy

from rrp_pin.errors import ModelBuildError
from rrp_pin.symbolic.exact import SNAP_DENOMINATORS, ExactNumbers


@pytest.mark.parametrize(
    ("text", "value"),
    [
        ("0.089159", sympy.Rational(89159, 10**6)),
        ("1e-3", sympy.Rational(1, 1000)),
        ("-.5", sympy.Rational(-1, 2)),
        ("5.0e-5", sympy.Rational(1, 20000)),
        (" 3 ", sympy.Integer(3)),
    ],
)
def test_a_decimal_is_the_rational_it_writes(text, value):
    assert ExactNumbers().number(text, "x") == value


@pytest.mark.parametrize(
    ("text", "why"),
    [
        ("abc", "is not a number"),
        ("1 2", "not one number"),
        ("", "not one number"),
        ("nan", "is not a number"),
    ],
)
def test_text_that_is_not_one_number_is_refused_with_its_place(text, why):
    with pytest.raises(ModelBuildError, match=f"joint j origin xyz\\[0\\]: .*{why}"):
        ExactNumbers().number(text, "joint j origin xyz[0]")


def test_an_attribute_of_the_wrong_count_is_refused():
    with pytest.raises(ModelBuildError, match="'0 1' should be 3 numbers"):
        ExactNumbers().numbers("0 1", "joint j axis xyz")


def test_a_urdf_right_angle_is_snapped_and_logged(caplog):
    numbers = ExactNumbers()
    with caplog.at_level(logging.INFO, logger="rrp_pin.symbolic"):
        value = numbers.angle("1.57079632679", "joint j origin rpy[1]")
    assert value == sympy.pi / 2
    (snap,) = numbers.snaps
    assert snap.where == "joint j origin rpy[1]"
    assert snap.text == "1.57079632679"
    assert snap.snapped == "pi/2"
    assert snap.change_rad == pytest.approx(abs(1.57079632679 - math.pi / 2), rel=1e-3)
    assert numbers.largest_change_rad == snap.change_rad
    assert "joint j origin rpy[1]: 1.57079632679 → pi/2" in caplog.text


def test_every_multiple_of_pi_over_n_is_snapped_from_its_float():
    rng = np.random.default_rng(5)
    for _ in range(40):
        n = int(rng.choice(SNAP_DENOMINATORS))
        k = int(rng.integers(-3 * n, 3 * n + 1))
        if k == 0:
            continue
        got = ExactNumbers().angle(repr(k * math.pi / n), "rpy")
        assert got == sympy.Rational(k, n) * sympy.pi


def test_an_angle_farther_than_the_tolerance_stays_its_decimal():
    numbers = ExactNumbers(snap_tol_rad=1e-6)
    assert numbers.angle("1.5708", "rpy") == sympy.Rational(15708, 10000)
    assert numbers.snaps == []
    assert ExactNumbers(snap_tol_rad=1e-4).angle("1.5708", "rpy") == sympy.pi / 2
    assert ExactNumbers(snap_tol_rad=None).angle("1.57079632679", "rpy") == sympy.Rational(
        "1.57079632679"
    )
    assert ExactNumbers().angle("0", "rpy") == 0


def test_with_symbols_an_expression_is_read_in_them_with_exact_decimals():
    d1 = sympy.Symbol("d1", positive=True)
    numbers = ExactNumbers({"d1": d1})
    assert numbers.number("d1/2", "xyz") == d1 / 2
    assert numbers.number("5.0e-5*d1", "mass") == d1 / 20000
    with pytest.raises(ModelBuildError, match="'x\\*d1' is not a number"):
        numbers.number("x*d1", "mass")
    with pytest.raises(ModelBuildError, match="is not a number"):
        ExactNumbers().number("d1/2", "xyz")
