"""--learner NAME|module:factory: built-ins, a user's module, and every refusal (exit 2)."""

import sys
from pathlib import Path

import pytest

from learning import DefaultLearner, PaperLearner
from learning.qlearning.qlearner import QLearner
from leo.cli import main
from leo.learners import BUILTIN, LearnerError, build, resolve

FACTORIES = """\
from learning.qlearning.qlearner import QLearner

def seeded(seed):
    return QLearner(seed)

def plain():
    return QLearner(7)

def broken():
    raise RuntimeError("no weights here")

def wrong():
    return object()

NOT_CALLABLE = 3
"""


@pytest.fixture
def module(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> str:
    (tmp_path / "user_learners.py").write_text(FACTORIES)
    monkeypatch.syspath_prepend(str(tmp_path))
    monkeypatch.chdir(tmp_path)
    yield "user_learners"
    sys.modules.pop("user_learners", None)


def test_the_built_ins_make_their_learners() -> None:
    assert sorted(BUILTIN) == ["default", "paper", "qlearning", "qlearning-seeded"]
    assert isinstance(build("default"), DefaultLearner) and build("default").name == "default"
    assert isinstance(build("paper"), PaperLearner)
    assert isinstance(build("qlearning-seeded", 3), QLearner) and build("qlearning-seeded").seeded


def test_a_users_factory_is_imported_and_given_the_seed_if_it_takes_one(module: str) -> None:
    learner = build(f"{module}:seeded", 5)
    assert isinstance(learner, QLearner)
    assert build(f"{module}:plain", 5).name == "qlearning"
    assert resolve(f"{module}:seeded").description == f"a user's learner ({module}:seeded)"


@pytest.mark.parametrize(("spec", "reason"), [
    ("nosuch", "not a learner: one of default, paper, qlearning, qlearning-seeded, or "
               "module:factory"),
    ("no_such_module:make", "no module named 'no_such_module'"),
    ("user_learners:absent", "module user_learners has no attribute 'absent'"),
    ("user_learners:NOT_CALLABLE", "NOT_CALLABLE is a int, not a callable"),
    ("user_learners:broken", "the factory raised RuntimeError: no weights here"),
    ("user_learners:wrong", "the factory returned a object, not a Learner: it lacks name, asks"),
])
def test_a_bad_learner_is_refused_with_the_reason(module: str, spec: str, reason: str) -> None:
    with pytest.raises(LearnerError) as error:
        build(spec)
    assert str(error.value).startswith(f"--learner {spec}: {reason}")


@pytest.mark.parametrize("command", [["teach", "just-do-it"], ["chat"], ["serve", "--port", "0"],
                                     ["study", "benchmark"]])
def test_every_front_end_refuses_a_bad_learner_before_anything_runs(
    module: str, tmp_path: Path, command: list[str], capsys: pytest.CaptureFixture
) -> None:
    before = sorted(p.name for p in tmp_path.iterdir())
    report = tmp_path / "r.json"
    extra = ["--report", str(report)] if command[0] == "teach" else []
    assert main([*command, "--learner", "user_learners:wrong", *extra]) == 2
    captured = capsys.readouterr()
    assert "--learner user_learners:wrong: the factory returned a object, not a Learner" in \
        captured.err
    assert "teacher" not in captured.out
    assert sorted(p.name for p in tmp_path.iterdir()) == before


def test_a_malformed_spec_is_an_argument_error(capsys: pytest.CaptureFixture) -> None:
    assert main(["teach", "--learner", "not a:spec"]) == 2
    assert "argument --learner: 'not a:spec' is not one of default, paper, qlearning, " \
        "qlearning-seeded or module:factory" in capsys.readouterr().err


def test_a_study_file_names_a_users_learner_and_refuses_a_bad_one(module: str) -> None:
    from leo.studies.study import StudyError, parse_study

    text = ('name = "mine"\nseeds = [0]\n[lessons]\nbuiltin = ["just-do-it"]\n'
            '[conditions]\nlearner = ["{}"]\nquestions = [true]\nteacher = ["scripted"]\n')
    study = parse_study(text.format("user_learners:seeded"))
    assert [c.name for c in study.conditions] == ["user_learners:seeded/scripted/f0/s0"]
    with pytest.raises(StudyError) as error:
        parse_study(text.format("user_learners:broken"))
    assert "conditions.learner[0]: the factory raised RuntimeError: no weights here" in str(
        error.value)
    with pytest.raises(StudyError, match=r"unknown learner 'nosuch' \(known: default, paper, "
                       r"qlearning, qlearning-seeded, or module:factory\)"):
        parse_study(text.format("nosuch"))
