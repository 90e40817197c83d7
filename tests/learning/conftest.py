"""Button worlds and a tiny button simulator for the learning tests."""

from __future__ import annotations

from collections.abc import Callable, Iterable

import pytest

from learning import Action, Execution

SLOTS = {1: ["middle"], 2: ["left", "right"], 3: ["left", "middle", "right"]}

World = dict[str, dict[str, str]]


def make_buttons(*specs: str, prefix: str = "button") -> World:
    """Buttons from "color:STATE" specs, slots from the left; ids ``{prefix}{slot}``."""
    world = {}
    for slot, spec in enumerate(specs):
        color, state = spec.split(":")
        location = SLOTS[len(specs)][slot]
        world[f"{prefix}{slot}"] = {
            "type": "button", "color": color, "location": location, "state": state,
        }
    return world


def press_button(world: World, object_id: str, lit: bool = True) -> World:
    """The world after pressing a button: its LED toggles, unless the press fails."""
    after = {k: dict(v) for k, v in world.items()}
    if lit:
        after[object_id]["state"] = "OFF" if after[object_id]["state"] == "ON" else "ON"
    return after


def run_to_end(
    execution: Execution, world: World, fail: Iterable[int] = ()
) -> tuple[World, list[Action]]:
    """Carry out every request; presses numbered in ``fail`` (0-based) do not light."""
    fail, presses, actions = set(fail), 0, []
    while (action := execution.next(world)) is not None:
        actions.append(action)
        if action.name == "press":
            world = press_button(world, action.target, presses not in fail)
            presses += 1
    return world, actions


@pytest.fixture
def buttons() -> Callable[..., World]:
    return make_buttons


@pytest.fixture
def press() -> Callable[..., World]:
    return press_button


@pytest.fixture
def run() -> Callable[..., tuple[World, list[Action]]]:
    return run_to_end


def teach_presses(learner, name: str, world: World, targets: Iterable[str]) -> tuple[dict, World]:
    """"Let's learn name", "Press ..." for each target, "name is done"; the summary and world."""
    learner.begin(name, world)
    for target in targets:
        after = press_button(world, target)
        learner.record_action(Action("press", target), world, after)
        world = after
    return learner.end(world), world


@pytest.fixture
def teach() -> Callable[..., tuple[dict, World]]:
    return teach_presses
