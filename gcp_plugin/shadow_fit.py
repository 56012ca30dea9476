"""The centre of a point-symmetric target crossed by a cast shadow (shadowed symmetry).

The image is the symmetric pattern times a shadow factor: the centre is fitted together with the
shadow's edge (Levenberg-Marquardt, started from the best of a grid), the shadow can be divided out
again (:func:`deshadowed`), and the fit's sigma is bounded from below by how far the centre moves
between fit radii (:func:`stable_sigma`) and where the shadow edge runs along one of the pattern's
own edges (:func:`shadow_along_pattern`).
"""

import math
from typing import Optional

import numpy as np
from scipy.special import expit

from .gauss_newton import Refined, Spline, centre_sigma, disc_offsets, neighbourhood, small_solve
from .opencv import cv2
from .scores import EXTENT_BLUR, posed_template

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
    patch, ox, oy = neighbourhood(grey, x, y, radius + 3)
    u, v = disc_offsets(radius, half=True)
    img = Spline(patch)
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
    sigma = centre_sigma(res, jac.T @ jac, p.size)
    return Refined(p[0] + ox, p[1] + oy, None if sigma is None else SHADOW_SIGMA_INFLATION * sigma, converged,
                   symmetry_of(p), p.copy())


def deshadowed(grey: np.ndarray, x: float, y: float, reach: float, shadow: np.ndarray):
    """The neighbourhood of (x, y) with a fitted shadow divided out (``shadow`` from shadowed_centre,
    centred on (x, y)), and its origin in ``grey``."""
    patch, ox, oy = neighbourhood(grey, x, y, reach)
    yy, xx = np.mgrid[0:patch.shape[0], 0:patch.shape[1]] + 0.5
    p = np.concatenate([[0.0, 0.0], shadow[2:]])
    factor = _shadow_terms(xx + ox - x, yy + oy - y, p, derivatives=False)[0]
    return (patch / np.maximum(factor, 0.05)).astype(np.float32), ox, oy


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
    side = int(math.ceil(2.0 * radius)) + 8
    posed = posed_template(np.asarray(template, dtype=np.float32), footprint, angle, side, cv2.BORDER_REPLICATE)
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
