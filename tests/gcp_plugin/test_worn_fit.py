"""worn_fit: the centre of a target whose symmetry a mark, tape or a corner's shade breaks in one place."""

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic
from gcp_detect.gcp_plugin.gate import MAX_WORN_SIGMA_PX, MIN_SYMMETRY, MIN_WORN_SYMMETRY, SYMMETRY_BARS, weak
from gcp_detect.gcp_plugin.pipeline import DetectParams, parse_scales, run_detection
from gcp_detect.gcp_plugin.refine import symmetric_centre
from gcp_detect.gcp_plugin.synthetic import Shape
from gcp_detect.gcp_plugin.targets import make_template, render_target
from gcp_detect.gcp_plugin.worn_fit import MAX_WORN_SHARE, worn_centre, worn_sigma


@pytest.mark.parametrize("x, y, angle, size", [(100.3, 99.6, 20.0, 110.0), (101.7, 98.2, 133.0, 90.0), (99.1, 100.45, 251.0, 60.0)])
def test_the_numeral_is_left_out_and_the_centre_is_true(x, y, angle, size):
    img = synthetic.render_array(200, 200, [Shape("marked_cross", x, y, size, angle)], seed=3, noise_sigma=2.0,
                                 blur_sigma=1.0, ground="sand")
    plain = symmetric_centre(img, x + 0.7, y - 0.6, 0.35 * size)
    worn, share = worn_centre(img, plain.x, plain.y, 0.35 * size)
    assert plain.symmetry < MIN_SYMMETRY  # the gate would send it to review on its plain symmetry
    assert worn.converged and 0.01 < share < MAX_WORN_SHARE and worn.symmetry > 0.99
    err = np.hypot(worn.x - x, worn.y - y)
    assert err < 0.05 and np.hypot(plain.x - x, plain.y - y) > err
    sigma = worn_sigma(img, worn, size)
    assert sigma is not None and err < 3 * sigma and sigma < 0.1


def test_a_clean_target_leaves_nothing_out():
    img = synthetic.render_array(160, 160, [Shape("cross_square", 80.4, 79.3, 70, 12.0)], seed=4)
    worn, share = worn_centre(img, 81.0, 79.0, 0.35 * 70)
    plain = symmetric_centre(img, 81.0, 79.0, 0.35 * 70)
    assert share < 0.01
    assert np.hypot(worn.x - plain.x, worn.y - plain.y) < 0.01


@pytest.mark.parametrize("kind", ["quadrant", "l_corner", "domino"])
def test_an_asymmetric_look_alike_is_not_made_symmetric(kind):
    img = synthetic.render_array(160, 160, [Shape(kind, 80.0, 80.0, 60, 30.0)], seed=5, ground="grass")
    worn, share = worn_centre(img, 80.0, 80.0, 0.35 * 60)
    assert not worn.converged or share > MAX_WORN_SHARE or worn.symmetry < MIN_WORN_SYMMETRY


def test_the_gate_judges_a_worn_centre_by_its_own_bars():
    assert weak(0.95, 0.05, 0.985, 0.9, 0.75)  # plain: 0.985 is below the bar
    assert not weak(0.95, 0.05, 0.985, 0.9, 0.75, worn=True)
    assert weak(0.95, 0.05, MIN_WORN_SYMMETRY - 0.005, 0.9, 0.75, worn=True)
    assert weak(0.95, MAX_WORN_SIGMA_PX + 0.01, 0.995, 0.9, 0.75, worn=True)
    assert SYMMETRY_BARS[2] == MIN_WORN_SYMMETRY


def test_worn_targets_on_sand_are_validated_with_true_centres(tmp_path, monkeypatch):
    """End to end: marked crosses on textured sand are validated (not sent to review) and their centres
    are within 0.1 px; without the worn centre the gate sends them to review."""
    import rasterio
    from rasterio.transform import from_origin

    rng = np.random.default_rng(7)
    shapes, truth = [], []
    for k in range(4):
        x, y = 140.0 + 280.0 * (k % 2) + float(rng.uniform(0, 1)), 140.0 + 280.0 * (k // 2) + float(rng.uniform(0, 1))
        shapes.append(Shape("marked_cross", x, y, 110.0, float(rng.uniform(0, 360))))
        truth.append((x, y))
    img = synthetic.render_array(560, 560, shapes, seed=8, noise_sigma=2.5, blur_sigma=0.9, ground="sand")
    path = str(tmp_path / "worn.tif")
    with rasterio.open(path, "w", driver="GTiff", width=560, height=560, count=1, dtype="uint8", crs="EPSG:32633",
                       transform=from_origin(500000.0, 5000000.0, 0.02, 0.02)) as dst:
        dst.write(np.clip(img, 0, 255).astype(np.uint8), 1)
    template = make_template("cross", render_target("cross_square", 110))

    def validated():
        res = run_detection([path], [template], DetectParams(scales=parse_scales("0.8:1.25"), max_workers=1), hash_inputs=False)
        return [r for r in res.records if r.status == "validated"], res.records

    ok, records = validated()
    errors = sorted(min(np.hypot(r.pixel[0] - x, r.pixel[1] - y) for x, y in truth) for r in ok)
    assert len(ok) == 4, [(r.pixel, r.reasons, r.symmetry) for r in records]
    assert max(errors) < 0.1, errors
    assert any(r.worn_share is not None for r in ok), [(r.symmetry, r.shadow_edge, r.worn_share) for r in ok]
    import gcp_detect.gcp_plugin.search as search
    monkeypatch.setattr(search, "SYMMETRY_BARS", SYMMETRY_BARS[:2] + (1.01,))  # no worn centre
    assert len(validated()[0]) < 4


def test_a_cut_of_a_marked_target_is_centred_on_its_cross_and_searched_as_worn():
    from gcp_detect.gcp_plugin.search_plan import build_plan
    from gcp_detect.gcp_plugin.support import find_support

    x, y = 91.6, 88.3  # the cross's centre in the cut, a few px off the cut's middle (90, 90)
    cut = synthetic.render_array(180, 180, [Shape("marked_cross", x, y, 110, 17.0)], seed=9, ground="sand")
    sup = find_support(cut)
    assert np.hypot(sup.centre[0] - x, sup.centre[1] - y) < 0.02  # the plain centre: 0.09 px towards the numeral
    plan = build_plan([make_template("cut", cut), make_template("corner", render_target("cross_square", 60)[:, :40])], [1.0])
    assert plan.orders[0] == 1 and plan.point_symmetric(0)  # searched over every angle, centred by its cross
    assert not plan.point_symmetric(1)
