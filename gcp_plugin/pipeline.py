"""The stages wired together: read -> match -> merge -> georeference -> gate, then the outputs.

``run_detection`` is what the CLI and the Processing algorithms call. It never raises for one
bad input file: the file is reported in ``RunResult.inputs`` with its reason and the others go
on. It raises for problems that concern the whole run (parameters, templates, target CRS).
"""

import logging
import math
import os
import re
from concurrent.futures import FIRST_COMPLETED, BrokenExecutor, wait
from dataclasses import asdict, dataclass, field
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from .errors import Cancelled, CrsError, GcpError, InputError
from .executor import pool_kind, task_pool
from .gate import MAX_CONTINUATION_SCORE, Aoi, apply_gate, weak
from .georef import Georef, TransformerCache, build_georef, crs_label, mixed_crs_warning, parse_crs
from .io import (
    RasterInfo,
    Tile,
    file_sha256,
    first_line,
    overview_factor,
    plan_tiles,
    raster_info,
    read_tile,
    read_windows,
)
from .match import COARSE_KERNEL, SCALE_RATIO, SCALE_TIE, Candidate, SearchPlan, build_plan, coarse_candidates, suppress
from .projdata import ensure_proj_data
from .records import VALIDATED, Detection
from .refine import (
    EDGE_REJECT,
    SHADOW_ALONG_INFLATION,
    SHADOW_ALONG_PX,
    SHADOW_RADII,
    Refined,
    continuation_score,
    deshadowed,
    disc_score,
    edge_score,
    extent_score,
    refine,
    self_similar,
    shadow_along_pattern,
    stable_sigma,
    verify,
    verify_reach,
)
from .support import prepare_templates
from .targets import Template

log = logging.getLogger("gcp_plugin")

Progress = Callable[..., None]


@dataclass
class DetectParams:
    chunk_size: int = 2048
    overlap: Optional[int] = None  # None: what the largest template needs (needed_overlap), at least 64 px
    max_workers: int = 4
    min_threshold: float = 0.75
    k_sigma: float = 1.5
    scales: Tuple[float, ...] = (1.0, 0.75, 0.5)
    target_crs: Optional[str] = None
    max_candidates_per_tile: int = 200
    rotation: bool = True
    coded: Optional[str] = None  # a coded target dictionary (coded.CODED_TYPES) instead of templates
    gcp_pattern: str = "GCP{id}"  # GCP name of a coded marker, unless id_mapping names it
    id_mapping: Optional[Dict[int, str]] = None
    scheduler: Optional[str] = None  # a Dask scheduler address: tiles run on its workers (executor.task_pool)

    def check(self) -> None:
        if not 64 <= self.chunk_size <= 65536:
            raise InputError(f"chunk_size must be between 64 and 65536 px, got {self.chunk_size}")
        if self.overlap is not None and not 0 <= self.overlap < self.chunk_size:
            raise InputError(f"overlap must be at least 0 and below chunk_size ({self.chunk_size}), got {self.overlap}")
        if self.max_workers < 1:
            raise InputError(f"max_workers must be at least 1, got {self.max_workers}")
        if not 0.0 <= self.min_threshold <= 1.0:
            raise InputError(f"min_threshold must be between 0 and 1, got {self.min_threshold}")
        if not 0.0 <= self.k_sigma <= 10.0:
            raise InputError(f"k_sigma must be between 0 and 10, got {self.k_sigma}")
        if not self.scales or any(not (0.05 <= s <= 8.0) for s in self.scales):
            raise InputError(f"scales must be between 0.05 and 8, got {list(self.scales)}")
        if self.max_candidates_per_tile < 1:
            raise InputError("max_candidates_per_tile must be at least 1")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["scales"] = list(self.scales)
        return d




def parse_scales(text: str) -> Tuple[float, ...]:
    """'1.0,0.75,0.5' -> (1.0, 0.75, 0.5); a range 'MIN:MAX' -> geometric steps from MIN to MAX."""
    text = str(text).strip()
    if ":" in text:
        try:
            lo, hi = (float(v) for v in text.split(":"))
        except ValueError:
            raise InputError(f"scales '{text}' must be a range MIN:MAX, e.g. 0.6:1.6") from None
        if not 0 < lo <= hi:
            raise InputError(f"scales range '{text}' must have 0 < MIN <= MAX")
        n = max(1, int(math.ceil(math.log(hi / lo) / math.log(SCALE_RATIO)))) if hi > lo else 0
        return tuple(round(lo * (hi / lo) ** (i / n), 4) for i in range(n + 1)) if n else (lo,)
    try:
        values = tuple(float(v) for v in text.replace(";", ",").split(",") if v.strip())
    except ValueError:
        raise InputError(f"scales '{text}' must be numbers separated by commas, e.g. 1.0,0.75,0.5") from None
    if not values:
        raise InputError("scales must list at least one scale, e.g. 1.0,0.75,0.5")
    return values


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


@dataclass
class RunResult:
    records: List[Detection]
    inputs: List[dict]
    warnings: List[str]
    parameters: dict
    proj_data_dir: str
    target_crs: Optional[str]
    survey: object = None  # survey.Survey in the target CRS, once tie_to_survey ran
    association: object = None  # associate.Association

    @property
    def exported(self) -> List[Detection]:
        return [r for r in self.records if r.status == VALIDATED]

    @property
    def review(self) -> List[Detection]:
        return [r for r in self.records if r.status != VALIDATED]


@dataclass
class _FileJob:
    path: str
    info: RasterInfo
    tiles: List[Tile]
    report: dict = field(default_factory=dict)
    plan: Optional[SearchPlan] = None
    georef: Optional[Georef] = None
    factor: int = 1  # overview factor of the coarse search (1: full-resolution reads)


def coded_tile(grey, valid, params: DetectParams):
    """Coded markers of one tile as candidates in tile coordinates (their IDs decoded)."""
    import cv2

    from .coded import detect_markers, fit_score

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
    refine(grey, plan, hit, shadows=shadows)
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
    return hit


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

    Only a self-similar pattern (refine.self_similar): a square with a cross is not (its bars are a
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
             factor: int = 1):
    """Read and search one tile: ("ok", (candidates, raw)), ("empty", None) or ("error", reason).

    With ``factor`` > 1 (the raster has an overview that fine, see io.overview_factor) the coarse
    search reads the tile from that overview and only windows around its candidates are read at
    full resolution; otherwise the tile is read once at full resolution and decimated in memory.
    A plain function of plain inputs, so it runs in a local thread or on a Dask worker alike.
    """
    if cancelled is not None and cancelled():
        raise Cancelled("cancelled")
    overview = factor > 1 and plan is not None and not params.coded
    try:
        grey, valid = read_tile(path, tile, factor if overview else 1)
    except GcpError:
        raise
    except Exception as exc:  # GDAL/rasterio read failure of one tile: logged, the run goes on
        return "error", first_line(exc)
    if not valid.any():
        return "empty", None
    if not overview:
        return "ok", search_tile(grey, valid, plan, params, cancelled)
    cands, raw = coarse_candidates(grey, valid, plan, params.min_threshold, params.k_sigma,
                                   params.max_candidates_per_tile, cancelled, full_shape=(tile.height, tile.width))
    del grey, valid
    boxes = []
    for c in cands:  # the full-resolution neighbourhood verify and refine use, clipped to the tile
        reach = verify_reach(c.footprint, search_margin(c.footprint)) + 2
        x0, y0 = max(0, int(math.floor(c.x - reach))), max(0, int(math.floor(c.y - reach)))
        x1, y1 = min(tile.width, int(math.ceil(c.x + reach))), min(tile.height, int(math.ceil(c.y + reach)))
        boxes.append(Tile(len(boxes), tile.col + x0, tile.row + y0, x1 - x0, y1 - y0))
    try:
        windows = read_windows(path, boxes)
    except GcpError:
        raise
    except Exception as exc:
        return "error", first_line(exc)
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
    return "ok", (suppress(hits), raw)


CANCEL_POLL_S = 0.2  # how often a run waiting for its tiles looks at the caller's cancel request


def _search_file(job: _FileJob, plan: SearchPlan, params: DetectParams, tick, cancelled, warn) -> List[Candidate]:
    """Read and match every tile of one raster (in parallel), then merge duplicates across tiles."""
    results: Dict[int, tuple] = {}
    with task_pool(params.max_workers, params.scheduler, len(job.tiles), processes=True) as pool:
        log.info("%s: %d tiles searched in %s", job.path, len(job.tiles), pool_kind(pool))
        # the jobs' cancel check: the caller's own in threads, the pool's shared flag in worker
        # processes, none on a remote cluster (it cannot call back into this process)
        check = None if params.scheduler else getattr(pool, "cancel_check", cancelled)
        # the largest tiles first, the edge tiles' slivers last: the workers then finish together
        # (the results are taken in tile order whatever the order they ran in)
        order = sorted(job.tiles, key=lambda t: -t.width * t.height)
        futures = {pool.submit(tile_job, job.path, t, plan, params, check, job.factor): t for t in order}
        pending = set(futures)
        try:
            while pending:
                done, pending = wait(pending, timeout=CANCEL_POLL_S, return_when=FIRST_COMPLETED)
                if cancelled is not None and cancelled():
                    raise Cancelled("cancelled")
                for fut in done:
                    results[futures[fut].index] = fut.result()
                    tick()
        except BrokenExecutor as exc:
            raise GcpError(f"{job.path}: a worker process stopped before its tiles were searched "
                           f"(out of memory?): {first_line(exc)}") from None
        except BaseException:
            for f in futures:
                f.cancel()
            raise
    empty = [i for i, (kind, _) in results.items() if kind == "empty"]  # tiles without one valid pixel
    merged: List[Candidate] = []
    failed = []
    for tile in job.tiles:  # tile order, never completion order
        kind, found = results[tile.index]
        if kind == "error":
            failed.append({"tile": tile.index, "col": tile.col, "row": tile.row, "reason": found})
            continue
        cands, raw = found if kind == "ok" else ([], 0)
        flooded = raw > params.max_candidates_per_tile
        if flooded:
            warn(
                f"{job.path}: tile {tile.index} at col {tile.col}, row {tile.row} holds {raw} places that look like "
                f"the target; only the strongest {params.max_candidates_per_tile} were verified "
                f"(max_candidates_per_tile): a weaker target there may be missed"
            )
        for c in cands:
            c.x += tile.col
            c.y += tile.row
            c.flooded = flooded
            merged.append(c)
    job.report["failed_tiles"] = failed
    job.report["nodata_tiles"] = len(empty)
    return suppress(merged)


def _records(job: _FileJob, cands: List[Candidate], plan: Optional[SearchPlan], params: DetectParams,
             georef: Optional[Georef], aoi: Optional[Aoi], cache) -> List[Detection]:
    from .coded import gcp_name

    recs = []
    for c in cands:
        coded = c.marker_id is not None
        recs.append(Detection(
            file=job.path, pixel=(float(c.x), float(c.y)), score=float(c.score),
            scale=None if coded else float(c.scale / plan.factors[c.template]),
            template=params.coded if coded else plan.templates[c.template].name,
            angle_deg=c.angle, sigma_px=c.sigma_px, symmetry=c.symmetry, edge_score=c.edge, extent_score=c.extent,
            continuation_score=c.continuation, shadow_edge=c.shadow,
            footprint_px=None if coded else float(c.footprint), ambiguous=c.ambiguous,
            valid_fraction=c.valid_fraction, flood=c.flooded,
            marker_id=str(c.marker_id) if coded else None,
            gcp_name=gcp_name(c.marker_id, params.gcp_pattern, params.id_mapping) if coded else None,
        ))
    if georef is not None and recs:
        px = np.array([r.pixel[0] for r in recs])
        py = np.array([r.pixel[1] for r in recs])
        tx, ty, lon, lat = georef.pixel_to_target(px, py)
        for i, r in enumerate(recs):
            r.projected = (float(tx[i]), float(ty[i]))
            r.geographic = (float(lon[i]), float(lat[i]))
            r.source_crs = georef.source_label
            r.target_crs = georef.target_label
    local_aoi = aoi.to_crs(georef.target_crs, cache) if (aoi is not None and georef is not None) else None
    apply_gate(recs, georef, local_aoi, params.min_threshold)
    return recs


def _metric_plan(job: _FileJob, templates: Sequence[Template], params: DetectParams, georef: Optional[Georef]) -> SearchPlan:
    """The search plan of one raster when target sizes are given in metres (GSD from the raster)."""
    if georef is None:
        raise InputError(f"{job.path}: a target size in metres needs a georeferenced raster; give it in pixels")
    gsd = georef.ground_sample_distance(job.info.width / 2.0, job.info.height / 2.0)
    if not gsd > 0:
        raise InputError(f"{job.path}: the ground sample distance cannot be derived from its georeference")
    job.report["gsd_m"] = gsd
    factors = [t.size_m / gsd / float(min(t.image.shape)) if t.size_m else 1.0 for t in templates]
    return build_plan(templates, params.scales, params.rotation, factors)


def run_detection(
    paths: Sequence[str],
    templates: Sequence[Template],
    params: Optional[DetectParams] = None,
    aoi: Optional[Aoi] = None,
    progress: Optional[Progress] = None,
    cancelled: Optional[Callable[[], bool]] = None,
    on_warning: Optional[Callable[[str], None]] = None,
    hash_inputs: bool = True,
) -> RunResult:
    """Detect targets in every raster of ``paths``; see the module docstring for error handling.

    ``progress(done, total, label)`` is called after each tile (``label`` names the file);
    ``cancelled()`` is polled between tiles and between templates inside a tile.
    """
    params = params or DetectParams()
    params.check()
    if not paths:
        raise InputError("no input raster given")
    proj_dir = ensure_proj_data()
    given = list(templates)
    template_notes: List[dict] = []
    if not params.coded:
        templates, template_notes = prepare_templates(given)
    metric = any(t.size_m for t in templates)
    # With targets sized in metres the plan depends on each raster's GSD and is made per raster.
    plan = None if (metric or params.coded) else build_plan(templates, params.scales, params.rotation)
    if params.coded:
        from .coded import dictionary

        dictionary(params.coded)  # an unknown dictionary, or OpenCV without aruco, fails the run up front
    if plan is not None:
        tiling(params, plan)  # an explicit overlap that is too small fails the whole run, before any reading
    if params.target_crs:
        tgt = parse_crs(params.target_crs, "target CRS")
        if not tgt.is_projected:
            raise CrsError(
                f"target CRS {params.target_crs} is geographic (degrees); choose a projected CRS such as a UTM zone"
            )
    warnings: List[str] = []

    def warn(message: str) -> None:
        warnings.append(message)
        log.warning(message)
        if on_warning is not None:
            on_warning(message)

    def fail(report: dict, message: str) -> None:
        # A failed input is reported once, in ``inputs``; the caller shows it as an error. It is
        # logged as a warning only: the CLI prints ERROR records and would show it twice.
        report.update(status="failed", error=message)
        log.warning(message)

    jobs: List[_FileJob] = []
    inputs: List[dict] = []
    cache = TransformerCache()
    run_target = params.target_crs
    decided_by = None  # (path, CRS) of the raster that chose the run's target CRS, when none was given
    for path in paths:
        path = str(path)
        report = {"path": path, "status": "ok", "error": None}
        inputs.append(report)
        try:
            report["size"] = os.path.getsize(path) if os.path.isfile(path) else None
            info = raster_info(path)
            report["sha256"] = file_sha256(path) if hash_inputs else None
        except GcpError as exc:
            fail(report, str(exc))
            continue
        except OSError as exc:
            fail(report, f"{path}: {exc.strerror}")
            continue
        report.update(
            width=info.width, height=info.height, bands=info.count, dtype=info.dtype,
            crs=info.crs_string, georeferenced=info.georeferenced,
        )
        georef = None
        try:
            if info.georeferenced:
                georef = build_georef(info, run_target, cache)
                if georef.note:
                    warn(georef.note)
                if run_target is None:
                    # One run, one target CRS: the first georeferenced raster decides it for all.
                    run_target, decided_by = georef.target_crs.to_wkt(), (path, georef.source_crs)
                elif decided_by is not None and not georef.source_crs.equals(decided_by[1], ignore_axis_order=True):
                    warn(mixed_crs_warning(path, georef, *decided_by))
                report["target_crs"] = georef.target_label
            job = _FileJob(path, info, [], report)
            if params.coded:
                chunk, overlap = params.chunk_size, params.overlap or DEFAULT_OVERLAP
            else:
                job.plan = plan or _metric_plan(job, templates, params, georef)
                chunk, overlap = tiling(params, job.plan)
        except GcpError as exc:
            fail(report, str(exc))
            continue
        job.georef = georef
        job.tiles = plan_tiles(info.width, info.height, chunk, overlap)
        if job.plan is not None:
            job.factor = overview_factor(info, min(s.level for s in job.plan.searches))
        report.update(tiles=len(job.tiles), chunk_size=chunk, overlap=overlap, overview_factor=job.factor)
        if georef is None:
            warn(f"{path}: {info.why_not_georeferenced}; hits are reported in pixel space with status review "
                 f"(no_georeference)")
        if job.plan is not None and min(info.width, info.height) < min(s.full_size for s in job.plan.searches):
            warn(f"{path}: raster ({info.width}x{info.height} px) is smaller than every template; nothing can match")
        jobs.append(job)

    total = sum(len(j.tiles) for j in jobs)
    done = [0]
    records: List[Detection] = []
    for job in jobs:
        label = os.path.basename(job.path)

        def tick(label=label):
            done[0] += 1
            if progress is not None:
                progress(done[0], total, label)

        try:
            cands = _search_file(job, job.plan, params, tick, cancelled, warn)
        except GcpError as exc:
            if isinstance(exc, Cancelled):
                raise
            fail(job.report, str(exc))
            continue
        failed_tiles = job.report["failed_tiles"]
        if failed_tiles:
            # A truncated or corrupt file cannot be trusted, not even the tiles that did decode.
            fail(job.report, f"{job.path}: {len(failed_tiles)} of {len(job.tiles)} tiles could not be read "
                             f"({failed_tiles[0]['reason']}); the file is truncated or corrupt")
            continue
        if job.report["nodata_tiles"] == len(job.tiles):
            warn(f"{job.path}: every pixel is nodata or masked; nothing to search")
        file_records = _records(job, cands, job.plan, params, job.georef, aoi, cache)
        job.report["detections"] = len(file_records)
        records.extend(file_records)

    records.sort(key=Detection.sort_key)
    target_label = crs_label(parse_crs(run_target)) if run_target else None
    parameters = params.to_dict()
    parameters["templates"] = [
        {"name": t.name, "width": int(t.image.shape[1]), "height": int(t.image.shape[0]), "size_m": t.size_m}
        for t in given
    ]
    for entry, note in zip(parameters["templates"], template_notes):
        entry["support"] = note
    parameters["aoi"] = aoi.source if aoi is not None else None
    return RunResult(records, inputs, warnings, parameters, proj_dir, target_label)


@dataclass
class ControlParams:
    """How detections become control: the survey (a CSV file, or a ready survey) and the association's gates.

    ``gcps`` is the survey CSV, read with ``gcps_crs`` and ``heights``; ``survey`` a
    :class:`survey.Survey` built already (e.g. by :func:`survey.survey_from_points` from a point
    layer), used instead of reading ``gcps`` (give one of the two).
    """

    gcps: Optional[str] = None
    gcps_crs: Optional[str] = None
    heights: Optional[str] = None  # 'ellipsoidal' or 'orthometric', carried into every export
    match_radius_m: float = 1.0
    residual_budget_m: float = 0.05
    survey: Optional[object] = None  # survey.Survey, in its own CRS

    def to_dict(self) -> dict:
        """The parameters for the audit: a ready survey is recorded by its source, CRS and height kind."""
        d = {k: getattr(self, k) for k in ("gcps", "gcps_crs", "heights", "match_radius_m", "residual_budget_m")}
        if self.survey is not None:
            d.update(gcps=self.survey.path, gcps_crs=self.survey.source_crs, heights=self.survey.height_kind,
                     gcps_source="layer" if self.survey.item == "feature" else "file")
        return d


def tie_to_survey(result: RunResult, control: ControlParams) -> None:
    """Read the survey (or take ``control.survey``), move it into the run's target CRS and
    associate it with the detections.

    Sets ``gcp_name``, ``residual_m`` and review reasons on the records in place; the
    records without a map position (no georeference) take no part and stay in review.
    """
    from .associate import associate
    from .survey import read_survey, survey_to_crs

    if control.survey is not None and control.gcps:
        raise InputError("give the surveyed GCPs as a file or as a ready survey, not both")
    if control.survey is not None:
        survey = control.survey
    elif control.gcps:
        survey = read_survey(control.gcps, control.gcps_crs, control.heights)
    else:
        raise InputError("no surveyed GCPs given (a survey file or a ready survey)")
    if result.target_crs is None:
        raise InputError(f"{survey.path}: no input raster is georeferenced, so no marker can be tied to the survey")
    moved = survey_to_crs(survey, result.target_crs, TransformerCache())
    placed = [r for r in result.records if r.projected is not None]
    result.association = associate(placed, moved, control.match_radius_m, control.residual_budget_m)
    for m in result.association.matches:
        m.detection.surveyed = (m.point.x, m.point.y, m.point.z)
    result.survey = survey
    result.parameters["control"] = control.to_dict()


EXPORT_FORMATS = ("odm", "metashape", "pix4d", "points")


def parse_exports(text: Optional[str], allowed: Sequence[str] = EXPORT_FORMATS, what: str = "export") -> Tuple[str, ...]:
    """'odm,metashape' -> ('odm', 'metashape'); names are checked against ``allowed``."""
    names = tuple(dict.fromkeys(v.strip().lower() for v in (text or "").split(",") if v.strip()))
    unknown = [n for n in names if n not in allowed]
    if unknown:
        raise InputError(f"unknown {what} format(s) {', '.join(unknown)}; choose from {', '.join(allowed)}")
    return names


def export_paths(out_dir: str, project_id: str, fmt: str) -> Dict[str, str]:
    """The file(s) one export format writes in ``out_dir``."""
    check_project_id(project_id)
    names = {
        "odm": {"odm": f"{project_id}_gcp_list.txt"},
        "metashape": {"metashape_reference": f"{project_id}_metashape_reference.csv",
                      "metashape_projections": f"{project_id}_metashape_projections.csv"},
        "pix4d": {"pix4d_gcps": f"{project_id}_pix4d_gcps.csv", "pix4d_marks": f"{project_id}_pix4d_marks.csv"},
        "points": {"points": f"{project_id}.points"},
    }[fmt]
    return {k: os.path.join(out_dir, v) for k, v in names.items()}


def write_control_exports(association, fmt: str, paths: Dict[str, str], height_kind: Optional[str] = None) -> list:
    """Write one export format for the exportable matches; returns [(kind, Written)]."""
    from . import export as ex

    matches = association.exportable
    if not matches:
        raise InputError(f"no validated marker is tied to a surveyed point: nothing to write as {fmt}")
    crs = association.crs
    if fmt == "odm":
        return [("odm", ex.write_odm_gcp_list(paths["odm"], matches, crs))]
    if fmt == "metashape":
        return [("metashape_reference", ex.write_metashape_reference(paths["metashape_reference"], matches, crs,
                                                                     height_kind=height_kind)),
                ("metashape_projections", ex.write_metashape_projections(paths["metashape_projections"], matches))]
    if fmt == "pix4d":
        return [("pix4d_gcps", ex.write_pix4d_gcps(paths["pix4d_gcps"], matches, crs)),
                ("pix4d_marks", ex.write_pix4d_marks(paths["pix4d_marks"], matches))]
    images = sorted({m.image for m in matches})
    if len(images) != 1:
        raise InputError(f"QGIS .points files are per raster; this run ties markers in {len(images)} rasters")
    return [("points", ex.write_qgis_points(paths["points"], matches, crs))]


PROJECT_ID = re.compile(r"^[A-Za-z0-9][A-Za-z0-9._-]{0,99}$")


def check_project_id(project_id: str) -> str:
    if not PROJECT_ID.match(project_id or ""):
        raise InputError(
            f"project id '{project_id}' must start with a letter or digit and hold only letters, digits, '.', '_' or '-'"
        )
    return project_id


def output_paths(out_dir: str, project_id: str) -> Dict[str, str]:
    check_project_id(project_id)
    return {
        "audit": os.path.join(out_dir, f"{project_id}_gcp_audit.json"),
        "csv": os.path.join(out_dir, f"{project_id}_gcp_export.csv"),
        "review": os.path.join(out_dir, f"{project_id}_gcp_review.csv"),
    }


def write_outputs(
    result: RunResult,
    project_id: str,
    audit_path: str,
    csv_path: Optional[str] = None,
    review_path: Optional[str] = None,
    extra_versions: Optional[dict] = None,
    control_exports: Optional[Dict[str, Dict[str, str]]] = None,
    report_path: Optional[str] = None,
    on_warning: Optional[Callable[[str], None]] = None,
) -> dict:
    """Write the export CSV (validated markers), the review CSV, the control exports
    (``{format: export_paths(...)}``) and the accuracy report, then the audit that lists them all."""
    from .atomic import atomic_group

    with atomic_group():  # all or nothing: when one output fails, every previous output is put back
        return _write_outputs(result, project_id, audit_path, csv_path, review_path, extra_versions,
                              control_exports, report_path, on_warning)


def _write_outputs(result, project_id, audit_path, csv_path, review_path, extra_versions, control_exports,
                   report_path, on_warning) -> dict:
    from .audit import build_audit, control_section, export_entry, write_audit
    from .export import write_csv

    exports = []
    if csv_path:
        n = write_csv(result.exported, csv_path)
        exports.append(export_entry("csv", csv_path, n, audit_path))
    if review_path:
        n = write_csv(result.review, review_path)
        exports.append(export_entry("review_csv", review_path, n, audit_path))
    report = None
    if result.association is not None:
        height_kind = result.survey.height_kind if result.survey is not None else None
        for fmt, paths in (control_exports or {}).items():
            for kind, written in write_control_exports(result.association, fmt, paths, height_kind):
                exports.append(export_entry(kind, written.path, written.rows, audit_path))
                for message in written.warnings:
                    result.warnings.append(message)
                    if on_warning is not None:
                        on_warning(message)
        if report_path:
            from .report import write_report

            report = write_report(report_path, result.association)
            exports.append(export_entry("accuracy_report", report_path, len(result.association.matches), audit_path))
    doc = build_audit(result, project_id, exports, extra_versions)
    if result.association is not None:
        doc["control"] = control_section(result.survey, result.association, report)
    write_audit(doc, audit_path)
    return doc
