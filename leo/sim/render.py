"""Offscreen frames of a scene from one of its cameras."""

from __future__ import annotations

import warnings
from functools import cache
from pathlib import Path
from typing import TYPE_CHECKING

import leo
from leo.errors import REFUSED_INPUT, LeoError

if TYPE_CHECKING:  # imported where frames are made, so that the names load at once
    import mujoco
    import numpy as np

CAMERAS = ("front", "close", "leo_eye", "face")


class RenderError(LeoError):
    """A frame cannot be rendered as asked: refused input (exit 2)."""

    exit_status = REFUSED_INPUT


def parse_size(text: str) -> tuple[int, int]:
    """Width and height from "WxH", e.g. "640x480"."""
    try:
        width, height = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise RenderError(f"--size {text!r}: expected WIDTHxHEIGHT, e.g. 640x480") from None
    if not (16 <= width <= 1920 and 16 <= height <= 1080):
        raise RenderError(f"--size {text!r}: width 16..1920 and height 16..1080")
    return width, height


@cache
def check_gl() -> None:
    """Fail in one line, naming MUJOCO_GL and what to set, if no OpenGL context can be made."""
    hint = "set MUJOCO_GL=egl (or osmesa) to render offscreen without a display"
    if leo.MUJOCO_GL.strip().lower() not in leo.GL_BACKENDS:
        raise RenderError(f"MUJOCO_GL={leo.MUJOCO_GL!r} is not an OpenGL back end "
                          f"({', '.join(leo.GL_BACKENDS)}); {hint}")
    import mujoco

    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # glfw warns before it fails
            context = mujoco.GLContext(16, 16)
            context.make_current()
            mujoco.MjrContext(mujoco.MjModel.from_xml_string("<mujoco/>"), 0).free()
            context.free()
    except Exception as error:  # each back end fails with its own exception class
        reason = str(error).splitlines()[0] if str(error) else type(error).__name__
        raise RenderError(f"MUJOCO_GL={leo.MUJOCO_GL}: cannot make an OpenGL context "
                          f"({reason}); {hint}") from None


def check_camera(camera: str) -> str:
    """The camera name, if the scene has it."""
    if camera not in CAMERAS:
        raise RenderError(f"--camera {camera!r}: unknown camera (known: {', '.join(CAMERAS)})")
    return camera


class FrameRenderer:
    """Renders frames of one model from one camera at a fixed size.

    The scene option turns off what costs much on a CPU renderer and adds little here
    (shadows, reflections are already off in the scene's visual settings).
    """

    def __init__(self, model: mujoco.MjModel, camera: str = "front", size=(640, 480)) -> None:
        import mujoco

        check_gl()
        self.camera = check_camera(camera)
        width, height = size
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
        model.vis.global_.offheight = max(model.vis.global_.offheight, height)
        self._renderer = mujoco.Renderer(model, height=height, width=width)

    def render(self, data: mujoco.MjData) -> np.ndarray:
        """An RGB frame (height, width, 3) of the current state."""
        self._renderer.update_scene(data, camera=self.camera)
        return self._renderer.render()

    def close(self) -> None:
        self._renderer.close()


def save_png(frame: np.ndarray, path: Path) -> None:
    """Write a frame as PNG, creating the folder."""
    from PIL import Image

    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(frame).save(path)
