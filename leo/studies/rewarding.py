"""The rewarding teacher: how a person teaches a Q-learner (the paper's section V-B) in physics.

Each episode is a trial on the lesson's buttons (its first trial's colours) in a random
configuration other than the goal's, drawn uniformly as Table II starts its trials. The teacher
says "Do X" once, then nothing while Leo presses (a silent turn after each press), and "Good!"
as soon as the goal holds: the only reward. After every episode the experimenter (not the
teacher) checks the learner's greedy policy; once it is optimal, one more episode tests it: Leo
masters the task if it reaches the goal in the fewest presses. What the teacher spent until then
(utterances, presses watched, sim seconds) is what tutelage is compared with.
"""

from __future__ import annotations

from learning.qlearning.qlearner import QLearner
from leo.interaction.live import LiveSession
from leo.studies.teachers import Strategy, TrialRecord
from leo.vocabulary.buttons import ButtonSpec

MAX_EPISODES = 60
"""Episodes at most (Table II's slowest three-button run took 35)."""
MAX_PRESSES = 40
"""Presses in one episode before the teacher gives up on it (a greedy loop in a detour)."""


class RewardingError(ValueError):
    """A lesson or learner the rewarding teacher cannot teach."""


class Rewarding(Strategy):
    """Q-learning's teacher: "Do X", silence, "Good!" at the goal, until the policy is optimal."""

    def teach(self, live: LiveSession) -> None:
        learner = live.learner
        if not isinstance(learner, QLearner):
            raise RewardingError(f"the rewarding teacher teaches a Q-learner, not "
                                 f"{type(learner).__name__} (its only signal is 'Good!')")
        truth = self.truth
        if truth is None or truth.goal is None:
            raise RewardingError("the rewarding teacher needs a lesson with a goal state")
        colors = [button.color for button in self.scenario.trials[0].buttons]
        goal = truth.goal
        if not all(goal.matches({"type": "button", "color": c}) for c in colors):
            raise RewardingError(f"the goal of {truth.task} must set every button (a Q-learner "
                                 "is rewarded in one configuration)")
        target = sum(1 << i for i in range(len(colors)) if goal.state == "ON")
        for _ in range(MAX_EPISODES):
            if self.turns >= self.budget:
                return
            optimal = learner.optimal(truth.task, len(colors), target)
            record = self._episode(live, colors, target, test=optimal)
            if optimal and record.unaided is not None:
                return

    def _episode(self, live: LiveSession, colors: list[str], target: int,
                 test: bool) -> TrialRecord:
        """One episode from a random configuration; ``test``: judge whether Leo took the
        fewest presses."""
        truth = self.truth
        start = self.rng.choice([s for s in range(2 ** len(colors)) if s != target])
        buttons = [ButtonSpec(c, "ON" if start >> i & 1 else "OFF") for i, c in enumerate(colors)]
        live.new_trial(buttons, task=truth.task, goal=truth.goal,
                       fault_rate=self.fault_rate, speech_failure_rate=self.speech_failure_rate)
        turns = 1
        live.say(f"Do {truth.task}")
        presses = 0
        while not truth.goal.achieved(live.world_beliefs()) and presses < MAX_PRESSES:
            live.pass_turn()
            presses += 1
        reached = truth.goal.achieved(live.world_beliefs())
        if reached:
            live.say("Good!")
            turns += 1
        entry = live.end_trial()
        pressed = sum(action["action"] == "press" for action in entry["leo_actions"])
        fewest = bin(start ^ target).count("1")
        record = TrialRecord(
            index=entry["index"], task=truth.task, kind="test" if test else "episode",
            buttons=",".join(f"{b['color']}:{b['state']}" for b in entry["buttons_before"]),
            turns=turns, unaided=(reached and pressed == fewest) if test else None,
            leading_presses=0, questions=0, answers=0, confidence=entry["confidence"],
            posterior_share=entry["posterior_share"],
            examples=live.learner.examples(truth.task), sim_time_s=round(live.time, 3),
            presses=pressed,
        )
        self.records.append(record)
        return record
