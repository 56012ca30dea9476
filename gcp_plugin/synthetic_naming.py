"""Random frames for naming by geometry, no images: a survey, a camera, the pixels of the targets it
sees, a few of them detected, sometimes a false hit. The case where a flexible fit goes wrong: a
frame that sees few of the survey's points, tilted up to 30 deg, with a detection of nothing."""

import math
from dataclasses import dataclass
from typing import List, Optional, Tuple

import numpy as np

from . import synthetic_frames as sf

SIZE = (1200, 900)


@dataclass
class NamingFrame:
    names: List[str]
    ground: List[Tuple[float, float]]  # (E, N) of each surveyed point, m
    gsd_m: float  # nominal, the hint
    tilt_deg: float
    pixels: List[Tuple[float, float]]  # detections
    truth: List[Optional[str]]  # the GCP of each detection, None for a false one
    size: Tuple[int, int] = SIZE


def few_targets_frame(seed: int) -> Optional[NamingFrame]:
    """A survey of 5-12 points at least 4 m apart over 40 x 30 m; a camera 20 m up at 17.6-26.4 mm/px,
    any heading, tilted 0-3 deg (half the frames) or 0-30 deg; of the targets it sees (30 px inside
    the frame), 3-5 detected with 0.5-2 px of noise; a false detection anywhere in half the frames.
    None when the frame sees fewer than 3 targets."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(5, 13))
    pts: List[Tuple[float, float]] = []
    while len(pts) < n:
        q = (float(rng.uniform(0, 40)), float(rng.uniform(0, 30)))
        if all(math.hypot(q[0] - a, q[1] - b) > 4.0 for a, b in pts):
            pts.append(q)
    names = [f"G{k:02d}" for k in range(n)]
    gsd = 0.022 * float(rng.uniform(0.8, 1.2))
    tilt = float(rng.uniform(0, 30)) if rng.random() < 0.5 else float(rng.uniform(0, 3))
    ce, cn, yaw = float(rng.uniform(5, 35)), float(rng.uniform(5, 25)), float(rng.uniform(0, 360))
    pose = sf.TruePose(ce, cn, 20.0, yaw, -90.0 + tilt, 0.0, 20.0 / gsd, SIZE[0], SIZE[1])
    pix = [tuple(map(float, uv)) for uv in sf.project(pose, yaw, np.array([[x, y, 0.0] for x, y in pts]))]
    inside = [k for k, (u, v) in enumerate(pix) if 30 < u < SIZE[0] - 30 and 30 < v < SIZE[1] - 30]
    if len(inside) < 3:
        return None
    k = int(rng.integers(3, min(5, len(inside)) + 1))
    sub = sorted(rng.choice(inside, k, replace=False))
    noise = float(rng.uniform(0.5, 2.0))
    dets = [(pix[i][0] + rng.normal(0, noise), pix[i][1] + rng.normal(0, noise)) for i in sub]
    truth: List[Optional[str]] = [names[i] for i in sub]
    for _ in range(int(rng.integers(0, 2))):
        dets.append((float(rng.uniform(30, SIZE[0] - 30)), float(rng.uniform(30, SIZE[1] - 30))))
        truth.append(None)
    return NamingFrame(names, pts, gsd, tilt, dets, truth)
