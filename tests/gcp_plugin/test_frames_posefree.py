"""Frames without poses end to end (gcp_plugin.frames.posefree): a rendered block written without GPS
tags, searched whole and named by the survey's geometry, every name checked against the renderer's truth."""

import csv
import json
import math
import os
import pickle
import shutil
from dataclasses import replace

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.cli import main
from gcp_detect.gcp_plugin.errors import Cancelled, InputError
from gcp_detect.gcp_plugin.frames import (
    FrameContext,
    FrameOutcome,
    FramesParams,
    name_frames,
    run_frames,
    set_reasons,
    write_frame_outputs,
)
from gcp_detect.gcp_plugin.frames.posefree import feature_grey, measured_gsd, posefree_job, search_plan
from gcp_detect.gcp_plugin.georef import parse_crs
from gcp_detect.gcp_plugin.naming_block import BlockFrame, name_block
from gcp_detect.gcp_plugin.naming_features import frame_features
from gcp_detect.gcp_plugin.opencv import cv2
from gcp_detect.gcp_plugin.records import REASONS, VALIDATED, Detection
from gcp_detect.gcp_plugin.support import prepare_templates
from gcp_detect.gcp_plugin.survey import read_survey
from gcp_detect.gcp_plugin.targets import resolve_templates

from .test_frames import read_odm

CRS = "EPSG:32633"
CENTRE = (650000.0, 5000000.0)
LONE = (650200.0, 5000000.0)  # one GCP far from the block: its frame overlaps no other
NO_TAGS = sf.TagOptions(gps=False, gimbal=False, flight_yaw=False, relative_altitude=False, absolute_altitude=False,
                        gps_altitude=False)
GSD = 0.03  # 30 m above ground, focal 1000 px


def sf_crs_wkt() -> str:
    return parse_crs(CRS).to_wkt()


def posefree_scene(seed: int = 3) -> sf.Scene:
    """Eight cross GCPs 7 m apart, a decoy cross, one GCP far away, and small stones for the features."""
    base = sf.make_scene(CRS, CENTRE, n_gcps=8, spacing_m=7.0, size_m=0.8, n_decoys=1, n_distractors=0,
                         extent_m=30.0, seed=seed, kind="cross")
    rng = np.random.default_rng(seed + 100)
    stones = []
    while len(stones) < 120:
        x, y = CENTRE[0] + rng.uniform(-22, 22), CENTRE[1] + rng.uniform(-18, 18)
        if min(math.hypot(x - s.x, y - s.y) for s in base.shapes) > 1.2:
            stones.append(sf.GroundShape(("disc", "dark_square", "white_square")[len(stones) % 3], float(x), float(y),
                                         float(rng.uniform(0.12, 0.35)), float(rng.uniform(0, 90))))
    lone = sf.GroundShape("cross", LONE[0] + 1.5, LONE[1] - 1.0, 0.8, 20.0, "GCP9")
    return sf.Scene(base.crs, base.ground_z, base.shapes + (lone,) + tuple(stones), base.seed)


def write_posefree_block(folder, seed: int = 3, lone: bool = True):
    """Four overlapping nadir frames (1000 x 680 px) and, with ``lone``, one frame over the far GCP only;
    no GPS or attitude tags. Returns (scene, frames)."""
    scene = posefree_scene(seed)
    poses = sf.flight(scene, CENTRE, 30.0, 1000.0, 1000, 680, rows=2, cols=2, step_m=(7.0, 7.0), seed=seed)
    if lone:
        poses.append(sf.TruePose(LONE[0], LONE[1], scene.ground_z + 30.0, 10.0, -90.0, 0.0, 1000.0, 1000, 680))
    frames = [sf.write_frame(os.path.join(str(folder), f"IMG_{k:04d}.jpg"), scene, p, tags=NO_TAGS)
              for k, p in enumerate(poses)]
    sf.write_survey(os.path.join(str(folder), "gcps.csv"), scene)
    return scene, frames


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    d = tmp_path_factory.mktemp("posefree")
    scene, frames = write_posefree_block(d)
    return d, scene, frames


def _run(block, paths=None, cancelled=None, **kw):
    d, scene, frames = block
    survey = read_survey(str(d / "gcps.csv"), CRS, "orthometric")
    kw = {"poses": "no", "gsd_m": GSD, **kw}
    return run_frames(paths or [f.path for f in frames], resolve_templates([], "cross", "0.8m"), survey,
                      FramesParams(**kw), cancelled=cancelled)


def _truth_name(frame, pixel, tol=2.0):
    """The GCP whose true projection lies within ``tol`` px (also a target cut by the frame's edge,
    which ``frame.truth`` leaves out), None when none does."""
    scene = posefree_scene()
    yaw = sf.grid_yaw(CRS, frame.pose.x, frame.pose.y, frame.pose.yaw_deg)
    uv = sf.project(frame.pose, yaw, np.array([[g.x, g.y, scene.ground_z] for g in scene.gcps]))
    near = [(math.hypot(pixel[0] - u, pixel[1] - v), g.name) for g, (u, v) in zip(scene.gcps, uv)]
    near = [t for t in near if t[0] <= tol]
    return min(near)[1] if near else None


@pytest.fixture(scope="module")
def result(block):
    return _run(block)


def test_every_target_of_the_connected_frames_is_named_right(block, result):
    d, scene, frames = block
    by_path = {f.path: f for f in frames}
    assert [f["status"] for f in result.frames] == ["ok"] * len(frames)
    assert all(f["pose_free"] for f in result.frames)
    connected = [f for f in frames[:4]]
    for o in result.exported:  # 0 wrong: every validated name is the truth's, on its target
        f = by_path[o.file]
        assert _truth_name(f, o.pixel, 0.5) == o.gcp_name, (o.file, o.pixel, o.gcp_name)
        assert o.surveyed is not None and o.predicted is not None and o.projected is not None
        assert math.hypot(o.pixel[0] - o.predicted[0], o.pixel[1] - o.predicted[1]) < 3.0
    for f in connected:  # every GCP wholly inside a connected frame is named there, once
        for name in f.truth:
            hits = [o for o in result.exported if o.file == f.path and o.gcp_name == name]
            assert len(hits) == 1, (f.path, name)
    audit = {os.path.basename(fr["path"]): fr for fr in result.frames}
    for f in connected:
        fit = audit[os.path.basename(f.path)]["fit"]
        assert fit["connected"].startswith("block:") and fit["links"] and all(ln["inliers"] >= 30 for ln in fit["links"])
        assert fit["kind"] in ("similarity", "homography") and fit["explained"] >= 3 and fit["matrix"]
    roots = {audit[os.path.basename(f.path)]["fit"]["root"] for f in connected}
    assert len(roots) == 1 and result.naming["blocks"][roots.pop()]["gsd_m"] == pytest.approx(GSD, rel=0.1)
    # the decoy cross (not surveyed) is never validated
    for f in frames:
        for dx, dy in f.decoys:
            assert not [o for o in result.exported if o.file == f.path and math.hypot(o.pixel[0] - dx, o.pixel[1] - dy) < 3]


def test_a_lone_frame_with_one_target_goes_to_review_not_connected(block, result):
    d, scene, frames = block
    lone = frames[-1]
    assert list(lone.truth) == ["GCP9"]
    rows = [o for o in result.records if o.file == lone.path]
    assert rows and all(o.status != VALIDATED for o in rows)
    hit = [o for o in rows if math.hypot(o.pixel[0] - lone.truth["GCP9"][0], o.pixel[1] - lone.truth["GCP9"][1]) < 1]
    assert len(hit) == 1 and hit[0].reason == "frame_not_connected" and hit[0].gcp_name is None
    fr = next(fr for fr in result.frames if fr["path"] == lone.path)
    assert fr["fit"]["connected"] == "not connected" and fr["fit"]["links"] == []
    assert fr["fit"]["observations"][0]["reason"] == "frame_not_connected"
    # GCP9 is named in no frame: MISSING says so
    assert {m["gcp_name"]: m["reason"] for m in result.missing} == {"GCP9": "not_found_in_any_frame"}
    assert all(o.reason in REASONS for o in result.review)


def test_outputs_parse_and_the_audit_says_how_each_frame_was_named(block, result, tmp_path):
    d, scene, frames = block
    doc = write_frame_outputs(result, str(tmp_path), "pf", ("odm", "metashape", "pix4d"))
    srs, entries, malformed = read_odm(str(tmp_path / "pf_gcp_list.txt"))
    assert srs == "EPSG:32633" and not malformed and len(entries) == len(result.exported)
    by_gcp = {}
    for x, y, z, px, py, image, name in entries:
        by_gcp.setdefault(name, []).append(image)
        g = next(g for g in scene.gcps if g.name == name)
        assert (x, y, z) == pytest.approx((g.x, g.y, scene.ground_z), abs=1e-3)
        o = next(o for o in result.exported if os.path.basename(o.file) == image and o.gcp_name == name)
        assert (px, py) == pytest.approx((o.pixel[0] - 0.5, o.pixel[1] - 0.5), abs=1e-3)
    assert max(len(v) for v in by_gcp.values()) >= 3
    for name in ("pf_metashape_reference.csv", "pf_metashape_projections.csv", "pf_pix4d_gcps.csv", "pf_pix4d_marks.csv"):
        assert (tmp_path / name).stat().st_size > 0
    with open(tmp_path / "pf_frames_review.csv", encoding="utf-8") as fh:
        review = list(csv.DictReader(fh))
    assert len(review) == len(result.review) and "candidates" in review[0]
    assert all(r["reason"] in REASONS and os.path.isfile(tmp_path / r["chip"]) for r in review)
    audit = json.loads((tmp_path / "pf_frames_audit.json").read_text())
    assert audit["naming"]["links"] and audit["naming"]["components"]
    assert all(f["pose_free"] and f["fit"]["connected"] for f in audit["frames"])
    assert doc["summary"]["total_detections"] == len(result.records)


def _records(res):
    return [d.to_dict() for d in res.records], [{k: v for k, v in f.items()} for f in res.frames], res.missing


def test_same_inputs_same_outputs_whatever_the_worker_count(block, result):
    one = _run(block, max_workers=1)
    assert _records(one) == _records(result)  # result: max_workers 2
    assert one.chips == result.chips and one.naming == result.naming


def test_the_frame_job_finds_the_features_the_naming_would_find(block):
    """Each frame's SIFT features are found in its frame job (OpenCV on one thread, as in a pool of
    several): they are those name_block finds itself on the frame's reduced grey image, they survive
    pickling (worker processes, Dask), and name_block names the same with them as without them."""
    d, scene, frames = block
    params = FramesParams(poses="no", gsd_m=GSD)
    templates, _ = prepare_templates(resolve_templates([], "cross", "0.8m"))
    ctx = FrameContext(sf_crs_wkt(), ("GCP1",), ((CENTRE[0], CENTRE[1], 0.0),), 0.0, tuple(templates), params)
    ctx = replace(ctx, plan=search_plan(templates, params))
    bp = params.naming_params()
    before = cv2.getNumThreads()
    cv2.setNumThreads(1)
    try:
        outs = [posefree_job(i, f.path, ctx, "test") for i, f in enumerate(frames)]
    finally:
        cv2.setNumThreads(before)
    with_features, with_grey = [], []
    for o in outs:
        grey = feature_grey(np.fromfile(o.path, dtype=np.uint8), *o.size)
        found = frame_features(BlockFrame(o.path, [], o.size, grey), bp)  # what name_block finds without them
        got = pickle.loads(pickle.dumps(o)).features
        assert got.key == found.key and got.factor == found.factor and len(got.pts)
        for name in ("pts", "desc", "probe", "probe_pts"):
            a, b = getattr(got, name), getattr(found, name)
            assert isinstance(a, np.ndarray) and a.dtype == b.dtype and np.array_equal(a, b), name
        key, pixels = os.path.basename(o.path), [det.pixel for det in o.detections]
        with_features.append(BlockFrame(key, pixels, o.size, None, features=got))
        with_grey.append(BlockFrame(key, pixels, o.size, grey))
    names, ground = [g.name for g in scene.gcps], [(g.x, g.y) for g in scene.gcps]
    a = name_block(with_features, names, ground, params.naming_hints(), bp)
    b = name_block(with_grey, names, ground, params.naming_hints(), bp)
    assert a.links and any(ob.name for fr in a.frames.values() for ob in fr.observations)
    assert repr(a) == repr(b)


def test_the_coarse_search_cuts_its_tiles_from_one_read_and_finds_the_same(tmp_path, monkeypatch):
    """Frames 10 m up (GSD 1 cm, targets of 80 px: the coarse search reads the JPEG's overview of
    factor 2): the tiles are cut from one decimated read of the frame, never read one by one, and the
    job finds what it finds reading each tile from the file, to the bit."""
    from gcp_detect.gcp_plugin import search
    from gcp_detect.gcp_plugin.frames import posefree

    scene = posefree_scene()
    frames = [sf.write_frame(str(tmp_path / f"LOW_{k}.jpg"), scene,
                             sf.TruePose(CENTRE[0] + dx, CENTRE[1] + dy, scene.ground_z + 10.0, 10.0 * k, -90.0, 0.0,
                                         1000.0, 1000, 680), tags=NO_TAGS)
              for k, (dx, dy) in enumerate([(0.0, 0.0), (0.6, -0.4)])]
    params = FramesParams(poses="no", gsd_m=0.01)
    templates, _ = prepare_templates(resolve_templates([], "cross", "0.8m"))
    ctx = replace(FrameContext(sf_crs_wkt(), ("GCP1",), ((CENTRE[0], CENTRE[1], 0.0),), 0.0, tuple(templates), params),
                  plan=search_plan(templates, params))
    assert min(s.level for s in ctx.plan.searches) >= 2
    reads = []
    read_tile = search.read_tile
    monkeypatch.setattr(search, "read_tile", lambda *a: reads.append(a) or read_tile(*a))
    cut = [posefree_job(i, f.path, ctx, "test") for i, f in enumerate(frames)]
    assert reads == []
    monkeypatch.setattr(posefree, "read_decimated", lambda *a: None)
    each = [posefree_job(i, f.path, ctx, "test") for i, f in enumerate(frames)]
    assert len(reads) >= 2
    for a, b in zip(cut, each):
        assert a.detections and [x.to_dict() for x in a.detections] == [x.to_dict() for x in b.detections]
        assert a.chips == b.chips and a.searched_px == b.searched_px


def test_auto_names_frames_without_a_pose_and_says_why(block):
    d, scene, frames = block
    res = _run(block, paths=[f.path for f in frames[:4]], poses="auto")
    assert all(f["pose_free"] and "no GPS position" in f["pose_free_reason"] for f in res.frames)
    assert len(res.exported) >= 12
    # "yes": a frame without pose is skipped, with the reason; a target in pixels cannot be searched by pose
    with pytest.raises(InputError, match="metres"):
        run_frames([frames[0].path], resolve_templates([], "cross", "27px"), read_survey(str(d / "gcps.csv"), CRS),
                   FramesParams(poses="yes"))
    res = _run(block, paths=[frames[0].path], poses="yes")
    assert res.frames[0]["status"] == "skipped" and "no GPS position" in res.frames[0]["reason"]


def test_a_bad_frame_is_one_message_and_the_others_go_on(block, tmp_path):
    d, scene, frames = block
    folder = tmp_path / "mixed"
    folder.mkdir()
    for f in frames[:4]:
        shutil.copy(f.path, folder)
    data = open(frames[0].path, "rb").read()
    (folder / "IMG_0007.jpg").write_bytes(data[: len(data) // 2])
    (folder / "IMG_0008.jpg").write_bytes(b"not an image at all")
    res = _run(block, paths=[str(folder)])
    status = {os.path.basename(f["path"]): (f["status"], f["reason"]) for f in res.frames}
    assert status["IMG_0007.jpg"][0] == "skipped" and "truncated" in status["IMG_0007.jpg"][1]
    assert str(folder / "IMG_0007.jpg") in status["IMG_0007.jpg"][1]
    assert status["IMG_0008.jpg"][0] == "skipped" and str(folder / "IMG_0008.jpg") in status["IMG_0008.jpg"][1]
    assert "\n" not in status["IMG_0008.jpg"][1]
    assert [s for s, _ in status.values()].count("ok") == 4 and len(res.exported) >= 12


def test_a_weak_detection_gets_a_suggested_name_in_review_an_ambiguous_one_none():
    """name_frames validates only what the gate passed: a low_confidence detection on a GCP's very place
    takes part in the naming and carries that GCP's name as a suggestion, in review with its reason;
    one the gate found ambiguous keeps its reason and no name; the others are named from the layout."""
    names = ("A", "B", "C", "D", "E", "F")
    xyz = ((100.0, 200.0, 0.0), (112.0, 203.0, 0.0), (104.0, 190.0, 0.0), (118.0, 193.0, 0.0), (109.0, 197.0, 0.0),
           (101.0, 195.0, 0.0))
    ctx = FrameContext(sf_crs_wkt(), names, xyz, 0.0, (), FramesParams(poses="no", gsd_m=0.03))
    dets = []
    for k, (x, y, _) in enumerate(xyz):
        det = Detection("a.jpg", ((x - 109.0) / 0.03 + 500.0, -(y - 196.0) / 0.03 + 350.0), 0.9, 1.0, "cross")
        set_reasons(det, ["low_confidence"] if k == 4 else ["ambiguous"] if k == 5 else [])
        dets.append(det)
    out = FrameOutcome(0, "a.jpg", "ok", pose_free="test", detections=dets, size=(1000, 700))
    summary = name_frames([out], ctx)
    assert summary["how"] == {"a.jpg": "alone"}
    assert {d.gcp_name for d in out.observations if d.status == VALIDATED} == {"A", "B", "C", "D"}
    assert dets[4] in out.observations and dets[4].gcp_name == "E"
    assert dets[4].status != VALIDATED and dets[4].reasons == ["low_confidence"]
    assert dets[5] in out.unassigned and dets[5].gcp_name is None and dets[5].reasons == ["ambiguous"]
    assert out.fit["observations"][4]["gate"] is False and out.fit["observations"][5]["gate"] is True


def test_cancel_between_frames(block):
    calls = []

    def cancelled():
        calls.append(1)
        return len(calls) > 1

    with pytest.raises(Cancelled):
        _run(block, max_workers=1, cancelled=cancelled)


def test_cli_no_poses_prints_the_counts(block, tmp_path, capsys):
    d, scene, frames = block
    code = main(["frames", *[f.path for f in frames[:4]], "--gcps", str(d / "gcps.csv"), "--gcps-crs", CRS,
                 "--target-type", "cross", "--target-size", "0.8m", "--no-poses", "--gsd", str(GSD),
                 "--out", str(tmp_path), "--project-id", "pf", "--export", "odm"])
    out = capsys.readouterr().out
    assert code == 0 and "frames without pose named by geometry" in out and "4 through overlapping frames" in out
    assert (tmp_path / "pf_gcp_list.txt").is_file()


def test_cli_pixels_need_no_poses(block, tmp_path, capsys):
    d, scene, frames = block
    code = main(["frames", frames[0].path, "--gcps", str(d / "gcps.csv"), "--target-type", "cross",
                 "--target-size", "27px", "--out", str(tmp_path), "--project-id", "pf"])
    assert code == 2 and "--no-poses" in capsys.readouterr().err
    code = main(["frames", *[f.path for f in frames[:4]], "--gcps", str(d / "gcps.csv"), "--gcps-crs", CRS,
                 "--target-type", "cross", "--target-size", "27px", "--scales", "0.8:1.25", "--no-poses",
                 "--out", str(tmp_path), "--project-id", "pf", "--quiet"])
    assert code == 0
    with open(tmp_path / "pf_frames_observations.csv", encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    by_path = {f.path: f for f in frames}
    assert len(rows) >= 12 and all(_truth_name(by_path[r["image_path"]], (float(r["pixel_x"]), float(r["pixel_y"])))
                                   == r["gcp_name"] for r in rows)


def test_survey_tolerance_reaches_both_namings_and_is_checked():
    p = FramesParams(survey_tolerance_m=1.5).naming_params()
    assert p.naming.ground_tol_m == 1.5 and p.frame_naming.ground_tol_m == 1.5
    assert FramesParams().naming_params().naming.ground_tol_m == 0.0
    with pytest.raises(InputError, match="survey tolerance"):
        FramesParams(survey_tolerance_m=-1.0).check()


def test_measured_gsd_is_the_target_size_over_its_median_footprint():
    dets = [Detection(file="f.jpg", pixel=(1.0, 1.0), score=0.9, scale=1.0, template="cross", footprint_px=fp)
            for fp in (100.0, 110.0, 130.0)]
    assert measured_gsd(dets, 0.6) == pytest.approx(0.6 / 110.0)
    assert measured_gsd(dets, None) is None and measured_gsd([], 0.6) is None


def test_gps_without_a_heading_goes_pose_free_with_its_geotag(block, tmp_path):
    """Frames whose tags hold a GPS position but no heading have no pose: with poses auto they are
    named by geometry, and their position (the run's CRS) is a hint in the audit; the names are
    those of the same frames without any tag."""
    d, scene, frames = block
    tags = sf.TagOptions(gimbal=False, flight_yaw=False, img_direction=False)
    tagged = [sf.write_frame(str(tmp_path / os.path.basename(f.path)), scene, f.pose, tags=tags) for f in frames[:4]]
    survey = read_survey(str(d / "gcps.csv"), CRS, "orthometric")
    res = run_frames([f.path for f in tagged], resolve_templates([], "cross", "0.8m"), survey,
                     FramesParams(poses="auto", gsd_m=GSD))
    assert all(f["pose_free"] and "no camera heading" in f["pose_free_reason"] for f in res.frames)
    for f, fr in zip(res.frames, tagged):
        x, y = f["fit"]["geotag"]
        assert math.hypot(x - fr.pose.x, y - fr.pose.y) < 0.5
    plain = _run(block, paths=[f.path for f in frames[:4]])
    assert sorted((os.path.basename(o.file), o.gcp_name) for o in res.exported) == \
        sorted((os.path.basename(o.file), o.gcp_name) for o in plain.exported)
