"""audit: what the log records about a run, and verify_run refusing runs that must not be trusted."""

import copy
import hashlib
import json
import math
import os
import re
from collections import Counter
from types import SimpleNamespace

import cv2
import numpy
import pyproj
import pytest
import rasterio
from gcp_detect.gcp_plugin import __version__, verify_run
from gcp_detect.gcp_plugin.audit import build_audit
from gcp_detect.gcp_plugin.errors import VerifyError
from gcp_detect.gcp_plugin.pipeline import run_detection, write_outputs
from gcp_detect.gcp_plugin.records import REVIEW, VALIDATED


@pytest.fixture(scope="module")
def scene(nodata_scene):
    return nodata_scene(3, "uint8", "inside")


@pytest.fixture(scope="module")
def result(scene, templates, make_params):
    """A run with both validated markers and markers for review (one target cut by nodata)."""
    res = run_detection([scene.path], templates, make_params())
    assert res.exported and res.review
    return res


@pytest.fixture
def run(result, tmp_path):
    """The outputs of ``result`` written afresh into this test's folder."""
    paths = SimpleNamespace(
        audit=tmp_path / "P1_gcp_audit.json", csv=tmp_path / "P1_gcp_export.csv", review=tmp_path / "P1_gcp_review.csv"
    )
    paths.doc = write_outputs(result, "P1", str(paths.audit), str(paths.csv), str(paths.review))
    return paths


def _sha256(path):
    with open(path, "rb") as fh:
        return hashlib.sha256(fh.read()).hexdigest()


def _load(path):
    def refuse(name):
        raise ValueError(f"non-standard JSON constant {name}")

    with open(path, encoding="utf-8") as fh:
        return json.load(fh, parse_constant=refuse)


def _rewrite(path, change):
    doc = _load(path)
    change(doc)
    path.write_text(json.dumps(doc), encoding="utf-8")


def _exported(doc):
    return [d for d in doc["detections"] if d["exported"]]


# --- the log --------------------------------------------------------------------------------

def test_summary_counts_match_the_records(run, result):
    summary = _load(run.audit)["summary"]
    assert summary["project_id"] == "P1"
    assert re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", summary["timestamp"])
    assert summary["total_detections"] == len(result.records)
    assert summary["counts"] == dict(Counter(r.status for r in result.records))
    assert summary["review_reasons"] == dict(Counter(r.reason for r in result.records if r.status == REVIEW))
    assert summary["review_reasons"].get("nodata", 0) >= 1
    assert summary["exported"] == len(result.exported) == summary["counts"][VALIDATED]
    assert summary["mean_confidence"] == pytest.approx(sum(r.score for r in result.records) / len(result.records))
    assert (summary["inputs_ok"], summary["inputs_failed"]) == (1, 0)


def test_unknown_residuals_are_null_never_zero(run):
    text = run.audit.read_text(encoding="utf-8")
    doc = _load(run.audit)
    assert doc["summary"]["residuals"] == {"count": 0, "mean_m": None, "max_m": None, "rmse_m": None}
    assert '"mean_m": null' in text and '"rmse_m": null' in text
    for d in doc["detections"]:
        for key in ("residual_m", "gcp_name"):
            assert d[key] is None, key
        assert "dz_m" not in d and "height_m" not in d  # nothing measures a height: no field that is always null
        assert d["sigma_px"] is None or d["sigma_px"] > 0  # measured, or unknown: never a 0.0 stand-in


def test_known_residuals_give_statistics(result):
    res = copy.deepcopy(result)
    for r, value in zip(res.exported, (0.01, 0.03)):
        r.residual_m = value
    stats = build_audit(res, "P1", [])["summary"]["residuals"]
    assert stats["count"] == 2
    assert stats["mean_m"] == pytest.approx(0.02) and stats["max_m"] == pytest.approx(0.03)
    assert stats["rmse_m"] == pytest.approx(math.sqrt((0.01 ** 2 + 0.03 ** 2) / 2))


def test_versions_of_the_libraries_are_recorded(run):
    versions = _load(run.audit)["versions"]
    assert versions["engine"] == __version__
    assert versions["rasterio"] == rasterio.__version__ and versions["gdal"] == rasterio.__gdal_version__
    assert versions["pyproj"] == pyproj.__version__ and versions["proj"] == pyproj.proj_version_str
    assert versions["opencv"] == cv2.__version__ and versions["numpy"] == numpy.__version__


def test_inputs_are_recorded_with_their_sha256(run, scene):
    (entry,) = _load(run.audit)["inputs"]
    assert entry["path"] == scene.path and entry["status"] == "ok" and entry["error"] is None
    assert entry["sha256"] == _sha256(scene.path)
    assert entry["size"] == os.path.getsize(scene.path)
    assert (entry["width"], entry["height"], entry["bands"], entry["tiles"]) == (1024, 1024, 4, 9)
    assert entry["crs"] == entry["target_crs"] == "EPSG:32633"


def test_parameters_are_recorded(run, make_params, sizes):
    params = _load(run.audit)["parameters"]
    expected = make_params().to_dict()
    assert {k: params[k] for k in expected} == expected
    (entry,) = params["templates"]
    assert {k: entry[k] for k in ("name", "width", "height", "size_m")} == {
        "name": "checker", "width": sizes.target, "height": sizes.target, "size_m": None}
    # the template is a clean render of the checkerboard: recognised and used as the built-in model
    assert entry["support"]["kind"] == "checkerboard" and entry["support"]["cropped"] is False
    assert entry["support"]["used"].startswith("built-in checkerboard model")
    assert params["aoi"] is None
    assert os.path.isfile(os.path.join(_load(run.audit)["environment"]["proj_data_dir"], "proj.db"))


def test_every_detection_says_whether_it_was_exported(run, result):
    detections = _load(run.audit)["detections"]
    assert len(detections) == len(result.records)
    assert all(d["exported"] is (d["status"] == VALIDATED) for d in detections)
    assert any(d["exported"] for d in detections) and not all(d["exported"] for d in detections)
    assert [d["pixel"] for d in detections] == [list(r.pixel) for r in result.records]


def test_exports_are_listed_relative_with_rows_and_hashes(run, result):
    exports = _load(run.audit)["exports"]
    assert [(e["format"], e["path"], e["rows"]) for e in exports] == [
        ("csv", "P1_gcp_export.csv", len(result.exported)),
        ("review_csv", "P1_gcp_review.csv", len(result.review)),
    ]
    assert exports[0]["sha256"] == _sha256(run.csv) and exports[1]["sha256"] == _sha256(run.review)
    assert sum(1 for _ in open(run.csv, encoding="utf-8")) == len(result.exported) + 1


# --- verify_run -----------------------------------------------------------------------------

def test_verify_accepts_a_good_run(run, result):
    summary = verify_run(str(run.audit))
    n = len(result.exported)
    assert summary == f"OK: {n} validated markers in EPSG:32633, {n} without a measured residual"


def test_verify_counts_measured_residuals_within_budget(run):
    _rewrite(run.audit, lambda doc: _exported(doc)[0].update(residual_m=0.04))
    n = len(_exported(_load(run.audit)))
    assert verify_run(str(run.audit), max_residual_m=0.05).endswith(f"{n - 1} without a measured residual")


def _break(kind):
    def mixed_crs(doc):
        _exported(doc)[-1]["target_crs"] = "EPSG:32632"

    def review_exported(doc):
        next(d for d in doc["detections"] if d["status"] == REVIEW)["exported"] = True

    return {
        "no_detections": lambda doc: doc.update(detections=[]),
        "none_exported": lambda doc: [d.update(exported=False) for d in doc["detections"]],
        "review_exported": review_exported,
        "residual_over_budget": lambda doc: _exported(doc)[0].update(residual_m=0.051),
        "mixed_crs": mixed_crs,
        "no_crs": lambda doc: [d.update(target_crs=None) for d in doc["detections"]],
    }[kind]


@pytest.mark.parametrize("kind,problem", [
    ("no_detections", "no detection in the run"),
    ("none_exported", "no marker was exported"),
    ("review_exported", "is not validated (review, nodata)"),
    ("residual_over_budget", "residual 0.0510 m over the 0.05 m budget"),
    ("mixed_crs", "mix target CRSs: EPSG:32632, EPSG:32633"),
    ("no_crs", "mix target CRSs: None"),
])
def test_verify_refuses_a_broken_log(run, kind, problem):
    _rewrite(run.audit, _break(kind))
    with pytest.raises(VerifyError) as err:
        verify_run(str(run.audit))
    assert problem in str(err.value) and str(run.audit) in str(err.value)


def test_verify_refuses_a_missing_log(tmp_path):
    with pytest.raises(VerifyError, match="audit log missing"):
        verify_run(str(tmp_path / "nope.json"))


@pytest.mark.parametrize("content", ["not json {", "[1, 2]", '{"summary": {}}'])
def test_verify_refuses_what_is_not_an_audit_log(tmp_path, content):
    path = tmp_path / "log.json"
    path.write_text(content)
    with pytest.raises(VerifyError, match="not a GCP Detect audit log"):
        verify_run(str(path))


def test_verify_refuses_a_missing_export(run):
    run.csv.unlink()
    with pytest.raises(VerifyError, match="P1_gcp_export.csv is missing"):
        verify_run(str(run.audit))


def test_verify_refuses_a_modified_export(run):
    with open(run.review, "a", encoding="utf-8") as fh:
        fh.write("extra,row\n")
    with pytest.raises(VerifyError, match="P1_gcp_review.csv changed since the run"):
        verify_run(str(run.audit))


def test_verify_follows_the_log_when_the_folder_moves(run, tmp_path):
    moved = tmp_path / "moved"
    moved.mkdir()
    for p in (run.audit, run.csv, run.review):
        p.rename(moved / p.name)
    assert verify_run(str(moved / run.audit.name)).startswith("OK: ")
