"""`leo chat`: teach Leo from a terminal, one line per teacher turn, through the live session.

The person types what the teacher says; ``@2 Press this`` says it while pointing at button 2
(slots count from 0, Leo's left first, as in the transcript), shown as "Press this → button 2
(blue)". Lines starting with ``:`` are commands (``:help`` lists them). The transcript is
printed as Leo acts, sim time paced to the wall clock (``--fast``: as fast as it runs); Leo's
internal details (how a cue was performed, a motion it could not make) only with
``--verbose``. With ``--tasks`` the learned
tasks are loaded at the start and merged back into the file (locked, atomically) on ``:save``,
``:quit``, end of input, Ctrl-C, SIGTERM and SIGHUP (a closed terminal), so nothing learned is
lost.
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import re
import signal
import sys
import tempfile
from collections.abc import Callable
from contextlib import ExitStack, suppress
from pathlib import Path

from learning.errors import TaskFileError
from leo.arguments import (
    MAX_SEED,
    PERCEPTION,
    PERCEPTION_HELP,
    buttons_list,
    int_in,
    learner_spec,
)
from leo.errors import LeoError
from leo.interaction.agent import PRIMITIVES
from leo.interaction.live import LiveSession
from leo.learners import BUILTIN, build, start_from
from leo.paths import Output, plan_outputs
from leo.sim.video import VideoRecorder
from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.transcript import Event, HypothesisSummary, Kind, Who, printable

PROMPT = "teacher> "
VIDEO = ("front", (640, 480), 30)
"""Camera, size and frames per second of ``--video``."""
BUTTONS = buttons_list()
SEED = int_in(0, MAX_SEED)
LEARNER = learner_spec(tuple(BUILTIN))
_POINTING = re.compile(r"@(\S*)\s*(.*)", re.DOTALL)
BANNER = "leo chat: you are the teacher. Type what you say; :help lists the commands."
DEMO = ("red:OFF,green:OFF", (
    "Let's learn buttons-on", "Press the red button", "@1 Press this", "buttons-on is done",
    ":why", ":buttons red:OFF,blue:OFF,green:ON", "Do buttons-on", "Good!", ":tasks", ":quit",
))
"""The session docs/live-session.md shows: the first trial's buttons and the lines typed."""
DEMO_INTRO = ("A real session (`leo chat --fast --buttons red:OFF,green:OFF --tasks tasks.json`):"
              "\n\n```\n")
"""The page's words just before the demo's code block."""

HELP = """\
Type what the teacher says, e.g.
  Let's learn buttons-on        Press the red button        buttons-on is done
  Do buttons-on                 Good!                        Not quite
  @2 Press this                 (say it while pointing at button 2; buttons count from 0)
  @1 No, this one               (after Leo acted: not what it did, button 1 instead)
Commands:
  :buttons red:OFF,green:OFF,blue:ON   a new trial with these buttons (no list: show them)
  :tasks                               what Leo knows, with confidences
  :why [TASK]                          the top hypotheses and their posterior
  :save                                merge the learned tasks into the --tasks file
  :help                                this text
  :quit                                save (with --tasks) and leave; so do Ctrl-D and Ctrl-C"""


class ChatError(LeoError):
    """A line or command the chat cannot use; the message says why."""


def parse_line(line: str) -> tuple[int | None, str]:
    """The pointed button (or None) and the words of a teacher's line (``@2 Press this``)."""
    match = _POINTING.fullmatch(line.strip())
    if match is None:
        return None, line.strip()
    slot, text = match.groups()
    if not (slot.isascii() and slot.isdigit()):  # "²" is a digit to isdigit, not to int
        raise ChatError(f"@{slot[:20]}: point with a button number, e.g. '@1 Press this'")
    if len(slot) > 3:  # no scene has a thousand buttons (and int refuses 4,300 digits)
        raise ChatError(f"@{slot[:20]}…: there is no such button here")
    if not text.strip():
        raise ChatError(f"@{slot}: say something while pointing, e.g. '@{slot} Press this'")
    return int(slot), text.strip()


class Chat:
    """One terminal teaching session: each line the person types is one turn of the session.

    Args:
        live: The live session (its ``log`` should be :meth:`show`).
        tasks: The ``--tasks`` file to save into, if any.
        write: Prints one line of output.
        verbose: Show Leo's internal details too (events of kind ``detail``).
    """

    def __init__(
        self, live: LiveSession, tasks: Output | None, write: Callable[[str], None],
        verbose: bool = False,
    ) -> None:
        self.live = live
        self.tasks = tasks
        self.write = write
        self.verbose = verbose
        self._pointing: str | None = None
        """" → button 1 (green)" while the teacher says a line pointing at a button."""
        self._commands: dict[str, Callable[[str], bool]] = {
            "buttons": self.buttons, "tasks": self.known, "why": self.why,
            "save": self.save, "help": self.help, "quit": self.quit,
        }

    def start(self, buttons: tuple[ButtonSpec, ...]) -> None:
        """Greet, open the first trial, and list what Leo knows and the buttons."""
        self.write(BANNER)
        self.live.new_trial(buttons)
        if self.live.learner.tasks:
            self.known("")
        self.buttons("")

    def handle(self, line: str) -> bool:
        """Act on one line; False when the person wants to leave."""
        line = line.strip()
        if not line:
            return True
        try:
            if line.startswith(":"):
                name, _, rest = line[1:].partition(" ")
                if name not in self._commands:
                    raise ChatError(f":{name}: no such command (:help lists them)")
                return self._commands[name](rest.strip())
            point, text = parse_line(line)
            self._pointing = self._pointed(point)
            try:
                self.live.say(text, point)
            finally:
                self._pointing = None
        except LeoError as error:  # the live session's refusals included: nothing happened
            self.write(f"error: {printable(str(error))}")
        return True

    def show(self, event: Event) -> None:
        """Print one transcript event: the teacher's words with the button pointed at, Leo's
        internal details only when verbose."""
        if event.kind is Kind.DETAIL and not self.verbose:
            return
        line = printable(str(event))
        if event.who is Who.TEACHER and event.kind is Kind.SPEECH and self._pointing:
            line += self._pointing
        self.write(line)

    def _pointed(self, point: int | None) -> str | None:
        buttons = self.live.buttons() if self.live.in_trial else []
        if point is None or not 0 <= point < len(buttons):
            return None  # the live session refuses a slot that is not there
        return f" → button {point} ({buttons[point]['color']})"

    def buttons(self, text: str) -> bool:
        """``:buttons LIST`` starts a trial with these buttons; without one shows them."""
        if text:
            try:
                buttons = BUTTONS(text)
            except argparse.ArgumentTypeError as error:
                raise ChatError(f":buttons {error}") from None
            self.live.new_trial(buttons)
        shown = ", ".join(f"@{i} {b['color']} {b['state']}"
                          for i, b in enumerate(self.live.buttons()))
        self.write(f"buttons: {shown}")
        return True

    def known(self, _: str) -> bool:
        """``:tasks``: every learned task, its examples, the confidence Leo would act on with
        these buttons, and its best hypothesis with its posterior share."""
        learner = self.live.learner
        if not learner.tasks:
            self.write("Leo knows no tasks yet.")
        for name in learner.tasks:
            beliefs = self.live.beliefs(name, top=0)
            tentative = " (tentative)" if beliefs.confidence < 0.5 else ""
            examples = learner.examples(name)
            self.write(printable(
                f"{name}: {examples} example{'' if examples == 1 else 's'}, confidence here "
                f"{beliefs.confidence:.2f}{tentative}; best, posterior share "
                f"{beliefs.posterior_share:.2f}: {_hypothesis(beliefs.best)}"))
        return True

    def why(self, task: str) -> bool:
        """``:why [TASK]``: the top hypotheses of a task (default: the one in focus)."""
        beliefs = self.live.beliefs(task or None)
        if beliefs.task is None:
            raise ChatError(":why: no task in focus yet; name one, e.g. ':why buttons-on'")
        if beliefs.best is None:
            raise ChatError(f":why: Leo knows no task {beliefs.task!r} yet")
        if not self.live.learner.explains:
            self.write(printable(
                f"why {beliefs.task}: this learner ({self.live.learner.name}) holds no "
                f"hypotheses to show; it would act on {_hypothesis(beliefs.best)}"))
            return True
        self.write(printable(f"why {beliefs.task}: the top hypotheses and their posterior"))
        for hypothesis, posterior in beliefs.top:
            bar = "#" * round(posterior * 20)
            self.write(printable(f"  {posterior:.2f} {bar:<20} {_hypothesis(hypothesis)}"))
        return True

    def save(self, _: str = "") -> bool:
        """``:save``: merge the learned tasks into the ``--tasks`` file."""
        if self.tasks is None:
            raise ChatError(":save: no --tasks file (start leo chat with --tasks FILE.json)")
        try:
            result = self.live.learner.save(self.tasks.target)
            shown = dataclasses.replace(result, path=self.tasks.path)  # the path as given
            self.write(printable(f"learned tasks: {shown}"))  # a file's task names
        except TaskFileError as error:
            raise ChatError(f"not saved: {error}") from None
        return True

    def help(self, _: str) -> bool:
        self.write(HELP)
        return True

    def quit(self, _: str) -> bool:
        return False

    def finish(self) -> int:
        """Close the trial and save; 0, or 1 if the tasks could not be saved."""
        if self.live.in_trial:
            self.live.end_trial()  # Leo says so if a lesson was left open: it is not kept
        if self.tasks is None:
            return 0
        try:
            self.save()
        except ChatError as error:
            self.write(f"error: {printable(str(error))}")
            return 1
        return 0

    def loop(self, read: Callable[[str], str]) -> None:
        """Read and act on lines until :quit, end of input, Ctrl-C, SIGTERM or SIGHUP."""
        try:
            while self.handle(read(PROMPT)):
                pass
        except EOFError:
            self.write("")
        except KeyboardInterrupt:
            self.write("\n(interrupted)")
        except StopSignal as stop:
            with suppress(OSError):
                self.write(f"\n({stop})")


def demo_transcript() -> str:
    """What ``leo chat --fast --buttons red:OFF,green:OFF --tasks tasks.json`` prints for the
    lines of :data:`DEMO`, typed lines shown after the prompt as on a terminal."""
    out: list[str] = []
    lines = iter(DEMO[1])

    def read(prompt: str) -> str:
        line = next(lines)
        out.append(prompt + line)
        return line

    with tempfile.TemporaryDirectory() as folder:
        tasks = Output("--tasks", Path("tasks.json"), Path(folder) / "tasks.json")
        chat = Chat(LiveSession(log=lambda event: chat.show(event)), tasks, out.append)
        chat.start(BUTTONS(DEMO[0]))
        chat.loop(read)
        chat.finish()
    return "\n".join(out) + "\n"


def with_demo(page: str, transcript: str) -> str:
    """docs/live-session.md's text with the demo transcript replaced (``python -m leo.docs``)."""
    span = _demo_span(page)
    return page[: span.start(1)] + transcript + page[span.end(1) :]


def shown_demo(page: str) -> str:
    """The demo transcript docs/live-session.md shows now."""
    return _demo_span(page).group(1)


def _demo_span(page: str) -> re.Match:
    found = re.search(re.escape(DEMO_INTRO) + r"(.*?)```", page, re.S)
    if found is None:
        raise ChatError(f"docs/live-session.md: no code block after {DEMO_INTRO.strip()!r}")
    return found


def _hypothesis(described: dict) -> str:
    summary = HypothesisSummary.of(described)
    return f"[{summary.executable}] {summary.goal_words()}"


def _print(line: str) -> None:
    """A line for the terminal, escaped but for its line breaks (the banner and the help have
    some); the lines of a file's or a person's text come escaped whole (line breaks too)."""
    print(printable(line, keep="\n"), flush=True)


def _take_signals() -> None:
    """Ctrl-C, `kill` (SIGTERM) and closing the terminal (SIGHUP) save and leave, even if the
    parent process left SIGINT ignored or blocked (Python then keeps it ignored: no
    KeyboardInterrupt, and nothing saved)."""
    signal.signal(signal.SIGINT, signal.default_int_handler)
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
    for stop in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(stop, _stopped)


class StopSignal(BaseException):
    """SIGTERM or SIGHUP arrived: the chat ends as after Ctrl-C, saving what was learned."""


def _stopped(number: int, frame: object) -> None:
    """Leave by raising `StopSignal`, once: a second signal must not cut the saving short. After
    a hang-up the terminal is gone, so what is still printed goes nowhere instead of failing."""
    for stop in (signal.SIGTERM, signal.SIGHUP):
        signal.signal(stop, signal.SIG_IGN)
    if number == signal.SIGHUP:
        nowhere = os.open(os.devnull, os.O_WRONLY)
        for stream in (sys.stdout, sys.stderr):
            with suppress(OSError, ValueError):
                stream.flush()
            os.dup2(nowhere, stream.fileno())
        os.close(nowhere)
    raise StopSignal(f"{signal.Signals(number).name} received")


def _line_editing() -> None:
    """Readline line editing and history for input(), and Tab completion of the commands."""
    import readline  # importing it switches input() to readline

    words = [f":{name}" for name in ("buttons", "tasks", "why", "save", "help", "quit")]
    readline.set_completer(
        lambda text, state: ([w for w in words if w.startswith(text)] + [None])[state]
    )
    readline.set_completer_delims(" ")
    readline.parse_and_bind("tab: complete")


def add_parser(subparsers: argparse._SubParsersAction) -> None:
    """Register ``leo chat``."""
    chat = subparsers.add_parser("chat", help="teach Leo yourself, typing in a terminal")
    chat.add_argument("--buttons", type=BUTTONS, default="red:OFF,green:ON",
                      help=f"the first trial's buttons, {BUTTONS} (default: red:OFF,green:ON)")
    chat.add_argument("--tasks", help="learned tasks: loaded from this JSON (created for this "
                      "--learner if missing: another learner's run on it is refused), merged "
                      "back into it (locked, atomically) on :save, :quit and exit")
    chat.add_argument("--seed", type=SEED, default=0, help=f"seed, {SEED} (default: 0)")
    chat.add_argument("--learner", type=LEARNER, default="default",
                      help=f"the learner to teach, {LEARNER} (default: default)")
    chat.add_argument("--video", help="film the session offscreen into this .mp4")
    chat.add_argument("--perception", type=PERCEPTION, default="state",
                      help=f"{PERCEPTION_HELP}: {PERCEPTION} (default: state)")
    chat.add_argument("--fast", action="store_true",
                      help="do not pace the simulation to the wall clock")
    chat.add_argument("--verbose", action="store_true",
                      help="show Leo's internal details too (how a cue was performed, a "
                      "motion it could not make)")
    chat.set_defaults(run=run)


def run(args: argparse.Namespace) -> int:
    """Run ``leo chat``; returns the exit code."""
    outputs = plan_outputs({"--tasks": args.tasks, "--video": args.video},
                           inputs={"--tasks": args.tasks}, suffixes={"--video": ".mp4"})
    tasks = outputs.get("--tasks")
    learner = build(args.learner, args.seed)
    if tasks is not None:
        start_from(learner, tasks.target, set(PRIMITIVES.values()))
    _take_signals()
    _line_editing()
    with ExitStack() as stack:
        video = None
        if "--video" in outputs:
            temporary = stack.enter_context(outputs["--video"].staged())
            video = VideoRecorder(temporary, *VIDEO, progress=False)
            stack.callback(video.close)
        live = LiveSession(learner=learner, seed=args.seed, name="leo chat",
                           description="taught live at a terminal", video=video,
                           pace=None if args.fast else 1.0, log=lambda e: chat.show(e),
                           perception=args.perception)
        chat = Chat(live, tasks, _print, verbose=args.verbose)
        chat.start(args.buttons)
        chat.loop(input)
        code = chat.finish()
    if video is not None:
        _print(f"video: {args.video} ({video.frames} frames)")
    return code

