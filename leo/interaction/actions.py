"""The record of a primitive Leo performed on a button, as the trial's report lists it."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ActionRecord:
    """One primitive Leo performed on a button; for a press, whether the LED toggled."""

    action: str
    button: int
    color: str
    lit: bool | None = None
    """For a press: whether the LED toggled (the physics' ground truth)."""
    touched: tuple[int, ...] = ()
    """For a press: the buttons whose cap the fingertip's contact pushed."""
    led: bool = False
    """Whether the teacher asked for it ("Press this"), not Leo while executing a task."""
    lit_seen: bool | None = None
    """For a press: whether Leo perceived the LED toggle (with ``state`` perception, ``lit``)."""

    def to_json(self) -> dict:
        record = {"action": self.action, "button": self.button, "color": self.color,
                  "led": self.led}
        if self.lit is None:
            return record
        return {**record, "lit": self.lit, "touched": list(self.touched)}


def did_not_light(record: ActionRecord | None) -> bool:
    """Whether an action was a full press that Leo perceived not to light its button."""
    return record is not None and record.lit_seen is False
