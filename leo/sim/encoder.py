"""H.264 encoding of RGB frames by an ffmpeg process fed through a pipe.

imageio-ffmpeg supplies the ffmpeg binary; the pipe is driven here rather than through its
`write_frames` so that two things can be set on it. The pipe is made large enough for a whole
frame (a 640x480 frame is 900 KiB; the default 64 KiB pipe wakes ffmpeg fifteen times a frame,
a fifth of its CPU here), and ffmpeg runs at a lower priority (`NICE`): encoding is background
work that the renderer and the physics must not wait for; frames queue until it catches up.
"""

import contextlib
import fcntl
import os
import subprocess
import tempfile
from pathlib import Path

import imageio_ffmpeg
import numpy as np

from leo.errors import LeoError

THREADS = 1
"""x264 threads: one encodes the same file with a third less CPU than its default pool (2.2
against 3.2 ms a 640x480 frame here), CPU the renderer and the physics need."""
NICE = 10
"""How much lower than the session ffmpeg runs (a nice value added to its own)."""
PIPE_BYTES = 1 << 20
"""Size asked for the pipe to ffmpeg (Linux caps it at /proc/sys/fs/pipe-max-size)."""
OUTPUT = ("-c:v", "libx264", "-preset", "ultrafast", "-crf", "23", "-pix_fmt", "yuv420p",
          "-threads", str(THREADS), "-an")
"""What is written: H.264 at x264's cheapest preset, 4:2:0 chroma that every player reads."""


class EncoderError(LeoError):
    """ffmpeg refused the frames or the file."""


class Encoder:
    """Writes RGB frames of one size to an .mp4 file, in the order given.

    Args:
        path: The file to write (replaced if it exists).
        size: Width and height in pixels, both even.
        fps: Frames per second of the video.
    """

    def __init__(self, path: Path, size: tuple[int, int], fps: int) -> None:
        self.path = path
        self.size = size
        self._log = tempfile.TemporaryFile()  # noqa: SIM115 (ffmpeg's messages; closed in close)
        command = [
            imageio_ffmpeg.get_ffmpeg_exe(), "-y", "-loglevel", "error", "-nostdin",
            "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", f"{size[0]}x{size[1]}", "-r", str(fps),
            "-i", "-", *OUTPUT, str(path),
        ]
        self._process = subprocess.Popen(command, stdin=subprocess.PIPE, stdout=subprocess.DEVNULL,
                                         stderr=self._log)
        _lower_priority(self._process.pid)
        _widen(self._process.stdin)

    def write(self, frame: np.ndarray) -> None:
        """Append a frame (height, width, 3) of uint8 RGB."""
        if frame.shape != (self.size[1], self.size[0], 3) or frame.dtype != np.uint8:
            raise EncoderError(f"{self.path}: a frame of shape {frame.shape} and {frame.dtype}, "
                               f"expected ({self.size[1]}, {self.size[0]}, 3) uint8")
        try:
            self._process.stdin.write(np.ascontiguousarray(frame).data)
        except BrokenPipeError:
            self._process.wait()
            raise EncoderError(f"{self.path}: ffmpeg stopped ({self._reason()})") from None

    def close(self) -> None:
        """Finish the file; raise if ffmpeg could not."""
        with contextlib.suppress(BrokenPipeError):  # ffmpeg has stopped: its code says why
            self._process.stdin.close()
        code = self._process.wait()
        reason = self._reason()
        self._log.close()
        if code != 0:
            raise EncoderError(f"{self.path}: ffmpeg failed with exit code {code} ({reason})")

    def _reason(self) -> str:
        self._log.seek(0)
        lines = self._log.read().decode(errors="replace").strip().splitlines()
        return lines[-1] if lines else "no message"


def add_soundtrack(video: Path, samples: np.ndarray, rate: int) -> None:
    """Give a finished .mp4 an AAC audio track of mono float samples in [-1, 1] (the video
    stream copied, not re-encoded); the file is replaced only once ffmpeg has succeeded."""
    pcm = (np.clip(samples, -1.0, 1.0) * 32767.0).astype("<i2").tobytes()
    muxed = video.with_name(f".{video.stem}.sound{video.suffix}")
    command = [imageio_ffmpeg.get_ffmpeg_exe(), "-y", "-loglevel", "error", "-nostdin",
               "-i", str(video), "-f", "s16le", "-ar", str(rate), "-ac", "1", "-i", "-",
               "-map", "0:v", "-map", "1:a", "-c:v", "copy", "-c:a", "aac", "-b:a", "96k",
               str(muxed)]
    done = subprocess.run(command, input=pcm, capture_output=True, check=False)
    if done.returncode != 0:
        muxed.unlink(missing_ok=True)
        reason = done.stderr.decode(errors="replace").strip().splitlines()[-1:] or ["no message"]
        raise EncoderError(f"{video}: ffmpeg could not add the soundtrack ({reason[0]})")
    os.replace(muxed, video)


def _lower_priority(pid: int) -> None:
    with contextlib.suppress(OSError):  # it may have ended: its error comes at the next write
        os.setpriority(os.PRIO_PROCESS, pid, os.getpriority(os.PRIO_PROCESS, pid) + NICE)


def _widen(pipe) -> None:
    """Ask for a pipe of `PIPE_BYTES` (Linux only; elsewhere the default stays)."""
    setting = getattr(fcntl, "F_SETPIPE_SZ", None)
    if setting is None:
        return
    with contextlib.suppress(OSError):  # above the system's pipe-max-size: the default stays
        fcntl.fcntl(pipe.fileno(), setting, PIPE_BYTES)
