"""Cast shadows for the synthetic orthophotos: a pole's, a person's, a tree's or a wall's.

A :class:`Shadow` is the union of its parts darkened to a factor with a soft edge, evaluated from
global pixel coordinates (:mod:`synthetic_fields`): :func:`shade_rows` for a strip of rows,
:func:`shade_at` for chosen points. :func:`synthetic.render_orthophoto` takes them as ``shadows=``.
"""

import math
from dataclasses import dataclass
from typing import Sequence, Tuple

import numpy as np

from .synthetic_fields import clip_rows, segment_distance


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
                d = segment_distance(xx, yy, p[1], p[2], p[3], p[4]) - p[5]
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
        d2 = np.minimum(d2, segment_distance(xx, yy, ax, ay, bx, by) ** 2)
        if ay != by:
            cross = ((ay > yy) != (by > yy)) & (xx < ax + (yy - ay) * (bx - ax) / (by - ay))
            inside ^= cross
    d = np.sqrt(d2)
    return np.where(inside, -d, d)


def shade_rows(r0: int, r1: int, width: int, shadows: Sequence[Shadow]) -> np.ndarray:
    """Brightness factors of rows r0..r1 under ``shadows`` (1 in the sun)."""
    out = np.ones((r1 - r0, width))
    for sh in shadows:
        win = clip_rows(sh.bbox(), r0, r1, width)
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
