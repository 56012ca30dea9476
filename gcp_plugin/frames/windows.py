"""Where a frame is searched: windows around the predicted GCPs (merged where one box costs no
more), searched with the orthophoto engine's tile search at the sizes the pose allows, the
best-predicted GCP first (:func:`progressive_search`)."""

import math
import threading
from typing import Dict, List, Optional, Tuple

import numpy as np

from ..camera import pose_posterior
from ..params import parse_scales
from ..search import search_tile
from ..search_plan import build_plan
from .model import FrameContext
from .observations import gate_reasons

_LOCAL = threading.local()
_PLANS: Dict[tuple, object] = {}


_PLANS: Dict[tuple, object] = {}
_PLANS_LOCK = threading.Lock()


_PLANS_LOCK = threading.Lock()
SIZE_STEP = 1.02  # expected sizes are rounded to 2 % steps, so windows share search plans


def _size_keys(lo_px: float, hi_px: float) -> Tuple[int, int]:
    """The 2 % steps (powers of SIZE_STEP) that hold target sides lo_px to hi_px."""
    lo_k = int(math.floor(math.log(max(lo_px, 1.0)) / math.log(SIZE_STEP)))
    hi_k = int(math.ceil(math.log(max(hi_px, lo_px, 1.0)) / math.log(SIZE_STEP)))
    return lo_k, hi_k


def size_plan(templates, lo_px: float, hi_px: float, rotation: bool):
    """The search plan for targets between lo_px and hi_px (sides in pixels), cached by 2 % steps."""
    lo_k, hi_k = _size_keys(lo_px, hi_px)
    key = (tuple(t.name for t in templates), lo_k, hi_k, rotation)
    with _PLANS_LOCK:
        plan = _PLANS.get(key)
    if plan is None:
        lo, hi = SIZE_STEP ** lo_k, SIZE_STEP ** hi_k
        scales = parse_scales(f"{lo:.4f}:{hi:.4f}")
        factors = [1.0 / float(min(t.image.shape)) for t in templates]  # scales are then target sides in px
        plan = build_plan(list(templates), scales, rotation, factors)
        with _PLANS_LOCK:
            if len(_PLANS) > 256:
                _PLANS.clear()
            _PLANS[key] = plan
    return plan


def window_rect(cx: float, cy: float, half: float, w: int, h: int) -> Optional[Tuple[int, int, int, int]]:
    x0, y0 = int(max(0, math.floor(cx - half))), int(max(0, math.floor(cy - half)))
    x1, y1 = int(min(w, math.ceil(cx + half))), int(min(h, math.ceil(cy + half)))
    return (x0, y0, x1, y1) if x1 - x0 >= 8 and y1 - y0 >= 8 else None


def _contains(a, b) -> bool:
    return a[0] <= b[0] and a[1] <= b[1] and a[2] >= b[2] and a[3] >= b[3]


def _area(r) -> int:
    return (r[2] - r[0]) * (r[3] - r[1])


def merge_rects(items: List[Tuple[Tuple[int, int, int, int], float, float]]):
    """Merge (rect, lo_px, hi_px) windows whose bounding box costs no more than the two apart."""
    items = list(items)
    merged = True
    while merged:
        merged = False
        for i in range(len(items)):
            for j in range(i + 1, len(items)):
                (a, alo, ahi), (b, blo, bhi) = items[i], items[j]
                u = (min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3]))
                if _area(u) <= _area(a) + _area(b):
                    items[i] = (u, min(alo, blo), max(ahi, bhi))
                    del items[j]
                    merged = True
                    break
            if merged:
                break
    return items


class Searcher:
    """Searches windows of one decoded frame; candidates in frame pixels.

    A window is skipped only when an earlier search covered both its rectangle and its target
    sizes (the same 2 % steps or a wider range): a GCP whose window lies inside another's but
    whose target is smaller or larger (an oblique frame: near and far) is searched at its own sizes.
    """

    def __init__(self, grey, ctx: FrameContext, detect_params):
        self.grey, self.ctx, self.dp = grey, ctx, detect_params
        self.done: List[Tuple[Tuple[int, int, int, int], Optional[Tuple[int, int]]]] = []  # (rect, size steps)
        self.cands: list = []
        self.pixels = 0
        self.flooded = False

    def covered(self, rect, keys: Optional[Tuple[int, int]]) -> bool:
        return any(_contains(r, rect) and (k is None or (k[0] <= keys[0] and k[1] >= keys[1]))
                   for r, k in self.done)

    def run(self, rect, lo_px: float, hi_px: float) -> None:
        if rect is None:
            return
        coded = bool(self.ctx.params.coded)
        keys = None if coded else _size_keys(lo_px, hi_px)  # coded markers are found at any size
        if self.covered(rect, keys):
            return
        x0, y0, x1, y1 = rect
        plan = None if coded else size_plan(self.ctx.templates, lo_px, hi_px, self.ctx.params.rotation)
        if plan is not None and min(y1 - y0, x1 - x0) < plan.largest_footprint + 4:
            return  # too small for these sizes (not recorded: smaller sizes may fit)
        sub = np.ascontiguousarray(self.grey[y0:y1, x0:x1], dtype=np.float32)
        valid = np.ones(sub.shape, dtype=bool)
        cands, raw = search_tile(sub, valid, plan, self.dp)
        if raw > self.dp.max_candidates_per_tile:
            self.flooded = True
        for c in cands:
            c.x += x0
            c.y += y0
            c.flooded = raw > self.dp.max_candidates_per_tile
            c.plan = plan
            self.cands.append(c)
        self.done.append((rect, keys))
        self.pixels += _area(rect)


FIT_SIGMA_PX = 2.0  # a detection's error plus what the pinhole model leaves out (distortion, relief), px


FIT_SIGMA_PX = 2.0  # a detection's error plus what the pinhole model leaves out (distortion, relief), px
FIT_K = 1.5  # window radius: this many times the predicted spread, plus the GCP's base tolerance


FIT_K = 1.5  # window radius: this many times the predicted spread, plus the GCP's base tolerance
FIT_MIN_RADIUS_PX = 8.0


def progressive_search(searcher: "Searcher", placed, unc, xyz, uv, radii, order, ranges, sizes, tol0, full, pad, w, h) -> bool:
    """Search the best-predicted GCP in its full window; once it is found unambiguously, the pose
    errors are fitted to every GCP found so far (:func:`camera.pose_posterior`) and the next GCP
    (the one the fit predicts best) is searched in a window of what the fit leaves uncertain.

    A GCP not found where the fit puts it is searched in its full window (the shortcut never
    loses a target); after two such misses that outnumber the confirmations, the anchor is
    suspect and the remaining GCPs get their full windows. A GCP the fit puts outside the frame
    is not searched once a second GCP was found where the fit said (the fit is confirmed);
    otherwise it gets its full window too. Returns whether the shortcut ran (else
    the caller searches every full window). The candidates found are associated afterwards with
    the full windows as if all had been searched in full: the shortcut decides where to look,
    never who is who.
    """
    min_threshold = searcher.ctx.params.min_threshold

    def near(cx, cy, r):
        return [c for c in searcher.cands if math.hypot(c.x - cx, c.y - cy) <= r]

    a = order[0]
    searcher.run(full(a), *ranges[a])
    # The anchor: the one strong candidate of the window (weak ones, which the gate doubts, are
    # left to the association); with two strong ones (a decoy target beside it) nothing is assumed.
    first = [c for c in near(uv[a, 0], uv[a, 1], radii[a]) if not gate_reasons(c, min_threshold)]
    if len(first) != 1:
        return False
    c = first[0]
    if [j for j in order if math.hypot(c.x - uv[j, 0], c.y - uv[j, 1]) <= radii[j]] != [a]:
        return False
    anchors = {a: c}
    rest = list(order[1:])
    misses = 0
    outside: List[int] = []
    post, fitted = None, None
    while rest:
        keys = list(anchors)
        if fitted != keys:  # the fit of the anchors, predicting every GCP of the frame
            post = pose_posterior(placed, unc, xyz[keys], [(anchors[k].x, anchors[k].y) for k in keys], xyz[order],
                                  sigma_px=FIT_SIGMA_PX)
            fitted = keys
        at = {g: q for q, g in enumerate(order)}
        n = min(range(len(rest)), key=lambda q: (post.spread_px[at[rest[q]]], rest[q]))
        j = rest.pop(n)
        cx, cy = (float(v) for v in post.predicted[at[j]])
        spread = float(post.spread_px[at[j]])
        r = max(FIT_K * spread, FIT_MIN_RADIUS_PX) + tol0[j]
        if not (math.isfinite(cx) and math.isfinite(cy) and math.isfinite(r)):
            searcher.run(full(j), *ranges[j])
            continue
        if cx < -r or cy < -r or cx > w + r or cy > h + r:
            outside.append(j)  # the fit puts it outside the frame: trusted once a second GCP confirms the fit
            continue
        lo, hi = ranges[j]
        ratios = [k.footprint / sizes[g] for g, k in anchors.items() if k.marker_id is None and sizes.get(g)]
        if ratios and sizes.get(j):
            ratio = float(np.median(ratios))
            lo, hi = max(lo, sizes[j] * ratio / 1.08), min(hi, sizes[j] * ratio * 1.08)
            if lo > hi:
                lo, hi = ranges[j]
        searcher.run(window_rect(cx, cy, r + pad[j], w, h), lo, hi)
        found = near(cx, cy, r)
        strong = [k for k in found if not gate_reasons(k, min_threshold)]
        if not found:
            misses += 1
            searcher.run(full(j), *ranges[j])  # not where the others say: look in its full window
            if misses >= 2 and misses >= len(anchors):
                for g in rest + outside:  # the anchors are suspect: full windows for the rest
                    searcher.run(full(g), *ranges[g])
                return True
        elif len(strong) == 1 and all(strong[0] is not k for k in anchors.values()):
            anchors[j] = strong[0]
    if len(anchors) < 2:  # the fit rests on the first GCP alone: what it puts outside gets its full window
        for g in outside:
            searcher.run(full(g), *ranges[g])
    return True
