"""Teaching scenarios: the TOML files of the DESIGN ("Scenario files"), checked before they run.

A scenario names its trials (the buttons on the table, what the teacher says, whether the automatic
teacher gives feedback, which of Leo's presses fail) and the teacher's ground-truth goal of each
task. :func:`load_scenario` takes a built-in name (the files in ``leo/scenarios/builtin/``) or a
path, and refuses a bad file with a :class:`ScenarioError` naming the file, the line, the field
and the reason.

Extensions to the stable format: top-level or per-trial ``fault_rate`` (seeded probability that a
full press fails to light) and ``speech_failure_rate`` (seeded rate of recognition failures), and
``heard`` in a ``say`` table: what the recogniser makes of the first attempt at the words, so a
mumbled or garbled utterance fails once and the teacher's repeat of ``text`` is understood.
"""

from __future__ import annotations

from importlib import resources
from os import PathLike
from pathlib import Path

from learning.errors import BoundsError
from learning.storage.bounds import read_bounded
from leo.scenarios.checker import ScenarioChecker
from leo.scenarios.errors import ScenarioError
from leo.scenarios.locator import FieldPath
from leo.scenarios.scenario import FEEDBACK, Scenario, Trial
from leo.scenarios.toml import MAX_BYTES, TomlChecker, read_toml
from leo.vocabulary.buttons import MAX_BUTTONS, MIN_BUTTONS, STATES, ButtonSpec, parse_button
from leo.vocabulary.features import GOAL_FEATURES, OBJECT_TYPES
from leo.vocabulary.goal import GoalSpec
from leo.vocabulary.utterance import Utterance

__all__ = [  # the names the scenario reader has always had, kept for one release
    "DEFAULT_SCENARIO", "FEEDBACK", "GOAL_FEATURES", "MAX_BUTTONS", "MIN_BUTTONS",
    "OBJECT_TYPES", "STATES", "ButtonSpec", "FieldPath", "GoalSpec", "Scenario",
    "ScenarioError", "TomlChecker", "Trial", "Utterance", "builtin_names", "builtin_scenarios",
    "load_scenario", "parse_button", "parse_scenario", "read_toml",
]

DEFAULT_SCENARIO = "fig2-buttons-on"
"""The scenario ``leo teach`` runs without an argument: the paper's Fig. 2."""
_BUILTIN = resources.files("leo.scenarios").joinpath("builtin")
"""The folder of the built-in scenarios."""


def load_scenario(name_or_path: str | PathLike[str]) -> Scenario:
    """A built-in scenario by name, or a scenario file by path; raises :class:`ScenarioError`."""
    path = Path(name_or_path)
    if path.suffix == ".toml" or path.exists() or path.parent != Path():
        if path.is_dir():
            raise ScenarioError(str(path), "is a folder, not a scenario file")
        try:
            text = read_bounded(path, MAX_BYTES).decode("utf-8")
        except FileNotFoundError:
            raise ScenarioError(str(path), "cannot read the file: no such file") from None
        except BoundsError as error:
            raise ScenarioError(str(path), str(error)) from None
        except (OSError, UnicodeDecodeError) as error:
            raise ScenarioError(str(path), f"cannot read the file: {error}") from None
        return parse_scenario(text, str(path))
    resource = _BUILTIN.joinpath(f"{name_or_path}.toml")
    if not resource.is_file():
        known = ", ".join(builtin_names())
        raise ScenarioError(
            str(name_or_path), f"no such file or built-in scenario (built-ins: {known})"
        )
    source = f"leo/scenarios/builtin/{resource.name}"
    return parse_scenario(resource.read_text(encoding="utf-8"), source)


def builtin_names() -> list[str]:
    """The names of the built-in scenarios, sorted, the default first."""
    files = _BUILTIN.iterdir()
    names = sorted(item.name.removesuffix(".toml") for item in files if item.name.endswith(".toml"))
    return sorted(names, key=lambda name: name != DEFAULT_SCENARIO)


def builtin_scenarios() -> list[Scenario]:
    """Every built-in scenario, loaded and checked, the default first (for ``leo scenarios``)."""
    return [load_scenario(name) for name in builtin_names()]


def parse_scenario(text: str, file: str = "<string>") -> Scenario:
    """A scenario from TOML text; ``file`` names the source in error messages."""
    text = text.removeprefix("\ufeff")  # a UTF-8 byte-order mark, as some editors write
    return ScenarioChecker(text, file).scenario(read_toml(text, file))
