"""What the actuators must hold: sizing along the path, and the RRP arm's workspace envelope.

Modules: `sizing` and `envelope` (its function
``envelope`` is ``rrp_pin.envelope``). Uses
`rrp_pin.model`; the results are drawn and written by `rrp_pin.outputs`.
"""

from rrp_pin.design.envelope import Envelope
from rrp_pin.design.sizing import Sizing, size_actuators

__all__ = ["Envelope", "Sizing", "size_actuators"]
