"""Raw frames on a Dask LocalCluster of real worker processes: the same observations, reasons and
frame reports as a local run (the frame jobs are plain functions of plain, picklable data)."""

import math
from dataclasses import asdict

import numpy as np
import pytest
from distributed import LocalCluster
from gcp_detect.gcp_plugin import synthetic_frames as sf
from gcp_detect.gcp_plugin.frames import FramesParams, run_frames
from gcp_detect.gcp_plugin.survey import read_survey
from gcp_detect.gcp_plugin.targets import resolve_templates

CRS = "EPSG:32633"
CENTRE = (650000.0, 5000000.0)


@pytest.fixture(scope="module")
def cluster():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0") as c:
        yield c


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    d = tmp_path_factory.mktemp("frames_dask")
    scene = sf.make_scene(CRS, CENTRE, n_gcps=4, spacing_m=9.0, size_m=0.6, n_decoys=1, n_distractors=8,
                          extent_m=30.0, seed=21)
    poses = sf.flight(scene, CENTRE, 40.0, 1400.0, 1000, 700, rows=1, cols=3, step_m=(5.0, 5.0),
                      pitches=(-90.0, -80.0), seed=21)
    errors = [sf.PoseError(3.0 * math.cos(a), 3.0 * math.sin(a), 1.5, 1.0, 0.5, -0.5) for a in (0.4, 2.5, 4.6)]
    frames = [sf.write_frame(str(d / f"DJI_{k:04d}.JPG"), scene, p, e) for k, (p, e) in enumerate(zip(poses, errors))]
    sf.write_survey(str(d / "gcps.csv"), scene)
    return d, scene, frames


def test_a_cluster_run_gives_the_local_observations(cluster, block):
    d, scene, frames = block
    survey = read_survey(str(d / "gcps.csv"), CRS, "orthometric")
    templates = resolve_templates([], "checkerboard", "0.6m")
    local = run_frames([str(d)], templates, survey, FramesParams(max_workers=1))
    remote = run_frames([str(d)], templates, survey, FramesParams(scheduler=cluster.scheduler_address))
    assert len(local.exported) >= 6
    assert [asdict(o) for o in remote.observations] == [asdict(o) for o in local.observations]
    assert [asdict(o) for o in remote.unassigned] == [asdict(o) for o in local.unassigned]
    assert remote.frames == local.frames and remote.missing == local.missing
    assert sorted(remote.chips.values()) == sorted(local.chips.values())
    assert remote.parameters["scheduler"] == cluster.scheduler_address
    for o in remote.exported:  # and they are right
        f = next(f for f in frames if f.path == o.file)
        g = next(g for g in scene.gcps if g.name == o.gcp_name)
        uv = sf.project(f.pose, sf.grid_yaw(CRS, f.pose.x, f.pose.y, f.pose.yaw_deg),
                        np.array([[g.x, g.y, scene.ground_z]]))[0]
        assert math.hypot(o.pixel[0] - uv[0], o.pixel[1] - uv[1]) < 0.5
