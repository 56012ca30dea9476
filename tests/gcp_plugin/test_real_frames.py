"""Real drone frames (OpenDroneMap's ``odm_data_copr``, hand-labelled): the issue's acceptance bar.

Run as a user would: every frame through ``run_detection`` as an ungeoreferenced JPEG (every hit a
marker in review as ``no_georeference``), default detection settings except SCALES, once with a
template cut from a frame around a labelled target with the sand around it (220 x 220 px on gcp05
in IMG_0064, read from a PNG by the engine's template reader) and once with the built-in ``cross``.
With either, at least 95 % of the labelled targets must be found within 5 px of their hand label,
and no marker may lie farther than 15 px from every true target (labelled, or listed as seen by eye
in the data's README).

The frames are CC BY-SA and never copied into the repository: they are read from
``$GCP_COPR_DIR`` (default ``../shared/data/copr`` beside the repository root) and the module is
skipped when they are not there. Loading, cutting and scoring are those of
``benchmarks/real_frames.py``, so the test and the benchmark's table always measure the same thing.
"""

import importlib.util
import math
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_spec = importlib.util.spec_from_file_location("real_frames_benchmark", os.path.join(ROOT, "benchmarks", "real_frames.py"))
bench = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench)

pytestmark = pytest.mark.skipif(not bench.available(), reason=f"no copr frames in {bench.copr_dir()} (set GCP_COPR_DIR)")

MIN_RECALL = 0.95
WORKERS = 2  # a shared CI machine: the tile threads, not a detection setting


@pytest.fixture(scope="module", params=["cut", "cross"])
def run(request, tmp_path_factory):
    """(source, per-frame scores) of one detection pass over every frame, shared by the asserts."""
    folder = bench.copr_dir()
    truth = bench.load_truth(folder)
    cuts = bench.CUTS[:1] if request.param == "cut" else ()
    source = bench.sources(folder, str(tmp_path_factory.mktemp("copr-template")), cuts, cross=request.param == "cross")
    assert len(source) == 1, f"no {request.param} template could be made from {folder}"
    scores, records = bench.run_engine(source[0], bench.frame_paths(folder), truth, WORKERS)
    gated = [bench.score_frame(name, [r.pixel for r in hits if r.reasons == ["no_georeference"]], truth)
             for name, hits in records.items()]
    return source[0], scores, gated


def _summary(scores) -> str:
    rows = []
    for s in scores:
        missed = ", ".join(f"{'/'.join(t.names)} ({t.x:.0f}, {t.y:.0f})" for t in s.missed)
        rows.append(f"{s.image}: found {s.found}/{s.targets}, false {s.false}, dup {s.duplicates}"
                    + (f", missed {missed}" if missed else ""))
    return "\n".join(rows)


def test_finds_the_labelled_targets(run):
    source, scores, _ = run
    t = bench.total(scores)
    assert t.targets > 0
    found, needed = t.found, math.ceil(MIN_RECALL * t.targets)
    assert found >= needed, (
        f"{source.name} (scales {source.scales}): {found} of {t.targets} labelled targets found within "
        f"{bench.FOUND_PX:g} px ({100.0 * t.recall:.0f} %, at least {100 * MIN_RECALL:.0f} % wanted)\n{_summary(scores)}"
    )


def test_no_false_marker(run):
    source, scores, _ = run
    false = bench.total(scores).false
    assert false == 0, (f"{source.name}: {false} markers farther than {bench.NEAR_PX:g} px from every true "
                          f"target\n{_summary(scores)}")


def test_one_marker_per_target(run):
    source, scores, _ = run
    duplicates = bench.total(scores).duplicates
    assert duplicates == 0, f"{source.name}: {duplicates} second markers on one target\n{_summary(scores)}"


MIN_GATED_RECALL = 0.9


def test_the_gate_passes_the_worn_targets(run):
    """Precision first must not send the real targets to review: their crosses carry a numeral in one
    quadrant and uneven tape (plain symmetry 0.77-0.996), and the gate must still pass 90 % of them."""
    source, _, gated = run
    t = bench.total(gated)
    needed = math.ceil(MIN_GATED_RECALL * t.targets)
    assert t.found >= needed, (f"{source.name}: the gate passes {t.found} of {t.targets} labelled targets (at least "
                               f"{needed} wanted)\n{_summary(gated)}")
    assert t.false == 0
