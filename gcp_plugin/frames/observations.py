"""A frame's detections as records: the gate's reasons, the GCP each is tied to (or may be), its
surveyed and predicted positions and the PNG chip the review shows."""

import math
from typing import Dict, List, Optional

import numpy as np

from ..coded import gcp_name
from ..gate import weak
from ..georef import crs_label, parse_crs
from ..opencv import cv2
from ..records import Detection
from .model import FrameContext, FrameOutcome, set_reasons


def _chip(grey: np.ndarray, x: float, y: float, size: int) -> bytes:
    half = size // 2
    xi, yi = int(math.floor(x)) - half, int(math.floor(y)) - half  # top-left of the chip in the frame
    patch = np.zeros((size, size), dtype=np.uint8)  # outside the frame: black
    h, w = grey.shape[:2]
    x0, y0, x1, y1 = max(0, xi), max(0, yi), min(w, xi + size), min(h, yi + size)
    if x1 > x0 and y1 > y0:
        patch[y0 - yi:y1 - yi, x0 - xi:x1 - xi] = np.clip(grey[y0:y1, x0:x1], 0, 255).astype(np.uint8)
    ok, buf = cv2.imencode(".png", patch)
    return buf.tobytes() if ok else b""


def gate_reasons(c, min_threshold: float) -> List[str]:
    reasons = []
    if weak(c.score, c.sigma_px, c.symmetry, c.edge, min_threshold, c.shadow, c.extent, c.continuation,
            None if c.marker_id is not None else c.footprint, coded=c.marker_id is not None, worn=c.worn_share is not None):
        reasons.append("low_confidence")
    if c.ambiguous:
        reasons.append("ambiguous")
    return reasons


def frame_records(out: FrameOutcome, ctx: FrameContext, cam, idx, uv, sizes, cands, assign, reasons, grey,
             named: Optional[Dict[int, int]] = None) -> None:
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
            extent_score=c.extent, continuation_score=c.continuation, shadow_edge=c.shadow, worn_share=c.worn_share, ambiguous=c.ambiguous,
            footprint_px=None if coded else float(c.footprint),
            valid_fraction=c.valid_fraction, flood=bool(getattr(c, "flooded", False)),
            marker_id=str(c.marker_id) if coded else None, target_crs=label,
        )
        codes = gate_reasons(c, params.min_threshold) + list(reasons.get(j, []))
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
        set_reasons(det, codes)
        rows.append(det)
    for det in rows:
        (out.observations if det.gcp_name is not None and det.predicted is not None else out.unassigned).append(det)
    # "observed" is decided in run_frames, once the checks across frames have had their say.
    for n, det in enumerate(out.observations + out.unassigned):
        out.chips[n] = _chip(grey, det.pixel[0], det.pixel[1], params.chip_px)
