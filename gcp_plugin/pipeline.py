"""The orthophoto pipeline: read -> match -> merge -> georeference -> gate, then the survey tie.

``run_detection`` is what the CLI and the Processing algorithms call. It never raises for one
bad input file: the file is reported in ``RunResult.inputs`` with its reason and the others go
on. It raises for problems that concern the whole run (parameters, templates, target CRS).
The stages it wires: :mod:`params`, :mod:`search` (per tile, in workers), :mod:`gate`,
:mod:`associate` (:func:`tie_to_survey`) and :mod:`outputs` (:func:`write_outputs`). The raw-frames
pipeline (:mod:`frames`) is its sibling over the same stages; neither imports the other.
"""

import logging
import os
import queue
from concurrent.futures import BrokenExecutor
from dataclasses import dataclass, field
from typing import Callable, Dict, List, Optional, Sequence

import numpy as np

from .associate import associate
from .coded import dictionary, gcp_name
from .errors import Cancelled, CrsError, GcpError, InputError, warning_sink
from .executor import pool_kind, task_pool
from .gate import Aoi, apply_gate
from .georef import Georef, TransformerCache, build_georef, crs_label, mixed_crs_warning, parse_crs
from .io import RasterInfo, Tile, file_sha256, first_line, overview_factor, plan_tiles, raster_info
from .match import Candidate, suppress
from .outputs import (  # noqa: F401 (the outputs are also read from here, as before the stages were split)
    EXPORT_FORMATS,
    check_project_id,
    export_paths,
    output_paths,
    parse_exports,
    write_control_exports,
    write_outputs,
)
from .params import ControlParams, DetectParams, parse_scales  # noqa: F401 (read from here too)
from .projdata import ensure_proj_data
from .records import VALIDATED, Detection
from .search import DEFAULT_OVERLAP, needed_overlap, search_margin, tile_job, tiling  # noqa: F401 (read from here too)
from .search_plan import SearchPlan, build_plan
from .support import prepare_templates
from .survey import read_survey, survey_to_crs
from .targets import Template

log = logging.getLogger("gcp_plugin")


Progress = Callable[..., None]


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
        # Finished jobs queue up as they end; waiting on the queue (with a timeout, to look at the
        # caller's cancel) never holds the futures' own locks: wait() over thousands of futures
        # takes each one's lock every poll, and a Ctrl-C landing inside that left one held, so
        # cancelling the futures then hung (the interrupted-run test, now and then).
        finished: queue.SimpleQueue = queue.SimpleQueue()
        futures = {}
        for t in order:
            fut = pool.submit(tile_job, job.path, t, plan, params, check, job.factor)
            futures[fut] = t
            fut.add_done_callback(finished.put)
        try:
            for _ in range(len(futures)):
                fut = None
                while fut is None:
                    try:
                        fut = finished.get(timeout=CANCEL_POLL_S)
                    except queue.Empty:
                        pass
                    if cancelled is not None and cancelled():
                        raise Cancelled("cancelled")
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
    recs = []
    for c in cands:
        coded = c.marker_id is not None
        recs.append(Detection(
            file=job.path, pixel=(float(c.x), float(c.y)), score=float(c.score),
            scale=None if coded else float(c.scale / plan.factors[c.template]),
            template=params.coded if coded else plan.templates[c.template].name,
            angle_deg=c.angle, sigma_px=c.sigma_px, symmetry=c.symmetry, edge_score=c.edge, extent_score=c.extent,
            continuation_score=c.continuation, shadow_edge=c.shadow, worn_share=c.worn_share,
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
    warn = warning_sink(warnings, log, on_warning)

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


def tie_to_survey(result: RunResult, control: ControlParams) -> None:
    """Read the survey (or take ``control.survey``), move it into the run's target CRS and
    associate it with the detections.

    Sets ``gcp_name``, ``residual_m`` and review reasons on the records in place; the
    records without a map position (no georeference) take no part and stay in review.
    """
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
