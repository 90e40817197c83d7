"""The live session's checks of what its callers pass: each refusal a :class:`LiveSessionError`
naming the argument and the reason, raised before anything runs."""

from __future__ import annotations

from collections.abc import Sequence
from numbers import Real

from leo.errors import LeoError
from leo.sim.world import Viewing
from leo.vocabulary.buttons import (
    BUTTON_COUNTS,
    COLORS,
    MAX_BUTTONS,
    MIN_BUTTONS,
    STATES,
    ButtonSpec,
)
from leo.vocabulary.utterance import MAX_TEXT

PERCEPTIONS = ("state", "vision")
"""Leo's perceptions: features read off the simulation, or seen through its eye camera."""
MAX_POINTING_ERROR = 30.0
"""The largest pointing error a trial may give the teacher (degrees)."""


class LiveSessionError(LeoError):
    """A call the live session refuses: ``field`` names the argument, ``reason`` says why."""

    def __init__(self, field: str, reason: str) -> None:
        self.field = field
        self.reason = reason
        super().__init__(f"{field}: {reason}")


def is_number(value: object) -> bool:
    return isinstance(value, Real) and not isinstance(value, bool)


def check_session(pace: object, seed: object) -> None:
    """A session's pace (None: as fast as it runs) and seed."""
    if pace is not None and (not is_number(pace) or not pace > 0):
        raise LiveSessionError("pace", f"must be a positive number or None, got {pace!r}")
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise LiveSessionError("seed", f"must be a whole number, got {seed!r}")


def check_text(field: str, text: object) -> None:
    if not isinstance(text, str):
        raise LiveSessionError(field, f"must be text, got {type(text).__name__}")
    if not text.strip():
        raise LiveSessionError(field, "nothing was said (empty text)")
    if len(text) > MAX_TEXT:
        raise LiveSessionError(field, f"{len(text)} characters; at most {MAX_TEXT}")


def check_rate(field: str, rate: object) -> None:
    if not is_number(rate) or not 0.0 <= rate <= 1.0:
        raise LiveSessionError(field, f"must be a probability in [0, 1], got {rate!r}")


def checked_buttons(buttons: object) -> tuple[ButtonSpec, ...]:
    if isinstance(buttons, str | bytes) or not isinstance(buttons, Sequence):
        raise LiveSessionError("buttons", f"must be a list of ButtonSpec, got {buttons!r}")
    if len(buttons) not in BUTTON_COUNTS:
        raise LiveSessionError(
            "buttons", f"{len(buttons)} button{'' if len(buttons) == 1 else 's'}; a scene holds "
            f"{MIN_BUTTONS} to {MAX_BUTTONS}"
        )
    for i, button in enumerate(buttons):
        if not isinstance(button, ButtonSpec):
            raise LiveSessionError(f"buttons[{i}]", f"must be a ButtonSpec, got {button!r}")
        if button.color not in COLORS:
            raise LiveSessionError(f"buttons[{i}].color", f"unknown colour {button.color!r} "
                                   f"(known: {', '.join(sorted(COLORS))})")
        if button.state not in STATES:
            raise LiveSessionError(f"buttons[{i}].state", f"{button.state!r} is not ON or OFF")
    return tuple(buttons)


def checked_presses(presses: object) -> tuple[int, ...]:
    if isinstance(presses, str | bytes) or not isinstance(presses, Sequence):
        raise LiveSessionError("fail_presses", f"must be a list of press numbers, got {presses!r}")
    for press in presses:
        if isinstance(press, bool) or not isinstance(press, int) or press < 1:
            raise LiveSessionError("fail_presses", f"{press!r} is not a press number (1, 2, ...)")
    return tuple(presses)


def check_perception(perception: object) -> None:
    if perception not in PERCEPTIONS:
        raise LiveSessionError("perception", f"{perception!r}: one of {', '.join(PERCEPTIONS)}")


def check_pointing_error(error: object) -> None:
    if not is_number(error) or not 0.0 <= error <= MAX_POINTING_ERROR:
        raise LiveSessionError("pointing_error", f"must be 0 to {MAX_POINTING_ERROR} degrees, "
                               f"got {error!r}")


def checked_viewing(viewing: object, buttons: int) -> Viewing:
    """The trial's perceptual trouble (None: none), each value in its range."""
    if viewing is None:
        return Viewing()
    if not isinstance(viewing, Viewing):
        raise LiveSessionError("viewing", f"must be a Viewing or None, got {viewing!r}")
    if not is_number(viewing.light) or not 0.05 <= viewing.light <= 1.0:
        raise LiveSessionError("viewing.light", "a share of the normal light, 0.05 to 1, "
                               f"got {viewing.light!r}")
    if not is_number(viewing.led) or not 0.0 <= viewing.led <= 1.0:
        raise LiveSessionError("viewing.led", "a share of the LEDs' brightness, 0 to 1, "
                               f"got {viewing.led!r}")
    for slot, share in viewing.covers:
        if isinstance(slot, bool) or not isinstance(slot, int) or not 0 <= slot < buttons:
            raise LiveSessionError("viewing.covers", f"{slot!r} is not a button here "
                                   f"(0 to {buttons - 1})")
        if not is_number(share) or not 0.0 < share <= 1.0:
            raise LiveSessionError("viewing.covers", f"button {slot}: a share in (0, 1], "
                                   f"got {share!r}")
    return viewing
