"""The results database: the documented schema, WAL, one transaction per cell, resumable; only
a results database of this schema version is used, anything else left untouched; --status."""

import hashlib
import re
import sqlite3
from contextlib import closing
from pathlib import Path

import pytest

from leo.cli import main
from leo.studies.store import (
    SCHEMA,
    SCHEMA_VERSION,
    SESSION_COLUMNS,
    TRIAL_COLUMNS,
    Store,
    StoreError,
)

DOCS = Path(__file__).parents[3] / "docs" / "studies.md"


def session(cell: str, **values) -> dict:
    base = {column: None for column in SESSION_COLUMNS}
    base |= {"study": "s", "cell": cell, "lesson": "all-on-0", "family": "all-on",
             "condition": "default/demonstrating/f0/s0", "learner": "default", "questions": 0,
             "teacher": "demonstrating", "fault_rate": 0.0, "speech_failure_rate": 0.0,
             "seed": 0}
    return base | values


def trial(cell: str, index: int) -> dict:
    return {"study": "s", "cell": cell, "trial": index, "task": "buttons-on",
            "kind": "request", "buttons": "red:OFF,green:ON", "turns": 2, "unaided": 1,
            "leading_presses": 0, "questions": 0, "confidence": 0.5, "examples": 2,
            "sim_time_s": 12.5 * index}


def test_the_schema_is_the_documented_one(tmp_path) -> None:
    assert SCHEMA.strip() in DOCS.read_text(encoding="utf-8")
    store = Store(tmp_path / "r.sqlite")
    store.close()
    db = sqlite3.connect(tmp_path / "r.sqlite")
    for table, columns in (("sessions", SESSION_COLUMNS), ("trials", TRIAL_COLUMNS)):
        found = [row[1] for row in db.execute(f"PRAGMA table_info({table})")]
        assert tuple(found) == columns
        assert all(f"`{column}`" in DOCS.read_text(encoding="utf-8") for column in columns)
    assert db.execute("PRAGMA journal_mode").fetchone() == ("wal",)


def test_cells_are_written_whole_and_found_again(tmp_path) -> None:
    store = Store(tmp_path / "r.sqlite")
    store.write(session("a", mastered=1, turns_to_mastery=4), [trial("a", 1), trial("a", 2)])
    store.write(session("b", failure="ValueError: boom (x.py:3)"), [])
    with pytest.raises(sqlite3.IntegrityError):  # a trial row without its columns: nothing kept
        store.write(session("c"), [trial("c", 1), {"study": "s", "cell": "c", "trial": 2}])
    store.close()
    again = Store(tmp_path / "r.sqlite")
    assert again.done("s") == {"a", "b"} and again.done("other") == set()
    rows = again.sessions("s")
    assert [(r["cell"], r["mastered"], r["failure"]) for r in rows] == [
        ("a", 1, None), ("b", None, "ValueError: boom (x.py:3)")]
    assert [(t["cell"], t["trial"], t["sim_time_s"]) for t in again.trials("s")] == [
        ("a", 1, 12.5), ("a", 2, 25.0)]


def test_a_file_that_is_not_a_database_is_refused(tmp_path) -> None:
    path = tmp_path / "notes.sqlite"
    path.write_text("not a database, " * 100)
    with pytest.raises(StoreError, match=f"--db {path}: cannot use it as a results database"):
        Store(path)
    assert path.read_text() == "not a database, " * 100


def test_a_database_from_before_posterior_share_gets_the_column(tmp_path) -> None:
    path = tmp_path / "old.sqlite"
    old = SCHEMA.replace("    posterior_share REAL,", "").replace(
        "-- the best hypothesis's posterior share after the trial\n", "")
    assert "posterior_share" not in old
    with sqlite3.connect(path) as db:
        db.executescript(old)
        db.execute("INSERT INTO trials (study, cell, trial, kind, buttons, turns, "
                   "leading_presses, questions, sim_time_s) VALUES "
                   "('s', 'a', 1, 'request', 'red:OFF', 1, 0, 0, 1.0)")
    db.close()
    store = Store(path)
    store.write(session("b"), [trial("b", 1) | {"posterior_share": 0.25}])
    rows = {row["cell"]: row for row in store.trials("s")}
    store.close()
    assert rows["a"]["posterior_share"] is None and rows["b"]["posterior_share"] == 0.25


def test_a_version_2_database_gets_how_leo_perceived_and_heard_from_its_conditions(
        tmp_path) -> None:
    path = tmp_path / "v2.sqlite"
    old = "\n".join(line for line in SCHEMA.splitlines()
                    if not line.lstrip().startswith(("perception ", "speech ", "speech_snr_db ")))
    with closing(sqlite3.connect(path)) as db, db:
        db.executescript(old)
        db.execute("PRAGMA user_version = 2")
        for cell, condition in (("a", "default/scripted/f0/s0"),
                                ("b", "paper/scripted/f0/s0/vision"),
                                ("c", "default/scripted/f0/s0/asr20dB"),
                                ("d", "default/scripted/f0/s0/vision/asr-5dB"),
                                ("e", "default/scripted/f0/s0/asr")):
            db.execute("INSERT INTO sessions (study, cell, lesson, family, condition, learner, "
                       "questions, teacher, fault_rate, speech_failure_rate, seed) VALUES "
                       "('s', ?, 'l', 'f', ?, 'default', 1, 'scripted', 0, 0, 0)",
                       (cell, condition))
    store = Store(path)
    senses = [(r["cell"], r["perception"], r["speech"], r["speech_snr_db"])
              for r in store.sessions("s")]
    store.close()
    assert senses == [("a", "state", "text", None), ("b", "vision", "text", None),
                      ("c", "state", "asr", 20.0), ("d", "vision", "asr", -5.0),
                      ("e", "state", "asr", None)]
    with closing(sqlite3.connect(path)) as db:
        assert db.execute("PRAGMA user_version").fetchone() == (SCHEMA_VERSION,) == (3,)


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _foreign(path: Path, *statements: str) -> str:
    """An SQLite file of another program, made with ``statements``; its digest."""
    with closing(sqlite3.connect(path)) as db, db:
        for statement in statements:
            db.execute(statement)
    return _digest(path)


@pytest.mark.parametrize(("statements", "reason"), [
    (("CREATE TABLE notes (id INTEGER PRIMARY KEY, text TEXT)",
      "INSERT INTO notes (text) VALUES ('keep me')"), "another program's tables: 'notes'"),
    (("CREATE TABLE sessions (id INTEGER, user TEXT, cell TEXT)",),
     "its sessions table has other columns: missing study, lesson"),
    (("CREATE TABLE \"it's\x1b[2J\" (x)",), "another program's tables: \"it's\\x1b[2J\""),
    (("CREATE TABLE sessions (study TEXT)", "PRAGMA user_version = 7"),
     "it says schema version 7"),
])
def test_a_database_of_another_program_or_version_is_refused_untouched(
        tmp_path, capsys, statements, reason) -> None:
    path = tmp_path / "other.sqlite"
    digest = _foreign(path, *statements)
    assert main(["study", "quick", "--db", str(path), "--no-progress"]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"leo study: --db {path}: not a results database of schema version "
                          f"{SCHEMA_VERSION} (") and reason in err
    assert _digest(path) == digest  # byte for byte
    assert sorted(p.name for p in tmp_path.iterdir()) == ["other.sqlite"]  # no -wal, no -shm
    with pytest.raises(StoreError, match=re.escape(reason)):
        Store(path)
    assert _digest(path) == digest


def test_an_empty_file_becomes_a_results_database_and_is_used_again(tmp_path) -> None:
    path = tmp_path / "empty.sqlite"
    path.touch()
    Store(path).close()
    with closing(sqlite3.connect(path)) as db:
        assert db.execute("PRAGMA user_version").fetchone() == (SCHEMA_VERSION,)
    store = Store(path)
    store.write(session("a"), [])
    assert store.done("s") == {"a"}


def test_status_prints_done_failed_remaining_and_the_rate(tmp_path, capsys, monkeypatch) -> None:
    path = tmp_path / "r.sqlite"
    clock = iter([1000.0, 1010.0, 1030.0])  # the run starts, then two cells are stored
    monkeypatch.setattr("leo.studies.store.time.time", lambda: next(clock))
    store = Store(path)
    name = "s\x1b[2J"  # a study's name is shown escaped, as notes are
    store.start(name, 5, "study.toml")
    store.write(session("a", study=name), [trial("a", 1) | {"study": name}])
    store.write(session("b", study=name, failure="ValueError: boom (x.py:3)"), [])
    store.close()
    digest = _digest(path)
    monkeypatch.setattr("leo.studies.command.time.time", lambda: 1040.0)
    assert main(["study", "--status", str(path)]) == 0
    out = capsys.readouterr().out.strip()
    assert out == ("s\\x1b[2J: 5 cells, 1 done, 1 failed, 3 remaining; last run: 2 cells at "
                   "0.0667 cells/s, the last stored 10 s ago, about 45 s to go at that rate")
    assert _digest(path) == digest
    assert main(["study", "--status", str(tmp_path / "none.sqlite")]) == 2
    assert "no results database there" in capsys.readouterr().err
    assert not (tmp_path / "none.sqlite").exists()
    assert main(["study"]) == 2 and main(["study", "quick", "--status", str(path)]) == 2
