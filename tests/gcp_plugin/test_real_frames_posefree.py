"""Real pose-free frames (OpenDroneMap's ``odm_data_copr``: no GPS tags) through the frames run without
poses, with the survey of its ``gcp_list.txt``: the path runs end to end and names no target wrong.
Recall is not asserted here (the naming is being improved; ``benchmarks/naming.py`` measures it).

The frames are read from ``$GCP_COPR_DIR`` (default ``../shared/data/copr``); skipped when absent."""

import importlib.util
import math
import os

import pytest
from gcp_detect.gcp_plugin.frames import FramesParams, run_frames, write_frame_outputs
from gcp_detect.gcp_plugin.params import parse_scales
from gcp_detect.gcp_plugin.survey import read_survey
from gcp_detect.gcp_plugin.targets import builtin_template

from .test_frames import read_odm

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
_spec = importlib.util.spec_from_file_location("real_frames_benchmark", os.path.join(ROOT, "benchmarks", "real_frames.py"))
bench = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(bench)

pytestmark = pytest.mark.skipif(not bench.available(), reason=f"no copr frames in {bench.copr_dir()} (set GCP_COPR_DIR)")


def _survey_csv(folder: str, path: str) -> None:
    """The survey of the labels (ODM gcp_list.txt: x y z px py image name) as a CSV, one row per GCP."""
    pts = {}
    with open(os.path.join(folder, "gcp_list.txt"), encoding="utf-8") as fh:
        for line in fh.read().splitlines()[1:]:
            parts = line.split()
            if len(parts) >= 7:
                pts.setdefault(parts[6], parts[:3])
    with open(path, "w", encoding="utf-8") as fh:
        fh.write("name,easting,northing,height\n")
        for name in sorted(pts):
            fh.write(f"{name},{','.join(pts[name])}\n")


def test_copr_without_poses_runs_and_names_no_target_wrong(tmp_path):
    folder = bench.copr_dir()
    truth = bench.load_truth(folder)
    _survey_csv(folder, str(tmp_path / "gcps.csv"))
    survey = read_survey(str(tmp_path / "gcps.csv"), "EPSG:32611")
    params = FramesParams(poses="auto", scales=parse_scales(bench.CROSS_SCALES), max_workers=2)
    result = run_frames(bench.frame_paths(folder), [builtin_template("cross", bench.CROSS_SIZE)], survey, params)
    assert all(f["status"] == "ok" and f["pose_free"] and "no GPS position" in f["pose_free_reason"]
               for f in result.frames)
    assert result.records  # the crosses are found
    wrong = []
    for o in result.exported:
        labels = truth.labels.get(os.path.basename(o.file), [])
        near = [t for t in labels if math.hypot(t.x - o.pixel[0], t.y - o.pixel[1]) <= bench.NEAR_PX]
        if not near or all(o.gcp_name not in t.names for t in near):
            wrong.append((os.path.basename(o.file), o.gcp_name, o.pixel))
    assert not wrong
    assert all(f["fit"]["connected"] in ("alone", "not connected") or f["fit"]["connected"].startswith("block:")
               for f in result.frames)
    out = tmp_path / "out"
    out.mkdir()
    write_frame_outputs(result, str(out), "copr", ("odm",))
    if result.exported:  # the ODM parser reads what is written
        srs, entries, malformed = read_odm(str(out / "copr_gcp_list.txt"))
        assert not malformed and len(entries) == len(result.exported)
    assert (out / "copr_frames_audit.json").is_file() and (out / "copr_frames_review.csv").is_file()
