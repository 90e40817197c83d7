"""Offscreen video of a teaching session, stamped with sim time and burned-in captions.

Frames are taken at a steady rate of sim time (one every ``1/fps`` s, from the session's
first physics step to its last), so the video's length equals the session's sim time. The
captions show the teacher's current words, Leo's current cue, the trial, and the best
hypothesis with its confidence as a bar; the first seconds carry a title card over the
scene. Encoding is H.264 through imageio-ffmpeg, with a tqdm progress bar on stderr.
"""

import sys
from collections.abc import Sequence
from dataclasses import astuple, dataclass
from pathlib import Path

import imageio.v2 as imageio
import mujoco
import numpy as np
from PIL import Image, ImageDraw, ImageFont
from tqdm import tqdm

from leo.errors import LeoError
from leo.sim.render import FrameRenderer

TITLE_SECONDS = 2.5
"""How long the title card stays over the opening frames (s of sim time)."""


class VideoError(LeoError):
    """The video cannot be written as asked."""


@dataclass
class Captions:
    """What the frames say; the agent updates it as the session goes."""

    title: str = ""
    subtitle: str = ""
    trial: str = ""
    teacher: str = ""
    leo: str = ""
    hypothesis: str = ""
    confidence: float | None = None


def check_writable(path: Path) -> None:
    """Fail now, not after the simulation, if the video cannot be written at this path."""
    if path.suffix.lower() != ".mp4":
        raise VideoError(f"--video {path}: the file must end in .mp4")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with open(path, "wb"):
            pass
    except OSError as error:
        raise VideoError(f"--video {path}: cannot write there ({error.strerror})") from None


class VideoRecorder:
    """Renders a frame every ``1/fps`` s of sim time and encodes the video.

    Args:
        path: The .mp4 file to write.
        camera: The scene camera to film from.
        size: Width and height in pixels, both even (H.264 with 4:2:0 chroma).
        fps: Frames per second of sim time.
        progress: Show a progress bar on stderr.
    """

    def __init__(
        self, path: Path, camera: str, size: tuple[int, int], fps: int, progress: bool = True
    ) -> None:
        if size[0] % 2 or size[1] % 2:
            raise VideoError(f"--size {size[0]}x{size[1]}: H.264 needs an even width and height")
        check_writable(path)
        self.path = path
        self.camera = camera
        self.size = size
        self.fps = fps
        self.captions = Captions()
        self.frames = 0
        self._renderer: FrameRenderer | None = None
        self._writer = imageio.get_writer(
            path, fps=fps, codec="libx264", quality=7, macro_block_size=2,
            pixelformat="yuv420p", ffmpeg_log_level="error",
            output_params=["-preset", "ultrafast", "-crf", "23"],
        )
        self._progress = tqdm(desc="rendering", unit="frame", leave=False, disable=not progress)
        self._font = ImageFont.load_default(size=max(12, size[1] // 30))
        self._big = ImageFont.load_default(size=max(18, size[1] // 14))
        self._overlay_key: tuple | None = None
        self._overlay: list[tuple[slice, np.ndarray, np.ndarray]] = []

    def use(self, model: mujoco.MjModel) -> None:
        """Film a new trial's scene from here on."""
        if self._renderer is not None:
            self._renderer.close()
        self._renderer = FrameRenderer(model, self.camera, self.size)

    def on_step(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Take every frame whose time has come; call after each physics step."""
        while self.frames / self.fps <= data.time + 1e-9:
            self._capture(data)

    def print(self, line: str) -> None:
        """Print a line to stdout above the progress bar, which stays whole."""
        self._progress.write(line, file=sys.stdout)

    def close(self) -> None:
        """Finish the file."""
        if self._renderer is not None:
            self._renderer.close()
        self._writer.close()
        self._progress.close()

    def _capture(self, data: mujoco.MjData) -> None:
        assert self._renderer is not None, "use() a model before recording"
        frame = self._renderer.render(data)
        self._writer.append_data(self._caption(frame, self.frames / self.fps))
        self.frames += 1
        self._progress.update()

    def _caption(self, frame: np.ndarray, time: float) -> np.ndarray:
        """Blend the caption bands into the frame, redrawing them only when they change."""
        title = time < TITLE_SECONDS
        key = (astuple(self.captions), title, round(time * 2) / 2)
        if key != self._overlay_key:
            self._overlay_key = key
            self._overlay = self._draw_overlay(frame.shape[1], frame.shape[0], time, title)
        for rows, premultiplied, keep in self._overlay:
            band = frame[rows].astype(np.uint16)
            frame[rows] = ((band * keep + premultiplied) >> 8).astype(np.uint8)
        return frame

    def _draw_overlay(
        self, width: int, height: int, time: float, title: bool
    ) -> list[tuple[slice, np.ndarray, np.ndarray]]:
        """The overlay as bands of rows: (rows, premultiplied RGB, 256 - alpha), 8-bit fixed
        point, so blending a frame is two integer operations per pixel."""
        line = self._font.size + 6
        bottom = height - 2 * line - 8
        bands = [slice(0, height)] if title else [slice(0, line + 5), slice(bottom, height)]
        image = Image.new("RGBA", (width, height), (0, 0, 0, 0))
        draw = ImageDraw.Draw(image)
        c = self.captions
        draw.rectangle((0, 0, width, line + 4), fill=(0, 0, 0, 150))
        clock = round(time * 2) / 2
        draw.text((8, 4), f"{c.trial}   t = {clock:5.1f} s", font=self._font, fill="white")
        if c.hypothesis:
            self._confidence_bar(draw, width, line, c)
        draw.rectangle((0, bottom, width, height), fill=(0, 0, 0, 150))
        draw.text((8, bottom + 4), f"Teacher: {c.teacher}", font=self._font,
                  fill=(255, 230, 150, 255))
        draw.text((8, bottom + 4 + line), f"Leo: {c.leo}", font=self._font,
                  fill=(170, 220, 255, 255))
        if title:
            draw.rectangle((0, line + 5, width, bottom - 1), fill=(10, 15, 25, 215))
            draw.text((width // 2, height // 2 - line), c.title, font=self._big, fill="white",
                      anchor="mm")
            draw.text((width // 2, height // 2 + line), c.subtitle, font=self._font,
                      fill=(220, 220, 220, 255), anchor="mm")
        overlay = []
        for rows in bands:
            pixels = np.asarray(image.crop((0, rows.start, width, rows.stop)), dtype=np.uint16)
            alpha = pixels[..., 3:] + (pixels[..., 3:] > 0)  # 0..256
            overlay.append((rows, pixels[..., :3] * alpha, 256 - alpha))
        return overlay

    def _confidence_bar(self, draw: ImageDraw.ImageDraw, width: int, line: int,
                        c: Captions) -> None:
        """The best hypothesis, cut to the room left of its confidence bar, and the bar."""
        bar_w = width // 6
        x1 = width - bar_w - 8
        room = x1 - 16 - self._font.getlength(f"{c.trial}   t = 000.0 s") - 16
        text = c.hypothesis
        while text and self._font.getlength(text) > room:
            text = text[:-2] + "…"
        draw.text((x1 - 8, 4), text, font=self._font, fill="white", anchor="ra")
        draw.rectangle((x1, 6, x1 + bar_w, line - 2), outline="white")
        if c.confidence is not None:
            fill = (90, 200, 90, 255) if c.confidence >= 0.5 else (230, 170, 60, 255)
            draw.rectangle((x1, 6, x1 + int(bar_w * c.confidence), line - 2), fill=fill)
            draw.text((x1 + bar_w // 2, line // 2 + 2), f"{c.confidence:.2f}", font=self._font,
                      fill="white", anchor="mm")


def contact_sheet(video: Path, times: Sequence[float], out: Path, width: int = 320) -> Path:
    """A strip of frames of a video at the given times (s), side by side, as one image."""
    reader = imageio.get_reader(video)
    fps = reader.get_meta_data()["fps"]
    tiles = []
    for t in times:
        try:
            frame = reader.get_data(round(t * fps))
        except IndexError:
            raise VideoError(f"{video}: no frame at {t} s") from None
        image = Image.fromarray(frame)
        tiles.append(image.resize((width, width * image.height // image.width)))
    reader.close()
    sheet = Image.new("RGB", (sum(t.width for t in tiles), tiles[0].height))
    for i, tile in enumerate(tiles):
        sheet.paste(tile, (i * tile.width, 0))
    out.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(out)
    return out
