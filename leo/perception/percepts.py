"""Button percepts from one eye frame: where a toy stands, its colour name and its LED state.

A toy is what is not the table (colour, ΔE in CIELAB) and stands above the table top (depth).
Its cap is the highest part of it, its LED ring the annulus around the cap a little lower.
Colour and state are named together: the cap and the ring are compared with what each colour
looks like lit and unlit under the light measured off the table itself (the wood's known colour
against its seen colour gives the light's gain), so a dimmer room dims the references too.
MuJoCo's renderer shades a material as ``rgba * (light + emission)``, clipped, which is the
model the references follow.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from description.scene import CAP_RADIUS, CAP_TOP_HEIGHT, COLORS, TABLE_TOP_Z
from leo.perception.camera import Frame
from leo.perception.segment import Region, delta_e, lab_of, regions

WOOD = (0.55, 0.41, 0.28)
"""The table top's material colour (description/scene.xml, ``wood``)."""
LED_OFF = 0.12
"""The unlit LED ring's grey (description/button.xml, ``led_off``)."""
CAP_OFF = 0.5
"""An unlit cap's colour as a share of its colour (description/scene.py)."""
NORMAL_GAIN = 1.45
"""The scene's light on an upward face in normal light (measured off the table's pixels)."""
TABLE_DELTA = 22.0
"""ΔE under which a pixel is the table's colour in normal light (in a dimmer light, that share
of it: every contrast shrinks with the light)."""
ABOVE_TABLE = 0.004
"""How far above the table top a toy's pixel must be (m)."""
CAP_TOP = TABLE_TOP_Z + CAP_TOP_HEIGHT
"""Height of a resting cap's top face (m)."""
CAP_TOP_BAND = 0.003
"""Pixels this close to ``CAP_TOP`` are a cap's top face (m)."""
MAX_TOY_HEIGHT = 0.04
"""Pixels higher above the table than this are not a button's (Leo's hands hover there) (m)."""
RING_TOP = TABLE_TOP_Z + 0.02
"""Height of the LED ring's top face, 2 mm above the housing's (button.xml) (m)."""
RING_BAND = 0.0008
"""Pixels this close to ``RING_TOP`` are the ring's top face (m)."""
RING_REACH = 0.032
"""How far from a cap's seen centre ring pixels are taken (m; the ring's radius is 27 mm, and
a cap partly hidden is seen off its centre)."""
MIN_CAP_PIXELS = 6
MIN_RIM_PIXELS = 12
MIN_RING_PIXELS = 4
LED_LEVELS = (1.0, 0.6, 0.35)
"""The brightnesses of a lit LED Leo knows the look of (share of the normal)."""
LIGHTNESS_WEIGHT = 0.5
"""Weight of the lightness difference in the colour match (light changes lightness most)."""


@dataclass(frozen=True)
class ButtonPercept:
    """One button seen in one frame."""

    position: np.ndarray
    """World position of the cap's top centre (m)."""
    color: str
    state: str
    cost: float
    """How far the seen cap and ring are from the named colour and state's look (ΔE)."""
    cap_pixels: int
    ring_pixels: int


def light_gain(frame: Frame, points: np.ndarray) -> float:
    """The light on the table top, as the factor its material colour is seen multiplied by:
    the median colour of the pixels in the table's plane (every 16th is plenty) against the
    wood's."""
    sample = (slice(None, None, 4), slice(None, None, 4))
    on_table = np.abs(points[sample][..., 2] - TABLE_TOP_Z) < 0.002
    if on_table.sum() < 20:
        return NORMAL_GAIN
    seen = np.median(frame.rgb[sample][on_table].astype(np.float32) / 255.0, axis=0)
    return float(np.mean(seen / np.asarray(WOOD)))


def references(gain: float) -> dict[tuple[str, str, float], tuple[np.ndarray, np.ndarray]]:
    """Lab of each (colour, state, LED brightness)'s cap and LED ring under a light of this
    gain: unlit, and lit at each of ``LED_LEVELS`` (a lit material is the unlit one moved
    towards the bright one, glowing by that share, as leo.sim.world dims an LED)."""
    found = {}
    for name, rgb in COLORS.items():
        rgb = np.asarray(rgb)
        cap_off, ring_off = CAP_OFF * rgb, np.full(3, LED_OFF)
        found[(name, "OFF", 0.0)] = (lab_of(cap_off * gain), lab_of(ring_off * gain))
        for level in LED_LEVELS:
            cap = (cap_off + level * (rgb - cap_off)) * (gain + level)
            ring = (ring_off + level * (rgb - ring_off)) * (gain + level)
            found[(name, "ON", level)] = (lab_of(cap), lab_of(ring))
    return found


def button_percepts(frame: Frame, lab: np.ndarray, points: np.ndarray, gain: float,
                    own_body: tuple[np.ndarray, np.ndarray] | None = None) -> list[ButtonPercept]:
    """Every button whose cap shows in a frame (not cut by the image edge).

    ``points`` are the frame's pixels as world points (rows, cols, 3), ``gain`` the light
    (:func:`light_gain`); ``own_body`` are spheres (centres, radii) around Leo's own hands,
    whose pixels are never a toy's (Leo knows where its hands are).
    """
    refs = references(gain)
    height = points[..., 2] - TABLE_TOP_Z
    toy = (height > ABOVE_TABLE) & (height < MAX_TOY_HEIGHT)
    threshold = TABLE_DELTA * min(1.0, gain / NORMAL_GAIN)  # contrasts shrink with the light
    toy[toy] = delta_e(lab[toy], lab_of(np.multiply(WOOD, gain))) >= threshold
    if own_body is not None:
        centres, radii = own_body
        candidates = points[toy]
        inside = np.zeros(len(candidates), dtype=bool)
        for centre, radius in zip(centres, radii, strict=True):
            inside |= np.sum((candidates - centre) ** 2, axis=1) < radius**2
        toy[toy] = ~inside
    found = []
    rows, cols = toy.shape
    for region in regions(toy):
        if (region.rows.min() == 0 or region.cols.min() == 0 or region.rows.max() == rows - 1
                or region.cols.max() == cols - 1):
            continue  # cut by the image's edge: not all of it is seen
        percept = _percept(region, lab, points, refs)
        if percept is not None:
            found.append(percept)
    return found


def _percept(region: Region, lab: np.ndarray, points: np.ndarray,
             refs: dict[tuple[str, str, float], tuple[np.ndarray, np.ndarray]],
             ) -> ButtonPercept | None:
    xyz = points[region.rows, region.cols]
    cap = np.abs(xyz[:, 2] - CAP_TOP) < CAP_TOP_BAND
    if cap.sum() < MIN_CAP_PIXELS:
        return None
    centre = _cap_centre(region, xyz, cap)
    radius = np.linalg.norm(xyz[:, :2] - centre, axis=1)
    if radius[cap].max() > CAP_RADIUS + 0.004:
        return None  # not a cap's disc (a cover's edge, say)
    ring = (np.abs(xyz[:, 2] - RING_TOP) < RING_BAND) & (radius < RING_REACH)
    if ring.sum() < MIN_RING_PIXELS:
        return None
    seen_cap = np.median(lab[region.rows[cap], region.cols[cap]], axis=0)
    ring_lab = lab[region.rows[ring], region.cols[ring]]
    weight = np.array([LIGHTNESS_WEIGHT, 1.0, 1.0])
    costs = {
        key: float(np.linalg.norm((seen_cap - cap_ref) * weight)
                   + np.median(delta_e(ring_lab, ring_ref)))
        for key, (cap_ref, ring_ref) in refs.items()
    }
    (color, state, _), cost = min(costs.items(), key=lambda item: item[1])
    return ButtonPercept(np.array([*centre, CAP_TOP]), color, state, cost, int(cap.sum()),
                         int(ring.sum()))


def _cap_centre(region: Region, xyz: np.ndarray, cap: np.ndarray) -> np.ndarray:
    """The centre of a cap's top face: a circle fitted (Kasa's algebraic fit) to its rim where
    the rim borders the lower parts of the button, so that a cap partly hidden (by Leo's hand,
    a cover) is not seen off its centre; the mean of its pixels if the rim is too short."""
    top, left = region.rows.min(), region.cols.min()
    shape = (region.rows.max() - top + 1, region.cols.max() - left + 1)
    cap_image = np.zeros(shape, np.uint8)
    lower_image = np.zeros(shape, np.uint8)
    rows, cols = region.rows - top, region.cols - left
    cap_image[rows[cap], cols[cap]] = 1
    lower = xyz[:, 2] < CAP_TOP - 0.004
    lower_image[rows[lower], cols[lower]] = 1
    rim_image = cap_image & cv2.dilate(lower_image, np.ones((3, 3), np.uint8))
    rim = rim_image[rows, cols].astype(bool) & cap
    mean = xyz[cap, :2].mean(axis=0)
    if rim.sum() < MIN_RIM_PIXELS:
        return mean
    x, y = (xyz[rim, :2] - mean).T
    design = np.column_stack([2 * x, 2 * y, np.ones_like(x)])
    (cx, cy, c), *_ = np.linalg.lstsq(design, x**2 + y**2, rcond=None)
    radius = np.sqrt(c + cx**2 + cy**2) if c + cx**2 + cy**2 > 0 else 0.0
    if not 0.7 * CAP_RADIUS < radius < 1.3 * CAP_RADIUS:
        return mean
    return mean + np.array([cx, cy])
