"""Sub-pixel refinement of accepted hits, with a measured uncertainty (``sigma_px``).

Two estimators, both Gauss-Newton least squares on image intensities:

* ``symmetric_centre``: for point-symmetric targets (checkerboards, crosses, rings, a square
  with a cross), the centre is the point about which the image is symmetric under a 180°
  rotation. It needs no template, so a template cut slightly off-centre cannot bias it.
* ``aligned_centre``: for asymmetric targets, the position that best fits the matched
  (rotated, scaled) template under a gain and offset.

The uncertainty is the standard error of the fitted centre: residual variance times the
inverse normal matrix, as a single radial 1-sigma value in pixels.
"""

import math
from dataclasses import dataclass
from typing import Optional

import numpy as np


@dataclass
class Refined:
    x: float
    y: float
    sigma_px: Optional[float]
    converged: bool
    symmetry: Optional[float] = None  # 1 - normalised residual energy; 1.0 is perfectly symmetric


class _Spline:
    """Cubic-spline interpolation of a patch at continuous coordinates (pixel centres at +0.5).

    Full floating-point precision: OpenCV's remap quantises positions to 1/32 px, which would
    put a floor of about 0.03 px under every centre.
    """

    def __init__(self, patch: np.ndarray):
        from scipy.ndimage import spline_filter

        self.coeffs = spline_filter(patch.astype(np.float64), order=3, mode="mirror")

    def __call__(self, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
        from scipy.ndimage import map_coordinates

        return map_coordinates(self.coeffs, [ys - 0.5, xs - 0.5], order=3, mode="mirror", prefilter=False)

    def gradient(self, xs: np.ndarray, ys: np.ndarray, h: float = 0.25):
        """Central differences of the interpolant itself, so Gauss-Newton sees a consistent model."""
        gx = (self(xs + h, ys) - self(xs - h, ys)) / (2 * h)
        gy = (self(xs, ys + h) - self(xs, ys - h)) / (2 * h)
        return gx, gy


def _disc_offsets(radius: float, half: bool):
    r = int(np.ceil(radius))
    v, u = np.mgrid[-r:r + 1, -r:r + 1].astype(np.float64)
    keep = (u * u + v * v <= radius * radius)
    if half:  # one of each (u, -u) pair, and not the centre
        keep &= (v > 0) | ((v == 0) & (u > 0))
    return u[keep], v[keep]


def _patch(grey: np.ndarray, x: float, y: float, reach: float):
    """A float32 copy of the neighbourhood of (x, y) and its origin, clipped to the image."""
    h, w = grey.shape
    r = int(np.ceil(reach)) + 4
    x0, y0 = max(0, int(x) - r), max(0, int(y) - r)
    x1, y1 = min(w, int(x) + r + 1), min(h, int(y) + r + 1)
    return np.ascontiguousarray(grey[y0:y1, x0:x1], dtype=np.float32), x0, y0


def _solve(jac: np.ndarray, res: np.ndarray):
    normal = jac.T @ jac
    try:
        step = -np.linalg.solve(normal, jac.T @ res)
    except np.linalg.LinAlgError:
        return None, None
    return step, normal


def _sigma(res: np.ndarray, normal: np.ndarray, n_params: int) -> Optional[float]:
    dof = res.size - n_params
    if dof <= 0:
        return None
    var = float(res @ res) / dof
    try:
        cov = var * np.linalg.inv(normal)
    except np.linalg.LinAlgError:
        return None
    return float(np.sqrt(max(cov[0, 0], 0.0) + max(cov[1, 1], 0.0)))


def symmetric_centre(grey: np.ndarray, x: float, y: float, radius: float, iterations: int = 12) -> Refined:
    """Refine (x, y) to the centre of 180° symmetry within ``radius`` px; coordinates continuous."""
    patch, ox, oy = _patch(grey, x, y, radius + 2)
    img = _Spline(patch)
    u, v = _disc_offsets(radius, half=True)
    cx, cy = x - ox, y - oy
    res = normal = None
    converged = False
    max_shift = max(1.5, 0.25 * radius)
    for _ in range(iterations):
        ax, ay, bx, by = cx + u, cy + v, cx - u, cy - v
        res = img(ax, ay) - img(bx, by)
        gax, gay = img.gradient(ax, ay)
        gbx, gby = img.gradient(bx, by)
        step, normal = _solve(np.column_stack([gax - gbx, gay - gby]), res)
        if step is None:
            break
        cx, cy = cx + step[0], cy + step[1]
        if np.hypot(cx - (x - ox), cy - (y - oy)) > max_shift:
            return Refined(x, y, None, False)
        if np.hypot(*step) < 1e-4:
            converged = True
            break
    if res is None or normal is None:
        return Refined(x, y, None, False)
    a, b = img(cx + u, cy + v), img(cx - u, cy - v)
    res = a - b
    energy = float(np.sum((a - a.mean()) ** 2) + np.sum((b - b.mean()) ** 2))
    symmetry = 1.0 - float(res @ res) / energy if energy > 0 else 0.0
    return Refined(cx + ox, cy + oy, _sigma(res, normal, 2), converged, symmetry)


# A cast shadow across a point-symmetric target: the image is the symmetric pattern times a shadow
# factor S(p) = 1 - depth * logistic((n . (p - c) - offset) / width), one straight soft edge. Then
# I(c + u) S(c - u) = I(c - u) S(c + u) for every pair, whatever the pattern: the centre is fitted
# with the edge (Levenberg-Marquardt over centre, depth, edge angle, offset and width), started from
# the best of a grid of edges. Only what this model explains is trusted (gate: shadow hits need a
# tighter sigma and symmetry).
SHADOW_ANGLES = np.arange(0.0, 360.0, 15.0)
SHADOW_DEPTHS = (0.3, 0.5)
SHADOW_WIDTH = 1.5  # px, the starting softness of the shadow edge (penumbra and blur)


def _shadow_factor(px, py, cx, cy, depth, angle, offset, width):
    t = (np.cos(angle) * (px - cx) + np.sin(angle) * (py - cy) - offset) / max(width, 0.2)
    return 1.0 - depth / (1.0 + np.exp(-np.clip(t, -40.0, 40.0)))


class _ShadowModel:
    """Residuals of the shadowed-symmetry model over the half-disc pairs, caching the image samples
    (they depend on the centre only; the other parameters only change the shadow factors)."""

    def __init__(self, img, u, v, scale):
        self.img, self.u, self.v, self.scale = img, u, v, scale
        self.cache = {}

    def samples(self, cx, cy):
        key = (cx, cy)
        if key not in self.cache:
            if len(self.cache) > 64:
                self.cache.clear()
            self.cache[key] = (self.img(cx + self.u, cy + self.v), self.img(cx - self.u, cy - self.v))
        return self.cache[key]

    def pairs(self, p):
        """(a, b): each side of every pair times the other side's shadow factor (equal when the model holds)."""
        cx, cy, depth, angle, offset, width = p
        a, b = self.samples(cx, cy)
        u, v = self.u, self.v
        return (a * _shadow_factor(cx - u, cy - v, cx, cy, depth, angle, offset, width),
                b * _shadow_factor(cx + u, cy + v, cx, cy, depth, angle, offset, width))

    def __call__(self, p):
        a, b = self.pairs(p)
        return (a - b) / self.scale


def _shadow_fit(residual, p, iterations: int):
    """Levenberg-Marquardt from ``p``: (parameters, residuals, energy, jacobian, converged)."""
    lam = 1e-3
    res = residual(p)
    energy = float(res @ res)
    jac = None
    converged = False
    for _ in range(iterations):
        jac = np.empty((res.size, p.size))
        for k in range(p.size):
            q = p.copy()
            q[k] += 1e-3
            jac[:, k] = (residual(q) - res) / 1e-3
        normal = jac.T @ jac
        grad = jac.T @ res
        while True:
            try:
                step = -np.linalg.solve(normal + lam * np.diag(np.diag(normal) + 1e-12), grad)
            except np.linalg.LinAlgError:
                return p, res, energy, jac, False
            q = p + step
            q[2] = min(max(q[2], -0.9), 0.9)
            q[5] = min(max(q[5], 0.3), 6.0)
            r2 = residual(q)
            e2 = float(r2 @ r2)
            if e2 <= energy:
                lam = max(lam / 3.0, 1e-7)
                break
            lam *= 4.0
            if lam > 1e6:
                return p, res, energy, jac, True  # no step lowers the residual: at the minimum
        shift = float(np.hypot(q[0] - p[0], q[1] - p[1]))
        p, res, energy = q, r2, e2
        if shift < 1e-4:
            converged = True
            break
    return p, res, energy, jac, converged


# Clean targets are symmetric to 0.997 or better even blurred, noisy and JPEG-compressed; below
# SHADOW_TRY the shadow model is fitted, and taken when it explains at least SHADOW_GAIN more.
SHADOW_TRY, SHADOW_GAIN = 0.995, 0.003
SHADOW_STARTS = 3  # the best grid edges of distinct angles that are each fitted
# The formal standard error of the shadow fit is optimistic (neighbouring residuals are correlated
# through the blur and the edge model is only approximate): measured errors run at about three times
# it, so it is reported three times larger.
SHADOW_SIGMA_INFLATION = 3.0


def shadowed_centre(grey: np.ndarray, x: float, y: float, radius: float, iterations: int = 40) -> Refined:
    """Centre of a point-symmetric target crossed by one straight shadow edge (see above)."""
    patch, ox, oy = _patch(grey, x, y, radius + 3)
    u, v = _disc_offsets(radius, half=True)
    model = _ShadowModel(_Spline(patch), u, v, float(np.std(patch)) or 1.0)
    c0 = (x - ox, y - oy)
    grid = {}
    for a in np.radians(SHADOW_ANGLES):
        for off in np.linspace(-0.8 * radius, 0.8 * radius, 13):
            for depth in SHADOW_DEPTHS:
                p = np.array([c0[0], c0[1], depth, a, off, SHADOW_WIDTH])
                e = float(np.sum(model(p) ** 2))
                if a not in grid or e < grid[a][0]:
                    grid[a] = (e, p)
    starts = sorted(grid.values(), key=lambda t: t[0])[:SHADOW_STARTS]
    best = None
    for _, p in starts:
        fit = _shadow_fit(model, p, iterations)
        if np.hypot(fit[0][0] - c0[0], fit[0][1] - c0[1]) > max(1.5, 0.25 * radius):
            continue
        if best is None or fit[2] < best[2]:
            best = fit
    if best is None or best[3] is None:
        return Refined(x, y, None, False)
    p, res, _, jac, converged = best
    a, b = model.pairs(p)
    total = float(np.sum((a - a.mean()) ** 2) + np.sum((b - b.mean()) ** 2))
    symmetry = 1.0 - float(np.sum((a - b) ** 2)) / total if total > 0 else 0.0
    sigma = _sigma(res, jac.T @ jac, 6)
    return Refined(p[0] + ox, p[1] + oy, None if sigma is None else SHADOW_SIGMA_INFLATION * sigma, converged, symmetry)


def aligned_centre(grey: np.ndarray, x: float, y: float, template: np.ndarray, iterations: int = 12,
                   mask: Optional[np.ndarray] = None) -> Refined:
    """Refine (x, y) by fitting ``template`` (already rotated and scaled, centred) with gain and
    offset, over the pixels where ``mask`` is true (all of them by default)."""
    th, tw = template.shape
    reach = 0.5 * float(np.hypot(th, tw))
    patch, ox, oy = _patch(grey, x, y, reach + 2)
    img = _Spline(patch)
    tv, tu = np.mgrid[0:th, 0:tw].astype(np.float64)
    keep = np.ones((th, tw), dtype=bool) if mask is None else mask
    u = (tu + 0.5 - tw / 2.0)[keep]
    v = (tv + 0.5 - th / 2.0)[keep]
    t = template.astype(np.float64)[keep]
    cx, cy = x - ox, y - oy
    gain, offset = 1.0, 0.0
    res = normal = None
    converged = False
    for it in range(iterations):
        px, py = cx + u, cy + v
        vals = img(px, py)
        if it == 0:  # start from the least-squares gain and offset
            design = np.column_stack([t, np.ones_like(t)])
            gain, offset = np.linalg.lstsq(design, vals, rcond=None)[0]
        res = vals - (gain * t + offset)
        gx, gy = img.gradient(px, py)
        step, normal = _solve(np.column_stack([gx, gy, -t, -np.ones_like(t)]), res)
        if step is None:
            break
        cx, cy, gain, offset = cx + step[0], cy + step[1], gain + step[2], offset + step[3]
        if np.hypot(cx - (x - ox), cy - (y - oy)) > max(1.5, 0.1 * reach):
            return Refined(x, y, None, False)
        if np.hypot(step[0], step[1]) < 1e-4:
            converged = True
            break
    if res is None or normal is None:
        return Refined(x, y, None, False)
    return Refined(cx + ox, cy + oy, _sigma(res, normal, 4), converged)


def is_point_symmetric(template: np.ndarray, min_score: float = 0.9) -> bool:
    """Whether a template looks the same after a 180° rotation (NCC of the two)."""
    a = template.astype(np.float64) - template.mean()
    b = a[::-1, ::-1]
    denom = float(np.sqrt((a * a).sum() * (b * b).sum()))
    return denom > 0 and float((a * b).sum()) / denom >= min_score


# The coarse search is off by up to half a scale step (pipeline.SCALE_RATIO 1.3: +-14 %), a few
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
        import cv2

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
    from .match import SCALE_TIE, Candidate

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
    # the largest scale that is as good as the best is the real one.
    j = int(np.nonzero(vals >= vals.max() - SCALE_TIE)[0].max())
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


# Band-pass of the edge check: a difference of Gaussians of EDGE_SIGMA and EDGE_RATIO times that,
# with EDGE_SIGMA at least 0.7 px and a fortieth of the target (a large target's edges are wider
# in pixels: motion, focus, JPEG). Flat paint and the pattern's coarse shape fall out; what is left
# is where the edges are.
EDGE_SIGMA, EDGE_RATIO = 0.7, 2.5
# Below this the pattern's edges are not there at all (texture of its coarse shape): dropped. Between
# this and gate.MIN_EDGE_SCORE a hit is kept for review.
EDGE_REJECT = 0.5


def _band_pass(img: np.ndarray, sigma: float) -> np.ndarray:
    import cv2

    return cv2.GaussianBlur(img, (0, 0), sigma) - cv2.GaussianBlur(img, (0, 0), EDGE_RATIO * sigma)


def edge_score(grey: np.ndarray, template: np.ndarray, x: float, y: float, footprint: float,
               angle: Optional[float]) -> Optional[float]:
    """NCC between the band-passed image and the band-passed template (turned by ``angle``, scaled to
    ``footprint`` px) over the disc of the footprint centred on (x, y); None when that reaches out
    of ``grey``. Invariant to gain and offset like the plain score, but blind to the coarse shape
    that texture shares with many patterns."""
    import cv2

    from .match import _disc

    size = max(8, int(round(footprint)))
    sigma = max(EDGE_SIGMA, footprint / 40.0)
    h, w = grey.shape
    # as much context as the band-pass wants (3 sigma of its wider Gaussian) and the image holds
    room = min(x, y, w - x, h - y) - size / 2.0 - 1.0
    if room < 0:
        return None
    pad = int(min(math.ceil(3.0 * EDGE_RATIO * sigma), math.floor(room)))
    side = size + 2 * pad
    patch = cv2.getRectSubPix(np.ascontiguousarray(grey, dtype=np.float32), (side, side), (x - 0.5, y - 0.5))
    th, tw = template.shape
    scale = footprint / float(min(th, tw))
    src = template if scale >= 0.75 else cv2.GaussianBlur(template, (0, 0), round(0.5 / scale, 2))
    mat = cv2.getRotationMatrix2D((tw / 2.0 - 0.5, th / 2.0 - 0.5), -(angle or 0.0), scale)
    mat[0, 2] += side / 2.0 - tw / 2.0
    mat[1, 2] += side / 2.0 - th / 2.0
    kern = cv2.warpAffine(src, mat, (side, side), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    disc = _disc(size)
    a = _band_pass(patch, sigma)[pad:pad + size, pad:pad + size][disc].astype(np.float64)
    b = _band_pass(kern, sigma)[pad:pad + size, pad:pad + size][disc].astype(np.float64)
    a -= a.mean()
    b -= b.mean()
    den = math.sqrt(float(a @ a) * float(b @ b))
    return float(a @ b) / den if den > 0 else None


def _kernel(template: np.ndarray, size: int, angle: float, stretch: float) -> np.ndarray:
    """The template at ``angle``, ``size`` px across its disc, scaled by ``stretch`` inside it (so a
    scale between two integer sizes is matched exactly)."""
    from .match import disc_kernel

    if abs(stretch - 1.0) < 1e-3:
        return disc_kernel(template, size, angle)[0]
    return disc_kernel(template, size, angle, stretch)[0]


def _ccorr(patch: np.ndarray, kern: np.ndarray) -> np.ndarray:
    import cv2

    return cv2.matchTemplate(patch, kern, cv2.TM_CCORR)


def _local_norm(patch: np.ndarray, size: int) -> np.ndarray:
    from .match import _disc, local_norm

    return local_norm(patch, _disc(size))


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


def refine(grey: np.ndarray, plan, cand) -> None:
    """Sub-pixel centre and its uncertainty, in place: symmetric targets by their centre of
    symmetry, others by a least-squares fit of the matched template."""
    from .match import disc_kernel

    if plan.point_symmetric(cand.template):
        res = symmetric_centre(grey, cand.x, cand.y, 0.35 * cand.footprint)
        if res.converged and res.symmetry is not None and res.symmetry < SHADOW_TRY:
            shaded = shadowed_centre(grey, res.x, res.y, 0.35 * cand.footprint)
            if shaded.converged and shaded.symmetry > res.symmetry + SHADOW_GAIN:
                res = shaded  # a straight shadow edge explains what breaks the symmetry
                cand.shadow = True
    else:
        template = plan.templates[cand.template].image
        size = max(8, int(round(cand.footprint)))
        kern, disc = disc_kernel(template, size, cand.angle or 0.0)
        res = aligned_centre(grey, cand.x, cand.y, kern, mask=disc)
    if res.converged:
        cand.x, cand.y = res.x, res.y
    cand.sigma_px = res.sigma_px if res.converged else None
    cand.symmetry = res.symmetry
