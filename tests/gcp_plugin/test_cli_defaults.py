"""The CLI's defaults are the engine's (issue 15, part 3): read from the parameter dataclasses, never typed again."""

import ast
import dataclasses
import inspect
import os

import pytest
from gcp_detect.gcp_plugin import cli
from gcp_detect.gcp_plugin.audit import verify_run
from gcp_detect.gcp_plugin.frames import FramesParams
from gcp_detect.gcp_plugin.params import ControlParams, DetectParams

CLI = os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))), "gcp_plugin", "cli.py")


def _args(*argv):
    return vars(cli.build_parser().parse_args(list(argv)))


SEARCH = ("min_threshold", "k_sigma", "max_workers", "rotation", "gcp_pattern")


def test_detect_defaults_are_detect_and_control_params(dataclass_defaults):
    args = _args("detect", "a.tif", "--out", "o", "--project-id", "p")
    detect, control = dataclass_defaults(DetectParams), dataclass_defaults(ControlParams)
    for name in SEARCH + ("chunk_size", "overlap"):
        assert args[name] == detect[name], name
    assert args["scales"] == ",".join(str(s) for s in detect["scales"])
    assert cli.parse_scales(args["scales"]) == tuple(detect["scales"])
    assert (args["match_radius_m"], args["residual_budget_m"]) == (control["match_radius_m"],
                                                                  control["residual_budget_m"])


def test_frames_defaults_are_frames_params(dataclass_defaults):
    args = _args("frames", "f.jpg", "--gcps", "g.csv", "--out", "o", "--project-id", "p")
    frames = dataclass_defaults(FramesParams)
    for name in SEARCH + ("altitude",):
        assert args[name] == frames[name], name
    assert args["takeoff_height"] == frames["takeoff_z"]
    uncertainty = dataclasses.asdict(frames["uncertainty"])
    for name in ("horizontal_m", "vertical_m", "yaw_deg", "tilt_deg"):
        assert args[name] == uncertainty[name], name


def test_verify_default_is_the_residual_budget(dataclass_defaults):
    args = _args("verify", "audit.json")
    assert args["max_residual_m"] == dataclass_defaults(ControlParams)["residual_budget_m"]
    assert args["max_residual_m"] == inspect.signature(verify_run).parameters["max_residual_m"].default


@pytest.mark.parametrize("command,option,value", [
    ("detect", "--chunk-size", DetectParams().chunk_size), ("detect", "--max-workers", DetectParams().max_workers),
    ("detect", "--min-threshold", DetectParams().min_threshold), ("detect", "--k-sigma", DetectParams().k_sigma),
    ("detect", "--match-radius-m", ControlParams().match_radius_m),
    ("frames", "--max-workers", FramesParams().max_workers),
    ("frames", "--horizontal-m", FramesParams().uncertainty.horizontal_m),
])
def test_help_shows_the_engines_default(capsys, command, option, value):
    with pytest.raises(SystemExit):
        cli.build_parser().parse_args([command, "--help"])
    text = " ".join(capsys.readouterr().out.split())
    assert f"(default {value})" in text.rsplit(option, 1)[1].split(" --", 1)[0], option


def test_no_option_types_a_numeric_default():
    """``default=2048`` in cli.py is a default typed again: it drifts from the engine's the day one changes."""
    with open(CLI, encoding="utf-8") as fh:
        tree = ast.parse(fh.read(), CLI)
    typed = [node.lineno for node in ast.walk(tree) if isinstance(node, ast.Call)
             and getattr(node.func, "attr", "") == "add_argument"
             for k in node.keywords if k.arg == "default" and isinstance(k.value, ast.Constant)
             and isinstance(k.value.value, (int, float)) and not isinstance(k.value.value, bool)]
    assert not typed, f"cli.py lines {typed}"


def test_no_rotation_turns_the_engines_rotation_off():
    base = ("detect", "a.tif", "--out", "o", "--project-id", "p")
    assert _args(*base)["rotation"] is DetectParams().rotation is True
    assert _args(*base, "--no-rotation")["rotation"] is False
