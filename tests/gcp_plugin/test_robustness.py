"""Robustness (issue 7): bad input never crashes and never loses work, through the CLI and the engine.

Every case of the bad-input matrix runs ``python -m gcp_plugin detect`` in a subprocess, as a
user would, and checks one of three outcomes:

- refused: exit code 2 and exactly one line on stderr, ``error: <input>: <problem>``;
- accepted with a warning: exit 0 and exactly one line, ``warning: <input>: <problem>``;
- supported: exit 0, nothing on stderr, every marker where it truly is.

The inputs come from ``bad_inputs`` (tests/conftest.py). Survey-file cases live with the survey
tests. Processing's side of the same matrix is tests/processing/test_robustness.py.
"""

import csv
import json
import os
import select
import signal
import subprocess
import sys
import time
from pathlib import Path

import gcp_detect.gcp_plugin as engine
import numpy as np
import pytest
from gcp_detect.gcp_plugin.errors import OutputError
from gcp_detect.gcp_plugin.pipeline import DetectParams, needed_overlap, output_paths, run_detection, write_outputs
from gcp_detect.gcp_plugin.targets import load_templates

PLUGIN_DIR = Path(engine.__file__).parent.parent  # build/pkgroot/gcp_detect, the plugin folder
TILING = ["--chunk-size", "256", "--overlap", "128", "--scales", "1.0", "--max-workers", "2"]
TOL_PX = 0.1  # the scenes are clean: every centre is found within a tenth of a pixel
OUTPUTS = ("audit", "csv", "review")


def cli(*args, cwd=PLUGIN_DIR, env=None, timeout=120):
    return subprocess.run([sys.executable, "-m", "gcp_plugin", *map(str, args)], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=timeout)


@pytest.fixture
def detect(bad_inputs, tmp_path):
    """``detect(*images, template=..., tiling=TILING, **options)``; outputs in tmp_path/out, project 'r'."""

    def run(*images, template=None, out=None, tiling=TILING, project_id="r", cwd=PLUGIN_DIR, env=None, **options):
        args = ["detect", "--template", template or bad_inputs.get("template"), "--out", out or tmp_path / "out",
                "--project-id", project_id, *tiling]
        for key, value in options.items():
            args += [f"--{key.replace('_', '-')}", value]
        return cli(*args, "--", *images, cwd=cwd, env=env)

    return run


def paths_of(out, project_id="r"):
    return output_paths(str(out), project_id)


def rows(path):
    with open(path, newline="", encoding="utf-8") as fh:
        return list(csv.DictReader(fh))


def snapshot(out, project_id="r"):
    return {k: Path(p).read_bytes() for k, p in paths_of(out, project_id).items()}


@pytest.fixture(scope="module")
def finished_run(bad_inputs, tmp_path_factory):
    """The outputs of one successful CLI run on the good scene (made once; tests copy them)."""
    out = tmp_path_factory.mktemp("finished") / "out"
    proc = cli("detect", "--template", bad_inputs.get("template"), "--out", out, "--project-id", "r", *TILING,
               "--", bad_inputs.get("good"))
    assert proc.returncode == 0, proc.stderr
    return out


@pytest.fixture
def previous(finished_run, tmp_path):
    """tmp_path/out holding a finished run's outputs; returns their bytes."""
    import shutil

    shutil.copytree(finished_run, tmp_path / "out")
    return snapshot(tmp_path / "out")


def leftovers(folder):
    """Temporary or backup files an interrupted write would leave behind."""
    return [f for f in os.listdir(folder) if f.endswith((".part", ".bak"))]


def one_line(proc, kind, *needles, code=None):
    """Exactly one stderr line, ``kind: ...`` holding every needle; no traceback."""
    code = (2 if kind == "error" else 0) if code is None else code
    lines = proc.stderr.strip().splitlines()
    assert "Traceback" not in proc.stderr, proc.stderr
    assert proc.returncode == code, proc.stderr
    assert len(lines) == 1, proc.stderr
    assert lines[0].startswith(f"{kind}: "), lines[0]
    for needle in needles:
        assert str(needle) in lines[0], lines[0]
    return lines[0]


def clean(proc):
    assert proc.returncode == 0 and proc.stderr == "", proc.stderr


def near_truth(found, truth, tol=TOL_PX):
    """Every true centre has exactly one hit within tol px, and no hit is elsewhere."""
    found = np.asarray(found, dtype=np.float64).reshape(-1, 2)
    truth = np.asarray(truth, dtype=np.float64).reshape(-1, 2)
    assert len(found) == len(truth), (found, truth)
    d = np.hypot(found[:, None, 0] - truth[None, :, 0], found[:, None, 1] - truth[None, :, 1])
    assert sorted(d.argmin(axis=1).tolist()) == list(range(len(truth))), d
    assert d.min(axis=1).max() <= tol, d.min(axis=1)


def pixels(table):
    return [(float(r["pixel_x"]), float(r["pixel_y"])) for r in table]


# --- refused: exit 2, one line naming the input and the problem ------------------------------

@pytest.mark.parametrize("case, problem", [
    ("missing", "file not found"),
    ("zero_bytes", "file is empty (0 bytes)"),
    ("truncated", "truncated or corrupt"),
    ("text_tif", "cannot be read as a raster"),
])
def test_unreadable_raster_is_one_error_line(detect, bad_inputs, case, problem):
    path = bad_inputs.get(case)
    one_line(detect(path), "error", path, problem)


@pytest.mark.parametrize("case, problem", [
    ("blank_template", "template is blank"),
    ("broken_template", "not a readable image"),
])
def test_unusable_template_is_one_error_line(detect, bad_inputs, tmp_path, case, problem):
    path = bad_inputs.get(case)
    one_line(detect(bad_inputs.get("good"), template=path), "error", path, problem)
    assert not (tmp_path / "out").exists()  # refused before anything is created


def test_overlap_below_the_footprint_is_one_error_line(detect, bad_inputs):
    proc = detect(bad_inputs.get("good"), tiling=["--chunk-size", "256", "--overlap", "20", "--scales", "1.0"])
    one_line(proc, "error", "overlap 20 px", "footprint", "template 'template'", f"at least {needed_overlap(44)}")


def test_template_larger_than_a_tile_with_an_explicit_overlap_is_one_error_line(detect, bad_inputs):
    proc = detect(bad_inputs.get("big"), template=bad_inputs.get("big_template"),
                  tiling=["--chunk-size", "64", "--overlap", "60", "--scales", "1.0"])
    one_line(proc, "error", "overlap 60 px", "template 'big80'")


def test_unknown_epsg_is_one_error_line(detect, bad_inputs):
    one_line(detect(bad_inputs.get("good"), target_crs="EPSG:999999"), "error", "EPSG:999999", "not a known")


def test_geographic_target_crs_is_one_error_line(detect, bad_inputs):
    one_line(detect(bad_inputs.get("good"), target_crs="EPSG:4326"), "error", "EPSG:4326", "geographic")


def test_output_folder_that_cannot_be_created_is_one_error_line(detect, bad_inputs, tmp_path):
    # Root ignores permissions, so the folder is put under a regular file: ENOTDIR for everyone.
    blocker = tmp_path / "file.txt"
    blocker.write_text("a file, not a folder")
    out = blocker / "out"
    one_line(detect(bad_inputs.get("good"), out=out), "error", out, "cannot be created")
    assert blocker.read_text() == "a file, not a folder"


# --- accepted with a warning: exit 0, one line naming the input and the problem --------------

@pytest.mark.parametrize("case, problem", [
    ("jpeg", "no CRS"),
    ("no_crs", "no CRS"),
    ("identity", "identity geotransform"),
])
def test_raster_without_georeference_is_searched_with_one_warning(detect, bad_inputs, tmp_path, case, problem):
    path = bad_inputs.get(case)
    one_line(detect(path), "warning", path, problem, "no_georeference")
    out = paths_of(tmp_path / "out")
    assert rows(out["csv"]) == []  # nothing without a map position is ever exported
    review = rows(out["review"])
    assert {r["reason"] for r in review} == {"no_georeference"}
    near_truth(pixels(review), bad_inputs.truth)


def test_raster_smaller_than_the_template_gives_one_warning(detect, bad_inputs, tmp_path):
    path = bad_inputs.get("tiny")
    one_line(detect(path, tiling=[]), "warning", path, "smaller than every template")
    assert rows(paths_of(tmp_path / "out")["csv"]) == []


def test_raster_that_is_all_nodata_gives_one_warning(detect, bad_inputs, tmp_path):
    path = bad_inputs.get("all_nodata")
    one_line(detect(path), "warning", path, "nodata")
    assert rows(paths_of(tmp_path / "out")["csv"]) == []


# --- supported: exit 0, nothing on stderr, markers right -------------------------------------

@pytest.mark.parametrize("case", ["rotated", "sheared"])
def test_rotated_or_sheared_geotransform_places_markers_right(detect, bad_inputs, tmp_path, case):
    import rasterio

    path = bad_inputs.get(case)
    clean(detect(path))
    found = rows(paths_of(tmp_path / "out")["csv"])
    near_truth(pixels(found), bad_inputs.truth)
    with rasterio.open(path) as src:  # the file's own transform, read independently of the engine
        transform = src.transform
    assert (transform.b, transform.d) == pytest.approx(bad_inputs.AFFINES[case][1:5:2])
    for r in found:
        x, y = transform * (float(r["pixel_x"]), float(r["pixel_y"]))
        assert (float(r["projected_x"]), float(r["projected_y"])) == pytest.approx((x, y), abs=1e-3)
        assert r["target_crs"] == "EPSG:32633" and r["status"] == "validated"


@pytest.mark.parametrize("case", ["uint16", "one_band", "palette"])
def test_other_pixel_types_find_every_marker(detect, bad_inputs, tmp_path, case):
    clean(detect(bad_inputs.get(case)))
    near_truth(pixels(rows(paths_of(tmp_path / "out")["csv"])), bad_inputs.truth)


@pytest.mark.parametrize("case", ["float_nan", "rgba"])
def test_masked_pixels_never_match_and_a_cut_target_goes_to_review(detect, bad_inputs, tmp_path, case):
    # float32 with NaN (no nodata value), RGBA with alpha 0: the box masks part of the first target
    clean(detect(bad_inputs.get(case)))
    out = paths_of(tmp_path / "out")
    near_truth(pixels(rows(out["csv"])), bad_inputs.truth[1:])
    review = rows(out["review"])
    assert [r["reason"] for r in review] == ["nodata"]
    near_truth(pixels(review), bad_inputs.truth[:1])


def test_template_larger_than_a_tile_raises_the_tiles_automatically(detect, bad_inputs, tmp_path):
    proc = detect(bad_inputs.get("big"), template=bad_inputs.get("big_template"),
                  tiling=["--chunk-size", "64", "--scales", "1.0"])
    clean(proc)
    near_truth(pixels(rows(paths_of(tmp_path / "out")["csv"])), [(s.x, s.y) for s in bad_inputs.big_targets])
    doc = json.loads(Path(paths_of(tmp_path / "out")["audit"]).read_text(encoding="utf-8"))
    assert doc["inputs"][0]["chunk_size"] > 64 and doc["inputs"][0]["overlap"] >= 80


def test_image_names_with_spaces_and_non_ascii_characters(detect, bad_inputs, tmp_path):
    path = bad_inputs.copy_as("Orthofoto Süd 北区 1.tif", folder="names space ä")
    clean(detect(path))
    out = paths_of(tmp_path / "out")
    assert {r["image_path"] for r in rows(out["csv"])} == {path}
    doc = json.loads(Path(out["audit"]).read_text(encoding="utf-8"))
    assert doc["inputs"][0]["path"] == path and {d["file"] for d in doc["detections"]} == {path}


def test_image_names_starting_a_formula_are_escaped_in_the_csv(detect, bad_inputs, tmp_path):
    names = ["=1+1.tif", "+x.tif", "-x.tif", "@x.tif"]
    folder = os.path.dirname(bad_inputs.copy_as(names[0], folder="formula"))
    for name in names[1:]:
        bad_inputs.copy_as(name, folder="formula")
    # relative names, as a user in that folder types them ("--" ends the options before "-x.tif")
    env = dict(os.environ, PYTHONPATH=str(PLUGIN_DIR))
    clean(detect(*names, cwd=folder, env=env))
    out = paths_of(tmp_path / "out")
    exported = rows(out["csv"])
    assert {r["image_path"] for r in exported} == {"'" + n for n in names}
    assert len(exported) == 4 * len(names)
    doc = json.loads(Path(out["audit"]).read_text(encoding="utf-8"))
    assert [i["path"] for i in doc["inputs"]] == names  # the audit keeps the names as they are


# --- batch: the bad ones are named, the good one is processed --------------------------------

BATCH_BAD = (("missing", "file not found"), ("zero_bytes", "empty"), ("text_tif", "cannot be read as a raster"),
             ("truncated", "truncated or corrupt"))


def test_batch_of_bad_inputs_next_to_a_good_one(detect, bad_inputs, tmp_path):
    bad = [bad_inputs.get(c) for c, _ in BATCH_BAD]
    good = bad_inputs.get("good")
    proc = detect(*bad, good)
    assert proc.returncode == 2 and "Traceback" not in proc.stderr
    lines = proc.stderr.strip().splitlines()
    assert len(lines) == len(bad), proc.stderr
    for line, path, (_, problem) in zip(lines, bad, BATCH_BAD):
        assert line.startswith(f"error: {path}: ") and problem in line, line
    out = paths_of(tmp_path / "out")
    exported = rows(out["csv"])
    assert {r["image_path"] for r in exported} == {good}
    near_truth(pixels(exported), bad_inputs.truth)
    doc = json.loads(Path(out["audit"]).read_text(encoding="utf-8"))
    assert [i["status"] for i in doc["inputs"]] == ["failed"] * len(bad) + ["ok"]
    for item, path, (_, problem) in zip(doc["inputs"], bad, BATCH_BAD):
        assert item["path"] == path and item["error"].startswith(path) and problem in item["error"]
    assert doc["summary"]["inputs_failed"] == len(bad)


def test_engine_batch_reports_each_failure_and_keeps_the_good_markers(bad_inputs):
    bad = [bad_inputs.get(c) for c, _ in BATCH_BAD]
    templates = load_templates(bad_inputs.get("template"))
    result = run_detection([*bad, bad_inputs.get("good")], templates,
                           DetectParams(chunk_size=256, overlap=128, scales=(1.0,), max_workers=2))
    assert [i["status"] for i in result.inputs] == ["failed"] * len(bad) + ["ok"]
    for item, path in zip(result.inputs, bad):
        assert item["error"].startswith(f"{path}: ") and "\n" not in item["error"]
    assert {r.file for r in result.records} == {bad_inputs.get("good")}
    near_truth([r.pixel for r in result.exported], bad_inputs.truth)
    truncated = result.inputs[bad.index(bad_inputs.get("truncated"))]
    assert truncated["failed_tiles"] and all(t["reason"] for t in truncated["failed_tiles"])


# --- outputs: replaced whole, or kept as they were -------------------------------------------

def test_existing_outputs_are_replaced_whole(detect, bad_inputs, tmp_path, previous):
    out = tmp_path / "out"
    first = previous
    clean(detect(bad_inputs.get("rotated")))
    second = snapshot(out)
    assert all(first[k] != second[k] for k in ("audit", "csv"))
    assert {r["image_path"] for r in rows(paths_of(out)["csv"])} == {bad_inputs.get("rotated")}
    assert leftovers(out) == []
    verified = cli("verify", paths_of(out)["audit"])  # the audit's hashes are those of the files in place
    assert verified.returncode == 0, verified.stderr


@pytest.mark.parametrize("failure", ["bad_template", "geographic_crs", "every_input_bad"])
def test_failed_run_keeps_the_previous_outputs_byte_identical(detect, bad_inputs, tmp_path, previous, failure):
    out = tmp_path / "out"
    before = previous
    if failure == "bad_template":
        proc = detect(bad_inputs.get("good"), template=bad_inputs.get("broken_template"))
    elif failure == "geographic_crs":
        proc = detect(bad_inputs.get("good"), target_crs="EPSG:4326")
    else:  # a run in which no input could be processed is a failed run: it must not blank the exports
        proc = detect(bad_inputs.get("missing"))
    one_line(proc, "error")
    assert snapshot(out) == before
    assert leftovers(out) == []


def test_interrupted_run_keeps_the_previous_outputs_byte_identical(bad_inputs, tmp_path, previous):
    import pty

    out = tmp_path / "out"
    before = previous
    # 128 px tiles 8 px apart, each searched at a range of scales: thousands of slow tiles, so the run
    # is surely interrupted in its middle (one scale was done in under a second on a loaded machine).
    # stderr is a terminal, so the progress bar says when reading has begun.
    master, slave = pty.openpty()
    args = ["detect", bad_inputs.get("good"), "--template", bad_inputs.get("template"), "--out", out,
            "--project-id", "r", "--chunk-size", "128", "--overlap", "120", "--scales", "0.8:1.25", "--max-workers", "1"]
    # A child inherits an ignored SIGINT (something earlier in a long pytest session may ignore it),
    # and Python then installs no KeyboardInterrupt handler: the child starts with the default.
    proc = subprocess.Popen([sys.executable, "-m", "gcp_plugin", *map(str, args)], cwd=PLUGIN_DIR,
                            stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=slave,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    os.close(slave)
    seen = b""
    try:
        deadline = time.monotonic() + 60
        while b" tiles " not in seen and time.monotonic() < deadline and proc.poll() is None:
            if select.select([master], [], [], 0.5)[0]:
                seen += os.read(master, 4096)
        assert b" tiles " in seen, seen
        proc.send_signal(signal.SIGINT)
        code = proc.wait(timeout=60)
        while select.select([master], [], [], 0.2)[0]:
            try:
                chunk = os.read(master, 4096)
            except OSError:  # EIO once the child has closed the terminal
                break
            if not chunk:
                break
            seen += chunk
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
        proc.stdout.close()
        os.close(master)
    text = seen.decode("utf-8", "replace")
    assert code == 130 and "interrupted" in text and "Traceback" not in text, text
    assert snapshot(out) == before
    assert leftovers(out) == []


def test_a_failing_write_restores_every_previous_output(bad_inputs, tmp_path, monkeypatch):
    """The export CSVs are written before the audit: when the audit cannot be written, the new CSVs
    must not stay next to the old audit (which would then list hashes of files no longer there)."""
    from gcp_detect.gcp_plugin import outputs

    templates = load_templates(bad_inputs.get("template"))
    params = DetectParams(chunk_size=256, overlap=128, scales=(1.0,))
    paths = paths_of(tmp_path)
    write_outputs(run_detection([bad_inputs.get("good")], templates, params), "r",
                  paths["audit"], paths["csv"], paths["review"])
    before = snapshot(tmp_path)

    def disk_full(doc, path):
        raise OutputError(f"{path}: no space left on device")

    monkeypatch.setattr(outputs, "write_audit", disk_full)  # the audit, written last
    result = run_detection([bad_inputs.get("rotated")], templates, params)
    with pytest.raises(OutputError, match="no space left"):
        write_outputs(result, "r", paths["audit"], paths["csv"], paths["review"])
    assert snapshot(tmp_path) == before
    assert leftovers(tmp_path) == []


# --- determinism: same inputs, same bytes (the timestamp aside), whatever the worker count ---

def _comparable_audit(path):
    doc = json.loads(Path(path).read_text(encoding="utf-8"))
    assert doc["summary"].pop("timestamp")
    assert doc["parameters"].pop("max_workers") in (1, 2, 4)
    return doc


def test_engine_outputs_are_identical_across_runs_and_workers(bad_inputs, tmp_path):
    templates = load_templates(bad_inputs.get("template"))
    inputs = [bad_inputs.get("good"), bad_inputs.get("rotated"), bad_inputs.get("no_crs")]
    outputs = []
    for i, workers in enumerate((1, 2, 4, 4)):  # the repeated run at 4 workers, where races would show
        result = run_detection(inputs, templates, DetectParams(chunk_size=256, overlap=128, max_workers=workers,
                                                               scales=(1.0, 0.75)))
        paths = paths_of(tmp_path / f"run{i}")
        os.makedirs(tmp_path / f"run{i}")
        write_outputs(result, "r", paths["audit"], paths["csv"], paths["review"])
        outputs.append((Path(paths["csv"]).read_bytes(), Path(paths["review"]).read_bytes(),
                        _comparable_audit(paths["audit"])))
    assert outputs[0][0].count(b"\n") == 1 + 8 and outputs[0][1].count(b"\n") == 1 + 4
    assert all(o == outputs[0] for o in outputs[1:])


def test_cli_outputs_are_identical_across_runs_and_workers(detect, bad_inputs, tmp_path):
    inputs = [bad_inputs.get("good"), bad_inputs.get("sheared")]
    outputs = []
    for i, workers in enumerate((1, 2, 4, 4)):
        out = tmp_path / f"run{i}"
        clean(detect(*inputs, out=out, tiling=["--chunk-size", "256", "--overlap", "128", "--scales", "1.0",
                                               "--max-workers", workers]))
        files = snapshot(out)
        outputs.append((files["csv"], files["review"], _comparable_audit(paths_of(out)["audit"])))
    assert outputs[0][0].count(b"\n") == 1 + 8
    assert all(o == outputs[0] for o in outputs[1:])
