"""A coded marker's corners refined from its four outer border lines, and its centre.

cv2 finds and decodes the markers (:mod:`coded`); their corners are then refined from the four
outer border lines (black border against the white quiet zone, fitted on the grey image: profiles
across each side, an edge model with a robust weight, a line per side, see :func:`refine_edges`)
and the centre is the intersection of the diagonals (:func:`diagonal_centre`: under a perspective
view that is the image of the square's centre, unlike the mean of the corners).
"""

from dataclasses import dataclass
from typing import List, Tuple

import numpy as np
from scipy.special import ndtr

from .opencv import cv2


def diagonal_centre(corners: np.ndarray) -> Tuple[float, float]:
    """Intersection of the diagonals 0-2 and 1-3 of a quadrilateral."""
    p0, p1, p2, p3 = (np.asarray(c, dtype=np.float64) for c in corners)
    d1, d2 = p2 - p0, p3 - p1
    den = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(den) < 1e-12:
        c = np.mean(corners, axis=0)
        return float(c[0]), float(c[1])
    t = ((p1[0] - p0[0]) * d2[1] - (p1[1] - p0[1]) * d2[0]) / den
    c = p0 + t * d1
    return float(c[0]), float(c[1])


# ------------------------------------------------------------------------ border-line refinement

EDGE_IN = 1.3  # a profile reaches this many modules into the marker (the border module, then the first data bit)
EDGE_OUT = 1.2  # and this many out: the one-module quiet zone and the edge of the ground beyond it
EDGE_MARGIN = 1.0  # modules kept off each corner (where the other side's quiet zone bleeds in)
EDGE_BIN = 0.5  # modules along the side per profile ...
EDGE_BIN_PX = 2.5  # ... and at least this many pixels
ROBUST_C = 5.0  # Tukey's biweight cut-off of the pixel residuals: robust sigmas of the noise ...
ROBUST_CONTRAST = 0.15  # ... or this fraction of the profile's step, whichever is more (a shadow takes 45 %)
MIN_BINS = 4  # profiles a side needs (after outliers) ...
MIN_SPAN = 0.3  # ... spread over at least this fraction of the usable side
_SQRT2PI = float(np.sqrt(2.0 * np.pi))
_UI, _UJ = np.triu_indices(5)


@dataclass
class EdgeFit:
    """A marker refined from its border lines (:func:`refine_edges`)."""

    corners: np.ndarray  # (4, 2) continuous pixel coordinates, same order as cv2's
    x: float
    y: float
    cov: np.ndarray  # (2, 2) covariance of the centre, px^2
    sigma_px: float  # sqrt(trace(cov)): radial 1-sigma, as refine.py reports it
    blur_px: float  # median fitted edge spread (Gaussian sigma, px)
    profiles: int  # profiles kept on the four sides
    sides: int  # sides fitted from their profiles (4: all; the others held near cv2's side, within CV2_SIDE_PX)


def _median(a: np.ndarray) -> float:
    """np.median without its overhead (the arrays here are short and never empty)."""
    k = len(a) // 2
    part = np.partition(a, (k - 1, k) if len(a) % 2 == 0 and k else k)
    return float(part[k] if len(a) % 2 else 0.5 * (part[k - 1] + part[k]))


def _apply(h: np.ndarray, pts: np.ndarray) -> np.ndarray:
    q = pts @ h[:, :2].T + h[:, 2]
    return q[:, :2] / q[:, 2:3]


def _inner_runs(bits: np.ndarray, k: int) -> List[Tuple[int, int]]:
    """White runs (first, last + 1 module, along side k from corner k) of the data modules next to side k."""
    n = bits.shape[0]
    row = (bits[1, :], bits[:, n - 2], bits[n - 2, ::-1], bits[::-1, 1])[k]
    runs, start = [], None
    for j in range(1, n - 1):
        if row[j] and start is None:
            start = j
        if not row[j] and start is not None:
            runs.append((start, j))
            start = None
    if start is not None:
        runs.append((start, n - 1))
    return runs


def _fit_profiles(s, vals, depth, white, bin_id, n_bins, start=None, blur=None, tol=1e-3, iterations=12):
    """Per-profile blurred-step fits, all profiles at once (Gauss-Newton, five parameters each).

    value = c0 + c1 (Phi((s - e) / w) + W Phi((e - m - s) / w)) + c2 Phi((s - e - m) / w): the
    dark border up to the edge at ``e`` (px, outwards), the light quiet zone beyond it, and the
    ground (``c2`` from the quiet zone's level) one module further out; ``W`` (``white``) is the
    blurred indicator of the white data modules next to the border, whose inner edge lies one
    module inside; ``m`` (``depth``) is the module's depth across the side at each pixel.
    ``start``: the parameters of an earlier pass (its edge offsets reset to zero, the sides having
    moved there); ``blur``: ``w`` fixed for every profile (four parameters each); ``tol``: the edge
    offset step (px) that ends the iterations. Iteratively reweighted: pixels off every step (a
    shadow edge or a stain across the profile) get Tukey weights. Returns (e, var_e, w, c1, rms of
    the residuals, ok, parameters) per profile.
    """
    order = np.argsort(bin_id, kind="stable")
    s, vals, depth, white, bin_id = s[order], vals[order], depth[order], white[order], bin_id[order]
    present = np.bincount(bin_id, minlength=n_bins)
    ok = present >= 10
    first = np.minimum(np.searchsorted(bin_id, np.arange(n_bins)), len(bin_id) - 1)
    if start is None:
        lo, hi = np.minimum.reduceat(vals, first), np.maximum.reduceat(vals, first)
        par = np.zeros((n_bins, 5))  # c0, c1, c2, e, w
        par[:, 0], par[:, 1], par[:, 4] = lo, np.maximum(hi - lo, 1e-6), 1.0
    else:
        par = start.copy()
        par[:, 3] = 0.0
    eye = np.eye(5)
    damp = (np.array([0.0, 0.0, 1e-3, 0.0, 0.0]) * present[:, None])[:, :, None] * eye  # c2 near zero when the ground is out of reach
    if blur is not None:
        par[:, 4] = blur
    n_par = 5 if blur is None else 4
    jac = np.empty((len(s), 5))
    jac[:, 0] = 1.0
    weight = np.ones(len(s))
    robust = start is not None  # Tukey weights once the fits are near: in the second pass
    for _ in range(iterations):
        c0, c1, c2, ep, wp = par[bin_id].T
        iw = 1.0 / wp
        z = np.empty((3, len(s)))
        z[0] = (s - ep) * iw
        z[1] = -z[0] - depth * iw
        z[2] = z[0] - depth * iw
        cdf, pdf = ndtr(z), np.exp(-0.5 * z * z) * (1.0 / _SQRT2PI)
        pdf[1] *= white
        jac[:, 1] = f = cdf[0] + white * cdf[1]
        jac[:, 2] = cdf[2]
        jac[:, 3] = (c1 * (pdf[1] - pdf[0]) - c2 * pdf[2]) * iw
        jac[:, 4] = -(c1 * (pdf[0] * z[0] + pdf[1] * z[1]) + c2 * pdf[2] * z[2]) * iw
        r = vals - (c0 + c1 * f + c2 * cdf[2])
        if robust:  # a pixel that fits no step (a shadow edge, a stain across the profile) drops out
            scale = max(ROBUST_C * 1.4826 * _median(np.abs(r[ok[bin_id]])), 1e-12)
            u = r / np.maximum(scale, ROBUST_CONTRAST * np.abs(c1))  # noise, or a fraction of the step, whichever is more
            weight = np.where(np.abs(u) < 1.0, (1.0 - u * u) ** 2, 0.0)
        jw = jac * weight[:, None]
        a = np.empty((n_bins, 5, 5))
        a[:, _UI, _UJ] = a[:, _UJ, _UI] = np.add.reduceat(jw[:, _UI] * jac[:, _UJ], first, axis=0)  # the 15 distinct sums
        g = np.add.reduceat(jw * r[:, None], first, axis=0)
        bad = ~ok | (np.add.reduceat(weight, first) < 8)
        if blur is not None:  # w held: its row and column out of the normal equations
            a[:, 4, :], a[:, :, 4], g[:, 4] = 0.0, 0.0, 0.0
            a[:, 4, 4] = 1.0
        a[bad], g[bad] = eye, 0.0
        a += damp + 1e-9 * np.einsum("bii->bi", a)[:, :, None] * eye
        step = np.linalg.solve(a, g[:, :, None])[:, :, 0]
        step[:, 3] = np.clip(step[:, 3], -0.5, 0.5)
        step[:, 4] = np.clip(step[:, 4], -0.3 * par[:, 4], 0.3 * par[:, 4])
        par += step
        par[:, 4] = np.maximum(par[:, 4], 0.1)
        if np.all(np.abs(step[ok, 3]) < tol):
            break
    rss = np.add.reduceat(weight * r * r, first)
    used = np.add.reduceat(weight, first)
    var_e = rss / np.maximum(used - n_par, 1) * np.linalg.inv(a)[:, 3, 3]
    rms = np.sqrt(rss / np.maximum(used, 1e-9))
    ok = ok & (used > 0.7 * present) & np.isfinite(var_e) & (var_e > 0)  # most of its pixels fit the step
    return par[:, 3], var_e, par[:, 4], par[:, 1], rms, ok, par


def _robust_line(t: np.ndarray, e: np.ndarray, var: np.ndarray, prior=None):
    """Weighted straight line e = a + b t, outliers (beyond 3 robust sigmas) removed: ((a, b), cov, kept) or None.

    No profile weighs more than four times the median one. ``prior``: (mean, information matrix)
    of (a, b), added to the normal equations (then any number of profiles will do). The covariance
    is the inverse normal matrix, times the reduced chi-square when that is above one.
    """
    wgt = 1.0 / np.maximum(var, 0.25 * _median(var)) if len(var) else var
    root = np.sqrt(wgt)
    keep = np.ones(len(t), dtype=bool)
    while True:
        n = int(keep.sum())
        w = wgt * keep
        normal = np.array([[w.sum(), w @ t], [w @ t, w @ (t * t)]])
        rhs = np.array([w @ e, w @ (t * e)])
        if prior is not None:
            normal = normal + prior[1]
            rhs = rhs + prior[1] @ prior[0]
        elif n < MIN_BINS:
            return None
        det = normal[0, 0] * normal[1, 1] - normal[0, 1] ** 2
        if not det > 0:
            return None
        inv = np.array([[normal[1, 1], -normal[0, 1]], [-normal[0, 1], normal[0, 0]]]) / det
        ab = inv @ rhs
        z = (e - ab[0] - ab[1] * t) * root
        chi2 = float(np.sum(z[keep] ** 2)) / max(n - (0 if prior is not None else 2), 1) if n else 1.0
        if n < 3:
            break
        scale = max(1.4826 * _median(np.abs(z[keep])), 1.0)
        new = keep & (np.abs(z) <= 3.0 * scale)  # removed for good: the loop always ends
        if new.sum() == n or (prior is None and new.sum() < MIN_BINS):
            break
        keep = new
    return (float(ab[0]), float(ab[1])), inv * max(chi2, 1.0), keep


CV2_SIDE_PX = 0.5  # 1-sigma of where cv2's sub-pixel corners put a side (each end, px): the prior of a side without data


def _cv2_prior(corners: np.ndarray, k: int, frame):
    """cv2's side k as (a, b) in a side frame (offset a + b t along the normal), with its information matrix."""
    p, d, nrm = frame
    t0, t1 = (corners[k] - p) @ d, (corners[(k + 1) % 4] - p) @ d
    o0, o1 = (corners[k] - p) @ nrm, (corners[(k + 1) % 4] - p) @ nrm
    span = t1 - t0
    b = (o1 - o0) / span
    jac = np.array([[1.0 + t0 / span, -t0 / span], [-1.0 / span, 1.0 / span]])  # (a, b) from (o0, o1)
    return np.array([o0 - b * t0, b]), np.linalg.inv(CV2_SIDE_PX ** 2 * jac @ jac.T)


class EdgeFitFailed(ValueError):
    """The border lines could not be fitted (the reason is the message); the caller keeps cv2's corners."""


def _cross(l1, l2):
    return (l1[1] * l2[2] - l1[2] * l2[1], l1[2] * l2[0] - l1[0] * l2[2], l1[0] * l2[1] - l1[1] * l2[0])


def _quad_from(frames, ab) -> np.ndarray:
    """Corners from the four side lines (side k offset by a + b t along its normal); corner k ends side k-1."""
    lines = []
    for k, (p, d, nrm) in enumerate(frames):
        a, b = ab[2 * k], ab[2 * k + 1]
        x0, y0 = p[0] + a * nrm[0], p[1] + a * nrm[1]
        x1, y1 = x0 + d[0] + b * nrm[0], y0 + d[1] + b * nrm[1]
        lines.append((y0 - y1, x1 - x0, x0 * y1 - x1 * y0))
    out = np.empty((4, 2))
    for k in range(4):
        x, y, w = _cross(lines[k - 1], lines[k])
        out[k] = (x / w, y / w) if abs(w) > 1e-12 else (np.nan, np.nan)
    return out


def refine_edges(grey: np.ndarray, corners: np.ndarray, bits: np.ndarray, passes: int = 2) -> EdgeFit:
    """Corners and centre of a marker from its four outer border lines (black border, white quiet zone).

    ``corners``: cv2's (4, 2), continuous; ``bits``: :func:`coded.marker_bits` of the decoded ID. Each
    side is cut into profiles ``EDGE_BIN`` modules wide (``EDGE_BIN_PX`` at least), from
    ``EDGE_MARGIN`` modules off each corner; a profile takes the pixels from ``EDGE_IN`` modules
    inside to ``EDGE_OUT`` outside the side (where the homography of the current corners puts
    them) and fits a blurred step by Gauss-Newton on the pixel values, no interpolation: black
    border, white quiet zone, the ground one module further out, and the inner edge of the white
    data modules next to the border (known from the ID). A weighted straight line through the
    profiles' edge offsets, outliers removed, is the side; neighbouring sides meet at the corners
    and the centre is where the diagonals cross (the image of the square's centre under any
    perspective). The first pass starts from cv2's corners with a free blur per profile; the
    second starts from the first's corners with the marker's median blur and robust (Tukey)
    pixel weights. A side without enough good profiles (a shadow edge along it, no quiet zone)
    is held near cv2's side within ``CV2_SIDE_PX`` (its profiles, if any, still count). The
    centre's covariance is the lines' covariances (inverse normal matrices times the reduced
    chi-square when above one) propagated through the construction; ``sigma_px`` its radial
    1-sigma. Raises :class:`EdgeFitFailed` when the quiet zone leaves the image, the modules are
    under 1.5 px, no side fits, or a side moves too far (not this marker's border).
    """
    n = bits.shape[0]
    square = np.array([[0, 0], [n, 0], [n, n], [0, n]], dtype=np.float32)
    quad = cv2_quad = np.asarray(corners, dtype=np.float64).reshape(4, 2)
    hgt, wid = grey.shape
    width = max(EDGE_BIN, EDGE_BIN_PX * n / side_length(quad))  # of a profile, in modules
    stride = max(1, int(side_length(quad) / n / 4.5))  # beyond 9 px per module, about as many pixels per module as at 9
    per_side = int(np.ceil((n - 2 * EDGE_MARGIN) / width))
    n_bins = 4 * per_side
    start, spread = None, 1.0
    for pass_no in range(passes):
        reach = 0.75 if pass_no == 0 else 0.3  # modules a side may move (cv2's corners can be a pixel or two off)
        h = cv2.getPerspectiveTransform(square, quad.astype(np.float32)).astype(np.float64)
        hinv = np.linalg.inv(h)
        outline = _apply(h, np.array([[-1.0, -1.0], [n + 1, -1.0], [n + 1, n + 1], [-1.0, n + 1]]))
        x0, y0 = np.floor(outline.min(axis=0)).astype(int)
        x1, y1 = np.ceil(outline.max(axis=0)).astype(int)
        if x0 < 0 or y0 < 0 or x1 > wid or y1 > hgt:
            raise EdgeFitFailed("the quiet zone reaches the image edge")
        grids = {}
        frames, cols, modules, lengths = [], [], [], []
        for k in range(4):
            p, q = quad[k], quad[(k + 1) % 4]
            length = float(np.hypot(*(q - p)))
            d = (q - p) / length
            nrm = np.array([d[1], -d[0]])
            if np.dot(nrm, quad.mean(axis=0) - p) > 0:
                nrm = -nrm
            frames.append((p, d, nrm))
            lengths.append(length)
            # the pixels: every pixel across the side, every stride-th column (or row) along it
            across_rows = abs(d[0]) >= abs(d[1])
            if across_rows not in grids:
                yy, xx = np.mgrid[y0:y1, x0:x1:stride] if across_rows else np.mgrid[y0:y1:stride, x0:x1]
                xx, yy = xx.ravel(), yy.ravel()
                pix = np.c_[xx + 0.5, yy + 0.5]
                uv = _apply(hinv, pix)
                # the homography's derivatives at every pixel: image px per module along u and along v
                w = h[2, 0] * uv[:, 0] + h[2, 1] * uv[:, 1] + h[2, 2]
                grids[across_rows] = (xx, yy, pix, uv, (h[:2, 0][None, :] - h[2, 0] * pix) / w[:, None],
                                      (h[:2, 1][None, :] - h[2, 1] * pix) / w[:, None])
            xx, yy, pix, uv, d_du, d_dv = grids[across_rows]
            u_, v_ = uv[:, k % 2], uv[:, 1 - k % 2]  # along the side and across it, in modules
            along = u_ if k < 2 else n - u_
            out = v_ - n if k in (1, 2) else -v_
            sel = np.nonzero((out > -EDGE_IN) & (out < EDGE_OUT) & (along > EDGE_MARGIN) & (along < n - EDGE_MARGIN))[0]
            along = along[sel]
            rel = pix[sel] - p
            # one module outwards and one along the side, in px at each pixel (the depth of the border
            # module and of the quiet zone across the side: the outward step's component on the normal)
            step_out, step_along = (d_dv, d_du) if k % 2 == 0 else (d_du, d_dv)  # up to sign
            depth = np.abs(step_out[sel] @ nrm)
            modules.append(_median(depth) if len(sel) else 0.0)
            # the blurred indicator of the white data modules next to the side: in modules along it at the
            # pixel's own place (perspective tilts the module edges), times the local module length
            white = np.zeros(len(sel))
            runs = _inner_runs(bits, k)
            if runs:
                scale = np.hypot(*step_along[sel].T) / spread
                for a, b in runs:
                    white += ndtr((b - along) * scale) - ndtr((a - along) * scale)
            bins = k * per_side + np.clip(((along - EDGE_MARGIN) / width).astype(int), 0, per_side - 1)
            cols.append((rel @ nrm, rel @ d, grey[yy[sel], xx[sel]].astype(np.float64), depth, white, bins))
        if min(modules) < 1.5:
            raise EdgeFitFailed(f"modules of {min(modules):.1f} px are too small for edge profiles")
        s, t, vals, depth, white, bin_id = (np.concatenate([c[j] for c in cols]) for j in range(6))
        try:
            e, var_e, blur, contrast, rms, ok, start = _fit_profiles(
                s, vals, depth, white, bin_id, n_bins, start, blur=None if pass_no == 0 else spread,
                tol=1e-2 if pass_no < passes - 1 else 1e-3)
        except np.linalg.LinAlgError:
            raise EdgeFitFailed("singular edge profile fit") from None
        t_bin = np.bincount(bin_id, weights=t, minlength=n_bins) / np.maximum(np.bincount(bin_id, minlength=n_bins), 1)
        if not ok.any():
            raise EdgeFitFailed("no edge profile could be fitted")
        typical = _median(contrast[ok])
        if pass_no == 0:  # one blur for the whole marker from here on; a profile that needs another is not a clean step
            spread = _median(blur[ok])
            plain = np.abs(blur / spread - 1.0) < 0.4
        else:  # a shadow edge or a stain across a profile: residuals well above the others'
            plain = rms < 2.5 * _median(rms[ok])
        ab, cov_ab, kept, fitted = np.zeros(8), np.zeros((8, 8)), 0, 0
        for k in range(4):
            sl = slice(k * per_side, (k + 1) * per_side)
            good = ok[sl] & plain[sl] & (np.abs(e[sl]) < reach * modules[k]) & (contrast[sl] > 0.3 * typical) \
                & (blur[sl] > 0.2) & (blur[sl] < modules[k])
            tk, ek, vk = t_bin[sl][good], e[sl][good], var_e[sl][good]
            line = _robust_line(tk, ek, vk)
            if line is not None and np.ptp(tk[line[2]]) < MIN_SPAN * lengths[k] * (n - 2 * EDGE_MARGIN) / n:
                line = None  # the good profiles bunch up: their slope is not worth much
            if line is None:  # too few good profiles (a shadow along the side, a stain): cv2's side as a prior
                line = _robust_line(tk, ek, vk, prior=_cv2_prior(cv2_quad, k, frames[k]))
                if line is None:
                    raise EdgeFitFailed(f"side {k}: no line")
            else:
                fitted += 1
            (a, b), cov, keep = line
            if max(abs(a), abs(a + b * lengths[k])) > reach * modules[k]:
                raise EdgeFitFailed(f"side {k}: moved by {max(abs(a), abs(a + b * lengths[k])):.2f} px, more than "
                                    f"{reach:.2f} module")
            ab[2 * k:2 * k + 2] = a, b
            cov_ab[2 * k:2 * k + 2, 2 * k:2 * k + 2] = cov
            kept += int(keep.sum())
        if not fitted:
            raise EdgeFitFailed(f"no side has enough good edge profiles (of {per_side} each)")
        new_quad = _quad_from(frames, ab)
        if not np.all(np.isfinite(new_quad)):
            raise EdgeFitFailed("neighbouring sides do not meet")
        quad = new_quad
        if pass_no < passes - 1:
            continue
        centre = np.array(diagonal_centre(new_quad))
        jac = np.empty((2, 8))
        for j in range(8):
            step = np.zeros(8)
            step[j] = 1e-5
            jac[:, j] = (np.array(diagonal_centre(_quad_from(frames, ab + step))) - centre) / 1e-5
        cov_c = jac @ cov_ab @ jac.T
        return EdgeFit(new_quad, float(centre[0]), float(centre[1]), cov_c, float(np.sqrt(max(np.trace(cov_c), 0.0))),
                       spread, kept, fitted)
    raise EdgeFitFailed("no pass")


def side_length(quad: np.ndarray) -> float:
    return float(np.mean(np.linalg.norm(quad - np.roll(quad, -1, axis=0), axis=1)))
