"""Georeference: pixel -> raster CRS (affine) -> target CRS (pyproj), and the choice of target CRS."""

import math
from dataclasses import dataclass
from typing import Dict, Optional, Tuple

import numpy as np
from pyproj import CRS, Proj, Transformer
from pyproj.aoi import AreaOfInterest
from pyproj.database import query_utm_crs_info
from pyproj.exceptions import CRSError, ProjError

from .errors import CrsError
from .io import RasterInfo
from .projdata import ensure_proj_data


def parse_crs(text: str, what: str = "CRS"):
    """A pyproj CRS from user input ('EPSG:32633', '32633', WKT, PROJ string)."""
    ensure_proj_data()
    value = str(text).strip()
    if value.isdigit():
        value = f"EPSG:{value}"
    try:
        return CRS.from_user_input(value)
    except CRSError:
        raise CrsError(f"{what} '{text}' is not a known coordinate reference system") from None


def crs_label(crs) -> str:
    """'EPSG:n' when the CRS has a code, else its WKT."""
    epsg = crs.to_epsg()
    return f"EPSG:{epsg}" if epsg else crs.to_wkt()


def _short_label(crs) -> str:
    """'EPSG:n', else the CRS's name: short enough for a one-line message."""
    epsg = crs.to_epsg()
    return f"EPSG:{epsg}" if epsg else f"'{crs.name}'"


def utm_crs_for(lon: float, lat: float, datum_crs=None):
    """The UTM zone CRS at (lon, lat), in the datum of ``datum_crs`` when PROJ knows one, else WGS 84."""
    lon = ((lon + 180.0) % 360.0) - 180.0
    zone = min(60, int(math.floor((lon + 180.0) / 6.0)) + 1)
    north = lat >= 0
    if datum_crs is not None:
        try:
            # UTM CRS names start with the short name of their geodetic CRS ("ETRS89 / UTM zone 33N"),
            # and pyproj matches datum_name against those names; the datum's long name matches none.
            datum = datum_crs.name
            if datum and "WGS 84" not in datum and "World Geodetic System 1984" not in datum:
                wanted = f"{datum} / UTM zone {zone}{'N' if north else 'S'}"
                for info in query_utm_crs_info(
                    datum_name=datum, area_of_interest=AreaOfInterest(lon, lat, lon, lat)
                ):
                    if info.name == wanted:
                        return CRS.from_authority(info.auth_name, info.code)
        except Exception:  # the database may not know this datum: fall back to WGS 84
            pass
    return CRS.from_epsg((32600 if north else 32700) + zone)


def _from_database(crs):
    """The database definition of ``crs`` when it has an exact code, else ``crs`` itself.

    A raster's CRS arrives as WKT without an area of use; the gate needs that area.
    """
    if crs.area_of_use is not None:
        return crs
    try:
        auth = crs.to_authority(min_confidence=100)
        known = CRS.from_authority(*auth) if auth else None
    except CRSError:
        return crs
    return known if known is not None and known.equals(crs, ignore_axis_order=True) else crs


def transform_arrays(transformer, x: np.ndarray, y: np.ndarray):
    """``transformer.transform`` on arrays of any size, arrays back. A one-element array goes in as
    a scalar: pyproj would otherwise convert it to one itself, which numpy 2 deprecates."""
    x, y = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    if x.size == 1:
        tx, ty = transformer.transform(float(x.ravel()[0]), float(y.ravel()[0]))
        return np.full(x.shape, tx, dtype=np.float64), np.full(y.shape, ty, dtype=np.float64)
    tx, ty = transformer.transform(x, y)
    return np.asarray(tx, dtype=np.float64), np.asarray(ty, dtype=np.float64)


class TransformerCache:
    """One pyproj Transformer per (source, target) pair for a whole run."""

    def __init__(self):
        self._cache: Dict[Tuple[str, str], object] = {}

    def get(self, src, dst):
        key = (src.to_wkt(), dst.to_wkt())
        if key not in self._cache:
            self._cache[key] = Transformer.from_crs(src, dst, always_xy=True)
        return self._cache[key]


# A projected CRS whose scale differs from 1 by more than this at a raster's centre does not measure
# ground metres (Web Mercator: 1.56 at 50 deg N); UTM stays within 0.1 % inside its zones.
SCALE_TOLERANCE = 0.005


def scale_factor(crs, x: float, y: float) -> Optional[float]:
    """The point scale (projected units per ground metre: the larger of the meridional and the
    parallel scale) of the projected ``crs`` at its coordinates (x, y); None when PROJ cannot say."""
    try:
        proj = Proj(crs)
        lon, lat = proj(x, y, inverse=True)
        factors = proj.get_factors(lon, lat)
        k = max(float(factors.meridional_scale), float(factors.parallel_scale), key=lambda v: abs(v - 1.0))
    except Exception:  # an exotic CRS PROJ cannot take apart: no statement rather than a wrong one
        return None
    return k if math.isfinite(k) and k > 0 else None


def metric_true(crs, x: float, y: float) -> Tuple[bool, Optional[float]]:
    """(whether distances in the projected ``crs`` at (x, y) are ground metres within
    SCALE_TOLERANCE, and its scale there). A CRS whose unit is not the metre never is."""
    unit = crs.axis_info[0].unit_name if crs.axis_info else "metre"
    k = scale_factor(crs, x, y)
    if unit not in ("metre", "meter"):
        return False, k
    return (k is None or abs(k - 1.0) <= SCALE_TOLERANCE), k


def _scale_text(crs, k: Optional[float]) -> str:
    unit = crs.axis_info[0].unit_name if crs.axis_info else "unknown"
    if unit not in ("metre", "meter"):
        return f"its unit is the {unit}"
    return f"{k:.4g} of its units per ground metre" if k else "scale unknown"


@dataclass
class Georef:
    """How one raster's pixels map to the target CRS. ``note``: what the audit should know of the
    choice (a target CRS that does not measure ground metres), or None."""

    source_crs: object  # pyproj CRS
    target_crs: object  # pyproj CRS
    affine: Tuple[float, float, float, float, float, float]
    to_target: object
    to_lonlat: object
    note: Optional[str] = None

    @property
    def source_label(self) -> str:
        return crs_label(self.source_crs)

    @property
    def target_label(self) -> str:
        return crs_label(self.target_crs)

    def pixel_to_source(self, px: np.ndarray, py: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        a, b, c, d, e, f = self.affine
        return a * px + b * py + c, d * px + e * py + f

    def source_to_pixel(self, x: np.ndarray, y: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
        a, b, c, d, e, f = self.affine
        det = a * e - b * d
        x = np.asarray(x, dtype=np.float64) - c
        y = np.asarray(y, dtype=np.float64) - f
        return (e * x - b * y) / det, (-d * x + a * y) / det

    def pixel_to_target(self, px, py):
        """Projected (target CRS) and geographic (lon, lat on WGS 84) coordinates of pixel positions."""
        sx, sy = self.pixel_to_source(np.asarray(px, dtype=np.float64), np.asarray(py, dtype=np.float64))
        tx, ty = transform_arrays(self.to_target, sx, sy)
        lon, lat = transform_arrays(self.to_lonlat, sx, sy)
        return tx, ty, lon, lat

    def ground_sample_distance(self, px: float, py: float) -> float:
        """Metres on the ground (target CRS) per pixel at pixel (px, py), mean of both axes."""
        tx, ty, _, _ = self.pixel_to_target(np.array([px, px + 1.0, px]), np.array([py, py, py + 1.0]))
        return float((np.hypot(tx[1] - tx[0], ty[1] - ty[0]) + np.hypot(tx[2] - tx[0], ty[2] - ty[0])) / 2.0)

    def in_area_of_use(self, lon, lat) -> np.ndarray:
        """True where (lon, lat) lies inside the target CRS's area of use (antimeridian-aware)."""
        lon = np.asarray(lon, dtype=np.float64)
        lat = np.asarray(lat, dtype=np.float64)
        ok = np.isfinite(lon) & np.isfinite(lat)
        area = self.target_crs.area_of_use
        if area is None:
            return ok
        west, south, east, north = area.bounds
        in_lat = (lat >= south) & (lat <= north)
        if west <= east:
            in_lon = (lon >= west) & (lon <= east)
        else:
            in_lon = (lon >= west) | (lon <= east)
        return ok & in_lat & in_lon


def build_georef(info: RasterInfo, target_crs: Optional[str], cache: TransformerCache) -> Georef:
    """The georeference of a georeferenced raster, with the target CRS chosen or checked.

    The target is ``target_crs`` when given, else the raster's CRS when it is projected and
    measures ground metres (:func:`metric_true` at the raster's centre), else the UTM zone at the
    raster's centre: a raster in Web Mercator (EPSG:3857) gets its UTM zone, so that residuals,
    the match radius and the residual budget are ground metres, and ``note`` says so. A given
    target that does not measure ground metres is kept, with a ``note`` giving its scale. A
    geographic target is refused: markers need metres.
    """
    ensure_proj_data()
    try:
        source = _from_database(CRS.from_wkt(info.crs_wkt))
    except ProjError:
        raise CrsError(f"{info.path}: the raster's CRS is not understood by PROJ") from None
    if target_crs:
        target = parse_crs(target_crs, "target CRS")
        if not target.is_projected:
            raise CrsError(
                f"target CRS {target_crs} is geographic (degrees); choose a projected CRS such as a UTM zone"
            )
    else:
        target = None
    a, b, c, d, e, f = info.transform
    cx, cy = info.width / 2.0, info.height / 2.0
    sx, sy = a * cx + b * cy + c, d * cx + e * cy + f
    note = None
    try:
        if target is not None:
            true, k = metric_true(target, *cache.get(source, target).transform(sx, sy))
            if not true:
                note = (f"{info.path}: target CRS {_short_label(target)} does not measure ground metres here "
                        f"({_scale_text(target, k)}); residuals, the match radius and the residual budget are in "
                        f"its units; leave the target CRS empty to work in the UTM zone")
        elif source.is_projected:
            true, k = metric_true(source, sx, sy)
            if true:
                target = source
            else:
                note = (f"{info.path}: the raster's CRS {_short_label(source)} does not measure ground metres "
                        f"({_scale_text(source, k)}); markers, residuals, the match radius and the residual "
                        f"budget are in the UTM zone at its centre ({{utm}}), in ground metres")
        if target is None:
            to_ll = cache.get(source, CRS.from_epsg(4326))
            lon, lat = to_ll.transform(sx, sy)
            if not (math.isfinite(lon) and math.isfinite(lat)):
                raise CrsError(f"{info.path}: the raster's centre has no geographic position in its CRS")
            target = utm_crs_for(lon, lat, source.geodetic_crs)
        to_target = cache.get(source, target)
        to_lonlat = cache.get(source, CRS.from_epsg(4326))
    except ProjError as exc:
        # A damaged or exotic CRS PROJ can parse but not transform (seen with corrupted GeoTIFF keys).
        reason = str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__
        raise CrsError(f"{info.path}: the raster's CRS {_short_label(source)} cannot be transformed by PROJ "
                       f"({reason})") from None
    if note is not None:
        note = note.replace("{utm}", _short_label(target))
    return Georef(source, target, info.transform, to_target, to_lonlat, note)


def mixed_crs_warning(path: str, georef: Georef, first_path: str, first_crs) -> str:
    """The warning for a raster of a batch whose CRS is not that of the raster that chose the run's
    target CRS (none was given): its markers are reprojected into that target, which a surveyor
    may not expect, so the log and the audit name both files and CRSs."""
    return (f"{path}: its CRS {_short_label(georef.source_crs)} is not that of {first_path} "
            f"({_short_label(first_crs)}), which chose the run's target CRS {_short_label(georef.target_crs)}; "
            f"its markers are reprojected into {_short_label(georef.target_crs)} (one run, one target CRS: set "
            f"the target CRS to choose it, or run each CRS on its own)")
