"""Regenerate resources/styles/*.qml with PyQGIS (run by `make styles`; the QML files are committed).

VALIDATED: green crosshair circles labelled with the GCP name (or the score while no name is known).
REVIEW: red crosshair circles labelled with the reason.
FRAMES_REVIEW (gcp:detectframes REVIEW): REVIEW's look; the attribute form shows the chip image
and edits accept as a check box.
MISSING: orange hollow squares labelled with the GCP name (surveyed points not found).
"""

import os
import sys

from qgis.core import (
    QgsApplication,
    QgsEditorWidgetSetup,
    QgsMarkerSymbol,
    QgsPalLayerSettings,
    QgsSingleSymbolRenderer,
    QgsTextBufferSettings,
    QgsTextFormat,
    QgsVectorLayer,
    QgsVectorLayerSimpleLabeling,
)
from qgis.PyQt.QtGui import QColor

OUT = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "resources", "styles")


FIELDS = "field=gcp_name:string&field=score:double&field=reason:string"
# The attribute form of a frames review row: the chip as an image, accept as a check box.
FRAME_WIDGETS = {
    "chip": ("ExternalResource", {"DocumentViewer": 1, "DocumentViewerHeight": 192, "DocumentViewerWidth": 192,
                                  "FileWidget": True, "FileWidgetButton": False, "RelativeStorage": 0}),
    "accept": ("CheckBox", {"CheckedState": "", "UncheckedState": ""}),
}


def style(name: str, colour: str, label_expr: str, shape: str = "circle", cross_hair: bool = True,
          fields: str = FIELDS, widgets=None) -> None:
    layer = QgsVectorLayer(f"Point?{fields}", name, "memory")
    symbol = QgsMarkerSymbol.createSimple(
        {"name": shape, "color": "0,0,0,0", "outline_color": colour, "outline_width": "0.6", "size": "4"}
    )
    if cross_hair:
        cross = QgsMarkerSymbol.createSimple({"name": "cross", "color": colour, "outline_color": colour,
                                              "outline_width": "0.4", "size": "6"})
        symbol.appendSymbolLayer(cross.symbolLayer(0).clone())
    layer.setRenderer(QgsSingleSymbolRenderer(symbol))
    for field, (kind, config) in (widgets or {}).items():
        layer.setEditorWidgetSetup(layer.fields().indexFromName(field), QgsEditorWidgetSetup(kind, config))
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
    path = os.path.join(OUT, f"{name}.qml")
    message, ok = layer.saveNamedStyle(path)
    if not ok:
        sys.exit(f"cannot write {path}: {message}")
    print(path)


def main() -> None:
    app = QgsApplication([], False)
    app.initQgis()
    style("validated", "#1a9641", "coalesce(\"gcp_name\", format_number(\"score\", 3))")
    style("review", "#d7191c", "\"reason\"")
    style("frames_review", "#d7191c", "\"reason\"",
          fields=FIELDS + "&field=chip:string&field=accept:boolean", widgets=FRAME_WIDGETS)
    style("missing", "#fdae61", "\"gcp_name\"", shape="square", cross_hair=False)
    app.exitQgis()


if __name__ == "__main__":
    main()
