"""The search plan: every (template, scale) to search, at which decimation and kernel size, with its bank.

Built once per run from the templates and parameters (:func:`build_plan`), shared by the
orthophoto tiles and the frame windows.
"""

import math
from dataclasses import dataclass, field
from typing import Dict, List, Optional, Sequence, Tuple

from .errors import TemplateError
from .kernels import MIN_KERNEL, SCALE_RATIO, Bank, coarse_kernel, finer_scales, make_bank, scale_step, symmetry_order
from .targets import Template
from .worn_fit import worn_symmetric


@dataclass(frozen=True)
class Search:
    """One (template, scale) to search: at decimation ``level`` with a kernel of ``size`` px."""

    template: int
    scale: float  # nominal scale of the template
    full_size: float  # disc diameter at full resolution, px
    level: float
    size: int


@dataclass
class SearchPlan:
    """Everything that depends only on the templates and parameters, built once per run."""

    templates: List[Template]
    orders: List[int]
    rotation: bool
    searches: List[Search]
    banks: Dict[Tuple[int, int], Bank] = field(default_factory=dict)
    factors: List[float] = field(default_factory=list)  # expected size / template image size, per template
    # per template: point-symmetric but for a mark in one place (worn_fit.worn_symmetric), searched as asymmetric
    worn: List[bool] = field(default_factory=list)

    @property
    def largest_footprint(self) -> float:
        return max(s.full_size for s in self.searches)

    def footprint_range(self, template: int) -> Tuple[float, float]:
        """The footprints (px) a hit of ``template`` may have: from the smallest searched, less what
        the verification's scale scan reaches below it (half a SCALE_RATIO step), to the largest
        searched, plus what the scan and the growth of a self-similar match reach above it (two
        steps: the default SCALES end at the template's size, and targets a third larger are found)."""
        sizes = [s.full_size for s in self.searches if s.template == template]
        return min(sizes) / math.sqrt(SCALE_RATIO), max(sizes) * SCALE_RATIO ** 2

    def point_symmetric(self, template: int) -> bool:
        """Whether hits of ``template`` are centred by their symmetry (a template with a mark, such as a cut
        of a real target carrying its number, is searched over every angle but centred by its cross)."""
        return self.orders[template] in (0, 2, 4) or (template < len(self.worn) and self.worn[template])


def build_plan(templates: Sequence[Template], scales: Sequence[float], rotation: bool = True,
               factors: Optional[Sequence[float]] = None) -> SearchPlan:
    """The searches for every template and scale. ``factors`` (default 1) multiply the scales of
    each template: a metric target's expected size in pixels over its image size."""
    orders = [symmetry_order(t.image) for t in templates]
    worn = [order == 1 and worn_symmetric(t.image) for t, order in zip(templates, orders)]
    kernels = [coarse_kernel(t.image) for t in templates]
    factors = list(factors) if factors is not None else [1.0] * len(templates)
    searches = []
    banks: Dict[Tuple[int, int], Bank] = {}
    for ti, t in enumerate(templates):
        base = float(min(t.image.shape))
        for s in finer_scales([float(v) * factors[ti] for v in scales], scale_step(t.image, kernels[ti])):
            full = base * s
            if full < MIN_KERNEL:
                continue
            level = max(1.0, full / kernels[ti])
            size = max(MIN_KERNEL, int(round(full / level)))
            searches.append(Search(ti, s, full, level, size))
            if (ti, size) not in banks:
                banks[(ti, size)] = make_bank(t.image, size, orders[ti], rotation)
    if not searches:
        raise TemplateError("no usable template at the requested scales (every scaled template is below 8 px)")
    return SearchPlan(list(templates), orders, rotation, searches, banks, factors, worn)
