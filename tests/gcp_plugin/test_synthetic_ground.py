"""Ordinary-ground scenes (gcp_plugin.synthetic_ground): textures, shadows, presets, templates.

Each test can fail: rows rendered in different strip layouts must be byte-identical, textures
must carry energy at the targets' scale, the shadow truth must agree with the rendered pixels, and
a cut template's reported centre must be the point the target is symmetric about.
"""

import math

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic
from gcp_detect.gcp_plugin import synthetic_ground as sg
from gcp_detect.gcp_plugin import synthetic_shadows as ss
from gcp_detect.gcp_plugin import synthetic_textures as st
from gcp_detect.gcp_plugin.synthetic import Shape

TEXTURED = ("grass", "gravel", "sand", "asphalt")


def _read(path):
    import rasterio

    with rasterio.open(path) as src:
        return src.read()


@pytest.mark.parametrize("kind", TEXTURED)
def test_ground_rows_do_not_depend_on_the_block(kind):
    g = st.make_ground(kind, 4096, 4096, seed=3, roads=True)
    whole = st.ground_rows(g, 0, 160, 300)
    assert np.array_equal(whole[37:121], st.ground_rows(g, 37, 121, 300))
    assert np.array_equal(whole[:, :200], st.ground_rows(g, 0, 160, 200))
    # far from the origin too (a 32768 px raster)
    far = st.ground_rows(g, 30000, 30064, 256)
    assert np.array_equal(far[10:30], st.ground_rows(g, 30010, 30030, 256))


@pytest.mark.parametrize("kind", TEXTURED)
def test_orthophoto_is_the_same_in_any_strip_layout(tmp_path, kind):
    scene = sg.scene_preset(f"{kind}-any", size=640, seed=2, n_targets=3, n_distractors=4)
    shadows = list(scene.shadows) + [ss.pole_shadow((100.0, 63.5), 30.0, 8.0, 300.0), (320.0, 0.0, 70.0)]
    a, b = tmp_path / "a.tif", tmp_path / "b.tif"
    common = dict(seed=5, ground=scene.ground, shadows=shadows)
    synthetic.render_orthophoto(str(a), 640, 640, scene.shapes, strip=64, **common)
    synthetic.render_orthophoto(str(b), 640, 640, scene.shapes, strip=97, **common)
    assert np.array_equal(_read(a), _read(b))


def test_same_seed_same_scene_other_seed_other_scene():
    a = sg.scene_preset("gravel-north", size=1024, seed=4, n_targets=4)
    b = sg.scene_preset("gravel-north", size=1024, seed=4, n_targets=4)
    c = sg.scene_preset("gravel-north", size=1024, seed=5, n_targets=4)
    assert a == b
    assert [t.x for t in a.targets] != [t.x for t in c.targets]
    ga = st.ground_rows(a.ground, 0, 64, 256)
    assert np.array_equal(ga, st.ground_rows(b.ground, 0, 64, 256))
    assert not np.allclose(ga, st.ground_rows(c.ground, 0, 64, 256))
    ra = a.render_array()[:256, :256]
    assert np.array_equal(ra, b.render_array()[:256, :256])


# band-pass std (structures of 4-30 px) and fine grain (1-4 px) floors per ground, grey levels
ENERGY = {"grass": 10.0, "gravel": 15.0, "sand": 12.0, "asphalt": 7.0}


@pytest.mark.parametrize("kind", TEXTURED)
def test_texture_has_energy_at_the_targets_scale(kind):
    import cv2

    for seed in range(3):
        img = st.ground_rows(st.make_ground(kind, 4096, 4096, seed=seed, roads=False), 1000, 1400, 400)
        assert sg.band_std(img, 4, 30) > ENERGY[kind], (kind, seed)
        fine = img - cv2.GaussianBlur(img, (0, 0), 1.0)
        assert fine[8:-8, 8:-8].std() > 4.0, (kind, seed)
    plain = st.ground_rows(st.Ground("plain", 1), 0, 400, 400)
    assert sg.band_std(plain, 4, 30) < 4.0  # the old plain ground has none: the measure tells them apart


def test_ground_by_name_on_the_renderers():
    shapes = [Shape("checker", 64.3, 60.7, 30.0, 10.0, border=5.0)]
    plain = synthetic.render_array(128, 128, shapes, seed=1)
    assert np.array_equal(plain, synthetic.render_array(128, 128, shapes, seed=1, ground="plain"))
    grass = synthetic.render_array(128, 128, shapes, seed=1, ground="grass")
    assert grass.shape == plain.shape and not np.array_equal(grass, plain)
    with pytest.raises(ValueError):
        synthetic.render_array(64, 64, [], ground="snow")


def _footprint_mask(t: Shape, shape):
    rows, cols = shape
    yy, xx = np.mgrid[0:rows, 0:cols] + 0.5
    a = math.radians(t.angle_deg)
    u = math.cos(a) * (xx - t.x) + math.sin(a) * (yy - t.y)
    v = -math.sin(a) * (xx - t.x) + math.cos(a) * (yy - t.y)
    h = t.size / 2 + t.border
    return (np.abs(u) < h) & (np.abs(v) < h)


@pytest.mark.parametrize("name", ["grass-any-shadow", "asphalt-north-shadow", "sand-north"])
def test_shadow_truth_matches_the_pixels(name):
    scene = sg.scene_preset(name, size=900, seed=7, n_targets=6, n_distractors=4)
    lit = synthetic.render_array(900, 900, scene.shapes, seed=1, noise_sigma=0.0, ground=scene.ground)
    shaded = synthetic.render_array(900, 900, scene.shapes, seed=1, noise_sigma=0.0, ground=scene.ground, shadows=scene.shadows)
    ratio = shaded / np.maximum(lit, 1e-6)
    flagged = 0
    for t, truth in zip(scene.targets, scene.truth):
        r = ratio[_footprint_mask(t, ratio.shape) & (lit > 5)]
        spread = r.max() - r.min()
        if truth.shadowed:
            flagged += 1
            assert spread >= sg.SHADOW_EDGE_SPREAD, (truth.index, spread)
            assert truth.shadow_kind in sg.SHADOW_KINDS
            assert truth.edge_distance_px <= 0.3 * truth.footprint_px / 2 + 3 * 2.0 + 1e-6
        else:
            assert spread < sg.SHADOW_EDGE_SPREAD, (truth.index, spread)
    assert flagged >= 2


def test_presets_shadow_a_fifth_to_a_third_of_the_targets():
    for name in ("grass-north", "gravel-any", "sand-any", "asphalt-north"):
        for seed in range(3):
            s = sg.scene_preset(name, size=4096, seed=seed)
            assert len(s.targets) == 24
            assert 0.2 <= s.shadowed.mean() <= 0.3 + 1e-9, (name, seed, s.shadowed.mean())
            lo, hi = s.size_band_px
            assert 27 <= lo and hi <= 35.5
            assert all(lo <= t.size <= hi for t in s.targets)
            if name.endswith("north"):
                assert all(abs(t.angle_deg) <= 3 for t in s.targets)
    small = sg.scene_preset("grass-any-small", size=2048, seed=1)
    assert all(12 <= t.size <= 20 for t in small.targets)


def _symmetry_residual(img, cx, cy, radius):
    """RMS difference between the image and its 180-degree rotation about (cx, cy), inside radius."""
    from scipy.ndimage import map_coordinates

    yy, xx = np.mgrid[0:img.shape[0], 0:img.shape[1]] + 0.5
    inside = (np.abs(xx - cx) < radius) & (np.abs(yy - cy) < radius)
    rx, ry = 2 * cx - xx[inside], 2 * cy - yy[inside]
    rot = map_coordinates(img.astype(np.float64), [ry - 0.5, rx - 0.5], order=3, mode="nearest")
    return float(np.sqrt(np.mean((img[inside] - rot) ** 2)))


@pytest.mark.parametrize("heading", [1.5, 37.0])
def test_cut_template_reports_the_true_centre(tmp_path, heading):
    t = Shape("checker", 150.37, 141.81, 31.0, heading, border=6.0, levels=(30.0, 230.0))
    scene = [t, Shape("white_square", 60.0, 60.0, 30.0, 20.0)]
    img = synthetic.render_array(300, 300, scene, seed=3, noise_sigma=0.0, ground="gravel")
    path = tmp_path / "scene.tif"
    synthetic.render_orthophoto(str(path), 300, 300, scene, seed=3, noise_sigma=0.0, ground="gravel", bands=1)
    for cut in (sg.cut_template(img, t, 1.6, (2.6, -1.7)), sg.random_cut(str(path), t, seed=4)):
        assert cut.image.shape == (cut.side, cut.side)
        assert cut.offset == pytest.approx((cut.centre[0] - cut.side / 2, cut.centre[1] - cut.side / 2))
        assert max(abs(v) for v in cut.offset) <= 3.0 + 0.5 + 1e-9
        r = 0.5 * t.size + 0.6 * t.border  # the checker and part of its plate, no ground
        at_truth = _symmetry_residual(cut.image, *cut.centre, r)
        off_by_one = _symmetry_residual(cut.image, cut.centre[0] + 1.0, cut.centre[1] - 0.6, r)
        at_middle = _symmetry_residual(cut.image, cut.side / 2, cut.side / 2, r)
        assert at_truth < 6.0 and off_by_one > 3 * at_truth
        if math.hypot(*cut.offset) > 1.0:
            assert at_middle > 3 * at_truth  # the geometric middle is not the target's centre
    first = sg.cut_template(img, t, 1.6, (2.6, -1.7))
    assert first.offset == pytest.approx((t.x - first.origin[0] - first.side / 2, t.y - first.origin[1] - first.side / 2))
    with pytest.raises(ValueError):
        sg.cut_template(img, Shape("checker", 10.0, 10.0, 31.0), 1.6)


def test_clean_template_is_centred_on_a_flat_margin():
    img = sg.clean_template(31.0, border=6.0, margin=1.6, margin_level=150.0)
    side = int(round(1.6 * 43.0))
    assert img.shape == (side, side)
    assert np.all(img[:3] == 150.0) and np.all(img[:, -3:] == 150.0)
    c = side / 2
    assert _symmetry_residual(img, c, c, 20.0) < 0.5
    assert img[int(c - 8), int(c - 8)] < 60 and img[int(c - 8), int(c + 8)] > 200  # dark top-left quadrant


def test_paint_covers_its_area_whatever_the_winding():
    xx, yy = np.meshgrid(np.arange(120) + 0.5, np.arange(120) + 0.5)
    rect = st._rect(60.2, 55.7, 40.0, 12.0, 0.7)
    for pts, area in ((rect, 480.0), (tuple(reversed(rect)), 480.0), (((30, 30), (90, 30), (60, 90)), 1800.0)):
        cov = st.Paint("polygon", pts, 200.0).coverage(xx, yy)
        assert cov.sum() == pytest.approx(area, rel=0.01)
    line = st.Paint("line", ((10.0, 20.0), (100.0, 80.0)), 200.0, width=6.0).coverage(xx, yy)
    assert line.sum() == pytest.approx(6.0 * math.hypot(90, 60) + math.pi * 9, rel=0.03)
    # the markings of a paved area are there in the rendered ground
    g = st.make_ground("asphalt", 2048, 2048, seed=1)
    labels = {p.label for p in g.paint}
    assert {"lane line", "dash", "zebra", "arrow", "crack", "patch"} <= labels
    zebra = [p for p in g.paint if p.label == "zebra"][0]
    x0, y0, x1, y1 = (int(v) for v in zebra.bbox())
    bare = st.ground_rows(replace_paint(g), y0, y1, 2048)[:, x0:x1]
    painted = st.ground_rows(g, y0, y1, 2048)[:, x0:x1]
    assert painted.mean() > bare.mean() + 20


def replace_paint(g):
    import dataclasses

    return dataclasses.replace(g, paint=())
