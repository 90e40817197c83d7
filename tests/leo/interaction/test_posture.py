"""Posture with a home, in physics: after any number of requests left without feedback Leo is
upright again, and presses, points at and looks at every slot of a five-button table as
accurately as from home (the control tests' bounds)."""

import mujoco
import numpy as np
import pytest

from control import gestures as g
from control.dynamics import Dynamics
from control.ik import angle_deg
from learning import TaskLearner
from leo.interaction.agent import Agent
from leo.sim.body import Body
from leo.sim.world import World
from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.dialog import Recognizer
from leo.vocabulary.features import LOCATIONS
from leo.vocabulary.transcript import Event, Who
from leo.vocabulary.utterance import Utterance

TABLE = tuple(ButtonSpec(c, "OFF") for c in ("green", "blue", "red", "yellow", "white"))
PRESS_OFF_CENTRE_MM = 3.0
"""How far from the cap's centre a fingertip may touch it (tests/control: a press)."""
POINT_DEG = 2.0
"""How far off the index may aim (tests/control: pointing)."""
GAZE_DEG = 1.0
"""How far off the eyes may look once the gaze has settled (tests/control: gaze)."""
REQUESTS = 10


class Aim:
    """Called between chunks of physics steps: the best aim so far at one target of each
    kind (index ray, gaze, fingertip on a cap)."""

    def __init__(self) -> None:
        self.target: np.ndarray | None = None
        self.button: int | None = None
        self.point = self.gaze = self.miss_mm = self.gaze_mm = np.inf
        self.touch_mm: list[float] = []

    def aim_at(self, data: mujoco.MjData, button: int) -> None:
        self.button = button
        self.target = data.site(f"button{button}_cap_top").xpos.copy()
        self.point = self.gaze = self.miss_mm = self.gaze_mm = np.inf
        self.touch_mm = []

    def __call__(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        if self.target is None:
            return
        for tip in ("index_tip_l", "index_tip_r"):
            site = data.site(tip)
            off = self.target - site.xpos
            angle = angle_deg(site.xmat.reshape(3, 3)[:, 0], off)
            if angle < self.point:
                self.point = angle
                self.miss_mm = 1000 * np.linalg.norm(off) * np.sin(np.radians(angle))
        eyes = [(angle_deg(data.site(s).xmat.reshape(3, 3)[:, 0], self.target - data.site(s).xpos),
                 np.linalg.norm(self.target - data.site(s).xpos)) for s in ("gaze_l", "gaze_r")]
        angle, distance = max(eyes)
        if angle < self.gaze:
            self.gaze = angle
            self.gaze_mm = 1000 * distance * np.sin(np.radians(angle))
        cap = f"button{self.button}_cap"
        for contact in data.contact[: data.ncon]:
            names = {model.geom(contact.geom1).name, model.geom(contact.geom2).name}
            if cap in names and any(n.startswith("index_tip") for n in names):
                self.touch_mm.append(1000 * np.linalg.norm(contact.pos[:2] - self.target[:2]))


@pytest.fixture(scope="module")
def after_unanswered_requests():
    """show-red taught (point at the red one), then asked for ten times without feedback."""
    events: list[Event] = []
    agent = Agent(TaskLearner(), Recognizer(0.0, 0), events.append)
    aim = Aim()
    world = World(TABLE)
    agent.enter(Body(world, Dynamics(world.model), [aim]))
    for text in ("Let's learn show-red", "Point at the red button", "show-red is done"):
        agent.hear(Utterance(text))
    pitches = []
    for _ in range(REQUESTS):
        agent.hear(Utterance("Do show-red"))
        pitches.append(float(world.data.qpos[world.model.joint("torso_pitch").qposadr[0]]))
    return agent, aim, pitches, events


def test_a_lean_goes_to_one_posture_however_often(after_unanswered_requests) -> None:
    agent, _, pitches, events = after_unanswered_requests
    model = agent.body.world.model
    home = float(model.key("home").qpos[model.joint("torso_pitch").qposadr[0]])
    assert len([e for e in events if e.text == "perks ears, leans forward"]) == REQUESTS
    assert max(pitches) - min(pitches) <= np.radians(1.0)
    assert max(pitches) - home == pytest.approx(g.LEAN_ANGLE, abs=np.radians(3.0))


@pytest.mark.parametrize("slot", range(len(TABLE)))
def test_every_slot_is_pressed_pointed_at_and_looked_at(after_unanswered_requests, slot):
    agent, aim, _, events = after_unanswered_requests
    world = agent.body.world
    where = LOCATIONS[slot].replace("-", " ")
    place = "the button " + ("in the middle" if where == "middle" else f"on the {where}")
    aim.aim_at(world.data, slot)
    agent.hear(Utterance(f"Point at {place}"))
    assert g.is_upright(world.model, world.data.qpos, tolerance=np.radians(1.0))
    assert aim.point <= POINT_DEG, (
        f"slot {slot}: pointed {aim.point:.2f} deg off ({aim.miss_mm:.1f} mm)")
    assert aim.miss_mm <= 5.0
    aim.aim_at(world.data, slot)
    agent.hear(Utterance(f"Look at {place}"))
    assert aim.gaze <= GAZE_DEG, f"slot {slot}: looked {aim.gaze:.2f} deg off"
    assert aim.gaze_mm <= 10.0, f"slot {slot}: the gaze passed {aim.gaze_mm:.1f} mm off"
    aim.aim_at(world.data, slot)
    was = world.is_on(slot)
    agent.hear(Utterance(f"Press {place}"))
    assert world.is_on(slot) != was
    assert aim.touch_mm and max(aim.touch_mm) <= PRESS_OFF_CENTRE_MM, (
        f"slot {slot}: touched {max(aim.touch_mm, default=np.inf):.1f} mm off centre")
    assert not [e for e in events if e.who is Who.LEO and e.text.startswith("I cannot")]


def test_a_new_trial_starts_from_home() -> None:
    """Leo leans for feedback that never comes; the next trial's world carries that posture,
    and Leo is upright before the teacher says anything."""
    agent = Agent(TaskLearner(), Recognizer(0.0, 0), lambda event: None)
    world = World(TABLE)
    dynamics = Dynamics(world.model)
    agent.enter(Body(world, dynamics))
    for text in ("Let's learn show-red", "Point at the red button", "show-red is done",
                 "Do show-red"):
        agent.hear(Utterance(text))
    assert not g.is_upright(world.model, world.data.qpos)
    carried = World(TABLE, leo_state=world.leo())
    assert not g.is_upright(carried.model, carried.data.qpos)
    agent.enter(Body(carried, dynamics))
    torso = carried.model.joint("torso_pitch").qposadr[0]
    home = carried.model.key("home").qpos[torso]
    assert abs(carried.data.qpos[torso] - home) <= np.radians(1.0)
