"""Accuracy benchmark: recall, precision, centre RMSE and time, engine beside the guide's baseline.

Renders scenes with known truth (yaw, scale, blur, noise, JPEG, shadows, distractors), runs the
engine and the baseline (benchmarks/baseline.py) on the same files in the same process, and prints
a Markdown table. A hit counts for a target when it lies within 3 px of its true centre; for the
engine only markers it would export count (validated, or on an ungeoreferenced frame every hit,
all of which are 'review: no_georeference' by design). Run:

    .venv/bin/python benchmarks/accuracy.py [--size 4096] [--out build/bench]
"""

import argparse
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "build", "pkgroot"))
sys.path.insert(0, HERE)

import baseline  # noqa: E402
from gcp_detect.gcp_plugin import synthetic  # noqa: E402
from gcp_detect.gcp_plugin.pipeline import DetectParams, parse_scales, run_detection  # noqa: E402
from gcp_detect.gcp_plugin.synthetic import Shape  # noqa: E402
from gcp_detect.gcp_plugin.targets import make_template, render_target  # noqa: E402

TOL = 3.0


def score(pixels, truth):
    pixels = np.asarray(pixels, dtype=np.float64).reshape(-1, 2)
    if not len(pixels):
        return 0.0, None, None
    d = np.hypot(pixels[:, None, 0] - truth[None, :, 0], pixels[:, None, 1] - truth[None, :, 1])
    near, which = d.min(axis=1), d.argmin(axis=1)
    ok = near <= TOL
    found = set(which[ok].tolist())
    recall = len(found) / len(truth)
    precision = len(found) / len(pixels)  # duplicates count against precision
    rmse = float(np.sqrt(np.mean(near[ok] ** 2))) if ok.any() else None
    return recall, precision, rmse


def scenes(size: int, out: str, reuse: bool = False):
    """(name, raster path, template image, truth, engine scales, georeferenced)."""
    made = []
    n_t, n_d = max(8, (size // 512) ** 2 // 2), max(12, (size // 512) ** 2 // 2)

    def ortho(name, kind_size, template_px, yaw, seed, **render):
        targets, distractors = synthetic.layout(size, size, n_t, n_d, kind_size, seed=seed, max_angle_deg=yaw)
        path = os.path.join(out, f"{name}.tif")
        if not (reuse and os.path.exists(path)):
            synthetic.render_orthophoto(path, size, size, targets + distractors, seed=seed, **render)
        truth = np.array([(t.x, t.y) for t in targets])
        made.append((name, path, render_target("checkerboard", template_px), truth, (1.0, 0.75, 0.5), True))

    ortho("axis-aligned, template scale", 48, 48, 3.0, 1)
    ortho("any yaw", 48, 48, 180.0, 2)
    ortho("targets 1.33x the template", 64, 48, 3.0, 3)
    ortho("any yaw, blur, noise, JPEG 70, shadows", 48, 48, 180.0, 4, blur_sigma=1.5, noise_sigma=6.0,
          jpeg_quality=70, shadows=((size * 0.3, 0.0, 60.0), (size * 0.8, size, -110.0)))

    # any yaw and sizes spread over 0.62-1.55x the template, searched with SCALES 0.6:1.6
    import dataclasses

    targets, distractors = synthetic.layout(size, size, n_t, n_d, 72, seed=6, max_angle_deg=180.0)
    rng = np.random.default_rng(6)
    targets = [dataclasses.replace(t, size=48.0 * float(rng.uniform(0.62, 1.55))) for t in targets]
    path = os.path.join(out, "any yaw, 0.62-1.55x the template.tif")
    if not (reuse and os.path.exists(path)):
        synthetic.render_orthophoto(path, size, size, targets + distractors, seed=6)
    made.append(("any yaw, 0.62-1.55x the template (scales 0.6:1.6)", path, render_target("checkerboard", 48),
                 np.array([(t.x, t.y) for t in targets]), parse_scales("0.6:1.6"), True))

    # a raw frame: black squares with a white cross, 100-250 px, any heading, mildly oblique
    rng = np.random.default_rng(5)
    w, h = size, size * 3 // 4
    cells = [(i, j) for i in range(w // 500) for j in range(h // 500)]
    rng.shuffle(cells)
    kinds = ("white_square", "dark_square", "disc", "edge", "l_corner", "stripes")
    shapes, targets = [], []
    for k, (i, j) in enumerate(cells):
        x, y = 250 + 500 * i + rng.uniform(-60, 60), 250 + 500 * j + rng.uniform(-60, 60)
        if k % 2 == 0:
            s = Shape("cross_square", x, y, rng.uniform(100, 250), rng.uniform(0, 360), aspect=rng.uniform(0.9, 1.0))
            targets.append(s)
        else:
            s = Shape(kinds[k % len(kinds)], x, y, rng.uniform(60, 200), rng.uniform(0, 360))
        shapes.append(s)
    path = os.path.join(out, "frame.tif")
    if not (reuse and os.path.exists(path)):
        synthetic.render_orthophoto(path, w, h, shapes, crs=None, seed=5, noise_sigma=3.0, blur_sigma=1.2,
                                    shadows=((w * 0.4, 0.0, 60.0),), jpeg_quality=80)
    t0 = targets[0]
    half = int(0.65 * t0.size)
    import rasterio
    from rasterio.windows import Window

    with rasterio.open(path) as src:
        cut = src.read(window=Window(int(t0.x) - half + 2, int(t0.y) - half - 1, 2 * half, 2 * half))
    cut = (0.299 * cut[0] + 0.587 * cut[1] + 0.114 * cut[2]).astype(np.float32)
    truth = np.array([(t.x, t.y) for t in targets])
    made.append(("frame: crosses 100-250 px, template cut from it", path, cut, truth, parse_scales("0.4:2.2"), False))
    made.append(("frame: crosses 100-250 px, built-in 150 px target", path, render_target("cross_square", 150), truth,
                 parse_scales("0.6:1.8"), False))
    return made


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=4096, help="side of the rendered orthophotos (default 4096)")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(HERE), "build", "bench"))
    ap.add_argument("--reuse", action="store_true",
                    help="keep rasters rendered by an earlier run with the same --size and --out (rendering is slow)")
    ap.add_argument("--no-baseline", action="store_true", help="time and score the engine only")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for name, path, tpl, truth, scales, georef in scenes(args.size, args.out, args.reuse):
        t = time.perf_counter()
        res = run_detection([path], [make_template("target", tpl)], DetectParams(scales=scales), hash_inputs=False)
        t_engine = time.perf_counter() - t
        hits = res.exported if georef else [r for r in res.records if r.reason == "no_georeference"]
        e = score([r.pixel for r in hits], truth)
        b, t_base = (None, None, None), None
        if not args.no_baseline:
            t = time.perf_counter()
            base = baseline.detect(path, tpl)
            t_base = time.perf_counter() - t
            b = score([(x, y) for x, y, _, _ in base], truth)
        rows.append((name, len(truth), e, t_engine, b, t_base))
        print(f"done: {name}", file=sys.stderr)

    def fmt(v, digits=3):
        return "-" if v is None else f"{v:.{digits}f}"

    print("| scene | targets | engine recall | precision | RMSE px | time s | baseline recall | precision | RMSE px | time s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name, n, e, te, b, tb in rows:
        print(f"| {name} | {n} | {fmt(e[0])} | {fmt(e[1])} | {fmt(e[2])} | {te:.1f} | "
              f"{fmt(b[0])} | {fmt(b[1])} | {fmt(b[2])} | {fmt(tb, 1)} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
