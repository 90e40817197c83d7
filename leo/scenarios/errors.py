"""The error of a scenario (or another TOML file of the project) that cannot be run."""

from __future__ import annotations

from leo.errors import REFUSED_INPUT, LeoError


class ScenarioError(LeoError):
    """A scenario that cannot be run: the file, the line (where known), the field and the reason
    (refused input: exit 2)."""

    exit_status = REFUSED_INPUT

    def __init__(
        self,
        file: str,
        reason: str,
        *,
        line: int | None = None,
        column: int | None = None,
        field: str | None = None,
    ) -> None:
        self.file = file
        self.reason = reason
        self.line = line
        self.column = column
        self.field = field
        where = ":".join(str(part) for part in (file, line, column) if part is not None)
        super().__init__(f"{where}: {field}: {reason}" if field else f"{where}: {reason}")
