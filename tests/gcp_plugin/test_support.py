"""support: the target inside a user's template (centre, extent, built-in kind)."""

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic
from gcp_detect.gcp_plugin.support import find_support, prepare_template
from gcp_detect.gcp_plugin.synthetic import Shape
from gcp_detect.gcp_plugin.targets import Template, builtin_template, make_template, render_target


def _grass(size, seed):
    import cv2

    rng = np.random.default_rng(seed)
    out = np.full((size, size), 110.0)
    for cell, amp in ((12, 40.0), (4, 30.0), (1.5, 15.0)):
        n = int(size / cell) + 2
        out += amp * cv2.resize(rng.uniform(-0.5, 0.5, (n, n)), (size, size), interpolation=cv2.INTER_CUBIC)
    return out


def _cut(kind, side, plate, crop, dx, dy, angle=0.0, seed=1):
    """A crop of ``crop`` px from textured ground holding a ``kind`` of ``side`` px (plus a light plate)
    whose centre is (dx, dy) off the crop's centre; returns the image and the true centre."""
    img = _grass(crop, seed)
    cx, cy = crop / 2.0 + dx, crop / 2.0 + dy
    synthetic.draw_shapes(img, 0, [Shape(kind, cx, cy, side, angle, border=plate)])
    import cv2

    img = cv2.GaussianBlur(img, (0, 0), 0.7) + np.random.default_rng(seed + 1).normal(0, 2, img.shape)
    return img.astype(np.float32), (cx, cy)


@pytest.mark.parametrize("kind, side, plate, crop, dx, dy, angle", [
    ("checker", 30, 4, 70, 3.3, -2.6, 0.0),
    ("checker", 26, 3, 64, -2.2, 1.7, 17.0),
    ("cross_square", 40, 0, 80, 1.4, 2.9, 33.0),
])
def test_a_cut_template_is_reduced_to_its_target(kind, side, plate, crop, dx, dy, angle):
    img, (cx, cy) = _cut(kind, side, plate, crop, dx, dy, angle)
    sup = find_support(img)
    assert sup.cropped
    assert np.hypot(sup.centre[0] - cx, sup.centre[1] - cy) < 0.15
    outline = side + 2 * plate
    assert outline - 1.5 <= sup.side <= outline + 4.5  # the outline and its edge, no more ground
    prepared, note = prepare_template(make_template("cut", img))
    assert prepared.image.shape[0] == prepared.image.shape[1] < crop - 10
    assert note["cropped"] is True and "used" in note


def test_a_template_without_ground_is_kept_whole():
    img = render_target("cross", 64) + np.random.default_rng(2).normal(0, 1, (64, 64)).astype(np.float32)
    sup = find_support(img)
    assert not sup.cropped and sup.side == pytest.approx(64.0, abs=0.01)


@pytest.mark.parametrize("kind", ["cross", "checkerboard_border", "ring"])
def test_a_builtin_kind_cut_with_ground_is_recognised(kind):
    img, (cx, cy) = _cut(kind, 44, 0, 90, 2.1, -1.3, 24.0, seed=4)
    prepared, note = prepare_template(make_template("mine", img))
    assert note["kind"] == kind and note["used"].startswith(f"built-in {kind} model")
    assert abs(prepared.image.shape[0] - 44) <= 2


def test_builtin_and_metric_templates_pass_unchanged():
    t = builtin_template("checkerboard", 40)
    assert prepare_template(t)[0] is t
    m = builtin_template("cross", 0.6, "m")
    assert prepare_template(m)[0] is m


def test_a_different_pattern_is_not_taken_for_a_builtin():
    img, _ = _cut("checker", 30, 4, 70, 0.0, 0.0)  # a checker on a plate 79 % wide: not checkerboard_border
    note = prepare_template(Template("plate", img))[1]
    assert note["kind"] is None and note["used"].startswith("the crop's target support")


def test_a_plate_on_bright_ground_is_the_outline_even_when_the_target_fills_the_crop():
    # a crop 1.4x the plate on sand: the target's own edges fill most of it, so only the crop's outer
    # ring tells how strong the ground's edges are (the whole crop's median would hide the plate)
    from gcp_detect.gcp_plugin import synthetic_ground as sg

    target = Shape("checker", 80.3, 79.6, 40.0, 1.5, border=7.6)
    img = synthetic.render_array(160, 160, [target], seed=3, ground="sand", noise_sigma=2.5, blur_sigma=0.8)
    cut = sg.cut_template(img, target, margin=1.4, shift=(1.6, -1.2))
    sup = find_support(cut.image)
    assert sup.cropped and 55.0 <= sup.side <= 59.5  # 40 + 2 x 7.6 = 55.2 and the pad: the plate
    assert np.hypot(sup.centre[0] - cut.centre[0], sup.centre[1] - cut.centre[1]) < 0.15
