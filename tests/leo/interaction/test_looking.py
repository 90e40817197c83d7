"""Leo's eyes in the loop: vision ends every built-in lesson as state does, doubt shows as
Table I cues, and the scenario keys of perceptual trouble are checked."""

import json
from pathlib import Path

import jsonschema
import mujoco
import numpy as np
import pytest

from control.dynamics import Dynamics
from description import LEO_XML
from leo.interaction.looking import Looking
from leo.interaction.session import Session
from leo.interaction.teacher import TeacherBody, _quat_x_towards
from leo.perception.vision import Vision
from leo.scenarios.errors import ScenarioError
from leo.scenarios.format import builtin_names, load_scenario, parse_scenario
from leo.sim.body import Body
from leo.sim.world import World
from leo.vocabulary.buttons import ButtonSpec

SCHEMA = json.loads((Path(__file__).parents[3] / "docs" / "report.schema.json").read_text())


def _goals(report: dict) -> dict:
    return {name: (task["best_hypothesis"]["executable"], task["best_hypothesis"]["goal"])
            for name, task in report["tasks"].items()}


@pytest.mark.parametrize("name", builtin_names())
def test_every_builtin_ends_with_vision_as_with_state(name: str) -> None:
    scenario = load_scenario(name)
    state = Session(scenario).run()
    vision = Session(scenario, perception="vision").run()
    assert [t["buttons_after"] for t in vision["trials"]] == [
        t["buttons_after"] for t in state["trials"]]
    assert _goals(vision) == _goals(state)
    assert [t["goal_achieved"] for t in vision["trials"]] == [
        t["goal_achieved"] for t in state["trials"]]
    for trial in vision["trials"]:
        assert trial["vision"]["wrong"] == []  # every button believed right at the end
        assert trial["vision"]["frames"] >= 4  # the survey's two gazes, two frames each
        for reading in trial["vision"]["pointing"]:
            assert reading["seen"] == reading["meant"]
    assert "vision" not in state["trials"][0]
    jsonschema.validate(vision, SCHEMA)


def test_a_ray_between_two_buttons_makes_leo_look_between_them_glance_and_ask() -> None:
    world = World(tuple(ButtonSpec(c, "OFF") for c in ("red", "green", "blue")))
    body = Body(world, Dynamics(mujoco.MjModel.from_xml_path(str(LEO_XML))))
    lines: list[tuple[str, str]] = []

    def cue(name: str, *gestures) -> None:  # as the agent's: logged, then performed
        lines.append(("cue", name))
        body.perform(gestures)

    looking = Looking(Vision(world), body, cue, lambda text: lines.append(("note", text)),
                      lambda text: lines.append(("speech", text)))
    looking.survey()
    teacher = TeacherBody(world)
    caps = [world.data.site(f"button{i}_cap_top").xpos.copy() for i in (1, 2)]
    arm = world.model.body("teacher_arm").mocapid[0]
    middle = (caps[0] + caps[1]) / 2
    world.data.mocap_quat[arm] = _quat_x_towards(middle - world.data.mocap_pos[arm])
    mujoco.mj_kinematics(world.model, world.data)
    looking.follow_hand(1, teacher.point_at, tries=5)  # the teacher points again, exactly
    first, second = looking.pointings
    assert (first["seen"], sorted(first["unsure"])) == (None, [1, 2])
    assert (second["seen"], second["unsure"]) == (1, [])
    assert looking.vision.pointed_button() == 1
    (asked,) = [i for i, (_, text) in enumerate(lines) if text.startswith("Which one")]
    kind, question = lines[asked]
    assert kind == "speech"
    assert set(question[:-1].split(": ")[1].split(" or ")) == {"button 1 (green)",
                                                                 "button 2 (blue)"}
    assert lines[asked - 2:asked] == [("cue", "looks at object"), ("cue", "glances to teacher")]


def test_after_every_doubt_leo_takes_the_nearer_button() -> None:
    world = World(tuple(ButtonSpec(c, "OFF") for c in ("red", "green")))
    body = Body(world, Dynamics(mujoco.MjModel.from_xml_path(str(LEO_XML))))
    looking = Looking(Vision(world), body, lambda name, *gestures: body.perform(gestures),
                      lambda text: None, lambda text: None)
    looking.survey()
    caps = [world.data.site(f"button{i}_cap_top").xpos.copy() for i in (0, 1)]
    arm = world.model.body("teacher_arm").mocapid[0]

    def between(meant: int) -> None:
        middle = (caps[0] + caps[1]) / 2 + np.array([0.0, 0.002, 0.0])  # a hair nearer 0
        world.data.mocap_quat[arm] = _quat_x_towards(middle - world.data.mocap_pos[arm])
        mujoco.mj_kinematics(world.model, world.data)

    between(1)
    looking.follow_hand(1, between, tries=3)
    assert [p["seen"] for p in looking.pointings] == [None, None, None]
    assert looking.vision.pointed_button() == 0


TROUBLE = """\
name = "trouble"
[[trials]]
buttons = ["red:OFF", "green:ON", "blue:OFF"]
say = ["Press the red button"]
{keys}
"""


def test_the_keys_of_perceptual_trouble_reach_the_trial() -> None:
    keys = 'light = 0.4\nled = 0.5\npointing_error = 3\ncovers = [{ button = 2, share = 0.5 }]'
    (trial,) = parse_scenario(TROUBLE.format(keys=keys)).trials
    assert (trial.light, trial.led, trial.pointing_error) == (0.4, 0.5, 3.0)
    assert trial.covers == ((2, 0.5),)
    (plain,) = parse_scenario(TROUBLE.format(keys="")).trials
    assert (plain.light, plain.led, plain.covers, plain.pointing_error) == (1.0, 1.0, (), 0.0)


@pytest.mark.parametrize(("keys", "reason"), [
    ("light = 0", "trials[0].light: expected a number from 0.05 to 1, got 0"),
    ("led = 1.5", "trials[0].led: expected a number from 0 to 1, got 1.5"),
    ("pointing_error = 45", "trials[0].pointing_error: expected a number from 0 to 30"),
    ('pointing_error = "big"', "trials[0].pointing_error: expected a number"),
    ("covers = [{ button = 3, share = 0.5 }]", "trials[0].covers[0].button: button 3 is out of"),
    ("covers = [{ button = 1, share = 0 }]", "trials[0].covers[0].share: a cover hides more"),
    ("covers = [{ button = 1 }]", "trials[0].covers[0]"),
    ("covers = [{ button = 1, share = 0.5 }, { button = 1, share = 1 }]", "covered twice"),
])
def test_bad_trouble_is_refused_naming_the_field(keys: str, reason: str) -> None:
    with pytest.raises(ScenarioError) as error:
        parse_scenario(TROUBLE.format(keys=keys), "trouble.toml")
    assert reason in str(error.value)
