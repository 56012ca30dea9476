"""Raw drone frames: find each surveyed GCP in every frame that sees it, from the frame's own pose.

:func:`run_frames` is what the CLI and the Processing algorithm call; :func:`write_frame_outputs`
writes its result. Per frame (one job each, through :func:`executor.task_pool`):

1. **Pose.** :func:`camera.read_pose` (EXIF + DJI XMP) and :func:`camera.place_pose` in the
   run's local projected CRS (the survey's when projected, else the UTM zone of the survey). A
   frame without what it needs is skipped with the reason; the others go on.
2. **Prediction.** Every GCP is projected with the pinhole model; its search radius is the
   root-sum-square of the pixel shifts the pose uncertainties cause there
   (:func:`camera.perturbation_shifts`), so it grows with yaw and height errors away from the
   image centre. GCPs whose window does not reach the image are not searched, and a frame that
   sees none is never decoded. The expected target size (target side x the square root of the
   ground-to-image area scale there, :func:`ground_scale`: f / depth when nadir, smaller where an
   oblique view compresses the target) and the height uncertainty give the template scales, in
   pixels, per window. A frame whose file name repeats an earlier one's is skipped
   (:func:`repeated_names`): the exports name images by file name.
3. **Windows.** The frame is decoded once (grey, uint8, no EXIF rotation: the stored pixel
   grid; each window is converted to float32 when searched) and only windows are searched, with
   the orthophoto engine (:func:`pipeline.search_tile`). The GCP with the smallest window goes
   first; when its window holds exactly one strong target that only it can claim, the pose
   errors are fitted to the GCPs found so far (:func:`camera.pose_posterior`: Gauss-Newton on the
   exact projection, the bounds as prior) and the GCP the fit predicts best is searched next, in
   a window of ``FIT_K`` x the spread the fit leaves (a few tens of px once two or three are
   found), with scales from the measured target size. A GCP not found there is searched in its
   full window again, so the shortcut never loses a target; it decides where to look, never who
   is who. Coded targets are tied by their decoded ID first (:func:`associate_coded`).
4. **Association** (:func:`associate_frame`): one-to-one, by a robust fit of the predicted to the
   detected positions: translations from every plausible (GCP, detection) pair and similarities
   from every two pairs are scored by how many GCPs they explain within their tolerances; the
   best wins. An observation that the best fit does not explain, or that a leave-one-out fit of
   the others does not predict, is ``frame_fit_outlier``; a second fit as good with another
   assignment makes the observations it changes ``ambiguous_match``. Detections no GCP claims
   are ``unassigned_detection``.
5. **Across frames** (:func:`cross_frame_check`): a GCP's target must have the same size and
   orientation on the ground in all its frames; an observation outside the majority that agrees
   is ``inconsistent_across_frames``, and without a majority (two that disagree) all are.

Pixel positions are in the engine's convention on the stored pixel grid (EXIF Orientation is
reported per frame, never applied). Results are collected by frame index: the outputs do not
depend on the number of workers.
"""

import contextlib
import logging
import math
import os
import threading
from concurrent.futures import as_completed
from dataclasses import asdict, dataclass, field
from typing import Callable, Dict, List, Optional, Sequence, Tuple

import numpy as np

from .camera import (
    ALTITUDE_MODES,
    PoseUncertainty,
    list_frames,
    perturbation_shifts,
    place_pose,
    pose_posterior,
    read_pose,
    relative_radii,
    window_radii,
)
from .errors import Cancelled, InputError, OutputError, TemplateError
from .records import REASONS, REVIEW, VALIDATED, Detection
from .support import prepare_templates

log = logging.getLogger("gcp_plugin")

FRAME_EXPORTS = ("odm", "metashape", "pix4d")


@dataclass
class FramesParams:
    """Parameters of a frames run. Sizes in metres, angles in degrees."""

    uncertainty: PoseUncertainty = field(default_factory=PoseUncertainty)
    altitude: str = "auto"  # 'auto' (relative if present, else absolute), 'relative' or 'absolute'
    takeoff_z: Optional[float] = None  # take-off height (survey heights) for relative altitudes; default: survey median
    target_size_m: Optional[float] = None  # side of the target; default each template's size_m
    min_threshold: float = 0.75
    k_sigma: float = 1.5
    rotation: bool = True
    max_workers: int = 2
    scheduler: Optional[str] = None
    coded: Optional[str] = None  # a coded dictionary (coded.CODED_TYPES) instead of templates
    gcp_pattern: str = "GCP{id}"
    id_mapping: Optional[Dict[int, str]] = None
    local_crs: Optional[str] = None  # default: the survey's CRS when projected, else its UTM zone
    max_candidates_per_window: int = 200
    progressive: bool = True  # search the best-predicted GCP first, then shrink the other windows
    chip_px: int = 96

    def check(self) -> None:
        self.uncertainty.check()
        if self.altitude not in ALTITUDE_MODES:
            raise InputError(f"altitude must be one of {', '.join(ALTITUDE_MODES)}, got '{self.altitude}'")
        if self.target_size_m is not None and not 0 < self.target_size_m < 50:
            raise InputError(f"target size must be between 0 and 50 m, got {self.target_size_m}")
        if not 0.0 <= self.min_threshold <= 1.0:
            raise InputError(f"min_threshold must be between 0 and 1, got {self.min_threshold}")
        if self.max_workers < 1:
            raise InputError(f"max_workers must be at least 1, got {self.max_workers}")
        if not 16 <= self.chip_px <= 1024:
            raise InputError(f"chip_px must be between 16 and 1024, got {self.chip_px}")
        if self.max_candidates_per_window < 1:
            raise InputError(f"max_candidates_per_window must be at least 1, got {self.max_candidates_per_window}")
        self.detect_params().check()  # what each window is searched with: k_sigma and the rest, as for orthophotos

    def detect_params(self):
        """The :class:`pipeline.DetectParams` every search window of a frame is searched with."""
        from .pipeline import DetectParams

        return DetectParams(min_threshold=self.min_threshold, k_sigma=self.k_sigma, rotation=self.rotation,
                            max_candidates_per_tile=self.max_candidates_per_window, coded=self.coded,
                            gcp_pattern=self.gcp_pattern, id_mapping=self.id_mapping, max_workers=1)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["id_mapping"] = None if self.id_mapping is None else {str(k): v for k, v in sorted(self.id_mapping.items())}
        return d


# ------------------------------------------------------------------------------ per-frame job

@dataclass(frozen=True)
class FrameContext:
    """Everything a frame job needs, as plain picklable data (a Dask worker gets a copy)."""

    crs_wkt: str
    names: Tuple[str, ...]
    xyz: Tuple[Tuple[float, float, float], ...]  # GCPs in the local CRS, z filled with ground_z when unknown
    ground_z: float
    templates: tuple
    params: FramesParams


@dataclass
class FrameOutcome:
    """What one frame job found (plain data). ``status`` 'ok' or 'skipped' (with ``reason``)."""

    index: int
    path: str
    status: str
    reason: Optional[str] = None
    pose: Optional[dict] = None
    predictions: List[dict] = field(default_factory=list)
    observations: List[Detection] = field(default_factory=list)
    unassigned: List[Detection] = field(default_factory=list)
    chips: Dict[int, bytes] = field(default_factory=dict)  # position in observations + unassigned -> PNG
    fit: Optional[dict] = None
    searched_px: int = 0
    decoded: bool = False
    gsd_m: Optional[float] = None
    yaw_grid_deg: Optional[float] = None
    camera: Optional[object] = None  # camera.Camera in the local CRS

    def report(self) -> dict:
        return {
            "index": self.index, "path": self.path, "status": self.status, "reason": self.reason,
            "pose": self.pose, "predicted": self.predictions, "fit": self.fit,
            "observations": len(self.observations), "unassigned": len(self.unassigned),
            "searched_px": self.searched_px, "decoded": self.decoded,
        }


_LOCAL = threading.local()
_PLANS: Dict[tuple, object] = {}
_PLANS_LOCK = threading.Lock()
SIZE_STEP = 1.02  # expected sizes are rounded to 2 % steps, so windows share search plans


def _to_local(crs_wkt: str):
    cache = getattr(_LOCAL, "transformers", None)
    if cache is None:
        cache = _LOCAL.transformers = {}
    if crs_wkt not in cache:
        from pyproj import CRS, Transformer

        from .projdata import ensure_proj_data

        ensure_proj_data()
        cache[crs_wkt] = Transformer.from_crs(CRS.from_epsg(4326), CRS.from_wkt(crs_wkt), always_xy=True)
    return cache[crs_wkt]


def _size_keys(lo_px: float, hi_px: float) -> Tuple[int, int]:
    """The 2 % steps (powers of SIZE_STEP) that hold target sides lo_px to hi_px."""
    lo_k = int(math.floor(math.log(max(lo_px, 1.0)) / math.log(SIZE_STEP)))
    hi_k = int(math.ceil(math.log(max(hi_px, lo_px, 1.0)) / math.log(SIZE_STEP)))
    return lo_k, hi_k


def _plan(templates, lo_px: float, hi_px: float, rotation: bool):
    """The search plan for targets between lo_px and hi_px (sides in pixels), cached by 2 % steps."""
    from .match import build_plan
    from .pipeline import parse_scales

    lo_k, hi_k = _size_keys(lo_px, hi_px)
    key = (tuple(t.name for t in templates), lo_k, hi_k, rotation)
    with _PLANS_LOCK:
        plan = _PLANS.get(key)
    if plan is None:
        lo, hi = SIZE_STEP ** lo_k, SIZE_STEP ** hi_k
        scales = parse_scales(f"{lo:.4f}:{hi:.4f}")
        factors = [1.0 / float(min(t.image.shape)) for t in templates]  # scales are then target sides in px
        plan = build_plan(list(templates), scales, rotation, factors)
        with _PLANS_LOCK:
            if len(_PLANS) > 256:
                _PLANS.clear()
            _PLANS[key] = plan
    return plan


def decode_grey(path: str, width: int, height: int) -> np.ndarray:
    """The frame's stored pixel grid as grey (EXIF orientation not applied): uint8 for 8-bit frames,
    float32 on the 0-255 scale for 16-bit ones; InputError if unreadable."""
    import cv2

    from .targets import _cv_log_level, _damaged

    try:
        raw = np.fromfile(path, dtype=np.uint8)
    except OSError as exc:
        raise InputError(f"{path}: frame cannot be read ({exc.strerror})") from None
    problem = _damaged(raw.tobytes()) if raw.size else "empty file"
    if problem:
        raise InputError(f"{path}: frame is truncated or corrupt ({problem})")
    flags = cv2.IMREAD_GRAYSCALE | cv2.IMREAD_IGNORE_ORIENTATION | cv2.IMREAD_ANYDEPTH
    level = _cv_log_level(cv2, 0)
    try:
        img = cv2.imdecode(raw, flags)
    except cv2.error:
        img = None
    finally:
        _cv_log_level(cv2, level)
    if img is None or img.ndim != 2:
        raise InputError(f"{path}: frame pixels cannot be decoded")
    if img.shape != (height, width):
        raise InputError(f"{path}: decoded size {img.shape[1]}x{img.shape[0]} differs from the tags' {width}x{height}")
    if img.dtype == np.uint16:
        return (img.astype(np.float32) / 257.0)
    return img  # uint8: windows are converted to float32 when searched (a whole-frame copy costs more)


def _rect(cx: float, cy: float, half: float, w: int, h: int) -> Optional[Tuple[int, int, int, int]]:
    x0, y0 = int(max(0, math.floor(cx - half))), int(max(0, math.floor(cy - half)))
    x1, y1 = int(min(w, math.ceil(cx + half))), int(min(h, math.ceil(cy + half)))
    return (x0, y0, x1, y1) if x1 - x0 >= 8 and y1 - y0 >= 8 else None


def _contains(a, b) -> bool:
    return a[0] <= b[0] and a[1] <= b[1] and a[2] >= b[2] and a[3] >= b[3]


def _area(r) -> int:
    return (r[2] - r[0]) * (r[3] - r[1])


def merge_rects(items: List[Tuple[Tuple[int, int, int, int], float, float]]):
    """Merge (rect, lo_px, hi_px) windows whose bounding box costs no more than the two apart."""
    items = list(items)
    merged = True
    while merged:
        merged = False
        for i in range(len(items)):
            for j in range(i + 1, len(items)):
                (a, alo, ahi), (b, blo, bhi) = items[i], items[j]
                u = (min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3]))
                if _area(u) <= _area(a) + _area(b):
                    items[i] = (u, min(alo, blo), max(ahi, bhi))
                    del items[j]
                    merged = True
                    break
            if merged:
                break
    return items


class _Searcher:
    """Searches windows of one decoded frame; candidates in frame pixels.

    A window is skipped only when an earlier search covered both its rectangle and its target
    sizes (the same 2 % steps or a wider range): a GCP whose window lies inside another's but
    whose target is smaller or larger (an oblique frame: near and far) is searched at its own sizes.
    """

    def __init__(self, grey, ctx: FrameContext, detect_params):
        self.grey, self.ctx, self.dp = grey, ctx, detect_params
        self.done: List[Tuple[Tuple[int, int, int, int], Optional[Tuple[int, int]]]] = []  # (rect, size steps)
        self.cands: list = []
        self.pixels = 0
        self.flooded = False

    def covered(self, rect, keys: Optional[Tuple[int, int]]) -> bool:
        return any(_contains(r, rect) and (k is None or (k[0] <= keys[0] and k[1] >= keys[1]))
                   for r, k in self.done)

    def run(self, rect, lo_px: float, hi_px: float) -> None:
        if rect is None:
            return
        coded = bool(self.ctx.params.coded)
        keys = None if coded else _size_keys(lo_px, hi_px)  # coded markers are found at any size
        if self.covered(rect, keys):
            return
        from .pipeline import search_tile

        x0, y0, x1, y1 = rect
        plan = None if coded else _plan(self.ctx.templates, lo_px, hi_px, self.ctx.params.rotation)
        if plan is not None and min(y1 - y0, x1 - x0) < plan.largest_footprint + 4:
            return  # too small for these sizes (not recorded: smaller sizes may fit)
        sub = np.ascontiguousarray(self.grey[y0:y1, x0:x1], dtype=np.float32)
        valid = np.ones(sub.shape, dtype=bool)
        cands, raw = search_tile(sub, valid, plan, self.dp)
        if raw > self.dp.max_candidates_per_tile:
            self.flooded = True
        for c in cands:
            c.x += x0
            c.y += y0
            c.flooded = raw > self.dp.max_candidates_per_tile
            c.plan = plan
            self.cands.append(c)
        self.done.append((rect, keys))
        self.pixels += _area(rect)


def _size_range(expected: float, depth: float, unc: PoseUncertainty) -> Tuple[float, float]:
    """Smallest and largest target side (px) the height and focal uncertainties allow."""
    f = unc.focal_pct / 100.0
    lo = expected * depth / (depth + unc.vertical_m) * (1.0 - f)
    hi = expected * depth / max(depth - unc.vertical_m, 0.5 * depth) * (1.0 + f)
    return lo * 0.97, hi * 1.03


def frame_job(index: int, path: str, ctx: FrameContext) -> FrameOutcome:
    """Predict, search and associate one frame. A plain function of plain inputs (thread or Dask worker)."""
    try:
        return _frame_job(index, path, ctx)
    except (InputError, TemplateError) as exc:
        return FrameOutcome(index, path, "skipped", str(exc))


def _frame_job(index: int, path: str, ctx: FrameContext) -> FrameOutcome:
    params = ctx.params
    pose = read_pose(path)
    placed = place_pose(pose, _to_local(ctx.crs_wkt), ctx.ground_z, params.altitude, params.takeoff_z)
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
    size_m = _target_size(ctx)
    px_per_m = ground_scale(cam, xyz)
    for i in idx:
        exp = size_m * px_per_m[i] if size_m and np.isfinite(px_per_m[i]) else None
        sizes[i] = exp
        out.predictions.append({"gcp_name": ctx.names[i], "predicted": [float(uv[i, 0]), float(uv[i, 1])],
                                "radius_px": float(radii[i]), "expected_px": exp,
                                "inside": bool(cam.inside(uv[i:i + 1])[0]), "observed": False})
    if not len(idx):
        return out
    grey = decode_grey(path, pose.width, pose.height)
    out.decoded = True
    searcher = _Searcher(grey, ctx, params.detect_params())
    ranges = {i: _size_range(sizes[i], depth[i], unc) if sizes[i] else (0.0, 0.0) for i in idx}
    pad = {i: 0.75 * ranges[i][1] + 2 * max(2.0, 0.075 * ranges[i][1]) + 6 for i in idx}
    tol0 = {i: max(6.0, 0.5 * (sizes[i] or 12.0)) for i in idx}
    w, h = cam.width, cam.height

    def full(i):
        return _rect(uv[i, 0], uv[i, 1], radii[i] + pad[i], w, h)

    order = sorted(idx, key=lambda i: (radii[i], i))
    shortcut = False
    if params.progressive and len(order) > 1:
        shortcut = _progressive(searcher, placed, unc, xyz, uv, radii, order, ranges, sizes, tol0, full, pad, w, h)
    if not shortcut:
        for rect, lo, hi in merge_rects([(full(i), *ranges[i]) for i in order if full(i) is not None]):
            searcher.run(rect, lo, hi)
    from .match import suppress

    cands = suppress(searcher.cands)
    out.searched_px = searcher.pixels
    named = None
    if params.coded:  # by decoded ID first, the position as a check
        assign, reasons, fit, named = associate_coded(ctx.names, idx, uv, radii, shifts[:, idx, :],
                                                      [tol0[i] for i in idx], cands, params.gcp_pattern,
                                                      params.id_mapping)
    else:
        weak = [bool(_gate_reasons(c, params.min_threshold)) for c in cands]
        assign, reasons, fit = associate_frame(uv[idx], radii[idx], shifts[:, idx, :], [tol0[i] for i in idx], cands,
                                               weak)
    out.fit = fit
    _records(out, ctx, cam, idx, uv, sizes, cands, assign, reasons, grey, named)
    return out


FIT_SIGMA_PX = 2.0  # a detection's error plus what the pinhole model leaves out (distortion, relief), px
FIT_K = 1.5  # window radius: this many times the predicted spread, plus the GCP's base tolerance
FIT_MIN_RADIUS_PX = 8.0


def _progressive(searcher: "_Searcher", placed, unc, xyz, uv, radii, order, ranges, sizes, tol0, full, pad, w, h) -> bool:
    """Search the best-predicted GCP in its full window; once it is found unambiguously, the pose
    errors are fitted to every GCP found so far (:func:`camera.pose_posterior`) and the next GCP
    (the one the fit predicts best) is searched in a window of what the fit leaves uncertain.

    A GCP not found where the fit puts it is searched in its full window (the shortcut never
    loses a target); after two such misses that outnumber the confirmations, the anchor is
    suspect and the remaining GCPs get their full windows. A GCP the fit puts outside the frame
    is not searched once a second GCP was found where the fit said (the fit is confirmed);
    otherwise it gets its full window too. Returns whether the shortcut ran (else
    the caller searches every full window). The candidates found are associated afterwards with
    the full windows as if all had been searched in full: the shortcut decides where to look,
    never who is who.
    """
    min_threshold = searcher.ctx.params.min_threshold

    def near(cx, cy, r):
        return [c for c in searcher.cands if math.hypot(c.x - cx, c.y - cy) <= r]

    a = order[0]
    searcher.run(full(a), *ranges[a])
    # The anchor: the one strong candidate of the window (weak ones, which the gate doubts, are
    # left to the association); with two strong ones (a decoy target beside it) nothing is assumed.
    first = [c for c in near(uv[a, 0], uv[a, 1], radii[a]) if not _gate_reasons(c, min_threshold)]
    if len(first) != 1:
        return False
    c = first[0]
    if [j for j in order if math.hypot(c.x - uv[j, 0], c.y - uv[j, 1]) <= radii[j]] != [a]:
        return False
    anchors = {a: c}
    rest = list(order[1:])
    misses = 0
    outside: List[int] = []
    post, fitted = None, None
    while rest:
        keys = list(anchors)
        if fitted != keys:  # the fit of the anchors, predicting every GCP of the frame
            post = pose_posterior(placed, unc, xyz[keys], [(anchors[k].x, anchors[k].y) for k in keys], xyz[order],
                                  sigma_px=FIT_SIGMA_PX)
            fitted = keys
        at = {g: q for q, g in enumerate(order)}
        n = min(range(len(rest)), key=lambda q: (post.spread_px[at[rest[q]]], rest[q]))
        j = rest.pop(n)
        cx, cy = (float(v) for v in post.predicted[at[j]])
        spread = float(post.spread_px[at[j]])
        r = max(FIT_K * spread, FIT_MIN_RADIUS_PX) + tol0[j]
        if not (math.isfinite(cx) and math.isfinite(cy) and math.isfinite(r)):
            searcher.run(full(j), *ranges[j])
            continue
        if cx < -r or cy < -r or cx > w + r or cy > h + r:
            outside.append(j)  # the fit puts it outside the frame: trusted once a second GCP confirms the fit
            continue
        lo, hi = ranges[j]
        ratios = [k.footprint / sizes[g] for g, k in anchors.items() if k.marker_id is None and sizes.get(g)]
        if ratios and sizes.get(j):
            ratio = float(np.median(ratios))
            lo, hi = max(lo, sizes[j] * ratio / 1.08), min(hi, sizes[j] * ratio * 1.08)
            if lo > hi:
                lo, hi = ranges[j]
        searcher.run(_rect(cx, cy, r + pad[j], w, h), lo, hi)
        found = near(cx, cy, r)
        strong = [k for k in found if not _gate_reasons(k, min_threshold)]
        if not found:
            misses += 1
            searcher.run(full(j), *ranges[j])  # not where the others say: look in its full window
            if misses >= 2 and misses >= len(anchors):
                for g in rest + outside:  # the anchors are suspect: full windows for the rest
                    searcher.run(full(g), *ranges[g])
                return True
        elif len(strong) == 1 and all(strong[0] is not k for k in anchors.values()):
            anchors[j] = strong[0]
    if len(anchors) < 2:  # the fit rests on the first GCP alone: what it puts outside gets its full window
        for g in outside:
            searcher.run(full(g), *ranges[g])
    return True


def ground_jacobian(cam, xyz: np.ndarray, step_m: float = 0.05) -> np.ndarray:
    """Per point, the 2 x 2 Jacobian (px per metre) of the mapping from the horizontal ground
    there (x east, y north) to the image; NaN behind the camera."""
    pts = np.asarray(xyz, dtype=np.float64).reshape(-1, 3)
    uv0, d0 = cam.project(pts)
    uvx, dx = cam.project(pts + [step_m, 0.0, 0.0])
    uvy, dy = cam.project(pts + [0.0, step_m, 0.0])
    jac = np.stack([(uvx - uv0) / step_m, (uvy - uv0) / step_m], axis=2)  # columns: d/dx, d/dy
    ok = (d0 > 0) & (dx > 0) & (dy > 0) & np.isfinite(jac).all(axis=(1, 2))
    jac[~ok] = np.nan
    return jac


def ground_scale(cam, xyz: np.ndarray) -> np.ndarray:
    """Per point, pixels per metre of a flat (horizontal) target there: the square root of the
    area scale of the ground-to-image mapping (a target seen obliquely is compressed along the
    view, not across it; the matched side is about the geometric mean of the two). f / depth
    for a nadir camera; smaller towards the far edge of an oblique frame. NaN behind the camera."""
    jac = ground_jacobian(cam, xyz)
    det = np.abs(jac[:, 0, 0] * jac[:, 1, 1] - jac[:, 0, 1] * jac[:, 1, 0])
    return np.sqrt(det)


def oblique_slack(cam, xyz) -> Tuple[float, float]:
    """How far an oblique view may bias one target's measured size and angle: an isotropic
    template matched to a target compressed by c (the ratio of the Jacobian's singular values)
    fits a side between the two axes' (|log| up to half of log 1/c from their geometric mean)
    and an angle between the two axes' images, whose right angle is skewed by up to
    90 - 2 atan(c) degrees (half of it). (size slack, angle slack in degrees); (0, 0) for a nadir view."""
    jac = ground_jacobian(cam, xyz)[0]
    if not np.isfinite(jac).all():
        return 0.0, 0.0
    sv = np.linalg.svd(jac, compute_uv=False)
    c = min(max(float(sv[1] / sv[0]) if sv[0] > 0 else 1.0, 1e-3), 1.0)
    return 0.5 * math.log(1.0 / c), 45.0 - math.degrees(math.atan(c))


def _target_size(ctx: FrameContext) -> Optional[float]:
    if ctx.params.target_size_m:
        return float(ctx.params.target_size_m)
    sizes = [t.size_m for t in ctx.templates if t.size_m]
    return float(max(sizes)) if sizes else None


# ---------------------------------------------------------------------------------- association

def fit_similarity(src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Least-squares 2D similarity dst ~ A @ src + t as a 2 x 3 matrix (translation only for one point)."""
    src, dst = np.asarray(src, float).reshape(-1, 2), np.asarray(dst, float).reshape(-1, 2)
    if len(src) == 1:
        return np.array([[1.0, 0.0, dst[0, 0] - src[0, 0]], [0.0, 1.0, dst[0, 1] - src[0, 1]]])
    ms, md = src.mean(axis=0), dst.mean(axis=0)
    s, d = src - ms, dst - md
    den = float((s * s).sum())
    if den <= 1e-12:
        return np.array([[1.0, 0.0, md[0] - ms[0]], [0.0, 1.0, md[1] - ms[1]]])
    a = float((s[:, 0] * d[:, 0] + s[:, 1] * d[:, 1]).sum()) / den
    b = float((s[:, 0] * d[:, 1] - s[:, 1] * d[:, 0]).sum()) / den
    m = np.array([[a, -b], [b, a]])
    t = md - m @ ms
    return np.hstack([m, t[:, None]])


def _apply(model: np.ndarray, pts: np.ndarray) -> np.ndarray:
    return pts @ model[:, :2].T + model[:, 2]


def similarity_bound(uv: np.ndarray, shifts: np.ndarray) -> np.ndarray:
    """Per point, how far (px) a similarity fitted to all points can miss it under the pose errors:
    each error's shift field minus its best similarity, root-sum-square over the errors."""
    out = np.zeros(len(uv))
    if len(uv) < 3:
        return out
    for row in np.nan_to_num(shifts):
        model = fit_similarity(uv, uv + row)
        res = uv + row - _apply(model, uv)
        out += (res ** 2).sum(axis=1)
    return np.sqrt(out)


def _assign(pred: np.ndarray, tol: np.ndarray, cxy: np.ndarray, allowed: np.ndarray):
    """One-to-one assignment of predictions to candidates within tolerances: ({gcp: cand}, cost)."""
    from scipy.optimize import linear_sum_assignment

    d = np.hypot(pred[:, None, 0] - cxy[None, :, 0], pred[:, None, 1] - cxy[None, :, 1]) / tol[:, None]
    ok = (d <= 1.0) & allowed
    if not ok.any():
        return {}, 0.0
    big = 1e6
    rows, cols = linear_sum_assignment(np.where(ok, d * d, big))
    pairs = {int(i): int(j) for i, j in zip(rows, cols) if ok[i, j]}
    return pairs, float(sum(d[i, j] ** 2 for i, j in pairs.items()))


MAX_PAIRS = 40


def _leave_one_out(assign: Dict[int, int], uv: np.ndarray, cxy: np.ndarray, sim_tol: np.ndarray, reason: str,
                   reasons: Dict[int, List[str]]) -> None:
    """While some tied GCP is not where a similarity fit of the others puts it (farther than twice
    its tolerance), the worst such one leaves ``assign`` (in place) with ``reason``; the test
    runs again on the rest. Needs three ties."""
    while len(assign) >= 3:
        keys = sorted(assign)
        src = np.array([uv[i] for i in keys])
        dst = np.array([cxy[assign[i]] for i in keys])
        misses = []
        for n in range(len(keys)):
            others = [q for q in range(len(keys)) if q != n]
            loo = fit_similarity(src[others], dst[others])
            misses.append(float(np.hypot(*(dst[n] - _apply(loo, src[n:n + 1])[0]))) / (2.0 * sim_tol[keys[n]]))
        worst = int(np.argmax(misses))
        if misses[worst] <= 1.0:
            break
        reasons.setdefault(assign.pop(keys[worst]), []).append(reason)


def _fit_summary(assign: Dict[int, int], uv: np.ndarray, cxy: np.ndarray, fit: dict) -> np.ndarray:
    """The similarity of the tied predictions to their detections (the fit summary, in place)."""
    keys = sorted(assign)
    src = np.array([uv[i] for i in keys])
    dst = np.array([cxy[assign[i]] for i in keys])
    model = fit_similarity(src, dst)
    res = np.hypot(*(dst - _apply(model, src)).T)
    fit.update(model="similarity" if len(assign) >= 2 else "translation", inliers=len(assign),
               rms_px=float(np.sqrt((res ** 2).mean())), scale=float(math.hypot(model[0, 0], model[1, 0])),
               rotation_deg=float(math.degrees(math.atan2(model[1, 0], model[0, 0]))),
               shift_px=[float(v) for v in (dst - src).mean(axis=0)])
    return model


def associate_coded(names: Sequence[str], idx: np.ndarray, uv: np.ndarray, radii: np.ndarray, shifts: np.ndarray,
                    tol0: Sequence[float], cands: list, gcp_pattern: str = "GCP{id}",
                    id_mapping: Optional[Dict[int, str]] = None):
    """Tie coded candidates to GCPs by their decoded ID first (``coded.gcp_name`` with the
    pattern and mapping), then check the position.

    ``names`` every GCP's name; ``uv``, ``radii`` every GCP's prediction and full search radius
    (global arrays); ``idx`` the GCPs searched in this frame, with ``shifts`` (7, len(idx), 2)
    and ``tol0`` for them. A code that names no surveyed GCP is ``unmatched_detection``; one
    whose GCP is not predicted here, or lies outside its GCP's window, or that a similarity fit
    of the frame's other coded observations does not put where it is, is ``code_far_from_survey``
    (tied to the GCP it names, for review); a code found twice in its GCP's window is
    ``ambiguous_match`` both times. Returns ({position in idx: candidate}, {candidate: [reasons]},
    fit summary, {candidate: GCP index its code names}).
    """
    from .coded import gcp_name

    fit = {"model": None, "inliers": 0, "rms_px": None, "scale": None, "rotation_deg": None, "shift_px": None}
    local = {int(g): q for q, g in enumerate(idx)}
    lookup = {n: g for g, n in enumerate(names)}
    reasons: Dict[int, List[str]] = {}
    named: Dict[int, int] = {}
    per: Dict[int, List[int]] = {}
    for j, c in enumerate(cands):
        g = lookup.get(gcp_name(c.marker_id, gcp_pattern, id_mapping)) if c.marker_id is not None else None
        if g is None:
            reasons[j] = ["unmatched_detection"]
            continue
        named[j] = g
        d = math.hypot(c.x - uv[g, 0], c.y - uv[g, 1])
        if g not in local or not d <= radii[g]:  # NaN (behind the camera) is far too
            reasons[j] = ["code_far_from_survey"]
            continue
        per.setdefault(g, []).append(j)
    assign: Dict[int, int] = {}
    for g, js in per.items():
        if len(js) > 1:
            for j in js:
                reasons[j] = ["ambiguous_match"]
        else:
            assign[local[g]] = js[0]
    if not assign:
        return assign, reasons, fit, named
    cxy = np.array([(c.x, c.y) for c in cands])
    sub = uv[np.asarray(idx, dtype=int)]
    sim_tol = np.asarray(tol0, dtype=float) + similarity_bound(sub, shifts) + 2.0
    _leave_one_out(assign, sub, cxy, sim_tol, "code_far_from_survey", reasons)
    _fit_summary(assign, sub, cxy, fit)
    return assign, reasons, fit, named


def associate_frame(uv: np.ndarray, radii: np.ndarray, shifts: np.ndarray, tol0: Sequence[float], cands: list,
                    weak: Optional[Sequence[bool]] = None):
    """Tie the candidates of one frame to its predicted GCPs; see the module docstring.

    ``uv`` (m, 2) predictions, ``radii`` their full search radii, ``shifts`` (7, m, 2) the pose
    errors' pixel shifts, ``tol0`` each point's base tolerance (px), ``cands`` frame candidates;
    ``weak[j]`` marks a candidate the gate doubts (low confidence...): it takes no part in the
    fit, but is tied to a GCP the fit leaves without a strong one when it lies where the fit puts it.
    Returns ({gcp index: candidate index}, {candidate index: [reason codes]}, fit summary).
    Candidates not in the assignment are returned with their reason (``frame_fit_outlier`` with
    the GCP they were closest to, or ``unassigned_detection``) in the reasons map.
    """
    m, k = len(uv), len(cands)
    fit = {"model": None, "inliers": 0, "rms_px": None, "scale": None, "rotation_deg": None, "shift_px": None}
    if k == 0 or m == 0:
        return {}, {j: ["unassigned_detection"] for j in range(k)}, fit
    cxy = np.array([(c.x, c.y) for c in cands])
    dist = np.hypot(uv[:, None, 0] - cxy[None, :, 0], uv[:, None, 1] - cxy[None, :, 1])
    reach = dist <= radii[:, None]
    weak_mask = np.array([bool(v) for v in weak]) if weak is not None else np.zeros(k, dtype=bool)
    allowed = reach & ~weak_mask[None, :]
    tol0 = np.asarray(tol0, dtype=float)
    sim_tol = tol0 + similarity_bound(uv, shifts) + 2.0
    pairs = sorted(zip(*np.nonzero(allowed)), key=lambda p: (dist[p], p))[:MAX_PAIRS]
    models = []
    for i, j in pairs:  # translations: the error at GCP i is known; the others keep their differential radius
        model = fit_similarity(uv[i:i + 1], cxy[j:j + 1])
        tol = relative_radii(shifts, i) + tol0
        assign, cost = _assign(_apply(model, uv), tol, cxy, allowed)
        if assign.get(i) == j:
            models.append((len(assign), -cost, "translation", model, assign))
    for a in range(len(pairs)):
        for b in range(a + 1, len(pairs)):
            (i1, j1), (i2, j2) = pairs[a], pairs[b]
            if i1 == i2 or j1 == j2 or math.hypot(*(uv[i1] - uv[i2])) < 2.0 * max(tol0[i1], tol0[i2]):
                continue
            model = fit_similarity(uv[[i1, i2]], cxy[[j1, j2]])
            scale, rot = math.hypot(model[0, 0], model[1, 0]), math.degrees(math.atan2(model[1, 0], model[0, 0]))
            if not 0.6 < scale < 1.6 or abs(rot) > 45.0:
                continue
            assign, cost = _assign(_apply(model, uv), sim_tol, cxy, allowed)
            if assign.get(i1) == j1 and assign.get(i2) == j2:
                models.append((len(assign), -cost, "similarity", model, assign))
    reasons: Dict[int, List[str]] = {}
    if not models:
        for j in range(k):
            reasons[j] = ["frame_fit_outlier"] if allowed[:, j].any() else ["unassigned_detection"]
        return {}, reasons, fit
    models.sort(key=lambda t: (-t[0], -t[1], t[2]))
    best = models[0]
    assign = dict(best[4])
    _leave_one_out(assign, uv, cxy, sim_tol, "frame_fit_outlier", reasons)
    model = _fit_summary(assign, uv, cxy, fit)
    # A second fit explaining as many GCPs in another way makes the changed observations ambiguous.
    for other in models[1:]:
        if other[0] < best[0]:
            break
        if other[4] != best[4] and other[1] >= best[1] - 1.0:
            for i, j in best[4].items():
                if other[4].get(i) != j:
                    reasons.setdefault(j, []).append("ambiguous_match")
            for i, j in other[4].items():
                if best[4].get(i) != j and j not in assign.values():
                    reasons.setdefault(j, []).append("ambiguous_match")
    # Weak candidates where the fit puts a GCP that has no strong one: tied, for review (the gate's reason).
    placed = _apply(model, uv)
    tol = sim_tol if len(assign) >= 2 else relative_radii(shifts, sorted(assign)[0]) + tol0
    for i in range(m):
        if i in assign:
            continue
        d = np.hypot(cxy[:, 0] - placed[i, 0], cxy[:, 1] - placed[i, 1])
        options = [j for j in np.argsort(d) if weak_mask[j] and d[j] <= tol[i] and j not in assign.values()]
        if options:
            assign[i] = int(options[0])
    taken = set(assign.values())
    for j in range(k):
        if j in taken or j in reasons:
            continue
        reasons[j] = ["frame_fit_outlier"] if allowed[:, j].any() else ["unassigned_detection"]
    return assign, reasons, fit


# --------------------------------------------------------------------------------------- records

def _chip(grey: np.ndarray, x: float, y: float, size: int) -> bytes:
    import cv2

    half = size // 2
    xi, yi = int(math.floor(x)) - half, int(math.floor(y)) - half  # top-left of the chip in the frame
    patch = np.zeros((size, size), dtype=np.uint8)  # outside the frame: black
    h, w = grey.shape[:2]
    x0, y0, x1, y1 = max(0, xi), max(0, yi), min(w, xi + size), min(h, yi + size)
    if x1 > x0 and y1 > y0:
        patch[y0 - yi:y1 - yi, x0 - xi:x1 - xi] = np.clip(grey[y0:y1, x0:x1], 0, 255).astype(np.uint8)
    ok, buf = cv2.imencode(".png", patch)
    return buf.tobytes() if ok else b""


def _gate_reasons(c, min_threshold: float) -> List[str]:
    from .gate import weak

    reasons = []
    if weak(c.score, c.sigma_px, c.symmetry, c.edge, min_threshold, c.shadow, c.extent, c.continuation,
            None if c.marker_id is not None else c.footprint, coded=c.marker_id is not None):
        reasons.append("low_confidence")
    if c.ambiguous:
        reasons.append("ambiguous")
    return reasons


_ORDER = {code: i for i, code in enumerate(REASONS)}


def _set_reasons(d: Detection, codes: Sequence[str]) -> None:
    d.reasons = sorted(dict.fromkeys(codes), key=_ORDER.__getitem__)
    d.reason = d.reasons[0] if d.reasons else None
    d.status = REVIEW if d.reasons else VALIDATED


def _records(out: FrameOutcome, ctx: FrameContext, cam, idx, uv, sizes, cands, assign, reasons, grey,
             named: Optional[Dict[int, int]] = None) -> None:
    from .coded import gcp_name
    from .georef import crs_label, parse_crs

    params = ctx.params
    label = crs_label(parse_crs(ctx.crs_wkt))
    by_cand = {j: int(idx[i]) for i, j in assign.items()}
    nearest = {}
    for j, c in enumerate(cands):
        d = [math.hypot(c.x - uv[g, 0], c.y - uv[g, 1]) for g in idx]
        nearest[j] = int(idx[int(np.argmin(d))]) if d else None
    rows = []
    for j, c in enumerate(cands):
        g = by_cand.get(j)
        coded = c.marker_id is not None
        plan = getattr(c, "plan", None)
        exp = sizes.get(g if g is not None else nearest[j])
        det = Detection(
            file=out.path, pixel=(float(c.x), float(c.y)), score=float(c.score),
            scale=(float(c.footprint / exp) if (exp and not coded) else None),
            template=params.coded if coded else (plan.templates[c.template].name if plan else ""),
            angle_deg=c.angle, sigma_px=c.sigma_px, symmetry=c.symmetry, edge_score=c.edge,
            extent_score=c.extent, continuation_score=c.continuation, shadow_edge=c.shadow, ambiguous=c.ambiguous,
            footprint_px=None if coded else float(c.footprint),
            valid_fraction=c.valid_fraction, flood=bool(getattr(c, "flooded", False)),
            marker_id=str(c.marker_id) if coded else None, target_crs=label,
        )
        codes = _gate_reasons(c, params.min_threshold) + list(reasons.get(j, []))
        name_from_code = gcp_name(c.marker_id, params.gcp_pattern, params.id_mapping) if coded else None
        doubtful = "frame_fit_outlier" in codes or "ambiguous_match" in codes
        if coded and named is not None:
            tied = g if g is not None else named.get(j)  # review: the GCP its code names
        else:
            tied = g if g is not None else (nearest[j] if doubtful else None)  # review: the GCP it may be
        if tied is not None:
            det.gcp_name = ctx.names[tied]
            det.surveyed = tuple(ctx.xyz[tied])
            if np.isfinite(uv[tied]).all():
                det.predicted = (float(uv[tied, 0]), float(uv[tied, 1]))
            ground = cam.ground(np.array([det.pixel]), ctx.xyz[tied][2])[0]
            if np.isfinite(ground).all():
                det.projected = (float(ground[0]), float(ground[1]))
            if coded and name_from_code != det.gcp_name:
                codes.append("code_far_from_survey" if name_from_code in ctx.names else "unmatched_detection")
        elif coded:
            det.gcp_name = name_from_code
        _set_reasons(det, codes)
        rows.append(det)
    for det in rows:
        (out.observations if det.gcp_name is not None and det.predicted is not None else out.unassigned).append(det)
    # "observed" is decided in run_frames, once the checks across frames have had their say.
    for n, det in enumerate(out.observations + out.unassigned):
        out.chips[n] = _chip(grey, det.pixel[0], det.pixel[1], params.chip_px)


def _ground_angle(cam, det: Detection, z: float) -> Optional[float]:
    """Azimuth on the ground (degrees, counter-clockwise from grid east) of the target's detected axis."""
    if det.angle_deg is None:
        return None
    a = math.radians(det.angle_deg)
    px = np.array([det.pixel, (det.pixel[0] + 10 * math.cos(a), det.pixel[1] + 10 * math.sin(a))])
    g = cam.ground(px, z)
    if not np.isfinite(g).all():
        return None
    return math.degrees(math.atan2(g[1, 1] - g[0, 1], g[1, 0] - g[0, 0]))


def cross_frame_check(outcomes: Sequence[FrameOutcome], orders: Dict[str, int], yaw_tol_deg: float,
                      size_tol: float = 0.15) -> None:
    """Mark observations whose target differs in ground orientation or ground size from what the
    GCP's other observations agree on, in place (``inconsistent_across_frames``).

    Per GCP and per quantity, the reference is the observations nothing else casts doubt on
    (no reason from their frame). Their consensus is the largest group that agrees with one of
    them; it counts only when it is a strict majority of them, and every observation that does
    not agree with its centre is then marked. Without a majority (two that disagree, two
    against two...) every reference observation is marked: observations that contradict each
    other cannot all be trusted, and nothing says which one is right (precision beats recall).
    Every mark is decided on the state before the check and applied afterwards, so no mark
    depends on the order of the frames. A GCP with fewer than two reference observations is not
    checked. Two observations agree within the tolerance plus what their oblique views may bias
    each (:func:`oblique_slack`).
    """
    per: Dict[str, list] = {}
    for o in outcomes:
        if o.status != "ok" or o.camera is None:
            continue
        for d in o.observations:
            z = d.surveyed[2] if d.surveyed else None
            angle = _ground_angle(o.camera, d, z) if z is not None else None
            # The engine reports angles modulo the template's symmetry period (match.symmetry_order:
            # checkerboard 2 -> [0, 180), cross 4 -> [0, 90)); a target without one (a ring) has no angle.
            order = orders.get(d.template, 0)
            period = 360.0 / order if order > 0 else None
            if angle is not None and period is not None:
                angle = angle % period
            else:
                angle = None
            size = d.scale  # measured / expected side: the frame's height error scales all its targets alike
            slack = oblique_slack(o.camera, [d.surveyed]) if d.surveyed is not None else (0.0, 0.0)
            per.setdefault(d.gcp_name, []).append((d, angle, size, period, slack))
    size_limit = math.log(1.0 + size_tol) + 0.15
    flagged: List[Detection] = []
    for obs in per.values():
        clean = [not o[0].reasons for o in obs]
        bad = [False] * len(obs)
        for period in sorted({o[3] for o in obs if o[1] is not None}):  # one period per template

            def turn(u, v, p=period):
                return abs((u - v + p / 2) % p - p / 2)

            angles = [(n, o[1], o[4][1]) for n, o in enumerate(obs) if o[1] is not None and o[3] == period]
            for n in _disagreeing(angles, clean, turn, yaw_tol_deg):
                bad[n] = True
        sizes = [(n, math.log(o[2]), o[4][0]) for n, o in enumerate(obs) if o[2] is not None and o[2] > 0]
        for n in _disagreeing(sizes, clean, lambda u, v: abs(u - v), size_limit):
            bad[n] = True
        flagged.extend(o[0] for o, b in zip(obs, bad) if b)
    for d in flagged:
        _set_reasons(d, list(d.reasons) + ["inconsistent_across_frames"])


def unconfirmed_check(outcomes: Sequence[FrameOutcome]) -> None:
    """Send to review (``unconfirmed_observation``) an observation that nothing checks: the only
    untroubled observation of its GCP in the whole run, in a frame where it is the only untroubled
    observation. A frame with two or more GCPs checks each against the others (the frame's fit),
    and a GCP seen in two or more frames is checked across them (:func:`cross_frame_check`); a lone
    one could be a look-alike target where the real one was missed. (OpenDroneMap wants a GCP in
    three images anyway.) Decided on the state before any mark, like the cross-frame check."""
    clean = [(o, d) for o in outcomes if o.status == "ok" for d in o.observations if not d.reasons]
    per_gcp: Dict[str, int] = {}
    per_frame: Dict[int, int] = {}
    for o, d in clean:
        per_gcp[d.gcp_name] = per_gcp.get(d.gcp_name, 0) + 1
        per_frame[o.index] = per_frame.get(o.index, 0) + 1
    lone = [d for o, d in clean if per_gcp[d.gcp_name] == 1 and per_frame[o.index] == 1]
    for d in lone:
        _set_reasons(d, list(d.reasons) + ["unconfirmed_observation"])


def _disagreeing(values: Sequence[Tuple[int, float, float]], clean: Sequence[bool], dist, tol: float) -> List[int]:
    """Indices of ``values`` ([(index, value, slack)]) that do not agree with the consensus of the
    clean ones (see :func:`cross_frame_check`); two agree when ``dist`` of their values is at most
    ``tol`` plus their slacks. Empty (``[]``) when fewer than two are clean. Of two groups of the same
    size, the tighter one is the consensus (then the lower index: deterministic)."""
    ref = [v for v in values if clean[v[0]]]
    if len(ref) < 2:
        return []

    def excess(a, b):
        return dist(a[1], b[1]) - (tol + a[2] + b[2])

    best = None
    for c in ref:
        near = [(m[0], excess(m, c)) for m in ref if excess(m, c) <= 0]
        key = (-len(near), sum(e for _, e in near), c[0])
        if best is None or key < best[0]:
            best = (key, c, {m for m, _ in near})
    _, centre, members = best
    if 2 * len(members) <= len(ref):  # no strict majority: the clean ones contradict each other
        return [v[0] for v in ref]
    return [v[0] for v in values if excess(v, centre) > 0]  # the clean members are those that agree


# -------------------------------------------------------------------------------------- the run

@dataclass
class FramesResult:
    """What :func:`run_frames` found. ``observations``: every (GCP, frame) detection tied to a GCP
    (validated and review), sorted by GCP then frame; ``unassigned``: detections no GCP claims."""

    frames: List[dict]
    observations: List[Detection]
    unassigned: List[Detection]
    missing: List[dict]
    survey: object  # survey.Survey as read
    local_survey: object  # survey.Survey in the local CRS
    crs: str
    parameters: dict
    warnings: List[str]
    proj_data_dir: str
    chips: Dict[tuple, bytes] = field(default_factory=dict)  # chip_key(Detection) -> PNG
    orientations: Dict[str, Optional[int]] = field(default_factory=dict)

    @property
    def records(self) -> List[Detection]:
        return self.observations + self.unassigned

    @property
    def inputs(self) -> List[dict]:
        return self.frames

    @property
    def exported(self) -> List[Detection]:
        return [d for d in self.observations if d.status == VALIDATED]

    @property
    def review(self) -> List[Detection]:
        return [d for d in self.observations if d.status != VALIDATED] + self.unassigned

    @property
    def target_crs(self) -> str:
        return self.crs

    def chip(self, d: Detection) -> Optional[bytes]:
        """The PNG chip of detection ``d`` (None when it has none)."""
        return self.chips.get(chip_key(d))

    @property
    def association(self):
        """The observations as an :class:`associate.Association` (for the export writers), an
        attribute as ``RunResult.association`` is (built from the observations when read)."""
        from .associate import Association, Match

        points = self.local_survey.by_name()
        matches = [Match(points[d.gcp_name], d, None, None, None, d.marker_id is not None)
                   for d in self.observations]
        seen = {d.gcp_name for d in self.exported}
        return Association(matches=matches, missing=[p for p in self.local_survey.points if p.name not in seen],
                           unmatched=list(self.unassigned), crs=self.local_survey.crs,
                           height_kind=self.local_survey.height_kind)


def local_crs_for(survey, wanted: Optional[str] = None):
    """The run's local projected CRS: ``wanted``, else the survey's when projected and measuring
    ground metres there (:func:`georef.metric_true`; not Web Mercator), else its UTM zone."""
    from .georef import TransformerCache, metric_true, parse_crs, utm_crs_for

    if wanted:
        crs = parse_crs(wanted, "local CRS")
        if not crs.is_projected:
            raise InputError(f"local CRS {wanted} is not projected; choose a projected CRS such as a UTM zone")
        return crs
    src = parse_crs(survey.crs, f"{survey.path}: survey CRS")
    mean = float(np.mean([p.x for p in survey.points])), float(np.mean([p.y for p in survey.points]))
    if src.is_projected and metric_true(src, *mean)[0]:
        return src
    from pyproj import CRS

    geo = TransformerCache().get(src, CRS.from_epsg(4326))
    lon, lat = geo.transform(*mean)
    return utm_crs_for(lon, lat, src.geodetic_crs)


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
    templates' ``size_m``. Bad frames are listed with their reason; the run raises only for
    problems of the whole run (parameters, templates, survey, CRS). ``progress(done, total,
    label)`` after each frame; ``cancelled()`` polled between frames.
    """
    from .executor import task_pool
    from .georef import TransformerCache, crs_label, parse_crs
    from .projdata import ensure_proj_data
    from .survey import survey_to_crs

    params = params or FramesParams()
    params.check()
    paths = list_frames(frames)
    if not paths:
        raise InputError("no frame given (JPEG or TIFF files, or folders of them)")
    if not params.coded and not templates:
        raise TemplateError("give a template or a built-in target type (or a coded target dictionary)")
    if params.coded:
        from .coded import dictionary

        dictionary(params.coded)
    elif not (params.target_size_m or any(t.size_m for t in templates)):
        raise InputError("raw frames need the target size in metres (e.g. 0.6 m): the camera "
                         "height and focal length turn it into pixels")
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

    def warn(message: str) -> None:
        warnings.append(message)
        log.warning(message)
        if on_warning is not None:
            on_warning(message)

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
    with task_pool(params.max_workers, params.scheduler, max(1, len(todo))) as pool:
        futures = {pool.submit(frame_job, i, paths[i], ctx): i for i in todo}
        try:
            for fut in as_completed(futures):
                if cancelled is not None and cancelled():
                    raise Cancelled("cancelled")
                o = fut.result()
                outcomes[o.index] = o
                if progress is not None:
                    progress(len(outcomes), len(paths), os.path.basename(o.path))
        except BaseException:
            for f in futures:
                f.cancel()
            raise
    ordered = [outcomes[i] for i in range(len(paths))]
    from .match import symmetry_order

    orders = {t.name: symmetry_order(t.image) for t in templates}
    unc = params.uncertainty
    cross_frame_check(ordered, orders, yaw_tol_deg=2 * max(unc.yaw_deg, unc.tilt_deg) + 5.0)
    unconfirmed_check(ordered)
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
    for p in moved.points:
        if p.name not in found:
            missing.append({"gcp_name": p.name, "image_path": None, "predicted": None,
                            "reason": "not_found_in_any_frame" if p.name in predicted_anywhere else "in_no_frame"})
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
                        crs_label(local), parameters, warnings, proj_dir, chips, orientations)


# ------------------------------------------------------------------------------------- outputs

def frame_output_paths(out_dir: str, project_id: str) -> Dict[str, str]:
    from .pipeline import check_project_id

    check_project_id(project_id)
    return {
        "audit": os.path.join(out_dir, f"{project_id}_frames_audit.json"),
        "observations": os.path.join(out_dir, f"{project_id}_frames_observations.csv"),
        "review": os.path.join(out_dir, f"{project_id}_frames_review.csv"),
        "missing": os.path.join(out_dir, f"{project_id}_frames_missing.csv"),
        "chips": os.path.join(out_dir, f"{project_id}_chips"),
    }


def parse_frame_exports(text: Optional[str]) -> Tuple[str, ...]:
    """'odm,pix4d' -> ('odm', 'pix4d'): the export formats of raw frames (no QGIS .points)."""
    from .pipeline import parse_exports

    return parse_exports(text, FRAME_EXPORTS, "frame export")


def chip_key(d: Detection) -> tuple:
    """What a chip is filed under: the frame and the detected pixel (one detection per place and
    frame), so that it follows its detection's data, not one Python object (a copy keeps its chip)."""
    return (d.file, float(d.pixel[0]), float(d.pixel[1]))


def chip_name(d: Detection) -> str:
    """The chip's file name: the frame's file name (extension included, so DJI_0001.JPG and
    DJI_0001.TIF differ), the GCP (or 'unassigned') and the rounded pixel."""
    who = d.gcp_name or "unassigned"
    safe = "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in f"{os.path.basename(d.file)}_{who}")
    return f"{safe}_{int(round(d.pixel[0]))}_{int(round(d.pixel[1]))}.png"


def export_refusal(result: FramesResult, project_id: str, fmt: str) -> Optional[str]:
    """Why the data of ``result`` cannot be written as ``fmt`` (None when it can).

    Decided from the data: the real writers check the observations and build the files inside
    :func:`export.dry_run`, which writes nothing, so the reasons are theirs (nothing validated,
    Pix4D without surveyed heights, an image name the format refuses...)."""
    from .export import dry_run
    from .pipeline import export_paths, write_control_exports

    association = result.association
    if not association.exportable:
        return "no observation is validated: nothing to write; review the run, then export the markers"
    try:
        with dry_run():
            write_control_exports(association, fmt, export_paths("", project_id, fmt), result.survey.height_kind)
    except (InputError, OutputError) as exc:
        return str(exc)
    return None


def write_frame_outputs(result: FramesResult, out_dir: str, project_id: str, formats: Sequence[str] = (),
                        extra_versions: Optional[dict] = None, on_warning: Optional[Callable[[str], None]] = None) -> dict:
    """Write observations, review (with chips), missing, the exports and the audit, all or nothing.

    An export that the data cannot fill (:func:`export_refusal`: nothing validated, Pix4D
    without heights...) is not written: a warning says why and the audit lists it under
    ``exports_skipped``; the CSVs, chips and audit are written all the same, since the operator
    needs them to review the run. The chips are written into a new folder, which replaces the
    project's chips folder (a previous run's chips are removed) as the last step, once every
    other output is written; when anything fails, the outputs and the chips folder are left as
    they were. Returns the audit document; its ``exports`` names every file written.
    """
    import shutil
    import tempfile

    from .atomic import atomic_group

    formats = parse_frame_exports(",".join(formats))
    paths = frame_output_paths(out_dir, project_id)
    if not os.path.isdir(out_dir):
        raise InputError(f"{out_dir}: output folder does not exist")
    refused = {}
    for fmt in formats:
        reason = export_refusal(result, project_id, fmt)
        if reason is not None:
            refused[fmt] = reason
    try:
        staging = tempfile.mkdtemp(prefix=f".{project_id}_chips.", suffix=".part", dir=out_dir)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(staging, 0o777 & ~umask)  # mkdtemp makes 0700; the chips folder gets the usual permissions
    except OSError as exc:
        raise OutputError(f"{out_dir}: cannot write in the output folder ({exc.strerror})") from None
    old = None
    try:
        with atomic_group():
            doc = _write_frame_outputs(result, out_dir, project_id, formats, refused, staging, extra_versions,
                                       on_warning)
            old = _swap_chips(staging, paths["chips"], bool(os.listdir(staging)))
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
    return doc


def _swap_chips(staging: str, final: str, keep: bool) -> Optional[str]:
    """Put the new chips folder ``staging`` in place of ``final`` (none when ``keep`` is False);
    returns where the previous folder was moved (to be removed once the outputs are committed)."""
    import secrets
    import shutil

    old = None
    if os.path.lexists(final):
        old = os.path.join(os.path.dirname(final), f".{os.path.basename(final)}.{secrets.token_hex(6)}.old")
        try:
            os.rename(final, old)
        except OSError as exc:
            raise OutputError(f"{final}: the previous chips cannot be replaced ({exc.strerror})") from None
    if not keep:
        shutil.rmtree(staging, ignore_errors=True)
        return old
    try:
        os.rename(staging, final)
    except OSError as exc:
        if old is not None:
            with contextlib.suppress(OSError):
                os.rename(old, final)
        raise OutputError(f"{final}: the chips folder cannot be written ({exc.strerror})") from None
    return old


def _write_frame_outputs(result, out_dir, project_id, formats, refused, staging, extra_versions, on_warning) -> dict:
    from .atomic import atomic_open
    from .audit import build_audit, control_section, export_entry, write_audit
    from .export import write_frame_csv, write_missing_csv
    from .pipeline import export_paths, write_control_exports

    paths = frame_output_paths(out_dir, project_id)

    def warn(message: str) -> None:
        result.warnings.append(message)
        if on_warning is not None:
            on_warning(message)

    review = result.review
    chip_paths = {}
    for d in review:
        png = result.chip(d)
        if png:
            name = chip_name(d)
            with atomic_open(os.path.join(staging, name), "wb") as fh:
                fh.write(png)
            chip_paths[chip_key(d)] = os.path.relpath(os.path.join(paths["chips"], name), out_dir)
    exports = []
    n = write_frame_csv(result.exported, paths["observations"], result.orientations)
    exports.append(export_entry("frames_observations", paths["observations"], n, paths["audit"]))
    n = write_frame_csv(review, paths["review"], result.orientations, lambda d: chip_paths.get(chip_key(d)))
    exports.append(export_entry("frames_review", paths["review"], n, paths["audit"]))
    n = write_missing_csv(result.missing, paths["missing"])
    exports.append(export_entry("frames_missing", paths["missing"], n, paths["audit"]))
    association = result.association
    height_kind = result.survey.height_kind
    skipped = []
    for fmt in formats:
        if fmt in refused:
            skipped.append({"format": fmt, "reason": refused[fmt]})
            warn(f"{fmt} export not written: {refused[fmt]}")
            continue
        for kind, written in write_control_exports(association, fmt, export_paths(out_dir, project_id, fmt), height_kind):
            exports.append(export_entry(kind, written.path, written.rows, paths["audit"]))
            for message in written.warnings:
                warn(message)
    doc = build_audit(result, project_id, exports, extra_versions)
    doc["kind"] = "frames"
    doc["frames"] = result.frames
    doc["missing"] = result.missing
    doc["exports_skipped"] = skipped
    doc["chips"] = {"folder": os.path.relpath(paths["chips"], out_dir) if chip_paths else None, "count": len(chip_paths)}
    doc["control"] = control_section(result.survey, association)
    write_audit(doc, paths["audit"])
    return doc


__all__ = ["FramesParams", "FramesResult", "run_frames", "write_frame_outputs", "frame_output_paths",
           "parse_frame_exports", "export_refusal", "chip_key", "chip_name", "repeated_names", "frame_job",
           "associate_frame", "associate_coded"]
