"""Target CRSs that measure ground metres, and batches of rasters in different CRSs.

A raster in Web Mercator (EPSG:3857) at 50 deg N has 1.556 units per ground metre: kept as the target
CRS, residuals, the match radius and the residual budget would be 1.556 times too large. Such a
raster is worked in its UTM zone, and the audit's warnings say so. A batch whose rasters are in
different CRSs (no target CRS given) is processed into the first one's target CRS, with a warning
naming both files.
"""

import math

import pytest
from gcp_detect.gcp_plugin.pipeline import ControlParams, run_detection, tie_to_survey
from gcp_detect.gcp_plugin.records import VALIDATED
from pyproj import Transformer

from .conftest import SIZES

LON, LAT = 15.5, 50.0
SHIFT_M = 0.04  # P0's surveyed position is this far north of its target, on the ground


@pytest.fixture(scope="module")
def mercator(scenes, small_layout):
    k = 1.0 / math.cos(math.radians(LAT))  # Web Mercator units per ground metre here
    origin = Transformer.from_crs(4326, 3857, always_xy=True).transform(LON, LAT)
    scale = SIZES.pixel_m * k
    return scenes(1024, 1024, small_layout, crs="EPSG:3857", origin=origin, pixel_size=(scale, scale), seed=1), \
        origin, scale


def _survey(path, layout, origin, scale):
    """The targets' true positions on WGS 84 (lon/lat), P0 moved SHIFT_M north on the ground."""
    to_geo = Transformer.from_crs(3857, 4326, always_xy=True)
    rows = ["name,lon,lat"]
    for n, t in enumerate(layout):
        lon, lat = to_geo.transform(origin[0] + t.x * scale, origin[1] - t.y * scale)
        if n == 0:
            lat += SHIFT_M / 111_230.0  # metres of latitude at 50 deg N
        rows.append(f"P{n},{lon:.10f},{lat:.10f}")
    path.write_text("\n".join(rows) + "\n", encoding="utf-8")
    return str(path)


def test_a_web_mercator_raster_is_measured_in_ground_metres(mercator, small_layout, templates, make_params, tmp_path):
    scene, origin, scale = mercator
    result = run_detection([scene.path], templates, make_params())
    assert result.target_crs == "EPSG:32633"
    (note,) = [w for w in result.warnings if "does not measure ground metres" in w]
    assert scene.path in note and "EPSG:3857" in note and "EPSG:32633" in note and "1.556" in note
    assert result.inputs[0]["target_crs"] == "EPSG:32633"
    assert len(result.exported) == len(small_layout)
    tie_to_survey(result, ControlParams(_survey(tmp_path / "gcps.csv", small_layout, origin, scale), "EPSG:4326"))
    by_name = {d.gcp_name: d for d in result.records if d.gcp_name}
    assert by_name["P0"].residual_m == pytest.approx(SHIFT_M, abs=0.005)  # ground metres, not 1.556 x
    assert by_name["P0"].status == VALIDATED  # 4 cm is inside the 5 cm budget
    assert all(by_name[f"P{n}"].residual_m < 0.01 for n in range(1, len(small_layout)))


def test_a_given_target_crs_that_is_not_metric_is_kept_with_a_warning(mercator, templates, make_params):
    scene, _, _ = mercator
    result = run_detection([scene.path], templates, make_params(target_crs="EPSG:3857"))
    assert result.target_crs == "EPSG:3857"
    (note,) = [w for w in result.warnings if "does not measure ground metres" in w]
    assert scene.path in note and "in its units" in note


def test_a_metric_raster_keeps_its_crs_without_a_warning(ortho, ortho_run):
    assert ortho_run.target_crs == "EPSG:32633"
    assert not [w for w in ortho_run.warnings if "ground metres" in w or "reprojected" in w]


def test_a_batch_in_different_crss_warns_naming_the_files(ortho, geographic_scene, templates, make_params):
    result = run_detection([ortho.path, geographic_scene.path], templates, make_params())
    assert result.target_crs == "EPSG:32633" and all(i["status"] == "ok" for i in result.inputs)
    (note,) = [w for w in result.warnings if "reprojected" in w]
    assert note.startswith(geographic_scene.path) and ortho.path in note
    assert "EPSG:4326" in note and "EPSG:32633" in note
    assert any(d.file == geographic_scene.path for d in result.exported)  # processed, not refused
    same = run_detection([ortho.path, ortho.path], templates, make_params())
    assert not [w for w in same.warnings if "reprojected" in w]
    chosen = run_detection([ortho.path, geographic_scene.path], templates, make_params(target_crs="EPSG:32633"))
    assert not [w for w in chosen.warnings if "reprojected" in w]  # the target was chosen: nothing to tell


def test_a_frames_survey_in_web_mercator_is_worked_in_its_utm_zone(tmp_path):
    """Raw frames work in the survey's CRS only when it measures ground metres (target sizes and pose
    uncertainties are metres); a survey in Web Mercator is worked in its UTM zone."""
    from gcp_detect.gcp_plugin.frames import local_crs_for
    from gcp_detect.gcp_plugin.georef import crs_label
    from gcp_detect.gcp_plugin.survey import read_survey

    x, y = Transformer.from_crs(4326, 3857, always_xy=True).transform(LON, LAT)
    path = tmp_path / "gcps.csv"
    path.write_text(f"name,easting,northing,height\nG1,{x:.3f},{y:.3f},100\nG2,{x + 20:.3f},{y + 15:.3f},100\n",
                    encoding="utf-8")
    assert crs_label(local_crs_for(read_survey(str(path), "EPSG:3857"))) == "EPSG:32633"
    utm = tmp_path / "utm.csv"
    utm.write_text("name,easting,northing,height\nG1,500000,5540000,100\nG2,500020,5540015,100\n", encoding="utf-8")
    assert crs_label(local_crs_for(read_survey(str(utm), "EPSG:32633"))) == "EPSG:32633"
