"""The one-line notes on a derivation: URDF angles snapped, expressions left unsimplified.

Both the equations ([`Equations`][rrp_pin.Equations]) and their plain text
(`EquationsText`) say them, in the same words.
"""

from __future__ import annotations

__all__ = ["notes_on"]


def notes_on(snapped: int, largest_rad: float, simplified: tuple[bool, ...]) -> tuple[str, ...]:
    """The one-line notes on ``snapped`` angles and on what was not simplified.

    Parameters
    ----------
    snapped
        How many URDF angles were read as multiples of π.
    largest_rad
        The largest change a snap made [rad].
    simplified
        For each expression, whether it was simplified within the budget.
    """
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
