"""Accuracy benchmark: recall, precision, centre RMSE and time, engine beside the guide's baseline.

Renders scenes with known truth (yaw, scale, blur, noise, JPEG, shadows, distractors), runs the
engine and the baseline (benchmarks/baseline.py) on the same files in the same process, and prints
a Markdown table. A hit counts for a target when it lies within 3 px of its true centre; for the
engine only markers it would export count (validated, or on an ungeoreferenced frame every hit,
all of which are 'review: no_georeference' by design).

The ordinary-ground set (``--only ground``) renders the presets of gcp_plugin.synthetic_ground:
grass, gravel, sand and asphalt at 2 cm, checkerboards of 0.55-0.7 m (27-35 px) on a white plate
near north or at any heading, 24 per 4096² (at least 8), look-alikes, and a shadow edge across
20-30 % of them; a small-target (12-20 px) and other target kinds too. Each scene is searched with
three templates: the built-in target sized to the middle of the targets' size band, a clean crop
of the checker and its plate on a flat grey margin, and a crop cut from the image around one
unshadowed target with a margin of ground (1.3-2x) and a few px off-centre. The engine runs with
SCALES 0.6:1.6 (wider when the scene's size band needs it: 0.4:1.6 for 12-40 px) and every other
setting default; only validated markers count for it. Columns: recall (a marker within 3 px),
false markers (validated markers matched to no target, duplicates included; in brackets those
lying on a target more than 3 px off its centre), centre RMSE of the matched ones, targets within
0.1 px, and the shadow-crossed targets apart: within 0.1 px / in review / wrong (validated but off
by more than 0.1 px, up to half the footprint) / missed. Run:

    .venv/bin/python benchmarks/accuracy.py [--size 4096] [--out build/bench] [--only ground|old]
                                            [--scenes grass-north,sand-any] [--no-baseline] [--reuse]
"""

import argparse
import math
import os
import sys
import time
import zlib

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "build", "pkgroot"))
sys.path.insert(0, HERE)

import baseline  # noqa: E402
from gcp_detect.gcp_plugin import synthetic  # noqa: E402
from gcp_detect.gcp_plugin import synthetic_ground as sg  # noqa: E402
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


GROUND_SCENES = (
    "grass-north", "grass-any", "gravel-north", "gravel-any", "sand-north", "sand-any", "asphalt-north", "asphalt-any",
    "grass-any-small", "gravel-north-small", "sand-any-wide", "grass-any-shadow", "asphalt-north-shadow",
    "grass-north-cross_square", "gravel-any-ring",
    "sand-any-close-marked_cross", "grass-north-close-marked_cross", "sand-any-close-shadow-marked_cross",
    "grass-any-close-shadow", "asphalt-north-close-shadow",
)
GROUND_SCALES = "0.6:1.6"


def ground_scales(scene, mid=None) -> str:
    """SCALES as a user sets them for the scene's size band around the template's target (``mid`` px,
    default the band's middle): 0.6:1.6, wider if needed."""
    lo, hi = scene.size_band_px
    mid = scene.mid_size_px if mid is None else mid
    a = min(0.6, math.floor(20 * 0.95 * lo / mid) / 20)
    b = max(1.6, math.ceil(20 * 1.05 * hi / mid) / 20)
    return f"{a:g}:{b:g}"
KIND_TEMPLATE = {"checker": "checkerboard", "marked_cross": "cross_square"}  # scene kind -> built-in target name


def ground_templates(scene, path):
    """(label, template image, SCALES) of the three template sources for one rendered preset scene:
    SCALES relative to the target each template holds (a cut holds the target it was cut from)."""
    mid = scene.mid_size_px
    kind = scene.kind
    builtin = render_target(KIND_TEMPLATE.get(kind, kind), int(round(mid)))
    base = scene.ground.base
    level = 128.0 if abs(base - 128.0) > 25 else (base + 50.0 if base < 128 else base - 50.0)
    clean = sg.clean_template(mid, mid * scene.plate_ratio, kind, margin=1.5, margin_level=level)
    pick = next(t for t, tr in zip(scene.targets, scene.truth) if not tr.shadowed)
    cut = sg.random_cut(path, pick, seed=scene.seed * 1000 + zlib.crc32(scene.name.encode()) % 1000)  # a margin and shift per scene
    return [
        (f"built-in {KIND_TEMPLATE.get(kind, kind)} {int(round(mid))} px", builtin, ground_scales(scene)),
        (f"clean, flat margin {level:.0f} ({clean.shape[0]} px)", clean, ground_scales(scene)),
        (f"cut {cut.side} px, off ({cut.offset[0]:+.1f}, {cut.offset[1]:+.1f})", cut.image, ground_scales(scene, pick.size)),
    ]


def score_ground(validated, review, scene):
    """Recall, false markers, RMSE, count within 0.1 px and the shadowed targets' fate."""
    truth = scene.centres
    v = np.asarray(validated, dtype=np.float64).reshape(-1, 2)
    r = np.asarray(review, dtype=np.float64).reshape(-1, 2)
    reach = np.array([0.5 * t.footprint_px for t in scene.truth])

    def nearest(pts):
        if not len(pts):
            return np.full(len(truth), np.inf), np.zeros(0, dtype=int)
        d = np.hypot(pts[:, None, 0] - truth[None, :, 0], pts[:, None, 1] - truth[None, :, 1])
        return d.min(axis=0), d.argmin(axis=1)

    err, owner = nearest(v)
    found = err <= TOL
    used = set()
    if len(v):
        d = np.hypot(v[:, None, 0] - truth[None, :, 0], v[:, None, 1] - truth[None, :, 1])
        used = {int(d[:, j].argmin()) for j in range(len(truth)) if found[j]}
    false = len(v) - len(used)
    off = 0  # false markers on a target but more than TOL from its centre (a biased centre, not a look-alike)
    if len(v):
        for i in range(len(v)):
            if i not in used and (d[i] <= reach).any():
                off += 1
    rmse = float(np.sqrt(np.mean(err[found] ** 2))) if found.any() else None
    rev, _ = nearest(r)
    fate = {"ok": 0, "review": 0, "wrong": 0, "missed": 0}
    for j in np.flatnonzero(scene.shadowed):
        if err[j] <= 0.1:
            fate["ok"] += 1
        elif err[j] <= reach[j]:
            fate["wrong"] += 1
        elif rev[j] <= reach[j]:
            fate["review"] += 1
        else:
            fate["missed"] += 1
    return dict(recall=float(found.mean()), false=false, off=off, rmse=rmse, fine=int((err <= 0.1).sum()), fate=fate)


def run_ground(args):
    from gcp_detect.gcp_plugin.records import VALIDATED

    names = args.scenes.split(",") if args.scenes else GROUND_SCENES
    rows, textures = [], []
    for name in names:
        scene = sg.scene_preset(name, size=args.size, seed=1)
        path = os.path.join(args.out, f"ground-{name}-{args.size}.tif")
        t_render = None  # not rendered: reused from an earlier run
        if not (args.reuse and os.path.exists(path)):
            t = time.perf_counter()
            scene.render(path)
            t_render = time.perf_counter() - t
        import rasterio
        from rasterio.windows import Window

        with rasterio.open(path) as src:
            w = min(1024, args.size)
            g = src.read(window=Window(0, 0, w, w)).astype(np.float64)
            g = 0.299 * g[0] + 0.587 * g[1] + 0.114 * g[2]
        textures.append((name, scene.ground.kind, sg.band_std(g), t_render, len(scene.targets), int(scene.shadowed.sum())))
        for label, tpl, scales in ground_templates(scene, path):
            t = time.perf_counter()
            res = run_detection([path], [make_template("target", tpl)], DetectParams(scales=parse_scales(scales)),
                                hash_inputs=False)
            t_engine = time.perf_counter() - t
            e = score_ground([x.pixel for x in res.records if x.status == VALIDATED],
                             [x.pixel for x in res.records if x.status != VALIDATED], scene)
            b, t_base = None, None
            if not args.no_baseline:
                t = time.perf_counter()
                base = baseline.detect(path, tpl)
                t_base = time.perf_counter() - t
                b = score_ground([(x, y) for x, y, _, _ in base], [], scene)
            if scales != GROUND_SCALES:
                label += f", SCALES {scales}"
            rows.append((name, label, len(scene.targets), int(scene.shadowed.sum()), e, t_engine, b, t_base))
            print(f"done: {name} / {label}", file=sys.stderr)
    return rows, textures


def fmt(v, digits=3):
    return "-" if v is None else f"{v:.{digits}f}"


def print_ground(rows, textures):
    print()
    print(f"Ordinary ground, engine SCALES {GROUND_SCALES} (validated markers only) beside the guide's baseline")
    print()
    print("false (on a target but more than 3 px off its centre); shadowed: within 0.1 px / review / wrong (validated, "
          "off by more than 0.1 px, within half the footprint) / missed")
    print()
    print("| scene | template | targets (shadowed) | engine recall | false | RMSE px | <=0.1 px | shadowed ok/review/wrong/missed "
          "| time s | baseline recall | false | RMSE px | <=0.1 px | shadowed ok/-/wrong/missed | time s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")

    def fate(f):
        return f"{f['ok']}/{f['review']}/{f['wrong']}/{f['missed']}"

    for name, label, n, n_sh, e, te, b, tb in rows:
        base = (f"{fmt(b['recall'])} | {b['false']} ({b['off']}) | {fmt(b['rmse'])} | {b['fine']} | {fate(b['fate'])} | {fmt(tb, 1)}"
                if b else "- | - | - | - | - | -")
        print(f"| {name} | {label} | {n} ({n_sh}) | {fmt(e['recall'])} | {e['false']} ({e['off']}) | {fmt(e['rmse'])} | {e['fine']} | "
              f"{fate(e['fate'])} | {te:.1f} | {base} |")
    print()
    print("| scene | ground | band-pass std 4-30 px (first 1024² of the image) | render s | targets | shadowed |")
    print("| --- | --- | --- | --- | --- | --- |")
    for name, kind, band, tr, n, n_sh in textures:
        print(f"| {name} | {kind} | {band:.1f} | {fmt(tr, 1)} | {n} | {n_sh} |")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--size", type=int, default=4096, help="side of the rendered orthophotos (default 4096)")
    ap.add_argument("--out", default=os.path.join(os.path.dirname(HERE), "build", "bench"))
    ap.add_argument("--reuse", action="store_true",
                    help="keep rasters rendered by an earlier run with the same --size and --out (rendering is slow)")
    ap.add_argument("--no-baseline", action="store_true", help="time and score the engine only")
    ap.add_argument("--only", choices=("all", "old", "ground"), default="all",
                    help="old: the project's own scenes; ground: the ordinary-ground presets; all (default): both")
    ap.add_argument("--scenes", default="", help="comma-separated ordinary-ground presets (default: " + ", ".join(GROUND_SCENES) + ")")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    if args.only != "old":
        ground_rows, textures = run_ground(args)
    if args.only == "ground":
        print_ground(ground_rows, textures)
        return 0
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

    print("| scene | targets | engine recall | precision | RMSE px | time s | baseline recall | precision | RMSE px | time s |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for name, n, e, te, b, tb in rows:
        print(f"| {name} | {n} | {fmt(e[0])} | {fmt(e[1])} | {fmt(e[2])} | {te:.1f} | "
              f"{fmt(b[0])} | {fmt(b[1])} | {fmt(b[2])} | {fmt(tb, 1)} |")
    if args.only == "all":
        print_ground(ground_rows, textures)
    return 0


if __name__ == "__main__":
    sys.exit(main())
