"""refine: sub-pixel centres with an honest sigma, full-resolution verification."""

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic
from gcp_detect.gcp_plugin.gate import SYMMETRY_BARS
from gcp_detect.gcp_plugin.match import Candidate
from gcp_detect.gcp_plugin.refine import aligned_centre, is_point_symmetric, refine, symmetric_centre
from gcp_detect.gcp_plugin.search_plan import build_plan
from gcp_detect.gcp_plugin.synthetic import Shape
from gcp_detect.gcp_plugin.targets import make_template, render_target
from gcp_detect.gcp_plugin.verify import verify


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
    refine(norm, plan, hit, SYMMETRY_BARS)
    assert np.hypot(hit.x - 100.3, hit.y - 99.6) < 0.05 and hit.sigma_px is not None
    # a window that leaves the image is left to the neighbouring tile
    assert verify(norm, plan, Candidate(20.0, 100.0, 0.8, 1.3, 22.0, 0, 52.0), 3.0) is None


# --- the edge check ---------------------------------------------------------------------------

def test_edge_score_tells_a_target_from_a_smooth_saddle_of_the_same_shape():
    from gcp_detect.gcp_plugin.scores import edge_score

    template = render_target("checkerboard", 32)
    target = synthetic.render_array(96, 96, [Shape("checkerboard", 48.0, 48.0, 32)], seed=2)
    yy, xx = np.mgrid[0:96, 0:96] + 0.5
    saddle = (120.0 - 60.0 * np.tanh((xx - 48.0) / 6.0) * np.tanh((yy - 48.0) / 6.0)
              + np.random.default_rng(3).normal(0, 2, (96, 96))).astype(np.float32)
    plain = [float(np.corrcoef(img[32:64, 32:64].ravel(), template.ravel())[0, 1]) for img in (target, saddle)]
    assert plain[1] > 0.85  # the plain correlation barely tells them apart
    assert edge_score(target, template, 48.0, 48.0, 32.0, 0.0) > 0.9
    assert edge_score(saddle, template, 48.0, 48.0, 32.0, 0.0) < 0.5
    assert edge_score(target, template, 5.0, 48.0, 32.0, 0.0) is None  # the disc leaves the image


# --- shadow edges across symmetric targets ------------------------------------------------------

@pytest.mark.parametrize("kind, angle, shadow_angle, offset", [
    ("checker", 10.0, 140.0, 3.0), ("checker", 50.0, 200.0, -4.0), ("cross", 20.0, 110.0, 2.0),
    ("checkerboard_border", 0.0, 300.0, 5.0),
])
def test_a_shadow_edge_biases_the_plain_centre_but_not_the_shadow_model(kind, angle, shadow_angle, offset):
    from gcp_detect.gcp_plugin.shadow_fit import shadowed_centre

    x, y, size = 64.3, 63.8, 32.0
    img = synthetic._render_rows(0, 128, 128, [Shape(kind, x, y, size, angle)], seed=5, blur_sigma=0.8)
    a = np.radians(shadow_angle)
    img = img * synthetic._shade(0, 128, 128, [(x + offset * np.sin(a), y - offset * np.cos(a), shadow_angle)])
    img = (img + np.random.default_rng(6).normal(0, 2, img.shape)).astype(np.float32)
    plain = symmetric_centre(img, x + 0.6, y - 0.5, 0.35 * size)
    fitted = shadowed_centre(img, x + 0.6, y - 0.5, 0.35 * size)
    assert plain.symmetry < 0.99
    assert fitted.converged and fitted.symmetry > 0.995
    err = np.hypot(fitted.x - x, fitted.y - y)
    assert err < 0.05 and np.hypot(plain.x - x, plain.y - y) > 2 * err
    assert 0.2 * err < fitted.sigma_px < 0.1  # honest: the same order as the error, and small


def test_a_shadow_the_model_does_not_explain_goes_to_review():
    from gcp_detect.gcp_plugin.gate import weak
    from gcp_detect.gcp_plugin.shadow_fit import shadowed_centre

    # the corner of two shadows: two full edges meeting by the centre (a half-depth corner is a bent
    # edge the model fits, 0.02 px off)
    x, y, size = 64.3, 63.8, 32.0
    img = synthetic._render_rows(0, 128, 128, [Shape("checker", x, y, size, 10.0)], seed=5, blur_sigma=0.8)
    img = (img * synthetic._shade(0, 128, 128, [(x + 3.0, y - 2.0, 35.0)])
           * synthetic._shade(0, 128, 128, [(x - 2.0, y + 3.0, 135.0)]))
    img = (img + np.random.default_rng(6).normal(0, 2, img.shape)).astype(np.float32)
    fitted = shadowed_centre(img, x + 0.6, y - 0.5, 0.35 * size)
    err = np.hypot(fitted.x - x, fitted.y - y)
    assert err > 0.05 and fitted.sigma_px > 0.5 * err  # off, and its sigma says so
    assert weak(0.9, fitted.sigma_px, fitted.symmetry, 0.9, 0.75, shadow=True)  # review, not validated


def test_refine_takes_the_shadow_model_only_when_it_explains_the_target():
    x, y = 64.3, 63.8
    clean = synthetic.render_array(128, 128, [Shape("checker", x, y, 32, 12.0)], seed=7)
    shaded = synthetic._render_rows(0, 128, 128, [Shape("checker", x, y, 32, 12.0)], seed=7, blur_sigma=0.7)
    shaded = (shaded * synthetic._shade(0, 128, 128, [(x + 2.0, y, 80.0)])
              + np.random.default_rng(8).normal(0, 2, shaded.shape)).astype(np.float32)
    plan = build_plan([make_template("checker", render_target("checkerboard", 32))], [1.0])
    out = []
    for img in (clean, shaded):
        c = Candidate(x + 0.4, y - 0.3, 0.9, 1.0, 12.0, 0, 32.0)
        refine(img, plan, c, SYMMETRY_BARS)
        out.append(c)
    assert not out[0].shadow and out[1].shadow
    assert all(np.hypot(c.x - x, c.y - y) < 0.05 for c in out)


# --- the extent check -----------------------------------------------------------------------------

def test_extent_score_tells_a_checker_from_a_bowtie_of_the_same_disc():
    from gcp_detect.gcp_plugin.scores import extent_score

    template = render_target("checkerboard", 32)
    img = synthetic.render_array(96, 96, [Shape("checker", 48.0, 48.0, 36, 0.0, border=5.0)], seed=2)
    # four triangles meeting at the centre of a square: inside the disc a checker turned 45 degrees
    yy, xx = np.mgrid[0:96, 0:96] + 0.5
    dx, dy = xx - 48.0, yy - 48.0
    inside = (np.abs(dx) < 20) & (np.abs(dy) < 20)
    bowtie = np.where(inside, np.where(np.abs(dx) > np.abs(dy), 30.0, 230.0), 110.0)
    bowtie = (bowtie + np.random.default_rng(3).normal(0, 2, bowtie.shape)).astype(np.float32)
    assert extent_score(img, template, None, 48.0, 48.0, 36.0, 0.0) > 0.9
    ncc = float(np.corrcoef(bowtie[30:66, 30:66][np.hypot(dx, dy)[30:66, 30:66] < 17],
                            synthetic.render_array(96, 96, [Shape("checker", 48.0, 48.0, 36, 45.0)], seed=2,
                                                   noise_sigma=0.0)[30:66, 30:66][np.hypot(dx, dy)[30:66, 30:66] < 17])[0, 1])
    assert abs(ncc) > 0.9  # the discs look alike
    assert extent_score(bowtie, template, None, 48.0, 48.0, 36.0, 45.0) < 0.3 or \
        extent_score(bowtie, template, None, 48.0, 48.0, 36.0, 135.0) < 0.3
    # a template whose corners are flat (a plate) has nothing to tell there
    plate = np.pad(render_target("checkerboard", 24), 6, constant_values=235.0)
    assert extent_score(img, plate, None, 48.0, 48.0, 46.0, 0.0) is None


@pytest.mark.parametrize("side, footprint", [(40.0, 36.0), (22.0, 20.0)])
def test_extent_score_weighs_the_corners_contrast_against_the_disc(side, footprint):
    """Ground a few grey levels darker by a bowtie's dark triangles than by its light ones correlates
    with a checker's corners as well as paint does; its contrast is a tenth of the disc's."""
    from gcp_detect.gcp_plugin.gate import MIN_EXTENT_SCORE
    from gcp_detect.gcp_plugin.scores import extent_score
    from gcp_detect.gcp_plugin.verify import disc_score

    template = render_target("checkerboard", 32)
    yy, xx = np.mgrid[0:96, 0:96] + 0.5
    dx, dy = xx - 48.0, yy - 48.0
    h = side / 2.0
    inside = (np.abs(dx) < h) & (np.abs(dy) < h)
    ground = np.where(np.abs(dx) > np.abs(dy), 100.0, 112.0)  # darker left and right, by the dark triangles
    bowtie = np.where(inside, np.where(np.abs(dx) > np.abs(dy), 30.0, 230.0), ground)
    bowtie = (bowtie + np.random.default_rng(5).normal(0, 1.0, bowtie.shape)).astype(np.float32)
    # the checker turned 45 degrees has its dark quadrants on the bowtie's dark triangles
    angle = max((45.0, 135.0), key=lambda a: disc_score(bowtie, template, 48.0, 48.0, footprint, a))
    assert disc_score(bowtie, template, 48.0, 48.0, footprint, angle) > 0.95
    score = extent_score(bowtie, template, None, 48.0, 48.0, footprint, angle)
    assert score is not None and score < MIN_EXTENT_SCORE
    # NCC alone is fooled: the corners' shape agrees (the contrast taken as the disc's)
    from gcp_detect.gcp_plugin import scores
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(scores, "_gain", lambda a, b: 1.0)
        assert extent_score(bowtie, template, None, 48.0, 48.0, footprint, angle) > MIN_EXTENT_SCORE
    # a real checker of that size on a plate passes
    img = synthetic.render_array(96, 96, [Shape("checker", 48.0, 48.0, footprint, 0.0, border=4.0)], seed=2)
    assert extent_score(img, template, None, 48.0, 48.0, footprint, 0.0) > 0.8


def test_a_pattern_going_on_past_the_outline_is_a_larger_look_alike():
    from gcp_detect.gcp_plugin.gate import MAX_CONTINUATION_SCORE
    from gcp_detect.gcp_plugin.scores import continuation_score, extent_score

    template = render_target("cross_square", 30)  # a black square with a white cross, bars 20 %
    target = synthetic.render_array(128, 128, [Shape("cross_square", 64.0, 64.0, 30, 10.0)], seed=4)
    # a white cross on dark ground whose bars are as wide: inside 30 px it is the same square
    big = synthetic.render_array(128, 128, [Shape("cross", 64.0, 64.0, 30 * 0.2 / 0.14, 10.0)], seed=4)
    assert continuation_score(target, template, None, 64.0, 64.0, 30.0, 10.0) < 0.3
    assert continuation_score(big, template, None, 64.0, 64.0, 30.0, 10.0) > MAX_CONTINUATION_SCORE
    corners = extent_score(big, template, None, 64.0, 64.0, 30.0, 10.0)
    assert corners is None or corners > 0.5  # the corners cannot tell (dark in both)
    # a crop's support ends in ground by construction: not checked
    assert continuation_score(big, template, np.ones((30, 30), bool), 64.0, 64.0, 30.0, 10.0) is None


def test_a_shadow_centre_that_moves_with_its_disc_is_as_uncertain_as_it_moves(monkeypatch):
    """A shadow model can trade its edge against the centre: fitted on a smaller and a larger disc, the
    centre moves. The sigma is at least that move (and unknown when a refit fails)."""
    from gcp_detect.gcp_plugin import shadow_fit
    from gcp_detect.gcp_plugin.gauss_newton import Refined
    from gcp_detect.gcp_plugin.shadow_fit import stable_sigma

    shaded = Refined(10.0, 10.0, 0.02, True, 0.999, np.array([7.0, 7.0, 0.4, 1.0, 2.0, 1.5, 0.0]))

    def refit(grey, x, y, radius, plain=None, shadow=None):
        assert shadow is shaded.shadow  # fitted again from the shadow found, not searched afresh
        dx, dy, converged = moves[round(radius / 40.0, 2)]
        return Refined(x + dx, y + dy, 0.01, converged)

    moves = {0.28: (0.15, 0.0, True), 0.42: (0.0, -0.05, True)}
    monkeypatch.setattr(shadow_fit, "shadowed_centre", refit)
    assert stable_sigma(None, shaded, 40.0, 0.99) == pytest.approx(0.15)
    moves[0.28] = (0.001, 0.0, True)
    moves[0.42] = (0.0, 0.001, True)
    assert stable_sigma(None, shaded, 40.0, 0.99) == pytest.approx(0.02)  # stable: the fit's own sigma
    moves[0.42] = (0.0, 0.0, False)
    assert stable_sigma(None, shaded, 40.0, 0.99) is None
