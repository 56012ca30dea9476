"""The gate: every detection leaves it as ``validated`` or as ``review`` with a reason.

A marker is validated only when nothing speaks against it: it is georeferenced, its footprint
lies on valid data, its match is strong, sharp, certain and (for symmetric targets) symmetric, it
lies inside the target CRS's area of use and inside the optional area of interest. A crowded tile
(more look-alikes than were verified) is a warning, not a reason: what was verified stands.
"""

import json
import os
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np
from pyproj import CRS

from .errors import InputError
from .georef import parse_crs
from .records import REASONS, REVIEW, VALIDATED, Detection

# A footprint must be entirely valid data; any masked pixel under the target sends it to review.
MIN_VALID_FRACTION = 0.999
# A hit whose full-resolution score is within this margin of min_threshold is only for review.
LOW_CONFIDENCE_MARGIN = 0.05
# A refined centre less certain than this (1-sigma, px) is only for review.
MAX_SIGMA_PX = 0.5
# A point-symmetric target must look like one: 1 - (asymmetric energy / energy) at its centre. Clean
# targets score 0.997 or better even blurred, noisy and JPEG-compressed; a shadow edge across one
# drops it (to 0.6 for an edge through the centre) and biases the plain centre by up to a pixel,
# by 0.1 px already at 0.98-0.99 (rarely even at 0.997: a faint pole's shadow no model explains).
# Noise lowers the symmetry too (0.993 at blur 1.5 px, noise 6, JPEG 70), so the bar stays at 0.99.
MIN_SYMMETRY = 0.99
# A centre fitted with a shadow edge (shadow_fit.shadowed_centre) is trusted when the model explains the
# target almost entirely and its (inflated, see there) sigma is small: measured errors stay under
# 0.08 px then (on the ordinary-ground benchmark; at a symmetry of 0.995 one was 0.125 px off, and
# on held-out presets, with the residuals weighed in the pattern's units, 5 of 36 fits at 0.996-0.997
# were 0.10-0.11 px off, 1 of 332 above: a shadow edge along the pattern's, shadow_fit.SHADOW_ALONG_PX).
MIN_SHADOW_SYMMETRY, MAX_SHADOW_SIGMA_PX = 0.997, 0.075
# A worn target (worn_fit: a mark in one quadrant, tape of uneven width, a wrinkle) has its centre fitted
# robustly, leaving out where its symmetry breaks in one place. The real crosses of ../shared/data/copr keep
# 0.98-0.998 of their symmetry then (their tape is not straight: 0.98 is tape, not a shadow), and their
# centres move by 0.02-0.32 px between a smaller and a larger disc: that spread is their sigma
# (worn_fit.worn_sigma), and the gate asks it to be within MAX_WORN_SIGMA_PX. On renders of such targets
# (benchmarks/accuracy.py, the marked_cross presets) the validated centres are 0.003-0.007 px RMS, and those
# crossed by a shadow go to review.
MIN_WORN_SYMMETRY, MAX_WORN_SIGMA_PX = 0.98, 0.4
SYMMETRY_BARS = (MIN_SYMMETRY, MIN_SHADOW_SYMMETRY, MIN_WORN_SYMMETRY)  # the bars refine.refine chooses a centre by
# The target's own edges must be there: NCC of the band-passed pattern (scores.edge_score). Texture
# that happens to share the pattern's coarse shape (a saddle of grass clumps looks like a checker)
# has no sharp edges where the pattern has them.
MIN_EDGE_SCORE = 0.7


# The target's corners beyond the searched disc must continue its pattern (scores.extent_score).
MIN_EXTENT_SCORE = 0.5


# The pattern must not go on beyond the target's outline (scores.continuation_score).
MAX_CONTINUATION_SCORE = 0.5


# A target under SMALL_FOOTPRINT_PX across has few pixels to tell it from paint and texture (the gap
# between two road dashes on grass scores 0.85 as a 13 px checker, with its edges, corners and
# symmetry all just passing); such a hit needs a score of MIN_SMALL_SCORE. Small targets that are
# there score 0.9 and more, blurred, noisy and JPEG-compressed (benchmarks/accuracy.py --only ground).
SMALL_FOOTPRINT_PX, MIN_SMALL_SCORE = 16.0, 0.88


# A coded marker's centre comes from its four border lines (coded_edges.refine_edges: 0.01-0.1 px, its sigma
# honest to about 1x); when that fit fails the centre is cv2's corners', 0.3 px RMS and up to 1.1 px
# off (benchmarks/coded.py: 20 px markers blurred 1.5 px), its sigma at least coded.FALLBACK_SIGMA_PX.
# Such a centre is for review: the bar keeps every border-line fit and no fallback.
MAX_CODED_SIGMA_PX = 0.25


def weak(score, sigma_px, symmetry, edge_score, min_threshold: float, shadow: bool = False,
         extent_score=None, continuation_score=None, footprint_px=None, coded: bool = False, worn: bool = False) -> bool:
    """Whether a verified hit is too weak, uncertain, asymmetric or blunt to validate."""
    small = footprint_px is not None and footprint_px < SMALL_FOOTPRINT_PX
    max_sigma = (MAX_SHADOW_SIGMA_PX if shadow else MAX_CODED_SIGMA_PX if coded else MAX_WORN_SIGMA_PX if worn
                 else MAX_SIGMA_PX)
    return (
        score is None
        or score < min_threshold + LOW_CONFIDENCE_MARGIN
        or (small and score < MIN_SMALL_SCORE)
        or sigma_px is None
        or sigma_px > max_sigma
        or (symmetry is not None and symmetry < (MIN_SHADOW_SYMMETRY if shadow else MIN_WORN_SYMMETRY if worn else MIN_SYMMETRY))
        or (edge_score is not None and edge_score < MIN_EDGE_SCORE)
        or (extent_score is not None and extent_score < MIN_EXTENT_SCORE)
        or (continuation_score is not None and continuation_score > MAX_CONTINUATION_SCORE)
    )


def _points_in_ring(x: np.ndarray, y: np.ndarray, ring: np.ndarray) -> np.ndarray:
    """Even-odd rule, vectorised over the points."""
    inside = np.zeros(x.shape, dtype=bool)
    xr, yr = ring[:, 0], ring[:, 1]
    xr2, yr2 = np.roll(xr, -1), np.roll(yr, -1)
    for x1, y1, x2, y2 in zip(xr, yr, xr2, yr2):
        crosses = (y1 > y) != (y2 > y)
        with np.errstate(divide="ignore", invalid="ignore"):
            xint = x1 + (y - y1) * (x2 - x1) / (y2 - y1)
        inside ^= crosses & (x < xint)
    return inside


@dataclass
class Aoi:
    """Polygons (exterior ring, holes) in one CRS; a point is inside when inside any polygon."""

    polygons: List[Tuple[np.ndarray, List[np.ndarray]]]
    crs_wkt: Optional[str]
    source: str = ""

    def contains(self, x, y) -> np.ndarray:
        x = np.asarray(x, dtype=np.float64)
        y = np.asarray(y, dtype=np.float64)
        result = np.zeros(x.shape, dtype=bool)
        for exterior, holes in self.polygons:
            inside = _points_in_ring(x, y, exterior)
            for hole in holes:
                inside &= ~_points_in_ring(x, y, hole)
            result |= inside
        return result

    def to_crs(self, target_crs, cache) -> "Aoi":
        if self.crs_wkt is None:
            return self
        src = CRS.from_wkt(self.crs_wkt)
        if src == target_crs:
            return self
        tr = cache.get(src, target_crs)

        def conv(ring):
            tx, ty = tr.transform(ring[:, 0], ring[:, 1])
            return np.column_stack([tx, ty])

        return Aoi([(conv(e), [conv(h) for h in hs]) for e, hs in self.polygons], target_crs.to_wkt(), self.source)


def _geojson_polygons(geom) -> List[Tuple[np.ndarray, List[np.ndarray]]]:
    kind = geom.get("type") if geom else None
    if kind == "Polygon":
        rings = [np.asarray(r, dtype=np.float64)[:, :2] for r in geom["coordinates"]]
        return [(rings[0], rings[1:])] if rings else []
    if kind == "MultiPolygon":
        out = []
        for poly in geom["coordinates"]:
            rings = [np.asarray(r, dtype=np.float64)[:, :2] for r in poly]
            if rings:
                out.append((rings[0], rings[1:]))
        return out
    if kind == "GeometryCollection":
        return [p for g in geom.get("geometries", []) for p in _geojson_polygons(g)]
    return []


def read_aoi(path: str) -> Aoi:
    """Polygons of an AOI file: GeoJSON read directly, other vector formats through OGR."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: AOI file not found")
    polygons: List[Tuple[np.ndarray, List[np.ndarray]]] = []
    crs_wkt = None
    if path.lower().endswith((".geojson", ".json")):
        try:
            with open(path, encoding="utf-8-sig") as fh:
                doc = json.load(fh)
        except (OSError, ValueError) as exc:
            raise InputError(f"{path}: AOI is not valid GeoJSON ({exc})") from None
        feats = doc.get("features") if doc.get("type") == "FeatureCollection" else [doc]
        for f in feats or []:
            polygons.extend(_geojson_polygons(f.get("geometry") if f.get("type") == "Feature" else f))
        crs_wkt = CRS.from_epsg(4326).to_wkt()
        name = ((doc.get("crs") or {}).get("properties") or {}).get("name")
        if name:
            crs_wkt = parse_crs(name, f"{path}: AOI CRS").to_wkt()
    else:
        try:  # GDAL's Python bindings are optional outside QGIS (not an engine dependency): only non-GeoJSON AOIs need them
            from osgeo import ogr
        except ImportError:
            raise InputError(f"{path}: only GeoJSON AOIs can be read without GDAL's Python bindings") from None
        ds = ogr.Open(path)
        if ds is None:
            raise InputError(f"{path}: AOI is not a readable vector file")
        layer = ds.GetLayer(0)
        srs = layer.GetSpatialRef()
        crs_wkt = srs.ExportToWkt() if srs is not None else None
        for feat in layer:
            geom = feat.GetGeometryRef()
            if geom is not None:
                polygons.extend(_geojson_polygons(json.loads(geom.ExportToJson())))
    if not polygons:
        raise InputError(f"{path}: AOI holds no polygon")
    return Aoi(polygons, crs_wkt, path)


def apply_gate(records: Sequence[Detection], georef=None, aoi: Optional[Aoi] = None, min_threshold: float = 0.75) -> None:
    """Set ``status``, ``reason`` and ``reasons`` of records of one raster, in place."""
    if not records:
        return
    geo_ok = None
    aoi_ok = None
    if georef is not None:
        lon = np.array([r.geographic[0] for r in records])
        lat = np.array([r.geographic[1] for r in records])
        geo_ok = georef.in_area_of_use(lon, lat)
        if aoi is not None:
            px = np.array([r.projected[0] for r in records])
            py = np.array([r.projected[1] for r in records])
            aoi_ok = aoi.contains(px, py)
    for i, r in enumerate(records):
        reasons = []
        if georef is None:
            reasons.append("no_georeference")
        if r.valid_fraction is not None and r.valid_fraction < MIN_VALID_FRACTION:
            reasons.append("nodata")
        if geo_ok is not None and not geo_ok[i]:
            reasons.append("out_of_crs_area")
        if aoi_ok is not None and not aoi_ok[i]:
            reasons.append("outside_aoi")
        if weak(r.score, r.sigma_px, r.symmetry, r.edge_score, min_threshold, r.shadow_edge, r.extent_score,
                r.continuation_score, r.footprint_px, coded=r.marker_id is not None, worn=r.worn_share is not None):
            reasons.append("low_confidence")
        if r.ambiguous:
            reasons.append("ambiguous")
        assert all(code in REASONS for code in reasons)
        r.reasons = reasons
        r.reason = reasons[0] if reasons else None
        r.status = REVIEW if reasons else VALIDATED
