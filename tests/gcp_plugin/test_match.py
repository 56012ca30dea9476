"""match: rotated-copy bases, the all-angle bound, coarse candidates, the adaptive cut-off and NMS."""

import random

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic
from gcp_detect.gcp_plugin.errors import Cancelled, TemplateError
from gcp_detect.gcp_plugin.kernels import COARSE_KERNEL, angle_grid, disc_kernel, make_bank, symmetry_order
from gcp_detect.gcp_plugin.match import (
    NMS_FRACTION,
    SCALE_TIE,
    Candidate,
    adaptive_threshold,
    bank_response,
    best_angles,
    coarse_candidates,
    correlate,
    local_norm,
    opencv_corner_to_centre,
    suppress,
)
from gcp_detect.gcp_plugin.search_plan import build_plan
from gcp_detect.gcp_plugin.synthetic import Shape
from gcp_detect.gcp_plugin.targets import make_template, render_target

CHECKER = make_template("checker", render_target("checkerboard", 40))


def _asymmetric(size=40):
    """A cross with a code stroke on one arm: no rotational symmetry at all."""
    img = render_target("cross_square", size).copy()
    img[int(0.1 * size):int(0.3 * size), int(0.6 * size):int(0.9 * size)] = 235.0
    return img


def _scene(shapes, size=320, seed=0):
    img = synthetic.render_array(size, size, shapes, seed=seed)
    return img, np.ones(img.shape, bool)


def test_corner_to_centre_is_corner_plus_half_size():
    cx, cy = opencv_corner_to_centre(np.array([0.0, 10.0]), np.array([5.0, 0.25]), 32, 21)
    np.testing.assert_allclose(cx, [16.0, 26.0])
    np.testing.assert_allclose(cy, [15.5, 10.75])


@pytest.mark.parametrize("kind, order", [("checkerboard", 2), ("checkerboard_border", 2), ("cross_square", 4),
                                         ("cross", 4), ("ring", 0)])
def test_symmetry_order_of_the_builtin_targets(kind, order):
    assert symmetry_order(render_target(kind, 48)) == order


def test_an_asymmetric_template_has_order_one():
    assert symmetry_order(_asymmetric()) == 1


def test_disc_kernel_is_zero_mean_unit_norm_inside_the_disc_and_turns_clockwise():
    k, disc = disc_kernel(_asymmetric(60), 60, 0.0)
    assert abs(float(k[disc].sum())) < 1e-3 and float(np.linalg.norm(k)) == pytest.approx(1.0, abs=1e-4)
    assert np.all(k[~disc] == 0)
    turned, _ = disc_kernel(_asymmetric(60), 60, 90.0)
    # clockwise on screen (y down): what was at the top right is now at the bottom right
    np.testing.assert_allclose(turned, np.rot90(k, -1), atol=0.02)


def test_angle_grid_spans_the_symmetry_period_without_repeating():
    for order, span in ((1, 360.0), (2, 180.0), (4, 90.0)):
        grid = angle_grid(order, 20, True)
        step = grid[1] - grid[0]
        assert grid[0] == 0.0 and grid[-1] + step == pytest.approx(span)
        assert step <= 10.0
    assert list(angle_grid(0, 20, True)) == [0.0] and list(angle_grid(2, 20, False)) == [0.0]


def test_bank_basis_reproduces_every_rotated_copy():
    bank = make_bank(_asymmetric(), COARSE_KERNEL, 1, True)
    assert len(bank.basis) < len(bank.angles)
    stack = np.array([b[bank.disc] for b in bank.basis])
    np.testing.assert_allclose(stack @ stack.T, np.eye(len(bank.basis)), atol=1e-4)
    for i, angle in enumerate(bank.angles):
        copy = disc_kernel(_asymmetric(), COARSE_KERNEL, angle)[0][bank.disc]
        assert float(bank.coeffs[i] @ stack @ copy) >= 0.95


def test_bound_is_never_below_the_ncc_of_any_rotated_copy_but_for_the_dropped_energy():
    import cv2

    img = np.random.default_rng(3).normal(0, 1, (80, 80)).astype(np.float32)
    bank = make_bank(CHECKER.image, 16, 2, True)
    bound, corr, norm, _ = bank_response(img, bank)
    for i in (0, len(bank.angles) // 3, len(bank.angles) - 1):
        k, disc = disc_kernel(CHECKER.image, 16, bank.angles[i])
        ncc = cv2.matchTemplate(img, k, cv2.TM_CCORR) / local_norm(img, disc)
        # Cauchy-Schwarz: the part of the copy outside the basis can add at most its own norm
        dropped = float(np.sqrt(max(0.0, 1.0 - bank.coeffs[i] @ bank.coeffs[i])))
        assert np.all(ncc <= bound + dropped + 1e-4)
        assert dropped < 0.2


@pytest.mark.parametrize("angle", [0.0, 17.0, 63.0, 141.0])
def test_best_angle_recovers_a_rotated_target(angle):
    img, _ = _scene([Shape("checkerboard", 160.3, 150.6, 40, angle)])
    bank = make_bank(CHECKER.image, 40, 2, True)
    bound, corr, norm, _ = bank_response(img, bank)
    iy, ix = np.unravel_index(int(bound.argmax()), bound.shape)
    score, found = best_angles(corr, norm, bank, np.array([iy]), np.array([ix]))
    assert score[0] > 0.9
    assert (found[0] - angle + 90.0) % 180.0 - 90.0 == pytest.approx(0.0, abs=1.0)


def test_build_plan_puts_every_target_near_the_coarse_kernel_size():
    plan = build_plan([CHECKER], [2.0, 1.0, 0.5, 0.1])
    assert [s.scale for s in plan.searches] == [0.5, 1.0, 2.0]  # 0.1 gives 4 px: dropped
    for s in plan.searches:
        assert s.full_size == pytest.approx(40 * s.scale)
        assert s.size == pytest.approx(s.full_size / s.level, abs=0.5)
        assert s.level == 1.0 or s.size == COARSE_KERNEL
    with pytest.raises(TemplateError):
        build_plan([CHECKER], [0.1])


def test_coarse_candidates_find_rotated_and_scaled_targets_and_skip_distractors():
    targets = [Shape("checkerboard", 80.2, 90.7, 52, 30.0), Shape("checkerboard", 230.6, 220.1, 40, 75.0)]
    distractors = [Shape("white_square", 230.0, 80.0, 40, 10.0), Shape("disc", 80.0, 230.0, 40)]
    img, valid = _scene(targets + distractors)
    plan = build_plan([CHECKER], [1.0, 1.3])
    cands, raw = coarse_candidates(img, valid, plan, 0.75, 1.5, 50)
    assert raw == len(cands)
    for t in targets:
        near = [c for c in cands if np.hypot(c.x - t.x, c.y - t.y) < 4]
        assert near and near[0].score > 0.85
    for d in distractors:
        assert not [c for c in cands if np.hypot(c.x - d.x, c.y - d.y) < 15 and c.score >= 0.75]


def test_valid_fraction_is_the_valid_share_of_the_footprint():
    img, valid = _scene([Shape("checkerboard", 150.0, 150.0, 40)])
    valid[:, :150] = False  # the left half of the target is masked
    plan = build_plan([CHECKER], [1.0])
    cands, _ = coarse_candidates(img, valid, plan, 0.75, 1.5, 50)
    (c,) = [c for c in cands if np.hypot(c.x - 150, c.y - 150) < 4]
    assert c.valid_fraction == pytest.approx(0.5, abs=0.06)


def test_valid_fraction_is_one_without_masked_pixels():
    img, valid = _scene([Shape("checkerboard", 150.0, 150.0, 40), Shape("checkerboard", 30.0, 30.0, 40)])
    cands, _ = coarse_candidates(img, np.ones_like(valid), build_plan([CHECKER], [1.0]), 0.75, 1.5, 50)
    assert cands and all(c.valid_fraction == 1.0 for c in cands)


def test_candidate_cap_keeps_the_strongest_and_reports_the_distinct_count():
    centres = [(60.0 + 100 * i, 60.0 + 100 * j) for j in range(3) for i in range(3)]
    img, valid = _scene([Shape("checkerboard", x, y, 40, 5.0 * k) for k, (x, y) in enumerate(centres)], seed=4)
    plan = build_plan([CHECKER], [1.0])
    everything, total = coarse_candidates(img, valid, plan, 0.75, 1.5, 100)
    cands, raw = coarse_candidates(img, valid, plan, 0.75, 1.5, 5)
    assert raw == total >= 9 and len(cands) == 5
    assert [c.score for c in cands] == [c.score for c in everything[:5]] == sorted((c.score for c in cands), reverse=True)
    for c in cands:
        assert min(np.hypot(c.x - x, c.y - y) for x, y in centres) < 1.5


def _grass(size, seed):
    """Ground with grain and clumps at the target's own scale (1.5-30 px), std about 20 grey levels."""
    import cv2

    rng = np.random.default_rng(seed)
    out = np.full((size, size), 120.0)
    for cell, amp in ((30, 35.0), (12, 35.0), (4, 25.0), (1.5, 15.0)):
        n = int(size / cell) + 2
        noise = cv2.resize(rng.uniform(-0.5, 0.5, (n, n)), (size, size), interpolation=cv2.INTER_CUBIC)
        out += amp * noise
    return out


def test_texture_of_the_patterns_shape_gives_no_candidates():
    # A 2x2 checker correlates with every saddle of grass clumps (coarse scores up to 0.94 here, as
    # high as the real targets'), but only the targets stand out from the ground's contrast.
    size = 640
    centres = [(160.5, 160.5), (480.2, 170.7), (170.4, 470.1), (470.9, 480.3)]
    img = _grass(size, 3)
    synthetic.draw_shapes(img, 0, [Shape("checker", x, y, 30, 20.0 * k, border=4.0) for k, (x, y) in enumerate(centres)])
    img = (img + np.random.default_rng(4).normal(0, 2, img.shape)).astype(np.float32)
    template = make_template("checker", render_target("checkerboard", 30))
    plan = build_plan([template], [0.8, 1.0, 1.25])
    cands, raw = coarse_candidates(img, np.ones(img.shape, bool), plan, 0.75, 1.5, 200)
    near = [min(np.hypot(c.x - x, c.y - y) for x, y in centres) for c in cands]
    # every candidate is a target or a corner of its plate: none in the open grass
    assert raw == len(cands) and all(d < 45 for d in near), sorted(near)[-5:]
    assert all(min(np.hypot(c.x - x, c.y - y) for c in cands) < 1.5 for x, y in centres)
    assert all(c.salience >= 2.0 for c in cands)
    # without the contrast test the same search drowns in texture
    from gcp_detect.gcp_plugin import match

    saved = match.SALIENCE_MIN
    try:
        match.SALIENCE_MIN = 0.0
        _, flood = coarse_candidates(img, np.ones(img.shape, bool), plan, 0.75, 1.5, 200)
    finally:
        match.SALIENCE_MIN = saved
    assert flood > 50


def test_cancelled_is_polled_between_searches():
    img, valid = _scene([])
    with pytest.raises(Cancelled):
        coarse_candidates(img, valid, build_plan([CHECKER], [1.0]), 0.75, 1.5, 5, cancelled=lambda: True)


@pytest.mark.parametrize("side", [3, 10, 13, 24])
def test_correlate_is_matchtemplate_for_small_and_large_kernels(side):
    import cv2

    rng = np.random.default_rng(side)
    img = rng.normal(size=(97, 120)).astype(np.float32)
    kern = rng.normal(size=(side, side)).astype(np.float32)
    got = correlate(img, kern)
    want = cv2.matchTemplate(img, kern, cv2.TM_CCORR)
    assert got.shape == want.shape
    np.testing.assert_allclose(got, want, rtol=0, atol=1e-4)
    tiny = img[:side, :side]  # a single placement
    np.testing.assert_allclose(correlate(tiny, kern), cv2.matchTemplate(tiny, kern, cv2.TM_CCORR), atol=1e-4)


def test_adaptive_threshold_is_mean_plus_k_sigma_with_a_floor():
    resp = np.random.default_rng(1).normal(0.2, 0.1, (50, 60)).astype(np.float32)
    resp[0, 0] = np.nan
    finite = resp[np.isfinite(resp)]
    assert adaptive_threshold(resp, 0.0, 2.0) == pytest.approx(finite.mean() + 2.0 * finite.std(), rel=1e-5)
    assert adaptive_threshold(resp, 0.9, 2.0) == 0.9
    assert adaptive_threshold(np.full((3, 3), np.nan), 0.5, 1.0) == float("inf")


def _cand(x, y, score, footprint=40, template=0):
    return Candidate(x, y, score, 1.0, 0.0, template, footprint)


def test_nms_keeps_the_strongest_of_close_hits_and_both_of_distant_ones():
    close = NMS_FRACTION * 40 - 1
    far = NMS_FRACTION * 40 + 1
    kept = suppress([_cand(100, 100, 0.8), _cand(100 + close, 100, 0.9), _cand(100, 100 + close + far, 0.85)])
    assert [(c.x, c.y, c.score) for c in kept] == [(100 + close, 100, 0.9), (100, 100 + close + far, 0.85)]


def test_nms_uses_the_larger_footprint_of_a_pair():
    kept = suppress([_cand(0, 0, 0.9, footprint=20), _cand(25, 0, 0.8, footprint=40)])
    assert len(kept) == 1 and kept[0].score == 0.9


def test_nms_can_prefer_the_larger_of_near_equal_hits_and_flags_rival_templates():
    small, large = _cand(50, 50, 0.95, footprint=20), _cand(51, 50, 0.95 - SCALE_TIE / 2, footprint=40)
    assert suppress([small, large], prefer_larger=True) == [large]
    assert suppress([small, large]) == [small]
    rival = _cand(52, 50, 0.94, template=1)
    (kept,) = suppress([_cand(50, 50, 0.95), rival])
    assert kept.ambiguous
    (kept,) = suppress([_cand(50, 50, 0.95), _cand(52, 50, 0.80, template=1)])
    assert not kept.ambiguous


def test_nms_result_does_not_depend_on_input_order():
    rng = np.random.default_rng(7)
    cands = [_cand(float(x), float(y), float(s)) for x, y, s in
             zip(rng.uniform(0, 400, 60), rng.uniform(0, 400, 60), rng.choice([0.8, 0.9, 0.95], 60))]
    reference = [(c.x, c.y, c.score) for c in suppress(cands)]
    for seed in range(5):
        shuffled = cands[:]
        random.Random(seed).shuffle(shuffled)
        assert [(c.x, c.y, c.score) for c in suppress(shuffled)] == reference
    assert len(reference) < len(cands)
