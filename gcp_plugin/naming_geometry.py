"""The maps of naming by geometry between the ground plane and a frame's pixels (3 x 3 matrices).

Ground points are complex numbers ``g = (E - E0) - i (N - N0)`` (so a real camera keeps orientation),
pixels complex ``z = x + i y``. A similarity ``z = a g + b``, an affine map and a homography are
fitted by least squares (:func:`fit_model`), checked to keep orientation with a sane anisotropy
(:func:`orientation_ok`), and detections are paired one-to-one with the mapped survey (:func:`assign`).
A fit grows from a few pairs, the nearest detection first (:func:`grow`). ``p`` is a
:class:`naming.NamingParams`.
"""

from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from .opencv import cv2


def apply_h(h: np.ndarray, pts: np.ndarray) -> np.ndarray:
    q = pts @ h[:, :2].T + h[:, 2]
    return q[:, :2] / q[:, 2:3]


def sim_h(a: complex, b: complex) -> np.ndarray:
    return np.array([[a.real, -a.imag, b.real], [a.imag, a.real, b.imag], [0.0, 0.0, 1.0]])


def lsq_similarity(g: np.ndarray, z: np.ndarray) -> np.ndarray:
    gc, zc = g - g.mean(), z - z.mean()
    a = complex(np.vdot(gc, zc) / max(float(np.vdot(gc, gc).real), 1e-12))
    return sim_h(a, complex(z.mean() - a * g.mean()))


def orientation_ok(h: np.ndarray, g: np.ndarray) -> bool:
    """A homography's Jacobian keeps orientation and a sane anisotropy over the matched points."""
    for p in g:
        x, y = p.real, p.imag
        w = h[2, 0] * x + h[2, 1] * y + h[2, 2]
        if w <= 0:
            return False
        u = (h[0, 0] * x + h[0, 1] * y + h[0, 2]) / w
        v = (h[1, 0] * x + h[1, 1] * y + h[1, 2]) / w
        j = np.array([[h[0, 0] - u * h[2, 0], h[0, 1] - u * h[2, 1]], [h[1, 0] - v * h[2, 0], h[1, 1] - v * h[2, 1]]]) / w
        s = np.linalg.svd(j, compute_uv=False)
        if np.linalg.det(j) <= 0 or s[1] <= 0 or s[0] / s[1] > 4.0:
            return False
    return True


FOCAL_RANGE = (0.3, 4.0)  # focal lengths tried by camera_residual, in image widths (a 118 deg to 14 deg field of view)


def camera_residual(h: np.ndarray, size: Tuple[int, int]) -> float:
    """How far a ground -> pixel homography is from a pinhole camera over the ground plane with square
    pixels, no skew and its principal point at the centre of an image of ``size`` (w, h): with
    ``r_k = K^-1 h_k`` for the first two columns, a camera has ``r1 . r2 = 0`` and ``|r1| = |r2|``. The
    result is the least, over focal lengths in :data:`FOCAL_RANGE`, of the larger of
    ``|cos(r1, r2)|`` and ``|1 - |r2| / |r1||``: 0 for a camera, well above it for a homography bent to
    fit points no camera sees that way (a wrong assignment of five points). Near nadir every focal
    length fits. The ground frame's scale, rotation, mirror and origin do not change it."""
    t = np.array([[1.0, 0.0, -size[0] / 2.0], [0.0, 1.0, -size[1] / 2.0], [0.0, 0.0, 1.0]])
    m = t @ np.asarray(h, dtype=np.float64)
    m = m / max(float(np.linalg.norm(m[:, :2])), 1e-300)
    f = np.geomspace(FOCAL_RANGE[0] * size[0], FOCAL_RANGE[1] * size[0], 240)[:, None]
    r1 = np.concatenate([m[:2, 0][None, :] / f, np.full_like(f, m[2, 0])], axis=1)
    r2 = np.concatenate([m[:2, 1][None, :] / f, np.full_like(f, m[2, 1])], axis=1)
    n1, n2 = np.linalg.norm(r1, axis=1), np.linalg.norm(r2, axis=1)
    cos = np.abs((r1 * r2).sum(axis=1)) / np.maximum(n1 * n2, 1e-300)
    err = np.maximum(cos, np.abs(1.0 - n2 / np.maximum(n1, 1e-300)))
    return float(err.min())


def as_xy(z: np.ndarray) -> np.ndarray:
    return np.stack([z.real, z.imag], axis=1)


def assign(h: np.ndarray, g: np.ndarray, z: np.ndarray, tol: float, fixed: Dict[int, int]):
    """One-to-one assignment of detections to mapped survey points within ``tol`` (nearest pairs
    first); detections with a second survey point within ``tol`` are reported as ambiguous."""
    mapped = apply_h(h, as_xy(g))
    mz = mapped[:, 0] + 1j * mapped[:, 1]
    d = np.abs(z[:, None] - mz[None, :])
    pairs, used = dict(fixed), set(fixed.values())
    ambiguous: Dict[int, Tuple[int, ...]] = {}
    order = sorted(((float(d[i, k]), i, k) for i, k in zip(*np.nonzero(d <= tol))), key=lambda t: t)
    for _dist, i, k in order:
        if i in pairs or k in used:
            continue
        pairs[i] = k
        used.add(k)
        close = tuple(int(c) for c in np.nonzero(d[i] <= tol)[0] if c != k)
        if close:
            ambiguous[i] = close
    res = {i: float(d[i, k]) for i, k in pairs.items()}
    return pairs, res, ambiguous


def scale_of(h: np.ndarray) -> float:
    return float(np.hypot(h[0, 0], h[1, 0]))


def lsq_affine(g: np.ndarray, z: np.ndarray) -> Optional[np.ndarray]:
    """Least-squares affine map of ground ``g`` onto pixels ``z`` (3 x 3), None when degenerate."""
    src = np.column_stack([as_xy(g), np.ones(len(g))])
    sol, _, rank, _ = np.linalg.lstsq(src, as_xy(z), rcond=None)
    if rank < 3:
        return None
    return np.vstack([sol.T, [0.0, 0.0, 1.0]])


def fit_model(kind: str, pairs: Dict[int, int], g: np.ndarray, z: np.ndarray) -> Optional[np.ndarray]:
    idx = sorted(pairs)
    src, dst = g[[pairs[i] for i in idx]], z[idx]
    if kind == "similarity":
        return lsq_similarity(src, dst)
    if kind == "affine":
        h = lsq_affine(src, dst)
    else:
        h, _ = cv2.findHomography(as_xy(src).astype(np.float64), as_xy(dst).astype(np.float64), 0)
    return h if h is not None and orientation_ok(h, src) else None


def kind_for(count: int, p, homography_min: Optional[int] = None) -> str:
    if count >= (homography_min or p.homography_min):
        return "homography"
    return "affine" if count >= p.affine_min else "similarity"


def fit_richest(pairs: Dict[int, int], g: np.ndarray, z: np.ndarray, p, homography_min: Optional[int] = None):
    """(kind, matrix) of the richest model the pairs allow that keeps orientation, down to a similarity."""
    want = kind_for(len(pairs), p, homography_min)
    for kind in dict.fromkeys((want, "affine" if want == "homography" else want, "similarity")):
        if kind == "affine" and len(pairs) < p.affine_min:
            continue
        h = fit_model(kind, pairs, g, z)
        if h is not None:
            return kind, h
    return None, None


def grow(pairs: Dict[int, int], g: np.ndarray, z: np.ndarray, base: float, fixed: Dict[int, int], p) -> Dict[int, int]:
    """Grow an assignment one detection at a time, the nearest to the matched ones first: the model of
    the pairs so far (similarity, affine map, homography as they allow) predicts it within the
    tolerance plus ``grow_rel`` of its distance from them. A fit extrapolates little at each step, so a
    tilted view's perspective is followed out to its far points. Pairs that the model no longer
    explains are not kept."""
    pairs = dict(pairs)
    for _ in range(len(z)):
        # four pairs fix a homography: no check of its own, but it extrapolates a perspective where an
        # affine map does not; what it gathers is checked by the fits that follow
        kind, h = fit_richest(pairs, g, z, p, homography_min=4)
        if h is None:
            break
        tol = base + p.ground_tol_m * scale_of(h if kind == "similarity" else lsq_similarity(
            g[[pairs[i] for i in sorted(pairs)]], z[sorted(pairs)]))
        mapped = apply_h(h, as_xy(g))
        mz = mapped[:, 0] + 1j * mapped[:, 1]
        used = set(pairs.values())
        matched = z[sorted(pairs)]
        best = None
        for i in range(len(z)):
            if i in pairs:
                continue
            reach = float(np.abs(matched - z[i]).min())
            d = np.abs(mz - z[i])
            for k in np.argsort(d, kind="stable"):
                if int(k) in used:
                    continue
                if d[k] <= tol + p.grow_rel * reach and (best is None or (reach, i) < best[:2]):
                    best = (reach, i, int(k))
                break
        if best is None:
            break
        pairs[best[1]] = best[2]
    return pairs


def disputed(best: Dict[int, int], rivals: Sequence) -> set:
    """The detections of ``best`` that a rival names otherwise: it gives the detection another point,
    or gives the detection's point to another detection (``rivals``: fits with ``pairs``). The others keep their names: every fit
    about as good agrees on them (a loose survey lets two close points swap, not the whole frame)."""
    out = set()
    for f in rivals:
        owner = {k: li for li, k in f.pairs.items()}
        for li, k in best.items():
            if f.pairs.get(li, k) != k or owner.get(k, li) != li:
                out.add(li)
    return out


def conflicts(a: Dict[int, int], b: Dict[int, int]) -> bool:
    inv = {k: i for i, k in a.items()}
    return any((i in a and a[i] != k) or (k in inv and inv[k] != i) for i, k in b.items())


def collinear(z: np.ndarray, tol: float) -> bool:
    pts = as_xy(z) - as_xy(z).mean(axis=0)
    s = np.linalg.svd(pts, compute_uv=False)
    return len(s) < 2 or s[1] / np.sqrt(len(z)) <= tol
