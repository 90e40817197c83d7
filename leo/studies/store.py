"""The results of studies in SQLite (stdlib ``sqlite3``, write-ahead log): one row per session
and one per trial, each cell written in one transaction, so a killed study loses no finished
cell and a re-run skips the cells already stored; one row per study with its size and the start
of its last run, for ``leo study --status``.

An existing file is used only if it is a results database of this schema version (its
``user_version``, its tables and their columns), checked read-only before anything is written:
another program's SQLite file is refused and left byte for byte as it was.
"""

from __future__ import annotations

import re
import sqlite3
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

from leo.errors import UsageError

SCHEMA = """\
CREATE TABLE IF NOT EXISTS sessions (
    study TEXT NOT NULL,               -- the study's name
    cell TEXT NOT NULL,                -- lesson|condition|seed, unique within the study
    lesson TEXT NOT NULL,              -- scenario name, or family-seed for a generated lesson
    family TEXT NOT NULL,              -- the goal family; builtin or file for a scenario
    task TEXT,                         -- the task taught
    condition TEXT NOT NULL,           -- learner[+q]/teacher/f<p>/s<p>[/vision][/asr<snr>dB]
    learner TEXT NOT NULL,             -- learner mode
    questions INTEGER NOT NULL,        -- 1 if Leo may ask questions
    teacher TEXT NOT NULL,             -- teacher strategy
    fault_rate REAL NOT NULL,          -- probability that a press fails to light
    speech_failure_rate REAL NOT NULL, -- probability that an utterance is not recognised
    perception TEXT,                   -- how Leo perceives: state or vision
    speech TEXT,                       -- how Leo hears: text or asr (synthesised, recognised)
    speech_snr_db REAL,                -- the room's SNR for asr (NULL: no noise added, or text)
    seed INTEGER NOT NULL,
    mastered INTEGER,                  -- 1: the last attempts succeeded unaided (NULL: no truth)
    turns_to_mastery INTEGER,          -- teacher turns before the attempts that showed mastery
    turns INTEGER,                     -- teacher turns in all
    trials INTEGER,
    examples INTEGER,                  -- examples of the task the learner holds at the end
    leading_presses INTEGER,           -- presses the teacher asked for (demonstrating, leading)
    questions_asked INTEGER,           -- questions Leo asked
    answers INTEGER,                   -- questions the teacher answered
    sim_time_s REAL,
    wall_time_s REAL,
    failure TEXT,                      -- the error of a cell that raised, else NULL
    node TEXT,                         -- where it ran: host (local workers) or ip/Ray node id
    stored_at REAL,                    -- when the driver stored it (Unix time, seconds)
    PRIMARY KEY (study, cell)
);
CREATE TABLE IF NOT EXISTS trials (
    study TEXT NOT NULL,
    cell TEXT NOT NULL,
    trial INTEGER NOT NULL,            -- 1-based, as in the report
    task TEXT,
    kind TEXT NOT NULL,                -- demonstration, request (Do X) or script
    buttons TEXT NOT NULL,             -- the layout, e.g. red:OFF,green:ON
    turns INTEGER NOT NULL,            -- teacher turns in this trial
    unaided INTEGER,                   -- 1/0: Leo's own attempt met the truth (NULL: none)
    presses INTEGER,                   -- presses in the trial, Leo's own and led
    leading_presses INTEGER NOT NULL,
    questions INTEGER NOT NULL,
    confidence REAL,                   -- the confidence Leo acted on in a request (NULL: none)
    posterior_share REAL,              -- the best hypothesis's posterior share after the trial
    examples INTEGER,                  -- examples of the task after the trial
    sim_time_s REAL NOT NULL,          -- sim time at the end of the trial
    PRIMARY KEY (study, cell, trial),
    FOREIGN KEY (study, cell) REFERENCES sessions (study, cell)
);
CREATE TABLE IF NOT EXISTS studies (
    study TEXT PRIMARY KEY,
    cells INTEGER NOT NULL,            -- the study's cells, stored or not
    source TEXT NOT NULL,              -- the study file (or built-in) it was run from
    run_started_at REAL NOT NULL       -- when its last run started (Unix time, seconds)
);
"""
"""The schema (documented in docs/studies.md, checked by the tests)."""

SESSION_COLUMNS: tuple[str, ...] = (
    "study", "cell", "lesson", "family", "task", "condition", "learner", "questions", "teacher",
    "fault_rate", "speech_failure_rate", "perception", "speech", "speech_snr_db", "seed",
    "mastered", "turns_to_mastery", "turns",
    "trials", "examples", "leading_presses", "questions_asked", "answers", "sim_time_s",
    "wall_time_s", "failure", "node", "stored_at",
)
TRIAL_COLUMNS: tuple[str, ...] = (
    "study", "cell", "trial", "task", "kind", "buttons", "turns", "unaided", "presses",
    "leading_presses",
    "questions", "confidence", "posterior_share", "examples", "sim_time_s",
)
STUDY_COLUMNS: tuple[str, ...] = ("study", "cells", "source", "run_started_at")
TABLES: dict[str, tuple[str, ...]] = {
    "sessions": SESSION_COLUMNS, "trials": TRIAL_COLUMNS, "studies": STUDY_COLUMNS}
SCHEMA_VERSION = 3
"""The schema's version, in the file's ``PRAGMA user_version`` (1: before ``node``,
``stored_at`` and ``studies``, when no version was written; 2: before ``perception``,
``speech`` and ``speech_snr_db``)."""

ADDED: dict[int, dict[tuple[str, str], str]] = {
    2: {("sessions", "node"): "TEXT", ("sessions", "stored_at"): "REAL",
        ("trials", "presses"): "INTEGER", ("trials", "posterior_share"): "REAL"},
    3: {("sessions", "perception"): "TEXT", ("sessions", "speech"): "TEXT",
        ("sessions", "speech_snr_db"): "REAL"},
}
"""The columns (table, column) -> type each schema version added: an older database lacks
them (version 1 also the ``studies`` table) and gets them when it is opened."""
SNR = re.compile(r"/asr(-?\d+(?:\.\d+)?)dB")
"""A condition name's SNR for ``speech = "asr"`` (``leo.studies.study.Condition.name``)."""


class StoreError(UsageError):
    """The results database cannot be opened or written."""


@dataclass(frozen=True)
class Progress:
    """Where a study stands in a database: its cells done, failed and remaining, and the rate
    of its last run (cells stored per second since it started, None before its first cell)."""

    study: str
    cells: int
    done: int
    failed: int
    run_started_at: float
    last_stored_at: float | None
    run_cells: int
    """Cells stored since the last run started."""

    @property
    def remaining(self) -> int:
        return max(self.cells - self.done - self.failed, 0)

    @property
    def rate(self) -> float | None:
        """Cells per second over the last run, from its start to its last stored cell."""
        if not self.run_cells or self.last_stored_at is None:
            return None
        return self.run_cells / max(self.last_stored_at - self.run_started_at, 1e-3)


class Store:
    """A study's results database; rows are plain dicts keyed by the column names.

    ``readonly`` opens an existing database without writing anything (``leo study --status``);
    ``option`` names the path in errors.
    """

    def __init__(self, path: Path | str, *, readonly: bool = False, option: str = "--db") -> None:
        self.path = Path(path)
        try:
            new = check_database(self.path, option)
            if readonly:
                if new:
                    raise StoreError(f"{option} {self.path}: no results database there")
                self._db = sqlite3.connect(f"{self.path.resolve().as_uri()}?mode=ro", uri=True)
                return
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._db = sqlite3.connect(self.path)
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            if new:
                with self._db:
                    self._db.executescript(SCHEMA)
                    self._db.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")
            elif _version(self._db) != SCHEMA_VERSION:
                self._upgrade()
        except (OSError, sqlite3.Error) as error:
            raise StoreError(f"{option} {self.path}: cannot use it as a results database "
                             f"({error})") from None

    def _upgrade(self) -> None:
        """A results database of an older schema version gets the columns added since (NULL
        in its old rows, but for how Leo perceived and heard, which a condition's name tells)
        and the ``studies`` table, so a study stored then still resumes."""
        since = max(_version(self._db), 1)
        with self._db:
            for version in range(since + 1, SCHEMA_VERSION + 1):
                for (table, column), kind in ADDED[version].items():
                    have = {row[1] for row in self._db.execute(f"PRAGMA table_info({table})")}
                    if column not in have:
                        self._db.execute(f"ALTER TABLE {table} ADD COLUMN {column} {kind}")
            self._db.executescript(SCHEMA)
            if since < 3:
                self._name_senses()
            self._db.execute(f"PRAGMA user_version = {SCHEMA_VERSION}")

    def _name_senses(self) -> None:
        """Fill ``perception``, ``speech`` and ``speech_snr_db`` of rows stored before they
        had columns, from the condition's name (``/vision``, ``/asr20dB``)."""
        rows = self._db.execute("SELECT study, cell, condition FROM sessions WHERE perception "
                                "IS NULL").fetchall()
        for study, cell, condition in rows:
            snr = SNR.search(condition)
            self._db.execute(
                "UPDATE sessions SET perception = ?, speech = ?, speech_snr_db = ? "
                "WHERE study = ? AND cell = ?",
                ("vision" if "/vision" in condition else "state",
                 "asr" if "/asr" in condition else "text",
                 float(snr.group(1)) if snr else None, study, cell))

    def close(self) -> None:
        self._db.close()

    def start(self, study: str, cells: int, source: str) -> None:
        """Record that a run of ``study`` (of ``cells`` cells in all) starts now."""
        with self._db:
            self._db.execute(_insert("studies", STUDY_COLUMNS),
                             (study, cells, source, time.time()))

    def progress(self) -> list[Progress]:
        """Every study in the database and where it stands, by name."""
        found = []
        for study, cells, started in self._db.execute(
                "SELECT study, cells, run_started_at FROM studies ORDER BY study").fetchall():
            done, failed, last, since = self._db.execute(
                "SELECT COUNT(*) - COUNT(failure), COUNT(failure), MAX(stored_at), "
                "SUM(stored_at >= ?) FROM sessions WHERE study = ?", (started, study)).fetchone()
            found.append(Progress(study, cells, done, failed, started, last, since or 0))
        return found

    def done(self, study: str) -> set[str]:
        """The keys of the cells of ``study`` already stored (finished or failed)."""
        rows = self._db.execute("SELECT cell FROM sessions WHERE study = ?", (study,))
        return {cell for (cell,) in rows}

    def write(self, session: dict, trials: Iterable[dict]) -> None:
        """Store one cell: its session row (stamped ``stored_at`` now) and its trial rows, in
        one transaction."""
        session = {**session, "stored_at": time.time()}
        with self._db:
            self._db.execute(_insert("sessions", SESSION_COLUMNS),
                             [session.get(column) for column in SESSION_COLUMNS])
            self._db.executemany(_insert("trials", TRIAL_COLUMNS),
                                 [[trial.get(c) for c in TRIAL_COLUMNS] for trial in trials])

    def sessions(self, study: str) -> list[dict]:
        """The session rows of ``study``, in cell order."""
        return self._rows("sessions", SESSION_COLUMNS, study)

    def trials(self, study: str) -> list[dict]:
        """The trial rows of ``study``, in cell and trial order."""
        return self._rows("trials", TRIAL_COLUMNS, study)

    def _rows(self, table: str, columns: Sequence[str], study: str) -> list[dict]:
        order = "cell, trial" if table == "trials" else "cell"
        cursor = self._db.execute(
            f"SELECT {', '.join(columns)} FROM {table} WHERE study = ? ORDER BY {order}", (study,))
        return [dict(zip(columns, row, strict=True)) for row in cursor]


def check_database(path: Path, option: str = "--db") -> bool:
    """Whether ``path`` is to be a new database (no file, or an empty one); raises
    :class:`StoreError` with the reason unless it is a results database of
    :data:`SCHEMA_VERSION`. Read-only: the file is not touched."""
    if not path.exists() or (path.is_file() and path.stat().st_size == 0):
        return True
    if not path.is_file():
        raise StoreError(f"{option} {path}: is not a regular file")
    reader = sqlite3.connect(f"{path.resolve().as_uri()}?mode=ro", uri=True)
    try:
        version = reader.execute("PRAGMA user_version").fetchone()[0]
        tables = {name: tuple(row[1] for row in reader.execute(
                      "PRAGMA table_info('{}')".format(name.replace("'", "''"))))
                  for (name,) in reader.execute(
                      "SELECT name FROM sqlite_master WHERE type IN ('table', 'view') "
                      "AND name NOT LIKE 'sqlite_%'").fetchall()}
    except sqlite3.DatabaseError as error:
        raise StoreError(f"{option} {path}: cannot use it as a results database "
                         f"({error})") from None
    finally:
        reader.close()
    if not tables and version == 0:
        return True
    reason = _mismatch(tables, version)
    if reason:
        raise StoreError(f"{option} {path}: not a results database of schema version "
                         f"{SCHEMA_VERSION} ({reason}); give a new file or a results database")
    return False


def _mismatch(tables: dict[str, tuple[str, ...]], version: int) -> str | None:
    """Why a database with ``tables`` (name: columns) and ``version`` is not a results database
    of this version (or of an older one, which opening upgrades), or None if it is."""
    foreign = sorted(set(tables) - set(TABLES))
    if foreign:  # names from the file, quoted and escaped (repr) for the terminal
        return f"another program's tables: {', '.join(map(repr, foreign))}"
    if version not in (0, *ADDED):
        return f"it says schema version {version}"
    since = max(version, 1)
    added = {key for later, columns in ADDED.items() if later > since for key in columns}
    for table, columns in TABLES.items():
        found = tables.get(table)
        if found is None:
            if since == 1 and table == "studies":
                continue  # version 1 had none
            return f"no {table} table"
        missing = ", ".join(c for c in columns if c not in found and (table, c) not in added)
        other = ", ".join(repr(c) for c in found if c not in columns)
        if missing or other:
            detail = "; ".join(part for part in (
                missing and f"missing {missing}", other and f"unknown {other}") if part)
            return f"its {table} table has other columns: {detail}"
    return None


def _version(db: sqlite3.Connection) -> int:
    return db.execute("PRAGMA user_version").fetchone()[0]


def _insert(table: str, columns: Sequence[str]) -> str:
    return (f"INSERT OR REPLACE INTO {table} ({', '.join(columns)}) "
            f"VALUES ({', '.join('?' for _ in columns)})")
