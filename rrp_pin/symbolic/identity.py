"""Proof that two trigonometric expressions in joint angles are equal, by algebra.

``a - b`` is expanded into sines and cosines of single angles (``expand_trig``); each
``cos(q)``, ``sin(q)`` becomes a variable ``C``, ``S``, and the numerator of the result
is reduced modulo the relations ``C**2 + S**2 - 1``. These relations, one per angle,
have coprime leading terms, so they are a Gröbner basis of the torus they cut out: the
remainder is zero exactly when ``a = b`` for every value of the angles (and of the other
symbols). This does not call ``simplify``, so it checks a simplified form independently
of the simplification that made it.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import sympy

__all__ = ["is_identity"]


def is_identity(a: sympy.Expr, b: sympy.Expr, angles: Sequence[sympy.Symbol]) -> bool:
    """Whether ``a == b`` identically, sines and cosines of ``angles`` included.

    Parameters
    ----------
    a, b
        Expressions polynomial in ``sin`` and ``cos`` of the angles, rational in any other
        symbol.
    angles
        The symbols that appear inside ``sin`` and ``cos`` (joint angles [rad]).

    Returns
    -------
    bool
        True when the difference reduces to zero: the two are equal. False when it does
        not: they differ somewhere (an angle outside ``sin`` and ``cos`` is treated as
        one more symbol, so such a pair may be reported unequal although equal).
    """
    import sympy

    difference = sympy.expand_trig(sympy.expand(a - b))
    if difference == 0:
        return True
    cos_vars = sympy.symbols(f"rrp_c0:{len(angles)}")
    sin_vars = sympy.symbols(f"rrp_s0:{len(angles)}")
    swap = {}
    for angle, c, s in zip(angles, cos_vars, sin_vars, strict=True):
        swap[sympy.cos(angle)] = c
        swap[sympy.sin(angle)] = s
    polynomial = sympy.numer(sympy.together(difference.xreplace(swap)))
    relations = [c**2 + s**2 - 1 for c, s in zip(cos_vars, sin_vars, strict=True)]
    used = [v for v in (*cos_vars, *sin_vars) if polynomial.has(v)]
    if not used:
        return sympy.expand(polynomial) == 0
    kept = [r for r in relations if r.free_symbols & set(used)]
    gens = [v for relation in kept for v in sorted(relation.free_symbols, key=str)]
    _, remainder = sympy.reduced(sympy.expand(polynomial), kept, *gens, order="lex")
    return sympy.expand(remainder) == 0
