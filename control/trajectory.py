"""Time-optimal, jerk-limited joint trajectories through waypoints, planned with ruckig.

The free ruckig build computes trajectories with intermediate waypoints only through a cloud
service, so a path through waypoints is chained from single state-to-state segments, each ending
at rest on its waypoint. A segment moves only the joints whose position changes (or that start
with a velocity); the others hold exactly. Within a segment the moving joints are time-
synchronised. `Motion` runs trajectories of disjoint joint sets in parallel on a held body.
"""

import bisect
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from ruckig import InputParameter, Result, Ruckig, RuckigError, Trajectory

from control.errors import TrajectoryError
from control.limits import N_JOINTS, Limits

MOVE_TOLERANCE = 1e-12
"""Joints whose position changes less than this (rad) between waypoints hold still."""
CONTINUITY_TOLERANCE = 1e-6
"""Largest jump (rad, rad/s) allowed where one trajectory of a joint hands over to the next."""


@dataclass(frozen=True)
class Segment:
    """One state-to-state move: from `q_from` (velocity `qd_from`) to rest at `q_to`.

    `moving` are the positions (within the trajectory's joint set) that ruckig moves; the other
    joints hold `q_from`. The segment starts at `start` and lasts `duration`.
    """

    start: float
    duration: float
    q_from: np.ndarray
    qd_from: np.ndarray
    q_to: np.ndarray
    moving: np.ndarray
    profile: Trajectory | None

    def sample(self, tau: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """State at `tau` seconds into the segment (at rest on `q_to` once it is over)."""
        n = len(self.q_from)
        qd = np.zeros(n)
        qdd = np.zeros(n)
        if tau >= self.duration:
            return self.q_to.copy(), qd, qdd
        q = self.q_from.copy()
        if self.profile is not None:
            p, v, a = self.profile.at_time(max(tau, 0.0))
            q[self.moving] = p
            qd[self.moving] = v
            qdd[self.moving] = a
        return q, qd, qdd

    def sample_many(self, taus: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """States at many times into the segment, one row per time (as `sample` gives them)."""
        n = len(self.q_from)
        q = np.tile(self.q_to, (len(taus), 1))
        qd = np.zeros((len(taus), n))
        qdd = np.zeros((len(taus), n))
        running = np.flatnonzero(taus < self.duration)
        if len(running) == 0:
            return q, qd, qdd
        q[running] = self.q_from
        if self.profile is not None:
            rows = np.ix_(running, self.moving)
            q[rows], qd[rows], qdd[rows] = _evaluate(self.profile,
                                                     np.maximum(taus[running], 0.0))
        return q, qd, qdd


def _evaluate(profile: Trajectory, taus: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """`profile.at_time` at many times at once (rows), from its jerk phases: each degree of
    freedom is a cubic in time within each phase (ruckig's brake phases first). A segment has
    one section (no intermediate waypoints) and ends at rest, so no final acceleration phase."""
    phases = [_phases(dof) for dof in profile.profiles[0]]
    width = max(len(durations) for durations, *_ in phases)
    # One row per degree of freedom; a profile without brake phases is padded at its end.
    durations, j, a, v, x = (np.array([[*p[i], *p[i][-1:] * (width - len(p[i]))]
                                       for p in phases]) for i in range(5))
    starts = np.concatenate([np.zeros((len(phases), 1)), np.cumsum(durations, axis=1)[:, :-1]],
                            axis=1)
    k = np.stack([np.searchsorted(row, taus, side="right") - 1 for row in starts], axis=1)
    k = np.clip(k, 0, width - 1)
    dofs = np.arange(len(phases))
    dt = taus[:, None] - starts[dofs, k]
    jk, ak, vk = j[dofs, k], a[dofs, k], v[dofs, k]
    return (x[dofs, k] + dt * (vk + dt * (ak / 2 + dt * jk / 6)), vk + dt * (ak + dt * jk / 2),
            ak + dt * jk)


def _phases(dof) -> tuple[list[float], ...]:
    """Durations, jerks and start accelerations, velocities and positions of one degree of
    freedom's phases (a ruckig Profile), its brake phases first."""
    brake = dof.brake if dof.brake.duration > 0.0 else None
    return ([*(brake.t if brake else []), *dof.t], [*(brake.j if brake else []), *dof.j],
            [*(brake.a if brake else []), *dof.a[:7]], [*(brake.v if brake else []), *dof.v[:7]],
            [*(brake.p if brake else []), *dof.p[:7]])


@dataclass(frozen=True)
class JointTrajectory:
    """A chain of segments over one joint set.

    Attributes:
        names: Joint names.
        joints: Indices of the joints among Leo's 65 (MuJoCo order).
        segments: The moves, in time order; between them the joints rest on a waypoint.
        waypoint_times: When each waypoint is reached (at rest).
        duration: Total time, including the hold on the last waypoint.
    """

    names: tuple[str, ...]
    joints: np.ndarray
    segments: tuple[Segment, ...]
    waypoint_times: tuple[float, ...]
    duration: float

    @property
    def q_start(self) -> np.ndarray:
        """Positions at t = 0."""
        return self.segments[0].q_from.copy()

    @property
    def qd_start(self) -> np.ndarray:
        """Velocities at t = 0."""
        return self.segments[0].qd_from.copy()

    @property
    def q_end(self) -> np.ndarray:
        """Positions at the end (the last waypoint)."""
        return self.segments[-1].q_to.copy()

    def sample(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Positions, velocities and accelerations at time t (the final state after the end)."""
        i = max(bisect.bisect_right(self._starts, t) - 1, 0)
        segment = self.segments[i]
        return segment.sample(t - segment.start)

    def sample_many(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """`sample` at many times at once, one row per time; times ascending."""
        n = len(self.joints)
        out = tuple(np.empty((len(times), n)) for _ in range(3))
        which = np.maximum(np.searchsorted(self._starts, times, side="right") - 1, 0)
        bounds = np.searchsorted(which, np.arange(len(self.segments) + 1))
        for i, segment in enumerate(self.segments):
            rows = slice(bounds[i], bounds[i + 1])
            if rows.start == rows.stop:
                continue
            for array, part in zip(out, segment.sample_many(times[rows] - segment.start),
                                   strict=True):
                array[rows] = part
        return out

    @cached_property
    def _starts(self) -> list[float]:
        return [s.start for s in self.segments]


def plan(
    q_start: Sequence[float] | np.ndarray,
    waypoints: Sequence[Sequence[float]] | np.ndarray,
    limits: Limits,
    *,
    qd_start: Sequence[float] | np.ndarray | None = None,
    hold: float | Sequence[float] = 0.0,
    min_duration: float | Sequence[float] = 0.0,
) -> JointTrajectory:
    """Plan a time-optimal, jerk-limited path through waypoints, reaching each at rest.

    Args:
        q_start: Start positions of the joints of `limits` (rad).
        waypoints: Positions to pass through, one row per waypoint, in the joint order of
            `limits`; each must lie within the joints' ranges.
        limits: The joint set and its limits (`joint_limits(model)` or a subset of it).
        qd_start: Start velocities (zero by default); the first segment brakes them.
        hold: Rest time on each waypoint before leaving it (one value or one per waypoint).
        min_duration: Least duration of each segment (one value or one per waypoint); ruckig
            stretches a shorter time-optimal move to it.

    Raises:
        TrajectoryError: Bad shapes, non-finite values, a waypoint out of range, or a
            ruckig failure.
    """
    n = len(limits)
    q0 = _vector(q_start, n, "q_start")
    qd0 = np.zeros(n) if qd_start is None else _vector(qd_start, n, "qd_start")
    targets = _waypoints(waypoints, limits)
    holds = _per_waypoint(hold, len(targets), "hold")
    minimums = _per_waypoint(min_duration, len(targets), "min_duration")
    segments: list[Segment] = []
    times: list[float] = []
    t = 0.0
    q, qd = q0, qd0
    for k, target in enumerate(targets):
        segment = _segment(t, q, qd, target, limits, minimums[k], k)
        segments.append(segment)
        t += segment.duration
        times.append(t)
        t += float(holds[k])
        q, qd = target, np.zeros(n)
    return JointTrajectory(
        names=limits.names,
        joints=limits.joints.copy(),
        segments=tuple(segments),
        waypoint_times=tuple(times),
        duration=t,
    )


def _segment(
    start: float,
    q_from: np.ndarray,
    qd_from: np.ndarray,
    q_to: np.ndarray,
    limits: Limits,
    min_duration: float,
    index: int,
) -> Segment:
    moving = np.flatnonzero((np.abs(q_to - q_from) > MOVE_TOLERANCE) | (qd_from != 0.0))
    if len(moving) == 0:
        return Segment(start, min_duration, q_from, qd_from, q_to, moving, None)
    dofs = len(moving)
    inp = InputParameter(dofs)
    inp.current_position = q_from[moving]
    inp.current_velocity = qd_from[moving]
    inp.current_acceleration = np.zeros(dofs)
    inp.target_position = q_to[moving]
    inp.target_velocity = np.zeros(dofs)
    inp.target_acceleration = np.zeros(dofs)
    inp.max_velocity = limits.velocity[moving]
    inp.max_acceleration = limits.acceleration[moving]
    inp.max_jerk = limits.jerk[moving]
    if min_duration > 0.0:
        inp.minimum_duration = min_duration
    profile = Trajectory(dofs)
    try:
        result = Ruckig(dofs).calculate(inp, profile)
    except RuckigError as exc:
        raise TrajectoryError(
            f"segment to waypoint {index}: ruckig refused the input: {exc}"
        ) from exc
    if result not in (Result.Working, Result.Finished):
        raise TrajectoryError(f"segment to waypoint {index}: ruckig failed with {result}")
    return Segment(start, profile.duration, q_from, qd_from, q_to, moving, profile)


def _vector(values: Sequence[float] | np.ndarray, n: int, what: str) -> np.ndarray:
    v = np.array(values, dtype=float).reshape(-1)
    if v.shape != (n,):
        raise TrajectoryError(f"{what} has {v.size} values for {n} joints")
    if not np.all(np.isfinite(v)):
        raise TrajectoryError(f"{what} is not finite: {v}")
    return v


def _waypoints(waypoints: Sequence[Sequence[float]] | np.ndarray, limits: Limits) -> np.ndarray:
    w = np.array(waypoints, dtype=float)
    if w.ndim == 1 and len(limits) == 1:
        w = w.reshape(-1, 1)
    if w.ndim != 2 or w.shape[1] != len(limits) or len(w) == 0:
        raise TrajectoryError(
            f"waypoints must be a non-empty (k, {len(limits)}) array, got shape {w.shape}"
        )
    if not np.all(np.isfinite(w)):
        raise TrajectoryError("waypoints are not finite")
    low = w < limits.lower - 1e-9
    high = w > limits.upper + 1e-9
    if np.any(low | high):
        k, j = np.argwhere(low | high)[0]
        raise TrajectoryError(
            f"waypoint {k}: {limits.names[j]} = {w[k, j]:.4f} rad is outside its range "
            f"[{limits.lower[j]:.4f}, {limits.upper[j]:.4f}]"
        )
    return w


def _per_waypoint(value: float | Sequence[float], k: int, what: str) -> np.ndarray:
    v = np.asarray(value, dtype=float)
    if v.ndim == 0:
        v = np.full(k, float(v))
    elif v.shape != (k,):
        raise TrajectoryError(f"{what} has {v.size} values for {k} waypoints")
    if not np.all(np.isfinite(v)) or np.any(v < 0.0):
        raise TrajectoryError(f"{what} must be finite and non-negative, got {value}")
    return v


@dataclass(frozen=True)
class Part:
    """A trajectory of some joints, started `start` seconds into a `Motion`."""

    trajectory: JointTrajectory
    start: float = 0.0

    @property
    def end(self) -> float:
        """When the part's trajectory is over."""
        return self.start + self.trajectory.duration


class Motion:
    """Whole-body reference from trajectories on joint sets, run at given start times.

    Joints that no part moves hold `base`. A joint may appear in several parts, one after the
    other: each part must start where the previous one of that joint ended (the first where
    `base` has it, at rest), and the parts of a joint must not overlap in time. Parts of
    disjoint joint sets run in parallel (a gaze while pressing, ears while nodding).
    """

    def __init__(self, base: Sequence[float] | np.ndarray, parts: Sequence[Part]) -> None:
        self.base = _vector(base, N_JOINTS, "base")
        self.parts = tuple(sorted(parts, key=lambda p: p.start))
        for part in self.parts:
            if part.start < 0.0:
                raise TrajectoryError(f"part on {part.trajectory.names} starts before 0")
        self._check_handovers()
        self.duration = max((p.end for p in self.parts), default=0.0)

    def sample(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Positions, velocities and accelerations of all 65 joints at time t."""
        q = self.base.copy()
        qd = np.zeros(N_JOINTS)
        qdd = np.zeros(N_JOINTS)
        for part in self.parts:
            if part.start > t:
                break
            j = part.trajectory.joints
            q[j], qd[j], qdd[j] = part.trajectory.sample(t - part.start)
        return q, qd, qdd

    def sample_many(self, times: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """`sample` at many times at once (ascending), one row per time: the whole reference of
        a run computed before it starts, so the physics loop only reads it."""
        q = np.tile(self.base, (len(times), 1))
        qd = np.zeros((len(times), N_JOINTS))
        qdd = np.zeros((len(times), N_JOINTS))
        for part in self.parts:
            first = int(np.searchsorted(times, part.start, side="left"))
            if first == len(times):
                break
            j = part.trajectory.joints
            rows = np.ix_(np.arange(first, len(times)), j)
            q[rows], qd[rows], qdd[rows] = part.trajectory.sample_many(times[first:] - part.start)
        return q, qd, qdd

    @property
    def q_end(self) -> np.ndarray:
        """Positions of all 65 joints once every part is over."""
        return self.sample(self.duration)[0]

    def _check_handovers(self) -> None:
        q = self.base.copy()
        qd = np.zeros(N_JOINTS)
        free_from = np.zeros(N_JOINTS)
        for part in self.parts:
            traj = part.trajectory
            j = traj.joints
            busy = free_from[j] > part.start + 1e-9
            if np.any(busy):
                names = [traj.names[i] for i in np.flatnonzero(busy)]
                raise TrajectoryError(
                    f"part starting at {part.start:.3f} s moves {names} while an earlier part "
                    "still moves them"
                )
            jump = np.maximum(np.abs(traj.q_start - q[j]), np.abs(traj.qd_start - qd[j]))
            if np.any(jump > CONTINUITY_TOLERANCE):
                i = int(np.argmax(jump))
                raise TrajectoryError(
                    f"part starting at {part.start:.3f} s does not start where {traj.names[i]} "
                    f"is (q {q[j][i]:.6f}, qd {qd[j][i]:.6f}); it starts at "
                    f"(q {traj.q_start[i]:.6f}, qd {traj.qd_start[i]:.6f})"
                )
            q[j] = traj.q_end
            qd[j] = 0.0
            free_from[j] = part.end
