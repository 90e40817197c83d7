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
QUICK = ("Let's learn …", "… is done", "Do …", "Good!", "Not quite")
"""The quick phrases; "…" stands for the task box's name."""
TENTATIVE = 0.5
"""Below this confidence Leo acts tentatively (the paper's rule), and the bar says so."""

STYLE = """<style>
.leo-box{font:13px/1.35 system-ui,sans-serif}
.leo-scroll{display:flex;flex-direction:column-reverse;max-height:150px;overflow-y:auto;
  background:#f6f6f8;border-radius:4px}
.leo-transcript{font:12px/1.3 ui-monospace,monospace;white-space:pre-wrap;overflow-wrap:anywhere;
  margin:0;padding:4px}
.leo-bar{position:relative;height:18px;margin:3px 0;background:#e8e8ee;border-radius:3px}
.leo-bar>span{position:absolute;left:0;top:0;bottom:0;background:#4c8bf5;border-radius:3px}
.leo-bar>label{position:relative;padding-left:4px;font-size:11px;white-space:nowrap}
.leo-error{color:#b00020;font-weight:600}
.leo-cue{font-size:15px}
.leo-question{font-size:20px;font-weight:700;line-height:1.25;margin:6px 0;padding:8px;
  background:#fff4d6;border-left:5px solid #f0a500;border-radius:4px}
.leo-says{font-size:15px;margin:4px 0;padding:6px;background:#eef4ff;border-radius:4px}
.leo-hint{color:#444;font-style:italic}
</style>"""
ORDER = {"status": 0, "error": 1, "leo": 2, "answers": 3, "suggestions": 4, "hint": 5,
         "teach": 6, "trial": 7, "hypotheses": 8, "transcript": 9, "files": 10}
"""Where each part sits in the panel, top first: Leo's question and its answers right under
the status line, in view without scrolling."""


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
    """One tab's GUI: status, Leo's cue and question with its answers, what Leo would
    understand after words it did not, a hint, text box, quick phrases, trial set-up,
    hypotheses, transcript, files.

    Args:
        gui: The tab's own GUI (``client.gui``).
        handlers: What the controls call.
    """

    def __init__(self, gui: viser.GuiApi, handlers: Handlers) -> None:
        self._gui = gui
        self._handlers = handlers
        self._status = gui.add_html(self._box("Starting…"), order=ORDER["status"])
        self._error = gui.add_html("", order=ORDER["error"])
        self._leo = gui.add_html(self._box(_leo_block(None, None, None)), order=ORDER["leo"])
        self._answers: viser.GuiButtonGroupHandle | None = None
        self._suggestions: viser.GuiButtonGroupHandle | None = None
        self._offered: tuple[tuple[str, ...], tuple[str, ...]] = ((), ())
        self._question: str | None = None
        self._hint = gui.add_html("", order=ORDER["hint"])
        with gui.add_folder("Teach", order=ORDER["teach"]):
            self.words = gui.add_text("Teacher says", "", hint="e.g. Press this; @1 points")
            gui.add_button("Say", icon=viser.Icon.MESSAGE).on_click(
                lambda _: handlers.say(self.words.value))
            self._pointing = gui.add_html(self._box("Click a button in the scene to point."))
            self.task = gui.add_text("Task", DEFAULT_TASK)
            gui.add_button_group("Quick", QUICK).on_click(
                lambda event: handlers.say(quick_phrase(event.target.value, self.task.value)))
        with gui.add_folder("Trial", order=ORDER["trial"]):
            self.buttons = gui.add_text("Buttons", DEFAULT_BUTTONS, hint="colour:state, left first")
            gui.add_button("New trial").on_click(lambda _: handlers.new_trial(self.buttons.value))
        self._hypotheses = gui.add_html("", order=ORDER["hypotheses"])
        with gui.add_folder("Transcript", order=ORDER["transcript"]):
            self._transcript = gui.add_html("")
        with gui.add_folder("Files", order=ORDER["files"]):
            gui.add_button("Download report").on_click(lambda _: handlers.download_report())
            gui.add_button("Download tasks").on_click(lambda _: handlers.download_tasks())
            if handlers.save_tasks is not None:
                gui.add_button("Save tasks").on_click(lambda _: handlers.save_tasks())

    def status(self, text: str) -> None:
        """The line at the top: the session, the trial, what Leo is doing."""
        self._status.content = self._box(html.escape(text))

    def error(self, text: str | None) -> None:
        """Show an error (None clears it)."""
        shown = "" if text is None else f'<div class="leo-error">{html.escape(text)}</div>'
        self._error.content = self._box(shown) if shown else ""

    def pointing(self, text: str) -> None:
        self._pointing.content = self._box(html.escape(text))

    def transcript(self, events: Sequence[Event], during_turn: bool = True) -> None:
        """Redraw the transcript (the last lines, the newest kept in view) and Leo's block; while
        Leo acts, a question it just asked is shown large at once."""
        lines = "\n".join(html.escape(str(e)) for e in events[-TRANSCRIPT_LINES:])
        self._transcript.content = self._box(
            f'<div class="leo-scroll"><pre class="leo-transcript">{lines}</pre></div>')
        cues = [e for e in events if e.who is Who.LEO and e.kind is Kind.CUE]
        said = [e for e in events if e.who is Who.LEO and e.kind in (Kind.SPEECH, Kind.QUESTION)]
        question = self._question
        if during_turn and said and said[-1].kind is Kind.QUESTION:
            question = said[-1].text
        self._leo.content = self._box(_leo_block(
            cues[-1].text if cues else None, said[-1] if said else None, question))

    def show(self, events: Sequence[Event], beliefs: Beliefs, question: str | None = None,
             answers: Sequence[str] = (), suggestions: Sequence[str] = (), hint: str = "") -> None:
        """Redraw everything from the session's state after a turn: the question Leo waits on
        (large) with buttons for its answers, the phrases Leo would understand after words it
        did not, the hint, the hypotheses and the transcript."""
        self._question = question
        self.transcript(events, during_turn=False)
        self._hypotheses.content = self._box(hypothesis_bars(beliefs))
        self._hint.content = self._box(f'<div class="leo-hint">{html.escape(hint)}</div>')
        self._offer(tuple(answers) if question else (), tuple(suggestions))

    def _offer(self, answers: tuple[str, ...], suggestions: tuple[str, ...]) -> None:
        """Buttons for the answers and the suggestions, made anew when they change."""
        if (answers, suggestions) == self._offered:
            return
        self._offered = (answers, suggestions)
        for handle in (self._answers, self._suggestions):
            if handle is not None:
                handle.remove()
        self._answers = self._group("Answer", answers, ORDER["answers"])
        self._suggestions = self._group("Did you mean", suggestions, ORDER["suggestions"])

    def _group(self, label: str, options: tuple[str, ...], order: int):
        if not options:
            return None
        group = self._gui.add_button_group(label, options, order=order)
        group.on_click(lambda event: self._handlers.say(event.target.value))
        return group

    @staticmethod
    def _box(content: str) -> str:
        return f'{STYLE}<div class="leo-box">{content}</div>'


def _leo_block(cue: str | None, said: Event | None, question: str | None) -> str:
    """Leo's current cue, and the question it waits on (large) or its last words."""
    shown = f"[{cue}]" if cue else "—"
    block = (f'<div class="leo-cue"><b>Leo:</b> <span class="leo-current-cue">'
             f"{html.escape(shown)}</span></div>")
    if question:
        block += f'<div class="leo-question">Leo asks: {html.escape(question)}</div>'
    elif said is not None and said.kind is Kind.SPEECH:
        block += f'<div class="leo-says">Leo says: {html.escape(said.text)}</div>'
    return block


def hypothesis_bars(beliefs: Beliefs) -> str:
    """The top hypotheses of the task in focus as bars of their posterior, with the confidence."""
    if beliefs.task is None:
        return "<i>No hypotheses yet.</i>"
    if beliefs.confidence is None:
        return (f"<b>{html.escape(beliefs.task)}</b>: no hypotheses until the lesson is done "
                f"(“{html.escape(beliefs.task)} is done”).")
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
