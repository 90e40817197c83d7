"""The page's controls and read-outs for one tab: what the teacher types and clicks, what Leo shows.

The panel only draws and forwards: every control calls one of the handlers it is given (the tab
checks the input and runs it), and every read-out is redrawn from the session's state by
:meth:`Panel.show`. Text from the page or the transcript is HTML-escaped before it is drawn.
"""

import html
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import viser

from leo.interaction.live import Beliefs
from leo.vocabulary.transcript import Event, HypothesisSummary, Kind, Who

TRANSCRIPT_LINES = 80
"""The most recent transcript lines the page shows (the report keeps them all)."""
DEFAULT_TASK = "buttons-on"
DEFAULT_BUTTONS = "red:OFF,green:ON"
QUICK = ("Let's learn …", "… is done", "Do …", "Good!", "Not quite", "Yes", "No")
"""The quick phrases; "…" stands for the task box's name."""
TENTATIVE = 0.5
"""Below this confidence Leo acts tentatively (the paper's rule), and the bar says so."""

STYLE = """<style>
.leo-box{font:13px/1.35 system-ui,sans-serif}
.leo-transcript{font:12px/1.3 ui-monospace,monospace;white-space:pre-wrap;max-height:260px;
  overflow-y:auto;margin:0;padding:4px;background:#f6f6f8;border-radius:4px}
.leo-bar{position:relative;height:18px;margin:3px 0;background:#e8e8ee;border-radius:3px}
.leo-bar>span{position:absolute;left:0;top:0;bottom:0;background:#4c8bf5;border-radius:3px}
.leo-bar>label{position:relative;padding-left:4px;font-size:11px;white-space:nowrap}
.leo-error{color:#b00020;font-weight:600}
.leo-cue{font-size:15px}
</style>"""


@dataclass(frozen=True)
class Handlers:
    """What the panel's controls call; each gets the page's raw value."""

    say: Callable[[str], None]
    new_trial: Callable[[str], None]
    download_report: Callable[[], None]
    download_tasks: Callable[[], None]
    save_tasks: Callable[[], None] | None


def quick_phrase(label: str, task: str) -> str:
    """The words of a quick button: "…" replaced by the task's name."""
    return label.replace("…", task.strip()).strip()


class Panel:
    """One tab's GUI: text box, quick phrases, trial set-up, cue, hypotheses, transcript, files.

    Args:
        gui: The tab's own GUI (``client.gui``).
        handlers: What the controls call.
    """

    def __init__(self, gui: viser.GuiApi, handlers: Handlers) -> None:
        self._gui = gui
        self._status = gui.add_html(self._box("Starting…"))
        self._error = gui.add_html("")
        with gui.add_folder("Teach"):
            self.words = gui.add_text("Teacher says", "", hint="e.g. Press this; @1 points")
            gui.add_button("Say", icon=viser.Icon.MESSAGE).on_click(
                lambda _: handlers.say(self.words.value))
            self._pointing = gui.add_html(self._box("Click a button in the scene to point."))
            self.task = gui.add_text("Task", DEFAULT_TASK)
            gui.add_button_group("Quick", QUICK).on_click(
                lambda event: handlers.say(quick_phrase(event.target.value, self.task.value)))
        with gui.add_folder("Trial"):
            self.buttons = gui.add_text("Buttons", DEFAULT_BUTTONS, hint="colour:state, left first")
            gui.add_button("New trial").on_click(lambda _: handlers.new_trial(self.buttons.value))
        self._cue = gui.add_html("")
        self._hypotheses = gui.add_html("")
        with gui.add_folder("Transcript"):
            self._transcript = gui.add_html("")
        with gui.add_folder("Files"):
            gui.add_button("Download report").on_click(lambda _: handlers.download_report())
            gui.add_button("Download tasks").on_click(lambda _: handlers.download_tasks())
            if handlers.save_tasks is not None:
                gui.add_button("Save tasks").on_click(lambda _: handlers.save_tasks())

    def status(self, text: str) -> None:
        """The line at the top: the session, the trial, whether Leo is busy."""
        self._status.content = self._box(html.escape(text))

    def error(self, text: str | None) -> None:
        """Show an error (None clears it)."""
        shown = "" if text is None else f'<div class="leo-error">{html.escape(text)}</div>'
        self._error.content = self._box(shown) if shown else ""

    def pointing(self, text: str) -> None:
        self._pointing.content = self._box(html.escape(text))

    def show(self, events: Sequence[Event], beliefs: Beliefs) -> None:
        """Redraw the cue, the hypotheses and the transcript from the session's state."""
        cues = [e for e in events if e.who is Who.LEO and e.kind is Kind.CUE]
        cue = f"[{cues[-1].text}]" if cues else "—"
        self._cue.content = self._box(
            f'<div class="leo-cue"><b>Leo:</b> <span class="leo-current-cue">'
            f"{html.escape(cue)}</span></div>")
        self._hypotheses.content = self._box(hypothesis_bars(beliefs))
        lines = "\n".join(html.escape(str(e)) for e in events[-TRANSCRIPT_LINES:])
        self._transcript.content = self._box(f'<pre class="leo-transcript">{lines}</pre>')

    @staticmethod
    def _box(content: str) -> str:
        return f'{STYLE}<div class="leo-box">{content}</div>'


def hypothesis_bars(beliefs: Beliefs) -> str:
    """The top hypotheses of the task in focus as bars of their posterior, with the confidence."""
    if beliefs.task is None or beliefs.confidence is None:
        return "<i>No task yet: say “Let's learn buttons-on”.</i>"
    tentative = " (tentative)" if beliefs.confidence < TENTATIVE else ""
    rows = [f"<b>{html.escape(beliefs.task)}</b>: confidence "
            f'<span class="leo-confidence">{beliefs.confidence:.2f}</span>{tentative}']
    for hypothesis, posterior in beliefs.top:
        summary = HypothesisSummary.of(hypothesis)
        shown = f"[{summary.executable}] {summary.goal_words()}"
        rows.append(
            f'<div class="leo-bar" data-posterior="{posterior:.4f}">'
            f'<span style="width:{100 * posterior:.1f}%"></span>'
            f"<label>{posterior:.2f} {html.escape(shown)}</label></div>")
    if not beliefs.top and beliefs.best is not None:  # a learner with no hypotheses to show
        summary = HypothesisSummary.of(beliefs.best)
        shown = f"[{summary.executable}] {summary.goal_words()}"
        rows.append(f"<div>acts on {html.escape(shown)}</div>")
    return "".join(rows)
