"""Speed and memory benchmark: the engine beside the read-and-decode floor and the guide's baseline.

For each orthophoto, in one run on this machine:

* floor: read and decode every tile of the engine's tiling (same tiles, same overlap) into the
  grey image a detector works on, in one thread: what any detector must pay to see the pixels;
* floor, N threads: the same with the engine's worker count (shown for comparison);
* invariant: the engine with full yaw and scale invariance (any heading, scales 0.6-1.6);
* axis-aligned: the engine at the guide's three scales (1.0, 0.75, 0.5), no rotation;
* baseline: the pipeline the reference guide describes (benchmarks/baseline.py).

Each variant runs in its own subprocess, so its peak resident memory (VmHWM, which includes the
Python interpreter and its libraries) and its CPU time are its own. Times are printed as
ratios to the one-thread floor; library imports are done before the clock starts. No variant
is timed inside the test suite. Run:

    .venv/bin/python benchmarks/speed.py [--sizes 4096,16384,32768] [--out build/bench]
    .venv/bin/python benchmarks/speed.py --raster ORTHO.tif [--raster ...] --template TARGET.png

Rendered rasters (RGB, deflate, 256 px blocks, 2 cm GSD, one checkerboard every 640 px at any
heading and 1.0-1.33x the template, as many distractors) are kept in --out and reused; rendering
32768 px takes several minutes. ``--variants`` picks a subset (``baseline`` at 32768 px takes
several minutes too).

Ordinary ground: ``--ground PRESET`` renders gcp_plugin.synthetic_ground's preset (e.g. grass-any)
instead, with a clean template of its targets; sides above 8192 px repeat the 8192 px render in a
grid (see _render_ground):

    .venv/bin/python benchmarks/speed.py --ground grass-any --sizes 8192,32768 --out build/speedg \
        --variants floor,floor-threads,invariant,baseline --repeat 3

``--repeat N`` runs N rounds of every variant in turn and reports the median of the per-round ratios
(and their range): on a shared machine a single round can be off by 10-20 %. The CPU time other
processes took during each measurement is printed too (0 cores: the machine was otherwise idle).
"""

import argparse
import json
import os
import resource
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "build", "pkgroot"))

VARIANTS = ("floor", "floor-threads", "invariant", "axis-aligned", "baseline")
INVARIANT_SCALES = "0.6:1.6"


def _engine_params(kind: str, workers: int):
    from gcp_detect.gcp_plugin.pipeline import DetectParams, parse_scales

    if kind == "axis-aligned":
        return DetectParams(scales=(1.0, 0.75, 0.5), rotation=False, max_workers=workers)
    return DetectParams(scales=parse_scales(INVARIANT_SCALES), max_workers=workers)


def _variant(kind: str, raster: str, template: str, workers: int) -> dict:
    """Runs inside a subprocess: one measurement, printed as JSON."""
    from concurrent.futures import ThreadPoolExecutor

    from gcp_detect.gcp_plugin.io import plan_tiles, raster_info, read_tile
    from gcp_detect.gcp_plugin.pipeline import run_detection, tiling
    from gcp_detect.gcp_plugin.search_plan import build_plan
    from gcp_detect.gcp_plugin.support import prepare_templates
    from gcp_detect.gcp_plugin.targets import load_templates

    templates = load_templates(template)
    # The libraries are imported before the clock starts, in every variant alike: the benchmark
    # times reading and searching pixels, not Python's start-up.
    import cv2  # noqa: F401
    import pyproj  # noqa: F401
    import rasterio  # noqa: F401
    import scipy.ndimage  # noqa: F401
    import scipy.optimize  # noqa: F401

    t, cpu, busy = time.perf_counter(), time.process_time(), _busy_seconds()
    found = None
    if kind.startswith("floor"):
        params = _engine_params("invariant", workers)
        info = raster_info(raster)
        searched, _ = prepare_templates(templates)  # the engine tiles for the templates it searches
        tiles = plan_tiles(info.width, info.height, *tiling(params, build_plan(searched, params.scales)))
        if kind == "floor":
            for tile in tiles:
                read_tile(raster, tile)
        else:
            with ThreadPoolExecutor(workers) as pool:
                list(pool.map(lambda tile: read_tile(raster, tile) and None, tiles))
    elif kind == "baseline":
        sys.path.insert(0, HERE)
        import baseline

        found = len(baseline.detect(raster, templates[0].image))
    else:
        result = run_detection([raster], templates, _engine_params(kind, workers), hash_inputs=False)
        found = len(result.exported)
    seconds, cpu = time.perf_counter() - t, time.process_time() - cpu
    # The engine's tile search runs in worker processes (gcp_plugin.executor): their CPU counts, and
    # their peak memory (each worker's resident peak, which also counts the pages it shares with this
    # process) is added once per worker to this process's own, a bound on the whole run's.
    children = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu += children.ru_utime + children.ru_stime
    worker_mb = children.ru_maxrss / 1024.0 if children.ru_maxrss else 0.0
    out = {"seconds": seconds, "cpu": cpu, "peak_mb": _peak_mb() + min(workers, os.cpu_count() or 1) * worker_mb,
           "worker_peak_mb": worker_mb, "found": found}
    if busy is not None:  # what the rest of the machine took meanwhile, in cores (0: nothing else ran)
        out["others"] = max(0.0, (_busy_seconds() - busy - cpu) / seconds)
    return out


def _peak_mb() -> float:
    """Peak resident memory of this process since it started (VmHWM). Unlike ru_maxrss, which a
    child inherits from the parent it was forked from, it belongs to the new program alone."""
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    raise RuntimeError("no VmHWM in /proc/self/status")


def _busy_seconds():
    """CPU seconds the whole machine has spent busy since boot (/proc/stat), or None elsewhere."""
    try:
        with open("/proc/stat") as fh:
            ticks = [int(v) for v in fh.readline().split()[1:]]
    except (OSError, ValueError):
        return None
    idle = ticks[3] + (ticks[4] if len(ticks) > 4 else 0)
    return (sum(ticks[:8]) - idle) / float(os.sysconf("SC_CLK_TCK"))


def _measure(kind: str, raster: str, template: str, workers: int) -> dict:
    proc = subprocess.run([sys.executable, __file__, "--variant", kind, raster, template, str(workers)],
                          capture_output=True, text=True)
    if proc.returncode != 0:
        raise SystemExit(f"{kind} on {raster} failed:\n{proc.stderr.strip()}")
    return json.loads(proc.stdout.strip().splitlines()[-1])


def _render(out: str, size: int) -> tuple:
    """A rendered orthophoto of ``size`` px and its number of targets (kept and reused)."""
    import dataclasses

    from gcp_detect.gcp_plugin import synthetic

    raster = os.path.join(out, f"speed_{size}_mixed.tif")
    n = max(8, (size // 640) ** 2)
    targets, distractors = synthetic.layout(size, size, n // 2, n // 2, 64, seed=size, max_angle_deg=180)
    # target sides between 1.0 and 1.33x the 48 px template (distractors 51-77 px)
    targets = [dataclasses.replace(s, size=48.0 * (1.0 + 0.33 * ((i * 37) % 100) / 99.0)) for i, s in enumerate(targets)]
    if not os.path.exists(raster):
        print(f"rendering {raster} ...", file=sys.stderr)
        tmp = raster + ".part.tif"
        synthetic.render_orthophoto(tmp, size, size, targets + distractors, seed=size)
        os.replace(tmp, raster)
    return raster, len(targets)


GROUND_BLOCK = 8192  # ordinary-ground scenes larger than this repeat the preset's scene of this side


def _render_ground(out: str, size: int, preset: str) -> tuple:
    """An ordinary-ground scene (gcp_plugin.synthetic_ground preset, e.g. grass-any) of ``size`` px and
    a clean template of its targets (the checker and its plate on a flat margin), kept and reused.

    Up to GROUND_BLOCK px it is the preset rendered at that size. A larger side (a multiple of
    GROUND_BLOCK) repeats the GROUND_BLOCK px render in a grid, copied window by window (bounded
    memory): the preset's layout and truth take time quadratic in the number of targets, and a
    direct 32768² render had not written a tenth of the file after 17 minutes here. The engine's tiles
    (2048 px at a stride that is not a divisor of the block) see the same ground and targets per
    area as in the block, at other offsets; the count of targets is the block's times the repeats."""
    import cv2
    import numpy as np
    from gcp_detect.gcp_plugin import synthetic_ground as sg

    block = min(size, GROUND_BLOCK)
    if size > GROUND_BLOCK and size % GROUND_BLOCK:
        raise SystemExit(f"--ground scenes above {GROUND_BLOCK} px must be a multiple of it, got {size}")
    scene = sg.scene_preset(preset, size=block, seed=1)
    raster = os.path.join(out, f"speed_{block}_{preset}.tif")
    if not os.path.exists(raster):
        print(f"rendering {raster} ...", file=sys.stderr)
        tmp = raster + ".part.tif"
        scene.render(tmp)
        os.replace(tmp, raster)
    n = size // block
    if n > 1:
        raster = _repeat_raster(raster, os.path.join(out, f"speed_{size}_{preset}_x{n * n}.tif"), n)
    mid = scene.mid_size_px
    clean = sg.clean_template(mid, mid * scene.plate_ratio, scene.kind, margin=1.5, margin_level=128.0)
    template = os.path.join(out, f"speed_{preset}_template.png")
    cv2.imwrite(template, np.clip(clean, 0, 255).astype(np.uint8))
    return raster, len(scene.targets) * n * n, template


def _repeat_raster(src_path: str, path: str, n: int, rows: int = 1024) -> str:
    """``src_path`` repeated n x n times into ``path`` (same bands, blocks and compression, the
    geotransform extended), ``rows`` rows at a time; kept and reused."""
    import rasterio
    from rasterio.windows import Window

    if os.path.exists(path):
        return path
    print(f"writing {path} ({n}x{n} copies of {os.path.basename(src_path)}) ...", file=sys.stderr)
    tmp = path + ".part.tif"
    with rasterio.open(src_path) as src:
        profile = src.profile.copy()
        w, h = src.width, src.height
        profile.update(width=w * n, height=h * n)
        with rasterio.open(tmp, "w", **profile) as dst:
            for r0 in range(0, h, rows):
                win = Window(0, r0, w, min(rows, h - r0))
                data = src.read(window=win)
                for i in range(n):
                    for j in range(n):
                        dst.write(data, window=Window(j * w, i * h + r0, w, win.height))
    os.replace(tmp, path)
    return path


def main() -> int:
    if len(sys.argv) > 1 and sys.argv[1] == "--variant":
        kind, raster, template, workers = sys.argv[2:6]
        print(json.dumps(_variant(kind, raster, template, int(workers))))
        return 0
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="4096,16384,32768", help="sides of rendered rasters (default 4096,16384,32768)")
    ap.add_argument("--raster", action="append", default=[], help="measure this orthophoto instead (repeatable)")
    ap.add_argument("--template", help="template image for --raster (default: the rendered scenes' checkerboard)")
    ap.add_argument("--variants", default=",".join(VARIANTS), help=f"subset of {','.join(VARIANTS)}")
    ap.add_argument("--workers", type=int, default=4, help="max_workers of the engine (default 4, its default)")
    ap.add_argument("--repeat", type=int, default=1, help="rounds of every variant (ratios are per round; the table "
                                                           "gives their median and range)")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "bench"))
    ap.add_argument("--ground", default="", help="render ordinary-ground scenes of this preset instead (e.g. grass-any, "
                                                  "gravel-north; see gcp_plugin.synthetic_ground), with a clean template of "
                                                  "their targets")
    args = ap.parse_args()
    variants = [v.strip() for v in args.variants.split(",") if v.strip()]
    if args.repeat < 1:
        ap.error("--repeat must be at least 1")
    unknown = sorted(set(variants) - set(VARIANTS))
    if unknown or "floor" not in variants:
        ap.error(f"--variants must include floor and be among {', '.join(VARIANTS)}")
    os.makedirs(args.out, exist_ok=True)
    from gcp_detect.gcp_plugin import synthetic

    template = args.template or os.path.join(args.out, "speed_template.png")
    if not args.template:
        synthetic.write_template(template, 48)
    if args.ground:
        rasters = [_render_ground(args.out, int(v), args.ground) for v in args.sizes.split(",")]
    else:
        rasters = [(path, None, template) for path in args.raster] or \
            [_render(args.out, int(v)) + (template,) for v in args.sizes.split(",")]
    rows = []
    for raster, n, tpl in rasters:
        result = {kind: [] for kind in variants}
        for rnd in range(args.repeat):  # rounds of every variant in turn: each ratio is of one round
            for kind in variants:
                result[kind].append(_measure(kind, raster, tpl, args.workers))
                print(f"done: {os.path.basename(raster)} round {rnd + 1} {kind}: {result[kind][-1]}", file=sys.stderr)
        rows.append((raster, n, result))

    import statistics

    import rasterio

    def median(values):
        return statistics.median(values)

    cols = [v for v in variants if v != "floor"]
    print(f"| raster | targets | floor s (1 thread) | {' | '.join(c for c in cols)} | peak MB "
          f"({' / '.join(variants)}) |")
    print("| --- " * (4 + len(cols)) + "|")
    notes = []
    for raster, n, r in rows:
        floors = [m["seconds"] for m in r["floor"]]
        with rasterio.open(raster) as src:
            shape = f"{src.width}×{src.height}"
        cells = []
        for kind in cols:
            ratios = [m["seconds"] / f for m, f in zip(r[kind], floors)]
            found = sorted({m["found"] for m in r[kind] if m["found"] is not None})
            spread = f" ({min(ratios):.2f}-{max(ratios):.2f})" if len(ratios) > 1 else ""
            cells.append(f"{median(ratios):.2f}x{spread}" + (f" [{'/'.join(map(str, found))}]" if found else ""))
        peaks = " / ".join(f"{max(m['peak_mb'] for m in r[k]):.0f}" for k in variants)
        floor = f"{median(floors):.2f}" + (f" ({min(floors):.2f}-{max(floors):.2f})" if len(floors) > 1 else "")
        print(f"| {shape} | {n if n is not None else '?'} | {floor} | {' | '.join(cells)} | {peaks} |")
        others = [m["others"] for k in variants for m in r[k] if "others" in m]
        notes.append(f"{os.path.basename(raster)}: " + ", ".join(f"{k} {median([m['cpu'] for m in r[k]]):.1f}" for k in variants)
                     + (f" (other processes meanwhile: {median(others):.2f} cores, at most {max(others):.2f})" if others else ""))
    print(f"\nRatios are wall-clock time over the one-thread floor of the same round (median of {args.repeat} "
          f"round(s), range in brackets); [n] validated markers found; peak MB is the highest of the rounds (with "
          f"worker processes: this process's peak plus each worker's, shared pages counted every time). Engine "
          f"with max_workers={args.workers} on {os.cpu_count()} cores. CPU seconds (median): " + "; ".join(notes))
    return 0


if __name__ == "__main__":
    sys.exit(main())
