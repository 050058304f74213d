import numpy as np
import pytest
import sympy

from rrp_pin.symbolic.numeric import lambdified

q1, q2, fx, fy, fz, k = sympy.symbols("q1 q2 F_x F_y F_z k")


def _functions():
    gravity = sympy.Matrix([k * sympy.cos(q1), sympy.Integer(0)])
    force = sympy.Matrix([-fx * q2, -fz * sympy.sin(q1)])
    return lambdified((q1, q2), gravity, (force, (fx, fy, fz)), None, {k: 2.0})


def test_batches_and_single_configurations_keep_their_shape_and_constants_broadcast():
    fast = _functions()
    x = np.array([[0.0, 1.0], [np.pi, 2.0], [0.5, -1.0]])
    np.testing.assert_allclose(
        fast.gravity_torques(x), [[2.0, 0.0], [-2.0, 0.0], [2 * np.cos(0.5), 0.0]], atol=1e-15
    )
    assert fast.gravity_torques(x[0]).shape == (2,)
    load = np.array([1.0, 5.0, 3.0])
    np.testing.assert_allclose(fast.force_torques(x, load)[:, 0], -x[:, 1])
    np.testing.assert_allclose(fast.force_torques(x, load)[:, 1], -3 * np.sin(x[:, 0]))
    per_sample = np.tile(load, (3, 1))
    np.testing.assert_array_equal(fast.force_torques(x, per_sample), fast.force_torques(x, load))


def test_moment_efforts_need_a_derivation_with_the_moment():
    with pytest.raises(ValueError, match=r"equations\(arm, moment=True\)"):
        _functions().moment_torques([0.0, 0.0], [0.0, 0.0, 1.0])
