"""Derived equations as plain text: what a page shows, without SymPy, and as JSON.

:class:`EquationsText` holds the LaTeX of every line, the symbol table, what was
simplified and snapped and, for the RRP arm, the residuals against the report. The
outputs render it; :mod:`rrp_pin.symbolic.cache` keeps it between runs.
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass, replace
from typing import TYPE_CHECKING

from rrp_pin.symbolic.latex import effort_latex, latex_of
from rrp_pin.symbolic.seed_forms import seed_residuals

if TYPE_CHECKING:
    from rrp_pin.symbolic.equations import Equations

__all__ = ["EquationsText", "notes_on", "text_of"]


@dataclass(frozen=True)
class EquationsText:
    """The text of one arm's equations.

    Attributes
    ----------
    name
        The arm's name.
    joints
        ``(LaTeX symbol, joint name, prismatic)`` of each joint, in order.
    parameters
        ``(LaTeX symbol, name)`` of each other symbol (``g`` included).
    values
        Each of those symbols' value, by name [m, kg, m/s²].
    lines
        ``(part, left side, right side)`` of every equation; part ``g``, ``F`` or ``M``.
    simplified
        For each line, whether it is in its simplified, proven form.
    snaps
        Each snapped URDF angle, as text, and the largest change [rad].
    residuals
        For the RRP arm, ``(report, effort, derived - report, agrees)`` rows.
    """

    name: str
    joints: tuple[tuple[str, str, bool], ...]
    parameters: tuple[tuple[str, str], ...]
    values: dict[str, float]
    lines: tuple[tuple[str, str, str], ...]
    simplified: tuple[bool, ...]
    snaps: tuple[str, ...]
    largest_snap_rad: float
    residuals: tuple[tuple[str, str, str, bool], ...]

    @property
    def notes(self) -> tuple[str, ...]:
        """One line each on what was snapped and what could not be simplified in time."""
        return notes_on(len(self.snaps), self.largest_snap_rad, self.simplified)

    def with_values(self, values: dict[str, float]) -> EquationsText:
        """The same equations for an arm with other parameter values."""
        return replace(self, values=dict(values))

    def to_json(self) -> str:
        """The text as JSON (:meth:`from_json` reads it back)."""
        return json.dumps(asdict(self), sort_keys=True)

    @classmethod
    def from_json(cls, text: str) -> EquationsText:
        """Read :meth:`to_json`'s output.

        Raises
        ------
        ValueError
            If the text is not such JSON.
        """
        try:
            data = json.loads(text)
            return cls(
                name=str(data["name"]),
                joints=tuple((str(a), str(b), bool(c)) for a, b, c in data["joints"]),
                parameters=tuple((str(a), str(b)) for a, b in data["parameters"]),
                values={str(k): float(v) for k, v in data["values"].items()},
                lines=tuple((str(a), str(b), str(c)) for a, b, c in data["lines"]),
                simplified=tuple(bool(b) for b in data["simplified"]),
                snaps=tuple(str(s) for s in data["snaps"]),
                largest_snap_rad=float(data["largest_snap_rad"]),
                residuals=tuple(
                    (str(a), str(b), str(c), bool(d)) for a, b, c, d in data["residuals"]
                ),
            )
        except (KeyError, TypeError, ValueError, AttributeError) as error:
            raise ValueError(f"not the text of equations: {error}") from None


def notes_on(snapped: int, largest_rad: float, simplified: tuple[bool, ...]) -> tuple[str, ...]:
    """The one-line notes on ``snapped`` angles and on what was not simplified."""
    out = []
    if snapped:
        out.append(
            f"equations: {snapped} angles of the URDF read as multiples of pi "
            f"(largest change {largest_rad:.2g} rad)"
        )
    if not all(simplified):
        out.append(
            f"equations: {sum(simplified)} of {len(simplified)} expressions "
            f"simplified within the budget; the others are shown as derived"
        )
    return tuple(out)


def text_of(eqs: Equations) -> EquationsText:
    """The text of ``eqs`` (for the RRP arm with the residuals against the report)."""
    names = eqs.latex_names()
    joints = tuple((names[s], s.name, p) for s, p in zip(eqs.q, eqs.prismatic, strict=True))
    by_name = {symbol.name: latex for symbol, latex in names.items()}
    parameters = tuple((by_name[name], name) for name in eqs.values)
    parts = [part for part, printed, _ in eqs.parts() for _ in printed]
    lines = [(part, lhs, rhs) for part, (lhs, rhs, _) in zip(parts, eqs.latex_lines(), strict=True)]
    residuals = ()
    if eqs.parameters:
        angles = eqs.angle_numbers
        residuals = tuple(
            (
                item.where,
                effort_latex(item.index, eqs.prismatic[item.index - 1], item.part),
                latex_of(item.residual, names, angles),
                item.agrees,
            )
            for item in seed_residuals(eqs)
        )
    return EquationsText(
        name=eqs.name,
        joints=joints,
        parameters=parameters,
        values=dict(eqs.values),
        lines=tuple(lines),
        simplified=eqs.simplified,
        snaps=tuple(str(s) for s in eqs.snaps),
        largest_snap_rad=eqs.largest_snap_rad,
        residuals=residuals,
    )
