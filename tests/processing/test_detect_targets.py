"""gcp:detecttargets through processing.run: accuracy, outputs, CRS handling, errors, styling."""

import json
import os

import pytest

from .conftest import TILING, layer_pixels


def run(params, context=None, feedback=None):
    import processing

    return processing.run("gcp:detecttargets", params, context=context, feedback=feedback)


def base_params(scene, template, tmp_path, **extra):
    params = {
        "INPUT": [scene.path], "TEMPLATE": template,
        "VALIDATED": "TEMPORARY_OUTPUT", "REVIEW": "TEMPORARY_OUTPUT",
        "AUDIT_JSON": str(tmp_path / "audit.json"), "CSV": str(tmp_path / "export.csv"), **TILING,
    }
    params.update(extra)
    return params


def test_temporary_outputs_accuracy(gcp_provider, scenes, tmp_path):
    scene = scenes["utm"]
    res = run(base_params(scene, scenes["template"], tmp_path))
    validated, review = res["VALIDATED"], res["REVIEW"]
    recall, false_hits, rmse = scene.score(layer_pixels(validated))
    assert recall >= 0.95 and false_hits == 0 and rmse <= 0.5
    assert validated.crs().authid() == "EPSG:32633" == res["TARGET_CRS_USED"]
    assert res["VALIDATED_COUNT"] == validated.featureCount() == len(scene.targets)
    assert res["REVIEW_COUNT"] == review.featureCount()
    for f in validated.getFeatures():
        assert f["status"] == "validated"
        p = f.geometry().asPoint()
        assert (p.x(), p.y()) == pytest.approx((f["projected_x"], f["projected_y"]))
    audit = json.loads((tmp_path / "audit.json").read_text())
    assert audit["summary"]["counts"]["validated"] == validated.featureCount()
    assert audit["versions"]["qgis"]
    assert audit["summary"]["residuals"]["mean_m"] is None
    assert (tmp_path / "export.csv").read_text().count("\n") == validated.featureCount() + 1


def test_geopackage_outputs(gcp_provider, scenes, tmp_path):
    from qgis.core import QgsVectorLayer

    gpkg = tmp_path / "markers.gpkg"
    res = run(base_params(scenes["utm"], scenes["template"], tmp_path,
                          VALIDATED=str(gpkg), REVIEW=str(tmp_path / "review.gpkg")))
    assert os.path.isfile(gpkg)
    layer = QgsVectorLayer(res["VALIDATED"], "v", "ogr")
    assert layer.isValid()
    assert layer.featureCount() == len(scenes["utm"].targets)
    assert layer.crs().authid() == "EPSG:32633"
    names = layer.fields().names()
    for field in ("pixel_x", "pixel_y", "score", "scale", "template", "status", "reason", "residual_m", "accept"):
        assert field in names
    # unknown residuals stay NULL in the GeoPackage, never 0.0
    assert all(f["residual_m"] is None or str(f["residual_m"]) == "NULL" for f in layer.getFeatures())


def test_wgs84_raster_exported_in_utm(gcp_provider, scenes, tmp_path):
    scene = scenes["wgs84"]
    res = run(base_params(scene, scenes["template"], tmp_path))
    assert res["TARGET_CRS_USED"] == "EPSG:32633"
    layer = res["VALIDATED"]
    assert layer.crs().authid() == "EPSG:32633"
    recall, false_hits, _ = scene.score(layer_pixels(layer))
    assert recall >= 0.95 and false_hits == 0
    xs = [f.geometry().asPoint().x() for f in layer.getFeatures()]
    assert all(400000 < x < 600000 for x in xs)  # UTM eastings, not degrees


def test_raster_without_georeference_goes_to_review(gcp_provider, scenes, tmp_path):
    scene = scenes["plain"]
    res = run(base_params(scene, scenes["template"], tmp_path))
    assert res["VALIDATED_COUNT"] == 0
    review = res["REVIEW"]
    recall, _, _ = scene.score(layer_pixels(review))
    assert recall >= 0.95
    for f in review.getFeatures():
        assert f["reason"] == "no_georeference"
        p = f.geometry().asPoint()
        assert (p.x(), p.y()) == pytest.approx((f["pixel_x"], -f["pixel_y"]))


def test_aoi_sends_outside_markers_to_review(gcp_provider, scenes, tmp_path):
    from qgis.core import QgsFeature, QgsGeometry, QgsVectorLayer

    # the left half of the UTM scene (x from 500000 to 500000 + 640 px * 0.02 m)
    aoi = QgsVectorLayer("Polygon?crs=EPSG:32633", "aoi", "memory")
    f = QgsFeature()
    f.setGeometry(QgsGeometry.fromWkt("POLYGON((500000 4999970, 500012.8 4999970, 500012.8 5000000, "
                                      "500000 5000000, 500000 4999970))"))
    aoi.dataProvider().addFeatures([f])
    res = run(base_params(scenes["utm"], scenes["template"], tmp_path, AOI=aoi))
    left = layer_pixels(res["VALIDATED"])
    assert left and all(x < 640 for x, _ in left)
    outside = [(f["pixel_x"], f["pixel_y"]) for f in res["REVIEW"].getFeatures() if f["reason"] == "outside_aoi"]
    assert outside and all(x > 640 for x, _ in outside)
    recall, _, _ = scenes["utm"].score(left + outside)
    assert recall == 1.0  # every target is either validated inside or in review outside


@pytest.mark.parametrize("change, words", [
    ({"TEMPLATE": "/nonexistent/template.png"}, ["/nonexistent/template.png", "not found"]),
    ({"OVERLAP": 20}, ["overlap 20", "footprint"]),
    ({"TARGET_CRS": "EPSG:4326"}, ["geographic"]),
    ({"SCALES": "1.0,big"}, ["scales"]),
])
def test_engine_errors_become_processing_exceptions(gcp_provider, scenes, tmp_path, change, words):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException) as err:
        run(base_params(scenes["utm"], scenes["template"], tmp_path, **change))
    message = str(err.value)
    assert all(w in message for w in words), message
    assert "Traceback" not in message
    assert not (tmp_path / "audit.json").exists()


def test_cancel_leaves_no_output(gcp_provider, scenes, tmp_path):
    from qgis.core import QgsProcessingException, QgsProcessingFeedback

    feedback = QgsProcessingFeedback()
    feedback.cancel()
    with pytest.raises(QgsProcessingException, match="cancelled"):
        run(base_params(scenes["utm"], scenes["template"], tmp_path), feedback=feedback)
    assert not (tmp_path / "audit.json").exists() and not (tmp_path / "export.csv").exists()


def test_loaded_layers_are_styled(gcp_provider, scenes, tmp_path, qgis_iface):
    from qgis.core import QgsProject

    import processing

    params = base_params(scenes["utm"], scenes["template"], tmp_path)
    res = processing.runAndLoadResults("gcp:detecttargets", params)
    project = QgsProject.instance()
    try:
        validated = project.mapLayer(res["VALIDATED"])
        review = project.mapLayer(res["REVIEW"])
        assert validated is not None and review is not None
        assert validated.renderer().symbol().symbolLayer(0).strokeColor().name() == "#1a9641"
        assert review.renderer().symbol().symbolLayer(0).strokeColor().name() == "#d7191c"
        assert validated.labelsEnabled() and review.labelsEnabled()
    finally:
        project.removeAllMapLayers()


def test_builtin_target_in_metres_needs_no_template(gcp_provider, scenes, tmp_path):
    scene = scenes["utm"]  # 40 px targets at 0.02 m per pixel: 0.8 m
    res = run(base_params(scene, None, tmp_path, TEMPLATE=None, TARGET_TYPE=0, TARGET_SIZE=0.8, TARGET_SIZE_UNIT=1))
    recall, false_hits, rmse = scene.score(layer_pixels(res["VALIDATED"]))
    assert recall >= 0.95 and false_hits == 0 and rmse <= 0.1
    scales = [f["scale"] for f in res["VALIDATED"].getFeatures()]
    assert all(abs(s - 1.0) < 0.1 for s in scales)  # relative to the expected 0.8 m


def test_builtin_target_without_size_is_refused(gcp_provider, scenes, tmp_path):
    from qgis.core import QgsProcessingException

    with pytest.raises(QgsProcessingException, match="needs a size"):
        run(base_params(scenes["utm"], None, tmp_path, TEMPLATE=None, TARGET_TYPE=0))


def test_make_target_writes_a_usable_template(gcp_provider, scenes, tmp_path):
    import processing

    out = tmp_path / "target.png"
    res = processing.run("gcp:maketarget", {"TARGET_TYPE": 0, "SIZE_PX": 40, "OUTPUT": str(out)})
    assert res["OUTPUT"] == str(out) and out.is_file()
    found = run(base_params(scenes["utm"], str(out), tmp_path))
    recall, false_hits, _ = scenes["utm"].score(layer_pixels(found["VALIDATED"]))
    assert recall >= 0.95 and false_hits == 0


def test_coded_targets_through_processing(gcp_provider, tmp_path):
    from gcp_detect.gcp_plugin import synthetic
    from gcp_detect.gcp_plugin.synthetic import Shape
    from gcp_detect.processing.params import TARGET_TYPES

    markers = [Shape(f"apriltag_36h11:{i}", 150.0 + 300 * i, 200.0, 120, 30.0 * i) for i in range(3)]
    path = str(tmp_path / "coded.tif")
    synthetic.render_orthophoto(path, 1000, 400, markers, seed=4)
    assert TARGET_TYPES.index("apriltag_36h11") == 10  # the released index, as old scripts give it
    res = run({"INPUT": [path], "TARGET_TYPE": 10, "GCP_PATTERN": "T{id}",
               "VALIDATED": "TEMPORARY_OUTPUT", "REVIEW": "TEMPORARY_OUTPUT",
               "AUDIT_JSON": str(tmp_path / "a.json"), "CSV": str(tmp_path / "a.csv")})
    names = sorted(f["gcp_name"] for f in res["VALIDATED"].getFeatures())
    assert names == ["T0", "T1", "T2"]


@pytest.mark.parametrize("suffix", [".png", ".tif"])
def test_make_target_in_print_size_and_dpi(gcp_provider, tmp_path, suffix):
    """60 mm at 254 DPI is 600 px (+ 5 mm margins, 50 px each), the DPI is in the file, and a folder that does
    not exist yet is created."""
    import struct
    import warnings

    import cv2
    import rasterio
    import rasterio.errors

    import processing

    out = tmp_path / "new" / f"target{suffix}"
    res = processing.run("gcp:maketarget", {"TARGET_TYPE": "cross", "PRINT_SIZE": 60, "PRINT_MARGIN": 5,
                                            "PRINT_UNIT": "mm", "DPI": 254, "OUTPUT": str(out)})
    assert res["SIZE_PX_USED"] == 600
    img = cv2.imread(str(out), cv2.IMREAD_UNCHANGED)
    assert img.shape == (700, 700)
    if suffix == ".png":  # the pHYs chunk: pixels per metre, unit 1 (metre)
        data = out.read_bytes()
        at = data.index(b"pHYs")
        assert data.index(b"IDAT") > at
        assert struct.unpack(">IIB", data[at + 4:at + 13]) == (10000, 10000, 1)  # 254 DPI = 10000 px/m
    else:
        with warnings.catch_warnings():  # a print image has no georeference
            warnings.simplefilter("ignore", rasterio.errors.NotGeoreferencedWarning)
            with rasterio.open(out) as ds:
                tags = ds.tags()
        assert float(tags["TIFFTAG_XRESOLUTION"]) == 254 and tags["TIFFTAG_RESOLUTIONUNIT"].startswith("2")


def test_make_target_print_size_in_inches(gcp_provider, tmp_path):
    import processing

    res = processing.run("gcp:maketarget", {"PRINT_SIZE": 2, "PRINT_UNIT": "in", "DPI": 100,
                                            "OUTPUT": str(tmp_path / "t.png")})
    assert res["SIZE_PX_USED"] == 200


def test_loaded_layers_carry_the_run_in_their_names(gcp_provider, scenes, tmp_path, qgis_iface):
    """Two runs' layers can be told apart: each name has the project id and the input's name."""
    from qgis.core import QgsProject

    import processing

    params = base_params(scenes["utm"], scenes["template"], tmp_path, PROJECT_ID="blockA")
    res = processing.runAndLoadResults("gcp:detecttargets", params)
    project = QgsProject.instance()
    try:
        names = {k: project.mapLayer(res[k]).name() for k in ("VALIDATED", "REVIEW")}
        assert names == {"VALIDATED": "Validated markers (blockA utm)", "REVIEW": "Markers for review (blockA utm)"}
    finally:
        project.removeAllMapLayers()


def test_user_defined_survey_crs_reaches_the_engine(gcp_provider, scenes, tmp_path):
    """A GCPS_CRS that QGIS knows only as a user CRS (USER:n, no EPSG code) reaches the engine as its
    definition, not as the bare id pyproj cannot read: the survey in it ties to the markers."""
    from pyproj import Transformer
    from qgis.core import QgsApplication, QgsCoordinateReferenceSystem

    from .conftest import write_survey

    proj = "+proj=tmerc +lat_0=0 +lon_0=15 +k=1 +x_0=400000 +y_0=0 +datum=WGS84 +units=m +no_defs"
    user = QgsCoordinateReferenceSystem.fromProj(proj)
    assert user.isValid() and not user.authid().upper().startswith("EPSG:")
    if not user.authid():  # not saved by an earlier run in this profile
        QgsApplication.createDatabase()  # the test profile's user CRS database (qgis.db), if not there yet
        srsid = user.saveAsUserCrs("gcp detect test survey CRS")
        assert srsid > 0, "the user CRS database is not writable"
        user = QgsCoordinateReferenceSystem(f"USER:{srsid}")
    assert user.isValid() and user.authid().startswith("USER:")
    plain = write_survey(scenes["utm"], tmp_path / "utm.csv")
    to_user = Transformer.from_crs("EPSG:32633", proj, always_xy=True)
    rows = plain.read_text(encoding="utf-8").splitlines()
    out = [rows[0]]
    for row in rows[1:]:
        name, e, n, h = row.split(",")
        x, y = to_user.transform(float(e), float(n))
        out.append(f"{name},{x:.4f},{y:.4f},{h}")
    survey = tmp_path / "user.csv"
    survey.write_text("\n".join(out) + "\n", encoding="utf-8")
    res = run(base_params(scenes["utm"], scenes["template"], tmp_path, GCPS=str(survey), GCPS_CRS=user.authid(),
                          MISSING="TEMPORARY_OUTPUT"))
    names = {f["gcp_name"] for f in res["VALIDATED"].getFeatures()}
    assert names == {f"P{k}" for k in range(1, len(scenes["utm"].targets))}
    assert all(f["residual_m"] < 0.01 for f in res["VALIDATED"].getFeatures())


class _RefusingSink:
    """A feature sink that refuses every feature, as a full disk or a locked file does."""

    def __init__(self, sink):
        self.sink = sink

    def addFeature(self, feature, flags=None):  # noqa: N802 (QGIS's name)
        return False

    def lastError(self):  # noqa: N802 (QGIS's name)
        return "disk full (test)"


def test_missing_layer_write_failure_fails_the_run(gcp_provider, scenes, tmp_path, monkeypatch):
    """A MISSING point the sink refuses stops the run with a message, as for VALIDATED and REVIEW."""
    from gcp_detect.processing.detect_targets import DetectTargetsAlgorithm
    from qgis.core import QgsProcessingException

    from .conftest import write_survey

    survey = write_survey(scenes["utm"], tmp_path / "gcps.csv", ["GONE,500003.0000,4999997.0000,199"])
    real = DetectTargetsAlgorithm.parameterAsSink

    def sink_for(self, parameters, name, *args):
        sink, dest = real(self, parameters, name, *args)
        return (_RefusingSink(sink) if name == "MISSING" else sink), dest

    monkeypatch.setattr(DetectTargetsAlgorithm, "parameterAsSink", sink_for)
    with pytest.raises(QgsProcessingException, match="could not write a point to MISSING: disk full"):
        run(base_params(scenes["utm"], scenes["template"], tmp_path, GCPS=str(survey), GCPS_CRS="EPSG:32633",
                        MISSING="TEMPORARY_OUTPUT"))
