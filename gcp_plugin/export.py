"""Exports: one writer per format. Each writes atomically and documents its pixel convention.

The export CSV uses the engine's own convention: continuous pixel coordinates, (0, 0) at the
top-left corner of the top-left pixel, x to the right, y down.
"""

import csv
import os
import threading
import warnings
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Callable, Dict, Iterable, Iterator, List, Optional, Sequence

from rasterio.transform import Affine

from .atomic import atomic_open
from .control import is_control
from .errors import InputError, OutputError
from .georef import crs_label, parse_crs
from .io import raster_info
from .records import Detection

CSV_FIELDS = (
    "image_path", "pixel_x", "pixel_y", "projected_x", "projected_y", "target_crs",
    "lon", "lat", "confidence", "scale", "template", "gcp_name", "residual_m",
    "status", "reason",
)

_FORMULA_START = ("=", "+", "-", "@", "\t", "\r")

# Cells the engine formats from numbers: never a formula, so a minus sign stays a minus sign.
NUMERIC_FIELDS = frozenset((
    "pixel_x", "pixel_y", "projected_x", "projected_y", "lon", "lat", "confidence", "scale", "residual_m",
))


def csv_safe(value):
    """Text cells that a spreadsheet would run as a formula are prefixed with a quote; None is empty.

    Line breaks inside a text cell become spaces, so one record is always one line.
    """
    if value is None:
        return ""
    if isinstance(value, str):
        if value.startswith(_FORMULA_START):
            value = "'" + value
        value = value.replace("\r\n", " ").replace("\r", " ").replace("\n", " ")
    return value


def _fmt(value, digits):
    return "" if value is None else f"{value:.{digits}f}"


def csv_row(d: Detection) -> dict:
    proj = d.projected or (None, None)
    geo = d.geographic or (None, None)
    return {
        "image_path": d.file,
        "pixel_x": _fmt(d.pixel[0], 3),
        "pixel_y": _fmt(d.pixel[1], 3),
        "projected_x": _fmt(proj[0], 4),
        "projected_y": _fmt(proj[1], 4),
        "target_crs": d.target_crs,
        "lon": _fmt(geo[0], 9),
        "lat": _fmt(geo[1], 9),
        "confidence": _fmt(d.score, 4),
        "scale": _fmt(d.scale, 4),
        "template": d.template,
        "gcp_name": d.gcp_name,
        "residual_m": _fmt(d.residual_m, 4),
        "status": d.status,
        "reason": d.reason,
    }


def write_csv(records: Iterable[Detection], path: str, fields: Sequence[str] = CSV_FIELDS) -> int:
    """Write ``records`` (in the order given) to ``path``; returns the number of rows."""
    n = 0
    with atomic_open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(fields), lineterminator="\n")
        writer.writeheader()
        for d in records:
            row = csv_row(d)
            writer.writerow({k: row[k] if k in NUMERIC_FIELDS else csv_safe(row[k]) for k in fields})
            n += 1
    return n


# Raw frames (gcp_plugin.frames): one row per observation of a GCP in a frame, engine pixel
# convention on the frame's *stored* pixel grid (the EXIF Orientation tag is reported in its own
# column, never applied). predicted_x/y: where the camera pose put the GCP, before any fit (frames
# without pose: where the fit of the survey puts it); candidates: the names a doubtful one may have.
FRAME_FIELDS = (
    "image_path", "gcp_name", "pixel_x", "pixel_y", "predicted_x", "predicted_y", "offset_px", "confidence",
    "sigma_px", "scale", "angle_deg", "template", "marker_id", "exif_orientation", "survey_x", "survey_y",
    "survey_z", "status", "reason", "reasons", "candidates", "chip",
)
FRAME_NUMERIC = frozenset(("pixel_x", "pixel_y", "predicted_x", "predicted_y", "offset_px", "confidence", "sigma_px",
                           "scale", "angle_deg", "exif_orientation", "survey_x", "survey_y", "survey_z"))
MISSING_FIELDS = ("gcp_name", "image_path", "predicted_x", "predicted_y", "reason")


def frame_row(d: Detection, orientation=None, chip=None) -> dict:
    pred = d.predicted or (None, None)
    offset = None if d.predicted is None else ((d.pixel[0] - pred[0]) ** 2 + (d.pixel[1] - pred[1]) ** 2) ** 0.5
    surveyed = d.surveyed or (None, None, None)
    return {
        "image_path": d.file, "gcp_name": d.gcp_name,
        "pixel_x": _fmt(d.pixel[0], 3), "pixel_y": _fmt(d.pixel[1], 3),
        "predicted_x": _fmt(pred[0], 3), "predicted_y": _fmt(pred[1], 3), "offset_px": _fmt(offset, 3),
        "confidence": _fmt(d.score, 4), "sigma_px": _fmt(d.sigma_px, 4), "scale": _fmt(d.scale, 4),
        "angle_deg": _fmt(d.angle_deg, 2), "template": d.template, "marker_id": d.marker_id,
        "exif_orientation": "" if orientation is None else str(int(orientation)),
        "survey_x": _fmt(surveyed[0], 4), "survey_y": _fmt(surveyed[1], 4), "survey_z": _fmt(surveyed[2], 4),
        "status": d.status, "reason": d.reason, "reasons": ";".join(d.reasons),
        "candidates": ";".join(d.candidates), "chip": chip,
    }


def write_frame_csv(records: Iterable[Detection], path: str, orientations: Optional[Dict[str, Optional[int]]] = None,
                    chips: Optional[Callable[[Detection], Optional[str]]] = None) -> int:
    """Frame observations (or review rows) to ``path`` in the order given; ``chips(record)`` is the
    chip image's path (relative to the CSV's folder), or None. Returns the number of rows."""
    n = 0
    with atomic_open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(FRAME_FIELDS), lineterminator="\n")
        writer.writeheader()
        for d in records:
            row = frame_row(d, (orientations or {}).get(d.file), chips(d) if chips else None)
            writer.writerow({k: row[k] if k in FRAME_NUMERIC else csv_safe(row[k]) for k in FRAME_FIELDS})
            n += 1
    return n


def write_missing_csv(rows: Iterable[dict], path: str) -> int:
    """GCPs predicted inside a frame but not observed there (and GCPs observed in no frame: no image)."""
    n = 0
    with atomic_open(path, "w", newline="") as fh:
        writer = csv.DictWriter(fh, fieldnames=list(MISSING_FIELDS), lineterminator="\n")
        writer.writeheader()
        for r in rows:
            pred = r.get("predicted") or (None, None)
            writer.writerow({"gcp_name": csv_safe(r["gcp_name"]), "image_path": csv_safe(r.get("image_path")),
                             "predicted_x": _fmt(pred[0], 3), "predicted_y": _fmt(pred[1], 3),
                             "reason": csv_safe(r.get("reason"))})
            n += 1
    return n


# ---------------------------------------------------------------------------------------------
# Control exports for photogrammetry software. Each takes the validated control of an
# association (``Association.exportable``: ``associate.Match`` objects) and the CRS the survey
# points are in (``Association.crs``), writes atomically and returns a :class:`Written`.
# Labels and image names are written as they are (no spreadsheet escaping: these files are read
# by photogrammetry software, and a changed label would no longer match the survey).
# ---------------------------------------------------------------------------------------------

ODM_MIN_GCPS = 5  # OpenDroneMap's documentation asks for at least 5 GCPs ...
ODM_MIN_IMAGES_PER_GCP = 3  # ... each marked in at least 3 images


@dataclass
class Written:
    """One export file: its path, the number of data rows, and warnings for the operator."""

    path: str
    rows: int
    warnings: List[str] = field(default_factory=list)


_DRY = threading.local()


@contextmanager
def dry_run() -> Iterator[None]:
    """Inside it (in this thread), the control export writers check their data and build their
    files but write nothing: an export the data cannot fill raises what the real write would."""
    before = getattr(_DRY, "on", False)
    _DRY.on = True
    try:
        yield
    finally:
        _DRY.on = before


def _commit(path: str, text: str) -> None:
    """Write one control export file (atomically), unless in :func:`dry_run`."""
    if getattr(_DRY, "on", False):
        return
    with atomic_open(path, "w", newline="\n") as fh:
        fh.write(text)


def _crs(crs):
    return crs if hasattr(crs, "to_wkt") else parse_crs(crs, "export CRS")


def _control(matches: Sequence, fmt: str) -> List:
    """The matches to export, in the order given; anything that is not control is refused."""
    rows = list(matches)
    for m in rows:
        if not is_control(m.detection.status):
            raise OutputError(
                f"{fmt}: marker {m.point.name} in {m.detection.file} is {m.detection.status} "
                f"({m.detection.reason}); export only validated control (Association.exportable)"
            )
    return rows


def _points(rows: Sequence) -> List:
    """The distinct surveyed points of ``rows``, in first-seen order."""
    seen: Dict[str, object] = {}
    for m in rows:
        seen.setdefault(m.point.name, m.point)
    return list(seen.values())


def _coord(value: float, geographic: bool) -> str:
    return f"{value:.9f}" if geographic else f"{value:.4f}"


def _check_text(value: str, what: str, fmt: str, forbidden: str) -> None:
    bad = [c for c in forbidden if c in value]
    if bad or not value:
        shown = ", ".join(repr(c) for c in bad) or "nothing"
        raise OutputError(f"{fmt}: {what} '{value}' cannot be written ({shown} in it)")


def odm_crs_header(crs) -> str:
    """First line of an ODM gcp_list.txt: 'EPSG:n', or the PROJ string when the CRS has no EPSG
    code or its first axis is not easting (the file's geo_x is always the easting)."""
    c = _crs(crs)
    epsg = c.to_epsg()
    east_first = bool(c.axis_info) and c.axis_info[0].direction.lower() in ("east", "west")
    if epsg and east_first:
        return f"EPSG:{epsg}"
    with warnings.catch_warnings():  # pyproj warns that a PROJ string may lose information; the writer says so
        warnings.simplefilter("ignore", UserWarning)
        proj = c.to_proj4()
    if not proj:
        raise OutputError(f"OpenDroneMap gcp_list: CRS {crs} has neither an EPSG code nor a PROJ string")
    return proj.replace(" +type=crs", "")


def write_odm_gcp_list(path: str, matches: Sequence, crs, image_name=os.path.basename) -> Written:
    """OpenDroneMap ``gcp_list.txt``.

    Line 1 is the CRS (:func:`odm_crs_header`); then one line per image observation::

        geo_x geo_y geo_z im_x im_y image_name gcp_name

    separated by single spaces, geo_x = easting, geo_y = northing, geo_z the surveyed height
    as surveyed. A point without a height is refused (OutputError naming the points): OpenSfM
    would read ``NaN`` as "no altitude", but ODM's own ``GCPFile`` reader replaces ``NaN`` by 0
    before that, which would tie the point to a height of 0 m.

    Pixel convention: OpenSfM turns ``im_x, im_y`` into normalised coordinates with
    ``(p + 0.5 - size/2) / max(w, h)`` (``features.normalized_image_coordinates``), so whole
    numbers are pixel centres: the centre of the top-left pixel is (0, 0). The engine's
    corner-origin coordinates are shifted by -0.5 px on both axes.

    Several observations per GCP (raw frames: one line per frame that sees it) are simply
    several lines with the same geo_x geo_y geo_z and gcp_name, as ODM expects; every line has
    at least the six fields ODM's ``GCPFile`` needs, so none is reported as malformed.

    Image names are ``image_name(Detection.file)`` (default the file name): ODM and OpenSfM
    split lines on whitespace, so a name with a space is refused. Warnings: fewer than
    ODM_MIN_GCPS points, or a point marked in fewer than ODM_MIN_IMAGES_PER_GCP images.
    """
    fmt = "OpenDroneMap gcp_list"
    rows = _control(matches, fmt)
    no_height = [p.name for p in _points(rows) if p.z is None]
    if no_height:
        raise OutputError(f"{fmt}: no surveyed height for {', '.join(no_height)}; OpenDroneMap reads a missing "
                          f"height as 0 m, so give the survey's heights (or export for Metashape)")
    c = _crs(crs)
    header = odm_crs_header(c)
    geographic = bool(c.is_geographic)
    lines = [header]
    images: Dict[str, set] = {}
    for m in rows:
        name = image_name(m.detection.file)
        if any(ch.isspace() for ch in name) or not name:
            raise OutputError(f"{fmt}: image name '{name}' has a space; ODM splits lines on whitespace, rename the image")
        _check_text(m.point.name, "GCP name", fmt, "\t\r\n")
        z = f"{m.point.z:.4f}"
        px, py = m.detection.pixel
        lines.append(" ".join((
            _coord(m.point.x, geographic), _coord(m.point.y, geographic), z,
            f"{px - 0.5:.3f}", f"{py - 0.5:.3f}", name, m.point.name,
        )))
        images.setdefault(m.point.name, set()).add(name)
    warnings = []
    if len(images) < ODM_MIN_GCPS:
        warnings.append(f"{path}: {len(images)} GCPs; OpenDroneMap asks for at least {ODM_MIN_GCPS}")
    for name, seen in images.items():
        if len(seen) < ODM_MIN_IMAGES_PER_GCP:
            warnings.append(
                f"{path}: GCP {name} is marked in {len(seen)} image(s); OpenDroneMap asks for at least {ODM_MIN_IMAGES_PER_GCP}"
            )
    if header.startswith("+"):
        warnings.append(f"{path}: CRS written as a PROJ string ({header}); check its datum in ODM's log")
    _commit(path, "\n".join(lines) + "\n")
    return Written(path, len(rows), warnings)


def _accuracy(value: Optional[float], what: str) -> str:
    if value is None:
        return ""
    if not value > 0:
        raise InputError(f"{what} must be above 0, got {value}")
    return f"{value:.4f}"


def write_metashape_reference(path: str, matches: Sequence, crs, accuracy_xy_m: Optional[float] = None,
                              accuracy_z_m: Optional[float] = None, height_kind: Optional[str] = None) -> Written:
    """Agisoft Metashape marker reference CSV (*Reference pane > Import Reference*).

    Comma-delimited, one line per surveyed point::

        #CRS: EPSG:32633; heights ellipsoidal
        #Label,X,Y,Z,X_accuracy,Y_accuracy,Z_accuracy
        GCP1,500010.5000,4999990.2500,101.5000,0.0200,0.0200,0.0300

    X is the easting (or longitude) and Y the northing (or latitude), Metashape's order for
    every CRS; lines starting with ``#`` are comments, as in Metashape's own reference exports.
    Unknown heights and accuracies are empty cells (Metashape then uses its defaults). The
    first line names the CRS and ``height_kind`` (``Association.height_kind``) when declared.
    In the import dialog choose that CRS and map columns 1-7 as above.
    """
    fmt = "Metashape reference"
    rows = _control(matches, fmt)
    c = _crs(crs)
    geographic = bool(c.is_geographic)
    axy, az = _accuracy(accuracy_xy_m, "accuracy_xy_m"), _accuracy(accuracy_z_m, "accuracy_z_m")
    lines = [f"#CRS: {crs_label(c)}" + (f"; heights {height_kind}" if height_kind else ""),
             "#Label,X,Y,Z,X_accuracy,Y_accuracy,Z_accuracy"]
    points = _points(rows)
    for p in points:
        _check_text(p.name, "marker label", fmt, ",\"\r\n")
        z = "" if p.z is None else f"{p.z:.4f}"
        lines.append(",".join((p.name, _coord(p.x, geographic), _coord(p.y, geographic), z, axy, axy, az)))
    _commit(path, "\n".join(lines) + "\n")
    return Written(path, len(points), [])


def write_metashape_projections(path: str, matches: Sequence, image_name=os.path.basename) -> Written:
    """Marker image projections for Metashape: one line per image observation::

        image,marker,x,y
        DJI_0001.JPG,GCP1,1234.500,567.250

    Pixel convention: Metashape's image coordinates have their origin at the top-left corner
    of the image, x right, y down, the centre of the top-left pixel at (0.5, 0.5) (Metashape
    User Manual, appendix "Camera models": u = w/2 + cx + ...). That is the engine's own
    convention, so x, y are written unchanged. A script places them with
    ``marker.projections[camera] = Metashape.Marker.Projection(Metashape.Vector([x, y]), True)``;
    ``image`` is ``image_name(Detection.file)`` (default the file name) and must match the
    camera label the script looks up.
    """
    fmt = "Metashape marker projections"
    rows = _control(matches, fmt)
    lines = ["image,marker,x,y"]
    for m in rows:
        name = image_name(m.detection.file)
        _check_text(name, "image name", fmt, ",\"\r\n")
        _check_text(m.point.name, "marker label", fmt, ",\"\r\n")
        px, py = m.detection.pixel
        lines.append(f"{name},{m.point.name},{px:.3f},{py:.3f}")
    _commit(path, "\n".join(lines) + "\n")
    return Written(path, len(rows), [])


def axis_order_northing_first(crs) -> bool:
    """True when the CRS's first axis is a northing or latitude (pyproj ``axis_info``), e.g. EPSG:4326."""
    c = _crs(crs)
    return bool(c.axis_info) and c.axis_info[0].direction.lower() in ("north", "south")


def write_pix4d_gcps(path: str, matches: Sequence, crs, accuracy_horizontal_m: Optional[float] = None,
                     accuracy_vertical_m: Optional[float] = None) -> Written:
    """Pix4D GCP file (PIX4Dmapper/PIX4Dmatic *Import GCPs*): comma-separated, no header::

        label,coordinate1,coordinate2,z[,accuracy_horizontal,accuracy_vertical]

    The coordinates follow the axis order of the CRS's definition, as Pix4D requires
    ("the order of coordinates must match the order of axes in the coordinate system
    definition"): easting, northing for EPSG:32633; latitude, longitude for EPSG:4326. Four
    columns without accuracies, six with both. Pix4D needs a height for every point: a
    point without one is refused.
    """
    fmt = "Pix4D GCPs"
    rows = _control(matches, fmt)
    c = _crs(crs)
    geographic = bool(c.is_geographic)
    if (accuracy_horizontal_m is None) != (accuracy_vertical_m is None):
        raise InputError("Pix4D GCPs: give both accuracies (horizontal and vertical) or neither")
    acc = [_accuracy(accuracy_horizontal_m, "accuracy_horizontal_m"), _accuracy(accuracy_vertical_m, "accuracy_vertical_m")]
    north_first = axis_order_northing_first(c)
    points = _points(rows)
    no_height = [p.name for p in points if p.z is None]
    if no_height:
        raise OutputError(f"{fmt}: no surveyed height for {', '.join(no_height)}; Pix4D needs z for every GCP")
    lines = []
    for p in points:
        _check_text(p.name, "GCP label", fmt, ",\"\r\n")
        a, b = (p.y, p.x) if north_first else (p.x, p.y)
        cells = [p.name, _coord(a, geographic), _coord(b, geographic), f"{p.z:.4f}"]
        lines.append(",".join(cells + (acc if accuracy_horizontal_m is not None else [])))
    _commit(path, "".join(line + "\n" for line in lines))
    return Written(path, len(points), [])


def write_pix4d_marks(path: str, matches: Sequence, image_name=os.path.basename) -> Written:
    """Pix4D marks file (*Import Marks*): comma-separated, no header, one line per image observation::

        image_name,gcp_label,x,y,accuracy_px

    Pixel convention: Pix4D's image coordinate system has its origin at the upper left of the
    image, x right, y down (Pix4D support, "How to import and export Tie Points marks");
    coordinates are continuous from the image corner, the engine's convention, so x, y are
    written unchanged. ``accuracy_px`` is the detection's 1-sigma centre uncertainty
    (``sigma_px``), empty when unknown.
    """
    fmt = "Pix4D marks"
    rows = _control(matches, fmt)
    lines = []
    for m in rows:
        name = image_name(m.detection.file)
        _check_text(name, "image name", fmt, ",\"\r\n")
        _check_text(m.point.name, "GCP label", fmt, ",\"\r\n")
        px, py = m.detection.pixel
        sigma = "" if m.detection.sigma_px is None else f"{m.detection.sigma_px:.3f}"
        lines.append(f"{name},{m.point.name},{px:.3f},{py:.3f},{sigma}")
    _commit(path, "".join(line + "\n" for line in lines))
    return Written(path, len(rows), [])


QGIS_POINTS_HEADER = "mapX,mapY,sourceX,sourceY,enable,dX,dY,residual"
AUTO = "auto"


def write_qgis_points(path: str, matches: Sequence, crs, source_affine=AUTO) -> Written:
    """QGIS Georeferencer GCP file (``<raster>.points``) for one raster, as QGIS 3.22 writes it::

        #CRS: <WKT of the map coordinates' CRS>
        mapX,mapY,sourceX,sourceY,enable,dX,dY,residual
        500010.5,4999990.25,500010.48,4999990.27,1,,,

    mapX, mapY are the surveyed point (x = easting) in ``crs``. sourceX, sourceY are the
    detection in the raster's *layer* coordinates, which QGIS stores "in pixels (for
    completely non-referenced images) OR in the source layer CRS" (QgsGcpPoint):

    - a georeferenced raster (an orthophoto): ``source_affine`` x (pixel_x, pixel_y), i.e. the
      detection in the raster's own CRS;
    - a raster without georeference: (pixel_x, -pixel_y): QGIS shows such a raster with its
      top-left corner at (0, 0) and rows downwards as negative y, so sourceY is the negative
      pixel row, continuous from the image corner (the engine's convention, no half-pixel shift).

    ``source_affine`` is the raster's (a, b, c, d, e, f) transform (x = a*px + b*py + c), None
    for pixel space, or AUTO to read it from the raster (``io.raster_info``). ``enable`` is 1
    (only validated control is written); dX, dY and residual are left empty: QGIS reads only
    the first five columns and recomputes the residuals of its own transformation.
    """
    fmt = "QGIS .points"
    rows = _control(matches, fmt)
    files = sorted({m.detection.file for m in rows})
    if len(files) > 1:
        raise OutputError(f"{fmt}: one .points file belongs to one raster; got markers of {', '.join(files)}")
    if source_affine == AUTO:
        source_affine = None
        if files:
            info = raster_info(files[0])
            source_affine = info.transform if info.georeferenced else None
    c = _crs(crs)
    geographic = bool(c.is_geographic)
    if source_affine is not None:
        to_layer = Affine(*source_affine)
    lines = [f"#CRS: {c.to_wkt()}", QGIS_POINTS_HEADER]
    for m in rows:
        px, py = m.detection.pixel
        sx, sy = (px, -py) if source_affine is None else to_layer * (px, py)
        lines.append(",".join((
            _coord(m.point.x, geographic), _coord(m.point.y, geographic), repr(float(sx)), repr(float(sy)), "1", "", "", "",
        )))
    _commit(path, "\n".join(lines) + "\n")
    return Written(path, len(rows), [])
