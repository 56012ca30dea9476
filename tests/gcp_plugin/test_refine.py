"""refine: sub-pixel centres with an honest sigma, full-resolution verification."""

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic
from gcp_detect.gcp_plugin.match import Candidate, build_plan
from gcp_detect.gcp_plugin.refine import aligned_centre, is_point_symmetric, refine, symmetric_centre, verify
from gcp_detect.gcp_plugin.synthetic import Shape
from gcp_detect.gcp_plugin.targets import make_template, render_target


def _asymmetric(size):
    img = render_target("cross_square", size).copy()
    img[int(0.1 * size):int(0.3 * size), int(0.6 * size):int(0.9 * size)] = 235.0
    return img


@pytest.mark.parametrize("kind", ["checkerboard", "cross_square", "ring", "checkerboard_border"])
@pytest.mark.parametrize("x, y, angle", [(60.37, 58.81, 0.0), (61.9, 60.05, 37.0)])
def test_symmetric_centre_is_within_a_twentieth_of_a_pixel(kind, x, y, angle):
    img = synthetic.render_array(120, 120, [Shape(kind, x, y, 48, angle)], seed=2)
    res = symmetric_centre(img, x + 0.8, y - 0.6, 0.35 * 48)
    assert res.converged
    assert np.hypot(res.x - x, res.y - y) < 0.05
    assert 0 < res.sigma_px < 0.05
    assert res.symmetry > 0.95


def test_symmetric_centre_rejects_an_asymmetric_corner():
    img = synthetic.render_array(120, 120, [Shape("l_corner", 60.0, 60.0, 48, 0.0)], seed=2)
    res = symmetric_centre(img, 60.0, 60.0, 0.35 * 48)
    assert res.symmetry is None or res.symmetry < 0.5


def test_sigma_grows_with_noise():
    shapes = [Shape("checkerboard", 60.4, 59.7, 40, 5.0)]
    quiet = symmetric_centre(synthetic.render_array(120, 120, shapes, noise_sigma=1.0), 60.4, 59.7, 14)
    noisy = symmetric_centre(synthetic.render_array(120, 120, shapes, noise_sigma=12.0), 60.4, 59.7, 14)
    assert noisy.sigma_px > 4 * quiet.sigma_px


def test_aligned_centre_fits_an_asymmetric_template():
    tpl = _asymmetric(48)
    img = np.full((120, 120), 120.0, dtype=np.float32)
    img[30:78, 35:83] = tpl  # centre at (59, 54)
    img = img + np.random.default_rng(0).normal(0, 2.0, img.shape).astype(np.float32)
    res = aligned_centre(img, 59.7, 54.6, tpl)
    assert res.converged
    assert (res.x, res.y) == pytest.approx((59.0, 54.0), abs=0.03)


def test_point_symmetry_of_templates():
    assert is_point_symmetric(render_target("checkerboard", 40))
    assert not is_point_symmetric(_asymmetric(40))


def test_verify_measures_the_full_resolution_score_and_refine_the_centre():
    img = synthetic.render_array(200, 200, [Shape("checkerboard", 100.3, 99.6, 52, 24.0)], seed=1)
    norm = img  # the engine works on the grey image as read
    plan = build_plan([make_template("chk", render_target("checkerboard", 40))], [1.3])
    rough = Candidate(101.5, 98.5, 0.8, 1.3, 22.0, 0, 52.0)
    hit = verify(norm, plan, rough, 3.0)
    assert hit.score > 0.95 and abs(hit.angle - 24.0) < 2.0 and abs(hit.scale - 1.3) < 0.1
    refine(norm, plan, hit)
    assert np.hypot(hit.x - 100.3, hit.y - 99.6) < 0.05 and hit.sigma_px is not None
    # a window that leaves the image is left to the neighbouring tile
    assert verify(norm, plan, Candidate(20.0, 100.0, 0.8, 1.3, 22.0, 0, 52.0), 3.0) is None
