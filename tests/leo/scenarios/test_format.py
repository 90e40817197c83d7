"""Scenario files: the built-ins load, and bad files are refused with file, line and reason."""

from pathlib import Path

import pytest

from leo.errors import LeoError
from leo.scenarios.errors import ScenarioError
from leo.scenarios.format import (
    DEFAULT_SCENARIO,
    builtin_names,
    builtin_scenarios,
    load_scenario,
    parse_scenario,
)
from leo.scenarios.scenario import Scenario
from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.dialog import BeginTask, ParseError, parse
from leo.vocabulary.goal import GoalSpec
from leo.vocabulary.utterance import Utterance

BUILTINS = {
    "fig2-buttons-on",
    "on-then-off",
    "button-on-subtask",
    "just-do-it",
    "labelling",
    "parse-failure",
    "narrow-goal",
    "can-you",
    "refinement",
    "two-colours",
    "new-layout",
    "ask-first",
    "contradiction",
    "only-the-red-ones",
    "undo-a-press",
    "already-done",
}

# Line numbers of this text are referred to by the bad-file cases below.
GOOD = """\
name = "tiny"
seed = 1

[goals.buttons-on]
where = { type = "button" }
state = "ON"

[[trials]]
buttons = ["red:OFF", "green:ON"]
say = ["Let's learn buttons-on", "Press the red button", "buttons-on is done"]

[[trials]]
buttons = ["red:OFF", "green:OFF", "blue:OFF"]
say = [
  "Do buttons-on",
  { text = "Press this", point = 2 },
]
feedback = "auto"
faults = { fail_presses = [1] }
"""


def _write(tmp_path: Path, text: str, name: str = "bad.toml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def test_every_builtin_scenario_loads():
    scenarios = builtin_scenarios()
    assert {scenario.name for scenario in scenarios} == BUILTINS
    assert scenarios[0].name == DEFAULT_SCENARIO == builtin_names()[0]
    for scenario in scenarios:
        assert scenario.description
        assert scenario.source == f"leo/scenarios/builtin/{scenario.name}.toml"
        assert all(2 <= len(trial.buttons) <= 5 for trial in scenario.trials)
        assert [trial.index for trial in scenario.trials] == list(
            range(1, len(scenario.trials) + 1)
        )


def test_builtin_words_parse_and_garbled_first_hearings_do_not():
    for scenario in builtin_scenarios():
        for trial in scenario.trials:
            assert trial.task is not None
            for utterance in trial.say:
                parse(utterance.text)
                if utterance.heard is not None:
                    with pytest.raises(ParseError):
                        parse(utterance.heard)


def test_fig2_is_the_papers_four_trials():
    fig2 = load_scenario("fig2-buttons-on")
    assert fig2.seed == 0
    assert fig2.goals == {"buttons-on": GoalSpec(where={"type": "button"}, state="ON")}
    first, second, third, fourth = fig2.trials
    assert first.buttons == (ButtonSpec("red", "OFF"), ButtonSpec("green", "ON"))
    assert first.say[0] == Utterance("Let's learn buttons-on")
    assert [b.color for b in second.buttons] == ["red", "green"]
    assert not any(b.on for b in second.buttons)
    assert len(second.say) == 4
    assert [b.color for b in third.buttons] == ["red", "green", "blue"]
    assert third.feedback == fourth.feedback == "auto"
    assert first.feedback is None
    assert fourth.fail_presses == (1,)
    assert [b.on for b in fourth.buttons].count(True) == 1
    assert all(fig2.goal_of(trial) == fig2.goals["buttons-on"] for trial in fig2.trials)


def test_builtins_show_what_they_are_about():
    hierarchy = load_scenario("on-then-off")
    assert [trial.task for trial in hierarchy.trials][2:] == ["on-then-off", "on-then-off"]
    assert hierarchy.goal_of(hierarchy.trials[2]) is None
    assert load_scenario("labelling").goals["a-on"].where == {"label": "A"}
    garbled = load_scenario("parse-failure").trials[0].say[1]
    assert garbled == Utterance("Press the red button", heard="Blorp the flibber")
    narrow = load_scenario("narrow-goal")
    assert narrow.goals["reds-on"].where == {"color": "red"}
    assert "green" in [b.color for b in narrow.trials[-1].buttons]


def test_answers_are_kept_in_order():
    trial = parse_scenario(GOOD.replace('feedback = "auto"', 'feedback = "auto"\n'
                                        'answers = ["Yes", "No, only the red ones"]')).trials[1]
    assert trial.answers == ("Yes", "No, only the red ones")
    assert load_scenario("contradiction").trials[1].answers == ("No",)


def test_a_goal_names_the_buttons_leo_changed_that_it_is_not_about():
    reds = GoalSpec(where={"color": "red"}, state="ON")
    assert reds.changed_wrongly(
        [{"color": "red", "state": "ON"}, {"color": "green", "state": "ON"}], ["OFF", "OFF"]
    ) == [1]


def test_load_by_path_and_by_name(tmp_path):
    path = _write(tmp_path, GOOD, "tiny.toml")
    by_path = load_scenario(path)
    assert load_scenario(str(path)) == by_path
    assert by_path.name == "tiny"
    assert by_path.source == str(path)
    assert by_path.trials[1].say[1] == Utterance("Press this", point=2)
    assert isinstance(load_scenario("refinement"), Scenario)


def test_unknown_name_lists_the_builtins():
    with pytest.raises(ScenarioError, match="no such file or built-in scenario") as raised:
        load_scenario("no-such-scenario")
    assert "fig2-buttons-on" in str(raised.value)
    assert isinstance(raised.value, LeoError)


def test_missing_file_is_refused(tmp_path):
    with pytest.raises(ScenarioError, match="cannot read the file"):
        load_scenario(tmp_path / "missing.toml")


def test_defaults_and_rates_carry_into_trials():
    text = GOOD.replace("seed = 1\n", "seed = 1\nfault_rate = 0.25\n").replace(
        'feedback = "auto"\n', 'feedback = "auto"\nfault_rate = 0.5\nspeech_failure_rate = 1\n'
    )
    scenario = parse_scenario(text)
    assert scenario.fault_rate == 0.25
    assert [trial.fault_rate for trial in scenario.trials] == [0.25, 0.5]
    assert [trial.speech_failure_rate for trial in scenario.trials] == [0.0, 1.0]
    minimal = parse_scenario('[[trials]]\nbuttons = ["red:off", "Blue:on"]\nsay = ["Good!"]\n')
    assert (minimal.name, minimal.description, minimal.seed) == ("<string>", "", 0)
    assert minimal.trials[0].buttons == (ButtonSpec("red", "OFF"), ButtonSpec("blue", "ON"))
    assert minimal.trials[0].task is None


def test_trial_task_is_the_first_named():
    scenario = load_scenario("button-on-subtask")
    assert [trial.task for trial in scenario.trials] == ["red-on", "red-and-blue", "red-and-blue"]
    assert parse(scenario.trials[1].say[0].text) == BeginTask("red-and-blue")


def test_goal_spec_judges_the_world():
    goal = GoalSpec(where={"color": "red"}, state="ON")
    world = [
        {"type": "button", "color": "red", "state": "ON"},
        {"type": "button", "color": "green", "state": "OFF"},
        {"type": "button", "color": "red", "state": "OFF"},
    ]
    assert goal.remaining(world) == [2]
    assert not goal.achieved(world)
    world[2]["state"] = "ON"
    assert goal.achieved(world)


@pytest.mark.parametrize(
    ("old", "new", "line", "field", "reason"),
    [
        ("seed = 1", 'seed = 1\ncolour = "x"', 3, "colour", "unknown key 'colour'"),
        ('feedback = "auto"', 'feedbak = "auto"', 18, "trials[1].feedbak", "did you mean"),
        ('state = "ON"', 'state = "ON"\nwhen = 1', 7, "goals.buttons-on.when", "unknown key"),
        ('"green:ON"', '"pink:ON"', 9, "trials[0].buttons[1]", "unknown colour 'pink'"),
        ('"green:ON"', '"green:DIM"', 9, "trials[0].buttons[1]", "unknown state 'DIM'"),
        ('"green:ON"', '"green"', 9, "trials[0].buttons[1]", "expected 'colour:state'"),
        ('["red:OFF", "green:ON"]', '["red:OFF"]', 9, "trials[0].buttons", "2 to 5 buttons, got 1"),
        (
            '["red:OFF", "green:ON"]',
            '["red:OFF", "red:OFF", "red:OFF", "red:OFF", "red:OFF", "red:OFF"]',
            9,
            "trials[0].buttons",
            "2 to 5 buttons, got 6",
        ),
        ("[1]", "[1.5]", 19, "trials[1].faults.fail_presses[0]", "whole number, got 1.5"),
        ("[1]", '["1"]', 19, "trials[1].faults.fail_presses[0]", "whole number, got '1'"),
        ("[1]", "[true]", 19, "trials[1].faults.fail_presses[0]", "whole number, got true"),
        ("[1]", "[2, 0]", 19, "trials[1].faults.fail_presses[1]", "at least 1, got 0"),
        ("[1]", "[2, 2]", 19, "trials[1].faults.fail_presses[1]", "listed twice"),
        ("point = 2", "point = 3", 16, "trials[1].say[1].point", "slot 3 is out of range"),
        ("point = 2", "point = -1", 16, "trials[1].say[1].point", "at least 0"),
        ('"auto"', '"manual"', 18, "trials[1].feedback", "unknown feedback 'manual'"),
        ("[goals.buttons-on]", "[goals.other]", 18, "trials[1].feedback", "needs [goals.<task>]"),
        ('type = "button"', 'color = "pink"', 5, "goals.buttons-on.where.color", "unknown color"),
        ('state = "ON"', 'state = "LIT"', 6, "goals.buttons-on.state", "unknown state 'LIT'"),
        ("seed = 1", "seed = 1.5", 2, "seed", "whole number"),
        ("seed = 1", "seed = 1\nfault_rate = 2", 3, "fault_rate", "probability from 0 to 1"),
        ('  "Do buttons-on",', "  42,", 15, "trials[1].say[0]", "expected a table"),
        ('say = ["Let', 'sey = ["Let', 10, "trials[0].sey", "unknown key 'sey'"),
        ('feedback = "auto"', 'answers = ["maybe"]', 18, "trials[1].answers[0]",
         "not an answer Leo understands"),
        ('feedback = "auto"', 'answers = ["Good!"]', 18, "trials[1].answers[0]",
         "'Good!' is not an answer"),
        ('feedback = "auto"', 'answers = "yes"', 18, "trials[1].answers", "expected a list"),
    ],
)
def test_bad_files_are_refused_with_file_line_field_and_reason(
    tmp_path, old, new, line, field, reason
):
    assert old in GOOD
    path = _write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(ScenarioError) as raised:
        load_scenario(path)
    error = raised.value
    message = str(error)
    assert str(path) in message
    assert f"bad.toml:{line}:" in message
    assert field in message
    assert reason in message
    assert (error.file, error.line, error.field) == (str(path), line, field)


def test_missing_keys_point_at_their_table(tmp_path):
    path = _write(tmp_path, GOOD.replace('say = ["Let', 'text = ["Let', 1))
    with pytest.raises(ScenarioError, match=r"bad\.toml:10: trials\[0\]\.text: unknown key"):
        load_scenario(path)
    path = _write(tmp_path, GOOD.replace('buttons = ["red:OFF", "green:ON"]\n', "", 1))
    with pytest.raises(ScenarioError, match=r"bad\.toml:8: trials\[0\]: missing key 'buttons'"):
        load_scenario(path)


@pytest.mark.parametrize(
    ("old", "new", "line"),
    [
        ("seed = 1", "seed = ", 2),
        ("[[trials]]", "[[trials]", 8),
        ('"Do buttons-on",', '"Do buttons-on",,', 15),
        ('name = "tiny"', 'name = "tiny', 1),
    ],
)
def test_toml_syntax_errors_give_toml_line(tmp_path, old, new, line):
    path = _write(tmp_path, GOOD.replace(old, new, 1))
    with pytest.raises(ScenarioError) as raised:
        load_scenario(path)
    message = str(raised.value)
    assert message.startswith(f"{path}:{line}:")
    assert "TOML syntax error" in message
    assert raised.value.line == line
