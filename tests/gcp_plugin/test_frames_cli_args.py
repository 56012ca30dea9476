"""``python -m gcp_plugin frames`` passes its arguments on as the engine takes them (in process: the
run itself is replaced by a stand-in that records what it was given)."""

import io

import pytest
from gcp_detect.gcp_plugin import cli


class _Stop(Exception):
    pass


class _Terminal(io.StringIO):
    def isatty(self):
        return True


def test_frames_cli_k_sigma_scheduler_and_progress_unit(tmp_path, monkeypatch):
    survey = tmp_path / "gcps.csv"
    survey.write_text("name,easting,northing,height\nG1,650000,5000000,100\n", encoding="utf-8")
    seen = {}

    def fake_run(sources, templates, survey, params, progress=None, **kwargs):
        seen["params"], seen["progress"] = params, progress
        raise _Stop

    monkeypatch.setattr(cli, "run_frames", fake_run)  # the name cli.py imported
    terminal = _Terminal()
    monkeypatch.setattr(cli.sys, "stderr", terminal)
    with pytest.raises(_Stop):
        cli.main(["frames", str(tmp_path), "--gcps", str(survey), "--gcps-crs", "EPSG:32633",
                  "--target-type", "checkerboard", "--target-size", "0.6m", "--out", str(tmp_path / "out"),
                  "--project-id", "blk", "--k-sigma", "2.5", "--scheduler", "  tls://scheduler.example:8786 "])
    params = seen["params"]
    assert params.k_sigma == 2.5
    assert params.scheduler == "tls://scheduler.example:8786"
    seen["progress"](3, 3, "DJI_0003.JPG")
    assert "3/3 frames" in terminal.getvalue() and "tiles" not in terminal.getvalue()


def test_frames_cli_blank_scheduler_runs_here(tmp_path, monkeypatch):
    survey = tmp_path / "gcps.csv"
    survey.write_text("name,easting,northing,height\nG1,650000,5000000,100\n", encoding="utf-8")
    seen = {}

    def fake_run(sources, templates, survey, params, progress=None, **kwargs):
        seen["params"] = params
        raise _Stop

    monkeypatch.setattr(cli, "run_frames", fake_run)  # the name cli.py imported
    with pytest.raises(_Stop):
        cli.main(["frames", str(tmp_path), "--gcps", str(survey), "--gcps-crs", "EPSG:32633", "--quiet",
                  "--target-type", "checkerboard", "--target-size", "0.6m", "--out", str(tmp_path / "out"),
                  "--project-id", "blk", "--scheduler", "   "])
    assert seen["params"].scheduler is None and seen["params"].k_sigma == 1.5
