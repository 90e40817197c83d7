"""The documentation stays true: generated parts are fresh, links resolve, nothing outside."""

import re
from pathlib import Path

import pytest

from learning import TaskLearner
from leo import docs
from leo.interaction.session import Session
from leo.scenarios.format import load_scenario

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def test_the_cli_reference_is_what_the_parser_says() -> None:
    assert docs.CLI_REFERENCE.read_text(encoding="utf-8") == docs.cli_reference(), (
        "docs/cli.md is stale: run `make docs`")


def test_the_readme_transcript_excerpt_is_what_the_build_prints() -> None:
    shown = docs.readme_excerpt(docs.README.read_text(encoding="utf-8"))
    assert shown == docs.transcript_excerpt(), "README.md's transcript is stale: run `make docs`"
    assert len(shown.splitlines()) >= 10


def test_make_docs_strips_the_fig2_video_at_times_inside_the_session() -> None:
    makefile = (ROOT / "Makefile").read_text(encoding="utf-8")
    found = re.search(r"leo strip out/fig2\.mp4 .*--times (\S+)", makefile)
    assert found is not None, "Makefile: no `leo strip out/fig2.mp4 ... --times` in make docs"
    times = [float(t) for t in found[1].split(",")]
    report = Session(load_scenario("fig2-buttons-on")).run()
    assert min(times) > 0.0 and max(times) < report["sim_time_s"] - 1.0 / 30.0, (
        f"make docs strips at {times} s; the Fig. 2 session lasts {report['sim_time_s']} s")


def test_replacing_the_excerpt_keeps_the_rest_of_the_readme() -> None:
    readme = docs.README.read_text(encoding="utf-8")
    changed = docs.with_excerpt(readme, "   0.00 s  system   x\n")
    assert docs.readme_excerpt(changed) == "   0.00 s  system   x\n"
    assert docs.with_excerpt(changed, docs.readme_excerpt(readme)) == readme
    with pytest.raises(docs.DocsError, match="no code block"):
        docs.readme_excerpt("no transcript here")


@pytest.mark.parametrize("page", PAGES, ids=lambda p: p.name)
def test_pages_are_self_contained_and_their_links_resolve(page: Path) -> None:
    text = page.read_text(encoding="utf-8")
    assert "../shared" not in text and "/work/" not in text
    for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text):
        if not re.match(r"[a-z]+://", target):
            assert (page.parent / target).exists(), f"{page.name}: broken link {target}"


def test_the_tasks_file_example_is_a_valid_task_file(tmp_path: Path) -> None:
    page = (ROOT / "docs" / "tasks-file.md").read_text(encoding="utf-8")
    example = re.search(r"```json\n(.*?)```", page, re.S).group(1)
    path = tmp_path / "tasks.json"
    path.write_text(example)
    learner = TaskLearner.load(path, primitives={"press", "look", "point"}, mode="paper")
    assert learner.knows("red-on") and learner.task("red-on").examples == 1
    assert learner.best("red-on")[0].describe()["goal"] == {
        "color": "red", "state": "ON", "type": "button"}
