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
import importlib.util
import sys
import time
import weakref
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from types import ModuleType
from xml.etree import ElementTree

import mujoco
import numpy as np

from control.errors import InvalidTargetError, UnreachableTargetError
from description import LEO_XML
from description.joints import GROUP_OF, JOINT_NAMES, arm_joints, group_limits
from description.scene import PLUNGER_TRAVEL, build_scene


def _imported_on_first_use(name: str) -> ModuleType:
    """A module that loads when one of its attributes is first read: mink brings in qpsolvers
    and its back ends, which `leo teach` needs only at Leo's first gesture."""
    if name in sys.modules:
        return sys.modules[name]
    spec = importlib.util.find_spec(name)
    spec.loader = importlib.util.LazyLoader(spec.loader)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


mink = _imported_on_first_use("mink")

SOLVERS = ("daqp", "osqp", "quadprog")
"""QP back ends the IK accepts."""
DEFAULT_SOLVER = "daqp"
"""The fastest solver on the press task set (`bench_ik`)."""

IK_MEMORY = "1M"
"""Arena of a reduced model: the IK runs kinematics, Jacobians and geom distances only."""
COLLISION_GEOM_GROUP = 3
"""Geom group of the collision geoms, Leo's and the world's."""


def hand_geoms(model: mujoco.MjModel, side: str) -> tuple[str, ...]:
    """Names of the collision geoms of one hand (palm, thumb and fingers) and its forearm."""
    roots = (model.body(f"wrist_yaw_{side}_link").id, model.body(f"elbow_{side}_link").id)
    return tuple(
        model.geom(g).name
        for g in range(model.ngeom)
        if model.geom_group[g] == COLLISION_GEOM_GROUP and _descends(model, g, roots)
    )


def body_geoms(model: mujoco.MjModel) -> tuple[str, ...]:
    """Names of the collision geoms of Leo's trunk and head: the chest, the head, the ears."""
    names = ("chest_collision", "head_collision", "ear_l_collision", "ear_r_collision")
    return tuple(n for n in names if _has_geom(model, n))


def arm_geoms(model: mujoco.MjModel, side: str) -> tuple[str, ...]:
    """Names of the collision geoms of one whole arm: upper arm, forearm and hand."""
    root = (model.body(f"shoulder_yaw_{side}_link").id,)
    return tuple(
        model.geom(g).name
        for g in range(model.ngeom)
        if model.geom_group[g] == COLLISION_GEOM_GROUP and _descends(model, g, root)
    )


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
    geoms in it are copied in at their current poses as obstacles.
    """

    def __init__(
        self,
        scene: mujoco.MjModel,
        qpos: np.ndarray,
        joints: Sequence[str],
        strip_visuals: bool = True,
    ) -> None:
        unknown = [j for j in joints if j not in GROUP_OF]
        if unknown:
            raise ValueError(f"not Leo's joints: {unknown}")
        self.joints = tuple(j for j in JOINT_NAMES if j in set(joints))
        self.scene_qposadr = np.array([scene.joint(j).qposadr[0] for j in self.joints])
        obstacles = obstacle_geoms(scene)
        key = (self.joints, strip_visuals, _layout(scene, obstacles))
        if key not in _COMPILED:
            spec = _leo_spec_with(strip_visuals, set(self.joints))
            _add_obstacles(spec, scene, obstacles)
            model = spec.compile()
            # Posed after compiling: their frames are their own, not their body's.
            model.geom_sameframe[[model.geom(n).id for n in obstacles]] = 0
            _COMPILED[key] = model
        self.model = copy.copy(_COMPILED[key])
        _pose(self.model, scene, qpos, obstacles, set(self.joints))
        self.qposadr = np.array([self.model.joint(j).qposadr[0] for j in self.joints])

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


_LEO_XML: dict[bool, str] = {}


def _leo_xml(strip_visuals: bool) -> str:
    """Leo's MJCF without actuators or keyframes (and visual geoms), edited once as XML."""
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
            # The compiled model gives each geom's group (defaults resolved); its geoms come
            # body by body in tree order, each body's in document order.
            groups = mujoco.MjModel.from_xml_path(str(LEO_XML)).geom_group
            owned = [(body, geom) for body in _tree(root.find("worldbody"))
                     for geom in body.findall("geom")]
            if len(owned) != len(groups):
                raise ValueError(f"{LEO_XML}: {len(owned)} geoms, the model has {len(groups)}")
            for (body, geom), group in zip(owned, groups, strict=True):
                if group != COLLISION_GEOM_GROUP:
                    body.remove(geom)
        _LEO_XML[strip_visuals] = ElementTree.tostring(root, encoding="unicode")
    return _LEO_XML[strip_visuals]


def _tree(body: ElementTree.Element) -> Iterator[ElementTree.Element]:
    """A body and the bodies below it, depth first."""
    yield body
    for child in body.findall("body"):
        yield from _tree(child)


def _leo_spec_with(strip_visuals: bool, free: set[str]) -> mujoco.MjSpec:
    """Leo's spec (see `_leo_xml`) with only the hinges in `free`."""
    root = ElementTree.fromstring(_leo_xml(strip_visuals))
    for body in _tree(root.find("worldbody")):
        for joint in body.findall("joint"):
            if joint.get("name") not in free:
                body.remove(joint)
    return mujoco.MjSpec.from_string(ElementTree.tostring(root, encoding="unicode"))


_COMPILED: dict[tuple, mujoco.MjModel] = {}
_SCRATCH: weakref.WeakKeyDictionary[mujoco.MjModel, mujoco.MjData] = weakref.WeakKeyDictionary()
"""A data of each scene to pose obstacles with (making one zeroes the scene's whole arena)."""
"""Reduced models compiled so far, by free joints, visuals stripped and obstacle layout: the
posture of the frozen joints and the obstacles' poses are written into a copy (`_pose`)."""


def _layout(scene: mujoco.MjModel, obstacles: Sequence[str]) -> tuple:
    """What of the world's obstacles a compiled reduced model holds: names, shapes, sizes."""
    return tuple((n, int(scene.geom(n).type[0]), tuple(scene.geom(n).size)) for n in obstacles)


def _add_obstacles(spec: mujoco.MjSpec, scene: mujoco.MjModel, obstacles: Sequence[str]) -> None:
    """Copy the world's collision geoms of `scene` as static geoms (posed by `_pose`)."""
    for name in obstacles:
        geom = scene.geom(name)
        spec.worldbody.add_geom(
            name=name, type=mujoco.mjtGeom(geom.type[0]), size=geom.size, contype=2,
            conaffinity=1, group=COLLISION_GEOM_GROUP,
        )


def _pose(
    model: mujoco.MjModel, scene: mujoco.MjModel, qpos: np.ndarray, obstacles: Sequence[str],
    free: set[str],
) -> None:
    """Turn the body of every frozen hinge by the joint's value in `qpos` (about the joint's
    pivot), and put the obstacles where `scene` has them at `qpos`."""
    frozen = [j for j in JOINT_NAMES if j not in free]
    joints = np.array([scene.joint(j).id for j in frozen], dtype=int)
    bodies = scene.jnt_bodyid[joints]
    half = 0.5 * qpos[scene.jnt_qposadr[joints]][:, None]
    turn = np.hstack([np.cos(half), np.sin(half) * scene.jnt_axis[joints]])
    pivot = scene.jnt_pos[joints]
    offset = _rotate(scene.body_quat[bodies], pivot - _rotate(turn, pivot))
    own = np.array([model.body(scene.body(b).name).id for b in bodies], dtype=int)
    model.body_pos[own] = scene.body_pos[bodies] + offset
    model.body_quat[own] = _multiply(scene.body_quat[bodies], turn)
    if scene not in _SCRATCH:
        _SCRATCH[scene] = mujoco.MjData(scene)
    data = _SCRATCH[scene]
    data.qpos[:] = qpos
    mujoco.mj_kinematics(scene, data)
    for name in obstacles:
        geom = model.geom(name)
        geom.pos = data.geom(name).xpos
        mujoco.mju_mat2Quat(geom.quat, data.geom(name).xmat)


def _rotate(quat: np.ndarray, vec: np.ndarray) -> np.ndarray:
    """Each vector turned by its unit quaternion (w, x, y, z), row by row."""
    w, u = quat[:, :1], quat[:, 1:]
    twice = 2.0 * np.cross(u, vec)
    return vec + w * twice + np.cross(u, twice)


def _multiply(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Quaternion products a b, row by row."""
    wa, ua, wb, ub = a[:, :1], a[:, 1:], b[:, :1], b[:, 1:]
    w = wa * wb - np.sum(ua * ub, axis=1, keepdims=True)
    return np.hstack([w, wa * ub + wb * ua + np.cross(ua, ub)])


class IK:
    """mink on a `ReducedModel`: solve target sets for the free joints, one after another.

    Each `solve` starts where the previous one ended (or at `q_init`), so a gesture's keyframes
    chain smoothly. Nothing here touches a caller's MjData.
    """

    def __init__(
        self,
        scene: mujoco.MjModel,
        qpos: np.ndarray,
        joints: Sequence[str],
        avoid: Sequence[tuple[Sequence[str], Sequence[str]]] = (),
        options: IKOptions | None = None,
        strip_visuals: bool = True,
    ) -> None:
        qpos = np.asarray(qpos, dtype=float)
        if qpos.shape != (scene.nq,) or not np.all(np.isfinite(qpos)):
            raise InvalidTargetError(f"start configuration must be {scene.nq} finite numbers")
        self.options = options or IKOptions()
        self.qpos = qpos.copy()
        self.reduced = ReducedModel(scene, qpos, joints, strip_visuals)
        model = self.reduced.model
        self.configuration = mink.Configuration(model, self.reduced.reduce(qpos))
        self.posture = mink.PostureTask(model, cost=self.options.posture_cost)
        self.posture.set_target_from_configuration(self.configuration)
        speeds = {j: group_limits(j).velocity for j in self.reduced.joints}
        self.limits: list[mink.Limit] = [
            mink.ConfigurationLimit(model),
            mink.VelocityLimit(model, speeds),
        ]
        pairs = [(a, b) for a, b in avoid if a and b]
        if pairs:
            self.limits.append(
                mink.CollisionAvoidanceLimit(
                    model, pairs,
                    minimum_distance_from_collisions=self.options.collision_margin,
                    collision_detection_distance=self.options.collision_margin + 0.02,
                )
            )

    @property
    def joints(self) -> tuple[str, ...]:
        """The joints this IK moves, in table order."""
        return self.reduced.joints

    def tick(self, tasks: Sequence[mink.Task]) -> float:
        """One mink step towards `tasks`; returns the largest joint move (rad)."""
        opts = self.options
        vel = mink.solve_ik(
            self.configuration, [*tasks, self.posture], opts.dt, opts.solver,
            damping=opts.damping, limits=self.limits,
        )
        if not np.all(np.isfinite(vel)):
            raise UnreachableTargetError("IK step", {"solver": f"{opts.solver} returned NaN"})
        self.configuration.integrate_inplace(vel, opts.dt)
        return float(np.max(np.abs(vel)) * opts.dt)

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


# Benchmarks for `leo bench`: per-tick wall times (s) of the press task set.

BENCH_COLORS = ("red", "green", "blue")
"""The scene the IK benchmarks solve in."""
BENCH_BUTTON = 0
"""The button whose press the benchmarks solve."""


def bench_ik(solver: str = DEFAULT_SOLVER, samples: int = 500) -> list[float]:
    """IK ticks of the press task set on the reduced model (one arm and its index finger)."""
    return _bench_press_ticks("reduced", solver, samples)


def bench_ik_stock(solver: str = DEFAULT_SOLVER, samples: int = 500) -> list[float]:
    """The same ticks with stock mink: the full model, all 65 joints free."""
    return _bench_press_ticks("stock", solver, samples)


def bench_ik_frozen(solver: str = DEFAULT_SOLVER, samples: int = 500) -> list[float]:
    """The same ticks on the full model with mink's DofFreezingTask holding the other joints."""
    return _bench_press_ticks("frozen", solver, samples)


def _bench_press_ticks(mode: str, solver: str, samples: int) -> list[float]:
    scene = build_scene(BENCH_COLORS)
    data = mujoco.MjData(scene)
    mujoco.mj_resetDataKeyframe(scene, data, scene.key("home").id)
    mujoco.mj_kinematics(scene, data)
    top = data.site(f"button{BENCH_BUTTON}_cap_top").xpos.copy()
    side = "l" if top[1] > 0 else "r"
    arm = (*arm_joints(side), f"index_flex_{side}", f"index_curl_{side}")
    hand = hand_geoms(scene, side)
    others = tuple(g for g in obstacle_geoms(scene) if not g.startswith(f"button{BENCH_BUTTON}_"))
    avoid = [(hand, others), (hand, body_geoms(scene))]
    free = arm if mode == "reduced" else JOINT_NAMES
    solver_ik = IK(scene, data.qpos, free, avoid, IKOptions(solver=solver), mode == "reduced")
    constraints = []
    if mode == "frozen":
        model = solver_ik.reduced.model
        frozen = [model.joint(j).dofadr[0] for j in JOINT_NAMES if j not in arm]
        constraints = [mink.DofFreezingTask(model, frozen)]
    tip = f"index_tip_{side}"
    press = top - np.array([0.0, 0.0, PLUNGER_TRAVEL + 0.002])
    tasks = [reach(tip, press).task, align(tip, (0.0, 0.0, -1.0)).task, solver_ik.posture]
    config = solver_ik.configuration
    q_start = config.q
    opts = solver_ik.options
    times = []
    for _ in range(samples + 1):
        config.update(q_start)
        start = time.perf_counter()
        vel = mink.solve_ik(
            config, tasks, opts.dt, solver, damping=opts.damping, limits=solver_ik.limits,
            constraints=constraints,
        )
        config.integrate_inplace(vel, opts.dt)
        times.append(time.perf_counter() - start)
    return times[1:]

