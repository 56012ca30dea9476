"""Rendered blocks without poses (synthetic_blocks): their truth, their files, and name_block on them."""

import math
from dataclasses import replace

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_blocks as sb
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.errors import InputError
from gcp_detect.gcp_plugin.frame_tags import read_pose
from gcp_detect.gcp_plugin.naming import NOT_CONNECTED, NamingHints, name_points
from gcp_detect.gcp_plugin.naming_block import BlockFrame, name_block
from gcp_detect.gcp_plugin.projdata import ensure_proj_data

SMALL = replace(sb.PRESETS["mixed"], width=1000, height=750, n_frames=5, one_target_frames=1, n_lone=1)
NADIR = replace(SMALL, tilt_deg=(0.0, 3.0), n_frames=6)
OBLIQUE = replace(SMALL, tilt_deg=(15.0, 35.0), n_frames=6)


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    ensure_proj_data()
    return sb.write_block(str(tmp_path_factory.mktemp("block")), SMALL, seed=3)


def _inside(poly, x, y) -> bool:
    sign = None
    for (ax, ay), (bx, by) in zip(poly, poly[1:] + poly[:1]):
        c = (bx - ax) * (y - ay) - (by - ay) * (x - ax)
        if sign is None:
            sign = c > 0
        elif (c > 0) != sign:
            return False
    return True


def test_block_layout(written):
    b = written
    assert 5 <= len(b.scene.gcps) <= 12
    assert len(b.frames) == SMALL.n_frames + SMALL.n_lone
    assert [f.key for f in b.frames] == sorted(f.key for f in b.frames)
    counts = [len(f.targets) for f in b.frames]
    assert all(1 <= n <= 5 for n in counts) and 1 in counts and max(counts) >= 3
    lone = [f for f in b.frames if f.lone]
    assert len(lone) == 1
    for f in b.frames:
        if f is not lone[0]:
            assert sb.overlap(np.array(lone[0].footprint), np.array(f.footprint)) == 0.0
    assert [lone[0].key] in b.components and not b.connected[lone[0].key]
    assert all(b.connected[f.key] for f in b.frames if not f.lone)
    assert len(b.components) == 2
    for f in b.frames:
        for x, y in f.targets.values():
            assert 0 < x < SMALL.width and 0 < y < SMALL.height
        assert not set(f.targets) & set(f.partial)
        tilt = f.pose.pitch_deg + 90.0
        assert SMALL.tilt_deg[0] <= tilt <= SMALL.tilt_deg[1]
        assert abs(f.pose.z - b.scene.ground_z - SMALL.height_m) <= SMALL.height_var * SMALL.height_m + 1e-9


def test_truth_is_the_projection_of_the_scene(written):
    """Each target's truth is the exact projection of its centre by the camera the renderer uses, and
    lies inside the frame's ground footprint."""
    b = written
    by_name = {g.name: g for g in b.scene.gcps}
    for f in b.frames:
        yaw = sf.grid_yaw(b.scene.crs, f.pose.x, f.pose.y, f.pose.yaw_deg)
        for name, (x, y) in f.targets.items():
            g = by_name[name]
            uv = sf.project(f.pose, yaw, np.array([[g.x, g.y, b.scene.ground_z]]))[0]
            assert (x, y) == pytest.approx(tuple(uv), abs=1e-9)
            assert _inside(list(f.footprint), g.x, g.y), (f.key, name)


def test_detector_finds_each_target_where_the_truth_says(tmp_path):
    """A clean frame (smooth ground, no sensor noise), nadir and 25 deg oblique: the engine's hits lie
    within 0.5 px of the truth."""
    from gcp_detect.gcp_plugin.pipeline import DetectParams, parse_scales, run_detection
    from gcp_detect.gcp_plugin.targets import builtin_template

    ensure_proj_data()
    spec = replace(SMALL, texture="clean", noise_sigma=0.0, quality=98, n_distractors=0)
    scene, _ = sb.make_scene(spec, seed=5)
    texture = sb.Texture("clean", spec.target_m, 5, (650000.0, 5000000.0))
    g = scene.gcps[0]
    template = builtin_template("cross", round(spec.target_px))
    for tilt in (0.0, 25.0):
        pose = sb.pose_looking_at(scene, spec, (g.x + 1.0, g.y - 2.0), 70.0, tilt, 1.0, spec.height_m)
        truth = sb.frame_truth(scene, spec, "a.jpg", pose).targets
        assert g.name in truth
        path = str(tmp_path / f"clean{tilt:.0f}.jpg")
        sb.write_jpeg(path, sb.render_frame(scene, texture, pose, noise_sigma=0.0), spec)
        res = run_detection([path], [template], DetectParams(scales=parse_scales("0.6:1.4"), max_workers=1), hash_inputs=False)
        hits = [r.pixel for r in res.records]
        for name, (x, y) in truth.items():
            err = min(math.hypot(px - x, py - y) for px, py in hits)
            assert err < 0.5, (tilt, name, err)


def test_frames_carry_no_pose(written):
    from PIL import Image

    for f in written.frames:
        with pytest.raises(InputError, match="no GPS position"):
            read_pose(f.path)
        with Image.open(f.path) as im:
            assert im.size == (SMALL.width, SMALL.height)
            assert not im.getexif().get_ifd(0x8825)  # no GPS IFD
            assert all(not data.startswith(sf.XMP_HEADER) for seg, data in im.applist if seg == "APP1")


def test_survey_errors_as_specified(written):
    b = written
    for g in b.scene.gcps:
        x, y, _ = b.survey[g.name]
        assert 0.0 < math.hypot(x - g.x, y - g.y) < 0.1
    loose = sb.make_block(replace(SMALL, survey="loose"), seed=3)
    for g in loose.scene.gcps:
        x, y, _ = loose.survey[g.name]
        assert 0.3 <= math.hypot(x - g.x, y - g.y) <= 1.5
    with open(b.survey_path, encoding="utf-8") as fh:
        lines = fh.read().splitlines()
    assert lines[0] == "name,easting,northing,height" and len(lines) == len(b.scene.gcps) + 1
    name, e, n, _ = lines[1].split(",")
    assert (float(e), float(n)) == pytest.approx(b.survey[name][:2], abs=1e-4)


def test_deterministic_from_the_seed(written, tmp_path):
    again = sb.make_block(SMALL, seed=3)
    assert [(f.key, f.pose, f.targets) for f in again.frames] == [(f.key, f.pose, f.targets) for f in written.frames]
    assert again.survey == written.survey and again.components == written.components
    other = sb.make_block(SMALL, seed=4)
    assert [f.pose for f in other.frames] != [f.pose for f in written.frames]
    fr = written.frames[0]
    grey = sb.render_frame(written.scene, written.texture, fr.pose, blur_sigma=SMALL.blur_sigma,
                           noise_sigma=SMALL.noise_sigma, noise_seed=1)
    path = str(tmp_path / "again.jpg")
    sb.write_jpeg(path, grey, SMALL)
    assert open(path, "rb").read() == open(fr.path, "rb").read()


# ------------------------------------------------------------------------------ name_block on renders

def _name(block):
    import cv2

    dets = sb.truth_detections(block, noise_px=0.5)
    frames = [BlockFrame(f.key, [p for p, _ in dets[f.key]], (block.spec.width, block.spec.height),
                         cv2.imread(f.path, cv2.IMREAD_GRAYSCALE)) for f in block.frames]
    names = sorted(block.survey)
    res = name_block(frames, names, [block.survey[n][:2] for n in names], NamingHints(gsd_m=block.spec.gsd_m))
    out = {}
    for f in block.frames:
        out[f.key] = [(truth, o.name, o.reason) for (_, truth), o in zip(dets[f.key], res.frames[f.key].observations)]
    return res, out


@pytest.fixture(scope="module")
def nadir_named(tmp_path_factory):
    ensure_proj_data()
    block = sb.write_block(str(tmp_path_factory.mktemp("nadir")), NADIR, seed=0)
    return block, _name(block)


@pytest.fixture(scope="module")
def mixed_named(written):
    return written, _name(written)


@pytest.fixture(scope="module")
def oblique_named(tmp_path_factory):
    ensure_proj_data()
    block = sb.write_block(str(tmp_path_factory.mktemp("oblique")), OBLIQUE, seed=0)
    return block, _name(block)


@pytest.mark.parametrize("which", ["nadir_named", "mixed_named", "oblique_named"])
def test_name_block_gives_no_wrong_name_and_leaves_the_lone_frame_to_review(which, request):
    block, (res, out) = request.getfixturevalue(which)
    for key, obs in out.items():
        for truth, name, _ in obs:
            assert name is None or name == truth, (key, truth, name)
        if not block.connected[key]:
            assert all(reason == NOT_CONNECTED for _, _, reason in obs), (key, obs)
            assert res.how[key] == "not connected"


def _unnamed_connected(block, out):
    return {key: [(t, r) for t, n, r in obs if n != t] for key, obs in out.items() if block.connected[key]
            and any(n != t for t, n, _ in obs)}


@pytest.mark.parametrize("which", ["nadir_named", "mixed_named"])
def test_every_observation_of_a_connected_frame_is_named(which, request):
    """Frames that see one or two targets are named through the links (nadir; mixed: tilts 1-18 deg,
    the root 13 deg); name_block links what the truth links."""
    block, (res, out) = request.getfixturevalue(which)
    assert any(len(f.targets) <= 2 and block.connected[f.key] for f in block.frames)
    assert not _unnamed_connected(block, out)
    assert sorted(res.components) == sorted(block.components)


def test_every_observation_of_a_connected_oblique_frame_is_named(oblique_named):
    """The oblique block (tilts 15-35 deg, its root 34 deg): every link found, and the mosaic named
    through a fit grown from its pair out to the root's far points (a similarity alone explained 3)."""
    block, (res, out) = oblique_named
    assert sorted(res.components) == sorted(block.components)  # the links are all there
    assert not _unnamed_connected(block, out)


@pytest.mark.xfail(strict=True, reason="naming: a frame tilted 15 deg (67 deg field of view) departs from a similarity by "
                   "~18 px RMS at 1200 px; the coarse similarities gather no 5 for a homography, and a similarity's "
                   "residuals fail the budget or the chance count: not one frame of 4+ targets is named from 10 deg on")
def test_an_oblique_frame_alone_is_named():
    spec = replace(sb.PRESETS["mixed"], n_lone=0)
    scene, _ = sb.make_scene(spec, seed=2)
    names, xy = [g.name for g in scene.gcps], [(g.x, g.y) for g in scene.gcps]
    rng = np.random.default_rng(0)
    tried = 0
    for g in scene.gcps:
        pose = sb.pose_looking_at(scene, spec, (g.x + 2.0, g.y - 1.0), float(rng.uniform(0, 360)), 15.0, 0.0, spec.height_m)
        truth = sb.frame_truth(scene, spec, "", pose).targets
        if len(truth) < 4:
            continue
        tried += 1
        res = name_points(list(truth.values()), names, xy, (spec.width, spec.height), hints=NamingHints(gsd_m=spec.gsd_m))
        assert [o.name for o in res.observations] == list(truth), [(o.name, o.reason) for o in res.observations]
    assert tried


def test_block_mosaic_of_a_slightly_tilted_root_is_named():
    """What name_block gives naming for the 1200x900 nadir block of seed 0 (its root IMG_0001), without
    the links' own error: every target of the component where the root's camera sees it."""
    from gcp_detect.gcp_plugin.naming_block import BLOCK_NAMING

    spec = sb.PRESETS["nadir"]
    b = sb.make_block(spec, 0)
    root = b.frame("IMG_0001.jpg")
    comp = next(c for c in b.components if root.key in c)
    seen = sorted({n for k in comp for n in b.frame(k).targets})
    by = {g.name: g for g in b.scene.gcps}
    yaw = sf.grid_yaw(b.scene.crs, root.pose.x, root.pose.y, root.pose.yaw_deg)
    pix = [tuple(sf.project(root.pose, yaw, np.array([[by[n].x, by[n].y, b.scene.ground_z]]))[0]) for n in seen]
    names = sorted(b.survey)
    res = name_points(pix, names, [b.survey[n][:2] for n in names], (spec.width, spec.height),
                      hints=NamingHints(gsd_m=spec.gsd_m), params=BLOCK_NAMING)
    assert res.fit == "homography" and res.rms_px < 1.0
    assert [o.name for o in res.observations] == seen, [(o.name, o.reason) for o in res.observations]
