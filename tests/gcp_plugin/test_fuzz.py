"""Fuzzing (issue 7): damaged rasters and malformed templates never crash the engine and never hang.

Property-based (hypothesis). The only exceptions allowed out of the engine are its own GcpError
subclasses; a damaged raster in a batch is reported in ``RunResult.inputs`` by name while the good
raster next to it keeps all its markers.

In CI each property runs a small, fixed (derandomised) set of examples, well under ~30 s together.
A longer, random run, e.g. before a release::

    GCP_FUZZ_EXAMPLES=2000 QT_QPA_PLATFORM=offscreen HOME=build/home .venv/bin/pytest tests/gcp_plugin/test_fuzz.py -q

GCP_FUZZ_EXAMPLES sets the examples per property (default 40 for rasters, 60 for templates) and
switches to random generation, so every long run explores new inputs. ``--hypothesis-seed=N``
repeats one; a failing example is printed as a reproducible ``@example``.
"""

import math
import os
from datetime import timedelta

import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic
from gcp_detect.gcp_plugin.errors import GcpError, TemplateError
from gcp_detect.gcp_plugin.pipeline import DetectParams, run_detection, write_outputs
from gcp_detect.gcp_plugin.synthetic import Shape
from gcp_detect.gcp_plugin.targets import load_templates, make_template, read_template
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis.configuration import set_hypothesis_home_dir

LONG_RUN = os.environ.get("GCP_FUZZ_EXAMPLES")
# Hypothesis caches the constants it finds in source files under its home folder, by default
# ./.hypothesis: keep that in build/, out of the work tree.
set_hypothesis_home_dir(os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                     "build", "hypothesis"))
# ... and parsing those sources (installed packages' too) warns about their old escape sequences.
pytestmark = pytest.mark.filterwarnings("ignore:invalid escape sequence:DeprecationWarning")


def fuzz_settings(default_examples: int):
    return settings(
        max_examples=int(LONG_RUN) if LONG_RUN else default_examples,
        deadline=timedelta(seconds=10),  # one example is a whole small run; a hang fails it
        derandomize=not LONG_RUN,  # CI: the same examples every time, never a flaky new one
        database=None,  # no .hypothesis folder in the work tree
        suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture, HealthCheck.data_too_large],
        print_blob=True,
    )


SIDE, TARGET = 96, 24  # a small valid GeoTIFF: one 24 px checkerboard, deflate-compressed 64 px tiles
PARAMS = dict(chunk_size=128, overlap=48, max_workers=2, scales=(1.0,))


@pytest.fixture(scope="module")
def seed_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fuzz")
    raster = str(folder / "seed.tif")
    synthetic.render_orthophoto(raster, SIDE, SIDE, [Shape("checker", 48.3, 47.6, TARGET, 10.0)], seed=1, strip=SIDE)
    good = str(folder / "good.tif")
    synthetic.render_orthophoto(good, SIDE, SIDE, [Shape("checker", 40.6, 52.2, TARGET, -20.0)], seed=2, strip=SIDE)
    template = str(folder / "template.png")
    synthetic.write_template(template, TARGET)
    with open(raster, "rb") as fh:
        raster_bytes = fh.read()
    with open(template, "rb") as fh:
        template_bytes = fh.read()
    good_run = run_detection([good], load_templates(template), DetectParams(**PARAMS))
    assert len(good_run.exported) == 1
    return {"folder": folder, "raster": raster_bytes, "template": template_bytes, "template_path": template,
            "good": good, "good_records": [r.to_dict() for r in good_run.records]}


def mutations(header: int):
    """Edits of a byte string: bit flips, overwritten bytes (often in the header, where the IFD,
    sizes and GeoKeys are), insertions, deletions and truncation, one to six of them."""
    pos = st.floats(0.0, 1.0, exclude_max=True)
    edit = st.one_of(
        st.tuples(st.just("flip"), pos, st.integers(0, 7)),
        st.tuples(st.just("set"), st.integers(0, header - 1), st.integers(0, 255)),
        st.tuples(st.just("set"), pos, st.integers(0, 255)),
        st.tuples(st.just("insert"), pos, st.binary(min_size=1, max_size=16)),
        st.tuples(st.just("delete"), pos, st.integers(1, 64)),
        st.tuples(st.just("truncate"), pos),
    )
    return st.lists(edit, min_size=1, max_size=6)


def mutate(data: bytes, edits) -> bytes:
    out = bytearray(data)
    for op, where, *arg in edits:
        if not out:
            break
        i = where if isinstance(where, int) else int(where * len(out))
        i = min(i, len(out) - 1)
        if op == "flip":
            out[i] ^= 1 << arg[0]
        elif op == "set":
            out[i] = arg[0]
        elif op == "insert":
            out[i:i] = arg[0]
        elif op == "delete":
            del out[i:i + arg[0]]
        else:
            del out[i:]
    return bytes(out)


def _check_record(r, width, height):
    assert math.isfinite(r.pixel[0]) and math.isfinite(r.pixel[1])
    assert -1.0 <= r.pixel[0] <= width + 1.0 and -1.0 <= r.pixel[1] <= height + 1.0
    assert 0.0 <= r.score <= 1.0 + 1e-6


@settings(parent=fuzz_settings(40))
@given(edits=mutations(header=512))
def test_damaged_geotiff_never_crashes_and_never_costs_the_good_raster(seed_files, edits):
    folder = seed_files["folder"]
    path = str(folder / "damaged.tif")
    with open(path, "wb") as fh:
        fh.write(mutate(seed_files["raster"], edits))
    templates = load_templates(seed_files["template_path"])
    # The good raster comes first: the first georeferenced raster decides the run's target CRS, and a
    # damaged one can be a valid GeoTIFF in another CRS (one flipped byte turns EPSG:32633 into 32512).
    result = run_detection([seed_files["good"], path], templates, DetectParams(**PARAMS), hash_inputs=True)
    good, damaged = result.inputs
    assert damaged["status"] in ("ok", "failed")
    event(f"damaged raster {damaged['status']}")
    if damaged["status"] == "failed":
        assert damaged["error"].startswith(f"{path}: ") and "\n" not in damaged["error"], damaged["error"]
    else:
        for r in result.records:
            if r.file == path:
                _check_record(r, damaged["width"], damaged["height"])
    assert good["status"] == "ok"
    assert [r.to_dict() for r in result.records if r.file == seed_files["good"]] == seed_files["good_records"]
    out = folder / "out"
    out.mkdir(exist_ok=True)
    write_outputs(result, "fuzz", str(out / "a.json"), str(out / "a.csv"), str(out / "r.csv"))  # strict JSON


@settings(parent=fuzz_settings(60))
@given(edits=mutations(header=64))
def test_damaged_template_file_is_refused_by_name_or_read(seed_files, edits):
    path = str(seed_files["folder"] / "damaged.png")
    with open(path, "wb") as fh:
        fh.write(mutate(seed_files["template"], edits))
    try:
        template = read_template(path)
    except TemplateError as exc:
        assert str(exc).startswith(f"{path}: ") and "\n" not in str(exc)
        event("refused")
        return
    event("read")
    assert template.image.dtype == np.float32 and np.isfinite(template.image).all()
    assert min(template.image.shape) >= 8


@st.composite
def template_images(draw):
    """An image of any layout OpenCV can write: 1-48 px sides, grey/1/3/4 channels, 8/16-bit or
    float, noise, a constant, or a checkerboard, with NaN or infinities now and then."""
    fmt = draw(st.sampled_from([".png", ".tif", ".bmp", ".jpg"]))
    dtypes = {".png": ["uint8", "uint16"], ".tif": ["uint8", "uint16", "float32"], ".bmp": ["uint8"],
              ".jpg": ["uint8"]}[fmt]
    dtype = np.dtype(draw(st.sampled_from(dtypes)))
    channels = draw(st.sampled_from([None, 1, 3, 4] if fmt != ".jpg" else [None, 3]))
    h, w = draw(st.integers(1, 48)), draw(st.integers(1, 48))
    shape = (h, w) if channels is None else (h, w, channels)
    top = 1.0 if dtype.kind == "f" else float(np.iinfo(dtype).max)
    content = draw(st.sampled_from(["noise", "constant", "checker"]))
    rng = np.random.default_rng(draw(st.integers(0, 2 ** 16)))
    if content == "noise":
        img = rng.random(shape) * top
    elif content == "constant":
        img = np.full(shape, draw(st.floats(0.0, 1.0)) * top)
    else:
        yy, xx = np.mgrid[0:h, 0:w]
        board = ((yy < h / 2) == (xx < w / 2)) * top
        img = board if channels is None else np.repeat(board[:, :, None], channels, axis=2)
    img = img.astype(dtype)
    if dtype.kind == "f" and draw(st.booleans()):
        img.flat[draw(st.integers(0, img.size - 1))] = draw(st.sampled_from([np.nan, np.inf, -np.inf]))
    return fmt, img


@settings(parent=fuzz_settings(60))
@given(image=template_images())
def test_any_template_image_is_refused_by_name_or_searched_without_crash(seed_files, image):
    import cv2

    fmt, img = image
    ok, buf = cv2.imencode(fmt, img)
    if not ok:
        return
    path = str(seed_files["folder"] / f"any{fmt}")
    buf.tofile(path)
    try:
        templates = load_templates(path)
    except TemplateError as exc:
        assert str(exc).startswith(f"{path}: ") and "\n" not in str(exc)
        event("template refused")
        return
    try:
        result = run_detection([seed_files["good"]], templates, DetectParams(**PARAMS), hash_inputs=False)
    except GcpError as exc:  # e.g. no usable template at the scales: the run is refused, by message
        assert "\n" not in str(exc)
        event("run refused")
        return
    event("searched")
    assert result.inputs[0]["status"] == "ok"
    for r in result.records:
        _check_record(r, SIDE, SIDE)


@settings(parent=fuzz_settings(60))
@given(array=st.one_of(
    st.integers(1, 40).flatmap(lambda h: st.integers(1, 40).map(lambda w: np.zeros((h, w), np.float32))),
    st.just(np.full((16, 16), np.nan, np.float32)),
    st.integers(0, 2 ** 16).map(lambda s: np.random.default_rng(s).normal(0, 1e-3, (12, 12)).astype(np.float32)),
    st.integers(0, 2 ** 16).map(lambda s: np.random.default_rng(s).random((20, 9)).astype(np.float32) * 1e30),
))
def test_make_template_refuses_degenerate_arrays_by_message(array):
    try:
        template = make_template("t", array)
    except TemplateError as exc:
        assert "\n" not in str(exc)
        return
    assert np.isfinite(template.image).all() and float(template.image.std(dtype=np.float64)) > 0
