"""Raw frames with poses and a hand-cut template: a user's template is as good as the built-in target.

A small posed block is rendered (six frames, nadir and pitch -80, GNSS errors of 3 m, six GCPs,
a decoy and distractors). A template is cut from one rendered frame as a user would cut it: a square
around a true target with the ground around it (so its margin holds that spot's texture, unlike the
built-in target, which is the pattern alone), a few pixels off-centre, saved as a PNG and read by the
engine's template reader. Its size is given as the target's side on the ground (0.6 m), as the
README documents for TARGET_SIZE. ``run_frames`` runs once with it and once with the built-in
checkerboard; every observation the built-in run validates must be validated by the hand-cut run too,
under the same GCP name, within 0.5 px of the built-in centre and of the truth.
"""

import math

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.frames import FramesParams, run_frames
from gcp_detect.gcp_plugin.survey import read_survey
from gcp_detect.gcp_plugin.targets import load_templates, resolve_templates

CRS = "EPSG:32633"
CENTRE = (650000.0, 5000000.0)
TARGET_M = 0.6
CUT_SIDE = 1.7  # the cut's side in target sides: a margin of 0.35 target sides of ground all round
CUT_OFFSET = (2, -1)  # px: the cut's centre is this far from the target's centre (a hand cut is not exact)
TOL_PX = 0.5


def cut_template(frame: sf.Frame, scene: sf.Scene, path: str, side_factor: float = CUT_SIDE,
                 offset=CUT_OFFSET) -> dict:
    """Cut a square PNG from ``frame`` around the GCP nearest its centre, ``offset`` px off; returns
    what was cut (GCP name, side in px and on the ground, target side in px)."""
    import cv2

    w, h = frame.pose.width, frame.pose.height
    name, (u, v) = min(frame.truth.items(), key=lambda kv: math.hypot(kv[1][0] - w / 2.0, kv[1][1] - h / 2.0))
    g = next(s for s in scene.gcps if s.name == name)
    yaw = sf.grid_yaw(scene.crs, frame.pose.x, frame.pose.y, frame.pose.yaw_deg)
    pts = sf.project(frame.pose, yaw, np.array([[g.x, g.y, scene.ground_z], [g.x + 1.0, g.y, scene.ground_z],
                                                [g.x, g.y + 1.0, scene.ground_z]]))
    px_per_m = 0.5 * (math.hypot(*(pts[1] - pts[0])) + math.hypot(*(pts[2] - pts[0])))
    side = int(round(side_factor * g.size_m * px_per_m))
    x0, y0 = int(round(u + offset[0] - side / 2.0)), int(round(v + offset[1] - side / 2.0))
    img = cv2.imread(frame.path, cv2.IMREAD_COLOR)
    crop = img[y0:y0 + side, x0:x0 + side]
    assert crop.shape[:2] == (side, side), "the cut leaves the frame"
    assert cv2.imwrite(path, crop)
    return {"gcp": name, "side_px": side, "side_m": side / px_per_m, "target_px": g.size_m * px_per_m,
            "offset_px": (x0 + side / 2.0 - u, y0 + side / 2.0 - v)}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    d = tmp_path_factory.mktemp("handcut")
    scene = sf.make_scene(CRS, CENTRE, n_gcps=6, spacing_m=11.0, size_m=TARGET_M, n_decoys=1, n_distractors=14,
                          extent_m=40.0, seed=11)
    poses = sf.flight(scene, CENTRE, 40.0, 1400.0, 1000, 700, rows=2, cols=3, step_m=(8.0, 8.0),
                      pitches=(-90.0, -80.0), seed=11)
    frames = [sf.write_frame(str(d / f"DJI_{k:04d}.JPG"), scene, p, e)
              for k, (p, e) in enumerate(zip(poses, sf.random_pose_errors(len(poses), 11)))]
    sf.write_survey(str(d / "gcps.csv"), scene)
    cut = cut_template(frames[0], scene, str(d.parent / "handcut.png"))  # outside the frames folder
    survey = read_survey(str(d / "gcps.csv"), CRS, "orthometric")
    params = dict(max_workers=2, target_size_m=TARGET_M)
    builtin = run_frames([str(d)], resolve_templates([], "checkerboard", f"{TARGET_M}m"), survey,
                         FramesParams(**params))
    handcut = run_frames([str(d)], load_templates([str(d.parent / "handcut.png")]), survey, FramesParams(**params))
    return scene, frames, cut, builtin, handcut


def _truth_px(scene, frames, path, name):
    """Where GCP ``name`` truly is in frame ``path`` (also near the border, where Frame.truth leaves it out)."""
    f = next(fr for fr in frames if fr.path == path)
    g = next(s for s in scene.gcps if s.name == name)
    yaw = sf.grid_yaw(scene.crs, f.pose.x, f.pose.y, f.pose.yaw_deg)
    return sf.project(f.pose, yaw, np.array([[g.x, g.y, scene.ground_z]]))[0]


def _describe(result) -> str:
    return "\n".join(f"  {o.file.rsplit('/', 1)[-1]} {o.gcp_name}: {o.status} {o.reasons}, score {o.score:.3f}"
                     for o in result.observations)


def test_the_cut_is_a_hand_cut(runs):
    _, _, cut, builtin, _ = runs
    assert cut["side_px"] > cut["target_px"] + 8  # ground all round
    assert 1.5 < math.hypot(*cut["offset_px"]) < 4.0  # a few px off-centre
    assert len(builtin.exported) >= 15  # the block sees the GCPs several times each


def test_handcut_finds_every_builtin_observation(runs):
    _, _, cut, builtin, handcut = runs
    want = {(o.file, o.gcp_name) for o in builtin.exported}
    got = {(o.file, o.gcp_name) for o in handcut.exported}
    if want - got:
        pytest.fail(f"the hand-cut template ({cut['side_px']} px around {cut['gcp']}) validates "
                    f"{len(want & got)} of the {len(want)} observations the built-in target validates; "
                    f"its observations:\n{_describe(handcut)}")


def test_handcut_centres_match_builtin_and_truth(runs):
    scene, frames, _, builtin, handcut = runs
    ref = {(o.file, o.gcp_name): o.pixel for o in builtin.exported}
    off = []
    for o in handcut.exported:
        true = _truth_px(scene, frames, o.file, o.gcp_name)
        d_true = math.hypot(o.pixel[0] - true[0], o.pixel[1] - true[1])
        d_ref = math.hypot(o.pixel[0] - ref[(o.file, o.gcp_name)][0], o.pixel[1] - ref[(o.file, o.gcp_name)][1]) \
            if (o.file, o.gcp_name) in ref else 0.0
        if d_true > TOL_PX or d_ref > TOL_PX:
            off.append(f"{o.file.rsplit('/', 1)[-1]} {o.gcp_name}: {d_true:.2f} px from the truth, "
                       f"{d_ref:.2f} px from the built-in centre")
    assert handcut.exported, "the hand-cut run validates no observation"
    if off:
        pytest.fail("hand-cut centres off:\n" + "\n".join(off))
