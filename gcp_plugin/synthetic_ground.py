"""The scenes of the synthetic orthophotos on ordinary ground, and templates cut as users cut them.

* Targets laid out as in the field on a textured ground (:mod:`synthetic_textures`), look-alike
  distractors, cast shadows (:mod:`synthetic_shadows`) across chosen targets, and the truth of
  every target (:func:`scene_preset`, :class:`GroundScene`, :class:`TargetTruth`).
* Templates as users make them: cut from the raster around a target with a margin of ground and
  an offset (:func:`cut_template`, :func:`random_cut`), or clean on a flat grey margin
  (:func:`clean_template`).

Everything is evaluated from global pixel coordinates (:mod:`synthetic_fields`), never from a
random generator advanced strip by strip, so a row has the same value whichever strip renders it,
and a 32768² raster renders strip by strip in bounded memory (:func:`synthetic.render_orthophoto`
does the strips; ``ground=`` and ``shadows=`` take these). Pixel coordinates follow the engine:
(0, 0) is the top-left corner of the top-left pixel, pixel centres are at +0.5.
"""

import math
import zlib
from dataclasses import asdict, dataclass, replace
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
import rasterio
from rasterio.windows import Window

from .opencv import cv2
from .synthetic import render_array, render_orthophoto
from .synthetic_shadows import Shadow, person_shadow, pole_shadow, shade_at, tree_shadow, wall_shadow
from .synthetic_shapes import Shape, draw_shapes
from .synthetic_textures import TEXTURES, Ground, make_ground

# ------------------------------------------------------------------------------- scene presets

GROUND_DISTRACTORS = ("white_square", "dark_square", "disc", "edge", "l_corner", "stripes", "quadrant", "domino",
                      "dash", "bowtie", "manhole")
OTHER_TARGETS = ("checker", "cross", "cross_square", "ring")
SHADOW_EDGE_SPREAD = 0.2  # a target is shadow-crossed when the shade varies by this much over its footprint


@dataclass(frozen=True)
class TargetTruth:
    """What is true of one target of a preset scene."""

    index: int
    x: float
    y: float
    kind: str
    size_px: float  # the pattern's side (the checker without its plate)
    border_px: float  # the white plate around it, each side
    heading_deg: float  # the shape's angle (synthetic.Shape.angle_deg)
    shadowed: bool  # a shadow edge crosses the footprint (the shade varies by SHADOW_EDGE_SPREAD or more)
    in_shadow: bool  # the whole footprint is in shadow (no edge across it)
    shadow_kind: Optional[str]  # pole, person, tree or wall when shadowed
    shadow_spread: float  # max - min of the brightness factor over the footprint
    edge_distance_px: Optional[float]  # distance from the centre to the crossing shadow's outline

    @property
    def footprint_px(self) -> float:
        return self.size_px + 2 * self.border_px


@dataclass(frozen=True)
class GroundScene:
    """A preset scene: what to render and what is true of it."""

    name: str
    width: int
    height: int
    seed: int
    gsd: float
    ground: Ground
    targets: Tuple[Shape, ...]
    distractors: Tuple[Shape, ...]
    shadows: Tuple[Shadow, ...]
    truth: Tuple[TargetTruth, ...]
    size_band_px: Tuple[float, float]
    heading: str  # "north" (within 3 degrees) or "any"
    kind: str
    plate_ratio: float  # border / size of the targets
    render_kw: Tuple[Tuple[str, object], ...] = ()  # the scene's optics and camera: blur_sigma, noise_sigma, jpeg_quality

    @property
    def shapes(self) -> List[Shape]:
        return list(self.targets) + list(self.distractors)

    @property
    def centres(self) -> np.ndarray:
        return np.array([(t.x, t.y) for t in self.truth], dtype=np.float64).reshape(-1, 2)

    @property
    def shadowed(self) -> np.ndarray:
        return np.array([t.shadowed for t in self.truth], dtype=bool)

    @property
    def mid_size_px(self) -> float:
        return 0.5 * (self.size_band_px[0] + self.size_band_px[1])

    def truth_table(self) -> List[dict]:
        """The truth as plain dicts (for CSV / JSON), sizes also in metres."""
        return [{**asdict(t), "size_m": t.size_px * self.gsd, "footprint_m": t.footprint_px * self.gsd} for t in self.truth]

    def render(self, path: str, **kw) -> None:
        """Write the scene as a GeoTIFF (keywords as :func:`synthetic.render_orthophoto`)."""
        kw = {"pixel_size": (self.gsd, self.gsd), "seed": self.seed, **dict(self.render_kw), **kw}
        render_orthophoto(path, self.width, self.height, self.shapes, ground=self.ground, shadows=self.shadows, **kw)

    def render_array(self, **kw) -> np.ndarray:
        kw = {"seed": self.seed, **{k: v for k, v in self.render_kw if k != "jpeg_quality"}, **kw}
        return render_array(self.width, self.height, self.shapes, ground=self.ground, shadows=self.shadows, **kw)


CLOSE_GSD = 0.005  # m/px of the "-close" presets
PRESETS: Dict[str, dict] = {}
for _g in ("grass", "gravel", "sand", "asphalt"):
    for _h in ("north", "any"):
        PRESETS[f"{_g}-{_h}"] = dict(ground=_g, heading=_h)
PRESETS["grass-any-small"] = dict(ground="grass", heading="any", small=True)
PRESETS["gravel-north-small"] = dict(ground="gravel", heading="north", small=True)
PRESETS["sand-any-wide"] = dict(ground="sand", heading="any", wide=True)
PRESETS["grass-any-shadow"] = dict(ground="grass", heading="any", shadow_fraction=0.5)
PRESETS["asphalt-north-shadow"] = dict(ground="asphalt", heading="north", shadow_fraction=0.5)

SIZE_BAND_M = (0.55, 0.70)  # the checker's side (without its plate), metres
SMALL_BAND_M = (0.24, 0.40)  # 12-20 px at 2 cm
WIDE_BAND_M = (0.24, 0.80)  # 12-40 px at 2 cm: a survey mixing target sizes


def _parse(name: str) -> dict:
    if name in PRESETS:
        return dict(PRESETS[name])
    parts = name.split("-")
    if len(parts) < 2 or parts[0] not in TEXTURES or parts[1] not in ("north", "any"):
        raise ValueError(f"unknown scene preset '{name}'; use GROUND-north|any[-small|-wide|-close][-shadow][-KIND], e.g. "
                         f"{', '.join(PRESETS)}")
    out = dict(ground=parts[0], heading=parts[1])
    for p in parts[2:]:
        if p == "small":
            out["small"] = True
        elif p == "wide":
            out["wide"] = True
        elif p == "close":  # flown low: 5 mm/px, targets of 110-140 px (the real frames' 90-160 px)
            out["gsd"] = CLOSE_GSD
        elif p == "shadow":
            out["shadow_fraction"] = 0.5
        elif p in OTHER_TARGETS or p in ("checkerboard_border", "marked_cross"):
            out["kind"] = p
        else:
            raise ValueError(f"unknown scene preset part '{p}' in '{name}'")
    return out


def _footprint_points(t: Shape, step: float = 1.0):
    """Pixel centres inside a target's footprint (the plate; the disc of a ring)."""
    h = t.size / 2 + t.border
    r = h * math.sqrt(2) + 1
    xs = np.arange(math.floor(t.x - r), math.ceil(t.x + r) + 1, step) + 0.5
    ys = np.arange(math.floor(t.y - r), math.ceil(t.y + r) + 1, step) + 0.5
    gx, gy = np.meshgrid(xs, ys)
    a = math.radians(t.angle_deg)
    u = math.cos(a) * (gx - t.x) + math.sin(a) * (gy - t.y)
    v = -math.sin(a) * (gx - t.x) + math.cos(a) * (gy - t.y)
    inside = (u * u + v * v < h * h) if (t.kind == "ring" and not t.border) else ((np.abs(u) < h) & (np.abs(v) < h))
    return gx[inside], gy[inside]


def footprint_shade(t: Shape, shadows: Sequence[Shadow]) -> Tuple[float, float]:
    """(min, max) of the brightness factor over the pixel centres of a target's footprint."""
    xs, ys = _footprint_points(t)
    s = shade_at(shadows, xs, ys)
    return float(s.min()), float(s.max())


def _place(rng, width, height, n, min_dist, margin, avoid=(), avoid_dist=0.0, tries=20000):
    pts: List[Tuple[float, float]] = []
    for _ in range(tries):
        if len(pts) >= n:
            break
        x, y = rng.uniform(margin, width - margin), rng.uniform(margin, height - margin)
        if any((x - px) ** 2 + (y - py) ** 2 < min_dist ** 2 for px, py in pts):
            continue
        if any((x - px) ** 2 + (y - py) ** 2 < avoid_dist ** 2 for px, py in avoid):
            continue
        pts.append((x, y))
    if len(pts) < n:
        raise ValueError(f"{n} shapes do not fit a {width}x{height} raster")
    return pts


def _random_shadow(rng, p, kind, sc, inward=None):
    direction = float(rng.uniform(0, 360))
    factor, soft = float(rng.uniform(0.45, 0.6)), float(rng.uniform(1.0, 2.0))
    if kind == "pole":
        return pole_shadow(p, direction, rng.uniform(3, 10) * sc, rng.uniform(150, 500) * sc, rng.uniform(0.15, 0.85), factor, soft)
    if kind == "person":
        return person_shadow(p, direction, rng.uniform(0.85, 1.2) * sc, rng.uniform(0.2, 0.8), factor, soft)
    if kind == "tree":
        return tree_shadow(p, direction if inward is None else inward, rng.uniform(60, 220) * sc, rng, factor, soft)
    return wall_shadow(p, direction, rng.uniform(60, 300) * sc, rng.uniform(100, 400) * sc, factor, soft)


SHADOW_KINDS = ("pole", "person", "tree", "wall")
SHADOW_WEIGHTS = (0.35, 0.3, 0.25, 0.1)


def scene_preset(name: str, size: int = 4096, seed: int = 0, gsd: float = 0.02, n_targets: Optional[int] = None,
                 kind: Optional[str] = None, height: Optional[int] = None, n_distractors: Optional[int] = None) -> GroundScene:
    """A named scene on ordinary ground (see ``PRESETS``; also GROUND-north|any[-small|-wide|-close][-shadow][-KIND]).

    Checkerboards of 0.55-0.7 m (27-35 px at 2 cm; ``-small``: 12-20 px; ``-wide``: 12-40 px) on a white plate, one plate
    ratio per scene and a size per target, near north (within 3 degrees) or at any heading; 24
    targets per 4096² (at least 8), far enough apart for a template cut with a 2x margin; about 1.5
    look-alikes per target at the targets' size; a shadow edge (a pole, a person, a tree, a wall)
    through or near the centre of 20-30 % of the targets (``-shadow``: half of them), and more
    shadows on the ground away from the targets. The truth says which targets are shadow-crossed.
    The scene's optics (blur 0.6-1 px, noise 1.5-3.5 grey levels, JPEG 80-95 or none) are in
    ``render_kw``, the defaults of :meth:`GroundScene.render`.
    """
    spec = _parse(name)
    if kind:
        spec["kind"] = kind
    gsd = spec.get("gsd", gsd)
    width, height = int(size), int(height or size)
    rng = np.random.default_rng((int(seed), zlib.crc32(name.encode())))
    sc = 0.02 / gsd
    ground = make_ground(spec["ground"], width, height, seed=int(seed) * 7 + zlib.crc32(name.encode()) % 1000, gsd=gsd)
    band_m = SMALL_BAND_M if spec.get("small") else (WIDE_BAND_M if spec.get("wide") else SIZE_BAND_M)
    band = (band_m[0] / gsd, band_m[1] / gsd)
    target_kind = spec.get("kind", "checker")
    plate = float(rng.uniform(0.12, 0.25)) if target_kind == "checker" else 0.0
    n = n_targets or max(8, int(round((8 if "gsd" in spec else 24) * width * height / 4096.0 ** 2)))  # -close: larger
    fp_max = band[1] * (1 + 2 * plate)
    spacing = min(6 * fp_max + 60, 0.7 * math.sqrt(width * height / n))
    centres = _place(rng, width, height, n, spacing, 2 * fp_max + 10)
    targets = []
    for x, y in centres:
        s = float(rng.uniform(*band))
        heading = float(rng.uniform(-3, 3)) if spec["heading"] == "north" else float(rng.uniform(0, 360))
        levels = (float(rng.uniform(15, 45)), float(rng.uniform(205, 245)))
        targets.append(Shape(target_kind, x + float(rng.uniform(0, 1)), y + float(rng.uniform(0, 1)), s, heading,
                             border=s * plate, levels=levels))
    # look-alikes at the targets' size (and the other built-in kinds)
    kinds = list(GROUND_DISTRACTORS) + [k for k in OTHER_TARGETS if k != target_kind]
    n_d = int(round(1.5 * n)) if n_distractors is None else int(n_distractors)
    spots = _place(rng, width, height, n_d, 2.2 * fp_max, 1.5 * fp_max, avoid=[(t.x, t.y) for t in targets], avoid_dist=3.5 * fp_max)
    distractors = []
    for k, (x, y) in enumerate(spots):
        dk = kinds[int(rng.integers(len(kinds)))] if k >= len(kinds) else kinds[k]
        s = float(rng.uniform(0.8, 1.4) * band[0 if dk in ("edge", "stripes", "dash") else 1])
        dark, light = float(rng.uniform(15, 70)), float(rng.uniform(185, 245))
        distractors.append(Shape(dk, x, y, s, float(rng.uniform(0, 360)), levels=(dark, light)))
    # shadows across chosen targets, through or near their centre, touching no other target
    frac = spec.get("shadow_fraction", float(rng.uniform(0.2, 0.3)))
    n_sh = max(1, int(round(frac * n)))
    chosen = set(rng.choice(n, n_sh, replace=False).tolist())
    shadows: List[Shadow] = []
    for i in sorted(chosen):
        t = targets[i]
        fp = t.size + 2 * t.border
        for _ in range(200):
            sk = SHADOW_KINDS[int(rng.choice(len(SHADOW_KINDS), p=SHADOW_WEIGHTS))]
            phi = float(rng.uniform(0, 2 * np.pi))
            d = float(rng.uniform(-0.3, 0.3) * fp / 2)
            p = (t.x - d * math.sin(phi), t.y + d * math.cos(phi))
            sh = _random_shadow(rng, p, sk, sc)
            lo, hi = footprint_shade(t, [sh])
            if hi - lo < SHADOW_EDGE_SPREAD + 0.05:
                continue
            if any(j != i and _touches(targets[j], sh) for j in range(n)):
                continue
            shadows.append(sh)
            break
    # shadows on the ground away from the targets (edges in the texture)
    for _ in range(int(round(max(3, n / 3)))):
        for _ in range(100):
            p = (float(rng.uniform(0, width)), float(rng.uniform(0, height)))
            sk = SHADOW_KINDS[int(rng.choice(len(SHADOW_KINDS), p=SHADOW_WEIGHTS))]
            sh = _random_shadow(rng, p, sk, sc)
            if not any(_touches(t, sh) for t in targets):
                shadows.append(sh)
                break
    truth = tuple(_truth(i, t, shadows) for i, t in enumerate(targets))
    # optics and camera: resampled orthophotos are a little soft, often JPEG-compressed
    jpeg = None if rng.random() < 0.4 else int(rng.integers(80, 96))
    render_kw = (("blur_sigma", float(rng.uniform(0.6, 1.0))), ("noise_sigma", float(rng.uniform(1.5, 3.5))), ("jpeg_quality", jpeg))
    return GroundScene(name, width, height, int(seed), gsd, ground, tuple(targets), tuple(distractors), tuple(shadows), truth,
                       band, spec["heading"], target_kind, plate, render_kw)


def _touches(t: Shape, sh: Shadow, tol: float = 0.02) -> bool:
    """Whether a shadow changes the brightness anywhere near the target (its footprint grown by 30 %)."""
    grown = replace(t, size=t.size * 1.3, border=t.border * 1.3 + 2)
    x0, y0, x1, y1 = sh.bbox()
    r = (grown.size / 2 + grown.border) * 1.5
    if t.x + r < x0 or t.x - r > x1 or t.y + r < y0 or t.y - r > y1:
        return False
    lo, hi = footprint_shade(grown, [sh])
    return hi - lo > tol or lo < 1 - tol


def _truth(i: int, t: Shape, shadows: Sequence[Shadow]) -> TargetTruth:
    lo, hi = footprint_shade(t, shadows)
    crossed = hi - lo >= SHADOW_EDGE_SPREAD
    kind, dist = None, None
    if crossed:
        best = None
        for sh in shadows:
            a, b = footprint_shade(t, [sh])
            if b - a >= SHADOW_EDGE_SPREAD * 0.5:
                dd = float(abs(sh.signed_distance(np.array([t.x]), np.array([t.y]))[0]))
                if best is None or dd < best[0]:
                    best = (dd, sh.kind)
        if best is not None:
            dist, kind = best
    return TargetTruth(i, t.x, t.y, t.kind, t.size, t.border, t.angle_deg, bool(crossed), bool(hi < 1 - SHADOW_EDGE_SPREAD),
                       kind, float(hi - lo), dist)


# ----------------------------------------------------------------------------------- templates

@dataclass
class CutTemplate:
    """A template cut from a raster: ``centre`` is the true target centre in the template's own pixel
    coordinates (continuous, (0, 0) its top-left corner); ``offset`` is that centre minus the
    template's geometric centre (side / 2), i.e. how far off-centre the user cut it."""

    image: np.ndarray
    centre: Tuple[float, float]
    offset: Tuple[float, float]
    origin: Tuple[int, int]  # (col, row) of the template's top-left pixel in the raster
    side: int


def _grey_window(source, col: int, row: int, side: int) -> np.ndarray:
    if isinstance(source, np.ndarray):
        img = source if source.ndim == 2 else (0.299 * source[0] + 0.587 * source[1] + 0.114 * source[2])
        if col < 0 or row < 0 or col + side > img.shape[1] or row + side > img.shape[0]:
            raise ValueError("the template runs off the raster")
        return np.asarray(img[row:row + side, col:col + side], dtype=np.float32)
    with rasterio.open(source) as src:
        if col < 0 or row < 0 or col + side > src.width or row + side > src.height:
            raise ValueError("the template runs off the raster")
        data = src.read(window=Window(col, row, side, side)).astype(np.float32)
    if data.shape[0] >= 3:
        return (0.299 * data[0] + 0.587 * data[1] + 0.114 * data[2]).astype(np.float32)
    return data[0]


def cut_template(source, target: Shape, margin: float = 1.5, shift: Tuple[float, float] = (0.0, 0.0)) -> CutTemplate:
    """Cut a square template around ``target`` from ``source`` (a raster path, a grey (rows, cols) or
    a (bands, rows, cols) array), as a user does in an image editor: side = ``margin`` times the
    target's footprint (checker and plate), rounded to whole pixels, its centre ``shift`` px from the
    true centre before rounding to the pixel grid."""
    fp = target.size + 2 * target.border
    side = int(round(margin * fp))
    col = int(round(target.x + shift[0] - side / 2))
    row = int(round(target.y + shift[1] - side / 2))
    img = _grey_window(source, col, row, side)
    cx, cy = target.x - col, target.y - row
    return CutTemplate(img, (cx, cy), (cx - side / 2, cy - side / 2), (col, row), side)


def random_cut(source, target: Shape, seed: int = 0, margin: Tuple[float, float] = (1.3, 2.0), max_shift: float = 3.0) -> CutTemplate:
    """:func:`cut_template` with a margin drawn from ``margin`` and a shift of up to ``max_shift`` px."""
    rng = np.random.default_rng(seed)
    m = float(rng.uniform(*margin))
    shift = tuple(float(v) for v in rng.uniform(-max_shift, max_shift, 2))
    return cut_template(source, target, m, shift)


def clean_template(size: float, border: float = 0.0, kind: str = "checker", margin: float = 1.5, margin_level: float = 128.0,
                   levels: Optional[Tuple[float, float]] = None) -> np.ndarray:
    """A clean template as made from the target's design: the pattern of ``size`` px and its plate
    (``border`` px each side), axis-aligned and centred, on a flat grey margin of ``margin_level``,
    side ``margin`` times the footprint (whole pixels, the target centred exactly on it)."""
    fp = size + 2 * border
    side = int(round(margin * fp))
    block = np.full((side, side), float(margin_level))
    draw_shapes(block, 0, [Shape(kind, side / 2.0, side / 2.0, float(size), 0.0, float(border), levels=levels)])
    return block.astype(np.float32)


def band_std(img: np.ndarray, lo: float = 4.0, hi: float = 30.0) -> float:
    """Standard deviation of the structures of ``lo``-``hi`` px in ``img``: a difference of Gaussians
    with sigmas lo/4 and hi/4 (a feature of size d weighs most at sigma about d/4), edges trimmed."""
    img = np.asarray(img, dtype=np.float64)
    d = cv2.GaussianBlur(img, (0, 0), lo / 4.0) - cv2.GaussianBlur(img, (0, 0), hi / 4.0)
    m = int(hi)
    return float(d[m:-m, m:-m].std())
