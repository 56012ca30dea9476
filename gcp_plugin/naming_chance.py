"""The chance test of naming by geometry (a contrario): how many fits as good as the best one chance
alone would give, from each match's own residual and the density of the mapped survey around it."""

import math
from typing import Sequence

import numpy as np

from .naming_geometry import apply_h, as_xy, lsq_similarity


def chance_ps(mapped: np.ndarray, matched: Sequence[int], radii: Sequence[float], reach: float) -> np.ndarray:
    """Per matched point ``matched[i]``, the probability that a detection falls within ``radii[i]`` of it
    by chance, from the density of the mapped survey around it: the other mapped points within
    ``reach`` (plus one) share a disc of that radius. A fit that squeezes the survey into a corner of
    the image is dense there and gets no credit for it."""
    out = np.ones(len(matched))
    for i, k in enumerate(matched):
        near = int((np.hypot(*(mapped - mapped[k]).T) <= reach).sum()) - 1
        out[i] = min(1.0, (near + 1) * radii[i] * radii[i] / (reach * reach))
    return out


def product_tail(t: float, m: int) -> float:
    """P(U1 * ... * Um <= t) for ``m`` independent uniform variables: ``t * sum_j<m (-ln t)^j / j!``."""
    if m <= 0:
        return 1.0
    if t <= 0.0:
        return 0.0
    if t >= 1.0:
        return 1.0
    lt = -math.log(t)
    return min(1.0, t * sum(lt ** j / math.factorial(j) for j in range(m)))


def chance_fits(hypotheses: int, n: int, ps: Sequence[float], free: int = 2) -> float:
    """A-contrario number of false alarms of a fit explaining ``len(ps)`` of ``n`` detections: among
    ``hypotheses`` fits, each fixed by ``free`` correspondences, the other matches happen by chance,
    each with its own probability (:func:`chance_ps`). The ``free`` most probable are taken as the ones
    that fixed the fit; the others' product ``t`` is compared with chance by :func:`product_tail`:
    ``hypotheses * C(n - free, k - free) * P(product <= t)``; or every match as likely as the least
    likely one, ``p_max ** (k - free)``: the smaller of the two tests, doubled for having two. A fit
    with most residuals far below its largest gets the credit the product gives it."""
    k = len(ps)
    if k < free or n < k:
        return float("inf")
    rest = sorted(float(x) for x in ps)[: k - free]
    t = float(np.prod(rest)) if rest else 1.0
    # two tests, the smaller doubled: each match as likely as the least likely one, or the product
    worst = max(rest) ** len(rest) if rest else 1.0
    return 2.0 * float(hypotheses) * math.comb(n - free, k - free) * min(worst, product_tail(t, len(rest)))


def fit_chance(best, g: np.ndarray, z: np.ndarray, n: int, diag: float, p, hypotheses: int) -> float:
    """Expected number of chance fits as good as ``best`` (a :class:`naming._Fit`: kind, pairs, res, h,
    scale) among ``n`` detections ``z`` and the survey ``g``: as a similarity (two correspondences fix it,
    each other match as close as its residual under the similarity) and, for a homography, as one
    (four fix it, over every ordered choice of four); the smaller of the two tests, doubled for having
    two. Radii are floored at ``nfa_floor_px``, capped at the tolerance (``p``: naming.NamingParams)."""
    cap = p.final_tol_frac * diag + p.ground_tol_m * best.scale
    reach = p.density_frac * diag
    idx = sorted(best.pairs)
    ks = [best.pairs[i] for i in idx]
    m = len(g)
    sim = lsq_similarity(g[ks], z[idx])
    res = np.hypot(*(apply_h(sim, as_xy(g[ks])) - as_xy(z[idx])).T) if idx else np.zeros(0)
    radii = np.clip(res, p.nfa_floor_px, cap)
    out = chance_fits(hypotheses, n, chance_ps(apply_h(sim, as_xy(g)), ks, radii, reach))
    if best.kind != "similarity":  # as the richer model: fixed by 3 (affine) or 4 (homography) matches
        free = 3 if best.kind == "affine" else 4
        radii = np.clip([best.res[i] for i in idx], p.nfa_floor_px, cap)
        tries = math.comb(n, free) * math.perm(m, free)
        out = 2.0 * min(out, chance_fits(tries, n, chance_ps(apply_h(best.h, as_xy(g)), ks, radii, reach), free=free))
    return out
