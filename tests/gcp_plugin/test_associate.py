"""associate: detections tied one-to-one to surveyed points, codes first, every review reason."""

import copy
import math

import numpy as np
import pytest
from gcp_detect.gcp_plugin.associate import add_reason, associate
from gcp_detect.gcp_plugin.errors import CrsError, InputError
from gcp_detect.gcp_plugin.records import REASONS, REVIEW, VALIDATED, Detection
from gcp_detect.gcp_plugin.survey import read_survey

E0, N0 = 500000.0, 5000000.0
CRS = "EPSG:32633"
NEW_REASONS = ("duplicate", "unmatched_detection", "code_far_from_survey", "ambiguous_match", "residual_exceeds_budget")


def _survey(tmp_path, points, name="survey.csv"):
    """Survey points given as (name, de, dn, h) offsets from (E0, N0)."""
    lines = ["name,easting,northing,h"] + [
        f"{n},{E0 + de!r},{N0 + dn!r},{'' if h is None else h}" for n, de, dn, h in points
    ]
    path = tmp_path / name
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return read_survey(str(path), crs=CRS, heights="ellipsoidal")


def _det(de, dn, file="a.tif", status=VALIDATED, reasons=(), **kw):
    """A gated detection at (E0 + de, N0 + dn); ``status``/``reasons`` as the gate left them."""
    reasons = list(reasons)
    values = dict(file=file, pixel=(100.0 + de / 0.02, 100.0 - dn / 0.02), score=0.95, scale=1.0, template="checker",
                  sigma_px=0.05, projected=(E0 + de, N0 + dn), target_crs=CRS, status=status, reasons=reasons,
                  reason=reasons[0] if reasons else None)
    values.update(kw)
    return Detection(**values)


FOUR = [("A", 0.0, 0.0, 100.0), ("B", 10.0, 0.0, 101.0), ("C", 0.0, 10.0, None), ("D", 10.0, 10.0, 103.0)]


def test_known_offsets_give_known_residuals(tmp_path):
    survey = _survey(tmp_path, FOUR)
    offsets = {"A": (0.01, -0.02), "B": (-0.03, 0.0), "C": (0.0, 0.04), "D": (0.02, 0.02)}
    truth = {n: (de, dn) for n, de, dn, _ in FOUR}
    dets = [_det(truth[n][0] + ox, truth[n][1] + oy) for n, (ox, oy) in offsets.items()]
    result = associate(dets, survey, match_radius_m=1.0)
    assert [m.point.name for m in result.matches] == ["A", "B", "C", "D"]
    for m, (name, (ox, oy)) in zip(result.matches, offsets.items()):
        assert m.detection.gcp_name == name and not m.by_code
        assert m.dx_m == pytest.approx(ox, abs=1e-9) and m.dy_m == pytest.approx(oy, abs=1e-9)
        assert m.residual_m == pytest.approx(math.hypot(ox, oy), abs=1e-9) == m.detection.residual_m
        assert m.detection.status == VALIDATED and m.detection.reasons == []
    assert result.missing == [] and result.unmatched == []
    assert len(result.exportable) == 4 and result.crs == CRS and result.height_kind == "ellipsoidal"


def test_assignment_is_optimal_not_greedy(tmp_path):
    # A greedy nearest-first pass gives d1 to B (0.35 m) and leaves d2 nothing within 0.9 m;
    # the optimal one-to-one assignment pairs d1-A (0.45) and d2-B (0.20).
    survey = _survey(tmp_path, [("A", 0.0, 0.0, None), ("B", 0.8, 0.0, None)])
    d1, d2 = _det(0.45, 0.0), _det(1.0, 0.0)
    result = associate([d1, d2], survey, match_radius_m=0.9, residual_budget_m=1.0)
    assert [(m.detection is d1 or m.detection is d2, m.point.name) for m in result.matches] == [(True, "A"), (True, "B")]
    assert d1.gcp_name == "A" and d2.gcp_name == "B"
    assert d1.residual_m == pytest.approx(0.45) and d2.residual_m == pytest.approx(0.2)
    assert d1.status == d2.status == VALIDATED


def test_a_code_wins_over_distance(tmp_path):
    survey = _survey(tmp_path, [("A", 0.0, 0.0, None), ("B", 0.3, 0.0, None)])
    coded = _det(0.02, 0.0, marker_id="B")  # closer to A, but its code says B
    plain = _det(0.01, 0.0)
    result = associate([coded, plain], survey, match_radius_m=1.0, duplicate_radius_m=0.0)
    by = {m.point.name: m for m in result.matches}
    assert by["B"].detection is coded and by["B"].by_code and by["B"].residual_m == pytest.approx(0.28)
    assert by["A"].detection is plain and not by["A"].by_code
    assert coded.reasons == ["residual_exceeds_budget"] and coded.status == REVIEW
    assert plain.status == VALIDATED


def test_a_code_far_from_its_point_goes_to_review(tmp_path):
    survey = _survey(tmp_path, [("A", 0.0, 0.0, None)])
    d = _det(3.0, 4.0, marker_id="A")
    result = associate([d], survey, match_radius_m=1.0)
    assert d.gcp_name == "A" and d.residual_m == pytest.approx(5.0) and result.matches[0].by_code
    assert d.reasons == ["code_far_from_survey", "residual_exceeds_budget"] and d.reason == "code_far_from_survey"
    assert d.status == REVIEW and result.exportable == []


def test_the_pipeline_s_coded_records_match_by_gcp_name_then_by_id(tmp_path):
    # The coded detector sets marker_id to the decoded ID and gcp_name to its mapped name.
    survey = _survey(tmp_path, [("GCP7", 0.0, 0.0, None), ("12", 0.3, 0.0, None)])
    by_name = _det(0.29, 0.0, marker_id="7", gcp_name="GCP7")
    by_id = _det(0.01, 0.0, marker_id="12", gcp_name="GCP12")  # the survey calls it "12"
    result = associate([by_name, by_id], survey, match_radius_m=1.0, residual_budget_m=1.0)
    assert [(m.point.name, m.by_code) for m in result.matches] == [("GCP7", True), ("12", True)]
    assert by_name.residual_m == pytest.approx(0.29) and by_id.gcp_name == "12" and by_id.marker_id == "12"


def test_a_code_set_as_gcp_name_only_counts_as_a_code_and_association_is_repeatable(tmp_path):
    survey = _survey(tmp_path, [("A", 0.0, 0.0, None), ("B", 0.3, 0.0, None)])
    d, plain = _det(0.01, 0.0, gcp_name="B"), _det(0.02, 0.0)
    first = associate([d, plain], survey, match_radius_m=1.0, residual_budget_m=1.0, duplicate_radius_m=0.0)
    assert d.marker_id == "B" and d.gcp_name == "B" and d.residual_m == pytest.approx(0.29)
    assert plain.gcp_name == "A" and plain.marker_id is None
    again = associate([d, plain], survey, match_radius_m=1.0, residual_budget_m=1.0, duplicate_radius_m=0.0)
    assert [(m.point.name, m.by_code) for m in again.matches] == [(m.point.name, m.by_code) for m in first.matches]


def test_an_unknown_code_is_an_unmatched_detection(tmp_path):
    survey = _survey(tmp_path, [("A", 0.0, 0.0, None)])
    d = _det(0.0, 0.0, marker_id="9", gcp_name="GCP9")  # right on A, but its code says GCP9
    result = associate([d], survey)
    assert d.reasons == ["unmatched_detection"] and d.residual_m is None
    assert d.gcp_name == "GCP9" and d.marker_id == "9"  # the detector's reading is kept
    assert result.unmatched == [d] and result.matches == [] and [p.name for p in result.missing] == ["A"]


def test_two_detections_with_one_code_keep_the_closer(tmp_path):
    survey = _survey(tmp_path, [("A", 0.0, 0.0, None)])
    far, near = _det(0.04, 0.0, marker_id="A"), _det(0.01, 0.0, marker_id="A")
    result = associate([far, near], survey)
    assert [m.detection for m in result.matches] == [near]
    assert far.reasons == ["duplicate"] and far.residual_m is None and near.status == VALIDATED


def test_two_detections_of_one_target_in_one_image_are_a_duplicate(tmp_path):
    survey = _survey(tmp_path, FOUR)
    best, second = _det(0.01, 0.0), _det(0.06, 0.02)  # 5 cm apart: the same target matched twice
    result = associate([second, best], survey, match_radius_m=1.0)
    assert [m.detection for m in result.matches] == [best]
    assert second.reasons == ["duplicate"] and second.status == REVIEW and second.gcp_name is None
    assert best.status == VALIDATED  # the better hit is not doubted: the target is the same


def test_the_same_point_in_two_images_is_no_duplicate(tmp_path):
    survey = _survey(tmp_path, FOUR)
    a, b = _det(0.01, 0.0, file="a.tif"), _det(-0.01, 0.0, file="b.tif")
    result = associate([a, b], survey)
    assert [(m.image, m.point.name) for m in result.matches] == [("a.tif", "A"), ("b.tif", "A")]
    assert a.status == b.status == VALIDATED
    assert sorted(p.name for p in result.missing) == ["B", "C", "D"]


def test_two_targets_almost_as_close_make_an_ambiguous_match(tmp_path):
    survey = _survey(tmp_path, FOUR)
    winner, rival = _det(0.30, 0.0), _det(-0.33, 0.0)  # 0.63 m apart, 0.30 and 0.33 m from A
    associate([winner, rival], survey, match_radius_m=1.0, residual_budget_m=1.0)
    assert winner.gcp_name == "A" and winner.reasons == ["ambiguous_match"] and winner.status == REVIEW
    assert rival.gcp_name is None and rival.reasons == ["ambiguous_match"]


def test_a_second_surveyed_point_almost_as_close_makes_an_ambiguous_match(tmp_path):
    survey = _survey(tmp_path, [("A", 0.0, 0.0, None), ("E", 0.64, 0.0, None)])
    d = _det(0.30, 0.0)  # 0.30 m from A, 0.34 m from E (never found)
    result = associate([d], survey, match_radius_m=1.0, residual_budget_m=1.0)
    assert d.gcp_name == "A" and d.reasons == ["ambiguous_match"]
    assert [p.name for p in result.missing] == ["E"]


def test_a_clearly_farther_rival_is_only_unmatched(tmp_path):
    survey = _survey(tmp_path, FOUR)
    winner, other = _det(0.10, 0.0), _det(-0.50, 0.0)  # 0.10 vs 0.50 m: far beyond the 20 % margin
    associate([winner, other], survey, match_radius_m=1.0, residual_budget_m=1.0)
    assert winner.status == VALIDATED and winner.reasons == []
    assert other.reasons == ["unmatched_detection"]


def test_a_detection_near_nothing_is_unmatched(tmp_path):
    survey = _survey(tmp_path, FOUR)
    d = _det(5.0, 5.0)  # 7 m from every point
    result = associate([d], survey, match_radius_m=1.0)
    assert d.reasons == ["unmatched_detection"] and d.gcp_name is None and d.residual_m is None
    assert result.matches == [] and len(result.missing) == 4


def test_a_residual_over_the_budget_goes_to_review(tmp_path):
    survey = _survey(tmp_path, FOUR)
    inside, over = _det(0.0, 0.049), _det(10.06, 0.0)
    associate([inside, over], survey, match_radius_m=1.0, residual_budget_m=0.05)
    assert inside.status == VALIDATED
    assert over.gcp_name == "B" and over.residual_m == pytest.approx(0.06) and over.reasons == ["residual_exceeds_budget"]


def test_review_from_the_gate_stays_review_and_reasons_stay_in_order(tmp_path):
    survey = _survey(tmp_path, FOUR)
    d = _det(0.1, 0.0, status=REVIEW, reasons=["low_confidence"])
    associate([d], survey, match_radius_m=1.0, residual_budget_m=0.05)
    assert d.gcp_name == "A" and d.status == REVIEW
    assert d.reasons == ["low_confidence", "residual_exceeds_budget"] and d.reason == "low_confidence"
    e = _det(0.01, 0.0, status=REVIEW, reasons=["outside_aoi"])
    associate([e], survey)
    assert e.status == REVIEW and e.reasons == ["outside_aoi"]  # a good match never validates a review record


def test_detections_without_a_position(tmp_path):
    survey = _survey(tmp_path, FOUR)
    plain = _det(0, 0, projected=None, target_crs=None, status=REVIEW, reasons=["no_georeference"])
    coded = _det(0, 0, projected=None, target_crs=None, status=REVIEW, reasons=["no_georeference"], marker_id="C")
    result = associate([plain, coded], survey)
    assert plain.reasons == ["no_georeference", "unmatched_detection"]
    (m,) = result.matches
    assert m.detection is coded and m.residual_m is None and m.dx_m is None and coded.gcp_name == "C"


def test_no_vertical_residual_is_claimed(tmp_path):
    """No detection measures a target's height (orthophoto or frame), so no output carries a dz that
    could only ever be empty: not the records, the matches, the CSV, the layers nor the report."""
    from dataclasses import fields

    from gcp_detect.gcp_plugin.associate import Match
    from gcp_detect.gcp_plugin.export import CSV_FIELDS
    from gcp_detect.gcp_plugin.report import accuracy_stats

    survey = _survey(tmp_path, FOUR)
    d = _det(0.01, 0.0)
    result = associate([d], survey)
    assert result.matches[0].residual_m == pytest.approx(0.01)
    assert not {"height_m", "dz_m"} & {f.name for f in fields(Detection)}
    assert "dz_m" not in {f.name for f in fields(Match)} and "dz_m" not in result.to_dict()["matches"][0]
    assert "dz_m" not in CSV_FIELDS
    stats = accuracy_stats(result.matches)
    assert not [k for k in stats if "z_m" in k or "vertical" in k]
    assert any("horizontal accuracy only" in n for n in stats["notes"])


def test_survey_in_another_crs_is_refused(tmp_path):
    survey = _survey(tmp_path, FOUR)
    with pytest.raises(CrsError, match="move the survey into the target CRS first"):
        associate([_det(0, 0, target_crs="EPSG:32634")], survey)


@pytest.mark.parametrize("kw,pattern", [
    ({"match_radius_m": 0}, "match_radius_m must be above 0"),
    ({"residual_budget_m": -1}, "residual_budget_m must be above 0"),
    ({"ambiguity_ratio": 0.9}, "ambiguity_ratio must be at least 1"),
    ({"duplicate_radius_m": -0.1}, "duplicate_radius_m must be at least 0"),
])
def test_parameters_out_of_range(tmp_path, kw, pattern):
    with pytest.raises(InputError, match=pattern):
        associate([], _survey(tmp_path, FOUR), **kw)


def test_reason_codes_follow_the_gate_codes_in_one_list():
    order = list(REASONS)
    start = order.index(NEW_REASONS[0])
    assert order[start:start + len(NEW_REASONS)] == list(NEW_REASONS)
    assert order.index("ambiguous") < order.index("duplicate")
    d = _det(0, 0, status=REVIEW, reasons=["nodata"])
    for code in reversed(NEW_REASONS):
        add_reason(d, code)
    assert d.reasons == ["nodata"] + list(NEW_REASONS) and d.reason == "nodata"


def test_association_summary_is_json_ready(tmp_path):
    import json

    survey = _survey(tmp_path, FOUR)
    result = associate([_det(0.01, 0.0), _det(7.0, 7.0)], survey)
    doc = json.loads(json.dumps(result.to_dict(), allow_nan=False))
    assert doc["matched"] == 1 and doc["exportable"] == 1 and doc["unmatched_detections"] == 1
    assert [p["name"] for p in doc["missing"]] == ["B", "C", "D"]
    assert "dz_m" not in doc["matches"][0] and doc["parameters"]["match_radius_m"] == 1.0


def test_a_real_run_ties_every_found_target_to_its_surveyed_point(tmp_path, ortho, ortho_run, sizes):
    """End to end: the rendered orthophoto, a survey made from its truth (2 cm pixels, EPSG:32633)."""
    e0, n0 = sizes.utm_origin
    truth = ortho.truth
    lines = ["name,easting,northing,height"]
    for k, (px, py) in enumerate(truth.tolist()):  # Python floats: numpy 2's repr is 'np.float64(...)'
        lines.append(f"T{k:02d},{e0 + px * sizes.pixel_m!r},{n0 - py * sizes.pixel_m!r},{200 + k}")
    lines.append(f"NEVER,{e0 - 50.0},{n0 + 50.0},0")  # surveyed but outside the raster
    path = tmp_path / "truth.csv"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    survey = read_survey(str(path), crs="EPSG:32633", heights="orthometric")
    records = copy.deepcopy(ortho_run.records)  # the session's records stay as the gate left them
    stray = copy.deepcopy(records[0])  # a false hit 3 m from any target
    stray.projected = (stray.projected[0] + 3.0, stray.projected[1])
    records.append(stray)
    validated_before = {id(r) for r in records if r.status == VALIDATED}
    result = associate(records, survey, match_radius_m=0.5, residual_budget_m=0.05)
    assert "NEVER" in [p.name for p in result.missing]
    good = [m for m in result.matches if id(m.detection) in validated_before]
    assert len(good) >= len(truth) - 2, len(good)  # the detector finds (nearly) all 24 targets
    for m in good:
        k = int(m.point.name[1:])
        px, py = truth[k]
        assert np.hypot(m.detection.pixel[0] - px, m.detection.pixel[1] - py) < sizes.match_tol
        assert m.residual_m < 0.05 and m.detection.status == VALIDATED
    assert result.unmatched == [stray] and stray.reasons == ["unmatched_detection"] and stray.status == REVIEW
