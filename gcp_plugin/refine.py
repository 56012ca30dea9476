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


from typing import Optional, Tuple

import numpy as np

from .gauss_newton import Refined, Spline, centre_sigma, disc_offsets, neighbourhood, normal_step
from .kernels import disc_kernel
from .shadow_fit import SHADOW_MIN_FOOTPRINT_PX, SHADOW_SHARE, SHADOW_TRY, shadowed_centre
from .worn_fit import trusted_worn


def symmetric_centre(grey: np.ndarray, x: float, y: float, radius: float, iterations: int = 12) -> Refined:
    """Refine (x, y) to the centre of 180° symmetry within ``radius`` px; coordinates continuous."""
    patch, ox, oy = neighbourhood(grey, x, y, radius + 2)
    img = Spline(patch)
    u, v = disc_offsets(radius, half=True)
    cx, cy = x - ox, y - oy
    res = normal = None
    converged = False
    max_shift = max(1.5, 0.25 * radius)
    for _ in range(iterations):
        a, gax, gay = img.with_gradient(cx + u, cy + v)
        b, gbx, gby = img.with_gradient(cx - u, cy - v)
        res = a - b
        step, normal = normal_step(np.column_stack([gax - gbx, gay - gby]), res)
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
    a, b = img.many([(cx + u, cy + v), (cx - u, cy - v)])
    res = a - b
    energy = float(np.sum((a - a.mean()) ** 2) + np.sum((b - b.mean()) ** 2))
    symmetry = 1.0 - float(res @ res) / energy if energy > 0 else 0.0
    return Refined(cx + ox, cy + oy, centre_sigma(res, normal, 2), converged, symmetry)


def aligned_centre(grey: np.ndarray, x: float, y: float, template: np.ndarray, iterations: int = 12,
                   mask: Optional[np.ndarray] = None) -> Refined:
    """Refine (x, y) by fitting ``template`` (already rotated and scaled, centred) with gain and
    offset, over the pixels where ``mask`` is true (all of them by default)."""
    th, tw = template.shape
    reach = 0.5 * float(np.hypot(th, tw))
    patch, ox, oy = neighbourhood(grey, x, y, reach + 2)
    img = Spline(patch)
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
        vals, gx, gy = img.with_gradient(px, py)
        if it == 0:  # start from the least-squares gain and offset
            design = np.column_stack([t, np.ones_like(t)])
            gain, offset = np.linalg.lstsq(design, vals, rcond=None)[0]
        res = vals - (gain * t + offset)
        step, normal = normal_step(np.column_stack([gx, gy, -t, -np.ones_like(t)]), res)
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
    return Refined(cx + ox, cy + oy, centre_sigma(res, normal, 4), converged)


def is_point_symmetric(template: np.ndarray, min_score: float = 0.9) -> bool:
    """Whether a template looks the same after a 180° rotation (NCC of the two)."""
    a = template.astype(np.float64) - template.mean()
    b = a[::-1, ::-1]
    denom = float(np.sqrt((a * a).sum() * (b * b).sum()))
    return denom > 0 and float((a * b).sum()) / denom >= min_score


def refine(grey: np.ndarray, plan, cand, bars: Tuple[float, float, float], shadows: bool = True) -> None:
    """Sub-pixel centre and its uncertainty, in place: symmetric targets by their centre of
    symmetry (with ``shadows``, fitted with a shadow edge when one breaks the symmetry; when neither
    centre reaches its bar, by the worn target's robust centre if that reaches its own: worn_fit), others
    by a least-squares fit of the matched template. ``bars``: the gate's symmetry bars (plain, shadow, worn)."""
    plain_bar, shadow_bar, worn_bar = bars
    if plan.point_symmetric(cand.template):
        res = symmetric_centre(grey, cand.x, cand.y, 0.35 * cand.footprint)
        # a plain fit that did not converge (a shadow pulls it away) leaves the shadow fit to start at the match
        plain = res.symmetry if res.converged and res.symmetry is not None else -1.0
        if shadows and plain < SHADOW_TRY and cand.footprint >= SHADOW_MIN_FOOTPRINT_PX:
            start = (res.x, res.y) if res.converged else (cand.x, cand.y)
            shaded = shadowed_centre(grey, start[0], start[1], 0.35 * cand.footprint, plain=plain)
            if shaded.converged and 1.0 - shaded.symmetry <= (1.0 - SHADOW_SHARE) * (1.0 - max(plain, 0.0)):
                res = shaded  # a shadow edge explains what breaks the symmetry
                cand.shadow = True
                cand.shadow_params = shaded.shadow
                cand.plain_symmetry = plain
        if (res.symmetry if res.converged and res.symmetry is not None else -1.0) < (shadow_bar if cand.shadow else plain_bar):
            # neither symmetry passes: a mark, tape or a corner's shade breaks it in one place?
            start = (res.x, res.y) if res.converged else (cand.x, cand.y)
            worn = trusted_worn(grey, start[0], start[1], cand.footprint, worn_bar)
            if worn is not None:
                res, cand.worn_share = worn
                cand.shadow, cand.shadow_params, cand.plain_symmetry = False, None, None
    else:
        template = plan.templates[cand.template].image
        size = max(8, int(round(cand.footprint)))
        kern, disc = disc_kernel(template, size, cand.angle or 0.0)
        res = aligned_centre(grey, cand.x, cand.y, kern, mask=disc)
    if res.converged:
        cand.x, cand.y = res.x, res.y
    cand.sigma_px = res.sigma_px if res.converged else None
    cand.symmetry = res.symmetry
