"""The `leo` command under deep, oversized and foreign inputs: each is refused in one line with
exit 2 before anything runs, never with a traceback, and no file is touched."""

import pytest
from PIL import Image

from leo.cli import main


def refused(capsys, argv: list[str], error: str) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert error in err and "Traceback" not in err and err.count("\n") == 1, err


@pytest.mark.parametrize("suffix", [".png", ".jpg", ".gif"])
def test_strip_of_an_image_says_it_is_not_a_video(tmp_path, capsys, suffix):
    image = tmp_path / f"picture{suffix}"
    Image.new("RGB", (64, 48), (200, 30, 30)).save(image)
    out = tmp_path / "strip.png"
    refused(capsys, ["strip", str(image), "--out", str(out)],
            f"VIDEO {image}: not a video (it has no frame rate: an image?)")
    assert not out.exists()


@pytest.mark.parametrize("command", ["teach", "chat", "serve"])
def test_a_tasks_file_nested_too_deep_exits_2(tmp_path, capsys, command):
    tasks = tmp_path / "tasks.json"
    content = "[" * 100_000 + "]" * 100_000
    tasks.write_text(content)
    refused(capsys, [command, "--tasks", str(tasks)], f"{tasks}: nested more than 64 deep")
    assert tasks.read_text() == content
