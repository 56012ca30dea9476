"""Raw frames end to end: synthetic frames with known poses and GNSS errors, every observation
checked against the truth of the renderer (an independent inverse-mapping camera)."""

import csv
import dataclasses
import json
import math
import os
import shutil

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.frames import FramesParams, associate_frame, fit_similarity, run_frames, write_frame_outputs
from gcp_detect.gcp_plugin.records import REASONS, REVIEW, VALIDATED
from gcp_detect.gcp_plugin.survey import read_survey
from gcp_detect.gcp_plugin.targets import resolve_templates

CRS = "EPSG:32633"
CENTRE = (650000.0, 5000000.0)


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    """Six frames (nadir and pitch -80, GNSS errors of 3 m), six GCPs, a decoy target, distractors."""
    d = tmp_path_factory.mktemp("frames")
    scene = sf.make_scene(CRS, CENTRE, n_gcps=6, spacing_m=11.0, size_m=0.6, n_decoys=1, n_distractors=14,
                          extent_m=40.0, seed=11)
    poses = sf.flight(scene, CENTRE, 40.0, 1400.0, 1000, 700, rows=2, cols=3, step_m=(8.0, 8.0),
                      pitches=(-90.0, -80.0), seed=11)
    frames = [sf.write_frame(str(d / f"DJI_{k:04d}.JPG"), scene, p, e)
              for k, (p, e) in enumerate(zip(poses, sf.random_pose_errors(len(poses), 11)))]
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


def _without_run_details(doc):
    """The audit without what may differ between two runs of the same inputs: the time and the
    worker count (a parameter of the run, not of its result)."""
    doc = json.loads(json.dumps(doc))
    doc["summary"].pop("timestamp")
    doc["parameters"].pop("max_workers")
    return doc


def _written(folder):
    """Every file under ``folder`` (relative path -> bytes)."""
    return {os.path.relpath(os.path.join(r, n), folder): open(os.path.join(r, n), "rb").read()
            for r, _, names in os.walk(folder) for n in names}


def test_outputs_independent_of_workers(block, tmp_path):
    a, b = _run(block, max_workers=1), _run(block, max_workers=2, progressive=False)
    key = [(o.file, o.gcp_name, round(o.pixel[0], 6), round(o.pixel[1], 6), o.status) for o in a.observations]
    again = _run(block, max_workers=2)
    assert key == [(o.file, o.gcp_name, round(o.pixel[0], 6), round(o.pixel[1], 6), o.status) for o in again.observations]
    # The full-window search finds the same validated observations as the progressive one.
    va = sorted((o.file, o.gcp_name) for o in a.exported)
    assert va == sorted((o.file, o.gcp_name) for o in b.exported)
    # Written (into the same folder, one after the other: the paths in the audit's warnings are the
    # same): every CSV, export and chip byte for byte; the audit but for the time and the worker count.
    docs, snapshots = [], []
    for result in (a, again):
        docs.append(write_frame_outputs(result, str(tmp_path), "blk", ("odm", "metashape", "pix4d")))
        snapshots.append(_written(tmp_path))
    one, two = snapshots
    assert "blk_gcp_list.txt" in one and any(k.startswith("blk_chips" + os.sep) for k in one)
    audit = "blk_frames_audit.json"
    assert {k: v for k, v in one.items() if k != audit} == {k: v for k, v in two.items() if k != audit}
    assert docs[0]["parameters"]["max_workers"] == 1 and docs[1]["parameters"]["max_workers"] == 2
    assert _without_run_details(json.loads(one[audit])) == _without_run_details(json.loads(two[audit]))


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


def test_coded_targets_tied_by_id_and_checked_by_position(tmp_path):
    """ArUco GCPs in frames: each observation named by its decoded ID; a marker carrying the ID of
    a surveyed GCP that this frame does not see (beside GCP3) goes to review as
    code_far_from_survey; a marker with an ID no GCP has is unmatched_detection."""
    import dataclasses

    scene = sf.make_scene(CRS, CENTRE, n_gcps=4, spacing_m=6.0, size_m=1.0, n_decoys=1, n_distractors=8,
                          extent_m=20.0, seed=3, coded="aruco_4x4_50")
    assert [g.kind for g in scene.gcps] == [f"aruco_4x4_50:{k}" for k in (1, 2, 3, 4)]
    g3 = scene.gcps[2]
    far = sf.GroundShape("aruco_4x4_50:5", CENTRE[0] + 300.0, CENTRE[1], 1.0, 0.0, "GCP5")  # surveyed, in no frame
    fake = sf.GroundShape("aruco_4x4_50:5", g3.x + 2.5, g3.y + 1.0, 1.0, 20.0)  # GCP5's code, 300 m from GCP5
    scene = dataclasses.replace(scene, shapes=scene.shapes + (far, fake))
    poses = sf.flight(scene, CENTRE, 30.0, 1400.0, 1000, 700, rows=2, cols=2, step_m=(4.0, 4.0),
                      pitches=(-90.0, -80.0), seed=3)
    frames = [sf.write_frame(str(tmp_path / f"DJI_{k:04d}.JPG"), scene, p, e)
              for k, (p, e) in enumerate(zip(poses, sf.random_pose_errors(len(poses), 3)))]
    sf.write_survey(str(tmp_path / "gcps.csv"), scene)
    survey = read_survey(str(tmp_path / "gcps.csv"), CRS)
    result = run_frames([str(tmp_path)], [], survey, FramesParams(coded="aruco_4x4_50", target_size_m=1.0))
    truth, validated = _check_against_truth(result, scene, frames)
    assert all(o.marker_id == o.gcp_name[3:] for o in validated)
    assert len({n for _, n in truth}) == 4
    fakes = [o for o in result.records if o.marker_id == "5"]
    assert fakes and all(o.status != VALIDATED and "code_far_from_survey" in o.reasons and o.gcp_name == "GCP5"
                         for o in fakes)
    for o in fakes:  # it is the marker beside GCP3, not GCP5's
        f = next(fr for fr in frames if fr.path == o.file)
        yaw = sf.grid_yaw(CRS, f.pose.x, f.pose.y, f.pose.yaw_deg)
        uv = sf.project(f.pose, yaw, np.array([[fake.x, fake.y, scene.ground_z]]))[0]
        assert math.hypot(o.pixel[0] - uv[0], o.pixel[1] - uv[1]) < 1.0
    unknown = [o for o in result.records if o.marker_id == "14"]
    assert all(o.status != VALIDATED and o.reasons == ["unmatched_detection"] for o in unknown)


def _outcome(angle_image_deg, k):
    from gcp_detect.gcp_plugin.camera import make_camera
    from gcp_detect.gcp_plugin.frames import FrameOutcome
    from gcp_detect.gcp_plugin.records import Detection

    cam = make_camera(0.0, 0.0, 100.0, 0.0, -90.0, 0.0, 1000.0, 1000, 1000)
    d = Detection(f"f{k}.jpg", (500.0, 500.0), 0.95, 1.0, "checkerboard", angle_deg=angle_image_deg,
                  gcp_name="GCP1", surveyed=(0.0, 0.0, 0.0), status=VALIDATED)
    return FrameOutcome(k, d.file, "ok", observations=[d], camera=cam)


@pytest.mark.parametrize("order, angles, bad", [
    (2, [10.0, 190.0, 11.0, 100.0], [False, False, False, True]),  # half turn alike; a quarter turn is not
    (4, [10.0, 100.0, 191.0, 55.0], [False, False, False, True]),  # a cross: quarter turns alike
    (0, [10.0, 100.0, 190.0, 55.0], [False, False, False, False]),  # a ring: no angle to compare
])
def test_cross_frame_orientation_modulo_the_symmetry_period(order, angles, bad):
    from gcp_detect.gcp_plugin.frames import cross_frame_check

    outcomes = [_outcome(a, k) for k, a in enumerate(angles)]
    cross_frame_check(outcomes, {"checkerboard": order}, yaw_tol_deg=15.0)
    assert ["inconsistent_across_frames" in o.observations[0].reasons for o in outcomes] == bad


def _cross_outcomes(angles, scales=None):
    scales = scales or [1.0] * len(angles)
    outcomes = [_outcome(a, k) for k, a in enumerate(angles)]
    for o, s in zip(outcomes, scales):
        o.observations[0].scale = s
    return outcomes


def _inconsistent(outcomes):
    return ["inconsistent_across_frames" in o.observations[0].reasons for o in outcomes]


@pytest.mark.parametrize("angles, bad", [
    ([10.0, 50.0, 10.0], [False, True, False]),  # the outlier goes to review, the two that agree stay
    ([50.0, 10.0, 10.0], [True, False, False]),  # whatever the order of the frames
    ([10.0, 10.0, 50.0], [False, False, True]),
    ([10.0, 50.0], [True, True]),  # two that disagree: nothing says which is right, neither is trusted
    ([10.0, 20.0], [False, False]),  # two that agree
    ([10.0, 50.0, 90.0], [True, True, True]),  # no majority
    ([10.0, 50.0, 12.0, 48.0], [True, True, True, True]),  # two against two: no majority
    ([10.0, 50.0, 12.0, 48.0, 11.0], [False, True, False, True, False]),
    ([170.0, 5.0, 100.0], [False, False, True]),  # 170 and 5 are 15 deg apart modulo 180
])
def test_cross_frame_consensus_is_a_majority_decided_before_any_mark(angles, bad):
    from gcp_detect.gcp_plugin.frames import cross_frame_check

    outcomes = _cross_outcomes(angles)
    cross_frame_check(outcomes, {"checkerboard": 2}, yaw_tol_deg=15.0)
    assert _inconsistent(outcomes) == bad
    assert [o.observations[0].status == VALIDATED for o in outcomes] == [not b for b in bad]


def test_cross_frame_size_and_doubted_observations():
    from gcp_detect.gcp_plugin.frames import cross_frame_check, set_reasons

    outcomes = _cross_outcomes([10.0, 10.0, 10.0], [1.0, 1.7, 1.05])  # the middle target is 70 % larger
    cross_frame_check(outcomes, {"checkerboard": 2}, yaw_tol_deg=15.0)
    assert _inconsistent(outcomes) == [False, True, False]
    # An observation its frame already doubts is no reference; it is marked when it is off the consensus.
    outcomes = _cross_outcomes([10.0, 50.0, 10.0, 80.0])
    set_reasons(outcomes[3].observations[0], ["frame_fit_outlier"])
    set_reasons(outcomes[2].observations[0], ["frame_fit_outlier"])
    cross_frame_check(outcomes, {"checkerboard": 2}, yaw_tol_deg=15.0)
    assert _inconsistent(outcomes) == [True, True, False, False]  # 10 vs 50 clean: no majority; the doubted unjudged
    outcomes = _cross_outcomes([10.0, 12.0, 50.0, 80.0, 11.0])
    set_reasons(outcomes[3].observations[0], ["frame_fit_outlier"])
    cross_frame_check(outcomes, {"checkerboard": 2}, yaw_tol_deg=15.0)
    assert _inconsistent(outcomes) == [False, False, True, True, False]


def _checker(img, cx, cy, side):
    """A 2 x 2 checkerboard of ``side`` px centred on (cx, cy), drawn with 8 x 8 supersampling."""
    h, w = img.shape
    ss = (np.arange(8) + 0.5) / 8
    ys, xs = np.mgrid[0:h, 0:w]
    acc = np.zeros_like(img)
    for oy in ss:
        for ox in ss:
            u, v = xs + ox - cx, ys + oy - cy
            inside = (np.abs(u) < side / 2) & (np.abs(v) < side / 2)
            acc += np.where(inside, np.where((u > 0) == (v > 0), 230.0, 25.0), img)
    img[:] = acc / 64.0


def test_a_window_inside_a_searched_one_is_searched_at_its_own_sizes():
    """The far GCP's window lies inside the near GCP's, which was searched for larger targets:
    it is searched again at its sizes; a window already searched at its sizes is not."""
    from gcp_detect.gcp_plugin.frames import FrameContext, Searcher
    from gcp_detect.gcp_plugin.pipeline import DetectParams

    rng = np.random.default_rng(1)
    img = 120.0 + rng.normal(0, 3.0, (320, 320))
    _checker(img, 100.0, 100.0, 32.0)
    _checker(img, 220.0, 220.0, 13.0)
    ctx = FrameContext("", (), (), 0.0, tuple(resolve_templates([], "checkerboard", "0.6m")), FramesParams())
    searcher = Searcher(np.clip(img, 0, 255).astype(np.uint8), ctx, DetectParams(max_workers=1))
    searcher.run((0, 0, 320, 320), 27.0, 38.0)
    assert [round(c.x) for c in searcher.cands if abs(c.x - 220) < 3 and abs(c.y - 220) < 3 and
            abs(c.footprint - 13) < 2] == []  # not found at the near GCP's sizes
    pixels = searcher.pixels
    searcher.run((180, 180, 260, 260), 11.0, 15.0)
    assert searcher.pixels == pixels + 80 * 80
    small = [c for c in searcher.cands if math.hypot(c.x - 220, c.y - 220) < 0.5]
    assert small and abs(small[0].footprint - 13.0) < 2.0
    searcher.run((190, 190, 250, 250), 28.0, 36.0)  # inside a window searched at these sizes: skipped
    searcher.run((190, 190, 250, 250), 11.5, 14.5)
    assert searcher.pixels == pixels + 80 * 80


def _projected_side(pose, scene, g):
    """The target's side in pixels in the true camera: the square root of its projected area."""
    yaw = sf.grid_yaw(CRS, pose.x, pose.y, pose.yaw_deg)
    h = g.size_m / 2
    c = sf.project(pose, yaw, np.array([[g.x + dx, g.y + dy, scene.ground_z]
                                        for dx, dy in ((-h, -h), (h, -h), (h, h), (-h, h))]))
    x, y = c[:, 0], c[:, 1]
    return math.sqrt(abs(float(np.dot(x, np.roll(y, 1)) - np.dot(y, np.roll(x, 1)))) / 2)


@pytest.fixture(scope="module")
def oblique(tmp_path_factory):
    """Two frames at pitch -60, looking west (yaw 270) and east (yaw 90) over the same 16 GCPs:
    the near targets are 1.7 times the size of the far ones (in area, 2.9 times), and each GCP near in one frame is
    far in the other."""
    d = tmp_path_factory.mktemp("oblique")
    scene = sf.make_scene(CRS, CENTRE, n_gcps=16, spacing_m=9.0, size_m=1.0, n_decoys=0, n_distractors=8,
                          extent_m=40.0, seed=5)
    frames = []
    for k, (yaw, err) in enumerate(((270.0, sf.PoseError(2.0, -1.5, 1.0, 1.5, 1.0, -0.5)),
                                    (90.0, sf.PoseError(-1.0, 2.5, -1.5, -1.0, 0.5, 0.5)))):
        a = math.radians(yaw)
        pose = sf.TruePose(CENTRE[0] - 22 * math.sin(a), CENTRE[1] - 22 * math.cos(a), scene.ground_z + 35.0, yaw,
                           -60.0, 0.5, 1000.0, 1200, 1000)
        frames.append(sf.write_frame(str(d / f"DJI_{k:04d}.JPG"), scene, pose, err))
    sf.write_survey(str(d / "gcps.csv"), scene)
    return d, scene, frames


@pytest.mark.parametrize("progressive", [True, False])
def test_oblique_frames_near_and_far_targets_all_found(oblique, progressive):
    d, scene, frames = oblique
    for f in frames:
        sides = [_projected_side(f.pose, scene, g) for g in scene.gcps if g.name in f.truth]
        assert len(sides) >= 12 and max(sides) / min(sides) > 1.6
    survey = read_survey(str(d / "gcps.csv"), CRS, "orthometric")
    result = run_frames([str(d)], resolve_templates([], "checkerboard", "1.0m"), survey,
                        FramesParams(progressive=progressive))
    truth, validated = _check_against_truth(result, scene, frames)
    assert len(validated) == len(truth)  # nothing validated that the truth does not have
    # The expected sizes follow the oblique view: measured / expected agrees near and far.
    assert all(0.6 < o.scale < 1.25 for o in validated), sorted(round(o.scale, 2) for o in validated)


def test_a_repeated_file_name_is_skipped_naming_both_paths(block, tmp_path):
    """flight1/DJI_0000.JPG and flight2/DJI_0000.JPG: the exports name images by file name, so
    the second (in the run's order) is skipped with a reason naming both; the others go on."""
    d, scene, frames = block
    one, two = tmp_path / "flight1", tmp_path / "flight2"
    one.mkdir()
    two.mkdir()
    shutil.copy(frames[0].path, one / "DJI_0000.JPG")
    shutil.copy(frames[1].path, one / "DJI_0001.JPG")
    shutil.copy(frames[2].path, two / "dji_0000.jpg")  # another frame; the same name but for the case
    shutil.copy(frames[3].path, two / "DJI_0003.JPG")
    survey = read_survey(str(d / "gcps.csv"), CRS, "orthometric")
    result = run_frames([str(one), str(two)], resolve_templates([], "checkerboard", "0.6m"), survey)
    status = [(os.path.relpath(f["path"], tmp_path), f["status"]) for f in result.frames]
    assert status == [(os.path.join("flight1", "DJI_0000.JPG"), "ok"), (os.path.join("flight1", "DJI_0001.JPG"), "ok"),
                      (os.path.join("flight2", "DJI_0003.JPG"), "ok"), (os.path.join("flight2", "dji_0000.jpg"), "skipped")]
    reason = result.frames[3]["reason"]
    assert str(two / "dji_0000.jpg") in reason and str(one / "DJI_0000.JPG") in reason and "file name" in reason
    assert result.frames[3]["decoded"] is False
    assert not [o for o in result.records if o.file == str(two / "dji_0000.jpg")]
    source = {"DJI_0000.JPG": frames[0], "DJI_0001.JPG": frames[1], "DJI_0003.JPG": frames[3]}
    for o in result.exported:  # each on its own frame's target: no observation of the skipped frame's
        f = source[os.path.basename(o.file)]
        g = next(g for g in scene.gcps if g.name == o.gcp_name)
        uv = sf.project(f.pose, sf.grid_yaw(CRS, f.pose.x, f.pose.y, f.pose.yaw_deg), np.array([[g.x, g.y, scene.ground_z]]))[0]
        assert math.hypot(o.pixel[0] - uv[0], o.pixel[1] - uv[1]) < 0.5, (o.file, o.gcp_name)
    truth = {(name, n) for name, f in source.items() for n in f.truth}
    assert truth <= {(os.path.basename(o.file), o.gcp_name) for o in result.exported}


def test_chips_replace_the_previous_runs_only_when_the_outputs_are_written(block, tmp_path, monkeypatch):
    from gcp_detect.gcp_plugin.frames import chip_key
    from gcp_detect.gcp_plugin.frames import outputs as frame_outputs

    result = _run(block)
    assert result.review and result.chips
    write_frame_outputs(result, str(tmp_path), "blk")
    chips = tmp_path / "blk_chips"
    first = sorted(p.name for p in chips.iterdir())
    assert first and all(n.endswith(".png") for n in first)
    (chips / "DJI_9999.JPG_GCP1_1_1.png").write_bytes(b"a chip of an earlier run")
    before = _written(tmp_path)

    def broken(doc, path):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(frame_outputs, "write_audit", broken)  # the audit is written last
    with pytest.raises(OSError):
        write_frame_outputs(result, str(tmp_path), "blk", ("odm",))
    assert _written(tmp_path) == before  # nothing changed: the chips, the CSVs, no export, no staging folder
    assert sorted(os.listdir(tmp_path)) == sorted({k.split(os.sep)[0] for k in before})
    monkeypatch.undo()
    write_frame_outputs(result, str(tmp_path), "blk")
    assert sorted(p.name for p in chips.iterdir()) == first  # the earlier run's chip is gone
    with open(tmp_path / "blk_frames_review.csv", encoding="utf-8") as fh:
        listed = sorted(os.path.basename(r["chip"]) for r in csv.DictReader(fh) if r["chip"])
    assert listed == first
    # A run with nothing for review removes the chips folder.
    for o in result.review:
        result.chips.pop(chip_key(o), None)
    write_frame_outputs(result, str(tmp_path), "blk")
    assert not chips.exists() and not [n for n in os.listdir(tmp_path) if n.startswith(".")]


def test_exports_the_data_cannot_fill_are_skipped_and_the_rest_is_written(block, tmp_path):
    """Nothing validated: no ODM/Metashape/Pix4D file, a warning each, recorded in the audit; the
    CSVs, chips and audit are written. Pix4D without surveyed heights: the same for Pix4D, and
    the formats that can be written are."""
    from gcp_detect.gcp_plugin.frames import set_reasons

    d, scene, frames = block
    result = _run(block)
    for o in result.observations:
        set_reasons(o, list(o.reasons) + ["frame_fit_outlier"])
    warned = []
    doc = write_frame_outputs(result, str(tmp_path), "blk", ("odm", "metashape", "pix4d"), on_warning=warned.append)
    assert [e["format"] for e in doc["exports_skipped"]] == ["odm", "metashape", "pix4d"]
    assert all("nothing to write" in e["reason"] for e in doc["exports_skipped"])
    assert len(warned) == 3 and all("export not written" in w for w in warned)
    audit = json.loads((tmp_path / "blk_frames_audit.json").read_text())
    assert audit["exports_skipped"] == doc["exports_skipped"] and set(warned) <= set(audit["warnings"])
    assert {e["format"] for e in audit["exports"]} == {"frames_observations", "frames_review", "frames_missing"}
    assert not [n for n in os.listdir(tmp_path) if "gcp_list" in n or "metashape" in n or "pix4d" in n]
    with open(tmp_path / "blk_frames_review.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == len(result.review) and all(os.path.isfile(tmp_path / r["chip"]) for r in rows)
    # No surveyed heights: Pix4D refuses (it needs z); Metashape is written.
    sf.write_survey(str(tmp_path / "flat.csv"), scene, heights=False)
    result = run_frames([str(d)], resolve_templates([], "checkerboard", "0.6m"), read_survey(str(tmp_path / "flat.csv"), CRS))
    out = tmp_path / "noz"
    out.mkdir()
    doc = write_frame_outputs(result, str(out), "blk", ("odm", "metashape", "pix4d"))
    skipped = {e["format"]: e["reason"] for e in doc["exports_skipped"]}
    assert "pix4d" in skipped and "metashape" not in skipped  # (ODM too may refuse GCPs without heights)
    assert all("no surveyed height" in r and str(out) not in r for r in skipped.values())
    assert {e["format"] for e in doc["exports"]} >= {"metashape_reference", "metashape_projections"}
    assert not [n for n in os.listdir(out) if "pix4d" in n]


def test_a_lone_observation_nothing_checks_goes_to_review():
    from gcp_detect.gcp_plugin.frames import unconfirmed_check

    def frame(k, *names):
        o = _outcome(0.0, k)
        base = o.observations[0]
        o.observations = [dataclasses.replace(base, gcp_name=n, pixel=(100.0 + 50 * i, 500.0)) for i, n in enumerate(names)]
        return o

    # GCP1 alone in frame 0 and nowhere else: unchecked. GCP2 alone in frame 1 but also in frame 2
    # (cross-frame check). GCP3 and GCP4 share frame 3 (the frame's fit checks them).
    outcomes = [frame(0, "GCP1"), frame(1, "GCP2"), frame(2, "GCP2"), frame(3, "GCP3", "GCP4")]
    unconfirmed_check(outcomes)
    flagged = [(o.index, d.gcp_name) for o in outcomes for d in o.observations if d.reasons]
    assert flagged == [(0, "GCP1")]
    assert outcomes[0].observations[0].status == REVIEW and outcomes[0].observations[0].reason == "unconfirmed_observation"


def test_result_association_chips_and_export_refusals_from_the_data(block, tmp_path, monkeypatch):
    """``FramesResult.association`` is an attribute, as ``RunResult.association``; a chip belongs to
    its detection's data (a copy finds it); whether an export can be written is decided without
    writing anything anywhere."""
    import copy
    import tempfile

    from gcp_detect.gcp_plugin import atomic, export
    from gcp_detect.gcp_plugin.associate import Association
    from gcp_detect.gcp_plugin.frames import export_refusal

    d, scene, frames = block
    result = _run(block)
    assert isinstance(result.association, Association) and result.association.exportable
    assert len(result.association.matches) == len(result.observations)
    review = result.review
    assert review and all(result.chip(r) for r in review)
    assert [result.chip(copy.copy(r)) for r in review] == [result.chip(r) for r in review]

    def no_writing(*args, **kwargs):
        raise AssertionError("an export check wrote a file")

    for module, name in ((tempfile, "TemporaryDirectory"), (tempfile, "mkdtemp"), (export, "atomic_open"),
                         (atomic, "atomic_open")):
        monkeypatch.setattr(module, name, no_writing)
    assert export_refusal(result, "blk", "odm") is None
    assert export_refusal(result, "blk", "metashape") is None
    sf.write_survey(str(tmp_path / "flat.csv"), scene, heights=False)
    monkeypatch.undo()
    flat = run_frames([str(d)], resolve_templates([], "checkerboard", "0.6m"), read_survey(str(tmp_path / "flat.csv"), CRS))
    for module, name in ((tempfile, "TemporaryDirectory"), (tempfile, "mkdtemp"), (export, "atomic_open"),
                         (atomic, "atomic_open")):
        monkeypatch.setattr(module, name, no_writing)
    reason = export_refusal(flat, "blk", "pix4d")
    assert reason and "no surveyed height" in reason
    assert export_refusal(flat, "blk", "metashape") is None
    assert sorted(os.listdir(tmp_path)) == ["flat.csv"]
