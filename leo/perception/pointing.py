"""The teacher's pointing, read from Leo's eye: the forearm found by colour, a 3-D ray, a referent.

The teacher's forearm and finger are skin-coloured capsules; in the frame they are the longest
skin-coloured region (by chromaticity, which a dim light leaves alone) above the teacher's side
of the table (the face is skin too, but round). Its pixels' depth gives surface points; the
forearm's straight part is fitted as a cylinder of its known radius (SciPy's robust least
squares), and its axis, out to the fingertip, is the pointing ray. The referent is the believed
object nearest the ray by angle, seen from the fingertip; when the two nearest are within
``MARGIN`` of each other, Leo is not sure which.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from description.scene import TABLE_TOP_Z
from leo.perception.camera import Frame
from leo.perception.segment import regions

SKIN = (0.87, 0.7, 0.58)
"""The teacher's skin material colour (description/scene.xml, ``teacher_skin``)."""
SKIN_CHROMA = 0.035
"""How far (in rgb chromaticity) a pixel may be from the skin's and be the teacher's skin."""
SKIN_BRIGHTNESS = (0.45, 1.6)
"""The brightness a skin pixel may have, as shares of the skin's under the light measured."""
TEACHER_SIDE_X = 0.45
"""Points beyond this (m, world x) are on the teacher's side of the table; Leo's own skin is
nearer."""
ABOVE_TABLE = 0.05
"""How far above the table top a pointing arm's pixels are (m): the table is not skin."""
FOREARM_RADIUS = 0.032
FINGER_RADIUS = 0.01
FINGER_LENGTH = 0.08
"""The teacher's forearm and finger capsules (description/scene.xml)."""
MIN_LENGTH = 0.12
"""The shortest skin region taken for a forearm (m)."""
MIN_ELONGATION = 2.5
"""How much longer than wide a forearm region must be (the face is about 1.4)."""
CONE = np.radians(12.0)
"""The widest angle off the ray at which an object can be the referent."""
MARGIN = np.radians(2.0)
"""Two objects whose angles off the ray differ by less than this are equally near."""


@dataclass(frozen=True)
class Ray:
    """A pointing ray in the world: its origin (the fingertip) and unit direction."""

    origin: np.ndarray
    direction: np.ndarray


@dataclass(frozen=True)
class Pointed:
    """What a pointing ray refers to: one object, none, or a doubt between the two nearest."""

    target: int | None
    """The object pointed at (None: nothing, or not sure which)."""
    unsure: tuple[int, ...] = ()
    """The two objects equally near the ray, when Leo is not sure which is meant."""
    angles: Mapping[int, float] = field(default_factory=dict)
    """Every object's angle off the ray (degrees)."""


def skin_mask(rgb: np.ndarray, gain: float) -> np.ndarray:
    """Pixels (n, 3, uint8) of the teacher's skin colour under a light of this gain: their
    chromaticity (colour over brightness, the classic skin detector's space, which a dimmer
    light leaves alone) near the skin's, and their brightness near the skin's in this light."""
    colour = rgb.astype(np.float32) / 255.0
    brightness = colour.sum(axis=-1)
    chroma = colour / np.maximum(brightness, 1e-6)[..., None]
    skin = np.asarray(SKIN, dtype=np.float32)
    near = np.linalg.norm(chroma - skin / skin.sum(), axis=-1) < SKIN_CHROMA
    expected = skin.sum() * gain
    return near & (brightness > SKIN_BRIGHTNESS[0] * expected) & (
        brightness < SKIN_BRIGHTNESS[1] * expected)


def arm_ray(frame: Frame, points: np.ndarray, gain: float) -> Ray | None:
    """The teacher's pointing ray, if a forearm shows in the frame."""
    mask = (points[..., 0] > TEACHER_SIDE_X) & (points[..., 2] > TABLE_TOP_Z + ABOVE_TABLE)
    mask[mask] = skin_mask(frame.rgb[mask], gain)
    best, best_length = None, MIN_LENGTH
    for region in regions(mask):
        xyz = points[region.rows, region.cols]
        axis, spread = _principal(xyz)
        along = (xyz - xyz.mean(axis=0)) @ axis
        length = float(along.max() - along.min())
        if length >= best_length and spread[0] >= MIN_ELONGATION**2 * spread[1]:
            best, best_length = xyz, length
    return None if best is None else _axis_ray(best, frame.position)


def _principal(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The principal axis of points and the variances along the two largest axes."""
    centred = points - points.mean(axis=0)
    _, singular, vt = np.linalg.svd(centred, full_matrices=False)
    return vt[0], singular[:2] ** 2 / len(points)


def _axis_ray(surface: np.ndarray, eye: np.ndarray) -> Ray:
    """The ray along a capsule arm from the surface points seen of it.

    The forearm's straight part (neither end cap, nor the finger) is fitted as a cylinder of
    its known radius (robust least squares, from the points pushed back along their lines of
    sight by the radius), and the ray runs along its axis out to the fingertip."""
    axis = _towards_leo(_principal(surface)[0])
    along = (surface - surface.mean(axis=0)) @ axis
    straight = (along < along.max() - FINGER_LENGTH - FOREARM_RADIUS) & (
        along > along.min() + FOREARM_RADIUS)
    forearm = surface[straight]
    sight = forearm - eye
    pushed = forearm + FOREARM_RADIUS * sight / np.linalg.norm(sight, axis=1, keepdims=True)
    start = _principal(pushed)[0]
    mean = pushed.mean(axis=0)
    u, v = _perpendiculars(start)

    def residuals(p: np.ndarray) -> np.ndarray:
        centre = mean + p[0] * u + p[1] * v
        direction = start + p[2] * u + p[3] * v
        direction /= np.linalg.norm(direction)
        offset = forearm - centre
        distance = np.linalg.norm(offset - np.outer(offset @ direction, direction), axis=1)
        return distance - FOREARM_RADIUS

    from scipy.optimize import least_squares  # imported when Leo first reads a pointing

    fit = least_squares(residuals, np.zeros(4), loss="soft_l1", f_scale=0.003)
    p = fit.x
    centre = mean + p[0] * u + p[1] * v
    axis = _towards_leo((start + p[2] * u + p[3] * v) / np.linalg.norm(start + p[2] * u + p[3] * v))
    tip = centre + axis * float(((surface - centre) @ axis).max())
    return Ray(tip, axis)


def _perpendiculars(axis: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Two unit vectors perpendicular to an axis and to each other."""
    other = np.array([0.0, 0.0, 1.0]) if abs(axis[2]) < 0.9 else np.array([0.0, 1.0, 0.0])
    u = np.cross(axis, other)
    u /= np.linalg.norm(u)
    return u, np.cross(axis, u)


def _towards_leo(axis: np.ndarray) -> np.ndarray:
    """An axis turned to point from across the table towards Leo (-x), as the teacher points."""
    return -axis if axis[0] > 0 else axis


def referent(ray: Ray, positions: Mapping[int, np.ndarray], cone: float = CONE,
             margin: float = MARGIN) -> Pointed:
    """The object a ray points at, among objects at known positions."""
    angles = {}
    for key, position in positions.items():
        to = np.asarray(position) - ray.origin
        cosine = float(ray.direction @ to / np.linalg.norm(to))
        angles[key] = float(np.arccos(np.clip(cosine, -1.0, 1.0)))
    shown = {key: float(np.degrees(a)) for key, a in angles.items()}
    ranked = sorted(angles, key=angles.get)
    if not ranked or angles[ranked[0]] > cone:
        return Pointed(None, angles=shown)
    if len(ranked) > 1 and angles[ranked[1]] - angles[ranked[0]] < margin:
        return Pointed(None, (ranked[0], ranked[1]), shown)
    return Pointed(ranked[0], angles=shown)
