"""Naming by geometry against what a camera can see: a homography must be a pinhole camera's
(naming_geometry.camera_residual), and a far point of a nearly nadir frame is not an outlier for the
perspective a model of three or four others leaves out. Frames are drawn at random
(synthetic_naming.few_targets_frame: 3-5 of the targets a tilted camera sees, a false detection in
half of them); the truth is each detection's GCP."""

import math

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.naming import OUTLIER, NamingHints, NamingParams, name_points
from gcp_detect.gcp_plugin.naming_geometry import as_xy, camera_residual
from gcp_detect.gcp_plugin.opencv import cv2
from gcp_detect.gcp_plugin.synthetic_naming import SIZE, few_targets_frame


def named(seed: int, params: NamingParams):
    """(right, wrong, true targets called frame_fit_outlier, the naming); None without a frame."""
    f = few_targets_frame(seed)
    if f is None:
        return None
    res = name_points(f.pixels, f.names, f.ground, f.size, hints=NamingHints(gsd_m=f.gsd_m), params=params)
    pairs = [(o.name, t) for o, t in zip(res.observations, f.truth) if o.name]
    right = sum(a == b for a, b in pairs)
    outliers = sum(o.reason == OUTLIER and t is not None for o, t in zip(res.observations, f.truth))
    return right, len(pairs) - right, outliers, res


def ground_to_pixel(pose, yaw, ground_xy):
    """The homography a camera gives, fitted exactly to many projected ground points."""
    uv = sf.project(pose, yaw, np.array([[x, y, 0.0] for x, y in ground_xy]))
    g = np.array([complex(x, -y) for x, y in ground_xy])  # naming's ground frame: (E, -N)
    h, _ = cv2.findHomography(as_xy(g), np.asarray(uv, dtype=np.float64), 0)
    return h


@pytest.mark.parametrize("tilt, yaw", [(0.5, 0.0), (12.0, 40.0), (35.0, 200.0), (55.0, 310.0)])
def test_a_cameras_homography_is_a_camera_at_any_tilt_and_ground_frame(tilt, yaw):
    rng = np.random.default_rng(3)
    ground = [(float(x), float(y)) for x, y in rng.uniform(-10, 10, (12, 2))]
    pose = sf.TruePose(1.0, -2.0, 25.0, yaw, -90.0 + tilt, 2.0, 1000.0, SIZE[0], SIZE[1])
    h = ground_to_pixel(pose, yaw, ground)
    assert camera_residual(h, SIZE) < 0.01
    # the survey's own frame does not matter: ground rotated, scaled, moved
    a = 1.7 * np.exp(1j * 0.9)
    move = np.array([[a.real, -a.imag, 30.0], [a.imag, a.real, -12.0], [0.0, 0.0, 1.0]])
    assert camera_residual(h @ np.linalg.inv(move), SIZE) < 0.01


@pytest.mark.parametrize("tilt, warp", [(5.0, "skew"), (20.0, "skew"), (40.0, "skew"), (5.0, "stretch")])
def test_a_skewed_or_stretched_map_is_no_camera(tilt, warp):
    """Skew is no camera's at any tilt; a stretch is, near nadir (at a tilt, a stretch across the
    tilt is what foreshortening does, and another focal length absorbs it)."""
    pose = sf.TruePose(0.0, 0.0, 25.0, 30.0, -90.0 + tilt, 0.0, 1000.0, SIZE[0], SIZE[1])
    h = ground_to_pixel(pose, 30.0, [(x, y) for x in (-8, 0, 8) for y in (-8, 0, 8)])
    w = {"skew": [[1.0, 0.25, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
         "stretch": [[1.3, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]}[warp]
    centre = np.array([[1.0, 0.0, SIZE[0] / 2], [0.0, 1.0, SIZE[1] / 2], [0.0, 0.0, 1.0]])
    assert camera_residual(h, SIZE) < 0.01
    assert camera_residual(centre @ np.array(w) @ np.linalg.inv(centre) @ h, SIZE) > 0.1


@pytest.mark.parametrize("seed", [128, 351, 803])
def test_a_homography_bent_onto_a_false_detection_names_nothing_wrong(seed):
    """Four true targets and a false hit of a tilted frame: a homography of five points can be bent
    onto a wrong assignment of all five, which no camera gives."""
    _, wrong_before, _, _ = named(seed, NamingParams(max_camera_residual=math.inf))
    assert wrong_before >= 3  # what the fit does without the camera check
    right, wrong, _, _ = named(seed, NamingParams())
    assert wrong == 0


def test_random_frames_name_no_more_wrong_with_the_camera_check():
    right = wrong = right0 = wrong0 = 0
    for seed in range(800):
        got = named(seed, NamingParams())
        if got is None:
            continue
        r, w, _, _ = got
        r0, w0, _, _ = named(seed, NamingParams(max_camera_residual=math.inf))
        right, wrong, right0, wrong0 = right + r, wrong + w, right0 + r0, wrong0 + w0
    assert wrong0 >= 5  # without it: 7 wrong names among 342
    assert wrong == 0 and right >= right0


@pytest.mark.parametrize("seed", [1272, 1407, 2330])
def test_the_far_target_of_a_nearly_nadir_frame_is_no_outlier(seed):
    """Four targets, 2-3 deg of tilt: the similarity of three misses the fourth by more than four
    times their (tiny) RMS, from perspective alone; within twice the naming tolerance it is named."""
    right0, _, outliers0, _ = named(seed, NamingParams(loo_tol_share=0.0))
    assert outliers0 == 1
    right, wrong, outliers, _ = named(seed, NamingParams())
    assert (right, wrong, outliers) == (right0 + 1, 0, 0)
