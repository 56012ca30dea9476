"""The review session: the rows of one layer an operator steps through, and every write to it.

Widget-free (the dock in :mod:`.panel` only shows it), so it is tested without a window. A session
works on one REVIEW, VALIDATED or OBSERVATIONS layer of GCP Detect:

- **rows**: the layer's ``review`` rows (with ``include_validated`` its ``validated`` rows too),
  in the engine's order (file, then y, then x);
- **decisions** are read from the layer every time, never cached: ``accept`` true is *accepted*,
  false *rejected*, null *undecided*; "reviewed" counts the rows with a decision. A validated row
  is control whatever ``accept`` says, so it takes no decision (refused with that message) and is
  not counted; it can be inspected, moved and noted;
- **writes** (accept, note, a moved centre) go into the layer's edit buffer, one undoable edit
  command each; the session starts an edit session when the layer is not in one, and never
  commits it: the operator saves (or discards) the edits;
- **a moved centre**: for an orthophoto layer the point geometry (Export markers turns a moved
  point back into pixels through the raster's geotransform), for a raw-frames layer ``pixel_x``
  and ``pixel_y`` (``detected_x``/``detected_y`` keep the engine's measurement);
- **the chip**: cut from the row's raster or frame on the fly, with the detected centre, the
  prediction (the pose's for a frame, the surveyed point's for an orthophoto) and the current
  centre in the chip's pixel coordinates.

Pixel coordinates are the engine's: continuous, (0, 0) at the top-left corner of the top-left
pixel, x right, y down.
"""

import math
import os
from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np
from qgis.core import (
    QgsCoordinateTransform,
    QgsGeometry,
    QgsPointXY,
    QgsProject,
    QgsRectangle,
    QgsVectorLayer,
)
from qgis.PyQt.QtCore import QObject, pyqtSignal

from ..gcp_plugin.errors import GcpError
from ..gcp_plugin.georef import TransformerCache, build_georef, parse_crs
from ..gcp_plugin.io import Tile, raster_info, read_tile
from ..processing.base import crs_text, tr
from ..processing.features import attribute_value, is_frame_layer
from .reasons import reason_help, reason_title

ACCEPTED, REJECTED, UNDECIDED = "accepted", "rejected", "undecided"
ORTHO_FIELDS = ("file", "pixel_x", "pixel_y", "accept", "note")
FRAME_FIELDS = ("image", "pixel_x", "pixel_y", "detected_x", "detected_y", "accept", "note")
MOVED_PX = 1e-6  # a centre this close to the detection has not been moved


class ReviewError(Exception):
    """A review step that cannot be done, with the one-line message the operator sees."""


def _float(value) -> Optional[float]:
    return None if value is None else float(value)


def _pair(feat, x, y) -> Optional[Tuple[float, float]]:
    a, b = _float(attribute_value(feat, x)), _float(attribute_value(feat, y))
    return None if a is None or b is None else (a, b)


def why_not_reviewable(layer) -> Optional[str]:
    """None when ``layer`` is a GCP Detect marker layer the panel can review, else why not."""
    if not isinstance(layer, QgsVectorLayer) or not layer.isValid():
        return tr("not a vector layer")
    names = set(layer.fields().names())
    kind = FRAME_FIELDS if is_frame_layer(layer) else ORTHO_FIELDS
    missing = [n for n in kind if n not in names]
    if missing:
        return tr("{layer}: not a GCP Detect marker layer (no field {fields})").format(
            layer=layer.name(), fields=", ".join(missing))
    return None


@dataclass
class Chip:
    """A grey chip of the source around a row, stretched for display (uint8, rows x cols), and the
    marks in the source's pixel coordinates; ``x0``/``y0`` is the source position of the chip's
    top-left corner, so source x = x0 + column (continuous)."""

    image: np.ndarray
    x0: float
    y0: float
    path: str
    detected: Optional[Tuple[float, float]]
    predicted: Optional[Tuple[float, float]]
    current: Optional[Tuple[float, float]]

    @property
    def size(self) -> int:
        return int(self.image.shape[1])


@dataclass
class Row:
    """What the panel shows of one row (a snapshot read from the layer)."""

    fid: int
    position: int  # 0-based place in the session
    file: Optional[str]
    gcp_name: Optional[str]
    status: Optional[str]
    reason: Optional[str]
    reason_title: str
    reason_help: str
    score: Optional[float]
    sigma_px: Optional[float]
    residual_m: Optional[float]
    accept: Optional[bool]
    note: Optional[str]
    detected: Optional[Tuple[float, float]]
    current: Optional[Tuple[float, float]]
    predicted: Optional[Tuple[float, float]]
    # the horizontal distance of the (moved) map position to the surveyed point, in the layer's units
    residual_now_m: Optional[float] = None

    @property
    def decision(self) -> str:
        return UNDECIDED if self.accept is None else ACCEPTED if self.accept else REJECTED

    @property
    def moved_px(self) -> Optional[float]:
        if self.detected is None or self.current is None:
            return None
        return math.hypot(self.current[0] - self.detected[0], self.current[1] - self.detected[1])


class ReviewSession(QObject):
    """The review of one layer; ``changed`` is emitted after every step and every write (also edits
    made elsewhere in QGIS, and undo)."""

    changed = pyqtSignal()

    def __init__(self, layer, include_validated: bool = False, parent=None):
        super().__init__(parent)
        problem = why_not_reviewable(layer)
        if problem:
            raise ReviewError(problem)
        self.layer = layer
        self.frames = is_frame_layer(layer)
        self.include_validated = include_validated
        self.index = 0
        self.started_editing = False  # this session opened the layer's edit session
        self.last_action = ""  # the last write, in words, for the panel's status line
        self._georefs = {}  # raster path -> Georef, or the message why it has none
        self._cache = None
        self.fids: List[int] = []
        self.reload()
        for signal in (layer.attributeValueChanged, layer.geometryChanged):
            signal.connect(self._edited)
        for signal in (layer.featureAdded, layer.featureDeleted, layer.editingStopped, layer.afterRollBack):
            signal.connect(self._structure_changed)

    # ------------------------------------------------------------------ rows and stepping

    def _wanted(self, feat) -> bool:
        status = attribute_value(feat, "status")
        if status is None:
            return True  # a layer without a status (an operator's own table): every row
        return status == "review" or (self.include_validated and status == "validated")

    def _sort_key(self, feat):
        path = str(attribute_value(feat, "image" if self.frames else "file") or "")
        x, y = _float(attribute_value(feat, "pixel_x")), _float(attribute_value(feat, "pixel_y"))
        return (path, math.inf if y is None else y, math.inf if x is None else x, feat.id())

    def reload(self) -> None:
        """Read the rows again (after rows were added or deleted); the current row is kept."""
        current = self.fids[self.index] if self.fids else None
        feats = [f for f in self.layer.getFeatures() if self._wanted(f)]
        self.fids = [f.id() for f in sorted(feats, key=self._sort_key)]
        self.index = self.fids.index(current) if current in self.fids else min(self.index, max(len(self.fids) - 1, 0))

    def set_include_validated(self, include: bool) -> None:
        self.include_validated = bool(include)
        self.reload()
        self.changed.emit()

    def __len__(self) -> int:
        return len(self.fids)

    @property
    def fid(self) -> Optional[int]:
        return self.fids[self.index] if self.fids else None

    def feature(self, fid=None):
        fid = self.fid if fid is None else fid
        if fid is None:
            return None
        feat = self.layer.getFeature(fid)
        return feat if feat.isValid() else None

    def go(self, position: int) -> None:
        if self.fids:
            self.index = max(0, min(len(self.fids) - 1, int(position)))
        self.changed.emit()

    def next(self) -> None:
        self.go(self.index + 1)

    def previous(self) -> None:
        self.go(self.index - 1)

    def go_to_fid(self, fid) -> bool:
        if fid in self.fids:
            self.go(self.fids.index(fid))
            return True
        return False

    def is_validated(self, fid=None) -> bool:
        feat = self.feature(fid)
        return feat is not None and attribute_value(feat, "status") == "validated"

    def to_decide(self) -> List[int]:
        """The rows that need the operator's decision: every row but the validated ones."""
        return [fid for fid in self.fids if not self.is_validated(fid)]

    def next_undecided(self) -> bool:
        """Go to the next review row without a decision (wrapping round); False when every one has one."""
        n = len(self.fids)
        for step in range(1, n + 1):
            k = (self.index + step) % n
            if not self.is_validated(self.fids[k]) and self.decision(self.fids[k]) == UNDECIDED:
                self.go(k)
                return True
        return False

    def decision(self, fid=None) -> str:
        feat = self.feature(fid)
        accept = None if feat is None else attribute_value(feat, "accept")
        return UNDECIDED if accept is None else ACCEPTED if bool(accept) else REJECTED

    def counts(self) -> dict:
        """Decisions over the rows to decide (validated rows are control already: not counted)."""
        out = {ACCEPTED: 0, REJECTED: 0, UNDECIDED: 0}
        for fid in self.to_decide():
            out[self.decision(fid)] += 1
        return out

    @property
    def reviewed(self) -> int:
        c = self.counts()
        return c[ACCEPTED] + c[REJECTED]

    def progress_text(self) -> str:
        c = self.counts()
        return tr("{done} of {total} reviewed ({a} accepted, {r} rejected)").format(
            done=c[ACCEPTED] + c[REJECTED], total=sum(c.values()), a=c[ACCEPTED], r=c[REJECTED])

    def row(self) -> Optional[Row]:
        feat = self.feature()
        if feat is None:
            return None
        accept = attribute_value(feat, "accept")
        reason = attribute_value(feat, "reason")
        note = attribute_value(feat, "note")
        return Row(
            fid=feat.id(), position=self.index, file=self._path(feat), gcp_name=attribute_value(feat, "gcp_name"),
            status=attribute_value(feat, "status"), reason=reason, reason_title=reason_title(reason),
            reason_help=reason_help(reason), score=_float(attribute_value(feat, "score")),
            sigma_px=_float(attribute_value(feat, "sigma_px")), residual_m=_float(attribute_value(feat, "residual_m")),
            accept=None if accept is None else bool(accept), note=None if note is None else str(note),
            detected=self._detected(feat), current=self._current(feat), predicted=self._predicted(feat),
            residual_now_m=self._residual_now(feat))

    # ------------------------------------------------------------------ pixel <-> map

    def _path(self, feat) -> Optional[str]:
        path = attribute_value(feat, "image" if self.frames else "file")
        if not path:
            return None
        path = str(path)
        if not os.path.isabs(path):  # relative to the layer's file, when it has one
            base = self.layer.source().split("|")[0]
            if os.path.isfile(base):
                candidate = os.path.join(os.path.dirname(base), path)
                if os.path.exists(candidate):
                    return candidate
        return path

    def georef(self, path):
        """The engine georeference of an orthophoto in the layer's CRS, or a ReviewError."""
        if path not in self._georefs:
            try:
                info = raster_info(path)
                if not info.georeferenced:
                    raise GcpError(tr("{path}: the raster has no georeference").format(path=path))
                if not self.layer.crs().isValid():
                    raise GcpError(tr("{layer}: the layer has no CRS").format(layer=self.layer.name()))
                if self._cache is None:
                    self._cache = TransformerCache()
                self._georefs[path] = build_georef(info, crs_text(self.layer.crs()), self._cache)
            except GcpError as exc:
                self._georefs[path] = str(exc)
        found = self._georefs[path]
        if isinstance(found, str):
            raise ReviewError(found)
        return found

    def _pixel_space(self) -> bool:
        """An orthophoto layer of a run without any CRS: geometry at (pixel_x, -pixel_y)."""
        return not self.frames and not self.layer.crs().isValid()

    def map_to_pixel(self, path, x: float, y: float) -> Tuple[float, float]:
        """A position in the layer's CRS as pixel coordinates of the orthophoto ``path``."""
        if self._pixel_space():
            return float(x), -float(y)
        g = self.georef(path)
        back = self._cache.get(parse_crs(crs_text(self.layer.crs())), g.source_crs)
        sx, sy = back.transform(float(x), float(y))
        px, py = g.source_to_pixel(sx, sy)
        return float(px), float(py)

    def pixel_to_map(self, path, px: float, py: float) -> QgsPointXY:
        """Pixel coordinates of the orthophoto ``path`` as a point in the layer's CRS."""
        if self._pixel_space():
            return QgsPointXY(float(px), -float(py))
        g = self.georef(path)
        tx, ty, _, _ = g.pixel_to_target(np.array([float(px)]), np.array([float(py)]))
        return QgsPointXY(float(tx[0]), float(ty[0]))

    def _detected(self, feat):
        return _pair(feat, "detected_x", "detected_y") if self.frames else _pair(feat, "pixel_x", "pixel_y")

    def _current(self, feat):
        if self.frames:
            return _pair(feat, "pixel_x", "pixel_y")
        geom = feat.geometry()
        if geom is None or geom.isNull() or geom.isEmpty():
            return self._detected(feat)
        point = geom.asPoint()
        try:
            return self.map_to_pixel(self._path(feat), point.x(), point.y())
        except ReviewError:
            return self._detected(feat)

    def _residual_now(self, feat) -> Optional[float]:
        surveyed = _pair(feat, "survey_x", "survey_y")
        geom = feat.geometry()
        if self.frames or surveyed is None or geom is None or geom.isNull() or geom.isEmpty():
            return None
        if not self.layer.crs().isValid() or self.layer.crs().isGeographic():
            return None
        point = geom.asPoint()
        return math.hypot(point.x() - surveyed[0], point.y() - surveyed[1])

    def _predicted(self, feat):
        if self.frames:
            return _pair(feat, "predicted_x", "predicted_y")
        surveyed = _pair(feat, "survey_x", "survey_y")
        if surveyed is None:
            return None
        try:
            return self.map_to_pixel(self._path(feat), *surveyed)
        except ReviewError:
            return None

    # ------------------------------------------------------------------ writes

    def _write(self, description: str, apply) -> None:
        layer = self.layer
        if not layer.isEditable():
            if not layer.startEditing():
                raise ReviewError(tr("{layer}: the layer cannot be edited (its format is read-only); save it as a "
                                     "GeoPackage first").format(layer=layer.name()))
            self.started_editing = True
        layer.beginEditCommand(description)
        try:
            ok = apply()
        except Exception:
            layer.destroyEditCommand()
            raise
        if not ok:
            layer.destroyEditCommand()
            raise ReviewError(tr("{layer}: the change was refused by the layer").format(layer=layer.name()))
        layer.endEditCommand()
        self.last_action = description
        self.changed.emit()

    def _set(self, name, value) -> bool:
        return self.layer.changeAttributeValue(self.fid, self.layer.fields().indexFromName(name), value)

    def _name(self) -> str:
        row = self.row()
        name = row.gcp_name if row is not None and row.gcp_name else tr("row {n}").format(n=self.index + 1)
        return str(name)

    def _require_row(self):
        if self.fid is None:
            raise ReviewError(tr("no row to review"))

    def _require_decidable(self):
        """A validated row is exported as control whatever its accept says: a decision on it would be a write
        that changes nothing, so none is made."""
        self._require_row()
        if self.is_validated():
            raise ReviewError(tr("{name} is validated: it is control whatever accept says. To leave it out of the "
                                 "export, delete the row from the layer").format(name=self._name()))

    def accept(self) -> None:
        self._require_decidable()
        self._write(tr("{name}: accepted (accept = true)").format(name=self._name()), lambda: self._set("accept", True))

    def reject(self) -> None:
        self._require_decidable()
        self._write(tr("{name}: rejected (accept = false)").format(name=self._name()), lambda: self._set("accept", False))

    def clear_decision(self) -> None:
        self._require_decidable()
        self._write(tr("{name}: decision cleared (accept = null)").format(name=self._name()),
                    lambda: self._set("accept", None))

    def set_note(self, text) -> bool:
        """Write the note (an empty text clears it); False when it is unchanged (nothing written)."""
        self._require_row()
        text = (text or "").strip() or None
        if text == self.row().note:
            return False
        self._write(tr("{name}: note written").format(name=self._name()), lambda: self._set("note", text))
        return True

    def move_to_pixel(self, px: float, py: float) -> None:
        """The true centre at pixel (px, py) of the row's raster or frame."""
        self._require_row()
        feat = self.feature()
        px, py = float(px), float(py)
        if not (math.isfinite(px) and math.isfinite(py)):
            raise ReviewError(tr("not a pixel position"))
        what = tr("{name}: centre moved to pixel ({x:.2f}, {y:.2f})").format(name=self._name(), x=px, y=py)
        if self.frames:
            self._write(what, lambda: self._set("pixel_x", px) and self._set("pixel_y", py))
            return
        point = self.pixel_to_map(self._path(feat), px, py)
        self._write(what, lambda: self.layer.changeGeometry(self.fid, QgsGeometry.fromPointXY(point)))

    def move_to_map(self, point, crs=None) -> None:
        """The true centre at ``point`` on the map (in ``crs``, default the layer's): orthophoto layers."""
        self._require_row()
        if self.frames:
            raise ReviewError(tr("a raw-frames row is moved on its chip: the map shows only where the raw pose "
                                 "puts it"))
        point = QgsPointXY(point)
        if crs is not None and crs.isValid() and self.layer.crs().isValid() and crs != self.layer.crs():
            point = QgsCoordinateTransform(crs, self.layer.crs(), QgsProject.instance()).transform(point)
        px, py = self.map_to_pixel(self._path(self.feature()), point.x(), point.y())
        self.move_to_pixel(px, py)

    def reset_position(self) -> None:
        """Put the centre back where the engine detected it."""
        self._require_row()
        row = self.row()
        if row.detected is None:
            raise ReviewError(tr("this row has no detected position"))
        self.move_to_pixel(*row.detected)

    # ------------------------------------------------------------------ chip and map extent

    def chip(self, half: int = 32) -> Chip:
        """The chip (2 * ``half`` pixels square) around the row's current centre, read from its file."""
        row = self.row()
        if row is None:
            raise ReviewError(tr("no row to review"))
        centre = row.current or row.detected
        if centre is None or not row.file:
            raise ReviewError(tr("this row has no file or pixel position"))
        half = max(4, int(half))
        size = 2 * half
        c0, r0 = int(math.floor(centre[0])) - half, int(math.floor(centre[1])) - half
        try:
            info = raster_info(row.file)
            x0, y0 = max(0, c0), max(0, r0)
            x1, y1 = min(info.width, c0 + size), min(info.height, r0 + size)
            grey = np.zeros((size, size), np.float32)
            valid = np.zeros((size, size), bool)
            if x1 > x0 and y1 > y0:
                part, ok = read_tile(row.file, Tile(0, x0, y0, x1 - x0, y1 - y0))
                grey[y0 - r0:y1 - r0, x0 - c0:x1 - c0] = part
                valid[y0 - r0:y1 - r0, x0 - c0:x1 - c0] = ok
        except GcpError as exc:
            raise ReviewError(str(exc)) from None
        return Chip(_stretch(grey, valid), float(c0), float(r0), row.file, row.detected, row.predicted, row.current)

    def focus_extent(self, dest_crs=None, half_width_px: float = 96.0) -> Optional[QgsRectangle]:
        """The map extent around the current row (in ``dest_crs``, default the layer's), about
        ``2 * half_width_px`` of its raster wide; None when the row has no map position."""
        feat = self.feature()
        if feat is None:
            return None
        geom = feat.geometry()
        if geom is None or geom.isNull() or geom.isEmpty():
            return None
        point = geom.asPoint()
        half = half_width_px
        if not self.frames and not self._pixel_space():
            try:
                g = self.georef(self._path(feat))
                px, py = self.map_to_pixel(self._path(feat), point.x(), point.y())
                half = half_width_px * g.ground_sample_distance(px, py)
            except ReviewError:
                half = half_width_px * 0.05  # no georeference at hand: a few metres
        elif self.frames:
            half = 5.0  # metres of the local CRS: the raw pose's display position
        rect = QgsRectangle(point.x() - half, point.y() - half, point.x() + half, point.y() + half)
        if dest_crs is not None and dest_crs.isValid() and self.layer.crs().isValid() and dest_crs != self.layer.crs():
            rect = QgsCoordinateTransform(self.layer.crs(), dest_crs, QgsProject.instance()).transformBoundingBox(rect)
        return rect

    def zoom(self, canvas) -> bool:
        """Zoom ``canvas`` to the current row; False when it has no map position."""
        rect = self.focus_extent(canvas.mapSettings().destinationCrs())
        if rect is None:
            return False
        canvas.setExtent(rect)
        canvas.refresh()
        return True

    # ------------------------------------------------------------------ layer signals

    def _edited(self, *args) -> None:
        self.changed.emit()

    def _structure_changed(self, *args) -> None:
        self.reload()
        self.changed.emit()

    def close(self) -> None:
        """Disconnect from the layer (the edits stay in its edit buffer)."""
        layer = self.layer
        for signal, slot in ((layer.attributeValueChanged, self._edited), (layer.geometryChanged, self._edited),
                             (layer.featureAdded, self._structure_changed),
                             (layer.featureDeleted, self._structure_changed),
                             (layer.editingStopped, self._structure_changed),
                             (layer.afterRollBack, self._structure_changed)):
            try:
                signal.disconnect(slot)
            except (TypeError, RuntimeError):
                pass


def _stretch(grey: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """uint8 for display: the valid pixels' 1st to 99th percentile spread over 0-255; invalid ones black."""
    out = np.zeros(grey.shape, np.uint8)
    if not valid.any():
        return out
    lo, hi = np.percentile(grey[valid], (1.0, 99.0))
    if hi - lo < 1e-6:
        hi = lo + 1.0
    scaled = np.clip((grey - lo) * (255.0 / (hi - lo)), 0, 255)
    out[valid] = np.round(scaled[valid]).astype(np.uint8)
    return out
