"""Collision checks of a planned motion along its whole path, before it runs.

The IK keeps each keyframe clear of the world and of Leo's own body, but ruckig's path between
keyframes is never seen by the IK. `PathChecker` samples a `Motion` at the control rate, poses
Leo kinematically at each sample (buttons at rest) and runs MuJoCo's collision detection with a
small clearance margin: any contact between one of Leo's collision geoms and the world or
another part of Leo, other than the contacts the motion is allowed (the pressing fingertip on
its cap), refuses the motion with a `CollisionError` that names the pair, the time and the
distance. With a larger margin, `PathChecker.closest` measures how much room a path leaves.
"""

from __future__ import annotations

import copy
import weakref
from collections.abc import Iterable
from dataclasses import dataclass

import mujoco
import numpy as np

from control.errors import CollisionError
from control.limits import N_JOINTS
from control.trajectory import Motion

CLEARANCE = 0.001
"""Least distance (m) a planned path keeps between geoms that may not touch."""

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


_CHECKERS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def check_path(
    model: mujoco.MjModel, motion: Motion, qpos: np.ndarray, allowed: Iterable[Pair] = (),
    what: str = "motion",
) -> None:
    """Refuse (CollisionError) a motion from `qpos` in `model` whose path touches anything but
    the `allowed` pairs; one checker per model, made on first use."""
    if model not in _CHECKERS:
        _CHECKERS[model] = PathChecker(model)
    _CHECKERS[model].check(motion, qpos, allowed, what)


class PathChecker:
    """Checks motions in one scene against collisions, on a private copy of the model.

    `margin` is how near (m) two geoms must come to be seen: the clearance for `check`, larger
    for `closest` to measure how much room a path leaves.
    """

    def __init__(self, model: mujoco.MjModel, margin: float = CLEARANCE) -> None:
        self.model = copy.copy(model)
        self.model.geom_margin[:] = margin
        self.data = mujoco.MjData(self.model)
        self.margin = margin
        self._is_leo = np.zeros(model.ngeom, dtype=bool)
        self._is_leo[leo_collision_geoms(model)] = True
        self._moves_geoms = _joints_moving_collision_geoms(model, self._is_leo)
        self._plungers = np.array(
            [model.jnt_qposadr[j] for j in range(N_JOINTS, model.njnt)], dtype=int
        )

    def check(
        self, motion: Motion, qpos: np.ndarray, allowed: Iterable[Pair] = (),
        what: str = "motion",
    ) -> None:
        """Refuse (CollisionError) a motion from `qpos` whose path comes within the margin."""
        for t, hit in self._scan(self.sampled(motion), qpos, allowed):
            if hit.distance < self.margin:
                raise CollisionError(what, hit.pair, t, hit.distance)

    def closest(
        self, path: Iterable[tuple[float, np.ndarray]], qpos: np.ndarray,
        allowed: Iterable[Pair] = (),
    ) -> Closest:
        """The least distance along a path of (time, Leo's 65 joints) between geoms that may
        not touch; `margin` if nothing comes nearer."""
        best = Closest(self.margin, ("", ""), 0.0)
        for t, hit in self._scan(path, qpos, allowed):
            if hit.distance < best.distance:
                best = Closest(hit.distance, hit.pair, t)
        return best

    def sampled(self, motion: Motion) -> Iterable[tuple[float, np.ndarray]]:
        """The motion at the control rate over the parts that move collision geoms."""
        spans = [
            (p.start, p.end) for p in motion.parts
            if np.any(self._moves_geoms[p.trajectory.joints])
        ]
        if not spans:
            return
        step = self.model.opt.timestep
        start, end = min(s for s, _ in spans), max(e for _, e in spans)
        for t in np.arange(start, end + step, step):
            yield float(t), motion.sample(t)[0]

    def _scan(
        self, path: Iterable[tuple[float, np.ndarray]], qpos: np.ndarray,
        allowed: Iterable[Pair],
    ) -> Iterable[tuple[float, Closest]]:
        """Per sample, the nearest pair within the margin that is not allowed to touch."""
        allowed_ids = {frozenset(self.model.geom(name).id for name in pair) for pair in allowed}
        data = self.data
        data.qpos[:] = qpos
        data.qpos[self._plungers] = 0.0
        for t, q in path:
            data.qpos[:N_JOINTS] = q
            mujoco.mj_kinematics(self.model, data)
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
            if nearest is not None:
                (g1, g2), distance = nearest
                yield t, Closest(distance, (self._name(g1), self._name(g2)), t)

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
