"""The holding efforts derived symbolically (SymPy) from an arm's URDF.

Modules: :mod:`~rrp_pin.symbolic.exact` (a URDF's numbers read exactly, angles snapped
to multiples of π), :mod:`~rrp_pin.symbolic.tree` (its kinematic tree and link poses),
:mod:`~rrp_pin.symbolic.sources` (the RRP xacro rendered with symbols, or a robot's
file), :mod:`~rrp_pin.symbolic.derive` (gravity, force and moment efforts),
:mod:`~rrp_pin.symbolic.identity` (proof of equality by algebra),
:mod:`~rrp_pin.symbolic.simplify` (readable forms within a time budget),
:mod:`~rrp_pin.symbolic.latex` (the report's notation), :mod:`~rrp_pin.symbolic.numeric`
(fast functions by ``lambdify``), :mod:`~rrp_pin.symbolic.notes` (what was snapped or
left unsimplified), :mod:`~rrp_pin.symbolic.equations` (the result),
:mod:`~rrp_pin.symbolic.seed_forms` (the report's own expressions, against it),
:mod:`~rrp_pin.symbolic.text` (the result as plain text for the pages) and
:mod:`~rrp_pin.symbolic.shipped` (the RRP arm's text, shipped with the package). SymPy is
imported only when a function here runs.
"""

from rrp_pin.symbolic.equations import Equations, equations
from rrp_pin.symbolic.numeric import NumericEquations

__all__ = ["Equations", "NumericEquations", "equations"]
