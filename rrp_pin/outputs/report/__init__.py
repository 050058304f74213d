"""``report.md``: the analysis as a report a student can hand in, in the seed's units.

Sections: the case, its segments, the sign convention, the equations (when derived), the
peak efforts, the figures, the 3D still (here), the sizing, the samples in the layout of
the seed's appendix A.1 and the comparison with the report, cell by cell, pointing to the
seed errata (`tables`), and the dynamics and the force
capability (`dynamics`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

from rrp_pin.analysis._markdown import fixed, inert, name, table, vec
from rrp_pin.analysis.describe import effort_decimals, effort_symbol, peak_values, round_off, when
from rrp_pin.analysis.motion_view import view_of
from rrp_pin.analysis.result import Analysis
from rrp_pin.outputs.equations_page import equations_section
from rrp_pin.outputs.plots import FIGURES
from rrp_pin.outputs.report.dynamics import capacity_section, dynamics_section
from rrp_pin.outputs.report.tables import data_section, seed_section, sizing_section
from rrp_pin.outputs.seed_table import is_seed_case

if TYPE_CHECKING:
    from rrp_pin.symbolic.text import EquationsText

__all__ = ["ReportFiles", "report_markdown"]


@dataclass(frozen=True)
class ReportFiles:
    """What the report links to, as paths relative to the report's folder.

    Attributes
    ----------
    scene_html
        The meshcat snapshot.
    scene_png
        The still of the scene, or ``None`` when it could not be rendered.
    scene_note
        Why there is no still (one line), when there is none.
    errata
        Link to the errata page: ``seed-errata.md`` beside a written report (the run copies
        it there), ``docs/seed-errata.md`` of the checkout by default.
    polytope_n_per_m
        The scale the scene draws the force polytope at [N per m] (``inf``: not drawn).
    figures
        Whether the figures were drawn (``--no-figures`` leaves them out).
    equations_md
        The equations page, when one was written.
    """

    scene_html: str = "scene.html"
    scene_png: str | None = "scene.png"
    scene_note: str = ""
    errata: str = "docs/seed-errata.md"
    polytope_n_per_m: float = float("inf")
    equations_md: str | None = None
    figures: bool = True


def _case_section(analysis: Analysis) -> list[str]:
    case = analysis.case
    arm, form = case.arm, analysis.arm.closed_form
    rows = form.parameter_rows()
    title = form.title()
    if not rows or title is None:
        rows = [
            ("robot", name(arm.name), ""),
            ("tip frame", name(analysis.arm.tip_frame), ""),
            ("tip offset in the tip frame", vec(analysis.arm.tip_offset or (0, 0, 0), 1e3), "mm"),
            ("joints", ", ".join(map(name, analysis.joint_names)), ""),
            ("locked joints", ", ".join(map(name, arm.locked_joints)) or "none", ""),
        ]
        title = f"Robot {name(arm.name)}, {analysis.route.method(analysis)}"
    rows += [
        ("tip force F (world axes, on the arm)", vec(case.force_world), "N"),
        *(
            [("tip moment M (world axes, on the arm)", vec(case.moment_world), "N·m")]
            if any(case.moment_world)
            else []
        ),
        *(
            [
                ("payload mass, held at the tip", f"{case.payload_mass_kg:.6g}", "kg"),
                ("payload centre (tip frame, from the tip)", vec(case.payload_com_m, 1e3), "mm"),
                (
                    "payload inertia Ixx, Iyy, Izz, Ixy, Ixz, Iyz (about its centre)",
                    ", ".join(f"{v:.6g}" for v in case.payload_inertia_kgm2),
                    "kg·m²",
                ),
            ]
            if case.payload is not None
            else []
        ),
        ("gravity g", vec(case.gravity_world), "m/s²"),
    ]
    motion_rows, motion = view_of(analysis).case_rows(analysis)
    rows += motion_rows
    deviation = float(round_off(analysis.orientation_deviation_rad))
    if analysis.orientation_held:
        held = f"{deviation:.2g} rad" if deviation else "round-off (under 1e-9 rad)"
        orientation = f"held at its start; the largest deviation is {held}"
    else:
        orientation = f"free: it turns up to {math.degrees(deviation):.4g}° from its start"
    rows.append(("tool orientation", orientation, ""))
    return [
        "## Case",
        "",
        f"{title}; {motion}.",
        "",
        *table(["quantity", "value", "unit"], rows),
    ]


def _segments_section(analysis: Analysis) -> list[str]:
    return view_of(analysis).segments_section(analysis)


def _warnings_section(analysis: Analysis) -> list[str]:
    if not analysis.warnings:
        return []
    return ["## Warnings", "", *(f"- {name(w)}" for w in analysis.warnings), ""]


def _convention_section(analysis: Analysis) -> list[str]:
    lines = [
        "## Sign convention",
        "",
        "Every effort is what the actuator applies to **hold** the arm at rest: the gravity",
        "part is g(q) = dV/dq (Pinocchio's `computeGeneralizedGravity`), the tip-force part is",
        "−J(q)ᵀ F with J the tip's linear Jacobian in `LOCAL_WORLD_ALIGNED`, the total is their",
        f"sum. {_revolute_unit(analysis)} for revolute joints, N for prismatic ones.",
        "",
    ]
    if is_seed_case(analysis):
        lines += [
            "The report's gravitational columns use the opposite sign (erratum E1); its",
            "external-force columns use this one.",
            "",
        ]
    return lines


def _peaks_section(analysis: Analysis) -> list[str]:
    rows = [
        [
            f"{name(effort_symbol(joint))} ({values[0][1]})",
            *(f"{fixed(v, effort_decimals(unit))} at {when(t)}" for v, unit, t in values),
        ]
        for joint, values in peak_values(analysis)
    ]
    return [
        "## Peak holding efforts",
        "",
        "The signed value where the magnitude is largest, and when.",
        "",
        *table(["effort", "gravity", "tip force", "total"], rows),
    ]


def _figures_section(files: ReportFiles) -> list[str]:
    lines = ["## Figures", ""]
    if not files.figures:
        lines += ["Not drawn for this run (`--no-figures`).", ""]
    for spec in FIGURES.values() if files.figures else ():
        lines += [f"![{spec.caption}]({spec.file})", "", f"*{spec.caption}*", ""]
    lines += ["## 3D scene", ""]
    if files.scene_png is not None:
        lines += [f"![The arm at the start of the path]({files.scene_png})", ""]
    else:
        lines += [f"No still of the scene: {files.scene_note}", ""]
    lines += [
        f"The arm at the start of the path. Open [{files.scene_html}]({files.scene_html}) in a",
        "browser (offline) to turn the view and play the move. Grey spheres: centres of mass",
        "(volume proportional to mass); purple: the path; red arrow: the tip force (its",
        "direction; not to scale); thin lines: the world frame (x red, y green, z blue).",
    ]
    if math.isfinite(files.polytope_n_per_m):
        lines += [
            "Translucent green: the force polytope, every tip force the actuators can hold, at",
            f"the tip, drawn at {files.polytope_n_per_m:.4g} N per m (it changes along the move).",
        ]
    return [*lines, ""]


def _revolute_unit(analysis: Analysis) -> str:
    form = analysis.arm.closed_form
    unit = form.revolute_effort_unit[1]
    return f"{unit} ({form.effort_unit_note})" if form.effort_unit_note else unit


def _arm_name(analysis: Analysis) -> str:
    return name(analysis.case.arm.display_name)


def _equations_section(
    eqs: EquationsText | None, files: ReportFiles, payload_kg: float | None
) -> list[str]:
    if eqs is None:
        return []
    link = (
        f" The same on its own page: [{files.equations_md}]({files.equations_md})."
        if files.equations_md
        else ""
    )
    if payload_kg is not None:
        link += f" They are the URDF's, without the {payload_kg:g} kg payload."
    section = equations_section(eqs, level=2)
    return ["## Equations", "", section[0] + link, *section[1:]]


def report_markdown(
    analysis: Analysis, files: ReportFiles | None = None, equations: EquationsText | None = None
) -> str:
    """The whole ``report.md`` text for ``analysis``.

    Parameters
    ----------
    analysis
        The analysed case.
    files
        Where the linked files are, relative to the report; the defaults of
        `ReportFiles` when omitted.
    equations
        The text of the arm's derived equations (``text_of(rrp_pin.equations(arm))``),
        shown after the sign convention; none when omitted.
    """
    files = files or ReportFiles()
    where = view_of(analysis).where(analysis)
    lines = [
        f"# Quasi-static holding efforts of the {_arm_name(analysis)} along {where}",
        "",
        f"Made by rrp-pin from the URDF `{analysis.arm.urdf_filename}` in Pinocchio; the samples",
        f"in SI units are in `reactions.csv`. Units here: mm, {_revolute_unit(analysis)}, N, s.",
        "",
        *_case_section(analysis),
        *_segments_section(analysis),
        *_warnings_section(analysis),
        *_convention_section(analysis),
        *_equations_section(
            equations,
            files,
            None if analysis.case.payload is None else analysis.case.payload_mass_kg,
        ),
        *_peaks_section(analysis),
        *_figures_section(files),
        *sizing_section(analysis),
        *dynamics_section(analysis),
        *capacity_section(analysis),
        *data_section(analysis),
        *seed_section(analysis, files.errata),
    ]
    return inert("\n".join(lines).rstrip() + "\n")
