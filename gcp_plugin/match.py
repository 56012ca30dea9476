"""Candidate search at any yaw and over a range of scales, on a reduced-resolution level.

For each template and scale of the search plan (:mod:`search_plan`) the image is decimated so that
the target is about ``COARSE_KERNEL`` px across. There the template's rotated copies (inscribed
disc, zero mean, unit norm) are compressed into a few orthonormal basis kernels by an SVD
(:mod:`kernels`). Correlating the image with the basis gives, at every pixel, the correlation with
every rotated copy as a small linear combination; its norm divided by the local image norm bounds
the normalised cross-correlation over all angles. Local maxima of that bound above the adaptive
cut-off τ = max(floor, μ + k·σ) are evaluated for their best angle, then verified (:mod:`verify`)
and refined (:mod:`refine`) at full resolution.

Positions leave this module as continuous pixel coordinates with (0, 0) at the top-left corner of
the top-left pixel (GDAL/rasterio), already moved from OpenCV's template corner to the centre.
"""

import math
from dataclasses import dataclass
from typing import Callable, Dict, List, Optional, Tuple

import numpy as np

from .errors import Cancelled
from .kernels import Bank
from .opencv import cv2
from .search_plan import SearchPlan

COARSE_MARGIN = 0.05  # the coarse cut-off floor sits this far below min_threshold
NMS_FRACTION = 0.75  # hits closer than this fraction of the larger footprint are one target
# A painted target stands out from the ground it lies on: its local contrast (the image's deviation
# under the matched disc) is several times the ground's typical one at the same scale, even in a
# cast shadow. A place that matches the pattern's shape with no more contrast than the median of the
# tile is ground texture (grass clumps, gravel, ripples make saddles and blobs of every shape) and
# is not worth a full-resolution look.
SALIENCE_MIN = 2.0


def opencv_corner_to_centre(col, row, width, height):
    """OpenCV's match index (kernel's top-left pixel index) to the continuous centre of the target.

    A kernel of ``width`` px placed with its top-left pixel at index ``col`` covers the continuous
    span [col, col + width), so its centre is ``col + width / 2`` in the GDAL/rasterio convention.
    """
    return col + width / 2.0, row + height / 2.0


# OpenCV filters float kernels smaller than this (area, px) directly, which beats matchTemplate's
# blockwise DFT for the coarse kernels (10 px: a sixth less time); larger ones stay with matchTemplate.
DIRECT_AREA = 130


def correlate(img: np.ndarray, kern: np.ndarray) -> np.ndarray:
    """sum(img[y + v, x + u] * kern[v, u]) at every placement (x, y) of ``kern`` inside ``img``, as
    cv2.matchTemplate(img, kern, TM_CCORR) (the same to float rounding)."""
    kh, kw = kern.shape
    if kh * kw >= DIRECT_AREA or kh > img.shape[0] or kw > img.shape[1]:
        return cv2.matchTemplate(img, kern, cv2.TM_CCORR)
    out = cv2.filter2D(img, cv2.CV_32F, kern, anchor=(0, 0), borderType=cv2.BORDER_CONSTANT)
    return out[:img.shape[0] - kh + 1, :img.shape[1] - kw + 1]


def local_norm(img: np.ndarray, disc: np.ndarray) -> np.ndarray:
    """sqrt(sum of squared deviations from the mean) of ``img`` under the disc, at every placement."""
    kern = disc.astype(np.float32)
    n = float(kern.sum())
    s1 = correlate(img, kern)
    s2 = correlate(cv2.multiply(img, img), kern)
    s1 *= s1
    s1 *= 1.0 / n
    s2 -= s1
    np.maximum(s2, 0.0, out=s2)
    return np.sqrt(s2, out=s2)


def bank_response(img: np.ndarray, bank: Bank):
    """(bound on the NCC over all angles, basis correlations, local norm, flat floor) at every placement.

    The basis correlations are a list of arrays (one per basis kernel), all the same shape; the
    local norm is raised to the flat floor, below which a placement counts as flat (bound 0).
    """
    corr = [correlate(img, b) for b in bank.basis]
    energy = cv2.multiply(corr[0], corr[0])
    for c in corr[1:]:
        cv2.accumulateSquare(c, energy)
    norm = local_norm(img, bank.disc)
    floor = max(1e-6, 1e-3 * float(norm.max())) if norm.size else 1e-6
    flat = norm <= floor
    np.maximum(norm, floor, out=norm)
    bound = np.sqrt(energy, out=energy)
    bound /= norm
    bound[flat] = 0.0
    return bound, corr, norm, floor


def best_angles(corr: np.ndarray, norm: np.ndarray, bank: Bank, ys: np.ndarray, xs: np.ndarray):
    """Best NCC over the angle grid at the given placements, and its angle refined by a parabola."""
    vals = bank.coeffs @ np.array([c[ys, xs] for c in corr])  # (n_angles, n)
    idx = np.arange(len(xs))
    best = vals.argmax(axis=0)
    centre = vals[best, idx]
    score = centre / norm[ys, xs]
    angle = bank.angles[best].astype(np.float64)
    n = len(bank.angles)
    if n >= 3:  # the grid is periodic: it spans exactly the template's symmetry period
        step = float(bank.angles[1] - bank.angles[0])
        prev, nxt = vals[(best - 1) % n, idx], vals[(best + 1) % n, idx]
        den = prev - 2.0 * centre + nxt
        off = np.where(den < 0, 0.5 * (prev - nxt) / np.where(den < 0, den, -1.0), 0.0)
        angle = angle + np.clip(off, -0.5, 0.5) * step
    return score, angle


def adaptive_threshold(resp: np.ndarray, min_threshold: float, k_sigma: float, cap: float = float("inf")) -> float:
    """tau = max(min_threshold, min(mean(R) + k * std(R), cap)), over the finite part of the response."""
    if resp.size == 0:
        return float("inf")
    if resp.dtype == np.float32 and np.isfinite(resp.max()) and np.isfinite(resp.min()):
        mean, std = (float(v[0][0]) for v in cv2.meanStdDev(resp))  # one pass
    else:
        finite = resp[np.isfinite(resp)]
        if finite.size == 0:
            return float("inf")
        mean, std = float(finite.mean()), float(finite.std())
    return max(float(min_threshold), min(mean + float(k_sigma) * std, float(cap)))


@dataclass
class Candidate:
    x: float
    y: float
    score: float
    scale: float
    angle: Optional[float]
    template: int
    footprint: float
    valid_fraction: float = 1.0
    flooded: bool = False
    sigma_px: Optional[float] = None
    symmetry: Optional[float] = None
    ambiguous: bool = False
    marker_id: Optional[int] = None  # coded targets: the decoded ID (template is then -1)
    salience: Optional[float] = None  # local contrast over the tile's median at the matched size
    edge: Optional[float] = None  # NCC of the band-passed pattern (scores.edge_score), after verification
    shadow: bool = False  # the centre comes from the shadowed-symmetry model (shadow_fit.shadowed_centre)
    extent: Optional[float] = None  # NCC over the target's corners (scores.extent_score)
    continuation: Optional[float] = None  # the pattern beyond the target's outline (scores.continuation_score)
    shadow_params: Optional[np.ndarray] = None  # the fitted shadow (shadow_fit.shadowed_centre)
    plain_symmetry: Optional[float] = None  # the symmetry without a shadow, when a shadow was fitted
    worn_share: Optional[float] = None  # the share of the disc a worn target's robust centre left out (worn_fit)
    squeeze: Optional[float] = None  # found on the frame squeezed across by this factor (frames.squeeze)


def _octave(octaves: Dict[int, np.ndarray], k: int) -> np.ndarray:
    """The image halved ``log2(k)`` times (k a power of two), each from the one before."""
    if k not in octaves:
        prev = _octave(octaves, k // 2)
        octaves[k] = cv2.resize(prev, (max(1, prev.shape[1] // 2), max(1, prev.shape[0] // 2)),
                                interpolation=cv2.INTER_AREA)
    return octaves[k]


def _level(grey: np.ndarray, level: float, octaves: Dict[int, np.ndarray]):
    """``grey`` decimated by ``level`` (from the nearest halved copy below it), normalised to zero
    mean and unit deviation, with the full-resolution pixels per level pixel in x and y."""
    h, w = grey.shape
    k = 1
    while 2 * k <= level and min(h, w) // (2 * k) >= 1:
        k *= 2
    src = _octave(octaves, k)
    sw, sh = max(1, int(round(w / level))), max(1, int(round(h / level)))
    # the remaining factor is below 2: linear resampling keeps the pattern sharper than a second
    # area average (which lets more look-alikes through the coarse cut-off)
    small = src if (sw, sh) == (src.shape[1], src.shape[0]) else \
        cv2.resize(src, (sw, sh), interpolation=cv2.INTER_LINEAR)
    # every resize maps the whole extent onto the whole extent (also when a side is odd)
    sx, sy = w / small.shape[1], h / small.shape[0]
    std = float(small.std()) or 1.0
    out = small - float(small.mean())  # a new array (``small`` may be a cached octave)
    out /= std
    return out, sx, sy


def _ground_norm(norm: np.ndarray, floor: float) -> float:
    """The tile's typical local norm at one kernel size: the median over the non-flat placements
    (every 4th in each direction: the median of a texture needs no more)."""
    sample = norm[::4, ::4]
    sample = sample[sample > floor]
    return float(np.median(sample)) if sample.size else floor


def coarse_candidates(
    grey: np.ndarray,
    valid: np.ndarray,
    plan: SearchPlan,
    min_threshold: float,
    k_sigma: float,
    max_candidates: int,
    cancelled: Optional[Callable[[], bool]] = None,
    full_shape: Optional[Tuple[int, int]] = None,
) -> Tuple[List[Candidate], int]:
    """Candidates of one tile in full-resolution tile coordinates after NMS, strongest first (at
    most ``max_candidates``: what the full-resolution check may spend on one tile), and how many
    distinct places qualified before that cap.

    A place qualifies when its coarse correlation passes the cut-off and its local contrast is at
    least ``SALIENCE_MIN`` times the tile's median at that size (see there).

    ``grey`` is the tile at full resolution or, with ``full_shape`` (rows, cols at full
    resolution), already decimated (read from an overview); every search level must then be at
    least as coarse as ``grey``.
    """
    h, w = full_shape or grey.shape
    gx, gy = w / grey.shape[1], h / grey.shape[0]  # full-resolution pixels per pixel of ``grey``
    # the valid share under each footprint, from an integral image of the mask (1 everywhere without nodata)
    integral = None if valid.all() else cv2.integral(valid.astype(np.uint8))
    floor = max(0.0, min_threshold - COARSE_MARGIN)
    found: List[Candidate] = []
    levels: Dict[float, Tuple[np.ndarray, float, float]] = {}
    octaves: Dict[int, np.ndarray] = {1: grey}
    for search in plan.searches:
        if cancelled is not None and cancelled():
            raise Cancelled("cancelled")
        if search.full_size > min(h, w):
            continue
        if search.level not in levels:
            small, sx, sy = _level(grey, search.level / gx, octaves)
            levels[search.level] = (small, sx * gx, sy * gy)
        small, sx, sy = levels[search.level]
        bank = plan.banks[(search.template, search.size)]
        if bank.size > min(small.shape):
            continue
        bound, corr, norm, flat = bank_response(small, bank)
        # the cut-off never rises above the acceptance threshold: on ground that resembles the pattern
        # (ripples and a bordered checker) mean + k sigma would pass over a shadowed target
        tau = adaptive_threshold(bound, floor, k_sigma, cap=min_threshold)
        ksize = max(3, (bank.size // 2) | 1)
        peak = (bound >= tau) & (bound >= cv2.dilate(bound, np.ones((ksize, ksize), np.uint8)))
        ys, xs = np.nonzero(peak)
        if ys.size == 0:
            continue
        salience = norm[ys, xs] / _ground_norm(norm, flat)
        keep = salience >= SALIENCE_MIN
        ys, xs, salience = ys[keep], xs[keep], salience[keep]
        if ys.size == 0:
            continue
        score, angle = best_angles(corr, norm, bank, ys, xs)
        keep = score >= floor
        ys, xs, score, angle, salience = ys[keep], xs[keep], score[keep], angle[keep], salience[keep]
        cx, cy = opencv_corner_to_centre(xs.astype(np.float64), ys.astype(np.float64), bank.size, bank.size)
        cx, cy = cx * sx, cy * sy
        half = search.full_size / 2.0
        vh, vw = valid.shape
        for i in range(len(xs)):  # the valid share under the footprint, on the mask's own grid
            share = 1.0
            if integral is not None:
                x0, y0 = int(max(0, math.floor((cx[i] - half) / gx))), int(max(0, math.floor((cy[i] - half) / gy)))
                x1, y1 = int(min(vw, math.ceil((cx[i] + half) / gx))), int(min(vh, math.ceil((cy[i] + half) / gy)))
                area = max(1, (x1 - x0) * (y1 - y0))
                share = float(integral[y1, x1] - integral[y0, x1] - integral[y1, x0] + integral[y0, x0]) / area
            found.append(Candidate(
                float(cx[i]), float(cy[i]), float(score[i]), search.scale,
                None if plan.orders[search.template] == 0 or not plan.rotation else float(angle[i]),
                search.template, search.full_size, share, salience=float(salience[i]),
            ))
    found = suppress(found, prefer_larger=True)
    for c in found:
        c.ambiguous = False  # decided on full-resolution scores, after verification
    # Distinct qualifying places, whatever the number of scales and templates. More than the cap
    # is a crowded tile: the strongest are verified, the rest are not looked at (the caller warns).
    return found[:max_candidates], len(found)


AMBIGUITY_MARGIN = 0.03
# Targets such as checkerboards look alike at any scale inside their own area: of the hits of one
# template at one place, the largest whose score is this close to the best is the real extent.
SCALE_TIE = 0.03


def suppress(cands: List[Candidate], prefer_larger: bool = False) -> List[Candidate]:
    """Greedy non-maximum suppression by the matched footprint, strongest first.

    Ties are broken by position so the result never depends on input order. A kept hit that
    suppressed a nearly as strong hit of another template is marked ambiguous. With
    ``prefer_larger``, the group's representative is its largest near-best hit (see SCALE_TIE).
    """
    if not cands:
        return []
    cands = sorted(cands, key=lambda c: (-c.score, c.y, c.x, c.template, c.scale))
    xy = np.array([(c.x, c.y) for c in cands])
    fp = np.array([c.footprint for c in cands], dtype=np.float64)
    alive = np.ones(len(cands), dtype=bool)
    keep = []
    for i in range(len(cands)):
        if not alive[i]:
            continue
        c = cands[i]
        d = np.hypot(xy[:, 0] - xy[i, 0], xy[:, 1] - xy[i, 1])
        near = alive & (d < NMS_FRACTION * np.maximum(fp, fp[i]))
        near[i] = False
        group = [cands[j] for j in np.nonzero(near)[0]]
        if prefer_larger:
            alike = [o for o in group if o.template == c.template and o.score >= c.score - SCALE_TIE]
            if alike:
                c = max([c] + alike, key=lambda o: (o.footprint, o.score))
        for o in group:
            if o.template != c.template and o.score >= cands[i].score - AMBIGUITY_MARGIN:
                c.ambiguous = True
        keep.append(c)
        alive &= ~near
        alive[i] = False
    return keep
