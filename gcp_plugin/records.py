"""The record every detection carries through the pipeline, and the shared status/reason codes.

A field that a stage has not measured stays ``None`` (null in JSON, empty in CSV), never 0.
"""

from dataclasses import asdict, dataclass, field
from typing import List, Optional, Tuple

VALIDATED = "validated"
REVIEW = "review"

# One list of reason codes, shared by every stage. Order is the order they are checked in.
REASONS = {
    "no_georeference": "the raster has no CRS or no geotransform; position is in pixels only",
    "nodata": "the target footprint touches nodata or masked pixels",
    "out_of_crs_area": "the marker lies outside the target CRS's area of use",
    "outside_aoi": "the marker lies outside the area of interest",
    "low_confidence": "the match is too weak, too uncertain or too asymmetric to trust",
    "ambiguous": "another target type matches the same place almost as well",
    # Association with the survey (gcp_plugin.associate), checked after the gate above.
    "duplicate": "another detection of the same target in the same image is the better match",
    "unmatched_detection": "no surveyed point lies within match_radius_m (or its code names no surveyed point; in a "
                           "frame without pose: the frame's fit puts no surveyed point on it)",
    "code_far_from_survey": "the coded target's ID names a surveyed point farther than match_radius_m away",
    "ambiguous_match": "another detection or surveyed point is almost as close, or (frames without poses) another fit "
                       "of the survey explains the frame almost as well: the identity is uncertain",
    "residual_exceeds_budget": "the horizontal residual to the surveyed point exceeds residual_budget_m",
    # Raw frames (gcp_plugin.frames): association of detections with GCPs predicted from the camera pose.
    "frame_fit_outlier": "the observation disagrees with the frame's other observations (robust fit of predicted "
                         "vs detected positions), or no consistent fit of the frame claims it",
    "inconsistent_across_frames": "the GCP's target looks different here than in its other frames (size or "
                                  "orientation on the ground)",
    "unassigned_detection": "a target found in a frame that matches no predicted GCP",
    "unconfirmed_observation": "the only observation of its GCP in any frame, and alone in its frame: no other "
                               "frame and no other GCP checks it",
    # Frames without poses (gcp_plugin.frames.posefree): named by the survey's own geometry (gcp_plugin.naming).
    "not_enough_geometry": "too few targets (or collinear ones) in the frame and the frames it overlaps, or a fit that "
                           "chance explains as well, to name it by geometry",
    "frame_not_connected": "a frame without pose with fewer than three targets that overlaps no other frame: nothing "
                           "names them",
}


@dataclass
class Detection:
    """One hit of one target in one raster, enriched by each stage that knows more about it."""

    file: str
    pixel: Tuple[float, float]
    score: Optional[float]  # None only for a marker an operator added without one
    scale: float
    template: str
    angle_deg: Optional[float] = None
    sigma_px: Optional[float] = None
    symmetry: Optional[float] = None
    # NCC of the band-passed pattern at the refined pose: how well the target's own edges are there
    edge_score: Optional[float] = None
    # NCC over the target's corners beyond the searched disc: the pattern reaches the target's outline
    extent_score: Optional[float] = None
    # NCC just outside the target's outline with the template carried on: high for the inner part of a
    # larger look-alike of the same pattern
    continuation_score: Optional[float] = None
    # The centre was fitted with a straight shadow edge across the target (shadow_fit.shadowed_centre)
    shadow_edge: bool = False
    # The centre was fitted robustly, leaving out this share of the disc: a worn target, its symmetry
    # broken in one place by a mark, tape or a corner's shade (worn_fit.worn_centre); None: not so fitted
    worn_share: Optional[float] = None
    # Frames without poses: found on the frame squeezed across by this factor, an oblique view's
    # foreshortened target (frames.squeeze); None: on the frame as it is
    squeeze: Optional[float] = None
    # Side of the matched target in the image, px (None for coded markers and markers an operator added)
    footprint_px: Optional[float] = None
    ambiguous: bool = False
    valid_fraction: Optional[float] = None
    flood: bool = False  # the tile held more look-alikes than were verified (a warning, never a reason)
    projected: Optional[Tuple[float, float]] = None
    geographic: Optional[Tuple[float, float]] = None
    source_crs: Optional[str] = None
    target_crs: Optional[str] = None
    # The ID a coded-target detector read (matched against survey point names); None for plain targets.
    marker_id: Optional[str] = None
    gcp_name: Optional[str] = None
    surveyed: Optional[Tuple[float, float, Optional[float]]] = None  # the tied survey point, target CRS
    residual_m: Optional[float] = None  # horizontal: no detection measures a height, so there is no dz
    status: str = REVIEW
    reason: Optional[str] = None
    reasons: List[str] = field(default_factory=list)
    # Raw frames: where the camera pose put the GCP (pixels, the stored grid), before any fit; frames
    # without pose: where the frame's fit of the survey puts it.
    predicted: Optional[Tuple[float, float]] = None
    # Frames without pose: the GCP names a doubtful detection could have (review); () otherwise.
    candidates: Tuple[str, ...] = ()

    def sort_key(self):
        return (self.file, self.pixel[1], self.pixel[0], self.template)

    def to_dict(self) -> dict:
        d = asdict(self)
        for key in ("pixel", "projected", "geographic", "surveyed", "predicted"):
            if d[key] is not None:
                d[key] = [None if v is None else float(v) for v in d[key]]
        if self.candidates:
            d["candidates"] = list(self.candidates)
        else:
            del d["candidates"]  # only frames without pose have candidates: other records read as before
        return d
