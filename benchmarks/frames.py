"""Raw-frame speed: frames per second on 20 MPix JPEGs, with and without pose predictions.

In one run on this machine, each variant in its own subprocess (its own peak memory):

- ``floor``: decode every frame in full (colour, as any reader must) and nothing else;
- ``poses``: ``frames.run_frames`` with the poses in the tags (default uncertainties: 5 m, 10 m,
  5 deg, 3 deg), i.e. windows around the predictions only;
- ``poses-handcut``: as ``poses``, with a template a user cut from the first frame instead of the
  built-in target: a square of 1.7 target sides around the GCP nearest the frame centre, with the
  ground around it, 2 px right and 1 px up of the target's centre, read from a PNG; its size is the
  target's side (0.6 m), as for the built-in one. ``poses-handcut-cutsize`` gives the cut's own side
  on the ground instead (1.7 x 0.6 m). Each prints which of the built-in run's observations it
  validates too, and how far its centres lie from the built-in ones;
- ``no-poses``: the orthophoto engine over the whole frame (``pipeline.run_detection``, the frame
  as an ungeoreferenced raster, scales around the expected target size): what searching without
  predictions costs.

Times are printed as frames per second, as ratios to the floor and as CPU seconds per frame (all
threads; contention from other processes on the machine does not inflate it as it does the wall
time); peak memory is VmHWM of the variant's own process. ``poses`` also checks every exported
observation against the renderer's truth (found, missed, wrong GCP name, worst pixel error). Run:

    .venv/bin/python benchmarks/frames.py [--frames 6] [--workers 2] [--out build/bench] [--variants poses,poses-handcut]

Rendering the frames is not timed (about 15 s per 20 MPix frame, cached in --out).
"""

import argparse
import json
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "build", "pkgroot"))

WIDTH, HEIGHT, FOCAL_PX, HEIGHT_M, TARGET_M = 5472, 3648, 3650.0, 80.0, 0.6
CRS, CENTRE = "EPSG:32633", (650000.0, 5000000.0)


def _peak_mb() -> float:
    """Peak resident memory of this process (VmHWM); ru_maxrss would be the rendering parent's."""
    with open("/proc/self/status") as fh:
        for line in fh:
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    raise RuntimeError("no VmHWM in /proc/self/status")


def _variant(kind: str, folder: str, workers: int) -> dict:
    import cv2
    import numpy as np

    frames = sorted(os.path.join(folder, n) for n in os.listdir(folder) if n.endswith(".JPG"))
    if kind.startswith("poses"):  # imports are not per-frame work (the floor variants import cv2 alone)
        import gcp_detect.gcp_plugin.frames  # noqa: F401
    t, cpu = time.perf_counter(), time.process_time()
    found, observations = None, None
    if kind == "floor":
        for p in frames:
            cv2.imdecode(np.fromfile(p, dtype=np.uint8), cv2.IMREAD_COLOR | cv2.IMREAD_IGNORE_ORIENTATION)
    elif kind == "floor-grey":
        for p in frames:
            cv2.imdecode(np.fromfile(p, dtype=np.uint8), cv2.IMREAD_GRAYSCALE | cv2.IMREAD_IGNORE_ORIENTATION)
    elif kind.startswith("poses"):
        from gcp_detect.gcp_plugin.frames import FramesParams, run_frames
        from gcp_detect.gcp_plugin.survey import read_survey
        from gcp_detect.gcp_plugin.targets import load_templates, resolve_templates

        survey = read_survey(os.path.join(folder, "gcps.csv"), CRS)
        truth = json.load(open(os.path.join(folder, "truth.json")))
        size_m = TARGET_M
        if kind == "poses":
            templates = resolve_templates([], "checkerboard", f"{TARGET_M}m")
        else:  # the template main() cut from the first frame
            templates = load_templates([_cut_path(folder)])
            if kind == "poses-handcut-cutsize":
                size_m = templates[0].image.shape[0] / (FOCAL_PX / HEIGHT_M)
        result = run_frames(frames, templates, survey, FramesParams(max_workers=workers, target_size_m=size_m))
        errors, wrong = [], 0
        for o in result.exported:
            uv = truth.get(os.path.basename(o.file), {}).get(o.gcp_name)
            if uv is None:
                wrong += 1  # a GCP name the truth does not have in this frame
            else:
                errors.append(math.hypot(o.pixel[0] - uv[0], o.pixel[1] - uv[1]))
        expected = sum(len(v) for v in truth.values())
        seen = {(os.path.basename(o.file), o.gcp_name) for o in result.exported}
        missed = sum((f, n) not in seen for f, v in truth.items() for n in v)
        found = (f"{len(errors)}/{expected} (missed {missed}, wrong name {wrong}, review {len(result.review)}), "
                 f"max err {max(errors):.3f} px" if errors else f"0/{expected}")
        observations = [[os.path.basename(o.file), o.gcp_name, o.pixel[0], o.pixel[1], o.score, o.reasons]
                        for o in result.observations]
    else:
        from gcp_detect.gcp_plugin.pipeline import DetectParams, parse_scales, run_detection
        from gcp_detect.gcp_plugin.targets import Template, render_target

        px = TARGET_M * FOCAL_PX / HEIGHT_M / 64.0  # the template is drawn at 64 px
        params = DetectParams(scales=parse_scales(f"{px * 0.85:.4f}:{px * 1.2:.4f}"), max_workers=workers)
        template = Template("checkerboard", render_target("checkerboard", 64))
        result = run_detection(frames, [template], params, hash_inputs=False)
        found = len(result.records)
    seconds, cpu = time.perf_counter() - t, time.process_time() - cpu
    return {"seconds": seconds, "fps": len(frames) / seconds, "cpu_per_frame": cpu / len(frames), "peak_mb": _peak_mb(),
            "found": found, "frames": len(frames), "observations": observations}


CUT_SIDE, CUT_OFFSET = 1.7, (2, -1)  # the hand-cut template: target sides, px off the target's centre


def _cut_path(folder: str) -> str:
    return os.path.join(os.path.dirname(folder), f"handcut_{os.path.basename(folder)}.png")


def _cut_template(frame: str, truth: dict, path: str) -> int:
    """Cut a PNG from ``frame`` as a user would: a square of CUT_SIDE target sides (with the ground
    around the target) around the GCP nearest the frame centre, CUT_OFFSET px off; its side in px."""
    import cv2

    img = cv2.imread(frame, cv2.IMREAD_COLOR)
    h, w = img.shape[:2]
    u, v = min(truth.values(), key=lambda p: math.hypot(p[0] - w / 2.0, p[1] - h / 2.0))
    side = int(round(CUT_SIDE * TARGET_M * FOCAL_PX / HEIGHT_M))  # the first frame is nadir
    x0, y0 = int(round(u + CUT_OFFSET[0] - side / 2.0)), int(round(v + CUT_OFFSET[1] - side / 2.0))
    if not cv2.imwrite(path, img[y0:y0 + side, x0:x0 + side]):
        raise OSError(f"{path}: cannot write the template")
    return side


def _compare(ref: list, other: list) -> str:
    """Which validated observations of ``ref`` the ``other`` run validates too, and how far apart."""
    def validated(obs):
        return {(f, n): (x, y) for f, n, x, y, _, reasons in obs if not reasons}

    a, b = validated(ref), validated(other)
    common = sorted(set(a) & set(b))
    diff = [math.hypot(a[k][0] - b[k][0], a[k][1] - b[k][1]) for k in common]
    reasons: dict = {}
    for f, n, _, _, score, rs in other:
        if (f, n) in a and (f, n) not in b:
            for r in rs:
                reasons.setdefault(r, []).append(score)
    why = "; ".join(f"{r}: {len(v)} (scores {min(v):.2f}-{max(v):.2f})" for r, v in sorted(reasons.items()))
    lost = len(set(a) - set(b) - {(f, n) for f, n, *_ in other})
    return (f"validates {len(common)} of the built-in run's {len(a)} observations"
            + (f", max centre difference {max(diff):.3f} px" if diff else "")
            + (f"; the others in review: {why}" if why else "") + (f"; {lost} not found at all" if lost > 0 else ""))


def _render(folder: str, n: int) -> None:
    from gcp_detect.gcp_plugin import synthetic_frames as sf

    scene = sf.make_scene(CRS, CENTRE, n_gcps=9, spacing_m=40.0, size_m=TARGET_M, n_decoys=2, n_distractors=40,
                          extent_m=160.0, seed=5)
    sf.write_survey(os.path.join(folder, "gcps.csv"), scene)
    cols = max(1, int(math.ceil(math.sqrt(n))))
    poses = sf.flight(scene, CENTRE, HEIGHT_M, FOCAL_PX, WIDTH, HEIGHT, rows=int(math.ceil(n / cols)), cols=cols,
                      step_m=(30.0, 25.0), pitches=(-90.0, -80.0), seed=5)[:n]
    truth = {}
    for k, pose in enumerate(poses):
        path = os.path.join(folder, f"DJI_{k:04d}.JPG")
        a = 2 * math.pi * k / max(1, n)
        err = sf.PoseError(3.0 * math.cos(a), 3.0 * math.sin(a), 2.0, 1.5, 0.5, -0.5)
        fr = sf.write_frame(path, scene, pose, err, supersample=1, target_supersample=6)
        truth[os.path.basename(path)] = fr.truth
        print(f"rendered {path}: {len(fr.truth)} GCPs", file=sys.stderr)
    with open(os.path.join(folder, "truth.json"), "w") as fh:
        json.dump(truth, fh)


def main() -> int:
    if len(sys.argv) > 1 and sys.argv[1] == "--variant":
        print(json.dumps(_variant(sys.argv[2], sys.argv[3], int(sys.argv[4]))))
        return 0
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=6)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "bench"))
    ap.add_argument("--variants", default="floor,floor-grey,poses,poses-handcut,no-poses")
    args = ap.parse_args()
    folder = os.path.join(args.out, f"frames_{args.frames}")
    os.makedirs(folder, exist_ok=True)
    if not os.path.exists(os.path.join(folder, "truth.json")):
        _render(folder, args.frames)
    kinds = args.variants.split(",")
    if any(k.startswith("poses-handcut") for k in kinds):  # a user's template exists before the run
        first = sorted(n for n in os.listdir(folder) if n.endswith(".JPG"))[0]
        _cut_template(os.path.join(folder, first), json.load(open(os.path.join(folder, "truth.json")))[first],
                      _cut_path(folder))
    rows = {}
    for kind in kinds:
        proc = subprocess.run([sys.executable, __file__, "--variant", kind, folder, str(args.workers)],
                              capture_output=True, text=True, check=True)
        rows[kind] = json.loads(proc.stdout.strip().splitlines()[-1])
        print(f"done: {kind} {dict((k, v) for k, v in rows[kind].items() if k != 'observations')}", file=sys.stderr)
    floor = rows.get("floor", {}).get("seconds")
    print(f"{args.frames} frames of {WIDTH}x{HEIGHT} px, {args.workers} workers")
    print("| variant | s | frames/s | x floor | CPU s/frame | peak MB | found |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for kind, r in rows.items():
        ratio = f"{r['seconds'] / floor:.1f}x" if floor else ""
        print(f"| {kind} | {r['seconds']:.1f} | {r['fps']:.2f} | {ratio} | {r['cpu_per_frame']:.2f} | {r['peak_mb']:.0f} "
              f"| {r['found']} |")
    for kind, r in rows.items():
        if kind.startswith("poses-") and "poses" in rows:
            print(f"\n{kind}: {_compare(rows['poses']['observations'], r['observations'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
