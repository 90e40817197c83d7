"""Leo's eye camera: the ``leo_eye`` view rendered offscreen with depth, and its geometry.

The intrinsics follow from the camera's vertical field of view (MuJoCo's ``fovy``) and the
image size: square pixels, the principal point at the image centre. A pixel with its depth
becomes a world point through the camera's pose in the current state (MuJoCo cameras look
along their -z axis, with +y up in the image).
"""

from __future__ import annotations

import threading
from dataclasses import dataclass
from functools import cache

import mujoco
import numpy as np

from leo.sim.render import check_gl

EYE = "leo_eye"
SIZE = (320, 240)
"""Width and height of Leo's eye images (pixels)."""


@dataclass(frozen=True)
class Intrinsics:
    """A pinhole camera's focal length and principal point (pixels)."""

    focal: float
    cx: float
    cy: float
    width: int
    height: int

    @classmethod
    def from_fovy(cls, fovy_deg: float, width: int, height: int) -> Intrinsics:
        focal = 0.5 * height / np.tan(np.radians(fovy_deg) / 2)
        return cls(float(focal), (width - 1) / 2, (height - 1) / 2, width, height)

    def grid(self) -> np.ndarray:
        """Every pixel's direction in the camera frame (height, width, 3), with z = -1
        (computed once per camera: the same for every frame)."""
        return _grid(self)

    def rays(self, u: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Directions (n, 3) in the camera frame (x right, y up, -z forward), with z = -1."""
        x = (np.asarray(u, dtype=float) - self.cx) / self.focal
        y = -(np.asarray(v, dtype=float) - self.cy) / self.focal
        return np.column_stack([x, y, -np.ones_like(x)])

    def project(self, points_cam: np.ndarray) -> np.ndarray:
        """Pixel coordinates (n, 2) of points in the camera frame (in front: z < 0)."""
        points_cam = np.atleast_2d(points_cam)
        depth = -points_cam[:, 2]
        u = self.cx + self.focal * points_cam[:, 0] / depth
        v = self.cy - self.focal * points_cam[:, 1] / depth
        return np.column_stack([u, v])


@cache
def _grid(intrinsics: Intrinsics) -> np.ndarray:
    v, u = np.mgrid[0:intrinsics.height, 0:intrinsics.width]
    rays = intrinsics.rays(u.ravel(), v.ravel()).astype(np.float32)
    return rays.reshape(intrinsics.height, intrinsics.width, 3)


@dataclass(frozen=True)
class Frame:
    """One image of Leo's eye: colour, depth along the optical axis, and the camera's pose."""

    rgb: np.ndarray
    """(height, width, 3) uint8."""
    depth: np.ndarray
    """(height, width) metres along the optical axis."""
    position: np.ndarray
    """The camera's position in the world."""
    rotation: np.ndarray
    """The camera's orientation (3x3, columns: its x, y, z axes in the world)."""
    intrinsics: Intrinsics
    time: float

    def world_points(self) -> np.ndarray:
        """Every pixel as a world point (height, width, 3), from its depth."""
        cam = self.intrinsics.grid() * self.depth[..., None]
        return cam @ self.rotation.T.astype(np.float32) + self.position.astype(np.float32)

    def to_camera(self, points: np.ndarray) -> np.ndarray:
        """World points (n, 3) in the camera frame."""
        return (np.atleast_2d(points) - self.position) @ self.rotation

    def pixels(self, points: np.ndarray) -> np.ndarray:
        """Pixel coordinates (n, 2) of world points, NaN for points behind the camera."""
        cam = self.to_camera(points)
        pixels = self.intrinsics.project(cam)
        pixels[cam[:, 2] >= 0] = np.nan
        return pixels

    def depth_of(self, points: np.ndarray) -> np.ndarray:
        """Depth along the optical axis of world points (the rendered depth's measure)."""
        return -self.to_camera(points)[:, 2]


class EyeCamera:
    """Renders Leo's eye view of one scene, colour and depth from one pass, at a modest size.

    MuJoCo's low-level renderer is used rather than ``mujoco.Renderer``: that one renders the
    scene once for colour and again for depth, and makes a new OpenGL context each time; here
    one render fills both buffers, the depth buffer (reversed Z, as ``mujoco.Renderer`` sets
    it) is turned into metres, and the process's one context is shared.
    """

    def __init__(self, model: mujoco.MjModel, size: tuple[int, int] = SIZE) -> None:
        check_gl()
        width, height = size
        self._model = model
        self._camera = model.camera(EYE).id
        self.intrinsics = Intrinsics.from_fovy(float(model.cam_fovy[self._camera]), width, height)
        model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
        model.vis.global_.offheight = max(model.vis.global_.offheight, height)
        self._gl = _gl_context()
        self._gl.make_current()
        self._context = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_50)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._context)
        self._context.readDepthMap = mujoco.mjtDepthMap.mjDEPTH_ZEROFAR
        self._scene = mujoco.MjvScene(model, maxgeom=10_000)
        self._options = mujoco.MjvOption()
        self._view = mujoco.MjvCamera()
        self._view.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._view.fixedcamid = self._camera
        self._rect = mujoco.MjrRect(0, 0, width, height)
        self._rgb = np.empty((height, width, 3), dtype=np.uint8)
        self._depth = np.empty((height, width), dtype=np.float32)
        self.frames = 0
        """How many frames this camera rendered."""

    def capture(self, data: mujoco.MjData) -> Frame:
        """One colour and depth image of the current state."""
        self._gl.make_current()
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._context)  # its own FBO
        mujoco.mjv_updateScene(self._model, data, self._options, None, self._view,
                               mujoco.mjtCatBit.mjCAT_ALL, self._scene)
        mujoco.mjr_render(self._rect, self._scene, self._context)
        mujoco.mjr_readPixels(self._rgb, self._depth, self._rect, self._context)
        self.frames += 1
        return Frame(np.flipud(self._rgb).copy(), self._metres(np.flipud(self._depth)),
                     data.cam_xpos[self._camera].copy(),
                     data.cam_xmat[self._camera].reshape(3, 3).copy(), self.intrinsics,
                     float(data.time))

    def _metres(self, buffer: np.ndarray) -> np.ndarray:
        """Depth along the optical axis from the reversed-Z depth buffer (as mujoco.Renderer)."""
        extent = self._model.stat.extent
        near = np.float32(self._model.vis.map.znear * extent)
        far = np.float32(self._model.vis.map.zfar * extent)
        c = np.float32(-0.5) * (-(far + near) / (far - near)) - np.float32(0.5)
        d = np.float32(-0.5) * (-(np.float32(2) * far * near) / (far - near))
        return (d / (buffer.astype(np.float64) + c)).astype(np.float32)

    def close(self) -> None:
        self._context.free()


_THREADS = threading.local()


def _gl_context() -> mujoco.GLContext:
    """One offscreen OpenGL context for every eye camera of a thread (a context is current in
    one thread at a time; the web page runs a session per worker thread): making one costs
    more than a trial's frames, and a trial's scene only needs its own MjrContext in it."""
    if not hasattr(_THREADS, "context"):
        _THREADS.context = mujoco.GLContext(max(SIZE), max(SIZE))
    return _THREADS.context
