"""The efforts API shared by the RRP arm and other robots: FK, holding efforts, Jacobians.

Each method takes one configuration of shape ``(nq,)`` or a batch ``(N, nq)`` and returns
the same leading shape. From :data:`rrp_pin.model.statics.BATCH_MIN` configurations on, gravity
and a constant tip force go through Pinocchio's threaded batch RNEA
(:class:`rrp_pin.model.statics.BatchStatics`); fewer go through a plain loop, which is cheaper
for them.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin._validate import as_batch, as_vector, restore_shape
from rrp_pin.errors import InvalidValueError
from rrp_pin.model import statics

if TYPE_CHECKING:
    import pinocchio

__all__ = ["STANDARD_GRAVITY", "Efforts"]

STANDARD_GRAVITY = (0.0, 0.0, -9.81)
"""The seed's gravity vector [m/s^2], world axes."""

Array = NDArray[np.float64]


class Efforts:
    """Mixin: needs ``model`` (``pinocchio.Model``), ``_data`` and ``_tip_id`` attributes."""

    model: pinocchio.Model
    _data: pinocchio.Data
    _tip_id: int
    _batch: statics.BatchStatics | None = None

    def _batch_statics(self) -> statics.BatchStatics:
        if self._batch is None:
            self._batch = statics.BatchStatics(self.model, self._tip_id)
        return self._batch

    def fk(self, q: ArrayLike) -> Array:
        """Tip position [m], world frame, computed by Pinocchio: ``(3,)`` or ``(N, 3)``.

        Parameters
        ----------
        q
            Joint values [rad or m], shape ``(nq,)`` or ``(N, nq)``.
        """
        qs, single = as_batch("q", q, self.model.nq)
        out = statics.frame_positions(self.model, self._data, self._tip_id, qs)
        return restore_shape(out, single)

    def gravity_torques(self, q: ArrayLike, gravity: ArrayLike = STANDARD_GRAVITY) -> Array:
        """Holding efforts against gravity, ``g(q) = dV/dq`` [N·m or N].

        Parameters
        ----------
        q
            Configurations, shape ``(nq,)`` or ``(N, nq)``.
        gravity
            Gravity acceleration [m/s^2], world axes.
        """
        qs, single = as_batch("q", q, self.model.nq)
        g = as_vector("gravity", gravity)
        if len(qs) >= statics.BATCH_MIN:
            out = self._batch_statics().gravity_torques(qs, g)
        else:
            out = statics.gravity_torques(self.model, self._data, qs, g)
        return restore_shape(out, single)

    def force_torques(self, q: ArrayLike, force: ArrayLike) -> Array:
        """Holding efforts against a force at the tip, ``-J(q)^T F`` [N·m or N].

        Parameters
        ----------
        q
            Configurations, shape ``(nq,)`` or ``(N, nq)``.
        force
            Force [N] applied to the arm at the tip point, world axes; shape ``(3,)``
            (the same force for every configuration) or ``(N, 3)``.
        """
        qs, single = as_batch("q", q, self.model.nq)
        forces, one_force = as_batch("force", force)
        if forces.shape[0] not in (1, qs.shape[0]):
            raise InvalidValueError(
                "force",
                f"array of shape {forces.shape}",
                f"shape (3,) or ({len(qs)}, 3) to match q",
            )
        if one_force and len(qs) >= statics.BATCH_MIN:
            out = self._batch_statics().force_torques(qs, forces[0])
        else:
            each = np.broadcast_to(forces, (len(qs), 3))
            out = statics.force_torques(self.model, self._data, self._tip_id, qs, each)
        return restore_shape(out, single)

    def tip_jacobian(self, q: ArrayLike) -> Array:
        """Linear Jacobian of the tip point, ``LOCAL_WORLD_ALIGNED`` (world axes).

        Parameters
        ----------
        q
            Configurations, shape ``(nq,)`` or ``(N, nq)``.

        Returns
        -------
        numpy.ndarray
            Shape ``(3, nv)`` or ``(N, 3, nv)``: ``dp/dq`` [m/rad, m/m].
        """
        qs, single = as_batch("q", q, self.model.nq)
        jacobians = statics.tip_jacobians(self.model, self._data, self._tip_id, qs)
        return jacobians[0] if single else jacobians
