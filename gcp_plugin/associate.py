"""From detections to control: tie each detection to at most one surveyed point.

:func:`associate` runs after the gate on the records of a run and the survey (already in the
run's target CRS, see :func:`survey.survey_to_crs`). Per image (``Detection.file``):

1. **Coded targets first.** A detection whose code names a surveyed point is that point,
   whatever the distance: the best of several detections with one code is the match, the
   others are ``duplicate``. A code farther than ``match_radius_m`` from its point is
   ``code_far_from_survey``; a code that names no surveyed point is ``unmatched_detection``.
   A detection is coded when a coded-target detector set ``marker_id`` (the decoded ID) or
   ``gcp_name`` (the ID's GCP name, e.g. "GCP7" from the ID mapping) before association; the
   surveyed point is looked up by ``gcp_name`` first, then by ``marker_id``. A coded
   detection keeps its ``gcp_name`` even when no surveyed point has it.
2. **Plain targets by distance.** An optimal one-to-one assignment
   (``scipy.optimize.linear_sum_assignment``) between the other detections and the surveyed
   points not claimed by a code, inside the gate ``match_radius_m``: it matches as many pairs
   as the gate allows, and among those the smallest total distance.
3. **Review reasons** are added on top of whatever the gate decided (a review record never
   becomes validated; a validated one becomes review when any reason applies):

   - ``duplicate``: an unmatched detection within ``duplicate_radius_m`` of a matched
     detection of the same image (the same target seen twice);
   - ``ambiguous_match``: a matched pair has a rival almost as close (within
     ``ambiguity_ratio`` times its distance): an unmatched detection near its surveyed point
     (that rival gets the reason too) or an unclaimed surveyed point near its detection;
   - ``unmatched_detection``: a detection that matches no surveyed point;
   - ``residual_exceeds_budget``: a match whose residual exceeds ``residual_budget_m``.

``residual_m`` is the horizontal distance between detection and surveyed point in the target
CRS. There is no vertical residual: neither an orthophoto nor a raw frame measures a target's
height (a frame's ground position is taken at the surveyed height), so none is reported.

Surveyed points found in no image are returned in :attr:`Association.missing`.
Run it once on the gate's output: it edits the records in place, as the gate does.
"""

from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence

import numpy as np
from scipy.optimize import linear_sum_assignment

from .control import is_control
from .errors import CrsError, InputError
from .georef import parse_crs
from .params import ControlParams
from .records import REASONS, REVIEW, VALIDATED, Detection
from .survey import Survey, SurveyPoint

DEFAULT_MATCH_RADIUS_M = 1.0
DEFAULT_RESIDUAL_BUDGET_M = 0.05
DEFAULT_AMBIGUITY_RATIO = 1.2  # a rival within 20 % of the best distance makes a match ambiguous
DEFAULT_DUPLICATE_RADIUS_M = 0.25  # two hits closer than this are one target (targets are ~0.3-1 m)


@dataclass
class Match:
    """A detection tied to a surveyed point. ``dx_m``/``dy_m`` = detection minus survey (None without a position)."""

    point: SurveyPoint
    detection: Detection
    residual_m: Optional[float]
    dx_m: Optional[float]
    dy_m: Optional[float]
    by_code: bool

    @property
    def image(self) -> str:
        return self.detection.file

    @property
    def validated(self) -> bool:
        return self.detection.status == VALIDATED


@dataclass
class Association:
    """What :func:`associate` found. ``crs`` is the CRS of the survey points and of every residual."""

    matches: List[Match]
    missing: List[SurveyPoint]  # surveyed points found in no image
    unmatched: List[Detection]  # detections tied to no surveyed point (review)
    crs: str
    height_kind: Optional[str]
    parameters: Dict[str, float] = field(default_factory=dict)

    @property
    def exportable(self) -> List[Match]:
        """The control the exports write: matches whose detection is control (:func:`control.is_control`:
        in a run, where no operator has decided yet, the validated ones)."""
        return [m for m in self.matches if is_control(m.detection.status)]

    def to_dict(self) -> dict:
        """A JSON-ready summary for the audit log (unknown values are None, never 0)."""
        return {
            "crs": self.crs,
            "height_kind": self.height_kind,
            "parameters": dict(self.parameters),
            "matched": len(self.matches),
            "exportable": len(self.exportable),
            "unmatched_detections": len(self.unmatched),
            "missing": [{"name": p.name, "x": p.x, "y": p.y, "z": p.z, "row": p.row} for p in self.missing],
            "matches": [
                {
                    "name": m.point.name, "file": m.image, "pixel": [float(v) for v in m.detection.pixel],
                    "residual_m": m.residual_m, "dx_m": m.dx_m, "dy_m": m.dy_m,
                    "by_code": m.by_code, "status": m.detection.status, "reason": m.detection.reason,
                }
                for m in self.matches
            ],
        }


_ORDER = {code: i for i, code in enumerate(REASONS)}


def add_reason(d: Detection, code: str) -> None:
    """Add review reason ``code`` to ``d`` (kept in REASONS order); ``d`` becomes review, never validated."""
    assert code in REASONS, code
    if code not in d.reasons:
        d.reasons = sorted(d.reasons + [code], key=_ORDER.__getitem__)
    d.reason = d.reasons[0]
    d.status = REVIEW


def _codes(d: Detection) -> List[str]:
    """The names a coded detection may have in the survey (gcp_name first); [] for a plain target.

    A plain target's gcp_name is only ever set by an association, together with a residual, so
    a gcp_name without a residual (and without marker_id) is a coded detector's reading; it is
    copied to marker_id, so a second association still knows the detection is coded.
    """
    if d.marker_id is None and (d.gcp_name is None or d.residual_m is not None):
        return []
    if d.marker_id is None:
        d.marker_id = d.gcp_name  # keep the reading: the association may rename gcp_name
    return [d.gcp_name, d.marker_id] if d.gcp_name is not None else [d.marker_id]


def _check(match_radius_m, residual_budget_m, ambiguity_ratio, duplicate_radius_m) -> None:
    for name, value in (("match_radius_m", match_radius_m), ("residual_budget_m", residual_budget_m)):
        lowest = ControlParams.LIMITS[name][0]
        if not value > lowest:
            raise InputError(f"{name} must be above {lowest:g}, got {value}")
    if not ambiguity_ratio >= 1:
        raise InputError(f"ambiguity_ratio must be at least 1, got {ambiguity_ratio}")
    if not duplicate_radius_m >= 0:
        raise InputError(f"duplicate_radius_m must be at least 0, got {duplicate_radius_m}")


def _check_crs(detections: Sequence[Detection], survey: Survey) -> None:
    wanted = parse_crs(survey.crs, "survey CRS")
    seen = {}
    for d in detections:
        if d.projected is None or d.target_crs is None or d.target_crs in seen:
            continue
        seen[d.target_crs] = parse_crs(d.target_crs, "detection target CRS") == wanted
        if not seen[d.target_crs]:
            raise CrsError(
                f"{d.file}: detections are in {d.target_crs} but the survey is in {survey.crs}; "
                f"move the survey into the target CRS first (survey_to_crs)"
            )


def _match(point: SurveyPoint, d: Detection, by_code: bool) -> Match:
    dx = dy = residual = None
    if d.projected is not None:
        dx, dy = d.projected[0] - point.x, d.projected[1] - point.y
        residual = float(np.hypot(dx, dy))
    d.gcp_name, d.residual_m = point.name, residual
    return Match(point, d, residual, dx, dy, by_code)


def tie(point: SurveyPoint, d: Detection, by_code: bool = False) -> Match:
    """Tie one detection to one surveyed point (sets gcp_name, residual_m): for the operator's
    corrections, which are re-measured outside :func:`associate`."""
    return _match(point, d, by_code)


def _distance(d: Detection, p: SurveyPoint) -> float:
    return float(np.hypot(d.projected[0] - p.x, d.projected[1] - p.y)) if d.projected is not None else np.inf


def _image(dets: List[Detection], points: Sequence[SurveyPoint], by_name: Dict[str, SurveyPoint], radius: float,
           ratio: float, dup_radius: float) -> List[Match]:
    """Associate the detections of one image; returns its matches and sets the review reasons."""
    matches: List[Match] = []
    claimed = set()
    plain: List[Detection] = []
    coded: Dict[str, List[Detection]] = {}
    for d in dets:
        codes = _codes(d)
        if not codes:
            plain.append(d)
            continue
        name = next((c for c in codes if c in by_name), None)
        if name is None:
            d.residual_m = None
            add_reason(d, "unmatched_detection")
        else:
            coded.setdefault(name, []).append(d)
    rivals_seen = set()  # ids of unmatched detections already given ambiguous_match
    for name, group in coded.items():
        point = by_name[name]
        group = sorted(group, key=lambda d: _distance(d, point))
        m = _match(point, group[0], by_code=True)
        matches.append(m)
        claimed.add(point.name)
        if m.residual_m is not None and m.residual_m > radius:
            add_reason(m.detection, "code_far_from_survey")
        for d in group[1:]:
            d.residual_m = None
            add_reason(d, "duplicate")

    placed = [d for d in plain if d.projected is not None]
    for d in plain:
        if d.projected is None:
            d.gcp_name = None
            add_reason(d, "unmatched_detection")
    pool = [p for p in points if p.name not in claimed]
    assigned: Dict[int, int] = {}
    if placed and pool:
        dxy = np.array([d.projected for d in placed])
        pxy = np.array([(p.x, p.y) for p in pool])
        dist = np.hypot(dxy[:, None, 0] - pxy[None, :, 0], dxy[:, None, 1] - pxy[None, :, 1])
        gate = dist <= radius
        if gate.any():
            # Out-of-gate pairs cost more than any set of in-gate ones: the solver first maximises
            # the number of in-gate pairs, then minimises their total distance.
            big = (float(dist[gate].sum()) + radius + 1.0) * (min(dist.shape) + 1)
            rows, cols = linear_sum_assignment(np.where(gate, dist, big))
            assigned = {int(i): int(j) for i, j in zip(rows, cols) if gate[i, j]}
        taken_points = set(assigned.values())
        for i, j in assigned.items():
            m = _match(pool[j], placed[i], by_code=False)
            matches.append(m)
            r = dist[i, j]
            rivals = [k for k in range(len(placed)) if k not in assigned and gate[k, j] and dist[k, j] <= ratio * r]
            rivals = [k for k in rivals if np.hypot(*(dxy[k] - dxy[i])) > dup_radius]
            other_points = [q for q in range(len(pool)) if q not in taken_points and gate[i, q] and dist[i, q] <= ratio * r]
            if rivals or other_points:
                add_reason(placed[i], "ambiguous_match")
                for k in rivals:
                    add_reason(placed[k], "ambiguous_match")
                    rivals_seen.add(id(placed[k]))
    matched_xy = np.array([m.detection.projected for m in matches if m.detection.projected is not None]).reshape(-1, 2)
    for i, d in enumerate(placed):
        if i in assigned:
            continue
        d.gcp_name, d.residual_m = None, None
        if id(d) in rivals_seen:
            continue
        if len(matched_xy) and np.hypot(*(matched_xy - np.asarray(d.projected)).T).min() <= dup_radius:
            add_reason(d, "duplicate")
        else:
            add_reason(d, "unmatched_detection")
    return matches


def associate(
    detections: Sequence[Detection],
    survey: Survey,
    match_radius_m: float = DEFAULT_MATCH_RADIUS_M,
    residual_budget_m: float = DEFAULT_RESIDUAL_BUDGET_M,
    ambiguity_ratio: float = DEFAULT_AMBIGUITY_RATIO,
    duplicate_radius_m: float = DEFAULT_DUPLICATE_RADIUS_M,
) -> Association:
    """Tie ``detections`` (gated, in ``survey.crs``) to the surveyed points; see the module docstring.

    Sets ``gcp_name``, ``residual_m`` and the review reasons of the records in place
    and returns the :class:`Association` (matches in the order of ``detections``, surveyed
    points found nowhere, unmatched detections). Raises :class:`CrsError` when a detection's
    target CRS is not the survey's and :class:`InputError` for a parameter out of range.
    """
    _check(match_radius_m, residual_budget_m, ambiguity_ratio, duplicate_radius_m)
    _check_crs(detections, survey)
    by_name = survey.by_name()
    images: Dict[str, List[Detection]] = {}
    for d in detections:
        images.setdefault(d.file, []).append(d)
    matches: List[Match] = []
    for dets in images.values():
        matches.extend(_image(dets, survey.points, by_name, match_radius_m, ambiguity_ratio, duplicate_radius_m))
    found = {m.point.name for m in matches}
    for m in matches:
        if m.residual_m is not None and m.residual_m > residual_budget_m:
            add_reason(m.detection, "residual_exceeds_budget")
    order = {id(d): i for i, d in enumerate(detections)}
    matches.sort(key=lambda m: order[id(m.detection)])
    matched_ids = {id(m.detection) for m in matches}
    return Association(
        matches=matches,
        missing=[p for p in survey.points if p.name not in found],
        unmatched=[d for d in detections if id(d) not in matched_ids],
        crs=survey.crs,
        height_kind=survey.height_kind,
        parameters={
            "match_radius_m": match_radius_m, "residual_budget_m": residual_budget_m,
            "ambiguity_ratio": ambiguity_ratio, "duplicate_radius_m": duplicate_radius_m,
        },
    )
