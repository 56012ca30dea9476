"""Coded targets: ArUco dictionaries and AprilTag 36h11 through ``cv2.aruco``.

The marker ID becomes the GCP name through a pattern (default ``GCP{id}``) or a mapping file.
cv2 finds and decodes the markers; their corners are then refined from the four outer border
lines (black border against the white quiet zone, fitted on the grey image, see
:func:`coded_edges.refine_edges`) and the centre is the intersection of the diagonals (under a
perspective view that is the image of the square's centre, unlike the mean of the corners). A marker whose
border cannot be fitted keeps cv2's sub-pixel corners. Works with OpenCV 4.6
(``cv2.aruco.detectMarkers``) and 4.7+ (``cv2.aruco.ArucoDetector``).
"""

import csv
import logging
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import numpy as np

from .coded_edges import EdgeFitFailed, diagonal_centre, refine_edges, side_length
from .errors import InputError, TemplateError
from .opencv import cv2

log = logging.getLogger("gcp_plugin")

CODED_TYPES = {
    "aruco_4x4_50": "DICT_4X4_50",
    "aruco_4x4_100": "DICT_4X4_100",
    "aruco_5x5_100": "DICT_5X5_100",
    "aruco_6x6_250": "DICT_6X6_250",
    "aruco_original": "DICT_ARUCO_ORIGINAL",
    "apriltag_36h11": "DICT_APRILTAG_36h11",
}


@dataclass
class Marker:
    marker_id: int
    corners: np.ndarray  # (4, 2) continuous pixel coordinates, clockwise from the top-left module
    x: float
    y: float
    sigma_px: Optional[float]
    side_px: float
    edge_sides: int = 0  # sides refined from the border's edge profiles (4: all); 0: cv2's sub-pixel corners kept

    @property
    def edge_fit(self) -> bool:
        """Refined from the border lines (some of its sides at least); False: cv2's corners as they were."""
        return self.edge_sides > 0


def _aruco():
    if not hasattr(cv2, "aruco"):
        raise TemplateError("coded targets need OpenCV with the aruco module (opencv-contrib, or OpenCV 4.7+)")
    return cv2.aruco


def dictionary(kind: str):
    aruco = _aruco()
    try:
        code = getattr(aruco, CODED_TYPES[kind])
    except KeyError:
        raise TemplateError(f"unknown coded target type '{kind}'; choose one of {', '.join(CODED_TYPES)}") from None
    if hasattr(aruco, "getPredefinedDictionary"):
        return aruco.getPredefinedDictionary(code)
    return aruco.Dictionary_get(code)


def _detector(kind: str, refine_window: int):
    aruco = _aruco()
    dct = dictionary(kind)
    if hasattr(aruco, "DetectorParameters_create"):  # OpenCV 4.6
        params = aruco.DetectorParameters_create()
    else:
        params = aruco.DetectorParameters()
    params.cornerRefinementMethod = aruco.CORNER_REFINE_SUBPIX
    params.cornerRefinementWinSize = refine_window
    if hasattr(aruco, "ArucoDetector"):
        det = aruco.ArucoDetector(dct, params)
        return lambda img: det.detectMarkers(img)
    return lambda img: aruco.detectMarkers(img, dct, parameters=params)



MIN_SIGMA_PX = 0.005  # sigma_px of an edge fit is never reported below this (the renders' own truth is no better)
FALLBACK_SIGMA_PX = 0.35  # nor that of cv2's corners below this (their centres' RMS error in benchmarks/coded.py: 0.31 px)
_BITS: Dict[Tuple[str, int], np.ndarray] = {}


def marker_bits(kind: str, marker_id: int) -> np.ndarray:
    """(n, n) booleans, True where the marker is white, its black border included (n = markerSize + 2)."""
    key = (kind, int(marker_id))
    if key not in _BITS:
        aruco = _aruco()
        dct = dictionary(kind)
        n = dct.markerSize + 2
        draw = aruco.generateImageMarker if hasattr(aruco, "generateImageMarker") else aruco.drawMarker
        _BITS[key] = draw(dct, int(marker_id), n) > 127
    return _BITS[key]


def _to_uint8(grey: np.ndarray) -> np.ndarray:
    lo, hi = np.percentile(grey, (0.5, 99.5)) if grey.size else (0.0, 1.0)
    scale = 255.0 / (hi - lo) if hi > lo else 1.0
    return np.clip((grey - lo) * scale, 0, 255).astype(np.uint8)


def _detect(img: np.ndarray, kind: str, window: int) -> List[Tuple[int, np.ndarray]]:
    """(id, corners) of every marker cv2 finds, corners (4, 2) continuous, refined with ``window``."""
    corners, ids, _ = _detector(kind, window)(img)
    if ids is None:
        return []
    return [(int(i), np.asarray(c, dtype=np.float64).reshape(4, 2) + 0.5) for c, i in zip(corners, ids.ravel())]


def detect_markers(grey: np.ndarray, kind: str, edges: bool = True) -> List[Marker]:
    """Markers of dictionary ``kind`` in a grey image; corners and centre in continuous coordinates.

    cv2 finds and decodes the markers (sub-pixel corners, 7 px window); each is then refined from
    its four border lines (:func:`refine_edges`, on ``grey`` as given) with ``sigma_px`` the
    propagated covariance of the centre and ``edge_sides`` the sides fitted from their profiles
    (a side without enough good ones, say a shadow edge along it, stays near cv2's within
    ``CV2_SIDE_PX``, and the sigma says so). When the fit fails (``edges`` False, a marker whose
    quiet zone leaves the image, too small, no side that fits) the marker keeps cv2's corners as
    before: ``edge_sides`` 0 (``edge_fit`` False) and ``sigma_px`` the change of the centre
    between cv2 corners refined with a 3 px and a 7 px window (``None`` if the 3 px pass lost
    it), never below ``FALLBACK_SIGMA_PX``. The same ID twice in one image is two markers.
    """
    img = _to_uint8(grey)
    markers, fallback = [], []
    for marker_id, quad in _detect(img, kind, 7):
        if edges:
            try:
                fit = refine_edges(grey, quad, marker_bits(kind, marker_id))
            except EdgeFitFailed as exc:
                log.debug("marker %d at (%.1f, %.1f): cv2's corners kept, %s", marker_id, *diagonal_centre(quad), exc)
            else:
                markers.append(Marker(marker_id, fit.corners, fit.x, fit.y, max(fit.sigma_px, MIN_SIGMA_PX),
                                      side_length(fit.corners), fit.sides))
                continue
        fallback.append((marker_id, quad))
    if fallback:
        small = _detect(img, kind, 3)  # the second opinion that measures the spread of cv2's corners
        for marker_id, quad in fallback:
            x, y = diagonal_centre(quad)
            side = side_length(quad)
            twin = [q for i, q in small if i == marker_id and np.hypot(*(q.mean(axis=0) - quad.mean(axis=0))) < 0.5 * side]
            sigma = None
            if twin:
                x0, y0 = diagonal_centre(twin[0])
                sigma = max(FALLBACK_SIGMA_PX, float(np.hypot(x - x0, y - y0)) / np.sqrt(2.0))
            markers.append(Marker(marker_id, quad, x, y, sigma, side, 0))
    markers.sort(key=lambda m: (m.marker_id, m.y, m.x))
    return markers


def read_id_mapping(path: str) -> Dict[int, str]:
    """A CSV of marker id and GCP name (header optional; delimiter comma, semicolon or tab)."""
    try:
        with open(path, newline="", encoding="utf-8-sig") as fh:
            text = fh.read()
    except OSError as exc:
        raise InputError(f"{path}: marker id mapping cannot be read ({exc.strerror})") from None
    try:
        dialect = csv.Sniffer().sniff(text[:2048], delimiters=",;\t")
    except csv.Error:
        dialect = csv.excel
    mapping: Dict[int, str] = {}
    for n, row in enumerate(csv.reader(text.splitlines(), dialect), start=1):
        if not row or not "".join(row).strip():
            continue
        if len(row) < 2:
            raise InputError(f"{path}: row {n} needs a marker id and a GCP name")
        try:
            marker_id = int(row[0].strip())
        except ValueError:
            if n == 1:
                continue  # a header
            raise InputError(f"{path}: row {n}: marker id '{row[0]}' is not a whole number") from None
        if marker_id in mapping:
            raise InputError(f"{path}: row {n}: marker id {marker_id} is listed twice")
        mapping[marker_id] = row[1].strip()
    return mapping


def gcp_name(marker_id: int, pattern: str = "GCP{id}", mapping: Optional[Dict[int, str]] = None) -> str:
    if mapping is not None:
        return mapping.get(marker_id) or pattern.format(id=marker_id)
    return pattern.format(id=marker_id)


def render_marker(kind: str, marker_id: int, side_px: int, border_modules: int = 1) -> np.ndarray:
    """The marker image (0/255) with a white quiet zone of ``border_modules`` modules."""
    aruco = _aruco()
    dct = dictionary(kind)
    draw = aruco.generateImageMarker if hasattr(aruco, "generateImageMarker") else aruco.drawMarker
    img = draw(dct, int(marker_id), int(side_px))
    bits = dct.markerSize + 2
    pad = int(round(border_modules * side_px / bits))
    return np.pad(img, pad, constant_values=255)


def fit_score(grey: np.ndarray, marker: Marker, kind: str) -> float:
    """NCC between the image and the ideal marker warped onto the detected corners (0..1)."""
    dct = dictionary(kind)
    bits = dct.markerSize + 2
    side = max(8 * bits, int(round(marker.side_px)))
    draw = _aruco().generateImageMarker if hasattr(_aruco(), "generateImageMarker") else _aruco().drawMarker
    ideal = draw(dct, int(marker.marker_id), side).astype(np.float32)
    src = np.array([[0, 0], [side, 0], [side, side], [0, side]], dtype=np.float32)
    hom = cv2.getPerspectiveTransform(src, (marker.corners - 0.5).astype(np.float32))  # to index coordinates
    h, w = grey.shape
    warped = cv2.warpPerspective(ideal, hom, (w, h), flags=cv2.INTER_LINEAR, borderValue=-1.0)
    inside = cv2.warpPerspective(np.ones_like(ideal), hom, (w, h), flags=cv2.INTER_NEAREST) > 0.5
    if inside.sum() < 16:
        return 0.0
    a = grey[inside].astype(np.float64)
    b = warped[inside].astype(np.float64)
    a, b = a - a.mean(), b - b.mean()
    den = float(np.sqrt((a * a).sum() * (b * b).sum()))
    return max(0.0, float((a * b).sum()) / den) if den > 0 else 0.0
