"""Oblique frames without a pose: targets the view foreshortens, searched again on the frame squeezed across.

A frame tilted from nadir sees a square target shorter along the tilt: at 30-35 degrees from nadir
it is 0.6-0.8 as high as wide. The search matches the template turned and scaled, not stretched,
so such a target scores lower, its pattern seems to go on beyond its outline along its long axis
(the gate's continuation check), and the furthest ones are missed. A drone's camera tilts forward
(gimbal pitch), so the squeeze is along the frame's columns: the frame squeezed across by the same
factor (its width times SQUEEZES, rows kept) shows those targets square again, and they are searched
there with everything the gate asks for. The centres of symmetry and template fits are found in the
squeezed frame and mapped back exactly (x divided by the factor: a squeeze is affine, and the centre
of a point-symmetric pattern stays its centre under an affine map); their sigma is divided by the
factor too (a conservative bound: the x-component grows that much).

The squeezed search runs only where the plain one left doubt (:func:`wants_squeeze`: a hit the gate
sends to review as ``low_confidence``), so a nadir block pays nothing for it. Once it has found a hit
in a frame of the run, the frames left without a gate-passing hit are searched again with it
(:func:`retry_squeezed`): a frame tilted so far that the plain search found nothing at all. Of two
hits on one target the one the gate passes is kept, then the higher score (:func:`prefer`).

Measured on rendered oblique and mixed blocks (15-35 degrees, ``benchmarks/naming_renders.py``):
the plain search found 18 of 22 targets of oblique block 0 and validated 11; with the frame also
squeezed by 0.8 and 0.65, 21 of 22 validated; no false hit in any of 4 blocks.
"""

from concurrent.futures import ThreadPoolExecutor
from typing import List, Sequence

import numpy as np

from ..decode import frame_grey
from ..io import plan_tiles
from ..match import NMS_FRACTION, Candidate, suppress
from ..opencv import cv2
from ..params import DetectParams
from ..search import check_windows, coarse_boxes, search_tile
from ..search_plan import SearchPlan

SQUEEZES = (0.8, 0.65)  # the widths the frame is squeezed to: targets 0.72-0.9 and 0.58-0.72 as high as wide


def wants_squeeze(reasons: Sequence[Sequence[str]]) -> bool:
    """Whether the plain search left doubt a squeezed one may settle: a hit the gate finds weak."""
    return any("low_confidence" in r for r in reasons)


def retry_squeezed(outcomes: Sequence) -> List[int]:
    """Indices of the pose-free frames to search again with the squeeze, whatever their plain search
    found: once a frame of the run has a hit that only the squeezed search found (the block is
    oblique), every pose-free frame that has no gate-passing hit and did not squeeze (its outcome keeps
    the plain search's hits for it, ``FrameOutcome.plain``: only the squeezed search is added). Its targets may
    all be too foreshortened to leave the plain search even a weak hit. A nadir block, where no
    squeezed search ever finds a hit, pays nothing; the choice depends on the first searches alone,
    never on their order or the workers."""
    free = [o for o in outcomes if o.pose_free is not None and o.status == "ok"]
    if not any(d.squeeze for o in free for d in o.detections):
        return []
    return sorted(o.index for o in free if o.plain is not None)


def squeezed_candidates(path: str, width: int, height: int, plan: SearchPlan, dp: DetectParams, chunk: int,
                        overlap: int, factor: int = 1, squeezes: Sequence[float] = SQUEEZES,
                        cancelled=None, threads: int = 1) -> List[Candidate]:
    """The hits of ``plan`` on the frame squeezed across by each factor, in the frame's own px; ``factor``:
    the decimation of the plain search's coarse read (io.overview_factor), 1 for none. ``threads``: the
    factors searched side by side (a frame searched again alone, while the other cores wait); the hits are
    the same, in the same order."""
    grey = frame_grey(path, width, height).astype(np.float32)  # a frame is valid everywhere

    def one(a: float) -> List[Candidate]:
        # a width on whole coarse pixels (the mapping stays exact: it uses the grid's own factor)
        f = factor if factor > 1 and height % factor == 0 and width * a >= factor else 1
        ws = max(1, f * int(round(width * a / f)))
        scale = ws / float(width)  # the exact factor of the squeezed grid
        g = cv2.resize(grey, (ws, height), interpolation=cv2.INTER_AREA)
        # the coarse search on the squeezed frame decimated as the plain search reads its overview, each
        # candidate checked on its full-resolution window
        coarse = cv2.resize(g, (ws // f, height // f), interpolation=cv2.INTER_AREA) if f > 1 else None
        found: List[Candidate] = []
        for tile in plan_tiles(ws, height, chunk, overlap):
            if coarse is None or tile.col % f or tile.row % f or tile.width % f or tile.height % f:
                # a tile off the coarse grid: searched at full resolution (a cut would shift its candidates)
                gt = np.ascontiguousarray(g[tile.row:tile.row + tile.height, tile.col:tile.col + tile.width])
                cands, raw = search_tile(gt, np.ones(gt.shape, dtype=bool), plan, dp, cancelled)
            else:
                ct = np.ascontiguousarray(coarse[tile.row // f:(tile.row + tile.height) // f,
                                                 tile.col // f:(tile.col + tile.width) // f])
                cands, raw, boxes = coarse_boxes(ct, np.ones(ct.shape, dtype=bool), tile, plan, dp, cancelled)
                windows = [(g[b.row:b.row + b.height, b.col:b.col + b.width].astype(np.float32),
                            np.ones((b.height, b.width), dtype=bool)) for b in boxes]
                cands = check_windows(cands, boxes, windows, tile, plan, dp, cancelled)
            for c in cands:
                c.x = (c.x + tile.col) / scale
                c.y += tile.row
                c.sigma_px = c.sigma_px / scale if c.sigma_px is not None else None
                c.flooded = raw > dp.max_candidates_per_tile
                c.squeeze = round(scale, 4)
                found.append(c)
        return suppress(found)  # one hit per target and factor across the tiles' overlaps (and its ambiguity)

    if threads > 1 and len(squeezes) > 1:
        with ThreadPoolExecutor(min(threads, len(squeezes))) as pool:
            return [c for part in pool.map(one, squeezes) for c in part]
    return [c for a in squeezes for c in one(a)]


def _reach(c: Candidate) -> float:
    """A hit's footprint across in the frame's own px (a squeezed hit is that much wider there)."""
    return float(c.footprint) / (c.squeeze or 1.0)


def prefer(cands: Sequence[Candidate], weak) -> List[Candidate]:
    """One hit per target: of hits closer than NMS_FRACTION of the larger footprint (across, in the frame's
    px), the one ``weak(c)`` is False for (the gate passes it), then the higher score. A target one of whose
    hits is ambiguous (a rival template) stays ambiguous, whichever hit is kept."""
    order = sorted(cands, key=lambda c: (bool(weak(c)), -float(c.score), c.y, c.x))
    kept: List[Candidate] = []
    for c in order:
        home = next((k for k in kept if np.hypot(c.x - k.x, c.y - k.y) < NMS_FRACTION * max(_reach(k), _reach(c))), None)
        if home is None:
            kept.append(c)
        elif c.ambiguous:
            home.ambiguous = True
    return kept
