"""The teacher's turns until Leo does a task alone, counted off a report's transcript."""

from leo.studies.turns import turns_to_alone


def _trial(index: int, questions=(), achieved=True) -> dict:
    return {"index": index, "task": "red-on", "goal_achieved": achieved,
            "questions": [{"text": q, "answer": a} for q, a in questions]}


def _events(trial: int, *said: str, misheard: str | None = None) -> list[dict]:
    events = [{"who": "system", "kind": "trial", "text": f"trial {trial}"}]
    for text in said:
        events.append({"who": "teacher", "kind": "speech", "text": text})
        if text == misheard:
            events.append({"who": "leo", "kind": "note", "text": f"did not understand {text!r}"})
            events.append({"who": "teacher", "kind": "speech", "text": text})
    return events


def test_a_lesson_a_refinement_and_an_answer_until_alone() -> None:
    report = {
        "trials": [_trial(1), _trial(2, achieved=True),
                   _trial(3, [("Should I press the green button too?", "No")]), _trial(4)],
        "transcript": [
            *_events(1, "Let's learn red-on", "Press the red button", "red-on is done",
                     misheard="Press the red button"),
            *_events(2, "Do red-on", "Not quite", "Press this", "Good!"),
            *_events(3, "Do red-on", "No", "Good!"),
            *_events(4, "Do red-on", "Good!"),
        ],
    }
    found = turns_to_alone(report)
    assert (found.examples, found.leading, found.answers, found.questions) == (2, 2, 1, 1)
    assert found.alone == 3 and found.turns == 5
    assert found.row() == "2 / 2 / 1 = 5, 1 questions, alone from trial 3"


def test_never_alone_when_the_truth_is_missed() -> None:
    report = {"trials": [_trial(1), _trial(2, achieved=False)],
              "transcript": [*_events(1, "Let's learn red-on", "red-on is done"),
                             *_events(2, "Do red-on")]}
    found = turns_to_alone(report)
    assert found.alone is None and (found.examples, found.leading) == (1, 0)
