"""Task-space inverse kinematics for Leo with mink, on a model reduced to the joints that move.

A gesture moves a few joints (one arm, the eyes and neck, ...). Rather than solving a 65-variable
QP and freezing most of it, `ReducedModel` compiles Leo with only those hinges: every other joint
is baked into its body's pose at its current value, visual geoms are dropped and the world's
collision geoms (table top, buttons) are copied in as static obstacles. `IK` runs mink on that
model until every target is met, and maps the answer back to the full joint vector.
"""

from __future__ import annotations

import abc
import copy
import functools
import importlib
import re
import time
import weakref
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import ClassVar
from xml.etree import ElementTree

import daqp
import mujoco
import numpy as np

from control.errors import InvalidTargetError, UnreachableTargetError
from description import LEO_XML
from description.joints import GROUP_OF, JOINT_NAMES, group_limits


class _ImportedOnFirstUse:
    """A module that is imported when one of its attributes is first read: mink brings in
    qpsolvers and its back ends, which `leo teach` needs only at Leo's first gesture.

    It imports with `importlib.import_module`, whose module lock makes a thread that reads while
    another imports wait for the whole module (importlib's `LazyLoader` does not on Python 3.11:
    a second thread could see mink half-initialised, without `PostureTask`). The module then
    takes this stand-in's place in the namespace it was put in, so later reads cost nothing."""

    def __init__(self, name: str, namespace: dict[str, object]) -> None:
        self._name = name
        self._namespace = namespace

    def __getattr__(self, attribute: str) -> object:
        module = importlib.import_module(self._name)
        self._namespace[self._name] = module
        return getattr(module, attribute)


mink = _ImportedOnFirstUse("mink", globals())

SOLVERS = ("daqp", "osqp", "quadprog")
"""QP back ends the IK accepts."""
DEFAULT_SOLVER = "daqp"
"""The fastest solver on the press task set (`bench_ik`)."""

IK_MEMORY = "1M"
"""Arena of a reduced model: the IK runs kinematics, Jacobians and geom distances only."""
COLLISION_GEOM_GROUP = 3
"""Geom group of the collision geoms, Leo's and the world's."""


def _per_model(function: Callable[..., tuple[str, ...]]) -> Callable[..., tuple[str, ...]]:
    """`function` of a model (and more hashable arguments) remembered while the model lives:
    gestures ask for the same geom lists of their scene every time."""
    cache: weakref.WeakKeyDictionary[mujoco.MjModel, dict[tuple, tuple[str, ...]]] = (
        weakref.WeakKeyDictionary()
    )

    @functools.wraps(function)
    def remembered(model: mujoco.MjModel, *args: object) -> tuple[str, ...]:
        known = cache.setdefault(model, {})
        if args not in known:
            known[args] = function(model, *args)
        return known[args]

    return remembered


@_per_model
def hand_geoms(model: mujoco.MjModel, side: str) -> tuple[str, ...]:
    """Names of the collision geoms of one hand (palm, thumb and fingers) and its forearm."""
    roots = (model.body(f"wrist_yaw_{side}_link").id, model.body(f"elbow_{side}_link").id)
    return tuple(
        model.geom(g).name
        for g in range(model.ngeom)
        if model.geom_group[g] == COLLISION_GEOM_GROUP and _descends(model, g, roots)
    )


@_per_model
def body_geoms(model: mujoco.MjModel) -> tuple[str, ...]:
    """Names of the collision geoms of Leo's trunk and head: the chest, the head, the ears."""
    names = ("chest_collision", "head_collision", "ear_l_collision", "ear_r_collision")
    return tuple(n for n in names if _has_geom(model, n))


@_per_model
def arm_geoms(model: mujoco.MjModel, side: str) -> tuple[str, ...]:
    """Names of the collision geoms of one whole arm: upper arm, forearm and hand."""
    root = (model.body(f"shoulder_yaw_{side}_link").id,)
    return tuple(
        model.geom(g).name
        for g in range(model.ngeom)
        if model.geom_group[g] == COLLISION_GEOM_GROUP and _descends(model, g, root)
    )


@_per_model
def obstacle_geoms(model: mujoco.MjModel) -> tuple[str, ...]:
    """Names of the world's geoms that Leo can touch: the table top, button caps and housings."""
    leo_root = model.body("base").id
    return tuple(
        model.geom(g).name
        for g in range(model.ngeom)
        if model.geom_contype[g] & 2 and not _descends(model, g, (leo_root,))
    )


def _descends(model: mujoco.MjModel, geom: int, roots: Iterable[int]) -> bool:
    body = int(model.geom_bodyid[geom])
    roots = set(roots)
    while body != 0:
        if body in roots:
            return True
        body = int(model.body_parentid[body])
    return False


def _has_geom(model: mujoco.MjModel, name: str) -> bool:
    return mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_GEOM, name) >= 0


def _finite_vector(value: Sequence[float] | np.ndarray, size: int, what: str) -> np.ndarray:
    vec = np.asarray(value, dtype=float).reshape(-1)
    if vec.shape != (size,):
        raise InvalidTargetError(f"{what} must have {size} numbers, got shape {vec.shape}")
    if not np.all(np.isfinite(vec)):
        raise InvalidTargetError(f"{what} is not finite: {vec.tolist()}")
    return vec


@dataclass(frozen=True)
class Target(abc.ABC):
    """One task-space goal: its mink task, the residual it leaves and the tolerance on it.

    `required` targets must end within tolerance or the solve fails; the others only shape the
    answer (e.g. the head's share of a gaze, or a preferred finger tilt).
    """

    label: str
    task: mink.Task
    tolerance: float
    unit: str
    required: bool = True

    @abc.abstractmethod
    def residual(self, configuration: mink.Configuration) -> float:
        """How far the target is from being met, in `unit` (mm or degrees)."""


@dataclass(frozen=True)
class _PositionTarget(Target):
    site: str = ""
    position: np.ndarray = field(default_factory=lambda: np.zeros(3))

    def residual(self, configuration: mink.Configuration) -> float:
        pos = configuration.data.site(self.site).xpos
        return float(np.linalg.norm(pos - self.position) * 1000.0)


@dataclass(frozen=True)
class _DirectionTarget(Target):
    site: str = ""
    point: np.ndarray | None = None
    direction: np.ndarray | None = None

    def residual(self, configuration: mink.Configuration) -> float:
        site = configuration.data.site(self.site)
        axis = site.xmat.reshape(3, 3)[:, 0]
        want = self.point - site.xpos if self.point is not None else self.direction
        return angle_deg(axis, want)


def angle_deg(a: np.ndarray, b: np.ndarray) -> float:
    """Angle between two vectors in degrees."""
    cos = np.dot(a, b) / max(np.linalg.norm(a) * np.linalg.norm(b), 1e-12)
    return float(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0))))


def reach(site: str, position: Sequence[float], cost: float = 1.0, tol_mm: float = 1.0) -> Target:
    """Bring a site (a fingertip, a palm) to a world position; orientation left free."""
    pos = _finite_vector(position, 3, f"{site} target position")
    task = mink.FrameTask(site, "site", position_cost=cost, orientation_cost=0.0, lm_damping=1.0)
    task.set_target(mink.SE3.from_translation(pos))
    return _PositionTarget(f"{site} position", task, tol_mm, "mm", site=site, position=pos)


def align(
    site: str, direction: Sequence[float], cost: float = 0.2, tol_deg: float = 30.0,
    required: bool = False,
) -> Target:
    """Turn a site's x axis along a world direction (e.g. a finger pointing down)."""
    vec = _finite_vector(direction, 3, f"{site} target direction")
    if np.linalg.norm(vec) < 1e-9:
        raise InvalidTargetError(f"{site} target direction is zero")
    task = mink.AxisAlignTask(site, "site", axis=(1.0, 0.0, 0.0), cost=cost)
    task.set_target(vec)
    return _DirectionTarget(
        f"{site} direction", task, tol_deg, "deg", required, site=site, direction=vec
    )


def look_at(
    site: str, point: Sequence[float], cost: float = 1.0, tol_deg: float = 0.5,
    required: bool = True,
) -> Target:
    """Aim a site's x axis at a world point (an eye's line of sight, a pointing finger)."""
    pos = _finite_vector(point, 3, f"{site} look-at point")
    task = mink.LookAtTask(site, "site", axis=(1.0, 0.0, 0.0), cost=cost, lm_damping=1.0)
    task.set_target(pos)
    return _DirectionTarget(f"{site} aim", task, tol_deg, "deg", required, site=site, point=pos)


@dataclass(frozen=True)
class IKOptions:
    """How the IK iterates: solver, step, damping, posture weight and stopping rules."""

    solver: str = DEFAULT_SOLVER
    dt: float = 0.02
    """Pseudo-time of one IK tick (s); with the joints' velocity limits it bounds the step per
    tick (0.03 rad for an arm joint, 0.16 for an eye: the eyes lead a gaze)."""
    damping: float = 1e-3
    posture_cost: float = 1e-2
    max_ticks: int = 300
    stall: float = 1e-7
    """A tick that moves the joints less than this (rad) ends the solve."""
    collision_margin: float = 0.004
    """Minimum distance (m) kept between a hand and the table, the buttons or the body."""

    def __post_init__(self) -> None:
        if self.solver not in SOLVERS:
            raise ValueError(f"unknown QP solver {self.solver!r}; choose one of {SOLVERS}")


class ReducedModel:
    """Leo's kinematics with only `joints` free, the rest baked in at their values in `qpos`.

    `scene` is any compiled model holding Leo (the bare robot or a scene); the world's collision
    geoms in it are copied in at their current poses as obstacles. `pose` re-freezes the model in
    place for another posture or scene, so one compile serves every gesture on these joints.
    """

    def __init__(
        self,
        scene: mujoco.MjModel,
        qpos: np.ndarray,
        joints: Sequence[str],
        strip_visuals: bool = True,
    ) -> None:
        self.joints = _leo_joints(joints)
        self.key = _reduced_key(scene, self.joints, strip_visuals)
        if self.key not in _COMPILED:
            spec = _leo_spec_with(strip_visuals, self.joints)
            obstacles = _scene_geoms(scene).obstacles
            _add_obstacles(spec, scene, obstacles)
            model = spec.compile()
            # Posed after compiling: their frames are their own, not their body's.
            model.geom_sameframe[[model.geom(n).id for n in obstacles]] = 0
            _COMPILED[self.key] = model
        self.model = copy.copy(_COMPILED[self.key])
        self.qposadr = np.array([self.model.joint(j).qposadr[0] for j in self.joints])
        self.pose(scene, qpos)

    def pose(self, scene: mujoco.MjModel, qpos: np.ndarray) -> None:
        """Freeze the other joints at their values in `qpos` and put the obstacles where `scene`
        has them; `scene` must hold the obstacles this model was compiled with."""
        if _reduced_key(scene, self.joints, self.key[1]) != self.key:
            raise ValueError("the scene's obstacles differ from the reduced model's")
        posing = _posing(scene, self.model, self.key)
        self.scene_qposadr = posing.scene_qposadr
        posing.apply(scene, self.model, qpos)

    def reduce(self, qpos: np.ndarray) -> np.ndarray:
        """The reduced joint vector from a full (scene) one."""
        q = np.zeros(self.model.nq)
        q[self.qposadr] = qpos[self.scene_qposadr]
        return q

    def expand(self, q: np.ndarray, qpos: np.ndarray) -> np.ndarray:
        """A copy of the full vector `qpos` with the reduced joints set from `q`."""
        out = np.array(qpos, dtype=float, copy=True)
        out[self.scene_qposadr] = q[self.qposadr]
        return out


def _leo_joints(joints: Sequence[str]) -> tuple[str, ...]:
    """`joints` in table order; ValueError for a name that is not one of Leo's joints."""
    unknown = [j for j in joints if j not in GROUP_OF]
    if unknown:
        raise ValueError(f"not Leo's joints: {unknown}")
    return tuple(j for j in JOINT_NAMES if j in set(joints))


_LEO_XML: dict[bool, str] = {}


def _leo_xml(strip_visuals: bool) -> str:
    """Leo's MJCF without actuators or keyframes (and visual geoms, textures and materials),
    edited once as XML."""
    if strip_visuals not in _LEO_XML:
        root = ElementTree.parse(LEO_XML).getroot()
        for section in [*root.findall("actuator"), *root.findall("keyframe")]:
            root.remove(section)
        # Without its visual geoms a body may have no mass; kinematics does not care.
        compiler = root.find("compiler")
        compiler.set("boundmass", "1e-6")
        compiler.set("boundinertia", "1e-9")
        # Kinematics and distances need little memory; a small arena makes MjData cheap.
        ElementTree.SubElement(root, "size", memory=IK_MEMORY)
        if strip_visuals:
            # The parsed spec gives each geom's group (defaults resolved, no compile); its geoms
            # come body by body in tree order, each body's in document order.
            groups = [geom.group for geom in mujoco.MjSpec.from_file(str(LEO_XML)).geoms]
            owned = [(body, geom) for body in _tree(root.find("worldbody"))
                     for geom in body.findall("geom")]
            if len(owned) != len(groups):
                raise ValueError(f"{LEO_XML}: {len(owned)} geoms, the model has {len(groups)}")
            for (body, geom), group in zip(owned, groups, strict=True):
                if group != COLLISION_GEOM_GROUP:
                    body.remove(geom)
            # Textures and materials only colour; generating the textures is most of a compile.
            for asset in root.findall("asset"):
                for look in [*asset.findall("texture"), *asset.findall("material")]:
                    asset.remove(look)
            for element in root.iter():
                element.attrib.pop("material", None)
        _LEO_XML[strip_visuals] = ElementTree.tostring(root, encoding="unicode")
    return _LEO_XML[strip_visuals]


def _tree(body: ElementTree.Element) -> Iterator[ElementTree.Element]:
    """A body and the bodies below it, depth first."""
    yield body
    for child in body.findall("body"):
        yield from _tree(child)


def _leo_spec_with(strip_visuals: bool, free: tuple[str, ...]) -> mujoco.MjSpec:
    """Leo's spec (see `_leo_xml`) with only the hinges in `free`: a copy of one parsed once
    per joint subset. The other joints' tags are cut from the text (`_JOINT_TAG`), a tenth of
    the time of editing a parsed tree and writing it out again."""
    key = (strip_visuals, free)
    if key not in _SPECS:
        kept = set(free)
        text = _JOINT_TAG.sub(lambda tag: tag[0] if tag["name"] in kept else "",
                              _leo_xml(strip_visuals))
        _SPECS[key] = mujoco.MjSpec.from_string(text)
    return _SPECS[key].copy()


_JOINT_TAG = re.compile(r'<joint\b[^>]*\bname="(?P<name>[^"]+)"[^>]*/>')
"""A named joint's tag as ElementTree writes it (one self-closing tag; the unnamed ones are
the defaults' and stay)."""
_SPECS: dict[tuple[bool, tuple[str, ...]], mujoco.MjSpec] = {}


_COMPILED: dict[tuple, mujoco.MjModel] = {}
"""Reduced models compiled so far, by free joints, visuals stripped and obstacle layout: the
posture of the frozen joints and the obstacles' poses are written into a copy (`_Posing`)."""


@dataclass(frozen=True)
class _SceneGeoms:
    """What a scene's geoms mean to the IK, found once per scene."""

    obstacles: tuple[str, ...]
    layout: tuple
    """Names, shapes and sizes of the obstacles: what a compiled reduced model holds of them."""
    data: mujoco.MjData
    """A data of the scene to pose obstacles with (making one zeroes the scene's whole arena)."""


SCENES_KEPT = 8
"""Scenes whose `_SceneGeoms` are kept for reuse (a teaching session uses one per trial). A
cache keyed weakly would keep every scene forever: the data it holds keeps its model alive."""


@functools.lru_cache(maxsize=SCENES_KEPT)
def _scene_geoms(scene: mujoco.MjModel) -> _SceneGeoms:
    obstacles = obstacle_geoms(scene)
    layout = tuple((n, int(scene.geom(n).type[0]), tuple(scene.geom(n).size)) for n in obstacles)
    return _SceneGeoms(obstacles, layout, mujoco.MjData(scene))


def _add_obstacles(spec: mujoco.MjSpec, scene: mujoco.MjModel, obstacles: Sequence[str]) -> None:
    """Copy the world's collision geoms of `scene` as static geoms (posed by `_Posing`)."""
    for name in obstacles:
        geom = scene.geom(name)
        spec.worldbody.add_geom(
            name=name, type=mujoco.mjtGeom(geom.type[0]), size=geom.size, contype=2,
            conaffinity=1, group=COLLISION_GEOM_GROUP,
        )


def _reduced_key(scene: mujoco.MjModel, joints: tuple[str, ...], strip_visuals: bool) -> tuple:
    return (joints, strip_visuals, _scene_geoms(scene).layout)


@dataclass(frozen=True)
class _Posing:
    """Where a scene's frozen hinges and obstacles go in a reduced model: ids, found once."""

    scene_qposadr: np.ndarray
    joints: np.ndarray
    """The scene's frozen hinges."""
    bodies: np.ndarray
    """Their bodies in the scene, and (`own`) in the reduced model."""
    own: np.ndarray
    obstacles: np.ndarray
    """The obstacles' geoms in the scene, and (`own_obstacles`) in the reduced model."""
    own_obstacles: np.ndarray

    def apply(self, scene: mujoco.MjModel, model: mujoco.MjModel, qpos: np.ndarray) -> None:
        """Turn the body of every frozen hinge by the joint's value in `qpos` (about the
        joint's pivot), and put the obstacles where `scene` has them at `qpos`."""
        joints, bodies = self.joints, self.bodies
        half = 0.5 * qpos[scene.jnt_qposadr[joints]][:, None]
        turn = np.hstack([np.cos(half), np.sin(half) * scene.jnt_axis[joints]])
        pivot = scene.jnt_pos[joints]
        offset = _rotate(scene.body_quat[bodies], pivot - _rotate(turn, pivot))
        model.body_pos[self.own] = scene.body_pos[bodies] + offset
        model.body_quat[self.own] = _multiply(scene.body_quat[bodies], turn)
        data = _scene_geoms(scene).data
        data.qpos[:] = qpos
        mujoco.mj_kinematics(scene, data)
        model.geom_pos[self.own_obstacles] = data.geom_xpos[self.obstacles]
        for own, geom in zip(self.own_obstacles, self.obstacles, strict=True):
            mujoco.mju_mat2Quat(model.geom_quat[own], data.geom_xmat[geom])


_POSINGS: weakref.WeakKeyDictionary[mujoco.MjModel, dict[tuple, _Posing]] = (
    weakref.WeakKeyDictionary()
)


def _posing(scene: mujoco.MjModel, model: mujoco.MjModel, key: tuple) -> _Posing:
    """The `_Posing` of a scene for the reduced models compiled under `key` (`_reduced_key`):
    ids by name, so every copy of that compile shares it."""
    per_scene = _POSINGS.setdefault(scene, {})
    if key not in per_scene:
        free = key[0]
        frozen = [j for j in JOINT_NAMES if j not in set(free)]
        joints = _ids(scene, mujoco.mjtObj.mjOBJ_JOINT, frozen)
        bodies = scene.jnt_bodyid[joints]
        names = [mujoco.mj_id2name(scene, mujoco.mjtObj.mjOBJ_BODY, b) for b in bodies]
        obstacles = _scene_geoms(scene).obstacles
        per_scene[key] = _Posing(
            scene_qposadr=scene.jnt_qposadr[_ids(scene, mujoco.mjtObj.mjOBJ_JOINT, free)],
            joints=joints,
            bodies=bodies,
            own=_ids(model, mujoco.mjtObj.mjOBJ_BODY, names),
            obstacles=_ids(scene, mujoco.mjtObj.mjOBJ_GEOM, obstacles),
            own_obstacles=_ids(model, mujoco.mjtObj.mjOBJ_GEOM, obstacles),
        )
    return per_scene[key]


def _ids(model: mujoco.MjModel, kind: mujoco.mjtObj, names: Sequence[str]) -> np.ndarray:
    """The ids of named objects of one kind (mj_name2id: cheaper than a named accessor)."""
    return np.array([mujoco.mj_name2id(model, kind, n) for n in names], dtype=int)


def _rotate(quat: np.ndarray, vec: np.ndarray) -> np.ndarray:
    """Each vector turned by its unit quaternion (w, x, y, z), row by row."""
    w, u = quat[:, :1], quat[:, 1:]
    twice = 2.0 * _cross(u, vec)
    return vec + w * twice + _cross(u, twice)


def _multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Quaternion products a b, row by row."""
    wa, ua, wb, ub = a[:, :1], a[:, 1:], b[:, :1], b[:, 1:]
    w = wa * wb - np.sum(ua * ub, axis=1, keepdims=True)
    return np.hstack([w, wa * ub + wb * ua + _cross(ua, ub)])


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Cross products a x b, row by row (np.cross costs tens of µs on a few rows)."""
    (a1, a2, a3), (b1, b2, b3) = a.T, b.T
    return np.column_stack([a2 * b3 - a3 * b2, a3 * b1 - a1 * b3, a1 * b2 - a2 * b1])


class BoundedStep:
    """One IK tick's QP solved with daqp: the objective and constraints of `mink.solve_ik` on
    the same tasks and limits, built for less.

    mink writes the joint-range and joint-speed limits as four rows of inequalities per joint;
    here they are bounds on the step, which daqp treats natively, and the collision rows that
    are inactive (no geom within the detection distance: an infinite bound) are left out. Same
    objective, same feasible set, so the same step (to round-off).
    """

    NO_BOUND = 1e30
    """daqp's infinity."""

    def __init__(self, model: mujoco.MjModel, limits: Sequence[mink.Limit], dt: float) -> None:
        if model.nq != model.nv:
            raise ValueError("BoundedStep takes hinges and slides only (nq == nv)")
        # Without ball or free joints a ConfigurationLimit is a box on the step.
        nv = model.nv
        self.dt = dt
        self._gain = np.zeros(nv)
        self._upper = np.full(nv, self.NO_BOUND)
        self._lower = np.full(nv, -self.NO_BOUND)
        self._speed = np.full(nv, self.NO_BOUND)
        self._rows: list[mink.Limit] = []
        self._no_rows = np.zeros((0, nv))
        for limit in limits:
            if isinstance(limit, mink.ConfigurationLimit):
                if np.any(self._gain[limit.indices]):
                    raise ValueError("BoundedStep takes one ConfigurationLimit per joint")
                self._gain[limit.indices] = limit.gain
                self._upper[limit.indices] = limit.gain * limit.upper[limit.indices]
                self._lower[limit.indices] = limit.gain * limit.lower[limit.indices]
            elif isinstance(limit, mink.VelocityLimit):
                speed = self._speed[limit.indices]
                self._speed[limit.indices] = np.minimum(speed, dt * limit.limit)
            else:
                self._rows.append(limit)

    def velocity(
        self, configuration: mink.Configuration, tasks: Sequence[mink.Task], damping: float
    ) -> np.ndarray:
        """The joint velocity of one tick towards `tasks` (as `mink.solve_ik` returns it)."""
        nv = configuration.model.nv
        q = configuration.data.qpos
        jacobians, errors, mu = [], [], damping
        diagonal, linear = np.zeros(nv), np.zeros(nv)
        for task in tasks:
            if isinstance(task, mink.PostureTask):
                # Hinges and slides: its Jacobian is the identity, its residual its cost times
                # the gain times q - target, read off the task rather than built as matrices.
                error = task.cost * (-task.gain) * (q - task.target_q)
                diagonal += task.cost * task.cost
                linear -= error * task.cost
                mu += task.lm_damping * float(error @ error)
                continue
            residual = task.compute_qp_residual(configuration)
            if residual is None:
                raise ValueError(f"{type(task).__name__} has no least-squares residual")
            jacobians.append(residual[0])
            errors.append(residual[1])
            mu += residual[2]
        weighted = np.vstack(jacobians)
        hessian = weighted.T @ weighted
        hessian.flat[:: nv + 1] += mu + diagonal
        linear -= np.concatenate(errors) @ weighted
        step_q = self._gain * q
        upper = np.minimum(self._upper - step_q, self._speed)
        lower = np.maximum(self._lower - step_q, -self._speed)
        rows, bounds = [], []
        for limit in self._rows:
            constraint = limit.compute_qp_inequalities(configuration, self.dt)
            if constraint.G is not None:
                active = np.isfinite(constraint.h)
                if active.any():
                    rows.append(constraint.G[active])
                    bounds.append(constraint.h[active])
        if rows:
            table = np.vstack(rows)
            upper = np.concatenate([upper, *bounds])
            lower = np.concatenate([lower, np.full(table.shape[0], -self.NO_BOUND)])
        else:
            table = self._no_rows
        x, _, flag, _ = daqp.solve(
            hessian, linear, table, upper, lower, np.zeros(upper.size, np.intc)
        )
        if flag <= 0:
            raise UnreachableTargetError("IK step", {"solver": f"daqp exit flag {flag}"})
        return x / self.dt


@dataclass
class _Kit:
    """A reduced model with its mink configuration, posture task, limits and QP: what an `IK`
    needs, built once per joint subset, obstacle layout, avoidance pairs and options and
    re-posed for each use (`_take_kit`)."""

    reduced: ReducedModel
    configuration: mink.Configuration
    posture: mink.PostureTask
    limits: list[mink.Limit]
    step: BoundedStep


_KITS: dict[tuple, list[_Kit]] = {}
"""Kits not in use, by what they were built for; an `IK` takes one and gives it back when it
is collected (a kit is never shared by two live IKs)."""


def _take_kit(
    scene: mujoco.MjModel, qpos: np.ndarray, joints: Sequence[str],
    pairs: tuple[tuple[tuple[str, ...], tuple[str, ...]], ...], options: IKOptions,
    strip_visuals: bool,
) -> tuple[tuple, _Kit]:
    """A free kit for these joints posed at `qpos` in `scene` (built if none is free), and the
    key to give it back under."""
    key = (_reduced_key(scene, _leo_joints(joints), strip_visuals), pairs, options)
    try:
        kit = _KITS.get(key, []).pop()  # one step: sessions in other threads take kits too
    except IndexError:
        pass
    else:
        kit.reduced.pose(scene, qpos)
        kit.configuration.update(kit.reduced.reduce(qpos))
        kit.posture.set_target_from_configuration(kit.configuration)
        return key, kit
    reduced = ReducedModel(scene, qpos, joints, strip_visuals)
    model = reduced.model
    configuration = mink.Configuration(model, reduced.reduce(qpos))
    posture = mink.PostureTask(model, cost=options.posture_cost)
    posture.set_target_from_configuration(configuration)
    speeds = {j: group_limits(j).velocity for j in reduced.joints}
    limits: list[mink.Limit] = [mink.ConfigurationLimit(model), mink.VelocityLimit(model, speeds)]
    if pairs:
        limits.append(
            mink.CollisionAvoidanceLimit(
                model, pairs,
                minimum_distance_from_collisions=options.collision_margin,
                collision_detection_distance=options.collision_margin + 0.02,
            )
        )
    step = BoundedStep(model, limits, options.dt)
    return key, _Kit(reduced, configuration, posture, limits, step)


class IK:
    """mink on a `ReducedModel`: solve target sets for the free joints, one after another.

    Each `solve` starts where the previous one ended (or at `q_init`), so a gesture's keyframes
    chain smoothly. Nothing here touches a caller's MjData. The reduced model and mink's set-up
    are kept between IKs on the same joints (`_Kit`): only the frozen posture is written anew.
    """

    setup_listeners: ClassVar[list[Callable[[float], None]]] = []
    """Called with each new IK's `setup_s`: the timing hook `leo bench` sums a session's IK
    set-up with (append a listener, remove it when done)."""

    def __init__(
        self,
        scene: mujoco.MjModel,
        qpos: np.ndarray,
        joints: Sequence[str],
        avoid: Sequence[tuple[Sequence[str], Sequence[str]]] = (),
        options: IKOptions | None = None,
        strip_visuals: bool = True,
    ) -> None:
        start = time.perf_counter()
        qpos = np.asarray(qpos, dtype=float)
        if qpos.shape != (scene.nq,) or not np.all(np.isfinite(qpos)):
            raise InvalidTargetError(f"start configuration must be {scene.nq} finite numbers")
        self.options = options or IKOptions()
        self.qpos = qpos.copy()
        pairs = tuple((tuple(a), tuple(b)) for a, b in avoid if a and b)
        key, kit = _take_kit(scene, qpos, joints, pairs, self.options, strip_visuals)
        weakref.finalize(self, _KITS.setdefault(key, []).append, kit)
        self.reduced = kit.reduced
        self.configuration = kit.configuration
        self.posture = kit.posture
        self.limits = kit.limits
        self._step = kit.step
        self.setup_s = time.perf_counter() - start
        """Wall time (s) this IK took to set up (the reduced model and mink's set-up, or taking
        them from an earlier IK on the same joints)."""
        for listener in self.setup_listeners:
            listener(self.setup_s)

    @property
    def joints(self) -> tuple[str, ...]:
        """The joints this IK moves, in table order."""
        return self.reduced.joints

    def tick(self, tasks: Sequence[mink.Task]) -> float:
        """One mink step towards `tasks`; returns the largest joint move (rad). With daqp the
        step's QP is built by `BoundedStep`, with the other solvers by `mink.solve_ik`."""
        opts = self.options
        if opts.solver == "daqp":  # daqp's answer is finite whenever it finds one
            vel = self._step.velocity(self.configuration, [*tasks, self.posture], opts.damping)
        else:
            vel = mink.solve_ik(
                self.configuration, [*tasks, self.posture], opts.dt, opts.solver,
                damping=opts.damping, limits=self.limits,
            )
            if not np.all(np.isfinite(vel)):
                raise UnreachableTargetError("IK step", {"solver": f"{opts.solver} returned NaN"})
        self.configuration.integrate_inplace(vel, opts.dt)
        return float(np.abs(vel).max()) * opts.dt

    def solve(self, targets: Sequence[Target], what: str = "IK") -> np.ndarray:
        """Drive the free joints until every required target is met; the full joint vector.

        Raises UnreachableTargetError (residuals in mm / degrees) when the solve stalls or runs
        out of ticks short of a required target; the IK's own state is then rolled back.
        """
        start = self.configuration.q
        tasks = [t.task for t in targets]
        for _ in range(self.options.max_ticks):
            if self._met(targets):
                break
            if self.tick(tasks) < self.options.stall:
                break
        missed = {
            t.label: f"{t.residual(self.configuration):.2f} {t.unit}"
            for t in targets
            if t.required and t.residual(self.configuration) > t.tolerance
        }
        if missed:
            self.configuration.update(start)
            raise UnreachableTargetError(what, missed)
        q = self.configuration.q
        self.posture.set_target(q)
        self.qpos = self.reduced.expand(q, self.qpos)
        return self.qpos.copy()

    def _met(self, targets: Sequence[Target]) -> bool:
        return all(t.residual(self.configuration) <= t.tolerance for t in targets if t.required)
