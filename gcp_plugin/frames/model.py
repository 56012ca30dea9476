"""The data of a frames run: its parameters, what each frame job gets and gives back, the run's
result, and how a detection's review reasons and chip are filed. Everything else in the package
builds on these; they import nothing of it."""

import os
from dataclasses import asdict, dataclass, field, replace
from typing import Dict, List, Optional, Sequence, Tuple

from ..associate import Association, Match
from ..camera import ALTITUDE_MODES, PoseUncertainty
from ..errors import InputError
from ..naming import NamingHints, NamingParams, gsd_from_camera
from ..naming_block import BLOCK_NAMING, BlockParams
from ..params import DetectParams
from ..records import REASONS, REVIEW, VALIDATED, Detection

FRAME_EXPORTS = ("odm", "metashape", "pix4d")
# Whether frames are placed from their pose: "auto" (a frame without a usable pose goes pose-free),
# "yes" (every frame needs one; the others are skipped) or "no" (every frame is named by geometry).
POSE_MODES = ("auto", "yes", "no")


@dataclass
class FramesParams:
    """Parameters of a frames run. Sizes in metres, angles in degrees."""

    uncertainty: PoseUncertainty = field(default_factory=PoseUncertainty)
    altitude: str = "auto"  # 'auto' (relative if present, else absolute), 'relative' or 'absolute'
    takeoff_z: Optional[float] = None  # take-off height (survey heights) for relative altitudes; default: survey median
    target_size_m: Optional[float] = None  # side of the target; default each template's size_m
    min_threshold: float = 0.75
    k_sigma: float = 1.5
    rotation: bool = True
    max_workers: int = 2
    scheduler: Optional[str] = None
    coded: Optional[str] = None  # a coded dictionary (coded.CODED_TYPES) instead of templates
    gcp_pattern: str = "GCP{id}"
    id_mapping: Optional[Dict[int, str]] = None
    local_crs: Optional[str] = None  # default: the survey's CRS when projected, else its UTM zone
    max_candidates_per_window: int = 200
    progressive: bool = True  # search the best-predicted GCP first, then shrink the other windows
    chip_px: int = 96
    # Frames without poses (module frames.posefree): the mode, the naming hints and, without a GSD hint,
    # the template scales (as for orthophotos: target sides in template pixels).
    poses: str = "auto"
    gsd_m: Optional[float] = None  # rough ground sampling distance, m/px
    flight_height_m: Optional[float] = None  # or the height above ground with the focal length and pixel pitch
    focal_mm: Optional[float] = None
    pixel_um: Optional[float] = None
    scales: Tuple[float, ...] = DetectParams().scales
    # how far a surveyed point may lie from its target, m: a few cm for RTK, 1-3 m for a handheld GNSS average
    survey_tolerance_m: float = 0.0
    # search an oblique frame again squeezed across where the plain search left doubt (frames.squeeze)
    oblique: bool = True

    def check(self) -> None:
        self.uncertainty.check()
        if self.poses not in POSE_MODES:
            raise InputError(f"poses must be one of {', '.join(POSE_MODES)}, got '{self.poses}'")
        if self.gsd_m is not None and not 0 < self.gsd_m < 10:
            raise InputError(f"the GSD hint must be between 0 and 10 m/px, got {self.gsd_m}")
        camera = (self.flight_height_m, self.focal_mm, self.pixel_um)
        if any(v is not None for v in camera):
            if any(v is None for v in camera):
                raise InputError("a GSD from the camera needs the flight height, the focal length and the pixel pitch")
            if self.gsd_m is not None:
                raise InputError("give the GSD hint or the flight height with the camera, not both")
            try:
                gsd_from_camera(*camera)
            except ValueError as exc:
                raise InputError(str(exc)) from None
        if not 0.0 <= self.survey_tolerance_m <= 20.0:
            raise InputError(f"the survey tolerance must be between 0 and 20 m, got {self.survey_tolerance_m}")
        if self.altitude not in ALTITUDE_MODES:
            raise InputError(f"altitude must be one of {', '.join(ALTITUDE_MODES)}, got '{self.altitude}'")
        if self.target_size_m is not None and not 0 < self.target_size_m < 50:
            raise InputError(f"target size must be between 0 and 50 m, got {self.target_size_m}")
        if not 0.0 <= self.min_threshold <= 1.0:
            raise InputError(f"min_threshold must be between 0 and 1, got {self.min_threshold}")
        if self.max_workers < 1:
            raise InputError(f"max_workers must be at least 1, got {self.max_workers}")
        if not 16 <= self.chip_px <= 1024:
            raise InputError(f"chip_px must be between 16 and 1024, got {self.chip_px}")
        if self.max_candidates_per_window < 1:
            raise InputError(f"max_candidates_per_window must be at least 1, got {self.max_candidates_per_window}")
        self.detect_params().check()  # what each window is searched with: k_sigma and the rest, as for orthophotos

    def detect_params(self):
        """The :class:`params.DetectParams` every search window of a frame is searched with."""
        return DetectParams(min_threshold=self.min_threshold, k_sigma=self.k_sigma, rotation=self.rotation,
                            max_candidates_per_tile=self.max_candidates_per_window, coded=self.coded,
                            gcp_pattern=self.gcp_pattern, id_mapping=self.id_mapping, max_workers=1,
                            scales=tuple(self.scales))

    def naming_gsd(self) -> Optional[float]:
        """The GSD hint of pose-free frames (m/px): given, or from flight height and camera; None without one."""
        if self.gsd_m is not None:
            return float(self.gsd_m)
        if self.flight_height_m is not None and self.focal_mm is not None and self.pixel_um is not None:
            return gsd_from_camera(self.flight_height_m, self.focal_mm, self.pixel_um)
        return None

    def naming_hints(self) -> NamingHints:
        return NamingHints(gsd_m=self.naming_gsd())

    def naming_params(self) -> BlockParams:
        """The block naming's parameters: the survey tolerance added to every tolerance of the fits."""
        t = float(self.survey_tolerance_m)
        return BlockParams(naming=replace(BLOCK_NAMING, ground_tol_m=t), frame_naming=replace(NamingParams(), ground_tol_m=t))

    def to_dict(self) -> dict:
        d = asdict(self)
        d["scales"] = list(self.scales)
        d["id_mapping"] = None if self.id_mapping is None else {str(k): v for k, v in sorted(self.id_mapping.items())}
        return d


@dataclass(frozen=True)
class FrameContext:
    """Everything a frame job needs, as plain picklable data (a Dask worker gets a copy)."""

    crs_wkt: str
    names: Tuple[str, ...]
    xyz: Tuple[Tuple[float, float, float], ...]  # GCPs in the local CRS, z filled with ground_z when unknown
    ground_z: float
    templates: tuple
    params: FramesParams
    plan: Optional[object] = None  # match.SearchPlan of the whole-frame search of pose-free frames


@dataclass
class FrameOutcome:
    """What one frame job found (plain data). ``status`` 'ok' or 'skipped' (with ``reason``)."""

    index: int
    path: str
    status: str
    reason: Optional[str] = None
    pose: Optional[dict] = None
    predictions: List[dict] = field(default_factory=list)
    observations: List[Detection] = field(default_factory=list)
    unassigned: List[Detection] = field(default_factory=list)
    chips: Dict[int, bytes] = field(default_factory=dict)  # position in observations + unassigned -> PNG
    fit: Optional[dict] = None
    searched_px: int = 0
    decoded: bool = False
    gsd_m: Optional[float] = None
    yaw_grid_deg: Optional[float] = None
    camera: Optional[object] = None  # camera.Camera in the local CRS
    # Pose-free frames: why the frame has no pose, its detections (all of them, frame order) and its
    # SIFT features for the links between frames; ``fit`` then holds the naming (frames.posefree).
    pose_free: Optional[str] = None
    geotag: Optional[Tuple[float, float]] = None  # pose-free: (E, N) of its GPS tags in the run's CRS, a rough hint
    detections: List[Detection] = field(default_factory=list)
    features: Optional[object] = None  # naming_features.Features (plain arrays: they pickle)
    size: Optional[Tuple[int, int]] = None
    squeezed: bool = False  # pose-free: the squeezed search ran (frames.squeeze)
    plain: Optional[list] = None  # pose-free, no gate-passing hit, not squeezed: the plain search's Candidates

    def report(self) -> dict:
        out = {
            "index": self.index, "path": self.path, "status": self.status, "reason": self.reason,
            "pose": self.pose, "predicted": self.predictions, "fit": self.fit,
            "observations": len(self.observations), "unassigned": len(self.unassigned),
            "searched_px": self.searched_px, "decoded": self.decoded,
            "pose_free": self.pose_free is not None,
        }
        if self.pose_free is not None:
            out["pose_free_reason"] = self.pose_free
            out["squeezed"] = self.squeezed  # the squeezed search ran on it (frames.squeeze)
        return out


@dataclass
class FramesResult:
    """What :func:`run_frames` found. ``observations``: every (GCP, frame) detection tied to a GCP
    (validated and review), sorted by GCP then frame; ``unassigned``: detections no GCP claims."""

    frames: List[dict]
    observations: List[Detection]
    unassigned: List[Detection]
    missing: List[dict]
    survey: object  # survey.Survey as read
    local_survey: object  # survey.Survey in the local CRS
    crs: str
    parameters: dict
    warnings: List[str]
    proj_data_dir: str
    chips: Dict[tuple, bytes] = field(default_factory=dict)  # chip_key(Detection) -> PNG
    orientations: Dict[str, Optional[int]] = field(default_factory=dict)
    naming: Optional[dict] = None  # pose-free frames: links, components and block fits (frames.posefree)

    @property
    def records(self) -> List[Detection]:
        return self.observations + self.unassigned

    @property
    def inputs(self) -> List[dict]:
        return self.frames

    @property
    def exported(self) -> List[Detection]:
        return [d for d in self.observations if d.status == VALIDATED]

    @property
    def review(self) -> List[Detection]:
        return [d for d in self.observations if d.status != VALIDATED] + self.unassigned

    @property
    def target_crs(self) -> str:
        return self.crs

    def chip(self, d: Detection) -> Optional[bytes]:
        """The PNG chip of detection ``d`` (None when it has none)."""
        return self.chips.get(chip_key(d))

    @property
    def association(self):
        """The observations as an :class:`associate.Association` (for the export writers), an
        attribute as ``RunResult.association`` is (built from the observations when read)."""
        points = self.local_survey.by_name()
        matches = [Match(points[d.gcp_name], d, None, None, None, d.marker_id is not None)
                   for d in self.observations]
        seen = {d.gcp_name for d in self.exported}
        return Association(matches=matches, missing=[p for p in self.local_survey.points if p.name not in seen],
                           unmatched=list(self.unassigned), crs=self.local_survey.crs,
                           height_kind=self.local_survey.height_kind)


def chip_key(d: Detection) -> tuple:
    """What a chip is filed under: the frame and the detected pixel (one detection per place and
    frame), so that it follows its detection's data, not one Python object (a copy keeps its chip)."""
    return (d.file, float(d.pixel[0]), float(d.pixel[1]))


def chip_name(d: Detection) -> str:
    """The chip's file name: the frame's file name (extension included, so DJI_0001.JPG and
    DJI_0001.TIF differ), the GCP (or 'unassigned') and the rounded pixel."""
    who = d.gcp_name or "unassigned"
    safe = "".join(ch if ch.isalnum() or ch in "-_." else "_" for ch in f"{os.path.basename(d.file)}_{who}")
    return f"{safe}_{int(round(d.pixel[0]))}_{int(round(d.pixel[1]))}.png"


_ORDER = {code: i for i, code in enumerate(REASONS)}


def set_reasons(d: Detection, codes: Sequence[str]) -> None:
    d.reasons = sorted(dict.fromkeys(codes), key=_ORDER.__getitem__)
    d.reason = d.reasons[0] if d.reasons else None
    d.status = REVIEW if d.reasons else VALIDATED
