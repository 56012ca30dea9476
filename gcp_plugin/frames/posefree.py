"""Frames without poses: each frame searched whole, then every detection named by the survey's geometry.

A frame goes pose-free when the run says so (``FramesParams.poses = "no"``) or, with ``"auto"``, when it
has no usable pose (:func:`pose_problem`: no GPS, no heading, no focal length...; the reason is in the
audit). Per frame (one job each, :func:`posefree_job`, in the frames run's pool):

1. **Search.** The whole frame, tile by tile, with the orthophoto engine's tile search
   (:func:`search.tile_job`, :func:`search.tiling`, :func:`io.plan_tiles`): memory is bounded by the
   tiles, never the whole raster in float at full resolution. The coarse search's tiles are cut from
   one read of the frame at its factor (:func:`io.read_decimated`, bands in their own type): a JPEG
   is decoded once for them, not once per tile. Target sizes in pixels: with a GSD hint (``gsd_m``, or the
   flight height with the focal length and pixel pitch) and the target size in metres, the size the
   GSD gives within the hint's tolerance (:class:`naming.NamingHints`); otherwise the run's
   ``scales`` of the templates' pixel sizes, as for orthophotos.
2. **Gate.** A detection the gate refuses keeps its reasons. One refused as ``ambiguous`` or
   ``nodata`` is never named; a weak one (``low_confidence`` alone) takes part in the naming after the
   strong ones, and a name it gets is a suggestion in review (real frames' targets are often weak:
   the marks drawn on them break their symmetry), never validated.
3. **Geotag.** GPS tags without a full pose (no heading, no focal length) give a rough position:
   the naming then only tries fits that put the image centre within ``position_tolerance_m`` of it.
4. **Features.** The frame decoded reduced (JPEG DCT scaling: :func:`feature_grey`) and its SIFT
   features found on it (:func:`naming_features.sift_features`, with the run's block parameters), for
   the links between frames: here, beside the other frames' jobs, not in the naming one frame after
   the other (plain arrays: they pickle to a worker process or a Dask client); a chip (PNG) around
   every detection read from the file.

Then :func:`name_frames` names those detections of all pose-free frames together with
:func:`naming_block.name_block` (frames that see three or more targets alone, the others through the
frames they overlap). A named detection is validated with its GCP name; every other one goes to review
with the naming's reason (``ambiguous_match``, ``not_enough_geometry``, ``frame_not_connected``,
``unmatched_detection``, ``frame_fit_outlier``, ``residual_exceeds_budget``) and the candidate names.
Coded targets keep their IDs. The audit gets, per frame, the fit (kind, matrix, GSD, heading, RMS,
chance fits, explained, rival), how it was connected (alone, block root, not connected), its links
with their inlier counts, and every observation's residual and candidates.
"""

import math
import os
from dataclasses import replace
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..camera import place_pose
from ..coded import gcp_name
from ..decode import damaged, decode, read_bytes
from ..errors import Cancelled, GcpError, InputError, TemplateError
from ..frame_tags import read_pose, read_position
from ..gate import MIN_VALID_FRACTION
from ..georef import crs_label, parse_crs
from ..io import Tile, decimated_tile, overview_factor, plan_tiles, raster_info, read_decimated, read_windows
from ..match import suppress
from ..naming_block import BlockFrame, BlockParams, name_block
from ..naming_features import sift_features
from ..opencv import cv2
from ..records import Detection
from ..search import DEFAULT_OVERLAP, tile_job, tiling
from ..search_plan import build_plan
from .geometry import to_local
from .model import FrameContext, FrameOutcome, FramesParams, set_reasons
from .observations import gate_reasons
from .squeeze import prefer, squeezed_candidates, wants_squeeze
from .windows import size_plan

FEATURE_SIDE = BlockParams().max_side  # the features are found on frames reduced to this longest side


def pose_problem(path: str, ctx: FrameContext) -> Optional[str]:
    """Why ``path`` has no usable pose (the message of :func:`frame_tags.read_pose` or :func:`camera.place_pose`),
    None when it has one."""
    params = ctx.params
    try:
        pose = read_pose(path)
        place_pose(pose, to_local(ctx.crs_wkt), ctx.ground_z, params.altitude, params.takeoff_z)
    except InputError as exc:
        return str(exc)
    return None


# The GSD hint is the nadir one: a frame tilted 35 degrees from nadir sees the top of its 67 degree view
# about 1.5 times further away, and the targets there (and foreshortened ones, across) that much smaller;
# searched down to that size with FramesParams.oblique (the default) only.
OBLIQUE_REACH = 1.5


def search_plan(templates: Sequence, params: FramesParams):
    """The search plan of pose-free frames (None for coded targets): target sides in pixels from the GSD
    hint and the target size in metres, else the templates' pixel sizes at ``params.scales``."""
    if params.coded:
        return None
    gsd = params.naming_gsd()
    sizes = [params.target_size_m] if params.target_size_m else [t.size_m for t in templates if t.size_m]
    if gsd is not None and sizes:
        px = float(max(sizes)) / gsd
        tol = 1.0 + params.naming_hints().gsd_tolerance
        reach = OBLIQUE_REACH if params.oblique else 1.0
        return size_plan(tuple(templates), px / tol / reach, px * tol, params.rotation)
    if any(t.size_m for t in templates):
        raise InputError("frames without pose need a GSD hint (gsd_m, or the flight height with the focal length "
                         "and pixel pitch) for a target size in metres; or give the target size in pixels with "
                         "the scales")
    return build_plan(list(templates), params.scales, params.rotation)


def feature_grey(raw: np.ndarray, width: int, height: int, side: int = FEATURE_SIDE) -> Optional[np.ndarray]:
    """The frame's stored pixel grid as grey uint8, longest side at most ``side``: decoded reduced by the
    largest of 8, 4, 2 that keeps at least 0.9 ``side`` (JPEG decodes it from its DCT, never in full),
    then reduced to ``side`` as :func:`naming_block.frame_features` would."""
    longest = max(width, height)
    factor = next((f for f in (8, 4, 2) if longest / f >= 0.9 * side), 1)
    reduced = getattr(cv2, f"IMREAD_REDUCED_GRAYSCALE_{factor}") if factor > 1 else cv2.IMREAD_GRAYSCALE
    flags = reduced | cv2.IMREAD_IGNORE_ORIENTATION
    grey = decode(raw, flags)
    if grey is None or grey.ndim != 2:
        return None
    if grey.dtype != np.uint8:
        grey = np.clip(grey.astype(np.float32) / 257.0, 0, 255).astype(np.uint8)
    if max(grey.shape[:2]) > side:
        r = side / float(max(grey.shape[:2]))
        grey = cv2.resize(grey, (max(1, round(grey.shape[1] * r)), max(1, round(grey.shape[0] * r))),
                          interpolation=cv2.INTER_AREA)
    return grey


def _chips(path: str, dets: List[Detection], size: int, width: int, height: int) -> Dict[int, bytes]:
    """PNG chips of ``size`` px around each detection, read from the file (outside the frame: black)."""
    half = size // 2
    boxes, places = [], []
    for d in dets:
        xi, yi = int(math.floor(d.pixel[0])) - half, int(math.floor(d.pixel[1])) - half
        x0, y0, x1, y1 = max(0, xi), max(0, yi), min(width, xi + size), min(height, yi + size)
        places.append((xi, yi, x0, y0, x1, y1))
        boxes.append(Tile(len(boxes), x0, y0, max(1, x1 - x0), max(1, y1 - y0)))
    out = {}
    for n, ((xi, yi, x0, y0, x1, y1), (grey, _valid)) in enumerate(zip(places, read_windows(path, boxes) if boxes else [])):
        patch = np.zeros((size, size), dtype=np.uint8)
        if x1 > x0 and y1 > y0:
            patch[y0 - yi:y1 - yi, x0 - xi:x1 - xi] = np.clip(grey[:y1 - y0, :x1 - x0], 0, 255).astype(np.uint8)
        ok, buf = cv2.imencode(".png", patch)
        out[n] = buf.tobytes() if ok else b""
    return out


def _decimated(path: str, width: int, height: int, factor: int):
    """The frame read once at the coarse search's ``factor``, its tiles cut from it (:func:`io.read_decimated`:
    a JPEG's overview is decoded from its top for every window read); None when it cannot be (each
    tile is then read, and reports its own failure)."""
    try:
        return read_decimated(path, width, height, factor)
    except Exception:  # GDAL/rasterio failure: reported by the tile that meets it, read on its own
        return None


def posefree_job(index: int, path: str, ctx: FrameContext, why: str, cancelled=None,
                 first: Optional[FrameOutcome] = None) -> FrameOutcome:
    """Search one pose-free frame whole (module doc). A plain function of plain inputs (thread or Dask worker).
    ``first``: this frame's outcome without the squeezed search, to add it (:func:`squeeze.retry_squeezed`):
    its features and the plain search's hits are taken as they are, not found again."""
    try:
        return _posefree_job(index, path, ctx, why, cancelled, first)
    except Cancelled:
        raise
    except (InputError, TemplateError) as exc:
        return FrameOutcome(index, path, "skipped", str(exc), pose_free=why)
    except GcpError as exc:
        return FrameOutcome(index, path, "skipped", f"{path}: {exc}" if path not in str(exc) else str(exc),
                            pose_free=why)


def _posefree_job(index: int, path: str, ctx: FrameContext, why: str, cancelled, first: Optional[FrameOutcome]) -> FrameOutcome:
    params = ctx.params
    if first is None:  # a second search (first) has read the frame already
        raw = read_bytes(path, "frame", InputError)
        problem = damaged(raw.tobytes()) if raw.size else "empty file"
        if problem:
            raise InputError(f"{path}: frame is truncated or corrupt ({problem})")
    try:
        info = raster_info(path)
    except GcpError as exc:
        raise InputError(str(exc) if path in str(exc) else f"{path}: {exc}") from None
    w, h = info.width, info.height
    if first is None:
        block = params.naming_params()
        grey = feature_grey(raw, w, h, block.max_side)
        del raw
        if grey is None:
            raise InputError(f"{path}: frame pixels cannot be decoded")
        features = sift_features(grey, (w, h), block)
        del grey
    else:
        features = first.features
    out = FrameOutcome(index, path, "ok", pose_free=why, features=features, size=(w, h), decoded=True)
    lon_lat = read_position(path)
    if lon_lat is not None:  # GPS without a full pose: where the frame was taken, a hint for its naming
        x, y = to_local(ctx.crs_wkt).transform(*lon_lat)
        if np.isfinite(x) and np.isfinite(y):
            out.geotag = (float(x), float(y))
    dp = params.detect_params()
    plan = ctx.plan
    if plan is None:
        chunk, overlap = dp.chunk_size, DEFAULT_OVERLAP
        factor = 1
    else:
        chunk, overlap = tiling(dp, plan)
        factor = overview_factor(info, min(s.level for s in plan.searches))
    cands = [replace(c) for c in first.plain] if first is not None else _plain_search(path, w, h, plan, dp, chunk, overlap,
                                                                                    factor, params, cancelled)
    weak = [gate_reasons(c, params.min_threshold) for c in cands]
    if params.oblique and plan is not None and not params.coded and (first is not None or wants_squeeze(weak)):
        # foreshortened targets of an oblique view: searched again on the frame squeezed across (frames.squeeze)
        out.squeezed = True
        # searched again alone at the end of the run, the frame takes the cores the others left
        cands = prefer(cands + squeezed_candidates(path, w, h, plan, dp, chunk, overlap, factor, cancelled=cancelled,
                                                   threads=params.max_workers if first is not None else 1),
                       lambda c: bool(gate_reasons(c, params.min_threshold)))
    elif params.oblique and plan is not None and not params.coded and all(weak):
        out.plain = cands  # a frame left without a gate-passing hit: kept for a second search (copied there)
    cands.sort(key=lambda c: (c.y, c.x))
    out.searched_px = w * h
    label = crs_label(parse_crs(ctx.crs_wkt))
    for c in cands:
        coded = c.marker_id is not None
        det = Detection(
            file=path, pixel=(float(c.x), float(c.y)), score=float(c.score),
            scale=None if coded else float(c.scale / plan.factors[c.template]),
            template=params.coded if coded else plan.templates[c.template].name,
            angle_deg=c.angle, sigma_px=c.sigma_px, symmetry=c.symmetry, edge_score=c.edge,
            extent_score=c.extent, continuation_score=c.continuation, shadow_edge=c.shadow, worn_share=c.worn_share, squeeze=c.squeeze,
            ambiguous=c.ambiguous, footprint_px=None if coded else float(c.footprint), valid_fraction=c.valid_fraction,
            flood=bool(getattr(c, "flooded", False)), marker_id=str(c.marker_id) if coded else None, target_crs=label,
        )
        codes = gate_reasons(c, params.min_threshold)
        if c.valid_fraction is not None and c.valid_fraction < MIN_VALID_FRACTION:
            codes.append("nodata")
        set_reasons(det, codes)
        out.detections.append(det)
    out.chips = _chips(path, out.detections, params.chip_px, w, h)
    return out


def _plain_search(path: str, w: int, h: int, plan, dp, chunk: int, overlap: int, factor: int, params, cancelled) -> list:
    """The frame's hits, searched tile by tile (module doc, 1.), without the squeeze."""
    merged = []
    tiles = plan_tiles(w, h, chunk, overlap)
    whole = _decimated(path, w, h, factor) if factor > 1 and not params.coded else None
    for tile in tiles:
        if cancelled is not None and cancelled():
            raise Cancelled("cancelled")
        coarse = decimated_tile(whole, tile) if whole is not None else None
        kind, found = tile_job(path, tile, plan, dp, cancelled, factor, coarse)
        if kind == "error":
            raise InputError(f"{path}: tile at col {tile.col}, row {tile.row} cannot be read ({found}); the frame is "
                             f"truncated or corrupt")
        if kind != "ok":
            continue
        cands, raw_count = found
        for c in cands:
            c.x += tile.col
            c.y += tile.row
            c.flooded = raw_count > dp.max_candidates_per_tile
            merged.append(c)
    return suppress(merged)


def measured_gsd(dets: Sequence[Detection], target_size_m: Optional[float]) -> Optional[float]:
    """The frame's GSD (m/px) from its targets' size in px and the target size in metres: the median
    footprint of the gate-passing detections; None without a size in metres or a detection."""
    sides = [d.footprint_px for d in dets if d.footprint_px]
    if not target_size_m or not sides:
        return None
    return float(target_size_m) / float(np.median(sides))


def _ground_to_frame(fit, how: str, to_root) -> Optional[np.ndarray]:
    """The 3 x 3 map from the naming's ground frame into the frame's own px (None when it has none)."""
    if fit.matrix is None:
        return None
    m = np.array(fit.matrix, dtype=np.float64)
    if how == "alone":
        return m
    if how.startswith("block:") and to_root is not None:
        return np.linalg.inv(np.array(to_root, dtype=np.float64)) @ m
    return None


def _apply(h: np.ndarray, pt) -> Optional[Tuple[float, float]]:
    q = h @ np.array([pt[0], pt[1], 1.0])
    if not abs(q[2]) > 1e-12:
        return None
    x, y = q[0] / q[2], q[1] / q[2]
    return (float(x), float(y)) if math.isfinite(x) and math.isfinite(y) else None


def _fit_entry(fit) -> dict:
    return {"kind": fit.fit, "matrix": fit.matrix, "origin": list(fit.origin) if fit.origin else None,
            "gsd_m": fit.gsd_m, "heading_deg": fit.heading_deg, "rms_px": fit.rms_px,
            "similarity_rms_px": fit.similarity_rms_px, "nfa": fit.nfa, "explained": fit.explained,
            "rival_explained": fit.rival_explained, "rival_rms_px": fit.rival_rms_px, "hypotheses": fit.hypotheses,
            "reason": fit.reason}


def name_frames(outcomes: Sequence[FrameOutcome], ctx: FrameContext) -> Optional[dict]:
    """Name the gate-passing and weak detections of the pose-free ``outcomes`` (status 'ok') together, in place:
    each outcome gets its ``observations`` (tied to a GCP, validated or review), ``unassigned`` (no GCP)
    and its naming in ``fit``. Returns the run's naming summary (links, components, block fits)."""
    todo = [o for o in outcomes if o.status == "ok" and o.pose_free is not None]
    if not todo:
        return None
    params = ctx.params
    names = list(ctx.names)
    xyz = {n: p for n, p in zip(ctx.names, ctx.xyz)}
    ground = [(p[0], p[1]) for p in ctx.xyz]
    key_of = {o.index: os.path.basename(o.path) for o in todo}
    # the gate's weak hits (low_confidence alone) take part too: on real frames most true targets are
    # among them; one named so carries the name as a suggestion and stays in review
    passing = {o.index: [i for i, d in enumerate(o.detections) if set(d.reasons) <= {"low_confidence"}] for o in todo}
    blocks = []
    for o in todo:
        dets = [o.detections[i] for i in passing[o.index]]
        weak = [bool(d.reasons) for d in dets]
        ids = [gcp_name(d.marker_id, params.gcp_pattern, params.id_mapping) if d.marker_id is not None else None
               for d in dets]
        blocks.append(BlockFrame(key_of[o.index], [d.pixel for d in dets], o.size, None,
                                 [d.score - 1.0 if w else d.score for d, w in zip(dets, weak)],  # strong ones first
                                 ids if params.coded else None,
                                 measured_gsd([d for d, w in zip(dets, weak) if not w], params.target_size_m),
                                 o.geotag, o.features))
    result = name_block(blocks, names, ground, params.naming_hints(), params.naming_params())
    for o in todo:
        key = key_of[o.index]
        fr = result.frames[key]
        how = result.how[key]
        h = _ground_to_frame(fr, how, result.to_root.get(key))
        inv = np.linalg.inv(h) if h is not None else None
        entries = []
        named_at = {passing[o.index][k]: ob for k, ob in enumerate(fr.observations)}
        for i, det in enumerate(o.detections):
            ob = named_at.get(i)
            if ob is None:  # refused by the gate (ambiguous, nodata): never named (a coded target keeps its ID's name)
                if det.marker_id is not None:
                    det.gcp_name = gcp_name(det.marker_id, params.gcp_pattern, params.id_mapping)
                if det.gcp_name in xyz:
                    det.surveyed = tuple(xyz[det.gcp_name])
                    o.observations.append(det)
                else:
                    o.unassigned.append(det)
                entries.append({"pixel": list(det.pixel), "name": None, "reason": det.reason, "candidates": [],
                                "residual_px": None, "gate": True})
                continue
            name = ob.name
            if name is not None and name not in xyz:  # a coded target whose ID names no surveyed point
                det.gcp_name = name
                set_reasons(det, ["unmatched_detection"])
                o.unassigned.append(det)
            elif name is not None:
                det.gcp_name = name
                det.surveyed = tuple(xyz[name])
                set_reasons(det, list(det.reasons))  # validated unless the gate found it weak: then a suggestion
            else:
                det.candidates = tuple(ob.candidates)
                set_reasons(det, [ob.reason or "not_enough_geometry"] + list(det.reasons))
                if len(ob.candidates) == 1 and ob.candidates[0] in xyz:  # the GCP it may be
                    det.gcp_name = ob.candidates[0]
                    det.surveyed = tuple(xyz[det.gcp_name])
            if det.gcp_name is not None and det.gcp_name in xyz and h is not None and fr.origin is not None:
                e0, n0 = fr.origin
                x, y = xyz[det.gcp_name][0], xyz[det.gcp_name][1]
                det.predicted = _apply(h, (x - e0, -(y - n0)))
            if inv is not None and fr.origin is not None:
                g = _apply(inv, det.pixel)
                if g is not None:
                    det.projected = (g[0] + fr.origin[0], fr.origin[1] - g[1])
            if det.gcp_name is not None and det.gcp_name in xyz:
                o.observations.append(det)
            elif det not in o.unassigned:
                o.unassigned.append(det)
            entries.append({"pixel": list(det.pixel), "name": name, "reason": ob.reason,
                            "candidates": list(ob.candidates), "residual_px": ob.residual_px, "gate": False})
        links = sorted(({"frame": ln.b if ln.a == key else ln.a, "inliers": ln.inliers}
                        for ln in result.links if key in (ln.a, ln.b)), key=lambda d: d["frame"])
        root = how.split(":", 1)[1] if how.startswith("block:") else None
        o.fit = {"pose_free": True, "why": o.pose_free, "geotag": list(o.geotag) if o.geotag else None, "connected": how, "root": root,
                 "is_root": root == key, "links": links, "to_root": result.to_root.get(key),
                 **_fit_entry(fr), "observations": entries}
        chips = o.chips
        position = {id(d): n for n, d in enumerate(o.detections)}
        o.chips = {n: chips[position[id(d)]] for n, d in enumerate(o.observations + o.unassigned)
                   if position[id(d)] in chips}
    return {
        "links": [{"a": ln.a, "b": ln.b, "inliers": ln.inliers, "homography": ln.homography} for ln in result.links],
        "components": result.components,
        "how": dict(sorted(result.how.items())),
        "blocks": {root: _fit_entry(b) for root, b in sorted(result.blocks.items())},
        "hints": {"gsd_m": params.naming_gsd()},
    }


def drop_images(outcomes: Sequence[FrameOutcome]) -> None:
    """The frames' features, detection lists and plain hits are not kept past the naming."""
    for o in outcomes:
        o.features = None
        o.detections = []
        o.plain = None
