"""Coded-target centres: cv2's corner diagonals (before) against the border-line fit (after).

Renders coded markers with known centres and runs ``coded.detect_markers`` on each image twice:
``edges=False`` is the centre as it was (the diagonals of cv2's sub-pixel corners, 7 px window)
and the default is the border-line refinement (``coded_edges.refine_edges``). Two kinds of render:

- ``ortho``: orthophoto-like scenes drawn by ``synthetic`` (its textured ground, markers as
  ``Shape("aruco_4x4_50:7", ...)``), one marker per cell, any rotation; blur, noise, JPEG,
  affine foreshortening, a shadow edge across every marker (the ``render_orthophoto`` shadow: 45 %
  darker, 1.5 px soft edge), a pole's shadow across every marker, ``synthetic_ground``'s grass,
  gravel, sand and asphalt around the markers, and other dictionaries;
- ``frame``: crops of posed 5472 x 3648 frames (f = 3650 px) rendered by ray casting through the
  ``synthetic_frames`` camera model and ground (``look_vectors``, ``ground_value``, ``project``),
  each crop around one marker placed anywhere in the frame at any heading; nadir and oblique
  (perspective), camera blur, noise, JPEG as the drone writes it.

Marker sizes are the black square's side in pixels (the quiet zone adds a module on each side);
markers are supersampled 16 x 16 per pixel (--ss), so the truth itself is good to about 0.01 px.
Per condition it prints markers found, wrong IDs (a decoded ID that is not the marker's), centre
RMSE (radial) and max error before and after, the markers with only one to three sides fitted
(the others held near cv2's) and those whose edge fit failed and kept cv2's corners (their
errors count in "after" too), the ratio of the reported sigma_px (RMS) to the measured RMSE, and
the CPU time of the refinement per marker (``refine_edges`` alone). Run:

    .venv/bin/python benchmarks/coded.py [--markers 24] [--ss 16] [--only frame] [--out build/bench]

Renders are cached in --out (rendering takes 20-40 minutes on two shared cores; measuring, a minute).
"""

import argparse
import math
import os
import pickle
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "build", "pkgroot"))

from gcp_detect.gcp_plugin import coded, coded_edges, synthetic  # noqa: E402
from gcp_detect.gcp_plugin import synthetic_frames as sf  # noqa: E402
from gcp_detect.gcp_plugin.gate import MAX_CODED_SIGMA_PX  # noqa: E402
from gcp_detect.gcp_plugin.synthetic import Shape  # noqa: E402

WIDTH, HEIGHT, FOCAL_PX = 5472, 3648, 3650.0
CRS, CENTRE = "EPSG:32633", (650000.0, 5000000.0)


def _modules(kind: str) -> int:
    return coded.dictionary(kind).markerSize + 2


def _ids(kind: str, n: int, rng) -> list:
    size = len(coded.dictionary(kind).bytesList)
    return [int(i) for i in rng.choice(size, size=n, replace=n > size)]


def _finish(img: np.ndarray, blur: float, noise: float, jpeg, seed: int) -> np.ndarray:
    import cv2

    if blur > 0:
        img = cv2.GaussianBlur(img, (0, 0), blur)
    img = img + np.random.default_rng(seed + 1).normal(0.0, noise, img.shape)
    img = np.clip(img, 0, 255)
    if jpeg:
        img = synthetic._jpeg(img[None], jpeg)[0]
    return img.astype(np.float32)


def ortho(side_px: float, blur: float = 1.0, noise: float = 2.0, jpeg=None, shadow: bool = False, aspect: float = 1.0,
          kind: str = "aruco_4x4_50", n: int = 24, seed: int = 0, ss: int = 20, ground: str = "plain", pole: bool = False):
    """One orthophoto-like image of ``n`` markers: (image, truth [(id, x, y)], shapes). ``ground``: a
    ``synthetic_ground`` texture; ``pole``: a pole's shadow (a soft band a third of the side wide)
    across every marker."""
    rng = np.random.default_rng(seed)
    size = side_px * (_modules(kind) + 2) / _modules(kind)
    cell = int(math.ceil(size * 2.0)) + 12
    cols = 6
    rows = (n + cols - 1) // cols
    width, height = cols * cell, rows * cell
    ids = _ids(kind, n, rng)
    shapes, truth, shadows = [], [], []
    for k, marker_id in enumerate(ids):
        x = cell * (k % cols + 0.5) + rng.uniform(-2, 2)
        y = cell * (k // cols + 0.5) + rng.uniform(-2, 2)
        shapes.append(Shape(f"{kind}:{marker_id}", x, y, size, rng.uniform(0, 360), aspect=aspect))
        truth.append((marker_id, x, y))
        # a shadow edge through the marker, anywhere within a third of its side of the centre
        shadows.append((x + rng.uniform(-side_px / 3, side_px / 3), y + rng.uniform(-side_px / 3, side_px / 3),
                        rng.uniform(0, 360), k))
    if ground == "plain":
        block = synthetic.plain_ground(np.arange(height), np.arange(width), seed)
    else:
        from gcp_detect.gcp_plugin import synthetic_textures as st

        block = st.ground_rows(st.make_ground(ground, width, height, seed), 0, height, width).astype(np.float64)
    synthetic.draw_shapes(block, 0, shapes, ss)
    if pole:
        from gcp_detect.gcp_plugin import synthetic_shadows as ss

        poles = [ss.pole_shadow((sx, sy), angle, side_px / 3.0, 3.0 * side_px) for sx, sy, angle, _ in shadows]
        block *= ss.shade_rows(0, height, width, poles)
    if shadow:  # synthetic._shade's soft half-plane, confined to the marker's own cell
        yy, xx = np.mgrid[0:height, 0:width] + 0.5
        for sx, sy, angle, k in shadows:
            x0, y0 = cell * (k % cols), cell * (k // cols)
            sub = (slice(y0, y0 + cell), slice(x0, x0 + cell))
            a = math.radians(angle)
            d = (xx[sub] - sx) * math.sin(a) - (yy[sub] - sy) * math.cos(a)
            block[sub] *= 1.0 - 0.45 / (1.0 + np.exp(-np.clip(d / 1.5, -50.0, 50.0)))
    return _finish(block, blur, noise, jpeg, seed), truth, shapes


def _crop(scene, pose, yaw, x0, y0, w, h, ss):
    """Pixels x0..x0+w, y0..y0+h of the frame of ``pose``, supersampled ss x ss (what sf.render does for targets)."""
    right, down, forward = sf.look_vectors(yaw, pose.pitch_deg, pose.roll_deg)
    offs = (np.arange(ss) + 0.5) / ss
    vv = (np.arange(y0, y0 + h)[:, None] + offs[None, :]).reshape(-1)
    uu = (np.arange(x0, x0 + w)[:, None] + offs[None, :]).reshape(-1)
    gv, gu = np.meshgrid(vv, uu, indexing="ij")
    gu, gv = gu.ravel(), gv.ravel()
    d = (forward[None, :] + ((gu - pose.width / 2.0) / pose.focal_px)[:, None] * right[None, :]
         + ((gv - pose.height / 2.0) / pose.focal_px)[:, None] * down[None, :])
    t = (scene.ground_z - pose.z) / d[:, 2]
    vals = sf.ground_value(scene, pose.x + t * d[:, 0], pose.y + t * d[:, 1])
    return vals.reshape(h, ss, w, ss).mean(axis=(1, 3))


def frame(side_px: float = 36.0, pitch: float = -90.0, blur: float = 0.8, noise: float = 2.0, jpeg=90,
          kind: str = "aruco_4x4_50", n: int = 24, seed: int = 0, ss: int = 20):
    """Crops of one posed 20 MPix frame, one marker each: a list of (crop, truth [(id, x, y)] in crop pixels)."""
    rng = np.random.default_rng(seed)
    height_m = 80.0
    size_m = side_px * height_m / FOCAL_PX * (_modules(kind) + 2) / _modules(kind)
    pose = sf.TruePose(CENTRE[0], CENTRE[1], 210.0 + height_m, float(rng.uniform(0, 360)), pitch,
                       float(rng.uniform(-2, 2)), FOCAL_PX, WIDTH, HEIGHT)
    yaw = sf.grid_yaw(CRS, pose.x, pose.y, pose.yaw_deg)
    right, down, forward = sf.look_vectors(yaw, pose.pitch_deg, pose.roll_deg)
    ids = _ids(kind, n, rng)
    shapes, spots = [], []
    for marker_id in ids:
        u, v = rng.uniform(300, WIDTH - 300), rng.uniform(300, HEIGHT - 300)
        d = forward + (u - WIDTH / 2.0) / FOCAL_PX * right + (v - HEIGHT / 2.0) / FOCAL_PX * down
        t = (210.0 - pose.z) / d[2]
        spots.append((marker_id, pose.x + t * d[0], pose.y + t * d[1]))
        shapes.append(sf.GroundShape(f"{kind}:{marker_id}", float(spots[-1][1]), float(spots[-1][2]), size_m,
                                     float(rng.uniform(0, 360))))
    out = []
    for k, (marker_id, gx, gy) in enumerate(spots):
        scene = sf.Scene(CRS, 210.0, (shapes[k],), seed)  # the others are far from this crop
        uv = sf.project(pose, yaw, np.array([[gx, gy, 210.0]]))[0]
        half = int(math.ceil(side_px * 1.6)) + 12
        x0, y0 = int(uv[0]) - half, int(uv[1]) - half
        img = _crop(scene, pose, yaw, x0, y0, 2 * half, 2 * half, ss)
        out.append((_finish(img, blur, noise, jpeg, seed + 7 * k), [(marker_id, uv[0] - x0, uv[1] - y0)]))
    return out


class Tally:
    def __init__(self):
        self.before, self.after, self.sigma, self.validated = [], [], [], []
        self.wrong = self.missed = self.total = self.fallback = self.partial = 0
        self.cpu = 0.0
        self.timed = 0

    def add(self, img: np.ndarray, truth, kind: str) -> None:
        after = coded.detect_markers(img, kind)
        before = coded.detect_markers(img, kind, edges=False)
        for marker_id, quad in coded._detect(coded._to_uint8(img), kind, 7):  # the refinement's own CPU time
            t0 = time.process_time()
            try:
                coded_edges.refine_edges(img, quad, coded.marker_bits(kind, marker_id))
            except coded_edges.EdgeFitFailed:
                pass
            self.cpu += time.process_time() - t0
            self.timed += 1
        self.total += len(truth)
        for found, errors in ((before, self.before), (after, self.after)):
            taken = set()
            for m in found:
                d = [math.hypot(m.x - x, m.y - y) for _, x, y in truth]
                j = int(np.argmin(d))
                if d[j] > 0.5 * m.side_px or truth[j][0] != m.marker_id:
                    if found is after:
                        self.wrong += 1
                    continue
                if j in taken:
                    continue
                taken.add(j)
                errors.append(d[j])
                if found is after:
                    if m.sigma_px is not None and m.sigma_px <= MAX_CODED_SIGMA_PX:  # what the gate validates
                        self.validated.append(d[j])
                    self.sigma.append(m.sigma_px if m.sigma_px is not None else np.nan)
                    self.fallback += 0 if m.edge_fit else 1
                    self.partial += 1 if 0 < m.edge_sides < 4 else 0
            if found is after:
                self.missed += len(truth) - len(taken)

    def row(self, name: str) -> str:
        def rms(v):
            return float(np.sqrt(np.mean(np.square(v)))) if len(v) else float("nan")

        b, a = np.array(self.before), np.array(self.after)
        ratio = rms(np.array(self.sigma)) / rms(a) if len(a) else float("nan")
        per = 1000.0 * self.cpu / max(1, self.timed)
        v = np.array(self.validated)
        return (f"| {name} | {self.total - self.missed}/{self.total} | {self.wrong} | {rms(b):.3f} | "
                f"{(b.max() if len(b) else float('nan')):.3f} | {rms(a):.3f} | {(a.max() if len(a) else float('nan')):.3f} | "
                f"{self.partial} | {self.fallback} | {ratio:.2f} | {len(v)} | {rms(v):.3f} | "
                f"{(v.max() if len(v) else float('nan')):.3f} | {per:.1f} |")


def conditions(n: int, ss: int, cache: str, only: str = ""):
    """(name, kind, list of (image, truth)) per condition; renders are kept in ``cache``."""
    os.makedirs(cache, exist_ok=True)

    def cached(name, make):
        path = os.path.join(cache, "".join(c if c.isalnum() else "_" for c in name) + ".pickle")
        if os.path.exists(path):
            with open(path, "rb") as fh:
                return pickle.load(fh)
        images = make()
        with open(path, "wb") as fh:
            pickle.dump(images, fh)
        return images

    def o(name, side, **kw):
        if only not in name:
            return name, None, []
        return name, kw.get("kind", "aruco_4x4_50"), cached(name, lambda: [ortho(side, n=n, ss=ss, **kw)[:2]])

    def f(name, **kw):
        if only not in name:
            return name, None, []
        return name, kw.get("kind", "aruco_4x4_50"), cached(name, lambda: frame(n=n, ss=ss, **kw))

    yield f("frame 36 px, nadir, blur 0.8, JPEG 90", side_px=36, pitch=-90.0, blur=0.8, jpeg=90, seed=11)
    yield f("frame 36 px, oblique 15 deg, blur 0.8, JPEG 90", side_px=36, pitch=-75.0, blur=0.8, jpeg=90, seed=12)
    yield f("frame 36 px, oblique 30 deg, blur 0.8, JPEG 90", side_px=36, pitch=-60.0, blur=0.8, jpeg=90, seed=15)
    yield f("frame 36 px, nadir, blur 1.5, noise 4, JPEG 80", side_px=36, pitch=-90.0, blur=1.5, noise=4.0, jpeg=80,
            seed=13)
    yield f("frame 24 px, oblique 20 deg, blur 1.0, JPEG 85", side_px=24, pitch=-70.0, blur=1.0, jpeg=85, seed=14)
    for side in (20, 28, 36, 48, 60):
        yield o(f"ortho {side} px, blur 1.0", side, blur=1.0, seed=side)
    for blur in (0.5, 1.5):
        for side in (20, 36, 60):
            yield o(f"ortho {side} px, blur {blur}", side, blur=blur, seed=side + int(10 * blur))
    yield o("ortho 36 px, blur 1.0, noise 6", 36, blur=1.0, noise=6.0, seed=3)
    yield o("ortho 36 px, blur 1.0, JPEG 70", 36, blur=1.0, jpeg=70, seed=4)
    yield o("ortho 28 px, blur 1.0, JPEG 90", 28, blur=1.0, jpeg=90, seed=5)
    yield o("ortho 36 px, shadow edge across", 36, blur=1.0, shadow=True, seed=6)
    yield o("ortho 28 px, shadow edge, JPEG 80", 28, blur=1.2, shadow=True, jpeg=80, seed=7)
    yield o("ortho 36 px, pole shadow across, JPEG 85", 36, blur=1.0, pole=True, jpeg=85, seed=16)
    for k, ground in enumerate(("grass", "gravel", "sand", "asphalt")):
        yield o(f"ortho 36 px on {ground}, blur 1.0, JPEG 85", 36, blur=1.0, jpeg=85, ground=ground, seed=20 + k)
    yield o("ortho 36 px, foreshortened 0.8", 36, blur=1.0, aspect=0.8, seed=8)
    yield o("ortho 36 px, aruco_6x6_250", 36, blur=1.0, kind="aruco_6x6_250", seed=9)
    yield o("ortho 48 px, apriltag_36h11", 48, blur=1.0, kind="apriltag_36h11", seed=10)
    yield o("ortho 36 px, aruco_original", 36, blur=1.0, kind="aruco_original", seed=11)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--markers", type=int, default=24, help="markers per condition")
    ap.add_argument("--ss", type=int, default=16, help="supersampling of the markers per pixel side")
    ap.add_argument("--only", default="", help="conditions whose name contains this")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(HERE), "build", "bench"), help="render cache folder")
    args = ap.parse_args()
    print("| condition | found | wrong ID | before RMSE px | before max | after RMSE px | after max | 1-3 sides fitted "
          "| kept cv2 corners | sigma / RMSE | validated | validated RMSE | validated max | refine ms/marker |")
    print("| --- " * 14 + "|")
    total = Tally()
    for name, kind, images in conditions(args.markers, args.ss, os.path.join(args.out, f"coded_{args.markers}_{args.ss}"),
                                          args.only):
        if not images:
            continue
        tally = Tally()
        for img, truth in images:
            tally.add(img, truth, kind)
        print(tally.row(name), flush=True)
        for attr in ("before", "after", "sigma", "validated"):
            getattr(total, attr).extend(getattr(tally, attr))
        for attr in ("wrong", "missed", "total", "fallback", "partial", "cpu", "timed"):
            setattr(total, attr, getattr(total, attr) + getattr(tally, attr))
    print(total.row("**all**"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
