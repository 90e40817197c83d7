"""The README and docs/learner.md stay true: their Python examples run and print what their
comments say."""

import contextlib
import io
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"


@pytest.mark.parametrize("page", [README, ROOT / "docs" / "learner.md"], ids=lambda p: p.name)
def test_the_python_example_prints_what_it_claims(page: Path) -> None:
    block = re.search(r"```python\n(.*?)```", page.read_text(), re.S)
    assert block is not None
    code = block.group(1)
    claimed = [line.split("# ", 1)[1].strip() for line in code.splitlines() if "print(" in line]
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(code, page.name, "exec"), {})
    assert out.getvalue().splitlines() == claimed
