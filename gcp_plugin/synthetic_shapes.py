"""The shapes a synthetic scene is drawn from: targets, coded markers and look-alikes.

A :class:`Shape` is evaluated analytically at local rotated coordinates (:func:`shape_value`) and
composited over a block of rows, anti-aliased by supersampling (:func:`draw_shapes`); its centre is
a continuous pixel coordinate in the engine's convention (0, 0 at the top-left corner of the
top-left pixel).
"""

import math
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

import numpy as np

from .coded import dictionary, render_marker
from .targets import BUILTIN_TARGETS, target_pattern
from .targets import DARK_LEVEL as DARK
from .targets import LIGHT_LEVEL as LIGHT

DISTRACTOR_KINDS = ("white_square", "dark_square", "disc", "edge", "l_corner", "stripes")


@dataclass(frozen=True)
class Shape:
    kind: str  # a built-in target type ("checker" for "checkerboard"), one of DISTRACTOR_KINDS or of
    # synthetic_ground.GROUND_DISTRACTORS (quadrant, domino, dash, bowtie, manhole), or "DICT:id"
    x: float
    y: float
    size: float
    angle_deg: float = 0.0
    border: float = 0.0
    aspect: float = 1.0  # foreshortening: image rows squeezed by this factor (oblique view)
    levels: Optional[Tuple[float, float]] = None  # (dark, light) grey levels; None: the built-in targets' levels

    @property
    def radius(self) -> float:
        extent = {"edge": 1.6, "stripes": 1.2, "l_corner": 1.0, "dash": 1.05, "domino": 1.0}.get(self.kind, 0.75)
        return (self.size * extent + self.border) * math.sqrt(2) + 2


def shape_value(s: Shape, u: np.ndarray, v: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """(covered, value) of a shape at local rotated coordinates (u right, v down, origin at centre)."""
    h = s.size / 2.0
    dark, light = s.levels or (DARK, LIGHT)
    if s.kind in BUILTIN_TARGETS or s.kind == "checker":
        pattern = target_pattern("checkerboard" if s.kind == "checker" else s.kind)
        inner = (u * u + v * v < h * h) if s.kind == "ring" else ((np.abs(u) < h) & (np.abs(v) < h))
        val = dark + (light - dark) * pattern(u / s.size, v / s.size)
        if s.border:
            outer = (np.abs(u) < h + s.border) & (np.abs(v) < h + s.border)
            return outer, np.where(inner, val, light)
        return inner, val
    if s.kind == "marked_cross":  # the real frames' target: a white cross on a black square, a numeral taped in a quadrant
        inside = (np.abs(u) < h) & (np.abs(v) < h)
        return inside, dark + (light - dark) * np.maximum(target_pattern("cross_square")(u / s.size, v / s.size),
                                                         _numeral(u / s.size, v / s.size))
    if ":" in s.kind:  # a coded marker "dictionary:id", quiet zone included in its size
        kind, marker_id = s.kind.split(":")
        img = _marker_image(kind, int(marker_id))
        n = img.shape[0]
        inside = (np.abs(u) < h) & (np.abs(v) < h)
        iy = np.clip(((v / s.size + 0.5) * n).astype(int), 0, n - 1)
        ix = np.clip(((u / s.size + 0.5) * n).astype(int), 0, n - 1)
        return inside, np.where(img[iy, ix] > 127, light, dark)
    square = (np.abs(u) < h) & (np.abs(v) < h)
    if s.kind == "white_square":
        return square, np.full(u.shape, light)
    if s.kind == "dark_square":
        return square, np.full(u.shape, dark)
    if s.kind == "disc":
        return u * u + v * v < h * h, np.full(u.shape, light)
    if s.kind == "edge":  # a long dark band with straight edges (a road, a shadow)
        return (np.abs(u) < 1.6 * s.size) & (v > 0) & (v < s.size), np.full(u.shape, dark)
    if s.kind == "l_corner":  # two painted bars meeting at a right angle
        w = s.size / 5.0
        bar1 = (u > -w / 2) & (u < s.size) & (np.abs(v) < w / 2)
        bar2 = (v > -w / 2) & (v < s.size) & (np.abs(u) < w / 2)
        return bar1 | bar2, np.full(u.shape, light)
    if s.kind == "stripes":  # a zebra crossing
        w = s.size / 4.0
        inside = (np.abs(u) < 1.2 * s.size) & (np.abs(v) < 0.6 * s.size)
        return inside & (np.floor(u / w) % 2 == 0), np.full(u.shape, light)
    if s.kind == "quadrant":  # a light plate with one dark quadrant (a box, a sign, a plate half painted)
        return square, np.where((u < 0) & (v < 0), dark, light)
    if s.kind == "domino":  # a dark and a light square side by side
        return (np.abs(u) < s.size) & (np.abs(v) < h), np.where(u < 0, dark, light)
    if s.kind == "dash":  # a painted road dash at the targets' size
        return (np.abs(u) < s.size) & (np.abs(v) < s.size / 6.0), np.full(u.shape, light)
    if s.kind == "bowtie":  # two dark triangles meeting at the centre on a light plate
        return square, np.where(np.abs(v) < np.abs(u), dark, light)
    if s.kind == "manhole":  # a dark cover in a light concrete ring
        r2 = u * u + v * v
        return r2 < h * h, np.where(r2 < (0.72 * h) ** 2, dark, light)
    raise ValueError(f"unknown shape kind {s.kind}")


MARK_HALF_WIDTH = 0.035  # of the side: the numeral's tape (the cross's is 0.1)


def _numeral(u, v):
    """A "1" of tape in the top right quadrant, 0.17-0.42 of the side out, with its flag (as on the real targets)."""
    stem = (np.abs(u - 0.26) < MARK_HALF_WIDTH) & (v > -0.42) & (v < -0.17)
    a, b = np.array([0.26, -0.42]), np.array([0.36, -0.33])
    t = np.clip(((u - a[0]) * (b[0] - a[0]) + (v - a[1]) * (b[1] - a[1])) / float(np.sum((b - a) ** 2)), 0.0, 1.0)
    flag = np.hypot(u - a[0] - t * (b[0] - a[0]), v - a[1] - t * (b[1] - a[1])) < MARK_HALF_WIDTH
    return np.where(stem | flag, 1.0, 0.0)


_MARKERS: dict = {}


def _marker_image(kind: str, marker_id: int) -> np.ndarray:
    if (kind, marker_id) not in _MARKERS:
        bits = dictionary(kind).markerSize + 2
        _MARKERS[(kind, marker_id)] = render_marker(kind, marker_id, bits * 10)
    return _MARKERS[(kind, marker_id)]


def draw_shapes(block: np.ndarray, r0: int, shapes: Sequence[Shape], ss: int = 10) -> None:
    """Composite the shapes over ``block`` (rows r0.. of the raster), supersampled ss x ss per pixel."""
    rows, cols = block.shape
    offs = (np.arange(ss) + 0.5) / ss
    for s in shapes:
        rad = s.radius
        y0, y1 = max(r0, int(s.y - rad)), min(r0 + rows, int(math.ceil(s.y + rad)) + 1)
        x0, x1 = max(0, int(s.x - rad)), min(cols, int(math.ceil(s.x + rad)) + 1)
        if y0 >= y1 or x0 >= x1:
            continue
        ys = (np.arange(y0, y1)[:, None] + offs[None, :]).reshape(-1)
        xs = (np.arange(x0, x1)[:, None] + offs[None, :]).reshape(-1)
        gy, gx = np.meshgrid(ys, xs, indexing="ij")
        a = math.radians(s.angle_deg)
        dx, dy = gx - s.x, (gy - s.y) / s.aspect
        u = math.cos(a) * dx + math.sin(a) * dy
        v = -math.sin(a) * dx + math.cos(a) * dy
        covered, val = shape_value(s, u, v)
        ny, nx = y1 - y0, x1 - x0
        cov = covered.reshape(ny, ss, nx, ss).mean(axis=(1, 3))
        acc = np.where(covered, val, 0.0).reshape(ny, ss, nx, ss).mean(axis=(1, 3))
        sub = block[y0 - r0:y1 - r0, x0:x1]
        block[y0 - r0:y1 - r0, x0:x1] = sub * (1.0 - cov) + acc
