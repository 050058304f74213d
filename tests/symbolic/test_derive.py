import numpy as np
import sympy
from independent import MIMIC

from rrp_pin.symbolic.derive import derive
from rrp_pin.symbolic.exact import ExactNumbers
from rrp_pin.symbolic.tree import ExactTree


def _zero(expr: sympy.Expr) -> bool:
    """Whether ``expr`` vanishes to 40 digits at 8 points of its symbols (50-digit arithmetic)."""
    rng = np.random.default_rng(6)
    symbols = sorted(expr.free_symbols, key=str)
    for _ in range(8):
        point = {s: sympy.Rational(int(rng.integers(-3000, 3000)), 1000) for s in symbols}
        if abs(expr.evalf(50, subs=point)) > 1e-40:
            return False
    return True


def test_a_mimic_pair_by_hand():
    """Two links about -y (a positive angle raises them); j2 = q/2 + 1/10 relative to j1.

    By hand: z1 = 0.2 sin q, z2 = 0.4 sin q + 0.15 sin(3q/2 + 1/10), so with masses 1 and 2,
    dV/dq = g (cos q + 0.45 cos(3q/2 + 1/10)); the tip is at
    (0.4 cos q + 0.3 cos(3q/2 + 1/10), 0, 0.4 sin q + 0.3 sin(3q/2 + 1/10)); the tip turns
    at 3/2 q' about -y.
    """
    tree = ExactTree.read(MIMIC.format(kind="revolute"), ExactNumbers())
    d = derive(tree, ("j1",), "tip")
    (q,) = d.q
    g = sympy.Symbol("g")
    fx, fy, fz = d.force_symbols
    _, my, _ = d.moment_symbols
    outer = sympy.Rational(3, 2) * q + sympy.Rational(1, 10)
    x = sympy.Rational(2, 5) * sympy.cos(q) + sympy.Rational(3, 10) * sympy.cos(outer)
    z = sympy.Rational(2, 5) * sympy.sin(q) + sympy.Rational(3, 10) * sympy.sin(outer)
    gravity = g * (sympy.cos(q) + sympy.Rational(45, 100) * sympy.cos(outer))
    assert _zero(d.gravity[0] - gravity)
    assert all(_zero(c) for c in d.tip - sympy.Matrix([x, 0, z]))
    assert _zero(d.force[0] + fx * x.diff(q) + fz * z.diff(q))
    assert _zero(d.moment[0] - sympy.Rational(3, 2) * my)
    assert not d.force[0].has(fy)
    assert not _zero(d.gravity[0] - gravity * 1.000001)  # the check can fail


def test_a_locked_joint_enters_at_its_value_and_its_mimic_follows():
    tree = ExactTree.read(MIMIC.format(kind="revolute"), ExactNumbers())
    d = derive(tree, (), "tip", locked={"j1": sympy.Integer(0)})
    assert d.q == ()
    tenth = sympy.Rational(1, 10)
    expected = sympy.Matrix(
        [
            sympy.Rational(2, 5) + sympy.Rational(3, 10) * sympy.cos(tenth),
            0,
            sympy.Rational(3, 10) * sympy.sin(tenth),
        ]
    )
    assert all(_zero(c) for c in d.tip - expected)
