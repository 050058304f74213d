"""The holding efforts derived symbolically (SymPy) from an arm's URDF.

Modules: `exact` (a URDF's numbers read exactly, angles snapped
to multiples of π), `tree` (its kinematic tree and link poses),
`sources` (the RRP xacro rendered with symbols, or a robot's
file), `derive` (gravity, force and moment efforts),
`identity` (proof of equality by algebra),
`simplify` (readable forms within a time budget),
`latex` (the report's notation), `numeric`
(fast functions by ``lambdify``), `notes` (what was snapped or
left unsimplified), `equations` (the result),
`seed_forms` (the report's own expressions, against it),
`text` (the result as plain text for the pages) and
`shipped` (the RRP arm's text, shipped with the package). SymPy is
imported only when a function here runs.
"""

from rrp_pin.symbolic.equations import Equations, equations
from rrp_pin.symbolic.numeric import NumericEquations

__all__ = ["Equations", "NumericEquations", "equations"]
