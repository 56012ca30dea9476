"""Which detection is which GCP in one frame: a robust fit of the predicted to the detected
positions (translations and similarities scored by how many GCPs they explain), leave-one-out
checks, and coded targets tied by their decoded ID first."""

import math
from typing import Dict, List, Optional, Sequence

import numpy as np
from scipy.optimize import linear_sum_assignment

from ..camera import relative_radii
from ..coded import gcp_name


def fit_similarity(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Least-squares 2D similarity dst ~ A @ src + t as a 2 x 3 matrix (translation only for one point)."""
    src, dst = np.asarray(src, float).reshape(-1, 2), np.asarray(dst, float).reshape(-1, 2)
    if len(src) == 1:
        return np.array([[1.0, 0.0, dst[0, 0] - src[0, 0]], [0.0, 1.0, dst[0, 1] - src[0, 1]]])
    ms, md = src.mean(axis=0), dst.mean(axis=0)
    s, d = src - ms, dst - md
    den = float((s * s).sum())
    if den <= 1e-12:
        return np.array([[1.0, 0.0, md[0] - ms[0]], [0.0, 1.0, md[1] - ms[1]]])
    a = float((s[:, 0] * d[:, 0] + s[:, 1] * d[:, 1]).sum()) / den
    b = float((s[:, 0] * d[:, 1] - s[:, 1] * d[:, 0]).sum()) / den
    m = np.array([[a, -b], [b, a]])
    t = md - m @ ms
    return np.hstack([m, t[:, None]])


def _apply(model: np.ndarray, pts: np.ndarray) -> np.ndarray:
    return pts @ model[:, :2].T + model[:, 2]


def similarity_bound(uv: np.ndarray, shifts: np.ndarray) -> np.ndarray:
    """Per point, how far (px) a similarity fitted to all points can miss it under the pose errors:
    each error's shift field minus its best similarity, root-sum-square over the errors."""
    out = np.zeros(len(uv))
    if len(uv) < 3:
        return out
    for row in np.nan_to_num(shifts):
        model = fit_similarity(uv, uv + row)
        res = uv + row - _apply(model, uv)
        out += (res ** 2).sum(axis=1)
    return np.sqrt(out)


def _assign(pred: np.ndarray, tol: np.ndarray, cxy: np.ndarray, allowed: np.ndarray):
    """One-to-one assignment of predictions to candidates within tolerances: ({gcp: cand}, cost)."""
    d = np.hypot(pred[:, None, 0] - cxy[None, :, 0], pred[:, None, 1] - cxy[None, :, 1]) / tol[:, None]
    ok = (d <= 1.0) & allowed
    if not ok.any():
        return {}, 0.0
    big = 1e6
    rows, cols = linear_sum_assignment(np.where(ok, d * d, big))
    pairs = {int(i): int(j) for i, j in zip(rows, cols) if ok[i, j]}
    return pairs, float(sum(d[i, j] ** 2 for i, j in pairs.items()))


MAX_PAIRS = 40


def _leave_one_out(assign: Dict[int, int], uv: np.ndarray, cxy: np.ndarray, sim_tol: np.ndarray, reason: str,
                   reasons: Dict[int, List[str]]) -> None:
    """While some tied GCP is not where a similarity fit of the others puts it (farther than twice
    its tolerance), the worst such one leaves ``assign`` (in place) with ``reason``; the test
    runs again on the rest. Needs three ties."""
    while len(assign) >= 3:
        keys = sorted(assign)
        src = np.array([uv[i] for i in keys])
        dst = np.array([cxy[assign[i]] for i in keys])
        misses = []
        for n in range(len(keys)):
            others = [q for q in range(len(keys)) if q != n]
            loo = fit_similarity(src[others], dst[others])
            misses.append(float(np.hypot(*(dst[n] - _apply(loo, src[n:n + 1])[0]))) / (2.0 * sim_tol[keys[n]]))
        worst = int(np.argmax(misses))
        if misses[worst] <= 1.0:
            break
        reasons.setdefault(assign.pop(keys[worst]), []).append(reason)


def _fit_summary(assign: Dict[int, int], uv: np.ndarray, cxy: np.ndarray, fit: dict) -> np.ndarray:
    """The similarity of the tied predictions to their detections (the fit summary, in place)."""
    keys = sorted(assign)
    src = np.array([uv[i] for i in keys])
    dst = np.array([cxy[assign[i]] for i in keys])
    model = fit_similarity(src, dst)
    res = np.hypot(*(dst - _apply(model, src)).T)
    fit.update(model="similarity" if len(assign) >= 2 else "translation", inliers=len(assign),
               rms_px=float(np.sqrt((res ** 2).mean())), scale=float(math.hypot(model[0, 0], model[1, 0])),
               rotation_deg=float(math.degrees(math.atan2(model[1, 0], model[0, 0]))),
               shift_px=[float(v) for v in (dst - src).mean(axis=0)])
    return model


def associate_coded(names: Sequence[str], idx: np.ndarray, uv: np.ndarray, radii: np.ndarray, shifts: np.ndarray,
                    tol0: Sequence[float], cands: list, gcp_pattern: str = "GCP{id}",
                    id_mapping: Optional[Dict[int, str]] = None):
    """Tie coded candidates to GCPs by their decoded ID first (``coded.gcp_name`` with the
    pattern and mapping), then check the position.

    ``names`` every GCP's name; ``uv``, ``radii`` every GCP's prediction and full search radius
    (global arrays); ``idx`` the GCPs searched in this frame, with ``shifts`` (7, len(idx), 2)
    and ``tol0`` for them. A code that names no surveyed GCP is ``unmatched_detection``; one
    whose GCP is not predicted here, or lies outside its GCP's window, or that a similarity fit
    of the frame's other coded observations does not put where it is, is ``code_far_from_survey``
    (tied to the GCP it names, for review); a code found twice in its GCP's window is
    ``ambiguous_match`` both times. Returns ({position in idx: candidate}, {candidate: [reasons]},
    fit summary, {candidate: GCP index its code names}).
    """
    fit = {"model": None, "inliers": 0, "rms_px": None, "scale": None, "rotation_deg": None, "shift_px": None}
    local = {int(g): q for q, g in enumerate(idx)}
    lookup = {n: g for g, n in enumerate(names)}
    reasons: Dict[int, List[str]] = {}
    named: Dict[int, int] = {}
    per: Dict[int, List[int]] = {}
    for j, c in enumerate(cands):
        g = lookup.get(gcp_name(c.marker_id, gcp_pattern, id_mapping)) if c.marker_id is not None else None
        if g is None:
            reasons[j] = ["unmatched_detection"]
            continue
        named[j] = g
        d = math.hypot(c.x - uv[g, 0], c.y - uv[g, 1])
        if g not in local or not d <= radii[g]:  # NaN (behind the camera) is far too
            reasons[j] = ["code_far_from_survey"]
            continue
        per.setdefault(g, []).append(j)
    assign: Dict[int, int] = {}
    for g, js in per.items():
        if len(js) > 1:
            for j in js:
                reasons[j] = ["ambiguous_match"]
        else:
            assign[local[g]] = js[0]
    if not assign:
        return assign, reasons, fit, named
    cxy = np.array([(c.x, c.y) for c in cands])
    sub = uv[np.asarray(idx, dtype=int)]
    sim_tol = np.asarray(tol0, dtype=float) + similarity_bound(sub, shifts) + 2.0
    _leave_one_out(assign, sub, cxy, sim_tol, "code_far_from_survey", reasons)
    _fit_summary(assign, sub, cxy, fit)
    return assign, reasons, fit, named


def associate_frame(uv: np.ndarray, radii: np.ndarray, shifts: np.ndarray, tol0: Sequence[float], cands: list,
                    weak: Optional[Sequence[bool]] = None):
    """Tie the candidates of one frame to its predicted GCPs; see the module docstring.

    ``uv`` (m, 2) predictions, ``radii`` their full search radii, ``shifts`` (7, m, 2) the pose
    errors' pixel shifts, ``tol0`` each point's base tolerance (px), ``cands`` frame candidates;
    ``weak[j]`` marks a candidate the gate doubts (low confidence...): it takes no part in the
    fit, but is tied to a GCP the fit leaves without a strong one when it lies where the fit puts it.
    Returns ({gcp index: candidate index}, {candidate index: [reason codes]}, fit summary).
    Candidates not in the assignment are returned with their reason (``frame_fit_outlier`` with
    the GCP they were closest to, or ``unassigned_detection``) in the reasons map.
    """
    m, k = len(uv), len(cands)
    fit = {"model": None, "inliers": 0, "rms_px": None, "scale": None, "rotation_deg": None, "shift_px": None}
    if k == 0 or m == 0:
        return {}, {j: ["unassigned_detection"] for j in range(k)}, fit
    cxy = np.array([(c.x, c.y) for c in cands])
    dist = np.hypot(uv[:, None, 0] - cxy[None, :, 0], uv[:, None, 1] - cxy[None, :, 1])
    reach = dist <= radii[:, None]
    weak_mask = np.array([bool(v) for v in weak]) if weak is not None else np.zeros(k, dtype=bool)
    allowed = reach & ~weak_mask[None, :]
    tol0 = np.asarray(tol0, dtype=float)
    sim_tol = tol0 + similarity_bound(uv, shifts) + 2.0
    pairs = sorted(zip(*np.nonzero(allowed)), key=lambda p: (dist[p], p))[:MAX_PAIRS]
    models = []
    for i, j in pairs:  # translations: the error at GCP i is known; the others keep their differential radius
        model = fit_similarity(uv[i:i + 1], cxy[j:j + 1])
        tol = relative_radii(shifts, i) + tol0
        assign, cost = _assign(_apply(model, uv), tol, cxy, allowed)
        if assign.get(i) == j:
            models.append((len(assign), -cost, "translation", model, assign))
    for a in range(len(pairs)):
        for b in range(a + 1, len(pairs)):
            (i1, j1), (i2, j2) = pairs[a], pairs[b]
            if i1 == i2 or j1 == j2 or math.hypot(*(uv[i1] - uv[i2])) < 2.0 * max(tol0[i1], tol0[i2]):
                continue
            model = fit_similarity(uv[[i1, i2]], cxy[[j1, j2]])
            scale, rot = math.hypot(model[0, 0], model[1, 0]), math.degrees(math.atan2(model[1, 0], model[0, 0]))
            if not 0.6 < scale < 1.6 or abs(rot) > 45.0:
                continue
            assign, cost = _assign(_apply(model, uv), sim_tol, cxy, allowed)
            if assign.get(i1) == j1 and assign.get(i2) == j2:
                models.append((len(assign), -cost, "similarity", model, assign))
    reasons: Dict[int, List[str]] = {}
    if not models:
        for j in range(k):
            reasons[j] = ["frame_fit_outlier"] if allowed[:, j].any() else ["unassigned_detection"]
        return {}, reasons, fit
    models.sort(key=lambda t: (-t[0], -t[1], t[2]))
    best = models[0]
    assign = dict(best[4])
    _leave_one_out(assign, uv, cxy, sim_tol, "frame_fit_outlier", reasons)
    model = _fit_summary(assign, uv, cxy, fit)
    # A second fit explaining as many GCPs in another way makes the changed observations ambiguous.
    for other in models[1:]:
        if other[0] < best[0]:
            break
        if other[4] != best[4] and other[1] >= best[1] - 1.0:
            for i, j in best[4].items():
                if other[4].get(i) != j:
                    reasons.setdefault(j, []).append("ambiguous_match")
            for i, j in other[4].items():
                if best[4].get(i) != j and j not in assign.values():
                    reasons.setdefault(j, []).append("ambiguous_match")
    # Weak candidates where the fit puts a GCP that has no strong one: tied, for review (the gate's reason).
    placed = _apply(model, uv)
    tol = sim_tol if len(assign) >= 2 else relative_radii(shifts, sorted(assign)[0]) + tol0
    for i in range(m):
        if i in assign:
            continue
        d = np.hypot(cxy[:, 0] - placed[i, 0], cxy[:, 1] - placed[i, 1])
        options = [j for j in np.argsort(d) if weak_mask[j] and d[j] <= tol[i] and j not in assign.values()]
        if options:
            assign[i] = int(options[0])
    taken = set(assign.values())
    for j in range(k):
        if j in taken or j in reasons:
            continue
        reasons[j] = ["frame_fit_outlier"] if allowed[:, j].any() else ["unassigned_detection"]
    return assign, reasons, fit
