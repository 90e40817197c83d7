"""Teach Leo a task from Python through the live session, one teacher turn per call."""

from leo.interaction.live import LiveSession
from leo.vocabulary import ButtonSpec


def main() -> dict:
    live = LiveSession(seed=0, log=print)  # print each transcript line as it happens

    # One demonstration: the teacher names the task, has Leo press both buttons, closes it.
    live.new_trial([ButtonSpec("red", "OFF"), ButtonSpec("green", "OFF")])
    live.say("Let's learn buttons-on")
    live.say("Press the red button")
    live.say("Press this", point=1)  # pointing at button 1, the green one
    turn = live.say("buttons-on is done")
    print(f"best: {turn.beliefs.best['goal']}, posterior share {turn.beliefs.posterior_share:.2f}")
    for hypothesis, posterior in turn.beliefs.top:
        print(f"  {posterior:.2f}  {hypothesis['goal']}")

    # A new world of three buttons: Leo does the task and waits for feedback.
    buttons = [ButtonSpec("blue", "OFF"), ButtonSpec("red", "ON"), ButtonSpec("green", "OFF")]
    live.new_trial(buttons)
    print(f"confidence with these buttons: {live.beliefs().confidence:.2f}")  # what Leo acts on
    turn = live.say("Do buttons-on")
    print("after 'Do buttons-on':", [b["state"] for b in turn.buttons])
    live.say("Good!")  # confirms: the attempt becomes a second example
    live.end_trial()
    return live.report()


if __name__ == "__main__":
    report = main()
    print(f"{len(report['trials'])} trials, {report['sim_time_s']} s of sim time")
