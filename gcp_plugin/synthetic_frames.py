"""Synthetic raw drone frames with known truth: a flat textured ground with GCP targets, seen by
pinhole cameras at given poses, written as JPEG (or TIFF) with EXIF and DJI XMP.

The renderer is an inverse mapping: every sample of every output pixel is turned into a ray,
and the ray meets the ground plane, where the ground texture, the targets and the distractors
are evaluated in metres. Its camera geometry is derived here on its own, from look vectors
(forward, right, down), not from :mod:`camera`'s rotation matrices, so a test that compares
the detector's prediction against this truth checks both. Ground truth pixel positions are the
exact projections of the target centres, in the engine's convention (continuous, (0, 0) the
top-left corner of the top-left pixel; pixel centres at +0.5).

GNSS error injection: the pose written into the tags is the true pose plus ``PoseError``.
"""

import io
import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
from PIL import Image
from PIL.TiffImagePlugin import IFDRational
from pyproj import CRS, Geod, Transformer

from .opencv import cv2
from .synthetic_shapes import Shape, shape_value

XMP_HEADER = b"http://ns.adobe.com/xap/1.0/\x00"
DISTRACTORS = ("white_square", "dark_square", "disc", "l_corner", "stripes", "edge")


@dataclass(frozen=True)
class GroundShape:
    """A target or distractor lying on the ground: centre (x, y) in the local CRS, side in metres,
    ``angle_deg`` counter-clockwise from east. ``kind`` as :class:`synthetic.Shape` (``checker``,
    ``cross``, ``ring``, a distractor kind, or ``DICT:id`` for a coded marker)."""

    kind: str
    x: float
    y: float
    size_m: float
    angle_deg: float = 0.0
    name: Optional[str] = None  # a surveyed GCP's name; None for decoys and distractors


@dataclass(frozen=True)
class Scene:
    crs: str
    ground_z: float
    shapes: Tuple[GroundShape, ...]
    seed: int = 0

    @property
    def gcps(self) -> List[GroundShape]:
        return [s for s in self.shapes if s.name is not None]


@dataclass(frozen=True)
class TruePose:
    """A camera's true pose: centre in the local CRS, DJI angles (yaw from *true* north), focal length in px."""

    x: float
    y: float
    z: float
    yaw_deg: float
    pitch_deg: float
    roll_deg: float
    focal_px: float
    width: int
    height: int


@dataclass(frozen=True)
class PoseError:
    """What the tags get wrong: the written pose is the true one plus these."""

    dx_m: float = 0.0
    dy_m: float = 0.0
    dz_m: float = 0.0
    dyaw_deg: float = 0.0
    dpitch_deg: float = 0.0
    droll_deg: float = 0.0


def random_pose_errors(n: int, seed: int, horizontal_m: float = 3.0) -> List[PoseError]:
    """``n`` tag errors as a consumer GNSS and IMU make them: ``horizontal_m`` off in a random direction,
    up to 2 m in height, 2 deg in yaw and 1 deg in pitch and roll (deterministic from ``seed``)."""
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(n):
        a = rng.uniform(0, 2 * math.pi)
        out.append(PoseError(horizontal_m * math.cos(a), horizontal_m * math.sin(a), float(rng.uniform(-2, 2)),
                             float(rng.uniform(-2, 2)), float(rng.uniform(-1, 1)), float(rng.uniform(-1, 1))))
    return out


@dataclass
class Frame:
    """A rendered frame: its file, poses, and the truth of every GCP whose target lies wholly inside."""

    path: str
    pose: TruePose
    written: TruePose
    truth: Dict[str, Tuple[float, float]] = field(default_factory=dict)  # GCP name -> (px, py)
    decoys: List[Tuple[float, float]] = field(default_factory=list)


def make_scene(crs: str = "EPSG:32633", centre: Tuple[float, float] = (650000.0, 5000000.0), ground_z: float = 210.0,
               n_gcps: int = 6, spacing_m: float = 18.0, size_m: float = 0.6, n_decoys: int = 1,
               n_distractors: int = 20, extent_m: float = 60.0, seed: int = 0, kind: str = "checker",
               coded: Optional[str] = None) -> Scene:
    """GCPs on a jittered grid around ``centre``, plus unsurveyed decoy targets and distractors.

    With ``coded`` (a dictionary such as ``aruco_4x4_50``) the targets are coded markers: GCP
    ``k`` (named ``GCPk``) carries ID ``k``, and the decoys IDs no GCP has (``n_gcps + 10`` on).
    """
    rng = np.random.default_rng(seed)
    cx, cy = centre
    shapes = []
    cols = int(math.ceil(math.sqrt(n_gcps)))
    for k in range(n_gcps):
        i, j = k % cols, k // cols
        x = cx + (i - (cols - 1) / 2.0) * spacing_m + rng.uniform(-2, 2)
        y = cy + (j - (math.ceil(n_gcps / cols) - 1) / 2.0) * spacing_m + rng.uniform(-2, 2)
        shapes.append(GroundShape(f"{coded}:{k + 1}" if coded else kind, float(x), float(y), size_m,
                                  float(rng.uniform(0, 90)), f"GCP{k + 1}"))
    occupied = [(s.x, s.y) for s in shapes]

    def free_spot():
        for _ in range(200):
            x, y = cx + rng.uniform(-extent_m / 2, extent_m / 2), cy + rng.uniform(-extent_m / 2, extent_m / 2)
            if all(math.hypot(x - a, y - b) > 4.0 * size_m for a, b in occupied):
                occupied.append((x, y))
                return float(x), float(y)
        return None

    for k in range(n_decoys):
        spot = free_spot()
        if spot:
            shapes.append(GroundShape(f"{coded}:{n_gcps + 10 + k}" if coded else kind, spot[0], spot[1], size_m,
                                      float(rng.uniform(0, 90))))
    for k in range(n_distractors):
        spot = free_spot()
        if spot:
            shapes.append(GroundShape(DISTRACTORS[k % len(DISTRACTORS)], spot[0], spot[1],
                                      size_m * float(rng.uniform(0.8, 1.2)), float(rng.uniform(0, 90))))
    return Scene(crs, ground_z, tuple(shapes), seed)


# -------------------------------------------------------------------------------- camera geometry

def look_vectors(yaw_grid_deg: float, pitch_deg: float, roll_deg: float):
    """(right, down, forward) unit vectors in x east, y north, z up, from DJI angles (yaw from grid north),
    read as OpenDroneMap reads them (see :func:`camera.camera_rotation`, derived here with vectors).

    Start from a nadir camera whose image top faces the heading; the pitch tilts the optical axis
    from straight down towards the heading by ``pitch + 90`` (pitch 0: the horizon, -90: down),
    carrying the image top with it; the roll then turns the optical axis and the image's right
    about the image top, positive right side down (a nadir camera looks to the left of nadir).
    The image's down is minus its top, whatever the roll.
    """
    y, t, r = (math.radians(v) for v in (yaw_grid_deg, pitch_deg + 90.0, roll_deg))
    heading = np.array([math.sin(y), math.cos(y), 0.0])
    up = np.array([0.0, 0.0, 1.0])
    side = np.array([math.cos(y), -math.sin(y), 0.0])  # 90 degrees clockwise from the heading
    axis = -math.cos(t) * up + math.sin(t) * heading  # the optical axis before the roll
    top = math.cos(t) * heading + math.sin(t) * up
    right = math.cos(r) * side + math.sin(r) * axis
    forward = -math.sin(r) * side + math.cos(r) * axis
    return right, -top, forward


def grid_yaw(crs: str, x: float, y: float, true_yaw_deg: float) -> float:
    """True heading -> grid azimuth at (x, y): through a point 100 m north along the geodesic."""
    to_geo = Transformer.from_crs(CRS.from_user_input(crs), CRS.from_epsg(4326), always_xy=True)
    to_map = Transformer.from_crs(CRS.from_epsg(4326), CRS.from_user_input(crs), always_xy=True)
    lon, lat = to_geo.transform(x, y)
    lon2, lat2, _ = Geod(ellps="WGS84").fwd(lon, lat, 0.0, 100.0)
    x2, y2 = to_map.transform(lon2, lat2)
    return true_yaw_deg + math.degrees(math.atan2(x2 - x, y2 - y))


def project(pose: TruePose, yaw_grid_deg: float, points: np.ndarray) -> np.ndarray:
    """World points (n, 3) -> pixels (n, 2) of the true camera (NaN behind it)."""
    right, down, forward = look_vectors(yaw_grid_deg, pose.pitch_deg, pose.roll_deg)
    d = np.asarray(points, dtype=np.float64).reshape(-1, 3) - np.array([pose.x, pose.y, pose.z])
    zc = d @ forward
    zc = np.where(zc > 0, zc, np.nan)
    return np.stack([pose.width / 2.0 + pose.focal_px * (d @ right) / zc,
                     pose.height / 2.0 + pose.focal_px * (d @ down) / zc], axis=1)


# ------------------------------------------------------------------------------------- texture

def _hash(ix: np.ndarray, iy: np.ndarray, seed: int) -> np.ndarray:
    h = (ix.astype(np.int64) * 73856093) ^ (iy.astype(np.int64) * 19349663) ^ (seed * 83492791 + 12345)
    h = (h ^ (h >> 13)) * 1274126177
    h = h ^ (h >> 16)
    return (h & 0xFFFF).astype(np.float64) / 65535.0


def _value_noise(x: np.ndarray, y: np.ndarray, cell: float, seed: int) -> np.ndarray:
    gx, gy = x / cell, y / cell
    ix, iy = np.floor(gx), np.floor(gy)
    fx, fy = gx - ix, gy - iy
    fx, fy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
    a, b = _hash(ix, iy, seed), _hash(ix + 1, iy, seed)
    c, d = _hash(ix, iy + 1, seed), _hash(ix + 1, iy + 1, seed)
    return (a * (1 - fx) + b * fx) * (1 - fy) + (c * (1 - fx) + d * fx) * fy - 0.5


def reach(s: GroundShape) -> float:
    """Half-width (m) of a square about the centre that holds the whole shape, whatever its angle."""
    return s.size_m * {"edge": 1.9, "stripes": 1.4, "l_corner": 1.45}.get(s.kind, 0.75 * math.sqrt(2)) + 0.05


def ground_value(scene: Scene, x: np.ndarray, y: np.ndarray, shapes: bool = True) -> np.ndarray:
    """Grey level of the ground at (x, y) metres (targets and distractors included unless ``shapes`` is False)."""
    lx, ly = x - 600000.0, y - 5000000.0  # keep the lattice indices small
    out = 120.0 + 14.0 * _value_noise(lx, ly, 7.0, scene.seed) + 10.0 * _value_noise(lx, ly, 1.3, scene.seed + 1)
    out += 16.0 * _value_noise(lx, ly, 0.06, scene.seed + 2)
    if shapes:
        paint_shapes(scene, x, y, out)
    return out


def paint_shapes(scene: Scene, x: np.ndarray, y: np.ndarray, out: np.ndarray) -> None:
    """Paint the scene's targets and distractors over the ground values ``out`` at (x, y) metres, in place."""
    for s in scene.shapes:
        r = reach(s)
        near = (np.abs(x - s.x) < r) & (np.abs(y - s.y) < r)
        if not near.any():
            continue
        a = math.radians(s.angle_deg)
        dx, dy = x[near] - s.x, -(y[near] - s.y)  # v runs south, as image rows do in a north-up view
        u = math.cos(a) * dx + math.sin(a) * dy
        v = -math.sin(a) * dx + math.cos(a) * dy
        covered, val = shape_value(Shape(s.kind, 0.0, 0.0, s.size_m), u, v)
        sub = out[near]
        sub[covered] = val[covered]
        out[near] = sub


# ------------------------------------------------------------------------------------ rendering


def supersampled(img: np.ndarray, sample, x0: int, x1: int, y0: int, y1: int, ss: int,
                 budget: Optional[int] = None) -> None:
    """Fill ``img[y0:y1, x0:x1]`` with the mean of ``sample(u, v)`` over ss x ss points per pixel (pixel
    coordinates, corners at integers), in strips of rows of at most ``budget`` samples (None: one strip).
    Both renderers (this one and synthetic_block_ground) draw the ground and every shape with it."""
    offs = (np.arange(ss) + 0.5) / ss
    uu = (np.arange(x0, x1)[:, None] + offs[None, :]).reshape(-1)
    strip = y1 - y0 if budget is None else max(1, budget // ((x1 - x0) * ss * ss))
    for r0 in range(y0, y1, strip):
        r1 = min(y1, r0 + strip)
        vv = (np.arange(r0, r1)[:, None] + offs[None, :]).reshape(-1)
        gv, gu = np.meshgrid(vv, uu, indexing="ij")
        img[r0:r1, x0:x1] = sample(gu.ravel(), gv.ravel()).reshape(r1 - r0, ss, x1 - x0, ss).mean(axis=(1, 3))

def render(scene: Scene, pose: TruePose, supersample: int = 2, target_supersample: int = 8, blur_sigma: float = 0.6,
           noise_sigma: float = 2.0) -> np.ndarray:
    """The frame as a float grey image (rows, cols), 0-255, before JPEG."""
    yaw = grid_yaw(scene.crs, pose.x, pose.y, pose.yaw_deg)
    right, down, forward = look_vectors(yaw, pose.pitch_deg, pose.roll_deg)
    centre = np.array([pose.x, pose.y, pose.z])
    w, h, f = pose.width, pose.height, pose.focal_px

    def sample(u: np.ndarray, v: np.ndarray, shapes: bool = True) -> np.ndarray:
        d = forward[None, :] + ((u - w / 2.0) / f)[:, None] * right[None, :] + ((v - h / 2.0) / f)[:, None] * down[None, :]
        t = (scene.ground_z - centre[2]) / d[:, 2]
        gx, gy = centre[0] + t * d[:, 0], centre[1] + t * d[:, 1]
        return np.where(t > 0, ground_value(scene, gx, gy, shapes), 0.0)

    img = np.empty((h, w))
    supersampled(img, lambda u, v: sample(u, v, shapes=False), 0, w, 0, h, supersample, 250000)
    # Targets and distractors again with fine supersampling: exact anti-aliased edges and centres.
    for s in scene.shapes:
        ss = target_supersample if s.kind not in DISTRACTORS else max(2, target_supersample // 2)
        r = reach(s)
        corners = np.array([[s.x + dx * r, s.y + dy * r, scene.ground_z] for dx in (-1, 1) for dy in (-1, 1)])
        uv = project(pose, yaw, corners)
        if not np.isfinite(uv).all():
            continue
        x0, y0 = int(max(0, math.floor(uv[:, 0].min()) - 1)), int(max(0, math.floor(uv[:, 1].min()) - 1))
        x1, y1 = int(min(w, math.ceil(uv[:, 0].max()) + 1)), int(min(h, math.ceil(uv[:, 1].max()) + 1))
        if x0 >= x1 or y0 >= y1:
            continue
        supersampled(img, sample, x0, x1, y0, y1, ss)
    if blur_sigma > 0:
        img = cv2.GaussianBlur(img, (0, 0), blur_sigma)
    rng = np.random.default_rng((scene.seed, int(pose.x * 100) % 100000, int(pose.y * 100) % 100000))
    img = img + rng.normal(0.0, noise_sigma, img.shape)
    return np.clip(img, 0, 255)


def truth(scene: Scene, pose: TruePose, margin_m: float = 0.6) -> Dict[str, Tuple[float, float]]:
    """GCP name -> true pixel of every GCP whose target (with ``margin_m`` of ground around it) is inside."""
    yaw = grid_yaw(scene.crs, pose.x, pose.y, pose.yaw_deg)
    out = {}
    for s in scene.gcps:
        reach = s.size_m / 2.0 + margin_m
        pts = np.array([[s.x, s.y, scene.ground_z]] + [[s.x + dx * reach, s.y + dy * reach, scene.ground_z]
                                                      for dx in (-1, 1) for dy in (-1, 1)])
        uv = project(pose, yaw, pts)
        if np.isfinite(uv).all() and (uv[:, 0] >= 0).all() and (uv[:, 0] <= pose.width).all() \
                and (uv[:, 1] >= 0).all() and (uv[:, 1] <= pose.height).all():
            out[s.name] = (float(uv[0, 0]), float(uv[0, 1]))
    return out


# ---------------------------------------------------------------------------------- tags, files

def _rational(value: float, denominator: int = 10000):
    return IFDRational(int(round(value * denominator)), denominator)


def _dms(deg: float):
    deg = abs(deg)
    d = int(deg)
    m = int((deg - d) * 60)
    s = (deg - d - m / 60.0) * 3600.0
    return (_rational(d, 1), _rational(m, 1), _rational(s, 1000000))


def dji_xmp(values: Dict[str, float], as_elements: bool = False) -> bytes:
    """A DJI-style XMP packet: ``drone-dji:`` values as rdf:Description attributes (or elements)."""
    if as_elements:
        body = "".join(f"<drone-dji:{k}>{v:+.6f}</drone-dji:{k}>" for k, v in values.items())
        desc = f'<rdf:Description rdf:about="DJI Meta Data" xmlns:drone-dji="http://www.dji.com/drone-dji/1.0/">{body}</rdf:Description>'
    else:
        attrs = " ".join(f'drone-dji:{k}="{v:+.6f}"' for k, v in values.items())
        desc = f'<rdf:Description rdf:about="DJI Meta Data" xmlns:drone-dji="http://www.dji.com/drone-dji/1.0/" {attrs}/>'
    xml = ('<?xpacket begin="\ufeff" id="W5M0MpCehiHzreSzNTczkc9d"?>'
           '<x:xmpmeta xmlns:x="adobe:ns:meta/"><rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#">'
           f'{desc}</rdf:RDF></x:xmpmeta><?xpacket end="w"?>')
    return xml.encode("utf-8")


def insert_xmp(jpeg: bytes, packet: bytes) -> bytes:
    """A JPEG with an XMP APP1 segment inserted after its leading APP0/APP1 segments."""
    assert jpeg[:2] == b"\xff\xd8", "not a JPEG"
    payload = XMP_HEADER + packet
    if len(payload) + 2 > 0xFFFF:
        raise ValueError("XMP packet too large for one APP1 segment")
    pos = 2
    while jpeg[pos] == 0xFF and jpeg[pos + 1] in (0xE0, 0xE1):
        pos += 2 + int.from_bytes(jpeg[pos + 2:pos + 4], "big")
    segment = b"\xff\xe1" + (len(payload) + 2).to_bytes(2, "big") + payload
    return jpeg[:pos] + segment + jpeg[pos:]


@dataclass(frozen=True)
class TagOptions:
    """Which tags a frame carries (to test every pose source and every missing piece)."""

    gps: bool = True
    gimbal: bool = True  # XMP GimbalYaw/Pitch/RollDegree
    flight_yaw: bool = True  # XMP FlightYawDegree
    img_direction: bool = False  # EXIF GPSImgDirection
    relative_altitude: bool = True
    absolute_altitude: bool = True
    gps_altitude: bool = True
    focal_plane: bool = True  # FocalLength + FocalPlaneXResolution
    focal_35mm: bool = True
    xmp_as_elements: bool = False
    orientation: int = 1
    absolute_offset_m: float = 0.0  # added to the absolute altitudes (another vertical datum)
    takeoff_z: Optional[float] = None  # RelativeAltitude = z - takeoff_z (default: the ground height)
    sensor_width_mm: float = 13.2


def grey_image(grey: np.ndarray, colour: bool = True) -> Image.Image:
    """A rendered grey frame as a camera's image: a mild sand tint in RGB, or grey."""
    if colour:
        tint = np.clip((grey - 120.0) / 100.0, -1, 1)
        rgb = np.stack([grey * (0.92 + 0.08 * tint), grey, grey * (0.85 + 0.15 * tint)], axis=-1)
        return Image.fromarray(np.clip(np.round(rgb), 0, 255).astype(np.uint8), "RGB")
    return Image.fromarray(np.clip(np.round(grey), 0, 255).astype(np.uint8), "L")


def write_frame(path: str, scene: Scene, pose: TruePose, error: PoseError = PoseError(),
                tags: TagOptions = TagOptions(), quality: int = 92, colour: bool = True, **render_kw) -> Frame:
    """Render ``pose`` and write it to ``path`` (.jpg or .tif) with the tags of the *written* pose."""
    grey = render(scene, pose, **render_kw)
    img = grey_image(grey, colour)
    written = TruePose(pose.x + error.dx_m, pose.y + error.dy_m, pose.z + error.dz_m, pose.yaw_deg + error.dyaw_deg,
                       pose.pitch_deg + error.dpitch_deg, pose.roll_deg + error.droll_deg, pose.focal_px,
                       pose.width, pose.height)
    to_geo = Transformer.from_crs(CRS.from_user_input(scene.crs), CRS.from_epsg(4326), always_xy=True)
    lon, lat = to_geo.transform(written.x, written.y)
    exif = Image.Exif()
    exif[0x010F], exif[0x0110], exif[0x0112] = "DJI", "SYNTH20", int(tags.orientation)
    absolute = written.z + tags.absolute_offset_m
    if tags.gps:
        gps = {0: b"\x02\x03\x00\x00", 1: "N" if lat >= 0 else "S", 2: _dms(lat), 3: "E" if lon >= 0 else "W",
               4: _dms(lon)}
        if tags.gps_altitude:
            gps.update({5: b"\x00" if absolute >= 0 else b"\x01", 6: _rational(abs(absolute), 1000)})
        if tags.img_direction:
            gps.update({16: "T", 17: _rational(written.yaw_deg % 360.0, 100)})
        exif[0x8825] = gps
    ex = {}
    focal_mm = pose.focal_px * tags.sensor_width_mm / pose.width
    if tags.focal_plane:
        ex.update({0x920A: _rational(focal_mm, 10000), 0xA20E: _rational(pose.width / tags.sensor_width_mm * 10.0, 10000),
                   0xA210: 3, 0xA002: pose.width, 0xA003: pose.height})
    if tags.focal_35mm:
        ex[0xA405] = int(round(pose.focal_px * 43.27 / math.hypot(pose.width, pose.height)))
    if ex:
        exif[0x8769] = ex
    values = {}
    if tags.absolute_altitude:
        values["AbsoluteAltitude"] = absolute
    if tags.relative_altitude:
        values["RelativeAltitude"] = written.z - (tags.takeoff_z if tags.takeoff_z is not None else scene.ground_z)
    if tags.gimbal:
        values.update(GimbalRollDegree=written.roll_deg, GimbalYawDegree=written.yaw_deg,
                      GimbalPitchDegree=written.pitch_deg)
    if tags.flight_yaw:
        values.update(FlightRollDegree=0.0, FlightYawDegree=written.yaw_deg, FlightPitchDegree=0.0)
    packet = dji_xmp(values, tags.xmp_as_elements) if values else None
    if path.lower().endswith((".tif", ".tiff")):
        if packet:
            exif[700] = packet  # TIFF keeps XMP in tag 700 of IFD0
        img.save(path, "TIFF", exif=exif.tobytes())  # uncompressed: Pillow's libtiff path drops the GPS IFD
    else:
        buf = io.BytesIO()
        img.save(buf, "JPEG", quality=quality, exif=exif.tobytes())
        data = buf.getvalue()
        if packet:
            data = insert_xmp(data, packet)
        with open(path, "wb") as fh:
            fh.write(data)
    yaw = grid_yaw(scene.crs, pose.x, pose.y, pose.yaw_deg)
    family = scene.gcps[0].kind.split(":")[0] if scene.gcps else None  # a coded marker's dictionary
    decoys = [s for s in scene.shapes if s.name is None and s.kind.split(":")[0] == family]
    dec_uv = project(pose, yaw, np.array([[s.x, s.y, scene.ground_z] for s in decoys]).reshape(-1, 3))
    inside = [tuple(map(float, p)) for p in dec_uv
              if np.isfinite(p).all() and 0 <= p[0] <= pose.width and 0 <= p[1] <= pose.height]
    return Frame(path, pose, written, truth(scene, pose), inside)


def write_survey(path: str, scene: Scene, heights: bool = True) -> None:
    """The scene's GCPs as a survey CSV (name, easting, northing, height)."""
    lines = ["name,easting,northing,height" if heights else "name,easting,northing"]
    for s in scene.gcps:
        lines.append(f"{s.name},{s.x:.4f},{s.y:.4f},{scene.ground_z:.4f}" if heights else f"{s.name},{s.x:.4f},{s.y:.4f}")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")


def flight(scene: Scene, centre: Tuple[float, float], height_m: float, focal_px: float, width: int, height: int,
           rows: int = 2, cols: int = 3, step_m: Tuple[float, float] = (15.0, 12.0), yaw_deg: float = 0.0,
           pitches: Sequence[float] = (-90.0,), seed: int = 0) -> List[TruePose]:
    """True poses of a small lawnmower block over ``centre`` (serpentine, yaw turning 180 deg per line)."""
    rng = np.random.default_rng(seed)
    poses = []
    for j in range(rows):
        for i in range(cols):
            ii = i if j % 2 == 0 else cols - 1 - i
            x = centre[0] + (ii - (cols - 1) / 2.0) * step_m[0]
            y = centre[1] + (j - (rows - 1) / 2.0) * step_m[1]
            yaw = (yaw_deg + (180.0 if j % 2 else 0.0) + rng.uniform(-3, 3)) % 360.0
            pitch = pitches[len(poses) % len(pitches)]
            poses.append(TruePose(float(x), float(y), scene.ground_z + height_m, float(yaw), float(pitch),
                                  float(rng.uniform(-1, 1)), focal_px, width, height))
    return poses
