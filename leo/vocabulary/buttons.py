"""The buttons on the table as every room names them: colours, states, the count range, specs.

The one parser of "colour:state" strings (:func:`parse_button`) serves scenario files and the
command line alike; the count range is the scene's (``description.scene``), defined once there.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from types import MappingProxyType

from description.scene import BUTTON_COUNTS, MAX_BUTTONS, MIN_BUTTONS
from description.scene import COLORS as SCENE_COLORS

__all__ = [
    "BUTTON_COUNTS", "COLORS", "MAX_BUTTONS", "MIN_BUTTONS", "STATES", "ButtonSpec", "parse_button",
]

COLORS: Mapping[str, tuple[float, float, float]] = MappingProxyType(dict(SCENE_COLORS))
"""The known button colours, name -> RGB in 0..1 (the scene's palette)."""

STATES: tuple[str, ...] = ("ON", "OFF")
"""A button's LED states, as beliefs and scenario files spell them."""


@dataclass(frozen=True)
class ButtonSpec:
    """One button of a trial's table: its colour and its LED state at the start of the trial."""

    color: str
    state: str

    @property
    def on(self) -> bool:
        """Whether the button starts lit."""
        return self.state == "ON"


def parse_button(item: str) -> ButtonSpec:
    """One "colour:state" string such as "red:OFF" (either part in any case); raises
    ValueError with the reason. The one parser of button specs: scenarios and the command line."""
    if item.count(":") != 1:
        raise ValueError(f"expected 'colour:state' such as 'red:OFF', got {item!r}")
    color, state = (part.strip() for part in item.split(":"))
    if color.lower() not in COLORS:
        raise ValueError(f"unknown colour {color!r} (known: {', '.join(COLORS)})")
    if state.upper() not in STATES:
        raise ValueError(f"unknown state {state!r} (known: {', '.join(STATES)})")
    return ButtonSpec(color=color.lower(), state=state.upper())
