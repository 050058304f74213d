"""A recorded or planned joint trajectory: joint values at given times, and their rates.

Its rows are its samples: times ``t_s`` [s], strictly increasing, and the joint values
``q`` [rad or m] at them, optionally with the velocities ``qd`` and accelerations ``qdd``.
Given rates are used as they are. A missing one is the derivative of a cubic spline
(`scipy.interpolate.CubicSpline`, not-a-knot ends: exact for a cubic) through the samples:
``qd`` and ``qdd`` the first and second derivatives of the spline through ``q``, or,
when only ``qd`` is given, ``qdd`` the derivative of the spline through ``qd``.
[`rates_from`][rrp_pin.motion.trajectory.Trajectory] says which.

At a row's time the values are the row's, exactly. Between rows, within the
trajectory's time span, they come from the splines: the spline through each given array
(``q``, and ``qd`` or ``qdd`` where given), a missing rate the derivative as above. Within
a few samples of the ends the spline has fewer neighbours, and its rates are the less
sure (a recorded start or stop at rest is not assumed: give the rates where they are
known).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, ClassVar

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rrp_pin._validate import as_real_array
from rrp_pin.errors import InvalidValueError

if TYPE_CHECKING:
    from scipy.interpolate import CubicSpline

__all__ = ["MIN_ROWS", "MIN_SPLINE_ROWS", "Trajectory"]

Array = NDArray[np.float64]

MIN_ROWS = 2
"""Fewest rows a trajectory may have."""
MIN_SPLINE_ROWS = 4
"""Fewest rows a trajectory whose rates come from a spline may have."""

_FROM_FILE = "file"
_FROM_SPLINE = "spline"


@dataclass(frozen=True, eq=False, init=False)
class Trajectory:
    """Joint values at given times, with their velocities and accelerations.

    ``Trajectory(t_s, q, qd=None, qdd=None)``.

    Parameters
    ----------
    t_s
        Sample times [s], strictly increasing, shape ``(N,)``.
    q
        Joint values [rad or m], shape ``(N, n)``: row ``i`` at ``t_s[i]``.
    qd, qdd
        Joint velocities [rad/s or m/s] and accelerations [rad/s^2 or m/s^2], shape
        ``(N, n)``, or ``None``: from the splines (see the module).

    Attributes
    ----------
    t_s, q, qd, qdd
        The rows (read-only arrays); ``qd`` and ``qdd`` given or from the splines.
    rates_from
        Where the rates come from: ``"file"`` (both given), ``"spline"`` (neither),
        ``"file (velocities), spline (accelerations)"`` or
        ``"spline (velocities), file (accelerations)"``.

    Raises
    ------
    InvalidValueError
        If ``t_s`` is not a vector of at least `MIN_ROWS` finite, strictly increasing
        times (at least `MIN_SPLINE_ROWS` when a rate comes from a spline), or ``q``,
        ``qd`` or ``qdd`` is not a finite ``(N, n)`` array; the message names the first
        offending row (and column).
    """

    kind: ClassVar[str] = "trajectory"
    segments: ClassVar[tuple[()]] = ()
    dwell_s: ClassVar[float] = 0.0
    t_s: Array
    q: Array
    qd: Array
    qdd: Array
    rates_from: str
    _q_spline: CubicSpline = field(repr=False)
    _qd_spline: CubicSpline = field(repr=False)
    _qdd_spline: CubicSpline = field(repr=False)
    _qd_order: int = field(repr=False)
    _qdd_order: int = field(repr=False)

    def __init__(
        self,
        t_s: ArrayLike,
        q: ArrayLike,
        qd: ArrayLike | None = None,
        qdd: ArrayLike | None = None,
    ) -> None:
        from scipy.interpolate import CubicSpline  # imported when used: it is a heavy import

        t = _times(t_s)
        q_rows = _rows("q", q, len(t), "joint value [rad or m]")
        n = q_rows.shape[1]
        qd_rows = None if qd is None else _rows("qd", qd, len(t), "velocity [rad/s or m/s]", n)
        qdd_rows = (
            None if qdd is None else _rows("qdd", qdd, len(t), "acceleration [rad/s^2 or m/s^2]", n)
        )
        if (qd_rows is None or qdd_rows is None) and len(t) < MIN_SPLINE_ROWS:
            raise InvalidValueError(
                "t_s",
                _count(len(t)),
                f"at least {MIN_SPLINE_ROWS} rows to take the rates from a cubic spline",
                "give more rows, or both qd and qdd",
            )
        q_spline = CubicSpline(t, q_rows, axis=0)
        if qd_rows is None:
            qd_spline, qd_order = q_spline, 1
            qd_rows = q_spline(t, 1)
        else:
            qd_spline, qd_order = CubicSpline(t, qd_rows, axis=0), 0
        if qdd_rows is None:
            qdd_spline, qdd_order = qd_spline, qd_order + 1
            qdd_rows = qd_spline(t, qdd_order)
        else:
            qdd_spline, qdd_order = CubicSpline(t, qdd_rows, axis=0), 0
        sources = (
            _FROM_SPLINE if qd is None else _FROM_FILE,
            _FROM_SPLINE if qdd is None else _FROM_FILE,
        )
        if sources[0] == sources[1]:
            rates_from = sources[0]
        else:
            rates_from = f"{sources[0]} (velocities), {sources[1]} (accelerations)"
        for name, value in (
            ("t_s", t),
            ("q", q_rows),
            ("qd", qd_rows),
            ("qdd", qdd_rows),
            ("rates_from", rates_from),
            ("_q_spline", q_spline),
            ("_qd_spline", qd_spline),
            ("_qdd_spline", qdd_spline),
            ("_qd_order", qd_order),
            ("_qdd_order", qdd_order),
        ):
            if isinstance(value, np.ndarray):
                value = value.copy()  # the caller's arrays stay theirs, and writable
                value.setflags(write=False)
            object.__setattr__(self, name, value)

    @property
    def n_joints(self) -> int:
        """Number of joints n."""
        return int(self.q.shape[1])

    @property
    def start_s(self) -> float:
        """Time [s] of the first row."""
        return float(self.t_s[0])

    @property
    def end_s(self) -> float:
        """Time [s] of the last row."""
        return float(self.t_s[-1])

    @property
    def duration_s(self) -> float:
        """Time span T [s] from the first row to the last."""
        return self.end_s - self.start_s

    @property
    def switch_times_s(self) -> Array:
        """Its first and last rows' times [s]: a trajectory has no segments."""
        return np.array([self.start_s, self.end_s])

    def sample_times(self, rate_hz: float | None = None) -> Array:
        """Its rows' times [s], shape ``(N,)`` (a copy): its rows are its samples.

        Parameters
        ----------
        rate_hz
            Not used: a trajectory is sampled at its rows whatever the rate.
        """
        return self.t_s.copy()

    def segment_index(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> NDArray[np.int64]:
        """0 for every time: a trajectory is one segment."""
        return np.zeros(np.shape(t_s), dtype=np.int64)

    def fine_grid(self) -> tuple[Array, Array]:
        """Its rows' times [s] and the trapezoid rule's weights [s] over them.

        ``sum(w * f(t))`` is then ``∫ f dt`` from the first row to the last; the rows are
        what is known of the motion, so the integrals of the motors use them alone.
        """
        gaps = np.diff(self.t_s)
        weights = np.zeros(len(self.t_s))
        weights[:-1] += 0.5 * gaps
        weights[1:] += 0.5 * gaps
        return self.t_s.copy(), weights

    def positions(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Joint values [rad or m] at times ``t_s`` [s], shape ``t_s.shape + (n,)``.

        Raises
        ------
        InvalidValueError
            If a time is not within the trajectory's span (``snap_tol_s`` [s] beyond
            its ends is taken as the end).
        """
        return self._at(t_s, snap_tol_s, self.q, self._q_spline, 0)

    def velocities(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Joint velocities [rad/s or m/s] at times ``t_s`` [s], ``t_s.shape + (n,)``.

        Raises
        ------
        InvalidValueError
            As [`positions`][rrp_pin.motion.trajectory.Trajectory.positions].
        """
        return self._at(t_s, snap_tol_s, self.qd, self._qd_spline, self._qd_order)

    def accelerations(self, t_s: ArrayLike, *, snap_tol_s: float = 1e-9) -> Array:
        """Joint accelerations [rad/s^2 or m/s^2] at times ``t_s`` [s], ``(..., n)``.

        Raises
        ------
        InvalidValueError
            As [`positions`][rrp_pin.motion.trajectory.Trajectory.positions].
        """
        return self._at(t_s, snap_tol_s, self.qdd, self._qdd_spline, self._qdd_order)

    def _at(
        self, t_s: ArrayLike, snap_tol_s: float, rows: Array, spline: CubicSpline, order: int
    ) -> Array:
        """The rows at their own times, the spline's derivative ``order`` between them."""
        t = np.asarray(t_s, dtype=float)
        flat = t.ravel()
        inside = (flat >= self.start_s - snap_tol_s) & (flat <= self.end_s + snap_tol_s)
        if not np.all(inside):
            first = int(np.flatnonzero(~inside)[0])
            raise InvalidValueError(
                "t",
                float(flat[first]),
                f"a time within the trajectory, [{self.start_s:.6g}, {self.end_s:.6g}] s",
            )
        flat = np.clip(flat, self.start_s, self.end_s)
        index = np.minimum(np.searchsorted(self.t_s, flat), len(self.t_s) - 1)
        on_row = self.t_s[index] == flat
        out = np.empty((flat.size, self.n_joints))
        out[on_row] = rows[index[on_row]]
        if not np.all(on_row):
            out[~on_row] = spline(flat[~on_row], order)
        return out.reshape((*t.shape, self.n_joints))


def _count(rows: int) -> str:
    return f"{rows} row" if rows == 1 else f"{rows} rows"


def _times(t_s: ArrayLike) -> Array:
    """The sample times as a finite, strictly increasing ``(N,)`` array, N >= MIN_ROWS."""
    t = as_real_array("t_s", t_s, finite=False)
    if t.ndim != 1:
        raise InvalidValueError(
            "t_s", f"array of shape {t.shape}", "a vector of times [s], one per row"
        )
    if len(t) < MIN_ROWS:
        raise InvalidValueError("t_s", _count(len(t)), f"at least {MIN_ROWS} rows")
    bad = np.flatnonzero(~np.isfinite(t))
    if bad.size:
        i = int(bad[0])
        raise InvalidValueError(f"t_s[{i}]", float(t[i]), "a finite time [s]")
    bad = np.flatnonzero(np.diff(t) <= 0)
    if bad.size:
        i = int(bad[0]) + 1
        raise InvalidValueError(
            f"t_s[{i}]",
            float(t[i]),
            f"a time after t_s[{i - 1}] = {float(t[i - 1])!r} s (times increase strictly)",
        )
    return t


def _rows(name: str, value: ArrayLike, count: int, what: str, n: int | None = None) -> Array:
    """``value`` as a finite ``(count, n)`` array (``n`` free when ``None``)."""
    array = as_real_array(name, value, finite=False)
    columns = "n" if n is None else str(n)
    if (
        array.ndim != 2
        or array.shape[0] != count
        or array.shape[1] < 1
        or (n is not None and array.shape[1] != n)
    ):
        raise InvalidValueError(
            name,
            f"array of shape {array.shape}",
            f"shape ({count}, {columns}): one row per time of t_s, one column per joint",
        )
    bad = np.argwhere(~np.isfinite(array))
    if bad.size:
        i, j = (int(x) for x in bad[0])
        raise InvalidValueError(f"{name}[{i}, {j}]", float(array[i, j]), f"a finite {what}")
    return array
