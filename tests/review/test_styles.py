"""The styles of the output layers give forms that guide: the decision first, measurements read-only, accept as a
check box, reasons in plain words, the chip where there is one, map tips, actions that open the review panel;
MISSING labelled. Each QML is loaded onto a layer with the fields the algorithms really write."""

import os
import subprocess
import sys
import xml.etree.ElementTree as ET

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
STYLES = os.path.join(ROOT, "resources", "styles")
ORTHO_MISSING = (("gcp_name", "str"), ("survey_x", "float"), ("survey_y", "float"), ("survey_z", "float"),
                 ("reason", "str"))


def _styled(qml, specs):
    from gcp_detect.processing.features import FIELD_TYPES
    from qgis.core import QgsField, QgsVectorLayer

    layer = QgsVectorLayer("Point?crs=EPSG:32633", qml, "memory")
    layer.dataProvider().addAttributes([QgsField(n, FIELD_TYPES[k]) for n, k in specs])
    layer.updateFields()
    message, ok = layer.loadNamedStyle(os.path.join(STYLES, qml))
    assert ok, message
    return layer


def _ortho():
    from gcp_detect.processing.features import FIELD_SPECS

    return [(n, k) for n, k, _ in FIELD_SPECS]


def _frames():
    from gcp_detect.processing.features import FRAME_FIELDS

    return list(FRAME_FIELDS)


def _groups(layer):
    from qgis.core import Qgis, QgsEditFormConfig

    form = layer.editFormConfig()
    if hasattr(Qgis, "AttributeFormLayout"):  # QGIS >= 3.32
        drag_and_drop = Qgis.AttributeFormLayout.DragAndDrop
    else:
        drag_and_drop = QgsEditFormConfig.EditorLayout.TabLayout
    assert form.layout() == drag_and_drop  # the designed form, not the generated one
    return [(c.name(), [f.name() for f in c.children()]) for c in form.invisibleRootContainer().children()]


def _widget(layer, name):
    setup = layer.editorWidgetSetup(layer.fields().indexFromName(name))
    return setup.type(), setup.config()


def _editable(layer):
    form = layer.editFormConfig()
    return {layer.fields().at(i).name() for i in range(layer.fields().count()) if not form.readOnly(i)}


MARKER_STYLES = [("validated.qml", _ortho, {"accept", "note"}, None),
                 ("review.qml", _ortho, {"accept", "note"}, None),
                 ("observations.qml", _frames, {"accept", "note", "pixel_x", "pixel_y", "gcp_name", "survey_x",
                                                "survey_y", "survey_z"}, "chip"),
                 ("frames_review.qml", _frames, {"accept", "note", "pixel_x", "pixel_y", "gcp_name", "survey_x",
                                                 "survey_y", "survey_z"}, "chip")]


@pytest.mark.parametrize("qml,fields,editable,chip", MARKER_STYLES, ids=[s[0] for s in MARKER_STYLES])
def test_marker_forms_put_the_decision_first(qgis_app, qml, fields, editable, chip):
    from gcp_detect.gcp_plugin.records import REASONS
    from gcp_detect.review.reasons import reason_texts

    specs = fields()
    layer = _styled(qml, specs)
    groups = _groups(layer)
    assert groups[0][0] == "Your decision" and groups[0][1][:2] == ["accept", "note"]
    assert groups[1][0] == "Why it is here" and "reason" in groups[1][1]
    placed = [f for _, names in groups for f in names]
    assert sorted(placed) == sorted(n for n, _ in specs)  # every field once
    assert _editable(layer) == editable  # score, status, coordinates... read-only
    assert _widget(layer, "accept")[0] == "CheckBox"
    assert layer.attributeAlias(layer.fields().indexFromName("accept")) == "Accept as control"
    kind, config = _widget(layer, "score")
    assert kind == "Range" and config["Precision"] == 3  # 0.990, not 0.9900388717651367
    assert all(_widget(layer, n)[0] != "Range" for n in editable)  # a rounding editor would write its rounding
    kind, config = _widget(layer, "reason")
    assert kind == "ValueMap"
    mapping = [(title, code) for entry in config["map"] for title, code in entry.items()]
    assert [code for _, code in mapping] == list(REASONS)
    assert dict(mapping) == {title: code for code, (title, _) in reason_texts().items()}
    if chip:
        kind, config = _widget(layer, chip)
        assert kind == "ExternalResource" and config["DocumentViewer"] == 1  # the chip shown as an image
        assert [n for title, n in groups if title == "Chip"] == [["chip"]]
    assert "chip" not in [n for n, _ in specs] or chip  # a chip field is always shown as one
    tip = layer.mapTipTemplate()
    assert 'represent_value("reason")' in tip and '"gcp_name"' in tip and '"accept"' in tip
    columns = [c.name for c in layer.attributeTableConfig().columns() if c.name]
    assert columns[:2] == ["accept", "note"] and columns.index("reason") < 6
    assert layer.labelsEnabled()
    actions = {a.shortTitle(): a for a in layer.actions().actions()}
    assert set(actions) == {"Review marker", "Review panel"}
    assert "Feature" in actions["Review marker"].actionScopes() and "$id" in actions["Review marker"].command()
    assert actions["Review panel"].actionScopes() == {"Layer"}


def test_review_labels_say_the_reason_in_plain_words(qgis_app):
    from qgis.core import QgsExpression, QgsExpressionContext, QgsExpressionContextUtils, QgsFeature

    layer = _styled("review.qml", _ortho())
    expr = QgsExpression(layer.labeling().settings().fieldName)
    feat = QgsFeature(layer.fields())
    feat["gcp_name"], feat["reason"] = "P7", "residual_exceeds_budget"
    context = QgsExpressionContext(QgsExpressionContextUtils.globalProjectLayerScopes(layer))
    context.setFeature(feat)
    assert expr.evaluate(context) == "P7: Too far from its surveyed point"


@pytest.mark.parametrize("specs", [ORTHO_MISSING, None], ids=["orthophoto", "frames"])
def test_missing_is_labelled_and_read_only(qgis_app, specs):
    from gcp_detect.processing.features import MISSING_FRAME_FIELDS

    layer = _styled("missing.qml", specs or MISSING_FRAME_FIELDS)
    assert layer.labelsEnabled() and '"gcp_name"' in layer.labeling().settings().fieldName
    assert _editable(layer) == set()
    assert '"gcp_name"' in layer.mapTipTemplate()


def test_the_layer_action_opens_the_review_panel_at_its_row(qgis_app, qgis_iface, qgis_new_project, gcp_provider,
                                                             ortho_run, tmp_path, monkeypatch):
    """The action's Python, expanded as QGIS expands it for a feature, opens the panel of the loaded plugin."""
    import gcp_detect
    import qgis.utils
    from qgis.core import QgsExpression, QgsExpressionContext, QgsExpressionContextUtils, QgsProject

    review = ortho_run.layer("REVIEW", tmp_path)
    message, ok = review.loadNamedStyle(os.path.join(STYLES, "review.qml"))
    assert ok, message
    QgsProject.instance().addMapLayer(review)
    plugin = gcp_detect.classFactory(qgis_iface)
    monkeypatch.setitem(qgis.utils.plugins, "gcp_detect", plugin)
    (action,) = [a for a in review.actions().actions() if a.shortTitle() == "Review marker"]
    feat = max(review.getFeatures(), key=lambda f: f.id())
    context = QgsExpressionContext(QgsExpressionContextUtils.globalProjectLayerScopes(review))
    context.setFeature(feat)
    code = QgsExpression.replaceExpressionText(action.command(), context)
    try:
        exec(compile(code, "action", "exec"), {})
        assert plugin.dock is not None and plugin.dock.session.layer is review and plugin.dock.session.fid == feat.id()
    finally:
        plugin.unload()


def test_styles_are_what_make_styles_writes(tmp_path, qgis_app):
    """resources/styles is the generator's output (rerun `make styles` after changing tools/make_styles.py)."""
    from qgis.core import Qgis

    with open(os.path.join(STYLES, "review.qml"), encoding="utf-8") as fh:
        head = fh.read(2000).split(">", 2)[1]  # the <qgis ...> element, its attributes in any order
    if f'version="{Qgis.QGIS_VERSION}"' not in head:
        pytest.skip(f"the styles are written by another QGIS than {Qgis.QGIS_VERSION}")
    env = dict(os.environ, GCP_STYLES_OUT=str(tmp_path))
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "make_styles.py")], check=True, env=env,
                   capture_output=True)
    names = sorted(os.listdir(STYLES))
    assert sorted(os.listdir(tmp_path)) == names
    for name in names:
        committed = _canonical(ET.parse(os.path.join(STYLES, name)).getroot())
        assert committed == _canonical(ET.parse(str(tmp_path / name)).getroot()), \
            f"{name} differs from what tools/make_styles.py writes: run make styles"


def _canonical(element):
    """An XML element as nested tuples with sorted attributes: Qt writes attributes (and the members of a set) in
    a random order, also in the XML QGIS keeps inside attribute values (a label callout's symbol), which is
    compared parsed too."""

    def value(text):
        text = (text or "").strip()
        if text.startswith("<"):
            try:
                return _canonical(ET.fromstring(text))
            except ET.ParseError:
                pass
        return text

    children = tuple(_canonical(child) for child in element)
    if element.tag == "actionsetting":  # its action scopes are a set
        children = tuple(sorted(children))
    return (element.tag, tuple(sorted((k, value(v)) for k, v in element.attrib.items())), value(element.text),
            children)


def test_the_algorithms_style_their_loaded_layers(qgis_iface, qgis_new_project, gcp_provider, ortho_run, tmp_path):
    """Loaded as the Toolbox loads them (runAndLoadResults): REVIEW gets its form, MISSING its labels."""
    from qgis.core import QgsProject

    import processing

    folder = tmp_path / "run"
    folder.mkdir()
    outputs = {k: str(folder / f"{k.lower()}.gpkg") for k in ("VALIDATED", "REVIEW", "MISSING")}
    with open(folder / "gcps.csv", "w", encoding="utf-8") as fh:  # one surveyed point nowhere near a target
        fh.write("name,easting,northing,height\nGONE,500001.0,4999999.0,200\n")
    processing.runAndLoadResults("gcp:detecttargets", {
        "INPUT": [ortho_run.raster], "TEMPLATE": ortho_run.template, "GCPS": str(folder / "gcps.csv"),
        "GCPS_CRS": "EPSG:32633", "HEIGHTS": 2, "AUDIT_JSON": str(folder / "a.json"), "CSV": str(folder / "a.csv"),
        **outputs})
    loaded = {k: [lyr for lyr in QgsProject.instance().mapLayers().values() if lyr.source().split("|")[0] == p]
              for k, p in outputs.items()}
    assert all(len(v) == 1 for v in loaded.values()), loaded
    review, missing = loaded["REVIEW"][0], loaded["MISSING"][0]
    assert review.editorWidgetSetup(review.fields().indexFromName("accept")).type() == "CheckBox"
    assert _groups(review)[0] == ("Your decision", ["accept", "note"])
    assert missing.featureCount() == 1 and missing.labelsEnabled()
    assert "not found" in missing.labeling().settings().fieldName
