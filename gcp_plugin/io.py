"""Windowed raster reading: the tile plan, raster metadata, and tiles turned into matching images.

No function here holds a whole raster: a tile is at most ``chunk_size`` square, and every call
that reads pixels opens its own dataset handle, so tiles can be read from several threads.
"""

import hashlib
import os
import warnings
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np
import rasterio
from rasterio.enums import ColorInterp, MaskFlags
from rasterio.errors import CRSError, NotGeoreferencedWarning, RasterioIOError
from rasterio.windows import Window

from .errors import InputError
from .opencv import cv2


@dataclass(frozen=True)
class Tile:
    """A window of the raster in pixel indices: columns ``col..col+width``, rows ``row..row+height``."""

    index: int
    col: int
    row: int
    width: int
    height: int


def _starts(size: int, chunk: int, step: int) -> List[int]:
    starts = [0]
    while starts[-1] + chunk < size:
        starts.append(starts[-1] + step)
    return starts


def plan_tiles(width: int, height: int, chunk_size: int, overlap: int) -> List[Tile]:
    """Tiles of ``chunk_size`` with ``overlap`` between neighbours, edge tiles clipped.

    Any square of side ``overlap`` or less lies whole inside at least one tile, so a target
    whose footprint fits the overlap is never cut at a seam.
    """
    if chunk_size <= 0:
        raise InputError(f"chunk_size must be positive, got {chunk_size}")
    if not 0 <= overlap < chunk_size:
        raise InputError(f"overlap must be at least 0 and smaller than chunk_size ({chunk_size}), got {overlap}")
    step = chunk_size - overlap
    tiles = []
    for row in _starts(height, chunk_size, step):
        for col in _starts(width, chunk_size, step):
            tiles.append(
                Tile(len(tiles), col, row, min(chunk_size, width - col), min(chunk_size, height - row))
            )
    return tiles


@dataclass
class RasterInfo:
    """What the engine needs to know about a raster before reading pixels."""

    path: str
    width: int
    height: int
    count: int
    dtype: str
    crs_wkt: Optional[str]
    crs_string: Optional[str]
    transform: Tuple[float, float, float, float, float, float]
    georeferenced: bool
    why_not_georeferenced: Optional[str]
    overviews: Tuple[int, ...] = ()  # decimation factors of the raster's overviews (GeoTIFF: internal or .ovr)


def first_line(exc: BaseException, default: str = "") -> str:
    text = str(exc).strip()
    return text.splitlines()[0] if text else (default or type(exc).__name__)


# GDAL's block cache defaults to 5 % of RAM; tiles are read once, so a small cache loses nothing and
# keeps the process's memory bounded (it takes effect when this process is the first to read a raster).
GDAL_CACHE_MB = 128


def _gdal_env():
    """A rasterio environment for the current thread: GDAL's messages go to Python logging, and
    GDAL's block cache is bounded (GDAL_CACHE_MB).

    Without one, GDAL reports errors of a dataset read (a truncated or corrupt tile, say) with its
    default handler, straight to the process's stderr, and from worker threads too (GDAL's error
    handlers are per thread). The engine reports such a failure itself, once, naming the file.
    """
    return rasterio.Env(GDAL_CACHEMAX=GDAL_CACHE_MB)


def _open(path: str):
    if not os.path.exists(path):
        raise InputError(f"{path}: file not found")
    if os.path.isdir(path):
        raise InputError(f"{path}: is a folder, not a raster file")
    if os.path.getsize(path) == 0:
        raise InputError(f"{path}: file is empty (0 bytes)")
    # Not being georeferenced is reported by the engine itself (reason no_georeference). The filter
    # is set once, globally: catch_warnings() is not thread-safe and tiles are read in threads.
    warnings.filterwarnings("ignore", category=NotGeoreferencedWarning)
    try:
        return rasterio.open(path)
    except RasterioIOError as exc:
        raise InputError(f"{path}: cannot be read as a raster ({first_line(exc, 'not a readable raster')})") from None


def raster_info(path: str) -> RasterInfo:
    """Open ``path`` only for its metadata; raise :class:`InputError` naming the file when it is unusable."""
    with _gdal_env():
        return _raster_info(path)


def _raster_info(path: str) -> RasterInfo:
    with _open(path) as src:
        if src.width < 1 or src.height < 1 or src.count < 1:
            raise InputError(f"{path}: raster has no pixels or no bands")
        t = src.transform
        try:
            crs = src.crs
            crs_wkt = crs.to_wkt() if crs is not None else None
            epsg = crs.to_epsg() if crs is not None else None
        except CRSError as exc:
            raise InputError(f"{path}: its CRS cannot be read ({first_line(exc)})") from None
        why = None
        if crs is None:
            why = "no CRS"
        elif t.is_identity:
            why = "identity geotransform (no georeferencing)"
        elif abs(t.a * t.e - t.b * t.d) < 1e-300:
            why = "degenerate geotransform"
        crs_string = None
        if crs is not None:
            crs_string = f"EPSG:{epsg}" if epsg else crs_wkt
        return RasterInfo(
            path=path,
            width=src.width,
            height=src.height,
            count=src.count,
            dtype=src.dtypes[0],
            crs_wkt=crs_wkt,
            crs_string=crs_string,
            transform=(t.a, t.b, t.c, t.d, t.e, t.f),
            georeferenced=why is None,
            why_not_georeferenced=why,
            overviews=tuple(int(f) for f in src.overviews(1)),
        )


def _band_roles(src) -> Tuple[List[int], Optional[int]]:
    """1-based band indexes to turn into grey (R, G, B or one band), and the alpha band if any."""
    interp = list(src.colorinterp)
    alpha = next((i + 1 for i, c in enumerate(interp) if c == ColorInterp.alpha), None)
    rgb = [interp.index(c) + 1 for c in (ColorInterp.red, ColorInterp.green, ColorInterp.blue) if c in interp]
    if len(rgb) == 3:
        return rgb, alpha
    colour = [i for i in range(1, src.count + 1) if i != alpha]
    if len(colour) >= 3:
        return colour[:3], alpha
    return colour[:1] or [1], alpha


_LUMA = np.array([0.299, 0.587, 0.114], dtype=np.float32)


def read_tile(path: str, tile: Tile, factor: int = 1) -> Tuple[np.ndarray, np.ndarray]:
    """Read one tile as a float32 grey image (rows, cols) and a boolean valid-data mask.

    Colour is taken from the bands' colour interpretation (rasterio delivers RGB in
    band order, never BGR); a palette band is expanded through its colour table; nodata
    values, alpha and internal masks, and non-finite floats, are all marked invalid.
    Invalid pixels are filled with the mean of the valid ones so they add no edges.

    With ``factor`` > 1 the tile is read decimated by that factor (rounded up), which GDAL takes
    from the raster's overview of that factor when there is one (see :func:`overview_factor`).
    """
    with _gdal_env(), _open(path) as src:
        return _to_grey(*_read_bands(src, tile, factor))


def read_windows(path: str, tiles: Sequence[Tile]) -> List[Tuple[np.ndarray, np.ndarray]]:
    """Several full-resolution windows of one raster through one dataset handle (see read_tile)."""
    with _gdal_env(), _open(path) as src:
        return [_to_grey(*_read_bands(src, t, 1)) for t in tiles]


@dataclass
class Decimated:
    """A raster's colour bands and valid mask read whole, decimated by ``factor`` (:func:`read_decimated`)."""

    data: np.ndarray  # (bands, rows, cols)
    valid: np.ndarray
    factor: int
    width: int  # of the raster at full resolution
    height: int


def read_decimated(path: str, width: int, height: int, factor: int) -> Optional[Decimated]:
    """The whole raster read once decimated by ``factor`` (from its overview of that factor, as
    :func:`read_tile` reads a tile), so that the tiles are cut from it (:func:`decimated_tile`)
    instead of each decoding the file again (a JPEG frame's overview is decoded from its top for
    every window read). None when the sides are not multiples of ``factor``: a window's place on the
    overview is then not a whole pixel, and its read is resampled, not a cut."""
    if factor < 2 or width % factor or height % factor:
        return None
    with _gdal_env(), _open(path) as src:
        data, valid = _read_bands(src, Tile(0, 0, 0, width, height), factor)
    if data.shape[1:] != (height // factor, width // factor):
        return None
    return Decimated(data, valid, factor, width, height)


def decimated_tile(whole: Decimated, tile: Tile) -> Optional[Tuple[np.ndarray, np.ndarray]]:
    """``read_tile(path, tile, whole.factor)`` cut from ``whole``: the same grey image and mask (the
    mean fill of invalid pixels is the tile's own); None when the tile does not start on a whole
    decimated pixel or its side is not one (read it from the file then)."""
    f = whole.factor
    if tile.col % f or tile.row % f:
        return None
    if (tile.width % f and tile.col + tile.width != whole.width) or (tile.height % f and tile.row + tile.height != whole.height):
        return None
    r0, c0 = tile.row // f, tile.col // f
    r1, c1 = r0 + max(1, -(-tile.height // f)), c0 + max(1, -(-tile.width // f))
    return _to_grey(np.ascontiguousarray(whole.data[:, r0:r1, c0:c1]), whole.valid[r0:r1, c0:c1].copy())


def overview_factor(info: RasterInfo, finest_level: float) -> int:
    """The largest overview factor of ``info`` (2, 4, ...) no coarser than ``finest_level``, the
    decimation of the search's finest level; 1 when there is none (read full resolution)."""
    usable = [f for f in info.overviews if 2 <= f <= finest_level]
    return max(usable) if usable else 1


def _to_grey(data: np.ndarray, valid: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    if data.dtype.kind == "f":
        finite = np.all(np.isfinite(data), axis=0)
        valid &= finite
        if not finite.all():
            data = np.where(finite[None], data, 0)
    grey = _grey(data)
    if not valid.all():
        fill = float(grey[valid].mean()) if valid.any() else 0.0
        grey[~valid] = fill
    return grey, valid


def _grey(data: np.ndarray) -> np.ndarray:
    """One float32 grey band from (bands, rows, cols): Rec. 601 luma of the first three, or band 1."""
    if data.shape[0] < 3:
        return np.ascontiguousarray(data[0], dtype=np.float32)
    if data.dtype in (np.uint8, np.uint16, np.float32):  # OpenCV weights them without a float copy
        grey = cv2.addWeighted(data[0], float(_LUMA[0]), data[1], float(_LUMA[1]), 0.0, dtype=cv2.CV_32F)
        return cv2.scaleAdd(data[2].astype(np.float32), float(_LUMA[2]), grey)
    return np.tensordot(_LUMA, data[:3].astype(np.float32), axes=1).astype(np.float32)


def _read_bands(src, tile: Tile, factor: int = 1) -> Tuple[np.ndarray, np.ndarray]:
    """The tile's colour bands (palette expanded) and the mask of pixels valid in every band and
    alpha, decimated by ``factor`` (nearest: an overview of that factor is read as it is)."""
    window = Window(tile.col, tile.row, tile.width, tile.height)
    shape = None
    if factor > 1:
        shape = (max(1, -(-tile.height // factor)), max(1, -(-tile.width // factor)))
    bands, alpha = _band_roles(src)
    data = src.read(bands, window=window, out_shape=None if shape is None else (len(bands),) + shape)
    if all(src.mask_flag_enums[b - 1] == [MaskFlags.all_valid] for b in bands):
        valid = np.ones(data.shape[1:], dtype=bool)  # no nodata, mask or alpha: nothing to read
    else:
        valid = np.all(src.read_masks(bands, window=window, out_shape=None if shape is None else
                                      (len(bands),) + shape) > 0, axis=0)
    if alpha is not None:
        valid &= src.read(alpha, window=window, out_shape=shape) > 0
    if len(bands) == 1 and src.colorinterp[bands[0] - 1] == ColorInterp.palette:
        try:
            cmap = src.colormap(bands[0])
        except ValueError:
            cmap = None
        if cmap:
            lut = np.zeros((max(256, max(cmap) + 1), 3), dtype=np.float32)
            for k, rgba in cmap.items():
                lut[k] = rgba[:3]
            index = data[0].astype(np.int64)
            valid &= (index >= 0) & (index < len(lut))  # a value past the table has no colour
            data = np.moveaxis(lut[np.clip(index, 0, len(lut) - 1)], -1, 0)
    return data, valid


def file_sha256(path: str, block: int = 1 << 20) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(block), b""):
            h.update(chunk)
    return h.hexdigest()
