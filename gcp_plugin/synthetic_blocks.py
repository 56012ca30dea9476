"""Synthetic blocks of frames without poses: overlapping JPEGs of surveyed cross targets, with the truth.

A *block* is what a kite, a pole or a sloppy flight over a small site gives: frames of one scene
(5-12 surveyed ``cross`` targets on textured ground) taken from anywhere, nadir or oblique (tilt
from nadir in :attr:`BlockSpec.tilt_deg`, any heading, height varying by :attr:`BlockSpec.height_var`
around the nominal one), each seeing 1-5 targets, some only one, and a few *lone* frames that
overlap no other frame. The JPEGs carry a camera's EXIF (make, model, focal length) but no GPS and
no XMP: :func:`camera.read_pose` fails on them, as on the real frames of older cameras.

The survey file holds the GCPs as a GNSS rover measures them (a few cm of noise) or, with
``survey="loose"``, as a handheld GPS does (0.3-1.5 m off each). The truth is exact.

Built on :mod:`synthetic_frames`: its scene (:class:`~synthetic_frames.Scene`), its cameras
(:class:`~synthetic_frames.TruePose`, :func:`~synthetic_frames.look_vectors`, geodesic north by
:func:`~synthetic_frames.grid_yaw`), its projection and truth (:func:`~synthetic_frames.project`,
:func:`~synthetic_frames.truth`) and its shapes. The ground is this module's own (:class:`Texture`):
value noise at several scales (SIFT links overlapping frames on it), grass-like grain and tufts
at the targets' own scale (what the detector must not take for a target), and soft shadows that
fall on the targets too. The renderer (:func:`render_frame`) is :func:`synthetic_frames.render` with
that ground; pixel coordinates follow the engine (pixel corner at 0, centres at +0.5).

Truth (:class:`Block`): per frame, each wholly visible target's name and pixel centre
(:attr:`FrameTruth.targets`), the targets cut by the frame's edge (:attr:`FrameTruth.partial`: a
detector may hit them), the frame's ground footprint; between frames, the overlaps, the components
they make, and per frame whether it is *connected*: its component holds a frame that sees three or
more targets, so the survey's geometry can name everything in it. Two frames overlap (are linked
in the truth) when their footprints share :attr:`BlockSpec.min_overlap` of the smaller one and
their optical axes differ by at most :attr:`BlockSpec.max_view_deg` (beyond that no feature matcher
links two views).

Everything is deterministic from the seed (:func:`make_block`, :func:`write_block`).
"""

import io
import math
import os
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np
from PIL import Image
from PIL.TiffImagePlugin import IFDRational

from . import synthetic_frames as sf
from .opencv import cv2
from .synthetic_block_ground import Texture, render_frame

F32 = np.float32


# ------------------------------------------------------------------------------------ the spec

@dataclass(frozen=True)
class BlockSpec:
    """What a block looks like. Ground distances scale with the nominal nadir footprint, so one spec
    holds at any frame size."""

    width: int = 1200
    height: int = 900
    focal_frac: float = 0.75  # focal length, px per px of width (a 67 deg horizontal field of view)
    height_m: float = 20.0  # nominal height above the ground
    height_var: float = 0.2  # each frame's height within +- this fraction of the nominal
    tilt_deg: Tuple[float, float] = (0.0, 35.0)  # tilt of the optical axis from nadir, uniform in this range
    roll_deg: float = 3.0  # +- this much roll on top
    target_m: float = 1.0  # side of the cross targets
    n_gcps: Tuple[int, int] = (5, 12)  # surveyed targets in the scene, uniform in this range
    targets_per_frame: float = 3.0  # density of the main field: a nominal nadir footprint holds this many
    n_frames: int = 8  # frames over the main field (connected to one another)
    one_target_frames: int = 2  # of them, at least this many see one target only
    n_lone: int = 1  # frames over remote targets, overlapping no other frame
    max_targets: int = 5  # no frame sees more
    n_distractors: int = 30  # squares, discs, stripes ... on the ground (not cross targets)
    n_decoys: int = 0  # unsurveyed cross targets
    survey: str = "gnss"  # "gnss": gnss_sigma_m of noise; "loose": loose_m off each point (handheld GPS)
    gnss_sigma_m: float = 0.015  # per horizontal axis (vertical twice that)
    loose_m: Tuple[float, float] = (0.3, 1.5)
    min_overlap: float = 0.25  # footprint overlap (of the smaller one) that links two frames in the truth
    max_view_deg: float = 30.0  # ... when their optical axes differ by at most this (SIFT: a few inliers beyond)
    texture: str = "grass"  # "grass" (module doc) or "clean" (smooth value noise only, no grain, no shadows)
    noise_sigma: float = 2.0  # sensor noise, grey levels
    blur_sigma: float = 0.7
    supersample: int = 1  # ground samples per pixel and axis (the targets always get 8)
    quality: int = 90  # JPEG

    @property
    def focal_px(self) -> float:
        return self.focal_frac * self.width

    @property
    def footprint_m(self) -> Tuple[float, float]:
        """Nominal nadir footprint (width, height) in metres."""
        return self.width * self.height_m / self.focal_px, self.height * self.height_m / self.focal_px

    @property
    def gsd_m(self) -> float:
        """Nominal nadir ground sampling distance, m/px."""
        return self.height_m / self.focal_px

    @property
    def target_px(self) -> float:
        """Nominal side of a target in a nadir frame, px."""
        return self.target_m / self.gsd_m


PRESETS: Dict[str, BlockSpec] = {
    "nadir": BlockSpec(tilt_deg=(0.0, 3.0)),
    "oblique": BlockSpec(tilt_deg=(15.0, 35.0)),
    "mixed": BlockSpec(),
    "one-target": BlockSpec(tilt_deg=(0.0, 25.0), targets_per_frame=2.0, n_frames=9, one_target_frames=5),
    "loose": BlockSpec(tilt_deg=(0.0, 25.0), survey="loose"),
    # 12 MPix frames of a higher flight: the speed figure of the issue
    "12mpix": BlockSpec(width=4000, height=3000, height_m=40.0, target_m=0.9),
}


# ------------------------------------------------------------------------------- the truth

@dataclass
class FrameTruth:
    key: str  # file name; frames sort by it
    pose: sf.TruePose
    targets: Dict[str, Tuple[float, float]]  # GCP name -> pixel centre, every target wholly inside (with a margin)
    partial: Dict[str, Tuple[float, float]] = field(default_factory=dict)  # centre inside, target cut by the edge
    footprint: Tuple[Tuple[float, float], ...] = ()  # ground (x, y) of the image corners, clockwise from top-left
    lone: bool = False  # made to overlap no other frame
    path: Optional[str] = None  # once written


@dataclass
class Block:
    spec: BlockSpec
    seed: int
    scene: sf.Scene
    texture: Texture
    frames: List[FrameTruth]
    survey: Dict[str, Tuple[float, float, float]]  # what the survey file says (with its errors)
    overlaps: List[Tuple[str, str, float]]  # (a, b, overlap of the smaller footprint), linked pairs only
    components: List[List[str]]  # frames linked through overlaps
    connected: Dict[str, bool]  # the frame's component holds a frame that sees 3 or more targets
    survey_path: Optional[str] = None

    @property
    def truth_xy(self) -> Dict[str, Tuple[float, float]]:
        return {g.name: (g.x, g.y) for g in self.scene.gcps}

    def frame(self, key: str) -> FrameTruth:
        return next(f for f in self.frames if f.key == key)


@lru_cache(maxsize=4096)
def _convergence(crs: str, x10: float, y10: float) -> float:
    return sf.grid_yaw(crs, x10, y10, 0.0)


def grid_yaw(crs: str, x: float, y: float, true_yaw_deg: float) -> float:
    """:func:`synthetic_frames.grid_yaw` from the convergence at the nearest 10 m (within 1e-4 deg: for
    choosing poses; the truth and the renderer use the exact one)."""
    return true_yaw_deg + _convergence(crs, round(x, -1), round(y, -1))


def footprint(pose: sf.TruePose, crs: str, ground_z: float) -> np.ndarray:
    """Ground (x, y) of the four image corners (4, 2); NaN where a corner's ray misses the ground."""
    yaw = grid_yaw(crs, pose.x, pose.y, pose.yaw_deg)
    right, down, forward = sf.look_vectors(yaw, pose.pitch_deg, pose.roll_deg)
    out = []
    for u, v in ((0, 0), (pose.width, 0), (pose.width, pose.height), (0, pose.height)):
        d = forward + (u - pose.width / 2.0) / pose.focal_px * right + (v - pose.height / 2.0) / pose.focal_px * down
        t = (ground_z - pose.z) / d[2] if d[2] < 0 else math.nan
        out.append((pose.x + t * d[0], pose.y + t * d[1]))
    return np.array(out, float)


def _area(poly: np.ndarray) -> float:
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))


def overlap(a: np.ndarray, b: np.ndarray) -> float:
    """Shared area of two convex ground footprints, as a fraction of the smaller one."""
    if not (np.isfinite(a).all() and np.isfinite(b).all()):
        return 0.0
    c = np.array([a.mean(axis=0)])  # intersect near the origin: float32 keeps centimetres
    inter, _ = cv2.intersectConvexConvex((a - c).astype(np.float32), (b - c).astype(np.float32))
    return float(inter) / max(1e-9, min(_area(a), _area(b)))


def view_angle(p: sf.TruePose, q: sf.TruePose) -> float:
    """Angle between two cameras' optical axes, degrees."""
    fa = sf.look_vectors(p.yaw_deg, p.pitch_deg, p.roll_deg)[2]
    fb = sf.look_vectors(q.yaw_deg, q.pitch_deg, q.roll_deg)[2]
    return math.degrees(math.acos(float(np.clip(np.dot(fa, fb), -1.0, 1.0))))


def pose_looking_at(scene: sf.Scene, spec: BlockSpec, point: Tuple[float, float], heading_deg: float, tilt_deg: float,
                    roll_deg: float, height_m: float) -> sf.TruePose:
    """A camera ``height_m`` above the ground whose optical axis meets the ground at ``point``."""
    yaw = grid_yaw(scene.crs, point[0], point[1], heading_deg)
    fwd = sf.look_vectors(yaw, tilt_deg - 90.0, roll_deg)[2]
    s = height_m / -fwd[2]
    return sf.TruePose(float(point[0] - s * fwd[0]), float(point[1] - s * fwd[1]), scene.ground_z + height_m,
                       float(heading_deg % 360.0), float(tilt_deg - 90.0), float(roll_deg), spec.focal_px,
                       spec.width, spec.height)


def frame_truth(scene: sf.Scene, spec: BlockSpec, key: str, pose: sf.TruePose, lone: bool = False,
                exact: bool = True) -> FrameTruth:
    """What the frame sees; ``exact`` False: from the convergence of :func:`grid_yaw` (to choose poses fast)."""
    gcps = scene.gcps
    margin = 0.5 * spec.target_m
    if exact:
        whole = sf.truth(scene, pose, margin_m=margin)
        yaw = sf.grid_yaw(scene.crs, pose.x, pose.y, pose.yaw_deg)
    else:
        yaw = grid_yaw(scene.crs, pose.x, pose.y, pose.yaw_deg)
        whole = {}
        for g in gcps:  # as synthetic_frames.truth does
            r = g.size_m / 2.0 + margin
            pts = np.array([[g.x, g.y]] + [[g.x + dx * r, g.y + dy * r] for dx in (-1, 1) for dy in (-1, 1)])
            uv = sf.project(pose, yaw, np.column_stack([pts, np.full(5, scene.ground_z)]))
            if np.isfinite(uv).all() and (uv >= 0).all() and (uv[:, 0] <= pose.width).all() and (uv[:, 1] <= pose.height).all():
                whole[g.name] = (float(uv[0, 0]), float(uv[0, 1]))
    uv = sf.project(pose, yaw, np.array([[g.x, g.y, scene.ground_z] for g in gcps]).reshape(-1, 3))
    partial = {g.name: (float(p[0]), float(p[1])) for g, p in zip(gcps, uv)
               if g.name not in whole and np.isfinite(p).all() and 0 <= p[0] <= pose.width and 0 <= p[1] <= pose.height}
    fp = footprint(pose, scene.crs, scene.ground_z)
    return FrameTruth(key, pose, dict(sorted(whole.items())), partial, tuple(map(tuple, fp.tolist())), lone)


def _links(frames: Sequence[FrameTruth], spec: BlockSpec) -> List[Tuple[str, str, float]]:
    out = []
    for i, a in enumerate(frames):
        for b in frames[i + 1:]:
            ov = overlap(np.array(a.footprint), np.array(b.footprint))
            if ov >= spec.min_overlap and view_angle(a.pose, b.pose) <= spec.max_view_deg:
                out.append((a.key, b.key, ov))
    return out


def _components(keys: Sequence[str], links) -> List[List[str]]:
    parent = {k: k for k in keys}

    def find(k):
        while parent[k] != k:
            k = parent[k]
        return k

    for a, b, _ in links:
        ra, rb = find(a), find(b)
        if ra != rb:
            parent[max(ra, rb)] = min(ra, rb)
    groups: Dict[str, List[str]] = {}
    for k in sorted(keys):
        groups.setdefault(find(k), []).append(k)
    return sorted(groups.values(), key=lambda v: v[0])


# ------------------------------------------------------------------------------ making a block

def _spread(rng: np.random.Generator, n: int, box: Tuple[float, float, float, float], min_dist: float,
            avoid: Sequence[Tuple[float, float]] = ()) -> List[Tuple[float, float]]:
    """``n`` random points in ``box`` (x0, y0, x1, y1) at least ``min_dist`` apart (the distance shrinks when crowded)."""
    pts: List[Tuple[float, float]] = []
    d = min_dist
    while len(pts) < n:
        for _ in range(2000):
            p = (float(rng.uniform(box[0], box[2])), float(rng.uniform(box[1], box[3])))
            if all(math.hypot(p[0] - q[0], p[1] - q[1]) >= d for q in list(pts) + list(avoid)):
                pts.append(p)
                break
        else:
            d *= 0.9
    return pts


def make_scene(spec: BlockSpec, seed: int, crs: str = "EPSG:32633", centre: Tuple[float, float] = (650000.0, 5000000.0),
               ground_z: float = 210.0) -> Tuple[sf.Scene, List[str]]:
    """The scene of a block: GCPs ``GCP1``... over a main field and remote ones for the lone frames,
    distractors, decoys; and the names of the remote GCPs."""
    rng = np.random.default_rng((seed, 1))
    fw, fh = spec.footprint_m
    n = int(rng.integers(spec.n_gcps[0], spec.n_gcps[1] + 1))
    counts = [int(rng.integers(1, 3)) for _ in range(spec.n_lone)]  # remote GCPs per lone frame
    while sum(counts) > n - 3:
        counts[counts.index(max(counts))] -= 1
    counts = [c for c in counts if c > 0]
    n_main = n - sum(counts)
    area = n_main * fw * fh / spec.targets_per_frame
    aspect = float(rng.uniform(0.7, 1.4))
    side_x, side_y = math.sqrt(area * aspect), math.sqrt(area / aspect)
    cx, cy = centre
    box = (cx - side_x / 2, cy - side_y / 2, cx + side_x / 2, cy + side_y / 2)
    main = _spread(rng, n_main, box, 0.3 * min(fw, fh))
    remote: List[Tuple[float, float]] = []
    clusters: List[Tuple[float, float]] = []
    for count in counts:
        for _ in range(1000):  # far enough that no frame over the main field reaches it
            a = float(rng.uniform(0, 2 * math.pi))
            r = 0.5 * math.hypot(side_x, side_y) + 2.2 * math.hypot(fw, fh) * float(rng.uniform(1.0, 1.3))
            c = (cx + r * math.cos(a), cy + r * math.sin(a))
            if all(math.hypot(c[0] - q[0], c[1] - q[1]) > 3.0 * math.hypot(fw, fh) for q in clusters):
                break
        clusters.append(c)
        for j in range(count):
            off = 0.0 if j == 0 else 0.3 * min(fw, fh)
            b = float(rng.uniform(0, 2 * math.pi))
            remote.append((c[0] + off * math.cos(b), c[1] + off * math.sin(b)))
    shapes = []
    for k, (x, y) in enumerate(main + remote):
        shapes.append(sf.GroundShape("cross", x, y, spec.target_m, float(rng.uniform(0, 90)), f"GCP{k + 1}"))
    everything = main + remote
    wide = (box[0] - fw, box[1] - fh, box[2] + fw, box[3] + fh)
    for x, y in _spread(rng, spec.n_decoys, box, 0.3 * min(fw, fh), everything):
        shapes.append(sf.GroundShape("cross", x, y, spec.target_m, float(rng.uniform(0, 90))))
        everything.append((x, y))
    for k, (x, y) in enumerate(_spread(rng, spec.n_distractors, wide, 3.0 * spec.target_m, everything)):
        shapes.append(sf.GroundShape(sf.DISTRACTORS[k % len(sf.DISTRACTORS)], x, y,
                                     spec.target_m * float(rng.uniform(0.6, 1.2)), float(rng.uniform(0, 90))))
    names = [f"GCP{k + 1}" for k in range(n_main, n)]
    return sf.Scene(crs, ground_z, tuple(shapes), seed), names


def _random_pose(rng, scene, spec, point) -> sf.TruePose:
    tilt = float(rng.uniform(*spec.tilt_deg))
    h = spec.height_m * (1.0 + float(rng.uniform(-spec.height_var, spec.height_var)))
    return pose_looking_at(scene, spec, point, float(rng.uniform(0, 360)), tilt,
                           float(rng.uniform(-spec.roll_deg, spec.roll_deg)), h)


def _novelty(ft: FrameTruth, done: Sequence[FrameTruth]) -> Tuple[int, float]:
    """(targets no frame in ``done`` sees, distance from the nearest of their footprint centres)."""
    seen = {n for o in done for n in o.targets}
    c = np.array(ft.footprint).mean(axis=0)
    return len(set(ft.targets) - seen), min((float(np.hypot(*(c - np.array(o.footprint).mean(axis=0)))) for o in done), default=0.0)


def make_block(spec: BlockSpec = BlockSpec(), seed: int = 0) -> Block:
    """The poses and truth of a block (nothing written): frames over the main field, each linked to an
    earlier one (:attr:`BlockSpec.min_overlap`), seeing 1-``max_targets`` targets, ``one_target_frames``
    of them one only; then the lone frames over the remote GCPs, overlapping nothing."""
    scene, remote = make_scene(spec, seed)
    rng = np.random.default_rng((seed, 2))
    fw, fh = spec.footprint_m
    main = [g for g in scene.gcps if g.name not in remote]
    xs, ys = [g.x for g in main], [g.y for g in main]
    box = (min(xs), min(ys), max(xs), max(ys))
    accepted: List[FrameTruth] = []
    wants = ["many"] + ["one"] * spec.one_target_frames + ["any"] * max(0, spec.n_frames - 1 - spec.one_target_frames)
    wants = wants[:1] + [wants[1:][k] for k in rng.permutation(len(wants) - 1)]

    def fits(n_seen: int, want: str) -> bool:
        return {"many": 3 <= n_seen <= spec.max_targets, "one": n_seen == 1, "any": 1 <= n_seen <= spec.max_targets}[want]

    for want in wants:
        wished: List[FrameTruth] = []
        other: List[FrameTruth] = []
        for _ in range(3000):
            if len(wished) >= 24 or (len(other) >= 24 and _ >= 1500):
                break
            if not accepted:
                point = (float(rng.uniform(box[0], box[2])), float(rng.uniform(box[1], box[3])))
            else:
                parent = accepted[int(rng.integers(len(accepted)))]
                c = np.array(parent.footprint).mean(axis=0)
                a, r = float(rng.uniform(0, 2 * math.pi)), float(rng.uniform(0.15, 0.6)) * min(fw, fh)
                point = (float(c[0] + r * math.cos(a)), float(c[1] + r * math.sin(a)))
            pose = _random_pose(rng, scene, spec, point)
            ft = frame_truth(scene, spec, "", pose, exact=False)
            if any(n in remote for n in list(ft.targets) + list(ft.partial)) or not fits(len(ft.targets), "any"):
                continue
            linked = not accepted or any(
                overlap(np.array(ft.footprint), np.array(o.footprint)) >= spec.min_overlap + 0.1
                and view_angle(pose, o.pose) <= spec.max_view_deg - 5.0 for o in accepted)
            if linked:
                (wished if fits(len(ft.targets), want) else other).append(ft)
        pool = wished or other
        if pool:  # spread the block as a flight does: new targets first, then away from the frames taken
            accepted.append(max(pool, key=lambda ft, done=tuple(accepted): _novelty(ft, done)))
    for name in remote:
        g = next(s for s in scene.gcps if s.name == name)
        if any(name in f.targets for f in accepted if f.lone):
            continue  # seen by the lone frame of its cluster already
        for _ in range(3000):
            a, r = float(rng.uniform(0, 2 * math.pi)), float(rng.uniform(0.0, 0.25)) * min(fw, fh)
            pose = _random_pose(rng, scene, spec, (g.x + r * math.cos(a), g.y + r * math.sin(a)))
            ft = frame_truth(scene, spec, "", pose, lone=True, exact=False)
            alone = all(overlap(np.array(ft.footprint), np.array(o.footprint)) == 0.0 for o in accepted)
            if name in ft.targets and alone and not ft.partial:
                accepted.append(ft)
                break
    order = rng.permutation(len(accepted))  # lone frames anywhere in the sorted order
    frames = []
    for i, k in enumerate(order):
        frames.append(frame_truth(scene, spec, f"IMG_{i + 1:04d}.jpg", accepted[k].pose, accepted[k].lone))
    frames.sort(key=lambda f: f.key)
    links = _links(frames, spec)
    comps = _components([f.key for f in frames], links)
    by_key = {f.key: f for f in frames}
    connected = {}
    for comp in comps:
        ok = any(len(by_key[k].targets) >= 3 for k in comp)
        connected.update({k: ok for k in comp})
    texture = Texture(spec.texture, spec.target_m, seed, (round(scene.gcps[0].x, -2), round(scene.gcps[0].y, -2)),
                      float(rng.uniform(0, 180)))
    return Block(spec, seed, scene, texture, frames, survey(scene, spec, seed), links, comps, connected)


def survey(scene: sf.Scene, spec: BlockSpec, seed: int) -> Dict[str, Tuple[float, float, float]]:
    """The GCPs as surveyed: the truth plus a rover's noise (``gnss``) or a handheld GPS's error (``loose``)."""
    rng = np.random.default_rng((seed, 3))
    out = {}
    for g in scene.gcps:
        if spec.survey == "loose":
            a, r = float(rng.uniform(0, 2 * math.pi)), float(rng.uniform(*spec.loose_m))
            dx, dy, dz = r * math.cos(a), r * math.sin(a), float(rng.normal(0.0, 1.0))
        elif spec.survey == "gnss":
            dx, dy, dz = (float(v) for v in rng.normal(0.0, spec.gnss_sigma_m, 3) * (1.0, 1.0, 2.0))
        else:
            raise ValueError(f"unknown survey kind {spec.survey!r} (gnss or loose)")
        out[g.name] = (g.x + dx, g.y + dy, scene.ground_z + dz)
    return out


# ------------------------------------------------------------------------------------- files

def write_jpeg(path: str, grey: np.ndarray, spec: BlockSpec, colour: bool = True) -> None:
    """A JPEG as an older camera writes it: make, model, focal length; no GPS, no XMP (no pose)."""
    img = sf.grey_image(grey, colour)
    exif = Image.Exif()
    exif[0x010F], exif[0x0110], exif[0x0112] = "SYNTH", "NOGPS1", 1
    sensor_mm = 6.17
    exif[0x8769] = {0x920A: IFDRational(round(spec.focal_px * sensor_mm / spec.width * 10000), 10000),
                    0xA20E: IFDRational(round(spec.width / sensor_mm * 100000), 10000), 0xA210: 3,
                    0xA002: spec.width, 0xA003: spec.height}
    buf = io.BytesIO()
    img.save(buf, "JPEG", quality=spec.quality, exif=exif.tobytes())
    with open(path, "wb") as fh:
        fh.write(buf.getvalue())


def write_survey(path: str, block: Block) -> None:
    """The survey as a CSV (name, easting, northing, height), with its errors."""
    lines = ["name,easting,northing,height"]
    for name in sorted(block.survey, key=lambda n: int(n[3:]) if n[3:].isdigit() else n):
        x, y, z = block.survey[name]
        lines.append(f"{name},{x:.4f},{y:.4f},{z:.4f}")
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("\n".join(lines) + "\n")


def write_block(folder: str, spec: BlockSpec = BlockSpec(), seed: int = 0, block: Optional[Block] = None) -> Block:
    """Render every frame of the block into ``folder`` (JPEGs without pose tags) and its ``survey.csv``."""
    block = block or make_block(spec, seed)
    os.makedirs(folder, exist_ok=True)
    s = block.spec
    for i, fr in enumerate(block.frames):
        grey = render_frame(block.scene, block.texture, fr.pose, supersample=s.supersample, blur_sigma=s.blur_sigma,
                            noise_sigma=s.noise_sigma, noise_seed=i + 1)
        fr.path = os.path.join(folder, fr.key)
        write_jpeg(fr.path, grey, s)
    block.survey_path = os.path.join(folder, "survey.csv")
    write_survey(block.survey_path, block)
    return block


def truth_detections(block: Block, noise_px: float = 0.5, seed: int = 0) -> Dict[str, List[Tuple[Tuple[float, float], str]]]:
    """Per frame, detections as a perfect detector gives them: each wholly visible target's true centre plus
    ``noise_px`` of Gaussian noise per axis, with its true name (for scoring), in the frame's sorted name order."""
    rng = np.random.default_rng((block.seed, seed, 4))
    out = {}
    for fr in block.frames:
        out[fr.key] = [((x + float(rng.normal(0, noise_px)), y + float(rng.normal(0, noise_px))), name)
                       for name, (x, y) in fr.targets.items()]
    return out
