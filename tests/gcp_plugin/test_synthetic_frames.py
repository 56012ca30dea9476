"""The synthetic frame renderer: its truth, its tags and its injected GNSS errors."""

import io
import math

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.camera import place_pose
from gcp_detect.gcp_plugin.frame_tags import XMP_HEADER, read_pose
from gcp_detect.gcp_plugin.projdata import ensure_proj_data


@pytest.fixture(scope="module")
def scene():
    return sf.make_scene(n_gcps=4, spacing_m=6.0, size_m=0.6, n_decoys=0, n_distractors=4, extent_m=20.0, seed=4)


POSE = sf.TruePose(650000.0, 5000000.0, 240.0, 37.0, -82.0, 1.0, 1100.0, 640, 480)


def test_truth_matches_the_engine_camera_from_the_tags(scene, tmp_path):
    """Renderer (look vectors, geodesic north) and engine (rotation matrix, numeric convergence)
    agree on where each GCP is, when the tags hold the true pose."""
    ensure_proj_data()
    from pyproj import Transformer

    fr = sf.write_frame(str(tmp_path / "a.jpg"), scene, POSE)
    assert len(fr.truth) >= 2
    placed = place_pose(read_pose(fr.path), Transformer.from_crs("EPSG:4326", scene.crs, always_xy=True), scene.ground_z)
    for g in scene.gcps:
        if g.name in fr.truth:
            uv, _ = placed.camera.project(np.array([[g.x, g.y, scene.ground_z]]))
            assert uv[0] == pytest.approx(fr.truth[g.name], abs=2e-3)


def test_rendered_target_centre_is_the_truth(scene):
    from gcp_detect.gcp_plugin.refine import symmetric_centre

    img = sf.render(scene, POSE, noise_sigma=0.0)
    for name, (x, y) in sf.truth(scene, POSE).items():
        res = symmetric_centre(img.astype(np.float32), x + 0.7, y - 0.6, 6.0)
        assert res.converged and math.hypot(res.x - x, res.y - y) < 0.05, name


def test_gnss_error_is_written_not_rendered(scene, tmp_path):
    ensure_proj_data()
    from pyproj import Transformer

    err = sf.PoseError(3.0, -2.0, 1.5, 2.0, 0.5, -0.5)
    a = sf.write_frame(str(tmp_path / "a.jpg"), scene, POSE)
    b = sf.write_frame(str(tmp_path / "b.jpg"), scene, POSE, err)
    assert a.truth == b.truth  # the same true view
    tl = Transformer.from_crs("EPSG:4326", scene.crs, always_xy=True)
    pa, pb = read_pose(a.path), read_pose(b.path)
    (xa, ya), (xb, yb) = tl.transform(pa.lon, pa.lat), tl.transform(pb.lon, pb.lat)
    assert (xb - xa, yb - ya) == pytest.approx((3.0, -2.0), abs=0.01)
    assert pb.yaw_deg - pa.yaw_deg == pytest.approx(2.0, abs=1e-5)
    assert pb.relative_altitude - pa.relative_altitude == pytest.approx(1.5, abs=1e-5)


def test_xmp_segment_is_an_app1_that_pillow_lists(scene, tmp_path):
    from PIL import Image

    fr = sf.write_frame(str(tmp_path / "a.jpg"), scene, POSE, colour=False)
    data = open(fr.path, "rb").read()
    assert data.count(XMP_HEADER) == 1
    with Image.open(io.BytesIO(data)) as im:
        apps = [c for s, c in im.applist if s == "APP1"]
        assert apps[0].startswith(b"Exif") and apps[1].startswith(XMP_HEADER)
        assert im.mode == "L" and im.size == (640, 480)
    with pytest.raises(ValueError):
        sf.insert_xmp(b"\xff\xd8" + b"\x00" * 10, b"x" * 70000)
