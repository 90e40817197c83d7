"""How well Leo's eyes see: vision against the simulation on many generated layouts.

``python -m leo.perception.measure [--layouts 200] [--json FILE]`` draws layouts of 2-5 buttons
(the lesson generator's tables, random colours and states; a second set with every colour of
the scene), lets Leo look over each table as it does at the start of a trial (two gazes, two
frames each) and compares what it believes with the simulation: colour, location word and
ON/OFF, in normal light and under each kind of perceptual trouble. Then the teacher points at a
random button of each table with a pointing error of 0 to 8 degrees, and Leo's reading is
compared with the target: right, wrong, unsure (Leo would ask), or nothing seen.

Leo's gaze is set kinematically to the posture its gaze gesture ends in (the same IK), not
moved through physics: what is measured is the seeing, at a fraction of the time.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
from collections import Counter
from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from control import gestures as g
from description.scene import COLORS
from leo.interaction.teacher import TeacherBody
from leo.perception.percepts import CAP_TOP
from leo.perception.vision import SURVEY, WATCH, Vision
from leo.scenarios.generator import FAMILIES, generate
from leo.sim.perception import Perception
from leo.sim.world import Viewing, World
from leo.vocabulary.buttons import ButtonSpec

FEATURES = ("color", "location", "state")
TROUBLE: dict[str, dict] = {
    "normal light": {},
    "light 0.5": {"light": 0.5},
    "light 0.25": {"light": 0.25},
    "light 0.1": {"light": 0.1},
    "LED 0.5": {"led": 0.5},
    "LED 0.25": {"led": 0.25},
    "LED 0.1": {"led": 0.1},
    "cover 0.5": {"cover": 0.5},
    "cover 0.8": {"cover": 0.8},
}
"""The conditions measured: the Viewing keys, and a cover over one random button."""
POINTING_ERRORS = tuple(range(9))
"""The teacher's pointing errors measured (degrees)."""


def generated_layouts(count: int, seed: int = 0) -> list[tuple[ButtonSpec, ...]]:
    """Tables drawn by the lesson generator (its palette), from every goal family in turn."""
    rng = random.Random(seed)
    families = list(FAMILIES)
    found = []
    for i in range(count):
        lesson = generate(families[i % len(families)], seed * 10_000 + i)
        found.append(lesson.layout(rng).buttons)
    return found


def colour_layouts(count: int, seed: int = 0) -> list[tuple[ButtonSpec, ...]]:
    """Tables of 2-5 buttons in any of the scene's colours, random states."""
    rng = random.Random(f"colours:{seed}")
    return [tuple(ButtonSpec(rng.choice(sorted(COLORS)), rng.choice(("ON", "OFF")))
                  for _ in range(rng.randint(2, 5))) for _ in range(count)]


def gaze_at(world: World, target: Sequence[float]) -> None:
    """Set Leo's eyes and neck to the posture its gaze at ``target`` ends in."""
    gesture = g.look_at(world.model, world.data.qpos, target)
    for joint, value in gesture.final().items():
        world.data.qpos[world.model.joint(joint).qposadr[0]] = value
    mujoco.mj_forward(world.model, world.data)


def survey(world: World, vision: Vision) -> None:
    """Leo's look over the table at the start of a trial: two gazes, two frames each."""
    for x, y in SURVEY:
        gaze_at(world, [x, y, CAP_TOP])
        for _ in range(2):
            vision.observe()
            world.data.time += 0.1


@dataclass
class Tally:
    """Counts of one condition: buttons, and right answers per feature."""

    buttons: int = 0
    right: Counter = None  # type: ignore[assignment]
    by_color: Counter = None  # type: ignore[assignment]
    by_color_right: Counter = None  # type: ignore[assignment]
    covered: int = 0
    covered_seen: int = 0

    def __post_init__(self) -> None:
        self.right, self.by_color, self.by_color_right = Counter(), Counter(), Counter()

    def add(self, truth: dict[str, dict], seen: dict[str, dict], covered: int | None) -> None:
        for key, true in truth.items():
            got = seen.get(key, {})
            self.buttons += 1
            self.by_color[true["color"]] += 1
            for feature in FEATURES:
                self.right[feature] += got.get(feature) == true[feature]
            self.by_color_right[true["color"]] += all(got.get(f) == true[f] for f in FEATURES)
            self.right["all"] += all(got.get(f) == true[f] for f in FEATURES)
        if covered is not None:
            self.covered += 1
            self.covered_seen += f"button{covered}" in seen

    def rates(self) -> dict:
        shown = {f: self.right[f] / self.buttons for f in (*FEATURES, "all")}
        shown["buttons"] = self.buttons
        if self.covered:
            shown["covered_seen"] = self.covered_seen / self.covered
        return shown


def measure_layouts(layouts: Sequence[tuple[ButtonSpec, ...]], conditions: Sequence[str],
                    pointing: bool, seed: int = 0) -> dict:
    """Per-feature accuracy under each condition, and (if asked) pointing over the errors."""
    rng = np.random.default_rng(seed)
    tallies = {name: Tally() for name in conditions}
    outcomes = {e: Counter() for e in POINTING_ERRORS} if pointing else {}
    for index, buttons in enumerate(layouts):
        for name in conditions:
            keys = TROUBLE[name]
            covered = int(rng.integers(len(buttons))) if "cover" in keys else None
            covers = ((covered, keys["cover"]),) if covered is not None else ()
            viewing = Viewing(keys.get("light", 1.0), keys.get("led", 1.0), covers)
            world = World(buttons, viewing=viewing)
            vision = Vision(world)
            survey(world, vision)
            tallies[name].add(Perception(world).beliefs(), vision.beliefs(), covered)
            if pointing and name == "normal light":
                _point(world, vision, outcomes, rng, index)
            vision.close()
    found = {"conditions": {name: t.rates() for name, t in tallies.items()}}
    if "normal light" in tallies:
        t = tallies["normal light"]
        found["by_color"] = {c: t.by_color_right[c] / t.by_color[c] for c in sorted(t.by_color)}
    if pointing:
        found["pointing"] = {e: _pointing_rates(c) for e, c in outcomes.items()}
    return found


def _point(world: World, vision: Vision, outcomes: dict[int, Counter],
           rng: np.random.Generator, index: int) -> None:
    gaze_at(world, WATCH)
    for error in POINTING_ERRORS:
        target = int(rng.integers(world.n_buttons))
        teacher = TeacherBody(world, float(error), seed=index * 100 + error)
        teacher.point_at(target)
        read = vision.read_pointing().referent
        if read.unsure:
            outcomes[error]["unsure" if target in read.unsure else "unsure, target not among"] += 1
        elif read.target is None:
            outcomes[error]["none"] += 1
        else:
            outcomes[error]["right" if read.target == target else "wrong"] += 1
        teacher.rest()


def _pointing_rates(counts: Counter) -> dict:
    total = sum(counts.values())
    return {"reads": total, **{k: counts[k] / total for k in
                               ("right", "wrong", "unsure", "unsure, target not among", "none")}}


def table(results: dict) -> Iterator[str]:
    """The results as Markdown tables."""
    yield "| condition | buttons | colour | location | ON/OFF | all three | covered button seen |"
    yield "|---|---|---|---|---|---|---|"
    for name, r in results["conditions"].items():
        covered = f"{100 * r['covered_seen']:.1f} %" if "covered_seen" in r else ""
        yield (f"| {name} | {r['buttons']} | {100 * r['color']:.1f} % | "
               f"{100 * r['location']:.1f} % | {100 * r['state']:.1f} % | "
               f"{100 * r['all']:.1f} % | {covered} |")
    if "pointing" in results:
        yield ""
        yield "| pointing error | reads | right | wrong | unsure (Leo asks) | nothing seen |"
        yield "|---|---|---|---|---|---|"
        for error, r in results["pointing"].items():
            unsure = r["unsure"] + r["unsure, target not among"]
            yield (f"| {error}° | {r['reads']} | {100 * r['right']:.1f} % | "
                   f"{100 * r['wrong']:.1f} % | {100 * unsure:.1f} % | {100 * r['none']:.1f} % |")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m leo.perception.measure",
                                     description=__doc__.splitlines()[0])
    parser.add_argument("--layouts", type=int, default=200, help="generated layouts (200)")
    parser.add_argument("--trouble-layouts", type=int, default=50,
                        help="of those, how many are measured under each trouble key (50)")
    parser.add_argument("--colour-layouts", type=int, default=100,
                        help="layouts in every colour of the scene (100)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--json", help="write the results here")
    args = parser.parse_args(argv)
    if args.layouts < 1 or args.colour_layouts < 0 or args.trouble_layouts < 0:
        parser.error("--layouts must be at least 1, the others at least 0")
    layouts = generated_layouts(args.layouts, args.seed)
    results = measure_layouts(layouts, ["normal light"], True, args.seed)
    troubled = measure_layouts(layouts[:args.trouble_layouts], list(TROUBLE)[1:], False,
                               args.seed) if args.trouble_layouts else {"conditions": {}}
    results["conditions"].update(troubled["conditions"])
    if args.colour_layouts:
        colours = measure_layouts(colour_layouts(args.colour_layouts, args.seed),
                                  ["normal light"], False, args.seed)
        results["all_colours"] = colours
    for line in table(results):
        print(line)
    if "all_colours" in results:
        print()
        r = results["all_colours"]["conditions"]["normal light"]
        print(f"every colour of the scene, normal light: {r['buttons']} buttons, all three "
              f"features right {100 * r['all']:.1f} %; by colour: " + ", ".join(
                  f"{c} {100 * v:.1f} %" for c, v in results["all_colours"]["by_color"].items()))
    if args.json:
        with open(args.json, "w") as file:
            json.dump(results, file, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
