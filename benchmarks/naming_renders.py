"""Naming without poses on rendered blocks: every target of every frame, named from the survey alone.

Renders blocks of frames without pose tags (:mod:`gcp_plugin.synthetic_blocks`: 5-12 surveyed cross
targets on textured ground, overlapping frames seeing 1-5 targets, some one only, and lone frames
overlapping nothing), detects the targets in each frame, names them with
:func:`naming_block.name_block` and scores the names against the truth. Presets
(:data:`synthetic_blocks.PRESETS`): ``nadir`` (tilt 0-3 deg), ``oblique`` (15-35 deg), ``mixed``
(0-35 deg), ``one-target`` (most frames see one target), ``loose`` (the survey 0.3-1.5 m off, as a
handheld GPS measures it; named with that much ground tolerance), ``12mpix`` (mixed, 4000 x 3000).

Detections (``--detections``):

- ``engine``: ``run_detection`` on each JPEG as an ungeoreferenced raster (every hit is a
  ``no_georeference`` record, as ``real_frames.py`` runs it), the built-in ``cross`` at the block's
  nominal target size in px, SCALES ``--scales`` (default 0.45:1.4 of it: heights +-20 %, tilts to 35 deg);
- ``truth``: each wholly visible target's true centre plus 0.5 px of noise (the naming alone);
- ``wired``: ``run_frames`` with poses off, as a user runs it (the built-in cross of the block's target
  size in metres, the nominal GSD hint, the squeezed search of oblique frames unless ``--no-oblique``):
  detection and naming together, a name counted only on a validated record (its time is all in the
  detection column).

Scoring, per true observation (a target wholly inside a frame): *missed* when no detection lies within
5 px, else *right* / *wrong* / *review* (with the reason) by the name its detection got. A name on a
detection of nothing surveyed (a false hit) is wrong too; a hit on a target cut by the frame's edge
counts right or wrong by its name but is no observation. *Connected* frames are those whose truth
component (footprints sharing 25 % and views within 30 deg) holds a frame seeing three or more
targets: the issue's judge wants every observation there named right and none wrong. Seconds per
frame: detection and naming (grey decode, SIFT, links, fits) apart; peak memory is this process's
(the renders run in a child process). Run:

    .venv/bin/python benchmarks/naming_renders.py [--presets nadir,oblique,mixed,one-target,loose]
        [--blocks 2] [--seed0 0] [--detections engine|truth] [--size WxH] [--no-hint] [--workers 2]
        [--keep DIR [--reuse]] [--verbose] [--wired [--repeat 3]]

``--wired``: also the wired path end to end, ``frames.run_frames`` with poses off on each block's JPEGs
(the built-in cross at the nominal size in px, the same SCALES, the nominal GSD hint, ``--workers``),
in frames/s, beside the path as it was, run in this process by turns (:func:`before`: each frame job
keeps its reduced grey image and the naming finds every frame's SIFT features after the jobs, one
frame after the other; the coarse search reads each tile from the file), and the features in the
jobs alone: the ratio of the seconds to the path before (median of ``--repeat`` rounds, with the
range), whether the outputs are identical to it (records, frames' audit, naming, chips), each one's
peak resident memory (VmHWM, reset before each run through /proc/self/clear_refs) and the CPU other
processes took meanwhile, in cores (the machine has two; 0: otherwise idle). ``--reuse`` takes the
blocks already rendered in ``--keep`` (renders are deterministic).
"""

import argparse
import logging
import multiprocessing
import os
import resource
import statistics
import sys
import tempfile
import time
from collections import Counter
from contextlib import contextmanager, nullcontext
from dataclasses import dataclass, field, replace
from typing import Dict, List, Optional, Tuple

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "build", "pkgroot"))

from gcp_detect.gcp_plugin import synthetic_blocks as sb  # noqa: E402
from gcp_detect.gcp_plugin.naming import NamingHints  # noqa: E402
from gcp_detect.gcp_plugin.naming_block import BlockFrame, BlockParams, name_block  # noqa: E402

FOUND_PX = 5.0  # a detection this close to a true centre is that target
DEFAULT_PRESETS = ("nadir", "oblique", "mixed", "one-target", "loose")


@dataclass
class Tally:
    blocks: int = 0
    frames: int = 0
    frames_connected: int = 0  # truth
    frames_linked: int = 0  # name_block put it in a block (or named it alone)
    observations: int = 0
    right: int = 0
    wrong: int = 0
    review: Counter = field(default_factory=Counter)
    missed: int = 0
    conn_obs: int = 0
    conn_right: int = 0
    partial_right: int = 0
    false_hits: int = 0
    det_s: float = 0.0
    name_s: float = 0.0
    notes: List[str] = field(default_factory=list)


def _render(folder: str, spec: sb.BlockSpec, seed: int) -> sb.Block:
    return sb.write_block(folder, spec, seed)


def rendered(folder: str, spec: sb.BlockSpec, seed: int) -> Optional[sb.Block]:
    """The block ``render`` wrote into ``folder`` before (renders are deterministic), None when not all there."""
    block = sb.make_block(spec, seed)
    for fr in block.frames:
        fr.path = os.path.join(folder, fr.key)
    block.survey_path = os.path.join(folder, "survey.csv")
    return block if all(os.path.isfile(p) for p in [block.survey_path] + [fr.path for fr in block.frames]) else None


def render(folder: str, spec: sb.BlockSpec, seed: int) -> sb.Block:
    """The block written in a child process: its memory is not this process's peak."""
    with multiprocessing.get_context("fork").Pool(1) as pool:
        return pool.apply(_render, (folder, spec, seed))


def grey(path: str, width: int) -> np.ndarray:
    import cv2

    flag = cv2.IMREAD_REDUCED_GRAYSCALE_4 if width >= 6000 else cv2.IMREAD_REDUCED_GRAYSCALE_2 if width >= 2400 \
        else cv2.IMREAD_GRAYSCALE
    img = cv2.imdecode(np.fromfile(path, dtype=np.uint8), flag)
    if img is None:
        raise OSError(f"{path}: cannot decode")
    return img


Pixels = Dict[str, List[Tuple[float, float]]]


def engine_detections(block: sb.Block, scales: str, workers: int) -> Tuple[Pixels, Dict[str, List[float]], float]:
    from gcp_detect.gcp_plugin.pipeline import DetectParams, parse_scales, run_detection
    from gcp_detect.gcp_plugin.targets import builtin_template

    template = builtin_template("cross", round(block.spec.target_px))
    pixels, scores, seconds = {}, {}, 0.0
    for fr in block.frames:
        t = time.perf_counter()
        res = run_detection([fr.path], [template], DetectParams(scales=parse_scales(scales), max_workers=workers), hash_inputs=False)
        seconds += time.perf_counter() - t
        hits = sorted((r for r in res.records if r.reason == "no_georeference"), key=lambda r: (r.pixel[1], r.pixel[0]))
        pixels[fr.key] = [tuple(map(float, r.pixel)) for r in hits]
        scores[fr.key] = [float(r.score) for r in hits]
    return pixels, scores, seconds


def truth_pixels(block: sb.Block) -> Dict[str, List[Tuple[float, float]]]:
    return {k: [p for p, _ in v] for k, v in sb.truth_detections(block, noise_px=0.5).items()}


def score(block: sb.Block, pixels, result, tally: Tally, verbose: bool) -> None:
    for fr in block.frames:
        fn = result.frames[fr.key]
        det = np.array(pixels[fr.key], float).reshape(-1, 2)
        conn = block.connected[fr.key]
        tally.frames += 1
        tally.frames_connected += conn
        tally.frames_linked += result.how[fr.key] != "not connected"
        claimed = {}
        for name, (x, y) in list(fr.targets.items()) + list(fr.partial.items()):
            d = np.hypot(det[:, 0] - x, det[:, 1] - y) if len(det) else np.zeros(0)
            if len(d) and d.min() <= FOUND_PX:
                claimed[int(d.argmin())] = name
        for name in fr.targets:
            tally.observations += 1
            tally.conn_obs += conn
            i = next((i for i, n in claimed.items() if n == name), None)
            if i is None:
                tally.missed += 1
                outcome = "missed by the detector"
            else:
                o = fn.observations[i]
                if o.name == name:
                    tally.right += 1
                    tally.conn_right += conn
                    continue
                if o.name is None:
                    tally.review[o.reason] += 1
                    outcome = f"review {o.reason}" + (f" {'/'.join(o.candidates)}" if o.candidates else "")
                else:
                    tally.wrong += 1
                    outcome = f"WRONG {o.name}"
            if verbose and (conn or outcome.startswith("WRONG")):
                tally.notes.append(f"seed {block.seed} {fr.key} ({'connected' if conn else 'not connected'}, "
                                   f"{result.how[fr.key]}, {len(fr.targets)} targets, tilt {fr.pose.pitch_deg + 90:.0f}): "
                                   f"{name} {outcome}")
        for i, o in enumerate(fn.observations):
            if i in claimed:
                if claimed[i] in fr.partial and o.name is not None:
                    tally.partial_right += o.name == claimed[i]
                    if o.name != claimed[i]:
                        tally.wrong += 1
                        tally.notes.append(f"seed {block.seed} {fr.key}: a hit on {claimed[i]} (cut by the edge) WRONG {o.name}")
                continue
            tally.false_hits += 1
            if o.name is not None:
                tally.wrong += 1
                tally.notes.append(f"seed {block.seed} {fr.key}: a false hit at ({o.pixel[0]:.0f}, {o.pixel[1]:.0f}) WRONG {o.name}")


def wired_detections(block: sb.Block, args):
    """(pixels, result, seconds) of ``run_frames`` with poses off on the block, as a user runs it: the built-in
    cross of the block's target size in metres, the nominal GSD hint; ``result`` holds per frame the records'
    names as the naming's observations would (a name only on a validated record: a suggestion is review)."""
    from types import SimpleNamespace

    from gcp_detect.gcp_plugin.frames import FramesParams, run_frames
    from gcp_detect.gcp_plugin.records import VALIDATED
    from gcp_detect.gcp_plugin.survey import read_survey
    from gcp_detect.gcp_plugin.targets import resolve_templates

    spec = block.spec
    survey = read_survey(block.survey_path, block.scene.crs, "orthometric")
    tol = args.ground_tol if args.ground_tol is not None else (spec.loose_m[1] if spec.survey == "loose" else 0.0)
    params = FramesParams(poses="no", gsd_m=None if args.no_hint else spec.gsd_m, max_workers=args.workers,
                          survey_tolerance_m=tol, oblique=not args.no_oblique)
    t = time.perf_counter()
    res = run_frames([fr.path for fr in block.frames], resolve_templates([], "cross", f"{spec.target_m}m"), survey, params)
    seconds = time.perf_counter() - t
    pixels, frames, how = {}, {}, {}
    infos = {os.path.basename(info["path"]): info for info in res.frames}
    for fr in block.frames:
        info = infos.get(fr.key, {})
        recs = [r for r in res.records if os.path.basename(r.file) == fr.key]
        pixels[fr.key] = [tuple(map(float, r.pixel)) for r in recs]
        frames[fr.key] = SimpleNamespace(observations=[SimpleNamespace(
            name=r.gcp_name if r.status == VALIDATED else None, reason=r.reason, candidates=tuple(r.candidates),
            pixel=r.pixel) for r in recs])
        how[fr.key] = (info.get("fit") or {}).get("connected") or "not connected"
    return pixels, SimpleNamespace(frames=frames, how=how), seconds


def run_block(block: sb.Block, args, tally: Tally) -> None:
    spec = block.spec
    if args.detections == "wired":
        pixels, result, seconds = wired_detections(block, args)
        tally.det_s += seconds
        tally.blocks += 1
        score(block, pixels, result, tally, args.verbose)
        return
    if args.detections == "engine":
        pixels, scores, seconds = engine_detections(block, args.scales, args.workers)
    else:
        pixels, scores, seconds = truth_pixels(block), None, 0.0
    tally.det_s += seconds
    t = time.perf_counter()
    frames = [BlockFrame(fr.key, pixels[fr.key], (spec.width, spec.height), grey(fr.path, spec.width),
                         scores[fr.key] if scores else None) for fr in block.frames]
    names = sorted(block.survey)
    ground = [block.survey[n][:2] for n in names]
    hints = NamingHints() if args.no_hint else NamingHints(gsd_m=spec.gsd_m)
    bp = BlockParams()
    tol = args.ground_tol if args.ground_tol is not None else (spec.loose_m[1] if spec.survey == "loose" else None)
    if tol is not None:
        bp = replace(bp, naming=replace(bp.naming, ground_tol_m=tol), frame_naming=replace(bp.frame_naming, ground_tol_m=tol))
    result = name_block(frames, names, ground, hints, bp)
    tally.name_s += time.perf_counter() - t
    tally.blocks += 1
    score(block, pixels, result, tally, args.verbose)


class _Grey:
    """What a frame job keeps instead of its features on the path before they moved into it."""

    def __init__(self, grey):
        self.grey = grey


@contextmanager
def before(features: bool = True, tiles: bool = True):
    """The path as it was, in this process: with ``features`` each frame job keeps its reduced grey
    image and the naming finds every frame's features after the jobs, one frame after the other; with
    ``tiles`` the coarse search reads each tile from the file (a JPEG decoded again for each)."""
    from gcp_detect.gcp_plugin import naming_block, naming_features
    from gcp_detect.gcp_plugin.frames import posefree

    saved = posefree.sift_features, naming_block.frame_features, posefree.read_decimated
    if features:
        posefree.sift_features = lambda grey, size, p: _Grey(grey)
        naming_block.frame_features = lambda frame, p: naming_features.sift_features(frame.features.grey, frame.size, p)
    if tiles:
        posefree.read_decimated = lambda *a: None
    try:
        yield
    finally:
        posefree.sift_features, naming_block.frame_features, posefree.read_decimated = saved


# the wired path's variants, the first the baseline
VARIANTS = (("before: serial features, tiles read one by one", lambda: before()),
            ("features in the jobs, tiles read one by one", lambda: before(features=False)),
            ("after: features in the jobs, tiles cut from one read", nullcontext))


def _peak_reset() -> bool:
    """Reset this process's peak resident memory (Linux 4.0+); False where it cannot be."""
    try:
        with open("/proc/self/clear_refs", "w") as fh:
            fh.write("5")
        return True
    except OSError:
        return False


def _peak_mb() -> Optional[float]:
    try:
        with open("/proc/self/status") as fh:
            return next(int(line.split()[1]) / 1024.0 for line in fh if line.startswith("VmHWM:"))
    except (OSError, StopIteration):
        return None


def _busy_seconds() -> Optional[float]:
    """CPU seconds the whole machine has been busy since boot (/proc/stat), None elsewhere."""
    try:
        with open("/proc/stat") as fh:
            ticks = [int(v) for v in fh.readline().split()[1:]]
    except (OSError, ValueError):
        return None
    return (sum(ticks[:8]) - ticks[3] - ticks[4]) / float(os.sysconf("SC_CLK_TCK"))


def wired_run(block: sb.Block, args, variant) -> dict:
    """One run of ``run_frames`` with poses off on the block: seconds, frames/s, peak MB, others' cores
    and the outputs (to compare)."""
    from gcp_detect.gcp_plugin.frames import FramesParams, run_frames
    from gcp_detect.gcp_plugin.params import parse_scales
    from gcp_detect.gcp_plugin.survey import read_survey
    from gcp_detect.gcp_plugin.targets import builtin_template

    spec = block.spec
    survey = read_survey(block.survey_path, block.scene.crs, "orthometric")
    tol = args.ground_tol if args.ground_tol is not None else (spec.loose_m[1] if spec.survey == "loose" else 0.0)
    params = FramesParams(poses="no", scales=parse_scales(args.scales), gsd_m=None if args.no_hint else spec.gsd_m,
                          max_workers=args.workers, survey_tolerance_m=tol)
    template = builtin_template("cross", round(spec.target_px))
    paths = [fr.path for fr in block.frames]
    reset = _peak_reset()
    busy, t, cpu = _busy_seconds(), time.perf_counter(), time.process_time()
    with variant():
        res = run_frames(paths, [template], survey, params)
    seconds, cpu = time.perf_counter() - t, time.process_time() - cpu
    others = None if busy is None else max(0.0, (_busy_seconds() - busy - cpu) / seconds)
    outputs = ([d.to_dict() for d in res.records], res.frames, res.missing, res.naming, sorted(res.chips.items()))
    return {"seconds": seconds, "fps": len(paths) / seconds, "peak": _peak_mb() if reset else None, "others": others,
            "outputs": outputs}


def wired(blocks: List[sb.Block], args) -> List[str]:
    """The wired path as it is beside its baseline, by turns (module doc): the lines to print."""
    runs: Dict[str, List[List[dict]]] = {name: [] for name, _ in VARIANTS}
    for _ in range(max(1, args.repeat)):
        for name, variant in VARIANTS:
            runs[name].append([wired_run(b, args, variant) for b in blocks])
    frames = sum(len(b.frames) for b in blocks)
    base = [sum(r["seconds"] for r in rnd) for rnd in runs[VARIANTS[0][0]]]
    out = [f"\nwired path (run_frames, poses off, {args.workers} workers): {len(blocks)} blocks, {frames} frames, "
           f"{max(1, args.repeat)} rounds by turns\n",
           "| path | frames/s (median) | rounds, s | ratio to before (median, range) | outputs identical | peak MB | "
           "other processes, cores |",
           "| --- | --- | --- | --- | --- | --- | --- |"]
    for name, _ in VARIANTS:
        secs = [sum(r["seconds"] for r in rnd) for rnd in runs[name]]
        ratios = sorted(b / s for b, s in zip(base, secs))
        same = all(a["outputs"] == b["outputs"] for ra, rb in zip(runs[VARIANTS[0][0]], runs[name]) for a, b in zip(ra, rb))
        peaks = [r["peak"] for rnd in runs[name] for r in rnd if r["peak"] is not None]
        others = [r["others"] for rnd in runs[name] for r in rnd if r["others"] is not None]
        out.append(f"| {name} | {frames / statistics.median(secs):.2f} | {', '.join(f'{s:.1f}' for s in secs)} | "
                   f"{statistics.median(ratios):.2f} ({ratios[0]:.2f}-{ratios[-1]:.2f}) | {'yes' if same else 'NO'} | "
                   f"{f'{max(peaks):.0f}' if peaks else '-'} | {f'{min(others):.2f}-{max(others):.2f}' if others else '-'} |")
    return out


def _size(text: Optional[str]) -> Optional[Tuple[int, int]]:
    if not text:
        return None
    w, h = text.lower().split("x")
    return int(w), int(h)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--presets", default=",".join(DEFAULT_PRESETS), help=f"comma-separated, of {', '.join(sb.PRESETS)}")
    ap.add_argument("--blocks", type=int, default=2, help="blocks (seeds) per preset")
    ap.add_argument("--seed0", type=int, default=0)
    ap.add_argument("--detections", choices=("engine", "truth", "wired"), default="engine")
    ap.add_argument("--no-oblique", action="store_true", help="wired: without the squeezed search of oblique frames")
    ap.add_argument("--scales", default="0.45:1.4", help="SCALES of the built-in cross at the nominal target size")
    ap.add_argument("--size", default=None, help="frame size WxH instead of the preset's (focal length and footprint scale with it)")
    ap.add_argument("--no-hint", action="store_true", help="no GSD hint (default: the nominal nadir GSD)")
    ap.add_argument("--ground-tol", type=float, default=None, help="survey error allowed, m (default: the loose preset's largest)")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--keep", default=None, help="write the blocks here (default: a temporary folder)")
    ap.add_argument("--reuse", action="store_true", help="take the blocks already rendered in --keep")
    ap.add_argument("--verbose", action="store_true", help="list every observation of a connected frame not named right")
    ap.add_argument("--wired", action="store_true", help="also run_frames with poses off, beside the path before (module doc)")
    ap.add_argument("--repeat", type=int, default=3, help="rounds of --wired")
    args = ap.parse_args(argv)
    logging.getLogger("gcp_plugin").setLevel(logging.ERROR)  # one "no CRS" warning per frame
    presets = [p.strip() for p in args.presets.split(",") if p.strip()]
    size = _size(args.size)
    rows, blocks = [], []
    with tempfile.TemporaryDirectory(prefix="gcp-blocks-") as tmp:
        base = args.keep or tmp
        for preset in presets:
            spec = sb.PRESETS[preset]
            if size:
                spec = replace(spec, width=size[0], height=size[1])
            tally = Tally()
            for seed in range(args.seed0, args.seed0 + args.blocks):
                t = time.perf_counter()
                folder = os.path.join(base, f"{preset}_{seed}")
                block = rendered(folder, spec, seed) if args.reuse and args.keep else None
                if block is None:
                    block = render(folder, spec, seed)
                    print(f"{preset} seed {seed}: {len(block.frames)} frames of {spec.width}x{spec.height} rendered in "
                          f"{time.perf_counter() - t:.0f} s", file=sys.stderr)
                run_block(block, args, tally)
                blocks.append(block)
            rows.append((preset, spec, tally, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0))
        wired_lines = wired(blocks, args) if args.wired else []
    print(f"detections: {args.detections}; {args.blocks} blocks per preset from seed {args.seed0}; GSD hint "
          f"{'none' if args.no_hint else 'nominal'}; a detection within {FOUND_PX:g} px of a true centre is that target\n")
    print("| preset | frames | blocks | frames connected / not (truth) | in a named block | observations | named right | "
          "wrong | review (reason) | missed by detector | connected obs named right | partial named | false hits | "
          "s/frame detection | s/frame naming | peak MB |")
    print("| --- " * 16 + "|")
    for preset, spec, t, peak in rows:
        review = ", ".join(f"{r} {n}" for r, n in sorted(t.review.items())) or "-"
        share = f"{t.conn_right}/{t.conn_obs} ({100.0 * t.conn_right / t.conn_obs:.0f} %)" if t.conn_obs else "-"
        print(f"| {preset} | {spec.width}x{spec.height} | {t.blocks} | {t.frames_connected} / {t.frames - t.frames_connected} | "
              f"{t.frames_linked} | {t.observations} | {t.right} | {t.wrong} | {sum(t.review.values())} ({review}) | {t.missed} | "
              f"{share} | {t.partial_right} | {t.false_hits} | {t.det_s / max(1, t.frames):.2f} | {t.name_s / max(1, t.frames):.2f} | "
              f"{peak:.0f} |")
    notes = [f"[{preset}] {n}" for preset, _, t, _ in rows for n in t.notes]
    if notes:
        print("\n" + "\n".join(f"- {n}" for n in notes))
    for line in wired_lines:
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
