"""Engine detection records <-> QGIS features: the one place that knows both sides.

Geometry: the marker's projected position in the target CRS. A hit on a raster without
georeference has no map position; in a run with a target CRS its geometry is null (the pixel
fields still hold it), in a run without any it is placed at (pixel_x, -pixel_y), where QGIS
draws an ungeoreferenced raster.

Raw frames (gcp:detectframes) have layers of their own (:data:`FRAME_FIELDS`): the pixel
attributes are the observation, and the geometry is only where the raw pose puts it on the
ground (for display); :func:`frame_control_from_layers` reads the operator's edits back.
"""

import datetime
import getpass
import math
import os

import numpy as np
from qgis.core import Qgis, QgsFeature, QgsField, QgsFields, QgsGeometry, QgsPointXY, QgsWkbTypes

from ..gcp_plugin.associate import Association, Match, tie
from ..gcp_plugin.control import AS_REVIEW, AS_VALIDATED, Row, select_control
from ..gcp_plugin.errors import InputError, SurveyError
from ..gcp_plugin.gate import Aoi
from ..gcp_plugin.georef import TransformerCache, build_georef, parse_crs
from ..gcp_plugin.io import raster_info
from ..gcp_plugin.records import VALIDATED, Detection
from ..gcp_plugin.survey import ALIASES, SurveyPoint, normalise_header, survey_from_points
from .base import crs_text

if Qgis.QGIS_VERSION_INT >= 33800:
    from qgis.PyQt.QtCore import QMetaType

    FIELD_TYPES = {"str": QMetaType.Type.QString, "float": QMetaType.Type.Double, "bool": QMetaType.Type.Bool,
                   "int": QMetaType.Type.Int}
else:
    from qgis.PyQt.QtCore import QVariant

    FIELD_TYPES = {"str": QVariant.Type.String, "float": QVariant.Type.Double, "bool": QVariant.Type.Bool,
                   "int": QVariant.Type.Int}

# (field name, type, value from a detection record)
FIELD_SPECS = (
    ("file", "str", lambda d: d.file),
    ("pixel_x", "float", lambda d: d.pixel[0]),
    ("pixel_y", "float", lambda d: d.pixel[1]),
    ("projected_x", "float", lambda d: d.projected[0] if d.projected else None),
    ("projected_y", "float", lambda d: d.projected[1] if d.projected else None),
    ("lon", "float", lambda d: d.geographic[0] if d.geographic else None),
    ("lat", "float", lambda d: d.geographic[1] if d.geographic else None),
    ("score", "float", lambda d: d.score),
    ("scale", "float", lambda d: d.scale),
    ("angle_deg", "float", lambda d: d.angle_deg),
    ("sigma_px", "float", lambda d: d.sigma_px),
    ("template", "str", lambda d: d.template),
    ("source_crs", "str", lambda d: d.source_crs),
    ("target_crs", "str", lambda d: d.target_crs),
    ("gcp_name", "str", lambda d: d.gcp_name),
    ("survey_x", "float", lambda d: d.surveyed[0] if d.surveyed else None),
    ("survey_y", "float", lambda d: d.surveyed[1] if d.surveyed else None),
    ("survey_z", "float", lambda d: d.surveyed[2] if d.surveyed else None),
    ("residual_m", "float", lambda d: d.residual_m),
    ("status", "str", lambda d: d.status),
    ("reason", "str", lambda d: d.reason),
    ("accept", "bool", lambda d: None),
    ("note", "str", lambda d: None),
)


def _plain(value):
    return value.item() if hasattr(value, "item") and not isinstance(value, (str, bytes)) else value


def detection_fields() -> QgsFields:
    fields = QgsFields()
    for name, kind, _ in FIELD_SPECS:
        fields.append(QgsField(name, FIELD_TYPES[kind]))
    return fields


def to_feature(record, fields: QgsFields, pixel_space: bool) -> QgsFeature:
    """A feature for one record; ``pixel_space`` when the run has no target CRS at all."""
    feat = QgsFeature(fields)
    # numpy scalars do not convert to QVariant: the provider would reject the whole feature
    feat.setAttributes([_plain(getter(record)) for _, _, getter in FIELD_SPECS])
    if record.projected is not None:
        feat.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(*record.projected)))
    elif pixel_space:
        feat.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(record.pixel[0], -record.pixel[1])))
    return feat


def aoi_from_source(source, context=None):
    """An engine AOI from a polygon feature source, in the source's CRS."""
    polygons = []
    for feat in source.getFeatures():
        geom = QgsGeometry(feat.geometry())
        if geom.isEmpty():
            continue
        geom.convertToMultiType()
        for poly in geom.asMultiPolygon():
            rings = [np.array([(p.x(), p.y()) for p in ring], dtype=np.float64) for ring in poly]
            if rings and len(rings[0]) >= 3:
                polygons.append((rings[0], rings[1:]))
    crs = source.sourceCrs()
    aoi_crs = None
    if crs.isValid():
        aoi_crs = crs_text(crs)
    if aoi_crs:
        aoi_crs = parse_crs(aoi_crs, "AOI CRS").to_wkt()
    return Aoi(polygons, aoi_crs, "AOI layer")


def _float_or_none(value):
    """A number from a layer attribute; a null stays None (an unknown score is not 0.0)."""
    return None if value is None else float(value)


def attribute_value(feat, name):
    """A feature attribute with QGIS's NULL turned into None."""
    idx = feat.fields().indexFromName(name)
    if idx < 0:
        return None
    value = feat.attribute(idx)
    return None if value is None or (hasattr(value, "isNull") and value.isNull()) or str(value) == "NULL" else value


def control_rows(source, label, role):
    """The rows of ``source`` that are control, by the engine's one rule (:mod:`gcp_plugin.control`):
    validated and not rejected, or review with accept ticked. ``role`` is ``"validated"`` (a review row
    nobody accepted refuses the layer) or ``"review"`` (it is skipped). Raises InputError naming
    ``label`` for a layer without status/accept, a status or accept it cannot read, or the wrong layer."""
    rows = [Row(feat.id(), attribute_value(feat, "status"), attribute_value(feat, "accept"), attribute_value(feat, "reason"),
                attribute_value(feat, "gcp_name"), feat) for feat in source.getFeatures()]
    return select_control(label, source.fields().names(), rows, role)


def _report_left_out(selection, label, feedback):
    if selection.not_accepted:
        feedback.pushInfo(f"{label}: {len(selection.not_accepted)} review rows not accepted; not exported")
    for row in selection.rejected:
        feedback.pushInfo(f"{label}: feature {row.key} ({row.name or 'no GCP'}) is validated but accept is "
                          f"unticked (rejected by the operator); not exported")


def control_from_layers(validated, review, feedback, labels=("VALIDATED", "REVIEW")):
    """The operator's control: the control rows (:func:`control_rows`) of VALIDATED and REVIEW.

    A marker whose point was moved in QGIS gets its pixel position back through the raster's
    inverse geotransform and its residual re-measured against its surveyed point. Returns the
    matches (for the export writers), the operator decisions (for the audit) and the CRS label.
    ``labels`` name the two layers in messages. One GCP twice in one raster is refused.
    """
    crs = validated.sourceCrs()
    label = crs_text(crs)
    cache = TransformerCache()
    georefs = {}
    matches, decisions, seen = [], [], {}
    who = getpass.getuser()
    when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    selections = [(control_rows(validated, labels[0], AS_VALIDATED), labels[0])]
    if review is not None:
        selections.append((control_rows(review, labels[1], AS_REVIEW), labels[1]))
    for selection, layer_label in selections:
        _report_left_out(selection, layer_label, feedback)
        for row in selection.taken:
            feat, accepted = row.item, row.accept
            name, sx, sy = attribute_value(feat, "gcp_name"), attribute_value(feat, "survey_x"), attribute_value(feat, "survey_y")
            path = attribute_value(feat, "file")
            px, py = attribute_value(feat, "pixel_x"), attribute_value(feat, "pixel_y")
            if px is None or py is None or not path:
                feedback.reportError(f"{layer_label}: feature {feat.id()}: no file or pixel position; not exported")
                continue
            pixel = (float(px), float(py))
            if name is None or sx is None or sy is None or feat.geometry().isEmpty():
                feedback.reportError(f"{path} pixel ({pixel[0]:.1f}, {pixel[1]:.1f}): no surveyed point tied to "
                                     f"this marker; not exported")
                continue
            where = f"{layer_label}, feature {feat.id()}"
            key = (str(path), str(name))
            if key in seen:
                raise InputError(f"GCP {name} is taken twice in {path} ({seen[key]} and {where}): untick accept on "
                                 f"one row or give each layer once; nothing was written")
            seen[key] = where
            point = feat.geometry().asPoint()
            before = (attribute_value(feat, "projected_x"), attribute_value(feat, "projected_y"))
            moved = 0.0 if None in before else float(((point.x() - before[0]) ** 2 + (point.y() - before[1]) ** 2) ** 0.5)
            if moved > 1e-6:
                if path not in georefs:
                    georefs[path] = build_georef(raster_info(path), label, cache)
                g = georefs[path]
                back = cache.get(parse_crs(label), g.source_crs)
                rx, ry = back.transform(point.x(), point.y())
                px, py = g.source_to_pixel(rx, ry)
                pixel = (float(px), float(py))
            det = Detection(file=path, pixel=pixel, score=_float_or_none(attribute_value(feat, "score")),
                            scale=attribute_value(feat, "scale"), template=attribute_value(feat, "template") or "",
                            projected=(point.x(), point.y()), target_crs=label, status=VALIDATED)
            sz = attribute_value(feat, "survey_z")
            match = tie(SurveyPoint(str(name), float(sx), float(sy), None if sz is None else float(sz), 0), det)
            matches.append(match)
            decisions.append({
                "file": path, "gcp_name": str(name), "was": row.status, "reason": attribute_value(feat, "reason"),
                "accept": accepted, "note": attribute_value(feat, "note"), "moved_m": moved, "pixel": list(pixel),
                "residual_m": match.residual_m, "by": who, "at": when,
            })
    return matches, decisions, label


def guess_name_field(fields, wanted: str = "name"):
    """The field holding the GCP names: ``wanted`` (case-insensitive), else the first field whose
    name is a survey name alias (name, label, point, id, ...); None when there is none."""
    names = [fields.at(i).name() for i in range(fields.count())]
    for n in names:
        if n.lower() == (wanted or "").lower():
            return n
    keys = {n: normalise_header(n)[0] for n in names}
    ranked = [(ALIASES["name"].index(keys[n]), n) for n in names if keys[n] in ALIASES["name"]]
    return min(ranked)[1] if ranked else None


def survey_from_source(source, name_field: str, height_field=None, heights=None, label: str = "GCP layer"):
    """An engine :class:`survey.Survey` from a point feature source, in the source's CRS.

    Names come from ``name_field``; heights from the numeric ``height_field`` when given, else
    from the geometry's Z when the source has Z, else none. A feature without geometry or with
    several points, and the engine's own checks (no name, duplicate name, coordinates that are
    not finite), raise :class:`SurveyError` naming ``label`` and the feature id.
    """
    crs = source.sourceCrs()
    if not crs.isValid():
        raise SurveyError(f"{label}: the GCP layer has no CRS")
    survey_crs = crs_text(crs)
    fields = source.fields()
    name_idx = fields.indexFromName(name_field) if name_field else -1
    if name_idx < 0:
        raise SurveyError(f"{label}: the GCP layer has no name field '{name_field or ''}'")
    height_idx = fields.indexFromName(height_field) if height_field else -1
    if height_field and height_idx < 0:
        raise SurveyError(f"{label}: the GCP layer has no field '{height_field}'")
    use_z = height_idx < 0 and QgsWkbTypes.hasZ(source.wkbType())

    def null(value):
        return value is None or (hasattr(value, "isNull") and value.isNull())

    def points():
        for feat in source.getFeatures():
            fid = feat.id()
            name = feat.attribute(name_idx)
            name = None if null(name) else name
            geom = feat.geometry()
            if geom is None or geom.isNull() or geom.isEmpty():
                raise SurveyError(f"{label}: feature {fid}{'' if name is None else f' ({name!r})'}: no geometry")
            part = geom.constGet()
            if geom.isMultipart():
                if part.numGeometries() != 1:
                    raise SurveyError(f"{label}: feature {fid}{'' if name is None else f' ({name!r})'}: "
                                      f"{part.numGeometries()} points in one feature; one point per GCP")
                part = part.geometryN(0)
            if height_idx >= 0:
                z = feat.attribute(height_idx)
                z = None if null(z) else z
            else:
                z = part.z() if use_z else None
            yield name, part.x(), part.y(), z, fid

    columns = {"name": name_field, "x": "geometry x", "y": "geometry y"}
    if height_idx >= 0:
        columns["height"] = height_field
    elif use_z:
        columns["height"] = "geometry z"
    return survey_from_points(points(), survey_crs, heights, label, columns)


def operator_control(matches, crs):
    """The operator's control as an engine Association, for the export writers and the report: every
    match is validated (the operator's choice); nothing is missing or unmatched in this view."""
    return Association(matches=matches, missing=[], unmatched=[], crs=crs, height_kind=None)


# ---------------------------------------------------------------------------------- raw frames

# OBSERVATIONS and REVIEW of gcp:detectframes: (field name, type). The operator may edit pixel_x,
# pixel_y, accept and note; detected_x/detected_y keep the engine's measurement, so that
# gcp:exportmarkers sees (and audits) a correction.
FRAME_FIELDS = (
    ("image", "str"), ("gcp_name", "str"), ("pixel_x", "float"), ("pixel_y", "float"),
    ("detected_x", "float"), ("detected_y", "float"), ("predicted_x", "float"), ("predicted_y", "float"),
    ("offset_px", "float"), ("score", "float"), ("sigma_px", "float"), ("scale", "float"), ("angle_deg", "float"),
    ("template", "str"), ("marker_id", "str"), ("exif_orientation", "int"),
    ("survey_x", "float"), ("survey_y", "float"), ("survey_z", "float"),
    ("projected_x", "float"), ("projected_y", "float"), ("local_crs", "str"),
    ("status", "str"), ("reason", "str"), ("reasons", "str"), ("candidates", "str"), ("chip", "str"), ("accept", "bool"),
    ("note", "str"),
)
# The fields that mark a layer as a frames layer (gcp:exportmarkers branches on them).
FRAME_MARKER_FIELDS = ("image", "detected_x", "detected_y", "predicted_x", "predicted_y")
MISSING_FRAME_FIELDS = (("gcp_name", "str"), ("survey_x", "float"), ("survey_y", "float"), ("survey_z", "float"),
                        ("reason", "str"), ("frames_predicted", "int"))


def _fields(specs) -> QgsFields:
    fields = QgsFields()
    for name, kind in specs:
        fields.append(QgsField(name, FIELD_TYPES[kind]))
    return fields


def frame_fields() -> QgsFields:
    return _fields(FRAME_FIELDS)


def missing_frame_fields() -> QgsFields:
    return _fields(MISSING_FRAME_FIELDS)


def is_frame_layer(source) -> bool:
    names = set(source.fields().names())
    return all(n in names for n in FRAME_MARKER_FIELDS)


def frame_feature(record, fields: QgsFields, point=None, orientation=None, chip=None) -> QgsFeature:
    """A feature for one frame observation (or review row). ``point`` is the tied GCP as surveyed, in
    the local CRS (its height None when the survey has none); the geometry is the engine's
    ``projected``, the ground under the detected pixel seen from the *raw* pose: display only (it is
    off by the frame's GNSS error), null for a detection tied to no GCP."""
    pred = record.predicted
    offset = None if pred is None else ((record.pixel[0] - pred[0]) ** 2 + (record.pixel[1] - pred[1]) ** 2) ** 0.5
    proj = record.projected
    values = {
        "image": record.file, "gcp_name": record.gcp_name,
        "pixel_x": record.pixel[0], "pixel_y": record.pixel[1],
        "detected_x": record.pixel[0], "detected_y": record.pixel[1],
        "predicted_x": pred[0] if pred else None, "predicted_y": pred[1] if pred else None, "offset_px": offset,
        "score": record.score, "sigma_px": record.sigma_px, "scale": record.scale, "angle_deg": record.angle_deg,
        "template": record.template, "marker_id": record.marker_id,
        "exif_orientation": None if orientation is None else int(orientation),
        "survey_x": point.x if point is not None else None, "survey_y": point.y if point is not None else None,
        "survey_z": point.z if point is not None else None,
        "projected_x": proj[0] if proj else None, "projected_y": proj[1] if proj else None,
        "local_crs": record.target_crs, "status": record.status, "reason": record.reason,
        "reasons": ";".join(record.reasons) or None, "candidates": ";".join(record.candidates) or None,
        "chip": chip, "accept": None, "note": None,
    }
    feat = QgsFeature(fields)
    feat.setAttributes([_plain(values[name]) for name, _ in FRAME_FIELDS])
    if proj is not None:
        feat.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(float(proj[0]), float(proj[1]))))
    return feat


def missing_frame_feature(row: dict, point, frames_predicted: int, fields: QgsFields) -> QgsFeature:
    """A MISSING feature: a surveyed GCP without a validated observation in any frame, at its surveyed
    position (local CRS); ``row`` is the engine's missing entry (its reason)."""
    feat = QgsFeature(fields)
    feat.setAttributes([row["gcp_name"], float(point.x), float(point.y), None if point.z is None else float(point.z),
                        row.get("reason"), int(frames_predicted)])
    feat.setGeometry(QgsGeometry.fromPointXY(QgsPointXY(float(point.x), float(point.y))))
    return feat


def _key(xyz):
    return tuple(None if v is None else round(float(v), 6) for v in xyz)


def frame_control_from_layers(observations, review, feedback, labels=("OBSERVATIONS", "REVIEW")):
    """The operator's control from the OBSERVATIONS and REVIEW layers of gcp:detectframes.

    Exported: every OBSERVATIONS row; a REVIEW row only when ``accept`` is ticked (correcting its
    pixel_x/pixel_y alone does not export it, as for orthophoto markers: nothing from review is
    exported without the operator's decision); in both layers only the control rows of
    :func:`control_rows` (the engine's one rule). The pixel attributes are authoritative: the geometry (a
    display position from the raw pose) is never read. The surveyed position is the row's survey_x/y/z; a row without
    one (an unassigned detection the operator named) takes that of the other rows of its GCP.
    Refused (InputError): one GCP twice in one frame, rows of one GCP with different surveyed
    positions, or two GCPs with one position (a row renamed but not re-surveyed). Returns the
    matches, the decisions and the CRS label, as :func:`control_from_layers`.
    """
    selections = [(control_rows(observations, labels[0], AS_VALIDATED), labels[0])]
    if review is not None:
        selections.append((control_rows(review, labels[1], AS_REVIEW), labels[1]))
    for selection, layer_label in selections:
        _report_left_out(selection, layer_label, feedback)
    every = [row.item for selection, _ in selections for row in selection.taken + selection.not_accepted
             + selection.rejected]
    everywhere = {}  # GCP name -> the surveyed positions its rows carry (all rows: to fill a row without one)
    for feat in every:
        name, sx, sy = attribute_value(feat, "gcp_name"), attribute_value(feat, "survey_x"), attribute_value(feat, "survey_y")
        if name is not None and sx is not None and sy is not None:
            everywhere.setdefault(str(name), set()).add(_key((sx, sy, attribute_value(feat, "survey_z"))))
    chosen = []  # (feat, name, position, accept, corrected) of the rows to export
    for row in (row for selection, _ in selections for row in selection.taken):
        feat, accept = row.item, row.accept
        image = attribute_value(feat, "image")
        px, py = attribute_value(feat, "pixel_x"), attribute_value(feat, "pixel_y")
        dx, dy = attribute_value(feat, "detected_x"), attribute_value(feat, "detected_y")
        corrected = None
        if None not in (px, py, dx, dy):
            corrected = math.hypot(float(px) - float(dx), float(py) - float(dy))
        where = f"{image} pixel ({px}, {py})"
        name = attribute_value(feat, "gcp_name")
        if px is None or py is None or not image or name is None:
            feedback.reportError(f"{where}: no image, pixel position or GCP name; not exported")
            continue
        name = str(name)
        own = (attribute_value(feat, "survey_x"), attribute_value(feat, "survey_y"), attribute_value(feat, "survey_z"))
        if own[0] is None or own[1] is None:
            known = everywhere.get(name, set())
            if len(known) != 1:
                feedback.reportError(f"{where}: GCP {name} has no surveyed position in these layers "
                                     f"({len(known)} different ones); not exported")
                continue
            own = next(iter(known))
        chosen.append((feat, name, _key(own), accept, corrected, where))
    exported = {}  # GCP name -> positions of its exported rows
    for _, name, own, _, _, _ in chosen:
        exported.setdefault(name, set()).add(own)
    for name, found in exported.items():
        if len(found) > 1:
            raise InputError(f"the exported rows of GCP {name} carry different surveyed positions: a renamed row "
                             f"keeps the survey_x/survey_y of its old GCP; correct them")
        twin = [n for n, p in exported.items() if n != name and p == found]
        if twin:
            raise InputError(f"GCPs {name} and {twin[0]} are exported with one surveyed position: a renamed row "
                             f"keeps the survey_x/survey_y of its old GCP; correct them")
    who = getpass.getuser()
    when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%dT%H:%M:%SZ")
    matches, decisions, crss, seen = [], [], set(), {}
    for feat, name, own, accept, corrected, where in chosen:
        image = str(attribute_value(feat, "image"))
        pixel = (float(attribute_value(feat, "pixel_x")), float(attribute_value(feat, "pixel_y")))
        key = (os.path.basename(image), name)
        if key in seen:
            raise InputError(f"GCP {name} is exported twice in {key[0]} (pixels {seen[key]} and {where}); "
                             f"untick accept on one row or delete it")
        seen[key] = where
        label = attribute_value(feat, "local_crs")
        if label:
            crss.add(str(label))
        moved = corrected is not None and corrected > 1e-6
        pred = (attribute_value(feat, "predicted_x"), attribute_value(feat, "predicted_y"))
        det = Detection(file=image, pixel=pixel, score=_float_or_none(attribute_value(feat, "score")),
                        scale=attribute_value(feat, "scale"), template=attribute_value(feat, "template") or "",
                        angle_deg=attribute_value(feat, "angle_deg"), sigma_px=None if moved else attribute_value(feat, "sigma_px"),
                        marker_id=attribute_value(feat, "marker_id"), status=VALIDATED, gcp_name=name,
                        predicted=None if None in pred else (float(pred[0]), float(pred[1])), surveyed=own)
        matches.append(Match(SurveyPoint(name, own[0], own[1], own[2], 0), det, None, None, None,
                             det.marker_id is not None))
        dx, dy = attribute_value(feat, "detected_x"), attribute_value(feat, "detected_y")
        decisions.append({
            "file": image, "gcp_name": name, "was": attribute_value(feat, "status"), "reason": attribute_value(feat, "reason"),
            "accept": accept, "note": attribute_value(feat, "note"), "moved_m": None, "pixel": list(pixel),
            "detected_pixel": None if dx is None or dy is None else [float(dx), float(dy)],
            "corrected_px": corrected, "residual_m": None, "by": who, "at": when, "kind": "frame",
        })
    if len(crss) > 1:
        raise InputError(f"the frame layers mix local CRSs ({', '.join(sorted(crss))}); export one run at a time")
    if crss:
        label = crss.pop()
    else:
        crs = observations.sourceCrs()
        label = crs_text(crs)
    for m in matches:
        m.detection.target_crs = label
    return matches, decisions, label
