"""The full-resolution scores that tell a target from a look-alike once its centre is known.

The edge score (NCC of the band-passed pattern), the extent score (the target's corners beyond the
searched disc), the continuation score (the pattern must not go on beyond the target's outline)
and self-similarity (a pattern that still matches itself drawn larger). The gate's bars for them
are in :mod:`gate`; :mod:`search` computes them for every verified hit.
"""

import math
from typing import Optional

import numpy as np

from .kernels import disc_mask
from .opencv import cv2

# Band-pass of the edge check: a difference of Gaussians of EDGE_SIGMA and EDGE_RATIO times that,
# with EDGE_SIGMA at least 0.7 px and a fortieth of the target (a large target's edges are wider
# in pixels: motion, focus, JPEG). Flat paint and the pattern's coarse shape fall out; what is left
# is where the edges are.
EDGE_SIGMA, EDGE_RATIO = 0.7, 2.5
# Below this the pattern's edges are not there at all (texture of its coarse shape): dropped. Between
# this and gate.MIN_EDGE_SCORE a hit is kept for review.
EDGE_REJECT = 0.5


def _band_pass(img: np.ndarray, sigma: float) -> np.ndarray:
    return cv2.GaussianBlur(img, (0, 0), sigma) - cv2.GaussianBlur(img, (0, 0), EDGE_RATIO * sigma)


def posed_template(template: np.ndarray, footprint: float, angle: Optional[float], side: int, border: int) -> np.ndarray:
    """``template`` turned by ``angle`` and scaled so its shorter side is ``footprint`` px, centred on a
    ``side`` px square (outside it: ``border``, an OpenCV border mode)."""
    th, tw = template.shape
    scale = footprint / float(min(th, tw))
    src = template if scale >= 0.75 else cv2.GaussianBlur(template, (0, 0), round(0.5 / scale, 2))
    mat = _pose_matrix(template.shape, scale, angle, side)
    return cv2.warpAffine(src, mat, (side, side), flags=cv2.INTER_LINEAR, borderMode=border)


def _pose_matrix(shape, scale: float, angle: Optional[float], side: int) -> np.ndarray:
    th, tw = shape
    mat = cv2.getRotationMatrix2D((tw / 2.0 - 0.5, th / 2.0 - 0.5), -(angle or 0.0), scale)
    mat[0, 2] += side / 2.0 - tw / 2.0
    mat[1, 2] += side / 2.0 - th / 2.0
    return mat


def square_about(grey: np.ndarray, x: float, y: float, side: int) -> Optional[np.ndarray]:
    """The ``side`` px square of ``grey`` centred on (x, y) (sub-pixel), or None if it leaves ``grey``."""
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
    size = max(8, int(round(footprint)))
    sigma = max(EDGE_SIGMA, footprint / 40.0)
    h, w = grey.shape
    # as much context as the band-pass wants (3 sigma of its wider Gaussian) and the image holds
    room = min(x, y, w - x, h - y) - size / 2.0 - 1.0
    if room < 0:
        return None
    pad = int(min(math.ceil(3.0 * EDGE_RATIO * sigma), math.floor(room)))
    side = size + 2 * pad
    patch = square_about(grey, x, y, side)
    kern = posed_template(template, footprint, angle, side, cv2.BORDER_REPLICATE)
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
    th, tw = template.shape
    side = int(math.ceil(footprint * math.sqrt(2.0))) + 4
    patch = square_about(grey, x, y, side)
    if patch is None:
        return None
    # blurred as an orthophoto is (resampling, optics): a corner's tip is next to the outline on two
    # sides, and its contrast in the image is what blur leaves of it
    model = cv2.GaussianBlur(posed_template(template, footprint, angle, side, cv2.BORDER_CONSTANT), (0, 0), EXTENT_BLUR)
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
    if mask is not None:
        return None
    outer = footprint * (1.0 + 2.0 * CONTINUATION_RING)
    side = int(math.ceil(outer * math.sqrt(2.0))) + 4
    patch = square_about(grey, x, y, side)
    if patch is None:
        return None
    model = posed_template(template, footprint, angle, side, cv2.BORDER_REPLICATE)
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
    wide = square_about(grey, x, y, side + 2 * pad)
    if wide is None:
        return plain
    carried = posed_template(template, footprint, angle, side + 2 * pad, cv2.BORDER_REPLICATE)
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
    side = int(round(GROWTH_PX))
    image = np.asarray(template, dtype=np.float32)
    # both drawn the same way and blurred alike, so that only the pattern's change is measured
    drawn, grown = (cv2.GaussianBlur(posed_template(image, GROWTH_PX * f, 0.0, side, cv2.BORDER_REPLICATE), (0, 0), 1.0)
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
