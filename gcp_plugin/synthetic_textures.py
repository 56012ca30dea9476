"""Ordinary ground for the synthetic orthophotos: the plain field and textures at the targets' scale.

``grass``, ``gravel``, ``sand`` and ``asphalt``, with grain of a few grey levels at 1-4 px and
structures of 10-40 px, painted markings, cracks, patches and roads (:class:`Ground`,
:func:`make_ground`, :func:`ground_rows`), evaluated from global pixel coordinates
(:mod:`synthetic_fields`) so that a 32768² raster renders strip by strip in bounded memory.
Pixel coordinates follow the engine: (0, 0) is the top-left corner of the top-left pixel, pixel
centres are at +0.5.
"""

import math
import zlib
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple, Union

import numpy as np

from .opencv import cv2
from .synthetic_fields import (
    F32,
    cells,
    clip_rows,
    lattice_uniform,
    oriented_noise,
    pixel_noise,
    segment_distance,
    smoothstep,
    sub_seed,
    value_noise,
)

GROUNDS = ("plain", "grass", "gravel", "sand", "asphalt")


def plain_ground(rows: np.ndarray, cols: np.ndarray, seed: int) -> np.ndarray:
    """Deterministic ground: slow brightness changes (fields, soil moisture) plus fine grain.

    The slow part is a sum of long-period sinusoids and can be evaluated for any rows; the grain
    is seeded by the first row so that the same strip always gets the same texture.
    """
    rng = np.random.default_rng(seed)
    yy, xx = np.meshgrid(rows.astype(np.float64) + 0.5, cols.astype(np.float64) + 0.5, indexing="ij")
    out = np.full(yy.shape, 120.0)
    for _ in range(5):
        fx, fy = rng.uniform(-0.0025, 0.0025, 2)
        phase = rng.uniform(0, 2 * np.pi)
        out += rng.uniform(5, 15) * np.sin(2 * np.pi * (fx * xx + fy * yy) + phase)
    grain = np.random.default_rng((seed, int(rows[0]))).normal(0, 9.0, yy.shape)
    return out + cv2.GaussianBlur(grain, (0, 0), 1.5)


# ------------------------------------------------------------------------------ paint and roads

@dataclass(frozen=True)
class Paint:
    """Something painted on or let into the ground: a convex ``polygon`` or a ``line`` (a
    segment ``width`` px wide), drawn with an anti-aliased edge. ``mode`` "paint" covers the
    ground with ``value`` (a little of the texture shows through, ``wear`` removes some paint);
    "add" adds ``value`` to it (patches, cracks, stains)."""

    kind: str  # "polygon" | "line"
    points: Tuple[Tuple[float, float], ...]
    value: float
    mode: str = "paint"
    width: float = 1.0
    wear: float = 0.0
    label: str = ""  # what it is (lane, dash, zebra, arrow, crack, patch, ...), named in the test and benchmark reports

    def bbox(self) -> Tuple[float, float, float, float]:
        xs = [p[0] for p in self.points]
        ys = [p[1] for p in self.points]
        pad = self.width / 2 + 2 if self.kind == "line" else 2
        return min(xs) - pad, min(ys) - pad, max(xs) + pad, max(ys) + pad

    def coverage(self, xx: np.ndarray, yy: np.ndarray) -> np.ndarray:
        if self.kind == "line":
            (ax, ay), (bx, by) = self.points
            return np.clip(self.width / 2 - segment_distance(xx, yy, ax, ay, bx, by) + 0.5, 0.0, 1.0)
        sd = None
        pts = self.points
        area = sum(pts[i][0] * pts[i - 1][1] - pts[i - 1][0] * pts[i][1] for i in range(len(pts)))
        sign = -1.0 if area > 0 else 1.0
        for i in range(len(pts)):
            (ax, ay), (bx, by) = pts[i - 1], pts[i]
            nx, ny = (by - ay), -(bx - ax)  # outward for a counter-clockwise (y down: clockwise) ring
            norm = math.hypot(nx, ny) or 1.0
            e = sign * ((xx - ax) * nx + (yy - ay) * ny) / norm
            sd = e if sd is None else np.maximum(sd, e)
        return np.clip(0.5 - sd, 0.0, 1.0)




def _line_pieces(p0, p1, width, value, piece=96.0, **kw) -> List[Paint]:
    """A long painted line as short pieces, so that each piece has a small bounding box."""
    n = max(1, int(math.ceil(math.hypot(p1[0] - p0[0], p1[1] - p0[1]) / piece)))
    out = []
    for i in range(n):
        a = (p0[0] + (p1[0] - p0[0]) * i / n, p0[1] + (p1[1] - p0[1]) * i / n)
        b = (p0[0] + (p1[0] - p0[0]) * (i + 1) / n, p0[1] + (p1[1] - p0[1]) * (i + 1) / n)
        out.append(Paint("line", (a, b), value, width=width, **kw))
    return out


def _rect(cx, cy, length, width, angle) -> Tuple[Tuple[float, float], ...]:
    """Corners of a rectangle ``length`` along ``angle`` (radians) and ``width`` across."""
    c, s = math.cos(angle), math.sin(angle)
    hl, hw = length / 2, width / 2
    return tuple((cx + c * u - s * v, cy + s * u + c * v) for u, v in ((-hl, -hw), (hl, -hw), (hl, hw), (-hl, hw)))


@dataclass(frozen=True)
class Road:
    """A band of another surface across the ground (a road, a farm track): centre line from
    (x0, y0) to (x1, y1), ``width`` px, ``surface`` one of the grounds, ragged edges."""

    x0: float
    y0: float
    x1: float
    y1: float
    width: float
    surface: str = "asphalt"


@dataclass(frozen=True)
class Ground:
    """A textured ground; every value a row gets depends only on these fields and its position."""

    kind: str = "plain"
    seed: int = 0
    base: float = 120.0  # mean grey level
    contrast: float = 1.0  # multiplies the texture's amplitudes
    scale: float = 1.0  # multiplies the texture's feature sizes (1: sizes as documented at 2 cm)
    angle_deg: float = 0.0  # grain / ripple / mowing direction
    period: float = 16.0  # sand ripples: px; grass: mowing stripes' width (0: none)
    stripes: float = 0.0  # grass: mowing stripes' amplitude (grey levels)
    paint: Tuple[Paint, ...] = ()
    roads: Tuple[Road, ...] = ()

    def __post_init__(self):
        if self.kind not in GROUNDS:
            raise ValueError(f"unknown ground '{self.kind}'; choose one of {', '.join(GROUNDS)}")

    def rows(self, lo: int, hi: int, width: int) -> np.ndarray:
        """Rows lo..hi of this ground (see :func:`ground_rows`): what :mod:`synthetic` renders on."""
        return ground_rows(self, lo, hi, width)


# ----------------------------------------------------------------------------------- textures

def _grass(g: Ground, rows, cols) -> np.ndarray:
    s, c, sd = g.scale, g.contrast, g.seed
    fine = pixel_noise(rows, cols, sub_seed(sd, 1))
    grain = value_noise(rows, cols, 1.7 * s, sub_seed(sd, 2))
    b1 = oriented_noise(rows, cols, g.angle_deg, 5.5 * s, 1.3 * s, sub_seed(sd, 3))
    b2 = oriented_noise(rows, cols, g.angle_deg + 65.0, 4.5 * s, 1.3 * s, sub_seed(sd, 4))
    mix = smoothstep(value_noise(rows, cols, 28.0 * s, sub_seed(sd, 5)) * 2.5 + 0.5)
    blades = b1 * mix + b2 * (1 - mix)
    clump = value_noise(rows, cols, 11.0 * s, sub_seed(sd, 6)) + 0.6 * value_noise(rows, cols, 23.0 * s, sub_seed(sd, 7))
    tuft = smoothstep((clump - 0.05) / 0.25)  # dense dark tufts
    dry = smoothstep((-clump - 0.12) / 0.2)  # dry, light tufts
    bare = value_noise(rows, cols, 34.0 * s, sub_seed(sd, 8)) + 0.45 * value_noise(rows, cols, 15.0 * s, sub_seed(sd, 9))
    bare = smoothstep((bare - 0.25) / 0.07)
    slow = 16.0 * value_noise(rows, cols, 170.0, sub_seed(sd, 10)) + 14.0 * value_noise(rows, cols, 640.0, sub_seed(sd, 11))
    grass = g.base + c * (30.0 * fine + 34.0 * grain + 55.0 * blades - 40.0 * tuft + 26.0 * dry + 52.0 * clump)
    # blades cast tiny shadows: a few very dark pixels
    grass = grass - c * 30.0 * (fine < -0.42)
    if g.stripes and g.period:
        a = math.radians(g.angle_deg + 90.0)
        x = cols.astype(np.float64)[None, :] + 0.5
        y = rows.astype(np.float64)[:, None] + 0.5
        ph = (x * math.cos(a) + y * math.sin(a)) / g.period
        grass = grass + F32(g.stripes) * np.tanh(3.0 * np.sin(np.pi * ph)).astype(F32)
    soil = g.base + 38.0 + c * (34.0 * pixel_noise(rows, cols, sub_seed(sd, 12)) + 34.0 * value_noise(rows, cols, 2.6 * s, sub_seed(sd, 13))
                                + 36.0 * value_noise(rows, cols, 6.0 * s, sub_seed(sd, 14)) - 26.0 * (grain < -0.3))
    return grass * (1 - bare) + soil * bare + slow


def _gravel(g: Ground, rows, cols) -> np.ndarray:
    s, c, sd = g.scale, g.contrast, g.seed
    lx, ly = math.cos(math.radians(g.angle_deg)), math.sin(math.radians(g.angle_deg))  # towards the sun
    cell = 4.6 * s  # stones of 2-8 px
    d1, d2, ident, dx, dy = cells(rows, cols, cell, sub_seed(sd, 1))
    tone = ident - 0.5
    tone = tone + 0.35 * np.sign(tone) * (np.abs(tone) > 0.42)  # some white quartz, some dark slate
    out = g.base + c * (60.0 * tone + 26.0 * (dx * lx + dy * ly) / cell)
    out = out - c * 48.0 * np.clip(1.0 - (d2 - d1) / 1.1, 0.0, 1.0)  # dark gaps between stones, sharp
    # larger stones (10-20 px), one in some cells
    big = 15.0 * s
    e1, _, bid, bdx, bdy = cells(rows, cols, big, sub_seed(sd, 2))
    radius = big * (0.28 + 0.22 * lattice_uniform(np.floor(bid * 65536.0).astype(np.int64), 0, sub_seed(sd, 3)))
    inside = np.clip(radius - e1 + 0.5, 0.0, 1.0) * (bid < 0.3)
    stone = g.base + c * (110.0 * (lattice_uniform(np.floor(bid * 65536.0).astype(np.int64), 1, sub_seed(sd, 4)) - 0.5)
                          + 40.0 * (bdx * lx + bdy * ly) / radius - 45.0 * np.clip((e1 - radius + 1.5) / 1.5, 0, 1))
    stone = stone + c * 14.0 * value_noise(rows, cols, 2.0 * s, sub_seed(sd, 5))
    out = out * (1 - inside) + stone * inside
    out = out + c * (14.0 * pixel_noise(rows, cols, sub_seed(sd, 6)) + 45.0 * value_noise(rows, cols, 22.0 * s, sub_seed(sd, 7)))
    return out + 16.0 * value_noise(rows, cols, 220.0, sub_seed(sd, 8)) + 10.0 * value_noise(rows, cols, 700.0, sub_seed(sd, 9))


def _sand(g: Ground, rows, cols) -> np.ndarray:
    s, c, sd, p = g.scale, g.contrast, g.seed, g.period
    a = math.radians(g.angle_deg)
    x = cols.astype(np.float64)[None, :] + 0.5
    y = rows.astype(np.float64)[:, None] + 0.5
    warp = 1.1 * value_noise(rows, cols, 3.2 * p, sub_seed(sd, 1)) + 3.0 * value_noise(rows, cols, 13.0 * p, sub_seed(sd, 2))
    ph = 2 * np.pi * ((x * math.cos(a) + y * math.sin(a)) / p + warp)
    ripple = (np.sin(ph) + 0.38 * np.sin(2 * ph + 0.7)).astype(F32)  # asymmetric: gentle stoss, steep lee
    strength = 0.55 + 0.9 * (value_noise(rows, cols, 6.0 * p, sub_seed(sd, 3)) + 0.5)
    out = g.base + c * (24.0 * ripple * strength)
    out = out + c * (30.0 * pixel_noise(rows, cols, sub_seed(sd, 4)) + 20.0 * value_noise(rows, cols, 1.8 * s, sub_seed(sd, 5)))
    out = out + c * 30.0 * value_noise(rows, cols, 24.0 * s, sub_seed(sd, 6))
    # shell fragments and pebbles: a few bright or dark dots of 2-4 px
    d1, _, ident, _, _ = cells(rows, cols, 9.0 * s, sub_seed(sd, 7))
    dot = np.clip(1.6 * s - d1 + 0.5, 0.0, 1.0) * (ident < 0.08)
    out = out + dot * np.where(ident < 0.05, 60.0, -70.0).astype(F32)
    damp = smoothstep((value_noise(rows, cols, 90.0, sub_seed(sd, 8)) - 0.15) / 0.2)
    return out - 30.0 * damp + 14.0 * value_noise(rows, cols, 400.0, sub_seed(sd, 9))


def _asphalt(g: Ground, rows, cols) -> np.ndarray:
    s, c, sd = g.scale, g.contrast, g.seed
    fine = pixel_noise(rows, cols, sub_seed(sd, 1))
    chips = pixel_noise(rows, cols, sub_seed(sd, 2))
    out = g.base + c * (38.0 * fine + 30.0 * value_noise(rows, cols, 1.6 * s, sub_seed(sd, 3)))
    out = out + c * (60.0 * (chips > 0.485) - 40.0 * (chips < -0.48))  # bright chips, pits
    out = out + c * (22.0 * value_noise(rows, cols, 7.0 * s, sub_seed(sd, 4)) + 30.0 * value_noise(rows, cols, 24.0 * s, sub_seed(sd, 5)))
    stain = smoothstep((value_noise(rows, cols, 40.0, sub_seed(sd, 6)) - 0.28) / 0.12)
    worn = smoothstep((value_noise(rows, cols, 60.0, sub_seed(sd, 7)) - 0.25) / 0.12)  # ravelled: lighter, rougher
    out = out - 28.0 * stain + worn * (22.0 + c * 30.0 * value_noise(rows, cols, 3.0 * s, sub_seed(sd, 8)))
    return out + 14.0 * value_noise(rows, cols, 300.0, sub_seed(sd, 9))


COLUMN_CHUNK = 2048
TEXTURES = {"grass": _grass, "gravel": _gravel, "sand": _sand, "asphalt": _asphalt}
SURFACE_BASE = {"grass": 105.0, "gravel": 135.0, "sand": 160.0, "asphalt": 88.0}


def ground_rows(g: Ground, lo: int, hi: int, width: int) -> np.ndarray:
    """Rows lo..hi of the ground (no targets, no shadows, no optics), float64 (rows, width)."""
    if g.kind == "plain":
        return plain_ground(np.arange(lo, hi), np.arange(width), g.seed)
    rows, cols = np.arange(lo, hi), np.arange(width)
    out = np.empty((hi - lo, width))
    for c0 in range(0, width, COLUMN_CHUNK):  # bounded temporaries on wide rasters; values do not depend on the chunk
        out[:, c0:c0 + COLUMN_CHUNK] = TEXTURES[g.kind](g, rows, cols[c0:c0 + COLUMN_CHUNK])
    for k, road in enumerate(g.roads):
        _road(out, g, road, k, lo, hi, width)
    _paint(out, g, g.paint, lo, hi, width)
    return out


def _road(out, g: Ground, road: Road, k: int, lo: int, hi: int, width: int) -> None:
    (x0, y0, x1, y1), half = (road.x0, road.y0, road.x1, road.y1), road.width / 2 + 6
    ylo, yhi = min(y0, y1) - half, max(y0, y1) + half
    r0, r1 = max(lo, int(math.floor(ylo))), min(hi, int(math.ceil(yhi)) + 1)
    if r0 >= r1:
        return
    rows, cols = np.arange(r0, r1), np.arange(width)
    xx = cols[None, :] + 0.5
    yy = rows[:, None] + 0.5
    ragged = 2.5 * value_noise(rows, cols, 9.0, sub_seed(g.seed, 100 + k))
    cov = np.clip(road.width / 2 + ragged - segment_distance(xx, yy, x0, y0, x1, y1) + 0.5, 0.0, 1.0)
    if not cov.any():
        return
    surf = Ground(road.surface, sub_seed(g.seed, 200 + k), SURFACE_BASE[road.surface], g.contrast, g.scale, g.angle_deg)
    for c0 in range(0, width, COLUMN_CHUNK):
        c1 = min(width, c0 + COLUMN_CHUNK)
        cc = cov[:, c0:c1]
        if not cc.any():
            continue
        tex = TEXTURES[road.surface](surf, rows, cols[c0:c1])
        sub = out[r0 - lo:r1 - lo, c0:c1]
        sub[:] = sub * (1 - cc) + tex * cc




def _paint(out, g: Ground, items: Sequence[Paint], lo: int, hi: int, width: int) -> None:
    for p in items:
        win = clip_rows(p.bbox(), lo, hi, width)
        if win is None:
            continue
        r0, r1, c0, c1 = win
        rows, cols = np.arange(r0, r1), np.arange(c0, c1)
        cov = p.coverage(cols[None, :] + 0.5, rows[:, None] + 0.5)
        sub = out[r0 - lo:r1 - lo, c0:c1]
        if p.mode == "add":
            sub += cov * p.value
            continue
        if p.wear:  # about ``wear`` of the paint is gone, in flakes of 3-15 px
            flakes = value_noise(rows, cols, 3.0, sub_seed(g.seed, 300)) + 0.5 * value_noise(rows, cols, 14.0, sub_seed(g.seed, 301))
            cov = cov * (1.0 - smoothstep((flakes - (0.33 - p.wear)) / 0.08)) * 0.92
        sub[:] = sub + cov * (p.value + 0.3 * (sub - g.base) - sub)


# --------------------------------------------------------------------------------- ground maker

def make_ground(kind: str, width: int, height: int, seed: int = 0, gsd: float = 0.02, roads: Optional[bool] = None,
                **overrides) -> Ground:
    """A ground of ``kind`` for a ``width`` x ``height`` raster at ``gsd`` m/px, its look (grey level,
    contrast, grain size and direction, ripple period, markings, cracks, patches, roads) drawn from
    ``seed``. ``roads`` None: grass and gravel get a road or a track half the time."""
    if kind == "plain":
        return Ground("plain", seed)
    if kind not in TEXTURES:
        raise ValueError(f"unknown ground '{kind}'; choose one of {', '.join(GROUNDS)}")
    rng = np.random.default_rng((int(seed), zlib.crc32(kind.encode())))
    px_m = 1.0 / gsd
    sc = 0.02 / gsd  # texture feature sizes are given at 2 cm
    args = dict(kind=kind, seed=int(seed), contrast=float(rng.uniform(0.85, 1.2)), scale=float(sc * rng.uniform(0.8, 1.25)),
                angle_deg=float(rng.uniform(0, 180)))
    paint: List[Paint] = []
    road_list: List[Road] = []
    if kind == "grass":
        args.update(base=float(rng.uniform(92, 125)), period=float(rng.uniform(0.5, 1.0) * px_m),
                    stripes=float(rng.uniform(5, 12) if rng.random() < 0.5 else 0.0))
    elif kind == "gravel":
        args.update(base=float(rng.uniform(115, 150)))
    elif kind == "sand":
        args.update(base=float(rng.uniform(145, 175)), period=float(rng.uniform(8, 30) * sc))
    else:
        args.update(base=float(rng.uniform(70, 100)))
        paint = _asphalt_paint(width, height, rng, px_m)
    if kind in ("grass", "gravel") and (roads if roads is not None else rng.random() < 0.5):
        road_list, road_paint = _roads(width, height, rng, px_m, "asphalt" if kind == "grass" else rng.choice(["asphalt", "sand"]))
        paint += road_paint
    args.update(overrides)
    return Ground(paint=tuple(paint), roads=tuple(road_list), **args)


def resolve_ground(ground: Union[None, str, Ground], width: int, height: int, seed: int) -> Ground:
    if ground is None:
        return Ground("plain", seed)
    if isinstance(ground, Ground):
        return ground
    return make_ground(str(ground), width, height, seed)


def _crossing_line(width, height, rng):
    """A straight line across the raster: a point near the middle and a direction."""
    cx, cy = rng.uniform(0.2, 0.8) * width, rng.uniform(0.2, 0.8) * height
    return cx, cy, float(rng.uniform(0, np.pi))


def _clip_line(cx, cy, a, width, height, extra=50.0):
    """The two ends of the line through (cx, cy) along a, a little beyond the raster."""
    half = math.hypot(width, height) + extra
    return (cx - half * math.cos(a), cy - half * math.sin(a)), (cx + half * math.cos(a), cy + half * math.sin(a))


def _roads(width, height, rng, px_m, surface):
    cx, cy, a = _crossing_line(width, height, rng)
    w = float(rng.uniform(3.0, 7.0) * px_m) if surface == "asphalt" else float(rng.uniform(2.5, 4.0) * px_m)
    p0, p1 = _clip_line(cx, cy, a, width, height)
    paint: List[Paint] = []
    if surface == "asphalt":
        lw = 0.12 * px_m
        n = (-math.sin(a), math.cos(a))
        for side in (-1, 1):
            off = side * (w / 2 - 0.35 * px_m)
            paint += _line_pieces((p0[0] + off * n[0], p0[1] + off * n[1]), (p1[0] + off * n[0], p1[1] + off * n[1]),
                                  lw, 215.0, wear=0.15, label="edge line")
        paint += _dashes(p0, p1, lw, 3.0 * px_m, 6.0 * px_m, rng)
    return [Road(p0[0], p0[1], p1[0], p1[1], w, str(surface))], paint


def _dashes(p0, p1, lw, dash, gap, rng) -> List[Paint]:
    length = math.hypot(p1[0] - p0[0], p1[1] - p0[1])
    t = ((p1[0] - p0[0]) / length, (p1[1] - p0[1]) / length)
    out, s = [], float(rng.uniform(0, dash + gap))
    while s < length:
        e = min(length, s + dash)
        out += _line_pieces((p0[0] + s * t[0], p0[1] + s * t[1]), (p0[0] + e * t[0], p0[1] + e * t[1]), lw, 215.0,
                            wear=0.2, label="dash")
        s += dash + gap
    return out


def _arrow(cx, cy, a, px_m, value=215.0) -> List[Paint]:
    """A straight-ahead arrow 5 m long: shaft 0.15 m wide, head 0.6 m wide and 1.2 m long."""
    t, n = (math.cos(a), math.sin(a)), (-math.sin(a), math.cos(a))
    half, hl, hw = 2.5 * px_m, 1.2 * px_m, 0.3 * px_m
    tail = (cx - half * t[0], cy - half * t[1])
    neck = (cx + (half - hl) * t[0], cy + (half - hl) * t[1])
    tip = (cx + half * t[0], cy + half * t[1])
    head = (tip, (neck[0] + hw * n[0], neck[1] + hw * n[1]), (neck[0] - hw * n[0], neck[1] - hw * n[1]))
    return _line_pieces(tail, neck, 0.15 * px_m, value, wear=0.2, label="arrow") + [Paint("polygon", head, value, wear=0.2, label="arrow")]


def _asphalt_paint(width, height, rng, px_m) -> List[Paint]:
    """Markings, cracks and patches of a paved area (a car park, a road junction, a yard)."""
    area = width * height / 4096.0 ** 2
    out: List[Paint] = []
    # patches (repairs) and cracks first: paint goes over them
    for _ in range(int(rng.poisson(6 * area)) + 1):
        cx, cy = rng.uniform(0, width), rng.uniform(0, height)
        out.append(Paint("polygon", _rect(cx, cy, rng.uniform(0.8, 5) * px_m, rng.uniform(0.6, 3) * px_m, rng.uniform(0, np.pi)),
                         float(rng.choice([-1, 1]) * rng.uniform(12, 28)), "add", label="patch"))
    for _ in range(int(rng.poisson(30 * area)) + 1):
        x, y, a = rng.uniform(0, width), rng.uniform(0, height), rng.uniform(0, 2 * np.pi)
        w, v = float(rng.uniform(0.8, 2.2)), float(-rng.uniform(30, 50))
        for _ in range(int(rng.integers(10, 60))):
            a += rng.normal(0, 0.45)
            step = rng.uniform(3, 9)
            nx_, ny_ = x + step * math.cos(a), y + step * math.sin(a)
            out.append(Paint("line", ((x, y), (nx_, ny_)), v, "add", width=w, label="crack"))
            x, y = nx_, ny_
    lw = 0.12 * px_m
    # lanes: two or three parallel lines across the area (solid edges, a dashed centre)
    cx, cy, a = _crossing_line(width, height, rng)
    n = (-math.sin(a), math.cos(a))
    lane = rng.uniform(3.0, 3.6) * px_m
    for k, style in enumerate(("solid", "dashed", "solid")):
        off = (k - 1) * lane
        p0, p1 = _clip_line(cx + off * n[0], cy + off * n[1], a, width, height)
        if style == "solid":
            out += _line_pieces(p0, p1, lw * rng.uniform(1.0, 1.4), 215.0, wear=0.15, label="lane line")
        else:
            out += _dashes(p0, p1, lw, 3.0 * px_m, rng.uniform(3.0, 6.0) * px_m, rng)
    # a zebra crossing: stripes 0.5 m wide (the targets' size) along the lanes, 0.5 m apart across the road, 3 m long
    along = rng.uniform(-0.3, 0.3) * min(width, height)
    zx, zy = cx + along * math.cos(a), cy + along * math.sin(a)
    sw = rng.uniform(0.45, 0.55) * px_m
    for k in range(-int(lane // (2 * sw)), int(lane // (2 * sw)) + 1):
        qx, qy = zx + k * 2 * sw * n[0], zy + k * 2 * sw * n[1]
        out.append(Paint("polygon", _rect(qx, qy, 3.0 * px_m, sw, a), 220.0, wear=0.12, label="zebra"))
    # arrows in the lanes
    for _ in range(int(rng.integers(1, 4))):
        s = rng.uniform(-0.45, 0.45) * max(width, height)
        side = rng.choice([-0.5, 0.5]) * lane
        out += _arrow(cx + s * math.cos(a) + side * n[0], cy + s * math.sin(a) + side * n[1], a + (np.pi if side < 0 else 0), px_m)
    # parking bays: a row of lines 5 m long, 2.5 m apart, with L corners and a few painted squares
    for _ in range(int(rng.integers(1, 3))):
        bx, by, b = rng.uniform(0.1, 0.9) * width, rng.uniform(0.1, 0.9) * height, rng.uniform(0, np.pi)
        t, m = (math.cos(b), math.sin(b)), (-math.sin(b), math.cos(b))
        for k in range(int(rng.integers(4, 10))):
            ox, oy = bx + k * 2.5 * px_m * t[0], by + k * 2.5 * px_m * t[1]
            end = (ox + 5 * px_m * m[0], oy + 5 * px_m * m[1])
            out += _line_pieces((ox, oy), end, lw, 215.0, wear=0.2, label="bay line")
            if rng.random() < 0.5:  # an L corner at the far end
                out += _line_pieces(end, (end[0] + 0.6 * px_m * t[0], end[1] + 0.6 * px_m * t[1]), lw * 1.5, 215.0, label="L corner")
    for _ in range(int(rng.poisson(4 * area)) + 1):  # painted squares and give-way triangles at the targets' size
        qx, qy, q = rng.uniform(0, width), rng.uniform(0, height), rng.uniform(0, np.pi)
        side = rng.uniform(0.4, 0.8) * px_m
        if rng.random() < 0.5:
            out.append(Paint("polygon", _rect(qx, qy, side, side, q), 220.0, wear=0.2, label="square"))
        else:
            pts = tuple((qx + side * math.cos(q + k * 2 * np.pi / 3), qy + side * math.sin(q + k * 2 * np.pi / 3)) for k in range(3))
            out.append(Paint("polygon", pts, 220.0, wear=0.2, label="triangle"))
    return out
