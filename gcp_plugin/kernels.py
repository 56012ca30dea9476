"""A template's disc kernels: its rotated and scaled copies, their symmetry, sizes and SVD banks.

A kernel is the template turned and resized to a given size, restricted to its inscribed disc,
zero mean and unit norm there (:func:`disc_kernel`). From them: the template's rotational symmetry
(:func:`symmetry_order`), the coarse kernel size that keeps its pattern (:func:`coarse_kernel`),
the scale step its pattern allows (:func:`scale_step`), the angles to try (:func:`angle_grid`) and
the rotated copies compressed into a few orthonormal basis kernels by an SVD (:class:`Bank`,
:func:`make_bank`), which :mod:`match` correlates with the image.
"""

import math
from dataclasses import dataclass
from functools import lru_cache
from typing import Dict, List, Sequence, Tuple

import numpy as np

from .opencv import cv2

COARSE_KERNEL = 10  # target diameter at the search level, px (at least: see coarse_kernel)
# A pattern with fine structure (a ring's narrow rings) does not survive being shrunk to 10 px: its
# coarse kernel is the smallest of these that keeps it (NCC of the shrunk-and-restored template with
# the template over the disc) at KERNEL_FIDELITY.
KERNEL_SIZES = (10, 12, 14, 17, 20, 24)
KERNEL_FIDELITY = 0.9
SHIFT_FIDELITY = 0.85
SCALE_RATIO = 1.3  # steps of a scale range: the coarse search and the verification scan cover +-14 %
# A pattern that changes fast with scale (a ring's radii) is searched at finer steps: the widest whose
# half-step mismatch keeps the template's NCC with itself at SCALE_FIDELITY.
SCALE_FIDELITY = 0.9
MIN_KERNEL = 8  # smallest kernel that still carries a pattern
BASIS_ENERGY = 0.97  # share of the rotated copies' energy the basis keeps


@lru_cache(maxsize=512)
def disc_mask(size: int) -> np.ndarray:
    """The disc inscribed in a ``size`` px square (read-only: shared between calls)."""
    c = size / 2.0
    yy, xx = np.mgrid[0:size, 0:size] + 0.5
    disc = np.hypot(xx - c, yy - c) <= c
    disc.flags.writeable = False
    return disc


_BLURRED: Dict[Tuple[int, float], Tuple[np.ndarray, np.ndarray]] = {}


def _blurred(image: np.ndarray, sigma: float) -> np.ndarray:
    """``image`` low-passed before it is shrunk; kept per (image, sigma), since the same templates
    are shrunk for every candidate (the image itself is kept with it, so its id stays its own)."""
    key = (id(image), sigma)
    hit = _BLURRED.get(key)
    if hit is None or hit[0] is not image:
        if len(_BLURRED) > 256:
            _BLURRED.clear()
        hit = (image, cv2.GaussianBlur(image, (0, 0), sigma))
        _BLURRED[key] = hit
    return hit[1]


def disc_kernel(image: np.ndarray, size: int, angle_deg: float, stretch: float = 1.0) -> Tuple[np.ndarray, np.ndarray]:
    """``image`` turned clockwise (as seen on screen, y down) by ``angle_deg`` and resized so its
    shorter side is ``size`` px (times ``stretch``), restricted to the inscribed ``size`` px disc,
    zero mean and unit norm there."""
    h, w = image.shape
    scale = size * stretch / float(min(h, w))
    src = image if scale >= 0.75 else _blurred(image, round(0.5 / scale, 2))
    # cv2 turns counter-clockwise on screen for a positive angle; its centre is in index coordinates
    mat = cv2.getRotationMatrix2D((w / 2.0 - 0.5, h / 2.0 - 0.5), -angle_deg, scale)
    mat[0, 2] += size / 2.0 - w / 2.0
    mat[1, 2] += size / 2.0 - h / 2.0
    k = cv2.warpAffine(src, mat, (size, size), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    disc = disc_mask(size)
    k = k.astype(np.float64)
    k = np.where(disc, k - k[disc].mean(), 0.0)
    norm = float(np.linalg.norm(k))
    return (k / norm if norm > 0 else k).astype(np.float32), disc


def symmetry_order(image: np.ndarray) -> int:
    """Rotational symmetry of a template in the correlation sense: 0 (any angle), 4, 2 or 1."""
    size = int(min(image.shape))
    ref, _ = disc_kernel(image, size, 0.0)

    def same(angle):
        k, _ = disc_kernel(image, size, angle)
        return float((k * ref).sum())

    if min(same(a) for a in (20.0, 45.0, 70.0)) > 0.95:
        return 0
    if same(90.0) > 0.9:
        return 4
    if same(180.0) > 0.9:
        return 2
    return 1


def _shifted(image: np.ndarray, size: int, dx: float, dy: float) -> np.ndarray:
    """disc_kernel of ``image`` at ``size`` px, its content moved by (dx, dy) kernel pixels."""
    h, w = image.shape
    f = size / float(min(h, w))
    moved = cv2.warpAffine(np.ascontiguousarray(image, dtype=np.float32), np.float32([[1, 0, dx / f], [0, 1, dy / f]]),
                           (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
    return disc_kernel(moved, size, 0.0)[0]


def coarse_kernel(image: np.ndarray) -> int:
    """The coarse kernel size (px) at which the template's pattern still reads: shrunk and restored it
    keeps KERNEL_FIDELITY, and half a kernel pixel off (the grid of the search) it keeps SHIFT_FIDELITY."""
    side = int(min(image.shape))
    ref, disc = disc_kernel(image, side, 0.0)
    for k in KERNEL_SIZES:
        if k >= side:
            return k
        small = cv2.resize(np.ascontiguousarray(image, dtype=np.float32), (k, k), interpolation=cv2.INTER_AREA)
        back = cv2.resize(small, (side, side), interpolation=cv2.INTER_LINEAR)
        restored, _ = disc_kernel(back, side, 0.0)
        centred, _ = disc_kernel(image, k, 0.0)
        off = float((_shifted(image, k, 0.5, 0.5) * centred).sum())
        if float((restored * ref).sum()) >= KERNEL_FIDELITY and off >= SHIFT_FIDELITY:
            return k
    return KERNEL_SIZES[-1]


def scale_step(image: np.ndarray, kernel: int) -> float:
    """The ratio between neighbouring search scales the template tolerates (at most SCALE_RATIO)."""
    ref, _ = disc_kernel(image, kernel, 0.0)
    step = SCALE_RATIO
    for half in (1.14, 1.1, 1.07, 1.05, 1.035):
        worst = min(float((disc_kernel(image, kernel, 0.0, s)[0] * ref).sum()) for s in (half, 1.0 / half))
        if worst >= SCALE_FIDELITY:
            return min(step, half * half)
    return 1.035 * 1.035


def finer_scales(scales: Sequence[float], step: float) -> List[float]:
    """``scales`` with the gaps of a range (neighbours at most SCALE_RATIO apart) cut to ``step``."""
    out = sorted(set(float(v) for v in scales))
    if step >= SCALE_RATIO * 0.999 or len(out) < 2:
        return out
    finer = [out[0]]
    for lo, hi in zip(out[:-1], out[1:]):
        gap = hi / lo
        n = int(math.ceil(math.log(gap) / math.log(step) - 1e-9)) if gap <= SCALE_RATIO * 1.02 else 1
        finer.extend(lo * gap ** (i / n) for i in range(1, n + 1))
    return finer


def angle_grid(order: int, size: int, rotation: bool) -> np.ndarray:
    """Clockwise angles to try, spaced so the disc's rim moves about one pixel between them."""
    if not rotation or order == 0:
        return np.array([0.0])
    span = 360.0 / order
    step = min(10.0, math.degrees(2.0 / size))
    n = max(2, int(math.ceil(span / step)))
    return np.arange(n) * (span / n)


@dataclass
class Bank:
    """One template's rotated copies at one kernel size, as an orthonormal basis plus coefficients."""

    size: int
    angles: np.ndarray
    basis: List[np.ndarray]
    coeffs: np.ndarray  # (n_angles, K): copy i = sum_k coeffs[i, k] * basis[k]
    disc: np.ndarray


def make_bank(image: np.ndarray, size: int, order: int, rotation: bool) -> Bank:
    angles = angle_grid(order, size, rotation)
    disc = disc_mask(size)
    copies = np.array([disc_kernel(image, size, a)[0][disc].astype(np.float64) for a in angles])
    if len(angles) == 1:
        vecs, coeffs = copies, np.ones((1, 1))
    else:
        _, sing, vt = np.linalg.svd(copies, full_matrices=False)
        share = np.cumsum(sing ** 2) / np.sum(sing ** 2)
        k = int(min(len(sing), np.searchsorted(share, BASIS_ENERGY) + 1))
        vecs = vt[:k]
        coeffs = copies @ vecs.T
    basis = []
    for vec in vecs:
        kern = np.zeros((size, size), dtype=np.float32)
        kern[disc] = vec
        basis.append(kern)
    return Bank(size, angles, basis, coeffs, disc)
