"""One source for every default and every shared parameter (issue 15, part 3): processing/params.py.

The parameter names are frozen (users' models and scripts name them); every default that the engine has
is the engine's (its parameter dataclasses), never typed again; the two detection algorithms define their
shared parameters once; the Processing modules import in one direction (base <- features <- params <- the
algorithms), at the top.
"""

import ast
import dataclasses
import inspect
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
PROCESSING = os.path.join(ROOT, "processing")

# The parameter names of every algorithm, in their order: frozen once released.
FROZEN_PARAMETERS = {
    "gcp:detecttargets": [
        "INPUT", "TEMPLATE", "TARGET_TYPE", "TARGET_SIZE", "TARGET_SIZE_UNIT", "GCP_PATTERN", "ID_MAPPING", "ROTATION",
        "TARGET_CRS", "AOI", "CHUNK_SIZE", "OVERLAP", "MAX_WORKERS", "SCHEDULER", "MIN_THRESHOLD", "K_SIGMA", "SCALES",
        "PROJECT_ID", "GCPS", "GCPS_CRS", "HEIGHTS", "MATCH_RADIUS_M", "RESIDUAL_BUDGET_M", "GCPS_LAYER",
        "GCPS_NAME_FIELD", "GCPS_HEIGHT_FIELD", "VALIDATED", "REVIEW", "MISSING", "AUDIT_JSON", "CSV"],
    "gcp:detectframes": [
        "FRAMES", "FRAMES_FOLDER", "GCPS", "GCPS_CRS", "HEIGHTS", "GCPS_LAYER", "GCPS_NAME_FIELD", "GCPS_HEIGHT_FIELD",
        "TEMPLATE", "TARGET_TYPE", "TARGET_SIZE", "TARGET_SIZE_UNIT", "GCP_PATTERN", "ID_MAPPING", "ROTATION",
        "ALTITUDE", "TAKEOFF_HEIGHT", "LOCAL_CRS", "HORIZONTAL_M", "VERTICAL_M", "YAW_DEG", "TILT_DEG",
        "POSES", "GSD", "FLIGHT_HEIGHT", "FOCAL_MM", "PIXEL_UM", "SCALES", "SURVEY_TOLERANCE", "OBLIQUE",
        "MIN_THRESHOLD", "K_SIGMA", "MAX_WORKERS",
        "SCHEDULER", "PROJECT_ID", "EXPORTS", "OBSERVATIONS", "REVIEW", "MISSING", "OUTPUT_FOLDER"],
    "gcp:verifyrun": ["AUDIT_JSON", "MAX_RESIDUAL_M"],
    "gcp:exportmarkers": ["VALIDATED", "REVIEW", "FORMAT", "PROJECT_ID", "OUTPUT", "AUDIT_JSON"],
    "gcp:accuracyreport": ["VALIDATED", "REVIEW", "TITLE", "OUTPUT"],
}
FROZEN_OUTPUTS = {
    "gcp:detecttargets": {"VALIDATED", "REVIEW", "MISSING", "AUDIT_JSON", "CSV", "VALIDATED_COUNT", "REVIEW_COUNT",
                          "TARGET_CRS_USED"},
    "gcp:detectframes": {"OBSERVATIONS", "REVIEW", "MISSING", "OUTPUT_FOLDER", "AUDIT_JSON", "ODM_GCP_LIST",
                         "METASHAPE_REFERENCE", "METASHAPE_PROJECTIONS", "PIX4D_GCPS", "PIX4D_MARKS",
                         "OBSERVATION_COUNT", "REVIEW_COUNT", "MISSING_COUNT", "SKIPPED_FRAMES", "LOCAL_CRS_USED"},
}


def _alg(alg_id):
    from qgis.core import QgsApplication

    alg = QgsApplication.processingRegistry().algorithmById(alg_id)
    assert alg is not None, alg_id
    return alg


def _engine_defaults(defaults):
    """{algorithm id: {parameter name: the engine's default}} for every parameter the engine has a default for."""
    from gcp_detect.gcp_plugin.audit import verify_run
    from gcp_detect.gcp_plugin.frames import FramesParams
    from gcp_detect.gcp_plugin.params import ControlParams, DetectParams
    from gcp_detect.gcp_plugin.report import write_report

    detect, frames, control = defaults(DetectParams), defaults(FramesParams), defaults(ControlParams)
    uncertainty = dataclasses.asdict(frames["uncertainty"])
    search = {"MIN_THRESHOLD": "min_threshold", "K_SIGMA": "k_sigma", "MAX_WORKERS": "max_workers",
              "ROTATION": "rotation", "GCP_PATTERN": "gcp_pattern"}
    return {
        "gcp:detecttargets": {
            **{name: detect[field] for name, field in search.items()},
            "CHUNK_SIZE": detect["chunk_size"], "OVERLAP": detect["overlap"],
            "SCALES": ",".join(str(s) for s in detect["scales"]),
            "MATCH_RADIUS_M": control["match_radius_m"], "RESIDUAL_BUDGET_M": control["residual_budget_m"],
        },
        "gcp:detectframes": {
            **{name: frames[field] for name, field in search.items()},
            "ALTITUDE": frames["altitude"], "TAKEOFF_HEIGHT": frames["takeoff_z"],
            "HORIZONTAL_M": uncertainty["horizontal_m"], "VERTICAL_M": uncertainty["vertical_m"],
            "YAW_DEG": uncertainty["yaw_deg"], "TILT_DEG": uncertainty["tilt_deg"],
            "POSES": frames["poses"], "GSD": frames["gsd_m"], "FLIGHT_HEIGHT": frames["flight_height_m"],
            "FOCAL_MM": frames["focal_mm"], "PIXEL_UM": frames["pixel_um"],
            "SCALES": ",".join(str(s) for s in frames["scales"]), "SURVEY_TOLERANCE": frames["survey_tolerance_m"],
            "OBLIQUE": frames["oblique"],
        },
        "gcp:verifyrun": {
            "MAX_RESIDUAL_M": inspect.signature(verify_run).parameters["max_residual_m"].default,
        },
        "gcp:accuracyreport": {"TITLE": inspect.signature(write_report).parameters["title"].default},
    }


@pytest.mark.parametrize("alg_id", sorted(FROZEN_PARAMETERS))
def test_parameter_names_are_frozen(gcp_provider, alg_id):
    assert [p.name() for p in _alg(alg_id).parameterDefinitions()] == FROZEN_PARAMETERS[alg_id]


@pytest.mark.parametrize("alg_id", sorted(FROZEN_OUTPUTS))
def test_output_names_are_frozen(gcp_provider, alg_id):
    assert {o.name() for o in _alg(alg_id).outputDefinitions()} == FROZEN_OUTPUTS[alg_id]


@pytest.mark.parametrize("alg_id", ["gcp:accuracyreport", "gcp:detectframes", "gcp:detecttargets", "gcp:verifyrun"])
def test_every_default_is_the_engines(gcp_provider, dataclass_defaults, alg_id):
    """A default typed again in Processing drifts from the engine's the day one of them changes."""
    alg, expected = _alg(alg_id), _engine_defaults(dataclass_defaults)[alg_id]
    assert {name: alg.parameterDefinition(name).defaultValue() for name in expected} == expected


def _engine_bounds():
    """{algorithm id: {parameter name: (lowest, highest)}}: the engine's LIMITS behind each number parameter
    (highest None: the engine has no upper bound, the dialog may cap it)."""
    from gcp_detect.gcp_plugin.camera import PoseUncertainty
    from gcp_detect.gcp_plugin.params import ControlParams, DetectParams

    search = {"MIN_THRESHOLD": DetectParams.LIMITS["min_threshold"], "K_SIGMA": DetectParams.LIMITS["k_sigma"],
              "MAX_WORKERS": DetectParams.LIMITS["max_workers"]}
    gates = {"MATCH_RADIUS_M": ControlParams.LIMITS["match_radius_m"],
             "RESIDUAL_BUDGET_M": ControlParams.LIMITS["residual_budget_m"]}
    pose = PoseUncertainty.LIMITS
    return {
        "gcp:detecttargets": {**search, **gates, "CHUNK_SIZE": DetectParams.LIMITS["chunk_size"],
                              "OVERLAP": DetectParams.LIMITS["overlap"]},
        "gcp:detectframes": {**search, "HORIZONTAL_M": pose["horizontal_m"], "VERTICAL_M": pose["vertical_m"],
                             "YAW_DEG": pose["yaw_deg"], "TILT_DEG": pose["tilt_deg"]},
        "gcp:verifyrun": {"MAX_RESIDUAL_M": ControlParams.LIMITS["residual_budget_m"]},
    }


@pytest.mark.parametrize("alg_id", ["gcp:detectframes", "gcp:detecttargets", "gcp:verifyrun"])
def test_processing_bounds_are_the_engines(gcp_provider, alg_id):
    """A number parameter's minimum is the lowest value the engine's check takes, and its maximum the highest
    where the engine has one: a bound typed again drifts from the engine's the day one of them changes."""
    alg = _alg(alg_id)
    for name, (lowest, highest) in _engine_bounds()[alg_id].items():
        param = alg.parameterDefinition(name)
        assert param.minimum() == lowest, name
        if highest is not None:
            assert param.maximum() == highest, name


def test_the_engine_checks_hold_their_limits():
    """The LIMITS the Processing bounds come from are what the checks hold the values to: each bound is
    taken, a value beyond it refused (orthophoto and frame runs alike)."""
    from gcp_detect.gcp_plugin.camera import PoseUncertainty
    from gcp_detect.gcp_plugin.errors import InputError
    from gcp_detect.gcp_plugin.frames import FramesParams
    from gcp_detect.gcp_plugin.params import DetectParams

    def refused(cls, **values):
        with pytest.raises(InputError):
            cls(**values).check()

    for name, (lowest, highest) in DetectParams.LIMITS.items():
        step = 1 if isinstance(lowest, int) else 0.01
        wrap = (lambda v: (v,)) if name == "scales" else (lambda v: v)
        room = {"chunk_size": 65536} if name == "overlap" else {}  # overlap stays below chunk_size
        DetectParams(**{name: wrap(lowest)}).check()
        refused(DetectParams, **{name: wrap(lowest - step)})
        if highest is not None:
            DetectParams(**{name: wrap(highest)}, **room).check()
            refused(DetectParams, **{name: wrap(highest + step)})
    for name in ("min_threshold", "k_sigma"):
        lowest, highest = DetectParams.LIMITS[name]
        FramesParams(**{name: lowest}).check()
        FramesParams(**{name: highest}).check()
        refused(FramesParams, **{name: lowest - 0.01})
        refused(FramesParams, **{name: highest + 0.01})
    refused(FramesParams, max_workers=DetectParams.LIMITS["max_workers"][0] - 1)
    for name, (lowest, highest) in PoseUncertainty.LIMITS.items():
        PoseUncertainty(**{name: lowest}).check()
        refused(PoseUncertainty, **{name: lowest - 0.01})
        if highest is not None:
            PoseUncertainty(**{name: highest}).check()
            refused(PoseUncertainty, **{name: highest + 0.01})


def test_the_association_gates_hold_their_limits():
    from gcp_detect.gcp_plugin.associate import _check
    from gcp_detect.gcp_plugin.errors import InputError
    from gcp_detect.gcp_plugin.params import ControlParams

    for name in ("match_radius_m", "residual_budget_m"):
        gates = {"match_radius_m": 1.0, "residual_budget_m": 0.05}
        lowest = ControlParams.LIMITS[name][0]
        _check(**{**gates, name: lowest + 1e-9}, ambiguity_ratio=1.5, duplicate_radius_m=0.0)
        with pytest.raises(InputError, match=f"{name} must be above"):
            _check(**{**gates, name: lowest}, ambiguity_ratio=1.5, duplicate_radius_m=0.0)


def test_the_verify_budget_is_the_runs_budget():
    """gcp:verifyrun and the CLI's verify take the run's residual budget when none is given."""
    from gcp_detect.gcp_plugin.audit import verify_run
    from gcp_detect.gcp_plugin.pipeline import ControlParams

    assert inspect.signature(verify_run).parameters["max_residual_m"].default == ControlParams().residual_budget_m


def test_shared_parameters_are_defined_alike(gcp_provider):
    """The parameters both detection algorithms have: one definition (type, default, range, flags), only the
    wording of some labels and help texts differs where the orthophoto and the frame runs differ."""
    targets, frames = _alg("gcp:detecttargets"), _alg("gcp:detectframes")
    shared = [n for n in FROZEN_PARAMETERS["gcp:detecttargets"] if n in FROZEN_PARAMETERS["gcp:detectframes"]]
    assert len(shared) >= 17
    for name in shared:
        a, b = targets.parameterDefinition(name).toVariantMap(), frames.parameterDefinition(name).toVariantMap()
        for key in ("description", "help"):
            a.pop(key), b.pop(key)
        if name in ("TARGET_SIZE", "TARGET_SIZE_UNIT"):  # frames: metres first (pixels without poses only)
            continue
        if name in ("MAX_WORKERS", "REVIEW", "MISSING", "AUDIT_JSON"):  # the runs' own outputs and jobs
            continue
        assert a == b, name


def test_group_constants_are_the_parameter_names():
    from gcp_detect.processing import params

    for group in (params.TargetParameters, params.MatchingParameters, params.SurveyParameters,
                  params.ProjectParameter, params.ReviewLayers, params.ControlLayers, params.PoseFreeParameters):
        names = [k for k, v in vars(group).items() if k.isupper() and isinstance(v, str)
                 and not k.endswith(("_HELP", "_LABEL"))]
        assert names, group
        for name in names:
            if name not in ("DEFAULT_NAME_FIELD",):
                assert getattr(group, name) == name, (group.__name__, name)


def test_crs_parameter_reads_valid_unknown_and_project_crs(gcp_provider):
    from gcp_detect.processing.params import crs_parameter
    from qgis.core import QgsProcessingContext

    alg, context = _alg("gcp:detecttargets"), QgsProcessingContext()
    assert crs_parameter(alg, {"TARGET_CRS": "EPSG:32633"}, "TARGET_CRS", context) == "EPSG:32633"
    assert crs_parameter(alg, {"TARGET_CRS": "EPSG:999999"}, "TARGET_CRS", context) == "EPSG:999999"  # the engine names it
    assert crs_parameter(alg, {"TARGET_CRS": "ProjectCrs"}, "TARGET_CRS", context) is None
    assert crs_parameter(alg, {}, "TARGET_CRS", context) is None


def test_raw_values():
    from gcp_detect.processing.params import raw_values

    assert raw_values(None) == [] and raw_values("") == []
    assert raw_values("a.tif") == ["a.tif"]
    assert raw_values(["a.tif", "", None, "b.tif"]) == ["a.tif", "b.tif"]


# ------------------------------------------------------------------------------------------- the source


def _sources():
    for name in sorted(os.listdir(PROCESSING)):
        if name.endswith(".py"):
            path = os.path.join(PROCESSING, name)
            with open(path, encoding="utf-8") as fh:
                text = fh.read()
            yield name[:-3], text, ast.parse(text, path)


def _number(node) -> bool:
    return isinstance(node, ast.Constant) and isinstance(node.value, (int, float)) and not isinstance(node.value, bool)


@pytest.mark.parametrize("module", ["detect_targets", "detect_frames", "params", "verify_run"])
def test_no_number_parameter_types_its_default(module):
    """The engine-backed algorithms read their numeric defaults from the engine (ENGINE_DEFAULTS, ControlParams)."""
    path = os.path.join(PROCESSING, f"{module}.py")
    with open(path, encoding="utf-8") as fh:
        tree = ast.parse(fh.read(), path)
    typed = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and getattr(node.func, "id", "") == "QgsProcessingParameterNumber":
            default = node.args[3] if len(node.args) > 3 else next(
                (k.value for k in node.keywords if k.arg == "defaultValue"), None)
            if default is not None and _number(default):
                typed.append(f"{module}.py:{node.lineno}")
    assert not typed, f"numeric defaults typed again: {typed}"


def test_processing_imports_have_no_cycle():
    """base <- features <- params <- the algorithms <- provider: the package-internal imports form no circle."""
    graph = {}
    for module, _, tree in _sources():
        graph[module] = set()
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.level == 1 and node.module:
                graph[module].add(node.module.split(".")[0])
    assert "features" not in graph["base"] and "params" not in graph["base"]
    assert "params" not in graph["features"]

    def visit(module, path):
        assert module not in path, " -> ".join((*path, module))
        for dep in graph.get(module, ()):
            visit(dep, (*path, module))

    for module in graph:
        visit(module, ())


def test_processing_imports_are_at_the_top():
    """A function-level import only where it must be (the OpenCV probe of base.require_opencv), with its reason on
    the line; no module imports a private name of another."""
    for module, text, tree in _sources():
        lines = text.splitlines()
        for node in ast.walk(tree):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                for inner in ast.walk(node):
                    if isinstance(inner, (ast.Import, ast.ImportFrom)):
                        assert "#" in lines[inner.lineno - 1], f"{module}.py:{inner.lineno}: an import without reason"
            if isinstance(node, ast.ImportFrom):
                private = [a.name for a in node.names if a.name.startswith("_")]
                assert not private, f"{module}.py:{node.lineno}: imports private {private}"
