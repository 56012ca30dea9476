"""Naming across frames: frames that see one or two targets are named through overlapping ones.

:func:`name_block` takes the frames of a block (detections per frame and a grey image of each, any
resolution) and the survey, and names every detection it can:

1. **Links.** SIFT features on each frame (longest side at most ``max_side`` px). Frames within
   ``window`` of each other in the sorted order (a flight's) are matched in full; other pairs (at
   most ``max_gap`` apart, when set) first by their strongest ``probe_features`` only, which is
   cheap, and each frame's ``max_candidates`` best of those in full (:func:`candidate_pairs`: a block
   of hundreds of frames costs a few full matches per frame, not one per pair). Full matches use
   the ratio test and a RANSAC homography. A link is kept when it has ``min_inliers`` inliers whose convex
   hull covers ``min_hull_frac`` of both frames, and the homography keeps orientation and a sane
   scale over the frame (a few matches on one bush make a degenerate homography: refused).
2. **Mosaic.** Linked frames form components. In each, the frame with the most detections is the
   root; every other frame is mapped into the root's pixels through the strongest links (a maximum
   spanning tree on inlier counts), then adjusted together over every link so that loops share out
   the drift (:func:`adjust_to_root`). Two detections of linked frames are one target when the link
   maps one within ``merge_frac`` of the other frame's diagonal of the other, each the other's
   nearest (a link's own accuracy, not a chain's drift); never two of one frame.
3. **Naming.** The targets of a component are named together by :func:`naming.name_points` in the
   root's pixels (looser tolerances: chained homographies drift). A frame with three or more
   detections is also named alone; an observation gets a name when the block and the frame agree
   (or one of them has no opinion: too few points, or a fit over its residual budget), or when one
   names it and the other is ambiguous among candidates that include that name, or doubts that name
   by its leave-one-out check (a frame alone with three to five targets often cannot choose or check;
   the block can). It is ``ambiguous_match`` when they disagree.
   A frame with fewer than three detections and no link is ``frame_not_connected``; a component
   with fewer than three targets ``not_enough_geometry``.

Residuals are in each frame's own pixels: the block fit's position of the name mapped back into
the frame. The features are :mod:`naming_features`' (a frame may bring its own, found in its frame
job: :func:`naming_features.frame_features`). SIFT and OpenCV's RANSAC are deterministic.
"""

from dataclasses import dataclass, field, replace
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
from scipy.optimize import least_squares

from .naming import (
    AMBIGUOUS,
    NOT_CONNECTED,
    NOT_ENOUGH,
    OUTLIER,
    OVER_BUDGET,
    FrameNaming,
    NamedObservation,
    NamingHints,
    NamingParams,
    name_points,
)
from .naming_features import Features, frame_features
from .opencv import cv2

BLOCK_NAMING = NamingParams(tol_frac=0.02, tol_rel=0.05, final_tol_frac=0.015, max_rms_frac=0.008)


@dataclass(frozen=True)
class BlockParams:
    max_side: int = 800  # features on each frame reduced to this longest side
    n_features: int = 2000
    ratio: float = 0.8
    ransac_px: float = 3.0  # RANSAC threshold at the reduced scale
    min_inliers: int = 30
    min_hull_frac: float = 0.03  # the inliers' convex hull, fraction of each frame's area
    max_scale_ratio: float = 4.0  # a link's local scale and anisotropy stay within this factor
    max_gap: Optional[int] = None  # only frames at most this far apart in the sorted order are matched
    window: int = 2  # frames this close in the sorted order (the flight's) are always matched in full
    probe_features: int = 400  # the strongest features of each frame, matched between every two frames first
    probe_min: int = 12  # RANSAC inliers among those for a pair to be matched in full ...
    max_candidates: int = 4  # ... for each frame's pairs with most of them, at most this many
    merge_frac: float = 0.015  # detections this close through a link (of the frame's diagonal) are one target
    naming: NamingParams = BLOCK_NAMING  # for the mosaic of a component
    block_gsd_tolerance: float = 2.0  # the mosaic's scale within a factor 1 + this of the root's GSD hint
    frame_naming: NamingParams = NamingParams()  # for a frame alone


@dataclass
class BlockFrame:
    key: str  # the frame's name; frames are processed in sorted key order
    pixels: Sequence[Tuple[float, float]]  # detections, engine convention, full-resolution px
    size: Tuple[int, int]  # full-resolution (width, height)
    grey: Optional[np.ndarray] = None  # uint8 image of the frame at any resolution (features)
    scores: Optional[Sequence[Optional[float]]] = None
    ids: Optional[Sequence[Optional[str]]] = None
    gsd_m: Optional[float] = None  # this frame's ground metres per px, measured (target size / its px size)
    position: Optional[Tuple[float, float]] = None  # its rough geotag: (E, N) of the ground its centre sees
    features: Optional[Features] = None  # found beforehand (naming_features.sift_features with these BlockParams)


@dataclass
class Link:
    a: str
    b: str
    inliers: int
    homography: List[List[float]]  # a's full-resolution px -> b's


@dataclass
class BlockNaming:
    frames: Dict[str, FrameNaming]  # per frame: observations with names or reasons
    links: List[Link]
    components: List[List[str]]
    how: Dict[str, str]  # per frame: "alone", "block:<root>" or "not connected"
    blocks: Dict[str, FrameNaming] = field(default_factory=dict)  # root -> naming of its mosaic
    to_root: Dict[str, List[List[float]]] = field(default_factory=dict)  # frame -> homography into its root's px


def _probe(fa: Features, fb: Features, p: BlockParams) -> int:
    """RANSAC inliers of a homography among the ratio-test matches of the two frames' strongest features."""
    if fa.probe is None or fb.probe is None or len(fa.probe) < 2 or len(fb.probe) < 2:
        return 0
    good = [m[0] for m in cv2.BFMatcher(cv2.NORM_L2).knnMatch(fa.probe, fb.probe, k=2)
            if len(m) == 2 and m[0].distance < p.ratio * m[1].distance]
    if len(good) < max(p.probe_min, 4):
        return 0
    good.sort(key=lambda m: (m.queryIdx, m.trainIdx))
    _, mask = cv2.findHomography(fa.probe_pts[[m.queryIdx for m in good]], fb.probe_pts[[m.trainIdx for m in good]],
                                 cv2.RANSAC, p.ransac_px, maxIters=2000, confidence=0.995)
    return int(mask.sum()) if mask is not None else 0


def candidate_pairs(keys: Sequence[str], feats: Dict[str, Features], p: BlockParams) -> List[Tuple[str, str]]:
    """The pairs of frames worth matching in full: neighbours within ``window`` in the sorted order,
    and for each frame the ``max_candidates`` other frames whose strongest features agree best (at
    least ``probe_min`` RANSAC inliers, :func:`_probe`: cheap). A pair kept by either frame is matched.
    Sorted, so the links never depend on the input order."""
    keep = set()
    score: Dict[Tuple[str, str], int] = {}
    for ia, a in enumerate(keys):
        for ib in range(ia + 1, len(keys)):
            if p.max_gap is not None and ib - ia > p.max_gap:
                break
            if ib - ia <= p.window:
                keep.add((a, keys[ib]))
                continue
            n = _probe(feats[a], feats[keys[ib]], p)
            if n >= p.probe_min:
                score[(a, keys[ib])] = n
    for k in keys:
        mine = sorted(((n, pair) for pair, n in score.items() if k in pair), key=lambda t: (-t[0], t[1]))
        keep.update(pair for _, pair in mine[: p.max_candidates])
    return sorted(keep)


def map_points(h: np.ndarray, pts: np.ndarray) -> np.ndarray:
    pts = np.asarray(pts, float).reshape(-1, 2)
    q = pts @ h[:, :2].T + h[:, 2]
    return q[:, :2] / q[:, 2:3]


def _sane(h: np.ndarray, size: Tuple[int, int], p: BlockParams) -> bool:
    """The homography keeps orientation and a bounded scale over the frame, corners stay convex."""
    w, hh = size
    corners = np.array([[0, 0], [w, 0], [w, hh], [0, hh]], float)
    q = corners @ h[:, :2].T + h[:, 2]
    if np.any(q[:, 2] <= 0):
        return False
    mapped = (q[:, :2] / q[:, 2:3]).astype(np.float32)
    if not cv2.isContourConvex(mapped.reshape(-1, 1, 2)):
        return False
    for x, y in np.vstack([corners, [[w / 2, hh / 2]]]):
        e = 1.0
        a = map_points(h, [[x, y], [x + e, y], [x, y + e]])
        j = np.column_stack([a[1] - a[0], a[2] - a[0]])
        s = np.linalg.svd(j, compute_uv=False)
        if np.linalg.det(j) <= 0 or s[1] <= 0 or s[0] / s[1] > p.max_scale_ratio:
            return False
        if not (1.0 / p.max_scale_ratio <= np.sqrt(s[0] * s[1]) <= p.max_scale_ratio):
            return False
    return True


def link(fa: Features, fb: Features, size_a, size_b, p: BlockParams) -> Optional[Tuple[int, np.ndarray]]:
    """(inliers, homography a -> b) when the two frames overlap convincingly, else None."""
    if fa.desc is None or fb.desc is None or len(fa.pts) < p.min_inliers or len(fb.pts) < p.min_inliers:
        return None
    pairs = cv2.BFMatcher(cv2.NORM_L2).knnMatch(fa.desc, fb.desc, k=2)
    good = [m[0] for m in pairs if len(m) == 2 and m[0].distance < p.ratio * m[1].distance]
    if len(good) < p.min_inliers:
        return None
    good.sort(key=lambda m: (m.queryIdx, m.trainIdx))
    src = fa.pts[[m.queryIdx for m in good]]
    dst = fb.pts[[m.trainIdx for m in good]]
    h, mask = cv2.findHomography(src, dst, cv2.RANSAC, p.ransac_px * max(fa.factor, fb.factor), maxIters=4000, confidence=0.999)
    if h is None or mask is None:
        return None
    inl = mask.ravel().astype(bool)
    n = int(inl.sum())
    if n < p.min_inliers:
        return None
    for pts, (w, hh) in ((src[inl], size_a), (dst[inl], size_b)):
        if cv2.contourArea(cv2.convexHull(pts.astype(np.float32))) < p.min_hull_frac * w * hh:
            return None
    if not _sane(h, size_a, p) or not _sane(np.linalg.inv(h), size_b, p):
        return None
    return n, h


def _components(keys: List[str], links: List[Link]) -> List[List[str]]:
    parent = {k: k for k in keys}

    def find(k):
        while parent[k] != k:
            parent[k] = parent[parent[k]]
            k = parent[k]
        return k

    for ln in links:
        ra, rb = find(ln.a), find(ln.b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    groups: Dict[str, List[str]] = {}
    for k in keys:
        groups.setdefault(find(k), []).append(k)
    return sorted((sorted(v) for v in groups.values()), key=lambda v: v[0])


def tree_to_root(root: str, members: List[str], links: List[Link]) -> Dict[str, np.ndarray]:
    """Homography of each member into the root's px along a maximum spanning tree (Prim, by inliers)."""
    to_root = {root: np.eye(3)}
    edges = [ln for ln in links if ln.a in members and ln.b in members]
    while len(to_root) < len(members):
        best = None
        for ln in edges:
            h = np.array(ln.homography)
            for src, dst, h_src_dst in ((ln.a, ln.b, h), (ln.b, ln.a, None)):
                if dst in to_root and src not in to_root:
                    if best is None or (ln.inliers, src) > (best[0], best[1]):
                        best = (ln.inliers, src, dst, h_src_dst if h_src_dst is not None else np.linalg.inv(h))
        if best is None:
            break
        _, src, dst, h_src_dst = best
        to_root[src] = to_root[dst] @ h_src_dst
    return to_root


def adjust_to_root(root: str, to_root: Dict[str, np.ndarray], links: Sequence[Link],
                   sizes: Dict[str, Tuple[int, int]], grid: int = 4) -> Dict[str, np.ndarray]:
    """The homographies into the root's px adjusted together over every link of the component, not
    only the spanning tree's: where links close a loop (strips of a flight), the drift a chain piles
    up is shared out. Each link asks that a grid of points of its first frame (those its homography
    keeps inside the second) land at the same root px through either frame. The root stays fixed, and
    so do frames tied to it only through links with fewer than 4 such points (nothing holds their scale);
    without a loop the tree's homographies already satisfy every link and come back unchanged. An
    adjustment that turns a frame's outline over or changes its area in the root over 2x is not kept."""
    keys = sorted(k for k in to_root if k != root)
    inner = [ln for ln in links if ln.a in to_root and ln.b in to_root]
    if not keys or len(inner) <= len(keys):
        return to_root
    pts = {}
    for ln in inner:
        w, h = sizes[ln.a]
        gx, gy = np.meshgrid((np.arange(grid) + 0.5) * w / grid, (np.arange(grid) + 0.5) * h / grid)
        src = np.column_stack([gx.ravel(), gy.ravel()])
        dst = map_points(np.array(ln.homography), src)
        wb, hb = sizes[ln.b]
        keep = (dst[:, 0] >= 0) & (dst[:, 0] <= wb) & (dst[:, 1] >= 0) & (dst[:, 1] <= hb)
        if keep.sum() >= 4:
            pts[(ln.a, ln.b)] = (src[keep], dst[keep])
    scale = float(np.hypot(*sizes[root]))
    start = {k: to_root[k] / to_root[k][2, 2] for k in keys}

    # only frames tied to the root through links with points on the grid move: frames that reach it
    # only through links too small for the grid would otherwise shrink to one point together (every
    # link's residual is then zero; the 12 MPix renders' mosaic named nothing so); they keep the tree's
    # homographies
    tied, grow = {root}, True
    while grow:
        grow = False
        for a, b in pts:
            if (a in tied) != (b in tied):
                tied |= {a, b}
                grow = True
    fixed = {k: to_root[k] for k in to_root if k not in tied}
    keys = [k for k in keys if k in tied]
    if not keys:
        return to_root

    def unpack(x) -> Dict[str, np.ndarray]:
        out = {root: to_root[root], **fixed}
        for n, k in enumerate(keys):
            out[k] = np.append(x[8 * n: 8 * n + 8], 1.0).reshape(3, 3)
        return out

    def residuals(x):
        hs = unpack(x)
        r = [(map_points(hs[a], src) - map_points(hs[b], dst)).ravel() / scale for (a, b), (src, dst) in sorted(pts.items())]
        return np.concatenate(r) if r else np.zeros(1)

    x0 = np.concatenate([start[k].ravel()[:8] for k in keys])
    if 2 * sum(len(src) for src, _ in pts.values()) < len(x0):
        return to_root  # too little overlap on the grid to adjust anything
    sol = least_squares(residuals, x0, method="lm", x_scale="jac", max_nfev=200 * len(x0))
    if not sol.success or not np.all(np.isfinite(sol.x)):
        return to_root
    out = unpack(sol.x)
    for k in keys:  # an adjusted frame keeps its footprint's orientation and, within 2x, its area in the root
        before, after = _footprint_area(start[k], sizes[k]), _footprint_area(out[k], sizes[k])
        if not (before > 0 and after > 0 and 0.5 <= after / before <= 2.0):
            return to_root
    return out


def _footprint_area(h: np.ndarray, size: Tuple[int, int]) -> float:
    """Signed area of a frame's outline mapped by ``h`` (positive: orientation kept)."""
    w, hh = size
    q = map_points(h, np.array([[0.0, 0.0], [w, 0.0], [w, hh], [0.0, hh]]))
    x, y = q[:, 0], q[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def merge_targets(frames: Dict[str, BlockFrame], to_root: Dict[str, np.ndarray], links: Sequence[Link], merge_frac: float,
                  root: Optional[str] = None):
    """Targets of a component: lists of (frame key, detection index), and their mean positions in the
    root's px. Two detections are one target when a direct link maps one within ``merge_frac`` of the
    other frame's diagonal of the other, each the other's nearest: only a link's own accuracy counts,
    never the drift of a chain of them. Targets of frames with no direct link then meet where they
    land in the root's px (within ``merge_frac`` of its diagonal, nearest first). A target never
    holds two detections of one frame."""
    node = {(k, i): (k, i) for k in to_root for i in range(len(frames[k].pixels))}

    def find(x):
        while node[x] != x:
            node[x] = node[node[x]]
            x = node[x]
        return x

    members = {x: {x[0]} for x in node}
    for ln in sorted(links, key=lambda ln: (ln.a, ln.b)):
        if ln.a not in to_root or ln.b not in to_root:
            continue
        fa, fb = frames[ln.a], frames[ln.b]
        if not len(fa.pixels) or not len(fb.pixels):
            continue
        mapped = map_points(np.array(ln.homography), fa.pixels)
        pb = np.asarray(fb.pixels, float).reshape(-1, 2)
        d = np.hypot(mapped[:, None, 0] - pb[None, :, 0], mapped[:, None, 1] - pb[None, :, 1])
        tol = merge_frac * float(np.hypot(*fb.size))
        pairs = sorted((float(d[i, j]), i, j) for i in range(len(mapped)) for j in range(len(pb))
                       if d[i, j] <= tol and d[i, j] == d[i].min() and d[i, j] == d[:, j].min())
        for _, i, j in pairs:
            ra, rb = find((ln.a, i)), find((ln.b, j))
            if ra != rb and not (members[ra] & members[rb]):
                keep, gone = min(ra, rb), max(ra, rb)
                node[gone] = keep
                members[keep] |= members.pop(gone)
    # frames without a direct link: their targets meet in the root's px (within merge_frac of its
    # diagonal), nearest first, never two of one frame
    pos = {}
    for k in to_root:
        if len(frames[k].pixels):
            for i, q in enumerate(map_points(to_root[k], frames[k].pixels)):
                pos[(k, i)] = q
    nodes_of: Dict[Tuple[str, int], List[Tuple[str, int]]] = {}
    for x in sorted(node):
        nodes_of.setdefault(find(x), []).append(x)
    centres_of = {r: np.mean([pos[x] for x in xs], axis=0) for r, xs in nodes_of.items()}
    if root is not None:
        tol = merge_frac * float(np.hypot(*frames[root].size))
        while True:
            roots = sorted(nodes_of)
            close = sorted((float(np.hypot(*(centres_of[a] - centres_of[b]))), a, b) for ia, a in enumerate(roots)
                           for b in roots[ia + 1:] if not (members[a] & members[b])
                           and float(np.hypot(*(centres_of[a] - centres_of[b]))) <= tol)
            if not close:
                break
            _, a, b = close[0]
            keep, gone = min(a, b), max(a, b)
            node[gone] = keep
            members[keep] |= members.pop(gone)
            nodes_of[keep] = sorted(nodes_of[keep] + nodes_of.pop(gone))
            centres_of.pop(gone)
            centres_of[keep] = np.mean([pos[x] for x in nodes_of[keep]], axis=0)
    clusters = sorted(nodes_of.values())
    centres = [centres_of[c[0]] for c in clusters]  # a group's root is its smallest node
    return clusters, centres


def _empty(frame: BlockFrame, reason: str) -> FrameNaming:
    obs = [NamedObservation(i, (float(x), float(y)), reason=reason) for i, (x, y) in enumerate(frame.pixels)]
    for i, o in enumerate(obs):
        mid = frame.ids[i] if frame.ids is not None else None
        if mid is not None:
            o.name, o.reason, o.coded = str(mid), None, True
    return FrameNaming(None, None, None, None, None, 0, None, None, 0, None, 0, obs, reason)


def name_block(frames: Sequence[BlockFrame], names: Sequence[str], ground: Sequence[Tuple[float, float]],
               hints: NamingHints = NamingHints(), params: BlockParams = BlockParams()) -> BlockNaming:
    """Name the detections of every frame, alone or through overlapping frames (module doc)."""
    p = params
    by_key = {f.key: f for f in frames}
    if len(by_key) != len(frames):
        raise ValueError("frame keys must be unique")
    keys = sorted(by_key)
    feats = {k: frame_features(by_key[k], p) for k in keys}
    links: List[Link] = []
    for a, b in candidate_pairs(keys, feats, p):
        got = link(feats[a], feats[b], by_key[a].size, by_key[b].size, p)
        if got is not None:
            links.append(Link(a, b, got[0], got[1].tolist()))
    comps = _components(keys, links)
    own = {k: name_points(by_key[k].pixels, names, ground, by_key[k].size, by_key[k].scores, by_key[k].ids,
                          _hints(hints, by_key[k]), p.frame_naming) for k in keys}
    out = BlockNaming({}, links, comps, {})
    for members in comps:
        if len(members) == 1:
            k = members[0]
            if len(by_key[k].pixels) < 3:
                out.frames[k] = _empty(by_key[k], NOT_CONNECTED)
            else:
                out.frames[k] = own[k]
            out.how[k] = "alone" if len(by_key[k].pixels) >= 3 else "not connected"
            continue
        root = sorted(members, key=lambda k: (-whole_count(by_key[k]), -sum(ln.inliers for ln in links if k in (ln.a, ln.b)), k))[0]
        to_root = adjust_to_root(root, tree_to_root(root, members, links), links, {k: by_key[k].size for k in members})
        out.to_root.update({k: h.tolist() for k, h in to_root.items()})
        clusters, centres = merge_targets(by_key, to_root, links, p.merge_frac, root)
        ids = []
        for c in clusters:
            got = sorted({by_key[k].ids[i] for k, i in c if by_key[k].ids is not None and by_key[k].ids[i] is not None})
            ids.append(got[0] if len(got) == 1 else None)
        scores = [max((by_key[k].scores[i] or 0.0) if by_key[k].scores is not None else 0.0 for k, i in c) for c in clusters]
        block = name_points([tuple(c) for c in centres], names, ground, by_key[root].size, scores, ids,
                            _hints(hints, by_key[root], p.block_gsd_tolerance), p.naming)
        out.blocks[root] = block
        where = {m: ci for ci, c in enumerate(clusters) for m in c}
        fitted = _fitted(block, names, ground)
        for k in members:
            out.how[k] = f"block:{root}" if k in to_root else "not connected"
            out.frames[k] = combine_namings(by_key[k], own[k], block, where, k, to_root.get(k), fitted)
    return out


EDGE_FRAC = 0.03  # whole_count: detections this close to the frame's edge (of its diagonal) are not counted


def whole_count(frame: BlockFrame) -> int:
    """Detections of the frame that are not at its edge (farther than EDGE_FRAC of its diagonal from
    it): the root of a component is the frame with the most. A hit on a target the edge cuts does not
    make a frame the root over one that sees as many whole targets."""
    w, h = frame.size
    m = EDGE_FRAC * float(np.hypot(w, h))
    return sum(1 for x, y in frame.pixels if m <= x <= w - m and m <= y <= h - m)


def _hints(hints: NamingHints, frame: BlockFrame, tolerance: Optional[float] = None) -> NamingHints:
    """The frame's measured GSD replaces a rough one given for the whole block, its geotag is its
    position hint; ``tolerance`` widens
    the GSD's (the mosaic in an oblique root's px runs through many scales)."""
    out = replace(hints, gsd_m=frame.gsd_m) if frame.gsd_m else hints
    if frame.position is not None:
        out = replace(out, position=tuple(frame.position))
    return replace(out, gsd_tolerance=max(out.gsd_tolerance, tolerance)) if tolerance is not None else out


def _fitted(block: FrameNaming, names, ground) -> Dict[str, np.ndarray]:
    """Root px of every survey point under the block's fit."""
    if block.matrix is None:
        return {}
    h = np.array(block.matrix)
    e0, n0 = block.origin
    g = np.array([[x - e0, -(y - n0)] for x, y in ground], float)
    return {n: q for n, q in zip(names, map_points(h, g))}


def combine_namings(frame: BlockFrame, own: FrameNaming, block: FrameNaming, where, key: str, h_root, fitted) -> FrameNaming:
    """One frame's observations from its own naming and its component's."""
    res = _empty(frame, None)
    res.fit, res.matrix, res.origin = block.fit, block.matrix, block.origin
    res.explained, res.rms_px, res.similarity_rms_px = block.explained, block.rms_px, block.similarity_rms_px
    res.rival_explained, res.rival_rms_px = block.rival_explained, block.rival_rms_px
    res.gsd_m, res.heading_deg, res.hypotheses = block.gsd_m, block.heading_deg, block.hypotheses
    inv = np.linalg.inv(h_root) if h_root is not None else None
    for i, o in enumerate(res.observations):
        if o.coded:
            continue
        b = block.observations[where[(key, i)]] if (key, i) in where else None
        mine = own.observations[i]
        opinions = [x for x in (b, mine) if x is not None and x.reason not in (NOT_ENOUGH, NOT_CONNECTED, OVER_BUDGET)]
        named = sorted({x.name for x in opinions if x.name})
        cands = sorted({c for x in opinions for c in x.candidates} | set(named))
        if not opinions:
            o.reason = NOT_ENOUGH if b is not None else NOT_CONNECTED
        elif len(named) == 1 and all(x.name == named[0] or (x.reason in (AMBIGUOUS, OUTLIER) and named[0] in x.candidates)
                                     for x in opinions):
            o.name, o.reason = named[0], None
            if inv is not None and o.name in fitted:
                q = map_points(inv, [fitted[o.name]])[0]
                o.residual_px = float(np.hypot(q[0] - o.pixel[0], q[1] - o.pixel[1]))
        else:
            reasons = [x.reason for x in opinions if x.reason]
            o.reason = AMBIGUOUS if (named or AMBIGUOUS in reasons) else reasons[0]
            o.candidates = tuple(cands)
    if not any(o.name for o in res.observations if not o.coded):
        res.reason = block.reason
    return res
