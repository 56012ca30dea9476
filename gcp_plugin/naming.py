"""Naming by geometry: which surveyed GCP is each detection in a frame, without a camera pose.

:func:`name_points` takes the detections of one frame (pixel centres, optional scores, optional
coded-target IDs) and the survey (names, ground X, Y in a projected metric CRS) and assigns
detections to GCP names from the shape of the point pattern alone:

1. **Ground plane.** Ground coordinates are centred and the northing negated, ``g = (E, -N)``:
   seen from above, (east, north) maps onto (x right, y down) with a reflection, so in ``g`` every
   real camera is orientation-preserving and mirrored fits are never tried.
2. **Hypotheses.** Every pair of detections (at most ``max_detections``, the highest scores; pairs
   closer than ``min_pair_frac`` of the image diagonal are skipped) times every ordered pair of
   survey points gives one similarity ``z = a * g + b`` (complex numbers). The hints prune pairs
   before any scoring: a GSD (m/px) bounds ``|a|``, a heading (clockwise from grid north, where
   the image's top looks) bounds ``arg(a) = -heading``. Detection pairs are taken widest first up
   to ``max_hypotheses``. No randomness: inputs are sorted, ties broken by index.
3. **Scoring.** A hypothesis explains a detection when a mapped survey point lies within the
   coarse tolerance (``tol_frac`` of the image diagonal, plus ``tol_rel`` of the detection's
   distance from the pair: a similarity drifts away from its pair on an oblique view). The best
   distinct assignments are refined: one-to-one assignment, least-squares similarity, again; with
   ``homography_min`` or more matches a homography (orientation-preserving) replaces it. A
   homography must be one a camera gives: square pixels, no skew, the principal point at the image
   centre, some focal length (:func:`naming_geometry.camera_residual` at most
   ``max_camera_residual``); five points wrongly assigned bend one that no camera has, and that fit
   falls back to the affine map of its pairs. The refined fit names the detections within the
   final tolerance (``final_tol_frac``).
4. **Uniqueness.** The best refined fit (most detections within the final tolerance, then the
   smallest RMS of a similarity on its pairs: a homography fits any four points, so fits compare as
   similarities) must explain 3 or more. Any refined fit with 3 or more matches that conflicts with
   it (another name for one of its detections, or one of its names on another detection) and does
   not explain ``min_lead`` fewer detections nor have an RMS over ``residual_ratio`` times the
   best's is a rival: every detection a rival names otherwise (another point for it, or its point to
   another detection) is ``ambiguous_match``, with the names the fits give it; the detections every
   rival agrees on keep their names (a loose survey lets two close points swap, not the others).
   Two survey points within tolerance of one detection, or a left-out detection within
   ``rival_factor`` tolerances of a named point, make those ``ambiguous_match`` too.
5. **Chance.** :func:`naming_chance.fit_chance` counts the fits expected by chance as good as the
   best (:func:`naming_chance.chance_fits`, a contrario: the hypotheses tried, the matches beyond the
   2 (4 for a homography) that fix the fit, each as close as its own residual, from the density of
   the mapped survey there, :func:`chance_ps`, :func:`product_tail`). Over ``max_nfa`` nothing is named
   (``not_enough_geometry``, the best fit's names as candidates).
6. **Each name.** A name that the fit of the others (leave one out) misses by more than
   ``loo_factor`` times their RMS is ``frame_fit_outlier``.

Reasons: ``not_enough_geometry`` (fewer than 3 usable detections, or collinear ones, no fit
explaining 3, or a fit chance explains), ``ambiguous_match``, ``unmatched_detection`` (the unique fit
explains it with no point: a false detection or a target not surveyed), ``frame_fit_outlier``,
``residual_exceeds_budget`` (the fit is unique but its RMS is over ``max_rms_frac``). Coded targets
keep their ID; those whose ID is a survey name anchor the fit (hypotheses then come from them when
two or more are seen). ``frame_not_connected`` is set by :mod:`naming_block`, which names frames
through their neighbours.
"""

import math
from dataclasses import dataclass, field, replace
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from .naming_chance import fit_chance
from .naming_geometry import (
    apply_h,
    as_xy,
    assign,
    camera_residual,
    collinear,
    conflicts,
    disputed,
    fit_model,
    fit_richest,
    grow,
    lsq_similarity,
    scale_of,
)

AMBIGUOUS = "ambiguous_match"
NOT_ENOUGH = "not_enough_geometry"
NOT_CONNECTED = "frame_not_connected"
UNMATCHED = "unmatched_detection"
OVER_BUDGET = "residual_exceeds_budget"
OUTLIER = "frame_fit_outlier"


@dataclass(frozen=True)
class NamingHints:
    """Optional priors; each shrinks the hypotheses, none is needed."""

    gsd_m: Optional[float] = None  # ground metres per pixel
    gsd_tolerance: float = 0.5  # GSD accepted within [gsd / (1 + t), gsd * (1 + t)]
    heading_deg: Optional[float] = None  # where the image's top looks, clockwise from grid north
    heading_tolerance_deg: float = 30.0
    position: Optional[Tuple[float, float]] = None  # rough (E, N) the image centre looks at: a rough geotag
    position_tolerance_m: float = 30.0  # a fit putting the image centre farther from it is not tried


def gsd_from_camera(height_m: float, focal_mm: float, pixel_um: float) -> float:
    """Ground sampling distance (m/px) of a nadir frame from flight height, focal length, pixel pitch."""
    if not (height_m > 0 and focal_mm > 0 and pixel_um > 0):
        raise ValueError("height, focal length and pixel pitch must be positive")
    return height_m * pixel_um * 1e-6 / (focal_mm * 1e-3)


@dataclass(frozen=True)
class NamingParams:
    tol_frac: float = 0.012  # coarse tolerance, fraction of the image diagonal
    tol_rel: float = 0.05  # plus this fraction of the distance from the hypothesis pair
    final_tol_frac: float = 0.008  # a refined fit names a detection this close (fraction of the diagonal)
    max_rms_frac: float = 0.005  # a unique fit with a larger RMS names nothing
    ground_tol_m: float = 0.0  # added to every tolerance, in survey metres at the fit's scale (survey error, relief)
    min_pair_frac: float = 0.02  # detection pairs closer than this (of the diagonal) make no hypothesis
    max_detections: int = 16
    max_hypotheses: int = 120_000  # widest detection pairs first; give a GSD hint for large surveys
    refine_top: int = 48  # distinct coarse assignments refined
    refine_bare: int = 400  # with fewer than refine_top of them, this many bare hypothesis pairs are grown too
    grow_rel: float = 0.2  # growing a fit: a detection this fraction of its distance from the matched ones off still joins
    refine_slack: float = 2.0  # a similarity gathers matches within this many tolerances (tilted views)
    affine_min: int = 4  # matches for an affine map (a tilted view's foreshortening; one more than it needs)
    homography_min: int = 5  # matches for a homography (one more than it needs: a residual to check)
    min_named: int = 3
    min_lead: int = 1  # a conflicting fit must explain this many fewer detections ...
    residual_ratio: float = 3.0  # ... or have an RMS this many times the best's (floored at 1 px)
    max_nfa: float = 1e-4  # the best fit's expected number of chance fits as good (a-contrario) must be below
    rival_factor: float = 2.0  # a left-out detection this many final tolerances from a named point contests it
    loo_factor: float = 4.0  # a name the others' fit misses by this many times their RMS is frame_fit_outlier
    loo_tol_share: float = 0.5  # ... their RMS counted as at least this share of the final tolerance
    max_camera_residual: float = 0.1  # a homography further from a pinhole camera (camera_residual) is no fit
    nfa_floor_px: float = 3.0  # chance fits counted within the best fit's largest residual, at least this
    density_frac: float = 0.2  # chance_ps looks at the mapped survey within this fraction of the diagonal


@dataclass
class NamedObservation:
    index: int  # position in the caller's detection list
    pixel: Tuple[float, float]
    name: Optional[str] = None
    reason: Optional[str] = None
    residual_px: Optional[float] = None  # distance to the fitted position of its name
    candidates: Tuple[str, ...] = ()  # names a competing fit gives (ambiguous_match)
    coded: bool = False


@dataclass
class FrameNaming:
    fit: Optional[str]  # "similarity", "homography" or None
    matrix: Optional[List[List[float]]]  # 3 x 3, ground g = (E - E0, -(N - N0)) -> pixel
    origin: Optional[Tuple[float, float]]  # (E0, N0) of that ground frame
    gsd_m: Optional[float]  # metres per pixel of the fit (at the detections' centre)
    heading_deg: Optional[float]
    explained: int
    rms_px: Optional[float]
    similarity_rms_px: Optional[float]  # of the best fit's pairs under a similarity (fits compare on it)
    rival_explained: int  # matches of the best conflicting fit (0 when none)
    rival_rms_px: Optional[float]  # similarity RMS of the best conflicting fit
    hypotheses: int
    observations: List[NamedObservation] = field(default_factory=list)
    reason: Optional[str] = None  # why the frame named nothing
    nfa: Optional[float] = None  # expected number of chance fits explaining as many detections (chance_fits)

    def names(self) -> Dict[int, str]:
        return {o.index: o.name for o in self.observations if o.name is not None}


@dataclass
class _Fit:
    kind: str
    h: np.ndarray  # 3 x 3 ground -> pixel
    pairs: Dict[int, int]  # detection -> survey point
    res: Dict[int, float]
    rms: float
    ambiguous: Dict[int, Tuple[int, ...]]  # detection -> survey points within tolerance
    scale: float  # px per ground metre of the similarity
    sim_rms: float = 0.0  # RMS (px) of the least-squares similarity on the same pairs: fits compare on it


def _refine(pairs: Dict[int, int], g: np.ndarray, z: np.ndarray, base: float, fixed: Dict[int, int], p: NamingParams) -> Optional[_Fit]:
    """Iterate fit and assignment from a coarse assignment: a similarity first, then, as matches
    allow, an affine map (``affine_min``: a tilted view's foreshortening) and a homography
    (``homography_min``: its perspective). A richer model is kept only when it explains as many."""
    if len(pairs) < 2:
        return None
    pairs = grow(pairs, g, z, base, fixed, p)
    sim = lsq_similarity(g[[pairs[i] for i in sorted(pairs)]], z[sorted(pairs)])
    tol = base + p.ground_tol_m * scale_of(sim)
    kind, h = fit_richest(pairs, g, z, p)
    if h is None:
        kind, h = "similarity", sim
    # a similarity misses a tilted view's far points: it gathers within refine_slack tolerances,
    # the affine map or homography it leads to is then held to the tolerance
    new, res, amb = assign(h, g, z, p.refine_slack * tol if kind == "similarity" else tol, fixed)
    if len(new) < len(pairs) and kind != "similarity":
        new, res, amb = assign(h, g, z, p.refine_slack * tol, fixed)
    for _ in range(6):
        if len(new) < 2:
            return None
        k, cand = fit_richest(new, g, z, p)
        if cand is None:
            break
        if k == "similarity":
            sim = cand
        pairs2, res2, amb2 = assign(cand, g, z, p.refine_slack * tol if k == "similarity" else tol, fixed)
        if len(pairs2) < len(new) and k == kind:
            break
        done = pairs2 == new and k == kind
        kind, h, new, res, amb = k, cand, pairs2, res2, amb2
        if done:
            break
    if kind != "similarity":
        sim = lsq_similarity(g[[new[i] for i in sorted(new)]], z[sorted(new)])
    if not new:
        return None
    rms = float(np.sqrt(np.mean([r * r for r in res.values()])))
    return _Fit(kind, h, new, res, rms, amb, scale_of(sim))


def _hypotheses(z: np.ndarray, g: np.ndarray, diag: float, hints: NamingHints, p: NamingParams, anchors: Dict[int, int],
                centre: Optional[Tuple[complex, complex]] = None):
    """(a, b, i, j) arrays of the similarity hypotheses, widest detection pairs first. ``centre``:
    (the image centre in px, the geotag in ground coordinates g) when the hints hold a position."""
    n, m = len(z), len(g)
    if len(anchors) >= 2:
        det_pairs = [(i, j) for i in sorted(anchors) for j in sorted(anchors) if i < j]
    else:
        det_pairs = [(i, j) for i in range(n) for j in range(i + 1, n) if abs(z[j] - z[i]) >= p.min_pair_frac * diag]
    det_pairs.sort(key=lambda ij: (-abs(z[ij[1]] - z[ij[0]]), ij))
    sa, sb = np.nonzero(~np.eye(m, dtype=bool))
    dg = g[sb] - g[sa]
    ok = np.abs(dg) > 1e-6
    sa, sb, dg = sa[ok], sb[ok], dg[ok]
    out, total = [], 0
    for i, j in det_pairs:
        if len(anchors) >= 2:
            sel = (sa == anchors[i]) & (sb == anchors[j])
        else:
            sel = np.ones(len(sa), dtype=bool)
            for d, s in ((i, sa), (j, sb)):
                if d in anchors:
                    sel &= s == anchors[d]
        a = (z[j] - z[i]) / dg
        if hints.gsd_m:
            lo, hi = 1.0 / (hints.gsd_m * (1 + hints.gsd_tolerance)), (1 + hints.gsd_tolerance) / hints.gsd_m
            sel &= (np.abs(a) >= lo) & (np.abs(a) <= hi)
        if hints.heading_deg is not None:
            want = np.exp(-1j * np.radians(hints.heading_deg))
            sel &= np.abs(np.angle(a / want)) <= np.radians(hints.heading_tolerance_deg)
        if centre is not None:  # where the fit puts the image centre, against the rough geotag
            sel &= np.abs((centre[0] - (z[i] - a * g[sa])) / np.where(np.abs(a) > 0, a, 1.0) - centre[1]) \
                <= hints.position_tolerance_m
        k = np.nonzero(sel)[0]
        if total + len(k) > p.max_hypotheses:
            k = k[: max(0, p.max_hypotheses - total)]
        if len(k):
            out.append((a[k], z[i] - a[k] * g[sa[k]], np.full(len(k), i), np.full(len(k), j)))
            total += len(k)
        if total >= p.max_hypotheses:
            break
    if not out:
        return np.zeros(0, complex), np.zeros(0, complex), np.zeros(0, int), np.zeros(0, int)
    return tuple(np.concatenate([o[c] for o in out]) for c in range(4))


def _coarse(z, g, diag, hints, p, anchors, centre=None):
    """Distinct coarse assignments, best first: list of (count, cost, {det: survey})."""
    a, b, hi, hj = _hypotheses(z, g, diag, hints, p, anchors, centre)
    tol0 = p.tol_frac * diag
    keys, counts, costs = [], [], []
    chunk = max(1, 1_000_000 // max(1, len(z) * len(g)))
    for s in range(0, len(a), chunk):
        ca, cb = a[s:s + chunk], b[s:s + chunk]
        mapped = ca[:, None] * g[None, :] + cb[:, None]  # (h, m)
        d2 = (z.real[None, :, None] - mapped.real[:, None, :]) ** 2 + (z.imag[None, :, None] - mapped.imag[:, None, :]) ** 2
        near = d2.argmin(axis=2)  # (h, n)
        dmin = np.sqrt(np.take_along_axis(d2, near[:, :, None], axis=2)[:, :, 0])
        mid = 0.5 * (z[hi[s:s + chunk]] + z[hj[s:s + chunk]])
        tol = tol0 + p.tol_rel * np.abs(z[None, :] - mid[:, None]) + p.ground_tol_m * np.abs(ca)[:, None]
        inl = dmin <= tol
        cnt = inl.sum(axis=1)
        keep = cnt >= 2  # two are explained by construction: only a third point is evidence (below)
        if keep.any():
            keys.append(np.where(inl, near, -1)[keep])
            counts.append(cnt[keep])
            costs.append(np.where(inl, dmin / tol, 0.0).sum(axis=1)[keep])
    if not keys:
        return [], len(a)
    key_arr, cnt_arr, cost_arr = np.concatenate(keys), np.concatenate(counts), np.concatenate(costs)
    # bare pairs only when too few hypotheses find a third point: a tilted view's far points lie off
    # any similarity, and growing from the pair (_grow) follows its perspective out to them
    if int((cnt_arr >= 3).sum()) >= p.refine_top:
        sel = cnt_arr >= 3
        key_arr, cnt_arr, cost_arr = key_arr[sel], cnt_arr[sel], cost_arr[sel]
    if not len(key_arr):
        return [], len(a)
    order = np.lexsort((cost_arr, -cnt_arr))  # best first; a key keeps its best hypothesis
    _, first = np.unique(key_arr[order], axis=0, return_index=True)
    rows = order[np.sort(first)][: 4 * p.refine_top + p.refine_bare]  # distinct assignments, best first
    ranked = sorted(((tuple(int(v) for v in key_arr[r]), (int(cnt_arr[r]), float(cost_arr[r]))) for r in rows),
                    key=lambda kv: (-kv[1][0], kv[1][1], kv[0]))
    return [(c, cost, {i: k for i, k in enumerate(key) if k >= 0}) for key, (c, cost) in ranked], len(a)


def _loo_outliers(best: _Fit, g: np.ndarray, z: np.ndarray, tol: float, p: NamingParams) -> set:
    """Matched detections that the fit of the others misses by more than ``loo_factor`` times the
    others' RMS (floored at ``nfa_floor_px``, at half the survey tolerance ``ground_tol_m`` and at
    ``loo_tol_share`` of the final tolerance ``tol``: three or four others fit exactly or nearly, and
    their model's extrapolation to a far point carries the perspective and relief no model of so few
    points holds, so a miss within about twice the tolerance a name is given at is no evidence): a
    point that fell near a survey point by chance, or a target moved since the survey. The worst is
    taken out and the test repeated while 4 remain. The others' model is a similarity; when a
    similarity leaves more than twice the floor (a tilted view), also an affine map (which
    extrapolates stably) of 4 or more others and, for a homography fit, a homography of 5 or more: a
    point is an outlier only when every one of those misses it."""
    out: set = set()
    tilted = best.kind != "similarity" and best.sim_rms > 2.0 * p.nfa_floor_px
    while True:
        idx = [li for li in sorted(best.pairs) if li not in out]
        if len(idx) < 4:
            return out
        worst, worst_ratio = None, p.loo_factor
        for li in idx:
            rest = {j: best.pairs[j] for j in idx if j != li}
            kinds = ["similarity"]
            if tilted and len(rest) >= 4:
                kinds += ["affine"] + (["homography"] if best.kind == "homography" and len(rest) >= 5 else [])
            ratio = math.inf
            for kind in kinds:
                h = fit_model(kind, rest, g, z)
                if h is None:
                    continue
                src, dst = as_xy(g[list(rest.values())]), as_xy(z[list(rest)])
                rms = max(float(np.sqrt(np.mean(((apply_h(h, src) - dst) ** 2).sum(axis=1)))), p.nfa_floor_px,
                          0.5 * p.ground_tol_m * best.scale, p.loo_tol_share * tol)
                miss = float(np.hypot(*(apply_h(h, as_xy(g[[best.pairs[li]]]))[0] - as_xy(z[[li]])[0])))
                ratio = min(ratio, miss / rms)
            if math.isfinite(ratio) and ratio > worst_ratio:
                worst, worst_ratio = li, ratio
        if worst is None:
            return out
        out.add(worst)


def name_points(
    pixels: Sequence[Tuple[float, float]],
    names: Sequence[str],
    ground: Sequence[Tuple[float, float]],
    image_size: Tuple[int, int],
    scores: Optional[Sequence[Optional[float]]] = None,
    ids: Optional[Sequence[Optional[str]]] = None,
    hints: NamingHints = NamingHints(),
    params: NamingParams = NamingParams(),
) -> FrameNaming:
    """Name the detections ``pixels`` (engine convention, px) of one frame of ``image_size`` (w, h)
    from the survey ``names`` / ``ground`` (E, N in a projected metric CRS). See the module doc."""
    p = params
    n = len(pixels)
    obs = [NamedObservation(i, (float(x), float(y))) for i, (x, y) in enumerate(pixels)]
    # survey sorted by name: the result never depends on the survey's order
    sorder = sorted(range(len(names)), key=lambda k: names[k])
    snames = [names[k] for k in sorder]
    gxy = np.array([ground[k] for k in sorder], dtype=float).reshape(-1, 2)
    origin = (float(gxy[:, 0].mean()), float(gxy[:, 1].mean())) if len(gxy) else (0.0, 0.0)
    g = (gxy[:, 0] - origin[0]) - 1j * (gxy[:, 1] - origin[1])
    diag = float(np.hypot(*image_size))
    by_name = {s: k for k, s in enumerate(snames)}
    anchors: Dict[int, int] = {}
    for i in range(n):
        mid = ids[i] if ids is not None else None
        if mid is not None:
            obs[i].coded = True
            obs[i].name = str(mid)  # a coded target keeps its ID, surveyed or not
            if str(mid) in by_name:
                anchors[i] = by_name[str(mid)]
    plain = [i for i in range(n) if not obs[i].coded]
    # the max_detections best plain detections (score, then position), the anchors always
    keep = sorted(plain, key=lambda i: (-(scores[i] if scores is not None and scores[i] is not None else 0.0),
                                        pixels[i][1], pixels[i][0]))[: p.max_detections]
    use = sorted(set(keep) | set(anchors), key=lambda i: (pixels[i][1], pixels[i][0], i))
    z = np.array([complex(pixels[i][0], pixels[i][1]) for i in use])
    local_anchor = {use.index(i): k for i, k in anchors.items()}
    result = FrameNaming(None, None, origin, None, None, 0, None, None, 0, None, 0, obs)

    def fail(reason: str, cands: Optional[Dict[int, Tuple[str, ...]]] = None) -> FrameNaming:
        result.reason = reason
        for i in plain:
            obs[i].reason = reason
            if cands and i in cands:
                obs[i].candidates = cands[i]
        return result

    if len(use) < 3 or len(g) < 3 or collinear(z, p.min_pair_frac * diag * 0.5):
        return fail(NOT_ENOUGH)
    centre = None
    if hints.position is not None:
        centre = (complex(image_size[0] / 2.0, image_size[1] / 2.0),
                  complex(hints.position[0] - origin[0], -(hints.position[1] - origin[1])))
    coarse, result.hypotheses = _coarse(z, g, diag, hints, p, local_anchor, centre)
    fits: List[_Fit] = []
    seen = set()
    threes = [c for c in coarse if c[0] >= 3][: p.refine_top]
    for _, _, pairs in threes + [c for c in coarse if c[0] < 3][: p.refine_bare if len(threes) < p.refine_top else 0]:
        f = _refine(pairs, g, z, p.tol_frac * diag, local_anchor, p)
        if f is None:
            continue
        if f.kind == "homography" and camera_residual(f.h, image_size) > p.max_camera_residual:
            h = fit_model("affine", f.pairs, g, z)  # no camera sees the points so: their affine map, if any
            if h is None:
                continue
            f = replace(f, kind="affine", h=h)
        pairs2, res2, amb2 = assign(f.h, g, z, p.final_tol_frac * diag + p.ground_tol_m * f.scale, local_anchor)
        if len(pairs2) < 2:
            continue
        rms = float(np.sqrt(np.mean([r * r for r in res2.values()])))
        key = tuple(sorted(pairs2.items()))
        if key in seen:
            continue
        seen.add(key)
        idx = sorted(pairs2)
        sim = lsq_similarity(g[[pairs2[i] for i in idx]], z[idx])
        sim_res = np.abs(apply_h(sim, as_xy(g[[pairs2[i] for i in idx]])) - as_xy(z[idx]))
        sim_rms = float(np.sqrt(np.mean((sim_res ** 2).sum(axis=1))))
        fits.append(_Fit(f.kind, f.h, pairs2, res2, rms, amb2, f.scale, sim_rms))
    # a homography fits any 4 points: fits are compared on the similarity of their pairs
    fits.sort(key=lambda f: (-len(f.pairs), f.sim_rms, tuple(sorted(f.pairs.items()))))
    if not fits or len(fits[0].pairs) < p.min_named:
        return fail(NOT_ENOUGH)
    best = fits[0]
    floor = max(best.sim_rms, 1.0)
    rivals = [f for f in fits[1:] if len(f.pairs) >= 3 and conflicts(best.pairs, f.pairs)
              and len(f.pairs) > len(best.pairs) - p.min_lead and f.sim_rms <= p.residual_ratio * floor]
    beaten = [f for f in fits[1:] if len(f.pairs) >= 3 and conflicts(best.pairs, f.pairs)]
    result.fit, result.matrix = best.kind, best.h.tolist()
    idx = sorted(best.pairs)
    sim = lsq_similarity(g[[best.pairs[i] for i in idx]], z[idx])  # scale and heading, also of a homography
    a = complex(sim[0, 0], sim[1, 0])
    result.gsd_m, result.heading_deg = 1.0 / abs(a), float((-np.degrees(np.angle(a))) % 360.0)
    result.explained, result.rms_px, result.similarity_rms_px = len(best.pairs), best.rms, best.sim_rms
    if beaten:
        top = beaten[0]
        result.rival_explained, result.rival_rms_px = len(top.pairs), top.sim_rms
    if best.rms > p.max_rms_frac * diag + p.ground_tol_m * best.scale:
        return fail(OVER_BUDGET)
    result.nfa = fit_chance(best, g, z, len(use), diag, p, result.hypotheses)
    if result.nfa > p.max_nfa:
        return fail(NOT_ENOUGH, {i: (snames[best.pairs[li]],) for li, i in enumerate(use) if li in best.pairs})
    mapped = apply_h(best.h, as_xy(g))
    outliers = _loo_outliers(best, g, z, p.final_tol_frac * diag, p)
    contested_by_rivals = disputed(best.pairs, rivals)
    # a detection the fit leaves out, near a point it gave to another detection: which one is it?
    reach = p.rival_factor * (p.final_tol_frac * diag + p.ground_tol_m * best.scale)
    contested: Dict[int, set] = {}
    for li, k in best.pairs.items():
        for lj in range(len(use)):
            if lj not in best.pairs and abs(z[lj] - complex(*mapped[k])) <= reach:
                contested.setdefault(li, set()).add(k)
                contested.setdefault(lj, set()).add(k)
    for li, i in enumerate(use):
        if obs[i].coded:
            if li in best.pairs:
                obs[i].residual_px = best.res[li]
            continue
        cands = {best.pairs[li]} if li in best.pairs else set()
        cands |= contested.get(li, set())
        for f in rivals:
            if li in f.pairs:
                cands.add(f.pairs[li])
        if li in best.ambiguous:
            cands.update(best.ambiguous[li])
        if li not in best.pairs:
            obs[i].reason = AMBIGUOUS if len(cands) > 0 else UNMATCHED
        elif li in contested_by_rivals or len(cands) > 1 or li in contested:  # a rival fit names it otherwise
            obs[i].reason = AMBIGUOUS
        elif li in outliers:
            obs[i].reason = OUTLIER
        else:
            obs[i].name = snames[best.pairs[li]]
            obs[i].residual_px = best.res[li]
            continue
        obs[i].candidates = tuple(sorted(snames[k] for k in cands))
        if best.pairs.get(li) is not None:
            k = best.pairs[li]
            obs[i].residual_px = float(np.hypot(*(mapped[k] - pixels[i])))
    for i in plain:
        if i not in use:
            obs[i].reason = UNMATCHED  # beyond max_detections
    if not any(o.name for o in obs if not o.coded):
        result.reason = AMBIGUOUS if rivals else result.reason
    return result
