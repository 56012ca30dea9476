"""Candidate search at any yaw and over a range of scales, on a reduced-resolution level.

For each template and scale the image is decimated so that the target is about
``COARSE_KERNEL`` px across. There the template's rotated copies (inscribed disc, zero mean,
unit norm) are compressed into a few orthonormal basis kernels by an SVD. Correlating the image
with the basis gives, at every pixel, the correlation with every rotated copy as a small linear
combination; its norm divided by the local image norm bounds the normalised cross-correlation
over all angles. Local maxima of that bound above the adaptive cut-off
τ = max(floor, μ + k·σ) are evaluated for their best angle, then verified and refined at full
resolution by :mod:`refine`.

Positions leave this module as continuous pixel coordinates with (0, 0) at the top-left corner of
the top-left pixel (GDAL/rasterio), already moved from OpenCV's template corner to the centre.
"""

import math
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from .errors import Cancelled, TemplateError
from .targets import Template

COARSE_KERNEL = 10  # target diameter at the search level, px (at least: see coarse_kernel)
# A pattern with fine structure (a ring's narrow rings) does not survive being shrunk to 10 px: its
# coarse kernel is the smallest of these that keeps it (NCC of the shrunk-and-restored template with
# the template over the disc) at KERNEL_FIDELITY.
KERNEL_SIZES = (10, 12, 14, 17, 20, 24)
KERNEL_FIDELITY = 0.9
SHIFT_FIDELITY = 0.85
SCALE_RATIO = 1.3  # steps of a scale range: the coarse search and the verification scan cover +-14 %
# A pattern that changes fast with scale (a ring's radii) is searched at finer steps: the widest whose
# half-step mismatch keeps the template's NCC with itself at SCALE_FIDELITY.
SCALE_FIDELITY = 0.9
MIN_KERNEL = 8  # smallest kernel that still carries a pattern
COARSE_MARGIN = 0.05  # the coarse cut-off floor sits this far below min_threshold
BASIS_ENERGY = 0.97  # share of the rotated copies' energy the basis keeps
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


@lru_cache(maxsize=512)
def disc_mask(size: int) -> np.ndarray:
    """The disc inscribed in a ``size`` px square (read-only: shared between calls)."""
    c = size / 2.0
    yy, xx = np.mgrid[0:size, 0:size] + 0.5
    disc = np.hypot(xx - c, yy - c) <= c
    disc.flags.writeable = False
    return disc


_BLURRED: Dict[Tuple[int, float], Tuple[np.ndarray, np.ndarray]] = {}


def _blurred(image: np.ndarray, sigma: float) -> np.ndarray:
    """``image`` low-passed before it is shrunk; kept per (image, sigma), since the same templates
    are shrunk for every candidate (the image itself is kept with it, so its id stays its own)."""
    import cv2

    key = (id(image), sigma)
    hit = _BLURRED.get(key)
    if hit is None or hit[0] is not image:
        if len(_BLURRED) > 256:
            _BLURRED.clear()
        hit = (image, cv2.GaussianBlur(image, (0, 0), sigma))
        _BLURRED[key] = hit
    return hit[1]


def disc_kernel(image: np.ndarray, size: int, angle_deg: float, stretch: float = 1.0) -> Tuple[np.ndarray, np.ndarray]:
    """``image`` turned clockwise (as seen on screen, y down) by ``angle_deg`` and resized so its
    shorter side is ``size`` px (times ``stretch``), restricted to the inscribed ``size`` px disc,
    zero mean and unit norm there."""
    import cv2

    h, w = image.shape
    scale = size * stretch / float(min(h, w))
    src = image if scale >= 0.75 else _blurred(image, round(0.5 / scale, 2))
    # cv2 turns counter-clockwise on screen for a positive angle; its centre is in index coordinates
    mat = cv2.getRotationMatrix2D((w / 2.0 - 0.5, h / 2.0 - 0.5), -angle_deg, scale)
    mat[0, 2] += size / 2.0 - w / 2.0
    mat[1, 2] += size / 2.0 - h / 2.0
    k = cv2.warpAffine(src, mat, (size, size), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    disc = disc_mask(size)
    k = k.astype(np.float64)
    k = np.where(disc, k - k[disc].mean(), 0.0)
    norm = float(np.linalg.norm(k))
    return (k / norm if norm > 0 else k).astype(np.float32), disc


def symmetry_order(image: np.ndarray) -> int:
    """Rotational symmetry of a template in the correlation sense: 0 (any angle), 4, 2 or 1."""
    size = int(min(image.shape))
    ref, _ = disc_kernel(image, size, 0.0)

    def same(angle):
        k, _ = disc_kernel(image, size, angle)
        return float((k * ref).sum())

    if min(same(a) for a in (20.0, 45.0, 70.0)) > 0.95:
        return 0
    if same(90.0) > 0.9:
        return 4
    if same(180.0) > 0.9:
        return 2
    return 1


def _shifted(image: np.ndarray, size: int, dx: float, dy: float) -> np.ndarray:
    """disc_kernel of ``image`` at ``size`` px, its content moved by (dx, dy) kernel pixels."""
    import cv2

    h, w = image.shape
    f = size / float(min(h, w))
    moved = cv2.warpAffine(np.ascontiguousarray(image, dtype=np.float32), np.float32([[1, 0, dx / f], [0, 1, dy / f]]),
                           (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    return disc_kernel(moved, size, 0.0)[0]


def coarse_kernel(image: np.ndarray) -> int:
    """The coarse kernel size (px) at which the template's pattern still reads: shrunk and restored it
    keeps KERNEL_FIDELITY, and half a kernel pixel off (the grid of the search) it keeps SHIFT_FIDELITY."""
    import cv2

    side = int(min(image.shape))
    ref, disc = disc_kernel(image, side, 0.0)
    for k in KERNEL_SIZES:
        if k >= side:
            return k
        small = cv2.resize(np.ascontiguousarray(image, dtype=np.float32), (k, k), interpolation=cv2.INTER_AREA)
        back = cv2.resize(small, (side, side), interpolation=cv2.INTER_LINEAR)
        restored, _ = disc_kernel(back, side, 0.0)
        centred, _ = disc_kernel(image, k, 0.0)
        off = float((_shifted(image, k, 0.5, 0.5) * centred).sum())
        if float((restored * ref).sum()) >= KERNEL_FIDELITY and off >= SHIFT_FIDELITY:
            return k
    return KERNEL_SIZES[-1]


def scale_step(image: np.ndarray, kernel: int) -> float:
    """The ratio between neighbouring search scales the template tolerates (at most SCALE_RATIO)."""
    ref, _ = disc_kernel(image, kernel, 0.0)
    step = SCALE_RATIO
    for half in (1.14, 1.1, 1.07, 1.05, 1.035):
        worst = min(float((disc_kernel(image, kernel, 0.0, s)[0] * ref).sum()) for s in (half, 1.0 / half))
        if worst >= SCALE_FIDELITY:
            return min(step, half * half)
    return 1.035 * 1.035


def _finer(scales: Sequence[float], step: float) -> List[float]:
    """``scales`` with the gaps of a range (neighbours at most SCALE_RATIO apart) cut to ``step``."""
    out = sorted(set(float(v) for v in scales))
    if step >= SCALE_RATIO * 0.999 or len(out) < 2:
        return out
    finer = [out[0]]
    for lo, hi in zip(out[:-1], out[1:]):
        gap = hi / lo
        n = int(math.ceil(math.log(gap) / math.log(step) - 1e-9)) if gap <= SCALE_RATIO * 1.02 else 1
        finer.extend(lo * gap ** (i / n) for i in range(1, n + 1))
    return finer


def angle_grid(order: int, size: int, rotation: bool) -> np.ndarray:
    """Clockwise angles to try, spaced so the disc's rim moves about one pixel between them."""
    if not rotation or order == 0:
        return np.array([0.0])
    span = 360.0 / order
    step = min(10.0, math.degrees(2.0 / size))
    n = max(2, int(math.ceil(span / step)))
    return np.arange(n) * (span / n)


@dataclass
class Bank:
    """One template's rotated copies at one kernel size, as an orthonormal basis plus coefficients."""

    size: int
    angles: np.ndarray
    basis: List[np.ndarray]
    coeffs: np.ndarray  # (n_angles, K): copy i = sum_k coeffs[i, k] * basis[k]
    disc: np.ndarray


def make_bank(image: np.ndarray, size: int, order: int, rotation: bool) -> Bank:
    angles = angle_grid(order, size, rotation)
    disc = disc_mask(size)
    copies = np.array([disc_kernel(image, size, a)[0][disc].astype(np.float64) for a in angles])
    if len(angles) == 1:
        vecs, coeffs = copies, np.ones((1, 1))
    else:
        _, sing, vt = np.linalg.svd(copies, full_matrices=False)
        share = np.cumsum(sing ** 2) / np.sum(sing ** 2)
        k = int(min(len(sing), np.searchsorted(share, BASIS_ENERGY) + 1))
        vecs = vt[:k]
        coeffs = copies @ vecs.T
    basis = []
    for vec in vecs:
        kern = np.zeros((size, size), dtype=np.float32)
        kern[disc] = vec
        basis.append(kern)
    return Bank(size, angles, basis, coeffs, disc)


@dataclass(frozen=True)
class Search:
    """One (template, scale) to search: at decimation ``level`` with a kernel of ``size`` px."""

    template: int
    scale: float  # nominal scale of the template
    full_size: float  # disc diameter at full resolution, px
    level: float
    size: int


@dataclass
class SearchPlan:
    """Everything that depends only on the templates and parameters, built once per run."""

    templates: List[Template]
    orders: List[int]
    rotation: bool
    searches: List[Search]
    banks: Dict[Tuple[int, int], Bank] = field(default_factory=dict)
    factors: List[float] = field(default_factory=list)  # expected size / template image size, per template

    @property
    def largest_footprint(self) -> float:
        return max(s.full_size for s in self.searches)

    def footprint_range(self, template: int) -> Tuple[float, float]:
        """The footprints (px) a hit of ``template`` may have: from the smallest searched, less what
        the verification's scale scan reaches below it (half a SCALE_RATIO step), to the largest
        searched, plus what the scan and the growth of a self-similar match reach above it (two
        steps: the default SCALES end at the template's size, and targets a third larger are found)."""
        sizes = [s.full_size for s in self.searches if s.template == template]
        return min(sizes) / math.sqrt(SCALE_RATIO), max(sizes) * SCALE_RATIO ** 2

    def point_symmetric(self, template: int) -> bool:
        return self.orders[template] in (0, 2, 4)


def build_plan(templates: Sequence[Template], scales: Sequence[float], rotation: bool = True,
               factors: Optional[Sequence[float]] = None) -> SearchPlan:
    """The searches for every template and scale. ``factors`` (default 1) multiply the scales of
    each template: a metric target's expected size in pixels over its image size."""
    orders = [symmetry_order(t.image) for t in templates]
    kernels = [coarse_kernel(t.image) for t in templates]
    factors = list(factors) if factors is not None else [1.0] * len(templates)
    searches = []
    banks: Dict[Tuple[int, int], Bank] = {}
    for ti, t in enumerate(templates):
        base = float(min(t.image.shape))
        for s in _finer([float(v) * factors[ti] for v in scales], scale_step(t.image, kernels[ti])):
            full = base * s
            if full < MIN_KERNEL:
                continue
            level = max(1.0, full / kernels[ti])
            size = max(MIN_KERNEL, int(round(full / level)))
            searches.append(Search(ti, s, full, level, size))
            if (ti, size) not in banks:
                banks[(ti, size)] = make_bank(t.image, size, orders[ti], rotation)
    if not searches:
        raise TemplateError("no usable template at the requested scales (every scaled template is below 8 px)")
    return SearchPlan(list(templates), orders, rotation, searches, banks, factors)


# OpenCV filters float kernels smaller than this (area, px) directly, which beats matchTemplate's
# blockwise DFT for the coarse kernels (10 px: a sixth less time); larger ones stay with matchTemplate.
DIRECT_AREA = 130


def correlate(img: np.ndarray, kern: np.ndarray) -> np.ndarray:
    """sum(img[y + v, x + u] * kern[v, u]) at every placement (x, y) of ``kern`` inside ``img``, as
    cv2.matchTemplate(img, kern, TM_CCORR) (the same to float rounding)."""
    import cv2

    kh, kw = kern.shape
    if kh * kw >= DIRECT_AREA or kh > img.shape[0] or kw > img.shape[1]:
        return cv2.matchTemplate(img, kern, cv2.TM_CCORR)
    out = cv2.filter2D(img, cv2.CV_32F, kern, anchor=(0, 0), borderType=cv2.BORDER_CONSTANT)
    return out[:img.shape[0] - kh + 1, :img.shape[1] - kw + 1]


def local_norm(img: np.ndarray, disc: np.ndarray) -> np.ndarray:
    """sqrt(sum of squared deviations from the mean) of ``img`` under the disc, at every placement."""
    import cv2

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
    import cv2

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
    import cv2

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
    edge: Optional[float] = None  # NCC of the band-passed pattern (refine.edge_score), after verification
    shadow: bool = False  # the centre comes from the shadowed-symmetry model (refine.shadowed_centre)
    extent: Optional[float] = None  # NCC over the target's corners (refine.extent_score)
    continuation: Optional[float] = None  # the pattern beyond the target's outline (refine.continuation_score)
    shadow_params: Optional[np.ndarray] = None  # the fitted shadow (refine.shadowed_centre)
    plain_symmetry: Optional[float] = None  # the symmetry without a shadow, when a shadow was fitted


def _octave(octaves: Dict[int, np.ndarray], k: int) -> np.ndarray:
    """The image halved ``log2(k)`` times (k a power of two), each from the one before."""
    import cv2

    if k not in octaves:
        prev = _octave(octaves, k // 2)
        octaves[k] = cv2.resize(prev, (max(1, prev.shape[1] // 2), max(1, prev.shape[0] // 2)),
                                interpolation=cv2.INTER_AREA)
    return octaves[k]


def _level(grey: np.ndarray, level: float, octaves: Dict[int, np.ndarray]):
    """``grey`` decimated by ``level`` (from the nearest halved copy below it), normalised to zero
    mean and unit deviation, with the full-resolution pixels per level pixel in x and y."""
    import cv2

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
    import cv2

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
