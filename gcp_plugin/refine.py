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

from .match import SCALE_TIE, Candidate, disc_kernel, disc_mask, local_norm


@dataclass
class Refined:
    x: float
    y: float
    sigma_px: Optional[float]
    converged: bool
    symmetry: Optional[float] = None  # 1 - normalised residual energy; 1.0 is perfectly symmetric
    shadow: Optional[np.ndarray] = None  # shadowed_centre: the shadow's parameters (see _shadow_terms)


GRADIENT_STEP = 0.25  # px, of the central differences the refinements take their gradients from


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


def _solve(jac: np.ndarray, res: np.ndarray):
    normal = jac.T @ jac
    step = small_solve(normal, jac.T @ res)
    if step is None:
        return None, None
    return -step, normal


def _sigma(res: np.ndarray, normal: np.ndarray, n_params: int) -> Optional[float]:
    dof = res.size - n_params
    if dof <= 0:
        return None
    var = float(res @ res) / dof
    inv = small_solve(normal, np.eye(normal.shape[0]))
    if inv is None:
        return None
    cov = var * inv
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
        a, gax, gay = img.with_gradient(cx + u, cy + v)
        b, gbx, gby = img.with_gradient(cx - u, cy - v)
        res = a - b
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
    a, b = img.many([(cx + u, cy + v), (cx - u, cy - v)])
    res = a - b
    energy = float(np.sum((a - a.mean()) ** 2) + np.sum((b - b.mean()) ** 2))
    symmetry = 1.0 - float(res @ res) / energy if energy > 0 else 0.0
    return Refined(cx + ox, cy + oy, _sigma(res, normal, 2), converged, symmetry)


# A cast shadow across a point-symmetric target: the image is the symmetric pattern times a shadow
# factor S(p) = 1 - depth * L((t - offset) / width) [* L((offset + band - t) / width)], with L the
# logistic and t = n . (p - c) - bend (m . (p - c))^2: one soft edge, straight or gently bent (a tree's
# or a person's outline), or a band between two such edges (a pole's shadow). Then
# I(c + u) S(c - u) = I(c - u) S(c + u) for every pair, whatever the pattern: the centre is fitted
# with the shadow (Levenberg-Marquardt over centre, depth, angle, offset, width, bend and band, the
# shadow's derivatives analytic), started from the best of a grid. Only what the model explains is trusted (gate: shadow hits
# need a tighter sigma and symmetry).
SHADOW_ANGLES = np.arange(0.0, 360.0, 15.0)
SHADOW_DEPTHS = (0.3, 0.5)
SHADOW_WIDTH = 1.5  # px, the starting softness of the shadow edge (penumbra and blur)
SHADOW_BANDS = (3.0, 6.0, 10.0)  # px, the band widths the band model starts from


def _logistic(t):
    from scipy.special import expit

    return expit(t)


def _shadow_terms(dx, dy, p, derivatives: bool = True):
    """Shadow factor S at offsets (dx, dy) from the centre, and its derivatives by the shadow's
    parameters (depth, angle, offset, width, bend[, band]), as an (n_params - 2, N) array (None
    without ``derivatives``)."""
    depth, angle, offset, width, bend = p[2:7]
    w = max(width, 0.2)
    c, s = math.cos(angle), math.sin(angle)
    across = c * dx + s * dy
    along = -s * dx + c * dy
    t = across - bend * along * along
    z1 = (t - offset) / w
    l1 = _logistic(z1)
    if not derivatives:
        cover = l1 * _logistic((offset + max(p[7], 0.5) - t) / w) if p.size > 7 else l1
        return 1.0 - depth * cover, None
    d1 = l1 * (1.0 - l1) / w  # dL1/dt
    dt_angle = along + 2.0 * bend * along * across
    dt_bend = -along * along
    if p.size > 7:
        band = max(p[7], 0.5)
        z2 = (offset + band - t) / w
        l2 = _logistic(z2)
        d2 = l2 * (1.0 - l2) / w  # dL2/d(offset + band - t)
        cover = l1 * l2
        dc_dt = d1 * l2 - l1 * d2
        dc_offset = -d1 * l2 + l1 * d2
        dc_width = -d1 * z1 * l2 - l1 * d2 * z2
        dc_band = l1 * d2
    else:
        cover = l1
        dc_dt = d1
        dc_offset = -d1
        dc_width = -d1 * z1
        dc_band = None
    rows = [-cover, -depth * dc_dt * dt_angle, -depth * dc_offset, -depth * dc_width, -depth * dc_dt * dt_bend]
    if dc_band is not None:
        rows.append(-depth * dc_band)
    return 1.0 - depth * cover, np.array(rows)


class _ShadowModel:
    """Residuals of the shadowed-symmetry model over the half-disc pairs, caching the image samples
    (they depend on the centre only; the shadow factors depend on the offsets from it only)."""

    def __init__(self, img, u, v, scale):
        self.img, self.u, self.v, self.scale = img, u, v, scale
        self.du, self.dv = np.concatenate([-u, u]), np.concatenate([-v, v])  # both sides' offsets, one pass
        self.cache = {}

    def samples(self, cx, cy):
        self._fill([(cx, cy)])
        return self.cache[(cx, cy)]

    def _fill(self, centres):
        """Samples about every centre not cached yet, in one interpolation pass."""
        missing = [c for c in dict.fromkeys(centres) if c not in self.cache]
        if not missing:
            return
        if len(self.cache) + len(missing) > 64:
            self.cache = {c: self.cache[c] for c in centres if c in self.cache}
        sides = self.img.many([pts for cx, cy in missing
                               for pts in ((cx + self.u, cy + self.v), (cx - self.u, cy - self.v))])
        for k, c in enumerate(missing):
            self.cache[c] = (sides[2 * k], sides[2 * k + 1])

    def pairs(self, p):
        """(a, b): each side of every pair times the other side's shadow factor (equal when the model
        holds), both divided by the pair's rms factor (see jacobian): a pair the model puts in shadow
        on both sides weighs what it would in the sun."""
        a, b = self.samples(p[0], p[1])
        factor = _shadow_terms(self.du, self.dv, p, derivatives=False)[0]
        s_minus, s_plus = factor[:a.size], factor[a.size:]
        rms = np.sqrt(0.5 * (s_minus * s_minus + s_plus * s_plus))
        return a * s_minus / rms, b * s_plus / rms

    def __call__(self, p):
        a, b = self.pairs(p)
        return (a - b) / (self.scale * math.sqrt(2.0))

    def jacobian(self, p, h: float = 1e-3):
        """Residuals and their Jacobian: the centre by differences of the image samples, the shadow's
        parameters analytically. Each residual is divided by sqrt(S(c-u)^2 + S(c+u)^2) (its noise, in
        the pattern's own units): unweighted, a deep shadow over the whole disc or a band along the
        centre would shrink the residuals it covers and win without explaining anything."""
        self._fill([(p[0], p[1]), (p[0] + h, p[1]), (p[0], p[1] + h)])
        a, b = self.samples(p[0], p[1])
        factor, terms = _shadow_terms(self.du, self.dv, p)
        n = a.size
        s_minus, j_minus, s_plus, j_plus = factor[:n], terms[:, :n], factor[n:], terms[:, n:]
        norm = np.sqrt(s_minus * s_minus + s_plus * s_plus)
        num = a * s_minus - b * s_plus
        res = num / (self.scale * norm)
        jac = np.empty((res.size, p.size))
        for k in (0, 1):
            q = [p[0], p[1]]
            q[k] += h
            ah, bh = self.samples(q[0], q[1])
            jac[:, k] = ((ah * s_minus - bh * s_plus) / (self.scale * norm) - res) / h
        d_norm = (s_minus * j_minus + s_plus * j_plus) / norm
        jac[:, 2:] = (((a * j_minus - b * j_plus) * norm - num * d_norm) / (self.scale * norm * norm)).T
        return res, jac


def _clamp(q):
    q[2] = min(max(q[2], -0.9), 0.9)
    q[5] = min(max(q[5], 0.3), 6.0)
    q[6] = min(max(q[6], -0.1), 0.1)
    if q.size > 7:
        q[7] = max(q[7], 0.5)
    return q


def _shadow_fit(model, p, iterations: int):
    """Levenberg-Marquardt from ``p``: (parameters, residuals, energy, jacobian, converged)."""
    lam = 1e-3
    res, jac = model.jacobian(p)
    energy = float(res @ res)
    for _ in range(iterations):
        normal = jac.T @ jac
        grad = jac.T @ res
        while True:
            step = small_solve(normal + lam * np.diag(np.diag(normal) + 1e-12), grad)
            if step is None:
                return p, res, energy, jac, False
            q = _clamp(p - step)
            r2 = model(q)
            e2 = float(r2 @ r2)
            if e2 <= energy:
                lam = max(lam / 3.0, 1e-7)
                break
            lam *= 4.0
            if lam > 1e6:
                return p, res, energy, jac, True  # no step lowers the residual: at the minimum
        shift = float(np.hypot(q[0] - p[0], q[1] - p[1]))
        gain = energy - e2
        p = q
        res, jac = model.jacobian(p)
        energy = float(res @ res)
        if shift < 1e-3 or gain <= 1e-6 * max(energy, 1e-12):
            return p, res, energy, jac, True
    return p, res, energy, jac, False


SHADOW_STARTS = 2  # the best grid starts of distinct angles that are each fitted, per model
# Clean targets are symmetric to 0.997 or better even blurred, noisy and JPEG-compressed (a faint
# shadow edge costs a few thousandths and biases the plain centre by 0.1 px); below SHADOW_TRY the
# shadow model is fitted, and taken when it explains at least SHADOW_SHARE of the asymmetry left.
SHADOW_TRY, SHADOW_SHARE = 0.998, 0.5
# The band model is fitted too when the single edge leaves the symmetry below this.
BAND_TRY = 0.99
# A target smaller than this (gate.SMALL_FOOTPRINT_PX) has too few pixel pairs for a shadow model of
# seven or eight parameters: fitted, it explains the noise's asymmetry (a clear 12.5 px checker at a
# plain symmetry of 0.995 was "shadowed" 0.13 px off); it keeps its plain centre and symmetry.
SHADOW_MIN_FOOTPRINT_PX = 16.0
# The formal standard error of the shadow fit is optimistic (neighbouring residuals are correlated
# through the blur and the edge model is only approximate): measured errors run at about three times
# it, so it is reported three times larger.
SHADOW_SIGMA_INFLATION = 3.0


def _starts(model, c0, radius, band: Optional[float]):
    """The best grid starts (edge or band, every angle and offset, two depths): one per angle, the
    SHADOW_STARTS best."""
    a, b = model.samples(c0[0], c0[1])
    u, v = model.u, model.v
    angles = np.radians(SHADOW_ANGLES)
    offsets = np.linspace(-0.8 * radius, 0.8 * radius, 13)
    bands = (None,) if band is None else SHADOW_BANDS
    # t of each pair's two sides along every angle: (angles, 1, 1, N)
    t_plus = (np.cos(angles)[:, None] * u[None, :] + np.sin(angles)[:, None] * v[None, :])[:, None, None, :]
    off = offsets[None, :, None, None]

    def cover(t):
        c = _logistic((t - off) / SHADOW_WIDTH)
        if band is not None:
            c = c * _logistic((off + np.array(bands)[None, None, :, None] - t) / SHADOW_WIDTH)
        return c

    # two starting depths (a shadow darkens; the angles cover both sides), the residuals weighed as
    # the fit weighs them (_ShadowModel.jacobian); one angle at a time keeps the arrays small
    energies = np.empty((len(SHADOW_DEPTHS), len(angles), len(offsets), len(bands)))
    for ia in range(len(angles)):
        c_minus, c_plus = cover(-t_plus[ia:ia + 1]), cover(t_plus[ia:ia + 1])
        for k, d in enumerate(SHADOW_DEPTHS):
            s_minus, s_plus = 1.0 - d * c_minus, 1.0 - d * c_plus
            res = (a * s_minus - b * s_plus) / np.sqrt(s_minus * s_minus + s_plus * s_plus)
            energies[k, ia] = np.einsum("abcn,abcn->abc", res, res)[0]
    pick = energies.argmin(axis=0)
    depth = np.array(SHADOW_DEPTHS)[pick]
    energy = energies.min(axis=0)
    best_per_angle = energy.reshape(len(angles), -1).argmin(axis=1)
    order = np.argsort(energy.reshape(len(angles), -1)[np.arange(len(angles)), best_per_angle])[:SHADOW_STARTS]
    starts = []
    for ia in order:
        io, ib = np.unravel_index(best_per_angle[ia], (len(offsets), len(bands)))
        p = [c0[0], c0[1], float(depth[ia, io, ib]), float(angles[ia]), float(offsets[io]), SHADOW_WIDTH, 0.0]
        if band is not None:
            p.append(float(bands[ib]))
        starts.append(np.array(p))
    return starts


def shadowed_centre(grey: np.ndarray, x: float, y: float, radius: float, iterations: int = 25,
                    plain: Optional[float] = None, shadow: Optional[np.ndarray] = None) -> Refined:
    """Centre of a point-symmetric target crossed by a shadow edge or band (see above). ``plain`` is
    the symmetry without a shadow: the band model is tried too unless one edge explains SHADOW_SHARE
    of what that leaves (and reaches BAND_TRY). With ``shadow`` (the parameters of an earlier fit,
    Refined.shadow) the model is fitted from that shadow alone, without the grid of starts."""
    goal = BAND_TRY if plain is None else max(BAND_TRY, 1.0 - (1.0 - SHADOW_SHARE) * (1.0 - max(plain, 0.0)))
    patch, ox, oy = _patch(grey, x, y, radius + 3)
    u, v = _disc_offsets(radius, half=True)
    img = _Spline(patch)
    scale = float(np.std(patch)) or 1.0
    model = _ShadowModel(img, u, v, scale)
    c0 = (x - ox, y - oy)
    reach = max(1.5, 0.25 * radius)

    def symmetry_of(p):
        a, b = model.pairs(p)
        total = float(np.sum((a - a.mean()) ** 2) + np.sum((b - b.mean()) ** 2))
        return 1.0 - float(np.sum((a - b) ** 2)) / total if total > 0 else 0.0

    best = None
    for band in ((None,) if shadow is not None else (None, 1.0)):
        starts = [np.concatenate([c0, shadow[2:]])] if shadow is not None else _starts(model, c0, radius, band)
        for p in starts:
            fit = _shadow_fit(model, p, iterations)
            if np.hypot(fit[0][0] - c0[0], fit[0][1] - c0[1]) > reach or fit[3] is None:
                continue
            # a band has one parameter more: it must buy a clearly better fit
            if best is None or fit[2] < (best[2] if best[0].size == fit[0].size else 0.8 * best[2]):
                best = fit
        if best is not None and symmetry_of(best[0]) >= goal:
            break
    if best is None:
        return Refined(x, y, None, False)
    p, res, _, jac, converged = best
    sigma = _sigma(res, jac.T @ jac, p.size)
    return Refined(p[0] + ox, p[1] + oy, None if sigma is None else SHADOW_SIGMA_INFLATION * sigma, converged,
                   symmetry_of(p), p.copy())


def deshadowed(grey: np.ndarray, x: float, y: float, reach: float, shadow: np.ndarray):
    """The neighbourhood of (x, y) with a fitted shadow divided out (``shadow`` from shadowed_centre,
    centred on (x, y)), and its origin in ``grey``."""
    patch, ox, oy = _patch(grey, x, y, reach)
    yy, xx = np.mgrid[0:patch.shape[0], 0:patch.shape[1]] + 0.5
    p = np.concatenate([[0.0, 0.0], shadow[2:]])
    factor = _shadow_terms(xx + ox - x, yy + oy - y, p, derivatives=False)[0]
    return (patch / np.maximum(factor, 0.05)).astype(np.float32), ox, oy


def disc_score(grey: np.ndarray, template: np.ndarray, x: float, y: float, footprint: float,
               angle: Optional[float]) -> Optional[float]:
    """NCC of the template (turned, scaled to ``footprint``) with the image over the disc at (x, y)."""
    size = max(8, int(round(footprint)))
    patch = _square_about(grey, x, y, size)
    if patch is None:
        return None
    kern = _kernel(template, size, angle or 0.0, footprint / size)
    disc = kern != 0
    a = patch[disc].astype(np.float64)
    a -= a.mean()
    den = float(np.linalg.norm(a))
    return float(a @ kern[disc]) / den if den > 0 else None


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
        vals, gx, gy = img.with_gradient(px, py)
        if it == 0:  # start from the least-squares gain and offset
            design = np.column_stack([t, np.ones_like(t)])
            gain, offset = np.linalg.lstsq(design, vals, rcond=None)[0]
        res = vals - (gain * t + offset)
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


# The coarse search is off by up to half a scale step (match.SCALE_RATIO 1.3: +-14 %), a few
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
    # the largest scale that is as good as the best is the real one. Other patterns (a square with a
    # cross: its bars are a fixed share of its side) score best at their own size, and a larger one
    # that scores nearly as well is a look-alike of other proportions (a thinner cross in a larger
    # square): their best scale is the one.
    if self_similar(template):
        j = int(np.nonzero(vals >= vals.max() - SCALE_TIE)[0].max())
    else:
        j = int(np.argmax(vals))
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


def _posed(template: np.ndarray, footprint: float, angle: Optional[float], side: int, border: int) -> np.ndarray:
    """``template`` turned by ``angle`` and scaled so its shorter side is ``footprint`` px, centred on a
    ``side`` px square (outside it: ``border``, an OpenCV border mode)."""
    import cv2

    th, tw = template.shape
    scale = footprint / float(min(th, tw))
    src = template if scale >= 0.75 else cv2.GaussianBlur(template, (0, 0), round(0.5 / scale, 2))
    mat = _pose_matrix(template.shape, scale, angle, side)
    return cv2.warpAffine(src, mat, (side, side), flags=cv2.INTER_LINEAR, borderMode=border)


def _pose_matrix(shape, scale: float, angle: Optional[float], side: int) -> np.ndarray:
    import cv2

    th, tw = shape
    mat = cv2.getRotationMatrix2D((tw / 2.0 - 0.5, th / 2.0 - 0.5), -(angle or 0.0), scale)
    mat[0, 2] += side / 2.0 - tw / 2.0
    mat[1, 2] += side / 2.0 - th / 2.0
    return mat


def _square_about(grey: np.ndarray, x: float, y: float, side: int) -> Optional[np.ndarray]:
    """The ``side`` px square of ``grey`` centred on (x, y) (sub-pixel), or None if it leaves ``grey``."""
    import cv2

    h, w = grey.shape
    if x - side / 2.0 < 0 or y - side / 2.0 < 0 or x + side / 2.0 > w or y + side / 2.0 > h:
        return None
    return cv2.getRectSubPix(np.ascontiguousarray(grey, dtype=np.float32), (side, side), (x - 0.5, y - 0.5))


def _ncc(a: np.ndarray, b: np.ndarray, flat_below: float = 0.0) -> Optional[float]:
    """NCC of two sample vectors; None when ``b`` varies less than ``flat_below`` (its sum of squared
    deviations) or either is constant."""
    a = a.astype(np.float64) - a.mean()
    b = b.astype(np.float64) - b.mean()
    bb = float(b @ b)
    if bb < flat_below:
        return None
    den = math.sqrt(float(a @ a) * bb)
    return float(a @ b) / den if den > 0 else None


def edge_score(grey: np.ndarray, template: np.ndarray, x: float, y: float, footprint: float,
               angle: Optional[float]) -> Optional[float]:
    """NCC between the band-passed image and the band-passed template (turned by ``angle``, scaled to
    ``footprint`` px) over the disc of the footprint centred on (x, y); None when that reaches out
    of ``grey``. Invariant to gain and offset like the plain score, but blind to the coarse shape
    that texture shares with many patterns."""
    import cv2

    size = max(8, int(round(footprint)))
    sigma = max(EDGE_SIGMA, footprint / 40.0)
    h, w = grey.shape
    # as much context as the band-pass wants (3 sigma of its wider Gaussian) and the image holds
    room = min(x, y, w - x, h - y) - size / 2.0 - 1.0
    if room < 0:
        return None
    pad = int(min(math.ceil(3.0 * EDGE_RATIO * sigma), math.floor(room)))
    side = size + 2 * pad
    patch = _square_about(grey, x, y, side)
    kern = _posed(template, footprint, angle, side, cv2.BORDER_REPLICATE)
    disc = disc_mask(size)
    a = _band_pass(patch, sigma)[pad:pad + size, pad:pad + size][disc]
    b = _band_pass(kern, sigma)[pad:pad + size, pad:pad + size][disc]
    return _ncc(a, b)


# The corners must carry a pattern to be checked: a deviation of at least this share of the
# template's own (a checker's quadrants reach its corners; a plate or a ring's surround is flat).
EXTENT_CONTRAST = 0.4
EXTENT_REACH = 1.06  # the corners' part checked starts this far out, in disc radii
EXTENT_BLUR = 0.8  # px, the blur the corners' model is given
# ... and ends this far out (the corners' tips reach 1.41): a self-similar target's matched size may
# be up to a tenth above its own (verification takes the largest of near-equal scales), and its
# tips are then ground; a look-alike that stops at the disc (a bowtie) fails nearer in already.
EXTENT_OUTER = 1.25
EXTENT_GAIN_SLACK = 0.15  # added to the corners' contrast share (see extent_score)


def extent_score(grey: np.ndarray, template: np.ndarray, mask: Optional[np.ndarray], x: float, y: float,
                 footprint: float, angle: Optional[float]) -> Optional[float]:
    """NCC of the template and the image over the target's corners: the part of its square (``mask``,
    None: the whole template image) outside the inscribed disc the search and the score look at.

    A pattern of the target's own shape inside the disc (a checker's quadrants) may also belong to
    something else (a bowtie of triangles, a painted diamond); the target's corners continue the
    pattern to its outline. None when the corners hold no pattern (a ring's flat surround) or leave
    the image."""
    import cv2

    th, tw = template.shape
    side = int(math.ceil(footprint * math.sqrt(2.0))) + 4
    patch = _square_about(grey, x, y, side)
    if patch is None:
        return None
    # blurred as an orthophoto is (resampling, optics): a corner's tip is next to the outline on two
    # sides, and its contrast in the image is what blur leaves of it
    model = cv2.GaussianBlur(_posed(template, footprint, angle, side, cv2.BORDER_CONSTANT), (0, 0), EXTENT_BLUR)
    mat = _pose_matrix(template.shape, footprint / float(min(th, tw)), angle, side)
    inside = np.ones((th, tw), np.uint8) if mask is None else mask.astype(np.uint8)
    # the target's area, less the image pixels its outline cuts (measured in the image: a small
    # template's pixel is larger than the image's, and a small target's corners are all there is)
    region = cv2.warpAffine(inside * 255, mat, (side, side), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT) > 250
    if mask is not None:
        # a crop's support is found to a pixel or so (support.py), and its outline is blurred with
        # the ground of the place it was cut from, which no other target shares: two pixels more
        region = cv2.erode(region.astype(np.uint8), np.ones((5, 5), np.uint8), borderType=cv2.BORDER_CONSTANT,
                           borderValue=0) > 0
    yy, xx = np.mgrid[0:side, 0:side] + 0.5
    # the outer part of the corners only: next to the disc a look-alike of the disc's size still is there
    radius = np.hypot(xx - side / 2.0, yy - side / 2.0)
    disc = region & (radius < footprint / 2.0 - 0.5)
    region &= (radius > EXTENT_REACH * footprint / 2.0 + 0.5) & (radius < EXTENT_OUTER * footprint / 2.0)
    if region.sum() < 6:
        return None
    # None when the corners are (nearly) flat in the template, e.g. a plate: nothing to tell
    ncc = _ncc(patch[region], model[region], _flat_below(template, int(region.sum())))
    if ncc is None:
        return None
    # NCC is blind to gain: ground that happens to be a little darker by the dark corners than by
    # the light ones correlates as well as paint does. The target's corners are painted as its disc
    # is: their contrast, measured in the disc's, counts too. Blur, JPEG and a matched size a little
    # above the target's own leave a real target's corners 0.4-1 of it (small targets in frames
    # the least); ground beyond a look-alike that stops short of the corners, 0.3 at most.
    gain = _gain(patch[region], model[region]) / max(_gain(patch[disc], model[disc]), 1e-6)
    return min(ncc, max(-1.0, min(1.0, gain + EXTENT_GAIN_SLACK)))


def _gain(a: np.ndarray, b: np.ndarray) -> float:
    """Least-squares slope of ``a`` on ``b`` (both sample vectors)."""
    a = a.astype(np.float64) - a.mean()
    b = b.astype(np.float64) - b.mean()
    bb = float(b @ b)
    return float(a @ b) / bb if bb > 0 else 0.0


def _flat_below(template: np.ndarray, n: int) -> float:
    """The squared deviation, over ``n`` samples, below which a part of ``template`` counts as flat."""
    return (EXTENT_CONTRAST ** 2) * n * float(np.var(template))


# Beyond a target's outline lies its ground: a template drawn to its outline (a built-in model, a
# render) whose pattern goes on past it in the image (its bars or quadrants continuing, NCC with
# the template's border carried outwards) is the inner part of a larger look-alike of the same
# pattern (a large cross for a square with a cross, a large bowtie for a checker).
CONTINUATION_RING = 0.2  # the ring checked, as a share of the target's side (gate.MAX_CONTINUATION_SCORE)
# The edges' NCC counts with this added: their bar is 0.35 where the plain NCC's is 0.5.
EDGE_CONTINUATION_SLACK = 0.15


def continuation_score(grey: np.ndarray, template: np.ndarray, mask: Optional[np.ndarray], x: float, y: float,
                       footprint: float, angle: Optional[float]) -> Optional[float]:
    """NCC, over a ring just outside the target's square, of the image with the template's border
    carried outwards (see above); None for templates with a mask (a crop's support, whose border is
    ground) or when the ring holds no pattern or leaves the image."""
    import cv2

    if mask is not None:
        return None
    outer = footprint * (1.0 + 2.0 * CONTINUATION_RING)
    side = int(math.ceil(outer * math.sqrt(2.0))) + 4
    patch = _square_about(grey, x, y, side)
    if patch is None:
        return None
    model = _posed(template, footprint, angle, side, cv2.BORDER_REPLICATE)
    yy, xx = np.mgrid[0:side, 0:side] + 0.5
    a = math.radians(angle or 0.0)
    dx, dy = xx - side / 2.0, yy - side / 2.0
    cheb = np.maximum(np.abs(math.cos(a) * dx + math.sin(a) * dy), np.abs(-math.sin(a) * dx + math.cos(a) * dy))
    region = (cheb > footprint / 2.0 + 1.0) & (cheb < outer / 2.0)
    # None when the template's border is flat (a plate, a ring's surround): nothing carries on
    plain = _ncc(patch[region], model[region], _flat_below(template, int(region.sum())))
    if plain is None:
        return None
    # The pattern's edges going on (its dividing lines, a cross's bars), band-passed as in edge_score:
    # the ground's coarse shading, which beyond a true target can correlate with the carried border
    # (up to 0.4 in the plain score), falls out: ground beyond the held-out presets' targets scores 0.12
    # at most (0.28 where a shadow edge goes on past the target), a bowtie's diagonals running on past a
    # checker matched inside it 0.48-0.85 (plain: 0.47-0.5).
    sigma = max(EDGE_SIGMA, footprint / 40.0)
    pad = int(math.ceil(3.0 * EDGE_RATIO * sigma))
    wide = _square_about(grey, x, y, side + 2 * pad)
    if wide is None:
        return plain
    carried = _posed(template, footprint, angle, side + 2 * pad, cv2.BORDER_REPLICATE)
    inner = (slice(pad, pad + side), slice(pad, pad + side))
    edges = _ncc(_band_pass(wide, sigma)[inner][region], _band_pass(carried, sigma)[inner][region])
    return plain if edges is None else max(plain, edges + EDGE_CONTINUATION_SLACK)


# A pattern is self-similar when, drawn SELF_SIMILAR_FACTOR times larger about its centre, it still
# matches itself over its disc to within SELF_SIMILAR_COST: a checker (what drawing leaves: 0.0003),
# not a square with a cross or a cross (bars a fixed share of the side: 0.008-0.023) nor a ring.
SELF_SIMILAR_FACTOR, SELF_SIMILAR_COST = 1.17, 0.003
GROWTH_PX = 48.0  # the size the template is compared at
_SELF_SIMILAR: dict = {}


def growth_cost(template: np.ndarray, factor: float) -> float:
    """What a pattern loses against itself grown by ``factor`` about its centre: 1 - the disc score of
    the template drawn ``factor`` times larger, measured with the template."""
    import cv2

    side = int(round(GROWTH_PX))
    image = np.asarray(template, dtype=np.float32)
    # both drawn the same way and blurred alike, so that only the pattern's change is measured
    drawn, grown = (cv2.GaussianBlur(_posed(image, GROWTH_PX * f, 0.0, side, cv2.BORDER_REPLICATE), (0, 0), 1.0)
                    for f in (1.0, factor))
    disc = disc_mask(side)
    score = _ncc(grown[disc], drawn[disc])
    return 1.0 if score is None else min(1.0, max(0.0, 1.0 - score))


def self_similar(template: np.ndarray) -> bool:
    """Whether ``template`` matches at every size inside itself (see SELF_SIMILAR_COST), so that of
    near-equal scores the largest size is the target's own (a checker matched inside itself)."""
    known = _SELF_SIMILAR.get(id(template))
    if known is None or known[0] is not template:  # kept with its answer: the id stays the template's
        if len(_SELF_SIMILAR) > 64:
            _SELF_SIMILAR.clear()
        known = _SELF_SIMILAR[id(template)] = (template, growth_cost(template, SELF_SIMILAR_FACTOR) < SELF_SIMILAR_COST)
    return known[1]


def _kernel(template: np.ndarray, size: int, angle: float, stretch: float) -> np.ndarray:
    """The template at ``angle``, ``size`` px across its disc, scaled by ``stretch`` inside it (so a
    scale between two integer sizes is matched exactly)."""
    if abs(stretch - 1.0) < 1e-3:
        return disc_kernel(template, size, angle)[0]
    return disc_kernel(template, size, angle, stretch)[0]


def _ccorr(patch: np.ndarray, kern: np.ndarray) -> np.ndarray:
    import cv2

    return cv2.matchTemplate(patch, kern, cv2.TM_CCORR)


def _local_norm(patch: np.ndarray, size: int) -> np.ndarray:
    return local_norm(patch, disc_mask(size))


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


# A shadow model that fits well can still trade the shadow's edge against the centre (a soft edge or a
# band near one of the pattern's own edges): its centre then moves with the disc it is fitted on. The
# centre is fitted again on a smaller and a larger disc; how far it moves bounds its sigma from below
# (measured: centres 0.10-0.17 px off with a stated sigma of 0.04-0.06 moved by 0.12-0.19 px).
SHADOW_RADII = (0.28, 0.42)  # of the footprint; the fit itself uses 0.35


def stable_sigma(grey: np.ndarray, shaded: Refined, footprint: float, plain: float) -> Optional[float]:
    """The shadow fit's sigma, at least as large as the centre's move between fit radii; None when a
    refit does not converge. Two more fits: the search asks only for hits that would be validated."""
    spread = 0.0
    for k in SHADOW_RADII:
        again = shadowed_centre(grey, shaded.x, shaded.y, k * footprint, plain=plain, shadow=shaded.shadow)
        if not again.converged:
            return None
        spread = max(spread, math.hypot(again.x - shaded.x, again.y - shaded.y))
    return max(shaded.sigma_px, spread) if shaded.sigma_px is not None else None


# A shadow edge that runs on one of the pattern's own edges over a stretch (crossing it at a shallow
# angle near the centre) cannot be told from it there: the fitted edge's angle, bend and softness
# trade against the centre, and the refits on other discs keep that stretch, so they do not show it
# (held-out presets: checkers crossed at 10-11 degrees 1.7-2.9 px from the centre, centres 0.10-0.11
# px off with a sigma of 0.04-0.07). Such a centre's sigma is counted SHADOW_ALONG_INFLATION times.
SHADOW_ALONG_DEG = 10.0  # the pattern's edge within this of the shadow edge's direction ...
SHADOW_ALONG_PX = 8.0  # ... over this much of the shadow edge, within SHADOW_RADII[-1] of the centre
SHADOW_ALONG_INFLATION = 2.0


def shadow_along_pattern(template: np.ndarray, footprint: float, angle: Optional[float], shadow: np.ndarray,
                         radius: float, step: float = 0.25) -> float:
    """Length (px) of a fitted shadow edge (``shadow`` from shadowed_centre), within ``radius`` of the
    centre, that runs on an edge of the pattern: where the template (turned by ``angle``, scaled to
    ``footprint``, blurred as the extent model is) has at least half its strongest gradient, turned
    within SHADOW_ALONG_DEG of the shadow edge's normal."""
    import cv2

    side = int(math.ceil(2.0 * radius)) + 8
    posed = _posed(np.asarray(template, dtype=np.float32), footprint, angle, side, cv2.BORDER_REPLICATE)
    gy, gx = np.gradient(cv2.GaussianBlur(posed, (0, 0), EXTENT_BLUR).astype(np.float64))
    strong = 0.5 * float(np.hypot(gx, gy).max())
    if strong <= 0:
        return 0.0
    a, offset, bend = float(shadow[3]), float(shadow[4]), float(shadow[6])
    c, s = math.cos(a), math.sin(a)
    along = np.arange(-radius, radius + step, step)
    across = offset + bend * along * along  # the edge: t = across - bend * along^2 = offset
    dx, dy = c * across - s * along, s * across + c * along
    keep = dx * dx + dy * dy <= radius * radius
    px = (dx[keep] + side / 2.0 - 0.5).astype(np.float32)[None, :]
    py = (dy[keep] + side / 2.0 - 0.5).astype(np.float32)[None, :]
    if px.size == 0:
        return 0.0
    gxs = cv2.remap(gx.astype(np.float32), px, py, cv2.INTER_LINEAR)[0].astype(np.float64)
    gys = cv2.remap(gy.astype(np.float32), px, py, cv2.INTER_LINEAR)[0].astype(np.float64)
    t = along[keep]
    nx, ny = c + 2.0 * bend * t * s, s - 2.0 * bend * t * c  # the bent edge's normal
    norm = np.hypot(nx, ny)
    g = np.hypot(gxs, gys)
    on = (g >= strong) & (np.abs(gxs * nx + gys * ny) >= math.cos(math.radians(SHADOW_ALONG_DEG)) * g * norm)
    return float(on.sum()) * step


def refine(grey: np.ndarray, plan, cand, shadows: bool = True) -> None:
    """Sub-pixel centre and its uncertainty, in place: symmetric targets by their centre of
    symmetry (with ``shadows``, fitted with a shadow edge when one breaks the symmetry), others by
    a least-squares fit of the matched template."""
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
    else:
        template = plan.templates[cand.template].image
        size = max(8, int(round(cand.footprint)))
        kern, disc = disc_kernel(template, size, cand.angle or 0.0)
        res = aligned_centre(grey, cand.x, cand.y, kern, mask=disc)
    if res.converged:
        cand.x, cand.y = res.x, res.y
    cand.sigma_px = res.sigma_px if res.converged else None
    cand.symmetry = res.symmetry
