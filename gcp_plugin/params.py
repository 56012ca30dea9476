"""The parameters of a run, one source for their defaults: how to search (:class:`DetectParams`,
with :func:`parse_scales` for its SCALES text) and how detections become control
(:class:`ControlParams`). The CLI and the Processing algorithms read their defaults from here."""

import math
from dataclasses import asdict, dataclass
from typing import Dict, Optional, Tuple

from .errors import InputError
from .kernels import SCALE_RATIO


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

    def check(self) -> None:
        if not 64 <= self.chunk_size <= 65536:
            raise InputError(f"chunk_size must be between 64 and 65536 px, got {self.chunk_size}")
        if self.overlap is not None and not 0 <= self.overlap < self.chunk_size:
            raise InputError(f"overlap must be at least 0 and below chunk_size ({self.chunk_size}), got {self.overlap}")
        if self.max_workers < 1:
            raise InputError(f"max_workers must be at least 1, got {self.max_workers}")
        if not 0.0 <= self.min_threshold <= 1.0:
            raise InputError(f"min_threshold must be between 0 and 1, got {self.min_threshold}")
        if not 0.0 <= self.k_sigma <= 10.0:
            raise InputError(f"k_sigma must be between 0 and 10, got {self.k_sigma}")
        if not self.scales or any(not (0.05 <= s <= 8.0) for s in self.scales):
            raise InputError(f"scales must be between 0.05 and 8, got {list(self.scales)}")
        if self.max_candidates_per_tile < 1:
            raise InputError("max_candidates_per_tile must be at least 1")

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

    def to_dict(self) -> dict:
        """The parameters for the audit: a ready survey is recorded by its source, CRS and height kind."""
        d = {k: getattr(self, k) for k in ("gcps", "gcps_crs", "heights", "match_radius_m", "residual_budget_m")}
        if self.survey is not None:
            d.update(gcps=self.survey.path, gcps_crs=self.survey.source_crs, heights=self.survey.height_kind,
                     gcps_source="layer" if self.survey.item == "feature" else "file")
        return d
