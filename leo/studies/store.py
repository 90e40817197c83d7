"""The results of studies in SQLite (stdlib ``sqlite3``, write-ahead log): one row per session
and one per trial, each cell written in one transaction, so a killed study loses no finished
cell and a re-run skips the cells already stored.
"""

from __future__ import annotations

import sqlite3
from collections.abc import Iterable, Sequence
from pathlib import Path

from leo.errors import UsageError

SCHEMA = """\
CREATE TABLE IF NOT EXISTS sessions (
    study TEXT NOT NULL,               -- the study's name
    cell TEXT NOT NULL,                -- lesson|condition|seed, unique within the study
    lesson TEXT NOT NULL,              -- scenario name, or family-seed for a generated lesson
    family TEXT NOT NULL,              -- the goal family; builtin or file for a scenario
    task TEXT,                         -- the task taught
    condition TEXT NOT NULL,           -- learner[+q]/teacher/f<fault rate>/s<speech rate>
    learner TEXT NOT NULL,             -- learner mode
    questions INTEGER NOT NULL,        -- 1 if Leo may ask questions
    teacher TEXT NOT NULL,             -- teacher strategy
    fault_rate REAL NOT NULL,          -- probability that a press fails to light
    speech_failure_rate REAL NOT NULL, -- probability that an utterance is not recognised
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
"""
"""The schema (documented in docs/studies.md, checked by the tests)."""

SESSION_COLUMNS: tuple[str, ...] = (
    "study", "cell", "lesson", "family", "task", "condition", "learner", "questions", "teacher",
    "fault_rate", "speech_failure_rate", "seed", "mastered", "turns_to_mastery", "turns",
    "trials", "examples", "leading_presses", "questions_asked", "answers", "sim_time_s",
    "wall_time_s", "failure",
)
TRIAL_COLUMNS: tuple[str, ...] = (
    "study", "cell", "trial", "task", "kind", "buttons", "turns", "unaided", "presses",
    "leading_presses",
    "questions", "confidence", "posterior_share", "examples", "sim_time_s",
)

ADDED: dict[tuple[str, str], str] = {
    ("trials", "presses"): "INTEGER", ("trials", "posterior_share"): "REAL",
}
"""Columns added to the schema since its first version (table, column) -> type."""


class StoreError(UsageError):
    """The results database cannot be opened or written."""


class Store:
    """A study's results database; rows are plain dicts keyed by the column names."""

    def __init__(self, path: Path | str) -> None:
        self.path = Path(path)
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._db = sqlite3.connect(self.path)
            self._db.execute("PRAGMA journal_mode=WAL")
            self._db.execute("PRAGMA synchronous=NORMAL")
            self._db.executescript(SCHEMA)
            self._add_missing_columns()
        except (OSError, sqlite3.Error) as error:
            raise StoreError(f"--db {self.path}: cannot use it as a results database "
                             f"({error})") from None

    def _add_missing_columns(self) -> None:
        """A database written before a column of ``ADDED`` existed gets it (NULL in its old
        rows), so a study stored then still resumes."""
        for (table, column), kind in ADDED.items():
            have = {row[1] for row in self._db.execute(f"PRAGMA table_info({table})")}
            if column not in have:
                self._db.execute(f"ALTER TABLE {table} ADD COLUMN {column} {kind}")

    def close(self) -> None:
        self._db.close()

    def done(self, study: str) -> set[str]:
        """The keys of the cells of ``study`` already stored (finished or failed)."""
        rows = self._db.execute("SELECT cell FROM sessions WHERE study = ?", (study,))
        return {cell for (cell,) in rows}

    def write(self, session: dict, trials: Iterable[dict]) -> None:
        """Store one cell: its session row and its trial rows, in one transaction."""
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


def _insert(table: str, columns: Sequence[str]) -> str:
    return (f"INSERT OR REPLACE INTO {table} ({', '.join(columns)}) "
            f"VALUES ({', '.join('?' for _ in columns)})")
