"""Offscreen video of a teaching session, stamped with sim time and burned-in captions.

The video opens with a title card (the scenario's name and description over a dimmed still of
the first frame) that lasts ``TITLE_SECONDS`` before the first sim frame; from then on a frame
is taken every ``1/fps`` s of sim time, so the rest of the video's length equals the session's
sim time. The top band shows the trial, a clock that changes every frame, and the hypothesis Leo
would act on with the confidence it would act on as a bar; the bottom band shows what the
teacher said, Leo's current cue or action, and Leo's words or questions (held for
``SPEECH_HOLD`` s). Text is set in DejaVu Sans when the system has it (else Pillow's own font);
a character the font cannot draw is shown as "?" rather than as an empty box. Encoding is H.264
by ffmpeg (`leo.sim.encoder`), with a tqdm progress bar on stderr when asked.
"""

import copy
import dataclasses
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import imageio.v2 as imageio
import mujoco
import numpy as np
from PIL import Image, ImageDraw, ImageFont
from tqdm import tqdm

from leo.errors import REFUSED_INPUT, LeoError
from leo.sim.encoder import NICE, Encoder, add_soundtrack
from leo.sim.recorder_thread import Worker
from leo.sim.render import FrameRenderer, check_gl
from leo.vocabulary.transcript import Event, Kind, Who

TITLE_SECONDS = 2.0
"""Length of the title card, shown before the first sim frame (s of video)."""
SOUND_RATE = 16000
"""Samples per second of the soundtrack (the teacher's synthesised voice)."""
SPEECH_HOLD = 3.0
"""How long Leo's words or question stay in the bottom band (s of sim time)."""
FONT_FILES = ("DejaVuSans.ttf", "NotoSans-Regular.ttf")
"""Fonts tried in turn (Pillow looks them up in the system's font folders)."""
MISSING = "?"
"""What a character the font has no glyph for is shown as."""

Font = ImageFont.FreeTypeFont | ImageFont.ImageFont
Band = tuple[slice, slice, np.ndarray, np.ndarray]
"""A patch of caption pixels ready to blend into frames (see ``_band``)."""


class VideoError(LeoError):
    """The video cannot be written as asked: refused input (exit 2)."""

    exit_status = REFUSED_INPUT


@dataclass
class Captions:
    """What the frames say; :meth:`show` updates it from the transcript as the session goes."""

    title: str = ""
    subtitle: str = ""
    trial: str = ""
    teacher: str = ""
    leo: str = ""
    says: str = ""
    """Leo's last words ("Leo says: ...") or question ("Leo asks: ...")."""
    says_until: float = 0.0
    hypothesis: str = ""
    confidence: float | None = None

    def show(self, event: Event) -> None:
        """Take a transcript event into the captions."""
        if event.kind is Kind.TRIAL:
            self.teacher = self.leo = self.says = ""
        elif event.who is Who.TEACHER and event.kind is Kind.SPEECH:
            self.teacher = event.text
        elif event.who is Who.LEO and event.kind in (Kind.CUE, Kind.ACTION):
            self.leo = f"[{event.text}]" if event.kind is Kind.CUE else event.text
        elif event.who is Who.LEO and event.kind in (Kind.SPEECH, Kind.QUESTION):
            label = "asks" if event.kind is Kind.QUESTION else "says"
            self.says = f"Leo {label}: {event.text}"
            self.says_until = event.time + SPEECH_HOLD

    def bottom_lines(self, time: float) -> list[tuple[str, tuple[int, int, int, int]]]:
        """The bottom band's lines at a sim time, each with its colour; empty ones left out."""
        lines = []
        if self.teacher:
            lines.append((f"Teacher: {self.teacher}", (255, 230, 150, 255)))
        if self.leo:
            lines.append((f"Leo: {self.leo}", (170, 220, 255, 255)))
        if self.says and time < self.says_until:
            lines.append((self.says, (255, 255, 255, 255)))
        return lines


def load_font(size: int) -> Font:
    """The caption font at a pixel size: the first of ``FONT_FILES`` found, else Pillow's."""
    for name in FONT_FILES:
        try:
            return ImageFont.truetype(name, size)
        except OSError:
            continue
    return ImageFont.load_default(size=size)


def _longest(most: int, fits: Callable[[int], bool]) -> int:
    """The largest ``n`` in 0..``most`` for which ``fits(n)``, by bisection: ``fits`` holds up to
    some ``n`` and not beyond (a prefix of ``n`` characters or words, growing with ``n``)."""
    low, high = 0, most
    while low < high:
        middle = (low + high + 1) // 2
        if fits(middle):
            low = middle
        else:
            high = middle - 1
    return low


class Typesetter:
    """Makes text fit a font and a width: unknown glyphs become ``MISSING``, long text is cut
    with an ellipsis (the top band's hypothesis at a word boundary). Every loop ends: each pass
    halves what is left to try."""

    def __init__(self, font: Font) -> None:
        self.font = font
        self._notdef = self._glyph("\U0010fffd")
        self._known: dict[str, bool] = {}

    def printable(self, text: str) -> str:
        """The text with every character the font cannot draw replaced by ``MISSING``."""
        return "".join(c if self._has(c) else MISSING for c in text)

    def fit(self, text: str, room: float) -> str:
        """The printable text, cut to ``room`` pixels with a trailing "…" ("" if nothing fits).

        A glyph is at least a pixel wide, so only the first ``room`` characters can fit; the
        longest prefix that fits is found by bisection (its width grows with its length), in
        a few measures however long the text (a lesson's description may be a megabyte)."""
        whole = len(text) <= room
        text = self.printable(text[: max(int(room) + 1, 0)])
        if whole and self.font.getlength(text) <= room:
            return text
        low = _longest(len(text), lambda n: self.font.getlength(text[:n] + "…") <= room)
        return text[:low] + "…" if low else ""

    def fit_words(self, text: str, room: float) -> str:
        """Like :meth:`fit`, but cut after a whole word ("press until red …"), the longest
        such prefix found by bisection; a first word too long on its own is cut inside."""
        whole = len(text) <= room
        text = self.printable(text[: max(int(room) + 1, 0)])
        if whole and self.font.getlength(text) <= room:
            return text
        words = text.split()[:-1] if not whole else text.split()  # the last may be cut short
        low = _longest(len(words) - whole,
                       lambda n: self.font.getlength(self._words(words[:n])) <= room)
        return self._words(words[:low]) if low else self.fit(text, room)

    @staticmethod
    def _words(words: list[str]) -> str:
        return " ".join(words).rstrip(",;:") + " …"

    def _has(self, char: str) -> bool:
        if char not in self._known:
            self._known[char] = char.isspace() or self._glyph(char) != self._notdef
        return self._known[char]

    def _glyph(self, char: str) -> tuple:
        mask = self.font.getmask(char)
        return mask.size, bytes(mask)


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
    """Renders a title card, then a frame every ``1/fps`` s of sim time, and encodes the video.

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
        check_gl()
        check_writable(path)
        self.path = path
        self.camera = camera
        self.size = size
        self.fps = fps
        self.captions = Captions()
        self._shown = self.captions
        """The captions of the frame being drawn (a copy taken when it was captured)."""
        self.frames = 0
        """Frames written, title card included."""
        self.title_frames = round(TITLE_SECONDS * fps)
        self.render_seconds = 0.0
        """Wall time the render thread spent posing and rendering frames (for `leo bench`)."""
        self._sim_frames = 0
        self._renderer: FrameRenderer | None = None
        self._encoder = Encoder(path, size, fps)
        self._progress = tqdm(desc="rendering", unit="frame", leave=False, disable=not progress)
        self._text = Typesetter(load_font(max(10, size[1] // 30)))
        self._big = Typesetter(load_font(max(14, size[1] // 14)))
        self._line = self._text.font.size + 6
        self._top_key: tuple | None = None
        self._top: Band | None = None
        self._bottom_lines: list | None = None
        self._bottom: Band | None = None
        # Rendering, then captions and encoding (in the background, like ffmpeg), each on a
        # thread of its own (see _State).
        self._scene: tuple[mujoco.MjModel, mujoco.MjData] | None = None
        self._render = Worker("video-render")
        self._encode = Worker("video-encode", nice=NICE)
        self._sounds: list[tuple[float, np.ndarray]] = []

    def add_sound(self, audio, time: float) -> None:
        """Put a clip (``leo.speech.audio.Audio``, 16 kHz) into the soundtrack at sim ``time``;
        a video given any sound gets an audio track of its whole length."""
        self._sounds.append((time, np.asarray(audio.samples, dtype=np.float32)))

    def use(self, model: mujoco.MjModel) -> None:
        """Film a new trial's scene from here on."""
        self._render.submit(self._open, copy.copy(model))

    def next_frame_time(self) -> float:
        """The sim time of the next frame to take (s): the runner stops there for it."""
        return self._sim_frames / self.fps

    def on_step(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        """Take every frame whose time has come; call after physics steps, at the first step
        reaching each `next_frame_time`. The frame's state is handed to the render thread,
        and the simulation steps on."""
        while self._sim_frames / self.fps <= data.time + 1e-9:
            state = _State.of(model, data, dataclasses.replace(self.captions),
                              self._sim_frames / self.fps)
            self._render.submit(self._capture, state)
            self._sim_frames += 1

    def print(self, line: str) -> None:
        """Print a line to stdout above the progress bar, which stays whole."""
        self._progress.write(line, file=sys.stdout)

    def close(self) -> None:
        """Finish the file (once every frame taken is rendered and encoded)."""
        try:
            self._render.submit(self._open, None)
            self._render.close()
        finally:
            self._encode.close()
            self._encoder.close()
            self._progress.close()
        if self._sounds:
            add_soundtrack(self.path, self.soundtrack(), SOUND_RATE)

    def soundtrack(self) -> np.ndarray:
        """The video's sound: silence, with every clip at its sim time after the title card."""
        track = np.zeros(round(self.frames / self.fps * SOUND_RATE), dtype=np.float32)
        for at, samples in self._sounds:
            start = round((self.title_frames / self.fps + at) * SOUND_RATE)
            piece = samples[: max(0, len(track) - start)]
            track[start : start + len(piece)] += piece
        return track

    def _open(self, model: mujoco.MjModel | None) -> None:
        """On the render thread: a renderer (and a state to pose) for this model, or none."""
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = self._scene = None
        if model is not None:
            self._renderer = FrameRenderer(model, self.camera, self.size)
            self._scene = (model, mujoco.MjData(model))

    def _capture(self, state: "_State") -> None:
        """On the render thread: the frame of a state, handed on to be captioned."""
        assert self._renderer is not None and self._scene is not None, "use() a model first"
        start = time.perf_counter()
        frame = self._renderer.render(state.pose(*self._scene))
        self.render_seconds += time.perf_counter() - start
        self._encode.submit(self._finish, frame, state)

    def _finish(self, frame: np.ndarray, state: "_State") -> None:
        """On the encode thread: the title card before the first frame, then the frame."""
        if self.frames == 0:
            card = self._title_card(frame, state.captions)
            for _ in range(self.title_frames):
                self._write(card)
        self._write(self._caption(frame, state.time, state.captions))

    def _write(self, frame: np.ndarray) -> None:
        self._encoder.write(frame)
        self.frames += 1
        self._progress.update()

    def _caption(
        self, frame: np.ndarray, time: float, captions: Captions | None = None
    ) -> np.ndarray:
        """Blend the caption bands into the frame (what `captions` say, by default the current
        ones). The clock is drawn every frame, on a patch of its own; the rest of the bands only
        when what they say changes."""
        c = self._shown = captions or self.captions
        lines = c.bottom_lines(time)
        top_key = (c.trial, c.hypothesis, c.confidence)
        if top_key != self._top_key:
            self._top_key = top_key
            self._top = _band(self._draw_top(), 0, frame)
        if lines != self._bottom_lines:
            self._bottom_lines = lines
            self._bottom = _band(self._draw_bottom(lines), self.size[1] - self._bottom_h, frame)
        _blend(frame, self._top)
        _blend(frame, _band(self._draw_clock(time), 0, frame))
        _blend(frame, self._bottom)
        return frame

    @property
    def _bottom_h(self) -> int:
        return 3 * self._line + 8

    def _clock_text(self, time: float) -> str:
        return f"{self._text.printable(self._shown.trial)}   t = {time:6.2f} s".strip()

    def _draw_clock(self, time: float) -> Image.Image:
        """The trial and the sim time, on a transparent patch over the top band's left end."""
        text = self._clock_text(time)
        width = min(self.size[0], int(self._text.font.getlength(text)) + 12)
        image = Image.new("RGBA", (width, self._line + 5), (0, 0, 0, 0))
        ImageDraw.Draw(image).text((8, 4), text, font=self._text.font, fill="white")
        return image

    def _draw_top(self) -> Image.Image:
        """The top band without its clock: the hypothesis and its confidence bar."""
        width, c = self.size[0], self._shown
        image = Image.new("RGBA", (width, self._line + 5), (0, 0, 0, 150))
        if c.hypothesis:
            draw = ImageDraw.Draw(image)
            bar_w = width // 6
            x1 = width - bar_w - 8
            clock = self._text.font.getlength(self._clock_text(999.99))
            room = x1 - 16 - clock - 16
            draw.text((x1 - 8, 4), self._text.fit_words(c.hypothesis, room), font=self._text.font,
                      fill="white", anchor="ra")
            self._confidence_bar(draw, x1, bar_w, c.confidence)
        return image

    def _draw_bottom(self, lines: list[tuple[str, tuple[int, int, int, int]]]) -> Image.Image:
        """Up to three lines: the teacher's words, Leo's cue or action, Leo's words."""
        width = self.size[0]
        image = Image.new("RGBA", (width, self._bottom_h), (0, 0, 0, 150))
        draw = ImageDraw.Draw(image)
        for i, (text, colour) in enumerate(lines):
            draw.text((8, 4 + i * self._line), self._text.fit(text, width - 16),
                      font=self._text.font, fill=colour)
        return image

    def _confidence_bar(self, draw: ImageDraw.ImageDraw, x1: int, bar_w: int,
                        confidence: float | None) -> None:
        line = self._line
        draw.rectangle((x1, 6, x1 + bar_w, line - 2), outline="white")
        if confidence is not None:
            fill = (90, 200, 90, 255) if confidence >= 0.5 else (230, 170, 60, 255)
            draw.rectangle((x1, 6, x1 + int(bar_w * confidence), line - 2), fill=fill)
            draw.text((x1 + bar_w // 2, line // 2 + 2), f"{confidence:.2f}",
                      font=self._text.font, fill="white", anchor="mm")

    def _title_card(self, frame: np.ndarray, captions: Captions) -> np.ndarray:
        """The scenario's name and description over a dimmed still of the first frame."""
        width, height = self.size
        image = Image.fromarray(frame).convert("RGBA")
        veil = Image.new("RGBA", image.size, (10, 15, 25, 215))
        image = Image.alpha_composite(image, veil)
        draw = ImageDraw.Draw(image)
        c, line = captions, self._line
        draw.text((width // 2, height // 2 - line), self._big.fit(c.title, width - 16),
                  font=self._big.font, fill="white", anchor="mm")
        draw.text((width // 2, height // 2 + line), self._text.fit(c.subtitle, width - 16),
                  font=self._text.font, fill=(220, 220, 220, 255), anchor="mm")
        return np.asarray(image.convert("RGB"))



@dataclass(frozen=True)
class _State:
    """What a frame shows, copied off the simulation when the frame is taken: Leo's and the
    teacher's poses, the buttons' lit materials, the captions and the sim time."""

    time: float
    qpos: np.ndarray
    mocap_pos: np.ndarray
    mocap_quat: np.ndarray
    geom_matid: np.ndarray
    captions: Captions

    @classmethod
    def of(cls, model: mujoco.MjModel, data: mujoco.MjData, captions: Captions,
           time: float) -> "_State":
        return cls(time, data.qpos.copy(), data.mocap_pos.copy(), data.mocap_quat.copy(),
                   model.geom_matid.copy(), captions)

    def pose(self, model: mujoco.MjModel, data: mujoco.MjData) -> mujoco.MjData:
        """Put this state into a model's copy and its data, ready to render."""
        model.geom_matid[:] = self.geom_matid
        data.qpos[:], data.mocap_pos[:], data.mocap_quat[:] = (
            self.qpos, self.mocap_pos, self.mocap_quat)
        mujoco.mj_kinematics(model, data)
        mujoco.mj_camlight(model, data)
        return data


def _band(image: Image.Image, top: int, frame: np.ndarray) -> Band:
    """A patch of a frame from its top-left corner as (rows, columns, premultiplied RGB,
    256 - alpha), 8-bit fixed point, so blending is two integer operations per pixel; cut to
    the frame if it is larger."""
    top = max(0, top)
    height = min(image.height, frame.shape[0] - top)
    image = image.crop((0, 0, min(image.width, frame.shape[1]), height))
    pixels = np.asarray(image, dtype=np.uint16)
    alpha = pixels[..., 3:] + (pixels[..., 3:] > 0)  # 0..256
    keep = np.repeat(256 - alpha, 3, axis=-1)  # per channel: numpy's loops run long
    return (slice(top, top + image.height), slice(0, image.width), pixels[..., :3] * alpha,
            keep)


def _blend(frame: np.ndarray, band: Band | None) -> None:
    if band is None:
        return
    rows, columns, premultiplied, keep = band
    part = frame[rows, columns]
    mixed = np.multiply(part, keep, dtype=np.uint16)
    mixed += premultiplied
    mixed >>= 8
    part[...] = mixed


def sim_frame(time: float, fps: float) -> int:
    """The index of the frame at a sim time in a video made here (after its title card)."""
    return round(TITLE_SECONDS * fps) + round(time * fps)


def default_times(video: Path, count: int = 6) -> list[float]:
    """``count`` sim times spread evenly inside a video, neither at its first nor last frame."""
    reader = imageio.get_reader(video)
    fps = reader.get_meta_data()["fps"]
    frames = reader.count_frames()
    reader.close()
    sim = (frames - round(TITLE_SECONDS * fps) - 1) / fps
    if sim <= 0:
        raise VideoError(f"{video}: no sim frames after the title card")
    return [round(sim * (i + 0.5) / count, 2) for i in range(count)]


def contact_sheet(video: Path, times: Sequence[float], out: Path, width: int = 320) -> Path:
    """A strip of frames of a video at the given sim times (s), side by side, as one image."""
    reader = imageio.get_reader(video)
    fps = reader.get_meta_data()["fps"]
    tiles = []
    for t in times:
        try:
            if t < 0:
                raise IndexError
            frame = reader.get_data(sim_frame(t, fps))
        except IndexError:
            reader.close()
            raise VideoError(f"{video}: no frame at {t} s of sim time") from None
        image = Image.fromarray(frame)
        tiles.append(image.resize((width, width * image.height // image.width)))
    reader.close()
    sheet = Image.new("RGB", (sum(t.width for t in tiles), tiles[0].height))
    for i, tile in enumerate(tiles):
        sheet.paste(tile, (i * tile.width, 0))
    out.parent.mkdir(parents=True, exist_ok=True)
    sheet.save(out)
    return out
