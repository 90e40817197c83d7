"""Execute a joint reference in a MuJoCo scene with the tracking controller, and log it.

By default a run steps in C (`mujoco.rollout`): the tracking feedback runs in Leo's motors as
PD servos (`control.servo`) with every step's command computed before the run, and the caller's
`on_step` (the world's button latch lives outside control and is driven from there; a video
takes its frames there) is called after each chunk of at most `CHUNK_STEPS` steps and at every
time `next_stop` asks for. With ``law="exact"`` (or ``"planned"``) the tracker's law runs in
Python at every step and `on_step` sees every step. The log holds what tests and the world
need: joint and task errors over time, torques, Leo's contacts with the world and itself, and
each button's plunger travel.
"""

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Literal

import mujoco
import numpy as np
from mujoco import rollout

from control.dynamics import Dynamics
from control.errors import ControlError
from control.limits import N_JOINTS, joint_limits
from control.servo import Servo, ServoPlan
from control.tracking import Tracker
from control.trajectory import JointTrajectory, Motion, Part
from description.scene import PLUNGER_TRAVEL, button_of_part

StepCallback = Callable[[mujoco.MjModel, mujoco.MjData], None]
"""Called with the model and the data after every step (exact law) or chunk of steps (servo)."""

NextStop = Callable[[], float]
"""The next sim time (s) at which `on_step` must see the state, e.g. a video's next frame."""

Law = Literal["servo", "exact", "planned"]
"""How a run is tracked: servos in MuJoCo (in C), the exact law or the planned law (Python)."""

CHUNK_STEPS = 16
"""Most steps a servo run takes between two calls of `on_step` (32 ms of sim): often enough for
a viewer at 30 frames a second and for the world's latches (a press holds its plunger past the
latch's threshold for about 370 ms); each chunk costs a rollout call and the callbacks."""

_STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS
_INPUTS = (mujoco.mjtState.mjSTATE_CTRL | mujoco.mjtState.mjSTATE_MOCAP_POS
           | mujoco.mjtState.mjSTATE_MOCAP_QUAT)
"""The inputs a servo run carries through `mujoco.rollout`, which resets the others: the motors'
commands and the mocap bodies (the teacher), ctrl first; with forces applied, all of them."""

START_TOLERANCE = math.radians(3.0)
"""Largest gap (rad) allowed between the reference's start and Leo's joint positions."""

class RunError(ControlError):
    """A reference cannot be run from the current state."""


@dataclass(frozen=True)
class Contact:
    """A contact of one of Leo's geoms with the world or with another of Leo's, during one step."""

    time: float
    leo_geom: str
    other_geom: str
    position: np.ndarray
    normal_force: float


@dataclass(frozen=True)
class RunLog:
    """What happened during a run, one row per physics step (state before the step).

    Attributes:
        joint_names: Leo's joints, MuJoCo order (the columns of q, q_ref, tau).
        time: Sim time of each step (s).
        q_ref, qd_ref, qdd_ref: The reference sampled at each step.
        q, qd: Leo's joint positions and velocities.
        tau: Joint torques commanded (Nm).
        site_names: Sites tracked, if asked.
        site_pos: Their positions (steps, sites, 3).
        site_ref: Where the reference configuration would put them (steps, sites, 3).
        buttons: Slot index of each button joint found in the scene.
        plunger_travel: Depth of each button's cap below its rest (steps, buttons), m.
        contacts: Leo's contacts (with the world or itself), in time order.
    """

    joint_names: tuple[str, ...]
    time: np.ndarray
    q_ref: np.ndarray
    qd_ref: np.ndarray
    qdd_ref: np.ndarray
    q: np.ndarray
    qd: np.ndarray
    tau: np.ndarray
    site_names: tuple[str, ...]
    site_pos: np.ndarray
    site_ref: np.ndarray
    buttons: tuple[int, ...]
    plunger_travel: np.ndarray
    contacts: tuple[Contact, ...]

    @property
    def joint_error(self) -> np.ndarray:
        """Tracking error q - q_ref (rad), one column per joint."""
        return self.q - self.q_ref

    def rms_error_deg(self) -> np.ndarray:
        """RMS tracking error of each joint over the run (degrees)."""
        return np.degrees(np.sqrt(np.mean(self.joint_error**2, axis=0)))

    def max_error_deg(self) -> np.ndarray:
        """Largest absolute tracking error of each joint over the run (degrees)."""
        return np.degrees(np.max(np.abs(self.joint_error), axis=0))

    def task_error(self, site: str) -> np.ndarray:
        """Distance (m) at each step between a tracked site and its reference position."""
        if site not in self.site_names:
            raise RunError(f"site {site!r} was not tracked (tracked: {self.site_names})")
        k = self.site_names.index(site)
        return np.linalg.norm(self.site_pos[:, k] - self.site_ref[:, k], axis=1)

    def max_travel(self) -> dict[int, float]:
        """Deepest plunger travel of each button over the run (m), by slot index."""
        deepest = self.plunger_travel.max(axis=0, initial=0.0)
        return {b: float(v) for b, v in zip(self.buttons, deepest, strict=True)}

    def max_travel_fraction(self) -> dict[int, float]:
        """Deepest plunger travel of each button as a fraction of its full travel."""
        return {b: v / PLUNGER_TRAVEL for b, v in self.max_travel().items()}

    def touched(self) -> set[tuple[str, str]]:
        """The (Leo geom, world geom) pairs that were in contact at some step."""
        return {(c.leo_geom, c.other_geom) for c in self.contacts}


Reference = JointTrajectory | Motion
"""What a runner executes: a trajectory (of all 65 joints, or of some, the rest held) or a
motion."""


class Runner:
    """Runs references on one scene model with one tracker.

    Args:
        model: The scene (or Leo alone).
        tracker: The controller; by default a `Tracker` with default gains on `dynamics`.
        dynamics: Leo's dynamics for the default tracker (built from the model if omitted).
        law: "servo" (default): PD servos in MuJoCo's motors, every step's command planned
            before the run, stepped in C with the tracker's gains and dynamics (`Servo`);
            contacts are then logged at the end of each chunk of steps. "exact": the tracker's
            law through Pinocchio at every step in Python (`Tracker.tick`; what a tracker that
            senses with delay or noise needs). "planned": the law linearised about the
            reference before the run, applied in Python at every step (`Tracker.plan`).
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        tracker: Tracker | None = None,
        dynamics: Dynamics | None = None,
        law: Law = "servo",
    ) -> None:
        if law not in ("servo", "exact", "planned"):
            raise RunError(f"law must be 'servo', 'exact' or 'planned', got {law!r}")
        self.model = model
        self.law = law
        self.tracker = tracker or Tracker(model, dynamics or Dynamics(model))
        self.servo = Servo(model, self.tracker) if law == "servo" else None
        self.joint_names = joint_limits(model).names
        leo = model.body("base").id
        self._is_leo_geom = model.body_rootid[model.geom_bodyid] == leo
        plungers = sorted(
            (slot, j)
            for j in range(model.njnt)
            if (slot := button_of_part(model.joint(j).name, "plunger")) is not None
        )
        self.buttons = tuple(b for b, _ in plungers)
        self._plunger_qpos = np.array([model.jnt_qposadr[j] for _, j in plungers], dtype=int)
        self._scratch = mujoco.MjData(model)
        self._force = np.zeros(6)
        self._rollout = rollout.Rollout(nthread=0)
        self._no_sensors = np.empty((1, CHUNK_STEPS, model.nsensordata))

    def run(
        self,
        data: mujoco.MjData,
        reference: Reference,
        *,
        settle: float = 0.0,
        on_step: StepCallback | None = None,
        sites: Sequence[str] = (),
        next_stop: NextStop | None = None,
    ) -> RunLog:
        """Execute a reference from the current sim time, then hold its end for `settle` s.

        A trajectory of only some joints runs with the other joints held where they are.

        Raises:
            RunError: The reference starts away from Leo's current joint positions.
        """
        if isinstance(reference, JointTrajectory) and len(reference.joints) < N_JOINTS:
            reference = Motion(data.qpos[:N_JOINTS], [Part(reference)])
        self._check_start(data, reference)
        steps = math.ceil((reference.duration + settle) / self.model.opt.timestep - 1e-9)
        return self._execute(data, reference, steps, on_step, tuple(sites), next_stop)

    def hold(
        self,
        data: mujoco.MjData,
        duration: float,
        *,
        q: np.ndarray | None = None,
        on_step: StepCallback | None = None,
        sites: Sequence[str] = (),
        next_stop: NextStop | None = None,
    ) -> RunLog:
        """Hold Leo at q (its current joint positions by default) for `duration` s."""
        target = data.qpos[:N_JOINTS].copy() if q is None else np.asarray(q, dtype=float)
        motion = Motion(target, [])
        steps = math.ceil(duration / self.model.opt.timestep - 1e-9)
        return self._execute(data, motion, steps, on_step, tuple(sites), next_stop)

    def _check_start(self, data: mujoco.MjData, reference: Reference) -> None:
        gap = np.abs(reference.sample(0.0)[0] - data.qpos[:N_JOINTS])
        if np.max(gap) > START_TOLERANCE:
            j = int(np.argmax(gap))
            raise RunError(
                f"the reference starts {math.degrees(gap[j]):.1f} degrees away from "
                f"{self.joint_names[j]}'s current position; plan it from data.qpos"
            )

    def _execute(
        self,
        data: mujoco.MjData,
        reference: Reference,
        steps: int,
        on_step: StepCallback | None,
        sites: tuple[str, ...],
        next_stop: NextStop | None,
    ) -> RunLog:
        if self.law == "servo":
            return self._execute_servo(data, reference, steps, on_step, sites, next_stop)
        return self._execute_in_python(data, reference, steps, on_step, sites)

    def _execute_in_python(
        self,
        data: mujoco.MjData,
        reference: Reference,
        steps: int,
        on_step: StepCallback | None,
        sites: tuple[str, ...],
    ) -> RunLog:
        """The tracker's law at every step in Python: exact (the reference sampled at the sim
        time) or planned (the reference and the law linearised about it before the run)."""
        model, tracker = self.model, self.tracker
        site_ids = [model.site(s).id for s in sites]
        log = _Buffers(steps, len(sites), len(self.buttons))
        if self.law == "planned":
            log.q_ref, log.qd_ref, log.qdd_ref = reference.sample_many(
                np.arange(steps) * model.opt.timestep
            )
            plan = tracker.plan(log.q_ref, log.qd_ref, log.qdd_ref)
        contacts: list[Contact] = []
        t0 = data.time
        for k in range(steps):
            if self.law == "planned":
                log.tau[k] = tracker.tick_planned(data, plan, k)
            else:
                log.q_ref[k], log.qd_ref[k], log.qdd_ref[k] = reference.sample(data.time - t0)
                log.tau[k] = tracker.tick(data, log.q_ref[k], log.qd_ref[k], log.qdd_ref[k])
            log.record(k, data, self._plunger_qpos)
            self._step(data, k, log, site_ids, contacts, on_step)
        return log.finish(self.joint_names, sites, self.buttons, contacts)

    def _execute_servo(
        self,
        data: mujoco.MjData,
        reference: Reference,
        steps: int,
        on_step: StepCallback | None,
        sites: tuple[str, ...],
        next_stop: NextStop | None,
    ) -> RunLog:
        """Every step's command planned before the run; the steps in C, a chunk at a time."""
        assert self.servo is not None
        model = self.model
        log = _Buffers(steps, len(sites), len(self.buttons))
        log.q_ref, log.qd_ref, log.qdd_ref = reference.sample_many(
            np.arange(steps) * model.opt.timestep
        )
        plan = self.servo.plan(log.q_ref, log.qd_ref, log.qdd_ref)
        spec = _INPUTS
        if np.any(data.qfrc_applied) or np.any(data.xfrc_applied):
            spec = mujoco.mjtState.mjSTATE_USER
        inputs = np.empty(mujoco.mj_stateSize(model, spec))
        mujoco.mj_getState(model, data, inputs, spec)
        ctrl = np.tile(inputs, (steps, 1))
        ctrl[:, self.servo.actuators] = plan.ctrl
        contacts: list[Contact] = []
        states = np.empty((steps + 1, mujoco.mj_stateSize(model, _STATE)))
        mujoco.mj_getState(model, data, states[0], _STATE)
        t0, k = data.time, 0
        with self.servo.engaged(model) as servos:
            while k < steps:
                end = self._chunk_end(k, steps, plan.stride, t0, next_stop)
                servos.use(plan, k // plan.stride)
                self._rollout.rollout(
                    [model], [data], states[None, k], ctrl[None, k:end], control_spec=spec,
                    skip_checks=True, nstep=end - k,
                    initial_warmstart=data.qacc_warmstart[None].copy(),
                    state=states[None, k + 1:end + 1], sensordata=self._no_sensors[:, :end - k],
                )
                if data.ncon:
                    contacts.extend(self._contacts(data, data.time - model.opt.timestep))
                if on_step is not None:
                    on_step(model, data)
                k = end
        self._log_states(log, states[:steps], plan, sites)
        # As plain motors again, the motors hold the torque of the last step.
        last = plan.torques(steps - 1, data.qpos[None, :N_JOINTS], data.qvel[None, :N_JOINTS],
                            self.servo.gear)[0]
        data.ctrl[self.servo.actuators] = np.clip(last, self.tracker.lower,
                                                  self.tracker.upper) / self.servo.gear
        return log.finish(self.joint_names, sites, self.buttons, contacts)

    def _chunk_end(self, k: int, steps: int, stride: int, t0: float,
                   next_stop: NextStop | None) -> int:
        """Where the chunk from step k ends: its knot's end, `CHUNK_STEPS` or the next stop."""
        end = min(steps, k + CHUNK_STEPS, (k // stride + 1) * stride)
        stop = math.inf if next_stop is None else next_stop()
        if stop < math.inf:
            reach = math.ceil((stop - t0) / self.model.opt.timestep - 1e-6)
            end = min(end, max(reach, k + 1))
        return end

    def _log_states(self, log: "_Buffers", states: np.ndarray, plan: ServoPlan,
                    sites: tuple[str, ...]) -> None:
        """The log's rows from the state before each step (time, qpos, qvel, ...)."""
        nq = self.model.nq
        log.time[:] = states[:, 0]
        log.q[:] = states[:, 1:1 + N_JOINTS]
        log.qd[:] = states[:, 1 + nq:1 + nq + N_JOINTS]
        log.travel[:] = -states[:, 1 + self._plunger_qpos]
        tau = plan.torques(0, log.q, log.qd, self.servo.gear)
        log.tau[:] = np.clip(tau, self.tracker.lower, self.tracker.upper)
        if sites:
            site_ids = [self.model.site(s).id for s in sites]
            scratch = self._scratch
            for k, row in enumerate(states):
                scratch.qpos[:] = row[1:1 + nq]
                mujoco.mj_kinematics(self.model, scratch)
                log.site_pos[k] = scratch.site_xpos[site_ids]
                log.site_ref[k] = self._site_positions(log.q_ref[k], site_ids)

    def _step(
        self,
        data: mujoco.MjData,
        k: int,
        log: "_Buffers",
        site_ids: list[int],
        contacts: list[Contact],
        on_step: StepCallback | None,
    ) -> None:
        step_time = data.time
        mujoco.mj_step(self.model, data)
        if site_ids:  # mj_step leaves the kinematics of the state it started from
            log.site_pos[k] = data.site_xpos[site_ids]
            log.site_ref[k] = self._site_positions(log.q_ref[k], site_ids)
        if data.ncon:
            contacts.extend(self._contacts(data, step_time))
        if on_step is not None:
            on_step(self.model, data)

    def _site_positions(self, q: np.ndarray, site_ids: list[int]) -> np.ndarray:
        scratch = self._scratch
        scratch.qpos[:N_JOINTS] = q
        mujoco.mj_kinematics(self.model, scratch)
        return scratch.site_xpos[site_ids]

    def _contacts(self, data: mujoco.MjData, step_time: float) -> list[Contact]:
        found = []
        for i in range(data.ncon):
            contact = data.contact[i]
            g1, g2 = int(contact.geom1), int(contact.geom2)
            if not (self._is_leo_geom[g1] or self._is_leo_geom[g2]):
                continue
            leo, other = (g1, g2) if self._is_leo_geom[g1] else (g2, g1)
            mujoco.mj_contactForce(self.model, data, i, self._force)
            found.append(
                Contact(
                    time=step_time,
                    leo_geom=self.model.geom(leo).name,
                    other_geom=self.model.geom(other).name,
                    position=contact.pos.copy(),
                    normal_force=float(self._force[0]),
                )
            )
        return found


class _Buffers:
    """Preallocated log arrays, filled one step at a time."""

    def __init__(self, steps: int, n_sites: int, n_buttons: int) -> None:
        self.time = np.zeros(steps)
        self.q_ref = np.zeros((steps, N_JOINTS))
        self.qd_ref = np.zeros((steps, N_JOINTS))
        self.qdd_ref = np.zeros((steps, N_JOINTS))
        self.q = np.zeros((steps, N_JOINTS))
        self.qd = np.zeros((steps, N_JOINTS))
        self.tau = np.zeros((steps, N_JOINTS))
        self.site_pos = np.zeros((steps, n_sites, 3))
        self.site_ref = np.zeros((steps, n_sites, 3))
        self.travel = np.zeros((steps, n_buttons))

    def record(self, k: int, data: mujoco.MjData, plunger_qpos: np.ndarray) -> None:
        """The state before step k."""
        qpos = data.qpos
        self.time[k] = data.time
        self.q[k] = qpos[:N_JOINTS]
        self.qd[k] = data.qvel[:N_JOINTS]
        self.travel[k] = -qpos[plunger_qpos]

    def finish(
        self,
        joint_names: tuple[str, ...],
        sites: tuple[str, ...],
        buttons: tuple[int, ...],
        contacts: list[Contact],
    ) -> RunLog:
        return RunLog(
            joint_names=joint_names,
            time=self.time,
            q_ref=self.q_ref,
            qd_ref=self.qd_ref,
            qdd_ref=self.qdd_ref,
            q=self.q,
            qd=self.qd,
            tau=self.tau,
            site_names=sites,
            site_pos=self.site_pos,
            site_ref=self.site_ref,
            buttons=buttons,
            plunger_travel=self.travel,
            contacts=tuple(contacts),
        )


# Poses for benchmarks and tests.

SHOWCASE_POSES: dict[str, dict[str, float]] = {
    "arms_up_head_turned": {
        "shoulder_pitch_l": 1.6, "shoulder_roll_l": 0.5, "elbow_l": 0.6,
        "shoulder_pitch_r": 1.3, "shoulder_roll_r": 0.4, "elbow_r": 0.9,
        "wrist_pitch_l": 0.2, "wrist_pitch_r": 0.2,
        "neck_yaw": 0.5, "neck_pitch": 0.15, "head_pitch": 0.05, "torso_yaw": 0.15,
        "eye_pan_l": 0.3, "eye_pan_r": 0.3, "ear_pitch_l": 0.5, "ear_pitch_r": 0.5,
        "brow_inner_l": 0.2, "brow_inner_r": 0.2, "jaw": 0.2,
        "index_flex_l": 0.1, "middle_flex_l": 1.0, "ring_flex_l": 1.1,
    },
    "lean_and_look": {
        "torso_pitch": 0.25, "torso_roll": -0.1, "neck_yaw": -0.4, "neck_roll": 0.15,
        "eye_pan_l": -0.25, "eye_pan_r": -0.25, "eye_tilt_l": -0.1, "eye_tilt_r": -0.1,
        "shoulder_pitch_l": 0.9, "elbow_l": 1.2, "shoulder_pitch_r": 0.7, "elbow_r": 1.1,
        "ear_yaw_l": 0.3, "ear_yaw_r": 0.3, "corner_raise_l": 0.25, "corner_raise_r": 0.25,
    },
}
"""Full-body poses as changes from the `home` keyframe (rad), for benchmarks and tests."""


def ready_pose(model: mujoco.MjModel) -> np.ndarray:
    """Leo's 65 joint positions in the `home` keyframe."""
    return model.key("home").qpos[:N_JOINTS].copy()


def pose(model: mujoco.MjModel, changes: dict[str, float]) -> np.ndarray:
    """The `home` pose with some joints set to the given positions (rad)."""
    q = ready_pose(model)
    for name, value in changes.items():
        q[model.joint(name).id] = value
    return q
