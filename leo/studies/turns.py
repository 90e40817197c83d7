"""The teacher's turns until Leo does a lesson's task by itself, read off a session's report.

The measure of docs/learner.md's table: over the trials up to the first one Leo does the
task alone, the teacher's **examples** (lessons closed by "X is done", and refinements opened
by "Not quite" or "No, this one"), **leading** (actions the teacher asked for: "Press the red
button" in a lesson, "Press this" after "Not quite", any command of a trial) and **answers** to
Leo's questions, beside the questions Leo asked. Leo does the task alone in a trial where the
teacher asked for it ("Do X"), led nothing, did not say "Not quite" (or "No, this one"), and
the ground truth (if the scenario has one) held at the end.
"""

from __future__ import annotations

from dataclasses import dataclass

from leo.vocabulary.dialog import (
    CanYou,
    DoTask,
    EndTask,
    Instead,
    LookAt,
    NotQuite,
    ParseError,
    PointAt,
    Press,
    parse,
)


@dataclass(frozen=True)
class TurnsToAlone:
    """The teacher's turns until Leo did ``task`` alone (``alone``: that trial's index, None:
    never; the turns are then those of the whole session)."""

    task: str
    examples: int
    leading: int
    answers: int
    questions: int
    alone: int | None

    @property
    def turns(self) -> int:
        return self.examples + self.leading + self.answers

    def row(self) -> str:
        """The figures as in docs/learner.md: "2 / 3 / 0 = 5, alone from trial 3"."""
        alone = "never" if self.alone is None else f"trial {self.alone}"
        return (f"{self.examples} / {self.leading} / {self.answers} = {self.turns}, "
                f"{self.questions} questions, alone from {alone}")


def turns_to_alone(report: dict, task: str | None = None) -> TurnsToAlone:
    """The turns of a report's session until Leo did ``task`` (default: the last trial's task)
    by itself."""
    trials = report["trials"]
    task = task if task is not None else trials[-1]["task"]
    spoken = _teacher_acts(report["transcript"], len(trials))
    examples = leading = answers = questions = 0
    alone = None
    for trial, acts in zip(trials, spoken, strict=True):
        trial_examples = sum(isinstance(a, EndTask | NotQuite | Instead) for a in acts)
        trial_leading = sum(_leads(a) for a in acts)
        examples += trial_examples
        leading += trial_leading
        questions += len(trial["questions"])
        answers += sum(q["answer"] is not None for q in trial["questions"])
        asked = any(isinstance(a, DoTask) and a.task == task for a in acts)
        if asked and not trial_examples and not trial_leading and (
            trial["goal_achieved"] is not False
        ):
            alone = trial["index"]
            break
    return TurnsToAlone(task, examples, leading, answers, questions, alone)


def _leads(act: object) -> bool:
    """Whether a teacher's act asks Leo for an action."""
    if isinstance(act, CanYou):
        act = act.act
    return isinstance(act, Press | PointAt | LookAt)


def _teacher_acts(transcript: list[dict], trials: int) -> list[list[object]]:
    """What Leo understood the teacher to say in each trial, as dialog acts: an utterance Leo
    did not understand (it is said again after the hand-to-ear cue) is left out."""
    spoken: list[list[object]] = []
    for event in transcript:
        if event["who"] == "system" and event["kind"] == "trial":
            spoken.append([])
        elif not spoken:
            continue
        elif event["who"] == "teacher" and event["kind"] == "speech":
            try:
                spoken[-1].append(parse(event["text"]))
            except ParseError:
                spoken[-1].append(None)
        elif (event["kind"] == "note" and event["text"].startswith("did not understand")
              and spoken[-1]):
            spoken[-1].pop()
    return spoken + [[] for _ in range(trials - len(spoken))]
