"""The search of one tile (or one window of a raw frame): coarse candidates, then each verified and
refined at full resolution (:func:`search_tile`), and :func:`tile_job`, the plain function a worker
runs per tile (read, then search). Both pipelines, orthophotos and raw frames, search through here.

Every stage is invariant to gain and offset: the coarse levels are normalised each, and the
full-resolution checks subtract their patch's mean; the grey image is used as read.
"""

import math
from typing import Optional, Tuple

import numpy as np

from .coded import detect_markers, fit_score
from .errors import Cancelled, GcpError, InputError
from .gate import MAX_CONTINUATION_SCORE, SYMMETRY_BARS, weak
from .gauss_newton import Refined
from .io import Tile, first_line, read_tile, read_windows
from .kernels import COARSE_KERNEL
from .match import SCALE_TIE, Candidate, coarse_candidates, suppress
from .opencv import cv2
from .params import DetectParams
from .refine import refine
from .scores import EDGE_REJECT, continuation_score, edge_score, extent_score, self_similar
from .search_plan import SearchPlan
from .shadow_fit import SHADOW_ALONG_INFLATION, SHADOW_ALONG_PX, SHADOW_RADII, deshadowed, shadow_along_pattern, stable_sigma
from .verify import disc_score, verify, verify_reach
from .worn_fit import trusted_worn, worn_sigma


def search_margin(footprint: float) -> float:
    """How far (px) the full-resolution check looks around a coarse candidate."""
    return max(2.0, 1.5 * footprint / COARSE_KERNEL)


def needed_overlap(footprint: float) -> int:
    """Overlap that holds a target of ``footprint`` px and its verification window whole."""
    return int(math.ceil(2 * verify_reach(footprint, search_margin(footprint)) + 2))


DEFAULT_OVERLAP = 256  # coded targets (their size is not known before decoding)
MIN_OVERLAP = 64  # the automatic overlap of template searches: what the largest template needs, at least this


def tiling(params: DetectParams, plan: SearchPlan) -> Tuple[int, int]:
    """(chunk_size, overlap) for a plan. An explicit overlap must hold the largest matched footprint,
    or targets at seams are lost; the automatic one is raised to it (and the tiles with it)."""
    big = max(plan.searches, key=lambda s: (s.full_size, s.scale))
    need = needed_overlap(big.full_size)
    if params.overlap is None:
        overlap = max(MIN_OVERLAP, need)
        return max(params.chunk_size, 2 * overlap), overlap
    if need > params.overlap:
        name = plan.templates[big.template].name
        raise InputError(
            f"overlap {params.overlap} px is smaller than the largest template footprint with its search "
            f"margin ({need} px: template '{name}' at scale {big.scale:g}); set overlap to at least {need}"
        )
    return params.chunk_size, params.overlap


def coded_tile(grey, valid, params: DetectParams):
    """Coded markers of one tile as candidates in tile coordinates (their IDs decoded)."""

    integral = cv2.integral(valid.astype(np.uint8))
    h, w = grey.shape
    cands = []
    for m in detect_markers(grey, params.coded):
        x0, y0 = (int(max(0, np.floor(v))) for v in m.corners.min(axis=0))
        x1, y1 = int(min(w, np.ceil(m.corners[:, 0].max()))), int(min(h, np.ceil(m.corners[:, 1].max())))
        area = max(1, (x1 - x0) * (y1 - y0))
        box = integral[y1, x1] - integral[y0, x1] - integral[y1, x0] + integral[y0, x0]
        edge = m.corners[1] - m.corners[0]
        angle = float(np.degrees(np.arctan2(edge[1], edge[0])) % 360.0)
        cands.append(Candidate(m.x, m.y, fit_score(grey, m, params.coded), None, angle, -1, 1.5 * m.side_px,
                               float(box) / area, sigma_px=m.sigma_px, marker_id=m.marker_id))
    return suppress(cands), len(cands)


def search_tile(grey, valid, plan: Optional[SearchPlan], params: DetectParams, cancelled=None):
    """Candidates of one tile, verified and refined at full resolution, in tile coordinates."""
    if params.coded:
        return coded_tile(grey, valid, params)
    # Every stage is invariant to gain and offset: the coarse levels are normalised each, and the
    # full-resolution checks subtract their patch's mean; the grey image is used as read.
    cands, raw = coarse_candidates(
        grey, valid, plan, params.min_threshold, params.k_sigma, params.max_candidates_per_tile, cancelled,
    )
    hits = []
    for c in cands:
        if cancelled is not None and cancelled():
            raise Cancelled("cancelled")
        hit = _check(grey, valid, plan, c, params)
        if hit is not None:
            hits.append(hit)
    return suppress(hits), raw


# A shadow fit is tried only for hits whose edges are there: a shadow edge costs some of the edge
# score (it adds an edge of its own), so the bar sits below gate.MIN_EDGE_SCORE.
SHADOW_EDGE = 0.6
SHADOW_SCORE_MARGIN = 0.1


def _check(grey, valid, plan: SearchPlan, cand: Candidate, params: DetectParams) -> Optional[Candidate]:
    """A coarse candidate verified and refined on ``grey`` (full resolution), or None if it fails."""
    # A shadow across the target costs its plain score: a hit up to SHADOW_SCORE_MARGIN below the
    # threshold is kept until the shadow model has had its say (its score is then measured without
    # the shadow); what stays below the threshold is dropped.
    hit = verify(grey, plan, cand, search_margin(cand.footprint), params.min_threshold)
    if hit is None or hit.score < params.min_threshold - SHADOW_SCORE_MARGIN:
        return None
    template = plan.templates[hit.template].image
    first = edge_score(grey, template, hit.x, hit.y, hit.footprint, hit.angle)
    if first is not None and first < EDGE_REJECT:
        return None  # texture of the pattern's coarse shape without its edges: not worth a review row
    # a shadow fit only where the target's edges are there
    shadows = first is None or first >= SHADOW_EDGE
    if hit.score < params.min_threshold and not (shadows and plan.point_symmetric(hit.template)):
        return None  # below the threshold, and no shadow model will measure it again: refining it is wasted
    refine(grey, plan, hit, SYMMETRY_BARS, shadows=shadows)
    edge = clear = None
    if hit.shadow:
        # a shadow the centre was fitted with costs the plain scores: measure them with it divided out
        clear, ox, oy = deshadowed(grey, hit.x, hit.y, 0.75 * hit.footprint + 8, hit.shadow_params)
        # The model is fitted near the centre (see refine): divided out further away, where a bent or
        # banded shadow may go on otherwise, it can cost more than the shadow did. A shadow only
        # changes brightness, so the target scores at least what either measurement shows.
        score = disc_score(clear, template, hit.x - ox, hit.y - oy, hit.footprint, hit.angle)
        edge = edge_score(clear, template, hit.x - ox, hit.y - oy, hit.footprint, hit.angle)
        hit.score = max(score, hit.score) if score is not None else hit.score
        if edge is not None and first is not None:
            edge = max(edge, first)
    smallest, largest = plan.footprint_range(hit.template)
    if not hit.shadow and _extend(grey, template, hit, largest):
        edge = None  # measured again at the size found
    hit.edge = edge if edge is not None else edge_score(grey, template, hit.x, hit.y, hit.footprint, hit.angle)
    if hit.score < params.min_threshold:
        return None
    mask = plan.templates[hit.template].mask
    hit.continuation = continuation_score(grey, template, mask, hit.x, hit.y, hit.footprint, hit.angle)
    if hit.continuation is not None and hit.continuation > MAX_CONTINUATION_SCORE:
        _grow(grey, template, mask, hit)
    # SCALES says how large the targets are: a match of another size (a dash matched as a tiny
    # checker, the inner part of a larger look-alike) is not one of them
    if not smallest <= hit.footprint <= largest:
        return None
    hit.extent = extent_score(grey, template, mask, hit.x, hit.y, hit.footprint, hit.angle)
    if clear is not None:  # the corners' pattern too, with the fitted shadow divided out (as above)
        clear_extent = extent_score(clear, template, mask, hit.x - ox, hit.y - oy, hit.footprint, hit.angle)
        if clear_extent is not None and hit.extent is not None:
            hit.extent = max(hit.extent, clear_extent)
    hit.valid_fraction = _valid_share(valid, hit.x, hit.y, hit.footprint)  # the full-resolution mask decides
    if hit.shadow and not weak(hit.score, hit.sigma_px, hit.symmetry, hit.edge, params.min_threshold, True,
                               hit.extent, hit.continuation, hit.footprint):
        # a shadow centre that would be validated: does it hold on a smaller and a larger disc?
        fitted = Refined(hit.x, hit.y, hit.sigma_px, True, hit.symmetry, hit.shadow_params)
        hit.sigma_px = stable_sigma(grey, fitted, hit.footprint, hit.plain_symmetry)
        # a shadow edge that runs on one of the pattern's own edges: the refits cannot show the trade
        if hit.sigma_px is not None and shadow_along_pattern(template, hit.footprint, hit.angle, hit.shadow_params,
                                                             SHADOW_RADII[-1] * hit.footprint) >= SHADOW_ALONG_PX:
            hit.sigma_px *= SHADOW_ALONG_INFLATION
    if hit.shadow and plan.point_symmetric(hit.template) and weak(hit.score, hit.sigma_px, hit.symmetry, hit.edge,
                                                                   params.min_threshold, True, hit.extent, hit.continuation,
                                                                   hit.footprint):
        if _worn_instead(grey, hit):  # a shadow model that does not hold: a mark the robust centre leaves out
            # the scores measured with that shadow divided out, and at the old centre, no longer stand
            hit.score = disc_score(grey, template, hit.x, hit.y, hit.footprint, hit.angle) or 0.0
            hit.edge = edge_score(grey, template, hit.x, hit.y, hit.footprint, hit.angle)
            hit.extent = extent_score(grey, template, mask, hit.x, hit.y, hit.footprint, hit.angle)
            hit.continuation = continuation_score(grey, template, mask, hit.x, hit.y, hit.footprint, hit.angle)
    if hit.worn_share is not None and not weak(hit.score, hit.sigma_px, hit.symmetry, hit.edge, params.min_threshold,
                                               extent_score=hit.extent, continuation_score=hit.continuation,
                                               footprint_px=hit.footprint, worn=True):
        # a worn centre that would be validated: its sigma is how far it moves on a smaller and a larger disc
        hit.sigma_px = worn_sigma(grey, Refined(hit.x, hit.y, hit.sigma_px, True, hit.symmetry), hit.footprint)
    return hit


def _worn_instead(grey, hit) -> bool:
    """The worn target's robust centre (worn_fit) in place of a shadow fit the gate would not validate, when it
    reaches the worn bar: whether it took its place (the caller measures the scores again there)."""
    found = trusted_worn(grey, hit.x, hit.y, hit.footprint, SYMMETRY_BARS[2])
    if found is None:
        return False
    worn, hit.worn_share = found
    hit.x, hit.y, hit.sigma_px, hit.symmetry = worn.x, worn.y, worn.sigma_px, worn.symmetry
    hit.shadow, hit.shadow_params, hit.plain_symmetry = False, None, None
    return True


GROW_STEP, GROW_MAX = 1.08, 3.0  # growth of self-similar matches: steps, and how far at most


# The score a growth step may lose: SCALE_TIE, and more on a small target, whose disc gains a ring of
# blurred outline and a pixel of rounding at every step (0.04 from 11.5 to 13.5 px on a 13.5 px checker).
GROW_TIE_PX = 0.5


# A step of _extend may cost this much of the best score, far less than verification's SCALE_TIE:
# a ring of plate or ground beyond a checker costs it 0.005-0.01 per 8 % step, so only a pattern
# that truly goes on (a bowtie matched at 0.8 of its size keeps 0.999) is carried further.
EXTEND_TIE = 0.003


def _extend(grey, template, hit: Candidate, largest: float) -> bool:
    """Verification's rule (of near-equal scores the largest scale), carried on past its scan, which
    reaches 1.15x the coarse scale: a self-similar pattern (a checker, a bowtie of triangles) matches
    at every size inside itself, and its own size is where the score gives way. A look-alike larger
    than the target is then measured (extent, continuation) at its own size. True when it grew."""
    best = disc_score(grey, template, hit.x, hit.y, hit.footprint, hit.angle)
    if best is None:
        return False
    footprint = hit.footprint
    while footprint * GROW_STEP <= largest:
        score = disc_score(grey, template, hit.x, hit.y, footprint * GROW_STEP, hit.angle)
        if score is None or score < best - EXTEND_TIE:
            break
        footprint *= GROW_STEP
        best = max(best, score)
    if footprint == hit.footprint:
        return False
    hit.scale, hit.footprint = hit.scale * footprint / hit.footprint, footprint
    return True


def _grow(grey, template, mask, hit: Candidate) -> None:
    """A self-similar pattern (a checker, a cross) matches at every size inside itself: when it goes on
    past the matched outline, try larger sizes that match as well, and keep the first whose outline
    the pattern does not cross (the target's own size). Nothing changes when none does.

    Only a self-similar pattern (scores.self_similar): a square with a cross is not (its bars are a
    fixed share of its side), so it scores best at its own size, and one that goes on past its
    outline there is a look-alike of other proportions (a thinner cross in a larger square): it
    stays what it is."""
    if not self_similar(template):
        return
    factor = 1.0
    while factor * GROW_STEP <= GROW_MAX:
        factor *= GROW_STEP
        footprint = hit.footprint * factor
        score = disc_score(grey, template, hit.x, hit.y, footprint, hit.angle)
        if score is None or score < hit.score - SCALE_TIE - GROW_TIE_PX / footprint:
            return
        continuation = continuation_score(grey, template, mask, hit.x, hit.y, footprint, hit.angle)
        if continuation is None or continuation <= MAX_CONTINUATION_SCORE:
            hit.scale, hit.footprint, hit.score, hit.continuation = hit.scale * factor, footprint, score, continuation
            hit.edge = edge_score(grey, template, hit.x, hit.y, footprint, hit.angle)
            return


def _valid_share(valid: np.ndarray, x: float, y: float, footprint: float) -> float:
    """Share of valid pixels in the square of side ``footprint`` centred on (x, y)."""
    h, w = valid.shape
    half = footprint / 2.0
    x0, y0 = max(0, int(math.floor(x - half))), max(0, int(math.floor(y - half)))
    x1, y1 = min(w, int(math.ceil(x + half))), min(h, int(math.ceil(y + half)))
    if x1 <= x0 or y1 <= y0:
        return 0.0
    return float(valid[y0:y1, x0:x1].mean())


def tile_job(path: str, tile: Tile, plan: Optional[SearchPlan], params: DetectParams, cancelled=None,
             factor: int = 1, coarse: Optional[Tuple[np.ndarray, np.ndarray]] = None):
    """Read and search one tile: ("ok", (candidates, raw)), ("empty", None) or ("error", reason).

    With ``factor`` > 1 (the raster has an overview that fine, see io.overview_factor) the coarse
    search reads the tile from that overview and only windows around its candidates are read at
    full resolution; otherwise the tile is read once at full resolution and decimated in memory.
    A plain function of plain inputs, so it runs in a local thread or on a Dask worker alike.
    ``coarse``: the tile as read at ``factor`` already (:func:`io.decimated_tile`), not read again.
    """
    if cancelled is not None and cancelled():
        raise Cancelled("cancelled")
    overview = factor > 1 and plan is not None and not params.coded
    try:
        grey, valid = coarse if overview and coarse is not None else read_tile(path, tile, factor if overview else 1)
    except GcpError:
        raise
    except Exception as exc:  # GDAL/rasterio read failure of one tile: logged, the run goes on
        return "error", first_line(exc)
    if not valid.any():
        return "empty", None
    if not overview:
        return "ok", search_tile(grey, valid, plan, params, cancelled)
    cands, raw, boxes = coarse_boxes(grey, valid, tile, plan, params, cancelled)
    del grey, valid
    try:
        windows = read_windows(path, boxes)
    except GcpError:
        raise
    except Exception as exc:
        return "error", first_line(exc)
    return "ok", (check_windows(cands, boxes, windows, tile, plan, params, cancelled), raw)


def coarse_boxes(grey, valid, tile: Tile, plan: SearchPlan, params: DetectParams, cancelled=None):
    """(candidates, raw count, boxes) of a tile's coarse search on its decimated read (``grey``, ``valid``):
    the candidates in full-resolution tile px, and for each the full-resolution box (raster px, clipped to
    the tile) its check reads."""
    cands, raw = coarse_candidates(grey, valid, plan, params.min_threshold, params.k_sigma,
                                   params.max_candidates_per_tile, cancelled, full_shape=(tile.height, tile.width))
    boxes = []
    for c in cands:  # the full-resolution neighbourhood verify and refine use, clipped to the tile
        reach = verify_reach(c.footprint, search_margin(c.footprint)) + 2
        x0, y0 = max(0, int(math.floor(c.x - reach))), max(0, int(math.floor(c.y - reach)))
        x1, y1 = min(tile.width, int(math.ceil(c.x + reach))), min(tile.height, int(math.ceil(c.y + reach)))
        boxes.append(Tile(len(boxes), tile.col + x0, tile.row + y0, x1 - x0, y1 - y0))
    return cands, raw, boxes


def check_windows(cands, boxes, windows, tile: Tile, plan: SearchPlan, params: DetectParams, cancelled=None):
    """The coarse candidates of :func:`coarse_boxes` verified and refined on their full-resolution
    ``windows`` ((grey, valid) per box), in tile px."""
    hits = []
    for c, box, (g, v) in zip(cands, boxes, windows):
        if cancelled is not None and cancelled():
            raise Cancelled("cancelled")
        dx, dy = box.col - tile.col, box.row - tile.row
        c.x, c.y = c.x - dx, c.y - dy
        hit = _check(g, v, plan, c, params)
        if hit is not None:
            hit.x, hit.y = hit.x + dx, hit.y + dy
            hits.append(hit)
    return suppress(hits)
