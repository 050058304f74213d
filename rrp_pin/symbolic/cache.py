"""Transitional: the names :mod:`rrp_pin.outputs.artifacts` imports from here until it moves.

The cache in the user's home is gone (issue 24): the RRP arm's equations are shipped with
the package, :mod:`rrp_pin.symbolic.shipped`. Delete this module once
``artifacts._equations`` calls :func:`rrp_pin.symbolic.shipped.equations_text`.
"""

from rrp_pin.symbolic.shipped import rrp_equations_text
from rrp_pin.symbolic.text import derived_text

__all__ = ["derived_text", "rrp_equations_text"]
