"""The control is guarded (issue 13): exportmarkers and accuracyreport take a row as control only when it is
validated, or review with accept ticked; the wrong layer is refused with one message naming it, and
nothing is written."""

import pytest

from .conftest import TILING, write_survey

_keep = []  # providers this module registered: the registry deletes a provider it removes


@pytest.fixture(scope="module")
def run(qgis_processing, scenes, tmp_path_factory):
    """A surveyed run: P0 is displaced 20 cm, so it is in REVIEW with residual_exceeds_budget."""
    from gcp_detect.processing.provider import GcpProvider
    from qgis.core import QgsApplication

    import processing

    registry = QgsApplication.processingRegistry()
    if registry.providerById("gcp") is None:  # as the gcp_provider fixture (function-scoped) does
        _keep.append(GcpProvider())
        assert registry.addProvider(_keep[-1])
    folder = tmp_path_factory.mktemp("guard")
    scene = scenes["utm"]
    write_survey(scene, folder / "gcps.csv")
    res = processing.run("gcp:detecttargets", {
        "INPUT": [scene.path], "TEMPLATE": scenes["template"], "GCPS": str(folder / "gcps.csv"),
        "GCPS_CRS": "EPSG:32633", "VALIDATED": "TEMPORARY_OUTPUT", "REVIEW": "TEMPORARY_OUTPUT",
        "AUDIT_JSON": str(folder / "a.json"), "CSV": str(folder / "a.csv"), **TILING,
    })
    assert [f["reason"] for f in res["REVIEW"].getFeatures()] == ["residual_exceeds_budget"]
    return scene, res


def copy_layer(layer, name, accept_type=None, change=None):
    """A memory copy of ``layer`` named ``name``; ``accept_type`` ("string") retypes accept; ``change(attrs)``
    edits each row's attribute dict."""
    from gcp_detect.processing.features import FIELD_TYPES
    from qgis.core import QgsFeature, QgsField, QgsFields, QgsVectorLayer

    copy = QgsVectorLayer(f"Point?crs={layer.crs().authid()}", name, "memory")
    fields = QgsFields()
    for f in layer.fields():
        fields.append(QgsField(f.name(), FIELD_TYPES["str"]) if f.name() == "accept" and accept_type else QgsField(f))
    copy.dataProvider().addAttributes(list(fields))
    copy.updateFields()
    feats = []
    for src in layer.getFeatures():
        attrs = {n: src[n] for n in layer.fields().names()}
        if change is not None:
            change(attrs)
        feat = QgsFeature(copy.fields())
        feat.setAttributes([attrs[n] for n in copy.fields().names()])
        feat.setGeometry(src.geometry())
        feats.append(feat)
    assert copy.dataProvider().addFeatures(feats)[0]
    return copy


def refused(alg, params, *needles):
    from qgis.core import QgsProcessingException

    import processing

    with pytest.raises(QgsProcessingException) as err:
        processing.run(alg, params)
    message = str(err.value)
    assert "Traceback" not in message and "\n" not in message, message
    for needle in needles:
        assert needle in message, message
    return message


def test_review_given_as_validated_is_refused_by_exportmarkers(gcp_provider, run, tmp_path):
    _, res = run
    review = copy_layer(res["REVIEW"], "Markers for review")
    refused("gcp:exportmarkers", {"VALIDATED": review, "FORMAT": 0, "OUTPUT": str(tmp_path / "gcp_list.txt"),
                                  "AUDIT_JSON": str(tmp_path / "e.json")},
            "layer 'Markers for review' (VALIDATED)", "1 review row nobody accepted",
            "P0, residual_exceeds_budget", "nothing was written")
    assert list(tmp_path.iterdir()) == []


def test_review_given_as_validated_is_refused_by_accuracyreport(gcp_provider, run, tmp_path):
    _, res = run
    review = copy_layer(res["REVIEW"], "Markers for review")
    refused("gcp:accuracyreport", {"VALIDATED": review, "OUTPUT": str(tmp_path / "report.html")},
            "layer 'Markers for review' (VALIDATED)", "review row nobody accepted")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("alg", ["gcp:exportmarkers", "gcp:accuracyreport"])
def test_a_layer_without_status_and_accept_is_refused(gcp_provider, run, tmp_path, alg):
    from qgis.core import QgsVectorLayer

    _, res = run
    plain = copy_layer(res["VALIDATED"], "survey points")
    bare = QgsVectorLayer("Point?crs=EPSG:32633&field=gcp_name:string&field=file:string", "survey points", "memory")
    bare.dataProvider().addFeatures(list(plain.getFeatures()))
    params = {"VALIDATED": bare, "OUTPUT": str(tmp_path / ("out.html" if "report" in alg else "gcp_list.txt"))}
    if alg == "gcp:exportmarkers":
        params["AUDIT_JSON"] = str(tmp_path / "e.json")
    refused(alg, params, "layer 'survey points' (VALIDATED): no 'status' and no 'accept' field")
    assert list(tmp_path.iterdir()) == []


def test_accept_written_as_text_false_is_not_a_tick(gcp_provider, run, tmp_path):
    """A REVIEW layer kept as text (a CSV, a spreadsheet round trip) holds 'false': that is no decision to export."""
    scene, res = run
    review = copy_layer(res["REVIEW"], "review as text", accept_type="string",
                        change=lambda a: a.update(accept="false"))
    out = tmp_path / "gcp_list.txt"
    import processing

    processing.run("gcp:exportmarkers", {"VALIDATED": res["VALIDATED"], "REVIEW": review, "FORMAT": 0,
                                         "OUTPUT": str(out), "AUDIT_JSON": str(tmp_path / "e.json")})
    names = [line.split()[6] for line in out.read_text().splitlines()[1:]]
    assert "P0" not in names and len(names) == len(scene.targets) - 1


def test_accept_written_as_text_true_is_a_tick(gcp_provider, run, tmp_path):
    scene, res = run
    review = copy_layer(res["REVIEW"], "review as text", accept_type="string", change=lambda a: a.update(accept="True"))
    out = tmp_path / "gcp_list.txt"
    import processing

    processing.run("gcp:exportmarkers", {"VALIDATED": res["VALIDATED"], "REVIEW": review, "FORMAT": 0,
                                         "OUTPUT": str(out), "AUDIT_JSON": str(tmp_path / "e.json")})
    names = [line.split()[6] for line in out.read_text().splitlines()[1:]]
    assert "P0" in names and len(names) == len(scene.targets)


def test_a_doubtful_accept_is_refused(gcp_provider, run, tmp_path):
    _, res = run
    review = copy_layer(res["REVIEW"], "review as text", accept_type="string", change=lambda a: a.update(accept="ok?"))
    refused("gcp:exportmarkers", {"VALIDATED": res["VALIDATED"], "REVIEW": review, "FORMAT": 0,
                                  "OUTPUT": str(tmp_path / "gcp_list.txt"), "AUDIT_JSON": str(tmp_path / "e.json")},
            "layer 'review as text' (REVIEW), feature", "accept is 'ok?'")
    assert list(tmp_path.iterdir()) == []


def test_a_validated_row_the_operator_unticked_is_left_out(gcp_provider, run, tmp_path):
    scene, res = run

    def reject_p1(attrs):
        if attrs["gcp_name"] == "P1":
            attrs["accept"] = False

    validated = copy_layer(res["VALIDATED"], "validated", change=reject_p1)
    out = tmp_path / "gcp_list.txt"
    import processing

    processing.run("gcp:exportmarkers", {"VALIDATED": validated, "FORMAT": 0, "OUTPUT": str(out),
                                         "AUDIT_JSON": str(tmp_path / "e.json")})
    names = [line.split()[6] for line in out.read_text().splitlines()[1:]]
    assert "P1" not in names and len(names) == len(scene.targets) - 2  # P0 is in review, P1 rejected


def test_an_unknown_status_is_refused(gcp_provider, run, tmp_path):
    _, res = run
    validated = copy_layer(res["VALIDATED"], "edited", change=lambda a: a.update(status="ok"))
    refused("gcp:accuracyreport", {"VALIDATED": validated, "OUTPUT": str(tmp_path / "r.html")},
            "layer 'edited' (VALIDATED), feature", "status is 'ok', neither validated nor review")


def test_one_layer_given_twice_is_refused(gcp_provider, run, tmp_path):
    _, res = run
    refused("gcp:exportmarkers", {"VALIDATED": res["VALIDATED"], "REVIEW": res["VALIDATED"], "FORMAT": 0,
                                  "OUTPUT": str(tmp_path / "g.txt"), "AUDIT_JSON": str(tmp_path / "e.json")},
            "is given as VALIDATED and as REVIEW")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("alg", ["gcp:exportmarkers", "gcp:accuracyreport"])
def test_the_validated_input_preselects_no_layer(gcp_provider, alg):
    """Optional, without a default: the dialog's layer box starts empty instead of on the active layer
    (which may be REVIEW); leaving it empty is refused by name."""
    from gcp_detect.processing.base import FLAG_OPTIONAL
    from qgis.core import QgsApplication

    param = QgsApplication.processingRegistry().algorithmById(alg).parameterDefinition("VALIDATED")
    assert param.defaultValue() is None
    assert param.flags() & FLAG_OPTIONAL


@pytest.mark.parametrize("alg", ["gcp:exportmarkers", "gcp:accuracyreport"])
def test_no_validated_layer_is_refused_by_name(gcp_provider, alg, tmp_path):
    params = {"OUTPUT": str(tmp_path / "out.txt")}
    if alg == "gcp:exportmarkers":
        params["AUDIT_JSON"] = str(tmp_path / "e.json")
    refused(alg, params, "VALIDATED: no layer given")


WIDGET_SCRIPT = """
import sys
sys.path.insert(0, sys.argv[1])
from qgis.core import QgsApplication, QgsProcessingContext, QgsProject, QgsVectorLayer
app = QgsApplication([], True)
app.initQgis()
from qgis.gui import QgsGui, QgsProcessingGui
from gcp_detect.processing.provider import GcpProvider
provider = GcpProvider()
QgsApplication.processingRegistry().addProvider(provider)
review = QgsVectorLayer("Point?crs=EPSG:32633&field=status:string&field=accept:boolean", "Markers for review", "memory")
QgsProject.instance().addMapLayer(review)
for alg_id in ("gcp:accuracyreport", "gcp:exportmarkers"):
    param = QgsApplication.processingRegistry().algorithmById(alg_id).parameterDefinition("VALIDATED")
    wrapper = QgsGui.processingGuiRegistry().createParameterWidgetWrapper(param, QgsProcessingGui.WidgetType.Standard)
    context = QgsProcessingContext()
    context.setProject(QgsProject.instance())
    widget = wrapper.createWrappedWidget(context)
    wrapper.setParameterValue(param.defaultValueForGui(), context)
    print(alg_id, repr(wrapper.parameterValue()))
QgsProject.instance().removeAllMapLayers()
"""


def test_the_dialogs_start_without_a_validated_layer(tmp_path):
    """The algorithm dialog's widget (a GUI application, in its own process): with only a REVIEW layer in
    the project, VALIDATED stays empty instead of taking it."""
    import os
    import subprocess
    import sys

    from .conftest import ROOT

    script = tmp_path / "widget.py"
    script.write_text(WIDGET_SCRIPT, encoding="utf-8")
    env = dict(os.environ, QT_QPA_PLATFORM="offscreen")
    proc = subprocess.run([sys.executable, str(script), os.path.join(ROOT, "build", "pkgroot")], env=env,
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-2000:]
    lines = [line for line in proc.stdout.splitlines() if line.startswith("gcp:")]
    assert lines == ["gcp:accuracyreport None", "gcp:exportmarkers None"], proc.stdout
