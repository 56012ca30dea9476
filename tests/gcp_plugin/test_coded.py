"""coded: ArUco/AprilTag markers, their IDs as GCP names, centres from the diagonals."""

import numpy as np
import pytest
from gcp_detect.gcp_plugin.coded import CODED_TYPES, diagonal_centre, gcp_name, read_id_mapping
from gcp_detect.gcp_plugin.errors import InputError, TemplateError
from gcp_detect.gcp_plugin.pipeline import run_detection
from gcp_detect.gcp_plugin.synthetic import Shape


@pytest.fixture(scope="module")
def coded_scene(scenes):
    rng = np.random.default_rng(3)
    markers = [Shape(f"aruco_4x4_50:{i + 1}", 200 + 400 * (i % 4) + rng.uniform(0, 1),
                     200 + 400 * (i // 4) + rng.uniform(0, 1), rng.uniform(80, 160), rng.uniform(0, 360))
               for i in range(8)]
    others = [Shape(k, 400 + 400 * (i % 3), 400 + 400 * (i // 3 % 2), 100, 20 * i)
              for i, k in enumerate(("white_square", "l_corner", "stripes", "disc", "edge", "dark_square"))]
    return scenes(1800, 1000, markers, others, blur_sigma=1.0, jpeg_quality=85, seed=3)


def test_markers_are_found_named_and_centred(coded_scene, make_params):
    result = run_detection([coded_scene.path], [], make_params(coded="aruco_4x4_50", overlap=None))
    truth = {f"GCP{i + 1}": (t.x, t.y) for i, t in enumerate(coded_scene.targets)}
    assert sorted(r.gcp_name for r in result.exported) == sorted(truth)
    for r in result.exported:
        assert np.hypot(r.pixel[0] - truth[r.gcp_name][0], r.pixel[1] - truth[r.gcp_name][1]) < 0.15
        assert r.marker_id == r.gcp_name[3:] and r.template == "aruco_4x4_50" and r.scale is None
        assert 0 < r.sigma_px < 0.5 and r.score > 0.9
    assert len(result.records) == len(truth)  # nothing on the distractors


def test_names_come_from_a_mapping_before_the_pattern(coded_scene, make_params, tmp_path):
    mapping = tmp_path / "ids.csv"
    mapping.write_text("id;name\n1;North pillar\n2;Gate\n", encoding="utf-8")
    params = make_params(coded="aruco_4x4_50", overlap=None, gcp_pattern="P-{id}", id_mapping=read_id_mapping(str(mapping)))
    names = {r.marker_id: r.gcp_name for r in run_detection([coded_scene.path], [], params).records}
    assert names["1"] == "North pillar" and names["2"] == "Gate" and names["3"] == "P-3"


def test_diagonal_centre_is_the_projective_centre_not_the_mean():
    # a square seen in perspective: the far edge is shorter
    quad = np.array([[40.0, 10.0], [60.0, 10.0], [80.0, 50.0], [20.0, 50.0]])
    x, y = diagonal_centre(quad)
    assert (x, y) == pytest.approx((50.0, 20.0))  # diagonals cross a quarter of the way down
    assert y != pytest.approx(quad[:, 1].mean())


def test_pattern_and_mapping_errors(tmp_path):
    assert gcp_name(7) == "GCP7" and gcp_name(7, "T{id:03d}") == "T007"
    bad = tmp_path / "bad.csv"
    bad.write_text("1,A\n1,B\n", encoding="utf-8")
    with pytest.raises(InputError, match="row 2: marker id 1 is listed twice"):
        read_id_mapping(str(bad))
    bad.write_text("1,A\nx,B\n", encoding="utf-8")
    with pytest.raises(InputError, match="row 2"):
        read_id_mapping(str(bad))


def test_unknown_dictionary_is_refused_up_front(coded_scene, make_params):
    with pytest.raises(TemplateError, match="unknown coded target type"):
        run_detection([coded_scene.path], [], make_params(coded="aruco_9x9"))
    assert "apriltag_36h11" in CODED_TYPES


def test_the_same_code_twice_in_one_image_is_two_markers():
    from gcp_detect.gcp_plugin.coded import detect_markers
    from gcp_detect.gcp_plugin.synthetic import render_array

    shapes = [Shape("aruco_4x4_50:5", 150.3, 160.7, 110, 12.0), Shape("aruco_4x4_50:5", 450.6, 170.2, 120, 200.0),
              Shape("aruco_4x4_50:9", 300.2, 420.4, 100, 75.0)]
    found = detect_markers(render_array(620, 560, shapes, seed=4), "aruco_4x4_50")
    assert [m.marker_id for m in found] == [5, 5, 9]
    for m, s in zip(found, sorted(shapes, key=lambda s: (int(s.kind.split(":")[1]), s.y))):
        assert np.hypot(m.x - s.x, m.y - s.y) < 0.2
        assert m.sigma_px is None or m.sigma_px < 0.5  # each marker's own estimates, never the other one's
