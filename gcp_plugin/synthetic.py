"""Synthetic orthophotos with known ground truth, for the demo, the tests and the benchmarks.

Scenes are rendered in strips of rows, so a large raster never has to fit in memory. Targets
and distractors are anti-aliased by supersampling; their true centres are continuous pixel
coordinates in the engine's convention (0, 0 at the top-left corner of the top-left pixel).
Ordinary ground (grass, gravel, sand, asphalt), cast shadows, field layouts, cut templates and
the scene presets are in :mod:`synthetic_ground`; ``ground=`` and ``shadows=`` here take them.
"""

import math
from dataclasses import dataclass
from typing import List, Optional, Sequence, Tuple

import numpy as np

from .coded import dictionary, render_marker
from .targets import BUILTIN_TARGETS, render_target, target_pattern
from .targets import DARK_LEVEL as DARK
from .targets import LIGHT_LEVEL as LIGHT

DISTRACTOR_KINDS = ("white_square", "dark_square", "disc", "edge", "l_corner", "stripes")


@dataclass(frozen=True)
class Shape:
    kind: str  # a built-in target type ("checker" for "checkerboard"), one of DISTRACTOR_KINDS or of
    # synthetic_ground.GROUND_DISTRACTORS (quadrant, domino, dash, bowtie, manhole), or "DICT:id"
    x: float
    y: float
    size: float
    angle_deg: float = 0.0
    border: float = 0.0
    aspect: float = 1.0  # foreshortening: image rows squeezed by this factor (oblique view)
    levels: Optional[Tuple[float, float]] = None  # (dark, light) grey levels; None: the built-in targets' levels

    @property
    def radius(self) -> float:
        extent = {"edge": 1.6, "stripes": 1.2, "l_corner": 1.0, "dash": 1.05, "domino": 1.0}.get(self.kind, 0.75)
        return (self.size * extent + self.border) * math.sqrt(2) + 2


def shape_value(s: Shape, u: np.ndarray, v: np.ndarray) -> Tuple[np.ndarray, np.ndarray]:
    """(covered, value) of a shape at local rotated coordinates (u right, v down, origin at centre)."""
    h = s.size / 2.0
    dark, light = s.levels or (DARK, LIGHT)
    if s.kind in BUILTIN_TARGETS or s.kind == "checker":
        pattern = target_pattern("checkerboard" if s.kind == "checker" else s.kind)
        inner = (u * u + v * v < h * h) if s.kind == "ring" else ((np.abs(u) < h) & (np.abs(v) < h))
        val = dark + (light - dark) * pattern(u / s.size, v / s.size)
        if s.border:
            outer = (np.abs(u) < h + s.border) & (np.abs(v) < h + s.border)
            return outer, np.where(inner, val, light)
        return inner, val
    if ":" in s.kind:  # a coded marker "dictionary:id", quiet zone included in its size
        kind, marker_id = s.kind.split(":")
        img = _marker_image(kind, int(marker_id))
        n = img.shape[0]
        inside = (np.abs(u) < h) & (np.abs(v) < h)
        iy = np.clip(((v / s.size + 0.5) * n).astype(int), 0, n - 1)
        ix = np.clip(((u / s.size + 0.5) * n).astype(int), 0, n - 1)
        return inside, np.where(img[iy, ix] > 127, light, dark)
    square = (np.abs(u) < h) & (np.abs(v) < h)
    if s.kind == "white_square":
        return square, np.full(u.shape, light)
    if s.kind == "dark_square":
        return square, np.full(u.shape, dark)
    if s.kind == "disc":
        return u * u + v * v < h * h, np.full(u.shape, light)
    if s.kind == "edge":  # a long dark band with straight edges (a road, a shadow)
        return (np.abs(u) < 1.6 * s.size) & (v > 0) & (v < s.size), np.full(u.shape, dark)
    if s.kind == "l_corner":  # two painted bars meeting at a right angle
        w = s.size / 5.0
        bar1 = (u > -w / 2) & (u < s.size) & (np.abs(v) < w / 2)
        bar2 = (v > -w / 2) & (v < s.size) & (np.abs(u) < w / 2)
        return bar1 | bar2, np.full(u.shape, light)
    if s.kind == "stripes":  # a zebra crossing
        w = s.size / 4.0
        inside = (np.abs(u) < 1.2 * s.size) & (np.abs(v) < 0.6 * s.size)
        return inside & (np.floor(u / w) % 2 == 0), np.full(u.shape, light)
    if s.kind == "quadrant":  # a light plate with one dark quadrant (a box, a sign, a plate half painted)
        return square, np.where((u < 0) & (v < 0), dark, light)
    if s.kind == "domino":  # a dark and a light square side by side
        return (np.abs(u) < s.size) & (np.abs(v) < h), np.where(u < 0, dark, light)
    if s.kind == "dash":  # a painted road dash at the targets' size
        return (np.abs(u) < s.size) & (np.abs(v) < s.size / 6.0), np.full(u.shape, light)
    if s.kind == "bowtie":  # two dark triangles meeting at the centre on a light plate
        return square, np.where(np.abs(v) < np.abs(u), dark, light)
    if s.kind == "manhole":  # a dark cover in a light concrete ring
        r2 = u * u + v * v
        return r2 < h * h, np.where(r2 < (0.72 * h) ** 2, dark, light)
    raise ValueError(f"unknown shape kind {s.kind}")


_MARKERS: dict = {}


def _marker_image(kind: str, marker_id: int) -> np.ndarray:
    if (kind, marker_id) not in _MARKERS:
        bits = dictionary(kind).markerSize + 2
        _MARKERS[(kind, marker_id)] = render_marker(kind, marker_id, bits * 10)
    return _MARKERS[(kind, marker_id)]


def plain_ground(rows: np.ndarray, cols: np.ndarray, seed: int) -> np.ndarray:
    """Deterministic ground: slow brightness changes (fields, soil moisture) plus fine grain.

    The slow part is a sum of long-period sinusoids and can be evaluated for any rows; the grain
    is seeded by the first row so that the same strip always gets the same texture.
    """
    import cv2

    rng = np.random.default_rng(seed)
    yy, xx = np.meshgrid(rows.astype(np.float64) + 0.5, cols.astype(np.float64) + 0.5, indexing="ij")
    out = np.full(yy.shape, 120.0)
    for _ in range(5):
        fx, fy = rng.uniform(-0.0025, 0.0025, 2)
        phase = rng.uniform(0, 2 * np.pi)
        out += rng.uniform(5, 15) * np.sin(2 * np.pi * (fx * xx + fy * yy) + phase)
    grain = np.random.default_rng((seed, int(rows[0]))).normal(0, 9.0, yy.shape)
    return out + cv2.GaussianBlur(grain, (0, 0), 1.5)


def draw_shapes(block: np.ndarray, r0: int, shapes: Sequence[Shape], ss: int = 10) -> None:
    """Composite the shapes over ``block`` (rows r0.. of the raster), supersampled ss x ss per pixel."""
    rows, cols = block.shape
    offs = (np.arange(ss) + 0.5) / ss
    for s in shapes:
        rad = s.radius
        y0, y1 = max(r0, int(s.y - rad)), min(r0 + rows, int(math.ceil(s.y + rad)) + 1)
        x0, x1 = max(0, int(s.x - rad)), min(cols, int(math.ceil(s.x + rad)) + 1)
        if y0 >= y1 or x0 >= x1:
            continue
        ys = (np.arange(y0, y1)[:, None] + offs[None, :]).reshape(-1)
        xs = (np.arange(x0, x1)[:, None] + offs[None, :]).reshape(-1)
        gy, gx = np.meshgrid(ys, xs, indexing="ij")
        a = math.radians(s.angle_deg)
        dx, dy = gx - s.x, (gy - s.y) / s.aspect
        u = math.cos(a) * dx + math.sin(a) * dy
        v = -math.sin(a) * dx + math.cos(a) * dy
        covered, val = shape_value(s, u, v)
        ny, nx = y1 - y0, x1 - x0
        cov = covered.reshape(ny, ss, nx, ss).mean(axis=(1, 3))
        acc = np.where(covered, val, 0.0).reshape(ny, ss, nx, ss).mean(axis=(1, 3))
        sub = block[y0 - r0:y1 - r0, x0:x1]
        block[y0 - r0:y1 - r0, x0:x1] = sub * (1.0 - cov) + acc


def _render_rows(lo: int, hi: int, width: int, shapes: Sequence[Shape], seed: int, blur_sigma: float,
                 ground=None) -> np.ndarray:
    """Rows lo..hi of a scene (ground, shapes, optical blur), before sensor noise. ``ground``: None for
    the plain ground, or a :class:`synthetic_ground.Ground`."""
    import cv2

    if ground is None or ground.kind == "plain":
        block = plain_ground(np.arange(lo, hi), np.arange(width), seed if ground is None else ground.seed)
    else:
        block = ground.rows(lo, hi, width)
    draw_shapes(block, lo, [s for s in shapes if s.y + s.radius >= lo and s.y - s.radius <= hi])
    return cv2.GaussianBlur(block, (0, 0), blur_sigma) if blur_sigma > 0 else block


def _shade(r0: int, r1: int, width: int, shadows: Sequence) -> np.ndarray:
    """Brightness factors of rows r0..r1 under the given shadows (1 outside every shadow): half-plane
    edges (x, y, angle_deg) and :class:`synthetic_ground.Shadow` objects (poles, people, trees, walls)."""
    out = np.ones((r1 - r0, width))
    cast = [s for s in shadows if hasattr(s, "shade")]
    edges = [s for s in shadows if not hasattr(s, "shade")]
    if cast:
        from .synthetic_ground import shade_rows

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
    import cv2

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
    """None for today's plain ground, else a synthetic_ground.Ground (a name is made from the seed)."""
    if ground is None or (isinstance(ground, str) and ground == "plain"):
        return None
    from .synthetic_ground import resolve_ground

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
    edge; a :class:`synthetic_ground.Shadow` casts a pole's, a person's, a tree's or a wall's shadow.
    ``jpeg_quality`` passes every strip through JPEG compression (8-bit only). ``ground``: "plain"
    (a smooth field with fine grain, the default), a name of :data:`synthetic_ground.GROUNDS`
    ("grass", "gravel", "sand", "asphalt"; its look drawn from ``seed``) or a
    :class:`synthetic_ground.Ground`. Textured grounds and cast shadows are evaluated from global
    pixel coordinates: a row is the same whatever ``strip`` renders it.
    """
    import rasterio
    from rasterio.transform import Affine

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
    import warnings

    from rasterio.errors import NotGeoreferencedWarning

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
                from rasterio.enums import ColorInterp

                dst.colorinterp = [ColorInterp.red, ColorInterp.green, ColorInterp.blue, ColorInterp.alpha]


def write_template(path: str, size: int, border: int = 0, kind: str = "checkerboard") -> None:
    """Save a built-in target (default the 2x2 checkerboard) as an 8-bit image, format from the suffix;
    ``border`` adds that many light pixels on every side."""
    import cv2

    img = render_target(kind, size)
    if border:
        img = np.pad(img, border, constant_values=LIGHT)
    ok, buf = cv2.imencode("." + path.rsplit(".", 1)[-1], np.clip(img, 0, 255).astype(np.uint8))
    if not ok:
        raise ValueError(f"cannot encode template as {path}")
    buf.tofile(path)
