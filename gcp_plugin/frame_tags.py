"""What a raw drone frame says about its camera: EXIF and DJI XMP tags, read with Pillow.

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
    the larger fallback uncertainties of :class:`camera.PoseUncertainty`. No heading at all: the frame
    is refused with the reason.

Focal length in pixels
    FocalLength (mm) x FocalPlaneXResolution (px per unit: FocalPlaneResolutionUnit 2 inch,
    3 cm, 4 mm) when both are present and the resolution refers to this image's width (the
    Exif pixel width, when written, equals the stored width); else FocalLengthIn35mmFilm x the
    image diagonal in px / 43.27 mm (35 mm equivalence is by the diagonal).

:func:`read_pose` gives a :class:`FramePose`, which :mod:`camera` places (rotation, pinhole
camera, uncertainty windows); :func:`list_frames` lists the frame files of files and folders.
"""

import math
import os
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import Dict, Optional, Sequence, Tuple

from PIL import Image, UnidentifiedImageError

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


def _lat_lon(gps) -> Tuple[Optional[float], Optional[float]]:
    """(lat, lon) of an EXIF GPS IFD, (None, None) when absent or out of range."""
    lat, lon = _dms(gps.get(_LAT), gps.get(_LAT_REF)), _dms(gps.get(_LON), gps.get(_LON_REF))
    if lat is None or lon is None or not (-90 <= lat <= 90 and -180 <= lon <= 180):
        return None, None
    return lat, lon


def read_position(path: str) -> Optional[Tuple[float, float]]:
    """(lon, lat) of a frame's GPS tags, or None (no tags, unreadable): a rough geotag for frames
    whose tags give no full pose (no heading, no focal length)."""
    try:
        with Image.open(path) as img:
            lat, lon = _lat_lon(img.getexif().get_ifd(_GPS_IFD))
    except Exception:  # no EXIF, a damaged block: no geotag, the frame is named without one
        return None
    return None if lat is None else (float(lon), float(lat))


def read_pose(path: str) -> FramePose:
    """The pose a frame declares; raises :class:`InputError` naming the file and what is missing."""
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
    lat, lon = _lat_lon(gps)
    if lat is None or lon is None:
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
    out = []
    for s in sources:
        s = str(s)
        if os.path.isdir(s):
            out.extend(os.path.join(s, n) for n in sorted(os.listdir(s))
                       if n.lower().endswith(FRAME_SUFFIXES) and not n.startswith("."))
        else:
            out.append(s)
    return list(dict.fromkeys(out))
