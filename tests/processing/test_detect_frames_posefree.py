"""gcp:detectframes on frames without poses (no GPS tags): POSES, GSD, the layers, the exports, the reasons,
and the review of a frame that nothing names (frame_not_connected) through gcp:exportmarkers."""

import json
import math
import os

import pytest

from ..gcp_plugin.test_frames_posefree import CRS, GSD, posefree_scene, write_posefree_block


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    folder = tmp_path_factory.mktemp("posefree_processing")
    scene, frames = write_posefree_block(folder)
    return folder, scene, frames


def params(block, out, **extra):
    folder, scene, frames = block
    p = {
        "FRAMES": [f.path for f in frames], "GCPS": str(folder / "gcps.csv"), "GCPS_CRS": CRS, "HEIGHTS": "orthometric",
        "TARGET_TYPE": "cross", "TARGET_SIZE": 0.8, "POSES": "no", "GSD": GSD, "EXPORTS": "odm,metashape,pix4d",
        "PROJECT_ID": "pf", "OBSERVATIONS": "TEMPORARY_OUTPUT", "REVIEW": "TEMPORARY_OUTPUT",
        "MISSING": "TEMPORARY_OUTPUT", "OUTPUT_FOLDER": str(out),
    }
    p.update(extra)
    return p


def _true_name(frame, pixel, tol=0.5):
    import numpy as np
    from gcp_detect.gcp_plugin import synthetic_frames as sf

    scene = posefree_scene()
    yaw = sf.grid_yaw(CRS, frame.pose.x, frame.pose.y, frame.pose.yaw_deg)
    uv = sf.project(frame.pose, yaw, np.array([[g.x, g.y, scene.ground_z] for g in scene.gcps]))
    near = sorted((math.hypot(pixel[0] - u, pixel[1] - v), g.name) for g, (u, v) in zip(scene.gcps, uv))
    return near[0][1] if near and near[0][0] <= tol else None


@pytest.fixture
def posefree_run(gcp_provider, block, tmp_path):
    import processing

    out = tmp_path / "out"
    return processing.run("gcp:detectframes", params(block, out)), out


def test_posefree_layers_names_and_exports(posefree_run, block):
    res, out = posefree_run
    folder, scene, frames = block
    by_name = {os.path.basename(f.path): f for f in frames}
    obs, review, missing = res["OBSERVATIONS"], res["REVIEW"], res["MISSING"]
    assert res["SKIPPED_FRAMES"] == 0 and obs.featureCount() == res["OBSERVATION_COUNT"] >= 16
    for f in obs.getFeatures():  # 0 wrong names
        frame = by_name[os.path.basename(f["image"])]
        assert _true_name(frame, (f["pixel_x"], f["pixel_y"])) == f["gcp_name"]
        assert f.hasGeometry() and f["predicted_x"] is not None and f["status"] == "validated"
    lone = os.path.basename(frames[-1].path)
    rows = [f for f in review.getFeatures() if os.path.basename(f["image"]) == lone]
    assert [r["reason"] for r in rows] == ["frame_not_connected"] and not rows[0].hasGeometry()
    assert [f["gcp_name"] for f in missing.getFeatures()] == ["GCP9"]
    with open(res["ODM_GCP_LIST"], encoding="utf-8") as fh:
        lines = fh.read().splitlines()
    assert lines[0] == CRS and len(lines) == 1 + obs.featureCount()
    assert all(os.path.isfile(res[k]) for k in ("METASHAPE_REFERENCE", "METASHAPE_PROJECTIONS", "PIX4D_GCPS",
                                                "PIX4D_MARKS"))
    audit = json.loads(open(res["AUDIT_JSON"], encoding="utf-8").read())
    assert all(f["pose_free"] for f in audit["frames"]) and audit["naming"]["links"]


def test_the_lone_target_is_named_in_review_and_exported(posefree_run, block, tmp_path):
    """The review loop works on pose-free layers: the operator names the lone target (gcp_name and its
    survey), accepts it, and gcp:exportmarkers writes it with the observations."""
    import processing

    res, _ = posefree_run
    folder, scene, frames = block
    obs, review = res["OBSERVATIONS"], res["REVIEW"]
    lone = os.path.basename(frames[-1].path)
    (row,) = [f for f in review.getFeatures() if os.path.basename(f["image"]) == lone]
    g = next(g for g in scene.gcps if g.name == "GCP9")
    review.startEditing()
    for name, value in (("gcp_name", "GCP9"), ("survey_x", g.x), ("survey_y", g.y), ("survey_z", scene.ground_z),
                        ("accept", True)):
        review.changeAttributeValue(row.id(), review.fields().indexFromName(name), value)
    assert review.commitChanges()
    out = tmp_path / "gcp_list.txt"
    processing.run("gcp:exportmarkers", {"VALIDATED": obs, "REVIEW": review, "FORMAT": 0, "OUTPUT": str(out),
                                         "AUDIT_JSON": str(tmp_path / "export.json")})
    lines = out.read_text().splitlines()
    assert len(lines) == 1 + obs.featureCount() + 1
    assert any(line.split()[5:7] == [lone, "GCP9"] for line in lines[1:])


def test_the_review_session_walks_the_posefree_review_layer(posefree_run):
    from gcp_detect.review.reasons import reason_title
    from gcp_detect.review.session import ReviewSession, why_not_reviewable

    res, _ = posefree_run
    review = res["REVIEW"]
    assert why_not_reviewable(review) is None
    session = ReviewSession(review)
    assert len(session) == review.featureCount() >= 1
    rows = []
    for i in range(len(session)):
        session.go(i)
        rows.append(session.row())
    (lone,) = [r for r in rows if r.reason == "frame_not_connected"]
    assert lone.reason_title == reason_title("frame_not_connected") != "frame_not_connected" and lone.reason_help
    session.go(rows.index(lone))
    chip = session.chip()
    assert chip.size > 0 and chip.detected == pytest.approx(lone.detected)
    session.accept()
    assert session.row().decision != "undecided" or session.row().accept
