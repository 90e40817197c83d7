"""Run a teaching session from Python and read its report.

    python examples/run_session.py                      # the first lesson
    python examples/run_session.py my-lesson.toml       # any scenario file or built-in name

The report is the dictionary `leo teach --report` writes (docs/report.md says every key).
"""

import sys
from pathlib import Path

from leo.interaction.session import Session
from leo.scenarios.format import load_scenario

LESSON = Path(__file__).parent / "lessons" / "first-lesson.toml"


def main(scenario: str = str(LESSON)) -> dict:
    session = Session(load_scenario(scenario), log=print)  # log: each transcript line
    report = session.run()
    print()
    for trial in report["trials"]:
        presses = [a["color"] for a in trial["leo_actions"] if a["action"] == "press"]
        print(f"trial {trial['index']}: task {trial['task']}, pressed {presses}, "
              f"goal achieved: {trial['goal_achieved']}")
    for name, task in report["tasks"].items():
        goal = task["best_hypothesis"]["goal"]
        print(f"Leo's {name}: {task['best_hypothesis']['executable']} until {goal}, "
              f"confidence {task['confidence']:.2f} after {task['examples']} examples")
    print(f"{report['sim_time_s']:.1f} s of sim time")
    return report


if __name__ == "__main__":
    main(*sys.argv[1:2])
