"""Checks across frames: a GCP's target must have the same size and orientation on the ground in
all its frames, and an observation nothing else checks goes to review."""

import math
from typing import Dict, List, Optional, Sequence, Tuple

import numpy as np

from ..records import Detection
from .geometry import oblique_slack
from .model import FrameOutcome, set_reasons


def _ground_angle(cam, det: Detection, z: float) -> Optional[float]:
    """Azimuth on the ground (degrees, counter-clockwise from grid east) of the target's detected axis."""
    if det.angle_deg is None:
        return None
    a = math.radians(det.angle_deg)
    px = np.array([det.pixel, (det.pixel[0] + 10 * math.cos(a), det.pixel[1] + 10 * math.sin(a))])
    g = cam.ground(px, z)
    if not np.isfinite(g).all():
        return None
    return math.degrees(math.atan2(g[1, 1] - g[0, 1], g[1, 0] - g[0, 0]))


def cross_frame_check(outcomes: Sequence[FrameOutcome], orders: Dict[str, int], yaw_tol_deg: float,
                      size_tol: float = 0.15) -> None:
    """Mark observations whose target differs in ground orientation or ground size from what the
    GCP's other observations agree on, in place (``inconsistent_across_frames``).

    Per GCP and per quantity, the reference is the observations nothing else casts doubt on
    (no reason from their frame). Their consensus is the largest group that agrees with one of
    them; it counts only when it is a strict majority of them, and every observation that does
    not agree with its centre is then marked. Without a majority (two that disagree, two
    against two...) every reference observation is marked: observations that contradict each
    other cannot all be trusted, and nothing says which one is right (precision beats recall).
    Every mark is decided on the state before the check and applied afterwards, so no mark
    depends on the order of the frames. A GCP with fewer than two reference observations is not
    checked. Two observations agree within the tolerance plus what their oblique views may bias
    each (:func:`oblique_slack`).
    """
    per: Dict[str, list] = {}
    for o in outcomes:
        if o.status != "ok" or o.camera is None:
            continue
        for d in o.observations:
            z = d.surveyed[2] if d.surveyed else None
            angle = _ground_angle(o.camera, d, z) if z is not None else None
            # The engine reports angles modulo the template's symmetry period (kernels.symmetry_order:
            # checkerboard 2 -> [0, 180), cross 4 -> [0, 90)); a target without one (a ring) has no angle.
            order = orders.get(d.template, 0)
            period = 360.0 / order if order > 0 else None
            if angle is not None and period is not None:
                angle = angle % period
            else:
                angle = None
            size = d.scale  # measured / expected side: the frame's height error scales all its targets alike
            slack = oblique_slack(o.camera, [d.surveyed]) if d.surveyed is not None else (0.0, 0.0)
            per.setdefault(d.gcp_name, []).append((d, angle, size, period, slack))
    size_limit = math.log(1.0 + size_tol) + 0.15
    flagged: List[Detection] = []
    for obs in per.values():
        clean = [not o[0].reasons for o in obs]
        bad = [False] * len(obs)
        for period in sorted({o[3] for o in obs if o[1] is not None}):  # one period per template

            def turn(u, v, p=period):
                return abs((u - v + p / 2) % p - p / 2)

            angles = [(n, o[1], o[4][1]) for n, o in enumerate(obs) if o[1] is not None and o[3] == period]
            for n in _disagreeing(angles, clean, turn, yaw_tol_deg):
                bad[n] = True
        sizes = [(n, math.log(o[2]), o[4][0]) for n, o in enumerate(obs) if o[2] is not None and o[2] > 0]
        for n in _disagreeing(sizes, clean, lambda u, v: abs(u - v), size_limit):
            bad[n] = True
        flagged.extend(o[0] for o, b in zip(obs, bad) if b)
    for d in flagged:
        set_reasons(d, list(d.reasons) + ["inconsistent_across_frames"])


def unconfirmed_check(outcomes: Sequence[FrameOutcome]) -> None:
    """Send to review (``unconfirmed_observation``) an observation that nothing checks: the only
    untroubled observation of its GCP in the whole run, in a frame where it is the only untroubled
    observation. A frame with two or more GCPs checks each against the others (the frame's fit),
    and a GCP seen in two or more frames is checked across them (:func:`cross_frame_check`); a lone
    one could be a look-alike target where the real one was missed. (OpenDroneMap wants a GCP in
    three images anyway.) Decided on the state before any mark, like the cross-frame check."""
    clean = [(o, d) for o in outcomes if o.status == "ok" for d in o.observations if not d.reasons]
    per_gcp: Dict[str, int] = {}
    per_frame: Dict[int, int] = {}
    for o, d in clean:
        per_gcp[d.gcp_name] = per_gcp.get(d.gcp_name, 0) + 1
        per_frame[o.index] = per_frame.get(o.index, 0) + 1
    lone = [d for o, d in clean if per_gcp[d.gcp_name] == 1 and per_frame[o.index] == 1]
    for d in lone:
        set_reasons(d, list(d.reasons) + ["unconfirmed_observation"])


def _disagreeing(values: Sequence[Tuple[int, float, float]], clean: Sequence[bool], dist, tol: float) -> List[int]:
    """Indices of ``values`` ([(index, value, slack)]) that do not agree with the consensus of the
    clean ones (see :func:`cross_frame_check`); two agree when ``dist`` of their values is at most
    ``tol`` plus their slacks. Empty (``[]``) when fewer than two are clean. Of two groups of the same
    size, the tighter one is the consensus (then the lower index: deterministic)."""
    ref = [v for v in values if clean[v[0]]]
    if len(ref) < 2:
        return []

    def excess(a, b):
        return dist(a[1], b[1]) - (tol + a[2] + b[2])

    best = None
    for c in ref:
        near = [(m[0], excess(m, c)) for m in ref if excess(m, c) <= 0]
        key = (-len(near), sum(e for _, e in near), c[0])
        if best is None or key < best[0]:
            best = (key, c, {m for m, _ in near})
    _, centre, members = best
    if 2 * len(members) <= len(ref):  # no strict majority: the clean ones contradict each other
        return [v[0] for v in ref]
    return [v[0] for v in values if excess(v, centre) > 0]  # the clean members are those that agree
