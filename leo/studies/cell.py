"""One cell of a study, run in a worker: a lesson taught under a condition with a seed, on a
live session, summed up as a session row and trial rows (see :mod:`leo.studies.store`).
"""

from __future__ import annotations

import random
import time
import traceback

from leo.interaction.hearing import give_ears
from leo.interaction.live import LiveSession
from leo.studies.conditions import TEACHERS, ear_for, make_learner
from leo.studies.study import Cell
from leo.studies.teachers import Strategy, TrialRecord


def run(spec: dict) -> dict:
    """Run the cell ``spec``; a cell that raises gives a session row with its error."""
    cell = Cell.from_json(spec)
    start = time.perf_counter()
    try:
        return _run(cell, start)
    except Exception as error:
        frame = traceback.extract_tb(error.__traceback__)[-1]
        where = f"{frame.filename.rsplit('/', 1)[-1]}:{frame.lineno}"
        failure = f"{type(error).__name__}: {error} ({where})"
        return {"session": {**identity(cell), "failure": failure,
                            "wall_time_s": round(time.perf_counter() - start, 3)},
                "trials": []}


def identity(cell: Cell) -> dict:
    """The columns that name a cell."""
    condition = cell.condition
    return {
        "study": cell.study, "cell": cell.key, "lesson": cell.lesson.label,
        "family": cell.lesson.family, "condition": condition.name,
        "learner": condition.learner, "questions": int(condition.questions),
        "teacher": condition.teacher, "fault_rate": condition.fault_rate,
        "speech_failure_rate": condition.speech_failure_rate,
        "perception": condition.perception, "speech": condition.speech,
        "speech_snr_db": condition.speech_snr_db, "seed": cell.seed,
    }


def _run(cell: Cell, start: float) -> dict:
    scenario, truth = cell.lesson.load()
    condition = cell.condition
    learner = make_learner(condition.learner, condition.questions, cell.seed)
    ear = ear_for(condition.speech, condition.speech_snr_db, cell.seed, scenario, truth)
    live = LiveSession(learner=learner, seed=cell.seed, name=cell.lesson.label,
                       description=scenario.description, perception=condition.perception)
    if ear is not None:
        give_ears(live.agent, ear)
    strategy = TEACHERS[condition.teacher].make(
        scenario, truth, budget=cell.turn_budget, fault_rate=condition.fault_rate,
        speech_failure_rate=condition.speech_failure_rate,
        rng=random.Random(f"{cell.lesson.label}:{cell.seed}"))
    strategy.teach(live)
    task = truth.task if truth is not None else scenario.trials[-1].task
    mastered, turns_to_mastery = mastery(strategy, task, truth is not None)
    records = strategy.records
    session = {
        **identity(cell),
        "task": task,
        "mastered": mastered,
        "turns_to_mastery": turns_to_mastery,
        "turns": strategy.turns,
        "trials": len(records),
        "examples": learner.examples(task) if task and learner.knows(task) else 0,
        "leading_presses": sum(r.leading_presses for r in records),
        "questions_asked": sum(r.questions for r in records),
        "answers": sum(r.answers for r in records),
        "sim_time_s": round(live.time, 3),
        "wall_time_s": round(time.perf_counter() - start, 3),
        "failure": None,
    }
    rows = [_trial_row(cell, record) for record in records]
    return {"session": session, "trials": rows}


def mastery(strategy: Strategy, task: str | None, judged: bool) -> tuple[int | None, int | None]:
    """Whether the session ended with ``strategy.streak`` unaided successes at ``task`` in a
    row, and the teacher turns spent before the first of them (None without a truth)."""
    if not judged:
        return None, None
    attempts = [(i, r) for i, r in enumerate(strategy.records)
                if r.task == task and r.unaided is not None]
    last = attempts[-strategy.streak:]
    if len(last) < strategy.streak or not all(record.unaided for _, record in last):
        return 0, None
    first = last[0][0]
    return 1, sum(record.turns for record in strategy.records[:first])


def _trial_row(cell: Cell, record: TrialRecord) -> dict:
    return {
        "study": cell.study, "cell": cell.key, "trial": record.index, "task": record.task,
        "kind": record.kind, "buttons": record.buttons, "turns": record.turns,
        "unaided": None if record.unaided is None else int(record.unaided),
        "presses": record.presses, "leading_presses": record.leading_presses,
        "questions": record.questions,
        "confidence": record.confidence, "posterior_share": record.posterior_share,
        "examples": record.examples,
        "sim_time_s": record.sim_time_s,
    }
