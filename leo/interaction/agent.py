"""Leo the agent: turn-taking, the social cues of Table I, and the learner in the loop.

Each utterance the teacher makes is heard (or not: then the hand-to-ear cue and the teacher
repeats), turned into a dialog act and answered with the cue Table I gives it, executed as a
gesture in physics and logged with its sim time:

=============================  ==================================  =============================
context                        Leo's expression                    intention
=============================  ==================================  =============================
human points to object         looks at object                     shows object of attention
executing an action            looks at object                     shows object of attention
"Let's learn task X"           subtle nod                          confirms start of task X
"Task X is done"               subtle nod                          confirms end of task X
any speech                     perks ears                          conveys that Leo is listening
unconfident task execution     glances to teacher                  conveys uncertainty
completion of demonstration    perks ears, leans forward           solicits feedback
"Can you ...?"                 performs, or nods / shakes head     communicates task knowledge
"Do task X"                    performs X                          demonstrates hypothesis for X
"Do task X", X already holds   nods, says "X is already done"      tells done from not understood
task done; "Not quite"         subtle nod                          confirms, expects refinement
task done; "No, this one"      looks at it, subtle nod             as "Not quite"; not the others
task done; "Good!"             nods                                confirms task hypothesis
turn-taking                    makes / breaks eye contact          frames turns
=============================  ==================================  =============================
"""

from collections.abc import Callable

import numpy as np

from control import gestures as g
from control.errors import ControlError
from learning import Action, Learner
from learning.errors import LearningError
from learning.questions.question import Question
from leo.interaction import expression
from leo.interaction.actions import ActionRecord, did_not_light
from leo.interaction.asking import Asking, Pending
from leo.interaction.correction import Attempt, Correcting
from leo.interaction.expression import HAND_TO_EAR_LEAN  # noqa: F401  (kept for one release)
from leo.interaction.hearing import Hearing
from leo.interaction.looking import Looking, eyes
from leo.interaction.repair import nearest_phrases, repair_line
from leo.interaction.teacher import TeacherBody
from leo.perception.vision import Vision
from leo.sim.body import Body
from leo.sim.perception import Perception, button_of, object_id, pressed_by_fingertip
from leo.vocabulary.dialog import (
    Answer,
    BeginTask,
    CanYou,
    DialogAct,
    DoAgain,
    DoTask,
    EndTask,
    Good,
    Instead,
    Label,
    LookAt,
    LookAtMe,
    NotQuite,
    ParseError,
    PointAt,
    Press,
    Recognizer,
    Referent,
    Refrain,
    UtteranceError,
)
from leo.vocabulary.transcript import CUES, Event, HypothesisSummary, Kind, Who
from leo.vocabulary.utterance import Utterance

SPEECH_BASE = 0.35
"""Sim time a teacher's utterance takes, plus ``SPEECH_PER_WORD`` per word (s)."""
SPEECH_PER_WORD = 0.12
MAX_REPEATS = 5
"""How often the teacher repeats an utterance Leo did not understand before moving on."""
PRIMITIVES = {Press: "press", LookAt: "look", PointAt: "point"}

class Agent(Asking, Correcting, Hearing):
    """Leo: hears the teacher, answers with Table I's cues, acts, and learns.

    Args:
        learner: The task learner (kept across trials).
        recognizer: The speech recogniser in front of the parser.
        log: Called with every transcript event as it happens.
        perception: ``state`` (read off the simulation) or ``vision`` (:mod:`leo.perception`).
    """

    def __init__(
        self, learner: Learner, recognizer: Recognizer, log: Callable[[Event], None],
        perception: str = "state",
    ) -> None:
        self.learner = learner
        self.recognizer = recognizer
        self._log = log
        self.vision = perception == "vision"
        self.body: Body | None = None
        self.perception: Perception | Vision | None = None
        self.teacher: TeacherBody | None = None
        self.actions: list[ActionRecord] = []
        self.not_understood: list[str] = []
        """The trial's utterances Leo never understood, however often they were repeated."""
        self.feedback_pending = False
        self.confidence: float | None = None
        """The confidence Leo acted on when it last executed a task this trial (None: it did
        not)."""
        self.questions: list[dict] = []
        """The questions Leo asked this trial: ``{"text", "answer"}`` (None: unanswered)."""
        self._asked: list[Question] = []
        self.looking: Looking | None = None  # what Leo does with its eyes (with state: nothing)
        self.suggestions: list[str] = []
        """After words a person said that Leo missed: the nearest phrases it understands."""
        self._pending: Pending | None = None
        self._heard = ""
        self._attempted: str | None = None  # the task last attempted (explorers go on with it)
        self._last_task: str | None = None  # the task last done or taught ("do it again")

    # -- the trial's world --------------------------------------------------------------

    def enter(self, body: Body, pointing_error: float = 0.0, seed: int = 0) -> None:
        """Start a trial in a new world (new buttons, same Leo, same learner), the teacher
        pointing ``pointing_error`` degrees off (directions drawn from ``seed``)."""
        self.body = body
        self.perception, self.looking = eyes(body, self.vision, self.cue, self.note, self.say)
        self.teacher = TeacherBody(body.world, pointing_error, seed)
        self.actions = []
        self.not_understood = []
        self.feedback_pending = False
        self.confidence = None
        self.questions, self._asked = [], []
        self._pending = None
        self._attempt = None
        if not g.is_upright(self._model, self._qpos):  # a trial starts from home
            self._body.perform([self._upright()])

    def beliefs(self) -> dict[str, dict[str, str]]:
        return self._perception.beliefs()

    # -- the teacher's turn -------------------------------------------------------------

    def hear(self, utterance: Utterance, repair: bool = False) -> None:
        """The teacher says one thing (pointing, maybe); Leo answers it. Words it cannot parse
        get the hand-to-ear cue and are repeated, or with ``repair`` (a person teaches) get it
        once and the turn back with the nearest phrases it understands (``suggestions``)."""
        heard = utterance.heard
        self.suggestions = []
        for _ in range(1 if repair else MAX_REPEATS):
            try:
                act = self._again(self._listen(utterance, heard if heard is not None
                                               else utterance.text), utterance.text)
            except UtteranceError as error:
                self.note(f"did not understand {error.utterance!r}: {error.reason}")
                self._hand_to_ear()
                self._relax()
                heard = None
                continue
            self._heard = utterance.text
            try:
                self._respond(act)
            except LearningError as error:
                self.cue("shakes head", g.shake(self._model, self._qpos), self._ears_back())
                self.say(f"I can't: {error}")
            except ControlError as error:  # a cue Leo cannot move into: the session goes on
                self.detail(f"could not move as the answer asked: {error}")
            break
        else:
            self.not_understood.append(utterance.text)
            if repair:  # the nearest phrases Leo understands in this session
                self.suggestions = nearest_phrases(utterance.text, self.beliefs(), self.learner,
                                                   asking=self._pending is not None)
                self.say(repair_line(utterance.text, self.suggestions))
            else:
                self.cue("shakes head", g.shake(self._model, self._qpos), self._ears_back())
                self.say(f"I did not understand {utterance.text!r}, even after {MAX_REPEATS} "
                         "tries; let's go on.")
        self._teacher.rest()
        self._looking.arm_rests()

    def _again(self, act: DialogAct, text: str) -> DialogAct:
        """ "Do it again" (asked or told) as the task Leo last did or was taught; with none (or
        only the one being taught) the words are not understood: Leo asks which task."""
        inner = act.act if isinstance(act, CanYou) else act
        if not isinstance(inner, DoAgain):
            return act
        task = self._last_task
        if task is None or task == self.learner.teaching:
            raise ParseError(text, "there is no task to do again: say which, 'Do TASK'")
        return CanYou(DoTask(task)) if isinstance(act, CanYou) else DoTask(task)

    def say(self, text: str) -> None:
        """Leo speaks (a short report, e.g. that it gave up on a button)."""
        self._log(Event(self._body.time, Who.LEO, Kind.SPEECH, text))

    def note(self, text: str, hypothesis: HypothesisSummary | None = None) -> None:
        """Leo's aside in the transcript (what it perceives or decides)."""
        self._log(Event(self._body.time, Who.LEO, Kind.NOTE, text, hypothesis=hypothesis))

    def detail(self, text: str) -> None:
        """How Leo moved (a front end shows it only when asked)."""
        self._log(Event(self._body.time, Who.LEO, Kind.DETAIL, text))

    def cue(self, name: str, *gestures: g.Gesture) -> None:
        """Log a Table I cue at the current sim time and perform its gestures."""
        assert name in CUES, name
        self._log(Event(self._body.time, Who.LEO, Kind.CUE, name))
        if gestures:
            try:
                self._body.perform(gestures)
            except ControlError as error:  # shown in the transcript; never ends the session
                self.detail(f"could not perform {name!r}: {error}")

    def _teacher_speaks(self, utterance: Utterance, onset: float | None = 0.0,
                        duration: float | None = None) -> None:
        self._log(Event(self._body.time, Who.TEACHER, Kind.SPEECH, utterance.text,
                        act=utterance.act))
        if utterance.point is not None:
            self._teacher.point_at(utterance.point)
        words = len(utterance.text.split())
        speech = SPEECH_BASE + SPEECH_PER_WORD * words if duration is None else duration
        start = self._body.time
        if onset:  # heard through an ear (leo.interaction.hearing): perk when speech began
            self._body.wait(onset)
        if onset is not None:
            self.cue("perks ears", g.perk_ears(self._model, self._qpos),
                     g.blink(self._model, self._qpos))  # a blink as attention turns to the speaker
        self._looking.follow_hand(utterance.point, self._teacher.point_at, MAX_REPEATS)
        pointed = self._perception.pointed_button()
        if pointed is not None:
            self.cue("looks at object", self._look(pointed))
            self._looking.observe()
        remaining = speech - (self._body.time - start)
        if remaining > 0:
            self._body.wait(remaining)

    # -- answering ----------------------------------------------------------------------

    def _respond(self, act: DialogAct) -> None:
        """Answer an act; a negation is never an action: "no" to a question, else a nod."""
        if not isinstance(act, Refrain):
            self._answer(act)
        elif self._pending is not None:
            self._answer(Answer(agree=False))
        else:
            self.cue("subtle nod", g.nod(self._model, self._qpos, "subtle"), self._ears_back())
            self.say(f"All right, I won't {act.words}.")

    def _answer(self, act: DialogAct) -> None:
        if not isinstance(act, Good | NotQuite | Instead | Answer) and not g.is_upright(
                self._model, self._qpos):
            # The teacher moved on from a request without feedback: Leo straightens up first.
            self.feedback_pending = False
            self._body.perform([self._upright()])
        pending, self._pending = self._pending, None
        act = self._as_answer(act, pending.question if pending is not None else None)
        if pending is not None and isinstance(act, Answer):
            self._take_answer(pending, act)
            return
        if pending is not None:  # the teacher moved on: the question stays unanswered
            self.learner.answer(pending.question, None)
        if isinstance(act, Answer):
            self.note("there was no question to answer")
        elif isinstance(act, BeginTask):
            self.feedback_pending = False
            self.learner.begin(act.task, self.beliefs())
            self.cue("subtle nod", g.nod(self._model, self._qpos, "subtle"), self._ears_back())
        elif isinstance(act, EndTask):
            task = act.task or self.learner.teaching  # a bare "Done": the lesson being taught
            self.learner.end(self.beliefs(), act.task)
            self._last_task = task
            self.cue("subtle nod", g.nod(self._model, self._qpos, "subtle"), self._ears_back())
            self._ask_about_contradiction(task)
        elif isinstance(act, DoTask):
            self._do_task(act.task)
        elif isinstance(act, CanYou):
            self._can_you(act)
        elif isinstance(act, Label):
            self._label(act)
        elif isinstance(act, NotQuite):
            self._not_quite()
        elif isinstance(act, Instead):
            self._instead(act)
        elif isinstance(act, Good):
            self._good()
        elif isinstance(act, LookAtMe):  # attention: Leo's gaze on the teacher's face
            self.make_eye_contact()
        else:
            self._command(act)

    def _command(self, act: Press | LookAt | PointAt) -> None:
        button = self._resolve(act.referent)
        if button is None:
            self.cue("shakes head", g.shake(self._model, self._qpos))
            self.say(f"I don't see {act.referent.describe()}.")
            return
        before = self.beliefs()
        if did_not_light(self._act(PRIMITIVES[type(act)], button, led=True)):
            self.say(f"button {button} did not light")
        if self.learner.teaching is not None:
            action = Action(PRIMITIVES[type(act)], object_id(button))
            self.learner.record_action(action, before, self.beliefs())
        self.make_eye_contact()

    def _label(self, act: Label) -> None:
        button = self._resolve(act.referent)
        if button is None:
            self.cue("shakes head", g.shake(self._model, self._qpos))
            return
        self._perception.label(button, act.name)
        self.cue("nods", g.nod(self._model, self._qpos, "subtle"), self._ears_back())

    def _can_you(self, act: CanYou) -> None:
        """Answer "Can you ...?" by doing it after a nod, or with a shake if Leo cannot."""
        inner = act.act
        if isinstance(inner, DoTask):
            able = self.learner.knows(inner.task) or self.learner.explores
            reason = f"I don't know {inner.task} yet."
        elif isinstance(inner, LookAtMe):
            able, reason = True, ""
        else:
            able = self._resolve(inner.referent) is not None
            reason = f"I don't see {inner.referent.describe()}."
        if not able:
            self.cue("shakes head", g.shake(self._model, self._qpos), self._ears_back())
            self.say(reason)
            return
        self.cue("nods", g.nod(self._model, self._qpos, "subtle"))
        self._answer(inner)

    def _do_task(self, task: str, ask: bool = True) -> None:
        if not self.learner.knows(task) and not self.learner.explores:
            self.cue("shakes head", g.shake(self._model, self._qpos), self._ears_back())
            self.say(f"I don't know {task} yet.")
            return
        teaching = self.learner.teaching
        if teaching is None and ask:
            question = self.learner.question(task, self.beliefs(), self._asked)
            if question is not None:
                self._ask(task, question, then_execute=True)
                return
        execution = self.learner.execute(task, self.beliefs())
        self._attempted = self._last_task = task
        if teaching is None:
            self.confidence = execution.confidence
            self._attempt = Attempt(task, self.beliefs(), len(self.actions))
        acted_on = HypothesisSummary.of(execution.hypothesis.describe())
        self.note(f"{task}: [{acted_on.executable}] until {acted_on.goal_words()}, "
                  f"confidence {execution.confidence:.2f}", hypothesis=acted_on)
        action = execution.next(self.beliefs())
        already = action is None and not execution.gave_up and execution.achieved
        if not already:
            self.cue("performs", self._ears_back())
        unlit = None
        while action is not None:
            button = button_of(action.target) if action.target else None
            if button is not None and button == unlit:
                self.say(f"button {button} did not light; trying again")
            if execution.tentative and button is not None:
                self.cue("glances to teacher", self._glance(button))
            if button is not None:
                unlit = button if did_not_light(self._act(action.name, button)) else None
            action = execution.next(self.beliefs())
        for give_up in execution.gave_up:
            if give_up.target is None:  # nothing here is what the task is about
                self.cue("shakes head", g.shake(self._model, self._qpos))
                self.say(f"I can't find it: {give_up.message}.")
            else:
                self.say(f"I could not do it: {give_up.message}.")
        if teaching is not None:
            self.learner.record_subtask(task)
            self.make_eye_contact()
            return
        self.feedback_pending = True
        self.make_eye_contact()
        if already:  # said, so that the teacher can tell it from "did not understand"
            self.cue("nods", g.nod(self._model, self._qpos, "subtle"), self._ears_back())
            self.say(f"{task} is already done")
            return
        self.cue("perks ears, leans forward", g.perk_ears(self._model, self._qpos),
                 g.lean_forward(self._model, self._qpos))

    def _not_quite(self) -> None:
        if self.learner.awaiting_feedback:
            self.learner.not_quite(self.beliefs())
        self.cue("subtle nod", g.nod(self._model, self._qpos, "subtle"), self._upright())
        self.note("expecting to be led through the rest")

    def _good(self) -> None:
        if self.learner.refining or self.learner.awaiting_feedback:
            self.learner.good(self.beliefs())
        self.feedback_pending = False
        self.cue("nods", g.nod(self._model, self._qpos, "full"), self._upright())

    # -- acting -------------------------------------------------------------------------

    def _act(self, action: str, button: int, led: bool = False) -> ActionRecord | None:
        """Perform a primitive on a button, looking at it (breaking eye contact); ``led``: the
        teacher asked for it. Returns its record, or None if it could not be planned."""
        self.cue("breaks eye contact")
        self.cue("looks at object", self._look(button))
        seen_before = self._looking.state_of(button)
        color = self._body.world.buttons[button].color
        presses = len(self._body.world.presses)
        self._log(Event(self._body.time, Who.LEO, Kind.ACTION,
                        f"{action} button {button} ({color})", button=button, action=action))
        try:
            log = self._body.perform([self._gesture(action, button)])
        except ControlError as error:
            self.say(f"I cannot {action} button {button}: {error}")
            return None
        if action != "press":
            self.actions.append(ActionRecord(action, button, color, led=led))
            return self.actions[-1]
        state = self._looking.state_of(button)
        touched = pressed_by_fingertip(log)
        if touched != [button]:
            self.note(f"the fingertip touched buttons {touched}, not only button {button}")
        events = self._body.world.presses[presses:]
        lit = any(e.button == button and not e.failed for e in events)
        saw = lit if not self.vision else state != seen_before  # saw it light
        self.actions.append(ActionRecord(action, button, color, lit, tuple(touched), led, saw))
        self.note(f"button {button} is {state}" + ("" if saw else " (the press did not light)"))
        return self.actions[-1]

    def _gesture(self, action: str, button: int) -> g.Gesture:
        target = self._perception.cap_top(button)
        if action == "press":  # with vision, the press aims at the cap where Leo sees it
            return g.press(self._model, self._qpos, target if self.vision else button)
        if action == "point":
            return g.point(self._model, self._qpos, target)
        return g.look_at(self._model, self._qpos, target, hold=0.6)

    def _resolve(self, referent: Referent) -> int | None:
        """The button a referent names: the pointed one for "this"; for a count ("the second
        red one") the one at that place among those that match, from Leo's left; else the
        pointed one if it matches, else the first match from Leo's left."""
        if referent.deictic:
            return self._perception.pointed_button()
        matches = [button_of(i) for i, b in self.beliefs().items() if referent.matches(b)]
        if referent.ordinal is not None:
            matches.sort(key=lambda button: -float(self._perception.cap_top(button)[1]))
            index = referent.ordinal - (1 if referent.ordinal > 0 else -len(matches))
            return matches[index] if 0 <= index < len(matches) else None
        pointed = self._perception.pointed_button()
        if pointed in matches:
            return pointed
        return matches[0] if matches else None

    def _look(self, button: int) -> g.Gesture:
        return g.look_at(self._model, self._qpos, self._perception.cap_top(button))

    def _glance(self, button: int) -> g.Gesture:
        targets = [self._perception.teacher_face(), self._perception.cap_top(button)]
        return g.glance(self._model, self._qpos, targets, times=2, hold=0.2)

    def make_eye_contact(self) -> None:
        """Look at the teacher's face: Leo hands the turn over (or takes it)."""
        self.cue("makes eye contact", g.look_at(self._model, self._qpos,
                                                self._perception.teacher_face()))

    def _ears_back(self) -> g.Gesture:
        return expression.ears_back(self._model, self._qpos)

    def _upright(self) -> g.Gesture:
        return expression.upright(self._model, self._qpos)

    def _hand_to_ear(self) -> None:
        """The hand-to-ear cue; the way taken, if not the first, is an internal detail."""
        self._log(Event(self._body.time, Who.LEO, Kind.CUE, "hand to ear"))
        how = expression.hand_to_ear(self._body, self._model, self._qpos)
        if how:
            self.detail(f"hand to ear {how}")

    def _relax(self) -> None:
        self._body.perform([self._upright()])

    # -- shorthands ---------------------------------------------------------------------

    @property
    def _body(self) -> Body:
        assert self.body is not None, "enter() a world first"
        return self.body

    @property
    def _perception(self) -> Perception:
        assert self.perception is not None, "enter() a world first"
        return self.perception

    @property
    def _looking(self) -> Looking:
        assert self.looking is not None, "enter() a world first"
        return self.looking

    @property
    def _teacher(self) -> TeacherBody:
        assert self.teacher is not None, "enter() a world first"
        return self.teacher

    @property
    def _model(self):
        return self._body.world.model

    @property
    def _qpos(self) -> np.ndarray:
        return self._body.world.data.qpos


def describe_goal(hypothesis: dict) -> str:
    """Kept for one release: ``HypothesisSummary.of(hypothesis).goal_words()``."""
    return HypothesisSummary.of(hypothesis).goal_words()
