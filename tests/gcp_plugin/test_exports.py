"""Control exports (ODM, Metashape, Pix4D, QGIS .points), each read back by an independent reader.

The readers below are written from each format's documentation or reader source, not from the
writers: OpenDroneMap's ``opendm/gcp.py`` and OpenSfM's ``io._read_gcp_list_lines`` /
``features.normalized_image_coordinates``; Metashape's reference CSV with ``#`` comment lines;
Pix4D's "Tie points (GCPs, CPs) import format" and marks-file articles; QGIS 3.22's
``QgsGCPList::loadGcps``.
"""

import csv
import math
import os

import pytest
from gcp_detect.gcp_plugin import synthetic
from gcp_detect.gcp_plugin.associate import Match
from gcp_detect.gcp_plugin.errors import InputError, OutputError
from gcp_detect.gcp_plugin.export import (
    ODM_MIN_GCPS,
    QGIS_POINTS_HEADER,
    odm_crs_header,
    write_metashape_projections,
    write_metashape_reference,
    write_odm_gcp_list,
    write_pix4d_gcps,
    write_pix4d_marks,
    write_qgis_points,
)
from gcp_detect.gcp_plugin.projdata import ensure_proj_data
from gcp_detect.gcp_plugin.records import REVIEW, VALIDATED, Detection
from gcp_detect.gcp_plugin.survey import SurveyPoint

E0, N0 = 500000.0, 5000000.0
IMAGE_W, IMAGE_H = 4000, 3000


def _point(k, z=True):
    return SurveyPoint(f"GCP{k}", E0 + 10.25 * k, N0 - 7.5 * k, (100.0 + k / 8) if z else None, k + 2)


def _match(point, image, px, py, status=VALIDATED, sigma=0.125):
    d = Detection(file=os.path.join("/data/flight", image), pixel=(px, py), score=0.9, scale=1.0, template="t",
                  sigma_px=sigma, projected=(point.x + 0.01, point.y - 0.02), target_crs="EPSG:32633",
                  gcp_name=point.name, residual_m=math.hypot(0.01, 0.02), status=status,
                  reason=None if status == VALIDATED else "low_confidence")
    return Match(point, d, d.residual_m, 0.01, -0.02, False)


def _control(n_points=6, images_per_point=3, heights=True):
    """Known truth: point k seen in images k..k+images-1 at pixel (100.5 + 37.25 k + i, 2000.75 - 11.5 k - i)."""
    rows = []
    for k in range(1, n_points + 1):
        p = _point(k, heights)
        for i in range(images_per_point):
            rows.append(_match(p, f"IMG_{k + i:04d}.JPG", 100.5 + 37.25 * k + i, 2000.75 - 11.5 * k - i))
    return rows


# ------------------------------------------------------------------------ independent readers

def read_odm(path):
    """OpenDroneMap's gcp_list.txt: the SRS line, then 'x y z px py image [extras]' split on whitespace
    (opendm/gcp.py); OpenSfM takes px, py with integers at pixel centres (normalized_image_coordinates
    adds 0.5), so the top-left *corner* of the image is (-0.5, -0.5)."""
    with open(path, encoding="utf-8") as fh:
        lines = [line.strip() for line in fh.read().strip().split("\n")]
    srs, entries = lines[0], []
    for line in lines[1:]:
        if not line or line.startswith("#"):
            continue
        parts = line.split()
        assert len(parts) >= 6, line
        x, y, z, px, py = (float(v) for v in parts[:5])
        entries.append({"x": x, "y": y, "z": z, "px": px, "py": py, "image": parts[5], "name": " ".join(parts[6:])})
    return srs, entries


def opensfm_normalized(px, py, width, height):
    size = max(width, height)
    return (px + 0.5 - width / 2.0) / size, (py + 0.5 - height / 2.0) / size


def read_metashape_reference(path):
    """Metashape reference CSV: '#' lines are comments; label, x (easting), y (northing), z, accuracies."""
    with open(path, encoding="utf-8") as fh:
        lines = fh.read().splitlines()
    comments = [line for line in lines if line.startswith("#")]
    rows = list(csv.reader(line for line in lines if line and not line.startswith("#")))
    return comments, rows


def read_pix4d_gcps(path, crs):
    """Pix4D GCP import: label, coordinate1, coordinate2, z[, acc_h, acc_v]; coordinate order = the CRS
    definition's axis order. Returns label -> (easting-or-lon, northing-or-lat, z, accuracies)."""
    from pyproj import CRS

    first = CRS.from_user_input(crs).axis_info[0].direction.lower()
    out = {}
    with open(path, encoding="utf-8") as fh:
        for row in csv.reader(fh):
            assert len(row) in (4, 6), row
            c1, c2, z = float(row[1]), float(row[2]), float(row[3])
            east, north = (c2, c1) if first in ("north", "south") else (c1, c2)
            out[row[0]] = (east, north, z, tuple(float(v) for v in row[4:]))
    return out


def read_qgis_points(path):
    """QGIS 3.22 QgsGCPList::loadGcps: an optional '#CRS: ' line, the header line, then
    mapX,mapY,sourceX,sourceY[,enable,...] split on ','."""
    with open(path, encoding="utf-8") as fh:
        lines = fh.read().splitlines()
    crs = None
    i = 0
    if "#CRS: " in lines[0]:
        crs = lines[0].replace("#CRS: ", "")
        i = 1
    header = lines[i]
    points = []
    for line in lines[i + 1:]:
        ls = line.split(",")
        assert len(ls) >= 4
        points.append({"map": (float(ls[0]), float(ls[1])), "source": (float(ls[2]), float(ls[3])),
                       "enable": bool(int(ls[4])) if len(ls) >= 5 else True, "rest": ls[5:]})
    return crs, header, points


# ------------------------------------------------------------------------------- OpenDroneMap

def test_odm_gcp_list_round_trip(tmp_path):
    control = _control()
    path = str(tmp_path / "gcp_list.txt")
    written = write_odm_gcp_list(path, control, "EPSG:32633")
    assert written.rows == len(control) and written.warnings == []
    srs, entries = read_odm(path)
    assert srs == "EPSG:32633"
    assert len(entries) == len(control)
    for e, m in zip(entries, control):
        assert (e["image"], e["name"]) == (os.path.basename(m.detection.file), m.point.name)
        assert e["x"] == pytest.approx(m.point.x, abs=1e-4) and e["y"] == pytest.approx(m.point.y, abs=1e-4)
        assert e["z"] == pytest.approx(m.point.z, abs=1e-4)
        # OpenSfM's normalised coordinates of the written pixel equal those of the true corner-origin pixel.
        cx, cy = m.detection.pixel
        nx, ny = opensfm_normalized(e["px"], e["py"], IMAGE_W, IMAGE_H)
        assert nx == pytest.approx((cx - IMAGE_W / 2) / IMAGE_W, abs=1e-9)
        assert ny == pytest.approx((cy - IMAGE_H / 2) / IMAGE_W, abs=1e-9)


def test_odm_warns_about_few_gcps_and_few_images(tmp_path):
    control = _control(n_points=ODM_MIN_GCPS - 1, images_per_point=3)
    control = [m for m in control if not (m.point.name == "GCP2" and m.detection.file.endswith("IMG_0004.JPG"))]
    written = write_odm_gcp_list(str(tmp_path / "gcp_list.txt"), control, "EPSG:32633")
    assert len(written.warnings) == 2
    assert "4 GCPs; OpenDroneMap asks for at least 5" in written.warnings[0]
    assert "GCP GCP2 is marked in 2 image(s)" in written.warnings[1]


def test_odm_refuses_unknown_heights_rather_than_write_nan_or_zero(tmp_path):
    # ODM's GCPFile replaces NaN by 0: a point without a surveyed height cannot be written at all
    path = tmp_path / "gcp_list.txt"
    write_odm_gcp_list(str(path), _control(), "EPSG:32633")
    before = path.read_bytes()
    with pytest.raises(OutputError, match="no surveyed height for GCP1, GCP2.*reads a missing height as 0 m"):
        write_odm_gcp_list(str(path), _control(n_points=2, heights=False), "EPSG:32633")
    assert path.read_bytes() == before


def test_odm_refuses_image_names_with_spaces_and_keeps_the_old_file(tmp_path):
    path = tmp_path / "gcp_list.txt"
    write_odm_gcp_list(str(path), _control(), "EPSG:32633")
    before = path.read_bytes()
    bad = _control()
    bad[3].detection.file = "/data/flight/IMG 0004.JPG"
    with pytest.raises(OutputError, match=r"image name 'IMG 0004.JPG' has a space"):
        write_odm_gcp_list(str(path), bad, "EPSG:32633")
    assert path.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["gcp_list.txt"]  # no partial file left behind


def test_odm_header_is_a_proj_string_without_epsg_or_for_northing_first_crs(tmp_path):
    ensure_proj_data()
    from pyproj import CRS, Transformer

    custom = "+proj=tmerc +lat_0=0 +lon_0=16.5 +k=0.9999 +x_0=200000 +y_0=-5000000 +ellps=GRS80 +units=m +no_defs"
    for crs in (custom, "EPSG:3006"):  # no EPSG code; SWEREF99 TM lists northing first
        header = odm_crs_header(crs)
        assert header.startswith("+proj=") and "+type=crs" not in header
        # the header means the same CRS, with easting first (PROJ strings always are)
        there = Transformer.from_crs("EPSG:4326", CRS.from_user_input(header), always_xy=True).transform(16.0, 60.0)
        want = Transformer.from_crs("EPSG:4326", CRS.from_user_input(crs), always_xy=True).transform(16.0, 60.0)
        assert there == pytest.approx(want, abs=1e-6)
    assert odm_crs_header("EPSG:32633") == "EPSG:32633"
    written = write_odm_gcp_list(str(tmp_path / "gcp_list.txt"), _control(), "EPSG:3006")
    assert read_odm(written.path)[0] == odm_crs_header("EPSG:3006")
    assert any("CRS written as a PROJ string" in w for w in written.warnings)


def test_exports_refuse_review_markers(tmp_path):
    control = _control()
    control[0] = _match(control[0].point, "IMG_0001.JPG", 10.0, 10.0, status=REVIEW)
    for write, args in ((write_odm_gcp_list, ("EPSG:32633",)), (write_metashape_projections, ()),
                        (write_pix4d_marks, ()), (write_metashape_reference, ("EPSG:32633",))):
        with pytest.raises(OutputError, match=r"is review \(low_confidence\); export only validated control"):
            write(str(tmp_path / "out.txt"), control, *args)
    assert not (tmp_path / "out.txt").exists()


# ----------------------------------------------------------------------------------- Metashape

def test_metashape_reference_round_trip(tmp_path):
    control = _control()
    path = str(tmp_path / "markers.csv")
    written = write_metashape_reference(path, control, "EPSG:32633", accuracy_xy_m=0.02, accuracy_z_m=0.03,
                                        height_kind="ellipsoidal")
    comments, rows = read_metashape_reference(path)
    assert comments[0] == "#CRS: EPSG:32633; heights ellipsoidal"
    points = {m.point.name: m.point for m in control}
    assert written.rows == len(rows) == len(points)  # one line per marker, not per image
    for label, x, y, z, ax, ay, az in rows:
        p = points[label]
        assert (float(x), float(y), float(z)) == pytest.approx((p.x, p.y, p.z), abs=1e-4)
        assert (float(ax), float(ay), float(az)) == (0.02, 0.02, 0.03)


def test_metashape_reference_leaves_unknowns_empty(tmp_path):
    path = str(tmp_path / "markers.csv")
    write_metashape_reference(path, _control(heights=False), "EPSG:32633")
    comments, rows = read_metashape_reference(path)
    assert comments[0] == "#CRS: EPSG:32633"
    assert all(row[3:] == ["", "", "", ""] for row in rows)  # z and accuracies unknown: empty, never 0


def test_metashape_projections_keep_the_corner_origin_convention(tmp_path):
    control = _control()
    path = str(tmp_path / "projections.csv")
    assert write_metashape_projections(path, control).rows == len(control)
    with open(path, encoding="utf-8") as fh:
        rows = list(csv.DictReader(fh))
    assert list(rows[0]) == ["image", "marker", "x", "y"]
    for row, m in zip(rows, control):
        # Metashape: origin at the top-left image corner, top-left pixel centre (0.5, 0.5).
        assert (row["image"], row["marker"]) == (os.path.basename(m.detection.file), m.point.name)
        assert (float(row["x"]), float(row["y"])) == pytest.approx(m.detection.pixel, abs=1e-3)


# --------------------------------------------------------------------------------------- Pix4D

@pytest.mark.parametrize("crs", ["EPSG:32633", "EPSG:3006"])
def test_pix4d_gcps_follow_the_crs_axis_order(tmp_path, crs):
    control = _control()
    path = str(tmp_path / "gcps.csv")
    write_pix4d_gcps(path, control, crs)
    back = read_pix4d_gcps(path, crs)
    with open(path, encoding="utf-8") as fh:
        first = next(csv.reader(fh))
    p1 = control[0].point
    if crs == "EPSG:3006":  # SWEREF99 TM: northing, easting
        assert float(first[1]) == pytest.approx(p1.y, abs=1e-4)
    else:
        assert float(first[1]) == pytest.approx(p1.x, abs=1e-4)
    for m in control:
        e, n, z, acc = back[m.point.name]
        assert (e, n, z) == pytest.approx((m.point.x, m.point.y, m.point.z), abs=1e-4) and acc == ()


def test_pix4d_gcps_geographic_are_latitude_first_with_accuracies(tmp_path):
    p = SurveyPoint("G", 15.123456789, 45.987654321, 300.5, 2)
    path = str(tmp_path / "gcps.csv")
    write_pix4d_gcps(path, [_match(p, "IMG_1.JPG", 1.0, 2.0)], "EPSG:4326", 0.02, 0.05)
    with open(path, encoding="utf-8") as fh:
        (row,) = list(csv.reader(fh))
    assert row == ["G", "45.987654321", "15.123456789", "300.5000", "0.0200", "0.0500"]
    assert read_pix4d_gcps(path, "EPSG:4326")["G"] == (15.123456789, 45.987654321, 300.5, (0.02, 0.05))


def test_pix4d_gcps_need_heights_and_both_accuracies(tmp_path):
    with pytest.raises(OutputError, match="no surveyed height for GCP1, GCP2"):
        write_pix4d_gcps(str(tmp_path / "g.csv"), _control(n_points=2, heights=False), "EPSG:32633")
    with pytest.raises(InputError, match="give both accuracies"):
        write_pix4d_gcps(str(tmp_path / "g.csv"), _control(), "EPSG:32633", accuracy_horizontal_m=0.02)


def test_pix4d_marks_round_trip(tmp_path):
    control = _control()
    control[1].detection.sigma_px = None
    path = str(tmp_path / "marks.csv")
    assert write_pix4d_marks(path, control).rows == len(control)
    with open(path, encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    for row, m in zip(rows, control):
        image, label, x, y, accuracy = row
        assert (image, label) == (os.path.basename(m.detection.file), m.point.name)
        assert (float(x), float(y)) == pytest.approx(m.detection.pixel, abs=1e-3)  # origin: image's upper left
        assert accuracy == ("" if m.detection.sigma_px is None else "0.125")


# ---------------------------------------------------------------------------- QGIS .points

@pytest.fixture(scope="module")
def rasters(tmp_path_factory):
    folder = tmp_path_factory.mktemp("points")
    geo = str(folder / "ortho.tif")
    synthetic.render_orthophoto(geo, 64, 48, [], origin=(E0, N0), pixel_size=(0.02, 0.02))
    plain = str(folder / "photo.tif")
    synthetic.render_orthophoto(plain, 64, 48, [], crs=None)
    return geo, plain


def _on(raster, control):
    for m in control:
        m.detection.file = raster
    return control


def test_qgis_points_for_a_georeferenced_orthophoto(tmp_path, rasters):
    import rasterio
    from pyproj import CRS

    geo, _ = rasters
    control = _on(geo, _control(n_points=3, images_per_point=1))
    path = str(tmp_path / "ortho.tif.points")
    assert write_qgis_points(path, control, "EPSG:32633").rows == 3
    crs, header, points = read_qgis_points(path)
    assert header == "mapX,mapY,sourceX,sourceY,enable,dX,dY,residual" == QGIS_POINTS_HEADER
    assert CRS.from_wkt(crs).to_epsg() == 32633
    with rasterio.open(geo) as src:
        inverse = ~src.transform
    for p, m in zip(points, control):
        assert p["map"] == pytest.approx((m.point.x, m.point.y), abs=1e-4) and p["enable"]
        # source coordinates are in the raster's own CRS; back to pixels with the raster's geotransform
        col, row = inverse * p["source"]
        assert (col, row) == pytest.approx(m.detection.pixel, abs=1e-6)
        assert p["rest"] == ["", "", ""]  # QGIS recomputes its residuals; none are invented here


def test_qgis_points_for_a_raster_without_georeference(tmp_path, rasters):
    _, plain = rasters
    control = _on(plain, _control(n_points=2, images_per_point=1))
    path = str(tmp_path / "photo.tif.points")
    write_qgis_points(path, control, "EPSG:32633")
    _, _, points = read_qgis_points(path)
    for p, m in zip(points, control):
        # QGIS shows an ungeoreferenced raster with rows downwards as negative y
        assert p["source"] == pytest.approx((m.detection.pixel[0], -m.detection.pixel[1]), abs=1e-9)
    write_qgis_points(path, control, "EPSG:32633", source_affine=(0.5, 0.0, 10.0, 0.0, -0.5, 20.0))
    _, _, points = read_qgis_points(path)
    px, py = control[0].detection.pixel
    assert points[0]["source"] == pytest.approx((0.5 * px + 10.0, -0.5 * py + 20.0))


def test_qgis_points_belong_to_one_raster(tmp_path):
    with pytest.raises(OutputError, match="one .points file belongs to one raster"):
        write_qgis_points(str(tmp_path / "x.points"), _control(n_points=2, images_per_point=2), "EPSG:32633",
                          source_affine=None)
