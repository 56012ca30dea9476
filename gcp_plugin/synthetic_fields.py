"""The fields the synthetic ground is evaluated from, at global pixel coordinates.

Hashed lattice noise (white, value, oriented, cellular), a smooth step, the distance to a segment
and the clipping of a bounding box to a strip of rows. Every value depends only on the pixel's
global position and a seed, never on a random generator advanced strip by strip, so a row has the
same value whichever strip renders it (see :mod:`synthetic_textures` and :mod:`synthetic_shadows`).
"""

import math
from typing import Optional, Tuple

import numpy as np

F32 = np.float32

# ----------------------------------------------------------------------------------- hashed noise

_K1, _K2 = np.uint32(0x9E3779B1), np.uint32(0x85EBCA77)
_K3, _K4 = np.uint32(0x7FEB352D), np.uint32(0x846CA68B)


def _seed32(seed: int) -> np.uint32:
    return np.uint32((int(seed) * 0x27D4EB2F + 0x165667B1) & 0xFFFFFFFF)


def sub_seed(seed: int, layer: int) -> int:
    """An independent seed for one layer of a texture."""
    return (int(seed) * 1000003 + layer * 7919 + 17) & 0x7FFFFFFF


def lattice_uniform(ix, iy, seed: int) -> np.ndarray:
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
    return lattice_uniform(cols[None, :], rows[:, None], seed) - F32(0.5)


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
    lat = lattice_uniform(np.arange(x0, int(ix.max()) + 2)[None, :], np.arange(y0, int(iy.max()) + 2)[:, None], seed)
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
    lat = lattice_uniform(np.arange(u0, u0 + nu)[None, :], np.arange(v0, v0 + nv)[:, None], seed).ravel()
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
    px = ((lx + lattice_uniform(lx, ly, sub_seed(seed, 1)).astype(np.float64)) * cell).astype(F32).ravel()
    py = ((ly + lattice_uniform(lx, ly, sub_seed(seed, 2)).astype(np.float64)) * cell).astype(F32).ravel()
    ident = lattice_uniform(lx, ly, sub_seed(seed, 3)).ravel()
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


def smoothstep(x):
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3 - 2 * x)


def segment_distance(xx, yy, ax, ay, bx, by):
    ex, ey = bx - ax, by - ay
    wx, wy = xx - ax, yy - ay
    ll = ex * ex + ey * ey
    t = np.clip((wx * ex + wy * ey) / ll, 0.0, 1.0) if ll > 0 else 0.0
    dx, dy = wx - t * ex, wy - t * ey
    return np.sqrt(dx * dx + dy * dy)


def clip_rows(bbox, lo: int, hi: int, width: int) -> Optional[Tuple[int, int, int, int]]:
    """Rows and columns (r0, r1, c0, c1) of rows lo..hi of a raster ``width`` wide that a bounding box
    (x0, y0, x1, y1) touches, or None."""
    x0, y0, x1, y1 = bbox
    r0, r1 = max(lo, int(math.floor(y0))), min(hi, int(math.ceil(y1)) + 1)
    c0, c1 = max(0, int(math.floor(x0))), min(width, int(math.ceil(x1)) + 1)
    return None if r0 >= r1 or c0 >= c1 else (r0, r1, c0, c1)
