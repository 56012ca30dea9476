"""Accuracy report of an association: statistics, a per-point table, HTML with PNG figures.

:func:`accuracy_stats` computes, from the horizontal residuals (detection minus survey, in the
target CRS): RMSE x, y and radial, mean and max radial error, the mean offset (bias), and the
NSSDA horizontal accuracy at 95 % confidence, 1.7308 x RMSE_r (FGDC-STD-007.3-1998). That
factor assumes RMSE_x and RMSE_y are about equal; ``nssda_assumption_holds`` says whether
RMSE_min / RMSE_max >= 0.6, the standard's own test, and ``notes`` say when it fails or when
fewer than 20 points were used (the standard's minimum). There is no vertical accuracy: no
detection measures a target's height (an orthophoto has none; a raw frame's ground position is
taken at the surveyed height), and a vertical statistic from nothing would be a stub.

Which matches count: every match with a horizontal residual whose identity is not in doubt
(:data:`DOUBTFUL_IDENTITY`). Matches that exceed the residual budget *do* count, so the report
shows the accuracy of the control as found, not of the part that passed. The per-point table
lists every match, with ``used`` saying whether it counted, and the surveyed points found
nowhere. Unknown values are None (null in JSON, "null" in the HTML), never 0.

:func:`write_report` writes ``path`` (HTML) with its PNGs beside it, all atomically: one chip
per match (a small window of its raster, enlarged, a crosshair on the detected centre and a
circle on the surveyed point) and a plot of the residual vectors, drawn with OpenCV.
"""

import html
import math
import os
import re
from typing import Dict, List, Optional, Sequence

import numpy as np
from pyproj import CRS
from rasterio.transform import Affine

from .atomic import atomic_open
from .errors import GcpError, OutputError
from .georef import TransformerCache, parse_crs
from .io import Tile, raster_info, read_tile
from .opencv import cv2

NSSDA_HORIZONTAL_95 = 1.7308
NSSDA_MIN_RATIO = 0.6
NSSDA_MIN_POINTS = 20
# A match with one of these reasons has an uncertain identity: its residual says nothing about accuracy.
DOUBTFUL_IDENTITY = frozenset(("ambiguous_match", "code_far_from_survey", "duplicate"))


def used_in_statistics(m) -> bool:
    return m.residual_m is not None and not (set(m.detection.reasons) & DOUBTFUL_IDENTITY)


def _rms(values: np.ndarray) -> float:
    return float(np.sqrt(np.mean(values ** 2)))


def accuracy_stats(matches: Sequence) -> Dict[str, object]:
    """Accuracy statistics of ``matches`` (``associate.Match``) that :func:`used_in_statistics`."""
    used = [m for m in matches if used_in_statistics(m)]
    stats: Dict[str, object] = {
        "points": len(used), "rmse_x_m": None, "rmse_y_m": None, "rmse_r_m": None, "mean_error_m": None,
        "max_error_m": None, "mean_dx_m": None, "mean_dy_m": None, "nssda_horizontal_95_m": None,
        "nssda_rmse_ratio": None, "nssda_assumption_holds": None, "notes": [],
    }
    notes: List[str] = stats["notes"]  # type: ignore[assignment]
    if not used:
        notes.append("no match with a known residual: accuracy is unknown")
        return stats
    dx = np.array([m.dx_m for m in used], dtype=np.float64)
    dy = np.array([m.dy_m for m in used], dtype=np.float64)
    r = np.hypot(dx, dy)
    rx, ry = _rms(dx), _rms(dy)
    rr = math.sqrt(rx * rx + ry * ry)
    ratio = (min(rx, ry) / max(rx, ry)) if max(rx, ry) > 0 else None
    stats.update(
        rmse_x_m=rx, rmse_y_m=ry, rmse_r_m=rr, mean_error_m=float(r.mean()), max_error_m=float(r.max()),
        mean_dx_m=float(dx.mean()), mean_dy_m=float(dy.mean()), nssda_horizontal_95_m=NSSDA_HORIZONTAL_95 * rr,
        nssda_rmse_ratio=ratio, nssda_assumption_holds=(ratio >= NSSDA_MIN_RATIO) if ratio is not None else None,
    )
    if ratio is not None and ratio < NSSDA_MIN_RATIO:
        notes.append(
            f"RMSE_min/RMSE_max = {ratio:.2f} < {NSSDA_MIN_RATIO}: the NSSDA factor 1.7308 assumes similar x and y "
            f"errors; with errors this unequal the standard's approximation does not hold"
        )
    if len(used) < NSSDA_MIN_POINTS:
        notes.append(f"{len(used)} points; the NSSDA asks for at least {NSSDA_MIN_POINTS} check points")
    notes.append("horizontal accuracy only: no detection measures a target's height")
    return stats


def build_report(association, title: str = "GCP accuracy report") -> dict:
    """The report as a JSON-ready dict: statistics, one row per match, the missing points."""
    rows = []
    for m in association.matches:
        d = m.detection
        rows.append({
            "name": m.point.name, "file": d.file, "pixel_x": float(d.pixel[0]), "pixel_y": float(d.pixel[1]),
            "survey_x": m.point.x, "survey_y": m.point.y, "survey_z": m.point.z,
            "detected_x": d.projected[0] if d.projected is not None else None,
            "detected_y": d.projected[1] if d.projected is not None else None,
            "dx_m": m.dx_m, "dy_m": m.dy_m, "residual_m": m.residual_m,
            "by_code": m.by_code, "status": d.status, "reason": d.reason, "used": used_in_statistics(m),
        })
    return {
        "title": title,
        "crs": association.crs,
        "height_kind": association.height_kind,
        "parameters": dict(association.parameters),
        "stats": accuracy_stats(association.matches),
        "points": rows,
        "missing": [{"name": p.name, "x": p.x, "y": p.y, "z": p.z} for p in association.missing],
    }


# ----------------------------------------------------------------------------------- figures

_RED, _GREEN, _BLUE, _GREY, _BLACK = (0, 0, 255), (0, 210, 0), (200, 120, 30), (150, 150, 150), (0, 0, 0)
_SHIFT = 4  # OpenCV sub-pixel drawing: coordinates in 1/16 px


def _pt(x: float, y: float):
    """Continuous image coordinates (corner origin) to OpenCV's fixed-point drawing coordinates."""
    return int(round((x - 0.5) * (1 << _SHIFT))), int(round((y - 0.5) * (1 << _SHIFT)))


def _stretch(grey: np.ndarray, valid: np.ndarray) -> np.ndarray:
    values = grey[valid]
    if values.size == 0:
        return np.zeros(grey.shape, dtype=np.uint8)
    lo, hi = np.percentile(values, (1, 99))
    if hi <= lo:
        hi = lo + 1.0
    out = np.clip((grey - lo) * (255.0 / (hi - lo)), 0, 255).astype(np.uint8)
    out[~valid] = 0
    return out


def render_chip(match, size_px: int = 48, zoom: int = 4, cache=None) -> Optional[np.ndarray]:
    """A BGR chip of ``size_px`` raster pixels around the detection, enlarged ``zoom`` times.

    Circle (green) on the surveyed point when the raster is georeferenced, and on top a
    crosshair (red) on the detected centre. Only that window is read. None when the raster cannot be read.
    """
    d = match.detection
    try:
        info = raster_info(d.file)
    except GcpError:
        return None
    half = size_px // 2
    col0, row0 = int(math.floor(d.pixel[0])) - half, int(math.floor(d.pixel[1])) - half
    c0, r0 = max(0, col0), max(0, row0)
    c1, r1 = min(info.width, col0 + size_px), min(info.height, row0 + size_px)
    grey = np.zeros((size_px, size_px), dtype=np.float32)
    valid = np.zeros((size_px, size_px), dtype=bool)
    if c1 > c0 and r1 > r0:
        g, v = read_tile(d.file, Tile(0, c0, r0, c1 - c0, r1 - r0))
        grey[r0 - row0:r1 - row0, c0 - col0:c1 - col0] = g
        valid[r0 - row0:r1 - row0, c0 - col0:c1 - col0] = v
    img = cv2.cvtColor(_stretch(grey, valid), cv2.COLOR_GRAY2BGR)
    img = cv2.resize(img, (size_px * zoom, size_px * zoom), interpolation=cv2.INTER_NEAREST)
    # Continuous raster pixel (x, y) is chip pixel ((x - col0) * zoom, (y - row0) * zoom).
    cx, cy = (d.pixel[0] - col0) * zoom, (d.pixel[1] - row0) * zoom
    surveyed = _survey_pixel(match, info, cache)
    if surveyed is not None:
        sx, sy = (surveyed[0] - col0) * zoom, (surveyed[1] - row0) * zoom
        cv2.circle(img, _pt(sx, sy), int(round(zoom * 2.5 * (1 << _SHIFT))), _GREEN, 2, cv2.LINE_AA, _SHIFT)
    arm, gap = max(8, zoom * 8), max(2, zoom)  # the gap leaves the centre itself visible
    for sign in (-1, 1):
        for (ax, ay), (bx, by) in (((cx + sign * gap, cy), (cx + sign * arm, cy)), ((cx, cy + sign * gap), (cx, cy + sign * arm))):
            cv2.line(img, _pt(ax, ay), _pt(bx, by), _RED, 2, cv2.LINE_AA, _SHIFT)
    return img


def _survey_pixel(match, info, cache):
    """The surveyed point in the raster's pixel coordinates, or None without georeference."""
    if not info.georeferenced or match.detection.projected is None or match.detection.target_crs is None:
        return None
    target = parse_crs(match.detection.target_crs, "target CRS")
    source = CRS.from_wkt(info.crs_wkt)
    tr = (cache or TransformerCache()).get(target, source)
    return ~Affine(*info.transform) * tr.transform(match.point.x, match.point.y)


def render_residual_plot(matches: Sequence, size: int = 640) -> np.ndarray:
    """A BGR plot of the residual vectors (survey -> detection) at the points' map positions.

    Vectors are exaggerated so that the longest is a tenth of the plot; the factor is printed.
    """
    img = np.full((size, size, 3), 255, dtype=np.uint8)
    used = [m for m in matches if m.residual_m is not None]
    margin = 60
    if not used:
        cv2.putText(img, "no residuals", (margin, size // 2), cv2.FONT_HERSHEY_SIMPLEX, 0.7, _BLACK, 1, cv2.LINE_AA)
        return img
    xy = np.array([(m.point.x, m.point.y) for m in used], dtype=np.float64)
    lo, hi = xy.min(axis=0), xy.max(axis=0)
    span = float(max(hi[0] - lo[0], hi[1] - lo[1], 1e-9))
    scale = (size - 2 * margin) / span
    centre = (lo + hi) / 2.0

    def to_px(x, y):
        return size / 2.0 + (x - centre[0]) * scale, size / 2.0 - (y - centre[1]) * scale

    longest = max(m.residual_m for m in used)
    factor = (0.1 * (size - 2 * margin) / (longest * scale)) if longest > 0 else 1.0
    for m in used:
        x0, y0 = to_px(m.point.x, m.point.y)
        x1, y1 = to_px(m.point.x + m.dx_m * factor, m.point.y + m.dy_m * factor)
        colour = _BLUE if used_in_statistics(m) else _GREY
        cv2.circle(img, _pt(x0, y0), 3 << _SHIFT, _BLACK, -1, cv2.LINE_AA, _SHIFT)
        if m.residual_m > 0:
            cv2.arrowedLine(img, _pt(x0, y0), _pt(x1, y1), colour, 2, cv2.LINE_AA, _SHIFT, 0.2)
        cv2.putText(img, m.point.name[:16], (int(x0) + 5, int(y0) - 5), cv2.FONT_HERSHEY_SIMPLEX, 0.4, _BLACK, 1,
                    cv2.LINE_AA)
    cv2.putText(img, f"residual vectors x{factor:.4g}; longest {longest:.4f} m", (10, size - 15),
                cv2.FONT_HERSHEY_SIMPLEX, 0.5, _BLACK, 1, cv2.LINE_AA)
    return img


def _write_png(path: str, img: np.ndarray) -> None:
    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise OutputError(f"{path}: the figure could not be encoded as PNG")
    with atomic_open(path, "wb") as fh:
        fh.write(buf.tobytes())


# -------------------------------------------------------------------------------------- HTML

def _cell(value, digits: int = 4) -> str:
    if value is None:
        return "<td class=\"null\">null</td>"
    if isinstance(value, bool):
        return f"<td>{'yes' if value else 'no'}</td>"
    if isinstance(value, float):
        return f"<td class=\"num\">{value:.{digits}f}</td>"
    if isinstance(value, int):
        return f"<td class=\"num\">{value}</td>"
    return f"<td>{html.escape(str(value))}</td>"


_STAT_LABELS = (
    ("points", "points used"), ("rmse_x_m", "RMSE x (m)"), ("rmse_y_m", "RMSE y (m)"), ("rmse_r_m", "RMSE radial (m)"),
    ("mean_error_m", "mean error (m)"), ("max_error_m", "max error (m)"), ("mean_dx_m", "mean dx (m)"),
    ("mean_dy_m", "mean dy (m)"), ("nssda_horizontal_95_m", "NSSDA horizontal 95 % (m) = 1.7308 x RMSE_r"),
    ("nssda_rmse_ratio", "RMSE_min / RMSE_max"),
)
_POINT_COLUMNS = (
    ("name", "GCP"), ("file", "image"), ("pixel_x", "pixel x"), ("pixel_y", "pixel y"), ("survey_x", "survey x"),
    ("survey_y", "survey y"), ("survey_z", "survey z"), ("dx_m", "dx (m)"), ("dy_m", "dy (m)"),
    ("residual_m", "residual (m)"), ("status", "status"), ("reason", "reason"), ("used", "used"),
)


def render_html(report: dict, chips: Dict[int, str], plot: Optional[str]) -> str:
    """The HTML page of ``report`` (:func:`build_report`); ``chips`` maps row index -> PNG file name."""
    e = html.escape
    s = report["stats"]
    out = [
        "<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">", f"<title>{e(report['title'])}</title>",
        "<style>body{font-family:sans-serif;margin:1.5em}table{border-collapse:collapse}"
        "td,th{border:1px solid #bbb;padding:2px 6px}td.num{text-align:right}td.null{color:#999}"
        "figure{display:inline-block;margin:4px;text-align:center;font-size:small}</style></head><body>",
        f"<h1>{e(report['title'])}</h1>",
        f"<p>CRS {e(str(report['crs']))}; heights {e(str(report['height_kind'] or 'not declared'))}; "
        + "; ".join(f"{e(k)} {v:g}" for k, v in report["parameters"].items()) + "</p>",
        "<h2>Statistics</h2>", "<table>",
    ]
    for key, label in _STAT_LABELS:
        out.append(f"<tr><th>{e(label)}</th>{_cell(s[key])}</tr>")
    out.append("</table>")
    if s["notes"]:
        out.append("<ul>" + "".join(f"<li>{e(n)}</li>" for n in s["notes"]) + "</ul>")
    if plot:
        out.append(f"<h2>Residual vectors</h2><p><img src=\"{e(plot)}\" alt=\"residual vectors\"></p>")
    out.append("<h2>Points</h2><table><tr>" + "".join(f"<th>{e(h)}</th>" for _, h in _POINT_COLUMNS) + "</tr>")
    for row in report["points"]:
        out.append("<tr>" + "".join(_cell(row[k], 3 if k.startswith("pixel") else 4) for k, _ in _POINT_COLUMNS) + "</tr>")
    out.append("</table>")
    if report["missing"]:
        out.append("<h2>Surveyed points not found</h2><table><tr><th>GCP</th><th>x</th><th>y</th><th>z</th></tr>")
        for p in report["missing"]:
            out.append(f"<tr>{_cell(p['name'])}{_cell(p['x'])}{_cell(p['y'])}{_cell(p['z'])}</tr>")
        out.append("</table>")
    if chips:
        out.append("<h2>Image chips</h2><p>red cross: detected centre; green circle: surveyed point</p>")
        for i, name in chips.items():
            row = report["points"][i]
            out.append(f"<figure><img src=\"{e(name)}\" alt=\"{e(row['name'])}\"><figcaption>{e(row['name'])} "
                       f"in {e(os.path.basename(row['file']))}</figcaption></figure>")
    out.append("</body></html>")
    return "\n".join(out) + "\n"


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9._-]+", "_", name)[:40] or "gcp"


def write_report(path: str, association, title: str = "GCP accuracy report", chip_size_px: int = 48,
                 chip_zoom: int = 4, cache=None) -> dict:
    """Write the HTML report ``path`` with its PNGs beside it; returns the report dict.

    The PNGs are ``<stem>_residuals.png`` and ``<stem>_chip_<n>_<gcp>.png``; the dict's
    ``files`` lists every file written (HTML first) for the audit's export entries.
    """
    folder = os.path.dirname(os.path.abspath(path))
    if not os.path.isdir(folder):
        raise OutputError(f"{path}: output folder {folder} does not exist")
    stem = os.path.splitext(os.path.basename(path))[0]
    report = build_report(association, title)
    files = [path]
    plot = None
    if association.matches:
        plot = f"{stem}_residuals.png"
        _write_png(os.path.join(folder, plot), render_residual_plot(association.matches))
        files.append(os.path.join(folder, plot))
    chips: Dict[int, str] = {}
    for i, m in enumerate(association.matches):
        img = render_chip(m, chip_size_px, chip_zoom, cache)
        if img is None:
            continue
        name = f"{stem}_chip_{i + 1:03d}_{_safe(m.point.name)}.png"
        _write_png(os.path.join(folder, name), img)
        chips[i] = name
        files.append(os.path.join(folder, name))
    with atomic_open(path, "w") as fh:
        fh.write(render_html(report, chips, plot))
    report["files"] = files
    return report
