"""Raw frames end to end: synthetic frames with known poses and GNSS errors, every observation
checked against the truth of the renderer (an independent inverse-mapping camera)."""

import csv
import json
import math
import os
import shutil

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.frames import FramesParams, associate_frame, fit_similarity, run_frames, write_frame_outputs
from gcp_detect.gcp_plugin.records import REASONS, VALIDATED
from gcp_detect.gcp_plugin.survey import read_survey
from gcp_detect.gcp_plugin.targets import resolve_templates

CRS = "EPSG:32633"
CENTRE = (650000.0, 5000000.0)


def _errors(n, seed, horizontal=3.0):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        a = rng.uniform(0, 2 * math.pi)
        out.append(sf.PoseError(horizontal * math.cos(a), horizontal * math.sin(a), float(rng.uniform(-2, 2)),
                                float(rng.uniform(-2, 2)), float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1))))
    return out


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    """Six frames (nadir and pitch -80, GNSS errors of 3 m), six GCPs, a decoy target, distractors."""
    d = tmp_path_factory.mktemp("frames")
    scene = sf.make_scene(CRS, CENTRE, n_gcps=6, spacing_m=11.0, size_m=0.6, n_decoys=1, n_distractors=14,
                          extent_m=40.0, seed=11)
    poses = sf.flight(scene, CENTRE, 40.0, 1400.0, 1000, 700, rows=2, cols=3, step_m=(8.0, 8.0),
                      pitches=(-90.0, -80.0), seed=11)
    frames = [sf.write_frame(str(d / f"DJI_{k:04d}.JPG"), scene, p, e)
              for k, (p, e) in enumerate(zip(poses, _errors(len(poses), 11)))]
    sf.write_survey(str(d / "gcps.csv"), scene)
    return d, scene, frames


def _run(block, **kw):
    d, scene, frames = block
    survey = read_survey(str(d / "gcps.csv"), CRS, "orthometric")
    return run_frames([str(d)], resolve_templates([], "checkerboard", "0.6m"), survey, FramesParams(**kw))


def _check_against_truth(result, scene, frames):
    truth = {(f.path, n): uv for f in frames for n, uv in f.truth.items()}
    assert truth, "the block must see GCPs"
    validated = [o for o in result.observations if o.status == VALIDATED]
    for o in validated:  # every validated observation has the right name and lies on its target
        f = next(fr for fr in frames if fr.path == o.file)
        yaw = sf.grid_yaw(CRS, f.pose.x, f.pose.y, f.pose.yaw_deg)
        s = next(g for g in scene.gcps if g.name == o.gcp_name)
        uv = sf.project(f.pose, yaw, np.array([[s.x, s.y, scene.ground_z]]))[0]
        assert math.hypot(o.pixel[0] - uv[0], o.pixel[1] - uv[1]) < 0.5, (o.file, o.gcp_name)
    for (path, name), uv in truth.items():  # every GCP wholly in a frame is observed there
        hits = [o for o in validated if o.file == path and o.gcp_name == name]
        assert len(hits) == 1, (path, name)
        assert math.hypot(hits[0].pixel[0] - uv[0], hits[0].pixel[1] - uv[1]) < 0.5
    return truth, validated


def test_every_visible_gcp_observed_within_half_a_pixel(block):
    d, scene, frames = block
    result = _run(block)
    assert [f["status"] for f in result.frames] == ["ok"] * len(frames)
    truth, validated = _check_against_truth(result, scene, frames)
    errors = [math.hypot(o.pixel[0] - truth[(o.file, o.gcp_name)][0], o.pixel[1] - truth[(o.file, o.gcp_name)][1])
              for o in validated if (o.file, o.gcp_name) in truth]
    assert max(errors) < 0.2
    assert len({n for _, n in truth}) >= 4 and sum(f.pose.pitch_deg == -80.0 for f in frames) == 3
    # The decoy target (not surveyed) is reported, never given a GCP name as validated.
    for f in frames:
        for dx, dy in f.decoys:
            near = [o for o in validated if o.file == f.path and math.hypot(o.pixel[0] - dx, o.pixel[1] - dy) < 3]
            assert not near


def test_outputs_independent_of_workers(block):
    a, b = _run(block, max_workers=1), _run(block, max_workers=2, progressive=False)
    key = [(o.file, o.gcp_name, round(o.pixel[0], 6), round(o.pixel[1], 6), o.status) for o in a.observations]
    again = _run(block, max_workers=2)
    assert key == [(o.file, o.gcp_name, round(o.pixel[0], 6), round(o.pixel[1], 6), o.status) for o in again.observations]
    # The full-window search finds the same validated observations as the progressive one.
    va = sorted((o.file, o.gcp_name) for o in a.exported)
    assert va == sorted((o.file, o.gcp_name) for o in b.exported)


def read_odm(path):
    """OpenDroneMap's gcp_list.txt as its GCPFile reads it: the SRS line, then lines of at least six
    whitespace-separated fields (fewer is 'Malformed GCP line'); x y z px py image [extras]."""
    with open(path, encoding="utf-8") as fh:
        lines = [line.strip() for line in fh.read().strip().split("\n")]
    malformed, entries = [], []
    for line in lines[1:]:
        if line and not line.startswith("#"):
            parts = line.split()
            if len(parts) < 6:
                malformed.append(line)
                continue
            x, y, z, px, py = (float(v) for v in parts[:5])
            entries.append((x, y, z, px, py, parts[5], " ".join(parts[6:])))
    return lines[0], entries, malformed


def test_outputs_and_odm_multi_observation_list(block, tmp_path):
    d, scene, frames = block
    result = _run(block)
    out = tmp_path / "out"
    out.mkdir()
    doc = write_frame_outputs(result, str(out), "blk", ("odm", "metashape", "pix4d"))
    srs, entries, malformed = read_odm(str(out / "blk_gcp_list.txt"))
    assert srs == "EPSG:32633" and not malformed
    assert len(entries) == len(result.exported)
    by_gcp = {}
    for x, y, z, px, py, image, name in entries:
        by_gcp.setdefault(name, []).append(image)
        o = next(o for o in result.exported if os.path.basename(o.file) == image and o.gcp_name == name)
        assert (px, py) == pytest.approx((o.pixel[0] - 0.5, o.pixel[1] - 0.5), abs=1e-3)  # OpenSfM: centres at integers
        g = next(g for g in scene.gcps if g.name == name)
        assert (x, y, z) == pytest.approx((g.x, g.y, scene.ground_z), abs=1e-3)
    assert max(len(v) for v in by_gcp.values()) >= 3  # several image observations per GCP
    with open(out / "blk_frames_observations.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == len(result.exported) and all(r["exif_orientation"] == "1" for r in rows)
    assert all(r["predicted_x"] and r["status"] == "validated" for r in rows)
    with open(out / "blk_frames_review.csv", encoding="utf-8") as fh:
        review = list(csv.DictReader(fh))
    assert len(review) == len(result.review)
    for r in review:
        assert r["reason"] in REASONS and os.path.isfile(out / r["chip"])
    audit = json.loads((out / "blk_frames_audit.json").read_text())
    assert len(audit["frames"]) == len(frames) and all(f["pose"]["attitude_source"] == "xmp_gimbal"
                                                       for f in audit["frames"])
    assert audit["kind"] == "frames" and doc["summary"]["total_detections"] == len(result.records)
    assert {e["format"] for e in audit["exports"]} >= {"odm", "metashape_projections", "pix4d_marks"}


def test_bad_frame_is_listed_and_the_others_go_on(block, tmp_path):
    d, scene, frames = block
    folder = tmp_path / "mixed"
    folder.mkdir()
    for f in frames[:2]:
        shutil.copy(f.path, folder)
    data = open(frames[2].path, "rb").read()
    (folder / "DJI_0002.JPG").write_bytes(data[: len(data) // 2])  # truncated
    sf.write_frame(str(folder / "DJI_0009.JPG"), scene, frames[3].pose, tags=sf.TagOptions(gps=False))
    survey = read_survey(str(d / "gcps.csv"), CRS)
    result = run_frames([str(folder)], resolve_templates([], "checkerboard", "0.6m"), survey)
    status = {os.path.basename(f["path"]): (f["status"], f["reason"]) for f in result.frames}
    assert status["DJI_0000.JPG"][0] == status["DJI_0001.JPG"][0] == "ok"
    assert status["DJI_0002.JPG"][0] == "skipped" and "truncated" in status["DJI_0002.JPG"][1]
    assert status["DJI_0009.JPG"][0] == "skipped" and "no GPS position" in status["DJI_0009.JPG"][1]
    assert result.exported


def test_frame_that_sees_no_gcp_is_never_decoded(block, tmp_path):
    d, scene, frames = block
    far = frames[0].pose
    far = sf.TruePose(far.x + 400.0, far.y, far.z, far.yaw_deg, -90.0, 0.0, far.focal_px, far.width, far.height)
    path = str(tmp_path / "far.jpg")
    sf.write_frame(path, scene, far)
    survey = read_survey(str(d / "gcps.csv"), CRS)
    result = run_frames([path, frames[0].path], resolve_templates([], "checkerboard", "0.6m"), survey)
    assert [f["decoded"] for f in result.frames] == [False, True]
    assert result.frames[0]["predicted"] == [] and result.frames[0]["status"] == "ok"


def test_frame_fit_resolves_neighbours_by_geometry():
    """Two GCPs both inside each other's windows: the common shift decides who is who."""
    uv = np.array([[400.0, 300.0], [460.0, 300.0], [700.0, 520.0]])
    shift = np.array([55.0, 4.0])  # a GNSS offset: every prediction moves alike
    cands = [type("C", (), {"x": x, "y": y})() for x, y in uv + shift]
    shifts = np.zeros((7, 3, 2))
    shifts[0, :, 0] = shifts[1, :, 1] = 150.0  # horizontal error, common to all points
    assign, reasons, fit = associate_frame(uv, np.full(3, 200.0), shifts, [6.0] * 3, cands)
    assert assign == {0: 0, 1: 1, 2: 2} and not reasons
    assert fit["inliers"] == 3 and fit["shift_px"] == pytest.approx(list(shift))
    # A wrong third detection (off the common geometry) is not given GCP 2 as validated.
    cands[2].x += 40.0
    assign, reasons, fit = associate_frame(uv, np.full(3, 200.0), shifts, [6.0] * 3, cands)
    assert assign == {0: 0, 1: 1} and reasons[2] == ["frame_fit_outlier"]


def test_fit_similarity_recovers_a_known_transform():
    rng = np.random.default_rng(0)
    src = rng.uniform(0, 1000, (6, 2))
    a = math.radians(3.0)
    m = 1.04 * np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    dst = src @ m.T + [12.0, -7.5]
    model = fit_similarity(src, dst)
    assert model[:, :2] == pytest.approx(m) and model[:, 2] == pytest.approx([12.0, -7.5])
