r"""LaTeX in the seed report's notation.

Joint angles print as ``\theta_{i}``, a prismatic joint's length as ``s_{i}`` (the
report's ``s_3``), and the RRP arm's parameters as the report writes them (``d_{1}``,
``a_{2}``, ``m_{1}``, ``s_{3,\max}``). Sines and cosines of joint angles use the
robotics shorthand in upright capitals, ``\mathrm{S}_{1} = \sin\theta_1``,
``\mathrm{C}_{23} = \cos(\theta_2 + \theta_3)``, which cannot be read as the length
``s_3``. An effort prints as ``\tau_{i}`` (revolute) or ``f_{i}`` (prismatic), as in
the report.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import sympy

__all__ = ["effort_latex", "latex_of", "symbol_latex"]

_RRP_NAMES = {
    "d1": r"d_{1}",
    "a2": r"a_{2}",
    "s3_max": r"s_{3,\max}",
    "m1": r"m_{1}",
    "m2": r"m_{2}",
    "m3": r"m_{3}",
}


def symbol_latex(
    q: Sequence[sympy.Symbol], prismatic: Sequence[bool], others: Sequence[sympy.Symbol]
) -> dict[sympy.Symbol, str]:
    """The LaTeX name of each joint symbol (by its place) and of each other symbol."""
    names = {}
    for index, (symbol, slides) in enumerate(zip(q, prismatic, strict=True), start=1):
        names[symbol] = rf"s_{{{index}}}" if slides else rf"\theta_{{{index}}}"
    for symbol in others:
        name = symbol.name
        if name in _RRP_NAMES:
            names[symbol] = _RRP_NAMES[name]
        elif (match := re.fullmatch(r"([FM])_([xyz])", name)) is not None:
            names[symbol] = rf"{match[1]}_{{{match[2]}}}"
        else:
            names[symbol] = name
    return names


def effort_latex(index: int, prismatic: bool, part: str) -> str:
    """The left-hand side of joint ``index``'s effort of part ``g``, ``F`` or ``M``."""
    base = "f" if prismatic else r"\tau"
    return rf"{base}_{{{index}}}^{{({part})}}"


def latex_of(
    expr: sympy.Expr,
    names: Mapping[sympy.Symbol, str],
    angles: Mapping[sympy.Symbol, int],
    *,
    decimals: bool = False,
) -> str:
    r"""``expr`` in LaTeX with ``names`` for symbols and the shorthand for ``angles``.

    Parameters
    ----------
    expr
        The expression.
    names
        LaTeX of each symbol.
    angles
        Each joint angle symbol's index ``i``, for ``\mathrm{S}_{i}``, ``\mathrm{C}_{i}``.
    decimals
        Print a rational whose decimal expansion ends (a URDF's ``0.089159``) as that
        decimal, exactly, rather than as a fraction.
    """
    if decimals:
        expr = _as_decimals(expr)
    return _printer(names, angles).doprint(expr)


def _as_decimals(expr: sympy.Expr) -> sympy.Expr:
    """``expr`` with each terminating rational as a symbol named by its exact decimal.

    A symbol, not a float: a float would be multiplied out with ``sqrt(2)`` and rounded.
    """
    import sympy

    swap = {}
    for number in expr.atoms(sympy.Rational):
        if number.is_Integer:
            continue
        rest, twos = _strip(int(number.q), 2)
        rest, fives = _strip(rest, 5)
        if rest != 1:
            continue
        places = max(twos, fives)
        scaled = abs(int(number.p)) * 10**places // int(number.q)
        digits = str(scaled).rjust(places + 1, "0")
        decimal = sympy.Symbol(f"{digits[:-places]}.{digits[-places:]}")
        swap[number] = -decimal if number < 0 else decimal
    return expr.xreplace(swap)


def _strip(n: int, p: int) -> tuple[int, int]:
    count = 0
    while n % p == 0:
        n //= p
        count += 1
    return n, count


def _printer(names: Mapping[sympy.Symbol, str], angles: Mapping[sympy.Symbol, int]):
    import sympy
    from sympy.printing.latex import LatexPrinter

    class SeedPrinter(LatexPrinter):
        def _print_Function(self, expr: sympy.Function, exp: str | None = None) -> str:  # noqa: N802 (SymPy's printer API)
            letter = {sympy.sin: "S", sympy.cos: "C"}.get(expr.func)
            index = _angle_index(expr.args[0], angles) if letter else None
            if index is None:
                return super()._print_Function(expr, exp)
            base = rf"\mathrm{{{letter}}}_{{{index}}}"
            return base if exp is None else rf"{base}^{{{exp}}}"

    return SeedPrinter({"symbol_names": dict(names), "mul_symbol": None})


def _angle_index(arg: sympy.Expr, angles: Mapping[sympy.Symbol, int]) -> str | None:
    terms = arg.args if arg.is_Add else (arg,)
    if not all(term in angles for term in terms):
        return None
    indices = sorted(angles[term] for term in terms)
    separator = "," if max(indices) > 9 else ""
    return separator.join(str(i) for i in indices)
