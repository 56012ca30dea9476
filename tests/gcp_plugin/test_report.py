"""report: accuracy statistics of known residuals, NSSDA, the HTML page and its PNG figures."""

import json
import math
import os

import numpy as np
import pytest
from gcp_detect.gcp_plugin import report as report_mod
from gcp_detect.gcp_plugin import synthetic
from gcp_detect.gcp_plugin.associate import Association, Match
from gcp_detect.gcp_plugin.audit import control_section
from gcp_detect.gcp_plugin.records import REVIEW, VALIDATED, Detection
from gcp_detect.gcp_plugin.report import accuracy_stats, build_report, render_chip, write_report
from gcp_detect.gcp_plugin.survey import SurveyPoint, read_survey

E0, N0, PIXEL = 500000.0, 5000000.0, 0.02


def _match(name, dx, dy, reasons=(), file="none.tif", pixel=(10.0, 10.0), x=E0, y=N0):
    reasons = list(reasons)
    d = Detection(file=file, pixel=pixel, score=0.9, scale=1.0, template="t", sigma_px=0.1,
                  projected=(x + dx, y + dy), target_crs="EPSG:32633", gcp_name=name, residual_m=math.hypot(dx, dy),
                  status=REVIEW if reasons else VALIDATED, reasons=reasons, reason=reasons[0] if reasons else None)
    return Match(SurveyPoint(name, x, y, None, 2), d, math.hypot(dx, dy), dx, dy, False)


# dx = +-0.03, dy = +-0.04: RMSE_x 0.03, RMSE_y 0.04, RMSE_r 0.05, every radial error 0.05
SQUARE = [_match(f"P{i}", sx * 0.03, sy * 0.04) for i, (sx, sy) in enumerate([(1, 1), (-1, 1), (1, -1), (-1, -1)])]


def test_statistics_of_known_residuals():
    s = accuracy_stats(SQUARE)
    assert s["points"] == 4
    assert s["rmse_x_m"] == pytest.approx(0.03) and s["rmse_y_m"] == pytest.approx(0.04)
    assert s["rmse_r_m"] == pytest.approx(0.05) and s["mean_error_m"] == pytest.approx(0.05)
    assert s["max_error_m"] == pytest.approx(0.05)
    assert s["mean_dx_m"] == pytest.approx(0.0, abs=1e-12) and s["mean_dy_m"] == pytest.approx(0.0, abs=1e-12)
    assert s["nssda_horizontal_95_m"] == pytest.approx(1.7308 * 0.05)
    assert s["nssda_rmse_ratio"] == pytest.approx(0.75) and s["nssda_assumption_holds"] is True
    assert any("at least 20 check points" in n for n in s["notes"])
    assert any("horizontal accuracy only" in n for n in s["notes"])


def test_mean_and_max_differ_from_rmse():
    matches = [_match("A", 0.03, 0.0), _match("B", 0.0, 0.04), _match("C", 0.0, 0.0)]
    s = accuracy_stats(matches)
    assert s["mean_error_m"] == pytest.approx(0.07 / 3) and s["max_error_m"] == pytest.approx(0.04)
    assert s["rmse_r_m"] == pytest.approx(math.sqrt((0.03 ** 2 + 0.04 ** 2) / 3))
    assert s["mean_dx_m"] == pytest.approx(0.01)


def test_unequal_x_and_y_errors_break_the_nssda_assumption():
    s = accuracy_stats([_match("A", 0.05, 0.01), _match("B", -0.05, -0.01)])
    assert s["nssda_rmse_ratio"] == pytest.approx(0.2) and s["nssda_assumption_holds"] is False
    assert any("RMSE_min/RMSE_max = 0.20 < 0.6" in n for n in s["notes"])


def test_no_residual_means_unknown_accuracy_never_zero():
    s = accuracy_stats([])
    assert s["points"] == 0
    for key in ("rmse_x_m", "rmse_y_m", "rmse_r_m", "mean_error_m", "max_error_m", "nssda_horizontal_95_m"):
        assert s[key] is None, key
    assert s["nssda_assumption_holds"] is None and "accuracy is unknown" in s["notes"][0]


def test_doubtful_identities_are_left_out_but_budget_failures_count():
    matches = SQUARE + [_match("amb", 0.5, 0.5, reasons=["ambiguous_match"]),
                        _match("far", 3.0, 4.0, reasons=["code_far_from_survey", "residual_exceeds_budget"]),
                        _match("over", 0.06, 0.08, reasons=["residual_exceeds_budget"])]
    s = accuracy_stats(matches)
    assert s["points"] == 5 and s["max_error_m"] == pytest.approx(0.1)
    assert s["rmse_r_m"] == pytest.approx(math.sqrt((4 * 0.05 ** 2 + 0.1 ** 2) / 5))


# --------------------------------------------------------------------------- HTML and figures

@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    """A 200 x 160 px orthophoto (EPSG:32633, 2 cm) with two checkerboard targets at known centres."""
    folder = tmp_path_factory.mktemp("report")
    path = str(folder / "ortho.tif")
    targets = [synthetic.Shape("checker", 60.5, 50.5, 30), synthetic.Shape("checker", 150.25, 120.75, 30)]
    synthetic.render_orthophoto(path, 200, 160, targets, origin=(E0, N0), pixel_size=(PIXEL, PIXEL), seed=2)
    return path, [(t.x, t.y) for t in targets]


def _scene_association(scene, with_missing=True):
    path, centres = scene
    matches = []
    for k, (px, py) in enumerate(centres):
        # the surveyed point lies 4 px east and 2 px north of the detected centre: dx = -0.08 m, dy = -0.04 m
        x, y = E0 + (px + 4) * PIXEL, N0 - (py - 2) * PIXEL
        matches.append(_match(f"GCP<{k}>", -4 * PIXEL, -2 * PIXEL, file=path, pixel=(px, py), x=x, y=y))
    missing = [SurveyPoint("LOST", E0 + 100, N0 - 100, 12.5, 9)] if with_missing else []
    return Association(matches, missing, [], "EPSG:32633", "ellipsoidal", {"match_radius_m": 1.0})


def _colour_centroid(img, channel):
    """Centroid (x, y) in pixel indices of what is drawn in one BGR channel (0 blue, 1 green, 2 red),
    weighted by how much that channel exceeds the others (anti-aliased edges weigh less)."""
    img = img.astype(float)
    others = np.delete(img, channel, axis=2).max(axis=2)
    w = np.clip(img[:, :, channel] - others - 40, 0, None)
    assert w.sum() > 0, "colour not drawn"
    ys, xs = np.indices(w.shape)
    return (w * xs).sum() / w.sum(), (w * ys).sum() / w.sum()


def test_chip_marks_the_detection_and_the_surveyed_point(scene):
    assoc = _scene_association(scene)
    m = assoc.matches[0]
    size, zoom = 48, 4
    img = render_chip(m, size, zoom)
    assert img.shape == (size * zoom, size * zoom, 3) and img.dtype == np.uint8
    col0 = math.floor(m.detection.pixel[0]) - size // 2
    row0 = math.floor(m.detection.pixel[1]) - size // 2
    cx, cy = _colour_centroid(img, 2)  # the crosshair is centred on the detection
    assert cx + 0.5 == pytest.approx((m.detection.pixel[0] - col0) * zoom, abs=1.0)
    assert cy + 0.5 == pytest.approx((m.detection.pixel[1] - row0) * zoom, abs=1.0)
    # the circle (radius 2.5 px, drawn under the crosshair) on the surveyed point: 4 px east, 2 px north
    green = img[:, :, 1].astype(int) - np.maximum(img[:, :, 0], img[:, :, 2]).astype(int) > 100
    ys, xs = np.nonzero(green)
    gx, gy = (xs.min() + xs.max()) / 2, ys.min() + 2.5 * zoom + 1  # top edge (2 px stroke): never under the cross
    assert gx - cx == pytest.approx(4 * zoom, abs=1.5) and gy - cy == pytest.approx(-2 * zoom, abs=1.5)


def test_chip_reads_only_a_small_window(scene, monkeypatch):
    from gcp_detect.gcp_plugin import io, report

    seen = []
    real = io.read_tile

    def spy(path, tile):
        seen.append(tile)
        return real(path, tile)

    monkeypatch.setattr(report, "read_tile", spy)  # the name report.py imported
    assoc = _scene_association(scene)
    edge = assoc.matches[1]
    edge.detection.pixel = (195.0, 158.0)  # near the corner: the chip is padded, not shifted
    img = render_chip(edge, 48, 2)
    assert img.shape == (96, 96, 3)
    (tile,) = seen
    assert tile.width <= 48 and tile.height <= 48 and (tile.col, tile.row) == (171, 134)


def test_write_report_html_and_pngs_beside_it(tmp_path, scene):
    import cv2

    assoc = _scene_association(scene)
    path = str(tmp_path / "accuracy.html")
    rep = write_report(path, assoc, title="Block 7 <check>")
    names = sorted(os.listdir(tmp_path))
    assert names == ["accuracy.html", "accuracy_chip_001_GCP_0_.png", "accuracy_chip_002_GCP_1_.png",
                     "accuracy_residuals.png"]
    assert rep["files"][0] == path and len(rep["files"]) == 4
    for name in names[1:]:
        img = cv2.imread(str(tmp_path / name))
        assert img is not None and img.size > 0
    text = (tmp_path / "accuracy.html").read_text(encoding="utf-8")
    assert "<title>Block 7 &lt;check&gt;</title>" in text and "GCP&lt;0&gt;" in text and "GCP<0>" not in text
    assert 'src="accuracy_residuals.png"' in text and 'src="accuracy_chip_001_GCP_0_.png"' in text
    assert "LOST" in text and "Surveyed points not found" in text
    # dz is unknown for every point: shown as null, never as 0
    assert text.count('<td class="null">null</td>') >= 2 and ">0.0000<" not in text
    s = rep["stats"]
    assert s["rmse_x_m"] == pytest.approx(0.08) and s["rmse_y_m"] == pytest.approx(0.04)
    assert "1.7308" in text and f"{1.7308 * math.hypot(0.08, 0.04):.4f}" in text
    json.dumps(rep, allow_nan=False)


def test_residual_plot_arrows_point_from_survey_to_detection():
    # A at E0 and B 10 m east: plotted at x = 60 and 580 px (520 px for 10 m), y = 320. A's detection
    # is 3 cm east: the longest vector is drawn a tenth of the plot long, 52 px to the right of A.
    img = report_mod.render_residual_plot([_match("A", 0.03, 0.0), _match("B", 0.0, 0.0, x=E0 + 10.0)], size=640)
    bx, by = _colour_centroid(img, 0)
    assert 60 + 20 < bx + 0.5 < 60 + 52 and by + 0.5 == pytest.approx(320, abs=3)


def test_a_report_without_matches_is_still_written(tmp_path):
    path = str(tmp_path / "empty.html")
    rep = write_report(path, Association([], [], [], "EPSG:32633", None, {}))
    assert os.listdir(tmp_path) == ["empty.html"] and rep["stats"]["points"] == 0
    assert "accuracy is unknown" in (tmp_path / "empty.html").read_text(encoding="utf-8")


def test_unreadable_raster_skips_the_chip_only(tmp_path):
    assoc = Association([_match("A", 0.01, 0.0, file=str(tmp_path / "gone.tif"))], [], [], "EPSG:32633", None, {})
    rep = write_report(str(tmp_path / "r.html"), assoc)
    assert sorted(os.listdir(tmp_path)) == ["r.html", "r_residuals.png"] and rep["stats"]["points"] == 1


def test_report_dict_and_audit_section(tmp_path, scene):
    csv_path = tmp_path / "s.csv"
    csv_path.write_text("name,e,n,h\nGCP<0>,500001.29,4999998.95,10\n", encoding="utf-8")
    survey = read_survey(str(csv_path), crs="EPSG:32633", heights="ellipsoidal")
    assoc = _scene_association(scene, with_missing=False)
    rep = build_report(assoc)
    assert [r["name"] for r in rep["points"]] == ["GCP<0>", "GCP<1>"] and all(r["used"] for r in rep["points"])
    assert "dz_m" not in rep["points"][0] and rep["points"][0]["survey_z"] is None
    section = json.loads(json.dumps(control_section(survey, assoc, rep), allow_nan=False))
    assert section["survey"]["crs"] == "EPSG:32633" and section["survey"]["height_kind"] == "ellipsoidal"
    assert len(section["survey"]["sha256"]) == 64 and section["survey"]["points"] == 1
    assert section["association"]["matched"] == 2 and section["accuracy"]["points"] == 2
    assert control_section(survey, assoc)["accuracy"] is None
