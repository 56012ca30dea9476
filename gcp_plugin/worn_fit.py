"""The centre of a worn point-symmetric target: a centre of symmetry robust to what breaks it in one place.

Real targets are not the pattern they were cut from. A number taped into one quadrant (every target
of the real frames in ``../shared/data/copr`` carries one), tape of uneven width, a wrinkle, a stone
on a corner: each breaks the half-turn symmetry in one place, pulls the plain least-squares centre
(:func:`refine.symmetric_centre`) towards it and costs the symmetry the gate asks for. Measured on
those frames, the plain symmetry of the crosses is 0.77-0.996 (0.99 and more on renders).

Here the pairs (p, -p) whose difference is far beyond the others' are left out: beyond WORN_K times
their robust scale, and beyond a share of the disc's contrast that is lowered as the centre settles
(WORN_FLOORS), with WORN_GROW px around them so that the blurred rim of a mark goes with it. The
centre is fitted on the rest, and the two steps are repeated until it stands (iteratively reweighted
least squares with hard weights). The symmetry is that of the pairs kept. The fit is only trusted
when what it leaves out is a small share of the disc (MAX_WORN_SHARE) and when the centre holds on
a smaller and a larger disc: its sigma is the spread of the three centres when that is larger than
its standard error (:func:`worn_sigma`).
"""

from typing import Optional, Tuple

import numpy as np
from scipy.ndimage import binary_dilation

from .gauss_newton import Refined, Spline, centre_sigma, disc_offsets, neighbourhood, normal_step

WORN_K = 4.5  # pairs beyond this many robust standard deviations (1.4826 MAD) are left out ...
WORN_FLOORS = (0.5, 0.35, 0.2)  # ... and beyond this share of the disc's contrast (its 5-95 % range) at least,
# lowered step by step as the centre settles (a centre still off makes the pattern's own edges differ)
WORN_GROW = 2  # px around every left-out pair go with it (the blurred rim of a mark)
MAX_WORN_SHARE = 0.25  # a fit that leaves out more of the disc than this is not trusted
# A target under this many px across is not fitted as worn: its disc (a radius of 0.35 of it) has too few pixels
# to tell tape from a shadow (an 18 px checker crossed by a shadow kept 0.98 of its symmetry 0.37 px off centre,
# and its centre held on the smaller and larger discs; marked crosses of 47-52 px under a pole's shadow were
# 0.12 px off at up to 5 sigma); the real frames' targets are 90-160 px.
WORN_MIN_FOOTPRINT_PX = 60.0
WORN_RADII = (0.28, 0.42)  # of the footprint: the discs the centre must hold on (the fit itself: 0.35)


def worn_centre(grey: np.ndarray, x: float, y: float, radius: float, iterations: int = 15) -> Tuple[Refined, float]:
    """(the robust centre of symmetry within ``radius`` px of (x, y), the share of pairs left out)."""
    patch, ox, oy = neighbourhood(grey, x, y, radius + 2)
    img = Spline(patch)
    u, v = disc_offsets(radius, half=True)
    r = int(np.ceil(radius))
    iu, iv = (u + r).astype(int), (v + r).astype(int)
    cx, cy = x - ox, y - oy
    max_shift = max(1.5, 0.25 * radius)
    keep = np.ones(u.size, dtype=bool)
    converged = False
    floors = iter(WORN_FLOORS)
    floor = next(floors)
    for _ in range(iterations * len(WORN_FLOORS)):
        a, gax, gay = img.with_gradient(cx + u, cy + v)
        b, gbx, gby = img.with_gradient(cx - u, cy - v)
        res = a - b
        lo, hi = np.percentile(np.concatenate([a, b]), (5.0, 95.0))
        cut = max(WORN_K * 1.4826 * float(np.median(np.abs(res))), floor * float(hi - lo))
        grid = np.zeros((2 * r + 1, 2 * r + 1), dtype=bool)
        out = np.abs(res) > cut
        grid[iv[out], iu[out]] = True
        grid |= grid[::-1, ::-1]  # a pair is one point and its mirror: both are left out
        if WORN_GROW and out.any():
            grid = binary_dilation(grid, iterations=WORN_GROW)
        keep = ~grid[iv, iu]
        if keep.sum() < 16:
            return Refined(x, y, None, False), 1.0
        step, _ = normal_step(np.column_stack([gax - gbx, gay - gby])[keep], res[keep])
        if step is None:
            return Refined(x, y, None, False), 1.0
        cx, cy = cx + step[0], cy + step[1]
        if np.hypot(cx - (x - ox), cy - (y - oy)) > max_shift:
            return Refined(x, y, None, False), 1.0
        if np.hypot(*step) < 1e-4:
            floor = next(floors, None)
            if floor is None:
                converged = True
                break
    a, gax, gay = img.with_gradient(cx + u[keep], cy + v[keep])
    b, gbx, gby = img.with_gradient(cx - u[keep], cy - v[keep])
    res = a - b
    jac = np.column_stack([gax - gbx, gay - gby])
    energy = float(np.sum((a - a.mean()) ** 2) + np.sum((b - b.mean()) ** 2))
    symmetry = 1.0 - float(res @ res) / energy if energy > 0 else 0.0
    share = 1.0 - float(keep.mean())
    return Refined(cx + ox, cy + oy, centre_sigma(res, jac.T @ jac, 2), converged, symmetry), share


def trusted_worn(grey: np.ndarray, x: float, y: float, footprint: float, min_symmetry: float) -> Optional[Tuple[Refined, float]]:
    """(the worn centre of a target of ``footprint`` px near (x, y), its left-out share) when it is to be
    trusted: the target is WORN_MIN_FOOTPRINT_PX or more, the fit converged, leaves out MAX_WORN_SHARE or less
    and keeps ``min_symmetry`` (the gate's worn bar); else None."""
    if footprint < WORN_MIN_FOOTPRINT_PX:
        return None
    worn, share = worn_centre(grey, x, y, 0.35 * footprint)
    if worn.converged and share <= MAX_WORN_SHARE and worn.symmetry >= min_symmetry:
        return worn, share
    return None


def worn_sigma(grey: np.ndarray, fitted: Refined, footprint: float) -> Optional[float]:
    """The worn centre's sigma: its standard error, or the spread of the centres fitted on discs of
    WORN_RADII of the footprint when larger (a mark or shadow the fit did not leave out pulls them apart);
    None when one of those fits fails."""
    if fitted.sigma_px is None:
        return None
    spread = 0.0
    for frac in WORN_RADII:
        other, share = worn_centre(grey, fitted.x, fitted.y, frac * footprint)
        if not other.converged or share > MAX_WORN_SHARE:
            return None
        spread = max(spread, float(np.hypot(other.x - fitted.x, other.y - fitted.y)))
    return max(float(fitted.sigma_px), spread)


def worn_symmetric(image: np.ndarray, min_symmetry: float = 0.98) -> bool:
    """Whether a template that is not point-symmetric is so but for a mark in one place (a cut of a real
    target with its number): its robust centre of symmetry (on a disc of 0.3 of its side about its middle)
    holds, leaving out at most MAX_WORN_SHARE, with ``min_symmetry`` for the rest. Its hits are then
    centred by their symmetry, not by the template's middle."""
    img = np.asarray(image, dtype=np.float32)
    h, w = img.shape
    res, share = worn_centre(img, w / 2.0, h / 2.0, 0.3 * min(h, w))
    return bool(res.converged and share <= MAX_WORN_SHARE and res.symmetry is not None and res.symmetry >= min_symmetry)

