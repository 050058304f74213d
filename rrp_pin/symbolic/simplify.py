"""The derived efforts brought into a readable form, each proven equal, within a time budget.

A gravity effort is simplified with ``trigsimp`` and written as ``g`` times a sum over
the masses; a force or moment effort as a sum over ``F_x, F_y, F_z`` (or ``M_*``) of
simplified coefficients, as the report writes its eqs. 2.6-2.8. Each form is then proven
equal to the derived expression (`rrp_pin.symbolic.identity.is_identity`); a form
that cannot be proven is not used.

SymPy cannot be interrupted, and a 7-joint arm takes minutes. So, with a budget, the
work runs in a forked child process that sends each form back as soon as it is done,
smallest expression first; at the deadline the child is stopped, and the expressions it
had not finished stay as derived. Where ``fork`` is not available, the budget is checked
between expressions.
"""

from __future__ import annotations

import multiprocessing
import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from rrp_pin.symbolic.identity import is_identity

if TYPE_CHECKING:
    from multiprocessing.connection import Connection

    import sympy

__all__ = ["Job", "Simplified", "readable", "simplify_within"]


@dataclass(frozen=True)
class Job:
    """One expression to simplify.

    Attributes
    ----------
    expr
        The derived expression.
    loads
        The load symbols it is linear in (``F_x, F_y, F_z``), or none for gravity.
    masses
        The mass symbols to collect a gravity effort in (none for a robot's numbers).
    angles
        The joint angles [rad], for the proof.
    """

    expr: sympy.Expr
    loads: tuple[sympy.Symbol, ...] = ()
    masses: tuple[sympy.Symbol, ...] = ()
    angles: tuple[sympy.Symbol, ...] = ()


@dataclass(frozen=True)
class Simplified:
    """The forms of a list of jobs, and how far the simplification got.

    Attributes
    ----------
    exprs
        One expression per job: its proven readable form, or as derived.
    done
        For each job, whether its readable form was found and proven in time.
    elapsed_s
        Wall time spent [s].
    """

    exprs: tuple[sympy.Expr, ...]
    done: tuple[bool, ...]
    elapsed_s: float

    @property
    def complete(self) -> bool:
        """Whether every expression was simplified."""
        return all(self.done)


def readable(job: Job) -> tuple[sympy.Expr, bool]:
    """The readable form of one job's expression and True, or the expression and False.

    False means the form could not be proven equal to the expression, so it is not used.
    """
    import sympy

    expr = job.expr
    if job.loads:
        expanded = sympy.expand(expr)
        form = sympy.Add(
            *(
                load * _pull_common(sympy.expand(sympy.trigsimp(expanded.coeff(load))))
                for load in job.loads
            )
        )
    else:
        form = sympy.expand(sympy.trigsimp(expr))
        if job.masses:
            form = sympy.collect(
                form,
                job.masses,
                func=lambda c: _pull_common(sympy.trigsimp(c)),
            )
        form = _pull_common(form)
    if form == expr or is_identity(form, expr, job.angles):
        return form, True
    return expr, False


def _pull_common(expr: sympy.Expr) -> sympy.Expr:
    """``expr`` with the factors common to all its terms in front, numbers left inside."""
    import sympy

    if not expr.is_Add:
        return expr
    factor_sets = [[f for f in sympy.Mul.make_args(term) if not f.is_Number] for term in expr.args]
    common = [f for f in factor_sets[0] if all(f in rest for rest in factor_sets[1:])]
    if not common:
        return expr
    front = sympy.Mul(*common)
    return front * sympy.Add(*(term / front for term in expr.args))


def simplify_within(jobs: Sequence[Job], budget_s: float | None) -> Simplified:
    """Readable forms of ``jobs``, stopping at ``budget_s`` [s] (no limit when ``None``).

    Jobs not finished by the deadline keep their derived expression; without a budget
    the work runs in this process.
    """
    start = time.perf_counter()
    if budget_s is None or "fork" not in multiprocessing.get_all_start_methods():
        return _in_process(jobs, budget_s, start)
    forms: dict[int, tuple[sympy.Expr, bool]] = {}
    context = multiprocessing.get_context("fork")
    receiver, sender = context.Pipe(duplex=False)
    child = context.Process(target=_child, args=(list(jobs), sender), daemon=True)
    child.start()
    sender.close()
    deadline = start + budget_s
    try:
        while len(forms) < len(jobs):
            left = deadline - time.perf_counter()
            if left <= 0 or not receiver.poll(left):
                break
            try:
                index, form, proven = receiver.recv()
            except EOFError:
                break
            forms[index] = (form, proven)
    finally:
        child.terminate()
        child.join()
        receiver.close()
    return _collect(jobs, forms, start)


def _child(jobs: list[Job], sender: Connection) -> None:
    for index in _smallest_first(jobs):
        sender.send((index, *readable(jobs[index])))
    sender.close()


def _smallest_first(jobs: Sequence[Job]) -> list[int]:
    """Job indices by expression size, so that a budget finishes as many as it can."""
    import sympy

    return sorted(range(len(jobs)), key=lambda i: sympy.count_ops(jobs[i].expr))


def _in_process(jobs: Sequence[Job], budget_s: float | None, start: float) -> Simplified:
    forms = {}
    for index in _smallest_first(jobs):
        if budget_s is not None and time.perf_counter() - start > budget_s:
            break
        forms[index] = readable(jobs[index])
    return _collect(jobs, forms, start)


def _collect(
    jobs: Sequence[Job], forms: dict[int, tuple[sympy.Expr, bool]], start: float
) -> Simplified:
    exprs = tuple(forms.get(i, (job.expr, False))[0] for i, job in enumerate(jobs))
    done = tuple(forms.get(i, (None, False))[1] for i in range(len(jobs)))
    return Simplified(exprs, done, time.perf_counter() - start)
