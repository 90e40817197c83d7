"""What Leo does with its eyes when it perceives through vision (``--perception vision``).

Leo takes frames only when it looks somewhere, not at every physics step: over the table at the
start of a trial (its left half, then its right, two frames each, so that a button is believed
in once seen twice), at a button before and after acting on it, and at the teacher's hand when
the teacher raises an arm to point. When the ray falls between two buttons, Leo shows its doubt
with Table I's cues: it looks from one to the other (looks at object), glances at the teacher
(conveys uncertainty) and asks which one is meant; the teacher points again.
"""

from __future__ import annotations

from collections.abc import Callable

from control import gestures as g
from leo.perception.percepts import CAP_TOP
from leo.perception.pointing import Pointed
from leo.perception.vision import SURVEY, WATCH, Vision
from leo.sim.body import Body
from leo.sim.perception import Perception, object_id

FRAME_GAP = 0.1
"""Sim time between two frames Leo takes while it keeps looking at one place (s)."""

Cue = Callable[..., None]
Line = Callable[[str], None]


def eyes(body: Body, vision: bool, cue: Cue, note: Line, say: Line,
         ) -> tuple[Perception | Vision, Looking]:
    """A trial's perception (``vision``: through Leo's eye camera, else read off the
    simulation) and what Leo does with its eyes; ``cue``, ``note`` and ``say`` are the
    agent's."""
    perception = Vision(body.world) if vision else Perception(body.world)
    return perception, Looking(perception, body, cue, note, say)


class Looking:
    """Leo's looking in one trial's world; with a ``state`` perception it takes no frames and
    makes no gestures (everything is known without looking)."""

    def __init__(self, perception: Perception | Vision, body: Body, cue: Cue, note: Line,
                 say: Line) -> None:
        self.perception = perception
        self.vision = perception if isinstance(perception, Vision) else None
        self._body = body
        self._cue, self._note, self._say = cue, note, say
        self.pointings: list[dict] = []
        """Each reading of the teacher's pointing: the slot meant, the one seen (None: none, or
        unsure) and the two Leo was unsure between."""

    @property
    def _model(self):
        return self._body.world.model

    @property
    def _qpos(self):
        return self._body.world.data.qpos

    def survey(self) -> None:
        """Look over the table, left half then right, two frames each."""
        if self.vision is None:
            return
        for x, y in SURVEY:
            self._cue("looks at object", g.look_at(self._model, self._qpos, [x, y, CAP_TOP]))
            self.observe(2)
        beliefs = self.vision.beliefs()
        seen = ", ".join(f"{b['color']}:{b['state']}" for b in beliefs.values())
        self._note(f"sees {len(beliefs)} buttons: {seen or 'none'}")

    def observe(self, frames: int = 1) -> None:
        """Take frames where Leo looks now (``FRAME_GAP`` apart)."""
        if self.vision is None:
            return
        for frame in range(frames):
            if frame:
                self._body.wait(FRAME_GAP)
            self.vision.observe()

    def state_of(self, button: int) -> str:
        """Look at a button (a frame) and say what state Leo believes it in ("unseen": none)."""
        self.observe()
        return self.perception.beliefs().get(object_id(button), {}).get("state", "unseen")

    def arm_rests(self) -> None:
        """The teacher's arm is down again: its last pointing no longer holds."""
        if self.vision is not None:
            self.vision.arm_rests()

    def follow_hand(self, meant: int | None, point: Callable[[int], None], tries: int) -> None:
        """When the teacher points (``meant`` not None), look at the raised hand and read the
        pointing ray off a frame; while Leo is not sure which of two buttons is meant, it
        shows its doubt and the teacher points again (``point``), ``tries`` times in all,
        after which Leo takes the nearer one. ``meant`` (the teacher's target) goes only into
        the record."""
        if self.vision is None or meant is None:
            return
        for attempt in range(tries):
            doubt = self._read(meant)
            if doubt is None:
                return
            if attempt < tries - 1:
                self.doubt(doubt)
                point(meant)
        self.settle(doubt)

    def _read(self, meant: int) -> Pointed | None:
        """One frame of the teacher's hand: the doubt it leaves, if any."""
        assert self.vision is not None
        self._body.perform([g.look_at(self._model, self._qpos, WATCH)])
        reading = self.vision.read_pointing()
        found = reading.referent
        self.pointings.append({"time": round(reading.time, 3), "meant": meant,
                               "seen": found.target, "unsure": list(found.unsure)})
        if reading.ray is None:
            self._note("sees the teacher's arm raised, but no pointing ray")
            return None
        angles = ", ".join(f"{slot}: {angle:.1f}°" for slot, angle in sorted(found.angles.items()))
        self._note(f"the teacher's ray, off each button: {angles}")
        return found if found.unsure else None

    def doubt(self, doubt: Pointed) -> None:
        """Not sure which of two buttons is pointed at: look from one to the other, glance at
        the teacher, and ask."""
        first, second = doubt.unsure
        caps = [self.vision.cap_top(first), self.vision.cap_top(second)]
        self._cue("looks at object", g.glance(self._model, self._qpos, caps, times=1, hold=0.3))
        self._cue("glances to teacher", g.look_at(self._model, self._qpos,
                                                  self.vision.teacher_face()))
        beliefs = self.vision.beliefs()
        named = [f"button {i} ({beliefs[object_id(i)]['color']})" for i in (first, second)]
        self._say(f"Which one do you mean: {named[0]} or {named[1]}?")

    def settle(self, doubt: Pointed) -> None:
        """Still not sure after the teacher's repeats: take the button nearer the ray."""
        nearer = doubt.unsure[0]
        self.vision.settle(nearer)
        self._note(f"still not sure which is meant; taking the nearer one, button {nearer}")

    def record(self, truth: list[dict]) -> dict:
        """What Leo's eyes believed at the end of the trial beside the simulation's truth:
        per slot its features and certainty (None: not believed in), the slots believed
        wrongly, the frames taken and the pointing readings."""
        believed = self.vision.beliefs()
        slots = []
        for slot in range(len(truth)):
            seen = believed.get(object_id(slot))
            slots.append(None if seen is None else {
                **{k: seen[k] for k in ("color", "location", "state")},
                "certainty": round(self.vision.certainty(slot), 3)})
        wrong = [slot for slot, (seen, true) in enumerate(zip(slots, truth, strict=True))
                 if seen is None or any(seen[k] != true[k] for k in ("color", "location", "state"))]
        return {"frames": self.vision.camera.frames, "believed": slots, "wrong": wrong,
                "pointing": list(self.pointings)}
