"""Regenerate resources/styles/*.qml with PyQGIS (run by `make styles`; the QML files are committed).

Look (symbol and labels), attribute form, attribute table, map tip and layer actions of every output layer:

- VALIDATED (gcp:detecttargets): green crosshair circles labelled with the GCP name (or the score).
- REVIEW (gcp:detecttargets): red crosshair circles labelled with the GCP name and the reason in plain words.
- OBSERVATIONS (gcp:detectframes): VALIDATED's look, the frames fields.
- FRAMES_REVIEW (gcp:detectframes REVIEW): REVIEW's look, the frames fields and the chip image.
- MISSING (both): orange hollow squares labelled with the GCP name (surveyed points not found).

The forms of the marker layers put the operator's decision first (``accept`` as a check box, ``note``),
then why the row is there (the reason as a value map of plain descriptions), then the measurements,
read-only; a raw-frames row also keeps its correction fields editable (pixel_x / pixel_y, and the GCP
name and survey of an unassigned detection). Their actions open the review panel on the layer, or on
the row. The fields come from ``processing.features`` and the reasons from ``review.reasons``, so a new
field or reason only needs ``make styles``.
"""

import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.environ.get("GCP_STYLES_OUT") or os.path.join(ROOT, "resources", "styles")  # GCP_STYLES_OUT: the tests
sys.path.insert(0, os.path.join(ROOT, "build", "pkgroot"))  # the plugin as the package gcp_detect (make styles)

from gcp_detect.processing.features import FIELD_SPECS, FIELD_TYPES, FRAME_FIELDS, MISSING_FRAME_FIELDS  # noqa: E402
from gcp_detect.review.reasons import reason_texts  # noqa: E402
from qgis.core import (  # noqa: E402
    QgsAction,
    QgsApplication,
    QgsAttributeEditorContainer,
    QgsAttributeEditorField,
    QgsEditFormConfig,
    QgsEditorWidgetSetup,
    QgsField,
    QgsMarkerSymbol,
    QgsPalLayerSettings,
    QgsSingleSymbolRenderer,
    QgsTextBufferSettings,
    QgsTextFormat,
    QgsVectorLayer,
    QgsVectorLayerSimpleLabeling,
)
from qgis.PyQt.QtCore import QUuid  # noqa: E402
from qgis.PyQt.QtGui import QColor  # noqa: E402

# Action code run by QGIS: the panel of the installed plugin, or a word on how to get it.
ACTION = """from qgis.utils import iface, plugins
plugin = plugins.get("gcp_detect")
if plugin is None:
    iface.messageBar().pushWarning("GCP Detect", "Enable the GCP Detect plugin to use its review panel")
else:
    plugin.open_review("[% @layer_id %]"{fid})
"""

# Form groups: (title, fields). Fields a layer does not have are left out.
DECISION = ("Your decision", ("accept", "note"))
ORTHO_GROUPS = (
    DECISION,
    ("Why it is here", ("status", "reason", "gcp_name")),
    ("Measurement", ("score", "sigma_px", "residual_m", "scale", "angle_deg", "template")),
    ("Position", ("file", "pixel_x", "pixel_y", "projected_x", "projected_y", "lon", "lat", "survey_x", "survey_y",
                  "survey_z", "source_crs", "target_crs")),
)
FRAME_GROUPS = (
    ("Your decision", ("accept", "note", "pixel_x", "pixel_y", "gcp_name")),
    ("Why it is here", ("status", "reason", "reasons", "candidates")),
    ("Chip", ("chip",)),
    ("Measurement", ("score", "sigma_px", "offset_px", "detected_x", "detected_y", "predicted_x", "predicted_y",
                     "scale", "angle_deg", "template", "marker_id")),
    ("Position", ("image", "exif_orientation", "survey_x", "survey_y", "survey_z", "projected_x", "projected_y",
                  "local_crs")),
)
# Editable fields; every other field is read-only in the form.
ORTHO_EDITABLE = ("accept", "note")
# A raw-frames row: pixel_x / pixel_y are the operator's correction; an unassigned detection is named
# (gcp_name with its survey); detected_x / detected_y keep the engine's measurement.
FRAME_EDITABLE = ("accept", "note", "pixel_x", "pixel_y", "gcp_name", "survey_x", "survey_y", "survey_z")

# Labels in the form and the attribute table (the field names stay what the algorithms read).
ALIASES = {
    "accept": "Accept as control", "note": "Note", "status": "Status", "reason": "Reason", "reasons": "All reasons",
    "candidates": "Candidate GCPs",
    "gcp_name": "GCP", "score": "Score", "sigma_px": "Sigma (px)", "residual_m": "Residual (m)",
    "scale": "Scale", "angle_deg": "Angle (°)", "template": "Template", "file": "Raster", "image": "Frame",
    "pixel_x": "Pixel x", "pixel_y": "Pixel y", "detected_x": "Detected x (px)", "detected_y": "Detected y (px)",
    "predicted_x": "Predicted x (px)", "predicted_y": "Predicted y (px)", "offset_px": "Offset from prediction (px)",
    "projected_x": "Easting", "projected_y": "Northing", "lon": "Longitude", "lat": "Latitude",
    "survey_x": "Surveyed x", "survey_y": "Surveyed y", "survey_z": "Surveyed height", "source_crs": "Raster CRS",
    "target_crs": "Target CRS", "local_crs": "Local CRS", "marker_id": "Code", "exif_orientation": "EXIF orientation",
    "chip": "Chip", "frames_predicted": "Frames predicted",
}
# Decimals of the read-only measurements (an editable number keeps its plain editor: a rounding spin box
# would write its rounded value back).
PRECISION = {"score": 3, "sigma_px": 3, "residual_m": 3, "scale": 3, "angle_deg": 1, "pixel_x": 2,
             "pixel_y": 2, "detected_x": 2, "detected_y": 2, "predicted_x": 2, "predicted_y": 2, "offset_px": 2,
             "projected_x": 3, "projected_y": 3, "lon": 7, "lat": 7, "survey_x": 3, "survey_y": 3, "survey_z": 3}
CHECKBOX = ("CheckBox", {"CheckedState": "", "UncheckedState": "", "TextDisplayMethod": 0})
CHIP = ("ExternalResource", {"DocumentViewer": 1, "DocumentViewerHeight": 192, "DocumentViewerWidth": 192,
                             "FileWidget": True, "FileWidgetButton": False, "RelativeStorage": 0})
DECIDED = ("CASE WHEN \"accept\" IS NULL THEN 'undecided' WHEN \"accept\" THEN 'accepted' "
           "ELSE 'rejected' END")
MAP_TIP = ("<b>[% coalesce(\"gcp_name\", 'no GCP name') %]</b> · [% \"status\" %] · [% " + DECIDED + " %]<br>"
           "<b>[% represent_value(\"reason\") %]</b><br>"
           "score [% format_number(\"score\", 3) %] · sigma [% format_number(\"sigma_px\", 3) %] px"
           "{extra}"
           "[% CASE WHEN \"note\" IS NOT NULL THEN '<br><i>' || \"note\" || '</i>' END %]")
ORTHO_TIP = MAP_TIP.replace("{extra}", "[% CASE WHEN \"residual_m\" IS NOT NULL THEN ' · residual ' || "
                                       "format_number(\"residual_m\", 3) || ' m' END %]")
FRAME_TIP = MAP_TIP.replace("{extra}", "<br>[% \"image\" %] pixel [% format_number(\"pixel_x\", 2) %], "
                                       "[% format_number(\"pixel_y\", 2) %]"
                                       "[% CASE WHEN \"chip\" IS NOT NULL THEN '<br><img src=\"file://' || \"chip\" "
                                       "|| '\" width=\"128\">' END %]")
MISSING_TIP = ("<b>[% \"gcp_name\" %]</b>: surveyed, not found<br>"
               "[% format_number(\"survey_x\", 3) %], [% format_number(\"survey_y\", 3) %]"
               "[% CASE WHEN \"frames_predicted\" > 0 THEN '<br>predicted in ' || \"frames_predicted\" || "
               "' frames, validated in none' END %]")
NAME_OR_ROW = "coalesce(\"gcp_name\", 'row ' || $id)"  # the identify tool's and the form's title
REVIEW_LABEL = "coalesce(\"gcp_name\" || ': ', '') || represent_value(\"reason\")"
# Attribute table: these columns first, wide enough for their text.
TABLE_FIRST = ("accept", "note", "gcp_name", "status", "reason", "score", "sigma_px", "residual_m")
TABLE_WIDTHS = {"note": 200, "reason": 240, "reasons": 240, "file": 200, "image": 200, "chip": 200}


def _type(kind):
    return FIELD_TYPES[kind]


def _layer(name, specs):
    layer = QgsVectorLayer("Point", name, "memory")
    layer.dataProvider().addAttributes([QgsField(n, _type(k)) for n, k in specs])
    layer.updateFields()
    return layer


def _look(layer, colour, label_expr, shape="circle", cross_hair=True):
    symbol = QgsMarkerSymbol.createSimple(
        {"name": shape, "color": "0,0,0,0", "outline_color": colour, "outline_width": "0.6", "size": "4"}
    )
    if cross_hair:
        cross = QgsMarkerSymbol.createSimple({"name": "cross", "color": colour, "outline_color": colour,
                                              "outline_width": "0.4", "size": "6"})
        symbol.appendSymbolLayer(cross.symbolLayer(0).clone())
    layer.setRenderer(QgsSingleSymbolRenderer(symbol))
    settings = QgsPalLayerSettings()
    settings.fieldName = label_expr
    settings.isExpression = True
    fmt = QgsTextFormat()
    fmt.setColor(QColor(colour))
    fmt.setSize(9)
    buf = QgsTextBufferSettings()
    buf.setEnabled(True)
    buf.setColor(QColor("white"))
    buf.setSize(0.8)
    fmt.setBuffer(buf)
    settings.setFormat(fmt)
    layer.setLabeling(QgsVectorLayerSimpleLabeling(settings))
    layer.setLabelsEnabled(True)


def _form(layer, groups, editable, widgets, reasons=True):
    for i in range(layer.fields().count()):  # first: an alias set later drops the editor widgets
        if layer.fields().at(i).name() in ALIASES:
            layer.setFieldAlias(i, ALIASES[layer.fields().at(i).name()])
    fields = layer.fields()
    widgets = dict(widgets)
    if reasons and fields.indexFromName("reason") >= 0:
        # plain description -> code, in the engine's order; an unknown code shows as it is
        widgets["reason"] = ("ValueMap", {"map": [{title: code} for code, (title, _) in reason_texts().items()]})
    if fields.indexFromName("accept") >= 0:
        widgets["accept"] = CHECKBOX
    for name, digits in PRECISION.items():
        if name not in editable and name not in widgets:
            widgets[name] = ("Range", {"AllowNull": True, "Max": 1e15, "Min": -1e15, "Precision": digits,
                                       "Step": 1.0, "Style": "SpinBox"})
    for name, (kind, config) in widgets.items():
        idx = fields.indexFromName(name)
        if idx >= 0:
            layer.setEditorWidgetSetup(idx, QgsEditorWidgetSetup(kind, config))
    form = layer.editFormConfig()
    for i in range(fields.count()):
        form.setReadOnly(i, fields.at(i).name() not in editable)
    if groups:
        form.setLayout(QgsEditFormConfig.EditorLayout.TabLayout)  # drag and drop designer
        root = form.invisibleRootContainer()
        root.clear()
        placed = set()
        for title, names in groups:
            present = [n for n in names if fields.indexFromName(n) >= 0]
            if not present:
                continue
            box = QgsAttributeEditorContainer(title, root)
            box.setIsGroupBox(True)
            box.setColumnCount(1)
            for n in present:
                box.addChildElement(QgsAttributeEditorField(n, fields.indexFromName(n), box))
                placed.add(n)
            root.addChildElement(box)
        left = [fields.at(i).name() for i in range(fields.count()) if fields.at(i).name() not in placed]
        if left:
            raise SystemExit(f"{layer.name()}: fields in no form group: {', '.join(left)}")
        chip = fields.indexFromName("chip")
        if chip >= 0:
            form.setLabelOnTop(chip, True)
    layer.setEditFormConfig(form)


def _table(layer):
    config = layer.attributeTableConfig()
    config.update(layer.fields())
    columns = config.columns()
    order = {n: k for k, n in enumerate(TABLE_FIRST)}
    was = [c.name for c in columns]
    columns = [c for _, c in sorted(enumerate(columns), key=lambda kc: (order.get(kc[1].name, len(order)), kc[0]))]
    assert sorted(c.name for c in columns) == sorted(was)
    for c in columns:
        c.width = TABLE_WIDTHS.get(c.name, -1)
    config.setColumns(columns)
    layer.setAttributeTableConfig(config)


# Fixed action ids, so that regenerating the styles changes nothing that did not change.
ACTION_IDS = ("{6c0f8d0e-3b1a-4c52-9d55-0a1b2c3d4e01}", "{6c0f8d0e-3b1a-4c52-9d55-0a1b2c3d4e02}")


def _actions(layer):
    kind = QgsAction.ActionType.GenericPython
    layer.actions().addAction(QgsAction(QUuid(ACTION_IDS[0]), kind, "Review this marker in the GCP review panel",
                                        ACTION.format(fid=", [% $id %]"), "", False, "Review marker",
                                        {"Feature", "Canvas"}))
    layer.actions().addAction(QgsAction(QUuid(ACTION_IDS[1]), kind, "Open the GCP review panel on this layer",
                                        ACTION.format(fid=""), "", False, "Review panel", {"Layer"}))


def _save(layer, name):
    path = os.path.join(OUT, f"{name}.qml")
    message, ok = layer.saveNamedStyle(path)
    if not ok:
        sys.exit(f"cannot write {path}: {message}")
    print(path)


def marker_style(name, specs, colour, label, groups, editable, tip, widgets=()):
    layer = _layer(name, specs)
    _look(layer, colour, label)
    _form(layer, groups, editable, widgets)
    _table(layer)
    layer.setMapTipTemplate(tip)
    layer.setDisplayExpression(NAME_OR_ROW)
    _actions(layer)
    _save(layer, name)


def main() -> None:
    app = QgsApplication([], False)
    app.initQgis()
    ortho = [(n, k) for n, k, _ in FIELD_SPECS]
    marker_style("validated", ortho, "#1a9641", "coalesce(\"gcp_name\", format_number(\"score\", 3))", ORTHO_GROUPS,
                 ORTHO_EDITABLE, ORTHO_TIP)
    marker_style("review", ortho, "#d7191c", REVIEW_LABEL, ORTHO_GROUPS, ORTHO_EDITABLE, ORTHO_TIP)
    marker_style("observations", FRAME_FIELDS, "#1a9641", "coalesce(\"gcp_name\", format_number(\"score\", 3))",
                 FRAME_GROUPS, FRAME_EDITABLE, FRAME_TIP, widgets={"chip": CHIP})
    marker_style("frames_review", FRAME_FIELDS, "#d7191c", REVIEW_LABEL, FRAME_GROUPS, FRAME_EDITABLE, FRAME_TIP,
                 widgets={"chip": CHIP})
    # MISSING (of both runs: the frames' one has frames_predicted too): labelled, every field read-only
    missing = _layer("missing", list(MISSING_FRAME_FIELDS))
    _look(missing, "#fdae61", "\"gcp_name\" || ' (not found)'", shape="square", cross_hair=False)
    _form(missing, (), (), (), reasons=False)  # its reason is not_found, not a review reason
    missing.setMapTipTemplate(MISSING_TIP)
    _save(missing, "missing")
    app.exitQgis()


if __name__ == "__main__":
    main()
