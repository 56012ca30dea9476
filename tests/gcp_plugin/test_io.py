"""io: the tile plan, raster metadata, and tiles turned into a grey image with a valid mask."""

import hashlib

import numpy as np
import pytest
import rasterio
from gcp_detect.gcp_plugin.errors import InputError
from gcp_detect.gcp_plugin.io import Tile, decimated_tile, file_sha256, plan_tiles, raster_info, read_decimated, read_tile

# (width, height, chunk_size, overlap): square, non-square, smaller than a tile, one pixel over
# a tile, overlap 0 and overlap just below chunk_size.
PLAN_CASES = [
    (1, 1, 64, 0),
    (64, 64, 64, 16),
    (65, 64, 64, 16),
    (300, 170, 64, 63),
    (257, 311, 100, 37),
    (512, 512, 512, 128),
    (513, 1000, 512, 128),
    (1536, 1536, 512, 128),
    (2000, 1100, 512, 300),
    (1000, 999, 256, 0),
]


def _spans(tiles, axis):
    start = np.array([t.col if axis == "x" else t.row for t in tiles])
    length = np.array([t.width if axis == "x" else t.height for t in tiles])
    return start[:, None], (start + length)[:, None]


@pytest.mark.parametrize("width,height,chunk,overlap", PLAN_CASES)
def test_tile_plan_covers_every_pixel_with_tiles_no_larger_than_chunk(width, height, chunk, overlap):
    tiles = plan_tiles(width, height, chunk, overlap)
    assert [t.index for t in tiles] == list(range(len(tiles)))
    hits = np.zeros((height, width), dtype=np.int32)
    for t in tiles:
        assert 0 < t.width <= chunk and 0 < t.height <= chunk
        assert t.col >= 0 and t.row >= 0 and t.col + t.width <= width and t.row + t.height <= height
        hits[t.row:t.row + t.height, t.col:t.col + t.width] += 1
    assert hits.min() >= 1


@pytest.mark.parametrize("width,height,chunk,overlap", PLAN_CASES)
def test_any_square_of_side_overlap_lies_inside_one_tile(width, height, chunk, overlap):
    side = max(overlap, 1)
    tiles = plan_tiles(width, height, chunk, overlap)
    xs = np.arange(width - side + 1)[None, :]
    ys = np.arange(height - side + 1)[None, :]
    x0, x1 = _spans(tiles, "x")
    y0, y1 = _spans(tiles, "y")
    in_x = ((x0 <= xs) & (xs + side <= x1)).astype(np.int32)  # (tiles, positions)
    in_y = ((y0 <= ys) & (ys + side <= y1)).astype(np.int32)
    fits = (in_x.T @ in_y) > 0  # [x, y]: some tile holds both spans
    bad = np.argwhere(~fits)
    assert bad.size == 0, f"square at col/row {bad[0].tolist()} (side {side}) is cut by every tile"


@pytest.mark.parametrize("chunk,overlap", [(64, 64), (64, 65), (512, 1000), (64, -1)])
def test_tile_plan_rejects_overlap_outside_0_to_chunk(chunk, overlap):
    with pytest.raises(InputError, match="overlap"):
        plan_tiles(1000, 1000, chunk, overlap)


def test_tile_plan_rejects_non_positive_chunk():
    with pytest.raises(InputError, match="chunk_size"):
        plan_tiles(1000, 1000, 0, 0)


def test_raster_info_of_a_georeferenced_scene(ortho, sizes):
    info = raster_info(ortho.path)
    assert (info.width, info.height, info.count, info.dtype) == (1536, 1536, 3, "uint8")
    assert info.georeferenced and info.why_not_georeferenced is None
    assert info.crs_string == "EPSG:32633"
    x0, y0 = sizes.utm_origin
    assert info.transform == pytest.approx((sizes.pixel_m, 0.0, x0, 0.0, -sizes.pixel_m, y0))


def test_raster_info_without_crs_is_not_georeferenced(scenes, small_layout):
    scene = scenes(1024, 1024, small_layout, crs=None, seed=1)
    info = raster_info(scene.path)
    assert not info.georeferenced
    assert info.crs_string is None and info.crs_wkt is None
    assert "no CRS" in info.why_not_georeferenced


@pytest.mark.parametrize("make,problem", [
    (lambda p: None, "file not found"),
    (lambda p: p.mkdir(), "is a folder"),
    (lambda p: p.write_bytes(b""), "empty"),
    (lambda p: p.write_text("not a raster\n"), "cannot be read as a raster"),
])
def test_unusable_raster_files_raise_input_error_naming_the_file(tmp_path, make, problem):
    path = tmp_path / "bad.tif"
    make(path)
    with pytest.raises(InputError) as err:
        raster_info(str(path))
    assert str(path) in str(err.value) and problem in str(err.value)


WINDOW = Tile(0, 200, 200, 240, 220)  # holds the nodata box and the first target


def _read_bands(path, window):
    with rasterio.open(path) as src:
        w = rasterio.windows.Window(window.col, window.row, window.width, window.height)
        return src.read(window=w).astype(np.float64)


def _expect_fill(grey, expected, valid):
    """Valid pixels equal ``expected``; invalid ones hold the mean of the valid ones."""
    np.testing.assert_allclose(grey[valid], expected[valid], rtol=1e-5, atol=1e-3)
    assert np.allclose(grey[~valid], expected[valid].mean(), rtol=1e-4)


def test_read_tile_rgba_uses_luma_and_alpha(nodata_scene):
    scene = nodata_scene(3, "uint8", "inside")
    grey, valid = read_tile(scene.path, WINDOW)
    bands = _read_bands(scene.path, WINDOW)
    assert grey.dtype == np.float32 and grey.shape == (WINDOW.height, WINDOW.width)
    np.testing.assert_array_equal(valid, bands[3] > 0)
    assert 0 < valid.sum() < valid.size
    _expect_fill(grey, 0.299 * bands[0] + 0.587 * bands[1] + 0.114 * bands[2], valid)


def test_read_tile_three_band_uint16_without_colour_tags(nodata_scene):
    scene = nodata_scene(3, "uint16", None)
    grey, valid = read_tile(scene.path, WINDOW)
    bands = _read_bands(scene.path, WINDOW)
    assert valid.all()
    _expect_fill(grey, 0.299 * bands[0] + 0.587 * bands[1] + 0.114 * bands[2], valid)


@pytest.mark.parametrize("dtype", ["uint16", "float32"])
def test_read_tile_single_band_keeps_values_and_masks_nodata(nodata_scene, dtype):
    scene = nodata_scene(1, dtype, "inside")
    grey, valid = read_tile(scene.path, WINDOW)
    band = _read_bands(scene.path, WINDOW)[0]
    np.testing.assert_array_equal(valid, band != 0)
    assert 0 < valid.sum() < valid.size
    _expect_fill(grey, band, valid)


def test_read_tile_marks_non_finite_floats_invalid(tmp_path):
    path = str(tmp_path / "nan.tif")
    data = np.linspace(0.0, 1.0, 64 * 48, dtype=np.float32).reshape(48, 64)
    data[10:20, 5:9] = np.nan
    data[30, 40] = np.inf
    profile = dict(driver="GTiff", width=64, height=48, count=1, dtype="float32", crs="EPSG:32633",
                   transform=rasterio.transform.from_origin(500000, 5000000, 0.02, 0.02))
    with rasterio.open(path, "w", **profile) as dst:
        dst.write(data, 1)
    grey, valid = read_tile(path, Tile(0, 0, 0, 64, 48))
    np.testing.assert_array_equal(valid, np.isfinite(data))
    assert np.isfinite(grey).all()
    _expect_fill(grey, np.where(np.isfinite(data), data, 0.0), valid)


def test_file_sha256_matches_hashlib(ortho):
    with open(ortho.path, "rb") as fh:
        assert file_sha256(ortho.path, block=4096) == hashlib.sha256(fh.read()).hexdigest()


def _jpeg(path, width, height, seed=0):
    import cv2

    rng = np.random.default_rng(seed)
    small = rng.integers(0, 256, (height // 8 + 1, width // 8 + 1, 3), dtype=np.uint8)
    img = cv2.resize(small, (width, height), interpolation=cv2.INTER_CUBIC)
    img = np.clip(img.astype(np.int16) + rng.integers(-20, 21, img.shape), 0, 255).astype(np.uint8)
    assert cv2.imwrite(str(path), img, [cv2.IMWRITE_JPEG_QUALITY, 90])
    return str(path)


def test_tiles_cut_from_one_decimated_read_are_those_read_from_the_file(tmp_path):
    """A JPEG's overviews (its DCT scaling) read whole once: every aligned tile cut from it is the
    tile read_tile reads at that factor, to the bit; a tile off the decimated grid is not cut."""
    path = _jpeg(tmp_path / "frame.jpg", 1600, 1200)
    info = raster_info(path)
    assert info.overviews == (2, 4, 8)
    cut = 0
    for factor in info.overviews:
        whole = read_decimated(path, info.width, info.height, factor)
        assert whole.data.shape[1:] == (1200 // factor, 1600 // factor)
        for tile in plan_tiles(info.width, info.height, 512, 64) + [Tile(99, 8, 16, 1592, 1184)]:
            got = decimated_tile(whole, tile)
            assert got is not None
            grey, valid = read_tile(path, tile, factor)
            assert got[0].dtype == grey.dtype and np.array_equal(got[0], grey) and np.array_equal(got[1], valid)
            cut += 1
        assert decimated_tile(whole, Tile(0, 1, 0, 512, 512)) is None  # off the grid: read from the file
        assert decimated_tile(whole, Tile(0, 0, 0, 512 + 1, 512)) is None
    assert cut == 3 * (len(plan_tiles(1600, 1200, 512, 64)) + 1)
    odd = _jpeg(tmp_path / "odd.jpg", 1601, 1200)
    assert read_decimated(odd, 1601, 1200, 2) is None  # its overview's pixels are not whole ones of the frame's
    assert read_decimated(path, 1600, 1200, 1) is None
