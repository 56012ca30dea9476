"""A frames run: one job per frame (pose, prediction, windows, association), then the checks
across frames and the result (:func:`run_frames`)."""

import logging
import os
from concurrent.futures import as_completed
from dataclasses import asdict, replace
from typing import Callable, Dict, List, Optional, Sequence

import numpy as np

from ..camera import perturbation_shifts, place_pose, window_radii
from ..coded import dictionary
from ..decode import frame_grey
from ..errors import Cancelled, InputError, TemplateError, warning_sink
from ..executor import task_pool
from ..frame_tags import list_frames, read_pose
from ..georef import TransformerCache, crs_label, parse_crs
from ..kernels import symmetry_order
from ..match import suppress
from ..projdata import ensure_proj_data
from ..records import VALIDATED, Detection
from ..support import prepare_templates
from ..survey import survey_to_crs
from .association import associate_coded, associate_frame
from .checks import cross_frame_check, unconfirmed_check
from .geometry import ground_scale, local_crs_for, size_range, target_size, to_local
from .model import FrameContext, FrameOutcome, FramesParams, FramesResult, chip_key
from .observations import frame_records, gate_reasons
from .posefree import drop_images, name_frames, pose_problem, posefree_job, search_plan
from .squeeze import retry_squeezed
from .windows import Searcher, merge_rects, progressive_search, window_rect

log = logging.getLogger("gcp_plugin")
NEEDS_METRES = ("raw frames need the target size in metres (e.g. 0.6 m): the camera height and focal length turn "
                "it into pixels")


def frame_job(index: int, path: str, ctx: FrameContext) -> FrameOutcome:
    """Predict, search and associate one frame. A plain function of plain inputs (thread or Dask worker)."""
    try:
        return _frame_job(index, path, ctx)
    except (InputError, TemplateError) as exc:
        return FrameOutcome(index, path, "skipped", str(exc))


def _frame_job(index: int, path: str, ctx: FrameContext) -> FrameOutcome:
    params = ctx.params
    pose = read_pose(path)
    placed = place_pose(pose, to_local(ctx.crs_wkt), ctx.ground_z, params.altitude, params.takeoff_z)
    unc = params.uncertainty.for_pose(pose)
    cam = placed.camera
    out = FrameOutcome(index, path, "ok", pose=dict(pose.to_dict(), altitude_source=placed.altitude_source,
                                                    height_above_ground_m=placed.height_above_ground_m,
                                                    yaw_grid_deg=placed.yaw_grid_deg,
                                                    uncertainty=asdict(unc)))
    out.camera, out.yaw_grid_deg = cam, placed.yaw_grid_deg
    out.gsd_m = placed.height_above_ground_m / cam.focal_px
    xyz = np.array(ctx.xyz, dtype=np.float64).reshape(-1, 3)
    uv, depth = cam.project(xyz)
    shifts = perturbation_shifts(placed, xyz, unc)
    radii = window_radii(shifts)
    ahead = np.isfinite(uv).all(axis=1) & (depth > 0)
    seen = np.zeros(len(xyz), dtype=bool)
    seen[ahead] = cam.inside(uv[ahead], 0.0) | (
        (uv[ahead, 0] > -radii[ahead]) & (uv[ahead, 0] < cam.width + radii[ahead])
        & (uv[ahead, 1] > -radii[ahead]) & (uv[ahead, 1] < cam.height + radii[ahead]))
    idx = np.nonzero(seen)[0]
    sizes = {}
    size_m = target_size(ctx)
    px_per_m = ground_scale(cam, xyz)
    for i in idx:
        exp = size_m * px_per_m[i] if size_m and np.isfinite(px_per_m[i]) else None
        sizes[i] = exp
        out.predictions.append({"gcp_name": ctx.names[i], "predicted": [float(uv[i, 0]), float(uv[i, 1])],
                                "radius_px": float(radii[i]), "expected_px": exp,
                                "inside": bool(cam.inside(uv[i:i + 1])[0]), "observed": False})
    if not len(idx):
        return out
    grey = frame_grey(path, pose.width, pose.height)
    out.decoded = True
    searcher = Searcher(grey, ctx, params.detect_params())
    ranges = {i: size_range(sizes[i], depth[i], unc) if sizes[i] else (0.0, 0.0) for i in idx}
    pad = {i: 0.75 * ranges[i][1] + 2 * max(2.0, 0.075 * ranges[i][1]) + 6 for i in idx}
    tol0 = {i: max(6.0, 0.5 * (sizes[i] or 12.0)) for i in idx}
    w, h = cam.width, cam.height

    def full(i):
        return window_rect(uv[i, 0], uv[i, 1], radii[i] + pad[i], w, h)

    order = sorted(idx, key=lambda i: (radii[i], i))
    shortcut = False
    if params.progressive and len(order) > 1:
        shortcut = progressive_search(searcher, placed, unc, xyz, uv, radii, order, ranges, sizes, tol0, full, pad, w, h)
    if not shortcut:
        for rect, lo, hi in merge_rects([(full(i), *ranges[i]) for i in order if full(i) is not None]):
            searcher.run(rect, lo, hi)
    cands = suppress(searcher.cands)
    out.searched_px = searcher.pixels
    named = None
    if params.coded:  # by decoded ID first, the position as a check
        assign, reasons, fit, named = associate_coded(ctx.names, idx, uv, radii, shifts[:, idx, :],
                                                      [tol0[i] for i in idx], cands, params.gcp_pattern,
                                                      params.id_mapping)
    else:
        weak = [bool(gate_reasons(c, params.min_threshold)) for c in cands]
        assign, reasons, fit = associate_frame(uv[idx], radii[idx], shifts[:, idx, :], [tol0[i] for i in idx], cands,
                                               weak)
    out.fit = fit
    frame_records(out, ctx, cam, idx, uv, sizes, cands, assign, reasons, grey, named)
    return out


def collect(futures: Dict, into: Dict[int, FrameOutcome], cancelled: Optional[Callable[[], bool]] = None,
            done: Optional[Callable[[FrameOutcome], None]] = None) -> None:
    """Gather frame jobs' outcomes by index as they finish; ``cancelled()`` between them (every job
    left is cancelled, and so on any error); ``done(outcome)`` after each."""
    try:
        for fut in as_completed(futures):
            if cancelled is not None and cancelled():
                raise Cancelled("cancelled")
            o = fut.result()
            into[o.index] = o
            if done is not None:
                done(o)
    except BaseException:
        for f in futures:
            f.cancel()
        raise


def repeated_names(paths: Sequence[str]) -> Dict[int, str]:
    """{index: reason} of the frames whose file name repeats an earlier one's (case ignored).

    The exports name images by their file name only (ODM, Metashape and Pix4D look the image up
    by name) and chips are named after it, so two frames of one name would be mixed up: the
    first in the run's order is used, the others are skipped with the reason."""
    first: Dict[str, str] = {}
    out = {}
    for i, p in enumerate(paths):
        key = os.path.basename(p).casefold()
        if key in first:
            out[i] = (f"{p}: file name {os.path.basename(p)} repeats {first[key]}; the exports name images by file "
                      f"name, so this frame is skipped (rename it, or run each folder on its own)")
        else:
            first[key] = p
    return out


def run_frames(
    frames: Sequence[str],
    templates: Sequence,
    survey,
    params: Optional[FramesParams] = None,
    progress: Optional[Callable[..., None]] = None,
    cancelled: Optional[Callable[[], bool]] = None,
    on_warning: Optional[Callable[[str], None]] = None,
) -> FramesResult:
    """Find the surveyed GCPs of ``survey`` (a :class:`survey.Survey`) in raw ``frames`` (files or folders).

    ``templates`` are the target templates (:func:`targets.resolve_templates`; empty with
    ``params.coded``); their side in metres comes from ``params.target_size_m`` or the
    templates' ``size_m``. Frames without a usable pose (``params.poses``) are searched whole
    and named by the survey's geometry (:mod:`.posefree`). Bad frames are listed with their reason; the run raises only for
    problems of the whole run (parameters, templates, survey, CRS). ``progress(done, total,
    label)`` after each frame; ``cancelled()`` polled between frames.
    """
    params = params or FramesParams()
    params.check()
    paths = list_frames(frames)
    if not paths:
        raise InputError("no frame given (JPEG or TIFF files, or folders of them)")
    if not params.coded and not templates:
        raise TemplateError("give a template or a built-in target type (or a coded target dictionary)")
    metric = bool(params.target_size_m or any(t.size_m for t in templates))
    if params.coded:
        dictionary(params.coded)
    elif not metric and params.poses == "yes":
        raise InputError(NEEDS_METRES)
    if not survey.points:
        raise InputError(f"{survey.path}: the survey holds no point")
    given = list(templates)
    template_notes: List[dict] = []
    if not params.coded:
        templates, template_notes = prepare_templates(given)
    proj_dir = ensure_proj_data()
    local = local_crs_for(survey, params.local_crs)
    moved = survey_to_crs(survey, local, TransformerCache())
    heights = [p.z for p in moved.points if p.z is not None]
    warnings: List[str] = []
    warn = warning_sink(warnings, log, on_warning)

    ground_z = float(np.median(heights)) if heights else 0.0
    surveyed_in = parse_crs(survey.crs)
    if not params.local_crs and surveyed_in.is_projected and crs_label(local) != crs_label(surveyed_in):
        warn(f"{survey.path}: the survey's CRS {crs_label(surveyed_in)} does not measure ground metres there; "
             f"the run works in {crs_label(local)} (ground metres)")
    if not heights:
        warn(f"{survey.path}: no surveyed heights; the GCPs are taken to lie at the take-off height "
             f"(relative altitudes) or at height 0 (absolute altitudes), and exports write no height")
    ctx = FrameContext(
        local.to_wkt(), tuple(p.name for p in moved.points),
        tuple((p.x, p.y, p.z if p.z is not None else ground_z) for p in moved.points),
        ground_z, tuple(templates), params)
    outcomes: Dict[int, FrameOutcome] = {}
    for i, reason in repeated_names(paths).items():
        outcomes[i] = FrameOutcome(i, paths[i], "skipped", reason)
    todo = [i for i in range(len(paths)) if i not in outcomes]
    why = {}  # index -> why the frame is pose-free
    for i in todo:
        problem = "poses=no: named by the survey's geometry" if params.poses == "no" else (
            pose_problem(paths[i], ctx) if params.poses == "auto" else None)
        if problem is not None:
            why[i] = problem
    if not params.coded and not metric and len(why) < len(todo):
        raise InputError(NEEDS_METRES)
    if why:
        try:
            ctx = replace(ctx, plan=search_plan(templates, params))
        except InputError as exc:
            if params.poses == "no":
                raise
            # auto: the frames without a pose cannot be searched (no size in pixels); each is skipped, named
            for i in sorted(why):
                outcomes[i] = FrameOutcome(i, paths[i], "skipped", f"{why[i]}; {exc}", pose_free=why[i])
            todo, why = [i for i in todo if i not in why], {}
    check = None if params.scheduler else cancelled
    with task_pool(params.max_workers, params.scheduler, max(1, len(todo))) as pool:
        collect({(pool.submit(posefree_job, i, paths[i], ctx, why[i], check) if i in why
                  else pool.submit(frame_job, i, paths[i], ctx)): i for i in todo}, outcomes, cancelled,
                lambda o: progress(len(outcomes), len(paths), os.path.basename(o.path)) if progress else None)
        # an oblique block's frames the plain search left empty: again with the squeeze (frames.squeeze)
        again: Dict[int, FrameOutcome] = {}
        collect({pool.submit(posefree_job, i, paths[i], ctx, why[i], check, outcomes[i]): i
                 for i in retry_squeezed([outcomes[i] for i in sorted(why)])}, again, cancelled)
        outcomes.update({i: o for i, o in again.items() if o.status == "ok"})
    ordered = [outcomes[i] for i in range(len(paths))]
    naming = name_frames(ordered, ctx)
    drop_images(ordered)
    posed = [o for o in ordered if o.pose_free is None]
    orders = {t.name: symmetry_order(t.image) for t in templates}
    unc = params.uncertainty
    cross_frame_check(posed, orders, yaw_tol_deg=2 * max(unc.yaw_deg, unc.tilt_deg) + 5.0)
    unconfirmed_check(posed)
    observations, unassigned, chips, missing = [], [], {}, []
    orientations = {}
    for o in ordered:
        if o.status != "ok":
            log.warning(o.reason)
        orientations[o.path] = (o.pose or {}).get("orientation")
        for n, d in enumerate(o.observations + o.unassigned):
            if n in o.chips:
                chips[chip_key(d)] = o.chips[n]
        observations.extend(o.observations)
        unassigned.extend(o.unassigned)
        for p in o.predictions:
            p["observed"] = any(d.gcp_name == p["gcp_name"] and d.status == VALIDATED for d in o.observations)
            if p["inside"] and not p["observed"]:
                missing.append({"gcp_name": p["gcp_name"], "image_path": o.path, "predicted": p["predicted"],
                                "reason": "not_validated" if any(d.gcp_name == p["gcp_name"] for d in o.observations)
                                else "not_found"})
    found = {d.gcp_name for d in observations if d.status == VALIDATED}
    predicted_anywhere = {p["gcp_name"] for o in ordered for p in o.predictions if p["inside"]}
    # Frames without pose predict nothing: a GCP they may see is not said to be in no frame.
    doubtful = {d.gcp_name for d in observations} | {c for d in observations + unassigned for c in d.candidates}
    pose_free = any(o.pose_free is not None and o.status == "ok" for o in ordered)
    for p in moved.points:
        if p.name not in found:
            reason = "not_found_in_any_frame" if (p.name in predicted_anywhere or pose_free) else "in_no_frame"
            if pose_free and p.name in doubtful:
                reason = "not_validated"
            missing.append({"gcp_name": p.name, "image_path": None, "predicted": None, "reason": reason})
    # The prediction needed a height for every GCP (ground_z where the survey has none); the record
    # says what was surveyed: an unknown height stays unknown.
    surveyed_z = {p.name: p.z for p in moved.points}
    for d in observations + unassigned:
        if d.surveyed is not None and surveyed_z.get(d.gcp_name, 0.0) is None:
            d.surveyed = (d.surveyed[0], d.surveyed[1], None)
    order = {n: i for i, n in enumerate(ctx.names)}
    observations.sort(key=lambda d: (order.get(d.gcp_name, len(order)), d.file, d.pixel[1], d.pixel[0]))
    unassigned.sort(key=Detection.sort_key)
    skipped = [o for o in ordered if o.status != "ok"]
    if len(skipped) == len(ordered):
        warn(f"none of the {len(ordered)} frames could be used; first reason: {skipped[0].reason}")
    parameters = params.to_dict()
    parameters["templates"] = [{"name": t.name, "width": int(t.image.shape[1]), "height": int(t.image.shape[0]),
                                "size_m": t.size_m} for t in given]
    for entry, note in zip(parameters["templates"], template_notes):
        entry["support"] = note
    parameters["local_crs"] = crs_label(local)
    parameters["ground_z"] = ground_z
    return FramesResult([o.report() for o in ordered], observations, unassigned, missing, survey, moved,
                        crs_label(local), parameters, warnings, proj_dir, chips, orientations, naming)
