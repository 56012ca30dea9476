"""export: the CSV of markers, its fields, empty cells for unknowns, and formula escaping."""

import csv

import pytest
from gcp_detect.gcp_plugin.export import CSV_FIELDS, csv_safe, write_csv
from gcp_detect.gcp_plugin.records import VALIDATED, Detection


def _detection(**kw):
    values = dict(file="site/ortho.tif", pixel=(1234.5, 88.25), score=0.97531, scale=0.75, template="checker")
    values.update(kw)
    return Detection(**values)


def _rows(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def test_header_lists_the_documented_fields(tmp_path):
    path = tmp_path / "out.csv"
    assert write_csv([], str(path)) == 0
    assert path.read_text(encoding="utf-8") == ",".join(CSV_FIELDS) + "\n"
    assert CSV_FIELDS[:5] == ("image_path", "pixel_x", "pixel_y", "projected_x", "projected_y")
    assert {"target_crs", "lon", "lat", "confidence", "status", "reason"} <= set(CSV_FIELDS)


def test_unknown_values_are_empty_cells_not_zero(tmp_path):
    path = tmp_path / "out.csv"
    write_csv([_detection()], str(path))
    (row,) = _rows(path)
    for key in ("projected_x", "projected_y", "target_crs", "lon", "lat", "gcp_name", "residual_m", "reason"):
        assert row[key] == "", key
    assert (row["pixel_x"], row["pixel_y"]) == ("1234.500", "88.250")
    assert (row["confidence"], row["scale"], row["status"]) == ("0.9753", "0.7500", "review")


def test_known_values_are_written_with_fixed_precision(tmp_path):
    path = tmp_path / "out.csv"
    d = _detection(projected=(512345.678912, 5012345.5), geographic=(15.123456789123, 45.5), target_crs="EPSG:32633",
                   gcp_name="GCP 7", residual_m=0.01234, status=VALIDATED)
    write_csv([d], str(path))
    (row,) = _rows(path)
    assert (row["projected_x"], row["projected_y"]) == ("512345.6789", "5012345.5000")
    assert (row["lon"], row["lat"]) == ("15.123456789", "45.500000000")
    assert (row["gcp_name"], row["residual_m"], row["status"]) == ("GCP 7", "0.0123", "validated")


@pytest.mark.parametrize("text", ["=HYPERLINK(\"http://x\")", "+1+1", "-2+3", "@SUM(A1:A2)", "\tx"])
def test_text_cells_that_start_a_formula_are_escaped(tmp_path, text):
    path = tmp_path / "out.csv"
    write_csv([_detection(file=text, template=text, gcp_name=text, reason=text, target_crs=text)], str(path))
    (row,) = _rows(path)
    for key in ("image_path", "template", "gcp_name", "reason", "target_crs"):
        assert row[key] == "'" + text, key
    assert csv_safe("GCP-1") == "GCP-1" and csv_safe(None) == ""


def test_negative_coordinates_stay_numbers(tmp_path):
    # West of Greenwich and south of the equator: the minus sign is not a formula.
    path = tmp_path / "out.csv"
    d = _detection(projected=(-1234.5, -55.25), geographic=(-73.5, -12.25), target_crs="EPSG:32718")
    write_csv([d], str(path))
    (row,) = _rows(path)
    values = {k: float(row[k]) for k in ("projected_x", "projected_y", "lon", "lat")}
    assert values == {"projected_x": -1234.5, "projected_y": -55.25, "lon": -73.5, "lat": -12.25}


def test_rows_keep_the_order_given(tmp_path):
    path = tmp_path / "out.csv"
    records = [_detection(file=f"f{i}.tif") for i in (3, 1, 2)]
    assert write_csv(records, str(path)) == 3
    assert [r["image_path"] for r in _rows(path)] == ["f3.tif", "f1.tif", "f2.tif"]


def test_a_failing_export_keeps_the_previous_file(tmp_path):
    path = tmp_path / "out.csv"
    write_csv([_detection()], str(path))
    before = path.read_bytes()
    with pytest.raises(TypeError):
        write_csv([_detection(), _detection(pixel=None)], str(path))
    assert path.read_bytes() == before
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.csv"]


def test_line_breaks_in_text_cells_never_split_a_row(tmp_path):
    path = tmp_path / "breaks.csv"
    write_csv([_detection(file="a\rb\nc.tif"), _detection(file="d\r\ne.tif")], str(path))
    lines = path.read_text().split("\n")
    assert len([line for line in lines if line]) == 3
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["image_path"] for r in rows] == ["a b c.tif", "d e.tif"]
