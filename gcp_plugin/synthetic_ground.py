"""Ordinary ground for the synthetic orthophotos, and the scenes made on it.

* Ground textures at the targets' own scale (``grass``, ``gravel``, ``sand``, ``asphalt``), with
  grain of a few grey levels at 1-4 px and structures of 10-40 px, painted markings, cracks,
  patches and roads (:class:`Ground`, :func:`make_ground`, :func:`ground_rows`).
* Cast shadows with soft edges (a pole, a person, a tree, a wall: :class:`Shadow`).
* Targets laid out as in the field, look-alike distractors, shadow edges across chosen targets,
  and the truth of every target (:func:`scene_preset`, :class:`GroundScene`, :class:`TargetTruth`).
* Templates as users make them: cut from the raster around a target with a margin of ground and
  an offset (:func:`cut_template`, :func:`random_cut`), or clean on a flat grey margin
  (:func:`clean_template`).

Everything is evaluated from global pixel coordinates (hashed lattice noise, analytic shapes with
their own bounding boxes), never from a random generator advanced strip by strip, so a row has the
same value whichever strip renders it, and a 32768² raster renders strip by strip in bounded memory
(:func:`synthetic.render_orthophoto` does the strips; ``ground=`` and ``shadows=`` take these).
Pixel coordinates follow the engine: (0, 0) is the top-left corner of the top-left pixel, pixel
centres are at +0.5.
"""

import math
import zlib
from dataclasses import dataclass, replace
from typing import Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from .synthetic import Shape, draw_shapes, plain_ground, render_array, render_orthophoto

GROUNDS = ("plain", "grass", "gravel", "sand", "asphalt")
F32 = np.float32

# ----------------------------------------------------------------------------------- hashed noise

_K1, _K2 = np.uint32(0x9E3779B1), np.uint32(0x85EBCA77)
_K3, _K4 = np.uint32(0x7FEB352D), np.uint32(0x846CA68B)


def _seed32(seed: int) -> np.uint32:
    return np.uint32((int(seed) * 0x27D4EB2F + 0x165667B1) & 0xFFFFFFFF)


def _sub(seed: int, layer: int) -> int:
    """An independent seed for one layer of a texture."""
    return (int(seed) * 1000003 + layer * 7919 + 17) & 0x7FFFFFFF


def _rand(ix, iy, seed: int) -> np.ndarray:
    """Uniform values in [0, 1) hashed from integer lattice coordinates (broadcast), float32."""
    h = np.asarray(ix).astype(np.uint32) * _K1
    h = h ^ (np.asarray(iy).astype(np.uint32) * _K2)
    h = h + _seed32(seed)
    h ^= h >> np.uint32(16)
    h *= _K3
    h ^= h >> np.uint32(15)
    h *= _K4
    h ^= h >> np.uint32(16)
    return (h >> np.uint32(8)).astype(F32) * F32(1.0 / 16777216.0)


def pixel_noise(rows: np.ndarray, cols: np.ndarray, seed: int) -> np.ndarray:
    """White noise in -0.5..0.5, one value per pixel of rows x cols (global indexes)."""
    return _rand(cols[None, :], rows[:, None], seed) - F32(0.5)


def _axis(idx: np.ndarray, cell: float):
    g = (idx.astype(np.float64) + 0.5) / cell
    i = np.floor(g)
    f = (g - i).astype(F32)
    return i.astype(np.int64), f * f * (F32(3.0) - F32(2.0) * f)


def value_noise(rows: np.ndarray, cols: np.ndarray, cell: float, seed: int) -> np.ndarray:
    """Smooth lattice noise in -0.5..0.5 with features of about ``cell`` px at the pixel centres of
    rows x cols (global indexes). Separable: the lattice is hashed once, then interpolated."""
    iy, fy = _axis(rows, cell)
    ix, fx = _axis(cols, cell)
    y0, x0 = int(iy.min()), int(ix.min())
    lat = _rand(np.arange(x0, int(ix.max()) + 2)[None, :], np.arange(y0, int(iy.max()) + 2)[:, None], seed)
    jx = ix - x0
    a = lat[:, jx] * (F32(1.0) - fx) + lat[:, jx + 1] * fx
    jy = iy - y0
    return a[jy] * (F32(1.0) - fy)[:, None] + a[jy + 1] * fy[:, None] - F32(0.5)


def _noise_at(u: np.ndarray, v: np.ndarray, seed: int) -> np.ndarray:
    """Value noise in -0.5..0.5 at arbitrary lattice coordinates (u, v), float64 arrays of one shape.
    The lattice over their range is hashed once, the four corners gathered from it."""
    iu, iv = np.floor(u), np.floor(v)
    fu, fv = (u - iu).astype(F32), (v - iv).astype(F32)
    fu, fv = fu * fu * (3 - 2 * fu), fv * fv * (3 - 2 * fv)
    u0, v0 = int(iu.min()), int(iv.min())
    nu, nv = int(iu.max()) - u0 + 2, int(iv.max()) - v0 + 2
    lat = _rand(np.arange(u0, u0 + nu)[None, :], np.arange(v0, v0 + nv)[:, None], seed).ravel()
    k = (iv - v0).astype(np.int32) * np.int32(nu) + (iu - u0).astype(np.int32)
    a, b = np.take(lat, k), np.take(lat, k + 1)
    c, d = np.take(lat, k + nu), np.take(lat, k + (nu + 1))
    return (a + (b - a) * fu) * (1 - fv) + (c + (d - c) * fu) * fv - F32(0.5)


def oriented_noise(rows, cols, angle_deg: float, along: float, across: float, seed: int) -> np.ndarray:
    """Streaky noise (grass blades, brush marks): features ``along`` px long, ``across`` px wide."""
    a = math.radians(angle_deg)
    x = cols.astype(np.float64)[None, :] + 0.5
    y = rows.astype(np.float64)[:, None] + 0.5
    u = x * (math.cos(a) / along) + y * (math.sin(a) / along)
    v = x * (-math.sin(a) / across) + y * (math.cos(a) / across)
    return _noise_at(u, v, seed)


def cells(rows: np.ndarray, cols: np.ndarray, cell: float, seed: int):
    """Worley (cellular) noise: one jittered feature point per lattice cell of ``cell`` px.

    Returns (d1, d2, ident, dx, dy): distances to the nearest and second nearest feature points,
    a uniform value in [0, 1) naming the nearest one, and the offset of the pixel from it.
    """
    iy, _ = _axis(rows, cell)
    ix, _ = _axis(cols, cell)
    y0, x0 = int(iy.min()) - 1, int(ix.min()) - 1
    ly = np.arange(y0, int(iy.max()) + 2)[:, None]
    lx = np.arange(x0, int(ix.max()) + 2)[None, :]
    # global coordinates: nothing may depend on where the block starts
    px = ((lx + _rand(lx, ly, _sub(seed, 1)).astype(np.float64)) * cell).astype(F32).ravel()
    py = ((ly + _rand(lx, ly, _sub(seed, 2)).astype(np.float64)) * cell).astype(F32).ravel()
    ident = _rand(lx, ly, _sub(seed, 3)).ravel()
    nx = lx.shape[1]
    xs = (cols.astype(np.float64) + 0.5).astype(F32)[None, :]
    ys = (rows.astype(np.float64) + 0.5).astype(F32)[:, None]
    base = (iy - y0).astype(np.int32)[:, None] * np.int32(nx) + (ix - x0).astype(np.int32)[None, :]
    d1 = np.full(base.shape, np.inf, dtype=F32)
    d2 = d1.copy()
    best = base.copy()
    for dj in (-1, 0, 1):
        for di in (-1, 0, 1):
            k = base + np.int32(dj * nx + di)
            dx = xs - np.take(px, k)
            dy = ys - np.take(py, k)
            d = dx * dx + dy * dy
            closer = d < d1
            np.minimum(d2, np.maximum(d1, d), out=d2)
            np.minimum(d1, d, out=d1)
            np.copyto(best, k, where=closer)
    return np.sqrt(d1), np.sqrt(d2), np.take(ident, best), xs - np.take(px, best), ys - np.take(py, best)


def _smoothstep(x):
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3 - 2 * x)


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
            return np.clip(self.width / 2 - _seg_dist(xx, yy, ax, ay, bx, by) + 0.5, 0.0, 1.0)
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


def _seg_dist(xx, yy, ax, ay, bx, by):
    ex, ey = bx - ax, by - ay
    wx, wy = xx - ax, yy - ay
    ll = ex * ex + ey * ey
    t = np.clip((wx * ex + wy * ey) / ll, 0.0, 1.0) if ll > 0 else 0.0
    dx, dy = wx - t * ex, wy - t * ey
    return np.sqrt(dx * dx + dy * dy)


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
    fine = pixel_noise(rows, cols, _sub(sd, 1))
    grain = value_noise(rows, cols, 1.7 * s, _sub(sd, 2))
    b1 = oriented_noise(rows, cols, g.angle_deg, 5.5 * s, 1.3 * s, _sub(sd, 3))
    b2 = oriented_noise(rows, cols, g.angle_deg + 65.0, 4.5 * s, 1.3 * s, _sub(sd, 4))
    mix = _smoothstep(value_noise(rows, cols, 28.0 * s, _sub(sd, 5)) * 2.5 + 0.5)
    blades = b1 * mix + b2 * (1 - mix)
    clump = value_noise(rows, cols, 11.0 * s, _sub(sd, 6)) + 0.6 * value_noise(rows, cols, 23.0 * s, _sub(sd, 7))
    tuft = _smoothstep((clump - 0.05) / 0.25)  # dense dark tufts
    dry = _smoothstep((-clump - 0.12) / 0.2)  # dry, light tufts
    bare = value_noise(rows, cols, 34.0 * s, _sub(sd, 8)) + 0.45 * value_noise(rows, cols, 15.0 * s, _sub(sd, 9))
    bare = _smoothstep((bare - 0.25) / 0.07)
    slow = 16.0 * value_noise(rows, cols, 170.0, _sub(sd, 10)) + 14.0 * value_noise(rows, cols, 640.0, _sub(sd, 11))
    grass = g.base + c * (30.0 * fine + 34.0 * grain + 55.0 * blades - 40.0 * tuft + 26.0 * dry + 52.0 * clump)
    # blades cast tiny shadows: a few very dark pixels
    grass = grass - c * 30.0 * (fine < -0.42)
    if g.stripes and g.period:
        a = math.radians(g.angle_deg + 90.0)
        x = cols.astype(np.float64)[None, :] + 0.5
        y = rows.astype(np.float64)[:, None] + 0.5
        ph = (x * math.cos(a) + y * math.sin(a)) / g.period
        grass = grass + F32(g.stripes) * np.tanh(3.0 * np.sin(np.pi * ph)).astype(F32)
    soil = g.base + 38.0 + c * (34.0 * pixel_noise(rows, cols, _sub(sd, 12)) + 34.0 * value_noise(rows, cols, 2.6 * s, _sub(sd, 13))
                                + 36.0 * value_noise(rows, cols, 6.0 * s, _sub(sd, 14)) - 26.0 * (grain < -0.3))
    return grass * (1 - bare) + soil * bare + slow


def _gravel(g: Ground, rows, cols) -> np.ndarray:
    s, c, sd = g.scale, g.contrast, g.seed
    lx, ly = math.cos(math.radians(g.angle_deg)), math.sin(math.radians(g.angle_deg))  # towards the sun
    cell = 4.6 * s  # stones of 2-8 px
    d1, d2, ident, dx, dy = cells(rows, cols, cell, _sub(sd, 1))
    tone = ident - 0.5
    tone = tone + 0.35 * np.sign(tone) * (np.abs(tone) > 0.42)  # some white quartz, some dark slate
    out = g.base + c * (60.0 * tone + 26.0 * (dx * lx + dy * ly) / cell)
    out = out - c * 48.0 * np.clip(1.0 - (d2 - d1) / 1.1, 0.0, 1.0)  # dark gaps between stones, sharp
    # larger stones (10-20 px), one in some cells
    big = 15.0 * s
    e1, _, bid, bdx, bdy = cells(rows, cols, big, _sub(sd, 2))
    radius = big * (0.28 + 0.22 * _rand(np.floor(bid * 65536.0).astype(np.int64), 0, _sub(sd, 3)))
    inside = np.clip(radius - e1 + 0.5, 0.0, 1.0) * (bid < 0.3)
    stone = g.base + c * (110.0 * (_rand(np.floor(bid * 65536.0).astype(np.int64), 1, _sub(sd, 4)) - 0.5)
                          + 40.0 * (bdx * lx + bdy * ly) / radius - 45.0 * np.clip((e1 - radius + 1.5) / 1.5, 0, 1))
    stone = stone + c * 14.0 * value_noise(rows, cols, 2.0 * s, _sub(sd, 5))
    out = out * (1 - inside) + stone * inside
    out = out + c * (14.0 * pixel_noise(rows, cols, _sub(sd, 6)) + 45.0 * value_noise(rows, cols, 22.0 * s, _sub(sd, 7)))
    return out + 16.0 * value_noise(rows, cols, 220.0, _sub(sd, 8)) + 10.0 * value_noise(rows, cols, 700.0, _sub(sd, 9))


def _sand(g: Ground, rows, cols) -> np.ndarray:
    s, c, sd, p = g.scale, g.contrast, g.seed, g.period
    a = math.radians(g.angle_deg)
    x = cols.astype(np.float64)[None, :] + 0.5
    y = rows.astype(np.float64)[:, None] + 0.5
    warp = 1.1 * value_noise(rows, cols, 3.2 * p, _sub(sd, 1)) + 3.0 * value_noise(rows, cols, 13.0 * p, _sub(sd, 2))
    ph = 2 * np.pi * ((x * math.cos(a) + y * math.sin(a)) / p + warp)
    ripple = (np.sin(ph) + 0.38 * np.sin(2 * ph + 0.7)).astype(F32)  # asymmetric: gentle stoss, steep lee
    strength = 0.55 + 0.9 * (value_noise(rows, cols, 6.0 * p, _sub(sd, 3)) + 0.5)
    out = g.base + c * (24.0 * ripple * strength)
    out = out + c * (30.0 * pixel_noise(rows, cols, _sub(sd, 4)) + 20.0 * value_noise(rows, cols, 1.8 * s, _sub(sd, 5)))
    out = out + c * 30.0 * value_noise(rows, cols, 24.0 * s, _sub(sd, 6))
    # shell fragments and pebbles: a few bright or dark dots of 2-4 px
    d1, _, ident, _, _ = cells(rows, cols, 9.0 * s, _sub(sd, 7))
    dot = np.clip(1.6 * s - d1 + 0.5, 0.0, 1.0) * (ident < 0.08)
    out = out + dot * np.where(ident < 0.05, 60.0, -70.0).astype(F32)
    damp = _smoothstep((value_noise(rows, cols, 90.0, _sub(sd, 8)) - 0.15) / 0.2)
    return out - 30.0 * damp + 14.0 * value_noise(rows, cols, 400.0, _sub(sd, 9))


def _asphalt(g: Ground, rows, cols) -> np.ndarray:
    s, c, sd = g.scale, g.contrast, g.seed
    fine = pixel_noise(rows, cols, _sub(sd, 1))
    chips = pixel_noise(rows, cols, _sub(sd, 2))
    out = g.base + c * (38.0 * fine + 30.0 * value_noise(rows, cols, 1.6 * s, _sub(sd, 3)))
    out = out + c * (60.0 * (chips > 0.485) - 40.0 * (chips < -0.48))  # bright chips, pits
    out = out + c * (22.0 * value_noise(rows, cols, 7.0 * s, _sub(sd, 4)) + 30.0 * value_noise(rows, cols, 24.0 * s, _sub(sd, 5)))
    stain = _smoothstep((value_noise(rows, cols, 40.0, _sub(sd, 6)) - 0.28) / 0.12)
    worn = _smoothstep((value_noise(rows, cols, 60.0, _sub(sd, 7)) - 0.25) / 0.12)  # ravelled: lighter, rougher
    out = out - 28.0 * stain + worn * (22.0 + c * 30.0 * value_noise(rows, cols, 3.0 * s, _sub(sd, 8)))
    return out + 14.0 * value_noise(rows, cols, 300.0, _sub(sd, 9))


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
    ragged = 2.5 * value_noise(rows, cols, 9.0, _sub(g.seed, 100 + k))
    cov = np.clip(road.width / 2 + ragged - _seg_dist(xx, yy, x0, y0, x1, y1) + 0.5, 0.0, 1.0)
    if not cov.any():
        return
    surf = Ground(road.surface, _sub(g.seed, 200 + k), SURFACE_BASE[road.surface], g.contrast, g.scale, g.angle_deg)
    for c0 in range(0, width, COLUMN_CHUNK):
        c1 = min(width, c0 + COLUMN_CHUNK)
        cc = cov[:, c0:c1]
        if not cc.any():
            continue
        tex = TEXTURES[road.surface](surf, rows, cols[c0:c1])
        sub = out[r0 - lo:r1 - lo, c0:c1]
        sub[:] = sub * (1 - cc) + tex * cc


def _clip(bbox, lo: int, hi: int, width: int) -> Optional[Tuple[int, int, int, int]]:
    """Rows and columns (r0, r1, c0, c1) of rows lo..hi of a raster ``width`` wide that a bounding box
    (x0, y0, x1, y1) touches, or None."""
    x0, y0, x1, y1 = bbox
    r0, r1 = max(lo, int(math.floor(y0))), min(hi, int(math.ceil(y1)) + 1)
    c0, c1 = max(0, int(math.floor(x0))), min(width, int(math.ceil(x1)) + 1)
    return None if r0 >= r1 or c0 >= c1 else (r0, r1, c0, c1)


def _paint(out, g: Ground, items: Sequence[Paint], lo: int, hi: int, width: int) -> None:
    for p in items:
        win = _clip(p.bbox(), lo, hi, width)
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
            flakes = value_noise(rows, cols, 3.0, _sub(g.seed, 300)) + 0.5 * value_noise(rows, cols, 14.0, _sub(g.seed, 301))
            cov = cov * (1.0 - _smoothstep((flakes - (0.33 - p.wear)) / 0.08)) * 0.92
        sub[:] = sub + cov * (p.value + 0.3 * (sub - g.base) - sub)


# ------------------------------------------------------------------------------------- shadows

@dataclass(frozen=True)
class Shadow:
    """A cast shadow: the union of ``parts`` darkened to ``factor`` with a soft edge.

    Parts: ("capsule", x0, y0, x1, y1, radius) (a pole, a leg, a body), ("polygon", ((x, y), ...))
    (a tree crown, a wall; any simple polygon). ``softness`` is the Gaussian sigma of the edge (px).
    Where shadows overlap the darker one wins (a shadow does not darken another).
    """

    parts: Tuple[tuple, ...]
    factor: float = 0.55
    softness: float = 1.5
    kind: str = "shadow"

    def bbox(self) -> Tuple[float, float, float, float]:
        xs, ys = [], []
        for p in self.parts:
            if p[0] == "capsule":
                r = p[5]
                xs += [p[1] - r, p[3] + r, p[1] + r, p[3] - r]
                ys += [p[2] - r, p[4] + r, p[2] + r, p[4] - r]
            else:
                xs += [q[0] for q in p[1]]
                ys += [q[1] for q in p[1]]
        pad = 6 * self.softness + 2
        return min(xs) - pad, min(ys) - pad, max(xs) + pad, max(ys) + pad

    def signed_distance(self, xx: np.ndarray, yy: np.ndarray) -> np.ndarray:
        """Distance (px) to the shadow's outline, negative inside."""
        out = None
        for p in self.parts:
            if p[0] == "capsule":
                d = _seg_dist(xx, yy, p[1], p[2], p[3], p[4]) - p[5]
            else:
                d = _polygon_sd(p[1], xx, yy)
            out = d if out is None else np.minimum(out, d)
        return out

    def coverage(self, xx, yy) -> np.ndarray:
        z = np.clip(1.702 * self.signed_distance(xx, yy) / self.softness, -50.0, 50.0)
        return 1.0 / (1.0 + np.exp(z))

    def shade(self, xx, yy) -> np.ndarray:
        return 1.0 - (1.0 - self.factor) * self.coverage(xx, yy)


def _polygon_sd(pts, xx, yy) -> np.ndarray:
    xx, yy = np.broadcast_arrays(xx, yy)
    d2 = np.full(xx.shape, np.inf)
    inside = np.zeros(xx.shape, dtype=bool)
    for i in range(len(pts)):
        (ax, ay), (bx, by) = pts[i - 1], pts[i]
        d2 = np.minimum(d2, _seg_dist(xx, yy, ax, ay, bx, by) ** 2)
        if ay != by:
            cross = ((ay > yy) != (by > yy)) & (xx < ax + (yy - ay) * (bx - ax) / (by - ay))
            inside ^= cross
    d = np.sqrt(d2)
    return np.where(inside, -d, d)


def shade_rows(r0: int, r1: int, width: int, shadows: Sequence[Shadow]) -> np.ndarray:
    """Brightness factors of rows r0..r1 under ``shadows`` (1 in the sun)."""
    out = np.ones((r1 - r0, width))
    for sh in shadows:
        win = _clip(sh.bbox(), r0, r1, width)
        if win is None:
            continue
        a, b, c0, c1 = win
        sub = out[a - r0:b - r0, c0:c1]
        np.minimum(sub, sh.shade(np.arange(c0, c1)[None, :] + 0.5, np.arange(a, b)[:, None] + 0.5), out=sub)
    return out


def shade_at(shadows: Sequence[Shadow], xx: np.ndarray, yy: np.ndarray) -> np.ndarray:
    """Brightness factors at points (any shapes that broadcast)."""
    xx, yy = np.broadcast_arrays(np.asarray(xx, dtype=np.float64), np.asarray(yy, dtype=np.float64))
    out = np.ones(xx.shape)
    for sh in shadows:
        out = np.minimum(out, sh.shade(xx, yy))
    return out


def pole_shadow(p: Tuple[float, float], direction_deg: float, width: float, length: float, along: float = 0.5,
                factor: float = 0.55, softness: float = 1.5) -> Shadow:
    """A pole's shadow: a band ``width`` px wide whose left edge (looking along ``direction_deg``,
    rows down) passes through ``p``; ``along`` (0..1) is where ``p`` lies along the band."""
    t = (math.cos(math.radians(direction_deg)), math.sin(math.radians(direction_deg)))
    n = (-t[1], t[0])
    r = width / 2
    cx, cy = p[0] + r * n[0], p[1] + r * n[1]
    a = (cx - along * length * t[0], cy - along * length * t[1])
    b = (cx + (1 - along) * length * t[0], cy + (1 - along) * length * t[1])
    return Shadow((("capsule", a[0], a[1], b[0], b[1], r),), factor, softness, "pole")


def person_shadow(p, direction_deg: float, scale: float = 1.0, along: float = 0.5, factor: float = 0.55,
                  softness: float = 1.5) -> Shadow:
    """A standing person's shadow (legs, body, head; about 0.45 x 1.8 m at 2 cm times ``scale``),
    the body's edge through ``p``."""
    t = (math.cos(math.radians(direction_deg)), math.sin(math.radians(direction_deg)))
    n = (-t[1], t[0])
    rb, length = 11.0 * scale, 58.0 * scale
    cx, cy = p[0] + rb * n[0], p[1] + rb * n[1]
    a = (cx - along * length * t[0], cy - along * length * t[1])
    b = (cx + (1 - along) * length * t[0], cy + (1 - along) * length * t[1])
    head = (b[0] + 14 * scale * t[0], b[1] + 14 * scale * t[1])
    legs = []
    for side in (-1, 1):
        o = side * 5.0 * scale
        f = (a[0] - 34 * scale * t[0] + o * n[0], a[1] - 34 * scale * t[1] + o * n[1])
        legs.append(("capsule", f[0], f[1], a[0] + o * n[0], a[1] + o * n[1], 3.5 * scale))
    parts = (("capsule", a[0], a[1], b[0], b[1], rb), ("capsule", head[0], head[1], head[0], head[1], 7.5 * scale), *legs)
    return Shadow(parts, factor, softness, "person")


def tree_shadow(p, inward_deg: float, radius: float, rng: np.random.Generator, factor: float = 0.55,
                softness: float = 1.5) -> Shadow:
    """A tree crown's shadow: a lobed outline of about ``radius`` px through ``p``, lying towards
    ``inward_deg`` from it."""
    d = (math.cos(math.radians(inward_deg)), math.sin(math.radians(inward_deg)))
    cx, cy = p[0] + radius * d[0], p[1] + radius * d[1]
    theta_p = math.atan2(p[1] - cy, p[0] - cx)
    k1, k2 = int(rng.integers(4, 8)), int(rng.integers(9, 15))
    f1, f2 = rng.uniform(0, 2 * np.pi, 2)
    a1, a2 = rng.uniform(0.08, 0.2), rng.uniform(0.03, 0.08)
    jit = rng.uniform(-0.03, 0.03, 48)
    th = theta_p + np.linspace(0, 2 * np.pi, 48, endpoint=False)
    r = 1 + a1 * np.sin(k1 * th + f1) + a2 * np.sin(k2 * th + f2) + jit
    r = radius * r / r[0]  # the outline passes through p
    pts = tuple((float(cx + ri * math.cos(t)), float(cy + ri * math.sin(t))) for ri, t in zip(r, th))
    return Shadow((("polygon", pts),), factor, softness, "tree")


def wall_shadow(p, direction_deg: float, depth: float, length: float, factor: float = 0.5, softness: float = 1.5) -> Shadow:
    """A wall's, a vehicle's or a building's shadow: a straight edge along ``direction_deg`` through
    ``p``, the shadow ``depth`` px deep on the left of it, ``length`` px long each way."""
    t = (math.cos(math.radians(direction_deg)), math.sin(math.radians(direction_deg)))
    n = (-t[1], t[0])
    pts = ((p[0] - length * t[0], p[1] - length * t[1]), (p[0] + length * t[0], p[1] + length * t[1]),
           (p[0] + length * t[0] + depth * n[0], p[1] + length * t[1] + depth * n[1]),
           (p[0] - length * t[0] + depth * n[0], p[1] - length * t[1] + depth * n[1]))
    return Shadow((("polygon", pts),), factor, softness, "wall")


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


# ------------------------------------------------------------------------------- scene presets

GROUND_DISTRACTORS = ("white_square", "dark_square", "disc", "edge", "l_corner", "stripes", "quadrant", "domino",
                      "dash", "bowtie", "manhole")
OTHER_TARGETS = ("checker", "cross", "cross_square", "ring")
SHADOW_EDGE_SPREAD = 0.2  # a target is shadow-crossed when the shade varies by this much over its footprint


@dataclass(frozen=True)
class TargetTruth:
    """What is true of one target of a preset scene."""

    index: int
    x: float
    y: float
    kind: str
    size_px: float  # the pattern's side (the checker without its plate)
    border_px: float  # the white plate around it, each side
    heading_deg: float  # the shape's angle (synthetic.Shape.angle_deg)
    shadowed: bool  # a shadow edge crosses the footprint (the shade varies by SHADOW_EDGE_SPREAD or more)
    in_shadow: bool  # the whole footprint is in shadow (no edge across it)
    shadow_kind: Optional[str]  # pole, person, tree or wall when shadowed
    shadow_spread: float  # max - min of the brightness factor over the footprint
    edge_distance_px: Optional[float]  # distance from the centre to the crossing shadow's outline

    @property
    def footprint_px(self) -> float:
        return self.size_px + 2 * self.border_px


@dataclass(frozen=True)
class GroundScene:
    """A preset scene: what to render and what is true of it."""

    name: str
    width: int
    height: int
    seed: int
    gsd: float
    ground: Ground
    targets: Tuple[Shape, ...]
    distractors: Tuple[Shape, ...]
    shadows: Tuple[Shadow, ...]
    truth: Tuple[TargetTruth, ...]
    size_band_px: Tuple[float, float]
    heading: str  # "north" (within 3 degrees) or "any"
    kind: str
    plate_ratio: float  # border / size of the targets
    render_kw: Tuple[Tuple[str, object], ...] = ()  # the scene's optics and camera: blur_sigma, noise_sigma, jpeg_quality

    @property
    def shapes(self) -> List[Shape]:
        return list(self.targets) + list(self.distractors)

    @property
    def centres(self) -> np.ndarray:
        return np.array([(t.x, t.y) for t in self.truth], dtype=np.float64).reshape(-1, 2)

    @property
    def shadowed(self) -> np.ndarray:
        return np.array([t.shadowed for t in self.truth], dtype=bool)

    @property
    def mid_size_px(self) -> float:
        return 0.5 * (self.size_band_px[0] + self.size_band_px[1])

    def truth_table(self) -> List[dict]:
        """The truth as plain dicts (for CSV / JSON), sizes also in metres."""
        from dataclasses import asdict

        return [{**asdict(t), "size_m": t.size_px * self.gsd, "footprint_m": t.footprint_px * self.gsd} for t in self.truth]

    def render(self, path: str, **kw) -> None:
        """Write the scene as a GeoTIFF (keywords as :func:`synthetic.render_orthophoto`)."""
        kw = {"pixel_size": (self.gsd, self.gsd), "seed": self.seed, **dict(self.render_kw), **kw}
        render_orthophoto(path, self.width, self.height, self.shapes, ground=self.ground, shadows=self.shadows, **kw)

    def render_array(self, **kw) -> np.ndarray:
        kw = {"seed": self.seed, **{k: v for k, v in self.render_kw if k != "jpeg_quality"}, **kw}
        return render_array(self.width, self.height, self.shapes, ground=self.ground, shadows=self.shadows, **kw)


PRESETS: Dict[str, dict] = {}
for _g in ("grass", "gravel", "sand", "asphalt"):
    for _h in ("north", "any"):
        PRESETS[f"{_g}-{_h}"] = dict(ground=_g, heading=_h)
PRESETS["grass-any-small"] = dict(ground="grass", heading="any", small=True)
PRESETS["gravel-north-small"] = dict(ground="gravel", heading="north", small=True)
PRESETS["sand-any-wide"] = dict(ground="sand", heading="any", wide=True)
PRESETS["grass-any-shadow"] = dict(ground="grass", heading="any", shadow_fraction=0.5)
PRESETS["asphalt-north-shadow"] = dict(ground="asphalt", heading="north", shadow_fraction=0.5)

SIZE_BAND_M = (0.55, 0.70)  # the checker's side (without its plate), metres
SMALL_BAND_M = (0.24, 0.40)  # 12-20 px at 2 cm
WIDE_BAND_M = (0.24, 0.80)  # 12-40 px at 2 cm: a survey mixing target sizes


def _parse(name: str) -> dict:
    if name in PRESETS:
        return dict(PRESETS[name])
    parts = name.split("-")
    if len(parts) < 2 or parts[0] not in TEXTURES or parts[1] not in ("north", "any"):
        raise ValueError(f"unknown scene preset '{name}'; use GROUND-north|any[-small|-wide][-shadow][-KIND], e.g. "
                         f"{', '.join(PRESETS)}")
    out = dict(ground=parts[0], heading=parts[1])
    for p in parts[2:]:
        if p == "small":
            out["small"] = True
        elif p == "wide":
            out["wide"] = True
        elif p == "shadow":
            out["shadow_fraction"] = 0.5
        elif p in OTHER_TARGETS or p in ("checkerboard_border",):
            out["kind"] = p
        else:
            raise ValueError(f"unknown scene preset part '{p}' in '{name}'")
    return out


def _footprint_points(t: Shape, step: float = 1.0):
    """Pixel centres inside a target's footprint (the plate; the disc of a ring)."""
    h = t.size / 2 + t.border
    r = h * math.sqrt(2) + 1
    xs = np.arange(math.floor(t.x - r), math.ceil(t.x + r) + 1, step) + 0.5
    ys = np.arange(math.floor(t.y - r), math.ceil(t.y + r) + 1, step) + 0.5
    gx, gy = np.meshgrid(xs, ys)
    a = math.radians(t.angle_deg)
    u = math.cos(a) * (gx - t.x) + math.sin(a) * (gy - t.y)
    v = -math.sin(a) * (gx - t.x) + math.cos(a) * (gy - t.y)
    inside = (u * u + v * v < h * h) if (t.kind == "ring" and not t.border) else ((np.abs(u) < h) & (np.abs(v) < h))
    return gx[inside], gy[inside]


def footprint_shade(t: Shape, shadows: Sequence[Shadow]) -> Tuple[float, float]:
    """(min, max) of the brightness factor over the pixel centres of a target's footprint."""
    xs, ys = _footprint_points(t)
    s = shade_at(shadows, xs, ys)
    return float(s.min()), float(s.max())


def _place(rng, width, height, n, min_dist, margin, avoid=(), avoid_dist=0.0, tries=20000):
    pts: List[Tuple[float, float]] = []
    for _ in range(tries):
        if len(pts) >= n:
            break
        x, y = rng.uniform(margin, width - margin), rng.uniform(margin, height - margin)
        if any((x - px) ** 2 + (y - py) ** 2 < min_dist ** 2 for px, py in pts):
            continue
        if any((x - px) ** 2 + (y - py) ** 2 < avoid_dist ** 2 for px, py in avoid):
            continue
        pts.append((x, y))
    if len(pts) < n:
        raise ValueError(f"{n} shapes do not fit a {width}x{height} raster")
    return pts


def _random_shadow(rng, p, kind, sc, inward=None):
    direction = float(rng.uniform(0, 360))
    factor, soft = float(rng.uniform(0.45, 0.6)), float(rng.uniform(1.0, 2.0))
    if kind == "pole":
        return pole_shadow(p, direction, rng.uniform(3, 10) * sc, rng.uniform(150, 500) * sc, rng.uniform(0.15, 0.85), factor, soft)
    if kind == "person":
        return person_shadow(p, direction, rng.uniform(0.85, 1.2) * sc, rng.uniform(0.2, 0.8), factor, soft)
    if kind == "tree":
        return tree_shadow(p, direction if inward is None else inward, rng.uniform(60, 220) * sc, rng, factor, soft)
    return wall_shadow(p, direction, rng.uniform(60, 300) * sc, rng.uniform(100, 400) * sc, factor, soft)


SHADOW_KINDS = ("pole", "person", "tree", "wall")
SHADOW_WEIGHTS = (0.35, 0.3, 0.25, 0.1)


def scene_preset(name: str, size: int = 4096, seed: int = 0, gsd: float = 0.02, n_targets: Optional[int] = None,
                 kind: Optional[str] = None, height: Optional[int] = None, n_distractors: Optional[int] = None) -> GroundScene:
    """A named scene on ordinary ground (see ``PRESETS``; also GROUND-north|any[-small|-wide][-shadow][-KIND]).

    Checkerboards of 0.55-0.7 m (27-35 px at 2 cm; ``-small``: 12-20 px; ``-wide``: 12-40 px) on a white plate, one plate
    ratio per scene and a size per target, near north (within 3 degrees) or at any heading; 24
    targets per 4096² (at least 8), far enough apart for a template cut with a 2x margin; about 1.5
    look-alikes per target at the targets' size; a shadow edge (a pole, a person, a tree, a wall)
    through or near the centre of 20-30 % of the targets (``-shadow``: half of them), and more
    shadows on the ground away from the targets. The truth says which targets are shadow-crossed.
    The scene's optics (blur 0.6-1 px, noise 1.5-3.5 grey levels, JPEG 80-95 or none) are in
    ``render_kw``, the defaults of :meth:`GroundScene.render`.
    """
    spec = _parse(name)
    if kind:
        spec["kind"] = kind
    width, height = int(size), int(height or size)
    rng = np.random.default_rng((int(seed), zlib.crc32(name.encode())))
    sc = 0.02 / gsd
    ground = make_ground(spec["ground"], width, height, seed=int(seed) * 7 + zlib.crc32(name.encode()) % 1000, gsd=gsd)
    band_m = SMALL_BAND_M if spec.get("small") else (WIDE_BAND_M if spec.get("wide") else SIZE_BAND_M)
    band = (band_m[0] / gsd, band_m[1] / gsd)
    target_kind = spec.get("kind", "checker")
    plate = float(rng.uniform(0.12, 0.25)) if target_kind == "checker" else 0.0
    n = n_targets or max(8, int(round(24 * width * height / 4096.0 ** 2)))
    fp_max = band[1] * (1 + 2 * plate)
    spacing = min(6 * fp_max + 60, 0.7 * math.sqrt(width * height / n))
    centres = _place(rng, width, height, n, spacing, 2 * fp_max + 10)
    targets = []
    for x, y in centres:
        s = float(rng.uniform(*band))
        heading = float(rng.uniform(-3, 3)) if spec["heading"] == "north" else float(rng.uniform(0, 360))
        levels = (float(rng.uniform(15, 45)), float(rng.uniform(205, 245)))
        targets.append(Shape(target_kind, x + float(rng.uniform(0, 1)), y + float(rng.uniform(0, 1)), s, heading,
                             border=s * plate, levels=levels))
    # look-alikes at the targets' size (and the other built-in kinds)
    kinds = list(GROUND_DISTRACTORS) + [k for k in OTHER_TARGETS if k != target_kind]
    n_d = int(round(1.5 * n)) if n_distractors is None else int(n_distractors)
    spots = _place(rng, width, height, n_d, 2.2 * fp_max, 1.5 * fp_max, avoid=[(t.x, t.y) for t in targets], avoid_dist=3.5 * fp_max)
    distractors = []
    for k, (x, y) in enumerate(spots):
        dk = kinds[int(rng.integers(len(kinds)))] if k >= len(kinds) else kinds[k]
        s = float(rng.uniform(0.8, 1.4) * band[0 if dk in ("edge", "stripes", "dash") else 1])
        dark, light = float(rng.uniform(15, 70)), float(rng.uniform(185, 245))
        distractors.append(Shape(dk, x, y, s, float(rng.uniform(0, 360)), levels=(dark, light)))
    # shadows across chosen targets, through or near their centre, touching no other target
    frac = spec.get("shadow_fraction", float(rng.uniform(0.2, 0.3)))
    n_sh = max(1, int(round(frac * n)))
    chosen = set(rng.choice(n, n_sh, replace=False).tolist())
    shadows: List[Shadow] = []
    for i in sorted(chosen):
        t = targets[i]
        fp = t.size + 2 * t.border
        for _ in range(200):
            sk = SHADOW_KINDS[int(rng.choice(len(SHADOW_KINDS), p=SHADOW_WEIGHTS))]
            phi = float(rng.uniform(0, 2 * np.pi))
            d = float(rng.uniform(-0.3, 0.3) * fp / 2)
            p = (t.x - d * math.sin(phi), t.y + d * math.cos(phi))
            sh = _random_shadow(rng, p, sk, sc)
            lo, hi = footprint_shade(t, [sh])
            if hi - lo < SHADOW_EDGE_SPREAD + 0.05:
                continue
            if any(j != i and _touches(targets[j], sh) for j in range(n)):
                continue
            shadows.append(sh)
            break
    # shadows on the ground away from the targets (edges in the texture)
    for _ in range(int(round(max(3, n / 3)))):
        for _ in range(100):
            p = (float(rng.uniform(0, width)), float(rng.uniform(0, height)))
            sk = SHADOW_KINDS[int(rng.choice(len(SHADOW_KINDS), p=SHADOW_WEIGHTS))]
            sh = _random_shadow(rng, p, sk, sc)
            if not any(_touches(t, sh) for t in targets):
                shadows.append(sh)
                break
    truth = tuple(_truth(i, t, shadows) for i, t in enumerate(targets))
    # optics and camera: resampled orthophotos are a little soft, often JPEG-compressed
    jpeg = None if rng.random() < 0.4 else int(rng.integers(80, 96))
    render_kw = (("blur_sigma", float(rng.uniform(0.6, 1.0))), ("noise_sigma", float(rng.uniform(1.5, 3.5))), ("jpeg_quality", jpeg))
    return GroundScene(name, width, height, int(seed), gsd, ground, tuple(targets), tuple(distractors), tuple(shadows), truth,
                       band, spec["heading"], target_kind, plate, render_kw)


def _touches(t: Shape, sh: Shadow, tol: float = 0.02) -> bool:
    """Whether a shadow changes the brightness anywhere near the target (its footprint grown by 30 %)."""
    grown = replace(t, size=t.size * 1.3, border=t.border * 1.3 + 2)
    x0, y0, x1, y1 = sh.bbox()
    r = (grown.size / 2 + grown.border) * 1.5
    if t.x + r < x0 or t.x - r > x1 or t.y + r < y0 or t.y - r > y1:
        return False
    lo, hi = footprint_shade(grown, [sh])
    return hi - lo > tol or lo < 1 - tol


def _truth(i: int, t: Shape, shadows: Sequence[Shadow]) -> TargetTruth:
    lo, hi = footprint_shade(t, shadows)
    crossed = hi - lo >= SHADOW_EDGE_SPREAD
    kind, dist = None, None
    if crossed:
        best = None
        for sh in shadows:
            a, b = footprint_shade(t, [sh])
            if b - a >= SHADOW_EDGE_SPREAD * 0.5:
                dd = float(abs(sh.signed_distance(np.array([t.x]), np.array([t.y]))[0]))
                if best is None or dd < best[0]:
                    best = (dd, sh.kind)
        if best is not None:
            dist, kind = best
    return TargetTruth(i, t.x, t.y, t.kind, t.size, t.border, t.angle_deg, bool(crossed), bool(hi < 1 - SHADOW_EDGE_SPREAD),
                       kind, float(hi - lo), dist)


# ----------------------------------------------------------------------------------- templates

@dataclass
class CutTemplate:
    """A template cut from a raster: ``centre`` is the true target centre in the template's own pixel
    coordinates (continuous, (0, 0) its top-left corner); ``offset`` is that centre minus the
    template's geometric centre (side / 2), i.e. how far off-centre the user cut it."""

    image: np.ndarray
    centre: Tuple[float, float]
    offset: Tuple[float, float]
    origin: Tuple[int, int]  # (col, row) of the template's top-left pixel in the raster
    side: int


def _grey_window(source, col: int, row: int, side: int) -> np.ndarray:
    if isinstance(source, np.ndarray):
        img = source if source.ndim == 2 else (0.299 * source[0] + 0.587 * source[1] + 0.114 * source[2])
        if col < 0 or row < 0 or col + side > img.shape[1] or row + side > img.shape[0]:
            raise ValueError("the template runs off the raster")
        return np.asarray(img[row:row + side, col:col + side], dtype=np.float32)
    import rasterio
    from rasterio.windows import Window

    with rasterio.open(source) as src:
        if col < 0 or row < 0 or col + side > src.width or row + side > src.height:
            raise ValueError("the template runs off the raster")
        data = src.read(window=Window(col, row, side, side)).astype(np.float32)
    if data.shape[0] >= 3:
        return (0.299 * data[0] + 0.587 * data[1] + 0.114 * data[2]).astype(np.float32)
    return data[0]


def cut_template(source, target: Shape, margin: float = 1.5, shift: Tuple[float, float] = (0.0, 0.0)) -> CutTemplate:
    """Cut a square template around ``target`` from ``source`` (a raster path, a grey (rows, cols) or
    a (bands, rows, cols) array), as a user does in an image editor: side = ``margin`` times the
    target's footprint (checker and plate), rounded to whole pixels, its centre ``shift`` px from the
    true centre before rounding to the pixel grid."""
    fp = target.size + 2 * target.border
    side = int(round(margin * fp))
    col = int(round(target.x + shift[0] - side / 2))
    row = int(round(target.y + shift[1] - side / 2))
    img = _grey_window(source, col, row, side)
    cx, cy = target.x - col, target.y - row
    return CutTemplate(img, (cx, cy), (cx - side / 2, cy - side / 2), (col, row), side)


def random_cut(source, target: Shape, seed: int = 0, margin: Tuple[float, float] = (1.3, 2.0), max_shift: float = 3.0) -> CutTemplate:
    """:func:`cut_template` with a margin drawn from ``margin`` and a shift of up to ``max_shift`` px."""
    rng = np.random.default_rng(seed)
    m = float(rng.uniform(*margin))
    shift = tuple(float(v) for v in rng.uniform(-max_shift, max_shift, 2))
    return cut_template(source, target, m, shift)


def clean_template(size: float, border: float = 0.0, kind: str = "checker", margin: float = 1.5, margin_level: float = 128.0,
                   levels: Optional[Tuple[float, float]] = None) -> np.ndarray:
    """A clean template as made from the target's design: the pattern of ``size`` px and its plate
    (``border`` px each side), axis-aligned and centred, on a flat grey margin of ``margin_level``,
    side ``margin`` times the footprint (whole pixels, the target centred exactly on it)."""
    fp = size + 2 * border
    side = int(round(margin * fp))
    block = np.full((side, side), float(margin_level))
    draw_shapes(block, 0, [Shape(kind, side / 2.0, side / 2.0, float(size), 0.0, float(border), levels=levels)])
    return block.astype(np.float32)


def band_std(img: np.ndarray, lo: float = 4.0, hi: float = 30.0) -> float:
    """Standard deviation of the structures of ``lo``-``hi`` px in ``img``: a difference of Gaussians
    with sigmas lo/4 and hi/4 (a feature of size d weighs most at sigma about d/4), edges trimmed."""
    import cv2

    img = np.asarray(img, dtype=np.float64)
    d = cv2.GaussianBlur(img, (0, 0), lo / 4.0) - cv2.GaussianBlur(img, (0, 0), hi / 4.0)
    m = int(hi)
    return float(d[m:-m, m:-m].std())


__all__ = [
    "GROUNDS", "Ground", "Paint", "Road", "Shadow", "TargetTruth", "GroundScene", "CutTemplate", "PRESETS",
    "make_ground", "resolve_ground", "ground_rows", "shade_rows", "shade_at", "pole_shadow", "person_shadow",
    "tree_shadow", "wall_shadow", "scene_preset", "footprint_shade", "cut_template", "random_cut", "clean_template",
    "band_std", "value_noise", "pixel_noise", "cells", "oriented_noise",
]
