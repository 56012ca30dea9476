"""Real drone frames: the engine on seven hand-labelled frames of a real flight, baseline beside it.

Reads the frames of the OpenDroneMap sample ``odm_data_copr`` (CC BY-SA 4.0, never copied into
this repository) from ``$GCP_COPR_DIR``, by default ``../shared/data/copr`` next to the repository
root (see that folder's README.md). Each frame is run as a user would run it: ``run_detection`` on
the JPEG as an ungeoreferenced raster, so every hit goes to review as ``no_georeference`` and every
hit counts as a marker here. Default detection settings except SCALES (and the worker threads).

Template sources:

- ``cut``: a user's template, a square crop around a labelled target with the sand around it, cut
  from a frame at run time, written to a temporary PNG and read by the engine's template reader
  (``targets.load_templates``); the first cut is the one the data's README names (220 x 220 px on
  gcp05 in IMG_0064), the others (``--cuts all``) come from other frames and targets, 160-260 px
  sides, a few px off-centre. SCALES span 100-250 px targets for the target's size in the cut.
- ``cross``: the built-in ``cross`` target, 150 px, SCALES 0.6:1.7 (90-255 px).

Scoring: a labelled target is found when a hit lies within 5 px of its label (hand clicks, about
4 px good); its centre error is that of its nearest hit. A hit farther than 15 px from every
labelled or listed unlabelled target is a false marker; a second hit on one target a duplicate;
a hit 5-15 px from a labelled target is counted as "off" (neither found nor false). Run:

    .venv/bin/python benchmarks/real_frames.py [--cuts first|all] [--no-baseline] [--diagnose]

``--diagnose`` explains every missed labelled target: the best coarse candidate near it, its
verification score and refined centre, and the gate's reasons when a hit came out.
"""

import argparse
import logging
import math
import os
import re
import sys
import tempfile
import time
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "build", "pkgroot"))

FOUND_PX = 5.0  # a hit this close to a hand label finds its target
NEAR_PX = 15.0  # a hit this close to a true target is not a false marker
SAME_TARGET_PX = 10.0  # labels this close to each other label one target (gcp00 and gcp04 in IMG_0031)
TARGET_RANGE_PX = (100.0, 250.0)  # side of the targets in these frames (data README)
# Targets the labels leave out, seen by eye (about +-10 px): hits there are true, not false. The data
# folder's README lists them ("IMG_0064 near (3494, 2430)"); those it lists are added to these.
UNLABELLED = {"IMG_0064.jpg": [(3494.0, 2430.0)], "IMG_0070.jpg": [(1974.0, 2458.0)]}
_NEAR = re.compile(r"(IMG_\w+?)(?:\.jpe?g)?\s+near\s+\(\s*(\d+(?:\.\d*)?)\s*,\s*(\d+(?:\.\d*)?)\s*\)", re.IGNORECASE)
CROSS_SIZE, CROSS_SCALES = 150, "0.6:1.7"


def copr_dir() -> str:
    return os.environ.get("GCP_COPR_DIR") or os.path.normpath(os.path.join(ROOT, "..", "shared", "data", "copr"))


def available(folder: Optional[str] = None) -> bool:
    folder = folder or copr_dir()
    return os.path.isfile(os.path.join(folder, "gcp_list.txt")) and os.path.isdir(os.path.join(folder, "images"))


@dataclass
class Target:
    names: List[str]
    x: float
    y: float


def read_labels(folder: str) -> Dict[str, List[Target]]:
    """Distinct labelled targets per image name (ODM gcp_list.txt: CRS line, then x y z px py image name)."""
    out: Dict[str, List[Target]] = {}
    with open(os.path.join(folder, "gcp_list.txt"), encoding="utf-8") as fh:
        lines = [ln.split() for ln in fh.read().splitlines()[1:] if ln.strip()]
    for parts in lines:
        px, py, image = float(parts[3]), float(parts[4]), os.path.basename(parts[5])
        name = parts[6] if len(parts) > 6 else f"{image}:{px:.0f},{py:.0f}"
        targets = out.setdefault(image, [])
        same = [t for t in targets if math.hypot(t.x - px, t.y - py) <= SAME_TARGET_PX]
        if same:
            t = same[0]  # one target, two names: keep the mean of the clicks
            n = len(t.names)
            t.x, t.y = (t.x * n + px) / (n + 1), (t.y * n + py) / (n + 1)
            t.names.append(name)
        else:
            targets.append(Target([name], px, py))
    return out


def unlabelled(folder: str) -> Dict[str, List[Tuple[float, float]]]:
    """The known unlabelled targets: UNLABELLED and those the folder's README.md lists."""
    out = {k: list(v) for k, v in UNLABELLED.items()}
    try:
        with open(os.path.join(folder, "README.md"), encoding="utf-8") as fh:
            text = fh.read()
    except OSError:
        return out
    for image, x, y in _NEAR.findall(text):
        pts = out.setdefault(f"{image}.jpg", [])
        if all(math.hypot(px - float(x), py - float(y)) > SAME_TARGET_PX for px, py in pts):
            pts.append((float(x), float(y)))
    return out


@dataclass
class Truth:
    labels: Dict[str, List[Target]]  # image name -> distinct labelled targets
    extras: Dict[str, List[Tuple[float, float]]]  # image name -> known unlabelled targets


def load_truth(folder: str) -> Truth:
    return Truth(read_labels(folder), unlabelled(folder))


def frame_paths(folder: str) -> List[str]:
    images = os.path.join(folder, "images")
    return sorted(os.path.join(images, n) for n in os.listdir(images) if n.lower().endswith((".jpg", ".jpeg")))


@dataclass(frozen=True)
class Cut:
    """A square crop of ``side`` px centred ``(dx, dy)`` px off the label of ``gcp`` in ``image``;
    ``target_px`` is (roughly) the target's side in that frame, which sets the scales."""

    image: str
    gcp: str
    side: int
    dx: int
    dy: int
    target_px: float

    @property
    def name(self) -> str:
        off = f", off ({self.dx:+d}, {self.dy:+d})" if (self.dx or self.dy) else ""
        return f"cut {self.side} px, {self.gcp} in {self.image[:-4]}{off}"

    @property
    def scales(self) -> str:
        lo, hi = TARGET_RANGE_PX
        return f"{lo / self.target_px:.2f}:{hi / self.target_px:.2f}"


CUTS = (
    Cut("IMG_0064.jpg", "gcp05", 220, 0, 0, 130.0),  # the data README's template
    Cut("IMG_0064.jpg", "gcp05", 180, 3, -2, 130.0),
    Cut("IMG_0046.jpg", "gcp03", 200, -3, 4, 132.0),
    Cut("IMG_0082.jpg", "gcp07", 240, 2, 3, 140.0),
    Cut("IMG_0091.jpg", "gcp09", 160, -2, -3, 138.0),
    Cut("IMG_0031.jpg", "gcp01", 260, 4, 2, 180.0),
)


def usable_cuts(folder: str, cuts: Sequence[Cut]) -> List[Cut]:
    """The cuts whose frame and label are in ``folder``; when none is, one 220 px cut centred on the
    first labelled target (another set of frames of the flight)."""
    labels = read_labels(folder)
    present = set(os.path.basename(p) for p in frame_paths(folder))
    ok = [c for c in cuts if c.image in present and any(c.gcp in t.names for t in labels.get(c.image, []))]
    if ok or not cuts:
        return ok
    for image in sorted(labels):
        if image in present:
            return [Cut(image, labels[image][0].names[0], cuts[0].side, 0, 0, cuts[0].target_px)]
    return []


def cut_template(folder: str, cut: Cut, out_dir: str) -> str:
    """Crop ``cut`` from its frame as a user would (colour, whole pixels) and write it as a PNG."""
    import cv2

    labels = read_labels(folder)[cut.image]
    t = next(t for t in labels if cut.gcp in t.names)
    img = cv2.imdecode(np.fromfile(os.path.join(folder, "images", cut.image), dtype=np.uint8), cv2.IMREAD_COLOR)
    # a label is continuous (pixel centres at +0.5): the crop whose centre is nearest (x + dx, y + dy)
    x0 = int(round(t.x + cut.dx - cut.side / 2.0))
    y0 = int(round(t.y + cut.dy - cut.side / 2.0))
    crop = img[y0:y0 + cut.side, x0:x0 + cut.side]
    if crop.shape[:2] != (cut.side, cut.side):
        raise ValueError(f"{cut.name}: the crop leaves the frame")
    path = os.path.join(out_dir, f"cut_{cut.image[:-4]}_{cut.gcp}_{cut.side}.png")
    if not cv2.imwrite(path, crop):
        raise OSError(f"{path}: cannot write the template")
    return path


@dataclass
class Source:
    name: str
    templates: list  # targets.Template
    scales: str
    image: np.ndarray  # grey template, for the baseline


def sources(folder: str, out_dir: str, cuts: Sequence[Cut] = CUTS[:1], cross: bool = True) -> List[Source]:
    from gcp_detect.gcp_plugin.targets import builtin_template, load_templates

    made = []
    for cut in usable_cuts(folder, cuts):
        templates = load_templates([cut_template(folder, cut, out_dir)])
        made.append(Source(cut.name, templates, cut.scales, templates[0].image))
    if cross:
        t = builtin_template("cross", CROSS_SIZE)
        made.append(Source(f"built-in cross {CROSS_SIZE} px", [t], CROSS_SCALES, t.image))
    return made


@dataclass
class FrameScore:
    image: str
    targets: int
    found: int = 0
    errors: List[float] = field(default_factory=list)  # centre error of each found target, px
    off: int = 0  # labelled targets whose nearest hit lies 5-15 px away
    false: int = 0
    duplicates: int = 0
    unlabelled: int = 0  # listed unlabelled targets hit
    missed: List[Target] = field(default_factory=list)
    false_hits: List[int] = field(default_factory=list)  # indexes into the hits
    seconds: float = 0.0
    hits: int = 0


def score_frame(image: str, pixels: Sequence[Tuple[float, float]], truth: Truth) -> FrameScore:
    targets = truth.labels.get(image, [])
    allpts = np.array([(t.x, t.y) for t in targets] + list(truth.extras.get(image, [])), dtype=np.float64).reshape(-1, 2)
    px = np.asarray(pixels, dtype=np.float64).reshape(-1, 2)
    s = FrameScore(image, len(targets), hits=len(px))
    if not len(allpts):
        s.false, s.false_hits = len(px), list(range(len(px)))
        s.missed = list(targets)
        return s
    d = np.hypot(px[:, None, 0] - allpts[None, :, 0], px[:, None, 1] - allpts[None, :, 1])
    per_target = [0] * len(allpts)
    for i in range(len(px)):
        j = int(d[i].argmin()) if d.shape[1] else -1
        if j < 0 or d[i, j] > NEAR_PX:
            s.false += 1
            s.false_hits.append(i)
        else:
            per_target[j] += 1
    s.duplicates = sum(max(0, n - 1) for n in per_target)
    for j, t in enumerate(targets):
        best = float(d[:, j].min()) if len(px) else math.inf
        if best <= FOUND_PX:
            s.found += 1
            s.errors.append(best)
        else:
            s.missed.append(t)
            if best <= NEAR_PX:
                s.off += 1
    s.unlabelled = sum(1 for j in range(len(targets), len(allpts)) if per_target[j])
    return s


def run_engine(source: Source, paths: Sequence[str], truth: Truth, workers: int = 2, gated: bool = False):
    """(scores per frame, detection records per frame): one ``run_detection`` per frame, timed. With
    ``gated``, only the hits the gate passes count (no reason but ``no_georeference``: what a
    georeferenced run would validate); else every hit, the gate's weak ones too."""
    from gcp_detect.gcp_plugin.pipeline import DetectParams, parse_scales, run_detection

    scores, records = [], {}
    for path in paths:
        params = DetectParams(scales=parse_scales(source.scales), max_workers=workers)
        t = time.perf_counter()
        res = run_detection([path], source.templates, params, hash_inputs=False)
        seconds = time.perf_counter() - t
        # ungeoreferenced: every hit is in review as no_georeference, and every hit is a marker
        hits = [r for r in res.records if r.reason == "no_georeference" and (not gated or r.reasons == ["no_georeference"])]
        name = os.path.basename(path)
        s = score_frame(name, [r.pixel for r in hits], truth)
        s.seconds = seconds
        scores.append(s)
        records[name] = hits
    return scores, records


def run_baseline(source: Source, paths: Sequence[str], truth: Truth):
    if HERE not in sys.path:
        sys.path.insert(0, HERE)
    import baseline

    scores = []
    for path in paths:
        t = time.perf_counter()
        hits = baseline.detect(path, source.image)
        seconds = time.perf_counter() - t
        s = score_frame(os.path.basename(path), [(x, y) for x, y, _, _ in hits], truth)
        s.seconds = seconds
        scores.append(s)
    return scores


@dataclass
class Total:
    targets: int
    found: int
    errors: List[float]
    off: int
    false: int
    duplicates: int
    unlabelled: int
    seconds: float
    frames: int

    @property
    def recall(self) -> float:
        return self.found / self.targets if self.targets else 1.0


def total(scores: Sequence[FrameScore]) -> Total:
    return Total(sum(s.targets for s in scores), sum(s.found for s in scores), [e for s in scores for e in s.errors],
                 sum(s.off for s in scores), sum(s.false for s in scores), sum(s.duplicates for s in scores),
                 sum(s.unlabelled for s in scores), sum(s.seconds for s in scores), len(scores))


def _row(who: str, source: str, frame: str, targets: int, found: int, errors, off, false, dup, unl, sec) -> str:
    err = f"{np.mean(errors):.2f} / {np.max(errors):.2f}" if errors else "-"
    pct = f"{found}/{targets} ({100.0 * found / targets:.0f} %)" if targets else "-"
    return f"| {who} | {source} | {frame} | {pct} | {err} | {off} | {false} | {dup} | {unl} | {sec:.1f} |"


def table(results, per_frame: bool = True) -> str:
    """results: [(who, source name, scores)] -> Markdown."""
    out = ["| pipeline | template | frame | found <= 5 px | centre err mean / max px | off 5-15 px | false | dup "
           "| unlabelled hit | s/frame |",
           "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for who, name, scores in results:
        if per_frame:
            for s in scores:
                out.append(_row(who, name, s.image[:-4], s.targets, s.found, s.errors, s.off, s.false, s.duplicates,
                                s.unlabelled, s.seconds))
        t = total(scores)
        out.append(_row(f"**{who}**", f"**{name}**", "**all**", t.targets, t.found, t.errors, t.off, t.false,
                        t.duplicates, t.unlabelled, t.seconds / max(1, t.frames)))
    return "\n".join(out)


# --- Why a target is missed ------------------------------------------------------------------

def diagnose(source: Source, path: str, target: Target, records, min_threshold: float = 0.75) -> str:
    """Follow one missed target through the stages: coarse candidates (on the tile that holds it, as
    the engine reads it), verification at full resolution, refinement, the gate."""
    from gcp_detect.gcp_plugin import pipeline as pl
    from gcp_detect.gcp_plugin.gate import LOW_CONFIDENCE_MARGIN, MAX_SIGMA_PX, MIN_SYMMETRY
    from gcp_detect.gcp_plugin.io import overview_factor, plan_tiles, raster_info, read_tile
    from gcp_detect.gcp_plugin.match import coarse_candidates
    from gcp_detect.gcp_plugin.refine import refine
    from gcp_detect.gcp_plugin.search_plan import build_plan
    from gcp_detect.gcp_plugin.verify import verify

    params = pl.DetectParams(scales=pl.parse_scales(source.scales), max_workers=1)
    plan = build_plan(source.templates, params.scales, params.rotation)
    chunk, overlap = pl.tiling(params, plan)
    info = raster_info(path)
    factor = overview_factor(info, min(s.level for s in plan.searches))
    tiles = plan_tiles(info.width, info.height, chunk, overlap)
    # the tile that holds the target farthest from its edges (the one whose hit survives the merge)
    tile = max(tiles, key=lambda t: min(target.x - t.col, t.col + t.width - target.x,
                                        target.y - t.row, t.row + t.height - target.y))
    where = f"{', '.join(target.names)} at ({target.x:.0f}, {target.y:.0f})"
    near = [r for r in records if math.hypot(r.pixel[0] - target.x, r.pixel[1] - target.y) <= 3 * NEAR_PX]
    lines = []
    for r in near:
        lines.append(f"hit at {math.hypot(r.pixel[0] - target.x, r.pixel[1] - target.y):.1f} px: score {r.score:.3f}, "
                     f"scale {r.scale:.3f}, angle {r.angle_deg}, sigma {r.sigma_px}, symmetry {r.symmetry}, "
                     f"reasons {r.reasons}")
    grey_c, valid_c = read_tile(path, tile, factor if factor > 1 else 1)
    full = (tile.height, tile.width) if factor > 1 else None
    cands, raw = coarse_candidates(grey_c, valid_c, plan, params.min_threshold, params.k_sigma,
                                   params.max_candidates_per_tile, full_shape=full)
    tx, ty = target.x - tile.col, target.y - tile.row
    ranked = sorted(((math.hypot(c.x - tx, c.y - ty), k, c) for k, c in enumerate(cands)), key=lambda v: v[0])
    if not ranked or ranked[0][0] > 0.5 * plan.largest_footprint:
        lines.append(f"coarse: no candidate near it (tile {tile.index}: {len(cands)} candidates kept, {raw} above "
                     f"min_threshold); per search, the cut-off tau = max(floor, mu + k sigma) of the angle bound, "
                     f"the bound and the best-angle NCC at the target:")
        lines.extend(_coarse_at(grey_c, tile, full, plan, params, target))
        return f"{where}:\n    " + "\n    ".join(lines)
    dist, rank, cand = ranked[0]
    lines.append(f"coarse: candidate {dist:.1f} px away, score {cand.score:.3f}, scale {cand.scale:.3f}, "
                 f"angle {cand.angle}, rank {rank + 1} of {len(cands)} (tile {tile.index})")
    grey, valid = read_tile(path, tile, 1)
    hit = verify(grey, plan, cand, pl.search_margin(cand.footprint), -1.0)
    if hit is None:
        lines.append("verify: window leaves the tile")
    else:
        verdict = "rejected" if hit.score < min_threshold else (
            "low-confidence band" if hit.score < min_threshold + LOW_CONFIDENCE_MARGIN else "accepted")
        lines.append(f"verify: score {hit.score:.3f} ({verdict}) at {math.hypot(hit.x - tx, hit.y - ty):.1f} px, "
                     f"scale {hit.scale:.3f}, angle {hit.angle}")
        refine(grey, plan, hit)
        lines.append(f"refine: centre {math.hypot(hit.x - tx, hit.y - ty):.2f} px from the label "
                     f"(dx {hit.x - tx:+.2f}, dy {hit.y - ty:+.2f}), sigma {hit.sigma_px}, symmetry {hit.symmetry} "
                     f"(gate wants sigma <= {MAX_SIGMA_PX}, symmetry >= {MIN_SYMMETRY})")
    return f"{where}:\n    " + "\n    ".join(lines)


def _coarse_at(grey, tile, full, plan, params, target) -> List[str]:
    """The coarse stage at the target, search by search (uses match's internals: diagnosis only)."""
    from gcp_detect.gcp_plugin import match as m

    h, w = full or grey.shape
    gx, gy = w / grey.shape[1], h / grey.shape[0]
    octaves, out = {1: grey}, []
    for s in plan.searches:
        small, sx, sy = m._level(grey, s.level / gx, octaves)
        sx, sy = sx * gx, sy * gy
        bank = plan.banks[(s.template, s.size)]
        bound, corr, norm = m.bank_response(small, bank)
        tau = m.adaptive_threshold(bound, max(0.0, params.min_threshold - m.COARSE_MARGIN), params.k_sigma)
        ix = int(round((target.x - tile.col) / sx - bank.size / 2.0))
        iy = int(round((target.y - tile.row) / sy - bank.size / 2.0))
        win = bound[max(0, iy - 2):iy + 3, max(0, ix - 2):ix + 3]
        if not win.size:
            continue
        j = np.unravel_index(int(win.argmax()), win.shape)
        by, bx = max(0, iy - 2) + j[0], max(0, ix - 2) + j[1]
        ncc, _ = m.best_angles(corr, norm, bank, np.array([by]), np.array([bx]))
        out.append(f"  scale {s.scale:.3f} ({s.full_size:.0f} px disc): tau {tau:.3f} (bound mean {float(bound.mean()):.3f}, "
                   f"sd {float(bound.std()):.3f}), bound at target {float(bound[by, bx]):.3f}, NCC {float(ncc[0]):.3f}")
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=copr_dir(), help="the copr folder (default $GCP_COPR_DIR or ../shared/data/copr)")
    ap.add_argument("--cuts", choices=("first", "all", "none"), default="all",
                    help="cut templates to run: the README's one, all six, or none (default all)")
    ap.add_argument("--no-cross", action="store_true", help="skip the built-in cross")
    ap.add_argument("--no-baseline", action="store_true", help="score the engine only")
    ap.add_argument("--totals", action="store_true", help="print totals only, not one row per frame")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--gated", action="store_true", help="count only the hits the gate passes (a georeferenced run's validated ones)")
    ap.add_argument("--diagnose", action="store_true", help="explain every missed target and false marker")
    args = ap.parse_args()
    logging.getLogger("gcp_plugin").setLevel(logging.ERROR)  # one "no CRS" warning per frame and template
    if not available(args.data):
        print(f"{args.data}: no copr frames (gcp_list.txt and images/); set GCP_COPR_DIR", file=sys.stderr)
        return 2
    truth = load_truth(args.data)
    paths = frame_paths(args.data)
    cuts = {"first": CUTS[:1], "all": CUTS, "none": ()}[args.cuts]
    results, notes = [], []
    with tempfile.TemporaryDirectory(prefix="gcp-copr-") as tmp:
        srcs = sources(args.data, tmp, cuts, cross=not args.no_cross)
        for k, src in enumerate(srcs):
            scores, records = run_engine(src, paths, truth, args.workers, args.gated)
            results.append(("engine", f"{src.name}, scales {src.scales}", scores))
            t = total(scores)
            print(f"done: engine, {src.name}: {t.found}/{t.targets}, false {t.false}, dup {t.duplicates}", file=sys.stderr)
            if args.diagnose:
                for s, path in zip(scores, paths):
                    for target in s.missed:
                        try:
                            why = diagnose(src, path, target, records[s.image])
                        except Exception as exc:  # the engine's internals change: the table must still print
                            why = f"{', '.join(target.names)}: diagnosis failed ({type(exc).__name__}: {exc})"
                        notes.append(f"[{src.name}] {s.image}: {why}")
                    for i in s.false_hits:
                        r = records[s.image][i]
                        notes.append(f"[{src.name}] {s.image}: false marker at ({r.pixel[0]:.0f}, {r.pixel[1]:.0f}), "
                                     f"score {r.score:.3f}, scale {r.scale:.3f}, sigma {r.sigma_px}, "
                                     f"symmetry {r.symmetry}, reasons {r.reasons}")
            # the guide's pipeline: the README's cut and the built-in cross (it knows its scales only)
            if not args.no_baseline and (k == 0 or src.name.startswith("built-in")):
                scores = run_baseline(src, paths, truth)
                results.append(("baseline", f"{src.name}, scales 1,0.75,0.5", scores))
                print(f"done: baseline, {src.name}", file=sys.stderr)
    print(f"{len(paths)} frames, {sum(len(v) for v in truth.labels.values())} labelled targets, found within "
          f"{FOUND_PX:g} px, false beyond {NEAR_PX:g} px of every true target, {args.workers} workers\n")
    print(table(results, per_frame=not args.totals))
    if notes:
        print("\nDiagnosis:\n")
        print("\n".join(f"- {n}" for n in notes))
    return 0


if __name__ == "__main__":
    sys.exit(main())
