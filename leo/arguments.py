"""Typed, range-checked command-line values, for argparse's ``type=``.

Each checker is called by argparse on the option's text whether or not the option matters to the
run (a ``--size`` without ``--video`` is still checked), and a bad value exits 2 with argparse's
"argument --x: ..." message. Each states its range as ``str(checker)``, for the help text::

    SEED = int_in(0, 2**32 - 1)
    parser.add_argument("--seed", type=SEED, help=f"random seed, {SEED}")
"""

from __future__ import annotations

import argparse
import math
import re
from dataclasses import dataclass

from leo.vocabulary.buttons import (
    BUTTON_COUNTS,
    COLORS,
    MAX_BUTTONS,
    MIN_BUTTONS,
    ButtonSpec,
    parse_button,
)

MAX_SEED = 2**32 - 1
"""The largest seed: numpy's and Python's generators take any, the report stores it as JSON."""
PERCEPTION_HELP = ("how Leo perceives: state (read off the simulation) or vision (its eye "
                   "camera, leo.perception; slower)")


@dataclass(frozen=True)
class int_in:  # noqa: N801 (used like a function: type=int_in(1, 100))
    """A whole number from ``low`` to ``high`` inclusive."""

    low: int
    high: int

    def __call__(self, text: str) -> int:
        try:
            value = int(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
        if not self.low <= value <= self.high:
            raise argparse.ArgumentTypeError(f"{value} is out of range ({self})")
        return value

    def __str__(self) -> str:
        return f"{self.low} to {self.high}"


@dataclass(frozen=True)
class floats_in:  # noqa: N801
    """A comma-separated list of finite numbers from ``low`` to ``high``, ``most`` at most."""

    low: float
    high: float
    most: int

    def __call__(self, text: str) -> tuple[float, ...]:
        values = []
        for item in text.split(","):
            try:
                value = float(item)
            except ValueError:
                raise argparse.ArgumentTypeError(f"{item.strip()!r} is not a number") from None
            if not math.isfinite(value) or not self.low <= value <= self.high:
                raise argparse.ArgumentTypeError(f"{item.strip()} is out of range ({self})")
            values.append(value)
        if len(values) > self.most:
            raise argparse.ArgumentTypeError(f"{len(values)} values, at most {self.most}")
        return tuple(values)

    def __str__(self) -> str:
        return f"up to {self.most} numbers from {self.low:g} to {self.high:g}"


@dataclass(frozen=True)
class size_in:  # noqa: N801
    """``WIDTHxHEIGHT`` in pixels, each within its range, optionally both even (H.264)."""

    width: tuple[int, int]
    height: tuple[int, int]
    even: bool = False

    def __call__(self, text: str) -> tuple[int, int]:
        try:
            width, height = (int(v) for v in text.lower().split("x"))
        except ValueError:
            raise argparse.ArgumentTypeError(
                f"{text!r}: expected WIDTHxHEIGHT, e.g. 640x480") from None
        if not (self.width[0] <= width <= self.width[1]
                and self.height[0] <= height <= self.height[1]):
            raise argparse.ArgumentTypeError(f"{text!r} is out of range ({self})")
        if self.even and (width % 2 or height % 2):
            raise argparse.ArgumentTypeError(f"{text!r}: H.264 needs an even width and height")
        return width, height

    def __str__(self) -> str:
        even = ", both even" if self.even else ""
        return (f"width {self.width[0]} to {self.width[1]}, "
                f"height {self.height[0]} to {self.height[1]}{even}")


@dataclass(frozen=True)
class choice_of:  # noqa: N801
    """One of a fixed set of words."""

    words: tuple[str, ...]

    def __call__(self, text: str) -> str:
        if text not in self.words:
            raise argparse.ArgumentTypeError(f"{text!r} is not one of {self}")
        return text

    def __str__(self) -> str:
        return ", ".join(self.words)


PERCEPTION = choice_of(("state", "vision"))
"""leo.interaction.checks.PERCEPTIONS, spelled out so that parsing arguments imports no
session."""

LEARNER_SPEC = re.compile(r"[A-Za-z_][\w.]*:[A-Za-z_][\w.]*")
"""``module:factory``: a user's learner (imported by :mod:`leo.learners` before anything runs)."""


@dataclass(frozen=True)
class learner_spec:  # noqa: N801
    """A built-in learner's name or ``module:factory``."""

    names: tuple[str, ...]

    def __call__(self, text: str) -> str:
        if text not in self.names and not LEARNER_SPEC.fullmatch(text):
            raise argparse.ArgumentTypeError(f"{text!r} is not one of {self}")
        return text

    def __str__(self) -> str:
        return f"{', '.join(self.names)} or module:factory"


@dataclass(frozen=True)
class buttons_list:  # noqa: N801
    """Buttons as "red:OFF,green:ON" (state any case, OFF when left out), Leo's left first;
    each item read by the scenario format's own button parser."""

    def __call__(self, text: str) -> tuple[ButtonSpec, ...]:
        items = [part.strip() for part in text.split(",") if part.strip()]
        buttons = []
        for i, item in enumerate(items):
            try:
                buttons.append(parse_button(item if ":" in item else f"{item}:OFF"))
            except ValueError as error:
                raise argparse.ArgumentTypeError(f"item {i} {item!r}: {error}") from None
        if len(buttons) not in BUTTON_COUNTS:
            raise argparse.ArgumentTypeError(
                f"{text!r}: {len(buttons)} button{'' if len(buttons) == 1 else 's'}, "
                f"a scene holds {self}")
        return tuple(buttons)

    def __str__(self) -> str:
        return f"{MIN_BUTTONS} to {MAX_BUTTONS} of {', '.join(sorted(COLORS))}"
