"""Naming without poses on real frames: which GCP is each target, from the survey's geometry alone.

Reads the seven frames of the OpenDroneMap sample ``odm_data_copr`` (CC BY-SA 4.0, never copied
into this repository) from ``$GCP_COPR_DIR``, by default ``../shared/data/copr`` (see its
README.md). The survey is the labels' own coordinates (``gcp_list.txt``: one point per GCP name);
the frames carry no GPS, so nothing but the point pattern and the frames' overlap names a target.

Detections (``--detections``):

- ``labels``: the labelled pixel positions themselves (one per distinct target: gcp00 and gcp04
  label one target in IMG_0031), which tests the naming alone;
- ``seen``: those plus the targets the labels leave out (seen by eye, data README), as a detector
  that finds every target would give them;
- ``engine``: the engine's hits (``run_detection``, built-in ``cross`` target 150 px, SCALES
  0.6:1.7, as ``real_frames.py`` runs it).

Scoring, per labelled target: *right* when the detection within 5 px of its label is named with
one of the label's names, *wrong* when it is named otherwise, *review* with the reason when it is
not named, *missed* when no detection is within 5 px. A named detection farther than 15 px from
every labelled target is listed too (a named unlabelled target, or a wrong name on a false hit).
``--survey mosaic`` replaces the survey by one that agrees with the imagery by construction (each
labelled target where the first pass's links put it, 4 mm/px, components 1 km apart): a check of the
links, the merge and the naming on real frames, apart from the survey's own errors.

``--few N`` names N random frames that see 3-5 targets, a false detection in half of them
(:func:`synthetic_naming.few_targets_frame`), as the engine names them and without the camera check
of homographies or the leave-one-out's tolerance floor. ``--random N`` instead names N random
synthetic frames (no images): 5-24 survey points over
30-150 m, nadir similarities (6-30 mm/px) and, every third, a pinhole camera tilted 15-50 deg from
nadir, 0.5-6 px noise, 0-3 false detections, half of the frames cut down to 3-6 detections; it counts
right and wrong names against the truth. Run:

    .venv/bin/python benchmarks/naming.py [--detections labels|seen|engine] [--survey labels|mosaic]
        [--gsd M] [--ground-tol M] [--random N] [--few N]
"""

import argparse
import itertools
import math
import os
import sys
import time
from dataclasses import replace
from typing import Dict, List, Tuple

import cv2
import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "build", "pkgroot"))
if HERE not in sys.path:
    sys.path.insert(0, HERE)

import real_frames  # noqa: E402  (the copr loaders and the engine run, shared with that benchmark)
from gcp_detect.gcp_plugin.naming import NamingHints  # noqa: E402
from gcp_detect.gcp_plugin.naming_block import BlockFrame, BlockParams, name_block  # noqa: E402

FOUND_PX = real_frames.FOUND_PX
NEAR_PX = real_frames.NEAR_PX
FEATURE_REDUCTION = 4  # frames decoded at 1/4 (JPEG DCT scaling) for the features


def read_survey(folder: str) -> Tuple[List[str], List[Tuple[float, float]]]:
    pts: Dict[str, Tuple[float, float]] = {}
    with open(os.path.join(folder, "gcp_list.txt"), encoding="utf-8") as fh:
        for ln in fh.read().splitlines()[1:]:
            parts = ln.split()
            if len(parts) >= 7:
                pts.setdefault(parts[6], (float(parts[0]), float(parts[1])))
    names = sorted(pts)
    return names, [pts[n] for n in names]


def grey(path: str) -> np.ndarray:
    flag = {2: cv2.IMREAD_REDUCED_GRAYSCALE_2, 4: cv2.IMREAD_REDUCED_GRAYSCALE_4, 8: cv2.IMREAD_REDUCED_GRAYSCALE_8}
    img = cv2.imdecode(np.fromfile(path, dtype=np.uint8), flag[FEATURE_REDUCTION])
    if img is None:
        raise OSError(f"{path}: cannot decode")
    return img


def detections(mode: str, folder: str, paths, truth) -> Dict[str, List[Tuple[float, float]]]:
    out = {}
    if mode == "engine":
        source = real_frames.sources(folder, "", (), cross=True)[0]
        _, records = real_frames.run_engine(source, paths, truth, 2)
        for path in paths:
            name = os.path.basename(path)
            out[name] = sorted((r.pixel for r in records[name]), key=lambda p: (p[1], p[0]))
        return out
    for path in paths:
        name = os.path.basename(path)
        pts = [(t.x, t.y) for t in truth.labels.get(name, [])]
        if mode == "seen":
            pts += truth.extras.get(name, [])
        out[name] = pts
    return out


def score(result, dets, truth) -> List[dict]:
    rows = []
    for name in sorted(dets):
        fr = result.frames[name]
        pix = np.array(dets[name], float).reshape(-1, 2)
        row = {"frame": name, "how": result.how[name], "right": 0, "wrong": 0, "review": [], "missed": 0, "extra": [], "wrong_names": []}
        claimed = set()
        for t in truth.labels.get(name, []):
            d = np.hypot(pix[:, 0] - t.x, pix[:, 1] - t.y) if len(pix) else np.zeros(0)
            if not len(d) or d.min() > FOUND_PX:
                row["missed"] += 1
                continue
            i = int(d.argmin())
            claimed.add(i)
            o = fr.observations[i]
            label = "/".join(t.names)
            if o.name is None:
                cands = f" {'/'.join(o.candidates)}" if o.candidates else ""
                row["review"].append(f"{label}: {o.reason}{cands}")
            elif o.name in t.names:
                row["right"] += 1
            else:
                row["wrong"] += 1
                row["wrong_names"].append(f"{label} named {o.name}")
        for i, o in enumerate(fr.observations):
            if i in claimed or o.name is None:
                continue
            near = min((math.hypot(t.x - o.pixel[0], t.y - o.pixel[1]) for t in truth.labels.get(name, [])), default=1e9)
            if near > NEAR_PX:
                row["extra"].append(f"({o.pixel[0]:.0f}, {o.pixel[1]:.0f}) named {o.name}")
        rows.append(row)
    return rows


def truth_fit(result, truth, names, ground) -> List[str]:
    """How well the labels' own names fit each component's mosaic: RMS of the least-squares similarity
    and homography of the labelled targets (with the survey's coordinates) in the root's px and in m.
    A target with two names (gcp00/gcp04) takes the name that fits better."""
    by_name = dict(zip(names, ground))
    lines = []
    for comp in result.components:
        root = next((r for r in result.blocks if r in comp), None)
        if root is None:
            continue
        pts = []
        for k in comp:
            h = np.array(result.to_root[k])
            for t in truth.labels.get(k, []):
                q = h @ [t.x, t.y, 1.0]
                pts.append((t.names, q[:2] / q[2]))
        best = None
        for pick in itertools.product(*[p[0] for p in pts]):
            if len(set(pick)) < len(pick):
                continue
            g = np.array([[by_name[n][0], -by_name[n][1]] for n in pick])
            z = np.array([p[1] for p in pts])
            sim = _similarity_rms(g, z)
            if best is None or sim[0] < best[1][0]:
                best = (pick, sim)
        if best is None:
            continue
        pick, (rms, scale) = best
        g = np.array([[by_name[n][0], -by_name[n][1]] for n in pick])
        z = np.array([p[1] for p in pts])
        hom = "-"
        if len(pick) >= 5:
            hh, _ = cv2.findHomography(g - g.mean(axis=0), z, 0)
            q = (g - g.mean(axis=0)) @ hh[:2, :2].T + hh[:2, 2]
            q = q / ((g - g.mean(axis=0)) @ hh[2, :2] + hh[2, 2])[:, None]
            r = float(np.sqrt(np.mean(((q - z) ** 2).sum(axis=1))))
            hom = f"{r:.0f} px ({r / scale:.2f} m)"
        lines.append(f"labels' names in {', '.join(k[4:8] for k in comp)} ({len(pick)} targets: {', '.join(pick)}): similarity RMS "
                     f"{rms:.0f} px ({rms / scale:.2f} m at {1000 / scale:.1f} mm/px), homography RMS {hom}")
    return lines


def survey_check(truth, names, ground) -> List[str]:
    """The survey against the image, frame by frame (no mosaic, no naming): for every two labelled
    targets of one frame, the ground metres per px their survey distance and their px distance give.
    Within a frame of a near-nadir view these agree up to foreshortening (a few %); a survey good to
    a few cm gives the same GSD from every pair of one frame."""
    by_name = dict(zip(names, ground))
    lines = []
    for frame in sorted(truth.labels):
        pts = [(t.names[-1], (t.x, t.y)) for t in truth.labels[frame]]
        for (na, pa), (nb, pb) in itertools.combinations(pts, 2):
            dm = math.hypot(by_name[na][0] - by_name[nb][0], by_name[na][1] - by_name[nb][1])
            dp = math.hypot(pa[0] - pb[0], pa[1] - pb[1])
            lines.append(f"{frame}: {na}-{nb} {dm:.2f} m over {dp:.0f} px: {1000 * dm / dp:.2f} mm/px")
    return lines


def _similarity_rms(g: np.ndarray, z: np.ndarray) -> Tuple[float, float]:
    gc = (g[:, 0] - g[:, 0].mean()) + 1j * (g[:, 1] - g[:, 1].mean())
    zc = (z[:, 0] - z[:, 0].mean()) + 1j * (z[:, 1] - z[:, 1].mean())
    a = np.vdot(gc, zc) / np.vdot(gc, gc).real
    return float(np.sqrt(np.mean(np.abs(a * gc - zc) ** 2))), float(abs(a))


def mosaic_survey(result, truth) -> Tuple[List[str], List[Tuple[float, float]]]:
    """A survey that agrees with the imagery: each labelled target's position in its component's mosaic
    (the links of a first pass), at 4 mm/px, north up, components 1 km apart. Names as labelled (a target
    with two names takes the first). Checks the links, the merge and the naming on real frames."""
    pts: Dict[str, List[Tuple[float, float]]] = {}
    for c, comp in enumerate(result.components):
        seen = []
        for k in comp:
            h = np.array(result.to_root.get(k, np.eye(3).tolist()))
            for t in truth.labels.get(k, []):
                q = h @ [t.x, t.y, 1.0]
                seen.append((t.names, (1000.0 * c + 0.004 * q[0] / q[2], -0.004 * q[1] / q[2])))
        for names, xy in sorted(seen, key=lambda s: len(s[0])):  # one-name targets first: two names take a free one
            name = next((n for n in names if n not in pts or np.hypot(*np.subtract(pts[n][0], xy)) < 1.0), names[0])
            pts.setdefault(name, []).append(xy)
    names = sorted(pts)
    return names, [tuple(np.mean(pts[n], axis=0)) for n in names]


def random_frames(count: int, seed0: int = 0) -> Tuple[int, int, int, int]:
    """(frames, true detections, named right, named wrong) over ``count`` random synthetic frames."""
    from gcp_detect.gcp_plugin import synthetic_frames as sf
    from gcp_detect.gcp_plugin.naming import name_points

    size, e0, n0 = (4000, 3000), 500000.0, 5000000.0
    frames = dets_true = right = wrong = 0
    for seed in range(seed0, seed0 + count):
        rng = np.random.default_rng(seed)
        n = int(rng.integers(5, 25))
        ext = (float(rng.uniform(30, 150)), float(rng.uniform(30, 150)))
        srng = np.random.default_rng(seed + 10000)
        names = [f"P{k:02d}" for k in range(n)]
        xy = [(e0 + float(srng.uniform(0, ext[0])), n0 + float(srng.uniform(0, ext[1]))) for _ in range(n)]
        ce, cn = e0 + float(rng.uniform(0, ext[0])), n0 + float(rng.uniform(0, ext[1]))
        if seed % 3 == 2:
            height, pitch, yaw = float(rng.uniform(35, 80)), float(rng.uniform(-75, -40)), float(rng.uniform(0, 360))
            pose = sf.TruePose(ce, cn, height, yaw, pitch, 0.0, 3000.0, size[0], size[1])
            pix = [tuple(map(float, uv)) for uv in sf.project(pose, yaw, np.array([[x, y, 0.0] for x, y in xy]))]
        else:
            a = np.exp(-1j * math.radians(float(rng.uniform(0, 360)))) / float(rng.uniform(0.006, 0.03))
            pix = [((a * ((x - ce) - 1j * (y - cn))).real + size[0] / 2, (a * ((x - ce) - 1j * (y - cn))).imag + size[1] / 2)
                   for x, y in xy]
        noise = float(rng.uniform(0.5, 6))
        inside = [k for k, (u, v) in enumerate(pix) if 40 < u < size[0] - 40 and 40 < v < size[1] - 40]
        dets = [(pix[k][0] + rng.normal(0, noise), pix[k][1] + rng.normal(0, noise)) for k in inside]
        truth = [names[k] for k in inside]
        for _ in range(int(rng.integers(0, 4))):
            dets.append((float(rng.uniform(50, size[0] - 50)), float(rng.uniform(50, size[1] - 50))))
            truth.append(None)
        if len(dets) > 3 and rng.random() < 0.5:
            keep = sorted(rng.choice(len(dets), size=int(rng.integers(3, min(6, len(dets)) + 1)), replace=False))
            dets, truth = [dets[k] for k in keep], [truth[k] for k in keep]
        if len(dets) < 3:
            continue
        res = name_points(dets, names, xy, size)
        frames += 1
        dets_true += sum(t is not None for t in truth)
        for o, t in zip(res.observations, truth):
            if o.name is not None:
                right, wrong = right + (o.name == t), wrong + (o.name != t)
    return frames, dets_true, right, wrong


def few_frames(count: int) -> List[str]:
    """Frames that see few targets (:func:`synthetic_naming.few_targets_frame`, seeds 0 to ``count``),
    named as the engine names them, without the camera check of homographies
    (``max_camera_residual`` off) and without the leave-one-out's tolerance floor (``loo_tol_share``
    0): right and wrong names, true targets called ``frame_fit_outlier``, frames with a wrong name."""
    from gcp_detect.gcp_plugin.naming import OUTLIER, NamingParams, name_points
    from gcp_detect.gcp_plugin.synthetic_naming import few_targets_frame

    variants = [("as the engine names", NamingParams()),
                ("without the camera check", NamingParams(max_camera_residual=math.inf)),
                ("without the loo floor", NamingParams(loo_tol_share=0.0)),
                ("without either", NamingParams(max_camera_residual=math.inf, loo_tol_share=0.0))]
    tally = {v: [0, 0, 0, 0, 0] for v, _ in variants}  # frames, right, wrong, outliers, frames with a wrong name
    for seed in range(count):
        f = few_targets_frame(seed)
        if f is None:
            continue
        for label, params in variants:
            res = name_points(f.pixels, f.names, f.ground, f.size, hints=NamingHints(gsd_m=f.gsd_m), params=params)
            pairs = [(o.name, t) for o, t in zip(res.observations, f.truth) if o.name]
            wrong = sum(a != b for a, b in pairs)
            row = tally[label]
            row[0] += 1
            row[1] += len(pairs) - wrong
            row[2] += wrong
            row[3] += sum(o.reason == OUTLIER and t is not None for o, t in zip(res.observations, f.truth))
            row[4] += wrong > 0
    lines = ["| naming | frames | named right | wrong | true targets called outliers | frames with a wrong name |",
             "| --- | --- | --- | --- | --- | --- |"]
    lines += [f"| {label} | {r[0]} | {r[1]} | {r[2]} | {r[3]} | {r[4]} |" for label, r in tally.items()]
    return lines


def pipeline(args) -> int:
    """The wired path: ``run_frames`` with poses off on the copr frames (built-in cross, the survey of
    the labels as a CSV), scored per labelled target: named right validated, named right as a
    suggestion in review (a weak detection), wrong (validated / suggested), unnamed by reason."""
    import tempfile

    from gcp_detect.gcp_plugin.frames import FramesParams, run_frames
    from gcp_detect.gcp_plugin.params import parse_scales
    from gcp_detect.gcp_plugin.survey import read_survey as read_survey_file
    from gcp_detect.gcp_plugin.targets import builtin_template

    folder = real_frames.copr_dir()
    truth = real_frames.load_truth(folder)
    names, ground = read_survey(folder)
    if args.survey == "mosaic":  # the labels' targets where the links put them (see mosaic_survey), in the zone
        paths = real_frames.frame_paths(folder)
        frames = []
        for path in paths:
            img = grey(path)
            frames.append(BlockFrame(os.path.basename(path), [(t.x, t.y) for t in truth.labels.get(os.path.basename(path), [])],
                                     (img.shape[1] * FEATURE_REDUCTION, img.shape[0] * FEATURE_REDUCTION), img))
        names, ground = mosaic_survey(name_block(frames, names, ground, NamingHints(), BlockParams()), truth)
        ground = [(x + 235000.0, y + 3811000.0) for x, y in ground]
    with tempfile.TemporaryDirectory() as tmp:
        csv = os.path.join(tmp, "gcps.csv")
        with open(csv, "w", encoding="utf-8") as fh:
            fh.write("name,easting,northing\n")
            for n, (x, y) in zip(names, ground):
                fh.write(f"{n},{x},{y}\n")
        survey = read_survey_file(csv, "EPSG:32611")
        params = FramesParams(poses="no", scales=parse_scales(real_frames.CROSS_SCALES), max_workers=2,
                              survey_tolerance_m=args.ground_tol or 0.0, gsd_m=args.gsd)
        t = time.perf_counter()
        res = run_frames(real_frames.frame_paths(folder), [builtin_template("cross", real_frames.CROSS_SIZE)], survey, params)
        seconds = time.perf_counter() - t
    counts = {"labelled": 0, "validated right": 0, "suggested right": 0, "validated wrong": 0, "suggested wrong": 0}
    unnamed: Dict[str, int] = {}
    for frame in sorted(truth.labels):
        recs = [r for r in res.records if os.path.basename(r.file) == frame]
        for lab in truth.labels[frame]:
            counts["labelled"] += 1
            near = sorted(recs, key=lambda r: math.hypot(r.pixel[0] - lab.x, r.pixel[1] - lab.y))
            r = near[0] if near and math.hypot(near[0].pixel[0] - lab.x, near[0].pixel[1] - lab.y) <= FOUND_PX else None
            if r is None:
                unnamed["missed"] = unnamed.get("missed", 0) + 1
            elif r.gcp_name is None or r.reason in ("ambiguous_match", "not_enough_geometry", "frame_not_connected"):
                unnamed[r.reason or "?"] = unnamed.get(r.reason or "?", 0) + 1
            else:
                kind = "validated" if r.status == "validated" else "suggested"
                counts[f"{kind} {'right' if r.gcp_name in lab.names else 'wrong'}"] += 1
    print(f"pipeline (run_frames, poses off, survey tolerance {params.survey_tolerance_m} m): " +
          ", ".join(f"{k} {v}" for k, v in counts.items()) + "; unnamed: " +
          ", ".join(f"{k} {v}" for k, v in sorted(unnamed.items())) +
          f"; {seconds:.1f} s for {len(res.frames)} frames ({len(res.frames) / seconds:.2f} frames/s)")
    return 0


def _px(v) -> str:
    return "-" if v is None else f"{v:.1f} px"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--detections", choices=("labels", "seen", "engine"), default="labels")
    ap.add_argument("--gsd", type=float, default=None, help="a rough GSD hint, m/px")
    ap.add_argument("--survey", choices=("labels", "mosaic"), default="labels",
                    help="mosaic: a survey that agrees with the imagery by construction (a check of links and naming)")
    ap.add_argument("--ground-tol", type=float, default=None, help="survey error allowed, m (BlockParams default otherwise)")
    ap.add_argument("--random", type=int, default=0, help="name this many random synthetic frames instead")
    ap.add_argument("--pipeline", action="store_true", help="the wired path: run_frames without poses, scored")
    ap.add_argument("--few", type=int, default=0,
                    help="name this many random frames that see few targets, with and without the camera check")
    args = ap.parse_args(argv)
    if args.few:
        t = time.perf_counter()
        print("\n".join(few_frames(args.few)))
        print(f"{time.perf_counter() - t:.1f} s")
        return 0
    if args.pipeline:
        return pipeline(args)
    if args.random:
        t = time.perf_counter()
        frames, n, right, wrong = random_frames(args.random)
        print(f"{frames} random frames, {n} true detections: {right} named right ({100 * right / max(n, 1):.0f} %), "
              f"{wrong} wrong; {time.perf_counter() - t:.1f} s")
        return 0
    folder = real_frames.copr_dir()
    if not real_frames.available(folder):
        print(f"no copr frames in {folder} (set GCP_COPR_DIR)")
        return 2
    truth = real_frames.load_truth(folder)
    paths = real_frames.frame_paths(folder)
    names, ground = read_survey(folder)
    t0 = time.perf_counter()
    dets = detections(args.detections, folder, paths, truth)
    t_det = time.perf_counter() - t0
    frames = []
    t1 = time.perf_counter()
    for path in paths:
        img = grey(path)
        w, h = img.shape[1] * FEATURE_REDUCTION, img.shape[0] * FEATURE_REDUCTION
        frames.append(BlockFrame(os.path.basename(path), dets[os.path.basename(path)], (w, h), img))
    hints = NamingHints(gsd_m=args.gsd) if args.gsd else NamingHints()
    bp = BlockParams()
    if args.ground_tol is not None:
        tol = args.ground_tol
        bp = replace(bp, naming=replace(bp.naming, ground_tol_m=tol), frame_naming=replace(bp.frame_naming, ground_tol_m=tol))
    result = name_block(frames, names, ground, hints, bp)
    if args.survey == "mosaic":
        names, ground = mosaic_survey(result, truth)
        result = name_block(frames, names, ground, hints, bp)
    t_name = time.perf_counter() - t1
    rows = score(result, dets, truth)
    print(f"detections: {args.detections}; survey {len(names)} points; links: "
          + ", ".join(f"{ln.a[4:8]}-{ln.b[4:8]} ({ln.inliers})" for ln in result.links))
    for root, b in sorted(result.blocks.items()):
        print(f"block {root}: fit {b.fit}, explains {b.explained}, rms {_px(b.rms_px)}, similarity rms {_px(b.similarity_rms_px)}, "
              f"rival {b.rival_explained} (similarity rms {_px(b.rival_rms_px)}), {b.reason or 'named'}")
    if args.survey == "labels":
        for line in truth_fit(result, truth, names, ground) + survey_check(truth, names, ground):
            print(line)
    print("| frame | connected | labelled | right | wrong | review (reason) | missed | other named |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    tot = {"labelled": 0, "right": 0, "wrong": 0, "review": 0, "missed": 0}
    for r in rows:
        n = len(truth.labels.get(r["frame"], []))
        tot["labelled"] += n
        for k in ("right", "wrong", "missed"):
            tot[k] += r[k]
        tot["review"] += len(r["review"])
        wrong = f"{r['wrong']}" + (" (" + "; ".join(r["wrong_names"]) + ")" if r["wrong_names"] else "")
        review = f"{len(r['review'])}" + (" (" + "; ".join(r["review"]) + ")" if r["review"] else "")
        print(f"| {r['frame']} | {r['how']} | {n} | {r['right']} | {wrong} | {review} | {r['missed']} | {'; '.join(r['extra'])} |")
    share = tot["right"] / tot["labelled"] if tot["labelled"] else 0.0
    print(f"| all | | {tot['labelled']} | {tot['right']} ({100 * share:.0f} %) | {tot['wrong']} | {tot['review']} | {tot['missed']} | |")
    print(f"detections {t_det:.1f} s, naming (features, links, fits) {t_name:.1f} s for {len(paths)} frames")
    return 0


if __name__ == "__main__":
    sys.exit(main())
