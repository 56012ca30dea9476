"""Coded targets: ArUco dictionaries and AprilTag 36h11 through ``cv2.aruco``.

The marker ID becomes the GCP name through a pattern (default ``GCP{id}``) or a mapping file.
The centre is the intersection of the diagonals of the four sub-pixel corners (under a
perspective view that is the image of the square's centre, unlike the mean of the corners).
Works with OpenCV 4.6 (``cv2.aruco.detectMarkers``) and 4.7+ (``cv2.aruco.ArucoDetector``).
"""

import csv
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import numpy as np

from .errors import InputError, TemplateError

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


def _aruco():
    import cv2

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


def diagonal_centre(corners: np.ndarray) -> Tuple[float, float]:
    """Intersection of the diagonals 0-2 and 1-3 of a quadrilateral."""
    p0, p1, p2, p3 = (np.asarray(c, dtype=np.float64) for c in corners)
    d1, d2 = p2 - p0, p3 - p1
    den = d1[0] * d2[1] - d1[1] * d2[0]
    if abs(den) < 1e-12:
        c = np.mean(corners, axis=0)
        return float(c[0]), float(c[1])
    t = ((p1[0] - p0[0]) * d2[1] - (p1[1] - p0[1]) * d2[0]) / den
    c = p0 + t * d1
    return float(c[0]), float(c[1])


def _to_uint8(grey: np.ndarray) -> np.ndarray:
    lo, hi = np.percentile(grey, (0.5, 99.5)) if grey.size else (0.0, 1.0)
    scale = 255.0 / (hi - lo) if hi > lo else 1.0
    return np.clip((grey - lo) * scale, 0, 255).astype(np.uint8)


def detect_markers(grey: np.ndarray, kind: str) -> List[Marker]:
    """Markers of dictionary ``kind`` in a grey image; corners and centre in continuous coordinates.

    Corners are refined twice, with a small and a larger window; ``sigma_px`` is the RMS change of
    the centre between the two, a measured (if rough) spread of the sub-pixel estimate.
    """
    img = _to_uint8(grey)
    groups: List[Tuple[int, List[np.ndarray]]] = []  # one per physical marker: (id, estimates)
    for window in (3, 7):
        corners, ids, _ = _detector(kind, window)(img)
        if ids is None:
            continue
        for c, i in zip(corners, ids.ravel()):
            quad = np.asarray(c, dtype=np.float64).reshape(4, 2) + 0.5
            centre = quad.mean(axis=0)
            side = float(np.mean(np.linalg.norm(quad - np.roll(quad, -1, axis=0), axis=1)))
            # the same ID twice in one image is two markers (a duplicate code); each keeps its own estimates
            same = next((g for g in groups if g[0] == int(i) and
                         np.hypot(*(g[1][0].mean(axis=0) - centre)) < 0.5 * side), None)
            if same is None:
                groups.append((int(i), [quad]))
            else:
                same[1].append(quad)
    markers = []
    for marker_id, estimates in groups:
        corners = estimates[-1]
        x, y = diagonal_centre(corners)
        sigma = None
        if len(estimates) >= 2:
            x0, y0 = diagonal_centre(estimates[0])
            sigma = max(0.01, float(np.hypot(x - x0, y - y0)) / np.sqrt(2.0))
        side = float(np.mean(np.linalg.norm(corners - np.roll(corners, -1, axis=0), axis=1)))
        markers.append(Marker(marker_id, corners, x, y, sigma, side))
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
    import cv2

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
