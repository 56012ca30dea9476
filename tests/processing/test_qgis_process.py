"""The packaged zip, unzipped into a fresh profile, run headless by qgis_process; and the model."""

import json
import os
import zipfile

import pytest

from .conftest import ROOT, TILING

MODEL = os.path.join(ROOT, "resources", "models", "detect_and_verify.model3")


def test_zip_layout(qgis_process_runner):
    with zipfile.ZipFile(qgis_process_runner.zip) as zf:
        names = zf.namelist()
    assert all(n.startswith("gcp_detect/") for n in names)
    for needed in ("metadata.txt", "__init__.py", "LICENSE", "processing/provider.py", "gcp_plugin/pipeline.py",
                   "resources/styles/validated.qml", "resources/models/detect_and_verify.model3",
                   "resources/icons/detecttargets.svg", "resources/icons/model.svg", "gcp_plugin/control.py"):
        assert f"gcp_detect/{needed}" in names
    for dev in ("tests/", "tools/", "Makefile", ".ci/", ".git", "__pycache__", "build/", ".venv"):
        assert not any(dev in n for n in names), dev


def test_detect_through_qgis_process(qgis_process_runner, scenes, tmp_path):
    from qgis.core import QgsVectorLayer

    scene = scenes["utm"]
    proc, payload = qgis_process_runner.run(
        "gcp:detecttargets", INPUT=scene.path, TEMPLATE=scenes["template"],
        VALIDATED=tmp_path / "v.gpkg", REVIEW=tmp_path / "r.gpkg", AUDIT_JSON=tmp_path / "a.json",
        CSV=tmp_path / "a.csv", **TILING,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    results = payload["results"]
    assert results["TARGET_CRS_USED"] == "EPSG:32633"
    layer = QgsVectorLayer(str(tmp_path / "v.gpkg"), "v", "ogr")
    recall, false_hits, rmse = scene.score([(f["pixel_x"], f["pixel_y"]) for f in layer.getFeatures()])
    assert recall >= 0.95 and false_hits == 0 and rmse <= 0.5
    assert results["VALIDATED_COUNT"] == layer.featureCount()
    audit = json.loads((tmp_path / "a.json").read_text())
    assert audit["versions"]["qgis"].startswith("3.")


def test_bad_input_is_one_message(qgis_process_runner, scenes, tmp_path):
    proc, _ = qgis_process_runner.run(
        "gcp:detecttargets", INPUT=scenes["utm"].path, TEMPLATE=tmp_path / "missing.png",
        VALIDATED=tmp_path / "v.gpkg", REVIEW=tmp_path / "r.gpkg", AUDIT_JSON=tmp_path / "a.json",
        CSV=tmp_path / "a.csv",
    )
    assert proc.returncode != 0
    assert "missing.png: template file not found" in proc.stdout + proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr
    assert not (tmp_path / "a.json").exists()


@pytest.fixture(scope="module")
def model_run(qgis_process_runner, scenes, tmp_path_factory):
    out = tmp_path_factory.mktemp("model")
    params = {"INPUT": scenes["utm"].path, "TEMPLATE": scenes["template"], "MAX_RESIDUAL_M": 0.05,
              "detect:VALIDATED": out / "v.gpkg", "detect:REVIEW": out / "r.gpkg",
              "detect:AUDIT_JSON": out / "a.json", "detect:CSV": out / "a.csv"}
    return qgis_process_runner.run(MODEL, **params), out


def test_model_detect_then_verify(model_run):
    (proc, payload), out = model_run
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert payload["results"]["verify:SUMMARY"].startswith("OK: 8 validated markers in EPSG:32633")
    assert (out / "a.json").is_file() and (out / "v.gpkg").is_file()


def test_model_fails_when_verification_fails(qgis_process_runner, scenes, tmp_path):
    # a raster without georeference exports nothing, so the verify step must stop the model
    proc, _ = qgis_process_runner.run(
        MODEL, INPUT=scenes["plain"].path, TEMPLATE=scenes["template"],
        **{"detect:VALIDATED": tmp_path / "v.gpkg", "detect:REVIEW": tmp_path / "r.gpkg",
           "detect:AUDIT_JSON": tmp_path / "a.json", "detect:CSV": tmp_path / "a.csv"},
    )
    assert proc.returncode != 0
    assert "no marker was exported" in proc.stdout + proc.stderr


@pytest.fixture(scope="module")
def crosses(tmp_path_factory):
    """Three turned white crosses (40 px) on a 640 px EPSG:32633 orthophoto."""
    from gcp_detect.gcp_plugin import synthetic
    from gcp_detect.gcp_plugin.synthetic import Shape

    path = tmp_path_factory.mktemp("crosses") / "crosses.tif"
    shapes = [Shape("cross", 150.3, 160.7, 40, 20.0), Shape("cross", 480.6, 170.2, 40),
              Shape("cross", 300.5, 470.4, 40, -35.0)]
    synthetic.render_orthophoto(str(path), 640, 640, shapes, seed=3, crs="EPSG:32633")
    return str(path)


@pytest.mark.parametrize("value", ["cross", "3"])
def test_target_type_by_name_or_released_index(qgis_process_runner, crosses, tmp_path, value):
    """TARGET_TYPE=cross (the option string); 3, its index in 0.1.0, still means cross. The outputs go into
    folders that do not exist yet: they are created."""
    out = tmp_path / "new" / "run"
    proc, payload = qgis_process_runner.run(
        "gcp:detecttargets", INPUT=crosses, TARGET_TYPE=value, TARGET_SIZE=40, VALIDATED=out / "v.gpkg",
        REVIEW=out / "r.gpkg", AUDIT_JSON=out / "a.json", CSV=out / "a.csv")
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert payload["results"]["VALIDATED_COUNT"] == 3
    audit = json.loads((out / "a.json").read_text())
    assert [t["name"] for t in audit["parameters"]["templates"]] == ["cross"]


def test_an_unknown_target_type_names_the_options(qgis_process_runner, crosses, tmp_path):
    proc, _ = qgis_process_runner.run(
        "gcp:detecttargets", INPUT=crosses, TARGET_TYPE="crosss", VALIDATED=tmp_path / "v.gpkg",
        REVIEW=tmp_path / "r.gpkg", AUDIT_JSON=tmp_path / "a.json", CSV=tmp_path / "a.csv")
    assert proc.returncode != 0
    assert "TARGET_TYPE: 'crosss' is not one of checkerboard, checkerboard_border, cross_square, cross, ring" in \
        proc.stdout + proc.stderr
    assert "Traceback" not in proc.stdout + proc.stderr and not (tmp_path / "a.json").exists()


def test_the_model_from_the_toolbox_by_id(qgis_process_runner, crosses, tmp_path):
    """The shipped model is an algorithm of the provider (gcp:detectandverify) and takes enum names."""
    proc, payload = qgis_process_runner.run(
        "gcp:detectandverify", INPUT=crosses, TARGET_TYPE="cross", TARGET_SIZE=40, TARGET_SIZE_UNIT="px",
        **{"detect:VALIDATED": tmp_path / "v.gpkg", "detect:REVIEW": tmp_path / "r.gpkg",
           "detect:AUDIT_JSON": tmp_path / "a.json", "detect:CSV": tmp_path / "a.csv"})
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    assert payload["results"]["verify:SUMMARY"].startswith("OK: 3 validated markers in EPSG:32633")
