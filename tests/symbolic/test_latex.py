import numpy as np
import pytest
import sympy
from latex_reader import LatexReader

from rrp_pin.symbolic.latex import effort_latex, latex_of, symbol_latex

t1, t2, s3, t10 = sympy.symbols("theta1 theta2 s3 theta10")


def test_joint_symbols_follow_the_report_and_parameters_its_names():
    d1, s3_max, fx, mz, g, other = sympy.symbols("d1 s3_max F_x M_z g shoulder")
    names = symbol_latex((t1, t2, s3), (False, False, True), [d1, s3_max, fx, mz, g, other])
    assert names[t1] == r"\theta_{1}"
    assert names[s3] == "s_{3}"
    assert names[d1] == "d_{1}"
    assert names[s3_max] == r"s_{3,\max}"
    assert names[fx] == "F_{x}"
    assert names[mz] == "M_{z}"
    assert names[g] == "g"
    assert names[other] == "shoulder"


def test_sines_and_cosines_of_joint_angles_use_upright_capitals():
    names = {t1: r"\theta_{1}", t2: r"\theta_{2}", s3: "s_{3}"}
    angles = {t1: 1, t2: 2}
    assert latex_of(sympy.sin(t1) * s3, names, angles) == r"s_{3} \mathrm{S}_{1}"
    assert latex_of(sympy.cos(t1 + t2) ** 2, names, angles) == r"\mathrm{C}_{12}^{2}"
    assert latex_of(sympy.cos(t1 + t10), {**names, t10: r"\theta_{10}"}, {**angles, t10: 10}) == (
        r"\mathrm{C}_{1,10}"
    )
    # not a sum of joint angles: SymPy's own notation
    assert latex_of(sympy.cos(2 * t1), names, angles) == r"\cos{\left(2 \theta_{1} \right)}"


def test_efforts_are_tau_or_f_with_their_part():
    assert effort_latex(2, False, "g") == r"\tau_{2}^{(g)}"
    assert effort_latex(3, True, "F") == "f_{3}^{(F)}"


def test_decimals_print_exactly_and_read_back_as_the_same_rational():
    rng = np.random.default_rng(3)
    x = sympy.Symbol("x")
    reader = LatexReader({x: "x"}, [])
    for _ in range(50):
        value = sympy.Rational(
            int(rng.integers(-(10**7), 10**7)),
            2 ** int(rng.integers(0, 8)) * 5 ** int(rng.integers(0, 8)),
        )
        text = latex_of(value * x + 1, {x: "x"}, {}, decimals=True)
        assert reader.read(text) == value * x + 1, text
    assert latex_of(sympy.Rational(1, 3) * x, {x: "x"}, {}, decimals=True) == r"\frac{x}{3}"


@pytest.mark.parametrize("decimals", [False, True])
def test_printed_expressions_read_back_equal(decimals):
    names = {t1: r"\theta_{1}", t2: r"\theta_{2}", s3: "s_{3}"}
    reader = LatexReader(names, [t1, t2])
    exprs = [
        s3 * (sympy.sin(t1) - sympy.Rational(3, 8) * sympy.cos(t1 + t2)) ** 2,
        -sympy.sin(t2) / 2 + sympy.Rational(89159, 10**6) * s3 * sympy.cos(t1),
        sympy.sqrt(2) * sympy.cos(t1) / 2,
    ]
    for expr in exprs:
        text = latex_of(expr, names, {t1: 1, t2: 2}, decimals=decimals)
        assert sympy.simplify(reader.read(text) - expr) == 0, text
