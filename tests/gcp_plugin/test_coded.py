"""coded: ArUco/AprilTag markers, their IDs as GCP names, centres from the border lines and the diagonals."""

import numpy as np
import pytest
from gcp_detect.gcp_plugin.coded import CODED_TYPES, gcp_name, read_id_mapping
from gcp_detect.gcp_plugin.coded_edges import diagonal_centre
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


# ------------------------------------------------------------------- centres from the border lines

def _render(width, height, shapes, blur=1.0, noise=2.0, jpeg=None, shadows=(), seed=0, ss=16):
    """Markers on synthetic's textured ground, supersampled ss x ss (truth good to ~0.01 px), as the engine reads them.

    ``shadows``: (x, y, angle_deg, reach) each darkens one side of a line through (x, y) as
    render_orthophoto's shadows do (to 55 %, 1.5 px soft edge), within ``reach`` px of (x, y) only.
    """
    import cv2
    from gcp_detect.gcp_plugin import synthetic

    img = synthetic.plain_ground(np.arange(height), np.arange(width), seed)
    synthetic.draw_shapes(img, 0, shapes, ss)
    img = cv2.GaussianBlur(img, (0, 0), blur)
    for x, y, angle, reach in shadows:
        x0, y0, x1, y1 = (int(max(0, v)) for v in (x - reach, y - reach, min(width, x + reach), min(height, y + reach)))
        img[y0:y1, x0:x1] *= synthetic._shade(y0, y1, x1, [(x, y, angle)])[:, x0:]
    img = np.clip(img + np.random.default_rng(seed + 1).normal(0, noise, img.shape), 0, 255)
    return (synthetic._jpeg(img[None], jpeg)[0] if jpeg else img).astype(np.float32)


def _grid(sides, kind="aruco_4x4_50", seed=0, cols=4):
    """Markers (black square of each side, px) one per cell, at any rotation: shapes and (width, height)."""
    rng = np.random.default_rng(seed)
    n_mod = {"aruco_4x4_50": 6, "apriltag_36h11": 8, "aruco_6x6_250": 8}[kind]
    cell = int(2.2 * max(sides) * (n_mod + 2) / n_mod)
    shapes = [Shape(f"{kind}:{3 * k + 1}", cell * (k % cols + 0.5) + rng.uniform(-2, 2),
                    cell * (k // cols + 0.5) + rng.uniform(-2, 2), side * (n_mod + 2) / n_mod, rng.uniform(0, 360))
              for k, side in enumerate(sides)]
    return shapes, (cell * cols, cell * ((len(sides) + cols - 1) // cols))


def _errors(found, shapes):
    """Centre errors (px) of found markers against the truth; every marker found once with its own ID."""
    ids = sorted(int(s.kind.split(":")[1]) for s in shapes)
    assert sorted(m.marker_id for m in found) == ids  # no wrong ID, none missed, none twice
    truth = {int(s.kind.split(":")[1]): s for s in shapes}
    return np.array([np.hypot(m.x - truth[m.marker_id].x, m.y - truth[m.marker_id].y) for m in found])


@pytest.fixture(scope="module")
def blurred_set():
    """12 markers of 28-48 px, blur 1.3 px, noise, JPEG 85: where cv2's corner diagonals are off by 0.2-0.5 px."""
    shapes, (w, h) = _grid([28, 32, 36, 40, 44, 48] * 2, seed=5)
    return shapes, _render(w, h, shapes, blur=1.3, noise=2.0, jpeg=85, seed=5)


def test_edge_fit_centres_within_a_tenth_of_a_pixel(blurred_set):
    from gcp_detect.gcp_plugin.coded import detect_markers

    shapes, img = blurred_set
    found = detect_markers(img, "aruco_4x4_50")
    err = _errors(found, shapes)
    assert all(m.edge_fit for m in found)
    rmse = float(np.sqrt(np.mean(err ** 2)))
    assert rmse <= 0.1 and err.max() < 0.2
    before = _errors(detect_markers(img, "aruco_4x4_50", edges=False), shapes)
    assert np.sqrt(np.mean(before ** 2)) > 0.2  # the set tells the two apart: cv2's corners alone (0.31 px) fail it


def test_sigma_is_of_the_order_of_the_error(blurred_set):
    from gcp_detect.gcp_plugin.coded import detect_markers

    shapes, img = blurred_set
    found = detect_markers(img, "aruco_4x4_50")
    err = _errors(found, shapes)
    sigma = np.array([m.sigma_px for m in found])
    ratio = float(np.sqrt(np.mean(sigma ** 2)) / np.sqrt(np.mean(err ** 2)))
    assert 0.3 < ratio < 3.0, ratio
    assert np.mean(err > 3 * sigma) <= 0.1  # few markers beyond three of their own sigmas


def test_edge_fit_under_perspective_and_other_dictionaries():
    """A posed camera (30 deg oblique, markers off its axis: perspective) and AprilTag 36h11 / ArUco 6x6."""
    import dataclasses

    from gcp_detect.gcp_plugin import synthetic_frames as sf
    from gcp_detect.gcp_plugin.coded import detect_markers

    scene = sf.Scene("EPSG:32633", 210.0, (), seed=2)
    pose = sf.TruePose(650000.0, 5000000.0, 250.0, 35.0, -60.0, 1.0, 1800.0, 480, 360)
    yaw = sf.grid_yaw(scene.crs, pose.x, pose.y, pose.yaw_deg)
    right, down, forward = sf.look_vectors(yaw, pose.pitch_deg, pose.roll_deg)
    shapes, where = [], {}
    for k, (u, v, kind) in enumerate([(110, 100, "aruco_4x4_50"), (360, 110, "apriltag_36h11"),
                                      (120, 260, "aruco_6x6_250"), (350, 260, "aruco_4x4_50")]):
        d = forward + (u - pose.width / 2) / pose.focal_px * right + (v - pose.height / 2) / pose.focal_px * down
        t = (scene.ground_z - pose.z) / d[2]
        shapes.append(sf.GroundShape(f"{kind}:{k + 3}", pose.x + t * d[0], pose.y + t * d[1], 1.25, 40.0 * k + 7))
        where[(kind, k + 3)] = sf.project(pose, yaw, np.array([[shapes[-1].x, shapes[-1].y, scene.ground_z]]))[0]
    scene = dataclasses.replace(scene, shapes=tuple(shapes))
    img = sf.render(scene, pose, supersample=1, target_supersample=8, blur_sigma=1.0, noise_sigma=2.0)  # 33-38 px
    errors = []
    for kind in ("aruco_4x4_50", "apriltag_36h11", "aruco_6x6_250"):
        found = detect_markers(img.astype(np.float32), kind)
        assert sorted(m.marker_id for m in found) == sorted(i for kd, i in where if kd == kind)
        for m in found:
            assert m.edge_fit
            errors.append(float(np.hypot(*(np.array([m.x, m.y]) - where[(kind, m.marker_id)]))))
    assert np.sqrt(np.mean(np.square(errors))) <= 0.1 and max(errors) < 0.15


def test_edge_fit_across_a_shadow_edge():
    from gcp_detect.gcp_plugin.coded import detect_markers

    shapes, (w, h) = _grid([32, 36, 40, 44, 36, 40, 44, 48], seed=8)
    shadows = [(s.x + 4.0, s.y - 3.0, 30.0 + 47.0 * k, w / 8) for k, s in enumerate(shapes)]  # one edge across each, in its cell
    img = _render(w, h, shapes, blur=1.0, jpeg=90, shadows=shadows, seed=8)
    found = detect_markers(img, "aruco_4x4_50")
    err = _errors(found, shapes)
    assert np.sqrt(np.mean(err ** 2)) <= 0.06 and err.max() < 0.12  # cv2's corners: 0.10 px RMSE, 0.16 px worst here


def test_fallback_keeps_cv2_corners_and_says_so():
    """A marker whose quiet zone runs off the image keeps cv2's corners: edge_sides 0, the centre
    exactly as before (edges=False), sigma at least FALLBACK_SIGMA_PX; the edge fit names its reason."""
    from gcp_detect.gcp_plugin import coded, coded_edges

    shapes = [Shape("aruco_4x4_50:11", 28.6, 70.3, 48 * 8 / 6, 3.0), Shape("aruco_4x4_50:12", 160.4, 70.8, 48 * 8 / 6, 0.0)]
    img = _render(240, 140, shapes, blur=1.0, seed=3)
    after = {m.marker_id: m for m in coded.detect_markers(img, "aruco_4x4_50")}
    before = {m.marker_id: m for m in coded.detect_markers(img, "aruco_4x4_50", edges=False)}
    assert sorted(after) == sorted(before) == [11, 12]
    a, b = after[11], before[11]
    assert a.edge_sides == 0 and not a.edge_fit and not b.edge_fit
    assert (a.x, a.y) == (b.x, b.y) and np.array_equal(a.corners, b.corners)
    assert a.sigma_px is not None and a.sigma_px >= coded.FALLBACK_SIGMA_PX
    assert np.hypot(a.x - shapes[0].x, a.y - shapes[0].y) < 1.0
    assert after[12].edge_sides == 4 and after[12].sigma_px < 0.05  # the other one, wholly inside, is refined
    # cv2's corners are for review (0.3 px RMS, up to 1.1 px off), the border-line fit is validated
    from gcp_detect.gcp_plugin.gate import weak

    assert weak(0.95, a.sigma_px, None, None, 0.75, coded=True)
    assert not weak(0.95, after[12].sigma_px, None, None, 0.75, coded=True)
    quad = dict(coded._detect(coded._to_uint8(img), "aruco_4x4_50", 7))[11]
    with pytest.raises(coded_edges.EdgeFitFailed, match="image edge"):
        coded_edges.refine_edges(img, quad, coded.marker_bits("aruco_4x4_50", 11))


def test_a_side_without_its_quiet_zone_stays_near_cv2s_and_sigma_says_so():
    """Dark ground over one side's quiet zone: three sides fitted, the fourth held near cv2's
    (within CV2_SIDE_PX), the centre still good, and its sigma larger than with all four sides."""
    from gcp_detect.gcp_plugin import coded

    marker = Shape("aruco_4x4_50:12", 80.4, 70.8, 48 * 8 / 6, 0.0)
    dark = Shape("dark_square", 80.4 + 40.0, 70.8, 30.0)  # over the right side's quiet zone and beyond
    full = coded.detect_markers(_render(170, 140, [marker], blur=1.0, seed=3), "aruco_4x4_50")
    part = coded.detect_markers(_render(170, 140, [marker, dark], blur=1.0, seed=3), "aruco_4x4_50")
    assert [m.edge_sides for m in full] == [4] and [m.edge_sides for m in part] == [3]
    assert part[0].sigma_px > 2 * full[0].sigma_px
    assert np.hypot(part[0].x - marker.x, part[0].y - marker.y) < max(0.2, 3 * part[0].sigma_px)


def test_marker_bits_follow_cv2_corner_order():
    """Side k of the fit runs from cv2's corner k: the first data row of bits is next to side 0."""
    from gcp_detect.gcp_plugin.coded import marker_bits, render_marker
    from gcp_detect.gcp_plugin.coded_edges import _inner_runs

    bits = marker_bits("aruco_4x4_50", 3)
    img = render_marker("aruco_4x4_50", 3, 60, border_modules=0)
    assert np.array_equal(bits, img[5::10, 5::10] > 127)
    assert not bits[0].any() and not bits[:, 0].any() and not bits[-1].any() and not bits[:, -1].any()
    n = bits.shape[0]
    for k, row in enumerate((bits[1], bits[:, n - 2], bits[n - 2, ::-1], bits[::-1, 1])):  # along side k from corner k
        white = np.zeros(n, dtype=bool)
        for a, b in _inner_runs(bits, k):
            white[a:b] = True
        assert np.array_equal(white[1:n - 1], row[1:n - 1])
