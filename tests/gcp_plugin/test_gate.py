"""gate: validated only when nothing speaks against a marker; review carries the reason."""

import json

import numpy as np
import pytest
from gcp_detect.gcp_plugin.errors import InputError
from gcp_detect.gcp_plugin.gate import Aoi, apply_gate, read_aoi
from gcp_detect.gcp_plugin.pipeline import run_detection
from gcp_detect.gcp_plugin.records import REASONS, REVIEW, VALIDATED, Detection
from pyproj import Transformer


def _statuses(result):
    return {(r.status, r.reason) for r in result.records}


def _target_crss(result):
    return {r.target_crs for r in result.records}


def test_raster_placed_outside_its_utm_zone_area_goes_to_review(scenes, small_layout, templates, make_params):
    # Declared in WGS 84 / UTM 33N (northern hemisphere only) but 1000 km south of the equator.
    scene = scenes(1024, 1024, small_layout, origin=(500000.0, -1000000.0), seed=1)
    result = run_detection([scene.path], templates, make_params())
    assert len(result.records) == len(small_layout)
    assert all(r.geographic[1] < 0 for r in result.records)
    assert _statuses(result) == {(REVIEW, "out_of_crs_area")}
    assert not result.exported


def test_target_crs_whose_area_excludes_the_site_sends_markers_to_review(scenes, small_layout, templates, make_params):
    scene = scenes(1024, 1024, small_layout, seed=1)  # lon 15 E: zone 33, not zone 31 (0-6 E)
    outside = run_detection([scene.path], templates, make_params(target_crs="EPSG:32631"))
    assert _target_crss(outside) == {"EPSG:32631"}
    assert _statuses(outside) == {(REVIEW, "out_of_crs_area")}
    inside = run_detection([scene.path], templates, make_params(target_crs="EPSG:32633"))
    assert _statuses(inside) == {(VALIDATED, None)}
    assert len(inside.records) == len(outside.records) == len(small_layout)


def _split_column(scene):
    """The column nearest the middle of ``scene`` that runs between targets, not through one."""
    xs = np.sort(scene.truth[:, 0])
    gaps = (xs[:-1] + xs[1:]) / 2
    return float(gaps[np.argmin(np.abs(gaps - scene.width / 2))])


def _left_half_aoi(path, scene, split_px, sizes, metric: bool):
    """A polygon over ``scene`` left of column ``split_px`` (EPSG:32633, default origin), 1 m beyond its edges."""
    x0, y0 = sizes.utm_origin
    xm = x0 + split_px * sizes.pixel_m
    y1 = y0 - scene.height * sizes.pixel_m
    ring = [(x0 - 1, y0 + 1), (xm, y0 + 1), (xm, y1 - 1), (x0 - 1, y1 - 1), (x0 - 1, y0 + 1)]
    doc = {"type": "FeatureCollection", "features": []}
    if metric:
        doc["crs"] = {"type": "name", "properties": {"name": "EPSG:32633"}}
    else:
        to_ll = Transformer.from_crs(32633, 4326, always_xy=True)
        ring = [to_ll.transform(x, y) for x, y in ring]
    doc["features"].append({"type": "Feature", "properties": {}, "geometry": {"type": "Polygon", "coordinates": [ring]}})
    path.write_text(json.dumps(doc))
    return str(path)


@pytest.mark.parametrize("metric", [False, True], ids=["lonlat", "crs_member"])
def test_markers_outside_the_aoi_go_to_review(tmp_path, ortho, ortho_run, templates, make_params, sizes, metric):
    split = _split_column(ortho)
    assert abs(split - ortho.width / 2) < ortho.width / 8
    aoi = read_aoi(_left_half_aoi(tmp_path / "aoi.geojson", ortho, split, sizes, metric))
    result = run_detection([ortho.path], templates, make_params(), aoi=aoi)
    assert len(result.records) == len(ortho_run.records)
    left = [r for r in result.records if r.pixel[0] < split]
    right = [r for r in result.records if r.pixel[0] > split]
    assert len(left) >= 5 and len(right) >= 5
    assert {(r.status, r.reason) for r in left} == {(VALIDATED, None)}
    assert {(r.status, r.reason) for r in right} == {(REVIEW, "outside_aoi")}
    assert result.parameters["aoi"] == aoi.source


def test_aoi_polygon_holes_and_multipolygons(tmp_path):
    square = [[0, 0], [10, 0], [10, 10], [0, 10], [0, 0]]
    hole = [[4, 4], [6, 4], [6, 6], [4, 6], [4, 4]]
    far = [[20, 0], [30, 0], [30, 10], [20, 10], [20, 0]]
    path = tmp_path / "multi.geojson"
    path.write_text(json.dumps({"type": "MultiPolygon", "coordinates": [[square, hole], [far]]}))
    aoi = read_aoi(str(path))
    inside = aoi.contains([1, 5, 9.5, 15, 25, -1], [1, 5, 9.5, 5, 5, 5])
    assert inside.tolist() == [True, False, True, False, True, False]


@pytest.mark.parametrize("content,problem", [
    (None, "not found"),
    ("{not json", "not valid GeoJSON"),
    (json.dumps({"type": "Point", "coordinates": [1, 2]}), "no polygon"),
])
def test_unusable_aoi_files_are_refused(tmp_path, content, problem):
    path = tmp_path / "aoi.geojson"
    if content is not None:
        path.write_text(content)
    with pytest.raises(InputError, match=problem):
        read_aoi(str(path))


def _record(**kw):
    values = dict(file="f.tif", pixel=(10.0, 10.0), score=0.9, scale=1.0, template="t", valid_fraction=1.0,
                  projected=(5.0, 5.0), geographic=(15.0, 45.0), sigma_px=0.02, symmetry=0.99)
    values.update(kw)
    return Detection(**values)


class _Georef:
    """Stands in for a Georef whose target CRS is used between lon 10 and 20."""

    def in_area_of_use(self, lon, lat):
        return (np.asarray(lon) >= 10) & (np.asarray(lon) <= 20)


def test_gate_lists_every_reason_in_the_shared_order():
    aoi = Aoi([(np.array([[0, 0], [8, 0], [8, 8], [0, 8]], float), [])], None)
    records = [
        _record(),
        _record(valid_fraction=0.9, flood=True),
        _record(geographic=(30.0, 45.0), projected=(9.0, 9.0)),
        _record(projected=(-1.0, 1.0)),
        _record(score=0.78, ambiguous=True),
    ]
    apply_gate(records, _Georef(), aoi, min_threshold=0.75)
    assert [(r.status, r.reason, r.reasons) for r in records] == [
        (VALIDATED, None, []),
        (REVIEW, "nodata", ["nodata"]),
        (REVIEW, "out_of_crs_area", ["out_of_crs_area", "outside_aoi"]),
        (REVIEW, "outside_aoi", ["outside_aoi"]),
        (REVIEW, "low_confidence", ["low_confidence", "ambiguous"]),
    ]
    order = list(REASONS)
    assert all(r.reasons == sorted(r.reasons, key=order.index) for r in records)


def test_gate_without_georeference_sends_everything_to_review():
    records = [_record(projected=None, geographic=None), _record(projected=None, geographic=None, valid_fraction=0.5)]
    apply_gate(records, None, None)
    assert [r.reasons for r in records] == [["no_georeference"], ["no_georeference", "nodata"]]
    assert {r.status for r in records} == {REVIEW}


@pytest.mark.parametrize("change", [
    {"score": 0.79},  # within LOW_CONFIDENCE_MARGIN of min_threshold 0.75
    {"sigma_px": None},  # refinement did not converge: the centre is not measured
    {"sigma_px": 0.8},  # too uncertain
    {"symmetry": 0.7},  # a point-symmetric target that does not look like one (a shadow across it)
])
def test_weak_hits_go_to_review_as_low_confidence(change):
    weak = _record(**change)
    apply_gate([weak], _Georef(), None, min_threshold=0.75)
    assert (weak.status, weak.reasons) == (REVIEW, ["low_confidence"])


def test_asymmetric_templates_are_not_judged_by_symmetry():
    ok = _record(symmetry=None)
    apply_gate([ok], _Georef(), None, min_threshold=0.75)
    assert ok.status == VALIDATED
