import time

import pytest
import sympy

from rrp_pin.symbolic import simplify as simplify_module
from rrp_pin.symbolic.simplify import Job, readable, simplify_within

q1, q2, fx, fy, g, m = sympy.symbols("q1 q2 F_x F_y g m")


def test_a_force_effort_is_a_sum_over_the_load_of_simplified_coefficients():
    expr = fx * (sympy.sin(q1) ** 2 + sympy.cos(q1) ** 2) * q2 + fy * sympy.sin(q1) * (1 + q2)
    form, proven = readable(Job(sympy.expand(expr), loads=(fx, fy), angles=(q1,)))
    assert proven
    assert form == fx * q2 + fy * sympy.sin(q1) * (q2 + 1)


def test_a_gravity_effort_is_collected_in_the_masses_with_common_factors_in_front():
    expr = sympy.expand(g * m * sympy.cos(q1) * (q2 - sympy.Rational(1, 2)) + 3 * g * sympy.cos(q1))
    form, proven = readable(Job(expr, masses=(m,), angles=(q1,)))
    assert proven
    assert sympy.simplify(form - expr) == 0
    assert m * (q2 - sympy.Rational(1, 2)) + 3 in form.args  # the numbers stay inside
    assert form == g * sympy.cos(q1) * (m * (q2 - sympy.Rational(1, 2)) + 3)


def test_a_form_that_cannot_be_proven_is_not_used(monkeypatch):
    monkeypatch.setattr(simplify_module, "is_identity", lambda *_: False)
    expr = sympy.sin(q1) ** 2 + sympy.cos(q1) ** 2
    assert readable(Job(expr, angles=(q1,))) == (expr, False)


@pytest.mark.parametrize("budget_s", [None, 30.0])
def test_in_process_and_forked_give_the_same_forms(budget_s):
    jobs = [
        Job(sympy.expand((sympy.sin(q1) + sympy.cos(q2)) ** 2), angles=(q1, q2)),
        Job(fx * sympy.sin(q1) ** 2 + fx * sympy.cos(q1) ** 2, loads=(fx,), angles=(q1,)),
    ]
    result = simplify_within(jobs, budget_s)
    assert result.complete
    assert result.exprs == tuple(readable(job)[0] for job in jobs)


def test_the_deadline_stops_the_work_and_keeps_the_derived_expressions():
    slow = Job(sympy.expand(sum(sympy.sin(k * q1 + q2) ** 3 for k in range(1, 9))), angles=(q1, q2))
    start = time.perf_counter()
    result = simplify_within([slow, slow], budget_s=0.2)
    assert time.perf_counter() - start < 1.5
    assert result.done == (False, False)
    assert result.exprs == (slow.expr, slow.expr)
