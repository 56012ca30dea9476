"""Camera poses of raw drone frames: reading them (EXIF + DJI XMP), the rotation, the pinhole model.

Reading (:func:`read_pose`)
    Pillow parses the file (JPEG or TIFF): the image size of the *stored* pixel grid, the EXIF
    Orientation tag (reported, never applied), the GPS IFD (GPSLatitude/Longitude with their
    refs, GPSAltitude with GPSAltitudeRef, GPSImgDirection), the Exif IFD (FocalLength,
    FocalLengthIn35mmFilm, FocalPlaneXResolution/ResolutionUnit) and the XMP packet (a JPEG
    APP1 segment, or TIFF tag 700). The XMP packet is parsed with the standard library's
    ElementTree after refusing any DTD (no entity expansion); the DJI ``drone-dji`` values are
    read whether written as attributes or as elements: AbsoluteAltitude, RelativeAltitude,
    GimbalYawDegree, GimbalPitchDegree, GimbalRollDegree, FlightYawDegree.

Attitude
    XMP gimbal angles when all three are present (``attitude_source='xmp_gimbal'``); else the
    XMP FlightYawDegree, or EXIF GPSImgDirection, as the heading of a camera assumed to look
    straight down (``'xmp_flight_yaw_nadir'`` / ``'exif_img_direction_nadir'``), searched with
    the larger fallback uncertainties of :class:`PoseUncertainty`. No heading at all: the frame
    is refused with the reason.

Focal length in pixels
    FocalLength (mm) x FocalPlaneXResolution (px per unit: FocalPlaneResolutionUnit 2 inch,
    3 cm, 4 mm) when both are present and the resolution refers to this image's width (the
    Exif pixel width, when written, equals the stored width); else FocalLengthIn35mmFilm x the
    image diagonal in px / 43.27 mm (35 mm equivalence is by the diagonal).

Conventions
    World: a local projected CRS, x = easting, y = northing, z = up (the survey's heights).
    Camera: OpenCV, x right, y down, z forward (the optical axis). Pixels: continuous, (0, 0)
    the top-left corner of the top-left pixel, x right, y down, principal point at the image
    centre (w/2, h/2), no lens distortion.
"""

import math
from dataclasses import dataclass, replace
from typing import Dict, Optional, Sequence, Tuple

import numpy as np

from .errors import InputError

FRAME_SUFFIXES = (".jpg", ".jpeg", ".tif", ".tiff")
DIAGONAL_35MM = 43.27  # mm, the diagonal of a 36 x 24 mm frame
_UNIT_MM = {2: 25.4, 3: 10.0, 4: 1.0}  # FocalPlaneResolutionUnit -> millimetres per unit
XMP_HEADER = b"http://ns.adobe.com/xap/1.0/\x00"
DJI_KEYS = ("AbsoluteAltitude", "RelativeAltitude", "GimbalYawDegree", "GimbalPitchDegree", "GimbalRollDegree",
            "FlightYawDegree", "FlightPitchDegree", "FlightRollDegree")

# EXIF tags (Exif 2.32)
_ORIENTATION, _MAKE, _MODEL, _EXIF_IFD, _GPS_IFD = 0x0112, 0x010F, 0x0110, 0x8769, 0x8825
_FOCAL, _FOCAL_35, _FP_XRES, _FP_UNIT, _EXIF_WIDTH = 0x920A, 0xA405, 0xA20E, 0xA210, 0xA002
_LAT_REF, _LAT, _LON_REF, _LON, _ALT_REF, _ALT, _IMG_DIR = 1, 2, 3, 4, 5, 6, 17


@dataclass(frozen=True)
class FramePose:
    """What a frame says about its camera. Unknown values are None.

    ``width``/``height`` are the stored pixel grid; ``orientation`` the EXIF Orientation tag
    (1-8), reported only. Altitudes in metres: ``gps_altitude`` EXIF GPSAltitude (negative
    with GPSAltitudeRef 1), ``absolute_altitude``/``relative_altitude`` DJI XMP. Angles in
    degrees, DJI conventions (see :func:`camera_rotation`).
    """

    path: str
    width: int
    height: int
    orientation: Optional[int]
    lon: float
    lat: float
    gps_altitude: Optional[float]
    absolute_altitude: Optional[float]
    relative_altitude: Optional[float]
    focal_px: float
    focal_source: str
    yaw_deg: float
    pitch_deg: float
    roll_deg: float
    attitude_source: str
    make: Optional[str] = None
    model: Optional[str] = None

    @property
    def nadir_assumed(self) -> bool:
        return self.attitude_source != "xmp_gimbal"

    def to_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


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

    def check(self) -> None:
        for name in self.__dataclass_fields__:
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value >= 0):
                raise InputError(f"pose uncertainty {name} must be a number of at least 0, got {value}")
        if self.vertical_m > 1000 or self.horizontal_m > 1000:
            raise InputError("pose uncertainties above 1000 m cannot be searched; check the units")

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


# ------------------------------------------------------------------------------------- reading

def _float(value) -> Optional[float]:
    try:
        if isinstance(value, bytes):
            value = value.decode("ascii", "ignore").strip("\x00 ")
        f = float(value)
    except (TypeError, ValueError, ZeroDivisionError):
        return None
    return f if math.isfinite(f) else None


def _dms(value, ref) -> Optional[float]:
    try:
        d, m, s = (float(v) for v in value)
    except (TypeError, ValueError, ZeroDivisionError):
        return None
    deg = d + m / 60.0 + s / 3600.0
    if not math.isfinite(deg):
        return None
    ref = ref.decode("ascii", "ignore") if isinstance(ref, bytes) else (ref or "")
    return -deg if ref.strip("\x00 ").upper() in ("S", "W") else deg


def _xmp_packet(img) -> Optional[bytes]:
    for segment, content in getattr(img, "applist", []) or []:
        if segment == "APP1" and content.startswith(XMP_HEADER):
            return content[len(XMP_HEADER):]
    tags = getattr(img, "tag_v2", None)
    if tags is not None and 700 in tags:
        raw = tags[700]
        return raw if isinstance(raw, bytes) else str(raw).encode("utf-8")
    return None


def parse_xmp(packet: Optional[bytes]) -> Dict[str, float]:
    """The DJI values (DJI_KEYS) of an XMP packet, by local name, as numbers; {} when there are none.

    A packet with a DTD (DOCTYPE or ENTITY) is refused (it could expand entities without end).
    """
    if not packet:
        return {}
    if b"<!DOCTYPE" in packet or b"<!ENTITY" in packet:
        raise ValueError("XMP packet holds a DTD; refused")
    import xml.etree.ElementTree as ET

    text = packet.strip(b"\x00 \r\n\t")
    root = ET.fromstring(text)
    found: Dict[str, float] = {}

    def local(name: str) -> str:
        return name.rsplit("}", 1)[-1].rsplit(":", 1)[-1]

    for el in root.iter():
        for key, value in el.attrib.items():
            name = local(key)
            if name in DJI_KEYS and name not in found and _float(value) is not None:
                found[name] = _float(value)
        name = local(el.tag)
        if name in DJI_KEYS and name not in found and el.text and _float(el.text.strip()) is not None:
            found[name] = _float(el.text.strip())
    return found


def _focal_px(path: str, exif_ifd, width: int, height: int) -> Tuple[float, str]:
    focal = _float(exif_ifd.get(_FOCAL))
    xres = _float(exif_ifd.get(_FP_XRES))
    unit = exif_ifd.get(_FP_UNIT)
    exif_width = exif_ifd.get(_EXIF_WIDTH)
    # The focal plane resolution belongs to the sensor read out at PixelXDimension; a frame
    # resized since (a thumbnail, a downscaled copy) has another pixel pitch: use the 35 mm value.
    same_grid = not isinstance(exif_width, int) or exif_width in (width, height)
    if focal and focal > 0 and xres and xres > 0 and unit in _UNIT_MM and same_grid:
        return focal * xres / _UNIT_MM[unit], "focal_plane_resolution"
    f35 = _float(exif_ifd.get(_FOCAL_35))
    if f35 and f35 > 0:
        return f35 * math.hypot(width, height) / DIAGONAL_35MM, "35mm_equivalent"
    raise InputError(f"{path}: no focal length in pixels (EXIF FocalLength with FocalPlaneXResolution, or "
                     f"FocalLengthIn35mmFilm)")


def read_pose(path: str) -> FramePose:
    """The pose a frame declares; raises :class:`InputError` naming the file and what is missing."""
    from PIL import Image, UnidentifiedImageError

    try:
        img = Image.open(path)
    except FileNotFoundError:
        raise InputError(f"{path}: frame not found") from None
    except (UnidentifiedImageError, OSError, ValueError) as exc:
        raise InputError(f"{path}: not a readable image ({str(exc).splitlines()[0] if str(exc) else 'unknown format'})") \
            from None
    with img:
        width, height = img.size
        try:
            exif = img.getexif()
            gps = exif.get_ifd(_GPS_IFD)
            exif_ifd = exif.get_ifd(_EXIF_IFD)
        except Exception as exc:  # a damaged EXIF block
            raise InputError(f"{path}: EXIF cannot be read ({exc})") from None
        try:
            xmp = parse_xmp(_xmp_packet(img))
        except Exception as exc:
            raise InputError(f"{path}: XMP cannot be read ({str(exc).splitlines()[0]})") from None
    orientation = exif.get(_ORIENTATION)
    orientation = int(orientation) if isinstance(orientation, int) and 1 <= orientation <= 8 else None
    lat, lon = _dms(gps.get(_LAT), gps.get(_LAT_REF)), _dms(gps.get(_LON), gps.get(_LON_REF))
    if lat is None or lon is None or not (-90 <= lat <= 90 and -180 <= lon <= 180):
        raise InputError(f"{path}: no GPS position (EXIF GPSLatitude/GPSLongitude)")
    gps_alt = _float(gps.get(_ALT))
    if gps_alt is not None and gps.get(_ALT_REF) in (1, b"\x01"):
        gps_alt = -gps_alt
    focal_px, focal_source = _focal_px(path, exif_ifd, width, height)
    if {"GimbalYawDegree", "GimbalPitchDegree", "GimbalRollDegree"} <= set(xmp):
        yaw, pitch, roll, source = xmp["GimbalYawDegree"], xmp["GimbalPitchDegree"], xmp["GimbalRollDegree"], "xmp_gimbal"
    elif "FlightYawDegree" in xmp:
        yaw, pitch, roll, source = xmp["FlightYawDegree"], -90.0, 0.0, "xmp_flight_yaw_nadir"
    elif _float(gps.get(_IMG_DIR)) is not None:
        yaw, pitch, roll, source = _float(gps.get(_IMG_DIR)), -90.0, 0.0, "exif_img_direction_nadir"
    else:
        raise InputError(f"{path}: no camera heading (XMP GimbalYawDegree or FlightYawDegree, or EXIF GPSImgDirection)")
    if not -180.0 <= pitch <= 90.0 or pitch > -20.0:
        raise InputError(f"{path}: gimbal pitch {pitch:g} deg looks at the horizon; only nadir and oblique frames "
                         f"(pitch below -20 deg) see the ground")

    def text(tag):
        v = exif.get(tag)
        return v.strip("\x00 ") if isinstance(v, str) else None

    return FramePose(path, int(width), int(height), orientation, float(lon), float(lat), gps_alt,
                     xmp.get("AbsoluteAltitude"), xmp.get("RelativeAltitude"), float(focal_px), focal_source,
                     float(yaw), float(pitch), float(roll), source, text(_MAKE), text(_MODEL))


def list_frames(sources: Sequence[str]) -> list:
    """Frame files of ``sources`` (files, or folders searched one level deep for JPEG/TIFF), sorted, unique."""
    import os

    out = []
    for s in sources:
        s = str(s)
        if os.path.isdir(s):
            out.extend(os.path.join(s, n) for n in sorted(os.listdir(s))
                       if n.lower().endswith(FRAME_SUFFIXES) and not n.startswith("."))
        else:
            out.append(s)
    return list(dict.fromkeys(out))
