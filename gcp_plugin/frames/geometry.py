"""Geometry of a frame on the ground: the run's local CRS, the ground-to-image scale a target has
at a surveyed point (straight down or oblique), and the target sizes a pose allows."""

import math
import threading
from typing import Optional, Tuple

import numpy as np
from pyproj import CRS, Transformer

from ..camera import PoseUncertainty
from ..errors import InputError
from ..georef import TransformerCache, metric_true, parse_crs, utm_crs_for
from ..projdata import ensure_proj_data
from .model import FrameContext

_LOCAL = threading.local()


def to_local(crs_wkt: str):
    cache = getattr(_LOCAL, "transformers", None)
    if cache is None:
        cache = _LOCAL.transformers = {}
    if crs_wkt not in cache:

        ensure_proj_data()
        cache[crs_wkt] = Transformer.from_crs(CRS.from_epsg(4326), CRS.from_wkt(crs_wkt), always_xy=True)
    return cache[crs_wkt]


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


def size_range(expected: float, depth: float, unc: PoseUncertainty) -> Tuple[float, float]:
    """Smallest and largest target side (px) the height and focal uncertainties allow."""
    f = unc.focal_pct / 100.0
    lo = expected * depth / (depth + unc.vertical_m) * (1.0 - f)
    hi = expected * depth / max(depth - unc.vertical_m, 0.5 * depth) * (1.0 + f)
    return lo * 0.97, hi * 1.03


def target_size(ctx: FrameContext) -> Optional[float]:
    if ctx.params.target_size_m:
        return float(ctx.params.target_size_m)
    sizes = [t.size_m for t in ctx.templates if t.size_m]
    return float(max(sizes)) if sizes else None


def local_crs_for(survey, wanted: Optional[str] = None):
    """The run's local projected CRS: ``wanted``, else the survey's when projected and measuring
    ground metres there (:func:`georef.metric_true`; not Web Mercator), else its UTM zone."""
    if wanted:
        crs = parse_crs(wanted, "local CRS")
        if not crs.is_projected:
            raise InputError(f"local CRS {wanted} is not projected; choose a projected CRS such as a UTM zone")
        return crs
    src = parse_crs(survey.crs, f"{survey.path}: survey CRS")
    mean = float(np.mean([p.x for p in survey.points])), float(np.mean([p.y for p in survey.points]))
    if src.is_projected and metric_true(src, *mean)[0]:
        return src
    geo = TransformerCache().get(src, CRS.from_epsg(4326))
    lon, lat = geo.transform(*mean)
    return utm_crs_for(lon, lat, src.geodetic_crs)
