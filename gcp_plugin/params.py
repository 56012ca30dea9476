"""The parameters of a run, one source for their defaults: how to search (:class:`DetectParams`,
with :func:`parse_scales` for its SCALES text) and how detections become control
(:class:`ControlParams`). The CLI and the Processing algorithms read their defaults from here, and
the Processing parameters their bounds (``LIMITS``, what ``check`` holds the values to)."""

import math
from dataclasses import asdict, dataclass
from typing import ClassVar, Dict, Optional, Tuple

from .errors import InputError
from .kernels import SCALE_RATIO

Bounds = Tuple[float, Optional[float]]  # (lowest, highest) a value may be; None: no upper bound


def _n(value: float) -> str:
    return f"{value:g}"


@dataclass
class DetectParams:
    chunk_size: int = 2048
    overlap: Optional[int] = None  # None: what the largest template needs (needed_overlap), at least 64 px
    max_workers: int = 4
    min_threshold: float = 0.75
    k_sigma: float = 1.5
    scales: Tuple[float, ...] = (1.0, 0.75, 0.5)
    target_crs: Optional[str] = None
    max_candidates_per_tile: int = 200
    rotation: bool = True
    coded: Optional[str] = None  # a coded target dictionary (coded.CODED_TYPES) instead of templates
    gcp_pattern: str = "GCP{id}"  # GCP name of a coded marker, unless id_mapping names it
    id_mapping: Optional[Dict[int, str]] = None
    scheduler: Optional[str] = None  # a Dask scheduler address: tiles run on its workers (executor.task_pool)

    # What check() holds each value to, bounds included (overlap also below chunk_size; scales: every
    # scale). The Processing parameters take their minValue/maxValue from here.
    LIMITS: ClassVar[Dict[str, Bounds]] = {
        "chunk_size": (64, 65536),
        "overlap": (0, None),
        "max_workers": (1, None),
        "min_threshold": (0.0, 1.0),
        "k_sigma": (0.0, 10.0),
        "scales": (0.05, 8.0),
        "max_candidates_per_tile": (1, None),
    }

    def check(self) -> None:
        lim = self.LIMITS
        lo, hi = lim["chunk_size"]
        if not lo <= self.chunk_size <= hi:
            raise InputError(f"chunk_size must be between {_n(lo)} and {_n(hi)} px, got {self.chunk_size}")
        lo = lim["overlap"][0]
        if self.overlap is not None and not lo <= self.overlap < self.chunk_size:
            raise InputError(f"overlap must be at least {_n(lo)} and below chunk_size ({self.chunk_size}), got {self.overlap}")
        lo = lim["max_workers"][0]
        if self.max_workers < lo:
            raise InputError(f"max_workers must be at least {_n(lo)}, got {self.max_workers}")
        for name in ("min_threshold", "k_sigma"):
            (lo, hi), value = lim[name], getattr(self, name)
            if not lo <= value <= hi:
                raise InputError(f"{name} must be between {_n(lo)} and {_n(hi)}, got {value}")
        lo, hi = lim["scales"]
        if not self.scales or any(not (lo <= s <= hi) for s in self.scales):
            raise InputError(f"scales must be between {_n(lo)} and {_n(hi)}, got {list(self.scales)}")
        lo = lim["max_candidates_per_tile"][0]
        if self.max_candidates_per_tile < lo:
            raise InputError(f"max_candidates_per_tile must be at least {_n(lo)}")

    def to_dict(self) -> dict:
        d = asdict(self)
        d["scales"] = list(self.scales)
        return d


def parse_scales(text: str) -> Tuple[float, ...]:
    """'1.0,0.75,0.5' -> (1.0, 0.75, 0.5); a range 'MIN:MAX' -> geometric steps from MIN to MAX."""
    text = str(text).strip()
    if ":" in text:
        try:
            lo, hi = (float(v) for v in text.split(":"))
        except ValueError:
            raise InputError(f"scales '{text}' must be a range MIN:MAX, e.g. 0.6:1.6") from None
        if not 0 < lo <= hi:
            raise InputError(f"scales range '{text}' must have 0 < MIN <= MAX")
        n = max(1, int(math.ceil(math.log(hi / lo) / math.log(SCALE_RATIO)))) if hi > lo else 0
        return tuple(round(lo * (hi / lo) ** (i / n), 4) for i in range(n + 1)) if n else (lo,)
    try:
        values = tuple(float(v) for v in text.replace(";", ",").split(",") if v.strip())
    except ValueError:
        raise InputError(f"scales '{text}' must be numbers separated by commas, e.g. 1.0,0.75,0.5") from None
    if not values:
        raise InputError("scales must list at least one scale, e.g. 1.0,0.75,0.5")
    return values


@dataclass
class ControlParams:
    """How detections become control: the survey (a CSV file, or a ready survey) and the association's gates.

    ``gcps`` is the survey CSV, read with ``gcps_crs`` and ``heights``; ``survey`` a
    :class:`survey.Survey` built already (e.g. by :func:`survey.survey_from_points` from a point
    layer), used instead of reading ``gcps`` (give one of the two).
    """

    gcps: Optional[str] = None
    gcps_crs: Optional[str] = None
    heights: Optional[str] = None  # 'ellipsoidal' or 'orthometric', carried into every export
    match_radius_m: float = 1.0
    residual_budget_m: float = 0.05
    survey: Optional[object] = None  # survey.Survey, in its own CRS

    # The association's gates must be above these (associate.associate checks them); the Processing
    # parameters take their minValue from here.
    LIMITS: ClassVar[Dict[str, Bounds]] = {"match_radius_m": (0.0, None), "residual_budget_m": (0.0, None)}

    def to_dict(self) -> dict:
        """The parameters for the audit: a ready survey is recorded by its source, CRS and height kind."""
        d = {k: getattr(self, k) for k in ("gcps", "gcps_crs", "heights", "match_radius_m", "residual_budget_m")}
        if self.survey is not None:
            d.update(gcps=self.survey.path, gcps_crs=self.survey.source_crs, heights=self.survey.height_kind,
                     gcps_source="layer" if self.survey.item == "feature" else "file")
        return d
