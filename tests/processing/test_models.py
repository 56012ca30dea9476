"""The shipped models (resources/models/*.model3): in the toolbox, valid in the modeler, carrying the
survey inputs, and running."""

import glob
import json
import os

import pytest

from .conftest import ROOT, write_survey

MODELS = sorted(glob.glob(os.path.join(ROOT, "resources", "models", "*.model3")))


def test_there_are_models():
    assert [os.path.basename(m) for m in MODELS] == ["detect_and_verify.model3"]


@pytest.mark.parametrize("path", MODELS, ids=os.path.basename)
def test_each_model_is_in_the_toolbox_and_valid(gcp_provider, path):
    """validate() is what the modeler shows: no issue at all (no 'Parameter TARGET_TYPE is mandatory')."""
    from gcp_detect.processing.provider import model_id
    from qgis.core import QgsApplication, QgsProcessingModelAlgorithm

    alg = QgsApplication.processingRegistry().algorithmById(f"gcp:{model_id(path)}")
    assert alg is not None and alg.provider() is gcp_provider
    assert alg.validate() == (True, [])
    loose = QgsProcessingModelAlgorithm()  # as the modeler opens the file
    assert loose.fromFile(path)
    assert loose.validate() == (True, [])
    assert alg.svgIconPath().endswith("model.svg") and "ground control" in alg.tags()


def test_detect_and_verify_carries_the_survey(gcp_provider):
    from qgis.core import QgsApplication

    alg = QgsApplication.processingRegistry().algorithmById("gcp:detectandverify")
    names = {p.name() for p in alg.parameterDefinitions()}
    assert {"INPUT", "TEMPLATE", "TARGET_TYPE", "TARGET_SIZE", "GCPS", "GCPS_CRS", "GCPS_LAYER", "GCPS_NAME_FIELD",
            "HEIGHTS", "MAX_RESIDUAL_M"} <= names
    detect = alg.childAlgorithm("detect")
    budget = detect.parameterSources()["RESIDUAL_BUDGET_M"][0]
    assert budget.parameterName() == "MAX_RESIDUAL_M"  # one budget: the detect step's and the verify step's
    assert detect.parameterSources()["GCPS"][0].parameterName() == "GCPS"


def test_detect_and_verify_runs_with_a_survey(gcp_provider, scenes, tmp_path):
    """A surveyed run through the model: P0 surveyed 20 cm off goes to review for the model's budget, the
    rest is validated and tied, and the verify step passes."""
    import processing

    scene = scenes["utm"]
    write_survey(scene, tmp_path / "gcps.csv")
    res = processing.run("gcp:detectandverify", {
        "INPUT": [scene.path], "TEMPLATE": scenes["template"], "GCPS": str(tmp_path / "gcps.csv"),
        "GCPS_CRS": "EPSG:32633", "HEIGHTS": "orthometric", "MAX_RESIDUAL_M": 0.1,
        "detect:VALIDATED": "TEMPORARY_OUTPUT", "detect:REVIEW": "TEMPORARY_OUTPUT",
        "detect:MISSING": "TEMPORARY_OUTPUT", "detect:AUDIT_JSON": str(tmp_path / "a.json"),
        "detect:CSV": str(tmp_path / "a.csv"),
    })
    n = len(scene.targets)
    assert res["verify:SUMMARY"].startswith(f"OK: {n - 1} validated markers in EPSG:32633")
    audit = json.loads((tmp_path / "a.json").read_text())
    assert audit["parameters"]["control"]["residual_budget_m"] == 0.1
    review = [f for f in audit["detections"] if f["status"] == "review"]
    assert [(d["gcp_name"], d["reason"]) for d in review] == [("P0", "residual_exceeds_budget")]
