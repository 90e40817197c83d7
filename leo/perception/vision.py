"""Leo's vision as its perception: beliefs and the teacher's pointing from its eye camera.

The same interface as :class:`leo.sim.perception.Perception`, the learner's
``{object id: {feature: value}}`` included, but everything it believes comes from frames of
``leo_eye`` that Leo takes when it looks (:meth:`Vision.observe`, :meth:`Vision.read_pointing`),
merged by location in a :class:`~leo.perception.beliefs.BeliefStore`. A belief is named after
the table slot it stands in (the nearest slot within ``SLOT_RADIUS``), so that the object ids
the learner gets and the buttons Leo's hand reaches are the same ones. The teacher's face is
still found from the scene (Leo's gaze needs it before any frame).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import mujoco
import numpy as np

from description.scene import slot_positions
from leo.perception.beliefs import Belief, BeliefStore
from leo.perception.camera import EyeCamera, Frame
from leo.perception.percepts import button_percepts, light_gain
from leo.perception.pointing import Pointed, Ray, arm_ray, referent
from leo.perception.segment import to_lab
from leo.sim.perception import object_id
from leo.sim.world import World

SLOT_RADIUS = 0.04
"""How near a slot a belief must stand to be named after it (m; slots are 8 cm apart)."""
SURVEY = ((0.2, 0.08), (0.2, -0.08))
"""Where on the table Leo looks to take in the buttons, Leo's left half then its right (m)."""
WATCH = (0.65, -0.05, 0.93)
"""Where Leo looks to follow the teacher's hand when the teacher raises an arm (m): above the
table's far half, in front of the teacher."""
HAND_MARGIN = 0.006
"""How far around the bounding sphere of each of its hands' geoms Leo takes a pixel for its own
hand (m)."""
HANDS = ("wrist_pitch_l_link", "wrist_pitch_r_link")
"""The bodies whose subtrees are Leo's hands."""


def _hand_geoms(model: mujoco.MjModel) -> np.ndarray:
    """The ids of the visible geoms of Leo's hands."""
    roots = {model.body(name).id for name in HANDS}
    found = []
    for geom in range(model.ngeom):
        body = int(model.geom_bodyid[geom])
        while body and body not in roots:
            body = int(model.body_parentid[body])
        if body and model.geom_rgba[geom, 3] > 0 and model.geom_contype[geom] == 0:
            found.append(geom)
    return np.array(found, dtype=int)


@dataclass
class PointingRead:
    """One reading of the teacher's pointing: the ray seen, and what it refers to."""

    time: float
    ray: Ray | None
    referent: Pointed


@dataclass
class Vision:
    """Leo's perception through its eye camera, for one trial's world."""

    world: World
    labels: dict[int, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.camera = EyeCamera(self.world.model)
        self.store = BeliefStore()
        self.pointing: PointingRead | None = None
        self._slots = slot_positions(self.world.n_buttons)[:, :2]
        self._hands = _hand_geoms(self.world.model)

    # -- looking -----------------------------------------------------------------------

    def _see(self) -> tuple[Frame, np.ndarray, float]:
        frame = self.camera.capture(self.world.data)
        points = frame.world_points()
        return frame, points, light_gain(frame, points)

    def observe(self) -> int:
        """Take one frame and merge its button percepts; returns how many it saw."""
        frame, points, gain = self._see()
        lab = to_lab(frame.rgb)
        radii = self.world.model.geom_rbound[self._hands] + HAND_MARGIN
        hands = (self.world.data.geom_xpos[self._hands], radii)
        percepts = button_percepts(frame, lab, points, gain, hands)
        self.store.merge(percepts, frame.time)
        return len(percepts)

    def read_pointing(self) -> PointingRead:
        """Take one frame of the teacher's hand and resolve its pointing among the beliefs."""
        frame, points, gain = self._see()
        ray = arm_ray(frame, points, gain)
        positions = {slot: b.position for slot, b in self._slotted().items()}
        found = referent(ray, positions) if ray is not None else Pointed(None)
        self.pointing = PointingRead(frame.time, ray, found)
        return self.pointing

    def settle(self, button: int) -> None:
        """Take the pointing to mean ``button`` after all (the nearer of a doubt)."""
        assert self.pointing is not None, "read_pointing() first"
        self.pointing.referent = Pointed(button, (), self.pointing.referent.angles)

    def arm_rests(self) -> None:
        """The teacher's arm is down again: its last pointing no longer holds."""
        self.pointing = None

    # -- the perception interface --------------------------------------------------------

    def beliefs(self) -> dict[str, dict[str, str]]:
        """One feature dict per believed button, keyed by the object id of its slot."""
        return {object_id(slot): self._features(slot, b)
                for slot, b in sorted(self._slotted().items())}

    def belief(self, button: int) -> dict[str, str]:
        return self._features(button, self._slotted()[button])

    def certainty(self, button: int) -> float:
        """How sure Leo is of a believed button now (1: seen just now)."""
        return self._slotted()[button].certainty(float(self.world.data.time))

    def cap_top(self, button: int) -> np.ndarray:
        """Where Leo believes a button's cap top is (the world's, if it believes in none)."""
        slotted = self._slotted()
        if button in slotted:
            return slotted[button].position.copy()
        return self.world.data.site(f"button{button}_cap_top").xpos.copy()

    def teacher_face(self) -> np.ndarray:
        return self.world.data.site("teacher_face").xpos.copy()

    def label(self, button: int, name: str) -> None:
        self.labels[button] = name

    def pointed_button(self) -> int | None:
        """The button the teacher's pointing was last read to refer to, while it lasts."""
        return self.pointing.referent.target if self.pointing is not None else None

    def close(self) -> None:
        self.camera.close()

    # -- helpers -----------------------------------------------------------------------

    def _slotted(self) -> dict[int, Belief]:
        """The confirmed beliefs by the slot they stand in (the most seen one, if two do)."""
        found: dict[int, Belief] = {}
        for belief in self.store.beliefs:
            distance = np.linalg.norm(self._slots - belief.position[:2], axis=1)
            slot = int(np.argmin(distance))
            if distance[slot] <= SLOT_RADIUS and (
                    slot not in found or belief.frames > found[slot].frames):
                found[slot] = belief
        return found

    def _features(self, slot: int, belief: Belief) -> dict[str, str]:
        features = {"type": "button", "color": belief.color, "location": belief.location,
                    "state": belief.state}
        if slot in self.labels:
            features["label"] = self.labels[slot]
        return features
