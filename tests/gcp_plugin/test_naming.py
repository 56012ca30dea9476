"""Naming without poses: detections synthesised from a known ground-to-image mapping (similarity for
nadir, a tilted pinhole camera for oblique), with noise, missing targets and false detections; every
name checked against the truth, and the refusals (ambiguous grid, too little geometry) by reason.
The cross-frame part renders overlapping frames with :mod:`synthetic_frames`."""

import math
from dataclasses import replace

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.naming import (
    AMBIGUOUS,
    NOT_CONNECTED,
    NOT_ENOUGH,
    UNMATCHED,
    FrameNaming,
    NamedObservation,
    NamingHints,
    NamingParams,
    gsd_from_camera,
    name_points,
)
from gcp_detect.gcp_plugin.naming_block import (
    BlockFrame,
    BlockParams,
    Link,
    adjust_to_root,
    candidate_pairs,
    combine_namings,
    map_points,
    merge_targets,
    name_block,
    tree_to_root,
)
from gcp_detect.gcp_plugin.naming_chance import chance_fits, product_tail
from gcp_detect.gcp_plugin.naming_features import frame_features, keypoint_to_engine

SIZE = (4000, 3000)
E0, N0 = 500000.0, 5000000.0


def survey(n=14, seed=0, extent=(70.0, 50.0)):
    rng = np.random.default_rng(seed)
    names = [f"P{k:02d}" for k in range(n)]
    xy = [(E0 + float(rng.uniform(0, extent[0])), N0 + float(rng.uniform(0, extent[1]))) for _ in range(n)]
    return names, xy


def similarity(xy, gsd, heading_deg, centre_en, size=SIZE):
    """Pixels of ground points for a nadir frame: ``gsd`` m/px, image top looking at ``heading_deg``."""
    a = np.exp(-1j * math.radians(heading_deg)) / gsd
    g = np.array([(x - centre_en[0]) - 1j * (y - centre_en[1]) for x, y in xy])
    z = a * g + complex(size[0] / 2, size[1] / 2)
    return [(float(v.real), float(v.imag)) for v in z]


def camera(xy, height, pitch_deg, yaw_deg, centre_en, focal=3000.0, size=SIZE):
    """Pixels of ground points (z = 0) for a pinhole camera tilted ``pitch_deg`` from nadir."""
    pose = sf.TruePose(centre_en[0], centre_en[1], height, yaw_deg, pitch_deg, 0.0, focal, size[0], size[1])
    uv = sf.project(pose, yaw_deg, np.array([[x, y, 0.0] for x, y in xy]))
    return [(float(u), float(v)) for u, v in uv]


def frame(names, xy, pix, rng, noise=1.5, missing=0, false=0, size=SIZE):
    """Detections of the points inside the frame (noisy), ``missing`` of them dropped, ``false`` added.
    Returns (detections, truth name per detection or None)."""
    inside = [k for k, (u, v) in enumerate(pix) if 40 < u < size[0] - 40 and 40 < v < size[1] - 40]
    drop = set(rng.choice(inside, size=missing, replace=False).tolist()) if missing else set()
    dets, truth = [], []
    for k in inside:
        if k in drop:
            continue
        dets.append((pix[k][0] + rng.normal(0, noise), pix[k][1] + rng.normal(0, noise)))
        truth.append(names[k])
    for _ in range(false):
        dets.append((float(rng.uniform(50, size[0] - 50)), float(rng.uniform(50, size[1] - 50))))
        truth.append(None)
    return dets, truth


def check(result, truth):
    """(right, wrong, unnamed) against the truth; a false detection must never get a name."""
    right = wrong = unnamed = 0
    for o, t in zip(result.observations, truth):
        if o.name is None:
            unnamed += 1
        elif o.name == t:
            right += 1
        else:
            wrong += 1
    return right, wrong, unnamed


def test_nadir_frame_named_with_noise_missing_and_false_detections():
    rng = np.random.default_rng(1)
    names, xy = survey()
    pix = similarity(xy, 0.012, 35.0, (E0 + 35, N0 + 25))
    dets, truth = frame(names, xy, pix, rng, missing=2, false=2)
    assert sum(t is not None for t in truth) >= 5
    res = name_points(dets, names, xy, SIZE)
    right, wrong, unnamed = check(res, truth)
    assert wrong == 0 and right == sum(t is not None for t in truth), [(o.name, o.reason, t) for o, t in zip(res.observations, truth)]
    for o, t in zip(res.observations, truth):
        if t is None:
            assert o.reason == UNMATCHED
        else:
            assert o.residual_px is not None and o.residual_px < 10.0
    assert res.gsd_m == pytest.approx(0.012, rel=0.02)
    assert (res.heading_deg - 35.0 + 180) % 360 - 180 == pytest.approx(0.0, abs=1.0)


def test_few_points_named_only_when_chance_cannot_explain_them():
    """A survey of 8, a frame seeing 7 of them: three detections are never enough (some survey triangle
    is expected by chance as close, even at 1 px noise and with hints): no name, the best fit's names
    as candidates. Four are named at 1 px noise; at 16 px only with a GSD and heading hint, which leaves
    so few hypotheses that chance no longer explains them."""
    names, xy = survey(n=8, seed=5)
    pix = similarity(xy, 0.02, 200.0, (E0 + 35, N0 + 25))
    inside = [k for k, (u, v) in enumerate(pix) if 100 < u < SIZE[0] - 100 and 100 < v < SIZE[1] - 100]
    assert len(inside) >= 4
    hint = NamingHints(gsd_m=0.021, gsd_tolerance=0.1, heading_deg=195.0, heading_tolerance_deg=10.0)

    def run(count, noise, hints=NamingHints()):
        rng = np.random.default_rng(2)
        dets = [(pix[k][0] + rng.normal(0, noise), pix[k][1] + rng.normal(0, noise)) for k in inside[:count]]
        return name_points(dets, names, xy, SIZE, hints=hints), [names[k] for k in inside[:count]]

    for hints in (NamingHints(), hint):
        res, want = run(3, 1.0, hints)
        assert all(o.name is None and o.reason == NOT_ENOUGH for o in res.observations)
        assert res.nfa > 1e-4 and [o.candidates for o in res.observations] == [(n,) for n in want]
    res, want = run(4, 1.0)
    assert [o.name for o in res.observations] == want and res.nfa < 1e-4
    free, want = run(4, 16.0)
    assert all(o.name is None and o.reason == NOT_ENOUGH for o in free.observations)
    hinted, _ = run(4, 16.0, hint)
    assert [o.name for o in hinted.observations] == want
    assert hinted.hypotheses < free.hypotheses / 10 and hinted.nfa < 1e-4 < free.nfa


def test_oblique_frame_named_through_a_homography():
    rng = np.random.default_rng(3)
    names, xy = survey(n=16, seed=3)
    pix = camera(xy, 45.0, -50.0, 20.0, (E0 + 35, N0 - 5))
    dets, truth = frame(names, xy, pix, rng, missing=1, false=1)
    assert sum(t is not None for t in truth) >= 6
    res = name_points(dets, names, xy, SIZE)
    right, wrong, unnamed = check(res, truth)
    assert wrong == 0
    assert right == sum(t is not None for t in truth)
    assert res.fit == "homography"
    assert res.rms_px < 5.0


def test_regular_grid_is_ambiguous_never_a_shifted_name():
    names = [f"G{i}{j}" for i in range(6) for j in range(6)]
    xy = [(E0 + 10.0 * i, N0 + 10.0 * j) for i in range(6) for j in range(6)]
    rng = np.random.default_rng(4)
    pix = similarity(xy, 0.01, 0.0, (E0 + 25, N0 + 25))  # 40 x 30 m: an interior 4 x 3 patch of the grid
    dets, truth = frame(names, xy, pix, rng)
    assert len(dets) >= 8
    res = name_points(dets, names, xy, SIZE)
    assert all(o.name is None for o in res.observations)
    assert all(o.reason == AMBIGUOUS for o in res.observations)
    for o, t in zip(res.observations, truth):
        assert t in o.candidates and len(o.candidates) >= 2


def test_grid_with_a_heading_hint_is_still_ambiguous_but_a_coded_anchor_fixes_it():
    names = [f"G{i}{j}" for i in range(6) for j in range(6)]
    xy = [(E0 + 10.0 * i, N0 + 10.0 * j) for i in range(6) for j in range(6)]
    rng = np.random.default_rng(5)
    pix = similarity(xy, 0.01, 10.0, (E0 + 25, N0 + 25))
    dets, truth = frame(names, xy, pix, rng)
    hint = NamingHints(gsd_m=0.01, heading_deg=10.0, heading_tolerance_deg=10.0)
    res = name_points(dets, names, xy, SIZE, hints=hint)
    assert all(o.name is None and o.reason == AMBIGUOUS for o in res.observations)
    ids = [None] * len(dets)
    ids[0], ids[-1] = truth[0], truth[-1]  # two coded targets read their IDs
    res = name_points(dets, names, xy, SIZE, ids=ids, hints=hint)
    right, wrong, unnamed = check(res, truth)
    assert wrong == 0 and right == len(truth)
    assert res.observations[0].coded and res.observations[0].name == truth[0]


def test_coded_target_keeps_its_id_even_when_not_surveyed():
    names, xy = survey()
    rng = np.random.default_rng(6)
    dets, truth = frame(names, xy, similarity(xy, 0.012, 0.0, (E0 + 35, N0 + 25)), rng)
    ids = [None] * len(dets)
    ids[1] = "X99"
    res = name_points(dets, names, xy, SIZE, ids=ids)
    assert res.observations[1].name == "X99" and res.observations[1].coded and res.observations[1].reason is None
    assert all(o.name == t for k, (o, t) in enumerate(zip(res.observations, truth)) if k != 1)


def test_a_second_detection_near_a_named_point_contests_it():
    """A look-alike 60 px from a target (beyond the 40 px tolerance, within twice it): the fit cannot
    say which of the two is the GCP, so both go to review as ambiguous_match; the others keep names."""
    rng = np.random.default_rng(11)
    names, xy = survey()
    dets, truth = frame(names, xy, similarity(xy, 0.012, 60.0, (E0 + 35, N0 + 25)), rng)
    assert len(dets) >= 5
    dets.append((dets[0][0] + 60.0, dets[0][1]))
    truth.append(None)
    res = name_points(dets, names, xy, SIZE)
    first, extra = res.observations[0], res.observations[-1]
    assert first.name is None and first.reason == AMBIGUOUS and first.candidates == (truth[0],)
    assert extra.name is None and extra.reason == AMBIGUOUS and extra.candidates == (truth[0],)
    assert [o.name for o in res.observations[1:-1]] == truth[1:-1]


def test_too_few_or_collinear_detections_are_not_enough_geometry():
    names, xy = survey()
    pix = similarity(xy, 0.012, 0.0, (E0 + 35, N0 + 25))
    two = pix[:2]
    res = name_points(two, names, xy, SIZE)
    assert res.reason == NOT_ENOUGH and all(o.reason == NOT_ENOUGH and o.name is None for o in res.observations)
    line = [(500.0 + 700 * k, 1000.0 + 300 * k) for k in range(4)]
    res = name_points(line, names, xy, SIZE)
    assert all(o.reason == NOT_ENOUGH and o.name is None for o in res.observations)


def test_wrong_scale_hint_names_nothing_rather_than_something_wrong():
    rng = np.random.default_rng(7)
    names, xy = survey()
    dets, truth = frame(names, xy, similarity(xy, 0.012, 0.0, (E0 + 35, N0 + 25)), rng)
    ok = name_points(dets, names, xy, SIZE, hints=NamingHints(gsd_m=0.013, gsd_tolerance=0.15))
    assert check(ok, truth)[:2] == (len(truth), 0)
    free = name_points(dets, names, xy, SIZE)
    assert ok.hypotheses < free.hypotheses / 3
    bad = name_points(dets, names, xy, SIZE, hints=NamingHints(gsd_m=0.05, gsd_tolerance=0.3))
    assert check(bad, truth)[1] == 0 and check(bad, truth)[0] == 0


def test_input_order_does_not_change_the_names():
    rng = np.random.default_rng(8)
    names, xy = survey()
    dets, truth = frame(names, xy, similarity(xy, 0.012, 120.0, (E0 + 35, N0 + 25)), rng, false=1)
    res = name_points(dets, names, xy, SIZE)
    perm = np.random.default_rng(9).permutation(len(dets))
    sperm = np.random.default_rng(10).permutation(len(names))
    res2 = name_points([dets[k] for k in perm], [names[k] for k in sperm], [xy[k] for k in sperm], SIZE)
    for j, k in enumerate(perm):
        a, b = res.observations[k], res2.observations[j]
        assert (a.name, a.reason, a.candidates) == (b.name, b.reason, b.candidates)
        assert a.residual_px == pytest.approx(b.residual_px) if a.residual_px is not None else b.residual_px is None
    assert res.fit == res2.fit and res.explained == res2.explained


def test_no_wrong_name_over_random_scenes():
    """Random surveys, headings, scales, tilts, noise, missing and false detections: never a wrong name;
    nadir frames with 4 or more targets named (at least 90 % of their detections)."""
    right = total = 0
    for seed in range(24):
        rng = np.random.default_rng(100 + seed)
        names, xy = survey(n=int(rng.integers(6, 20)), seed=200 + seed)
        centre = (E0 + float(rng.uniform(15, 55)), N0 + float(rng.uniform(10, 40)))
        if seed % 3 == 2:
            pix = camera(xy, float(rng.uniform(35, 60)), float(rng.uniform(-70, -45)), float(rng.uniform(0, 360)), centre)
        else:
            pix = similarity(xy, float(rng.uniform(0.008, 0.02)), float(rng.uniform(0, 360)), centre)
        dets, truth = frame(names, xy, pix, rng, noise=2.0, false=int(rng.integers(0, 3)))
        n_true = sum(t is not None for t in truth)
        res = name_points(dets, names, xy, SIZE)
        r, w, _ = check(res, truth)
        assert w == 0, (seed, [(o.name, t) for o, t in zip(res.observations, truth)])
        if n_true >= 4 and seed % 3 != 2:  # oblique frames of 4-6 targets are mostly chance-level: no recall asked
            right += r
            total += n_true
    assert total > 40 and right >= 0.9 * total, (right, total)


def test_gsd_from_camera():
    assert gsd_from_camera(100.0, 8.8, 2.4) == pytest.approx(100.0 * 2.4e-6 / 8.8e-3)
    with pytest.raises(ValueError):
        gsd_from_camera(0.0, 8.8, 2.4)


def test_keypoint_convention():
    assert keypoint_to_engine((0.0, 0.0), 1.0) == (0.5, 0.5)
    assert keypoint_to_engine((9.5, 4.5), 4.0) == (40.0, 20.0)


# ------------------------------------------------------------------------------- across frames

CRS = "EPSG:32633"
CENTRE = (650000.0, 5000000.0)
W, H = 800, 600


@pytest.fixture(scope="module")
def rendered():
    """Three nadir frames: A (30 m up) sees five GCPs; B (20 m up, overlapping A) two, one of them not
    in A; C, 70 m away, no GCP but one unsurveyed target (a detection with nothing to connect to)."""
    scene = sf.make_scene(CRS, CENTRE, n_gcps=9, spacing_m=9.0, size_m=0.8, n_decoys=0, n_distractors=90,
                          extent_m=50.0, seed=21)
    poses = {
        "A": sf.TruePose(CENTRE[0] - 4.0, CENTRE[1] + 1.0, scene.ground_z + 30.0, 15.0, -90.0, 0.0, 900.0, W, H),
        "B": sf.TruePose(CENTRE[0] + 2.0, CENTRE[1] + 1.0, scene.ground_z + 20.0, 25.0, -90.0, 0.0, 900.0, W, H),
        "C": sf.TruePose(CENTRE[0] + 70.0, CENTRE[1] - 10.0, scene.ground_z + 24.0, 190.0, -90.0, 0.0, 900.0, W, H),
    }
    out = {}
    for key, pose in poses.items():
        grey = np.clip(sf.render(scene, pose, supersample=1, target_supersample=4), 0, 255).astype(np.uint8)
        out[key] = (pose, grey, sf.truth(scene, pose, margin_m=0.2))
    return scene, out


def _block_frames(rendered, keys, noise=0.7, seed=0):
    scene, out = rendered
    rng = np.random.default_rng(seed)
    frames, truth = [], {}
    for key in keys:
        pose, grey, tr = out[key]
        names = sorted(tr)
        pix = [(tr[n][0] + rng.normal(0, noise), tr[n][1] + rng.normal(0, noise)) for n in names]
        if not names:
            pix, names = [(400.0, 300.0)], [None]
        frames.append(BlockFrame(key, pix, (W, H), grey))
        truth[key] = names
    return frames, truth


def _survey(scene):
    gcps = sorted(scene.gcps, key=lambda s: s.name)
    return [s.name for s in gcps], [(s.x, s.y) for s in gcps]


def test_rendered_block_layout(rendered):
    _, out = rendered
    assert len(out["A"][2]) >= 4 and 1 <= len(out["B"][2]) <= 2 and not out["C"][2]
    assert set(out["B"][2]) - set(out["A"][2]), "B must see a GCP that A does not"


def test_frame_with_few_targets_is_named_through_its_neighbour(rendered):
    scene, _ = rendered
    frames, truth = _block_frames(rendered, ["A", "B", "C"])
    names, xy = _survey(scene)
    res = name_block(frames, names, xy, params=BlockParams(max_side=W))
    assert [(ln.a, ln.b) for ln in res.links] == [("A", "B")]
    for key in ("A", "B"):
        got = [o.name for o in res.frames[key].observations]
        assert got == truth[key], (key, [(o.name, o.reason, o.candidates) for o in res.frames[key].observations])
        assert all(o.residual_px is not None and o.residual_px < 8.0 for o in res.frames[key].observations)
    assert res.how["B"] == res.how["A"] and res.how["C"] == "not connected"
    assert all(o.name is None and o.reason == NOT_CONNECTED for o in res.frames["C"].observations)


def test_block_naming_is_deterministic_and_order_free(rendered):
    scene, _ = rendered
    frames, _ = _block_frames(rendered, ["A", "B", "C"])
    names, xy = _survey(scene)
    a = name_block(frames, names, xy, params=BlockParams(max_side=W))
    b = name_block(frames[::-1], names[::-1], xy[::-1], params=BlockParams(max_side=W))
    for key in ("A", "B", "C"):
        assert [(o.name, o.reason) for o in a.frames[key].observations] == [(o.name, o.reason) for o in b.frames[key].observations]
    assert [(ln.a, ln.b, ln.inliers) for ln in a.links] == [(ln.a, ln.b, ln.inliers) for ln in b.links]


def test_neighbour_without_enough_targets_names_nothing(rendered):
    """B alone with C: no link, each too few targets; B with only its own one or two: not connected."""
    scene, _ = rendered
    frames, _ = _block_frames(rendered, ["B", "C"])
    names, xy = _survey(scene)
    res = name_block(frames, names, xy, params=BlockParams(max_side=W))
    assert not res.links
    for key in ("B", "C"):
        assert all(o.name is None and o.reason == NOT_CONNECTED for o in res.frames[key].observations)


def test_loose_survey_names_the_points_every_close_fit_agrees_on():
    """A handheld-GNSS survey (0.7 m per axis) of 10 points: fits about as good as the best swap a
    pair of close points at most. The points they agree on are named; none is named wrong; the
    chance test credits each match with its own residual (most are far below the largest)."""
    right = wrong = total = 0
    for seed in range(12):
        rng = np.random.default_rng(seed)
        names, xy = survey(10, seed, (40.0, 40.0))
        true = [(x + rng.normal(0, 0.7), y + rng.normal(0, 0.7)) for x, y in xy]
        centre = (E0 + 20.0, N0 + 20.0)
        pix = similarity(true, 0.005, float(rng.uniform(0, 360)), centre, (9000, 9000))
        res = name_points(pix, names, xy, (9000, 9000), hints=NamingHints(gsd_m=0.005, gsd_tolerance=0.3),
                          params=replace(NamingParams(), ground_tol_m=1.5))
        r, w, _ = check(res, names)
        right, wrong, total = right + r, wrong + w, total + len(names)
    assert wrong == 0
    assert right >= 0.9 * total, (right, total)


def test_product_tail():
    assert product_tail(0.3, 1) == pytest.approx(0.3)
    assert product_tail(0.3, 2) == pytest.approx(0.3 * (1 - math.log(0.3)))
    assert product_tail(1e-12, 3) < 1e-9 and product_tail(2.0, 3) == 1.0
    # one match far off, the others close: far fewer chance fits than if every match were that far off
    assert chance_fits(1000, 8, [0.3] + [0.01] * 7) < 1e-3 * chance_fits(1000, 8, [0.3] * 8)


def test_a_frame_s_measured_gsd_shrinks_its_hypotheses(rendered):
    """A's GSD (30 m up, focal 900 px: 33 mm/px), as the target's size in px would give it, prunes
    the hypotheses of A named alone; in a block rooted at A it is only a loose bound (a mosaic in an
    oblique root's px runs through many scales). The names stay right."""
    scene, _ = rendered
    frames, truth = _block_frames(rendered, ["A", "B"])
    names, xy = _survey(scene)
    free = name_block(frames[:1], names, xy, params=BlockParams(max_side=W))
    frames[0].gsd_m = 30.0 / 900.0
    hinted = name_block(frames[:1], names, xy, params=BlockParams(max_side=W))
    assert hinted.frames["A"].hypotheses < 0.7 * free.frames["A"].hypotheses
    assert [o.name for o in hinted.frames["A"].observations] == truth["A"]
    both = name_block(frames, names, xy, params=BlockParams(max_side=W))
    for key in ("A", "B"):
        assert [o.name for o in both.frames[key].observations] == truth[key]


def test_block_name_stands_when_the_frame_alone_is_ambiguous_among_it():
    """A frame alone with three targets often cannot choose between two fits; the block can. Its name
    stands when the frame's candidates include it, and is refused when they do not."""

    def naming(obs):
        return FrameNaming("similarity", np.eye(3).tolist(), (0.0, 0.0), 0.01, 0.0, 1, 1.0, 1.0, 0, None, 10, obs)

    frame = BlockFrame("A", [(10.0, 10.0), (50.0, 10.0)], (100, 100))
    block = naming([NamedObservation(0, (10.0, 10.0), name="P1"), NamedObservation(1, (50.0, 10.0), name="P2")])
    own = naming([NamedObservation(0, (10.0, 10.0), reason=AMBIGUOUS, candidates=("P1", "P7")),
                  NamedObservation(1, (50.0, 10.0), reason=AMBIGUOUS, candidates=("P3", "P7"))])
    where = {("A", 0): 0, ("A", 1): 1}
    got = combine_namings(frame, own, block, where, "A", np.eye(3), {})
    assert [(o.name, o.reason) for o in got.observations] == [("P1", None), (None, AMBIGUOUS)]
    assert got.observations[1].candidates == ("P2", "P3", "P7")


def test_candidate_pairs_find_an_overlap_beyond_the_window(rendered):
    """With no neighbour window, the cheap probe of the strongest features still finds that A and B
    overlap, and matches nothing in full with C (70 m away); with a window, neighbours always are."""
    frames, _ = _block_frames(rendered, ["A", "B", "C"])
    p = BlockParams(max_side=W, window=0)
    feats = {f.key: frame_features(f, p) for f in frames}
    assert candidate_pairs(["A", "B", "C"], feats, p) == [("A", "B")]
    assert candidate_pairs(["A", "B", "C"], feats, replace(p, window=1)) == [("A", "B"), ("B", "C")]
    res = name_block(frames, *_survey(rendered[0]), params=p)
    assert [(ln.a, ln.b) for ln in res.links] == [("A", "B")]


def test_a_frame_s_own_features_are_used_when_found_with_the_same_parameters(rendered):
    frames, _ = _block_frames(rendered, ["A"])
    p = BlockParams()
    own = frame_features(frames[0], p)
    brought = replace(frames[0], grey=None, features=own)
    assert frame_features(brought, p) is own
    other = replace(p, n_features=100)
    with pytest.raises(ValueError, match="other parameters"):
        frame_features(brought, other)
    again = frame_features(replace(frames[0], features=own), other)  # found again on its image
    assert again.key == (W, 100, p.probe_features) and len(again.pts) < len(own.pts)


def test_targets_merge_through_direct_links_not_the_chain_drift():
    """C's detection is B's target seen again: their direct link says so, even when the chain into
    the root has drifted 150 px there; two detections of one frame never merge."""

    frames = {"A": BlockFrame("A", [(100.0, 100.0)], (1000, 800)),
              "B": BlockFrame("B", [(300.0, 300.0), (310.0, 305.0)], (1000, 800)),
              "C": BlockFrame("C", [(200.0, 300.0)], (1000, 800))}
    shift = np.array([[1.0, 0, 100.0], [0, 1.0, 0], [0, 0, 1.0]])
    links = [Link("A", "B", 100, np.eye(3).tolist()), Link("B", "C", 100, np.linalg.inv(shift).tolist())]
    drifted = shift @ np.array([[1.0, 0, 150.0], [0, 1.0, 0], [0, 0, 1.0]])
    clusters, centres = merge_targets(frames, {"A": np.eye(3), "B": np.eye(3), "C": drifted}, links, 0.015)
    assert clusters == [[("A", 0)], [("B", 0), ("C", 0)], [("B", 1)]]
    assert np.allclose(centres[1], [(300 + 450) / 2, 300])


def _sim3(scale, deg, tx, ty):
    c, s = scale * math.cos(math.radians(deg)), scale * math.sin(math.radians(deg))
    return np.array([[c, -s, tx], [s, c, ty], [0.0, 0.0, 1.0]])


def test_links_closing_a_loop_share_out_the_chain_drift():
    """Eight frames on a ring, each linked to the next and the last to the first, every link a little
    off (0.5 % scale, 0.3 deg, 2 px): the spanning tree piles the errors up along the ring; adjusted
    over every link, the frames' centres land closer to the truth in the root's px (over 8 rings).
    Without the loop, the tree comes back unchanged."""
    keys = [f"F{k}" for k in range(8)]
    # frame n's centre on a ring of 300 px round the root's centre, turned 45 deg a frame
    true = {k: _sim3(1.0, 0.0, 500 + 300 * math.cos(math.radians(45 * n)) - 300, 400 + 300 * math.sin(math.radians(45 * n)))
            @ _sim3(1.0, 45.0 * n, 0, 0) @ _sim3(1.0, 0.0, -500, -400) for n, k in enumerate(keys)}
    sizes = {k: (1000, 800) for k in keys}

    def error(hs):
        return sum(float(np.hypot(*(map_points(hs[k], [[500, 400]])[0] - map_points(true[k], [[500, 400]])[0]))) for k in keys)

    tree_err = adjusted_err = 0.0
    for seed in range(8):
        rng = np.random.default_rng(seed)
        links = []
        for n, a in enumerate(keys):
            b = keys[(n + 1) % len(keys)]
            err = _sim3(1 + rng.normal(0, 0.005), rng.normal(0, 0.3), rng.normal(0, 2), rng.normal(0, 2))
            h = err @ np.linalg.inv(true[b]) @ true[a]
            links.append(Link(*sorted((a, b)), 200, (h if a < b else np.linalg.inv(h)).tolist()))
        tree = tree_to_root("F0", keys, links)
        tree_err += error(tree)
        adjusted_err += error(adjust_to_root("F0", tree, links, sizes))
        chain = [ln for ln in links if {ln.a, ln.b} != {"F0", "F7"}]
        alone = tree_to_root("F0", keys, chain)
        assert all(np.allclose(adjust_to_root("F0", alone, chain, sizes)[k], alone[k]) for k in keys)
    assert adjusted_err < 0.9 * tree_err, (tree_err, adjusted_err)


def test_frames_reaching_the_root_through_a_corner_are_not_shrunk_to_a_point():
    """Three frames linked in a loop, and to the root only through a corner too small for the
    adjustment's grid: with nothing tying them to the root, every link is met by mapping them all to
    one point (the 12 MPix renders' mosaic named nothing so). Each frame's own place is held weakly:
    they stay where the tree put them, and the link to the root is kept exactly."""
    def shift(dx, dy):
        return np.array([[1.0, 0.0, dx], [0.0, 1.0, dy], [0.0, 0.0, 1.0]])

    true = {"F0": shift(0, 0), "F1": shift(800, 600), "F2": shift(1100, 600), "F3": shift(950, 850)}
    sizes = {k: (1000, 800) for k in true}
    off = {("F2", "F3"): _sim3(1.01, 0.5, 3.0, -2.0)}  # the loop does not quite close
    links = [Link(a, b, 200, (off.get((a, b), np.eye(3)) @ np.linalg.inv(true[b]) @ true[a]).tolist())
             for a, b in (("F0", "F1"), ("F1", "F2"), ("F1", "F3"), ("F2", "F3"))]
    tree = tree_to_root("F0", list(true), links)
    adjusted = adjust_to_root("F0", tree, links, sizes)
    outline = [[0, 0], [1000, 0], [1000, 800], [0, 800]]
    for k in ("F1", "F2", "F3"):
        assert np.abs(map_points(adjusted[k], outline) - map_points(true[k], outline)).max() < 15.0, k


def test_a_hit_at_the_frame_edge_does_not_count_for_the_root():
    """The root is the frame with the most detections not at its edge: a hit on a target the edge cuts
    (the rendered loose block 4, wired: it made a more tilted frame the root, and its mosaic named nothing)."""
    from gcp_detect.gcp_plugin.naming_block import EDGE_FRAC, whole_count

    margin = EDGE_FRAC * math.hypot(1200, 900)
    inside = BlockFrame("A", [(400.0, 300.0), (800.0, 600.0), (600.0, 450.0), (300.0, 700.0)], (1200, 900))
    edge = BlockFrame("B", [(400.0, 300.0), (800.0, 600.0), (600.0, 450.0), (margin - 1.0, 400.0)], (1200, 900))
    assert (whole_count(inside), whole_count(edge)) == (4, 3)
    assert whole_count(BlockFrame("C", [(1200.0 - margin + 1.0, 450.0), (600.0, 900.0 - margin + 1.0)], (1200, 900))) == 0


def test_tilted_frames_of_four_to_six_targets_are_named():
    """Frames tilted 15-30 deg from nadir (focal 900 px on 1200 x 900) seeing 4-6 of 9 points: a
    similarity misses the far points of such a view; the refinement gathers them within a slack and
    moves on to an affine map or a homography, so about half are named (a quarter before), none wrong."""
    tot = right = wrong = frames = 0
    size = (1200, 900)
    for seed in range(30):
        rng = np.random.default_rng(seed)
        names, xy = survey(n=9, seed=seed, extent=(30.0, 24.0))
        centre = (E0 + rng.uniform(5, 25), N0 + rng.uniform(5, 19))
        pix = camera(xy, 20.0, -90 + rng.uniform(15, 30), rng.uniform(0, 360), centre, focal=900.0, size=size)
        dets, truth = frame(names, xy, pix, rng, noise=1.0, size=size)
        if not 4 <= len(dets) <= 6:
            continue
        res = name_points(dets, names, xy, size, hints=NamingHints(gsd_m=20.0 / 900))
        r, w, _ = check(res, truth)
        frames, right, wrong, tot = frames + 1, right + r, wrong + w, tot + len(truth)
    assert frames >= 10 and wrong == 0
    assert right >= 0.45 * tot, (right, tot)


def test_targets_of_frames_without_a_direct_link_meet_in_the_root():
    """B and C both link to A only: their detections of one target meet where they land in A's px."""
    frames = {"A": BlockFrame("A", [(100.0, 100.0)], (1000, 800)),
              "B": BlockFrame("B", [(600.0, 300.0)], (1000, 800)),
              "C": BlockFrame("C", [(400.0, 305.0)], (1000, 800))}
    to_b, to_c = _sim3(1.0, 0.0, 100.0, 0.0), _sim3(1.0, 0.0, -100.0, -5.0)
    links = [Link("A", "B", 100, to_b.tolist()), Link("A", "C", 100, to_c.tolist())]
    to_root = {"A": np.eye(3), "B": np.linalg.inv(to_b), "C": np.linalg.inv(to_c)}
    clusters, _ = merge_targets(frames, to_root, links, 0.015, "A")
    assert clusters == [[("A", 0)], [("B", 0), ("C", 0)]]
    assert len(merge_targets(frames, to_root, links, 0.015)[0]) == 3  # no root: links only


def test_a_rough_geotag_prunes_the_hypotheses_a_wrong_one_names_nothing_wrong():
    """The ground the image centre sees, known to 20 m (GPS tags without a heading): fewer hypotheses,
    the same names; a geotag 200 m off leaves no true fit to try and names nothing wrong."""
    rng = np.random.default_rng(7)
    names, xy = survey()
    centre = (E0 + 35, N0 + 25)
    dets, truth = frame(names, xy, similarity(xy, 0.012, 40.0, centre), rng)
    free = name_points(dets, names, xy, SIZE)
    near = name_points(dets, names, xy, SIZE, hints=NamingHints(position=(centre[0] + 12.0, centre[1] - 9.0),
                                                                position_tolerance_m=20.0))
    assert check(near, truth)[:2] == (len(truth), 0)
    assert near.hypotheses < free.hypotheses / 2
    far = name_points(dets, names, xy, SIZE, hints=NamingHints(position=(centre[0] + 200.0, centre[1]),
                                                               position_tolerance_m=20.0))
    assert check(far, truth)[1] == 0 and check(far, truth)[0] == 0
