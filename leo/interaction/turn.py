"""What a call to the live session returns: a :class:`Turn` (the events, the buttons, Leo's
:class:`Beliefs`, the question it waits on and, after words it missed, what it would
understand)."""

from __future__ import annotations

from dataclasses import dataclass

from leo.vocabulary.transcript import Event


@dataclass(frozen=True)
class Beliefs:
    """What Leo believes about one task: its best hypothesis, the confidence it would act on
    here, and the runners-up."""

    task: str | None
    """The task in focus (taught, executed or last named), or the one asked about."""
    best: dict | None
    """The best hypothesis, as ``learner.summary(task)["best_hypothesis"]``; None if unknown."""
    confidence: float | None
    """The confidence Leo would act on if told to do the task now, with the buttons in front of
    it (below .5 it acts tentatively, glancing at the teacher): the paper learner's posterior
    share, the default learner's posterior mass of what it would do here. None if unknown or
    before the first trial."""
    top: list[tuple[dict, float]]
    """The most probable hypotheses (described) with their posterior, most probable first."""
    posterior_share: float | None = None
    """The best hypothesis's posterior share (the report's ``posterior_share``)."""


@dataclass(frozen=True)
class Turn:
    """What one call to the session produced."""

    events: list[Event]
    """The transcript events of this call, in order."""
    buttons: list[dict]
    """``{"color", "state"}`` of every button after the call, in slot order."""
    beliefs: Beliefs
    question: str | None = None
    """A question Leo is waiting on, if any: the teacher's next utterance is its answer."""
    suggestions: tuple[str, ...] = ()
    """After words Leo could not parse: up to three nearest phrases it understands here."""
