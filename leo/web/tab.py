"""One browser tab's teaching session: its own world, Leo, learner, scene and panel.

The page's input is checked here, in the thread that received it, before anything is queued:
an utterance of more than 500 characters, a click that is not a ray from near the scene with a
unit direction or that hits no button, a slot that is not a button of this trial, a bad button
list: each gets an error on the page and changes nothing. Accepted input becomes a turn of the
:class:`~leo.interaction.live.LiveSession` run on this tab's own worker thread, so the physics
of one tab never blocks the page or another tab. A :class:`~leo.errors.LeoError` from a turn is
shown on the page and the session goes on; as is a :class:`~learning.errors.LearningError` (a
task file that cannot be saved, say); any other exception is a crash of this session only: it
is shown and logged, and the tab is closed so its slot frees (what it learned is saved).
Closing a tab stops its physics at the next step.
"""

import argparse
import copy
import json
import re
import tempfile
import threading
import traceback
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout
from pathlib import Path

import mujoco
import numpy as np
import viser

from learning.errors import LearningError
from learning.learners.protocol import Learner
from leo.arguments import buttons_list
from leo.errors import LeoError
from leo.interaction.agent import PRIMITIVES
from leo.interaction.live import MAX_TEXT, LiveSession
from leo.learners import build
from leo.vocabulary.dialog import Answer, phrase
from leo.vocabulary.transcript import Event, Kind, Who, printable
from leo.web.panel import DEFAULT_BUTTONS, Handlers, Panel
from leo.web.scene import SceneView

PACE = 1.0
"""Sim time runs at wall time: a person watches Leo act as it would in a room."""
MAX_QUEUED = 4
"""The most turns a tab may have waiting behind the one Leo is acting out."""
MAX_REACH = 100.0
"""How far from the scene's origin a click's ray may start, in m (the camera's far plane)."""
RAY_TOLERANCE = 1e-3
"""How far from 1 the length of a click's direction may be (the page sends unit vectors)."""
POINTED = re.compile(r"@(\d+)\s+(.*)", re.DOTALL)
"""An utterance with its pointing typed in, as in leo chat: "@1 Press this"."""


class PageError(LeoError):
    """Input from the page that is refused; the message says what and why."""


class TabClosed(Exception):  # noqa: N818 (a signal, not an error: the tab went away)
    """Raised into the physics of a tab that closed, to stop its turn at the next step."""


class Tab:
    """One tab's session, driven by the page.

    Args:
        client: The tab.
        number: The session's number, shown on the page.
        tasks: The task file to start from and save to, if the server has one.
        on_crash: Called (from the worker) when the session crashed, to free its slot.
        perception: How Leo perceives (``state`` or ``vision``).
        learner: The learner to teach (``leo.learners``: a name or ``module:factory``).
    """

    def __init__(
        self,
        client: viser.ClientHandle,
        number: int,
        tasks: Path | None = None,
        on_crash: Callable[["Tab"], None] = lambda tab: None,
        perception: str = "state",
        learner: str = "default",
    ) -> None:
        self.client = client
        self.number = number
        self.tasks = tasks
        self.crashed: str | None = None
        self.last_error: str | None = None
        self._on_crash = on_crash
        self._closed = threading.Event()
        self._finished: Future | None = None
        self._queued = 0
        self._queue_lock = threading.Lock()
        self._point: int | None = None
        self._worker = ThreadPoolExecutor(1, thread_name_prefix=f"leo-tab-{number}")
        self.view = SceneView(client)
        self.panel = Panel(client.gui, Handlers(
            say=self.say, new_trial=self.new_trial, download_report=self.download_report,
            download_tasks=self.download_tasks,
            save_tasks=self.save_tasks if tasks is not None else None))
        client.scene.on_click()(lambda event: self.click(event.ray_origin, event.ray_direction))
        taught = build(learner, number)
        if tasks is not None and tasks.exists():
            taught.restore(tasks, primitives=set(PRIMITIVES.values()))
        self.session = LiveSession(learner=taught, name="leo serve", on_step=self._on_step,
                                   pace=PACE, perception=perception, log=self._on_event)
        self.new_trial(DEFAULT_BUTTONS)

    # -- the page's input ---------------------------------------------------------------------

    def say(self, text: object) -> None:
        """The teacher's words; "@N words" points at slot N, else at the button last clicked."""
        if not self._accept(lambda: _checked_text(text)):
            return
        point = self._point
        match = POINTED.fullmatch(text.strip())
        if match is not None:
            point, text = int(match.group(1)), match.group(2)
        world = self.session.world
        if point is not None and (world is None or point >= world.n_buttons):
            shown = f"0 to {world.n_buttons - 1}" if world is not None else "none yet"
            self._refuse(f"@{point}: there is no button {point} here ({shown})")
            return
        self._point = None
        self.view.mark(point)  # the ring stays on the pointed button until the next utterance
        self.panel.pointing("Click a button in the scene to point.")
        self._submit(f"say {text!r}", lambda: self.session.say(text, point))

    def missed(self, reason: str) -> None:
        """The microphone heard something it could not make out: Leo's hand-to-ear cue."""
        if self.session.in_trial:
            self._submit("not understood", lambda: self.session.pass_turn(missed=reason))

    def new_trial(self, text: object) -> None:
        """A new trial with the buttons of "red:OFF,green:ON"."""
        buttons = self._accept(lambda: _checked_buttons(text))
        if buttons:
            self._point = None
            self._submit(f"new trial {text}", lambda: self.session.new_trial(buttons))

    def click(self, origin: object, direction: object) -> None:
        """A click in the scene: the button its ray hits becomes what the teacher points at."""
        ray = self._accept(lambda: _checked_ray(origin, direction))
        if not ray:
            return
        slot = self.view.pick(*ray)
        if slot is None:
            self._refuse("the click hit no button; click on a button's cap to point at it")
            return
        self._point = slot
        self.view.mark(slot)
        color = self.session.world.buttons[slot].color
        self.panel.error(None)
        self.panel.pointing(f"Pointing at button {slot} ({color}): say e.g. “Press this”.")

    def download_report(self) -> None:
        """Send the session's report JSON to the tab (after the turn in progress)."""
        self._submit("download the report", lambda: self._send(
            "leo-report.json", json.dumps(self.session.report(), indent=1).encode()))

    def download_tasks(self) -> None:
        """Send the learned tasks, in the task-file format, to the tab."""
        self._submit("download the tasks", lambda: self._send(
            "leo-tasks.json", _tasks_file(self.session.learner)))

    def save_tasks(self) -> None:
        """Merge the learned tasks into the server's task file (locked, atomically)."""
        self._submit("save the tasks", lambda: self._saved(self.session.learner.save(self.tasks)))

    # -- the session's life ---------------------------------------------------------------------

    def close(self) -> None:
        """The tab went away: stop its physics at the next step, save, free the worker."""
        if self._closed.is_set():
            return
        self._closed.set()
        self._finished = self._worker.submit(self._finish)
        self._worker.shutdown(wait=False)

    def finished(self, timeout: float) -> bool:
        """Wait at most ``timeout`` s for a closed tab to stop and save; whether it did."""
        if self._finished is None:
            return False
        try:
            self._finished.result(timeout)
        except FutureTimeout:
            return False
        return True

    def wait(self) -> None:
        """Block until every queued turn has run (for tests and shutdown)."""
        self._worker.submit(lambda: None).result()

    def _finish(self) -> None:
        """Merge what this session learned into the task file, after a crash too: the tasks it
        finished are whole (a lesson left open is not one), and the save refuses a file the next
        run could not load."""
        if self.tasks is not None:
            try:
                self.session.learner.save(self.tasks)
            except (LeoError, LearningError) as error:
                print(printable(f"leo serve: session {self.number}: tasks not saved: {error}"))
            except Exception:  # one session's failed save must not stop the others' or the stop
                traceback.print_exc()
                print(f"leo serve: session {self.number}: tasks not saved")

    def _on_event(self, event: Event) -> None:
        """A transcript event as it happens (on the worker, the sim paced to the wall clock):
        onto the page at once, and into the status line."""
        if self._closed.is_set():
            return
        self.panel.transcript(self.session.events)
        if event.who is Who.LEO and event.kind in (Kind.ACTION, Kind.CUE, Kind.SPEECH):
            shown = f"[{event.text}]" if event.kind is Kind.CUE else event.text
            self._status(busy=True, doing=shown)
        self.client.flush()

    def _on_step(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        if self._closed.is_set():
            raise TabClosed
        if self.view.world is not self.session.world:
            self.view.show(self.session.world)
        self.view.on_step(model, data)

    def _submit(self, what: str, action: Callable[[], object]) -> None:
        with self._queue_lock:
            if self._queued > MAX_QUEUED:
                self._refuse(f"Leo is still busy with {self._queued} things; wait a moment")
                return
            self._queued += 1
        self.panel.error(None)
        self._status(busy=True)
        self._worker.submit(self._run, what, action)

    def _run(self, what: str, action: Callable[[], object]) -> None:
        try:
            if self._closed.is_set() or self.crashed is not None:
                return
            action()
        except TabClosed:
            return
        except (LeoError, LearningError) as error:
            self._refuse(f"{what}: {error}")
        except Exception as error:  # a crash of this session, never of the server
            self.crashed = f"{type(error).__name__}: {error}"
            traceback.print_exc()
            self._refuse(f"This session crashed ({self.crashed}). Reload the page for a new one.")
            self._on_crash(self)
            return
        finally:
            with self._queue_lock:
                self._queued -= 1
        session = self.session
        self.panel.show(session.events, session.beliefs(), session.question, self._answers(),
                        session.suggestions, self.hint())
        self._status(busy=False)

    def hint(self) -> str:
        """What to say next, from the session's state."""
        session, learner = self.session, self.session.learner
        if session.question is not None:
            return "Leo waits for your answer: click one above, or type it."
        if session.suggestions:
            return "Leo did not catch that: click what you meant above, or say it another way."
        if learner.teaching is not None:
            task = learner.teaching
            return (f"Teaching {task}: show it (“Press the red button”, or click a button and "
                    f"say “Press this”), then say “{task} is done”.")
        if session.feedback_pending:
            return "Did Leo do it right? Say “Good!”, or “Not quite” and show the rest."
        if learner.tasks:
            task = next(reversed(learner.tasks))
            return (f"Say “Do {task}” to see what Leo learned (try a new trial's buttons), or "
                    "“Let's learn …” for another task.")
        return "Say “Let's learn buttons-on” to start a lesson."

    def _answers(self) -> list[str]:
        """The answers to the question Leo waits on: yes, no, and "only the …" for each value
        of the feature it is about (the colour, unless it asked about another) on this table."""
        if self.session.question is None:
            return []
        about = self.session.question_about
        feature = about if about in ("color", "location") else "color"
        values = dict.fromkeys(b[feature] for b in self.session.world_beliefs() if feature in b)
        return [phrase(Answer(agree=True)), phrase(Answer(agree=False))] + [
            phrase(Answer(agree=False, only=(feature, value))) for value in values]

    def _status(self, busy: bool, doing: str | None = None) -> None:
        state = "your turn"
        if busy and self._queued:
            state = f"Leo is acting: {doing}" if doing else "Leo is acting…"
        self.panel.status(f"Session {self.number} · trial {self.session.trial_index} · "
                          f"sim {self.session.time:.1f} s · {state}")

    def _accept(self, check: Callable[[], object]) -> object:
        """Run an input check; on a PageError show it and return None."""
        if self.crashed is not None:
            self._refuse(f"This session crashed ({self.crashed}). Reload the page for a new one.")
            return None
        try:
            return check()
        except PageError as error:
            self._refuse(str(error))
            return None

    def _refuse(self, message: str) -> None:
        self.last_error = message
        self.panel.error(message)

    def _send(self, filename: str, content: bytes) -> None:
        self.client.send_file_download(filename, content, save_immediately=True)

    def _saved(self, result) -> None:
        self.client.add_notification("Tasks saved", str(result), auto_close_seconds=6.0)


def _checked_text(text: object) -> str:
    if not isinstance(text, str):
        raise PageError(f"the words must be text, got {type(text).__name__}")
    if not text.strip():
        raise PageError("say something first: the text box is empty")
    if len(text) > MAX_TEXT:
        raise PageError(f"that is {len(text)} characters; at most {MAX_TEXT}, please")
    return text


def _checked_buttons(text: object):
    if not isinstance(text, str) or len(text) > MAX_TEXT:
        raise PageError("buttons: expected a short list like red:OFF,green:ON")
    try:
        return buttons_list()(text)
    except argparse.ArgumentTypeError as error:
        raise PageError(f"buttons: {error}") from None


def _checked_ray(origin: object, direction: object) -> tuple[np.ndarray, np.ndarray]:
    """A click's ray as the page sends it: from the camera (near the scene), a unit direction
    (MuJoCo's ray cast ends the process on a direction it cannot normalise)."""
    try:
        ray = np.array(origin, dtype=float), np.array(direction, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise PageError("a click must be a ray of two 3-vectors") from None
    if any(v.shape != (3,) or not np.isfinite(v).all() for v in ray):
        raise PageError("a click must be a ray of two finite 3-vectors")
    origin, direction = ray
    if np.abs(origin).max() > MAX_REACH or np.linalg.norm(origin) > MAX_REACH:
        raise PageError(f"a click's ray must start within {MAX_REACH:g} m of the scene")
    if np.abs(direction).max() > 2.0 or abs(np.linalg.norm(direction) - 1.0) > RAY_TOLERANCE:
        raise PageError("a click's ray must have a unit direction")
    return ray


def _tasks_file(learner: Learner) -> bytes:
    """The learner's tasks as a task file's bytes, saved by a copy of it (so the learner's own
    record of what its task file holds is left alone)."""
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "tasks.json"
        copy.deepcopy(learner).save(path)
        return path.read_bytes()
