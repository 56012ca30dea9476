"""pipeline: detection end to end on synthetic rasters with known ground truth."""

import dataclasses

import numpy as np
import pytest
import rasterio
from gcp_detect.gcp_plugin import synthetic
from gcp_detect.gcp_plugin.errors import Cancelled, CrsError, InputError, TemplateError
from gcp_detect.gcp_plugin.export import write_csv
from gcp_detect.gcp_plugin.io import plan_tiles
from gcp_detect.gcp_plugin.pipeline import (
    DetectParams,
    check_project_id,
    needed_overlap,
    output_paths,
    parse_scales,
    run_detection,
)
from gcp_detect.gcp_plugin.records import REVIEW, VALIDATED
from gcp_detect.gcp_plugin.synthetic import Shape
from pyproj import Transformer

# --- accuracy -------------------------------------------------------------------------------

def test_checkerboards_are_found_and_distractors_rejected(ortho, ortho_run, match_truth):
    validated = ortho_run.exported
    m = match_truth(validated, ortho.truth)
    recall = len(m.pairs) / len(ortho.targets)
    precision = len(m.pairs) / len(validated)
    assert recall >= 0.95, f"missed targets {m.missed}"
    assert precision == 1.0, f"validated hits on no target: {[r.pixel for r in m.unmatched]}"
    assert m.rmse <= 0.5
    for shape in ortho.distractors:
        near = [r for r in validated if np.hypot(r.pixel[0] - shape.x, r.pixel[1] - shape.y) < shape.radius]
        assert not near, f"{shape.kind} distractor at {shape.x:.1f},{shape.y:.1f} validated"
    assert ortho_run.inputs[0]["status"] == "ok" and ortho_run.inputs[0]["tiles"] == 16


def test_smaller_targets_are_found_at_a_smaller_scale(scenes, templates, make_params, match_truth, sizes):
    size = sizes.target * 0.75
    targets, distractors = synthetic.layout(1024, 1024, 10, 6, size, seed=2)
    scene = scenes(1024, 1024, targets, distractors, seed=2)
    result = run_detection([scene.path], templates, make_params(scales=(1.0, 0.75, 0.5)))
    m = match_truth(result.exported, scene.truth)
    assert len(m.pairs) >= 0.95 * len(targets) and not m.unmatched
    assert m.rmse <= 0.5
    assert all(r.scale < 1.0 for r in result.records)


def test_targets_on_tile_seams_are_reported_once(scenes, templates, make_params, match_truth, sizes):
    width = height = 1280
    tiles = plan_tiles(width, height, sizes.chunk, sizes.overlap)
    edges = sorted(({t.col for t in tiles} | {t.col + t.width for t in tiles}) - {0, width})
    assert len(edges) >= 4  # e.g. 384, 512, 768, 896: the two sides of two overlap bands
    pairs = list(zip(edges[::2], edges[1::2]))
    assert all(b - a == sizes.overlap for a, b in pairs)  # each pair bounds one overlap band
    bands = [(a + b) / 2 for a, b in pairs]
    lines = sorted(edges + bands)  # every seam and the middle of every overlap band
    assert min(np.diff(lines)) >= 1.4 * sizes.target
    targets = [Shape("checker", x + 0.3, y + 0.6, sizes.target, 1.0) for x in lines for y in (200.0, *lines[:3])]
    scene = scenes(width, height, targets, seed=5)
    result = run_detection([scene.path], templates, make_params())
    m = match_truth(result.records, scene.truth)
    assert not m.missed and not m.unmatched, f"{len(m.unmatched)} duplicates, missed {m.missed}"
    assert len(result.records) == len(targets)
    assert {r.status for r in result.records} == {VALIDATED}
    assert m.rmse <= 0.5


def test_overlap_smaller_than_the_footprint_is_refused(ortho, templates, make_params, sizes):
    with pytest.raises(InputError) as err:
        run_detection([ortho.path], templates, make_params(overlap=sizes.target - 4))
    message = str(err.value)
    need = needed_overlap(sizes.target)
    assert need > sizes.target
    assert f"overlap {sizes.target - 4} px" in message and f"footprint with its search margin ({need} px" in message
    with pytest.raises(InputError, match=f"at least {needed_overlap(sizes.target * 1.5)}$"):
        run_detection([ortho.path], templates, make_params(overlap=sizes.target + 12, scales=(1.0, 1.5)))
    run_detection([ortho.path], templates, make_params(overlap=need))  # exactly enough is accepted


def test_no_usable_template_at_the_scales_is_refused(ortho, templates, make_params):
    with pytest.raises(TemplateError, match="no usable template"):
        run_detection([ortho.path], templates, make_params(scales=(0.05,)))


# --- georeference ---------------------------------------------------------------------------

def test_raster_without_georeference_reports_pixels_for_review(scenes, small_layout, templates, make_params, match_truth):
    scene = scenes(1024, 1024, small_layout, crs=None, seed=1)
    result = run_detection([scene.path], templates, make_params())
    m = match_truth(result.records, scene.truth)
    assert len(m.pairs) == len(small_layout) and not m.unmatched
    assert {(r.status, r.reason) for r in result.records} == {(REVIEW, "no_georeference")}
    assert all(r.projected is None and r.geographic is None and r.target_crs is None for r in result.records)
    assert result.target_crs is None and not result.exported
    assert any(scene.path in w and "no_georeference" in w for w in result.warnings)
    assert result.inputs[0]["georeferenced"] is False


def test_geographic_raster_is_exported_in_its_utm_zone(geographic_scene, templates, make_params, match_truth, sizes):
    result = run_detection([geographic_scene.path], templates, make_params())
    assert result.target_crs == "EPSG:32633"
    m = match_truth(result.exported, geographic_scene.truth)
    assert len(m.pairs) == len(geographic_scene.targets) and not m.unmatched
    to_utm = Transformer.from_crs(4326, 32633, always_xy=True)
    with rasterio.open(geographic_scene.path) as src:
        affine = src.transform
    for r, k, _ in m.pairs:
        assert (r.source_crs, r.target_crs) == ("EPSG:4326", "EPSG:32633")
        expected = to_utm.transform(*(affine * r.pixel))
        assert r.projected == pytest.approx(expected, abs=1e-6)
        truth = to_utm.transform(*(affine * tuple(geographic_scene.truth[k])))
        assert np.hypot(*np.subtract(r.projected, truth)) <= 0.5 * sizes.pixel_m * 1.5
    # 2 cm pixels: neighbouring markers are as far apart in metres as in pixels x 0.02
    (a, ka, _), (b, kb, _) = m.pairs[:2]
    px = np.hypot(*np.subtract(geographic_scene.truth[ka], geographic_scene.truth[kb]))
    assert np.hypot(*np.subtract(a.projected, b.projected)) == pytest.approx(px * sizes.pixel_m, rel=0.01)


@pytest.mark.parametrize("target,label", [("EPSG:3035", "EPSG:3035"), ("32633", "EPSG:32633")])
def test_explicit_target_crs_is_accepted(geographic_scene, templates, make_params, target, label):
    result = run_detection([geographic_scene.path], templates, make_params(target_crs=target))
    assert result.target_crs == label
    assert {r.target_crs for r in result.records} == {label}
    assert len(result.exported) == len(geographic_scene.targets)
    to_target = Transformer.from_crs("EPSG:4326", label, always_xy=True)
    r = result.records[0]
    assert r.projected == pytest.approx(to_target.transform(*r.geographic), abs=1e-3)


@pytest.mark.parametrize("target,problem", [("EPSG:4326", "geographic"), ("EPSG:999999", "not a known")])
def test_unsuitable_target_crs_is_refused(geographic_scene, templates, make_params, target, problem):
    with pytest.raises(CrsError, match=problem):
        run_detection([geographic_scene.path], templates, make_params(target_crs=target))


def test_one_run_has_one_target_crs(geographic_scene, scenes, small_layout, templates, make_params):
    projected = scenes(1024, 1024, small_layout, seed=1)
    result = run_detection([geographic_scene.path, projected.path], templates, make_params())
    assert {r.target_crs for r in result.records} == {"EPSG:32633"}
    assert {r.source_crs for r in result.records} == {"EPSG:4326", "EPSG:32633"}


# --- data quality ---------------------------------------------------------------------------

@pytest.mark.parametrize("box", ["inside", "touching"])
@pytest.mark.parametrize("bands,dtype", [(3, "uint8"), (1, "uint16"), (1, "float32")], ids=["rgba", "uint16", "float32"])
def test_target_on_nodata_goes_to_review(nodata_scene, templates, make_params, match_truth, bands, dtype, box):
    scene = nodata_scene(bands, dtype, box)
    result = run_detection([scene.path], templates, make_params())
    m = match_truth(result.records, scene.truth)
    assert not m.missed and m.rmse <= 0.5
    # The box's own corners may correlate a little; such hits touch nodata and must not pass.
    assert all((r.status, r.reason) == (REVIEW, "nodata") for r in m.unmatched)
    for r, k, _ in m.pairs:
        if k == 0:  # the target the nodata box cuts
            assert (r.status, r.reason) == (REVIEW, "nodata")
            assert r.valid_fraction < 1.0
        else:
            assert (r.status, r.reason) == (VALIDATED, None)
            assert r.valid_fraction == 1.0


def test_a_crowded_tile_is_a_warning_and_its_verified_targets_stand(ortho, templates, make_params):
    full = run_detection([ortho.path], templates, make_params())
    result = run_detection([ortho.path], templates, make_params(max_candidates_per_tile=1))
    flooded = [r for r in result.records if r.flood]
    assert flooded and not any(r.flood for r in full.records)
    # what was verified in a crowded tile is judged on its own: the same hits, the same status
    by_pixel = {tuple(round(v, 3) for v in r.pixel): r for r in full.records}
    for r in flooded:
        twin = by_pixel[tuple(round(v, 3) for v in r.pixel)]
        assert (r.status, r.reasons) == (twin.status, twin.reasons)
    assert any(r.status == VALIDATED for r in flooded)
    assert all("candidate_flood" not in r.reasons for r in result.records)
    tiles = plan_tiles(1536, 1536, 512, 128)
    named = [t for t in tiles if any(f"tile {t.index} at col {t.col}, row {t.row}" in w for w in result.warnings)]
    assert named and all("max_candidates_per_tile" in w for w in result.warnings)
    for r in flooded:  # each flagged hit lies in a tile a warning names
        assert any(t.col <= r.pixel[0] < t.col + t.width and t.row <= r.pixel[1] < t.row + t.height for t in named)


def test_low_contrast_settings_crowd_every_tile_but_validate_nothing_false(scenes, small_layout, templates, make_params):
    scene = scenes(1024, 1024, small_layout, seed=1)
    result = run_detection([scene.path], templates, make_params(min_threshold=0.0, k_sigma=0.0, max_candidates_per_tile=5))
    assert result.warnings and all("max_candidates_per_tile" in w for w in result.warnings)
    assert any(r.flood for r in result.records)
    truth = np.array([(s.x, s.y) for s in scene.targets])
    for r in result.exported:
        assert np.hypot(truth[:, 0] - r.pixel[0], truth[:, 1] - r.pixel[1]).min() < 1.0


# --- determinism, parameters, inputs ---------------------------------------------------------

def test_results_are_byte_identical_across_workers_and_runs(ortho, templates, make_params, tmp_path):
    outputs = []
    for i, workers in enumerate((1, 4, 4, 1)):
        result = run_detection([ortho.path], templates, make_params(max_workers=workers))
        path = tmp_path / f"run{i}.csv"
        write_csv(result.records, str(path))
        outputs.append(path.read_bytes())
    assert outputs[0].count(b"\n") > 20
    assert all(o == outputs[0] for o in outputs)


def test_a_missing_file_is_reported_and_the_others_processed(ortho, ortho_run, templates, make_params, tmp_path):
    missing = str(tmp_path / "missing.tif")
    result = run_detection([missing, ortho.path], templates, make_params())
    assert [i["status"] for i in result.inputs] == ["failed", "ok"]
    assert missing in result.inputs[0]["error"] and "not found" in result.inputs[0]["error"]
    assert len(result.records) == len(ortho_run.records)


def test_progress_reaches_every_tile_and_cancel_stops(ortho, templates, make_params):
    calls = []
    run_detection([ortho.path], templates, make_params(), progress=lambda d, t, label: calls.append((d, t, label)))
    assert [c[0] for c in calls] == list(range(1, 17)) and {c[1] for c in calls} == {16}
    assert {c[2] for c in calls} == {"ortho.tif"}
    with pytest.raises(Cancelled):
        run_detection([ortho.path], templates, make_params(), cancelled=lambda: True)


@pytest.mark.parametrize("change,problem", [
    (dict(chunk_size=32), "chunk_size"),
    (dict(overlap=512), "overlap"),
    (dict(overlap=-1), "overlap"),
    (dict(max_workers=0), "max_workers"),
    (dict(min_threshold=1.5), "min_threshold"),
    (dict(k_sigma=-1.0), "k_sigma"),
    (dict(scales=()), "scales"),
    (dict(scales=(1.0, 20.0)), "scales"),
    (dict(max_candidates_per_tile=0), "max_candidates_per_tile"),
])
def test_bad_parameters_are_refused(make_params, change, problem):
    params = dataclasses.replace(make_params(), **change)
    with pytest.raises(InputError, match=problem):
        params.check()


def test_default_parameters_are_valid():
    DetectParams().check()


def test_parse_scales():
    assert parse_scales("1.0, 0.75;0.5") == (1.0, 0.75, 0.5)
    for bad in ("1,x", "", " , "):
        with pytest.raises(InputError, match="scales"):
            parse_scales(bad)


def test_no_input_is_refused(templates, make_params):
    with pytest.raises(InputError, match="no input"):
        run_detection([], templates, make_params())


def test_project_id_names_the_outputs(tmp_path):
    paths = output_paths(str(tmp_path), "site-7.a_b")
    assert paths["audit"].endswith("site-7.a_b_gcp_audit.json")
    assert paths["csv"].endswith("site-7.a_b_gcp_export.csv")
    for bad in ("", "../x", "a b", "-x", "x/y"):
        with pytest.raises(InputError, match="project id"):
            check_project_id(bad)


def test_automatic_overlap_grows_with_the_template(scenes, make_params, match_truth, tmp_path):
    from gcp_detect.gcp_plugin.targets import builtin_template

    targets = [Shape("cross_square", 350.5 + 650 * i, 400.2 + 200 * (i % 2), 300, 37.0 * i) for i in range(3)]
    scene = scenes(2100, 1000, targets, crs=None, blur_sigma=1.0, seed=9)
    big = builtin_template("cross_square", 300)
    result = run_detection([scene.path], [big], make_params(overlap=None, chunk_size=512, scales=(1.0,)))
    (report,) = result.inputs
    assert report["overlap"] >= needed_overlap(300) > 256 and report["chunk_size"] >= 2 * report["overlap"]
    m = match_truth(result.records, scene.truth)
    assert not m.missed and not m.unmatched and m.errors.max() < 0.1
    with pytest.raises(InputError, match="set overlap to at least"):
        run_detection([scene.path], [big], make_params(overlap=256, chunk_size=1024, scales=(1.0,)))


def test_large_rotated_foreshortened_targets_in_a_jpeg_frame(scenes, make_params, match_truth):
    from gcp_detect.gcp_plugin.targets import builtin_template

    rng = np.random.default_rng(5)
    targets = [Shape("cross_square", 260.0 + 460 * i + rng.uniform(0, 1), 300.0 + 500 * (i % 2) + rng.uniform(0, 1),
                     float(rng.uniform(100, 220)), float(rng.uniform(0, 360)), aspect=float(rng.uniform(0.9, 1.0)))
               for i in range(5)]
    distractors = [Shape(k, 260.0 + 460 * i, 800.0 - 500 * (i % 2), 140.0, 20.0 * i)
                   for i, k in enumerate(("white_square", "l_corner", "stripes", "disc", "edge"))]
    scene = scenes(2400, 1100, targets, distractors, crs=None, blur_sigma=1.2, noise_sigma=3.0,
                   shadows=((900.0, 0.0, 70.0),), jpeg_quality=80, seed=12)
    result = run_detection([scene.path], [builtin_template("cross_square", 150)],
                           make_params(overlap=None, chunk_size=1024, scales=parse_scales("0.6:1.6")))
    m = match_truth(result.records, scene.truth)
    assert not m.missed and not m.unmatched
    assert m.errors.max() < 0.25
    assert {r.reason for r in result.records} == {"no_georeference"}
    assert all(r.angle_deg is not None and 0 <= r.angle_deg < 90 for r in result.records)


def test_coarse_search_reads_the_overview_and_finds_what_the_full_read_finds(scenes, templates, make_params,
                                                                             match_truth, sizes, tmp_path):
    import shutil

    import rasterio
    from rasterio.enums import Resampling

    targets, distractors = synthetic.layout(2048, 2048, 14, 10, sizes.target * 1.2, seed=21, max_angle_deg=180)
    scene = scenes(2048, 2048, targets, distractors, seed=21)
    with_ovr = str(tmp_path / "with_overviews.tif")
    shutil.copy(scene.path, with_ovr)
    with rasterio.open(with_ovr, "r+") as dst:
        dst.build_overviews([2, 4], Resampling.average)
    params = dict(scales=parse_scales("0.8:1.6"), chunk_size=512, overlap=None)
    plain = run_detection([scene.path], templates, make_params(**params))
    fast = run_detection([with_ovr], templates, make_params(**params))
    # the finest search level is 0.8 x 44 px / 10 px = 3.5: the factor-2 overview is the one used
    assert (plain.inputs[0]["overview_factor"], fast.inputs[0]["overview_factor"]) == (1, 2)
    m_plain, m_fast = match_truth(plain.exported, scene.truth), match_truth(fast.exported, scene.truth)
    assert not m_fast.missed and not m_fast.unmatched and len(fast.review) == len(plain.review) == 0
    assert len(m_plain.pairs) == len(m_fast.pairs) == len(targets)
    # verification and refinement see the same full-resolution pixels: the same centres
    a = sorted(r.pixel for r in plain.exported)
    b = sorted(r.pixel for r in fast.exported)
    np.testing.assert_allclose(np.array(a), np.array(b), atol=1e-3)
    assert m_fast.errors.max() < 0.1


def test_a_look_alike_larger_than_the_scales_is_not_reported(scenes, make_params, match_truth):
    """SCALES says how large the targets are (18-22 px here, for a 20 px template; a hit may be up to
    1.69x the largest, 37 px). A checkerboard three times that size matches at every size inside
    itself, and grown to its own (the pattern goes on past any smaller outline) it is larger than any
    scale asked for: neither validated nor a review row."""
    from gcp_detect.gcp_plugin.targets import builtin_template

    targets = [Shape("checker", 128.0, 128.0, 20, 10.0, border=3.0)]
    big = [Shape("checker", 384.0, 384.0, 66, 10.0, border=8.0)]
    scene = scenes(512, 512, targets, big, seed=4)
    result = run_detection([scene.path], [builtin_template("checkerboard", 20)],
                           make_params(scales=(0.9, 1.0, 1.1)), hash_inputs=False)
    m = match_truth(result.exported, scene.truth)
    assert len(m.pairs) == 1 and not m.unmatched
    assert not [r for r in result.records if np.hypot(r.pixel[0] - 384.0, r.pixel[1] - 384.0) < 30], \
        [(r.status, r.scale) for r in result.records]
