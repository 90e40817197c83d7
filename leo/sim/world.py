"""The world of one trial: the scene, the buttons' latches and LEDs, and the fault model.

A button's latch is driven only by its plunger's physical depth: pressed past
``PRESS_DEPTH`` of its travel, it toggles its LED once; it re-arms only after rising above
``RELEASE_DEPTH``. A fault makes a full press fail to toggle, as the paper's buttons
occasionally did. Leo's joint state carries over from one trial's world to the next.
"""

from collections.abc import Sequence
from dataclasses import dataclass, field

import mujoco
import numpy as np

from description.joints import JOINT_NAMES
from description.scene import LAMPS, PLUNGER_TRAVEL, build_scene, button_part, lamp_materials
from leo.vocabulary.buttons import ButtonSpec

PRESS_DEPTH = 0.7
"""Share of the travel past which a press toggles the LED."""
RELEASE_DEPTH = 0.3
"""Share of the travel above which the latch re-arms."""
LEO_DOFS = len(JOINT_NAMES)


@dataclass(frozen=True)
class PressEvent:
    """One full press of a button, and whether it toggled the LED."""

    time: float
    button: int
    lit: bool
    failed: bool


class FaultModel:
    """Decides which of Leo's presses in a trial fail to toggle their button.

    Args:
        rate: Probability that any press fails.
        seed: Seed of the draws, so a trial's faults are reproducible.
        fail_presses: 1-based numbers of the trial's presses that fail whatever the draw.
    """

    def __init__(self, rate: float = 0.0, seed: int = 0, fail_presses: Sequence[int] = ()):
        self.rate = rate
        self.fail_presses = frozenset(fail_presses)
        self._rng = np.random.default_rng(seed)

    def fails(self, press_number: int) -> bool:
        """Whether the press with this 1-based number in the trial fails."""
        draw = self._rng.random()
        return press_number in self.fail_presses or draw < self.rate


@dataclass
class LeoState:
    """Leo's joint positions and velocities and the sim clock, carried to the next trial."""

    qpos: np.ndarray
    qvel: np.ndarray
    time: float


@dataclass
class _Latch:
    on: bool
    armed: bool = True


@dataclass(frozen=True)
class Viewing:
    """How the scene looks, for perceptual trouble: the light, the LEDs, covered buttons.

    Args:
        light: The room's light as a share of the normal (the headlight and the key light).
        led: A lit LED's brightness as a share of the normal; at 0 a lit button looks unlit.
        covers: Slot -> the share of its cap a screen in front of it hides from Leo's eye.
    """

    light: float = 1.0
    led: float = 1.0
    covers: tuple[tuple[int, float], ...] = ()


@dataclass
class World:
    """The simulated scene of one trial and its buttons' latches.

    Call :meth:`on_step` after every chunk of physics steps (the control runner does so, at
    least every 32 ms of sim: a press holds its plunger down for about 370 ms).
    """

    buttons: tuple[ButtonSpec, ...]
    faults: FaultModel = field(default_factory=FaultModel)
    leo_state: LeoState | None = None
    viewing: Viewing = field(default_factory=Viewing)

    def __post_init__(self) -> None:
        self.model = build_scene([b.color for b in self.buttons], dict(self.viewing.covers))
        self.data = mujoco.MjData(self.model)
        mujoco.mj_resetDataKeyframe(self.model, self.data, self.model.key("home").id)
        if self.leo_state is not None:
            self.data.qpos[:LEO_DOFS] = self.leo_state.qpos
            self.data.qvel[:LEO_DOFS] = self.leo_state.qvel
            self.data.time = self.leo_state.time
        mujoco.mj_forward(self.model, self.data)
        self._plunger_qpos = np.array(
            [self.model.joint(button_part(i, "plunger")).qposadr[0]
             for i in range(len(self.buttons))]
        )
        self._lamps = [self._lamp_geoms(i) for i in range(len(self.buttons))]
        self._light(self.viewing)
        self._latches = [_Latch(on=b.on) for b in self.buttons]
        self._all_armed = True
        self.presses: list[PressEvent] = []
        for i in range(len(self.buttons)):
            self._show(i)

    @property
    def n_buttons(self) -> int:
        return len(self.buttons)

    def depth(self, button: int) -> float:
        """How far the plunger is down, as a share of its travel (0 up, 1 fully down)."""
        return float(-self.data.qpos[self._plunger_qpos[button]] / PLUNGER_TRAVEL)

    def is_on(self, button: int) -> bool:
        """The latch's state: whether the button's LED is lit."""
        return self._latches[button].on

    def on_step(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Advance every latch from its plunger's depth after a chunk of physics steps."""
        depths = -data.qpos[self._plunger_qpos] / PLUNGER_TRAVEL
        if self._all_armed and depths.max() <= PRESS_DEPTH:
            return  # no plunger is down: the common case, one array test per step
        for i, latch in enumerate(self._latches):
            depth = float(depths[i])
            if latch.armed and depth > PRESS_DEPTH:
                latch.armed = False
                failed = self.faults.fails(len(self.presses) + 1)
                if not failed:
                    latch.on = not latch.on
                    self._show(i)
                self.presses.append(PressEvent(data.time, i, latch.on, failed))
            elif not latch.armed and depth < RELEASE_DEPTH:
                latch.armed = True
        self._all_armed = all(latch.armed for latch in self._latches)

    def leo(self) -> LeoState:
        """Leo's joint state now, to carry into the next trial's world."""
        data = self.data
        return LeoState(data.qpos[:LEO_DOFS].copy(), data.qvel[:LEO_DOFS].copy(), data.time)

    def _lamp_geoms(self, button: int) -> list[tuple[int, int, int]]:
        """(geom, OFF material, ON material) of each of a button's lamps (LED ring, cap)."""
        material = mujoco.mjtObj.mjOBJ_MATERIAL
        lamps = []
        for lamp in LAMPS:
            off, on = (mujoco.mj_name2id(self.model, material, name)
                       for name in lamp_materials(button, lamp))
            lamps.append((self.model.geom(button_part(button, lamp)).id, off, on))
        return lamps

    def _light(self, viewing: Viewing) -> None:
        """Dim the room's lights and the LEDs' lit materials as ``viewing`` asks."""
        if viewing.light != 1.0:
            headlight = self.model.vis.headlight
            headlight.ambient = np.asarray(headlight.ambient) * viewing.light
            headlight.diffuse = np.asarray(headlight.diffuse) * viewing.light
            self.model.light_diffuse *= viewing.light
            self.model.light_specular *= viewing.light
            self.model.light_ambient *= viewing.light
        if viewing.led != 1.0:
            for lamps in self._lamps:
                for _, off, on in lamps:
                    rgba = self.model.mat_rgba
                    rgba[on] = rgba[off] + viewing.led * (rgba[on] - rgba[off])
                    self.model.mat_emission[on] *= viewing.led

    def _show(self, button: int) -> None:
        on = self._latches[button].on
        for geom, off_material, on_material in self._lamps[button]:
            self.model.geom_matid[geom] = on_material if on else off_material
