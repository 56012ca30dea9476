"""``python -m gcp_plugin frames`` end to end in a subprocess, on frames whose altitudes are in the
DJI XMP only (no EXIF GPSAltitude), checked against the renderer's truth."""

import json
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import gcp_detect.gcp_plugin as engine
import numpy as np
import pytest
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.camera import place_pose
from gcp_detect.gcp_plugin.frame_tags import read_pose
from gcp_detect.gcp_plugin.projdata import ensure_proj_data

PLUGIN_DIR = Path(engine.__file__).parent.parent
CRS = "EPSG:32633"
CENTRE = (650000.0, 5000000.0)
XMP_ONLY = sf.TagOptions(gps_altitude=False)  # AbsoluteAltitude and RelativeAltitude in the XMP, no GPSAltitude


def cli(*args):
    return subprocess.run([sys.executable, "-m", "gcp_plugin", *map(str, args)], cwd=PLUGIN_DIR,
                          capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    d = tmp_path_factory.mktemp("frames_cli")
    scene = sf.make_scene(CRS, CENTRE, n_gcps=4, spacing_m=9.0, size_m=0.6, n_decoys=1, n_distractors=8,
                          extent_m=30.0, seed=21)
    poses = sf.flight(scene, CENTRE, 40.0, 1400.0, 1000, 700, rows=1, cols=3, step_m=(5.0, 5.0),
                      pitches=(-90.0, -80.0), seed=21)
    errors = [sf.PoseError(3.0 * math.cos(a), 3.0 * math.sin(a), 1.5, 1.0, 0.5, -0.5) for a in (0.4, 2.5, 4.6)]
    folder = d / "frames"
    folder.mkdir()
    frames = [sf.write_frame(str(folder / f"DJI_{k:04d}.JPG"), scene, p, e, tags=XMP_ONLY)
              for k, (p, e) in enumerate(zip(poses, errors))]
    sf.write_survey(str(d / "gcps.csv"), scene)
    return d, scene, frames


def _args(d, out, *frames, **extra):
    args = ["frames", *frames, "--gcps", d / "gcps.csv", "--gcps-crs", CRS, "--heights", "orthometric",
            "--target-type", "checkerboard", "--target-size", "0.6m", "--out", out, "--project-id", "blk",
            "--export", "odm,metashape,pix4d"]
    for k, v in extra.items():
        args += [f"--{k.replace('_', '-')}", v]
    return args


def _check_truth(audit, frames, scene):
    """Every GCP wholly in a frame is exported there within 0.5 px; every exported observation
    lies within 0.5 px of the true projection of the GCP it names, in its frame (a wrong name,
    or an observation of a frame the truth does not know, fails)."""
    truth = {(os.path.basename(f.path), n): uv for f in frames for n, uv in f.truth.items()}
    assert truth
    by_name = {os.path.basename(f.path): f for f in frames}
    exported = [d for d in audit["detections"] if d["exported"]]
    seen = set()
    for d in exported:
        key = (os.path.basename(d["file"]), d["gcp_name"])
        assert key not in seen, key  # one observation per GCP per frame
        seen.add(key)
        f = by_name[key[0]]
        g = next(g for g in scene.gcps if g.name == d["gcp_name"])
        uv = sf.project(f.pose, sf.grid_yaw(CRS, f.pose.x, f.pose.y, f.pose.yaw_deg),
                        np.array([[g.x, g.y, scene.ground_z]]))[0]
        assert math.hypot(d["pixel"][0] - uv[0], d["pixel"][1] - uv[1]) < 0.5, key
    assert set(truth) <= seen


def test_xmp_only_altitudes_are_read_and_placed(block):
    """No EXIF GPSAltitude: auto takes RelativeAltitude, absolute mode the XMP AbsoluteAltitude."""
    ensure_proj_data()
    from pyproj import Transformer

    d, scene, frames = block
    pose = read_pose(frames[0].path)
    assert pose.gps_altitude is None
    assert pose.relative_altitude == pytest.approx(frames[0].written.z - scene.ground_z, abs=1e-4)
    assert pose.absolute_altitude == pytest.approx(frames[0].written.z, abs=1e-4)
    tl = Transformer.from_crs("EPSG:4326", CRS, always_xy=True)
    auto = place_pose(pose, tl, scene.ground_z)
    absolute = place_pose(pose, tl, scene.ground_z, "absolute")
    assert (auto.altitude_source, absolute.altitude_source) == ("relative", "absolute_xmp")
    assert auto.camera.centre[2] == pytest.approx(frames[0].written.z, abs=1e-3)
    assert absolute.camera.centre[2] == pytest.approx(frames[0].written.z, abs=1e-3)


def test_frames_cli_writes_every_output_and_the_audit_verifies(block, tmp_path):
    d, scene, frames = block
    out = tmp_path / "out"
    proc = cli(*_args(d, out, d / "frames"))
    assert proc.returncode == 0, proc.stderr
    # Only warnings (this small block has fewer GCPs and images per GCP than OpenDroneMap asks for).
    assert all(line.startswith("warning: ") for line in proc.stderr.splitlines()), proc.stderr
    audit_path = out / "blk_frames_audit.json"
    audit = json.loads(audit_path.read_text())
    assert [f["status"] for f in audit["frames"]] == ["ok"] * 3
    assert {f["pose"]["altitude_source"] for f in audit["frames"]} == {"relative"}
    assert all(f["pose"]["gps_altitude"] is None for f in audit["frames"])
    for name in ("frames_observations.csv", "frames_review.csv", "frames_missing.csv", "gcp_list.txt"):
        assert (out / f"blk_{name}").is_file(), name
    for e in audit["exports"]:  # every export the audit lists was written
        assert os.path.isfile(e["path"] if os.path.isabs(e["path"]) else out / e["path"]), e
    assert {e["format"] for e in audit["exports"]} >= {"odm", "metashape_projections", "pix4d_marks",
                                                       "frames_observations", "frames_review", "frames_missing"}
    _check_truth(audit, frames, scene)
    check = cli("verify", audit_path)
    assert check.returncode == 0, check.stderr


def test_frames_cli_bad_frame_one_error_line_exit_2_others_go_on(block, tmp_path):
    d, scene, frames = block
    mixed = tmp_path / "mixed"
    mixed.mkdir()
    for f in frames:
        shutil.copy(f.path, mixed)
    sf.write_frame(str(mixed / "DJI_0009.JPG"), scene, frames[1].pose, tags=sf.TagOptions(gps=False))
    out = tmp_path / "out"
    proc = cli(*_args(d, out, mixed))
    assert proc.returncode == 2
    lines = [line for line in proc.stderr.splitlines() if not line.startswith("warning: ")]
    assert len(lines) == 1 and lines[0].startswith("error: ") and "DJI_0009.JPG" in lines[0], proc.stderr
    assert "no GPS position" in lines[0]
    audit = json.loads((out / "blk_frames_audit.json").read_text())
    status = {os.path.basename(f["path"]): (f["status"], f["reason"]) for f in audit["frames"]}
    assert status["DJI_0009.JPG"][0] == "skipped" and "no GPS position" in status["DJI_0009.JPG"][1]
    assert [status[f"DJI_{k:04d}.JPG"][0] for k in range(3)] == ["ok"] * 3
    _check_truth(audit, frames, scene)
    assert cli("verify", out / "blk_frames_audit.json").returncode == 0


def test_frames_cli_input_error_is_one_line(block, tmp_path):
    d, scene, frames = block
    proc = cli(*_args(d, tmp_path / "out", frames[0].path, target_size="60px"))
    assert proc.returncode == 2
    assert proc.stderr.strip().count("\n") == 0 and proc.stderr.startswith("error: ") and "metres" in proc.stderr
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())


def test_frames_cli_repeated_file_name_one_error_line(block, tmp_path):
    """flight2/DJI_0000.JPG repeats flight1/DJI_0000.JPG: one error line naming both, exit 2, the
    others go on; the exports name each image once."""
    d, scene, frames = block
    one, two = tmp_path / "flight1", tmp_path / "flight2"
    one.mkdir()
    two.mkdir()
    shutil.copy(frames[0].path, one / "DJI_0000.JPG")
    shutil.copy(frames[1].path, two / "DJI_0000.JPG")  # another frame under the same name
    shutil.copy(frames[2].path, two / "DJI_0002.JPG")
    out = tmp_path / "out"
    proc = cli(*_args(d, out, one, two))
    assert proc.returncode == 2
    lines = [line for line in proc.stderr.splitlines() if not line.startswith("warning: ")]
    assert len(lines) == 1 and lines[0].startswith("error: "), proc.stderr
    assert str(two / "DJI_0000.JPG") in lines[0] and str(one / "DJI_0000.JPG") in lines[0]
    audit = json.loads((out / "blk_frames_audit.json").read_text())
    assert [f["status"] for f in audit["frames"]] == ["ok", "skipped", "ok"]
    kept = [frames[0], frames[2]]
    _check_truth(audit, kept, scene)
    _, entries, _ = _read_odm(out / "blk_gcp_list.txt")
    assert sorted({e[5] for e in entries}) == ["DJI_0000.JPG", "DJI_0002.JPG"]
    assert len(entries) == len({(e[5], e[6]) for e in entries})


def _read_odm(path):
    """gcp_list.txt: the SRS line, then x y z px py image gcp per line."""
    lines = Path(path).read_text(encoding="utf-8").strip().split("\n")
    return lines[0], [tuple(line.split()) for line in lines[1:] if line and not line.startswith("#")], []


def test_frames_cli_writes_the_review_when_nothing_is_validated(block, tmp_path):
    """--min-threshold 0.96: every candidate is below the gate's confidence margin (weak), so no
    observation is validated. The CSVs, chips and audit are written; each export is skipped with
    one warning line, and the audit says so."""
    d, scene, frames = block
    out = tmp_path / "out"
    proc = cli(*_args(d, out, d / "frames", min_threshold="0.96"))
    assert proc.returncode == 0, proc.stderr
    assert all(line.startswith("warning: ") for line in proc.stderr.splitlines()), proc.stderr
    skipped = [line for line in proc.stderr.splitlines() if "export not written" in line]
    assert len(skipped) == 3 and all("nothing to write" in line for line in skipped)
    audit = json.loads((out / "blk_frames_audit.json").read_text())
    assert not [x for x in audit["detections"] if x["exported"]] and audit["detections"]
    assert [e["format"] for e in audit["exports_skipped"]] == ["odm", "metashape", "pix4d"]
    for name in ("frames_observations.csv", "frames_review.csv", "frames_missing.csv"):
        assert (out / f"blk_{name}").is_file(), name
    assert not (out / "blk_gcp_list.txt").exists() and not list(out.glob("blk_pix4d*"))
    review = (out / "blk_frames_review.csv").read_text().splitlines()
    chips = sorted(p.name for p in (out / "blk_chips").iterdir())
    assert len(review) - 1 == len(audit["detections"]) == len(chips) > 0
    assert cli("verify", out / "blk_frames_audit.json").returncode == 1  # nothing exported: verify says so


def test_frames_cli_pix4d_without_heights_writes_the_others(block, tmp_path):
    d, scene, frames = block
    sf.write_survey(str(tmp_path / "flat.csv"), scene, heights=False)
    out = tmp_path / "out"
    args = _args(d, out, d / "frames")
    args[args.index(d / "gcps.csv")] = tmp_path / "flat.csv"
    proc = cli(*args)
    assert proc.returncode == 0, proc.stderr
    assert any("pix4d export not written" in line and "no surveyed height" in line for line in proc.stderr.splitlines())
    audit = json.loads((out / "blk_frames_audit.json").read_text())
    assert "pix4d" in [e["format"] for e in audit["exports_skipped"]]
    assert (out / "blk_metashape_projections.csv").is_file() and not list(out.glob("blk_pix4d*"))
    _check_truth(audit, frames, scene)
    assert cli("verify", out / "blk_frames_audit.json").returncode == 0
