"""The pieces the sub-pixel centre fits share: Gauss-Newton least squares on image intensities.

A refined centre (:class:`Refined`), the cubic-spline interpolant of a patch at continuous
coordinates with its gradient (:class:`Spline`), the pixel offsets of a disc, the neighbourhood
of a point, a small linear solve without LAPACK, one Gauss-Newton step and the centre's standard
error (residual variance times the inverse normal matrix, as a single radial 1-sigma value in
pixels). Used by :mod:`refine` and :mod:`shadow_fit`.
"""

from dataclasses import dataclass
from typing import Optional

import numpy as np
from scipy.ndimage import map_coordinates, spline_filter


@dataclass
class Refined:
    x: float
    y: float
    sigma_px: Optional[float]
    converged: bool
    symmetry: Optional[float] = None  # 1 - normalised residual energy; 1.0 is perfectly symmetric
    shadow: Optional[np.ndarray] = None  # shadowed_centre: the shadow's parameters (see _shadow_terms)


GRADIENT_STEP = 0.25  # px, of the central differences the refinements take their gradients from


class Spline:
    """Cubic-spline interpolation of a patch at continuous coordinates (pixel centres at +0.5).

    Full floating-point precision: OpenCV's remap quantises positions to 1/32 px, which would
    put a floor of about 0.03 px under every centre.
    """

    def __init__(self, patch: np.ndarray):
        self.coeffs = spline_filter(patch.astype(np.float64), order=3, mode="mirror")

    def __call__(self, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
        return map_coordinates(self.coeffs, [ys - 0.5, xs - 0.5], order=3, mode="mirror", prefilter=False)

    def many(self, points) -> list:
        """The interpolant at several sets of points [(xs, ys), ...], in one pass (the refinements
        call it thousands of times on a few hundred points: the per-call cost is most of it)."""
        xs = np.concatenate([p[0] for p in points])
        ys = np.concatenate([p[1] for p in points])
        return np.split(self(xs, ys), np.cumsum([len(p[0]) for p in points])[:-1])

    def with_gradient(self, xs: np.ndarray, ys: np.ndarray, h: float = GRADIENT_STEP):
        """(values, gx, gy): the gradient by central differences of the interpolant itself, so
        Gauss-Newton sees a consistent model."""
        v, xp, xm, yp, ym = self.many([(xs, ys), (xs + h, ys), (xs - h, ys), (xs, ys + h), (xs, ys - h)])
        return v, (xp - xm) / (2 * h), (yp - ym) / (2 * h)


def disc_offsets(radius: float, half: bool):
    r = int(np.ceil(radius))
    v, u = np.mgrid[-r:r + 1, -r:r + 1].astype(np.float64)
    keep = (u * u + v * v <= radius * radius)
    if half:  # one of each (u, -u) pair, and not the centre
        keep &= (v > 0) | ((v == 0) & (u > 0))
    return u[keep], v[keep]


def neighbourhood(grey: np.ndarray, x: float, y: float, reach: float):
    """A float32 copy of the neighbourhood of (x, y) and its origin, clipped to the image."""
    h, w = grey.shape
    r = int(np.ceil(reach)) + 4
    x0, y0 = max(0, int(x) - r), max(0, int(y) - r)
    x1, y1 = min(w, int(x) + r + 1), min(h, int(y) + r + 1)
    return np.ascontiguousarray(grey[y0:y1, x0:x1], dtype=np.float32), x0, y0


def small_solve(a: np.ndarray, b: np.ndarray) -> Optional[np.ndarray]:
    """x with a x = b for a small square system (Gaussian elimination with partial pivoting), or None
    when ``a`` is singular. LAPACK through OpenBLAS can take milliseconds on a 7x7 system when its
    threads compete with the tile workers for the cores; the refinements solve thousands of them."""
    n = a.shape[0]
    if n == 2 and np.ndim(b) == 1:
        det = a[0, 0] * a[1, 1] - a[0, 1] * a[1, 0]
        if abs(det) <= 1e-13 * max(1e-300, float(np.abs(a).max()) ** 2):
            return None
        return np.array([(a[1, 1] * b[0] - a[0, 1] * b[1]) / det, (a[0, 0] * b[1] - a[1, 0] * b[0]) / det])
    m = np.concatenate([np.array(a, dtype=np.float64), np.array(b, dtype=np.float64).reshape(n, -1)], axis=1)
    scale = float(np.abs(m[:, :n]).max()) or 1.0
    for k in range(n):
        piv = k + int(np.argmax(np.abs(m[k:, k])))
        if abs(m[piv, k]) <= 1e-13 * scale:
            return None
        if piv != k:
            m[[k, piv]] = m[[piv, k]]
        m[k + 1:] -= np.outer(m[k + 1:, k] / m[k, k], m[k])
    x = np.zeros((n, m.shape[1] - n))
    for k in range(n - 1, -1, -1):
        x[k] = (m[k, n:] - m[k, k + 1:n] @ x[k + 1:]) / m[k, k]
    return x.reshape(np.shape(b)) if np.ndim(b) == 1 else x


def normal_step(jac: np.ndarray, res: np.ndarray):
    normal = jac.T @ jac
    step = small_solve(normal, jac.T @ res)
    if step is None:
        return None, None
    return -step, normal


def centre_sigma(res: np.ndarray, normal: np.ndarray, n_params: int) -> Optional[float]:
    dof = res.size - n_params
    if dof <= 0:
        return None
    var = float(res @ res) / dof
    inv = small_solve(normal, np.eye(normal.shape[0]))
    if inv is None:
        return None
    cov = var * inv
    return float(np.sqrt(max(cov[0, 0], 0.0) + max(cov[1, 1], 0.0)))
