"""Gimbal roll, read as OpenDroneMap reads it: a nadir camera with GimbalRollDegree looks sideways.

A frame is rendered from a camera 40 m above the ground, pitch -90, roll +8 deg, image top on grid
north. By hand: the optical axis meets the ground 40 x tan(8 deg) = 5.6 m west of the camera (the
right side of the image is down), so a target placed there is at the centre of the image; were the
roll a turn about the optical axis, the centre would see the point under the camera. The engine,
given the frame's tags and a tight pose uncertainty, must find the target there.
"""

import math

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.camera import PoseUncertainty
from gcp_detect.gcp_plugin.frames import FramesParams, run_frames
from gcp_detect.gcp_plugin.records import VALIDATED
from gcp_detect.gcp_plugin.survey import read_survey
from gcp_detect.gcp_plugin.targets import resolve_templates

CRS = "EPSG:32633"
X, Y, GROUND, HEIGHT, ROLL = 650000.0, 5000000.0, 100.0, 40.0, 8.0


@pytest.fixture(scope="module")
def rolled(tmp_path_factory):
    d = tmp_path_factory.mktemp("roll")
    west = HEIGHT * math.tan(math.radians(ROLL))
    centre = (X - west, Y)  # what the optical axis sees
    gcps = (("G1", *centre), ("G2", centre[0] + 7.0, centre[1] + 5.0), ("G3", centre[0] - 6.0, centre[1] - 4.5))
    shapes = tuple(sf.GroundShape("checker", x, y, 0.6, 20.0 * k, name) for k, (name, x, y) in enumerate(gcps))
    scene = sf.Scene(CRS, GROUND, shapes, seed=5)
    true_yaw = -(sf.grid_yaw(CRS, X, Y, 0.0))  # the top of the image on grid north
    pose = sf.TruePose(X, Y, GROUND + HEIGHT, true_yaw, -90.0, ROLL, 1000.0, 1000, 700)
    frame = sf.write_frame(str(d / "DJI_0001.JPG"), scene, pose)
    sf.write_survey(str(d / "gcps.csv"), scene)
    return d, frame


def test_the_rendered_frame_sees_the_ground_beside_nadir(rolled):
    _, frame = rolled
    assert frame.truth["G1"] == pytest.approx((500.0, 350.0), abs=0.01)  # the renderer agrees with the hand geometry


def test_the_engine_finds_the_target_where_the_rolled_camera_looks(rolled):
    d, frame = rolled
    survey = read_survey(str(d / "gcps.csv"), CRS, "orthometric")
    tight = PoseUncertainty(horizontal_m=0.5, vertical_m=0.5, yaw_deg=0.5, tilt_deg=0.5)
    result = run_frames([frame.path], resolve_templates([], "checkerboard", "0.6m"), survey,
                        FramesParams(uncertainty=tight))
    (pred,) = [p for p in result.frames[0]["predicted"] if p["gcp_name"] == "G1"]
    assert np.hypot(*(np.array(pred["predicted"]) - (500.0, 350.0))) < 1.0  # the pose's prediction, from the tags
    (obs,) = [o for o in result.observations if o.gcp_name == "G1"]
    assert obs.status == VALIDATED and np.hypot(obs.pixel[0] - 500.0, obs.pixel[1] - 350.0) < 0.5
    assert {o.gcp_name for o in result.exported} == {"G1", "G2", "G3"}
