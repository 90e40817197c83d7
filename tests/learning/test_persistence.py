import json
import os

import pytest

from learning import Action, TaskFileError, TaskLearner
from learning.persistence import FORMAT, VERSION, load_tasks


@pytest.fixture
def taught(buttons, press, teach, run):
    leo = TaskLearner()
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


def test_round_trip_loads_back_equal(taught, tmp_path, buttons, run):
    path = tmp_path / "tasks.json"
    taught.save(path)
    loaded = TaskLearner.load(path)
    assert dict(loaded.tasks) == dict(taught.tasks)
    for name in taught.tasks:
        assert loaded.best(name) == taught.best(name)
        assert list(loaded.task(name).coverage) == list(taught.task(name).coverage)
    world = buttons("red:OFF", "green:OFF", "blue:OFF")
    _, actions = run(loaded.execute("on-then-off", world), world)
    assert len(actions) == 6
    document = json.loads(path.read_text())
    assert document["format"] == FORMAT and document["version"] == VERSION


def test_loaded_tasks_keep_learning(taught, tmp_path, buttons, teach):
    path = tmp_path / "tasks.json"
    taught.save(path)
    loaded = TaskLearner.load(path)
    for leo in (taught, loaded):
        teach(leo, "buttons-on", buttons("blue:OFF", "red:OFF"), ["button0", "button1"])
    assert dict(loaded.tasks) == dict(taught.tasks)
    assert len(loaded.task("buttons-on").coverage) == 8


def test_crash_while_writing_leaves_the_old_file(taught, tmp_path, monkeypatch):
    path = tmp_path / "tasks.json"
    TaskLearner().save(path)
    old = path.read_text()

    def crash(document, handle, **kwargs):
        handle.write('{"format": "leo-learning-tasks", "ver')
        raise OSError("disk full")

    monkeypatch.setattr(json, "dump", crash)
    with pytest.raises(OSError, match="disk full"):
        taught.save(path)
    assert path.read_text() == old
    assert os.listdir(tmp_path) == ["tasks.json"]


def test_crash_at_rename_leaves_the_old_file(taught, tmp_path, monkeypatch):
    path = tmp_path / "tasks.json"
    TaskLearner().save(path)
    old = path.read_text()

    def crash(source, target):
        raise OSError("power cut")

    monkeypatch.setattr(os, "replace", crash)
    with pytest.raises(OSError, match="power cut"):
        taught.save(path)
    assert path.read_text() == old
    assert os.listdir(tmp_path) == ["tasks.json"]


@pytest.mark.parametrize(
    ("content", "reason"),
    [
        ('{"format": "leo-learning-tasks", "vers', "corrupt, not valid JSON"),
        (b"\xff\xfe\x00garbage", "corrupt, not valid JSON"),
        ('{"format": "leo-learning-tasks", "version": 99, "tasks": []}', "format version 99"),
        ('{"format": "something-else", "version": 1, "tasks": []}', "not a task file"),
        ("[1, 2, 3]", "not a task file"),
        ('{"format": "leo-learning-tasks", "version": 1, "tasks": [{"name": "x"}]}',
         "malformed task data"),
        ('{"format": "leo-learning-tasks", "version": 1, "tasks": [{"name": "x", "examples": 1,'
         ' "hypotheses": [{"executables": [], "coverage": 1, "goal": {"kind": "maybe",'
         ' "beliefs": []}}]}]}', "malformed task data"),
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
