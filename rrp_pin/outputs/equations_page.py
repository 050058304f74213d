"""The derived equations as Markdown: ``equations.md``, and the section of ``report.md``.

Math is written for GitHub and for the docs site (MkDocs with ``pymdownx.arithmatex``):
``$...$`` inline and one ``$$`` block per equation. The page holds no timings, so the
same arm always gives the same text.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from rrp_pin._markdown import table
from rrp_pin.symbolic.latex import effort_latex, latex_of
from rrp_pin.symbolic.seed_forms import seed_residuals

if TYPE_CHECKING:
    from rrp_pin.symbolic.equations import Equations

__all__ = ["EQUATIONS_MD", "equations_markdown", "equations_section"]

EQUATIONS_MD = "equations.md"
"""File name of the equations page in an output folder."""

_MEANING = {
    "d1": ("height of R2 above the base point O", "m"),
    "s3_max": ("upper end of the stroke, length of link 3 (the report's l)", "m"),
    "a2": ("length of link 2, lower end of the stroke", "m"),
    "m1": ("mass of link 1", "kg"),
    "m2": ("mass of link 2", "kg"),
    "m3": ("mass of link 3", "kg"),
    "g": ("magnitude of gravity, which points along -z", "m/s²"),
}
_PARTS = {
    "g": ("Gravity", "the report's eqs. 2.13-2.15", "$\\tau^{(g)} = \\partial V / \\partial q$"),
    "F": ("Tip force", "eqs. 2.6-2.8", "$\\tau^{(F)} = -J(q)^T F$, $F = (F_x, F_y, F_z)$ [N]"),
    "M": ("Tip moment", "", "$\\tau^{(M)} = -J_\\omega(q)^T M$, $M = (M_x, M_y, M_z)$ [N·m]"),
}


def equations_section(eqs: Equations, level: int = 2) -> list[str]:
    """The equations as Markdown lines under headings of ``level`` and deeper."""
    names = eqs.latex_names()
    rrp = eqs.name == "RRP arm"
    head = "#" * level
    lines = [
        "Holding efforts (what each joint applies to keep the arm still), derived by "
        "rrp-pin in SymPy from the URDF"
        + (
            " of the xacro model with its parameters as symbols"
            if rrp
            else ", its numbers read exactly"
        )
        + ". Shorthand: "
        "$\\mathrm{C}_{i} = \\cos\\theta_i$, $\\mathrm{S}_{i} = \\sin\\theta_i$, "
        "$\\mathrm{C}_{ij} = \\cos(\\theta_i + \\theta_j)$. The total is "
        "$\\tau = \\tau^{(g)} + \\tau^{(F)}" + (" + \\tau^{(M)}$." if eqs.moment else "$."),
        "",
    ]
    rows = []
    for symbol, slides in zip(eqs.q, eqs.prismatic, strict=True):
        kind = "prismatic joint [m]" if slides else "revolute joint [rad]"
        rows.append((f"${names[symbol]}$", f"`{symbol.name}`, {kind}", ""))
    for name, value in eqs.values.items():
        meaning, unit = _MEANING.get(name, (name, ""))
        shown = names[next(s for s in names if s.name == name)]
        rows.append((f"${shown}$", meaning, f"{value:g} {unit}"))
    lines += table(["symbol", "meaning", "value"], rows)
    by_part: dict[str, list[str]] = {}
    for lhs, rhs, _ in eqs.latex_lines():
        part = lhs.rsplit("(", 1)[1][0]
        by_part.setdefault(part, []).append(f"$$\n{lhs} = {rhs}\n$$")
    for part, blocks in by_part.items():
        title, seed, formula = _PARTS[part]
        lines += [f"{head}# {title}", "", formula + (f" ({seed})." if rrp and seed else "."), ""]
        for block in blocks:
            lines += [block, ""]
    lines += _proof_lines(eqs)
    if rrp:
        lines += _against_the_report(eqs, head)
    return lines


def equations_markdown(eqs: Equations) -> str:
    """The whole ``equations.md`` page."""
    lines = [f"# Equations of the {eqs.name}", "", *equations_section(eqs, level=1)]
    return "\n".join(lines).rstrip() + "\n"


def _proof_lines(eqs: Equations) -> list[str]:
    done, total = sum(eqs.simplified), len(eqs.simplified)
    if done == total:
        proof = (
            "Each line is simplified and proven equal to the expression as derived, by "
            "reduction modulo $\\mathrm{C}_i^2 + \\mathrm{S}_i^2 = 1$."
        )
    else:
        proof = (
            f"{done} of {total} lines are simplified and proven equal to the expression as "
            "derived; the others are shown as derived: simplifying them did not end within "
            "the time budget."
        )
    lines = [proof]
    if eqs.snaps:
        largest = max(s.change_rad for s in eqs.snaps)
        lines += [
            "",
            f"{len(eqs.snaps)} angles of the URDF were read as multiples of π (the largest "
            f"change {largest:.2g} rad): " + "; ".join(f"`{s}`" for s in eqs.snaps) + ".",
        ]
    return [*lines, ""]


def _against_the_report(eqs: Equations, head: str) -> list[str]:
    names = eqs.latex_names()
    angles = {s: i for i, s in enumerate(eqs.q, start=1) if not eqs.prismatic[i - 1]}
    rows = []
    for item in seed_residuals(eqs):
        lhs = effort_latex(item.index, eqs.prismatic[item.index - 1], item.part)
        residual = latex_of(item.residual, names, angles)
        verdict = "equal" if item.agrees else "differs"
        rows.append((item.where, f"${lhs}$", f"${residual}$", verdict))
    lines = [
        f"{head}# Against the report",
        "",
        "Derived minus the report's expression, at $a_{2} = 0$ (the report's link 2 at "
        "R2): zero proves the hand derivation right. The appendix table A.1 evaluated two "
        "expressions other than the text's (see the seed errata, E1 and E2).",
        "",
        *table(["report", "effort", "derived − report", "verdict"], rows),
    ]
    return lines
