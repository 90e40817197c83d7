"""The web server of ``leo serve``: one teaching session per browser tab, at most four at once.

viser serves the page (its three.js client, built into the package: nothing is fetched at run
time) and carries every message over one websocket per tab. A tab that connects while four
sessions run is told to wait and gets the first slot that frees; a tab that closes, or whose
session crashed, frees its slot. viser runs the connect and disconnect callbacks on a thread
pool, so a tab's disconnect can be handled before its connect: the registry remembers such a
tab as gone, and its late connect opens nothing. Nothing the page sends names a file: the only
file the server touches is the ``tasks`` file it was started with.
"""

import functools
import html
import threading
import time
import traceback
from pathlib import Path

import mink  # noqa: F401 (the IK stack imported once here, before any tab's thread needs it)
import viser

from learning.errors import LearningError
from leo.errors import LeoError
from leo.web.microphone import Microphones
from leo.web.tab import Tab

MAX_SESSIONS = 4
"""Teaching sessions at once: each runs physics paced to the wall clock on this 2-core machine."""
STOP_WAIT = 10.0
"""Seconds a stopping server waits in all for its sessions to stop and save their tasks."""
WAIT = ("<b>All {n} teaching sessions are in use.</b> This tab waits and starts as soon as one "
        "of them closes.")


class LeoServer:
    """Serves the teaching page and keeps one :class:`~leo.web.tab.Tab` per connected tab.

    Args:
        host: The address to listen on (127.0.0.1: this machine only).
        port: The port (0: any free port; viser moves up from a busy one).
        tasks: The task file every session starts from and saves into, if any.
        max_sessions: Sessions at once; later tabs wait.
        perception: How Leo perceives in every session (``state`` or ``vision``).
        learner: The learner every session teaches (``leo.learners``: a name or
            ``module:factory``).
    """

    def __init__(
        self,
        host: str = "127.0.0.1",
        port: int = 8000,
        tasks: Path | None = None,
        max_sessions: int = MAX_SESSIONS,
        perception: str = "state",
        learner: str = "default",
    ) -> None:
        self.tasks = tasks
        self.perception = perception
        self.learner = learner
        self.max_sessions = max_sessions
        self.tabs: dict[int, Tab] = {}
        self.waiting: dict[int, tuple[viser.ClientHandle, viser.GuiHtmlHandle]] = {}
        self._present: set[int] = set()
        """Tabs whose connect was handled and whose disconnect was not yet."""
        self._gone: set[int] = set()
        """Tabs whose disconnect was handled before their connect."""
        self._stopped = False
        self._closing: list[Tab] = []
        """Tabs closed while serving whose session may still be stopping (a stop waits for them)."""
        self._lock = threading.Lock()
        self._started = 0
        self.host = host
        self.microphones = Microphones(host)
        self._microphone_of: dict[int, str] = {}
        self.viser = viser.ViserServer(host=host, port=port, label="Leo", verbose=False)
        self.viser.gui.configure_theme(show_share_button=False, control_width="large")
        self.viser.on_client_connect(self._connect)
        self.viser.on_client_disconnect(self._disconnect)

    @property
    def port(self) -> int:
        """The port the server listens on."""
        return self.viser.get_port()

    def stop(self, timeout: float = STOP_WAIT) -> list[Tab]:
        """Close every session, wait at most ``timeout`` s in all for them to save their tasks,
        and stop serving; return the sessions that did not finish in time."""
        with self._lock:
            self._stopped = True
            tabs = list(self.tabs.values())
            self.tabs.clear()
            self.waiting.clear()
            closing, self._closing = self._closing, []
        for tab in tabs:
            tab.close()
        tabs += closing
        deadline = time.monotonic() + timeout
        late = [tab for tab in tabs if not tab.finished(max(0.0, deadline - time.monotonic()))]
        self.microphones.stop()
        self.viser.stop()
        return late

    def _connect(self, client: viser.ClientHandle) -> None:
        with self._lock:
            if client.client_id in self._gone or self._stopped:
                self._gone.discard(client.client_id)
                return
            self._present.add(client.client_id)
            if len(self.tabs) >= self.max_sessions:
                notice = client.gui.add_html(WAIT.format(n=self.max_sessions))
                self.waiting[client.client_id] = (client, notice)
                return
            self._open(client)

    def _disconnect(self, client: viser.ClientHandle) -> None:
        with self._lock:
            if client.client_id not in self._present:
                self._gone.add(client.client_id)  # its connect is still to come
                return
            self._present.discard(client.client_id)
            self.waiting.pop(client.client_id, None)
            tab = self.tabs.pop(client.client_id, None)
            if tab is not None:
                self._close(tab)
            self.microphones.detach(self._microphone_of.pop(client.client_id, ""))
            self._admit()

    def _crashed(self, tab: Tab) -> None:
        """A session crashed: its tab keeps the message, its slot goes to a waiting tab."""
        with self._lock:
            if self.tabs.get(tab.client.client_id) is tab:
                del self.tabs[tab.client.client_id]
                self._close(tab)
                self._admit()

    def _close(self, tab: Tab) -> None:
        """Close a tab and keep it until its session stopped (the lock is held)."""
        tab.close()
        self._closing = [t for t in self._closing if not t.finished(0.0)] + [tab]

    def _listen(self, tab: Tab) -> None:
        """Give a tab its microphone (leo.web.microphone): heard words are said, a failure is
        the hand-to-ear cue."""

        def heard(hearing) -> None:
            if hearing.act is not None:
                tab.say(hearing.hypothesis)
            else:
                tab.missed(hearing.error.reason if hearing.error else "nothing was heard")

        token, frame = self.microphones.attach(
            heard, lambda: {*tab.session.learner.tasks, *_lesson_tasks()}, self.host)
        self._microphone_of[tab.client.client_id] = token
        tab.client.gui.add_html(frame)

    def _admit(self) -> None:
        """Give free slots to the tabs waiting longest (the lock is held)."""
        while self.waiting and len(self.tabs) < self.max_sessions and not self._stopped:
            client_id = next(iter(self.waiting))
            client, notice = self.waiting.pop(client_id)
            notice.remove()
            self._open(client)

    def _open(self, client: viser.ClientHandle) -> None:
        """Start a session for a tab (the lock is held); a failure stays in that tab."""
        self._started += 1
        try:
            tab = self.tabs[client.client_id] = Tab(client, self._started, self.tasks,
                                                    self._crashed, self.perception, self.learner)
            self._listen(tab)
        except (LeoError, LearningError) as error:  # the task file, broken meanwhile, say
            client.gui.add_html(f"<b>This session could not start:</b> {html.escape(str(error))}")
        except Exception:  # a crash while starting one session must not stop the server
            traceback.print_exc()
            client.gui.add_html("<b>This session could not start</b> (see the server's log).")


@functools.cache
def _lesson_tasks() -> frozenset[str]:
    """The task names of the built-in lessons: the microphone hears them from the start."""
    from leo.scenarios.format import builtin_scenarios
    from leo.speech.ear import lesson_tasks

    return frozenset(name for scenario in builtin_scenarios() for name in lesson_tasks(scenario))
