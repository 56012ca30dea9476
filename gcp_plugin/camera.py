"""Camera poses of raw drone frames: the rotation, the pinhole model, the pose's uncertainty.

A frame's tags are read by :mod:`frame_tags` (:func:`frame_tags.read_pose`, a
:class:`frame_tags.FramePose`); here the pose is placed in a local CRS (:func:`place_pose`),
turned into a camera (:func:`camera_rotation`, :class:`Camera`), and its uncertainty into search
windows (:func:`pose_posterior`, :func:`window_radii`).

Conventions
    World: a local projected CRS, x = easting, y = northing, z = up (the survey's heights).
    Camera: OpenCV, x right, y down, z forward (the optical axis). Pixels: continuous, (0, 0)
    the top-left corner of the top-left pixel, x right, y down, principal point at the image
    centre (w/2, h/2), no lens distortion.
"""

import math
from dataclasses import dataclass, fields, replace
from typing import ClassVar, Dict, Optional, Sequence, Tuple

import numpy as np

from .errors import InputError
from .frame_tags import FramePose


@dataclass(frozen=True)
class PoseUncertainty:
    """How far the pose written in a frame may be from the truth (bounds, combined root-sum-square).

    Defaults suit consumer GNSS and a gimbal-stabilised camera. ``fallback_*`` replace yaw and
    tilt when the attitude is not the gimbal's (heading only, nadir assumed).
    """

    horizontal_m: float = 5.0
    vertical_m: float = 10.0
    yaw_deg: float = 5.0
    tilt_deg: float = 3.0  # pitch and roll
    focal_pct: float = 2.0  # the focal length in px (a 35 mm equivalent is a rounded whole number)
    fallback_yaw_deg: float = 15.0
    fallback_tilt_deg: float = 10.0

    # What check() holds each value to, bounds included (None: no upper bound); the Processing
    # parameters take their minValue/maxValue from here.
    LIMITS: ClassVar[Dict[str, Tuple[float, Optional[float]]]] = {
        "horizontal_m": (0.0, 1000.0), "vertical_m": (0.0, 1000.0), "yaw_deg": (0.0, None), "tilt_deg": (0.0, None),
        "focal_pct": (0.0, None), "fallback_yaw_deg": (0.0, None), "fallback_tilt_deg": (0.0, None),
    }

    def check(self) -> None:
        for name in (f.name for f in fields(self)):
            value, lowest = getattr(self, name), self.LIMITS[name][0]
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= lowest):
                raise InputError(f"pose uncertainty {name} must be a number of at least {lowest:g}, got {value}")
        if any(getattr(self, name) > self.LIMITS[name][1] for name in ("vertical_m", "horizontal_m")):
            raise InputError(f"pose uncertainties above {self.LIMITS['horizontal_m'][1]:g} m cannot be searched; "
                             f"check the units")

    def for_pose(self, pose: "FramePose") -> "PoseUncertainty":
        """The uncertainty that applies to ``pose`` (the fallbacks when its attitude is a heading only)."""
        if pose.nadir_assumed:
            return replace(self, yaw_deg=max(self.yaw_deg, self.fallback_yaw_deg),
                           tilt_deg=max(self.tilt_deg, self.fallback_tilt_deg))
        return self


# ------------------------------------------------------------------------------------ rotation

def camera_rotation(yaw_deg: float, pitch_deg: float, roll_deg: float) -> np.ndarray:
    """World-to-camera rotation ``R`` (3 x 3) of a camera with DJI gimbal angles.

    World axes: x east, y north, z up (a projected CRS's grid, with yaw already measured from
    grid north). Camera axes: OpenCV, x right, y down, z forward; the rows of ``R`` are the
    camera axes written in world coordinates, so a world vector ``d`` has camera coordinates
    ``R @ d``.

    Angles (DJI XMP), read as OpenDroneMap reads them (``opendm/photo.py``, ``compute_opk``), since
    the exports feed ODM and the photogrammetry tools that share its reading: Tait-Bryan Z-Y-X in
    north-east-down on a body of a *nadir* camera whose x axis is the top of the image, y the
    image's right and z the optical axis (down), turned by ``yaw``, then ``pitch + 90``, then
    ``roll``. ``yaw`` is the heading of the top of the image, degrees clockwise from north;
    ``pitch`` 0 at the horizon, -90 straight down (the camera then looks ``pitch + 90`` degrees
    ahead of nadir, towards the yaw direction); ``roll`` turns the camera about the image's top
    axis, positive right side down: a nadir camera with a roll looks sideways (a roll of +5 deg
    sees the ground 5 deg to the left of nadir), it does not turn the image about its centre.
    Hence a nadir frame (pitch -90) with yaw 0 has the top of the image facing north, with yaw 90
    facing east; at pitch -80 the camera looks 10 degrees ahead of nadir (the top of the image
    sees farther). Without a roll this is also DJI's own Z-Y-X reading of yaw and pitch.
    """
    y, p, r = (math.radians(float(v)) for v in (yaw_deg, pitch_deg + 90.0, roll_deg))
    cy, sy, cp, sp, cr, sr = math.cos(y), math.sin(y), math.cos(p), math.sin(p), math.cos(r), math.sin(r)
    rz = np.array([[cy, -sy, 0.0], [sy, cy, 0.0], [0.0, 0.0, 1.0]])
    ry = np.array([[cp, 0.0, sp], [0.0, 1.0, 0.0], [-sp, 0.0, cp]])
    rx = np.array([[1.0, 0.0, 0.0], [0.0, cr, -sr], [0.0, sr, cr]])
    body_to_ned = rz @ ry @ rx  # columns: image top, image right, optical axis in north-east-down
    ned_to_enu = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    top, right, forward = (ned_to_enu @ body_to_ned).T
    return np.stack([right, -top, forward])  # camera x = image right, y = image down, z = optical axis


# ---------------------------------------------------------------------------------- the camera

@dataclass(frozen=True)
class Camera:
    """A pinhole camera in a local projected CRS: ``centre`` (x, y, z), ``rotation`` world->camera."""

    centre: Tuple[float, float, float]
    rotation: np.ndarray
    focal_px: float
    width: int
    height: int

    @property
    def principal_point(self) -> Tuple[float, float]:
        return self.width / 2.0, self.height / 2.0

    def project(self, points: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        """World points (n, 3) -> (pixels (n, 2), depth along the optical axis (n,)); depth <= 0 is behind."""
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        cam = (pts - np.asarray(self.centre)) @ self.rotation.T
        depth = cam[:, 2]
        safe = np.where(depth > 1e-9, depth, np.nan)
        cx, cy = self.principal_point
        uv = np.stack([self.focal_px * cam[:, 0] / safe + cx, self.focal_px * cam[:, 1] / safe + cy], axis=1)
        return uv, depth

    def ground(self, uv: np.ndarray, z: float) -> np.ndarray:
        """Pixels (n, 2) -> world points (n, 3) where their rays meet the plane at height ``z`` (NaN if never)."""
        uv = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
        cx, cy = self.principal_point
        rays = np.stack([(uv[:, 0] - cx) / self.focal_px, (uv[:, 1] - cy) / self.focal_px, np.ones(len(uv))], axis=1)
        world = rays @ self.rotation  # camera -> world directions (R is orthonormal)
        dz = world[:, 2]
        t = np.where(np.abs(dz) > 1e-12, (z - self.centre[2]) / np.where(dz == 0, 1.0, dz), np.nan)
        t = np.where(t > 0, t, np.nan)
        return np.asarray(self.centre) + world * t[:, None]

    def inside(self, uv: np.ndarray, margin: float = 0.0) -> np.ndarray:
        uv = np.asarray(uv).reshape(-1, 2)
        with np.errstate(invalid="ignore"):
            return ((uv[:, 0] >= -margin) & (uv[:, 0] <= self.width + margin)
                    & (uv[:, 1] >= -margin) & (uv[:, 1] <= self.height + margin))


def make_camera(x: float, y: float, z: float, yaw_grid_deg: float, pitch_deg: float, roll_deg: float,
                focal_px: float, width: int, height: int) -> Camera:
    return Camera((float(x), float(y), float(z)), camera_rotation(yaw_grid_deg, pitch_deg, roll_deg),
                  float(focal_px), int(width), int(height))


def grid_north_azimuth(to_local, lon: float, lat: float) -> float:
    """Azimuth (degrees clockwise from grid north) of true north at (lon, lat) in the local CRS.

    Measured numerically with the transformer (``always_xy=True``), so the sign of the meridian
    convergence cannot be confused. A true heading ``h`` is the grid azimuth ``h + this``.
    """
    x0, y0 = to_local.transform(lon, lat)
    x1, y1 = to_local.transform(lon, lat + 1e-4)
    return math.degrees(math.atan2(x1 - x0, y1 - y0))


@dataclass(frozen=True)
class PlacedPose:
    """A frame's pose in the local CRS: the camera and how its height was decided."""

    camera: Camera
    yaw_grid_deg: float
    pitch_deg: float
    roll_deg: float
    altitude_source: str  # 'relative' or 'absolute_xmp' or 'gps_altitude'
    height_above_ground_m: Optional[float]


ALTITUDE_MODES = ("auto", "relative", "absolute")


def place_pose(pose: FramePose, to_local, ground_z: float, altitude: str = "auto",
               takeoff_z: Optional[float] = None) -> PlacedPose:
    """The camera of ``pose`` in the local CRS.

    Height: with ``altitude='auto'`` DJI's RelativeAltitude (barometric, relative to take-off)
    is preferred: camera z = take-off height + RelativeAltitude, the take-off height being
    ``takeoff_z`` or else ``ground_z`` (the survey's median height: take-off near the GCPs'
    ground). Absolute altitudes (XMP AbsoluteAltitude, else EXIF GPSAltitude) are in the
    receiver's vertical datum, often not the survey's (ellipsoid vs geoid: tens of metres), and
    DJI's absolute altitude is often offset; they are used when there is no relative one or
    with ``altitude='absolute'``. Either way the error left is covered by the vertical
    uncertainty, and the per-frame fit of the detections absorbs it.
    """
    if altitude not in ALTITUDE_MODES:
        raise InputError(f"altitude must be one of {', '.join(ALTITUDE_MODES)}, got '{altitude}'")
    absolute = pose.absolute_altitude if pose.absolute_altitude is not None else pose.gps_altitude
    abs_source = "absolute_xmp" if pose.absolute_altitude is not None else "gps_altitude"
    if altitude in ("auto", "relative") and pose.relative_altitude is not None:
        z, source = (takeoff_z if takeoff_z is not None else ground_z) + pose.relative_altitude, "relative"
    elif altitude in ("auto", "absolute") and absolute is not None:
        z, source = absolute, abs_source
    elif altitude == "relative":
        raise InputError(f"{pose.path}: no RelativeAltitude in the XMP (altitude='relative' needs it)")
    else:
        raise InputError(f"{pose.path}: no altitude (XMP AbsoluteAltitude/RelativeAltitude or EXIF GPSAltitude)")
    x, y = to_local.transform(pose.lon, pose.lat)
    if not (math.isfinite(x) and math.isfinite(y)):
        raise InputError(f"{pose.path}: GPS position {pose.lat:.7f}, {pose.lon:.7f} cannot be moved into the local CRS")
    yaw_grid = pose.yaw_deg + grid_north_azimuth(to_local, pose.lon, pose.lat)
    cam = make_camera(x, y, z, yaw_grid, pose.pitch_deg, pose.roll_deg, pose.focal_px, pose.width, pose.height)
    above = z - ground_z
    if not above > 0:
        raise InputError(f"{pose.path}: the camera ({source} altitude, z {z:.1f} m) is not above the ground "
                         f"({ground_z:.1f} m); check the altitude mode or the survey heights")
    return PlacedPose(cam, yaw_grid, pose.pitch_deg, pose.roll_deg, source, above)


# --------------------------------------------------------------------------- uncertainty windows

ERROR_ROWS = ("east_m", "north_m", "up_m", "yaw_deg", "pitch_deg", "roll_deg", "focal")


def perturbed_camera(placed: PlacedPose, unc: PoseUncertainty, delta: Sequence[float]) -> Camera:
    """The camera of ``placed`` with the pose errors ``delta`` added, in units of their bounds.

    ``delta`` has one value per row of :data:`ERROR_ROWS` (east, north, up by ``horizontal_m``,
    ``horizontal_m``, ``vertical_m``; yaw by ``yaw_deg``; pitch and roll by ``tilt_deg``; the
    focal length by ``focal_pct``): ``delta = e_k`` is the pose of row ``k`` of
    :func:`perturbation_shifts`.
    """
    d = [float(v) for v in delta]
    cam = placed.camera
    x, y, z = cam.centre
    h = unc.horizontal_m
    return make_camera(x + d[0] * h, y + d[1] * h, z + d[2] * unc.vertical_m, placed.yaw_grid_deg + d[3] * unc.yaw_deg,
                       placed.pitch_deg + d[4] * unc.tilt_deg, placed.roll_deg + d[5] * unc.tilt_deg,
                       cam.focal_px * (1.0 + d[6] * unc.focal_pct / 100.0), cam.width, cam.height)


def perturbation_shifts(placed: PlacedPose, points: np.ndarray, unc: PoseUncertainty) -> np.ndarray:
    """Pixel shift of each point (n, 3) under each pose error at its bound: (7, n, 2).

    Rows (:data:`ERROR_ROWS`): east and north by ``horizontal_m``, up by ``vertical_m``, yaw by
    ``yaw_deg``, pitch and roll by ``tilt_deg``, the focal length by ``focal_pct``. Computed by
    projecting with the perturbed poses (:func:`perturbed_camera`; exact, not linearised).
    """
    base, _ = placed.camera.project(points)
    eye = np.eye(len(ERROR_ROWS))
    return np.stack([perturbed_camera(placed, unc, eye[k]).project(points)[0] - base for k in range(len(ERROR_ROWS))])


def _jacobian(placed: PlacedPose, unc: PoseUncertainty, delta: np.ndarray, points: np.ndarray, step: float = 1e-3):
    """Pixels of ``points`` under ``delta`` (n, 2) and their derivatives by each error (7, n, 2)."""
    base = perturbed_camera(placed, unc, delta).project(points)[0]
    eye = np.eye(len(ERROR_ROWS)) * step
    return base, np.stack([(perturbed_camera(placed, unc, delta + eye[k]).project(points)[0] - base) / step
                           for k in range(len(ERROR_ROWS))])


@dataclass(frozen=True)
class PosePosterior:
    """The pose errors once some points are observed: ``delta`` (units of the bounds), the
    predicted pixels of every point and, per point, ``spread_px``: the root of the trace of its
    predicted 2 x 2 pixel covariance (the analogue of :func:`window_radii`, which it equals
    with no observation for a point whose horizontal shifts are one-dimensional)."""

    delta: np.ndarray
    predicted: np.ndarray
    spread_px: np.ndarray
    residual_px: np.ndarray  # observed minus predicted, per observation


def pose_posterior(placed: PlacedPose, unc: PoseUncertainty, observed_xyz: np.ndarray, observed_uv: np.ndarray,
                   points: np.ndarray, sigma_px: float = 2.0, iterations: int = 6) -> PosePosterior:
    """The most probable pose errors given points ``observed_xyz`` (m, 3) seen at ``observed_uv``
    (m, 2), and what they predict for ``points`` (n, 3).

    Every error is a priori normal with its bound as standard deviation (``delta ~ N(0, I)``),
    each observed pixel normal with ``sigma_px`` (detection error plus what the pinhole model
    leaves out: lens distortion, relief between the surveyed heights). Gauss-Newton on the exact
    projection (not the linearised shifts), so large pose errors are fitted as well as small ones.
    With fewer observations than errors the prior keeps the solution unique: an unobserved
    direction keeps its prior spread.
    """
    obs_xyz = np.asarray(observed_xyz, dtype=np.float64).reshape(-1, 3)
    obs_uv = np.asarray(observed_uv, dtype=np.float64).reshape(-1, 2)
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    m, n_err = len(obs_xyz), len(ERROR_ROWS)
    both = np.vstack([obs_xyz, pts])
    delta = np.zeros(n_err)
    w = 1.0 / float(sigma_px) ** 2
    done = 0
    while True:
        uv, jac = _jacobian(placed, unc, delta, both)  # one pass for the observed and the predicted points
        j = jac[:, :m].transpose(1, 2, 0).reshape(-1, n_err)  # (2m, 7)
        a = w * j.T @ j + np.eye(n_err)
        if done >= iterations:
            break
        step = np.linalg.solve(a, w * j.T @ (obs_uv - uv[:m]).reshape(-1) - delta)
        delta = delta + step
        done = iterations if float(np.abs(step).max()) < 1e-4 else done + 1  # converged: one last pass
    cov = np.linalg.inv(a)
    jp = np.nan_to_num(jac[:, m:], nan=1e6)
    spread = np.sqrt(np.einsum("kna,kl,lna->n", jp, cov, jp))  # trace of J cov J^T per point
    return PosePosterior(delta, uv[m:], spread, obs_uv - uv[:m])


def window_radii(shifts: np.ndarray) -> np.ndarray:
    """Search radius (px) of each point from its shifts (7, n, 2): the horizontal error may point
    anywhere within its bound, so it contributes the largest singular value of the east/north
    pair; the other errors add root-sum-square."""
    s = np.nan_to_num(shifts, nan=1e6)
    pair = np.stack([s[0], s[1]], axis=2)  # (n, 2, 2)
    horiz = np.linalg.svd(pair, compute_uv=False)[:, 0]
    rest = (s[2:] ** 2).sum(axis=(0, 2))
    return np.sqrt(horiz ** 2 + rest)


def relative_radii(shifts: np.ndarray, anchor: int) -> np.ndarray:
    """Radius (px) of each point once the error at point ``anchor`` is known (the shifts minus the anchor's).

    A GNSS offset moves every point of a frame nearly alike; what is left is the differential
    effect: yaw and height errors grow with the distance from the anchor.
    """
    return window_radii(shifts - shifts[:, anchor:anchor + 1, :])
