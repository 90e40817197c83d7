"""Perception: beliefs read off the world, location words, labels, and pointing by ray."""

from dataclasses import fields

import numpy as np
import pytest

from control.runner import Contact, RunLog
from leo.interaction.teacher import TeacherBody
from leo.sim.perception import Perception, location_word, pressed_by_fingertip
from leo.sim.world import World
from leo.vocabulary.buttons import ButtonSpec

FIVE = tuple(ButtonSpec(c, s) for c, s in [("red", "OFF"), ("green", "ON"), ("blue", "OFF"),
                                           ("red", "ON"), ("yellow", "OFF")])


@pytest.fixture(scope="module")
def world() -> World:
    return World(FIVE)


def test_beliefs_carry_the_features_the_learner_needs(world: World) -> None:
    beliefs = Perception(world).beliefs()
    assert list(beliefs) == [f"button{i}" for i in range(5)]
    assert beliefs["button0"] == {"type": "button", "color": "red", "location": "far-left",
                                  "state": "OFF"}
    assert [b["location"] for b in beliefs.values()] == [
        "far-left", "left", "middle", "right", "far-right"]
    assert [b["state"] for b in beliefs.values()] == ["OFF", "ON", "OFF", "ON", "OFF"]


@pytest.mark.parametrize(("n", "words"), [
    (2, ["left", "right"]),
    (3, ["left", "middle", "right"]),
    (4, ["far-left", "left", "right", "far-right"]),
])
def test_location_words_by_layout(n: int, words: list[str]) -> None:
    perception = Perception(World(FIVE[:n]))
    assert [b["location"] for b in perception.beliefs().values()] == words


def test_location_word_thresholds() -> None:
    assert location_word(0.0) == "middle"
    assert location_word(0.05) == "left" and location_word(-0.05) == "right"
    assert location_word(0.15) == "far-left" and location_word(-0.15) == "far-right"


def test_a_label_becomes_a_feature(world: World) -> None:
    perception = Perception(world)
    perception.label(3, "A")
    assert perception.belief(3)["label"] == "A"
    assert "label" not in perception.belief(2)


@pytest.mark.parametrize("slot", range(5))
def test_pointing_is_resolved_from_the_arm_ray(world: World, slot: int) -> None:
    teacher = TeacherBody(world)
    teacher.point_at(slot)
    assert Perception(world).pointed_button() == slot
    teacher.rest()
    assert Perception(world).pointed_button() is None


def test_the_fingertips_contact_names_the_pressed_button() -> None:
    contacts = (
        Contact(1.0, "index_tip_r_collision", "button2_cap", np.zeros(3), 3.0),
        Contact(1.1, "palm_r_collision", "button1_cap", np.zeros(3), 1.0),
        Contact(1.2, "index_tip_r_collision", "button2_cap", np.zeros(3), 3.5),
        Contact(1.3, "index_tip_l_collision", "table_top", np.zeros(3), 1.0),
    )
    log = RunLog(**{f.name: None for f in fields(RunLog)} | {"contacts": contacts})
    assert pressed_by_fingertip(log) == [2]
