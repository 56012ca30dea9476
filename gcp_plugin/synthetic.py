"""Synthetic orthophotos with known ground truth, for the demo, the tests and the benchmarks.

Scenes are rendered in strips of rows, so a large raster never has to fit in memory. Targets
and distractors are anti-aliased by supersampling; their true centres are continuous pixel
coordinates in the engine's convention (0, 0 at the top-left corner of the top-left pixel).
The shapes are in :mod:`synthetic_shapes`, ordinary ground (grass, gravel, sand, asphalt) in
:mod:`synthetic_textures`, cast shadows in :mod:`synthetic_shadows` (``ground=`` and ``shadows=``
here take them); field layouts, cut templates and the scene presets are in :mod:`synthetic_ground`.
"""

import math
import warnings
from typing import List, Optional, Sequence, Tuple

import numpy as np
import rasterio
from rasterio.enums import ColorInterp
from rasterio.errors import NotGeoreferencedWarning
from rasterio.transform import Affine

from .opencv import cv2
from .synthetic_shadows import shade_rows
from .synthetic_shapes import DISTRACTOR_KINDS, Shape, draw_shapes
from .synthetic_textures import plain_ground, resolve_ground
from .targets import LIGHT_LEVEL as LIGHT
from .targets import render_target


def _render_rows(lo: int, hi: int, width: int, shapes: Sequence[Shape], seed: int, blur_sigma: float,
                 ground=None) -> np.ndarray:
    """Rows lo..hi of a scene (ground, shapes, optical blur), before sensor noise. ``ground``: None for
    the plain ground, or a :class:`synthetic_textures.Ground`."""
    if ground is None or ground.kind == "plain":
        block = plain_ground(np.arange(lo, hi), np.arange(width), seed if ground is None else ground.seed)
    else:
        block = ground.rows(lo, hi, width)
    draw_shapes(block, lo, [s for s in shapes if s.y + s.radius >= lo and s.y - s.radius <= hi])
    return cv2.GaussianBlur(block, (0, 0), blur_sigma) if blur_sigma > 0 else block


def _shade(r0: int, r1: int, width: int, shadows: Sequence) -> np.ndarray:
    """Brightness factors of rows r0..r1 under the given shadows (1 outside every shadow): half-plane
    edges (x, y, angle_deg) and :class:`synthetic_shadows.Shadow` objects (poles, people, trees, walls)."""
    out = np.ones((r1 - r0, width))
    cast = [s for s in shadows if hasattr(s, "shade")]
    edges = [s for s in shadows if not hasattr(s, "shade")]
    if cast:
        out = shade_rows(r0, r1, width, cast)
    if not edges:
        return out
    yy, xx = np.mgrid[r0:r1, 0:width] + 0.5
    for x, y, angle in edges:
        a = math.radians(angle)
        side = (xx - x) * math.sin(a) - (yy - y) * math.cos(a)  # > 0 left of the line's direction
        out *= 1.0 - 0.45 / (1.0 + np.exp(-np.clip(side / 1.5, -50.0, 50.0)))
    return out


def _jpeg(data: np.ndarray, quality: int) -> np.ndarray:
    """Bands (b, rows, cols) in 0..255 through a JPEG round trip."""
    img = np.clip(np.round(np.moveaxis(data, 0, -1)), 0, 255).astype(np.uint8)
    if img.shape[2] == 3:
        img = img[:, :, ::-1]  # OpenCV encodes BGR
    ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, int(quality)])
    out = cv2.imdecode(buf, cv2.IMREAD_UNCHANGED).astype(np.float64)
    if out.ndim == 2:
        return out[None]
    return np.moveaxis(out[:, :, ::-1], -1, 0)


def render_array(width: int, height: int, shapes: Sequence[Shape], seed: int = 0, noise_sigma: float = 2.0,
                 blur_sigma: float = 0.7, ground="plain", shadows: Sequence = ()) -> np.ndarray:
    """A small grey scene as a float32 array (for unit tests); large scenes go through render_orthophoto.
    ``ground`` and ``shadows`` as for :func:`render_orthophoto`."""
    img = _render_rows(0, height, width, shapes, seed, blur_sigma, _ground(ground, width, height, seed))
    if shadows:
        img = img * _shade(0, height, width, shadows)
    img = img + np.random.default_rng(seed + 1).normal(0, noise_sigma, img.shape)
    return np.clip(img, 0, 255).astype(np.float32)


def _ground(ground, width: int, height: int, seed: int):
    """None for today's plain ground, else a synthetic_textures.Ground (a name is made from the seed)."""
    if ground is None or (isinstance(ground, str) and ground == "plain"):
        return None
    return resolve_ground(ground, width, height, seed)


def layout(
    width: int, height: int, n_targets: int, n_distractors: int, size: float, seed: int = 0,
    max_angle_deg: float = 3.0, border: float = 0.0, spacing: Optional[float] = None, kind: str = "checker",
) -> Tuple[List[Shape], List[Shape]]:
    """Targets and distractors on a jittered grid, never overlapping each other or the edges."""
    rng = np.random.default_rng(seed)
    cell = spacing or size * 4.5
    margin = size * 2
    nx, ny = int((width - 2 * margin) // cell), int((height - 2 * margin) // cell)
    cells = [(i, j) for j in range(ny) for i in range(nx)]
    need = n_targets + n_distractors
    if need > len(cells):
        raise ValueError(f"{need} shapes do not fit a {width}x{height} raster at size {size}")
    chosen = rng.permutation(len(cells))[:need]
    jitter = max(0.0, (cell - 3.6 * size) / 2)
    shapes = []
    for k, idx in enumerate(chosen):
        i, j = cells[idx]
        x = margin + (i + 0.5) * cell + rng.uniform(-jitter, jitter) + rng.uniform(0, 1)
        y = margin + (j + 0.5) * cell + rng.uniform(-jitter, jitter) + rng.uniform(0, 1)
        if k < n_targets:
            shapes.append(Shape(kind, x, y, size, rng.uniform(-max_angle_deg, max_angle_deg), border))
        else:
            kind = DISTRACTOR_KINDS[(k - n_targets) % len(DISTRACTOR_KINDS)]
            shapes.append(Shape(kind, x, y, size * rng.uniform(0.8, 1.2), rng.uniform(0, 90)))
    return shapes[:n_targets], shapes[n_targets:]


def render_orthophoto(
    path: str,
    width: int,
    height: int,
    shapes: Sequence[Shape],
    crs: Optional[str] = "EPSG:32633",
    origin: Tuple[float, float] = (500000.0, 5000000.0),
    pixel_size: Tuple[float, float] = (0.02, 0.02),
    seed: int = 0,
    noise_sigma: float = 2.0,
    blur_sigma: float = 0.7,
    bands: int = 3,
    dtype: str = "uint8",
    nodata_box: Optional[Tuple[int, int, int, int]] = None,
    strip: int = 512,
    shadows: Sequence = (),
    jpeg_quality: Optional[int] = None,
    ground="plain",
) -> None:
    """Write a GeoTIFF (or a plain TIFF with ``crs=None``) showing ``shapes`` on textured ground.

    ``nodata_box`` (col0, row0, col1, row1) is written as nodata (0) / transparent. Each shadow
    (x, y, angle_deg) darkens the half-plane left of a line through (x, y) to 55 %, with a soft
    edge; a :class:`synthetic_shadows.Shadow` casts a pole's, a person's, a tree's or a wall's shadow.
    ``jpeg_quality`` passes every strip through JPEG compression (8-bit only). ``ground``: "plain"
    (a smooth field with fine grain, the default), a name of :data:`synthetic_textures.GROUNDS`
    ("grass", "gravel", "sand", "asphalt"; its look drawn from ``seed``) or a
    :class:`synthetic_textures.Ground`. Textured grounds and cast shadows are evaluated from global
    pixel coordinates: a row is the same whatever ``strip`` renders it.
    """
    rng = np.random.default_rng(seed + 1)
    ground = _ground(ground, width, height, seed)
    margin = int(4 * blur_sigma) + 2
    profile = dict(
        driver="GTiff", width=width, height=height, count=bands + (1 if nodata_box and bands == 3 else 0),
        dtype=dtype, tiled=True, blockxsize=256, blockysize=256, compress="deflate",
    )
    if crs is not None:
        profile["crs"] = crs
        profile["transform"] = Affine(pixel_size[0], 0, origin[0], 0, -pixel_size[1], origin[1])
    if nodata_box and bands == 1:
        profile["nodata"] = 0
    scale = 257.0 if dtype == "uint16" else (1.0 / 255.0 if dtype.startswith("float") else 1.0)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", NotGeoreferencedWarning)
        with rasterio.open(path, "w", **profile) as dst:
            for r0 in range(0, height, strip):
                r1 = min(height, r0 + strip)
                lo, hi = max(0, r0 - margin), min(height, r1 + margin)
                block = _render_rows(lo, hi, width, shapes, seed, blur_sigma, ground)[r0 - lo:r1 - lo]
                block = block * _shade(r0, r1, width, shadows)
                block = block + rng.normal(0, noise_sigma, block.shape)
                grey = np.clip(block, 1, 255)
                if bands == 3:
                    # slightly green ground; grey targets stay grey
                    tint = np.clip((grey - 120.0) / 100.0, -1, 1)
                    data = np.stack([grey * (0.92 + 0.08 * tint), grey, grey * (0.85 + 0.15 * tint)])
                    data = np.clip(data, 1, 255)
                else:
                    data = grey[None]
                if jpeg_quality:
                    data = _jpeg(data, jpeg_quality)
                data = (data * scale).astype(dtype)
                win = rasterio.windows.Window(0, r0, width, r1 - r0)
                alpha = None
                if nodata_box:
                    c0, q0, c1, q1 = nodata_box
                    rr = np.arange(r0, r1)[:, None]
                    cc = np.arange(width)[None, :]
                    hole = (rr >= q0) & (rr < q1) & (cc >= c0) & (cc < c1)
                    data[:, hole] = 0
                    alpha = np.where(hole, 0, 255).astype(dtype)
                dst.write(data, indexes=list(range(1, data.shape[0] + 1)), window=win)
                if alpha is not None and bands == 3:
                    dst.write(alpha, indexes=4, window=win)
            if nodata_box and bands == 3:
                dst.colorinterp = [ColorInterp.red, ColorInterp.green, ColorInterp.blue, ColorInterp.alpha]


def write_template(path: str, size: int, border: int = 0, kind: str = "checkerboard") -> None:
    """Save a built-in target (default the 2x2 checkerboard) as an 8-bit image, format from the suffix;
    ``border`` adds that many light pixels on every side."""
    img = render_target(kind, size)
    if border:
        img = np.pad(img, border, constant_values=LIGHT)
    ok, buf = cv2.imencode("." + path.rsplit(".", 1)[-1], np.clip(img, 0, 255).astype(np.uint8))
    if not ok:
        raise ValueError(f"cannot encode template as {path}")
    buf.tofile(path)
