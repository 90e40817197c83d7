"""What Leo perceives: one belief per object, read off the simulation.

A belief is the learner's feature dict (``type``, ``color``, ``location``, ``state`` and, once
taught, ``label``); the metric pose is kept apart for control. The teacher's pointing is
resolved from the arm's ray in the physics state, never from a slot number.
"""

import re
from dataclasses import dataclass, field

import numpy as np

from control.runner import RunLog
from description.scene import button_of_part, button_part
from leo.sim.world import World
from leo.vocabulary.features import location_word

POINTING_CONE = np.radians(12.0)
"""Half-angle of the cone around the teacher's pointing ray that a referent must lie in."""
_FINGERTIP = re.compile(r"index_tip_[lr]_collision")


def object_id(button: int) -> str:
    """The learner's id of a button within one trial."""
    return f"button{button}"


def button_of(object_id_: str) -> int:
    """The slot index of a button's object id."""
    return int(object_id_.removeprefix("button"))


@dataclass
class Perception:
    """Leo's view of one trial's world: beliefs, poses, labels and the teacher's pointing."""

    world: World
    labels: dict[int, str] = field(default_factory=dict)

    def beliefs(self) -> dict[str, dict[str, str]]:
        """One feature dict per button, keyed by object id."""
        return {object_id(i): self.belief(i) for i in range(self.world.n_buttons)}

    def belief(self, button: int) -> dict[str, str]:
        """The features of one button, as perceived now."""
        features = {
            "type": "button",
            "color": self.world.buttons[button].color,
            "location": location_word(self.cap_top(button)[1]),
            "state": "ON" if self.world.is_on(button) else "OFF",
        }
        if button in self.labels:
            features["label"] = self.labels[button]
        return features

    def cap_top(self, button: int) -> np.ndarray:
        """World position of the top centre of a button's cap."""
        return self.world.data.site(button_part(button, "cap_top")).xpos.copy()

    def teacher_face(self) -> np.ndarray:
        """World position of the teacher's face."""
        return self.world.data.site("teacher_face").xpos.copy()

    def label(self, button: int, name: str) -> None:
        """Remember the name the teacher gave a button."""
        self.labels[button] = name

    def pointed_button(self, cone: float = POINTING_CONE) -> int | None:
        """The button nearest the teacher's pointing ray, if one lies within the cone."""
        body = self.world.data.body("teacher_arm")
        origin = body.xpos
        direction = body.xmat.reshape(3, 3)[:, 0]
        best, best_angle = None, cone
        for i in range(self.world.n_buttons):
            to_cap = self.cap_top(i) - origin
            angle = np.arccos(np.clip(direction @ to_cap / np.linalg.norm(to_cap), -1.0, 1.0))
            if angle < best_angle:
                best, best_angle = i, angle
        return best


def pressed_by_fingertip(log: RunLog) -> list[int]:
    """The buttons whose cap an index fingertip touched during a run, in order of contact."""
    buttons: list[int] = []
    for contact in log.contacts:
        cap = button_of_part(contact.other_geom, "cap")
        if cap is not None and _FINGERTIP.fullmatch(contact.leo_geom) and cap not in buttons:
            buttons.append(cap)
    return buttons
