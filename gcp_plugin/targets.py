"""Target templates: reading user templates and rendering the built-in targets."""

import os
from dataclasses import dataclass
from typing import List, Optional, Sequence, Union

import numpy as np

from .decode import damaged, decode, read_bytes
from .errors import TemplateError
from .opencv import cv2

IMAGE_SUFFIXES = (".png", ".jpg", ".jpeg", ".tif", ".tiff", ".bmp")
MIN_TEMPLATE_PX = 8


@dataclass(frozen=True)
class Template:
    """A grey float32 template whose target centre is the centre of the image."""

    name: str
    image: np.ndarray
    size_m: Optional[float] = None  # side of the real target in metres; the raster's GSD gives its pixels
    # Where the target itself lies in ``image`` (support.prepare_template), None: everywhere. The search
    # uses the inscribed disc; the extent check (scores.extent_score) the target's corners beyond it.
    mask: Optional[np.ndarray] = None

    @property
    def footprint(self) -> int:
        return int(max(self.image.shape[:2]))


def _to_grey(img: np.ndarray) -> np.ndarray:
    if img.ndim == 2:
        return img.astype(np.float32)
    channels = img.shape[2]
    if channels == 1:
        return img[:, :, 0].astype(np.float32)
    if channels == 4:
        # Transparent pixels become mid-grey so they correlate with nothing.
        colour = img[:, :, :3].astype(np.float32)
        alpha = img[:, :, 3:4].astype(np.float32) / float(np.iinfo(img.dtype).max if img.dtype.kind == "u" else 1.0)
        mid = 0.5 * float(colour.max())
        img = colour * alpha + mid * (1.0 - alpha)
        return cv2.cvtColor(img, cv2.COLOR_BGR2GRAY)
    return cv2.cvtColor(img[:, :, :3].astype(np.float32), cv2.COLOR_BGR2GRAY)  # OpenCV decodes BGR


def read_template(path: str) -> Template:
    """Read one template image file; raise :class:`TemplateError` naming it when it is unusable."""
    if not os.path.isfile(path):
        raise TemplateError(f"{path}: template file not found")
    raw = read_bytes(path, "template", TemplateError)
    problem = damaged(raw.tobytes())
    if problem:
        raise TemplateError(f"{path}: template is not a readable image ({problem})")
    img = decode(raw, cv2.IMREAD_UNCHANGED)
    if img is None or img.size == 0 or img.ndim not in (2, 3):
        raise TemplateError(f"{path}: template is not a readable image")
    return make_template(os.path.splitext(os.path.basename(path))[0], _to_grey(img), path)


def make_template(name: str, image: np.ndarray, origin: str = "") -> Template:
    image = np.ascontiguousarray(image, dtype=np.float32)
    where = origin or name
    if min(image.shape[:2]) < MIN_TEMPLATE_PX:
        raise TemplateError(f"{where}: template is {image.shape[1]}x{image.shape[0]} px; at least {MIN_TEMPLATE_PX} px needed")
    # float64 statistics: a float32 template with huge values must not overflow to inf here
    if not np.all(np.isfinite(image)) or float(image.std(dtype=np.float64)) < 1e-6 * max(1.0, float(abs(image).max())):
        raise TemplateError(f"{where}: template is blank (no contrast to match)")
    return Template(name, image)


def load_templates(sources: Union[str, Sequence[str]]) -> List[Template]:
    """Templates from image files and/or folders of them (folders are read in name order)."""
    if isinstance(sources, str):
        sources = [sources]
    paths: List[str] = []
    for src in sources:
        if os.path.isdir(src):
            found = sorted(
                os.path.join(src, f) for f in os.listdir(src) if f.lower().endswith(IMAGE_SUFFIXES)
            )
            if not found:
                raise TemplateError(f"{src}: folder holds no template image ({', '.join(IMAGE_SUFFIXES)})")
            paths.extend(found)
        else:
            paths.append(src)
    if not paths:
        raise TemplateError("no template given")
    templates = [read_template(p) for p in paths]
    names = [t.name for t in templates]
    if len(set(names)) != len(names):
        dup = sorted({n for n in names if names.count(n) > 1})
        raise TemplateError(f"template names must be unique, repeated: {', '.join(dup)}")
    return templates


def checkerboard(size_px: int, border_px: int = 0) -> np.ndarray:
    """The built-in 2x2 checkerboard (dark top-left) of ``size_px``, optionally in a light border."""
    img = render_target("checkerboard", 2 * (size_px // 2))
    return np.pad(img, border_px, constant_values=LIGHT_LEVEL) if border_px else img


# --- Built-in targets -------------------------------------------------------------------------
# Each pattern maps local coordinates (u right, v down, in units of the target's side, the
# target spanning -0.5..0.5) to reflectance: 0 dark, 1 light. The same functions draw the
# synthetic scenes, so the library and the test imagery can never drift apart.

DARK_LEVEL, LIGHT_LEVEL = 25.0, 235.0


def _checker(u, v):
    return np.where((u < 0) == (v < 0), 0.0, 1.0)


def _checker_border(u, v):
    inner = (np.abs(u) < 0.35) & (np.abs(v) < 0.35)
    return np.where(inner, _checker(u, v), 1.0)


def _cross_square(u, v):
    return np.where((np.abs(u) < 0.1) | (np.abs(v) < 0.1), 1.0, 0.0)


def _cross(u, v):
    return np.where((np.abs(u) < 0.07) | (np.abs(v) < 0.07), 1.0, 0.0)


def _ring(u, v):
    r = np.hypot(u, v)
    return np.where(r < 0.12, 0.0, np.where(r < 0.25, 1.0, np.where(r < 0.4, 0.0, 1.0)))


BUILTIN_TARGETS = {
    "checkerboard": (_checker, "2x2 checkerboard, dark top-left and bottom-right quadrants"),
    "checkerboard_border": (_checker_border, "2x2 checkerboard inside a light border (checker 70% of the side)"),
    "cross_square": (_cross_square, "black square with a white cross (bars 20% of the side)"),
    "cross": (_cross, "white cross on dark ground (bars 14% of the side)"),
    "ring": (_ring, "bull's-eye: dark centre dot, light ring, dark ring, light surround"),
}


def target_pattern(kind: str):
    try:
        return BUILTIN_TARGETS[kind][0]
    except KeyError:
        raise TemplateError(f"unknown target type '{kind}'; choose one of {', '.join(BUILTIN_TARGETS)}") from None


SUPERSAMPLED_SIDE = 4096  # at most this many samples across the target: print sizes stay fast
BAND_SAMPLES = 1 << 22  # the pattern is evaluated in bands of rows of at most this many samples


def render_target(kind: str, size_px: int, supersample: int = 8) -> np.ndarray:
    """The built-in target ``kind`` as a float32 image of ``size_px`` square (0-255 levels).

    Each pixel is the mean of ``supersample``² samples; for large (print) sizes fewer, so that at most
    :data:`SUPERSAMPLED_SIDE` samples span the target (at least 2 per pixel). Rows are drawn in bands, so
    memory stays bounded at any size (a 600 mm target at 300 DPI is 7087 px)."""
    if size_px < 2:
        raise TemplateError(f"target size {size_px} px is too small to draw")
    pattern = target_pattern(kind)
    if size_px * supersample > SUPERSAMPLED_SIDE:
        supersample = max(2, min(supersample, SUPERSAMPLED_SIDE // size_px))
    n = size_px * supersample
    offs = (np.arange(n) + 0.5) / n - 0.5
    refl = np.empty((size_px, size_px), np.float64)
    rows = max(1, BAND_SAMPLES // (n * supersample))  # output rows per band
    for r0 in range(0, size_px, rows):
        r1 = min(size_px, r0 + rows)
        vv, uu = np.meshgrid(offs[r0 * supersample:r1 * supersample], offs, indexing="ij")
        refl[r0:r1] = pattern(uu, vv).reshape(r1 - r0, supersample, size_px, supersample).mean(axis=(1, 3))
    return (DARK_LEVEL + (LIGHT_LEVEL - DARK_LEVEL) * refl).astype(np.float32)


NOMINAL_PX = 64  # metric built-in targets are drawn at this size, then scaled by each raster's GSD


def builtin_template(kind: str, size: float, unit: str = "px") -> Template:
    """A built-in target of ``size`` pixels (``unit='px'``) or metres (``unit='m'``)."""
    if not size or size <= 0:
        raise TemplateError(f"target size must be positive, got {size}")
    if unit == "m":
        return Template(kind, render_target(kind, NOMINAL_PX), size_m=float(size))
    if unit != "px":
        raise TemplateError(f"target size unit must be 'px' or 'm', got '{unit}'")
    return make_template(kind, render_target(kind, int(round(size))), f"built-in target {kind}")


def parse_size(text: str):
    """'0.6m' -> (0.6, 'm'); '48px' or '48' -> (48.0, 'px')."""
    value = str(text).strip().lower()
    unit = "px"
    for suffix, name in (("px", "px"), ("m", "m")):
        if value.endswith(suffix):
            value, unit = value[: -len(suffix)].strip(), name
            break
    try:
        return float(value), unit
    except ValueError:
        raise TemplateError(f"target size '{text}' must be a number of pixels (48px) or metres (0.6m)") from None


def resolve_templates(sources: Sequence[str] = (), target_type: Optional[str] = None,
                      target_size: Optional[str] = None) -> List[Template]:
    """The run's templates: image files/folders when given (they win), else a built-in target."""
    if sources:
        return load_templates(list(sources))
    if not target_type:
        raise TemplateError("give a template image (or folder) or a built-in target type")
    if target_size in (None, ""):
        raise TemplateError(f"built-in target '{target_type}' needs a size, in pixels (48px) or metres (0.6m)")
    target_pattern(target_type)  # names the choices when the type is unknown
    size, unit = parse_size(target_size)
    return [builtin_template(target_type, size, unit)]
