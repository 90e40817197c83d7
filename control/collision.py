"""Collision checks of a planned motion along its whole path, before it runs.

The IK keeps each keyframe clear of the world and of Leo's own body, but ruckig's path between
keyframes is never seen by the IK. `PathChecker` samples a `Motion` at the control rate, poses
Leo kinematically at each sample (buttons at rest) and runs MuJoCo's collision detection with a
small clearance margin: any contact between one of Leo's collision geoms and the world or
another part of Leo, other than the contacts the motion is allowed (the pressing fingertip on
its cap), refuses the motion with a `CollisionError` that names the pair, the time and the
distance. With a larger margin, `PathChecker.closest` measures how much room a path leaves.

`check` does not pose Leo at every sample: where it does, it measures the room left (up to
`SCAN_REACH`), and skips the following samples for which a bound proves that room cannot have
been used up. Turning a hinge by an angle moves a point at most its distance from the axis
times the angle, and that distance is at most the lengths of the links in between plus the
geom's bounding radius, whatever the posture (`joint_reach`). So between two samples no point
of a geom moves farther than the sum over the joints of reach times the angle each turned, two
moving geoms close by at most twice that, and a sample is skipped only when the room measured
minus that bound still exceeds the clearance. Every sample the full scan would refuse is thus
posed and refused, with the same pair, time and distance (`first_contact` is the full scan).
"""

from __future__ import annotations

import copy
import functools
import threading
from collections.abc import Iterable
from dataclasses import dataclass

import mujoco
import numpy as np

from control.errors import CollisionError
from control.limits import N_JOINTS
from control.trajectory import Motion

CLEARANCE = 0.001
"""Least distance (m) a planned path keeps between geoms that may not touch."""
SCAN_REACH = 0.05
"""How far (m) `PathChecker.check` measures the room at a posed sample: farther lets it skip
more samples, but finds more contacts to sort through."""
SLACK = 1e-4
"""Room (m) left for the collision routines' round-off when `check` skips a sample."""

Pair = tuple[str, str]
"""Two geom names, in either order."""


@dataclass(frozen=True)
class Closest:
    """The least distance over a path, where and when it occurred."""

    distance: float
    pair: Pair
    time: float


def leo_collision_geoms(model: mujoco.MjModel) -> np.ndarray:
    """Ids of Leo's collision geoms (the geoms under `base` that can touch anything)."""
    leo = model.body("base").id
    return np.flatnonzero(
        (model.body_rootid[model.geom_bodyid] == leo)
        & ((model.geom_contype != 0) | (model.geom_conaffinity != 0))
    )


SCENES_KEPT = 8
"""Scenes whose checker is kept for reuse (a teaching session uses one per trial). A cache
keyed weakly would keep every scene forever: the checker's data holds its model alive."""


def check_path(
    model: mujoco.MjModel, motion: Motion, qpos: np.ndarray, allowed: Iterable[Pair] = (),
    what: str = "motion",
) -> None:
    """Refuse (CollisionError) a motion from `qpos` in `model` whose path touches anything but
    the `allowed` pairs; one checker per model, made on first use."""
    _checker(model).check(motion, qpos, allowed, what)


@functools.lru_cache(maxsize=SCENES_KEPT)
def _checker(model: mujoco.MjModel) -> PathChecker:
    return PathChecker(model)


class PathChecker:
    """Checks motions in one scene against collisions, on a private copy of the model.

    `margin` is how near (m) two geoms must come to be seen: the clearance for `check`, larger
    for `closest` to measure how much room a path leaves.
    """

    def __init__(self, model: mujoco.MjModel, margin: float = CLEARANCE) -> None:
        self._is_leo = np.zeros(model.ngeom, dtype=bool)
        self._is_leo[leo_collision_geoms(model)] = True
        self.model = copy.copy(model)
        self.model.geom_margin[:] = margin
        self.data = mujoco.MjData(self.model)
        self.margin = margin
        self._moves_geoms = _joints_moving_collision_geoms(model, self._is_leo)
        self._reach_m = max(margin, SCAN_REACH)
        self._far = copy.copy(model)
        self._far.geom_margin[:] = self._reach_m
        self._pairs, self._closing = _pairs_and_closing(model)
        self._leo = leo_collision_geoms(model)
        self._moved_by = joint_reach(model) > 0.0
        """Per Leo joint (rows), the collision geoms of Leo it moves."""
        self._lock = threading.Lock()  # one scan at a time: they share the data and margins
        self._plungers = np.array(
            [model.jnt_qposadr[j] for j in range(N_JOINTS, model.njnt)], dtype=int
        )

    def check(
        self, motion: Motion, qpos: np.ndarray, allowed: Iterable[Pair] = (),
        what: str = "motion",
    ) -> None:
        """Refuse (CollisionError) a motion from `qpos` whose path comes within the margin at a
        sample of the control rate (the samples the bound proves clear are skipped)."""
        times = self.times(motion)
        if not len(times):
            return
        with self._lock:
            hit = self._first_contact_skipping(motion, times, qpos, allowed)
        if hit is not None:
            raise CollisionError(what, hit.pair, hit.time, hit.distance)

    def first_contact(
        self, path: Iterable[tuple[float, np.ndarray]], qpos: np.ndarray,
        allowed: Iterable[Pair] = (),
    ) -> Closest | None:
        """The first sample of a path of (time, Leo's 65 joints) within the margin, every
        sample posed; None if there is none."""
        with self._lock:
            for hit in self._scan(path, qpos, self._allowed_ids(allowed)):
                if hit.distance < self.margin:
                    return hit
        return None

    def closest(
        self, path: Iterable[tuple[float, np.ndarray]], qpos: np.ndarray,
        allowed: Iterable[Pair] = (),
    ) -> Closest:
        """The least distance along a path of (time, Leo's 65 joints) between geoms that may
        not touch; `margin` if nothing comes nearer."""
        best = Closest(self.margin, ("", ""), 0.0)
        with self._lock:
            for hit in self._scan(path, qpos, self._allowed_ids(allowed)):
                if hit.distance < best.distance:
                    best = hit
        return best

    def times(self, motion: Motion) -> np.ndarray:
        """The control-rate sample times over the parts of a motion that move collision geoms."""
        spans = [
            (p.start, p.end) for p in motion.parts
            if np.any(self._moves_geoms[p.trajectory.joints])
        ]
        if not spans:
            return np.zeros(0)
        step = self.model.opt.timestep
        start, end = min(s for s, _ in spans), max(e for _, e in spans)
        return np.arange(start, end + step, step)

    def sampled(self, motion: Motion) -> Iterable[tuple[float, np.ndarray]]:
        """The motion at the control rate over the parts that move collision geoms."""
        for t in self.times(motion):
            yield float(t), motion.sample(t)[0]

    def _scan(
        self, path: Iterable[tuple[float, np.ndarray]], qpos: np.ndarray,
        allowed_ids: set[frozenset[int]],
    ) -> Iterable[Closest]:
        """Per sample, the nearest pair within the margin that is not allowed to touch."""
        data = self._posed(qpos)
        for t, q in path:
            data.qpos[:N_JOINTS] = q
            mujoco.mj_kinematics(self.model, data)
            hit = self._nearest(allowed_ids, t)
            if hit is not None:
                yield hit

    def _first_contact_skipping(
        self, motion: Motion, times: np.ndarray, qpos: np.ndarray, allowed: Iterable[Pair]
    ) -> Closest | None:
        """`first_contact` over `motion` at `times`, posing only the samples the bound cannot
        prove clear (see the module's doc)."""
        allowed_ids = self._allowed_ids(allowed)
        table = self._pairs.copy()
        for pair in allowed_ids:
            table[np.ix_(list(pair), list(pair))] = -1
        moving, accel = moving_joints(motion)
        closing = self._closing[moving]
        # Every pair this motion moves, each closing rate once: what pairs beyond reach allow.
        beyond = np.unique(closing[:, closing.any(axis=0)], axis=1)
        least = self.margin + SLACK
        rates = np.hstack([beyond, closing])  # the pairs beyond reach, then every pair
        accel_rates = accel @ rates
        beyond_columns = np.arange(beyond.shape[1])
        beyond_room = np.full(beyond.shape[1], self._reach_m - least)
        # Distances are measured to `SCAN_REACH` from the geoms the motion moves (a pair's
        # margin is the larger of its geoms'): pairs of still geoms keep their distance.
        self._far.geom_margin[:] = self.margin
        self._far.geom_margin[self._leo[self._moved_by[moving].any(axis=0)]] = self._reach_m
        data = self._posed(qpos)
        i = 0
        while i < len(times):
            q, qd, _ = motion.sample(times[i])
            data.qpos[:N_JOINTS] = q
            mujoco.mj_kinematics(self.model, data)
            room, pairs = self._room(data, table)
            if room.size and room.min() < least:
                hit = self._nearest(allowed_ids, float(times[i]))
                if hit is not None and hit.distance < self.margin:
                    return hit
            columns = np.concatenate([beyond_columns, beyond.shape[1] + pairs])
            speed = np.abs(qd[moving]) @ rates
            spare = np.concatenate([beyond_room, room - least])
            clear_for = _time_to_close(speed[columns], accel_rates[columns], spare)
            i = int(np.searchsorted(times, times[i] + clear_for, side="right"))
        return None

    def _posed(self, qpos: np.ndarray) -> mujoco.MjData:
        """The checker's data at `qpos` with the buttons at rest."""
        data = self.data
        data.qpos[:] = qpos
        data.qpos[self._plungers] = 0.0
        return data

    def _allowed_ids(self, allowed: Iterable[Pair]) -> set[frozenset[int]]:
        return {frozenset(self.model.geom(name).id for name in pair) for pair in allowed}

    def _room(self, data: mujoco.MjData, table: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """At the posed data, the distances (up to `SCAN_REACH`) of the pairs of geoms within
        reach that `table` counts, and their columns in `_closing`."""
        mujoco.mj_collision(self._far, data)
        geoms = data.contact.geom
        pairs = table[geoms[:, 0], geoms[:, 1]]
        counted = pairs >= 0
        return data.contact.dist[counted], pairs[counted]

    def _nearest(self, allowed_ids: set[frozenset[int]], t: float) -> Closest | None:
        """The nearest pair within the margin that is not allowed to touch, at the posed data."""
        data = self.data
        mujoco.mj_collision(self.model, data)
        nearest = None
        for i in range(data.ncon):
            contact = data.contact[i]
            g1, g2 = int(contact.geom1), int(contact.geom2)
            if not (self._is_leo[g1] or self._is_leo[g2]):
                continue
            if frozenset((g1, g2)) in allowed_ids:
                continue
            if nearest is None or contact.dist < nearest[1]:
                nearest = ((g1, g2), float(contact.dist))
        if nearest is None:
            return None
        (g1, g2), distance = nearest
        return Closest(distance, (self._name(g1), self._name(g2)), t)

    def _name(self, geom: int) -> str:
        return self.model.geom(geom).name


def _joints_moving_collision_geoms(model: mujoco.MjModel, is_leo: np.ndarray) -> np.ndarray:
    """Per Leo joint, whether some collision geom hangs below it."""
    moves = np.zeros(N_JOINTS, dtype=bool)
    for geom in np.flatnonzero(is_leo):
        body = int(model.geom_bodyid[geom])
        while body != 0:
            first = model.body_jntadr[body]
            for j in range(first, first + model.body_jntnum[body]):
                moves[j] = True
            body = int(model.body_parentid[body])
    return moves


def moving_joints(motion: Motion) -> tuple[np.ndarray, np.ndarray]:
    """The Leo joints a motion moves, and the largest acceleration (magnitude) of each along
    it, read off ruckig's profiles: within a phase the jerk is constant, so the acceleration
    peaks at a phase's ends."""
    peak = np.zeros(N_JOINTS)
    moves = np.zeros(N_JOINTS, dtype=bool)
    for part in motion.parts:
        joints = part.trajectory.joints
        for segment in part.trajectory.segments:
            if segment.profile is None:
                continue
            moves[joints[segment.moving]] = True
            for section in segment.profile.profiles:
                for dof, profile in zip(segment.moving, section, strict=True):
                    pieces = [profile.a, *(
                        extra.a for extra in (profile.brake, profile.accel) if extra.duration > 0
                    )]
                    joint = joints[dof]
                    peak[joint] = max(peak[joint], *(np.abs(a).max() for a in pieces))
    moving = np.flatnonzero(moves)
    return moving, peak[moving]


def _time_to_close(speed: np.ndarray, accel: np.ndarray, spare: np.ndarray) -> float:
    """The least time over pairs (entries) in which a pair closing at `speed` now, speeding up
    at most at `accel`, uses up its `spare` room: the root of speed t + accel t^2 / 2 = spare
    (none left: 0; neither closing nor speeding up: never)."""
    spare = np.maximum(spare, 0.0)
    rate = speed + np.sqrt(speed * speed + 2.0 * accel * spare)
    stuck = np.where(accel > 0.0, 0.0, np.inf)  # no rate: no room left, or never closing
    return float(np.divide(2.0 * spare, rate, out=stuck, where=rate > 0.0).min(initial=np.inf))


def _pairs_and_closing(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """The pairs of geoms MuJoCo may bring into contact with one of Leo's (a superset: any
    other collidable geom on another body), numbered: a table of each pair's number (-1 for
    pairs without a Leo geom), and per pair (columns) how far each joint's turn (rows, per
    radian) can bring the two closer. That is the reach of the joints that move one geom and
    not the other: a joint that moves both moves them as one."""
    leo = leo_collision_geoms(model)
    reach = np.zeros((N_JOINTS, model.ngeom))
    reach[:, leo] = joint_reach(model)
    collidable = np.flatnonzero((model.geom_contype != 0) | (model.geom_conaffinity != 0))
    table = np.full((model.ngeom, model.ngeom), -1)
    first, second = [], []
    for a in leo:
        for b in collidable:
            if table[a, b] < 0 and a != b and model.geom_bodyid[a] != model.geom_bodyid[b]:
                table[a, b] = table[b, a] = len(first)
                first.append(a)
                second.append(b)
    one, other = reach[:, first], reach[:, second]
    return table, one * (other == 0.0) + other * (one == 0.0)


def joint_reach(model: mujoco.MjModel) -> np.ndarray:
    """Per Leo joint (rows) and collision geom of Leo (columns, as `leo_collision_geoms`), the
    farthest any point of the geom can be from the joint's axis in any posture: the joint's
    offset in its body, the link lengths down to the geom's body, the geom's offset and its
    bounding radius (0 where the joint does not move the geom)."""
    geoms = leo_collision_geoms(model)
    reach = np.zeros((N_JOINTS, len(geoms)))
    for column, geom in enumerate(geoms):
        length = float(np.linalg.norm(model.geom_pos[geom]) + model.geom_rbound[geom])
        body = int(model.geom_bodyid[geom])
        while body != 0:
            first = model.body_jntadr[body]
            for j in range(first, first + model.body_jntnum[body]):
                if model.jnt_type[j] != mujoco.mjtJoint.mjJNT_HINGE:
                    raise ValueError(f"joint {model.joint(j).name}: the reach bound takes hinges")
                reach[j, column] = length + float(np.linalg.norm(model.jnt_pos[j]))
            length += float(np.linalg.norm(model.body_pos[body]))
            body = int(model.body_parentid[body])
    return reach
