"""A teacher of your own: any object with ``next_utterance(view)`` can teach Leo.

This one demonstrates by pointing: it names the task, points at each button the goal still
needs ("Press this") until none is left, and says the task is done. Two such demonstrations,
then Leo is asked to do the task in a world it has not seen, and the library's automatic
teacher judges the attempt.
"""

from leo.interaction.live import LiveSession
from leo.interaction.teacher import AutoTeacher, TeacherView
from leo.vocabulary import ButtonSpec, GoalSpec, Utterance

GOAL = GoalSpec(where={"type": "button"}, state="ON")  # the teacher's idea of buttons-on


class PointingTeacher:
    """Demonstrates a task by pointing at every button its goal still needs."""

    def __init__(self, task: str, goal: GoalSpec, max_asks: int = 2) -> None:
        self.task = task
        self.goal = goal
        self.max_asks = max_asks
        self.asks: dict[int, int] = {}
        self.begun = self.done = False

    def next_utterance(self, view: TeacherView) -> Utterance | None:
        if not self.begun:
            self.begun = True
            return Utterance(f"Let's learn {self.task}")
        for button in self.goal.remaining(view.beliefs):
            if self.asks.get(button, 0) < self.max_asks:  # a press may fail to light
                self.asks[button] = self.asks.get(button, 0) + 1
                return Utterance("Press this", point=button)
        if not self.done:
            self.done = True
            return Utterance(f"{self.task} is done")
        return None


def main() -> dict:
    live = LiveSession(seed=0)
    layouts = (["red:OFF", "green:ON"], ["green:OFF", "red:OFF"], ["blue:OFF", "red:OFF"])
    for layout in layouts[:2]:
        live.new_trial([ButtonSpec(*b.split(":")) for b in layout], goal=GOAL)
        turns = live.teach(PointingTeacher("buttons-on", GOAL))
        print(f"demonstrated in {len(turns)} turns: {[b['state'] for b in turns[-1].buttons]}")
    live.new_trial([ButtonSpec(*b.split(":")) for b in layouts[2]], goal=GOAL)
    live.say("Do buttons-on")
    turns = live.teach(AutoTeacher(GOAL))
    print("feedback:", [e.text for turn in turns for e in turn.events if e.who == "teacher"])
    print("Leo's beliefs:", live.beliefs().best["goal"], f"{live.beliefs().confidence:.2f}")
    live.end_trial()
    return live.report()


if __name__ == "__main__":
    report = main()
    print("goal achieved in each trial:", [t["goal_achieved"] for t in report["trials"]])
