"""`leo hear FILE.wav [--task NAME ...]`: the dialog act Leo's recogniser hears in a recording.

The grammar knows the task names of the built-in lessons, those of ``--task`` and those of a
``--tasks`` file; a recording of anything else is not understood (exit 1), as it would get the
hand-to-ear cue in a session. A file that is no WAV exits 2 naming it.
"""

from __future__ import annotations

import argparse

from leo.errors import UsageError
from leo.paths import check_input
from leo.scenarios.format import builtin_scenarios
from leo.speech.audio import read_wav
from leo.speech.ear import lesson_tasks
from leo.speech.grammar import Vocabulary
from leo.speech.recognizer import SpeechRecognizer
from leo.vocabulary.dialog import TASK_NAME, phrase

NOT_UNDERSTOOD = 1
"""The exit status when the recording holds nothing Leo understands."""


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register `leo hear`."""
    parser = subparsers.add_parser("hear", help="the dialog act Leo hears in a WAV recording")
    parser.add_argument("wav", help="a PCM WAV file (any rate, mono or stereo)")
    parser.add_argument("--task", action="append", default=[], type=_task_name,
                        help="a task name the grammar should know (repeatable; the built-in "
                        "lessons' names are always known)")
    parser.add_argument("--tasks", help="a tasks file (leo teach --tasks) whose names it knows")
    parser.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    audio = read_wav(check_input("wav", args.wav))
    tasks = set(args.task) | {name for scenario in builtin_scenarios()
                              for name in lesson_tasks(scenario)}
    if args.tasks is not None:
        tasks |= _tasks_in(args.tasks)
    hearing = SpeechRecognizer(Vocabulary.of(tasks)).recognise(audio)
    speech = ("no speech found" if hearing.onset is None
              else f"speech from {hearing.onset:.2f} s")
    print(f"heard: {hearing.hypothesis!r} (confidence {hearing.confidence:.2f}; {speech} "
          f"of {hearing.duration:.2f} s)")
    if hearing.act is None:
        print(f"not understood: {hearing.error.reason}")
        return NOT_UNDERSTOOD
    print(f"act: {phrase(hearing.act)}  ({hearing.act!r})")
    return 0


def _task_name(text: str) -> str:
    if not TASK_NAME.fullmatch(text.lower()):
        raise argparse.ArgumentTypeError(f"{text!r} is not a task name like buttons-on")
    return text.lower()


def _tasks_in(path: str) -> set[str]:
    from learning.errors import TaskFileError
    from learning.storage.persistence import load_tasks

    try:  # either learner's file: only the names are heard
        return {task.name for task in load_tasks(check_input("--tasks", path))}
    except TaskFileError as error:
        raise UsageError(f"--tasks {path}: {error}") from None
