"""Generated lessons: seeded teaching scenarios of a goal family, with the goal's ground truth.

A family names a kind of goal (every button ON or OFF, only one colour ON, a labelled button
ON, a two-level task made of learned sub-tasks, a just-do-it point); :func:`generate` draws one
lesson of it from a seed: the :class:`Truth` (what the teacher means), a scripted
:class:`~leo.scenarios.format.Scenario` that teaches it (demonstrations in varied layouts of
2-5 buttons with random colours and states, then "Do X" in a new one), and the layout sampler
a simulated teacher draws further layouts from. :func:`scenario_toml` writes a scenario in the
stable TOML format, so a generated lesson can be replayed with ``leo teach``.
"""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from description.scene import slot_positions
from leo.errors import LeoError
from leo.scenarios.scenario import Scenario, Trial
from leo.vocabulary.buttons import MAX_BUTTONS, MIN_BUTTONS, ButtonSpec
from leo.vocabulary.features import location_word
from leo.vocabulary.goal import GoalSpec
from leo.vocabulary.utterance import Utterance

PALETTE: tuple[str, ...] = ("red", "green", "blue", "yellow", "white")
"""The colours generated layouts use (a subset of the scene's, so duplicates come up often)."""
LABELS: tuple[str, ...] = ("A", "B", "C")
"""The labels a labelled-button lesson may teach."""
_TRIES = 10_000
"""Layouts drawn before a family's constraints are declared unsatisfiable (a bug, not bad luck)."""


class GeneratorError(LeoError):
    """A lesson cannot be generated: an unknown family, or constraints no layout meets."""


@dataclass(frozen=True)
class Layout:
    """A table for one trial: the buttons (slots from Leo's left) and the labels to teach."""

    buttons: tuple[ButtonSpec, ...]
    labels: Mapping[int, str] = field(default_factory=dict)

    def beliefs(self) -> list[dict[str, str]]:
        """The feature dicts perception will give for this table (labels once taught)."""
        words = [location_word(float(p[1])) for p in slot_positions(len(self.buttons))]
        found = []
        for slot, (button, word) in enumerate(zip(self.buttons, words, strict=True)):
            belief = {"type": "button", "color": button.color, "location": word,
                      "state": button.state}
            if slot in self.labels:
                belief["label"] = self.labels[slot]
            found.append(belief)
        return found


@dataclass(frozen=True)
class Truth:
    """What the teacher means by a task: its ground truth.

    Exactly one of: ``goal`` (every object matching ``goal.where`` ends in ``goal.state``),
    ``point`` (a just-do-it task: Leo points at the object matching these features), or
    ``steps`` (a two-level task: its sub-tasks, done in order).
    """

    task: str
    goal: GoalSpec | None = None
    point: Mapping[str, str] | None = None
    steps: tuple[Truth, ...] = ()

    @property
    def where(self) -> Mapping[str, str]:
        """The features the task is about (the target's, for a point; none for two levels)."""
        if self.goal is not None:
            return self.goal.where
        return self.point or {}

    def expected(self, beliefs: Sequence[Mapping[str, str]]) -> list[str]:
        """The state each object should end in once the task is done from ``beliefs``."""
        states = [belief["state"] for belief in beliefs]
        for step in self.steps or (self,):
            if step.goal is not None:
                states = [
                    step.goal.state if step.goal.matches(belief) else state
                    for belief, state in zip(beliefs, states, strict=True)
                ]
        return states

    def remaining(self, beliefs: Sequence[Mapping[str, str]]) -> list[int]:
        """Slots whose state is not yet the one the task leaves them in."""
        expected = self.expected(beliefs)
        return [i for i, belief in enumerate(beliefs) if belief["state"] != expected[i]]

    def targets(self, beliefs: Sequence[Mapping[str, str]]) -> list[int]:
        """Slots of the objects the task is about."""
        return [i for i, belief in enumerate(beliefs)
                if all(belief.get(k) == v for k, v in self.where.items())]

    def achieved(self, beliefs: Sequence[Mapping[str, str]], pointed: Sequence[int] = ()) -> bool:
        """Whether the task is done in ``beliefs`` (for a point: whether Leo pointed at it)."""
        if self.point is not None:
            targets = self.targets(beliefs)
            return bool(pointed) and set(pointed) <= set(targets)
        return not self.remaining(beliefs)

    def useful(self, layout: Layout) -> bool:
        """Whether a table teaches or tests this task: something to do for it (for each of its
        steps in turn), and a distractor for each feature besides the type that the task (or a
        step of it) selects by."""
        beliefs = layout.beliefs()
        if self.point is not None:
            return len(self.targets(beliefs)) == 1
        if not self.remaining(beliefs):
            return False
        for step in self.steps or (self,):
            selective = set(step.where) - {"type"}
            if selective and not 0 < len(step.targets(beliefs)) < len(beliefs):
                return False
            if not step.remaining(beliefs):
                return False  # each step has something to do, in turn
            beliefs = [{**b, "state": state} for b, state in zip(beliefs, step.expected(beliefs),
                                                                   strict=True)]
        return True

    def labels(self) -> set[str]:
        """The labels the task refers to (they must be taught in every trial)."""
        found = {self.where["label"]} if "label" in self.where else set()
        for step in self.steps:
            found |= step.labels()
        return found


@dataclass(frozen=True)
class Lesson:
    """A generated lesson: its family, seed, ground truth and scripted scenario."""

    family: str
    seed: int
    truth: Truth
    scenario: Scenario

    @property
    def name(self) -> str:
        return self.scenario.name

    def layout(self, rng: random.Random, truth: Truth | None = None) -> Layout:
        """A new table that teaches or tests ``truth`` (default: the lesson's task)."""
        return draw_layout(rng, truth or self.truth)


def draw_layout(rng: random.Random, truth: Truth) -> Layout:
    """A random table of 2-5 buttons (colours from :data:`PALETTE`, random states) on which
    ``truth`` has something to do; labels placed where the task needs them."""
    for _ in range(_TRIES):
        n = rng.randint(MIN_BUTTONS, MAX_BUTTONS)
        buttons = tuple(ButtonSpec(rng.choice(PALETTE), rng.choice(("ON", "OFF")))
                        for _ in range(n))
        slots = rng.sample(range(n), k=min(n, len(truth.labels())))
        layout = Layout(buttons, dict(zip(slots, sorted(truth.labels()), strict=False)))
        if truth.useful(layout):
            return layout
    raise GeneratorError(f"{truth.task}: no table of {MIN_BUTTONS}-{MAX_BUTTONS} buttons "
                         f"satisfies the task's constraints")


# -- the families ---------------------------------------------------------------------------


def _all_state(rng: random.Random, state: str) -> Truth:
    return Truth(f"buttons-{state.lower()}", GoalSpec({"type": "button"}, state))


def _all_on(rng: random.Random) -> Truth:
    return _all_state(rng, "ON")


def _all_off(rng: random.Random) -> Truth:
    return _all_state(rng, "OFF")


def _color_on(rng: random.Random) -> Truth:
    color = rng.choice(PALETTE)
    return Truth(f"{color}s-on", GoalSpec({"color": color}, "ON"))


def _label_on(rng: random.Random) -> Truth:
    label = rng.choice(LABELS)
    return Truth(f"{label.lower()}-on", GoalSpec({"label": label}, "ON"))


def _two_level(rng: random.Random) -> Truth:
    color = rng.choice(PALETTE)
    steps = (_all_on(rng), Truth(f"{color}s-off", GoalSpec({"color": color}, "OFF")))
    return Truth(f"on-but-{color}", steps=steps)


def _just_do_it(rng: random.Random) -> Truth:
    color = rng.choice(PALETTE)
    return Truth(f"show-{color}", point={"color": color})


FAMILIES = {
    "all-on": _all_on,
    "all-off": _all_off,
    "color-on": _color_on,
    "label-on": _label_on,
    "two-level": _two_level,
    "just-do-it": _just_do_it,
}
"""The goal families by name: each draws a task's ground truth from a random generator."""


def generate(family: str, seed: int) -> Lesson:
    """The lesson of ``family`` drawn from ``seed`` (the same seed gives the same lesson)."""
    if family not in FAMILIES:
        raise GeneratorError(f"unknown lesson family {family!r} (known: {', '.join(FAMILIES)})")
    rng = random.Random(f"{family}:{seed}")
    truth = FAMILIES[family](rng)
    return Lesson(family, seed, truth, lesson_scenario(family, seed, truth, rng))


# -- the scripted lesson --------------------------------------------------------------------


def lesson_scenario(family: str, seed: int, truth: Truth, rng: random.Random) -> Scenario:
    """The scripted lesson: each sub-task demonstrated twice, then the task demonstrated
    twice (a two-level task once, from its sub-tasks) and asked for in a new table."""
    trials: list[Trial] = []
    for step in truth.steps:
        for _ in range(2):
            trials.append(demonstration(step, draw_layout(rng, step), len(trials) + 1))
    for _ in range(1 if truth.steps else 2):
        trials.append(demonstration(truth, draw_layout(rng, truth), len(trials) + 1))
    trials.append(request(truth, draw_layout(rng, truth), len(trials) + 1))
    goals = {node.task: node.goal for node in (*truth.steps, truth) if node.goal is not None}
    return Scenario(
        name=f"{family}-{seed}",
        description=f"generated {family} lesson (seed {seed}): {truth.task}",
        seed=seed,
        goals=goals,
        trials=tuple(trials),
        source=f"<generated {family} {seed}>",
    )


def labelling(layout: Layout) -> list[Utterance]:
    """ "This is button A", pointing at it, for every label of the table."""
    return [Utterance(f"This is button {label}", point=slot)
            for slot, label in sorted(layout.labels.items())]


def demonstration_steps(truth: Truth, layout: Layout,
                        order: Sequence[int] | None = None) -> list[Utterance]:
    """What the teacher says to lead Leo through ``truth`` on ``layout`` (no framing):
    "Do <sub-task>" for each step of a two-level task, else one command per object to change
    (or to point at), naming its colour when that is unique, else pointing at it."""
    if truth.steps:
        return [Utterance(f"Do {step.task}") for step in truth.steps]
    beliefs = layout.beliefs()
    slots = truth.targets(beliefs) if truth.point is not None else truth.remaining(beliefs)
    verb = "Point at" if truth.point is not None else "Press"
    return [command(verb, layout, slot) for slot in (order or slots)]


def command(verb: str, layout: Layout, slot: int) -> Utterance:
    """ "Press the red button", or "Press this" pointing at the slot if the colour repeats."""
    color = layout.buttons[slot].color
    if sum(button.color == color for button in layout.buttons) == 1:
        return Utterance(f"{verb} the {color} button")
    return Utterance(f"{verb} this", point=slot)


def demonstration(truth: Truth, layout: Layout, index: int) -> Trial:
    """A trial that teaches ``truth`` on ``layout``: "Let's learn X", the steps, "X is done"."""
    say = [*labelling(layout), Utterance(f"Let's learn {truth.task}"),
           *demonstration_steps(truth, layout), Utterance(f"{truth.task} is done")]
    return Trial(index=index, buttons=layout.buttons, say=tuple(say))


def request(truth: Truth, layout: Layout, index: int) -> Trial:
    """A trial that asks for ``truth`` on ``layout`` ("Do X"), judged by the automatic
    teacher where the scenario format can state the goal."""
    say = (*labelling(layout), Utterance(f"Do {truth.task}"))
    feedback = "auto" if truth.goal is not None else None
    return Trial(index=index, buttons=layout.buttons, say=say, feedback=feedback)


# -- writing TOML ---------------------------------------------------------------------------


def scenario_toml(scenario: Scenario) -> str:
    """A scenario in the stable TOML format (``parse_scenario`` reads it back equal)."""
    lines = [f"name = {_quoted(scenario.name)}",
             f"description = {_quoted(scenario.description)}",
             f"seed = {scenario.seed}"]
    if scenario.fault_rate:
        lines.append(f"fault_rate = {scenario.fault_rate!r}")
    if scenario.speech_failure_rate:
        lines.append(f"speech_failure_rate = {scenario.speech_failure_rate!r}")
    for task, goal in scenario.goals.items():
        where = ", ".join(f"{key} = {_quoted(value)}" for key, value in goal.where.items())
        lines += ["", f"[goals.{task}]", f"where = {{ {where} }}", f"state = {_quoted(goal.state)}"]
    for trial in scenario.trials:
        lines += ["", "[[trials]]", _trial_buttons(trial), "say = ["]
        lines += [f"  {_utterance(utterance)}," for utterance in trial.say]
        lines.append("]")
        if trial.feedback is not None:
            lines.append(f"feedback = {_quoted(trial.feedback)}")
        if trial.fail_presses:
            lines.append(f"faults = {{ fail_presses = {list(trial.fail_presses)} }}")
        if trial.fault_rate != scenario.fault_rate:
            lines.append(f"fault_rate = {trial.fault_rate!r}")
        if trial.speech_failure_rate != scenario.speech_failure_rate:
            lines.append(f"speech_failure_rate = {trial.speech_failure_rate!r}")
        lines.extend(_trouble(trial))
    return "\n".join(lines) + "\n"


def _trouble(trial: Trial) -> list[str]:
    """The TOML lines of a trial's perceptual trouble, where it has any."""
    normal = {"light": 1.0, "led": 1.0, "pointing_error": 0.0}
    lines = [f"{key} = {getattr(trial, key)!r}" for key in normal
             if getattr(trial, key) != normal[key]]
    if trial.covers:
        shown = ", ".join(f"{{ button = {b}, share = {share!r} }}" for b, share in trial.covers)
        lines.append(f"covers = [{shown}]")
    return lines


def _trial_buttons(trial: Trial) -> str:
    shown = ", ".join(_quoted(f"{button.color}:{button.state}") for button in trial.buttons)
    return f"buttons = [{shown}]"


def _utterance(utterance: Utterance) -> str:
    if utterance.point is None and utterance.heard is None:
        return _quoted(utterance.text)
    parts = [f"text = {_quoted(utterance.text)}"]
    if utterance.point is not None:
        parts.append(f"point = {utterance.point}")
    if utterance.heard is not None:
        parts.append(f"heard = {_quoted(utterance.heard)}")
    return "{ " + ", ".join(parts) + " }"


def _quoted(text: str) -> str:
    """A TOML basic string."""
    escaped = text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n")
    return f'"{escaped}"'

