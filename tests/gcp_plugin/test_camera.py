"""Camera poses of raw frames: the DJI rotation convention, focal lengths, reading EXIF/XMP, windows."""

import math

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.camera import (
    PoseUncertainty,
    camera_rotation,
    make_camera,
    perturbation_shifts,
    place_pose,
    relative_radii,
    window_radii,
)
from gcp_detect.gcp_plugin.errors import InputError
from gcp_detect.gcp_plugin.frame_tags import DIAGONAL_35MM, parse_xmp, read_pose, read_position
from gcp_detect.gcp_plugin.projdata import ensure_proj_data

E, N, U = np.eye(3)


def _axes(yaw, pitch, roll=0.0):
    r = camera_rotation(yaw, pitch, roll)
    return r[0], r[1], r[2]  # camera x (right), y (down), z (forward) in world east-north-up


def test_nadir_yaw_0_top_faces_north():
    right, down, forward = _axes(0.0, -90.0)
    assert forward == pytest.approx(-U, abs=1e-12)
    assert right == pytest.approx(E, abs=1e-12)
    assert down == pytest.approx(-N, abs=1e-12)  # image rows run south: the top faces north


def test_nadir_yaw_90_top_faces_east():
    right, down, forward = _axes(90.0, -90.0)
    assert forward == pytest.approx(-U, abs=1e-12)
    assert down == pytest.approx(-E, abs=1e-12)
    assert right == pytest.approx(-N, abs=1e-12)


def test_oblique_pitch_minus_80_looks_ahead_towards_yaw():
    for yaw, heading in ((0.0, N), (90.0, E)):
        _, down, forward = _axes(yaw, -80.0)
        assert forward == pytest.approx(math.cos(math.radians(80)) * heading - math.sin(math.radians(80)) * U, abs=1e-12)
        assert float(forward @ heading) > 0  # 10 deg ahead of nadir
    # The top of the image sees farther: a ground point ahead projects above the centre.
    cam = make_camera(0.0, 0.0, 100.0, 0.0, -80.0, 0.0, 1000.0, 1000, 800)
    uv, _ = cam.project(np.array([[0.0, 30.0, 0.0], [0.0, 0.0, 0.0]]))
    assert uv[0, 1] < uv[1, 1] and uv[1, 1] > 400.0  # nadir point below the centre, ahead of it above


def test_horizon_and_roll():
    right, down, forward = _axes(0.0, 0.0)
    assert forward == pytest.approx(N, abs=1e-12) and down == pytest.approx(-U, abs=1e-12)
    # Roll turns about the image's top axis (here up): roll right 90 turns the view to the left (west).
    right, down, forward = _axes(0.0, 0.0, 90.0)
    assert right == pytest.approx(N, abs=1e-12) and forward == pytest.approx(-E, abs=1e-12)
    assert down == pytest.approx(-U, abs=1e-12)
    for angles in ((12.0, -70.0, 5.0), (-140.0, -90.0, -3.0)):
        r = camera_rotation(*angles)
        assert r @ r.T == pytest.approx(np.eye(3), abs=1e-12) and np.linalg.det(r) == pytest.approx(1.0)


def test_rotation_agrees_with_the_renderers_look_vectors():
    """Two derivations (matrices here, look vectors in synthetic_frames) give the same axes."""
    for angles in ((0.0, -90.0, 0.0), (33.0, -80.0, 2.0), (250.0, -65.0, -4.0)):
        right, down, forward = sf.look_vectors(*angles)
        r = camera_rotation(*angles)
        assert r[0] == pytest.approx(right, abs=1e-12)
        assert r[1] == pytest.approx(down, abs=1e-12)
        assert r[2] == pytest.approx(forward, abs=1e-12)


def test_project_and_ground_are_inverse():
    cam = make_camera(100.0, 200.0, 80.0, 30.0, -75.0, 2.0, 1500.0, 1200, 800)
    uv = np.array([[0.0, 0.0], [600.0, 400.0], [1199.5, 799.5], [10.25, 700.75]])
    g = cam.ground(uv, 5.0)
    back, depth = cam.project(g)
    assert back == pytest.approx(uv, abs=1e-9) and (depth > 0).all()
    assert g[:, 2] == pytest.approx(5.0)
    centre, _ = cam.project(cam.ground(np.array([[600.0, 400.0]]), 5.0))
    assert centre[0] == pytest.approx([600.0, 400.0])  # principal point at w/2, h/2


def _frame(tmp_path, name="f.jpg", tags=sf.TagOptions(), pose=None, **kw):
    scene = sf.make_scene(n_gcps=1, n_decoys=0, n_distractors=0, seed=2)
    pose = pose or sf.TruePose(650000.0, 5000000.0, 260.0, 30.0, -85.0, 1.5, 900.0, 240, 160)
    return scene, pose, sf.write_frame(str(tmp_path / name), scene, pose, tags=tags, **kw)


def test_read_pose_jpeg_exif_and_xmp(tmp_path):
    scene, pose, fr = _frame(tmp_path, tags=sf.TagOptions(orientation=6))
    p = read_pose(fr.path)
    assert (p.width, p.height, p.orientation) == (240, 160, 6)  # the stored grid; orientation only reported
    assert p.attitude_source == "xmp_gimbal" and not p.nadir_assumed
    assert (p.yaw_deg, p.pitch_deg, p.roll_deg) == pytest.approx((30.0, -85.0, 1.5), abs=1e-5)
    assert p.focal_source == "focal_plane_resolution" and p.focal_px == pytest.approx(900.0, rel=1e-6)
    assert p.relative_altitude == pytest.approx(50.0, abs=1e-5)
    assert p.absolute_altitude == pytest.approx(260.0, abs=1e-5) and p.gps_altitude == pytest.approx(260.0, abs=1e-3)
    from pyproj import Transformer

    lon, lat = Transformer.from_crs(scene.crs, "EPSG:4326", always_xy=True).transform(pose.x, pose.y)
    assert (p.lon, p.lat) == pytest.approx((lon, lat), abs=1e-8)


def test_read_pose_xmp_as_elements_and_tiff(tmp_path):
    _, _, fr = _frame(tmp_path, tags=sf.TagOptions(xmp_as_elements=True))
    assert read_pose(fr.path).yaw_deg == pytest.approx(30.0, abs=1e-5)
    _, _, fr = _frame(tmp_path, "f.tif")
    p = read_pose(fr.path)
    assert p.attitude_source == "xmp_gimbal" and p.pitch_deg == pytest.approx(-85.0, abs=1e-5)
    assert p.focal_px == pytest.approx(900.0, rel=1e-6)


def test_focal_from_35mm_equivalent_by_the_diagonal(tmp_path):
    _, pose, fr = _frame(tmp_path, tags=sf.TagOptions(focal_plane=False))
    p = read_pose(fr.path)
    f35 = round(900.0 * DIAGONAL_35MM / math.hypot(240, 160))
    assert p.focal_source == "35mm_equivalent"
    assert p.focal_px == pytest.approx(f35 * math.hypot(240, 160) / DIAGONAL_35MM)
    assert p.focal_px == pytest.approx(900.0, rel=0.02)  # a whole-millimetre value: within 2 %


def test_attitude_fallbacks(tmp_path):
    _, _, fr = _frame(tmp_path, tags=sf.TagOptions(gimbal=False))
    p = read_pose(fr.path)
    assert p.attitude_source == "xmp_flight_yaw_nadir" and p.pitch_deg == -90.0 and p.nadir_assumed
    unc = PoseUncertainty().for_pose(p)
    assert unc.yaw_deg == PoseUncertainty().fallback_yaw_deg and unc.tilt_deg == PoseUncertainty().fallback_tilt_deg
    _, _, fr = _frame(tmp_path, tags=sf.TagOptions(gimbal=False, flight_yaw=False, img_direction=True))
    p = read_pose(fr.path)
    assert p.attitude_source == "exif_img_direction_nadir" and p.yaw_deg == pytest.approx(30.0, abs=0.01)


@pytest.mark.parametrize("tags, message", [
    (sf.TagOptions(gps=False), "no GPS position"),
    (sf.TagOptions(focal_plane=False, focal_35mm=False), "no focal length"),
    (sf.TagOptions(gimbal=False, flight_yaw=False), "no camera heading"),
])
def test_missing_tags_name_the_file_and_the_problem(tmp_path, tags, message):
    _, _, fr = _frame(tmp_path, tags=tags)
    with pytest.raises(InputError, match=message) as info:
        read_pose(fr.path)
    assert fr.path in str(info.value)


def test_unreadable_frame(tmp_path):
    bad = tmp_path / "bad.jpg"
    bad.write_bytes(b"not an image")
    with pytest.raises(InputError, match="not a readable image"):
        read_pose(str(bad))
    with pytest.raises(InputError, match="not found"):
        read_pose(str(tmp_path / "none.jpg"))


def test_xmp_with_a_dtd_is_refused():
    with pytest.raises(ValueError, match="DTD"):
        parse_xmp(b'<!DOCTYPE x [<!ENTITY a "aaaa">]><x>&a;</x>')
    assert parse_xmp(sf.dji_xmp({"GimbalYawDegree": -12.5})) == {"GimbalYawDegree": -12.5}


def test_altitude_modes(tmp_path):
    ensure_proj_data()
    from pyproj import Transformer

    scene, _, fr = _frame(tmp_path, tags=sf.TagOptions(absolute_offset_m=-45.0, takeoff_z=205.0))
    p = read_pose(fr.path)
    tl = Transformer.from_crs("EPSG:4326", scene.crs, always_xy=True)
    auto = place_pose(p, tl, 210.0)
    assert auto.altitude_source == "relative" and auto.camera.centre[2] == pytest.approx(210.0 + 55.0, abs=1e-4)
    assert place_pose(p, tl, 210.0, takeoff_z=205.0).camera.centre[2] == pytest.approx(260.0, abs=1e-4)
    absolute = place_pose(p, tl, 210.0, "absolute")
    assert absolute.altitude_source == "absolute_xmp" and absolute.camera.centre[2] == pytest.approx(215.0, abs=1e-4)
    with pytest.raises(InputError, match="not above the ground"):
        place_pose(p, tl, 300.0, "absolute")


def test_window_radii_grow_with_the_uncertainties():
    cam_args = (0.0, 0.0, 80.0, 0.0, -90.0, 0.0, 3650.0, 5472, 3648)
    from gcp_detect.gcp_plugin.camera import PlacedPose

    placed = PlacedPose(make_camera(*cam_args), 0.0, -90.0, 0.0, "relative", 80.0)
    pts = np.array([[0.0, 0.0, 0.0], [50.0, 30.0, 0.0]])
    unc = PoseUncertainty(horizontal_m=5.0, vertical_m=0.0, yaw_deg=0.0, tilt_deg=0.0, focal_pct=0.0)
    r = window_radii(perturbation_shifts(placed, pts, unc))
    assert r == pytest.approx([5.0 / 80.0 * 3650.0] * 2, rel=1e-3)  # horizontal: the same everywhere (nadir)
    full = window_radii(perturbation_shifts(placed, pts, PoseUncertainty()))
    assert full[1] > full[0] > r[0]  # yaw and height errors grow away from the centre
    rel = relative_radii(perturbation_shifts(placed, pts, PoseUncertainty()), 0)
    assert rel[0] == pytest.approx(0.0, abs=1e-6) and 0 < rel[1] < full[1]


def test_uncertainty_check():
    with pytest.raises(InputError, match="horizontal_m"):
        PoseUncertainty(horizontal_m=-1.0).check()


def test_pose_posterior_predicts_the_other_points_from_a_few():
    """Points seen by a camera whose true pose differs from the written one by errors within the
    bounds: three observed points pin the errors down, the fit predicts the others to a pixel,
    and their spread shrinks from the prior window to a few pixels."""
    from gcp_detect.gcp_plugin.camera import PlacedPose, perturbed_camera, pose_posterior

    unc = PoseUncertainty()
    written = make_camera(0.0, 0.0, 80.0, 30.0, -85.0, 1.0, 3650.0, 5472, 3648)
    placed = PlacedPose(written, 30.0, -85.0, 1.0, "relative", 80.0)
    truth = perturbed_camera(placed, unc, [0.6, -0.5, 0.3, 0.2, -0.4, 0.3, 0.1])  # the real pose
    rng = np.random.default_rng(2)
    pts = np.column_stack([rng.uniform(-25, 25, 8), rng.uniform(-15, 15, 8), np.zeros(8)])
    uv_true, _ = truth.project(pts)
    prior = window_radii(perturbation_shifts(placed, pts, unc))
    post = pose_posterior(placed, unc, pts[:3], uv_true[:3], pts, sigma_px=0.5)
    err = np.hypot(*(post.predicted - uv_true).T)
    assert err.max() < 3.0 and np.abs(post.residual_px).max() < 1.0
    assert (post.spread_px < 0.2 * prior).all()
    none = pose_posterior(placed, unc, np.zeros((0, 3)), np.zeros((0, 2)), pts)
    assert none.spread_px == pytest.approx(np.sqrt((perturbation_shifts(placed, pts, unc) ** 2).sum(axis=(0, 2))),
                                           rel=0.05)
    assert (none.spread_px >= 0.99 * prior).all()


@pytest.mark.parametrize("lon, lat", [(16.0, 45.1), (13.5, 45.1), (14.8, 60.0), (16.0, -33.0)])
def test_meridian_convergence_sign_agrees_with_pyproj(lon, lat):
    """UTM 33 (central meridian 15 E). East of it in the northern hemisphere the meridians
    converge towards the pole, so grid north lies east of true north and true north west of grid
    north: a true heading of 0 is a grid azimuth below 0. The independent reference is PROJ's
    Proj.get_factors(...).meridian_convergence, the clockwise angle from true north to grid north
    (positive there); ours is the clockwise azimuth of true north from grid north: its negative."""
    ensure_proj_data()
    from gcp_detect.gcp_plugin.camera import grid_north_azimuth
    from pyproj import Proj, Transformer

    to_local = Transformer.from_crs("EPSG:4326", "EPSG:32633", always_xy=True)
    ours = grid_north_azimuth(to_local, lon, lat)
    reference = Proj("EPSG:32633").get_factors(lon, lat).meridian_convergence
    assert ours == pytest.approx(-reference, abs=1e-3)
    # By hand: the convergence of a transverse Mercator is about (lon - lon0) sin(lat).
    by_hand = (lon - 15.0) * math.sin(math.radians(lat))
    assert ours == pytest.approx(-by_hand, abs=0.02 * abs(by_hand) + 1e-3)
    if lat > 0 and lon > 15.0:
        assert ours < 0  # east of the central meridian, north: true north is west of grid north


def test_roll_tilts_a_nadir_camera_sideways():
    """A nadir camera with a roll looks to the side (positive: right side down, so it sees the ground
    to the left of nadir); the image is not turned about its centre: its top still faces the heading."""
    r = math.radians(8.0)
    right, down, forward = _axes(0.0, -90.0, 8.0)
    assert forward == pytest.approx(-math.sin(r) * E - math.cos(r) * U, abs=1e-12)
    assert right == pytest.approx(math.cos(r) * E - math.sin(r) * U, abs=1e-12)
    assert down == pytest.approx(-N, abs=1e-12)
    cam = make_camera(0.0, 0.0, 40.0, 0.0, -90.0, 8.0, 1000.0, 1000, 700)
    uv, _ = cam.project(np.array([[-40.0 * math.tan(r), 0.0, 0.0]]))
    assert uv[0] == pytest.approx([500.0, 350.0], abs=1e-9)


def _opendm_camera_to_ned(yaw_deg, pitch_deg, roll_deg):
    """OpenDroneMap's reading of DJI angles (opendm/photo.py, compute_opk), written out here: the
    Z-Y-X direction cosine matrix of (yaw, pitch + 90, roll) (Baeumker), times the swap from the
    photogrammetric camera (x right, y top of the image, z backwards) to a body whose x is the top
    of the image, y its right and z down. Columns: the camera's x, y, z in north-east-down."""
    y, p, r = (math.radians(v) for v in (yaw_deg, pitch_deg + 90.0, roll_deg))
    cy, sy, cp, sp, cr, sr = math.cos(y), math.sin(y), math.cos(p), math.sin(p), math.cos(r), math.sin(r)
    cnb = np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                    [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                    [-sp, cp * sr, cp * cr]])
    cbb = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    return cnb @ cbb


@pytest.mark.parametrize("angles", [(0.0, -90.0, 0.0), (0.0, -90.0, 6.0), (37.0, -90.0, -4.0), (120.0, -75.0, 3.0),
                                    (-60.0, -45.0, 12.0), (200.0, -88.0, 1.5)])
def test_angles_are_read_as_opendronemap_reads_them(angles):
    """The engine's camera axes are ODM's: x right = ODM's x, y down = -ODM's y, optical axis = -ODM's z."""
    ned_to_enu = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    odm = ned_to_enu @ _opendm_camera_to_ned(*angles)
    right, down, forward = _axes(*angles)
    assert right == pytest.approx(odm[:, 0], abs=1e-12)
    assert down == pytest.approx(-odm[:, 1], abs=1e-12)
    assert forward == pytest.approx(-odm[:, 2], abs=1e-12)


def test_read_position_is_the_gps_of_a_frame_without_a_full_pose(tmp_path):
    """No heading: no pose, but the GPS tags still say where the frame was taken (a naming hint)."""
    _, _, full = _frame(tmp_path, "full.jpg", tags=sf.TagOptions())
    _, _, fr = _frame(tmp_path, "no_heading.jpg", tags=sf.TagOptions(gimbal=False, flight_yaw=False))
    pose = read_pose(full.path)
    assert read_position(fr.path) == pytest.approx((pose.lon, pose.lat), abs=1e-7)
    _, _, none = _frame(tmp_path, "no_gps.jpg", tags=sf.TagOptions(gps=False))
    assert read_position(none.path) is None
    bad = tmp_path / "bad.jpg"
    bad.write_bytes(b"not an image")
    assert read_position(str(bad)) is None
