"""Verification of a coarse candidate at full resolution: its scale, angle, score and position.

The coarse search is off by up to half a scale step, a few degrees and about one coarse pixel.
Verification settles scale and angle on a patch resampled so the target is ``MID_KERNEL`` px
across, then measures the score and position once at full resolution (:func:`verify`);
:func:`disc_score` is the NCC of the posed template over the disc at a given centre.
"""

import math
from typing import Optional

import numpy as np

from .kernels import disc_kernel, disc_mask
from .match import SCALE_TIE, Candidate, local_norm
from .opencv import cv2
from .scores import self_similar, square_about


def disc_score(grey: np.ndarray, template: np.ndarray, x: float, y: float, footprint: float,
               angle: Optional[float]) -> Optional[float]:
    """NCC of the template (turned, scaled to ``footprint``) with the image over the disc at (x, y)."""
    size = max(8, int(round(footprint)))
    patch = square_about(grey, x, y, size)
    if patch is None:
        return None
    kern = _kernel(template, size, angle or 0.0, footprint / size)
    disc = kern != 0
    a = patch[disc].astype(np.float64)
    a -= a.mean()
    den = float(np.linalg.norm(a))
    return float(a @ kern[disc]) / den if den > 0 else None


# The coarse search is off by up to half a scale step (kernels.SCALE_RATIO 1.3: +-14 %), a few
# degrees and about one coarse pixel. Verification first settles scale and angle on a patch
# resampled so the target is MID_KERNEL px across (cheap, and sharp enough to tell a target from
# a look-alike), then measures the score and position once at full resolution.
MID_KERNEL = 24
VERIFY_FACTORS = (0.87, 0.93, 1.0, 1.07, 1.15)
VERIFY_ANGLE_STEP = 3.0  # degrees either side of the coarse angle
# A candidate whose best score over the scale scan stays this far below the acceptance threshold is
# dropped before the angle refinement: no refinement gains that much.
VERIFY_REJECT_MARGIN = 0.08
VERIFY_FIRST_MARGIN = 0.15  # the same, for the first look at the coarse scale alone


class _Level:
    """A patch of the image around a candidate at one resolution, with NCC scoring of kernels."""

    def __init__(self, grey, x0, y0, x1, y1, factor):
        patch = grey[y0:y1, x0:x1]
        if factor > 1.0:
            size = (max(1, int(round((x1 - x0) / factor))), max(1, int(round((y1 - y0) / factor))))
            patch = cv2.resize(patch, size, interpolation=cv2.INTER_AREA)
        self.sx, self.sy = (x1 - x0) / patch.shape[1], (y1 - y0) / patch.shape[0]
        self.patch = (patch - float(patch.mean())).astype(np.float32)
        self.x0, self.y0 = x0, y0
        self.norms = {}

    def score(self, kern: np.ndarray):
        """Best NCC of ``kern`` over the patch: (score, x, y) with x, y in full-resolution pixels."""
        size = kern.shape[0]
        if size > min(self.patch.shape):
            return None
        if size not in self.norms:
            self.norms[size] = np.maximum(_local_norm(self.patch, size), 1e-6)
        ncc = _ccorr(self.patch, kern) / self.norms[size]
        iy, ix = np.unravel_index(int(ncc.argmax()), ncc.shape)
        dx, dy = _peak_offset(ncc, iy, ix)
        return (float(ncc[iy, ix]), self.x0 + (ix + dx + size / 2.0) * self.sx,
                self.y0 + (iy + dy + size / 2.0) * self.sy)


def _window(grey, x, y, reach):
    """Integer bounds of a square of half-side ``reach`` around (x, y), or None if it leaves ``grey``."""
    h, w = grey.shape
    x0, y0 = int(np.floor(x - reach)), int(np.floor(y - reach))
    x1, y1 = int(np.ceil(x + reach)), int(np.ceil(y + reach))
    if x0 < 0 or y0 < 0 or x1 > w or y1 > h:
        return None
    return x0, y0, x1, y1


def _scale_scan(look, start: int, n: int, tie: float):
    """Scores of a scale scan (-inf where not looked at): from ``start`` and its neighbours outwards,
    only while the best score, or a score within ``tie`` of it at the larger end, sits at the edge
    of what was looked at. None when a look leaves the image."""
    vals = np.full(n, -np.inf)
    todo = [k for k in (start - 1, start, start + 1) if 0 <= k < n]
    while todo:
        for k in todo:
            c = look(k)
            if c is None:
                return None
            vals[k] = c[0]
        seen = np.nonzero(np.isfinite(vals))[0]
        lo, hi = int(seen.min()), int(seen.max())
        best = int(np.argmax(vals))
        top = int(np.nonzero(vals >= vals[best] - tie)[0].max())
        todo = ([lo - 1] if best == lo and lo > 0 else []) + ([hi + 1] if top == hi and hi < n - 1 else [])
    return vals


def verify_reach(footprint: float, search_px: float) -> float:
    """Half-side of the square :func:`verify` reads around a candidate of ``footprint`` px."""
    return 0.5 * footprint * VERIFY_FACTORS[-1] + search_px + max(1.0, footprint / MID_KERNEL) + 1.0


def verify(grey: np.ndarray, plan, cand, search_px: float, min_score: float = -1.0):
    """Check of a coarse candidate with the exact rotated, scaled template around it.

    Returns a new candidate with the full-resolution NCC as its score, and its position, angle and
    scale (refined by parabolas through a scale scan and three angles); or None when the window
    does not lie inside ``grey`` (a neighbouring tile holds the target whole), or when the best scale
    scores below ``min_score - VERIFY_REJECT_MARGIN``.
    """
    template = plan.templates[cand.template].image
    base = float(min(template.shape))
    full = base * cand.scale  # expected disc diameter at full resolution, px
    factor = max(1.0, full / MID_KERNEL)
    box = _window(grey, cand.x, cand.y, verify_reach(full, search_px))
    if box is None:
        return None
    mid_level = _Level(grey, *box, factor)
    turn = cand.angle is not None
    looks = {}

    def look(f: float, da: float = 0.0):
        key = (round(f, 6), round(da, 6))
        if key not in looks:
            size = max(8, int(round(full * f / factor)))
            kern = _kernel(template, size, (cand.angle or 0.0) + da, full * f / factor / size)
            looks[key] = mid_level.score(kern)
        return looks[key]

    first = look(1.0)
    if first is None or first[0] < min_score - VERIFY_FIRST_MARGIN:
        return None
    vals = _scale_scan(lambda k: look(VERIFY_FACTORS[k]), VERIFY_FACTORS.index(1.0), len(VERIFY_FACTORS), SCALE_TIE)
    if vals is None or vals.max() < min_score - VERIFY_REJECT_MARGIN:
        return None
    # Self-similar targets (a checkerboard) score alike at every scale inside their own extent:
    # the largest scale that is as good as the best is the real one. Other patterns (a square with a
    # cross: its bars are a fixed share of its side) score best at their own size, and a larger one
    # that scores nearly as well is a look-alike of other proportions (a thinner cross in a larger
    # square): their best scale is the one.
    if self_similar(template):
        j = int(np.nonzero(vals >= vals.max() - SCALE_TIE)[0].max())
    else:
        j = int(np.argmax(vals))
    f = VERIFY_FACTORS[j]
    off = _parabola(vals, j)  # geometric steps: interpolate the exponent
    if off > 0:
        f *= (VERIFY_FACTORS[j + 1] / f) ** off
    elif off < 0:
        f *= (f / VERIFY_FACTORS[j - 1]) ** off
    angle = cand.angle
    if turn:
        row = [look(f, da) for da in (-VERIFY_ANGLE_STEP, 0.0, VERIFY_ANGLE_STEP)]
        if any(c is None for c in row):
            return None
        angle = cand.angle + VERIFY_ANGLE_STEP * _parabola(np.array([c[0] for c in row]), 1)
    best = look(f, (angle - cand.angle) if turn else 0.0)
    if best is None:
        return None
    x, y = best[1], best[2]
    scale = cand.scale * f
    size_px = full * f
    if factor > 1.0:  # the score and position at full resolution, in a window of one mid-level pixel
        size = max(8, int(round(size_px)))
        box = _window(grey, x, y, 0.5 * size + factor + 2)
        if box is None:
            return None
        found = _Level(grey, *box, 1.0).score(_kernel(template, size, angle or 0.0, size_px / size))
        if found is None:
            return None
        best = found
    return Candidate(best[1], best[2], float(best[0]), float(scale), angle, cand.template, base * scale,
                     cand.valid_fraction, cand.flooded, salience=cand.salience)


def _kernel(template: np.ndarray, size: int, angle: float, stretch: float) -> np.ndarray:
    """The template at ``angle``, ``size`` px across its disc, scaled by ``stretch`` inside it (so a
    scale between two integer sizes is matched exactly)."""
    if abs(stretch - 1.0) < 1e-3:
        return disc_kernel(template, size, angle)[0]
    return disc_kernel(template, size, angle, stretch)[0]


def _ccorr(patch: np.ndarray, kern: np.ndarray) -> np.ndarray:
    return cv2.matchTemplate(patch, kern, cv2.TM_CCORR)


def _local_norm(patch: np.ndarray, size: int) -> np.ndarray:
    return local_norm(patch, disc_mask(size))


def _parabola(vals, k: int) -> float:
    """Offset (in grid steps, within +-0.5) of the peak of a parabola through vals[k-1..k+1]."""
    if k == 0 or k == len(vals) - 1:
        return 0.0
    a, b, c = float(vals[k - 1]), float(vals[k]), float(vals[k + 1])
    if not (math.isfinite(a) and math.isfinite(b) and math.isfinite(c)):
        return 0.0
    den = a - 2.0 * b + c
    return min(0.5, max(-0.5, 0.5 * (a - c) / den)) if den < 0 else 0.0


def _peak_offset(resp: np.ndarray, iy: int, ix: int):
    row = resp[iy, max(0, ix - 1):ix + 2]
    col = resp[max(0, iy - 1):iy + 2, ix]
    dx = _parabola(row, 1) if row.size == 3 else 0.0
    dy = _parabola(col, 1) if col.size == 3 else 0.0
    return dx, dy
