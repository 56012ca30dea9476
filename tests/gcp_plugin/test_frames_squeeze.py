"""frames.squeeze: an oblique frame without pose, its foreshortened targets searched again on the frame
squeezed across, their centres mapped back to the frame's own px."""

import math
import os

import pytest
from gcp_detect.gcp_plugin import synthetic_blocks as sb
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.frames import FramesParams, run_frames
from gcp_detect.gcp_plugin.frames.squeeze import SQUEEZES, prefer, retry_squeezed, wants_squeeze
from gcp_detect.gcp_plugin.match import Candidate
from gcp_detect.gcp_plugin.survey import read_survey
from gcp_detect.gcp_plugin.targets import resolve_templates

from .test_frames_posefree import NO_TAGS

CRS = "EPSG:32633"
CENTRE = (650000.0, 5000000.0)
SPEC = sb.BlockSpec(width=1200, height=900)
GSD = SPEC.height_m / SPEC.focal_px  # the nominal (nadir) GSD


@pytest.fixture(scope="module")
def oblique(tmp_path_factory):
    """One frame tilted 33 degrees from nadir over nine 1 m crosses: the far ones 0.6-0.7 as high as wide."""
    d = tmp_path_factory.mktemp("oblique")
    scene = sf.make_scene(CRS, CENTRE, n_gcps=9, spacing_m=6.0, size_m=1.0, n_decoys=0, n_distractors=15,
                          extent_m=30.0, seed=4, kind="cross")
    pose = sb.pose_looking_at(scene, SPEC, (CENTRE[0], CENTRE[1] + 3.0), 0.0, 33.0, 0.0, SPEC.height_m)
    frame = sf.write_frame(os.path.join(str(d), "IMG_0001.jpg"), scene, pose, tags=NO_TAGS)
    sf.write_survey(os.path.join(str(d), "gcps.csv"), scene)
    return d, scene, frame


def _detections(oblique, squeeze: bool):
    d, scene, frame = oblique
    survey = read_survey(str(d / "gcps.csv"), CRS, "orthometric")
    res = run_frames([frame.path], resolve_templates([], "cross", "1m"), survey,
                     FramesParams(poses="no", gsd_m=GSD, oblique=squeeze, max_workers=1))
    truth = list(frame.truth.values())
    out = []
    for r in res.records:
        err = min(math.hypot(r.pixel[0] - u, r.pixel[1] - v) for u, v in truth)
        out.append((err, "low_confidence" not in r.reasons, r.squeeze))
    return out, len(truth)


def test_foreshortened_targets_pass_the_gate_on_the_squeezed_frame(oblique):
    plain, n = _detections(oblique, False)
    squeezed, _ = _detections(oblique, True)
    assert n >= 5
    assert all(err < 15 for err, _, _ in squeezed)  # no false hit
    clean = [err for err, ok, _ in squeezed if ok]
    assert len(clean) > sum(ok for _, ok, _ in plain)  # the plain search leaves some weak or missed
    assert len(clean) >= n - 1
    assert max(clean) < 0.1  # centres found on the squeezed frame, mapped back exactly
    assert any(s is not None and min(abs(s - a) for a in SQUEEZES) < 0.01 for _, ok, s in squeezed if ok)


def test_a_nadir_block_is_not_searched_again():
    assert not wants_squeeze([[], ["ambiguous"], []])
    assert wants_squeeze([[], ["low_confidence"]])


def test_of_two_hits_on_one_target_the_one_the_gate_passes_is_kept():
    weak = Candidate(100.0, 100.0, 0.95, 1.0, 0.0, 0, 40.0)
    clean = Candidate(101.0, 100.5, 0.90, 1.0, 0.0, 0, 30.0)
    other = Candidate(160.0, 100.0, 0.80, 1.0, 0.0, 0, 40.0)
    kept = prefer([weak, clean, other], lambda c: c is weak)
    assert kept == [clean, other]


def test_the_squeezed_search_runs_only_where_a_hit_is_weak_and_gives_the_same_with_one_or_two_workers(oblique, monkeypatch):
    from gcp_detect.gcp_plugin.frames import posefree

    from .test_frames_posefree import write_posefree_block

    calls = []
    real = posefree.squeezed_candidates
    monkeypatch.setattr(posefree, "squeezed_candidates", lambda *a, **k: calls.append(a[0]) or real(*a, **k))
    d, scene, frame = oblique
    survey = read_survey(str(d / "gcps.csv"), CRS, "orthometric")
    runs = [run_frames([frame.path], resolve_templates([], "cross", "1m"), survey,
                       FramesParams(poses="no", gsd_m=GSD, max_workers=n)) for n in (1, 2)]
    assert calls == [frame.path, frame.path]
    assert [r.to_dict() for r in runs[0].records] == [r.to_dict() for r in runs[1].records]
    calls.clear()
    nadir = d / "nadir"
    nadir.mkdir()
    _, frames = write_posefree_block(nadir, lone=False)
    res = run_frames([f.path for f in frames], resolve_templates([], "cross", "0.8m"),
                     read_survey(str(nadir / "gcps.csv"), CRS, "orthometric"), FramesParams(poses="no", gsd_m=0.03))
    assert res.records and calls == []  # a nadir block: no weak hit, no second search


@pytest.fixture(scope="module")
def steep(tmp_path_factory):
    """Two frames of the rendered oblique block 2 (35 and 31 deg from nadir over grass): in IMG_0001
    the plain search finds none of its 3 targets, not even a weak hit; IMG_0003 has weak ones."""
    d = tmp_path_factory.mktemp("steep")
    block = sb.make_block(sb.PRESETS["oblique"], 2)
    block.frames = [f for f in block.frames if f.key in ("IMG_0001.jpg", "IMG_0003.jpg")]
    return sb.write_block(str(d), block=block)


def _steep_run(block, keys, workers=1):
    frames = [f for f in block.frames if f.key in keys]
    res = run_frames([f.path for f in frames], resolve_templates([], "cross", "1m"),
                     read_survey(block.survey_path, block.scene.crs, "orthometric"),
                     FramesParams(poses="no", gsd_m=block.spec.gsd_m, max_workers=workers))
    first = block.frames[0]
    found = [n for n, (u, v) in first.targets.items()
             if any(os.path.basename(r.file) == first.key and math.hypot(r.pixel[0] - u, r.pixel[1] - v) < 2.0
                    for r in res.records)]
    squeezed = {os.path.basename(f["path"]): f["squeezed"] for f in res.frames}
    return res, found, squeezed


def test_an_oblique_blocks_frame_left_empty_is_searched_again_squeezed(steep):
    assert steep.frames[0].key == "IMG_0001.jpg" and len(steep.frames[0].targets) == 3
    alone, found, squeezed = _steep_run(steep, ("IMG_0001.jpg",))
    assert found == [] and squeezed == {"IMG_0001.jpg": False}  # no squeezed hit in the run: no second search
    both, found, squeezed = _steep_run(steep, ("IMG_0001.jpg", "IMG_0003.jpg"))
    assert sorted(found) == sorted(steep.frames[0].targets) and squeezed == {"IMG_0001.jpg": True, "IMG_0003.jpg": True}
    assert any(r.squeeze is not None for r in both.records if os.path.basename(r.file) == "IMG_0003.jpg")
    two, _, _ = _steep_run(steep, ("IMG_0001.jpg", "IMG_0003.jpg"), workers=2)
    assert [r.to_dict() for r in two.records] == [r.to_dict() for r in both.records]


def test_retry_squeezed_takes_only_the_empty_frames_of_a_run_with_a_squeezed_hit():
    from types import SimpleNamespace

    def frame(i, dets, plain=None, free="poses=no"):
        return SimpleNamespace(index=i, pose_free=free, status="ok", plain=plain,
                               detections=[SimpleNamespace(squeeze=s, reasons=r) for s, r in dets])

    empty, weak = frame(0, [], plain=[]), frame(1, [(None, ["low_confidence"])], plain=["a weak hit"])
    clean = frame(2, [(None, [])])
    assert retry_squeezed([empty, weak, clean]) == []  # nadir: nothing found squeezed
    found = frame(3, [(0.8, [])])
    posed = frame(5, [], plain=[], free=None)
    assert retry_squeezed([empty, weak, clean, found, posed]) == [0, 1]
