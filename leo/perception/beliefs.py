"""Beliefs merged by location over time, as in C5M's belief system.

A percept updates the belief it falls on (the nearest within ``MERGE_RADIUS``): its position is
averaged in, its colour voted, its state taken as seen. A belief that is not seen keeps its last
state with a certainty that decays with the time since it was last seen (half-life
``HALF_LIFE``), as when Leo's own arm hides a button during a press. A percept that falls on no
belief starts a candidate, which becomes a belief only once it has been seen in
``CONFIRM_FRAMES`` frames; a candidate not seen again in ``FORGET_AFTER`` is dropped.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from leo.perception.percepts import ButtonPercept
from leo.sim.perception import location_word

MERGE_RADIUS = 0.03
"""How near a percept must fall to a belief to update it (m; buttons stand 8 cm apart)."""
CONFIRM_FRAMES = 2
"""In how many frames a new object must be seen before it is believed in."""
HALF_LIFE = 4.0
"""Sim time in which an unseen belief's certainty halves (s)."""
FORGET_AFTER = 2.0
"""Sim time after which a candidate seen too few times is dropped (s)."""


@dataclass
class Belief:
    """One object Leo believes in: where it is, what it looks like, and how sure Leo is."""

    position: np.ndarray
    state: str
    last_seen: float
    colors: Counter = field(default_factory=Counter)
    frames: int = 1

    @property
    def color(self) -> str:
        return self.colors.most_common(1)[0][0]

    @property
    def location(self) -> str:
        return location_word(float(self.position[1]))

    @property
    def confirmed(self) -> bool:
        return self.frames >= CONFIRM_FRAMES

    def certainty(self, now: float) -> float:
        """1 when seen just now, halving every ``HALF_LIFE`` of sim time unseen."""
        return float(0.5 ** (max(0.0, now - self.last_seen) / HALF_LIFE))

    def update(self, percept: ButtonPercept, time: float) -> None:
        self.position = (self.position * self.frames + percept.position) / (self.frames + 1)
        self.frames += 1
        self.colors[percept.color] += 1
        self.state = percept.state
        self.last_seen = time


class BeliefStore:
    """Leo's beliefs about the objects on the table, merged from frame after frame."""

    def __init__(self) -> None:
        self._all: list[Belief] = []

    @property
    def beliefs(self) -> list[Belief]:
        """The confirmed beliefs, from Leo's left (+y) to its right."""
        return sorted((b for b in self._all if b.confirmed), key=lambda b: -b.position[1])

    def merge(self, percepts: Sequence[ButtonPercept], time: float) -> None:
        """Fold one frame's percepts in: each updates the belief it falls on, or starts one."""
        taken: set[int] = set()
        pairs = sorted(
            ((float(np.linalg.norm(b.position[:2] - p.position[:2])), i, j)
             for i, b in enumerate(self._all) for j, p in enumerate(percepts)),
        )
        matched: set[int] = set()
        for distance, i, j in pairs:
            if distance > MERGE_RADIUS or i in taken or j in matched:
                continue
            self._all[i].update(percepts[j], time)
            taken.add(i)
            matched.add(j)
        for j, percept in enumerate(percepts):
            if j not in matched:
                self._all.append(Belief(percept.position.copy(), percept.state, time,
                                        Counter({percept.color: 1})))
        self._all = [b for b in self._all
                     if b.confirmed or time - b.last_seen <= FORGET_AFTER]
