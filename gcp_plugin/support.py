"""The target inside a user's template: where it is, how far it reaches, and what kind it is.

A template as users cut it is a crop of real imagery (or a render) with some ground around the
target, maybe a few pixels off-centre. Matching the whole crop would score the ground of one
frame against the ground of every other place, and centre every hit on the crop's centre rather
than on the target's. So before a run each template is reduced to the target's own support:

1. the centre: for point-symmetric targets (checkerboards, crosses, rings, a square with a
   cross), the point about which the crop is symmetric under a half turn (refine.symmetric_centre,
   started at the crop's centre); otherwise the crop's centre;
2. the extent: the outermost square (or circle) around that centre along which the crop has a
   strong edge all round: a plate against the grass, a black square against the sand. A crop
   whose strongest outline is its own border holds no ground and is kept whole;
3. the kind: when the support looks like one of the built-in targets (targets.BUILTIN_TARGETS),
   matched by NCC at its size and heading, the clean built-in model is used instead of the
   imagery (no blur, noise, JPEG or perspective of the frame it was cut from).

Every step is recorded in ``Support`` and goes into the run's audit.
"""

import math
from dataclasses import asdict, dataclass
from functools import cache
from typing import List, Optional, Sequence, Tuple

import numpy as np

from .kernels import disc_kernel, symmetry_order
from .opencv import cv2
from .refine import symmetric_centre
from .targets import BUILTIN_TARGETS, Template, render_target
from .worn_fit import MAX_WORN_SHARE, worn_centre

# The crop's centre is taken as the target's when the half-turn symmetry there is below this.
MIN_CENTRE_SYMMETRY = 0.6
# Below this the crop's centre is fitted robustly too (worn_fit), and the better of the two taken.
CLEAN_SYMMETRY = 0.99
# An outline counts when the edge strength along it is at least this share of the strongest
# outline's and this many times the crop's median edge strength (the ground's).
OUTLINE_SHARE, OUTLINE_OVER_GROUND = 0.45, 3.0
GROUND_RING = 0.85  # the ring of the crop beyond this share of its reach stands for the ground
# Beyond the target's outline lies ground: edges weaker than this share of the target's own, or a
# half-turn symmetry below GROUND_SYMMETRY (a pattern's inner outline has more pattern beyond it).
GROUND_EDGE_SHARE, GROUND_SYMMETRY = 0.35, 0.6
# A built-in kind is recognised at this NCC (over the support's disc) or better.
MIN_KIND_NCC = 0.975
# The support reaches this far (px, in all) past the outline, so the outline's edge is matched whole.
OUTLINE_PAD = 3.0
# Extent steps (px) and heading steps (deg) of the outline search.
EXTENT_STEP, HEADING_STEP = 0.5, 3.0


@dataclass(frozen=True)
class Support:
    centre: Tuple[float, float]  # target centre in the crop, continuous px (0, 0 top-left corner)
    side: float  # side of the square that holds the target, px
    heading_deg: Optional[float]  # outline heading (mod 90) in the crop, clockwise on screen
    cropped: bool  # whether the crop held ground around the target
    kind: Optional[str] = None  # the built-in kind recognised, if any
    kind_side: Optional[float] = None  # its side in the crop, px
    kind_angle_deg: Optional[float] = None  # the built-in's turn that matches the crop
    kind_ncc: Optional[float] = None
    symmetry: Optional[float] = None  # half-turn symmetry at the centre (None: not point-symmetric)

    def to_dict(self) -> dict:
        d = asdict(self)
        d["centre"] = [round(float(v), 3) for v in self.centre]
        for k in ("side", "heading_deg", "kind_side", "kind_angle_deg", "kind_ncc", "symmetry"):
            if d[k] is not None:
                d[k] = round(float(d[k]), 4)
        return d


def _gradient(image: np.ndarray) -> np.ndarray:
    smooth = cv2.GaussianBlur(image, (0, 0), 1.0)
    gx = cv2.Sobel(smooth, cv2.CV_32F, 1, 0, ksize=3)
    gy = cv2.Sobel(smooth, cv2.CV_32F, 0, 1, ksize=3)
    return cv2.magnitude(gx, gy)


def _sample(img: np.ndarray, xs: np.ndarray, ys: np.ndarray) -> np.ndarray:
    # continuous (pixel centres at +0.5) to OpenCV's index coordinates
    mx = (xs - 0.5).astype(np.float32).reshape(1, -1)
    my = (ys - 0.5).astype(np.float32).reshape(1, -1)
    return cv2.remap(img, mx, my, interpolation=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REFLECT)[0]


def _square_outline(n: int = 24) -> Tuple[np.ndarray, np.ndarray]:
    """Points on the unit square's outline (half-side 1), ``n`` per side, corners left out (a
    corner's edge is blurred both ways and a turned square's corners are the least certain)."""
    t = (np.arange(n) + 0.5) / n * 1.6 - 0.8
    one = np.ones_like(t)
    u = np.concatenate([t, one, -t, -one])
    v = np.concatenate([-one, t, one, -t])
    return u, v


def _outline_strength(grad: np.ndarray, cx: float, cy: float, half: np.ndarray, headings: np.ndarray,
                      circle: bool) -> np.ndarray:
    """Mean edge strength along squares (or circles) of the given half-sides and headings."""
    if circle:
        a = np.linspace(0, 2 * np.pi, 96, endpoint=False)
        u0, v0 = np.cos(a), np.sin(a)
        headings = np.zeros(1)
    else:
        u0, v0 = _square_outline()
    out = np.zeros((len(half), len(headings)))
    for j, hd in enumerate(headings):
        c, s = math.cos(math.radians(hd)), math.sin(math.radians(hd))
        u, v = c * u0 - s * v0, s * u0 + c * v0
        xs = cx + half[:, None] * u[None, :]
        ys = cy + half[:, None] * v[None, :]
        out[:, j] = _sample(grad, xs.ravel(), ys.ravel()).reshape(len(half), -1).mean(axis=1)
    return out


def _symmetry_peak(image: np.ndarray) -> Tuple[float, float]:
    """The point about which the crop is most nearly symmetric under a half turn, to the pixel: the
    peak of the image convolved with itself (weighted towards the crop's middle, where the target is)."""
    h, w = image.shape
    yy, xx = np.mgrid[0:h, 0:w] + 0.5
    weight = np.exp(-0.5 * (((xx - w / 2.0) / (0.35 * w)) ** 2 + ((yy - h / 2.0) / (0.35 * h)) ** 2))
    a = (image - float(image.mean())) * weight
    # the full self-convolution through numpy's FFT (scipy.signal costs half a second to import)
    shape = (2 * h - 1, 2 * w - 1)
    spectrum = np.fft.rfft2(a, shape)
    conv = np.fft.irfft2(spectrum * spectrum, shape)
    # only centres within a quarter of the crop from its middle
    ny, nx = np.mgrid[0:conv.shape[0], 0:conv.shape[1]]
    far = (np.abs(nx / 2.0 + 0.5 - w / 2.0) > 0.25 * w) | (np.abs(ny / 2.0 + 0.5 - h / 2.0) > 0.25 * h)
    conv[far] = -np.inf
    iy, ix = np.unravel_index(int(np.argmax(conv)), conv.shape)
    return ix / 2.0 + 0.5, iy / 2.0 + 0.5


def _centre(image: np.ndarray) -> Tuple[Tuple[float, float], Optional[float]]:
    h, w = image.shape
    side = float(min(h, w))
    x0, y0 = _symmetry_peak(image)
    res = symmetric_centre(image, x0, y0, 0.3 * side)
    if not res.converged or res.symmetry is None or res.symmetry < CLEAN_SYMMETRY:
        # a mark in one quadrant (a real target's number) pulls the plain centre: the robust one leaves it out
        worn, share = worn_centre(image, res.x if res.converged else x0, res.y if res.converged else y0, 0.3 * side)
        if worn.converged and share <= MAX_WORN_SHARE and (res.symmetry is None or worn.symmetry > res.symmetry):
            res = worn
    if res.converged and res.symmetry is not None and res.symmetry >= MIN_CENTRE_SYMMETRY \
            and math.hypot(res.x - w / 2.0, res.y - h / 2.0) < 0.25 * side:
        return (res.x, res.y), res.symmetry
    return (w / 2.0, h / 2.0), None


def _extent(image: np.ndarray, cx: float, cy: float) -> Tuple[float, Optional[float], bool]:
    """(half-side, heading, whether the target ends inside the crop) of the target's outline."""
    h, w = image.shape
    reach = min(cx, cy, w - cx, h - cy)  # the largest square around the centre inside the crop
    half = np.arange(max(3.0, 0.15 * reach), reach - 0.5 + 1e-9, EXTENT_STEP)
    if half.size < 3:
        return reach, None, False
    grad = _gradient(image)
    # the ground's edge strength: the median over the crop's outer ring (where a margin of ground
    # is, if there is one), not over the whole crop, which a large target fills with its own edges
    yy, xx = np.mgrid[0:h, 0:w] + 0.5
    ring = np.maximum(np.abs(xx - cx), np.abs(yy - cy)) > GROUND_RING * reach
    ground = max(1e-6, float(np.median(grad[ring])) if ring.any() else float(np.median(grad)))
    headings = np.arange(0.0, 90.0, HEADING_STEP)
    square = _outline_strength(grad, cx, cy, half, headings, circle=False)
    circle = _outline_strength(grad, cx, cy, half, headings, circle=True)[:, 0]
    best_sq = square.max(axis=1)
    strength = np.maximum(best_sq, circle)
    top = float(strength.max())
    strong = (strength >= OUTLINE_SHARE * top) & (strength >= OUTLINE_OVER_GROUND * ground)
    # a local maximum over the extent (an outline, not the slope up to one)
    peak = np.zeros_like(strong)
    peak[1:-1] = (strength[1:-1] >= strength[:-2]) & (strength[1:-1] >= strength[2:])
    found = np.nonzero(strong & peak)[0]
    if found.size == 0:
        return reach, None, False
    k = int(found.max())
    if half[k] >= reach - 2.0:  # the outermost outline is the crop's own border: no ground around it
        return reach, None, False
    heading = None if circle[k] > best_sq[k] else float(headings[int(square[k].argmax())])
    if not _ground_beyond(image, grad, cx, cy, float(half[k]), heading, reach):
        return reach, None, False  # the pattern goes on past that outline: it is inner structure
    return float(half[k]), heading, True


def _ground_beyond(image, grad, cx: float, cy: float, half: float, heading: Optional[float], reach: float) -> bool:
    """Whether what lies between an outline and the crop's border is ground rather than more of the
    target: far weaker edges than inside, or no half-turn symmetry (the pattern has it, ground not)."""
    h, w = image.shape
    yy, xx = np.mgrid[0:h, 0:w] + 0.5
    dx, dy = xx - cx, yy - cy
    if heading is None:
        dist = np.hypot(dx, dy)
    else:
        c, s = math.cos(math.radians(heading)), math.sin(math.radians(heading))
        dist = np.maximum(np.abs(c * dx + s * dy), np.abs(-s * dx + c * dy))
    inside = dist < half - 2.0
    beyond = (dist > half + 2.0) & (np.abs(dx) < reach) & (np.abs(dy) < reach)
    if beyond.sum() < 16 or inside.sum() < 16:
        return True
    if float(grad[beyond].mean()) < GROUND_EDGE_SHARE * float(grad[inside].mean()):
        return True
    # half-turn symmetry of the region beyond: pairs (c + d, c - d) both in it
    turned = image[::-1, ::-1]
    ox, oy = 2.0 * cx - w, 2.0 * cy - h  # the half turn about (cx, cy) maps pixel (x, y) to (x - ox... )
    shift = np.float32([[1, 0, ox], [0, 1, oy]])
    mirror = cv2.warpAffine(np.ascontiguousarray(turned), shift, (w, h), flags=cv2.INTER_LINEAR,
                            borderMode=cv2.BORDER_REFLECT)
    a, b = image[beyond].astype(np.float64), mirror[beyond].astype(np.float64)
    energy = float(((a - a.mean()) ** 2).sum() + ((b - b.mean()) ** 2).sum())
    if energy <= 0:
        return True
    return 1.0 - float(((a - b) ** 2).sum()) / energy < GROUND_SYMMETRY


# Where each kind's outermost outline may lie, as a share of its side: a ring on a disc of its own
# ends at its side, a ring drawn on a square's light surround shows its dark ring (0.8) as outline.
OUTLINE_RATIOS = {"ring": (1.0, 0.8)}
# A kind's side may differ from the outline's by this much (a checker on a wider plate is not the
# built-in checkerboard_border, however well a larger model of it correlates).
KIND_SIZE_STEPS = (0.98, 0.99, 1.0, 1.01, 1.02)
KIND_TIE = 0.005  # of near-equal fits, the larger side (a checkerboard fits at every size inside itself)
RECOGNITION_PX = 48  # the comparison runs on the support shrunk to this many pixels


def _model_cut(kind: str, side: float, size: int) -> np.ndarray:
    """The built-in ``kind`` drawn with side ``side`` px, cut to a ``size`` px square about its centre."""
    full = int(math.ceil(max(side, size))) + 4
    scale = side / full
    model = render_target(kind, full)
    mat = np.float32([[scale, 0, size / 2.0 - scale * full / 2.0], [0, scale, size / 2.0 - scale * full / 2.0]])
    # index-coordinate form of "continuous x -> scale * x + shift" is the same matrix plus a half-pixel term
    mat[0, 2] += 0.5 * scale - 0.5
    mat[1, 2] += 0.5 * scale - 0.5
    src = model if scale >= 0.75 else cv2.GaussianBlur(model, (0, 0), 0.5 / scale)
    return cv2.warpAffine(src, mat, (size, size), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)


@cache
def _kind_order(kind: str) -> int:
    return symmetry_order(render_target(kind, 64))


def _recognise(image: np.ndarray, cx: float, cy: float, half: float, heading: Optional[float], inside: bool):
    """(kind, side, angle, ncc) of the best built-in kind over the support's disc; kind None below
    MIN_KIND_NCC."""
    size = max(8, int(round(2 * half)))
    patch = cv2.getRectSubPix(np.ascontiguousarray(image, dtype=np.float32), (size, size), (cx - 0.5, cy - 0.5))
    m = min(size, RECOGNITION_PX)
    shrink = m / float(size)
    small = patch if m == size else cv2.resize(patch, (m, m), interpolation=cv2.INTER_AREA)
    ref, _ = disc_kernel(small, m, 0.0)
    best = (None, None, None, -1.0)
    for kind in BUILTIN_TARGETS:
        order = _kind_order(kind)
        period = 360.0 / order if order else 0.0
        if not period:
            angles = [0.0]
        elif heading is not None:
            angles = [(heading + q * 90.0 + d) % period for q in range(int(round(period / 90.0)))
                      for d in np.arange(-HEADING_STEP, HEADING_STEP + 1e-9, HEADING_STEP / 3)]
        else:
            angles = list(np.arange(0.0, period, HEADING_STEP / 2))
        sides = [2 * half / ratio * step for ratio in OUTLINE_RATIOS.get(kind, (1.0,))
                 for step in (KIND_SIZE_STEPS if inside else (1.0,))]
        for side in sides:
            cut = _model_cut(kind, side * shrink, m)
            for angle in angles:
                k, _ = disc_kernel(cut, m, float(angle))
                ncc = float((k * ref).sum())
                better = ncc > best[3] + KIND_TIE or (ncc > best[3] - KIND_TIE and (best[1] is None or side > best[1])) if not inside \
                    else ncc > best[3]
                if better:
                    best = (kind, side, float(angle), max(ncc, best[3]))
    if best[3] < MIN_KIND_NCC:
        return None, None, None, best[3]
    return best


def find_support(image: np.ndarray) -> Support:
    """Where the target lies in a template image and how far it reaches (see the module docstring)."""
    image = np.ascontiguousarray(image, dtype=np.float32)
    h, w = image.shape
    (cx, cy), symmetry = _centre(image)
    half, heading, inside = _extent(image, cx, cy)
    kind, kind_side, angle, ncc = _recognise(image, cx, cy, half, heading, inside)
    side = 2.0 * half + (OUTLINE_PAD if inside else 0.0)
    return Support((cx, cy), side, heading, inside, kind, kind_side, angle, ncc, symmetry)


def prepare_template(template: Template) -> Tuple[Template, dict]:
    """The template reduced to its target's support (or the built-in model it shows), and the audit
    note that says what was done. Built-in and metric templates are returned as they are."""
    if template.size_m is not None or template.name in BUILTIN_TARGETS and _is_render(template):
        return template, {"name": template.name, "support": "built-in model"}
    sup = find_support(template.image)
    note = {"name": template.name, "width": int(template.image.shape[1]), "height": int(template.image.shape[0]),
            **sup.to_dict()}
    size = max(8, int(round(sup.side)))
    if sup.kind is not None:
        # the model as drawn (its orientation is the one angles are reported in): the search turns it
        size = max(8, int(round(sup.kind_side)))
        image = render_target(sup.kind, size)
        mask = None
        note["used"] = f"built-in {sup.kind} model, {size} px (angles relative to it; the crop shows it turned " \
                       f"{sup.kind_angle_deg:.1f} deg)"
    elif sup.cropped or abs(sup.centre[0] - template.image.shape[1] / 2.0) > 0.25 \
            or abs(sup.centre[1] - template.image.shape[0] / 2.0) > 0.25:
        image = cv2.getRectSubPix(template.image, (size, size), (sup.centre[0] - 0.5, sup.centre[1] - 0.5))
        # the outline (without the pad past it) at its heading; a circle's has no corners to check
        # (an empty mask: the crop's corners are the ground of the place it was cut from)
        if sup.heading_deg is None:
            mask = np.zeros((size, size), dtype=bool)
        else:
            mask = _square_mask(size, sup.side - OUTLINE_PAD, sup.heading_deg)
        note["used"] = f"the crop's target support, {size} px around its centre"
    else:
        note["used"] = "the whole template"
        return template, note
    return Template(template.name, np.ascontiguousarray(image, dtype=np.float32), template.size_m, mask), note


def _square_mask(size: int, side: float, heading: float) -> np.ndarray:
    """Pixels of a ``size`` px image inside a square of ``side`` px about its centre, turned by ``heading``."""
    yy, xx = np.mgrid[0:size, 0:size] + 0.5
    dx, dy = xx - size / 2.0, yy - size / 2.0
    c, s = math.cos(math.radians(heading)), math.sin(math.radians(heading))
    return np.maximum(np.abs(c * dx + s * dy), np.abs(-s * dx + c * dy)) <= side / 2.0 - 0.5


def _is_render(template: Template) -> bool:
    """Whether a template named like a built-in kind is exactly its render (not a user's file)."""
    side = template.image.shape[0]
    if template.image.shape[1] != side:
        return False
    return bool(np.array_equal(template.image, render_target(template.name, side)))


def prepare_templates(templates: Sequence[Template]) -> Tuple[List[Template], List[dict]]:
    out, notes = [], []
    for t in templates:
        prepared, note = prepare_template(t)
        out.append(prepared)
        notes.append(note)
    return out, notes
