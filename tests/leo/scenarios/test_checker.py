"""The scenario checker refuses, with the file, the line and the field, every limit that the run
would otherwise hit after it started: words longer than a session takes, more utterances in a
trial than a teacher may say in a row, a task name no task file could hold."""

import pytest

from leo.cli import main
from leo.interaction.live import MAX_TURNS
from leo.scenarios.errors import ScenarioError
from leo.scenarios.format import load_scenario
from leo.vocabulary.utterance import MAX_TEXT, MAX_UTTERANCES

LESSON = """\
name = "limits"

[goals.red-on]
where = {{ color = "red" }}
state = "ON"

[[trials]]
buttons = ["red:OFF", "green:ON"]
say = [
  "Let's learn red-on",
  {say},
  "red-on is done",
]
"""
"""Line 11 is the utterance under test."""


def lesson(tmp_path, say: str, old: str = "", new: str = ""):
    path = tmp_path / "lesson.toml"
    path.write_text(LESSON.format(say=say).replace(old, new), encoding="utf-8")
    return path


LONG = "x" * 250


@pytest.mark.parametrize(("say", "old", "new", "line", "field", "reason"), [
    ('"' + "a" * 501 + '"', "", "", 11, "trials[0].say[1]", "501 characters; at most 500"),
    ('{ text = "Press the red button", heard = "' + "b" * 501 + '" }', "", "", 11,
     "trials[0].say[1].heard", "501 characters; at most 500"),
    ('{ text = "Press the red button", heard = "   " }', "", "", 11, "trials[0].say[1].heard",
     "the words are empty"),
    (f'"Let\'s learn {LONG}"', "", "", 11, "trials[0].say[1]",
     "a task name has at most 200 characters, not 250"),
    (f'{{ text = "Press the red button", heard = "Do {LONG}" }}', "", "", 11,
     "trials[0].say[1].heard", "a task name has at most 200 characters, not 250"),
    (f'"Can you {LONG}?"', "", "", 11, "trials[0].say[1]", "at most 200 characters, not 250"),
    ('"Press the red button"', "[goals.red-on]", f"[goals.{LONG}]", 3, f"goals.{LONG}",
     "a task name has at most 200 characters, not 250"),
    (", ".join(['"Press the red button"'] * 99), "", "", 9, "trials[0].say",
     "101 utterances; a trial says at most 100"),
    ('"Press the red button"', '"red-on is done",\n]\n', '"red-on is done",\n]\nanswers = '
     '["yes' + " " * 500 + '"]\n', 14, "trials[0].answers[0]", "503 characters; at most 500"),
])
def test_a_limit_of_the_run_is_refused_with_the_file(tmp_path, say, old, new, line, field,
                                                      reason):
    path = lesson(tmp_path, say, old, new)
    with pytest.raises(ScenarioError) as raised:
        load_scenario(path)
    error = raised.value
    assert (error.line, reason in error.reason) == (line, True), str(error)
    assert error.field.startswith(field) and str(error).startswith(f"{path}:{line}: ")


def test_what_the_limits_allow_is_accepted(tmp_path):
    say = ", ".join([f'"Press the red button{" " * (MAX_TEXT - 20)}"'] * (MAX_UTTERANCES - 2))
    trial = load_scenario(lesson(tmp_path, say)).trials[0]
    assert len(trial.say) == MAX_UTTERANCES and max(len(u.text) for u in trial.say) == MAX_TEXT
    assert MAX_TURNS > MAX_UTTERANCES  # and an answer to each of Leo's questions on top
    path = lesson(tmp_path, '"Let\'s learn ' + "y" * 200 + '"')
    assert load_scenario(path).trials[0].say[1].act.task == "y" * 200


def test_leo_teach_refuses_it_before_anything_runs(tmp_path, capsys):
    path = lesson(tmp_path, '"' + "a" * 501 + '"')
    report, tasks = tmp_path / "report.json", tmp_path / "tasks.json"
    tasks.write_text('{"format": "leo-learning-tasks", "version": 2, "tasks": []}\n')
    before = tasks.read_bytes()
    assert main(["teach", str(path), "--quiet", "--report", str(report),
                 "--tasks", str(tasks)]) == 2
    err = capsys.readouterr().err
    assert err == (f"leo teach: {path}:11: trials[0].say[1].text: 501 characters; "
                   "at most 500\n")
    assert not report.exists() and tasks.read_bytes() == before
