"""A URDF's numbers read exactly: decimals as rationals, angles snapped to k π/n and logged.

A URDF writes ``1.5707963`` where it means π/2. Read as a float, that number leaves
ghost terms of 1e-12 in a symbolic result; read as the rational 15707963/10000000 it is
exact but makes every expression several times larger. So a number that is an angle
(an ``rpy`` entry, a locked joint's angle) within ``snap_tol_rad`` of a multiple k π/n
with a small n is replaced by that multiple, and each replacement is kept as a
`Snap` and logged (logger ``rrp_pin.symbolic``). Any other number is read as the
rational its decimal text states. Text that is not a number is read as an expression
only in the symbols handed in (the xacro model rendered with symbols), never evaluated
otherwise.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from rrp_pin.errors import ModelBuildError

if TYPE_CHECKING:
    import sympy

__all__ = ["SNAP_DENOMINATORS", "ExactNumbers", "Snap", "largest_change_rad"]

SNAP_DENOMINATORS = (1, 2, 3, 4, 6, 8, 12)
"""The n of k π/n that an angle may be snapped to."""

_LOG = logging.getLogger("rrp_pin.symbolic")


@dataclass(frozen=True)
class Snap:
    """An angle of the URDF replaced by a multiple of π.

    Attributes
    ----------
    where
        The element and attribute, e.g. ``"joint wrist_1_joint origin rpy[1]"``.
    text
        The number as the URDF writes it.
    snapped
        The multiple of π it became, as SymPy prints it (``"pi/2"``).
    change_rad
        ``|snapped - text|`` [rad].
    """

    where: str
    text: str
    snapped: str
    change_rad: float

    def __str__(self) -> str:
        return f"{self.where}: {self.text} → {self.snapped} (changed by {self.change_rad:.2g} rad)"


@dataclass
class ExactNumbers:
    """Reads numbers exactly, snapping angles, and keeps what it snapped.

    Parameters
    ----------
    symbols
        Names the text may use, for a URDF rendered with symbols; empty for a plain URDF.
    snap_tol_rad
        An angle within this of k π/n (n in `SNAP_DENOMINATORS`) is snapped to it
        [rad]; ``None`` reads every angle as its exact decimal.
    """

    symbols: Mapping[str, sympy.Symbol] = field(default_factory=dict)
    snap_tol_rad: float | None = 1e-6
    snaps: list[Snap] = field(default_factory=list)

    def number(self, text: str, where: str) -> sympy.Expr:
        """The exact value of ``text``: a rational, or an expression in the symbols.

        Raises
        ------
        ModelBuildError
            If the text is neither a number nor an expression in the known symbols.
        """
        import sympy

        text = text.strip()
        if not text or any(c.isspace() for c in text):
            raise ModelBuildError(where, f"{text!r} is not one number")
        try:
            return sympy.Rational(text)
        except (TypeError, ValueError, SyntaxError):
            pass
        if self.symbols:
            from sympy.parsing.sympy_parser import (
                parse_expr,
                rationalize,
                standard_transformations,
            )

            try:
                value = parse_expr(
                    text,
                    local_dict=dict(self.symbols),
                    global_dict={
                        "Integer": sympy.Integer,
                        "Rational": sympy.Rational,
                        "Float": sympy.Float,
                        "Symbol": sympy.Symbol,
                    },
                    transformations=(*standard_transformations, rationalize),
                )
            except (TypeError, ValueError, SyntaxError, NameError):
                value = None
            if isinstance(value, sympy.Expr) and value.free_symbols <= set(self.symbols.values()):
                return value
        raise ModelBuildError(where, f"{text!r} is not a number")

    def numbers(self, text: str, where: str, count: int = 3) -> list[sympy.Expr]:
        """The ``count`` numbers of a space-separated attribute such as ``xyz``."""
        parts = text.split()
        if len(parts) != count:
            raise ModelBuildError(where, f"{text!r} should be {count} numbers")
        return [self.number(p, f"{where}[{i}]") for i, p in enumerate(parts)]

    def angle(self, text: str, where: str) -> sympy.Expr:
        """The exact value of an angle [rad], snapped to k π/n when within tolerance."""
        value = self.number(text, where)
        snapped = self._snap(value)
        if snapped is None or snapped == value:
            return value
        change = abs(float(value - snapped))
        snap = Snap(where, text.strip(), str(snapped), change)
        self.snaps.append(snap)
        _LOG.info("snapped %s", snap)
        return snapped

    def angles(self, text: str, where: str) -> list[sympy.Expr]:
        """The three angles of an ``rpy`` attribute."""
        parts = text.split()
        if len(parts) != 3:
            raise ModelBuildError(where, f"{text!r} should be 3 numbers")
        return [self.angle(p, f"{where}[{i}]") for i, p in enumerate(parts)]

    def _snap(self, value: sympy.Expr) -> sympy.Expr | None:
        import sympy

        if self.snap_tol_rad is None or not value.is_Rational or value == 0:
            return None
        x = float(value)
        for n in SNAP_DENOMINATORS:
            k = round(x * n / math.pi)
            if k != 0 and abs(x - k * math.pi / n) <= self.snap_tol_rad:
                return sympy.Rational(k, n) * sympy.pi
        return None

    @property
    def largest_change_rad(self) -> float:
        """The largest change any snap made [rad]; 0 when nothing was snapped."""
        return largest_change_rad(self.snaps)


def largest_change_rad(snaps: Iterable[Snap]) -> float:
    """The largest change any of ``snaps`` made [rad]; 0 when there are none."""
    return max((s.change_rad for s in snaps), default=0.0)
