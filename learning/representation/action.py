"""Primitive actions: what the learner asks the robot to do, and what it records being done."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Action:
    """A primitive action request or record, e.g. ``Action("press", "button0")``.

    ``name`` is one of the robot's primitives ("press", "point", "look"); ``target`` is the id of
    the object of attention in the current world, or None for an action without one.
    """

    name: str
    target: str | None = None
