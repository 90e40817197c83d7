"""The ffmpeg encoder: frames in, a playable H.264 file out, errors that name the file."""

import fcntl
import os
from pathlib import Path

import imageio.v2 as imageio
import numpy as np
import pytest

from leo.sim.encoder import NICE, PIPE_BYTES, Encoder, EncoderError

SIZE = (64, 48)
COLOURS = ((255, 0, 0), (0, 255, 0), (0, 0, 255), (255, 255, 255))


def _frame(colour: tuple[int, int, int]) -> np.ndarray:
    return np.broadcast_to(np.array(colour, np.uint8), (SIZE[1], SIZE[0], 3)).copy()


def test_frames_come_back_in_order_with_their_colours(tmp_path: Path) -> None:
    encoder = Encoder(tmp_path / "v.mp4", SIZE, 10)
    for colour in COLOURS:
        for _ in range(5):
            encoder.write(_frame(colour))
    encoder.close()
    frames = [frame for frame in imageio.get_reader(tmp_path / "v.mp4")]  # its len() is inf
    assert len(frames) == 20
    assert frames[0].shape == (SIZE[1], SIZE[0], 3)
    for i, colour in enumerate(COLOURS):
        mean = frames[5 * i + 2].reshape(-1, 3).mean(axis=0)
        assert np.abs(mean - colour).max() < 12, (colour, mean)


def test_ffmpeg_runs_in_the_background_through_a_wide_pipe(tmp_path: Path) -> None:
    encoder = Encoder(tmp_path / "v.mp4", SIZE, 10)
    try:
        own = os.getpriority(os.PRIO_PROCESS, 0)
        assert os.getpriority(os.PRIO_PROCESS, encoder._process.pid) == min(19, own + NICE)
        size = fcntl.fcntl(encoder._process.stdin.fileno(), fcntl.F_GETPIPE_SZ)
        assert size >= min(PIPE_BYTES, int(Path("/proc/sys/fs/pipe-max-size").read_text()))
    finally:
        encoder.close()


def test_a_frame_of_the_wrong_shape_is_refused_by_name(tmp_path: Path) -> None:
    encoder = Encoder(tmp_path / "v.mp4", SIZE, 10)
    with pytest.raises(EncoderError, match=r"v\.mp4: a frame of shape \(48, 64, 4\)"):
        encoder.write(np.zeros((48, 64, 4), np.uint8))
    encoder.close()


def test_an_ffmpeg_failure_is_reported_with_its_reason(tmp_path: Path) -> None:
    encoder = Encoder(tmp_path / "no-such-folder" / "v.mp4", SIZE, 10)
    with pytest.raises(EncoderError, match=r"v\.mp4: ffmpeg .*No such file or directory"):
        for _ in range(400):  # ffmpeg opens the file when the first frame is in
            encoder.write(_frame(COLOURS[0]))
        encoder.close()
