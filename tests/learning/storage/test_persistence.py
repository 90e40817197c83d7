import dataclasses
import json
import multiprocessing
import os
import random
import re
import signal
import stat
import time

import pytest

from learning import Action, TaskFileError, TaskLearner, TeachingError
from learning.storage import atomic
from learning.storage.codec import FORMAT, VERSION
from learning.storage.persistence import load_tasks
from learning.storage.schema import validate


def teach_all(leo, buttons, teach, run):
    """Four tasks: two by pressing, one of two sub-tasks, one just-do-it."""
    teach(leo, "buttons-on", buttons("red:OFF", "green:ON"), ["button0"])
    teach(leo, "buttons-on", buttons("red:OFF", "green:OFF"), ["button0", "button1"])
    teach(leo, "buttons-off", buttons("red:ON", "green:ON"), ["button0", "button1"])
    world = buttons("red:OFF", "green:OFF")
    leo.begin("on-then-off", world)
    for sub in ("buttons-on", "buttons-off"):
        world, _ = run(leo.execute(sub, world), world)
        leo.record_subtask(sub)
    leo.end(world)
    leo.begin("point-red", world)
    leo.record_action(Action("point", "button0"), world, world)
    leo.end(world)
    return leo


@pytest.fixture
def taught(buttons, teach, run):
    """The paper learner's tasks."""
    return teach_all(TaskLearner(mode="paper"), buttons, teach, run)


@pytest.fixture(params=["paper", "default"])
def learned(request, buttons, teach, run):
    """Either learner's tasks."""
    return teach_all(TaskLearner(mode=request.param), buttons, teach, run)


def test_round_trip_loads_back_equal(learned, tmp_path, buttons, run):
    taught = learned
    path = tmp_path / "tasks.json"
    taught.save(path)
    loaded = TaskLearner.load(path, mode=taught.name)
    assert dict(loaded.tasks) == dict(taught.tasks)
    for name in taught.tasks:
        assert loaded.best(name) == taught.best(name)
        if taught.name == "paper":
            assert list(loaded.task(name).coverage) == list(taught.task(name).coverage)
    world = buttons("red:OFF", "green:OFF", "blue:OFF")
    _, actions = run(loaded.execute("on-then-off", world), world)
    assert len(actions) == 6
    document = json.loads(path.read_text())
    assert document["format"] == FORMAT and document["version"] == VERSION


def test_loaded_tasks_keep_learning(learned, tmp_path, buttons, teach):
    taught = learned
    path = tmp_path / "tasks.json"
    taught.save(path)
    loaded = TaskLearner.load(path, mode=taught.name)
    for leo in (taught, loaded):
        teach(leo, "buttons-on", buttons("blue:OFF", "red:OFF"), ["button0", "button1"])
    assert dict(loaded.tasks) == dict(taught.tasks)
    assert loaded.summary("buttons-on")["hypotheses"] == 8
    assert loaded.summary("buttons-on") == taught.summary("buttons-on")


def test_crash_while_writing_leaves_the_old_file(taught, tmp_path, monkeypatch):
    path = tmp_path / "tasks.json"
    TaskLearner().save(path)
    old = path.read_text()

    def crash(descriptor):
        raise OSError("disk full")

    monkeypatch.setattr(os, "fsync", crash)
    with pytest.raises(TaskFileError, match="disk full"):
        taught.save(path)
    assert path.read_text() == old
    assert _files(tmp_path) == ["tasks.json"]


def test_crash_at_rename_leaves_the_old_file(taught, tmp_path, monkeypatch):
    path = tmp_path / "tasks.json"
    TaskLearner().save(path)
    old = path.read_text()

    def crash(source, target):
        raise OSError("power cut")

    monkeypatch.setattr(os, "replace", crash)
    with pytest.raises(TaskFileError, match="power cut"):
        taught.save(path)
    assert path.read_text() == old
    assert _files(tmp_path) == ["tasks.json"]


def _files(folder):
    """The files in ``folder`` but the save lock (which stays, as a lock must)."""
    return sorted(name for name in os.listdir(folder) if not name.endswith(".lock"))


@pytest.mark.parametrize(
    ("content", "reason"),
    [
        ('{"format": "leo-learning-tasks", "vers', "corrupt, not valid JSON"),
        (b"\xff\xfe\x00garbage", "corrupt, not valid JSON"),
        ('{"format": "leo-learning-tasks", "version": 99, "tasks": []}', "format version 99"),
        ('{"format": "something-else", "version": 1, "tasks": []}', "not a task file"),
        ("[1, 2, 3]", "not a task file"),
        ('{"format": "leo-learning-tasks", "version": 1, "tasks": [{"name": "x"}]}',
         r"\$\.tasks\[0\]: 'examples' is a required property"),
        ('{"format": "leo-learning-tasks", "version": 1, "tasks": [{"name": "x", "examples": 1,'
         ' "hypotheses": [{"executables": [], "coverage": 1, "goal": {"kind": "maybe",'
         ' "beliefs": []}}]}]}', r"\$\.tasks\[0\]\.hypotheses\[0\]\."),
    ],
)
def test_bad_files_are_refused_naming_file_and_reason(tmp_path, content, reason):
    path = tmp_path / "tasks.json"
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)
    with pytest.raises(TaskFileError, match=reason) as caught:
        TaskLearner.load(path)
    assert str(caught.value).startswith(str(path))
    assert caught.value.path == path


def test_missing_file_is_refused(tmp_path):
    with pytest.raises(TaskFileError, match="cannot read"):
        load_tasks(tmp_path / "absent.json")


# -- deep validation: every bad value refused with its JSON path ----------------------------


def _first(document, predicate):
    """(task index, hypothesis index, executable index) of the first executable matching."""
    for t, task in enumerate(document["tasks"]):
        for h, hypothesis in enumerate(task["hypotheses"]):
            for e, executable in enumerate(hypothesis["executables"]):
                if predicate(executable):
                    return t, h, e
    raise AssertionError("no such executable")


def _set_examples(value):
    def change(d):
        d["tasks"][0]["examples"] = value
        return "$.tasks[0].examples"
    return change


def _set_coverage(value):
    def change(d):
        d["tasks"][0]["hypotheses"][0]["coverage"] = value
        return "$.tasks[0].hypotheses[0].coverage"
    return change


def _no_hypotheses(d):
    d["tasks"][1]["hypotheses"] = []
    return "$.tasks[1].hypotheses"


def _unknown_subtask(d):
    t, h, e = _first(d, lambda x: "subtask" in x)
    d["tasks"][t]["hypotheses"][h]["executables"][e]["subtask"] = "juggle"
    return f"$.tasks[{t}].hypotheses[{h}].executables[{e}].subtask"


def _explode(d):
    t, h, e = _first(d, lambda x: "primitive" in x)
    d["tasks"][t]["hypotheses"][h]["executables"][e]["primitive"] = "explode"
    return f"$.tasks[{t}].hypotheses[{h}].executables[{e}].primitive"


def _duplicate_name(d):
    d["tasks"][2]["name"] = d["tasks"][0]["name"]
    return "$.tasks[2].name"


def _duplicate_hypothesis(d):
    hypotheses = d["tasks"][0]["hypotheses"]
    hypotheses.append(json.loads(json.dumps(hypotheses[0])))
    return f"$.tasks[0].hypotheses[{len(hypotheses) - 1}]"


def _unknown_key(d):
    d["tasks"][0]["hypotheses"][0]["weight"] = 2
    return "$.tasks[0].hypotheses[0]"


def _bad_kind(d):
    d["tasks"][0]["hypotheses"][0]["goal"]["kind"] = "maybe"
    return "$.tasks[0].hypotheses[0].goal.kind"


def _state_change_without_change(d):
    d["tasks"][0]["hypotheses"][0]["goal"]["beliefs"][0]["expectation"] = {}
    return "$.tasks[0].hypotheses[0].goal.beliefs[0].expectation"


def _feature_list(d):
    d["tasks"][0]["hypotheses"][0]["goal"]["beliefs"][0]["criteria"]["color"] = ["red"]
    return "$.tasks[0].hypotheses[0].goal.beliefs[0].criteria.color"


def _abstract_in_a_sequence(d):
    t, h, _ = _first(d, lambda x: "abstract" in x)
    executables = d["tasks"][t]["hypotheses"][h]["executables"]
    executables.append(dict(executables[0]))
    return f"$.tasks[{t}].hypotheses[{h}].executables[0]"


def _task_as_string(d):
    d["tasks"][3] = "point-red"
    return "$.tasks[3]"


@pytest.mark.parametrize(
    ("change", "reason"),
    [
        (_set_examples(0), "less than the minimum of 1"),
        (_set_examples("3"), "is not of type 'integer'"),
        (_set_coverage(10**400), "100000…(401 digits) is greater than the maximum of 1000000000"),
        (_set_coverage(-1), "less than the minimum of 0"),
        (_set_coverage(2.5), "is not of type 'integer'"),
        (_set_coverage(True), "is not of type 'integer'"),
        (_set_coverage(99), "99 exceeds the task's 2 examples"),
        (_no_hypotheses, "should be non-empty"),
        (_unknown_subtask, "unknown sub-task 'juggle'"),
        (_explode, "unknown primitive 'explode' (this robot's: look, point, press)"),
        (_duplicate_name, "duplicate task name 'buttons-on' (also $.tasks[0])"),
        (_duplicate_hypothesis, "the same hypothesis as $.tasks[0].hypotheses[0]"),
        (_unknown_key, "'weight' was unexpected"),
        (_bad_kind, "'maybe' is not one of ['state-change', 'just-do-it']"),
        (_state_change_without_change, "a state-change belief expects a change"),
        (_feature_list, "is not of type 'string', 'number', 'boolean'"),
        (_abstract_in_a_sequence, "an abstract action is a hypothesis's only executable"),
        (_task_as_string, "is not of type 'object'"),
    ],
)
def test_a_bad_value_is_refused_with_its_json_path(taught, tmp_path, change, reason):
    path = tmp_path / "tasks.json"
    taught.save(path)
    document = json.loads(path.read_text())
    where = change(document)
    path.write_text(json.dumps(document))
    before = path.read_bytes()
    with pytest.raises(TaskFileError) as caught:
        TaskLearner.load(path, primitives={"press", "point", "look"})
    assert str(caught.value).startswith(f"{path}: {where}: ")
    assert reason in str(caught.value)
    assert path.read_bytes() == before


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ('{"format": "leo-learning-tasks", "version": 1, "tasks": [], "x": NaN}', "NaN"),
        ('{"format": "leo-learning-tasks", "version": 1, "tasks": [], "x": 1e400}', "too large"),
        ('{"format": "leo-learning-tasks", "version": 3, "tasks": []}', "$.version"),
    ],
)
def test_numbers_json_cannot_hold_and_other_versions_are_refused(tmp_path, text, reason):
    path = tmp_path / "tasks.json"
    path.write_text(text)
    with pytest.raises(TaskFileError, match=re.escape(reason)):
        load_tasks(path)


def test_a_valid_file_passes_every_check(taught, tmp_path):
    path = tmp_path / "tasks.json"
    taught.save(path)
    assert validate(json.loads(path.read_text()), {"press", "point", "look"}) is None
    assert sorted(t.name for t in load_tasks(path)) == sorted(taught.tasks)


# -- sharing a file: lock, merge by task name -----------------------------------------------


def test_a_save_keeps_tasks_another_writer_saved_meanwhile(tmp_path, buttons, teach):
    path = tmp_path / "tasks.json"
    first, second = TaskLearner(), TaskLearner()
    teach(first, "red-on", buttons("red:OFF", "green:OFF"), ["button0"])
    teach(second, "green-on", buttons("red:OFF", "green:OFF"), ["button1"])
    assert first.save(path).tasks == ("red-on",)
    result = second.save(path)
    assert result.tasks == ("red-on", "green-on") and result.kept == ("red-on",)
    assert "kept from another session: red-on" in str(result)
    assert sorted(TaskLearner.load(path).tasks) == ["green-on", "red-on"]
    assert second.knows("red-on")  # the learner now knows the merged file


def test_a_task_both_writers_taught_gets_both_writers_examples(tmp_path, buttons, teach):
    path = tmp_path / "tasks.json"
    start = TaskLearner(mode="paper")
    teach(start, "buttons-on", buttons("red:OFF", "green:ON"), ["button0"])
    start.save(path)
    one, two = TaskLearner.load(path, mode="paper"), TaskLearner.load(path, mode="paper")
    teach(one, "buttons-on", buttons("red:OFF", "green:OFF"), ["button0", "button1"])
    teach(two, "buttons-on", buttons("blue:OFF", "red:OFF"), ["button0", "button1"])
    two.save(path)
    result = one.save(path)
    assert result.merged == ("buttons-on",)
    merged = TaskLearner.load(path, mode="paper").task("buttons-on")
    alone = TaskLearner(mode="paper")
    for world, targets in ((buttons("red:OFF", "green:ON"), ["button0"]),
                           (buttons("blue:OFF", "red:OFF"), ["button0", "button1"]),
                           (buttons("red:OFF", "green:OFF"), ["button0", "button1"])):
        teach(alone, "buttons-on", world, targets)
    assert merged.examples == 3
    assert dict(merged.coverage) == dict(alone.task("buttons-on").coverage)


def test_a_symlinked_file_is_written_through_and_keeps_its_mode(taught, tmp_path):
    target = tmp_path / "real.json"
    TaskLearner().save(target)
    os.chmod(target, 0o640)
    link = tmp_path / "link.json"
    link.symlink_to(target)
    taught.save(link)
    assert link.is_symlink() and os.readlink(link) == str(target)
    assert sorted(t.name for t in load_tasks(target)) == sorted(taught.tasks)
    assert stat.S_IMODE(target.stat().st_mode) == 0o640


def test_a_new_file_takes_the_umask(taught, tmp_path):
    old = os.umask(0o027)
    try:
        taught.save(tmp_path / "new.json")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "new.json").stat().st_mode) == 0o640


def _writer(path: str, who: str, rounds: int, world: dict, teach) -> None:
    """Teach one task of its own and one shared task per round, saving after each."""
    learner = TaskLearner.load(path) if os.path.exists(path) else TaskLearner()
    for round_ in range(rounds):
        teach(learner, f"{who}-{round_}", world, ["button0"])
        teach(learner, "shared", world, ["button1"])
        learner.save(path)


def test_two_processes_saving_into_one_file_lose_nothing(tmp_path, buttons, teach):
    path = str(tmp_path / "tasks.json")
    fork = multiprocessing.get_context("fork")
    world = buttons("red:OFF", "green:OFF")
    writers = [fork.Process(target=_writer, args=(path, who, 20, world, teach))
               for who in ("a", "b")]
    for writer in writers:
        writer.start()
    for writer in writers:
        writer.join(60)
        assert writer.exitcode == 0
    tasks = {t.name: t for t in load_tasks(path)}
    assert set(tasks) == {f"{who}-{r}" for who in "ab" for r in range(20)} | {"shared"}
    assert tasks["shared"].examples == 40
    assert atomic.temporaries(atomic.resolve(path)) == []


def _saver(path: str, versions: list[list]) -> None:
    """Save the versions in turn, forever (until killed)."""
    while True:
        for tasks in versions:
            learner = TaskLearner(tasks, mode="paper")
            learner.save(path)


def test_a_save_killed_at_any_point_leaves_the_old_or_the_new_file(tmp_path, taught):
    path = tmp_path / "tasks.json"
    small = list(taught.tasks.values())[:1]
    versions = [small, list(taught.tasks.values())]
    TaskLearner(small, mode="paper").save(path)
    names = [sorted(t.name for t in version) for version in versions]
    fork = multiprocessing.get_context("fork")
    rng = random.Random(15)
    leftovers = 0
    for _ in range(20):
        saver = fork.Process(target=_saver, args=(str(path), versions))
        saver.start()
        time.sleep(rng.uniform(0.01, 0.08))
        os.kill(saver.pid, signal.SIGKILL)
        saver.join()
        assert sorted(t.name for t in load_tasks(path)) in names  # whole: old or new
        leftovers += len(atomic.temporaries(path))
        # The next start sweeps the dead writer's file.
        TaskLearner.load(path, mode="paper").save(path)
        assert atomic.temporaries(path) == []
    assert _files(tmp_path) == ["tasks.json"]
    print(f"killed 20 saves, {leftovers} mid-write")


def test_every_kind_of_task_the_learner_makes_loads_back(taught, tmp_path, buttons):
    world = buttons("red:OFF", "green:OFF")
    taught.begin("nothing", world)  # a lesson without a step
    taught.end(world)
    path = tmp_path / "tasks.json"
    taught.save(path)
    assert validate(json.loads(path.read_text()), {"press", "point", "look"}) is None
    assert {t.name: t for t in load_tasks(path)} == dict(taught.tasks)


def test_a_default_task_both_writers_taught_gets_both_writers_examples(tmp_path, buttons, teach):
    path = tmp_path / "tasks.json"
    start = TaskLearner()
    teach(start, "buttons-on", buttons("red:OFF", "green:ON"), ["button0"])
    start.save(path)
    one, two = TaskLearner.load(path), TaskLearner.load(path)
    teach(one, "buttons-on", buttons("red:OFF", "green:OFF"), ["button0", "button1"])
    teach(two, "buttons-on", buttons("blue:OFF", "red:OFF"), ["button0", "button1"])
    two.save(path)
    assert one.save(path).merged == ("buttons-on",)
    merged = TaskLearner.load(path).task("buttons-on")
    assert merged.examples == 3
    assert [e.start["button0"]["color"] for e in merged.history] == ["red", "blue", "red"]


@pytest.mark.parametrize(
    ("change", "where"),
    [
        (lambda t: t["history"][0]["steps"].append({"abstract": "press"}),
         "$.tasks[0].history[0].steps[1]"),
        (lambda t: t["history"][0]["steps"].append({"subtask": "nothing"}),
         "$.tasks[0].history[0].steps[1].subtask"),
        (lambda t: t.pop("asked"), "$.tasks[0]"),
        (lambda t: t["answers"].append({"label": "press", "subject": "x", "world": {},
                                        "pending": True}), "$.tasks[0].answers[0].subject"),
        (lambda t: t["answers"].append({"feature": "color", "matters": "yes", "value": None}),
         "$.tasks[0].answers[0].matters"),
    ],
)
def test_a_bad_default_task_is_refused_with_its_json_path(tmp_path, buttons, teach, change,
                                                          where):
    path = tmp_path / "tasks.json"
    leo = TaskLearner()
    teach(leo, "buttons-on", buttons("red:OFF", "green:ON"), ["button0"])
    leo.save(path)
    document = json.loads(path.read_text())
    change(document["tasks"][0])
    path.write_text(json.dumps(document))
    with pytest.raises(TaskFileError) as caught:
        TaskLearner.load(path)
    assert str(caught.value).startswith(f"{path}: {where}")


def test_a_version_1_file_loads_into_the_paper_learner(tmp_path, taught):
    path = tmp_path / "tasks.json"
    taught.save(path)
    document = json.loads(path.read_text())
    document["version"] = 1
    path.write_text(json.dumps(document))
    assert dict(TaskLearner.load(path, mode="paper").tasks) == dict(taught.tasks)


# -- bounds: what no save writes is refused on load, and the reverse ------------------------


@pytest.mark.parametrize(("content", "reason"), [
    ('{"format": "leo-learning-tasks", "tasks": ' + "[" * 100_000 + "]" * 100_000 + "}",
     "nested more than 64 deep"),
    ('{"format": "leo-learning-tasks", "version": 2, "tasks": ' + "[" * 70 + "]" * 70 + "}",
     "nested more than 64 deep"),
    ("", "corrupt, not valid JSON"),
])
def test_a_file_nested_too_deep_is_refused_in_one_line(tmp_path, content, reason):
    path = tmp_path / "tasks.json"
    path.write_text(content)
    with pytest.raises(TaskFileError, match=reason) as caught:
        load_tasks(path)
    assert "\n" not in str(caught.value)


def test_a_file_of_more_than_64_mib_is_refused_without_reading_it_all(tmp_path):
    path = tmp_path / "tasks.json"
    with path.open("wb") as file:
        file.truncate(65 * 2**20)  # sparse: 65 MiB of zero bytes
    with pytest.raises(TaskFileError, match="larger than 64 MiB; is it the right file"):
        load_tasks(path)


def test_a_task_name_no_file_could_hold_is_refused_when_taught(buttons, teach):
    leo = TaskLearner()
    with pytest.raises(TeachingError, match="a task's name has at most 200 characters, not 250"):
        teach(leo, "x" * 250, buttons("red:OFF", "green:OFF"), ["button0"])
    teach(leo, "x" * 200, buttons("red:OFF", "green:OFF"), ["button0"])
    assert leo.knows("x" * 200)


@pytest.mark.parametrize("mode", ["paper", "default"])
def test_a_save_the_next_load_would_refuse_writes_nothing(tmp_path, buttons, teach, mode):
    path = tmp_path / "tasks.json"
    leo = TaskLearner(mode=mode)
    teach(leo, "red-on", buttons("red:OFF", "green:OFF"), ["button0"])
    leo.save(path)
    before = path.read_bytes()
    leo._tasks["y" * 250] = dataclasses.replace(leo.task("red-on"), name="y" * 250)
    with pytest.raises(TaskFileError, match=r"not saved, the next run could not load it: "
                       r"\$\.tasks\[1\]\.name: .* is too long"):
        leo.save(path)
    assert path.read_bytes() == before
    assert sorted(TaskLearner.load(path, mode=mode).tasks) == ["red-on"]


@pytest.mark.parametrize(("first", "second"), [("paper", "default"), ("default", "paper")])
def test_two_learners_saving_into_one_new_file_leave_it_loadable(tmp_path, buttons, teach,
                                                                   first, second):
    path = tmp_path / "tasks.json"
    learners = {mode: TaskLearner(mode=mode) for mode in (first, second)}
    for mode, leo in learners.items():
        teach(leo, f"{mode}-red-on", buttons("red:OFF", "green:OFF"), ["button0"])
    learners[first].save(path)
    with pytest.raises(TaskFileError, match=r"task file keeps the tasks of one learner"):
        learners[second].save(path)
    assert sorted(TaskLearner.load(path, mode=first).tasks) == [f"{first}-red-on"]


def test_a_file_of_both_learners_tasks_is_refused_naming_the_odd_one(tmp_path, buttons, teach):
    documents = {}
    for mode in ("paper", "default"):
        leo = TaskLearner(mode=mode)
        teach(leo, f"{mode}-red-on", buttons("red:OFF", "green:OFF"), ["button0"])
        leo.save(tmp_path / f"{mode}.json")
        documents[mode] = json.loads((tmp_path / f"{mode}.json").read_text())
    mixed = {**documents["default"], "tasks": documents["paper"]["tasks"]
             + documents["default"]["tasks"]}
    assert validate(mixed) == ("$.tasks[1]: a default-learner task in a file of paper-learner "
                               "tasks ($.tasks[0]); a task file keeps the tasks of one learner")


def test_a_claim_creates_the_file_for_its_learner_and_the_other_learner_is_refused(tmp_path):
    path = tmp_path / "tasks.json"
    TaskLearner(mode="paper").claim(path)
    claimed = path.read_bytes()
    assert json.loads(claimed) == {"format": FORMAT, "version": VERSION, "learner": "paper",
                                   "tasks": []}
    for refused in (TaskLearner().claim, TaskLearner().restore):
        with pytest.raises(TaskFileError, match=r"\$\.learner: the file is the paper learner's"):
            refused(path)
    assert path.read_bytes() == claimed
    again = TaskLearner(mode="paper")
    again.claim(path)  # the same learner's: read, not written
    assert path.read_bytes() == claimed and not again.tasks
