"""Segmentation by colour in CIELAB: what is not the table, and what is skin.

CIELAB is perceptual: a Euclidean distance in it (ΔE) is about how different two colours look,
so one threshold separates a toy from the wood under the scene's uneven light. OpenCV's
headless build does the conversion, the morphology and the connected components in C++.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

MIN_AREA = 12
"""The fewest pixels a region may have (smaller ones are noise at 320x240)."""


def to_lab(rgb: np.ndarray) -> np.ndarray:
    """CIELAB (L 0..100, a and b about -128..127) of an sRGB uint8 image, float32."""
    return cv2.cvtColor(rgb.astype(np.float32) / 255.0, cv2.COLOR_RGB2Lab)


def lab_of(rgb: tuple[float, float, float]) -> np.ndarray:
    """CIELAB of one sRGB colour given in 0..1 (clipped to the gamut)."""
    pixel = np.clip(np.asarray(rgb, dtype=np.float32), 0.0, 1.0).reshape(1, 1, 3)
    return cv2.cvtColor(pixel, cv2.COLOR_RGB2Lab).reshape(3)


def delta_e(lab: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """CIE76 colour difference of every pixel (or row) from a reference colour."""
    return np.linalg.norm(lab - reference, axis=-1)


@dataclass(frozen=True)
class Region:
    """One connected region of a mask: its pixels' rows and columns."""

    rows: np.ndarray
    cols: np.ndarray

    @property
    def area(self) -> int:
        return int(self.rows.size)


def regions(mask: np.ndarray, min_area: int = MIN_AREA) -> list[Region]:
    """The connected regions of a mask, opened first so that one-pixel bridges break."""
    opened = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_OPEN, np.ones((3, 3), np.uint8))
    count, labels, stats, _ = cv2.connectedComponentsWithStats(opened, connectivity=8)
    found = []
    for label in range(1, count):
        if stats[label, cv2.CC_STAT_AREA] < min_area:
            continue
        rows, cols = np.nonzero(labels == label)
        found.append(Region(rows, cols))
    return found
