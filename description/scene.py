"""Compose a trial's scene: Leo, the table, the teacher and N push buttons.

Buttons stand in slots from Leo's left (+y) to its right (-y), evenly spaced and centred on
Leo's midline, at a fixed distance in front of Leo on the table top.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

from description import DESCRIPTION_DIR, SCENE_XML

if TYPE_CHECKING:  # imported where a scene is built, so that the constants load at once
    import mujoco
    import numpy as np

BUTTON_XML = DESCRIPTION_DIR / "button.xml"

MIN_BUTTONS = 2
MAX_BUTTONS = 5
BUTTON_COUNTS = range(MIN_BUTTONS, MAX_BUTTONS + 1)
"""How many buttons a scene holds: the one range every check of a table's size tests against
(the scene, scenario files, the command line, the live session)."""
SLOT_SPACING = 0.08
"""Distance between neighbouring slots (m)."""
SLOT_X = 0.2
"""Distance of the slot row in front of Leo's base (m)."""
TABLE_TOP_Z = 0.66
"""Height of the table surface (m)."""
CAP_TOP_HEIGHT = 0.034
"""Height of a resting cap's top face above the table (button.xml) (m)."""
CAP_RADIUS = 0.017
"""Radius of a button's cap (button.xml) (m)."""
PLUNGER_TRAVEL = 0.01
"""Full travel of a button's cap (m)."""
COVER_EYE = (0.12, 0.89)
"""Nominal (x, z) of Leo's eye while it looks over the table, which a cover's height is for
(seen from the side, past the screen's end, more of the cap shows)."""
COVER_GAP = 0.035
"""How far in front of a button's centre (towards Leo) a cover stands (m)."""

COLORS: dict[str, tuple[float, float, float]] = {
    "red": (0.85, 0.12, 0.1),
    "green": (0.1, 0.7, 0.2),
    "blue": (0.12, 0.3, 0.9),
    "yellow": (0.95, 0.82, 0.1),
    "white": (0.92, 0.92, 0.9),
    "orange": (0.95, 0.5, 0.08),
    "purple": (0.55, 0.2, 0.75),
}
"""Cap colours (RGB) by name; a lit button's cap and LED ring glow in a brighter tint of it."""
LAMPS = ("led", "cap")
"""The geoms of a button that change material when it is ON (the LED ring and the cap)."""


class SceneError(ValueError):
    """A scene cannot be built from the buttons asked for."""


@dataclass(frozen=True)
class ButtonSlot:
    """Where a button stands and what it looks like."""

    index: int
    color: str
    position: tuple[float, float, float]

    @property
    def prefix(self) -> str:
        """Name prefix of the button's bodies, joints, geoms and sites."""
        return button_part(self.index, "")


_BUTTON_PART = re.compile(r"button(\d+)_(\w+)")


def button_part(index: int, part: str) -> str:
    """The scene's name of part ``part`` of the button in slot ``index``, e.g. ``button2_cap``:
    the one place the naming scheme of attached buttons is spelled (``part=""``: the prefix)."""
    return f"button{index}_{part}"


def button_of_part(name: str, part: str | None = None) -> int | None:
    """The slot of the button whose part ``part`` (None: any part) is named ``name``, or None
    when ``name`` is no such part: :func:`button_part` read back."""
    found = _BUTTON_PART.fullmatch(name)
    if found is None or (part is not None and found[2] != part):
        return None
    return int(found[1])


def slot_positions(n: int) -> np.ndarray:
    """Positions (n, 3) of the housings' bottoms for n buttons, Leo's left first."""
    import numpy as np

    _check_count(n)
    y = (np.arange(n) - (n - 1) / 2.0) * -SLOT_SPACING
    return np.column_stack([np.full(n, SLOT_X), y, np.full(n, TABLE_TOP_Z)])


def button_slots(colors: Sequence[str]) -> list[ButtonSlot]:
    """The slots for buttons of the given colours, Leo's left first."""
    for i, color in enumerate(colors):
        if color not in COLORS:
            known = ", ".join(sorted(COLORS))
            raise SceneError(f"button {i}: unknown colour {color!r} (known: {known})")
    positions = slot_positions(len(colors))
    return [
        ButtonSlot(i, color, tuple(float(v) for v in p))
        for i, (color, p) in enumerate(zip(colors, positions, strict=True))
    ]


def build_spec(colors: Sequence[str], covers: Mapping[int, float] | None = None) -> mujoco.MjSpec:
    """The scene's MjSpec with one button per colour, Leo's left first.

    ``covers`` maps a slot to the share of its cap (0..1, from Leo's side) that a cardboard
    screen standing in front of it hides from Leo's eye: a visual-only prop for perceptual
    trouble, which nothing collides with.
    """
    import mujoco

    spec = mujoco.MjSpec.from_file(str(SCENE_XML))
    slots = button_slots(colors)
    for slot in slots:
        _attach_button(spec, slot)
    for index, share in (covers or {}).items():
        if not (0 <= index < len(slots) and 0.0 < share <= 1.0):
            raise SceneError(f"cover of button {index}: a slot 0..{len(slots) - 1} and a "
                             f"share in (0, 1], got {share!r}")
        _add_cover(spec, slots[index], share)
    _pad_keyframes(spec)
    return spec


def build_scene(colors: Sequence[str], covers: Mapping[int, float] | None = None) -> mujoco.MjModel:
    """The compiled scene with one button per colour, Leo's left first (and covers)."""
    return build_spec(colors, covers).compile()


def cover_height(share: float) -> float:
    """How tall a screen in front of a button must be to hide ``share`` of its cap (m).

    The line from Leo's eye (``COVER_EYE``) over the screen's top grazes the cap top at
    ``share`` of its diameter from its near edge."""
    eye_x, eye_z = COVER_EYE
    cap_z = TABLE_TOP_Z + CAP_TOP_HEIGHT
    grazed = SLOT_X - CAP_RADIUS + 2 * CAP_RADIUS * share
    screen = SLOT_X - COVER_GAP
    return cap_z + (eye_z - cap_z) * (grazed - screen) / (grazed - eye_x) - TABLE_TOP_Z


def _add_cover(spec: mujoco.MjSpec, slot: ButtonSlot, share: float) -> None:
    import mujoco

    height = cover_height(share)
    x, y, _ = slot.position
    spec.worldbody.add_geom(
        name=button_part(slot.index, "cover"), type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[0.003, 0.04, height / 2], pos=[x - COVER_GAP, y, TABLE_TOP_Z + height / 2],
        rgba=[0.62, 0.6, 0.58, 1.0], contype=0, conaffinity=0, group=1,
    )


def _check_count(n: int) -> None:
    if n not in BUTTON_COUNTS:
        raise SceneError(f"a scene holds {MIN_BUTTONS} to {MAX_BUTTONS} buttons, not {n}")


def lamp_materials(slot_index: int, lamp: str) -> tuple[str, str]:
    """Names of the OFF and ON materials of one of a slot's ``LAMPS`` (e.g. its cap)."""
    return button_part(slot_index, f"{lamp}_off"), button_part(slot_index, f"{lamp}_on")


def _attach_button(spec: mujoco.MjSpec, slot: ButtonSlot) -> None:
    import mujoco

    button = mujoco.MjSpec.from_file(str(BUTTON_XML))
    rgb = COLORS[slot.color]
    dim = [0.5 * c for c in rgb]
    button.add_material(name="cap_off", rgba=[*dim, 1.0], specular=0.3)
    button.add_material(name="cap_on", rgba=[*rgb, 1.0], emission=1.0, specular=0.0)
    button.add_material(name="led_on", rgba=[*rgb, 1.0], emission=1.0, specular=0.0)
    button.geom("cap").material = "cap_off"
    frame = spec.worldbody.add_frame(pos=list(slot.position))
    frame.attach_body(button.body("button"), slot.prefix, "")


def _pad_keyframes(spec: mujoco.MjSpec) -> None:
    """Extend Leo's keyframes with the buttons' rest positions (zero plunger travel)."""
    import mujoco

    nq_leo = sum(1 for j in spec.joints if j.type == mujoco.mjtJoint.mjJNT_HINGE)
    n_buttons = len(spec.joints) - nq_leo
    for key in spec.keys:
        if len(key.qpos) == nq_leo:
            key.qpos = [*key.qpos, *([0.0] * n_buttons)]
