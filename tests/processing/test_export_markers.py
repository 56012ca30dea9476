"""The review loop: detect with a survey, correct and accept in the REVIEW layer, export markers."""

import json

import pytest

from .conftest import TILING, write_survey

PIXEL_M = 0.02
ORIGIN = (500000.0, 5000000.0)


@pytest.fixture
def surveyed_run(gcp_provider, scenes, tmp_path):
    import processing

    scene = scenes["utm"]
    survey = tmp_path / "gcps.csv"
    write_survey(scene, survey, [f"GONE,{ORIGIN[0] + 3:.4f},{ORIGIN[1] - 3:.4f},199"])
    res = processing.run("gcp:detecttargets", {
        "INPUT": [scene.path], "TEMPLATE": scenes["template"], "GCPS": str(survey), "GCPS_CRS": "EPSG:32633",
        "HEIGHTS": 2, "VALIDATED": "TEMPORARY_OUTPUT", "REVIEW": "TEMPORARY_OUTPUT", "MISSING": "TEMPORARY_OUTPUT",
        "AUDIT_JSON": str(tmp_path / "a.json"), "CSV": str(tmp_path / "a.csv"), **TILING,
    })
    return scene, res


def test_detect_with_survey_names_markers_and_lists_missing(surveyed_run):
    scene, res = surveyed_run
    names = {f["gcp_name"] for f in res["VALIDATED"].getFeatures()}
    assert names == {f"P{k}" for k in range(1, len(scene.targets))}
    (p0,) = [f for f in res["REVIEW"].getFeatures() if f["gcp_name"] == "P0"]
    assert p0["reason"] == "residual_exceeds_budget" and p0["residual_m"] == pytest.approx(0.2, abs=0.01)
    assert [f["gcp_name"] for f in res["MISSING"].getFeatures()] == ["GONE"]
    assert all(f["residual_m"] < 0.01 for f in res["VALIDATED"].getFeatures())


def test_operator_correction_is_exported_and_audited(surveyed_run, tmp_path):
    from qgis.core import QgsGeometry, QgsPointXY

    import processing

    scene, res = surveyed_run
    review = res["REVIEW"]
    (p0,) = [f for f in review.getFeatures() if f["gcp_name"] == "P0"]
    # the operator decides the survey is right: moves the marker onto it and accepts it
    review.startEditing()
    review.changeGeometry(p0.id(), QgsGeometry.fromPointXY(QgsPointXY(p0["survey_x"], p0["survey_y"])))
    review.changeAttributeValue(p0.id(), review.fields().indexFromName("accept"), True)
    review.changeAttributeValue(p0.id(), review.fields().indexFromName("note"), "survey checked, target moved")
    assert review.commitChanges()
    out = tmp_path / "gcp_list.txt"
    audit = tmp_path / "export.json"
    processing.run("gcp:exportmarkers", {"VALIDATED": res["VALIDATED"], "REVIEW": review, "FORMAT": 0,
                                         "OUTPUT": str(out), "AUDIT_JSON": str(audit)})
    lines = out.read_text().splitlines()
    assert lines[0] == "EPSG:32633" and len(lines) == 1 + len(scene.targets)
    p0_line = [line.split() for line in lines[1:] if line.split()[6] == "P0"][0]
    # the pixel went back through the inverse geotransform: 20 cm = 10 px east of the true centre
    # (ODM's image coordinates put pixel centres at whole numbers: engine = written + 0.5)
    assert float(p0_line[3]) + 0.5 == pytest.approx(scene.targets[0].x + 10.0, abs=0.01)
    assert float(p0_line[4]) + 0.5 == pytest.approx(scene.targets[0].y, abs=0.01)
    doc = json.loads(audit.read_text())
    (decision,) = [d for d in doc["decisions"] if d["gcp_name"] == "P0"]
    assert decision["accept"] and decision["note"] == "survey checked, target moved"
    assert decision["moved_m"] == pytest.approx(0.2, abs=0.01) and decision["residual_m"] < 1e-6
    assert decision["by"] and decision["at"]
    verified = processing.run("gcp:verifyrun", {"AUDIT_JSON": str(audit)})
    assert verified["SUMMARY"].startswith(f"OK: {len(scene.targets)} validated markers")


def test_two_file_formats_write_into_a_folder(surveyed_run, tmp_path):
    import processing

    _, res = surveyed_run
    folder = tmp_path / "metashape"
    processing.run("gcp:exportmarkers", {"VALIDATED": res["VALIDATED"], "FORMAT": 1, "PROJECT_ID": "blk",
                                         "OUTPUT": str(folder), "AUDIT_JSON": str(tmp_path / "e.json")})
    assert (folder / "blk_metashape_reference.csv").is_file() and (folder / "blk_metashape_projections.csv").is_file()


def test_accuracy_report_page(surveyed_run, tmp_path):
    import processing

    _, res = surveyed_run
    out = tmp_path / "report.html"
    processing.run("gcp:accuracyreport", {"VALIDATED": res["VALIDATED"], "REVIEW": res["REVIEW"],
                                          "OUTPUT": str(out)})
    html = out.read_text(encoding="utf-8")
    assert "NSSDA" in html and "P1" in html
    assert list(tmp_path.glob("report_*.png"))


def test_nothing_to_export_is_refused_before_anything_is_written(surveyed_run, tmp_path):
    """A VALIDATED layer without control (every marker rejected by the operator) and no accepted review
    row: one message saying so, no folder made and no audit written."""
    from qgis.core import QgsProcessingException

    import processing

    _, res = surveyed_run
    validated = res["VALIDATED"]
    validated.startEditing()
    index = validated.fields().indexOf("accept")
    for f in validated.getFeatures():
        validated.changeAttributeValue(f.id(), index, False)
    assert validated.commitChanges()
    out = tmp_path / "control"
    with pytest.raises(QgsProcessingException, match="no marker to export: .* no validated marker"):
        processing.run("gcp:exportmarkers", {"VALIDATED": validated, "FORMAT": "metashape", "OUTPUT": str(out),
                                             "AUDIT_JSON": str(tmp_path / "audit" / "export.json")})
    assert not out.exists() and not (tmp_path / "audit").exists()
